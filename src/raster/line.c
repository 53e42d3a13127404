/* Aliased line segments (GL 2.1 spec 3.4; course notes Part II, "Drawing a
 * line"). The course's DDA and Bresenham algorithms step along the major
 * axis one pixel at a time and pick the minor coordinate nearest the true
 * line; GL's "diamond exit" rule (spec 3.4.1) is that same walk made exact
 * for real-valued end points: a pixel is produced when the segment leaves
 * the diamond |x - xc| + |y - yc| < 1/2 around the pixel centre. For an
 * x-major segment that is the pixel of each column whose centre line the
 * segment crosses inside the diamond, except that a start point lying in a
 * diamond produces that pixel and an end point lying in one does not — so
 * the segments of a strip share no pixel ("last-pixel omission").
 * raster/bresenham.c has the integer algorithm of the course for integer
 * end points; the walk here reduces to it for those. */
#include "raster/interp.h"

#include <math.h>

typedef struct line_ctx {
    sgl_context *ctx;
    sgl_frag_batch *b;
    sgl_rect bounds;
    const sgl_raster_prim *p;
    float ax, ay, dx, dy;
    float va[SGL_INTERP_COUNT], vb[SGL_INTERP_COUNT];
    int count;
    int width;
    bool x_major;
    bool stipple;
    unsigned *stipple_counter;
    unsigned local_counter;
} line_ctx;

static bool in_diamond(float x, float y, float px, float py)
{
    return fabsf(x - (px + 0.5f)) + fabsf(y - (py + 0.5f)) < 0.5f;
}

static void emit(line_ctx *lc, int px, int py)
{
    /* Stipple (spec 3.4.2): the counter advances once per fragment of the
     * width-1 line; pattern bit (s / factor) mod 16 decides. */
    unsigned *counter = lc->stipple_counter ? lc->stipple_counter : &lc->local_counter;
    if (lc->stipple) {
        const sgl_raster_state *rs = &lc->ctx->raster;
        unsigned bit = (*counter / (unsigned)rs->line_stipple_factor) & 15u;
        (*counter)++;
        if (!((rs->line_stipple_pattern >> bit) & 1u)) return;
    } else {
        (*counter)++;
    }
    /* Parameter along the major axis (spec 3.4.1, eq. 3.4 evaluates t at
     * the fragment centre; a line's attributes are constant across it). */
    float t = lc->x_major ? ((float)px + 0.5f - lc->ax) / lc->dx : ((float)py + 0.5f - lc->ay) / lc->dy;
    t = sgl_clampf(t, 0.0f, 1.0f);
    const sgl_raster_prim *p = lc->p;
    float wa = p->v[0]->win[3], wb = p->v[1]->win[3];
    /* Perspective-correct weight (spec 3.4.1, eq. 3.5). */
    float tp = t;
    if (wa != wb) {
        float denom = (1.0f - t) * wa + t * wb;
        tp = denom != 0.0f ? t * wb / denom : t;
    }
    float z = (1.0f - t) * p->v[0]->win[2] + t * p->v[1]->win[2] + p->z_offset;
    float vals[SGL_INTERP_COUNT];
    for (int k = 0; k < lc->count; k++) vals[k] = lc->va[k] + (lc->vb[k] - lc->va[k]) * tp;

    int half_lo = (lc->width - 1) / 2;
    for (int k = 0; k < lc->width; k++) {
        int x = px, y = py;
        if (lc->x_major)
            y = py - half_lo + k;
        else
            x = px - half_lo + k;
        if (x < lc->bounds.x0 || x >= lc->bounds.x1 || y < lc->bounds.y0 || y >= lc->bounds.y1) continue;
        sgl_frag_batch *b = lc->b;
        int i = b->n++;
        b->x[i] = x;
        b->y[i] = y;
        b->z[i] = sgl_clampf(z, 0.0f, 1.0f);
        const float *col = p->flat ? p->flat->color[0] : &vals[SGL_INTERP_COLOR];
        const float *spec = p->flat ? p->flat->spec[0] : &vals[SGL_INTERP_SPEC];
        for (int c = 0; c < 4; c++) {
            b->color[i][c] = sgl_clampf(col[c], 0.0f, 1.0f);
            b->spec[i][c] = lc->count > SGL_INTERP_SPEC || p->flat ? sgl_clampf(spec[c], 0.0f, 1.0f) : 0.0f;
        }
        b->fog[i] = lc->count > SGL_INTERP_FOG ? vals[SGL_INTERP_FOG] : 0.0f;
        if (b->n == SGL_FRAG_MAX) sgl_fragment_flush(lc->ctx, b);
    }
}

