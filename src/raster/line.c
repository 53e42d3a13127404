/* Line segments (GL 2.1 spec 3.4); antialiased ones are smooth_line's.
 * Aliased segments (course notes Part II, "Drawing a line"): the course's
 * DDA and Bresenham algorithms step along the major
 * axis one pixel at a time and pick the minor coordinate nearest the true
 * line; GL's "diamond exit" rule (spec 3.4.1) is that same walk made exact
 * for real-valued end points: a pixel is produced when the segment leaves
 * the diamond |x - xc| + |y - yc| < 1/2 around the pixel centre. For an
 * x-major segment that is the pixel of each column whose centre line the
 * segment crosses inside the diamond, except that a start point lying in a
 * diamond produces that pixel and an end point lying in one does not — so
 * the segments of a strip share no pixel ("last-pixel omission").
 * course/line_bresenham.c has the course's integer algorithm for integer
 * end points; the walk here reduces to it for those (tests/pipeline
 * Lines.BresenhamInAllEightOctants checks it in all eight octants). */
#include "api/impl_limits.h"
#include "geom/clip.h" /* sgl_clip_lerp: one vertex interpolation for the whole pipeline */
#include "raster/coverage.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "raster/interp.h"
#include "raster/multisample.h"
#include "raster/shade.h"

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
    sgl_fs_state *fs;          /* a fragment program's, or NULL (raster/shade.h) */
    sgl_fs_line fs_line;
    sgl_fs_scatter fs_queue;
} line_ctx;

/* The fragments produced so far go on to fragment/. */
static void line_flush(line_ctx *lc)
{
    if (lc->fs) sgl_fs_scatter_end(&lc->fs_queue);
    sgl_fragment_flush(lc->ctx, lc->b);
}

/* (du, dv): offset from a pixel centre on the sub-pixel grid. */
static bool in_diamond(int64_t du, int64_t dv, int64_t half)
{
    return (du < 0 ? -du : du) + (dv < 0 ? -dv : dv) < half;
}

static inline int64_t floor_div(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
static inline int64_t ceil_div(int64_t n, int64_t d) { return n >= 0 ? (n + d - 1) / d : -((-n) / d); }

/* One step along the line: the run of n pixels v0 .. v0+n-1 across it at
 * major coordinate u (n = 1 for a thin line). */
static void emit_run(line_ctx *lc, int64_t u, int64_t v0, int n)
{
    int px = lc->x_major ? (int)u : (int)v0, py = lc->x_major ? (int)v0 : (int)u;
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

    for (int k = 0; k < n; k++) {
        int x = px, y = py;
        if (lc->x_major)
            y = py + k;
        else
            x = px + k;
        if (x < lc->bounds.x0 || x >= lc->bounds.x1 || y < lc->bounds.y0 || y >= lc->bounds.y1) continue;
        if (lc->fs) {
            sgl_fs_scatter_add(&lc->fs_queue, x, y, sgl_clampf(z, 0.0f, 1.0f), 1.0f);
            continue;
        }
        sgl_frag_batch *b = lc->b;
        int i = b->n++;
        b->x[i] = x;
        b->y[i] = y;
        b->z[i] = sgl_clampf(z, 0.0f, 1.0f);
        sgl_interp_store(vals, lc->count, p->flat, 0, b, i);
        /* Texture coordinates change only along the line. */
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS && SGL_INTERP_TEX0 + 4 * u < lc->count; u++)
            for (int c = 0; c < 4; c++) {
                int k = SGL_INTERP_TEX0 + 4 * u + c;
                float d = (lc->vb[k] - lc->va[k]) / (lc->x_major ? lc->dx : lc->dy);
                b->tex_deriv[u][i][lc->x_major ? c : 4 + c] = d;
            }
        if (b->n == SGL_FRAG_MAX) sgl_fragment_flush(lc->ctx, b);
    }
}

static void emit_uv(line_ctx *lc, int64_t u, int64_t v) { emit_run(lc, u, v, 1); }

/* Wide lines (width > 1) cover what llvmpipe covers: its wide-line stage
 * draws the segment as a parallelogram extended by width/2 along the minor
 * axis, filled with the polygon fill convention. That is the spec's shape
 * for aliased wide lines (3.4.2.1: a run of w fragments across the line in
 * each column), with the columns taken between the end points instead of by
 * the diamond rule and the width not rounded. */
