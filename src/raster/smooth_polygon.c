/* Polygon antialiasing (GL 2.1 spec 3.5.3): a fragment wherever the
 * polygon's interior meets the pixel square, whatever the point-sampling
 * rule of 3.5.1 says, its coverage the area of the intersection. Its data
 * are the mean of each datum over the intersection (the integral divided by
 * the area).
 *
 * A polygon reaches raster/ as the triangles of its decomposition (a quad
 * as two, a GL_POLYGON as a fan, each clipped on its own): the pieces. The
 * coverage is of the polygon, not of each piece, or every diagonal would
 * show as a seam under blending; so between sgl_raster_polygon_begin and
 * _end the pieces are collected and each pixel gets one fragment: the sum of
 * the pieces' areas in it, and data weighted by those areas. A piece's data
 * are affine in window coordinates (without perspective), so their mean over
 * its part of the square is their value at that part's centroid: that is
 * where each piece is evaluated (with perspective, where they are not
 * affine, this is the usual close approximation). A square inside one piece
 * has its centre as centroid, as 3.5.3 allows. The tile kernels never see
 * these fragments. */
#include "raster/coverage.h"
#include "raster/interp.h"
#include "raster/shade.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct piece {
    double x[3], y[3];
    double x0, y0, x1, y1;      /* bounding box */
    sgl_interp ip;
    sgl_fs_triangle *fs;        /* with a fragment program: its inputs' planes (malloc'd), else NULL */
} piece;

struct sgl_smooth_polygon {
    bool open;                  /* between begin and end */
    int n, cap;
    piece *p;
    struct row_piece *rows;     /* cap entries: draw_pieces' per-row list */
    bool front_facing;
    sgl_rect bounds;
    sgl_frag_batch scratch;     /* one piece's data at one point */
};

static struct sgl_smooth_polygon *state(sgl_context *ctx)
{
    if (!ctx->smooth_polygon) ctx->smooth_polygon = calloc(1, sizeof(struct sgl_smooth_polygon));
    return ctx->smooth_polygon;
}

void sgl_raster_smooth_polygon_free(sgl_context *ctx)
{
    if (!ctx->smooth_polygon) return;
    for (int j = 0; j < ctx->smooth_polygon->n; j++) free(ctx->smooth_polygon->p[j].fs);
    free(ctx->smooth_polygon->p);
    free(ctx->smooth_polygon->rows);
    free(ctx->smooth_polygon);
    ctx->smooth_polygon = NULL;
}

/* The pieces that meet one row of pixels, with their x extent in it. */
typedef struct row_piece {
    const piece *q;
    double lo, hi;
} row_piece;

/* Weighted sums of a fragment's data over the pieces that meet its square. */
typedef struct data_sum {
    float z, fog, col[4], spec[4], tex[SGL_FRAG_TEX_UNITS][4];
    double best;                /* area of the largest part: its derivatives are kept */
} data_sum;

static void add_piece(data_sum *d, sgl_frag_batch *scratch, const piece *q, double a, double gx, double gy,
                      sgl_frag_batch *b, int i)
{
    sgl_interp_fragment(&q->ip, (float)gx, (float)gy, scratch, 0);
    float w = (float)a;
    d->z += w * scratch->z[0];
    d->fog += w * scratch->fog[0];
    for (int c = 0; c < 4; c++) {
        d->col[c] += w * scratch->color[0][c];
        d->spec[c] += w * scratch->spec[0][c];
        for (int u = 0; u < SGL_FRAG_TEX_UNITS; u++) d->tex[u][c] += w * scratch->tex[u][0][c];
    }
    if (a > d->best) { /* level-of-detail derivatives: the largest part's */
        d->best = a;
        for (int u = 0; u < SGL_FRAG_TEX_UNITS; u++)
            memcpy(b->tex_deriv[u][i], scratch->tex_deriv[u][0], sizeof(b->tex_deriv[u][i]));
    }
}

/* The fragment of pixel (px, py) from the row's pieces rp[0..n-1], into
 * slot i of b; false when they cover nothing of it. scratch may be NULL
 * when n == 1. A square only one piece meets (almost all of them) takes
 * that piece's data as they are. *largest: the piece with the largest
 * part of the square, (*gx, *gy) that part's centroid (where a fragment
 * program's inputs are taken). */
