#include "raster/interp.h"

#include <string.h>

int sgl_interp_gather(const sgl_context *ctx, const sgl_vertex *v, int color_index, float vals[SGL_INTERP_COUNT])
{
    sgl_frag_needs needs = sgl_fragment_needs(ctx);
    memcpy(&vals[SGL_INTERP_COLOR], v->color[color_index], 4 * sizeof(float));
    memcpy(&vals[SGL_INTERP_SPEC], v->spec[color_index], 4 * sizeof(float));
    vals[SGL_INTERP_FOG] = v->fog;
    if (needs.fog) return SGL_INTERP_COUNT;
    if (needs.spec) return SGL_INTERP_SPEC + 4;
    return 4;
}

void sgl_interp_fragment(const sgl_interp *ip, float x, float y, sgl_frag_batch *b, int i)
{
    float z = ip->z0 + ip->dzdx * x + ip->dzdy * y;
    b->z[i] = sgl_clampf(z, 0.0f, 1.0f);
    float vals[SGL_INTERP_COUNT];
    if (ip->perspective) {
        float w = ip->w0 + ip->dwdx * x + ip->dwdy * y;
        float inv = w != 0.0f ? 1.0f / w : 0.0f;
        for (int k = 0; k < ip->count; k++) vals[k] = (ip->a0[k] + ip->dadx[k] * x + ip->dady[k] * y) * inv;
    } else {
        for (int k = 0; k < ip->count; k++) vals[k] = ip->a0[k] + ip->dadx[k] * x + ip->dady[k] * y;
    }
    if (ip->flat) {
        memcpy(b->color[i], ip->flat_color, sizeof(ip->flat_color));
        memcpy(b->spec[i], ip->flat_spec, sizeof(ip->flat_spec));
    } else {
        for (int k = 0; k < 4; k++) b->color[i][k] = sgl_clampf(vals[SGL_INTERP_COLOR + k], 0.0f, 1.0f);
        if (ip->count > SGL_INTERP_SPEC)
            for (int k = 0; k < 4; k++) b->spec[i][k] = sgl_clampf(vals[SGL_INTERP_SPEC + k], 0.0f, 1.0f);
    }
    if (ip->count > SGL_INTERP_FOG) b->fog[i] = vals[SGL_INTERP_FOG];
}

void sgl_interp_span(const sgl_interp *ip, int x0, int y, int n, sgl_frag_batch *b)
{
    const float fx = (float)x0 + 0.5f, fy = (float)y + 0.5f;
    const int base = b->n;
    float z = ip->z0 + ip->dzdx * fx + ip->dzdy * fy;
    for (int i = 0; i < n; i++) {
        b->x[base + i] = x0 + i;
        b->y[base + i] = y;
        /* Evaluated directly (not accumulated) so every pixel gets the same
         * value sgl_interp_fragment would give it. */
        float zi = ip->z0 + ip->dzdx * (fx + (float)i) + ip->dzdy * fy;
        b->z[base + i] = sgl_clampf(zi, 0.0f, 1.0f);
    }
    (void)z;
    if (ip->flat) {
        for (int i = 0; i < n; i++) {
            memcpy(b->color[base + i], ip->flat_color, sizeof(ip->flat_color));
            memcpy(b->spec[base + i], ip->flat_spec, sizeof(ip->flat_spec));
        }
        if (ip->count > SGL_INTERP_FOG) {
            /* fog is never flat: evaluate it below with the general path */
        } else {
            b->n = base + n;
            return;
        }
    }
    float row[SGL_INTERP_COUNT];
    for (int k = 0; k < ip->count; k++) row[k] = ip->a0[k] + ip->dady[k] * fy;
    float wrow = ip->w0 + ip->dwdy * fy;
    if (!ip->perspective && !ip->flat && ip->count == 4) {
        /* The common case, colour only and affine: four planes. */
        const float r0 = row[0], g0 = row[1], b0 = row[2], a0 = row[3];
        const float dr = ip->dadx[0], dg = ip->dadx[1], db = ip->dadx[2], da = ip->dadx[3];
        for (int i = 0; i < n; i++) {
            float x = fx + (float)i;
            float *c = b->color[base + i];
            c[0] = sgl_clampf(r0 + dr * x, 0.0f, 1.0f);
            c[1] = sgl_clampf(g0 + dg * x, 0.0f, 1.0f);
            c[2] = sgl_clampf(b0 + db * x, 0.0f, 1.0f);
            c[3] = sgl_clampf(a0 + da * x, 0.0f, 1.0f);
        }
        b->n = base + n;
        return;
    }
    for (int i = 0; i < n; i++) {
        float x = fx + (float)i;
        float vals[SGL_INTERP_COUNT] = {0};
        if (ip->perspective) {
            float w = wrow + ip->dwdx * x;
            float inv = w != 0.0f ? 1.0f / w : 0.0f;
            for (int k = 0; k < ip->count; k++) vals[k] = (row[k] + ip->dadx[k] * x) * inv;
        } else {
            for (int k = 0; k < ip->count; k++) vals[k] = row[k] + ip->dadx[k] * x;
        }
        int j = base + i;
        if (!ip->flat) {
            for (int k = 0; k < 4; k++) b->color[j][k] = sgl_clampf(vals[SGL_INTERP_COLOR + k], 0.0f, 1.0f);
            if (ip->count > SGL_INTERP_SPEC)
                for (int k = 0; k < 4; k++) b->spec[j][k] = sgl_clampf(vals[SGL_INTERP_SPEC + k], 0.0f, 1.0f);
        }
        if (ip->count > SGL_INTERP_FOG) b->fog[j] = vals[SGL_INTERP_FOG];
    }
    b->n = base + n;
}

void sgl_interp_span_rgba(const sgl_interp *ip, int x0, int y, int n, sgl_span *s)
{
    const float fx = (float)x0 + 0.5f, fy = (float)y + 0.5f;
    s->x = x0;
    s->y = y;
    s->n = n;
    const float zr = ip->dzdy * fy + ip->z0;
    for (int i = 0; i < n; i++) s->z[i] = sgl_clampf(zr + ip->dzdx * (fx + (float)i), 0.0f, 1.0f);
    float *ch[4] = {s->r, s->g, s->b, s->a};
    if (ip->flat) {
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < n; i++) ch[k][i] = ip->flat_color[k];
        return;
    }
    if (ip->perspective) {
        float inv[SGL_FRAG_MAX];
        const float wr = ip->w0 + ip->dwdy * fy;
        for (int i = 0; i < n; i++) {
            float w = wr + ip->dwdx * (fx + (float)i);
            inv[i] = w != 0.0f ? 1.0f / w : 0.0f;
        }
        for (int k = 0; k < 4; k++) {
            const float row = ip->a0[SGL_INTERP_COLOR + k] + ip->dady[SGL_INTERP_COLOR + k] * fy;
            const float d = ip->dadx[SGL_INTERP_COLOR + k];
            float *c = ch[k];
            for (int i = 0; i < n; i++) c[i] = sgl_clampf((row + d * (fx + (float)i)) * inv[i], 0.0f, 1.0f);
        }
        return;
    }
    for (int k = 0; k < 4; k++) {
        const float row = ip->a0[SGL_INTERP_COLOR + k] + ip->dady[SGL_INTERP_COLOR + k] * fy;
        const float d = ip->dadx[SGL_INTERP_COLOR + k];
        float *c = ch[k];
        for (int i = 0; i < n; i++) c[i] = sgl_clampf(row + d * (fx + (float)i), 0.0f, 1.0f);
    }
}
