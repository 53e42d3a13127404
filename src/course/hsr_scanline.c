/* The scan-line hidden-surface algorithm (notes, "Scan line"), a
 * generalisation of polygon filling to many faces at once.
 *
 *  - Edge list LE: the non-horizontal edges of all faces, each with its end
 *    points ordered y0 < y1, sorted by y0 and, within equal y0, by x0 from
 *    the greatest to the lowest (the notes' order). Each edge names its face
 *    (an edge shared by two faces is listed once per face here: the notes'
 *    (x0, y1, c, f1, ..., fk) with k = 1; the in-out flags come out the
 *    same). Instead of the notes' increment c = dx/dy the crossing is
 *    evaluated exactly at each row (scan.c), which is what keeps the
 *    coverage identical to polygon fill.
 *  - Face list LF: plane A x + B y + C z + D = 0, colour and the in-out flag,
 *    initially false.
 *  - Active edge list LAE: the edges crossing the current row, processed in
 *    order of their crossing from left to right. Crossing an edge flips its
 *    face's in-out flag (even-odd rule, as in polygon fill).
 *
 * Between two consecutive crossings the set of faces whose flag is true is
 * constant. None: background (left as it is). One: fill with its colour.
 * Several: the notes compare the depths of the planes at the crossing where
 * the spans start to overlap and fill with the nearer face. That single
 * comparison is right for faces that do not interpenetrate; for faces that
 * do (and for the cyclic scenes depth sort must split) the order can change
 * inside a span, so we compare at both ends of the span and, when the
 * nearest face is not the same at both ends, halve the span and repeat.
 * Depth differences are linear along a row, so a face nearest at both ends
 * of a piece is nearest all along it: the result is the nearest face at
 * every pixel centre (sgl_course_nearer), i.e. the z-buffer's image, at a
 * cost proportional to the number of order changes, not of pixels. Rows are
 * scanned from the bottom up and each row from left to right, as in the
 * notes. */
#include "course/course_internal.h"

#include <stdlib.h>

typedef struct face {
    sgl_course_plane plane;
    softgl_rgba8 colour;
    bool in_out;
    int slot; /* position in the in-set while in_out is true */
} face;

typedef struct crossing {
    int64_t col;
    int face;
} crossing;

static int cmp_le(const void *pa, const void *pb)
{
    const sgl_course_edge *a = pa, *b = pb;
    if (a->y0 != b->y0) return (a->y0 > b->y0) - (a->y0 < b->y0);
    return (a->x0 < b->x0) - (a->x0 > b->x0); /* greatest x0 first */
}

typedef struct row_ctx {
    softgl_image *img;
    const face *lf;
    const int *in; /* faces with in_out == true */
    int nin;
    int y;
    softgl_hsr_span_fn trace; /* may be NULL */
    void *user;
} row_ctx;

static int nearest_at(const row_ctx *r, int x)
{
    int best = r->in[0];
    double bz = sgl_course_plane_z(&r->lf[best].plane, x + 0.5, r->y + 0.5);
    for (int k = 1; k < r->nin; k++) {
        int f = r->in[k];
        double z = sgl_course_plane_z(&r->lf[f].plane, x + 0.5, r->y + 0.5);
        if (sgl_course_nearer(z, f, bz, best)) {
            best = f;
            bz = z;
        }
    }
    return best;
}

static void fill(const row_ctx *r, int x0, int x1, int f)
{
    if (r->trace) r->trace(r->user, r->y, x0, x1, r->nin, f);
    for (int x = x0; x < x1; x++) sgl_course_pixel_put(r->img, x, r->y, r->lf[f].colour);
}

/* Pixels [x0, x1) of the row, several faces in; fa/fb nearest at the ends. */
static void resolve(const row_ctx *r, int x0, int x1, int fa, int fb)
{
    while (fa != fb && x1 - x0 > 1) {
        int mid = x0 + (x1 - x0) / 2;
        int fm = nearest_at(r, mid - 1);
        resolve(r, x0, mid, fa, fm); /* recursion depth <= log2(width) */
        x0 = mid;
        fa = nearest_at(r, mid);
    }
    fill(r, x0, x1, fa);
}

SGL_EXPORT int softgl_hsr_scanline(softgl_image *img, const softgl_polygon3 *polys, int n)
{
    return softgl_hsr_scanline_trace(img, polys, n, NULL, NULL);
}

