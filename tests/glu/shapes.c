#include "shapes.h"

#include <math.h>
#include <string.h>

static void add(shape *s, double x, double y)
{
    int c = s->ncontours - 1;
    int n = s->npoints[c]++;
    s->pts[c][n][0] = x;
    s->pts[c][n][1] = y;
    s->pts[c][n][2] = 0.0;
}

static void contour(shape *s) { s->npoints[s->ncontours++] = 0; }

static unsigned lcg(unsigned *st)
{
    *st = *st * 1664525u + 1013904223u;
    return *st >> 8;
}

int shape_get(int id, shape *s)
{
    memset(s, 0, sizeof *s);
    switch (id) {
    case SHAPE_STAR:
        contour(s);
        for (int i = 0; i < 5; i++) {
            double a = 3.14159265358979 / 2 + i * 4 * 3.14159265358979 / 5;
            add(s, 32 + 30 * cos(a), 32 + 30 * sin(a));
        }
        return 1;
    case SHAPE_SQUARE_HOLE:
    case SHAPE_SQUARE_HOLE_SAME:
        contour(s);
        add(s, 4.25, 4.25); add(s, 59.75, 4.25); add(s, 59.75, 59.75); add(s, 4.25, 59.75);
        contour(s);
        if (id == SHAPE_SQUARE_HOLE) {
            add(s, 20.25, 20.25); add(s, 20.25, 43.75); add(s, 43.75, 43.75); add(s, 43.75, 20.25);
        } else {
            add(s, 20.25, 20.25); add(s, 43.75, 20.25); add(s, 43.75, 43.75); add(s, 20.25, 43.75);
        }
        return 1;
    case SHAPE_SPIRAL: {
        contour(s);
        const int n = 120;
        for (int i = 0; i <= n; i++) {          /* outer arm */
            double t = i * 0.1;
            double r = 4 + 2.2 * t;
            add(s, 32 + r * cos(t), 32 + r * sin(t));
        }
        for (int i = n; i >= 0; i--) {          /* back along the inner arm */
            double t = i * 0.1;
            double r = 1.5 + 2.2 * t;
            add(s, 32 + r * cos(t), 32 + r * sin(t));
        }
        return 1;
    }
    case SHAPE_COINCIDENT:
        contour(s);
        add(s, 4.1, 4.3); add(s, 30.2, 4.3); add(s, 30.2, 4.3); add(s, 30.2, 30.7);
        add(s, 4.1, 30.7); add(s, 4.1, 30.7); add(s, 4.1, 4.3);
        contour(s);                              /* touches the first at (30.2, 30.7) */
        add(s, 30.2, 30.7); add(s, 58.9, 30.7); add(s, 58.9, 58.1); add(s, 30.2, 58.1);
        contour(s);                              /* a duplicate of the second contour */
        add(s, 30.2, 30.7); add(s, 58.9, 30.7); add(s, 58.9, 58.1); add(s, 30.2, 58.1);
        contour(s);                              /* all points equal: degenerate */
        add(s, 10.5, 50.5); add(s, 10.5, 50.5); add(s, 10.5, 50.5);
        return 1;
    case SHAPE_COMB:
        contour(s);
        add(s, 2.3, 2.3); add(s, 61.7, 2.3);
        for (int i = 0; i < 10; i++) {
            double x0 = 61.7 - i * 5.9;
            add(s, x0, 60.1); add(s, x0 - 2.95, 60.1); add(s, x0 - 2.95, 12.4); add(s, x0 - 5.9, 12.4);
        }
        return 1;
    case SHAPE_OVERLAP:
        contour(s);
        add(s, 5.3, 5.3); add(s, 40.1, 5.3); add(s, 40.1, 40.1); add(s, 5.3, 40.1);
        contour(s);
        add(s, 20.7, 20.7); add(s, 20.7, 58.2); add(s, 58.2, 58.2); add(s, 58.2, 20.7);
        return 1;
    case SHAPE_COLLINEAR:
        contour(s);
        add(s, 3.3, 3.3); add(s, 20.3, 3.3); add(s, 40.3, 3.3); add(s, 60.3, 3.3);
        add(s, 60.3, 30.3); add(s, 60.3, 30.3); add(s, 62.9, 45.1); add(s, 60.3, 30.3);
        add(s, 60.3, 60.3); add(s, 3.3, 60.3); add(s, 3.3, 30.3);
        return 1;
    default:
        break;
    }
    if (id >= SHAPE_RANDOM_BASE) {
        unsigned st = (unsigned)id * 2654435761u;
        int nc = 1 + (int)(lcg(&st) % 3);
        for (int c = 0; c < nc; c++) {
            contour(s);
            int n = 3 + (int)(lcg(&st) % 14);
            int snap = (lcg(&st) % 4) == 0;  /* coarse grid: many coincidences */
            for (int i = 0; i < n; i++) {
                double x = (lcg(&st) % 640000) / 10000.0;
                double y = (lcg(&st) % 640000) / 10000.0;
                if (snap) {
                    x = floor(x / 16) * 16 + 0.1;
                    y = floor(y / 16) * 16 + 0.1;
                }
                add(s, x, y);
            }
        }
        return 1;
    }
    return 0;
}
