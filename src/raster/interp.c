#include "raster/interp.h"

#include <string.h>

int sgl_interp_gather(const sgl_frag_needs *needs, const sgl_vertex *v, int color_index,
                      float vals[SGL_INTERP_COUNT])
{
    memcpy(&vals[SGL_INTERP_COLOR], v->color[color_index], 4 * sizeof(float));
    memcpy(&vals[SGL_INTERP_SPEC], v->spec[color_index], 4 * sizeof(float));
    vals[SGL_INTERP_FOG] = v->fog;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) memcpy(&vals[SGL_INTERP_TEX0 + 4 * u], v->tex[u], 4 * sizeof(float));
    if (needs->tex_units) {
        int top = 0;
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
            if (needs->tex_units & (1u << u)) top = u + 1;
        return SGL_INTERP_TEX0 + 4 * top;
    }
    if (needs->fog) return SGL_INTERP_FOG + 1;
    if (needs->spec) return SGL_INTERP_SPEC + 4;
    return 4;
}

void sgl_interp_store(const float *vals, int count, const sgl_vertex *flat, int color_index, sgl_frag_batch *b,
                      int i)
{
    const float *col = flat ? flat->color[color_index] : &vals[SGL_INTERP_COLOR];
    const float *spec = flat ? flat->spec[color_index] : &vals[SGL_INTERP_SPEC];
    bool has_spec = flat || count > SGL_INTERP_SPEC;
    for (int c = 0; c < 4; c++) {
        b->color[i][c] = sgl_clampf(col[c], 0.0f, 1.0f);
        b->spec[i][c] = has_spec ? sgl_clampf(spec[c], 0.0f, 1.0f) : 0.0f;
    }
    b->fog[i] = count > SGL_INTERP_FOG ? vals[SGL_INTERP_FOG] : 0.0f;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS && SGL_INTERP_TEX0 + 4 * u < count; u++) {
        memcpy(b->tex[u][i], &vals[SGL_INTERP_TEX0 + 4 * u], 4 * sizeof(float));
        memset(b->tex_deriv[u][i], 0, sizeof(b->tex_deriv[u][i]));
    }
}

void sgl_interp_fragment(const sgl_interp *ip, float x, float y, sgl_frag_batch *b, int i)
{
    float z = ip->z0 + ip->dzdx * x + ip->dzdy * y;
    b->z[i] = sgl_clampf(z, 0.0f, 1.0f);
    float vals[SGL_INTERP_COUNT];
    float inv = 1.0f;
    if (ip->perspective) {
        float w = ip->w0 + ip->dwdx * x + ip->dwdy * y;
        inv = w != 0.0f ? 1.0f / w : 0.0f;
        for (int k = 0; k < ip->count; k++) vals[k] = (ip->a0[k] + ip->dadx[k] * x + ip->dady[k] * y) * inv;
    } else {
        for (int k = 0; k < ip->count; k++) vals[k] = ip->a0[k] + ip->dadx[k] * x + ip->dady[k] * y;
    }
    int count = ip->count;
    if (ip->flat) {
        /* flat colours replace the interpolated ones, secondary included */
        memcpy(vals, ip->flat_color, sizeof(ip->flat_color));
        memcpy(vals + SGL_INTERP_SPEC, ip->flat_spec, sizeof(ip->flat_spec));
        count = SGL_MAX(count, SGL_INTERP_SPEC + 4);
    }
    sgl_interp_store(vals, count, NULL, 0, b, i);
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS && SGL_INTERP_TEX0 + 4 * u < ip->count; u++) {
        for (int c = 0; c < 4; c++) {
            int k = SGL_INTERP_TEX0 + 4 * u + c;
            /* d(P/W)/dx = (dP/dx - a dW/dx) / W with a = P/W (the value). */
            if (ip->perspective) {
                b->tex_deriv[u][i][c] = (ip->dadx[k] - vals[k] * ip->dwdx) * inv;
                b->tex_deriv[u][i][4 + c] = (ip->dady[k] - vals[k] * ip->dwdy) * inv;
            } else {
                b->tex_deriv[u][i][c] = ip->dadx[k];
                b->tex_deriv[u][i][4 + c] = ip->dady[k];
            }
        }
    }
}

void sgl_interp_span(const sgl_interp *ip, int x0, int y, int n, sgl_frag_batch *b)
{
    const float fy = (float)y + 0.5f;
    const int base = b->n;
    for (int i = 0; i < n; i++) {
        b->x[base + i] = x0 + i;
        b->y[base + i] = y;
        sgl_interp_fragment(ip, (float)(x0 + i) + 0.5f, fy, b, base + i);
    }
    b->n = base + n;
}
