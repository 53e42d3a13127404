/* The midpoint circle on a device of pixel aspect a = p/q (notes, "Drawing
 * a circle").
 *
 * In pixel coordinates the circle X^2 + Y^2 = R^2 (X = a x, Y = y) is
 *     f(x, y) = p^2 x^2 + q^2 y^2 - q^2 R^2 = 0          (notes (7)),
 * inside f < 0. We walk the first quadrant from P0 = (0, R).
 *
 * Region 1, near the top, where the tangent's slope -p^2 x / (q^2 y) is
 * > -1, i.e. p^2 x < q^2 y: the next pixel is T = (x+1, y) or
 * S = (x+1, y-1); A = (x+1, y-1/2) is their midpoint and
 *     fa = 4 f(A) = 4p^2 (x+1)^2 + q^2 (2y-1)^2 - 4 q^2 R^2.
 * A outside (fa > 0): S; A inside: T; A on the curve (fa == 0): T, the
 * notes' choice. With x' = x + 1 (and y' = y - 1 after S):
 *     T: fa' = fa + 4p^2 (2x' + 1)
 *     S: fa' = fa + 4p^2 (2x' + 1) - 8 q^2 y'
 *     fa_0 = 4 f(1, R - 1/2) = 4p^2 - 4q^2 R + q^2.
 * Corrections to the notes: their text says the slope < -1 part chooses
 * between T and S (it is the slope > -1 part, as their own loop condition
 * p*p*x < q*q*y says); their fa_0 = p^2 - q^2 R + R^2/4 should be
 * p^2 - q^2 R + q^2/4 (the 4*fa pseudo-code likewise has R*R for q*q);
 * and the pseudo-code puts the -8 q^2 y term in the wrong branch: it belongs
 * to the step to S (fa >= 0 / y decreases), as their "Concluding" list says.
 * The notes' difference formula fa_{i+1} - fa_i = p^2 (...)(x_{i+1}+x_i+2)
 * + q^2 (...)(y_{i+1}+y_i-1) is right and is what the updates come from.
 *
 * Region 2 (left to the reader in the notes), where p^2 x >= q^2 y: the
 * next pixel is U = (x, y-1) or S = (x+1, y-1), B = (x+1/2, y-1) and
 *     fb = 4 f(B) = p^2 (2x+1)^2 + 4 q^2 (y-1)^2 - 4 q^2 R^2,
 * B inside (fb < 0): S, else U (a tie keeps x, mirroring region 1). With
 * y' = y - 1 (and x' = x + 1 after S):
 *     U: fb' = fb - 4 q^2 (2y' - 1)
 *     S: fb' = fb - 4 q^2 (2y' - 1) + 8 p^2 x'.
 *
 * Symmetry: the curve is symmetric in x -> -x and y -> -y for every
 * aspect (four-way); for p == q also in x <-> y (eight-way), and then only
 * region 1 up to the diagonal (x <= y) is computed and reflected. */
#include "course/course_internal.h"

#include <math.h>

/* region (1 or 2) and f (fa = 4 f(A) in region 1, fb = 4 f(B) in region 2):
 * the decision variable held at the pixel, the one that chooses the next
 * pixel, for the trace. */
typedef void (*emit_fn)(void *user, int x, int y, int region, int64_t f);

static bool args_ok(int R, int p, int q)
{
    if (R < 0 || p <= 0 || q <= 0) return false;
    double m = (double)(p > q ? p : q);
    /* every term of fa/fb stays below 2^62 */
    return 16.0 * m * m * ((double)R + 2) * ((double)R + 2) < 4.6e18;
}

