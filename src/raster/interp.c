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
