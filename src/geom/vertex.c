/* Per-vertex processing (GL 2.1 spec 2.11–2.14): object -> eye -> clip
 * coordinates, lighting or the current colour, fog coordinate, clip
 * outcodes. Course notes Part I, "Order of transformations": the vertex is
 * multiplied by the model-view matrix, then by the projection. */
#include "geom/geom.h"
#include "geom/clip.h"
#include "geom/light.h"

#include <math.h>
#include "texture/texture.h"
#include "trace/trace.h"

#include <string.h>

static void copy4(float d[4], const float s[4]) { memcpy(d, s, 4 * sizeof(float)); }

static void clamp_color(float d[4], const float s[4])
{
    for (int i = 0; i < 4; i++) d[i] = sgl_clampf(s[i], 0.0f, 1.0f);
}

unsigned sgl_geom_clipmask(const sgl_context *ctx, const sgl_vertex *v)
{
    const float x = v->clip[0], y = v->clip[1], z = v->clip[2], w = v->clip[3];
    unsigned m = 0;
    if (!isfinite(x + y + z + w)) return SGL_CLIP_INVALID | 0x3fu;
    /* -w <= x,y,z <= w (spec 2.12); written so NaN counts as outside. */
    if (!(x >= -w)) m |= 1u << 0;
    if (!(x <= w)) m |= 1u << 1;
    if (!(y >= -w)) m |= 1u << 2;
    if (!(y <= w)) m |= 1u << 3;
    if (!(z >= -w)) m |= 1u << 4;
    if (!(z <= w)) m |= 1u << 5;
    for (int i = 0; i < SGL_MAX_CLIP_PLANES; i++) {
        if (!ctx->transform.clip_plane_enabled[i]) continue;
        const double *p = ctx->transform.clip_plane[i];
        double d = p[0] * v->eye[0] + p[1] * v->eye[1] + p[2] * v->eye[2] + p[3] * v->eye[3];
        if (!(d >= 0.0)) m |= 1u << (6 + i);
    }
    return m;
}

void sgl_geom_process_vertex_units(sgl_context *ctx, const float obj[4], sgl_vertex *v, unsigned tex_units)
{
    const sgl_current *cur = &ctx->current;
    copy4(v->obj, obj);
    sgl_mat4_transform(v->clip, &ctx->mvp, obj);
    if (ctx->need_eye) {
        sgl_mat4_transform(v->eye, &ctx->transform.modelview.m[ctx->transform.modelview.depth], obj);
    } else {
        v->eye[0] = v->eye[1] = v->eye[2] = 0.0f;
        v->eye[3] = 1.0f;
    }

    if (ctx->lighting.enabled) {
        float n[3];
        sgl_eye_normal(ctx, cur->normal, n);
        sgl_light_vertex(ctx, v->eye, n, cur->color, v);
    } else {
        /* Spec 2.14.8: colours are clamped to [0,1] after lighting (or in
         * its place). */
        clamp_color(v->color[0], cur->color);
        copy4(v->color[1], v->color[0]);
        clamp_color(v->spec[0], cur->secondary);
        copy4(v->spec[1], v->spec[0]);
    }

    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        if (!(tex_units & (1u << u))) {
            copy4(v->tex[u], cur->tex[u]);
            continue;
        }
        const sgl_matrix_stack *ts = &ctx->transform.texture[u];
        /* Texture coordinate generation replaces the current coordinates
         * before the texture matrix (spec 2.11.4); it implies need_eye. */
        if (ctx->need_eye && sgl_texgen_enabled(ctx, u)) {
            float tc[4], n[3] = {0, 0, 1};
            copy4(tc, cur->tex[u]);
            if (sgl_texgen_needs_normal(ctx, u)) sgl_eye_normal(ctx, cur->normal, n);
            sgl_texgen_vertex(ctx, u, obj, v->eye, n, tc);
            sgl_mat4_transform(v->tex[u], &ts->m[ts->depth], tc);
            continue;
        }
        sgl_mat4_transform(v->tex[u], &ts->m[ts->depth], cur->tex[u]);
    }
    v->fog = ctx->fog.enabled ? sgl_fog_vertex_coord(ctx, v->eye, cur->fogcoord) : 0.0f;
    /* ES 1.1 §2.8: an enabled point size array sizes each vertex. */
    v->point_size = ctx->arrays.point_size.enabled ? cur->point_size : ctx->raster.point_size;
    v->edge = cur->edge;
    v->clipmask = sgl_geom_clipmask(ctx, v);
    SGL_TRACE(sgl_trace_vertex(ctx, v));
}

void sgl_geom_to_window(const sgl_context *ctx, sgl_vertex *v)
{
    const int *vp = ctx->transform.viewport;
    const double n = ctx->transform.depth_range[0], f = ctx->transform.depth_range[1];
    float w = v->clip[3];
    float inv_w = 1.0f / w;
    float xd = v->clip[0] * inv_w, yd = v->clip[1] * inv_w, zd = v->clip[2] * inv_w;
    /* x_w = (p_x/2) x_d + o_x, with o_x = x + w/2 (spec 2.11.1). */
    float half_w = (float)vp[2] * 0.5f, half_h = (float)vp[3] * 0.5f;
    v->win[0] = xd * half_w + ((float)vp[0] + half_w);
    v->win[1] = yd * half_h + ((float)vp[1] + half_h);
    v->win[2] = zd * (float)((f - n) * 0.5) + (float)((n + f) * 0.5);
    v->win[3] = inv_w;
}
