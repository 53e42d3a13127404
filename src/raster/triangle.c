/* Triangle scan conversion: the course's scan-line polygon fill (Part II,
 * "Filling polygons") done exactly in fixed point.
 *
 * Vertices are snapped to a grid of 1/256 pixel (8 sub-pixel bits). For each
 * pixel row, the sample point is the pixel centre (x+0.5, y+0.5) (spec
 * 3.5.1: fragments are produced for pixel centres inside the polygon); each
 * edge's intersection with the row is found by exact integer division, and
 * the pixels between the left and right intersections are filled — steps
 * 1–3 of the course's algorithm, with questions (a)–(d) answered by the fill
 * convention:
 *
 *   A centre lying exactly on an edge belongs to the polygon only if the
 *   polygon lies to the right of the edge (a left edge) or above it (a
 *   bottom horizontal edge).
 *
 * In edge-function terms, with the triangle oriented counter-clockwise in
 * window coordinates (y up), a left edge runs downwards (dy < 0) and a
 * bottom edge runs left to right (dy == 0, dx > 0): ties are inside for
 * those edges and outside for right and top edges. This also gives the
 * course's vertex rule: a y_min vertex is included, a y_max vertex is not,
 * bottom horizontal edges are drawn and top ones omitted. Two triangles
 * sharing an edge see it with opposite directions, so a centre on it is
 * inside exactly one of them: never filled twice, never missed.
 *
 * Mesa's llvmpipe (the reference) renders OSMesa buffers upside down
 * (gallium's y points down) and applies its rule there; the resulting rule in
 * GL window coordinates was measured against it (tests/ref) and is the one
 * above. */
#include "raster/interp.h"
#include "raster/bins.h"
#include "export/export.h"
#include "raster/bin_shade.h"
#include "raster/hsr.h"
#include "raster/multisample.h"
#include "raster/shade.h"

#include <math.h>
#include <string.h>

int64_t sgl_raster_snap(float window_coord)
{
    /* Sample positions are pixel centres: subtract the half pixel first so
     * centres fall on integer multiples of SGL_SUBPIXEL_ONE. */
    return (int64_t)llrintf((window_coord - 0.5f) * (float)SGL_SUBPIXEL_ONE);
}

int64_t sgl_raster_snapped_area2(const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *c)
{
    int64_t ax = sgl_raster_snap(a->win[0]), ay = sgl_raster_snap(a->win[1]);
    int64_t bx = sgl_raster_snap(b->win[0]), by = sgl_raster_snap(b->win[1]);
    int64_t cx = sgl_raster_snap(c->win[0]), cy = sgl_raster_snap(c->win[1]);
    return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
}