static void wide_line(line_ctx *lc, float ua, float va, float ub, float vb, float width)
{
    float du = ub - ua, slope = (vb - va) / du, hw = width * 0.5f;
    float umin = du > 0 ? ua : ub, umax = du > 0 ? ub : ua;
    /* columns whose centre is in [umin, umax), walked from a towards b */
    int64_t first = (int64_t)ceilf(umin - 0.5f), last = (int64_t)ceilf(umax - 0.5f) - 1;
    int64_t lo_vis = (lc->x_major ? lc->bounds.x0 : lc->bounds.y0) - 1;
    int64_t hi_vis = (lc->x_major ? lc->bounds.x1 : lc->bounds.y1);
    first = SGL_MAX(first, lo_vis);
    last = SGL_MIN(last, hi_vis);
    if (first > last) return;
    int64_t n = last - first + 1;
    for (int64_t k = 0; k < n; k++) {
        int64_t i = du > 0 ? first + k : last - k;
        float vc = va + ((float)i + 0.5f - ua) * slope;
        /* rows whose centre is in [vc - hw, vc + hw) */
        int64_t r0 = (int64_t)ceilf(vc - hw - 0.5f), r1 = (int64_t)ceilf(vc + hw - 0.5f);
        if (r1 > r0) emit_run(lc, i, r0, (int)SGL_MIN(r1 - r0, 1024));
    }
}

static void line_walk(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter, bool stipple);

/* A stippled thin line as llvmpipe draws it: cut into pieces one pixel long
 * along the major axis, each run of pieces whose pattern bit is set drawn as
 * a line of its own (with the diamond rule at its cut ends). For lines drawn
 * left to right this is the same as stippling each fragment; in the other
 * direction the cut points decide (tests/ref lines_stipple). */
static void stippled_line(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter)
{
    const sgl_vertex *a = p->v[0], *b = p->v[1];
    float len = fmaxf(fabsf(b->win[0] - a->win[0]), fabsf(b->win[1] - a->win[1]));
    if (!(len > 0.0f) || len > 1e6f) return;
    unsigned local = 0, *counter = stipple_counter ? stipple_counter : &local;
    const sgl_raster_state *rs = &ctx->raster;
    int pieces = (int)ceilf(len);
    for (int i = 0; i < pieces;) {
        unsigned bit = ((*counter + (unsigned)i) / (unsigned)rs->line_stipple_factor) & 15u;
        if (!((rs->line_stipple_pattern >> bit) & 1u)) {
            i++;
            continue;
        }
        int j = i + 1;
        while (j < pieces && ((rs->line_stipple_pattern >> (((*counter + (unsigned)j) / (unsigned)rs->line_stipple_factor) & 15u)) & 1u))
            j++;
        sgl_vertex va, vb;
        sgl_clip_lerp(ctx, &va, a, b, (float)i / len);
        sgl_clip_lerp(ctx, &vb, a, b, SGL_MIN((float)j / len, 1.0f));
        sgl_raster_prim piece = *p;
        piece.v[0] = &va;
        piece.v[1] = &vb;
        line_walk(ctx, &piece, NULL, false);
        i = j;
    }
    *counter += (unsigned)pieces;
}

/* Antialiased line segments (spec 3.4.2): the rectangle of the line's
 * width centred on the segment, two edges parallel to it at half the width
 * on either side and two through the end points perpendicular to it. A
 * fragment for every pixel square the rectangle intersects, its coverage
 * the area of the intersection; its data from eq. 3.6's t of the pixel
 * centre, clamped to the segment. The width is not rounded. Stippling
 * (3.4.2) keeps the fragments whose position along the major axis, counted
 * in pixels from the strip's stipple counter as the aliased line counts
 * its fragments, falls on a set pattern bit. */