void sgl_raster_line(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter)
{
    const sgl_vertex *a = p->v[0], *bv = p->v[1];
    float ax = a->win[0], ay = a->win[1], bx = bv->win[0], by = bv->win[1];
    if (!isfinite(ax) || !isfinite(ay) || !isfinite(bx) || !isfinite(by)) return;
    line_ctx lc;
    lc.ctx = ctx;
    lc.b = &ctx->frag_batch;
    lc.b->n = 0;
    lc.b->front_facing = true;
    lc.bounds = p->bounds;
    lc.p = p;
    lc.ax = ax;
    lc.ay = ay;
    lc.dx = bx - ax;
    lc.dy = by - ay;
    float len2 = lc.dx * lc.dx + lc.dy * lc.dy;
    if (len2 == 0.0f) return;
    lc.count = sgl_interp_gather(ctx, a, 0, lc.va);
    sgl_interp_gather(ctx, bv, 0, lc.vb);
    lc.width = (int)floorf(ctx->raster.line_width + 0.5f);
    if (lc.width < 1) lc.width = 1;
    lc.x_major = fabsf(lc.dx) >= fabsf(lc.dy);
    lc.stipple = ctx->raster.line_stipple;
    lc.stipple_counter = stipple_counter;
    lc.local_counter = 0;

    /* Work in (u, v) = (major, minor) coordinates. */
    float ua = lc.x_major ? ax : ay, va = lc.x_major ? ay : ax;
    float ub = lc.x_major ? bx : by, vb = lc.x_major ? by : bx;
    float du = ub - ua, slope = (vb - va) / du;
    int step = du > 0 ? 1 : -1;

    float pa_u = floorf(ua), pa_v = floorf(va), pb_u = floorf(ub), pb_v = floorf(vb);
    bool a_in = in_diamond(ua, va, pa_u, pa_v);
    bool b_in = in_diamond(ub, vb, pb_u, pb_v);
    if (a_in && b_in && pa_u == pb_u && pa_v == pb_v) {
        sgl_fragment_flush(ctx, lc.b);
        return; /* the segment never leaves the diamond it starts in */
    }

    /* Columns whose centre line u = i + 0.5 is crossed, in travel order:
     * centres in [ua, ub) for step > 0, (ub, ua] for step < 0. */
    long first, last;
    if (step > 0) {
        first = (long)ceilf(ua - 0.5f);
        last = (long)ceilf(ub - 0.5f) - 1;
    } else {
        first = (long)floorf(ua - 0.5f);
        last = (long)floorf(ub - 0.5f) + 1;
    }
    /* Bound the walk to the visible region (plus the width) so huge
     * coordinates cost nothing. */
    long lo_vis = (lc.x_major ? lc.bounds.x0 : lc.bounds.y0) - 1;
    long hi_vis = (lc.x_major ? lc.bounds.x1 : lc.bounds.y1) + 1;

    /* A start point inside a diamond whose centre lies behind it. */
    if (a_in) {
        float cu = pa_u + 0.5f;
        bool behind = step > 0 ? cu < ua : cu > ua;
        if (behind) {
            if (lc.x_major)
                emit(&lc, (int)pa_u, (int)pa_v);
            else
                emit(&lc, (int)pa_v, (int)pa_u);
        }
    }
    long count = step > 0 ? last - first + 1 : first - last + 1;
    if (count > 0) {
        long i = first;
        if (step > 0 && i < lo_vis) i = lo_vis;
        if (step < 0 && i > hi_vis) i = hi_vis;
        for (;; i += step) {
            if (step > 0 ? (i > last || i > hi_vis) : (i < last || i < lo_vis)) break;
            float cu = (float)i + 0.5f;
            float v = va + (cu - ua) * slope;
            /* A crossing exactly on the corner between two diamonds belongs
             * to neither open diamond, and the spec leaves the choice open.
             * Measured on llvmpipe: x-major lines of positive slope take
             * the pixel above, of negative slope the one below; y-major
             * lines take the pixel to the left. */
            float pv = (lc.x_major && slope > 0.0f) ? floorf(v) : ceilf(v) - 1.0f;
            if (i == (long)pb_u && pv == pb_v && b_in) continue; /* the segment ends inside: no exit */
            if (lc.x_major)
                emit(&lc, (int)i, (int)pv);
            else
                emit(&lc, (int)pv, (int)i);
        }
    }
    sgl_fragment_flush(ctx, lc.b);
}