SGL_EXPORT int softgl_hsr_scanline_trace(softgl_image *img, const softgl_polygon3 *polys, int n,
                                         softgl_hsr_span_fn trace, void *user)
{
    int total_v = 0;
    for (int i = 0; i < n; i++) total_v += polys[i].n > 0 ? polys[i].n : 0;
    face *lf = malloc((size_t)(n > 0 ? n : 1) * sizeof *lf);
    int *in = malloc((size_t)(n > 0 ? n : 1) * sizeof *in);
    sgl_course_edge *le = malloc((size_t)(total_v > 0 ? total_v : 1) * sizeof *le);
    sgl_course_edge **lae = malloc((size_t)(total_v > 0 ? total_v : 1) * sizeof *lae);
    crossing *xs = malloc((size_t)(total_v > 0 ? total_v : 1) * sizeof *xs);
    int rc = -1;
    if (!lf || !in || !le || !lae || !xs) goto out;

    /* LF and LE */
    int ne = 0;
    for (int i = 0; i < n; i++) {
        lf[i].plane = sgl_course_face_plane(polys[i].v, polys[i].n);
        lf[i].colour = polys[i].colour;
        lf[i].in_out = false;
        if (!sgl_course_face_drawable(&lf[i].plane, polys[i].v, polys[i].n)) continue;
        softgl_vec2 *v2 = sgl_course_face_project(polys[i].v, polys[i].n);
        int k = v2 ? sgl_course_polygon_edges(v2, polys[i].n, i, le + ne) : -1;
        free(v2);
        if (k < 0) goto out;
        ne += k;
    }
    rc = 0;
    if (ne == 0) goto out;
    qsort(le, (size_t)ne, sizeof *le, cmp_le);

    int64_t r0, r1, row_last = -1;
    for (int i = 0; i < ne; i++) {
        sgl_course_edge_rows(&le[i], &r0, &r1);
        if (r1 > row_last) row_last = r1;
    }
    sgl_course_edge_rows(&le[0], &r0, &r1);
    int64_t row0 = r0 < 0 ? 0 : r0;
    if (row_last > img->height - 1) row_last = img->height - 1;

    int next = 0, nlae = 0;
    for (int64_t row = row0; row <= row_last; row++) {
        while (next < ne) {
            sgl_course_edge_rows(&le[next], &r0, &r1);
            if (r0 > row) break;
            lae[nlae++] = &le[next++];
        }
        int k = 0, nx = 0;
        for (int i = 0; i < nlae; i++) {
            sgl_course_edge_rows(lae[i], &r0, &r1);
            if (r1 < row) continue;
            lae[k++] = lae[i];
            if (r0 <= row) xs[nx++] = (crossing){sgl_course_edge_column(lae[i], row), lae[i]->face};
        }
        nlae = k;
        for (int i = 1; i < nx; i++) { /* LAE in crossing order */
            crossing t = xs[i];
            int j = i - 1;
            for (; j >= 0 && xs[j].col > t.col; j--) xs[j + 1] = xs[j];
            xs[j + 1] = t;
        }
        row_ctx rc_row = {img, lf, in, 0, (int)row, trace, user};
        int nin = 0;
        for (int i = 0; i < nx;) {
            int64_t col = xs[i].col;
            for (; i < nx && xs[i].col == col; i++) { /* flip in-out flags */
                face *f = &lf[xs[i].face];
                if (!f->in_out) {
                    f->in_out = true;
                    f->slot = nin;
                    in[nin++] = xs[i].face;
                } else {
                    f->in_out = false;
                    int last = in[--nin];
                    if (last != xs[i].face) {
                        in[f->slot] = last;
                        lf[last].slot = f->slot;
                    }
                }
            }
            if (nin == 0 || i == nx) continue;
            int64_t a = col < 0 ? 0 : col, b = xs[i].col > img->width ? img->width : xs[i].col;
            if (a >= b) continue;
            rc_row.nin = nin;
            if (nin == 1) {
                fill(&rc_row, (int)a, (int)b, in[0]);
            } else {
                resolve(&rc_row, (int)a, (int)b, nearest_at(&rc_row, (int)a), nearest_at(&rc_row, (int)b - 1));
            }
        }
        /* every flag is false again at the row's end (even crossings per face) */
    }
out:
    free(lf);
    free(in);
    free(le);
    free(lae);
    free(xs);
    return rc;
}
