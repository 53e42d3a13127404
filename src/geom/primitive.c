/* The primitive back end of the geometry stage: clipping (spec 2.12),
 * perspective division and the viewport (2.11.1), facing and culling
 * (3.5.1 — the course's back-face removal by the sign of the polygon's
 * area), two-sided colour selection (2.14.1), flat shading (2.14.7),
 * polygon mode and offset (3.5.4–3.5.5); then raster/. */
#include "geom/clip.h"
#include "geom/feedback.h"
#include "geom/geom.h"
#include "raster/raster.h"
#include "trace/trace.h"

#include <math.h>

/* Triangles are clipped against the x/y frustum planes only when a vertex
 * lies beyond this multiple of w: inside it, window coordinates stay far
 * within the rasterizer's fixed-point range and the scissor to the
 * viewport does the rest, exactly (a guard band). */
#define SGL_GUARD_BAND 16.0f

static unsigned user_plane_mask(const sgl_context *ctx)
{
    unsigned m = 0;
    for (int i = 0; i < SGL_MAX_CLIP_PLANES; i++)
        if (ctx->transform.clip_plane_enabled[i]) m |= 1u << (SGL_CLIP_USER_SHIFT + i);
    return m;
}

static bool outside_guard_band(const sgl_vertex *v)
{
    float gw = v->clip[3] * SGL_GUARD_BAND;
    return !(fabsf(v->clip[0]) <= gw) || !(fabsf(v->clip[1]) <= gw);
}

/* Planes a primitive with these vertices must really be clipped against. */
static unsigned planes_to_clip(const sgl_context *ctx, const sgl_vertex *const *v, int n, unsigned or_mask)
{
    unsigned planes = or_mask & (SGL_CLIP_FRUSTUM_Z | user_plane_mask(ctx));
    /* Feedback and selection report the clipped primitive itself (spec
     * 5.2, 5.3): no guard band, every plane a vertex is outside of clips. */
    if (ctx->render_mode != GL_RENDER) return planes | (or_mask & SGL_CLIP_FRUSTUM_XY);
    if (or_mask & SGL_CLIP_FRUSTUM_XY) {
        for (int i = 0; i < n; i++)
            if (outside_guard_band(v[i])) {
                planes |= or_mask & SGL_CLIP_FRUSTUM_XY;
                break;
            }
    }
    return planes;
}

/* Pixels a line or polygon may produce: the framebuffer and scissor
 * region, restricted to the viewport — with the guard band, this is the x/y
 * clipping of everything that was not clipped geometrically. */
static sgl_rect viewport_bounds(const sgl_context *ctx)
{
    return sgl_rect_clip_box(sgl_fragment_bounds(ctx), ctx->transform.viewport);
}

void sgl_geom_point(sgl_context *ctx, const sgl_vertex *v)
{
    SGL_TRACE(sgl_trace_point(ctx, v));
    /* A point is clipped by its position only (spec 2.12). */
    if (v->clipmask) return;
    sgl_vertex w;
    sgl_vertex_copy(ctx, &w, v);
    sgl_geom_to_window(ctx, &w);
    /* Feedback/selection (spec 5.2-5.3): reported instead of rasterized. */
    if (ctx->render_mode != GL_RENDER) {
        sgl_feedback_point(ctx, &w);
        return;
    }
    sgl_raster_prim p = {{&w, NULL, NULL}, NULL, 0, true, 0.0f, sgl_fragment_bounds(ctx)};
    sgl_raster_point(ctx, &p);
}

/* `front`: false only for the edges of a back-facing polygon in GL_LINE
 * mode, whose fragments take the back stencil state (GL 2.0 spec 4.1.5). */
static void draw_line(sgl_context *ctx, sgl_vertex *a, sgl_vertex *b, const sgl_vertex *flat, float z_offset,
                      unsigned *stipple, bool front)
{
    sgl_raster_prim p = {{a, b, NULL}, flat, 0, front, z_offset, viewport_bounds(ctx)};
    sgl_raster_line(ctx, &p, stipple);
}

