/* Bresenham's line (notes, "Drawing a line", formulas (5)-(6)).
 *
 * For 0 <= m <= 1 and x0 < xp the notes derive, with A the crossing of the
 * line with the column x_i + 1 and s, t its distances to S = (x_i+1, y_i)
 * and T = (x_i+1, y_i+1):
 *     d_i = dx (s - t) = 2dy (x_i - x0) - 2dx (y_i - y0) + 2dy - dx,
 *     d_0 = 2dy - dx,
 *     d_i >= 0 (t <= s): P_{i+1} = T, y_{i+1} = y_i + 1, d_{i+1} = d_i + 2dy - 2dx
 *     d_i <  0 (t >  s): P_{i+1} = S, y_{i+1} = y_i,     d_{i+1} = d_i + 2dy
 * which is what this file runs. Corrections to the notes:
 *   - the case list after (6) swaps the two y updates (T is the upper
 *     pixel, so choosing T must increase y); the pseudo-code has them right;
 *   - the pseudo-code's "x[i+1]=x[i]" must be x[i]+1;
 *   - (6) is written with +2dx(y_{i+1} - y0); from (5) it is -2dx(...).
 * The other seven octants are the same walk with the roles of the axes
 * and the signs of the steps exchanged: the major axis (|dx| >= |dy|: x)
 * is stepped by +-1 from P0 towards P1, the decision variable uses |dx|
 * and |dy|, and "d >= 0" steps the minor axis towards P1. So an exact tie
 * (d == 0, the line passes exactly halfway between two pixels) is broken
 * towards P1 in the minor axis, as the notes' choice of T on d_i = 0. */
#include "course/course_internal.h"

#include <stdlib.h>

/* d: the decision variable held at the pixel, the d_i that chooses the
 * next pixel (for the end point, the value after the last step), for the
 * trace. */
typedef void (*plot_fn)(void *user, int x, int y, long d);

static int bresenham(int x0, int y0, int x1, int y1, plot_fn plot, void *user)
{
    int ax = abs(x1 - x0), ay = abs(y1 - y0);
    int sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
    int x = x0, y = y0;
    if (ax >= ay) { /* x major: the notes' case */
        long d = 2L * ay - ax;
        plot(user, x, y, d);
        for (int i = 0; i < ax; i++) {
            x += sx;
            if (d >= 0) {
                y += sy;
                d += 2L * ay - 2L * ax;
            } else {
                d += 2L * ay;
            }
            plot(user, x, y, d);
        }
        return ax + 1;
    }
    long d = 2L * ax - ay; /* y major: x and y exchanged */
    plot(user, x, y, d);
    for (int i = 0; i < ay; i++) {
        y += sy;
        if (d >= 0) {
            x += sx;
            d += 2L * ax - 2L * ay;
        } else {
            d += 2L * ax;
        }
        plot(user, x, y, d);
    }
    return ay + 1;
}

typedef struct image_plot {
    softgl_image *img;
    softgl_rgba8 colour;
} image_plot;

static void plot_image(void *user, int x, int y, long d)
{
    (void)d;
    image_plot *p = user;
    softgl_image_set(p->img, x, y, p->colour);
}

typedef struct list_plot {
    int *xy, max, n;
} list_plot;

static void plot_list(void *user, int x, int y, long d)
{
    (void)d;
    list_plot *l = user;
    if (l->n < l->max) {
        l->xy[2 * l->n] = x;
        l->xy[2 * l->n + 1] = y;
    }
    l->n++;
}

SGL_EXPORT int softgl_line_bresenham(softgl_image *img, int x0, int y0, int x1, int y1, softgl_rgba8 colour)
{
    image_plot p = {img, colour};
    return bresenham(x0, y0, x1, y1, plot_image, &p);
}

SGL_EXPORT int softgl_line_bresenham_pixels(int x0, int y0, int x1, int y1, int *xy, int max)
{
    list_plot l = {xy, max, 0};
    bresenham(x0, y0, x1, y1, plot_list, &l);
    return l.n;
}

typedef struct trace_plot {
    softgl_bresenham_step *steps;
    int max, n;
} trace_plot;

static void plot_trace(void *user, int x, int y, long d)
{
    trace_plot *t = user;
    if (t->n < t->max) t->steps[t->n] = (softgl_bresenham_step){x, y, (int64_t)d};
    t->n++;
}

SGL_EXPORT int softgl_line_bresenham_trace(int x0, int y0, int x1, int y1, softgl_bresenham_step *steps, int max)
{
    trace_plot t = {steps, steps ? max : 0, 0};
    bresenham(x0, y0, x1, y1, plot_trace, &t);
    return t.n;
}
