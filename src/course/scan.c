/* The scan-line span generator of the notes' "Filling polygons", exact on
 * a 1/256 sub-pixel grid. Shared by polygon_fill.c and the hidden-surface
 * methods so that every one of them covers the same pixel centres.
 *
 * The notes' three steps per horizontal line l: (1) intersect l with the
 * polygon's edges, (2) sort the intersections, (3) fill between pairs
 * x1-x2, x3-x4, ... (even-odd rule). Here l runs through the pixel centres
 * of row j (y = j + 1/2) and the four questions are answered as follows:
 *
 *  (a) a non-integer intersection: entering the polygon (coming from the
 *      left, outside) we round UP to the first pixel centre at or right of
 *      it; leaving it we round DOWN to the last centre strictly left of it.
 *      The notes say "round down when inside, up when outside"; with pixel
 *      centres as samples this is the same rule.
 *  (b) a centre exactly on the intersection: inside at the left end of a
 *      span, outside at the right end. Both (a) and (b) are "span = the
 *      centres c with x_left <= c < x_right", i.e. both ends use the same
 *      function ceil(x - 1/2) (sgl_course_edge_column), and an edge shared
 *      by two polygons puts each centre on it into exactly one of them.
 *  (c) vertices: an edge is active for rows with y_min <= y < y_max, so a
 *      y_min vertex is included and a y_max vertex is not (unless it is the
 *      y_min of its other edge).
 *  (d) horizontal edges are not in the edge list (as in the notes' scan-line
 *      HSR); by (c) a bottom edge's row is filled, a top edge's is not.
 *
 * The notes find the next intersection incrementally with c = dx/dy; we
 * evaluate the edge equation exactly in integers at each row instead (one
 * multiply and one division per edge and row), which is what makes the
 * convention exact: no rounding drift, so shared edges never leave a gap
 * or a double pixel. */
#include "course/course_internal.h"

#include <math.h>
#include <stdlib.h>

