/* Clipping against the frustum's six planes and the user clip planes, in
 * homogeneous clip coordinates, interpolating every attribute (spec 2.12:
 * "the value of t is used ... in clipping color, secondary color, texture
 * coordinates, fog coordinate"). */
#include "geom/clip.h"
#include "geom/geom.h"

#include <string.h>

/* Every interpolated attribute is a float in the leading part of sgl_vertex
 * (obj .. point_size); they are blended as one array, then the user
 * varyings in use (vary[]). */
#define SGL_VERTEX_FLOATS (offsetof(sgl_vertex, clipmask) / sizeof(float))

float sgl_clip_distance(const sgl_context *ctx, const sgl_vertex *v, int plane)
{
    const float *c = v->clip;
    switch (plane) {
    case 0: return c[0] + c[3];
    case 1: return c[3] - c[0];
    case 2: return c[1] + c[3];
    case 3: return c[3] - c[1];
    case 4: return c[2] + c[3];
    case 5: return c[3] - c[2];
    default: {
        const double *p = ctx->transform.clip_plane[plane - SGL_CLIP_USER_SHIFT];
        return (float)(p[0] * v->eye[0] + p[1] * v->eye[1] + p[2] * v->eye[2] + p[3] * v->eye[3]);
    }
    }
}

void sgl_clip_lerp(const sgl_context *ctx, sgl_vertex *out, const sgl_vertex *a, const sgl_vertex *b, float t)
{
    const float *fa = (const float *)a, *fb = (const float *)b;
    float *fo = (float *)out;
    for (size_t i = 0; i < SGL_VERTEX_FLOATS; i++) fo[i] = fa[i] + (fb[i] - fa[i]) * t;
    /* A vertex program's user varyings, only as many as it has. */
    int nvary = ctx->program.vertex_varyings;
    for (int i = 0; i < nvary; i++) out->vary[i] = a->vary[i] + (b->vary[i] - a->vary[i]) * t;
    out->edge = a->edge;
    out->clipmask = 0;
}

int sgl_clip_polygon(const sgl_context *ctx, unsigned planes, const sgl_vertex *const *in, int n, sgl_vertex *out)
{
    sgl_vertex buf[2][SGL_CLIP_MAX_VERTS];
    const sgl_vertex *src[SGL_CLIP_MAX_VERTS];
    int count = n;
    for (int i = 0; i < n; i++) src[i] = in[i];
    int which = 0;
    for (int plane = 0; plane < 12 && count > 0; plane++) {
        if (!(planes & (1u << plane))) continue;
        sgl_vertex *dst = buf[which];
        int m = 0;
        for (int i = 0; i < count; i++) {
            const sgl_vertex *a = src[i], *b = src[(i + 1) % count];
            float da = sgl_clip_distance(ctx, a, plane), db = sgl_clip_distance(ctx, b, plane);
            bool ina = da >= 0.0f, inb = db >= 0.0f;
            if (ina) sgl_vertex_copy(ctx, &dst[m++], a);
            if (ina != inb && m < SGL_CLIP_MAX_VERTS) {
                /* Interpolate from the inside vertex so that the result does
                 * not depend on the edge's direction (shared edges of two
                 * polygons get bit-identical new vertices). */
                sgl_vertex *nv = &dst[m++];
                if (ina) {
                    sgl_clip_lerp(ctx, nv, a, b, da / (da - db));
                    nv->edge = true; /* the new edge along the clip plane */
                } else {
                    sgl_clip_lerp(ctx, nv, b, a, db / (db - da));
                    nv->edge = a->edge; /* the remaining part of the original edge a->b */
                }
            }
            if (m >= SGL_CLIP_MAX_VERTS) break;
        }
        count = m;
        for (int i = 0; i < count; i++) src[i] = &dst[i];
        which ^= 1;
    }
    for (int i = 0; i < count; i++) sgl_vertex_copy(ctx, &out[i], src[i]);
    return count >= 3 ? count : 0;
}

bool sgl_clip_line(const sgl_context *ctx, unsigned planes, sgl_vertex *a, sgl_vertex *b)
{
    float t0 = 0.0f, t1 = 1.0f;
    for (int plane = 0; plane < 12; plane++) {
        if (!(planes & (1u << plane))) continue;
        float da = sgl_clip_distance(ctx, a, plane), db = sgl_clip_distance(ctx, b, plane);
        if (da < 0.0f && db < 0.0f) return false;
        if (!(da == da) || !(db == db)) return false;
        if (da < 0.0f) {
            float t = da / (da - db);
            if (t > t0) t0 = t;
        } else if (db < 0.0f) {
            float t = da / (da - db);
            if (t < t1) t1 = t;
        }
        if (t0 > t1) return false;
    }
    sgl_vertex na, nb;
    sgl_vertex_copy(ctx, &na, a);
    sgl_vertex_copy(ctx, &nb, b);
    if (t0 > 0.0f) sgl_clip_lerp(ctx, &na, a, b, t0);
    if (t1 < 1.0f) sgl_clip_lerp(ctx, &nb, a, b, t1);
    *a = na;
    *b = nb;
    return true;
}
