/* Back-face removal (notes, "Backface removal"): with the first three
 * vertices X1, X2, X3 of a face listed counter-clockwise as seen from
 * outside, k = X1X2, l = X2X3 and N = k x l is the outward normal; v is the
 * vector from a point of the face (X1) to the viewer, and the face is
 * invisible when the angle between N and v is >= 90 degrees, <N, v> <= 0.
 * The viewer is homogeneous so the orthographic case (a viewer at infinity
 * in direction (vx, vy, vz)) is the same test with v = that direction. */
#include "course/course_internal.h"

SGL_EXPORT int softgl_hsr_backface(const softgl_polygon3 *polys, int n, double vx, double vy, double vz, double vw,
                                   unsigned char *visible)
{
    return softgl_hsr_backface_trace(polys, n, vx, vy, vz, vw, visible, NULL);
}

SGL_EXPORT int softgl_hsr_backface_trace(const softgl_polygon3 *polys, int n, double vx, double vy, double vz,
                                         double vw, unsigned char *visible, double *dot)
{
    int count = 0;
    for (int i = 0; i < n; i++) {
        const softgl_polygon3 *f = &polys[i];
        double d = 0.0; /* fewer than three vertices: no normal, invisible */
        if (f->n >= 3) {
            const softgl_vec3 *x1 = &f->v[0], *x2 = &f->v[1], *x3 = &f->v[2];
            double kx = x2->x - x1->x, ky = x2->y - x1->y, kz = x2->z - x1->z;
            double lx = x3->x - x2->x, ly = x3->y - x2->y, lz = x3->z - x2->z;
            double nx = ky * lz - kz * ly, ny = kz * lx - kx * lz, nz = kx * ly - ky * lx;
            /* v = viewer - w * X1 (w = 0: the direction itself) */
            double wx = vx - vw * x1->x, wy = vy - vw * x1->y, wz = vz - vw * x1->z;
            d = nx * wx + ny * wy + nz * wz;
        }
        int vis = d > 0.0;
        visible[i] = (unsigned char)vis;
        if (dot) dot[i] = d;
        count += vis;
    }
    return count;
}
