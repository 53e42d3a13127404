/* The z-buffer (notes, "Z-buffer"): one depth per pixel, initialised to
 * the background (here -infinity: larger z is nearer); for every face and
 * every pixel (i, j) of its image, Z = the depth of the face's plane at the
 * pixel centre, and if Z >= ReadZ(i, j) the depth and the face's colour are
 * written. The image of a face is found with the same scan-line span
 * generator as polygon fill, so all three HSR methods cover the same pixel
 * centres; with faces in list order, ">=" lets the later face win a tie,
 * which is sgl_course_nearer's rule. */
#include "course/course_internal.h"

#include <math.h>
#include <stdlib.h>

typedef struct zb_ctx {
    softgl_image *img;
    double *depth;
    sgl_course_plane plane;
    softgl_rgba8 colour;
} zb_ctx;

static void zb_span(void *user, int y, int x0, int x1)
{
    zb_ctx *z = user;
    double *row = z->depth + (size_t)y * (size_t)z->img->width;
    for (int x = x0; x < x1; x++) {
        double Z = sgl_course_plane_z(&z->plane, x + 0.5, y + 0.5);
        if (Z >= row[x]) {
            row[x] = Z;
            sgl_course_pixel_put(z->img, x, y, z->colour);
        }
    }
}

SGL_EXPORT int softgl_hsr_zbuffer(softgl_image *img, const softgl_polygon3 *polys, int n)
{
    size_t count = (size_t)img->width * (size_t)img->height;
    double *depth = malloc(count * sizeof *depth);
    if (!depth) return -1;
    int rc = softgl_hsr_zbuffer_depth(img, polys, n, depth);
    free(depth);
    return rc;
}

SGL_EXPORT int softgl_hsr_zbuffer_depth(softgl_image *img, const softgl_polygon3 *polys, int n, double *depth)
{
    size_t count = (size_t)img->width * (size_t)img->height;
    for (size_t i = 0; i < count; i++) depth[i] = -INFINITY;
    int rc = 0;
    for (int f = 0; f < n && rc == 0; f++) {
        zb_ctx z = {img, depth, sgl_course_face_plane(polys[f].v, polys[f].n), polys[f].colour};
        if (!sgl_course_face_drawable(&z.plane, polys[f].v, polys[f].n)) continue;
        softgl_vec2 *v2 = sgl_course_face_project(polys[f].v, polys[f].n);
        if (!v2 || sgl_course_scan_polygon(v2, polys[f].n, img->width, img->height, zb_span, &z) < 0) rc = -1;
        free(v2);
    }
    return rc;
}