void sgl_geom_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *provoking,
                   bool reset_stipple)
{
    if (reset_stipple) ctx->assembly.stipple_counter = 0;
    SGL_TRACE(sgl_trace_line(ctx, a, b));
    if ((a->clipmask & b->clipmask) || ((a->clipmask | b->clipmask) & SGL_CLIP_INVALID)) return;
    sgl_vertex va, vb;
    sgl_vertex_copy(ctx, &va, a);
    sgl_vertex_copy(ctx, &vb, b);
    unsigned or_mask = a->clipmask | b->clipmask;
    if (or_mask) {
        const sgl_vertex *pair[2] = {a, b};
        unsigned planes = planes_to_clip(ctx, pair, 2, or_mask);
        if (planes && !sgl_clip_line(ctx, planes, &va, &vb)) return;
    }
    sgl_geom_to_window(ctx, &va);
    sgl_geom_to_window(ctx, &vb);
    SGL_TRACE(sgl_trace_line_drawn(&va, &vb));
    const sgl_vertex *flat = ctx->raster.shade_model == GL_FLAT ? provoking : NULL;
    /* Feedback/selection (spec 5.2-5.3): reported instead of rasterized. */
    if (ctx->render_mode != GL_RENDER) {
        sgl_feedback_line(ctx, &va, &vb, reset_stipple);
        return;
    }
    draw_line(ctx, &va, &vb, flat, 0.0f, &ctx->assembly.stipple_counter, true);
}

/* Polygon offset (spec 3.5.5): o = m * factor + r * units, with m the
 * polygon's maximum depth slope and r the smallest resolvable depth step. */
static float polygon_offset(const sgl_context *ctx, const sgl_vertex *const *v, int n)
{
    float best = 0.0f;
    for (int i = 1; i + 1 < n; i++) {
        const float *p0 = v[0]->win, *p1 = v[i]->win, *p2 = v[i + 1]->win;
        float x10 = p1[0] - p0[0], y10 = p1[1] - p0[1], z10 = p1[2] - p0[2];
        float x20 = p2[0] - p0[0], y20 = p2[1] - p0[1], z20 = p2[2] - p0[2];
        float a = x10 * y20 - x20 * y10;
        if (a == 0.0f) continue;
        float dzdx = fabsf((z10 * y20 - z20 * y10) / a), dzdy = fabsf((z20 * x10 - z10 * x20) / a);
        best = SGL_MAX(best, SGL_MAX(dzdx, dzdy));
    }
    int bits = ctx->draw_fb && ctx->draw_fb->depth_bits ? ctx->draw_fb->depth_bits : 24;
    float r = 1.0f / (float)((bits >= 32 ? 4294967296.0 : (double)(1ull << bits)));
    return best * ctx->raster.offset_factor + r * ctx->raster.offset_units;
}

