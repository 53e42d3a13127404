/* Internals shared by the course module (src/course/): the exact scan-line
 * span generator that polygon fill and the three hidden-surface methods
 * all use, so they agree on which pixel centres a polygon covers. */
#ifndef SGL_COURSE_INTERNAL_H
#define SGL_COURSE_INTERNAL_H

#include "common.h"

#include <softgl/course.h>

/* Sub-pixel grid of the polygon fill: 1/256 pixel, as GL_SUBPIXEL_BITS = 8
 * in src/raster/raster.h, so the course fill and softgl's GL rasterizer snap
 * vertices identically. */
#define SGL_COURSE_SUB 256
/* Coordinates must stay below this many pixels in magnitude so that the
 * exact crossing arithmetic fits in int64 (see edge_column). */
#define SGL_COURSE_COORD_LIMIT 1048576.0

/* An edge of the notes' edge list: end points on the sub-pixel grid with
 * y0 < y1 (horizontal edges are never stored, notes "Scan line"). */
typedef struct sgl_course_edge {
    int64_t x0, y0, x1, y1;
    int face; /* owning face (hidden-surface removal); 0 for polygon fill */
} sgl_course_edge;

static inline void sgl_course_pixel_put(softgl_image *img, int x, int y, softgl_rgba8 c)
{
    uint8_t *p = img->pixels + 4 * ((size_t)y * (size_t)img->width + (size_t)x);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
}

/* Snap to the sub-pixel grid; false if the coordinate is out of range. */
SGL_HIDDEN bool sgl_course_snap(double v, int64_t *out);

/* Appends the non-horizontal edges of polygon v[0..n) to edges (room for n
 * entries), oriented y0 < y1; returns how many, or -1 for a coordinate out
 * of range. */
SGL_HIDDEN int sgl_course_polygon_edges(const softgl_vec2 *v, int n, int face, sgl_course_edge *edges);

/* Row range of pixel centres an edge crosses: centre row j has
 * Y = 256 j + 128 and the edge is active when y0 <= Y < y1 (y_min
 * included, y_max excluded: notes question (c)). */
SGL_HIDDEN void sgl_course_edge_rows(const sgl_course_edge *e, int64_t *first, int64_t *last);

/* The crossing of edge e with pixel-centre row j, as the first column whose
 * centre lies at or right of it: a span entered at crossing a and left at
 * crossing b covers columns [a, b) (notes questions (a), (b)). Exact. */
SGL_HIDDEN int64_t sgl_course_edge_column(const sgl_course_edge *e, int64_t row);

/* The exact crossing of edge e with pixel-centre row j, in pixels (for the
 * trace of polygon fill: the value sgl_course_edge_column rounds). */
SGL_HIDDEN double sgl_course_edge_crossing(const sgl_course_edge *e, int64_t row);

/* Span callback: pixels [x0, x1) of row y, already clipped to the image. */
typedef void (*sgl_course_span_fn)(void *user, int y, int x0, int x1);

/* Even-odd scan-line fill of one polygon, clipped to width x height; calls
 * span() for every non-empty span. Returns the pixel count, or -1 (out of
 * memory or coordinates out of range). */
SGL_HIDDEN long sgl_course_scan_polygon(const softgl_vec2 *v, int n, int width, int height, sgl_course_span_fn span,
                                        void *user);
/* The same, also calling row_fn (unless NULL) for every scanned row with its
 * sorted crossings (softgl_polygon_fill_scanline_trace). */
SGL_HIDDEN long sgl_course_scan_polygon_rows(const softgl_vec2 *v, int n, int width, int height,
                                             sgl_course_span_fn span, void *user, softgl_scan_row_fn row_fn,
                                             void *row_user);

/* ---- hidden-surface removal helpers (hsr_common.c) ---- */

/* Plane A x + B y + C z + D = 0 of a face (Newell's method over all its
 * vertices), oriented with C >= 0 so that the positive side faces the
 * viewer at z = +infinity. */
typedef struct sgl_course_plane {
    double a, b, c, d;
} sgl_course_plane;

SGL_HIDDEN sgl_course_plane sgl_course_face_plane(const softgl_vec3 *v, int n);
static inline double sgl_course_plane_eval(const sgl_course_plane *p, double x, double y, double z)
{
    return p->a * x + p->b * y + p->c * z + p->d;
}
/* Depth of the plane at (x, y); only meaningful for C > 0. */
static inline double sgl_course_plane_z(const sgl_course_plane *p, double x, double y)
{
    return -(p->a * x + p->b * y + p->d) / p->c;
}
/* A face whose plane is (nearly) parallel to the view direction projects to
 * a segment and covers no pixel centre; all three methods skip it. */
SGL_HIDDEN bool sgl_course_face_drawable(const sgl_course_plane *p, const softgl_vec3 *v, int n);

/* The face's projection onto the image plane, for the span generator;
 * returns a malloc'd array of n points or NULL. */
SGL_HIDDEN softgl_vec2 *sgl_course_face_project(const softgl_vec3 *v, int n);

/* Is depth za (face ia) in front of depth zb (face ib)? Larger z is
 * nearer; a tie goes to the later face, like the notes' Z >= ReadZ in list
 * order. Every method decides visibility with this one comparison. */
static inline bool sgl_course_nearer(double za, int ia, double zb, int ib)
{
    return za > zb || (za == zb && ia > ib);
}

#endif