static inline int64_t floor_div(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
static inline int64_t ceil_div(int64_t n, int64_t d) { return -floor_div(-n, d); }

bool sgl_course_snap(double v, int64_t *out)
{
    if (!(fabs(v) < SGL_COURSE_COORD_LIMIT)) return false; /* also rejects NaN */
    *out = llround(v * SGL_COURSE_SUB);
    return true;
}

int sgl_course_polygon_edges(const softgl_vec2 *v, int n, int face, sgl_course_edge *edges)
{
    int count = 0;
    for (int i = 0; i < n; i++) {
        const softgl_vec2 *a = &v[i], *b = &v[(i + 1) % n];
        int64_t ax, ay, bx, by;
        if (!sgl_course_snap(a->x, &ax) || !sgl_course_snap(a->y, &ay) || !sgl_course_snap(b->x, &bx) ||
            !sgl_course_snap(b->y, &by))
            return -1;
        if (ay == by) continue; /* question (d): horizontal edges are not stored */
        sgl_course_edge *e = &edges[count++];
        if (ay < by) {
            e->x0 = ax, e->y0 = ay, e->x1 = bx, e->y1 = by;
        } else {
            e->x0 = bx, e->y0 = by, e->x1 = ax, e->y1 = ay;
        }
        e->face = face;
    }
    return count;
}

void sgl_course_edge_rows(const sgl_course_edge *e, int64_t *first, int64_t *last)
{
    const int64_t S = SGL_COURSE_SUB, H = SGL_COURSE_SUB / 2;
    /* y0 <= S j + H  <=>  j >= (y0 - H) / S;  S j + H < y1  <=>  j < (y1 - H) / S */
    *first = ceil_div(e->y0 - H, S);
    *last = ceil_div(e->y1 - H, S) - 1;
}

/* The crossing of edge e with the centre line of row j on the sub-pixel
 * grid: X = x0 + (Y - y0)(x1 - x0)/(y1 - y0) = num/den, den > 0.
 * |coordinates| < 2^28 grid units, so num < 2^59: no overflow. */
static int64_t crossing(const sgl_course_edge *e, int64_t row, int64_t *den)
{
    const int64_t S = SGL_COURSE_SUB, H = SGL_COURSE_SUB / 2;
    int64_t Y = S * row + H;
    *den = e->y1 - e->y0;
    return e->x0 * *den + (Y - e->y0) * (e->x1 - e->x0);
}

int64_t sgl_course_edge_column(const sgl_course_edge *e, int64_t row)
{
    /* The first column whose centre S i + H is >= X is ceil((X - H) / S). */
    const int64_t S = SGL_COURSE_SUB, H = SGL_COURSE_SUB / 2;
    int64_t den, num = crossing(e, row, &den);
    return ceil_div(num - H * den, S * den);
}

double sgl_course_edge_crossing(const sgl_course_edge *e, int64_t row)
{
    int64_t den, num = crossing(e, row, &den);
    return (double)num / (double)den / (double)SGL_COURSE_SUB;
}

static int cmp_edge_y0(const void *pa, const void *pb)
{
    const sgl_course_edge *a = pa, *b = pb;
    return (a->y0 > b->y0) - (a->y0 < b->y0);
}

long sgl_course_scan_polygon(const softgl_vec2 *v, int n, int width, int height, sgl_course_span_fn span,
                             void *user)
{
    return sgl_course_scan_polygon_rows(v, n, width, height, span, user, NULL, NULL);
}

long sgl_course_scan_polygon_rows(const softgl_vec2 *v, int n, int width, int height, sgl_course_span_fn span,
                                  void *user, softgl_scan_row_fn row_fn, void *row_user)
{
    if (n < 3) return 0;
    sgl_course_edge *edges = malloc((size_t)n * sizeof *edges);
    int64_t *xs = malloc((size_t)n * sizeof *xs);
    double *exact = row_fn ? malloc((size_t)n * sizeof *exact) : NULL;
    sgl_course_edge **active = malloc((size_t)n * sizeof *active);
    long total = -1;
    int ne;
    if (!edges || !xs || !active || (row_fn && !exact) || (ne = sgl_course_polygon_edges(v, n, 0, edges)) < 0) goto out;
    total = 0;
    if (ne == 0) goto out;
    /* The edge list (LE), sorted by y_min as in the notes. */
    qsort(edges, (size_t)ne, sizeof *edges, cmp_edge_y0);
    int64_t row0, row_last, r0, r1;
    sgl_course_edge_rows(&edges[0], &row0, &r1);
    row_last = r1;
    for (int i = 1; i < ne; i++) {
        sgl_course_edge_rows(&edges[i], &r0, &r1);
        if (r1 > row_last) row_last = r1;
    }
    if (row0 < 0) row0 = 0;
    if (row_last > height - 1) row_last = height - 1;
    int next = 0, nactive = 0;
    for (int64_t row = row0; row <= row_last; row++) {
        /* Update the active edge list: add edges starting at or below this
         * centre row, drop the ones that ended (y_max excluded). */
        while (next < ne) {
            sgl_course_edge_rows(&edges[next], &r0, &r1);
            if (r0 > row) break;
            active[nactive++] = &edges[next++];
        }
        int k = 0, nx = 0;
        for (int i = 0; i < nactive; i++) {
            sgl_course_edge_rows(active[i], &r0, &r1);
            if (r1 < row) continue;
            active[k++] = active[i];
            if (r0 <= row) {
                if (exact) exact[nx] = sgl_course_edge_crossing(active[i], row);
                xs[nx++] = sgl_course_edge_column(active[i], row);
            }
        }
        nactive = k;
        /* Step 2: sort the intersections (insertion sort: few per row). */
        for (int i = 1; i < nx; i++) {
            int64_t t = xs[i];
            double te = exact ? exact[i] : 0.0;
            int j = i - 1;
            for (; j >= 0 && xs[j] > t; j--) {
                xs[j + 1] = xs[j];
                if (exact) exact[j + 1] = exact[j];
            }
            xs[j + 1] = t;
            if (exact) exact[j + 1] = te;
        }
        if (row_fn) row_fn(row_user, (int)row, nx, exact, xs);
        /* Step 3: fill [x1, x2), [x3, x4), ... (nx is even: every closed
         * polygon crosses a row an even number of times with rule (c)). */
        for (int i = 0; i + 1 < nx; i += 2) {
            int64_t a = xs[i] < 0 ? 0 : xs[i];
            int64_t b = xs[i + 1] > width ? width : xs[i + 1];
            if (a < b) {
                span(user, (int)row, (int)a, (int)b);
                total += (long)(b - a);
            }
        }
    }
out:
    free(edges);
    free(xs);
    free(exact);
    free(active);
    return total;
}