static bool pixel_fragment(sgl_frag_batch *scratch, const row_piece *rp, int n, long px, long py, sgl_frag_batch *b,
                           int i, const piece **largest, double *lgx, double *lgy)
{
    double largest_area = 0.0;
    const double X0 = (double)px, Y0 = (double)py, X1 = X0 + 1.0, Y1 = Y0 + 1.0;
    double total = 0.0, a1 = 0.0, g1x = 0.0, g1y = 0.0;
    const piece *first = NULL;
    int meets = 0;
    data_sum d;
    memset(&d, 0, sizeof(d));
    for (int j = 0; j < n; j++) {
        if (rp[j].hi <= X0 || rp[j].lo >= X1) continue;
        const piece *q = rp[j].q;
        double gx = 0.0, gy = 0.0;
        double a = sgl_coverage_convex(q->x, q->y, 3, X0, Y0, X1, Y1, &gx, &gy);
        if (!(a > 0.0)) continue;
        total += a;
        if (a > largest_area) {
            largest_area = a;
            *largest = q;
            *lgx = gx;
            *lgy = gy;
        }
        if (++meets == 1) {
            first = q;
            a1 = a;
            g1x = gx;
            g1y = gy;
            continue;
        }
        if (meets == 2) add_piece(&d, scratch, first, a1, g1x, g1y, b, i);
        add_piece(&d, scratch, q, a, gx, gy, b, i);
    }
    if (meets == 0) return false;
    if (meets == 1) {
        sgl_interp_fragment(&first->ip, (float)g1x, (float)g1y, b, i);
    } else {
        float inv = (float)(1.0 / total);
        b->z[i] = d.z * inv;
        b->fog[i] = d.fog * inv;
        for (int c = 0; c < 4; c++) {
            b->color[i][c] = sgl_clampf(d.col[c] * inv, 0.0f, 1.0f);
            b->spec[i][c] = sgl_clampf(d.spec[c] * inv, 0.0f, 1.0f);
            for (int u = 0; u < SGL_FRAG_TEX_UNITS; u++) b->tex[u][i][c] = d.tex[u][c] * inv;
        }
    }
    b->x[i] = (int)px;
    b->y[i] = (int)py;
    b->coverage[i] = (float)SGL_MIN(total, 1.0);
    return true;
}

/* The polygon made of pieces pc[0..n-1]; rp has room for n entries;
 * scratch may be NULL when n == 1. */
static void draw_pieces(sgl_context *ctx, const piece *pc, int n, bool front_facing, sgl_rect bounds,
                        sgl_frag_batch *scratch, row_piece *rp)
{
    if (n == 0) return;
    double y0 = pc[0].y0, y1 = pc[0].y1;
    for (int j = 1; j < n; j++) {
        y0 = fmin(y0, pc[j].y0);
        y1 = fmax(y1, pc[j].y1);
    }
    sgl_frag_batch *b = sgl_raster_batch_start(ctx, front_facing, true, true);
    /* With a fragment program (raster/shade.h) each fragment runs it with
     * the largest part's inputs at that part's centroid; the polygon
     * stipple is applied here, before the program. */
    sgl_fs_state *fs = pc[0].fs ? sgl_fs_begin(ctx) : NULL;
    sgl_fs_scatter fs_queue;
    if (fs) sgl_fs_scatter_begin(&fs_queue, ctx, fs, sgl_fs_triangle_eval, pc[0].fs, front_facing, true);
    long row0 = SGL_MAX((long)floor(y0), (long)bounds.y0);
    long row1 = SGL_MIN((long)ceil(y1), (long)bounds.y1); /* exclusive */
    for (long py = row0; py < row1; py++) {
        /* The pieces this row meets, and the pixels they meet in it. */
        int m = 0;
        double xmin = INFINITY, xmax = -INFINITY;
        for (int j = 0; j < n; j++) {
            const piece *q = &pc[j];
            if (q->y1 <= (double)py || q->y0 >= (double)py + 1.0) continue;
            double lo = INFINITY, hi = -INFINITY;
            sgl_coverage_row_extent(q->x, q->y, 3, (double)py, &lo, &hi);
            if (!(hi >= lo)) continue;
            rp[m].q = q;
            rp[m].lo = lo;
            rp[m].hi = hi;
            m++;
            xmin = fmin(xmin, lo);
            xmax = fmax(xmax, hi);
        }
        if (m == 0 || !(xmax > xmin)) continue;
        long col0 = SGL_MAX((long)floor(xmin), (long)bounds.x0);
        long col1 = SGL_MIN((long)ceil(xmax), (long)bounds.x1);
        for (long px = col0; px < col1; px++) {
            const piece *largest = NULL;
            double gx = 0.0, gy = 0.0;
            if (!pixel_fragment(scratch, rp, m, px, py, b, b->n, &largest, &gx, &gy)) continue;
            if (fs) {
                if (largest->fs && (!ctx->raster.polygon_stipple || sgl_fs_stipple_keeps(ctx, (int)px, (int)py)))
                    sgl_fs_scatter_add_at(&fs_queue, largest->fs, (int)px, (int)py, (float)gx, (float)gy,
                                          b->z[b->n], b->coverage[b->n]);
                continue;
            }
            if (++b->n == SGL_FRAG_MAX) sgl_fragment_flush(ctx, b);
        }
    }
    if (fs) sgl_fs_scatter_end(&fs_queue);
    sgl_fragment_flush(ctx, b);
}