/* floor(n / d) and ceil(n / d) for d > 0 */
static inline int64_t floor_div(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
static inline int64_t ceil_div(int64_t n, int64_t d) { return n >= 0 ? (n + d - 1) / d : -((-n) / d); }

typedef struct edge {
    int64_t x0, y0, dx, dy;
    int64_t bias;               /* 0: a centre on the edge is inside; 1: outside */
} edge;

static void edge_setup(edge *e, int64_t x0, int64_t y0, int64_t x1, int64_t y1)
{
    e->x0 = x0;
    e->y0 = y0;
    e->dx = x1 - x0;
    e->dy = y1 - y0;
    bool left = e->dy < 0, bottom = e->dy == 0 && e->dx > 0;
    e->bias = (left || bottom) ? 0 : 1;
}

/* Narrow [*lo, *hi] to the pixels of row py inside edge e. */
static void edge_row_span(const edge *e, int64_t py, int64_t *lo, int64_t *hi)
{
    /* E(px) = dx*(py*S - y0) - dy*(px*S - x0) >= bias */
    const int64_t S = SGL_SUBPIXEL_ONE;
    int64_t c = e->dx * (py * S - e->y0) + e->dy * e->x0 - e->bias;
    if (e->dy > 0) {
        int64_t m = floor_div(c, e->dy * S);
        if (m < *hi) *hi = m;
    } else if (e->dy < 0) {
        int64_t m = ceil_div(-c, -e->dy * S);
        if (m > *lo) *lo = m;
    } else if (c < 0) {
        *lo = 1;
        *hi = 0;
    }
}

/* The attribute planes of the triangle (spec 3.5.1, eq. 3.6). */
static void setup_interp(const sgl_raster_prim *p, const sgl_frag_needs *needs, int64_t area2, sgl_interp *ip)
{
    const sgl_vertex *v0 = p->v[0], *v1 = p->v[1], *v2 = p->v[2];
    /* Attribute planes, in pixel-centre coordinates (x+0.5 of a pixel is
     * its centre; fragments are evaluated at px + 0.5). */
    float va[3][SGL_INTERP_COUNT];
    ip->count = sgl_interp_gather(needs, v0, p->color_index, va[0]);
    sgl_interp_gather(needs, v1, p->color_index, va[1]);
    sgl_interp_gather(needs, v2, p->color_index, va[2]);
    sgl_plane_frame fr;
    sgl_plane_frame_init(&fr, v0, v1, v2, area2);
    float w[3] = {v0->win[3], v1->win[3], v2->win[3]};
    ip->perspective = !(w[0] == w[1] && w[1] == w[2]);
    ip->flat = p->flat != NULL;
    if (ip->flat) {
        for (int k = 0; k < 4; k++) {
            ip->flat_color[k] = p->flat->color[p->color_index][k];
            ip->flat_spec[k] = p->flat->spec[p->color_index][k];
        }
    }
    for (int k = 0; k < ip->count; k++) {
        float f0 = va[0][k], f1 = va[1][k], f2 = va[2][k];
        if (ip->perspective) {
            f0 *= w[0];
            f1 *= w[1];
            f2 *= w[2];
        }
        sgl_plane_setup(&fr, f0, f1, f2, &ip->a0[k], &ip->dadx[k], &ip->dady[k]);
    }
    sgl_plane_setup(&fr, w[0], w[1], w[2], &ip->w0, &ip->dwdx, &ip->dwdy);
    sgl_plane_setup(&fr, v0->win[2] + p->z_offset, v1->win[2] + p->z_offset, v2->win[2] + p->z_offset, &ip->z0,
                    &ip->dzdx, &ip->dzdy);
}

/* Fragments to fragment/, through the hidden-surface filter while a
 * sorted batch is drawn (raster/hsr.h). */
static void emit(sgl_context *ctx, sgl_frag_batch *b)
{
    if (sgl_hsr_filtering(ctx)) sgl_hsr_filter(ctx, b);
    sgl_fragment_flush(ctx, b);
}

/* With a fragment program: the covered pixels of each 8x8 block of the
 * bounding rectangle [col0, col1] x [row0, row1], by the same edge rows
 * as fixed function's spans (raster/shade.h). */
static void shade_blocks(sgl_context *ctx, sgl_fs_state *fs, const sgl_raster_prim *p, const edge e[3],
                         int64_t area2, int64_t row0, int64_t row1, int64_t col0, int64_t col1)
{
    sgl_fs_triangle t;
    sgl_fs_triangle_setup(fs, p, area2, &t);
    for (int64_t by = row0 - (row0 & 7); by <= row1; by += 8) {
        int64_t lo[8], hi[8], xmin = col1 + 1, xmax = col0 - 1;
        for (int r = 0; r < 8; r++) {
            int64_t py = by + r;
            lo[r] = col0;
            hi[r] = py >= row0 && py <= row1 ? col1 : col0 - 1;
            for (int i = 0; i < 3 && lo[r] <= hi[r]; i++) edge_row_span(&e[i], py, &lo[r], &hi[r]);
            if (lo[r] > hi[r]) continue;
            xmin = SGL_MIN(xmin, lo[r]);
            xmax = SGL_MAX(xmax, hi[r]);
        }
        for (int64_t bx = xmin - (xmin & 7); bx <= xmax; bx += 8) {
            uint64_t covered = 0;
            for (int r = 0; r < 8; r++)
                for (int64_t px = SGL_MAX(lo[r], bx); px <= SGL_MIN(hi[r], bx + 7); px++)
                    covered |= 1ull << sgl_ir_lane((int)(px - bx), r);
            if (covered) sgl_fs_triangle_block(ctx, fs, &t, (int)bx, (int)by, covered);
        }
    }
    sgl_fs_triangle_end(ctx, fs, &t);
}

/* The tile kernels' edge functions: e_i(px, py) = dx*(py*S - y0) - dy*(px*S - x0) - bias. */
static void bin_edges(const edge e[3], int64_t a[3], int64_t b[3], int64_t c[3])
{
    for (int i = 0; i < 3; i++) {
        a[i] = -e[i].dy * SGL_SUBPIXEL_ONE;
        b[i] = e[i].dx * SGL_SUBPIXEL_ONE;
        c[i] = e[i].dy * e[i].x0 - e[i].dx * e[i].y0 - e[i].bias;
    }
}

/* With a fragment program: the triangle binned for the tile kernels
 * (raster/bin_shade.h) when the state allows; false when it must be
 * shaded here. */
static bool bin_shaded(sgl_context *ctx, sgl_fs_state *fs, const sgl_raster_prim *p, const edge e[3], int64_t area2,
                       int64_t row0, int64_t row1, int64_t col0, int64_t col1)
{
    const sgl_frag_needs none = {false, false, 0}; /* the program replaces texturing, colour sum, fog */
    sgl_bin_target target;
    if (sgl_hsr_filtering(ctx) || !sgl_fragment_binnable(ctx, &none) || !sgl_bin_shade_supported(ctx) ||
        !sgl_bins_target(ctx, &none, &target))
        return false;
    sgl_fs_triangle ft;
    sgl_fs_triangle_setup(fs, p, area2, &ft);
    const int n = sgl_fs_varyings_of(fs)->count;
    float *planes;
    sgl_bin_shaded *t =
        sgl_bins_add_shaded(ctx, &target, fs, (int)col0, (int)row0, (int)col1, (int)row1, 3 * n, &planes);
    if (!t) return false;
    bin_edges(e, t->a, t->b, t->c);
    t->front_facing = p->front_facing;
    sgl_fs_triangle_planes(&ft, &t->planes);
    t->planes.a0 = t->planes.dadx = t->planes.dady = NULL; /* in the pool */
    if (n > 0) { /* a program without inputs gets no pool space (planes NULL) */
        memcpy(planes, ft.a0, sizeof(float) * (size_t)n);
        memcpy(planes + n, ft.dadx, sizeof(float) * (size_t)n);
        memcpy(planes + 2 * n, ft.dady, sizeof(float) * (size_t)n);
    }
    return true;
}

void sgl_raster_triangle(sgl_context *ctx, const sgl_raster_prim *p)
{
    if (ctx->export_rec) sgl_export_triangle(ctx, p); /* SOFTGL_EXPORT (export/export.h) */
    sgl_fs_state *fs = sgl_fs_begin(ctx);
    /* Depth sort and scan-line take the triangle into their batch; an
     * antialiased polygon is not sorted (its coverage is only seen through
     * blending, which raster/hsr.h leaves to the z-buffer): the polygons
     * held before it are drawn first. A fragment program's triangles are
     * not sorted (raster/shade.h). With multisampling, polygon smoothing
     * is ignored (3.5.6); fragment programs are not multisampled yet. */
    const bool multisample = !fs && sgl_multisampling(ctx);
    if (fs || (ctx->raster.polygon_smooth && !multisample)) {
        if (ctx->hsr && !sgl_hsr_filtering(ctx)) sgl_hsr_flush(ctx);
    } else if (sgl_hsr_active(ctx) && sgl_hsr_collect(ctx, p)) {
        return;
    }
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; i++) {
        X[i] = sgl_raster_snap(p->v[i]->win[0]);
        Y[i] = sgl_raster_snap(p->v[i]->win[1]);
    }
    int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return; /* no interior: no fragments (spec 3.5.1) */
    /* What the fragment stage needs, asked once per triangle. */
    const sgl_frag_needs needs = sgl_fragment_needs(ctx);
    sgl_interp ip;
    if (multisample) {
        setup_interp(p, &needs, area2, &ip);
        sgl_raster_ms_triangle(ctx, p, &ip, X, Y, area2);
        return;
    }
    if (ctx->raster.polygon_smooth) {
        /* antialiased: raster/smooth_polygon.c */
        setup_interp(p, &needs, area2, &ip);
        sgl_raster_smooth_piece(ctx, p, &ip);
        return;
    }

    /* Edges of the counter-clockwise ordering. */
    int order[3] = {0, 1, 2};
    if (area2 < 0) {
        order[1] = 2;
        order[2] = 1;
    }
    edge e[3];
    for (int i = 0; i < 3; i++) {
        int a = order[i], b = order[(i + 1) % 3];
        edge_setup(&e[i], X[a], Y[a], X[b], Y[b]);
    }

    sgl_rect r = p->bounds;
    int64_t ymin = SGL_MIN(Y[0], SGL_MIN(Y[1], Y[2])), ymax = SGL_MAX(Y[0], SGL_MAX(Y[1], Y[2]));
    int64_t xmin = SGL_MIN(X[0], SGL_MIN(X[1], X[2])), xmax = SGL_MAX(X[0], SGL_MAX(X[1], X[2]));
    int64_t row0 = SGL_MAX(ceil_div(ymin, SGL_SUBPIXEL_ONE), (int64_t)r.y0);
    int64_t row1 = SGL_MIN(floor_div(ymax, SGL_SUBPIXEL_ONE), (int64_t)r.y1 - 1);
    int64_t col0 = SGL_MAX(ceil_div(xmin, SGL_SUBPIXEL_ONE), (int64_t)r.x0);
    int64_t col1 = SGL_MIN(floor_div(xmax, SGL_SUBPIXEL_ONE), (int64_t)r.x1 - 1);
    if (row0 > row1 || col0 > col1) return;
    if (fs) {
        if (bin_shaded(ctx, fs, p, e, area2, row0, row1, col0, col1)) return;
        shade_blocks(ctx, fs, p, e, area2, row0, row1, col0, col1);
        return;
    }

    setup_interp(p, &needs, area2, &ip);

    sgl_bin_target target;
    if (!sgl_hsr_filtering(ctx) && sgl_fragment_binnable(ctx, &needs) && sgl_bins_target(ctx, &needs, &target)) {
        /* Deferred to the tile kernels. */
        sgl_bin_tri *t = sgl_bins_add_triangle(ctx, &target, (int)col0, (int)row0, (int)col1, (int)row1);
        if (t) {
            bin_edges(e, t->a, t->b, t->c);
            t->perspective = ip.perspective;
            t->flat = ip.flat;
            t->z0 = ip.z0;
            t->dzdx = ip.dzdx;
            t->dzdy = ip.dzdy;
            t->w0 = ip.w0;
            t->dwdx = ip.dwdx;
            t->dwdy = ip.dwdy;
            for (int k = 0; k < 4; k++) {
                t->c0[k] = ip.a0[SGL_INTERP_COLOR + k];
                t->dcdx[k] = ip.dadx[SGL_INTERP_COLOR + k];
                t->dcdy[k] = ip.dady[SGL_INTERP_COLOR + k];
                t->flat_color[k] = ip.flat ? ip.flat_color[k] : 0.0f;
            }
            for (int k = 0; k < 3; k++) {
                const int slot = SGL_INTERP_TEX0_STQ(k);
                t->t0[k] = target.textured ? ip.a0[slot] : 0.0f;
                t->dtdx[k] = target.textured ? ip.dadx[slot] : 0.0f;
                t->dtdy[k] = target.textured ? ip.dady[slot] : 0.0f;
            }
            return;
        }
        /* Out of memory for the bins: drawn at once below. */
    }

    sgl_frag_batch *b = sgl_raster_batch_start(ctx, p->front_facing, true, false);
    for (int64_t py = row0; py <= row1; py++) {
        int64_t lo = col0, hi = col1;
        for (int i = 0; i < 3 && lo <= hi; i++) edge_row_span(&e[i], py, &lo, &hi);
        for (int64_t px = lo; px <= hi;) {
            int room = SGL_FRAG_MAX - b->n;
            int n = (int)SGL_MIN((int64_t)room, hi - px + 1);
            sgl_interp_span(&ip, (int)px, (int)py, n, b);
            px += n;
            if (b->n == SGL_FRAG_MAX) emit(ctx, b);
        }
    }
    emit(ctx, b);
}