/* Emits region 1 (and region 2 unless eight-way) in drawing order. */
static int walk(int R, int p, int q, bool eight, emit_fn emit, void *user)
{
    const int64_t P2 = (int64_t)p * p, Q2 = (int64_t)q * q;
    int64_t x = 0, y = R, n = 0;
    int64_t fa = 4 * P2 - 4 * Q2 * R + Q2;
    /* Region 1 lasts while the tangent is flatter than 45 degrees. The
     * notes test p^2 x < q^2 y at the pixel P_i; for an ellipse the slope
     * can pass -1 before the next pixel, and a last region-1 step then lands
     * more than half a pixel off the curve (p/q = 5, R = 1 steps to x = 1
     * where the curve ends at x = 0.2). So the test is made where the choice
     * is made, at the midpoint A = (x+1, y-1/2): p^2 (x+1) < q^2 (y-1/2).
     * Region 2 steps y and can move x by at most one per row, so it must
     * start from a pixel within half a pixel of the curve horizontally:
     * region 1 also goes on while f(x+1/2, y) < 0 (the curve still reaches
     * beyond x + 1/2 on this row). Without this, the first region-2 pixel
     * can be 0.53 px off in both directions (p/q = 3/2, R = 8: (3,6)).
     * For p == q the eight-way walk stops at the diagonal, x <= y, whose
     * mirror image is the rest of the quadrant. */
    while (eight ? x <= y
                 : 2 * P2 * (x + 1) < Q2 * (2 * y - 1) ||
                       P2 * (2 * x + 1) * (2 * x + 1) + 4 * Q2 * y * y < 4 * Q2 * R * R) {
        emit(user, (int)x, (int)y, 1, fa);
        n++;
        x++;
        if (fa > 0) {
            y--;
            fa += 4 * P2 * (2 * x + 1) - 8 * Q2 * y;
        } else {
            fa += 4 * P2 * (2 * x + 1);
        }
    }
    if (eight) return (int)n;
    int64_t fb = P2 * (2 * x + 1) * (2 * x + 1) + 4 * Q2 * (y - 1) * (y - 1) - 4 * Q2 * R * R;
    for (;;) {
        emit(user, (int)x, (int)y, 2, fb);
        n++;
        if (y <= 0) break;
        y--;
        if (fb < 0) {
            x++;
            fb += 8 * P2 * x - 4 * Q2 * (2 * y - 1);
        } else {
            fb += -4 * Q2 * (2 * y - 1);
        }
    }
    return (int)n;
}

typedef struct draw_ctx {
    softgl_image *img;
    int cx, cy;
    bool eight;
    softgl_rgba8 colour;
} draw_ctx;

static void emit_draw(void *user, int x, int y, int region, int64_t f)
{
    (void)region, (void)f;
    draw_ctx *d = user;
    for (int k = 0; k < (d->eight ? 2 : 1); k++) {
        int u = k ? y : x, v = k ? x : y;
        softgl_image_set(d->img, d->cx + u, d->cy + v, d->colour);
        softgl_image_set(d->img, d->cx - u, d->cy + v, d->colour);
        softgl_image_set(d->img, d->cx + u, d->cy - v, d->colour);
        softgl_image_set(d->img, d->cx - u, d->cy - v, d->colour);
    }
}

SGL_EXPORT int softgl_circle_midpoint(softgl_image *img, int cx, int cy, int R, int p, int q, softgl_rgba8 colour)
{
    if (!args_ok(R, p, q)) return -1;
    draw_ctx d = {img, cx, cy, p == q, colour};
    int n = walk(R, p, q, d.eight, emit_draw, &d);
    if (!d.eight) return n;
    /* the quadrant has the octant twice, minus a pixel on the diagonal */
    return softgl_circle_midpoint_arc(R, p, q, NULL, 0);
}

typedef struct list_ctx {
    int *xy, max, n;
    int last_x, last_y;
} list_ctx;

static void emit_list(void *user, int x, int y, int region, int64_t f)
{
    (void)region, (void)f;
    list_ctx *l = user;
    if (l->xy && l->n < l->max) {
        l->xy[2 * l->n] = x;
        l->xy[2 * l->n + 1] = y;
    }
    l->n++;
    l->last_x = x;
    l->last_y = y;
}

SGL_EXPORT int softgl_circle_midpoint_arc(int R, int p, int q, int *xy, int max)
{
    if (!args_ok(R, p, q)) return -1;
    if (!xy) max = 0;
    list_ctx l = {xy, max, 0, 0, 0};
    if (p != q) return walk(R, p, q, false, emit_list, &l);
    /* Eight-way: the octant (x <= y), then its mirror image in x = y walked
     * backwards, without repeating a pixel that lies on the diagonal. */
    int n8 = walk(R, p, q, true, emit_list, &l);
    int k = n8 - 1 - (l.last_x == l.last_y ? 1 : 0);
    if (n8 > max) return n8 + k + 1; /* octant did not fit: count only */
    for (; k >= 0; k--) {
        int mx = xy[2 * k + 1], my = xy[2 * k];
        if (l.n < max) {
            xy[2 * l.n] = mx;
            xy[2 * l.n + 1] = my;
        }
        l.n++;
    }
    return l.n;
}

typedef struct trace_ctx {
    softgl_circle_step *steps;
    int max, n;
} trace_ctx;

static void emit_trace(void *user, int x, int y, int region, int64_t f)
{
    trace_ctx *t = user;
    if (t->n < t->max) t->steps[t->n] = (softgl_circle_step){x, y, region, f};
    t->n++;
}

SGL_EXPORT int softgl_circle_midpoint_trace(int R, int p, int q, softgl_circle_step *steps, int max)
{
    if (!args_ok(R, p, q)) return -1;
    trace_ctx t = {steps, steps ? max : 0, 0};
    return walk(R, p, q, p == q, emit_trace, &t);
}
