/* The DDA line (notes, "Drawing a line"): step the major axis by one pixel,
 * P_{i+1} = (x_i + 1, Round(y_i + m)) with m = dy/dx, where y_i is the exact
 * (unrounded) ordinate of the line at x_i. The notes treat x0 < xp and
 * |m| <= 1; the other octants step the major axis (|dx| >= |dy|: x, else y)
 * from P0 towards P1 by +-1 and round the other coordinate.
 *
 * Round(v) = floor(v + 1/2): an exact tie goes to the LARGER minor
 * coordinate, whichever way the line runs. (Bresenham breaks a tie towards
 * P1, so the two differ exactly at ties on lines whose minor coordinate
 * decreases from P0 to P1; tests/course checks this.)
 *
 * The ordinate is evaluated from the line equation y = y0 + dy (x - x0)/dx
 * (one division per pixel) rather than by adding m repeatedly: repeated
 * addition of a non-dyadic m drifts by a few ulps, and would make the
 * rounding of an exact tie (y = k + 1/2, which happens whenever dx is even
 * and dy odd) depend on the accumulated error. The direct form is exact at
 * ties (k + 1/2 is representable and the division is correctly rounded) and
 * otherwise at least 1/(2|dx|) away from one, far beyond rounding error. */
#include "course/course_internal.h"

#include <math.h>
#include <stdlib.h>

/* exact: the unrounded minor coordinate whose Round() gave the pixel (the
 * notes' y_i), for the trace; the major coordinate for a one-pixel line. */
typedef void (*plot_fn)(void *user, int x, int y, double exact);

static int dda(int x0, int y0, int x1, int y1, plot_fn plot, void *user)
{
    int dx = x1 - x0, dy = y1 - y0, ax = abs(dx), ay = abs(dy);
    int steps = ax >= ay ? ax : ay;
    if (steps == 0) {
        plot(user, x0, y0, ax >= ay ? y0 : x0);
        return 1;
    }
    for (int i = 0; i <= steps; i++) {
        int x, y;
        double exact;
        if (ax >= ay) {
            x = x0 + (dx > 0 ? i : -i);
            exact = (double)y0 + (double)dy * i / ax;
            y = (int)floor(exact + 0.5);
        } else {
            y = y0 + (dy > 0 ? i : -i);
            exact = (double)x0 + (double)dx * i / ay;
            x = (int)floor(exact + 0.5);
        }
        plot(user, x, y, exact);
    }
    return steps + 1;
}

typedef struct image_plot {
    softgl_image *img;
    softgl_rgba8 colour;
} image_plot;

static void plot_image(void *user, int x, int y, double exact)
{
    (void)exact;
    image_plot *p = user;
    softgl_image_set(p->img, x, y, p->colour);
}

typedef struct list_plot {
    int *xy, max, n;
} list_plot;

static void plot_list(void *user, int x, int y, double exact)
{
    (void)exact;
    list_plot *l = user;
    if (l->n < l->max) {
        l->xy[2 * l->n] = x;
        l->xy[2 * l->n + 1] = y;
    }
    l->n++;
}

SGL_EXPORT int softgl_line_dda(softgl_image *img, int x0, int y0, int x1, int y1, softgl_rgba8 colour)
{
    image_plot p = {img, colour};
    return dda(x0, y0, x1, y1, plot_image, &p);
}

SGL_EXPORT int softgl_line_dda_pixels(int x0, int y0, int x1, int y1, int *xy, int max)
{
    list_plot l = {xy, max, 0};
    dda(x0, y0, x1, y1, plot_list, &l);
    return l.n;
}

typedef struct trace_plot {
    softgl_dda_step *steps;
    int max, n;
} trace_plot;

static void plot_trace(void *user, int x, int y, double exact)
{
    trace_plot *t = user;
    if (t->n < t->max) t->steps[t->n] = (softgl_dda_step){x, y, exact};
    t->n++;
}

SGL_EXPORT int softgl_line_dda_trace(int x0, int y0, int x1, int y1, softgl_dda_step *steps, int max)
{
    trace_plot t = {steps, steps ? max : 0, 0};
    dda(x0, y0, x1, y1, plot_trace, &t);
    return t.n;
}
