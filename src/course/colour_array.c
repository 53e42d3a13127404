/* softgl_colour_convert: the colour-model conversions of colour.c and
 * chromaticity.c over arrays of triples, one call for a whole image (the
 * Python binding uses it; each triple goes through the scalar function, so
 * there is one implementation of every conversion). */
#include "course/course_internal.h"

static void get3(const double *p, double *a, double *b, double *c) { *a = p[0], *b = p[1], *c = p[2]; }
static void put3(double *p, double a, double b, double c) { p[0] = a, p[1] = b, p[2] = c; }

SGL_EXPORT int softgl_colour_convert(softgl_colour_op op, const double *in, double *out, size_t n)
{
    if (op < SOFTGL_RGB_TO_CMY || op > SOFTGL_XYY_TO_XYZ) return -1;
    for (size_t i = 0; i < n; i++) {
        const double *p = in + 3 * i;
        double *o = out + 3 * i;
        switch (op) {
        case SOFTGL_RGB_TO_CMY: {
            softgl_rgb c;
            get3(p, &c.r, &c.g, &c.b);
            softgl_cmy r = softgl_rgb_to_cmy(c);
            put3(o, r.c, r.m, r.y);
            break;
        }
        case SOFTGL_CMY_TO_RGB: {
            softgl_cmy c;
            get3(p, &c.c, &c.m, &c.y);
            softgl_rgb r = softgl_cmy_to_rgb(c);
            put3(o, r.r, r.g, r.b);
            break;
        }
        case SOFTGL_RGB_TO_HSV: {
            softgl_rgb c;
            get3(p, &c.r, &c.g, &c.b);
            softgl_hsv r = softgl_rgb_to_hsv(c);
            put3(o, r.h, r.s, r.v);
            break;
        }
        case SOFTGL_HSV_TO_RGB: {
            softgl_hsv c;
            get3(p, &c.h, &c.s, &c.v);
            softgl_rgb r = softgl_hsv_to_rgb(c);
            put3(o, r.r, r.g, r.b);
            break;
        }
        case SOFTGL_XYZ_TO_XYY: {
            softgl_xyz c;
            get3(p, &c.X, &c.Y, &c.Z);
            softgl_xyY r = softgl_xyz_to_xyY(c);
            put3(o, r.x, r.y, r.Y);
            break;
        }
        case SOFTGL_XYY_TO_XYZ: {
            softgl_xyY c;
            get3(p, &c.x, &c.y, &c.Y);
            softgl_xyz r = softgl_xyY_to_xyz(c);
            put3(o, r.X, r.Y, r.Z);
            break;
        }
        }
    }
    return 0;
}