static void smooth_line(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter, float width)
{
    const sgl_vertex *a = p->v[0], *bv = p->v[1];
    const double ax = a->win[0], ay = a->win[1], bx = bv->win[0], by = bv->win[1];
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    if (!(len2 > 0.0) || fabs(ax) > 1e8 || fabs(ay) > 1e8 || fabs(bx) > 1e8 || fabs(by) > 1e8) return;
    const double len = sqrt(len2), hw = 0.5 * (double)width;
    const double nx = -dy / len * hw, ny = dx / len * hw; /* half-width normal */
    const double rx[4] = {ax + nx, bx + nx, bx - nx, ax - nx}, ry[4] = {ay + ny, by + ny, by - ny, ay - ny};
    const double major = fmax(fabs(dx), fabs(dy));

    const sgl_raster_state *rs = &ctx->raster;
    unsigned local = 0, *counter = stipple_counter ? stipple_counter : &local;
    const unsigned start = *counter;
    *counter += (unsigned)ceil(major);

    float va[SGL_INTERP_COUNT], vb[SGL_INTERP_COUNT];
    const sgl_frag_needs needs = sgl_fragment_needs(ctx);
    const int count = sgl_interp_gather(&needs, a, 0, va);
    sgl_interp_gather(&needs, bv, 0, vb);
    const float wa = a->win[3], wb = bv->win[3];
    sgl_frag_batch *b = sgl_raster_batch_start(ctx, p->front_facing, false, true);
    sgl_fs_state *fs = sgl_fs_begin(ctx);
    sgl_fs_line fs_line;
    sgl_fs_scatter fs_queue;
    if (fs) {
        sgl_fs_line_setup(fs, p, true, &fs_line);
        sgl_fs_scatter_begin(&fs_queue, ctx, fs, sgl_fs_line_eval, &fs_line, p->front_facing, true);
    }

    double ymin = fmin(fmin(ry[0], ry[1]), fmin(ry[2], ry[3])), ymax = fmax(fmax(ry[0], ry[1]), fmax(ry[2], ry[3]));
    long row0 = SGL_MAX((long)floor(ymin), (long)p->bounds.y0);
    long row1 = SGL_MIN((long)ceil(ymax), (long)p->bounds.y1); /* exclusive */
    for (long py = row0; py < row1; py++) {
        double xmin = INFINITY, xmax = -INFINITY;
        sgl_coverage_row_extent(rx, ry, 4, (double)py, &xmin, &xmax);
        if (!(xmax > xmin)) continue;
        long col0 = SGL_MAX((long)floor(xmin), (long)p->bounds.x0);
        long col1 = SGL_MIN((long)ceil(xmax), (long)p->bounds.x1);
        for (long px = col0; px < col1; px++) {
            double gx, gy;
            double cov = sgl_coverage_convex(rx, ry, 4, (double)px, (double)py, (double)px + 1.0, (double)py + 1.0, &gx, &gy);
            if (!(cov > 0.0)) continue;
            /* Eq. 3.6 at the pixel centre. */
            double t = (((double)px + 0.5 - ax) * dx + ((double)py + 0.5 - ay) * dy) / len2;
            t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
            if (rs->line_stipple) {
                unsigned s = start + (unsigned)floor(t * major);
                unsigned bit = (s / (unsigned)rs->line_stipple_factor) & 15u;
                if (!((rs->line_stipple_pattern >> bit) & 1u)) continue;
            }
            float tf = (float)t, tp = tf;
            if (fs) {
                const float z = sgl_clampf((1.0f - tf) * a->win[2] + tf * bv->win[2] + p->z_offset, 0.0f, 1.0f);
                sgl_fs_scatter_add(&fs_queue, (int)px, (int)py, z, (float)SGL_MIN(cov, 1.0));
                continue;
            }
            if (wa != wb) { /* perspective-correct weight (eq. 3.5) */
                float denom = (1.0f - tf) * wa + tf * wb;
                tp = denom != 0.0f ? tf * wb / denom : tf;
            }
            float vals[SGL_INTERP_COUNT];
            for (int c = 0; c < count; c++) vals[c] = va[c] + (vb[c] - va[c]) * tp;
            int i = b->n++;
            b->x[i] = (int)px;
            b->y[i] = (int)py;
            b->z[i] = sgl_clampf((1.0f - tf) * a->win[2] + tf * bv->win[2] + p->z_offset, 0.0f, 1.0f);
            b->coverage[i] = (float)SGL_MIN(cov, 1.0);
            sgl_interp_store(vals, count, p->flat, 0, b, i);
            /* Texture coordinates change along the line only: d/dx and
             * d/dy of t are dx/len^2 and dy/len^2. */
            for (int u = 0; u < SGL_MAX_TEXTURE_UNITS && SGL_INTERP_TEX0 + 4 * u < count; u++)
                for (int c = 0; c < 4; c++) {
                    float d = vb[SGL_INTERP_TEX0 + 4 * u + c] - va[SGL_INTERP_TEX0 + 4 * u + c];
                    b->tex_deriv[u][i][c] = d * (float)(dx / len2);
                    b->tex_deriv[u][i][4 + c] = d * (float)(dy / len2);
                }
            if (b->n == SGL_FRAG_MAX) sgl_fragment_flush(ctx, b);
        }
    }
    if (fs) sgl_fs_scatter_end(&fs_queue);
    sgl_fragment_flush(ctx, b);
}