/* One piece as a polygon of its own (its planes freed after). */
static void draw_piece(sgl_context *ctx, piece *q, bool front_facing, sgl_rect bounds)
{
    row_piece rp[1];
    draw_pieces(ctx, q, 1, front_facing, bounds, NULL, rp);
    free(q->fs);
}

static void flush_pieces(sgl_context *ctx, struct sgl_smooth_polygon *s)
{
    draw_pieces(ctx, s->p, s->n, s->front_facing, s->bounds, &s->scratch, s->rows);
    for (int j = 0; j < s->n; j++) free(s->p[j].fs);
    s->n = 0;
}

void sgl_raster_polygon_begin(sgl_context *ctx)
{
    if (!ctx->raster.polygon_smooth) return; /* constant until the matching end */
    struct sgl_smooth_polygon *s = state(ctx);
    if (!s) return; /* no memory: each triangle is drawn on its own */
    flush_pieces(ctx, s);
    s->open = true;
}

void sgl_raster_polygon_end(sgl_context *ctx)
{
    struct sgl_smooth_polygon *s = ctx->smooth_polygon;
    if (!s) return;
    flush_pieces(ctx, s);
    s->open = false;
}

void sgl_raster_smooth_piece(sgl_context *ctx, const sgl_raster_prim *p, const sgl_interp *ip)
{
    piece q;
    for (int i = 0; i < 3; i++) {
        q.x[i] = p->v[i]->win[0];
        q.y[i] = p->v[i]->win[1];
        if (!(fabs(q.x[i]) < 1e8 && fabs(q.y[i]) < 1e8)) return; /* beyond any window */
    }
    q.x0 = fmin(q.x[0], fmin(q.x[1], q.x[2]));
    q.x1 = fmax(q.x[0], fmax(q.x[1], q.x[2]));
    q.y0 = fmin(q.y[0], fmin(q.y[1], q.y[2]));
    q.y1 = fmax(q.y[0], fmax(q.y[1], q.y[2]));
    q.ip = *ip;
    q.fs = NULL;
    sgl_fs_state *fs = sgl_fs_begin(ctx);
    if (fs) {
        q.fs = malloc(sizeof *q.fs);
        if (!q.fs) return; /* no memory: the piece is lost, as a failed allocation of the state would */
        sgl_fs_triangle_setup(fs, p, sgl_raster_snapped_area2(p->v[0], p->v[1], p->v[2]), q.fs);
    }
    struct sgl_smooth_polygon *s = state(ctx);
    if (!s) { /* no memory for the state: the piece as a polygon of its own */
        draw_piece(ctx, &q, p->front_facing, p->bounds);
        return;
    }
    /* A piece facing the other way (a polygon that is not planar in
     * window coordinates) starts a polygon of its own. */
    if (s->n && s->front_facing != p->front_facing) flush_pieces(ctx, s);
    s->front_facing = p->front_facing;
    s->bounds = p->bounds;
    if (!s->open) {
        draw_piece(ctx, &q, s->front_facing, s->bounds);
        return;
    }
    if (s->n == s->cap) {
        int cap = s->cap ? s->cap * 2 : 8;
        piece *np = realloc(s->p, (size_t)cap * sizeof(*np));
        if (np) s->p = np;
        struct row_piece *nr = np ? realloc(s->rows, (size_t)cap * sizeof(*nr)) : NULL;
        if (nr) s->rows = nr;
        if (!np || !nr) { /* drawn as its own polygon rather than lost */
            flush_pieces(ctx, s);
            draw_piece(ctx, &q, s->front_facing, s->bounds);
            return;
        }
        s->cap = cap;
    }
    s->p[s->n++] = q;
}
