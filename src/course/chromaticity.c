/* CIE chromaticity coordinates (notes, "Color in Computer Graphics"):
 * for tristimulus amounts A, B, C of the three CIE XYZ primaries,
 * x = A/(A+B+C), y = B/(A+B+C), z = C/(A+B+C), so x + y + z = 1 and
 * z = 1 - x - y. The xyY form keeps the luminance Y beside (x, y), which
 * makes the map invertible: X = xY/y, Z = (1 - x - y)Y/y. */
#include "course/course_internal.h"

SGL_EXPORT int softgl_chromaticity(softgl_xyz c, double *x, double *y, double *z)
{
    double sum = c.X + c.Y + c.Z;
    if (sum == 0.0) {
        *x = *y = *z = 0.0;
        return -1;
    }
    *x = c.X / sum;
    *y = c.Y / sum;
    *z = 1.0 - *x - *y;
    return 0;
}

SGL_EXPORT softgl_xyY softgl_xyz_to_xyY(softgl_xyz c)
{
    double x, y, z;
    softgl_chromaticity(c, &x, &y, &z);
    return (softgl_xyY){x, y, c.Y};
}

SGL_EXPORT softgl_xyz softgl_xyY_to_xyz(softgl_xyY c)
{
    if (c.y == 0.0) return (softgl_xyz){0.0, 0.0, 0.0};
    return (softgl_xyz){c.x * c.Y / c.y, c.Y, (1.0 - c.x - c.y) * c.Y / c.y};
}