void sgl_raster_line(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter)
{
    if (ctx->export_rec) sgl_export_line(ctx, p); /* SOFTGL_EXPORT (export/export.h) */
    if (ctx->hsr) sgl_hsr_flush(ctx); /* the polygons before it are drawn before it (raster/hsr.h) */
    if (sgl_multisampling(ctx) && !ctx->program.executable) { /* programs: not multisampled yet */
        /* 3.4.4: line smoothing and stipple are not applied here. */
        float w = ctx->raster.line_smooth ? sgl_clampf(ctx->raster.line_width, SGL_SMOOTH_LINE_WIDTH_MIN,
                                                       SGL_SMOOTH_LINE_WIDTH_MAX)
                                          : sgl_clampf(ctx->raster.line_width, SGL_LINE_WIDTH_MIN, SGL_LINE_WIDTH_MAX);
        sgl_raster_ms_line(ctx, p, w);
        return;
    }
    if (ctx->raster.line_smooth) {
        const sgl_vertex *a = p->v[0], *b = p->v[1];
        if (!isfinite(a->win[0]) || !isfinite(a->win[1]) || !isfinite(b->win[0]) || !isfinite(b->win[1])) return;
        smooth_line(ctx, p, stipple_counter,
                    sgl_clampf(ctx->raster.line_width, SGL_SMOOTH_LINE_WIDTH_MIN, SGL_SMOOTH_LINE_WIDTH_MAX));
        return;
    }
    float width = sgl_clampf(ctx->raster.line_width, SGL_LINE_WIDTH_MIN, SGL_LINE_WIDTH_MAX);
    if (ctx->raster.line_stipple && !(width > 1.0f))
        stippled_line(ctx, p, stipple_counter);
    else
        line_walk(ctx, p, stipple_counter, ctx->raster.line_stipple);
}