void sgl_geom_triangle(sgl_context *ctx, const sgl_triangle *tri)
{
    const sgl_vertex *const *in = tri->v;
    SGL_TRACE(sgl_trace_triangle(ctx, in));
    unsigned and_mask = in[0]->clipmask & in[1]->clipmask & in[2]->clipmask;
    unsigned or_mask = in[0]->clipmask | in[1]->clipmask | in[2]->clipmask;
    if (and_mask || (or_mask & SGL_CLIP_INVALID)) return;

    sgl_vertex verts[SGL_CLIP_MAX_VERTS];
    int n = 3;
    unsigned planes = or_mask ? planes_to_clip(ctx, in, 3, or_mask) : 0;
    if (planes) {
        sgl_vertex src[3];
        const sgl_vertex *srcp[3];
        for (int i = 0; i < 3; i++) {
            sgl_vertex_copy(ctx, &src[i], in[i]);
            src[i].edge = tri->edge[i];
            srcp[i] = &src[i];
        }
        n = sgl_clip_polygon(ctx, planes, srcp, 3, verts);
        if (n < 3) return;
    } else {
        for (int i = 0; i < 3; i++) {
            sgl_vertex_copy(ctx, &verts[i], in[i]);
            verts[i].edge = tri->edge[i];
        }
    }
    for (int i = 0; i < n; i++) sgl_geom_to_window(ctx, &verts[i]);
    SGL_TRACE(sgl_trace_clipped(planes, verts, n));

    /* Facing from the signed area of the (clipped) polygon on the
     * rasterizer's sub-pixel grid, so that facing and coverage agree. */
    int64_t area2 = 0;
    for (int i = 1; i + 1 < n; i++) area2 += sgl_raster_snapped_area2(&verts[0], &verts[i], &verts[i + 1]);
    if (area2 == 0) return;
    bool ccw = area2 > 0;
    bool front = ccw == (ctx->raster.front_face == GL_CCW);
    const GLenum cf = ctx->raster.cull_face_mode;
    const bool culled =
        ctx->raster.cull_face && (cf == GL_FRONT_AND_BACK || (cf == GL_FRONT && front) || (cf == GL_BACK && !front));
    SGL_TRACE(sgl_trace_facing(area2, front, culled));
    if (culled) return;
    /* Back faces take the back colours with two-sided lighting (spec
     * 2.14.1) or, with a vertex program, in vertex program two-side mode
     * (GL 2.0 spec 2.15.3: gl_BackColor). */
    bool two_side = ctx->program.vertex_running ? ctx->program.vertex_two_side
                                                : ctx->lighting.enabled && ctx->lighting.two_side;
    int color_index = (!front && two_side) ? 1 : 0;
    const sgl_vertex *flat = ctx->raster.shade_model == GL_FLAT ? tri->provoking : NULL;
    GLenum mode = ctx->raster.polygon_mode[front ? 0 : 1];

    const sgl_vertex *vp[SGL_CLIP_MAX_VERTS];
    for (int i = 0; i < n; i++) vp[i] = &verts[i];
    bool offset = (mode == GL_FILL && ctx->raster.offset_fill) || (mode == GL_LINE && ctx->raster.offset_line) ||
                  (mode == GL_POINT && ctx->raster.offset_point);
    float z_offset = offset ? polygon_offset(ctx, vp, n) : 0.0f;

    /* Feedback/selection (spec 5.2-5.3): the clipped, unculled polygon in
     * its face's polygon mode, reported instead of rasterized. */
    if (ctx->render_mode != GL_RENDER) {
        sgl_feedback_polygon(ctx, vp, n, color_index, mode, z_offset);
        return;
    }
    sgl_rect bounds = viewport_bounds(ctx);
    if (mode == GL_FILL) {
        for (int i = 1; i + 1 < n; i++) {
            sgl_raster_prim p = {{vp[0], vp[i], vp[i + 1]}, flat, color_index, front, z_offset, bounds};
            sgl_raster_triangle(ctx, &p);
        }
    } else if (mode == GL_LINE) {
        /* Boundary edges only (edge flags, spec 3.5.4). */
        for (int i = 0; i < n; i++) {
            if (!verts[i].edge) continue;
            sgl_vertex a = verts[i], b = verts[(i + 1) % n];
            if (color_index) {
                for (int k = 0; k < 4; k++) {
                    a.color[0][k] = a.color[1][k];
                    b.color[0][k] = b.color[1][k];
                    a.spec[0][k] = a.spec[1][k];
                    b.spec[0][k] = b.spec[1][k];
                }
            }
            sgl_vertex flat_face;
            const sgl_vertex *fl = NULL;
            if (flat) {
                flat_face = *flat;
                for (int k = 0; k < 4; k++) {
                    flat_face.color[0][k] = flat->color[color_index][k];
                    flat_face.spec[0][k] = flat->spec[color_index][k];
                }
                fl = &flat_face;
            }
            unsigned counter = 0;
            draw_line(ctx, &a, &b, fl, z_offset, &counter, front);
        }
    } else {
        for (int i = 0; i < n; i++) {
            if (!verts[i].edge) continue;
            sgl_vertex a = verts[i];
            const sgl_vertex *src = flat ? flat : &verts[i];
            for (int k = 0; k < 4; k++) {
                a.color[0][k] = src->color[color_index][k];
                a.spec[0][k] = src->spec[color_index][k];
            }
            sgl_raster_prim p = {{&a, NULL, NULL}, NULL, 0, front, z_offset, sgl_fragment_bounds(ctx)};
            sgl_raster_point(ctx, &p);
        }
    }
}

void sgl_geom_polygon_begin(sgl_context *ctx)
{
    if (ctx->render_mode == GL_RENDER) sgl_raster_polygon_begin(ctx);
}

void sgl_geom_polygon_end(sgl_context *ctx)
{
    if (ctx->render_mode == GL_RENDER) sgl_raster_polygon_end(ctx);
}
