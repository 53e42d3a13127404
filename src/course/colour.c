/* Colour models RGB, CMY and HSV (notes, "Color in Computer Graphics").
 *
 * CMY is the complement of RGB in the unit cube, (c, m, y) = (1,1,1) -
 * (r, g, b), as the notes define it. (The notes' RGB paragraph says the
 * origin (0,0,0) is white; it is black, (1,1,1) is white, which is what the
 * complement formula they give assumes.)
 *
 * HSV is Smith's hexcone: V = max(r, g, b), S = (max - min) / max (0 for
 * black), and H the angle around the V axis in degrees with 0 = red,
 * 120 = green, 240 = blue (the notes' values), measured along the
 * hexagon's sides: each 60-degree sector between a primary and a secondary
 * colour is a linear ramp of one channel. Greys (S = 0) have no hue; H = 0
 * is returned for them. */
#include "course/course_internal.h"

#include <math.h>

SGL_EXPORT softgl_cmy softgl_rgb_to_cmy(softgl_rgb c) { return (softgl_cmy){1.0 - c.r, 1.0 - c.g, 1.0 - c.b}; }

SGL_EXPORT softgl_rgb softgl_cmy_to_rgb(softgl_cmy c) { return (softgl_rgb){1.0 - c.c, 1.0 - c.m, 1.0 - c.y}; }

SGL_EXPORT softgl_hsv softgl_rgb_to_hsv(softgl_rgb c)
{
    double mx = fmax(c.r, fmax(c.g, c.b)), mn = fmin(c.r, fmin(c.g, c.b)), delta = mx - mn;
    softgl_hsv o = {0.0, mx > 0.0 ? delta / mx : 0.0, mx};
    if (delta <= 0.0) return o;
    double h;
    if (mx == c.r)
        h = (c.g - c.b) / delta; /* between magenta (-1) and yellow (+1) */
    else if (mx == c.g)
        h = 2.0 + (c.b - c.r) / delta; /* between yellow (1) and cyan (3) */
    else
        h = 4.0 + (c.r - c.g) / delta; /* between cyan (3) and magenta (5) */
    h *= 60.0;
    if (h < 0.0) h += 360.0;
    if (h >= 360.0) h -= 360.0;
    o.h = h;
    return o;
}

SGL_EXPORT softgl_rgb softgl_hsv_to_rgb(softgl_hsv c)
{
    double h = fmod(c.h, 360.0);
    if (h < 0.0) h += 360.0;
    double s = c.s, v = c.v;
    if (s <= 0.0) return (softgl_rgb){v, v, v};
    h /= 60.0;
    int sector = (int)floor(h);
    if (sector > 5) sector = 5;
    double f = h - sector;              /* position inside the sector */
    double p = v * (1.0 - s);           /* the smallest channel */
    double qd = v * (1.0 - s * f);      /* falling ramp */
    double t = v * (1.0 - s * (1.0 - f)); /* rising ramp */
    switch (sector) {
    case 0: return (softgl_rgb){v, t, p};
    case 1: return (softgl_rgb){qd, v, p};
    case 2: return (softgl_rgb){p, v, t};
    case 3: return (softgl_rgb){p, qd, v};
    case 4: return (softgl_rgb){t, p, v};
    default: return (softgl_rgb){v, p, qd};
    }
}