static void line_walk(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter, bool stipple)
{
    const sgl_vertex *a = p->v[0], *bv = p->v[1];
    float ax = a->win[0], ay = a->win[1], bx = bv->win[0], by = bv->win[1];
    if (!isfinite(ax) || !isfinite(ay) || !isfinite(bx) || !isfinite(by)) return;
    line_ctx lc;
    lc.ctx = ctx;
    lc.b = sgl_raster_batch_start(ctx, p->front_facing, false, false);
    lc.bounds = p->bounds;
    lc.p = p;
    lc.ax = ax;
    lc.ay = ay;
    lc.dx = bx - ax;
    lc.dy = by - ay;
    float len2 = lc.dx * lc.dx + lc.dy * lc.dy;
    if (len2 == 0.0f) return;
    const sgl_frag_needs needs = sgl_fragment_needs(ctx);
    lc.count = sgl_interp_gather(&needs, a, 0, lc.va);
    sgl_interp_gather(&needs, bv, 0, lc.vb);
    /* The width is rounded to an integer (spec 3.4.2.1) within the range
     * glGet(GL_ALIASED_LINE_WIDTH_RANGE) reports. */
    float width = sgl_clampf(ctx->raster.line_width, SGL_LINE_WIDTH_MIN, SGL_LINE_WIDTH_MAX);
    lc.width = (int)floorf(width + 0.5f);
    if (lc.width < 1) lc.width = 1;
    lc.x_major = fabsf(lc.dx) >= fabsf(lc.dy);
    lc.stipple = stipple;
    lc.stipple_counter = stipple_counter;
    lc.local_counter = 0;
    lc.fs = sgl_fs_begin(ctx);
    if (lc.fs) {
        sgl_fs_line_setup(lc.fs, p, false, &lc.fs_line);
        sgl_fs_scatter_begin(&lc.fs_queue, ctx, lc.fs, sgl_fs_line_eval, &lc.fs_line, p->front_facing, false);
    }

    /* Work in (u, v) = (major, minor) coordinates on the sub-pixel grid
     * (S units per pixel); pixel i's centre line is u = i*S + S/2. */
    const int64_t S = SGL_SUBPIXEL_ONE, H = SGL_SUBPIXEL_ONE / 2;
    float fua = lc.x_major ? ax : ay, fva = lc.x_major ? ay : ax;
    float fub = lc.x_major ? bx : by, fvb = lc.x_major ? by : bx;
    if (fabsf(fua) > 1e8f || fabsf(fva) > 1e8f || fabsf(fub) > 1e8f || fabsf(fvb) > 1e8f) {
        line_flush(&lc);
        return; /* beyond any window; clipping keeps real lines far inside this */
    }
    if (width > 1.0f) { /* llvmpipe's threshold for its wide-line path */
        wide_line(&lc, fua, fva, fub, fvb, width);
        line_flush(&lc);
        return;
    }
    int64_t Ua = llrintf(fua * (float)S), Va = llrintf(fva * (float)S);
    int64_t Ub = llrintf(fub * (float)S), Vb = llrintf(fvb * (float)S);
    int64_t du = Ub - Ua, dv = Vb - Va;
    if (du == 0) {
        line_flush(&lc);
        return;
    }
    int step = du > 0 ? 1 : -1;

    int64_t pa_u = floor_div(Ua, S), pa_v = floor_div(Va, S), pb_u = floor_div(Ub, S), pb_v = floor_div(Vb, S);
    bool a_in = in_diamond(Ua - (pa_u * S + H), Va - (pa_v * S + H), H);
    bool b_in = in_diamond(Ub - (pb_u * S + H), Vb - (pb_v * S + H), H);
    if (a_in && b_in && pa_u == pb_u && pa_v == pb_v) {
        line_flush(&lc);
        return; /* the segment never leaves the diamond it starts in */
    }

    /* A start point inside a diamond whose centre lies behind it. */
    if (a_in) {
        int64_t cu = pa_u * S + H;
        if (step > 0 ? cu < Ua : cu > Ua) emit_uv(&lc, pa_u, pa_v);
    }

    /* Columns whose centre line is crossed, in travel order: centres in
     * [Ua, Ub) going right, (Ub, Ua] going left. */
    int64_t first, last;
    if (step > 0) {
        first = ceil_div(Ua - H, S);
        last = ceil_div(Ub - H, S) - 1;
    } else {
        first = floor_div(Ua - H, S);
        last = floor_div(Ub - H, S) + 1;
    }
    /* Only the visible columns are walked, so huge lines cost nothing. */
    int64_t vis_lo = (lc.x_major ? lc.bounds.x0 : lc.bounds.y0) - 1;
    int64_t vis_hi = (lc.x_major ? lc.bounds.x1 : lc.bounds.y1);
    if (step > 0) {
        first = SGL_MAX(first, vis_lo);
        last = SGL_MIN(last, vis_hi);
    } else {
        first = SGL_MIN(first, vis_hi);
        last = SGL_MAX(last, vis_lo);
    }
    if (step > 0 ? first > last : first < last) {
        line_flush(&lc);
        return;
    }

    /* Bresenham's decision variable, generalised to sub-pixel end points
     * (course notes, "Drawing a line"): the crossing of column i is
     * v = num / (S * den); q is its pixel row and r the remainder, and each
     * column step adds the constant inc to r — when r leaves [0, S*den) the
     * row moves by one, exactly the course's d_i >= 0 test. */
    int64_t den = du, num = Va * du + ((first * S + H) - Ua) * dv, inc = (int64_t)step * S * dv;
    if (den < 0) {
        den = -den;
        num = -num;
        inc = -inc;
    }
    const int64_t M = S * den;
    int64_t q = floor_div(num, M), r = num - q * M;
    /* A crossing exactly on the corner between two diamonds belongs to
     * neither open diamond, and the spec leaves the choice open. As in the
     * course's algorithm (d_i >= 0 steps towards the line's direction) and
     * as measured on llvmpipe, an x-major line takes the pixel on the side
     * it is heading to (above for a rising line, below for a falling one);
     * a y-major line takes the pixel to its left. */
    bool tie_low = !(lc.x_major && (dv > 0) == (du > 0));
    for (int64_t i = first;; i += step) {
        int64_t pv = (r == 0 && tie_low) ? q - 1 : q;
        if (!(i == pb_u && pv == pb_v && b_in)) /* the segment ends inside: no exit */
            emit_uv(&lc, i, pv);
        if (i == last) break;
        r += inc;
        while (r >= M) {
            r -= M;
            q++;
        }
        while (r < 0) {
            r += M;
            q--;
        }
    }
    line_flush(&lc);
}
