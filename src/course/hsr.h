/* The course's hidden-surface methods as engines that decide visibility and
 * leave the painting to their caller, so one implementation of each serves
 * both the course API (course.h: faces of one colour painted into a
 * softgl_image, src/course/hsr_*.c) and the GL pipeline (SOFTGL_HSR,
 * raster/hsr.c: triangles after clipping and lighting, drawn through the
 * rasterizer and fragment/).
 *
 * Faces are softgl_polygon3 in the course's coordinates: x, y on the image
 * plane with pixel centres at (i + 0.5, j + 0.5), z growing towards the
 * viewer; the colour is not read here. */
#ifndef SGL_COURSE_HSR_H
#define SGL_COURSE_HSR_H

#include "common.h"

#include <softgl/course.h>

/* The part of a face a depth-sort piece stands for: the pixel centres of
 * the face (at the face's own depth there) on the piece's side of each
 * plane that cut it. Valid only during the paint call that receives it. */
typedef struct sgl_hsr_cuts {
    const struct sgl_hsr_cut *cut; /* the run's cutting planes */
    int first;                     /* this piece's chain in it, -1: the whole face */
    const softgl_vec3 *v;          /* the piece as a polygon (the face cut by those planes) */
    int n;
} sgl_hsr_cuts;

/* Does the piece keep the point (x, y, z) of its face? */
SGL_HIDDEN bool sgl_hsr_cuts_keep(const sgl_hsr_cuts *cuts, double x, double y, double z);

/* Called for every piece in painting order (farthest first): face is the
 * index in polys of the face the piece belongs to. Returns 0, or -1 to stop
 * (out of memory). */
typedef int (*sgl_hsr_paint_fn)(void *user, int face, const sgl_hsr_cuts *cuts);

/* Newell-Newell-Sancha depth sort (hsr_depth_sort.c): orders the faces and
 * pieces of faces and calls paint for each. Returns 0, or -1 when out of
 * memory or paint failed. Faces that project to a segment are skipped. */
SGL_HIDDEN int sgl_hsr_depth_sort_run(const softgl_polygon3 *polys, int n, sgl_hsr_paint_fn paint, void *user,
                                      softgl_depth_sort_stats *stats);

/* Called for every span [x0, x1) of row y (inside width x height) with the
 * face visible on it (faces_in: how many faces had their in-out flag set
 * there); rows bottom up, each left to right. */
typedef void (*sgl_hsr_span_fn)(void *user, int y, int x0, int x1, int faces_in, int face);

/* The scan-line method (hsr_scanline.c) over a width x height image.
 * Returns 0, or -1 when out of memory or a coordinate is out of range. */
SGL_HIDDEN int sgl_hsr_scanline_run(const softgl_polygon3 *polys, int n, int width, int height,
                                    sgl_hsr_span_fn span, void *user);

#endif
