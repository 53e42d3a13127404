/* softgl course module: the raster algorithms of Part II of the course
 * notes ("Basics of Computer Graphics"), as a small public C API of
 * libsoftgl, so each algorithm can be run, drawn and tested on its own.
 *
 * Every function works on a softgl_image: width x height RGBA8 pixels,
 * ROW 0 IS THE BOTTOM ROW (y grows upwards, as in the notes' figures and in
 * GL window coordinates), so pixel (x, y) is at pixels[4 * (y * width + x)].
 * Writes outside the image are clipped (ignored), so figures may run off
 * the edge.
 *
 * Sampling: pixel (i, j) is the unit square [i, i+1) x [j, j+1); area
 * algorithms (polygon fill, hidden-surface removal) sample it at its centre
 * (i + 1/2, j + 1/2), exactly like GL (spec 3.5.1) and softgl's GL
 * rasterizer. Line and circle algorithms take integer end points / centres,
 * which name pixels directly, as in the notes.
 *
 * docs/COURSE_ALGORITHMS.md describes each algorithm, how it relates to the
 * notes, and where the notes were corrected. */
#ifndef SOFTGL_COURSE_H
#define SOFTGL_COURSE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define SOFTGL_COURSE_API __attribute__((visibility("default")))
#else
#define SOFTGL_COURSE_API
#endif

/* ---- images --------------------------------------------------------------- */

typedef struct softgl_rgba8 {
    uint8_t r, g, b, a;
} softgl_rgba8;

typedef struct softgl_image {
    int width, height;
    uint8_t *pixels; /* width * height * 4 bytes, row 0 at the bottom */
} softgl_image;

/* Allocates zeroed pixels; returns 0 on success, -1 if out of memory or the
 * size is not positive. */
SOFTGL_COURSE_API int softgl_image_init(softgl_image *img, int width, int height);
SOFTGL_COURSE_API void softgl_image_free(softgl_image *img);
SOFTGL_COURSE_API void softgl_image_clear(softgl_image *img, softgl_rgba8 colour);
/* Out-of-range writes are ignored; out-of-range reads return {0,0,0,0}. */
SOFTGL_COURSE_API void softgl_image_set(softgl_image *img, int x, int y, softgl_rgba8 colour);
SOFTGL_COURSE_API softgl_rgba8 softgl_image_get(const softgl_image *img, int x, int y);

/* ---- lines (notes: "Drawing a line") ---------------------------------------- */

/* Both draw from (x0, y0) to (x1, y1), both end points included, in all
 * eight octants: the major axis is stepped by one pixel from P0 towards P1.
 * DDA: minor = Round(exact minor coordinate), Round(v) = floor(v + 1/2), so
 *   an exact tie goes to the larger minor coordinate.
 * Bresenham: the notes' integer decision variable d0 = 2dy - dx,
 *   d >= 0 -> step the minor axis; an exact tie (d == 0) therefore steps the
 *   minor axis, i.e. goes towards P1.
 * They agree except at exact ties on lines whose minor coordinate decreases
 * from P0 to P1. Return the number of pixels visited (max(|dx|,|dy|) + 1). */
SOFTGL_COURSE_API int softgl_line_dda(softgl_image *img, int x0, int y0, int x1, int y1, softgl_rgba8 colour);
SOFTGL_COURSE_API int softgl_line_bresenham(softgl_image *img, int x0, int y0, int x1, int y1,
                                            softgl_rgba8 colour);

/* Pixel-list forms for teaching and tests: write at most max pixels as
 * (x, y) pairs into xy[2*max], return the total number of pixels. */
SOFTGL_COURSE_API int softgl_line_dda_pixels(int x0, int y0, int x1, int y1, int *xy, int max);
SOFTGL_COURSE_API int softgl_line_bresenham_pixels(int x0, int y0, int x1, int y1, int *xy, int max);

/* Step traces, the notes' tables: one entry per pixel in drawing order with
 * the value the algorithm held there. DDA: `exact`, the unrounded minor
 * coordinate (y_i of the notes for x-major lines, x for y-major ones) that
 * Round() turned into the pixel. Bresenham: `d`, the decision variable d_i
 * at P_i that chooses P_{i+1} (for y-major lines with the roles of x and y
 * exchanged; at the end point, the value after the last step). Write at
 * most max steps (steps may be NULL with max 0), return the total number. */
typedef struct softgl_dda_step {
    int x, y;
    double exact;
} softgl_dda_step;
typedef struct softgl_bresenham_step {
    int x, y;
    int64_t d;
} softgl_bresenham_step;
SOFTGL_COURSE_API int softgl_line_dda_trace(int x0, int y0, int x1, int y1, softgl_dda_step *steps, int max);
SOFTGL_COURSE_API int softgl_line_bresenham_trace(int x0, int y0, int x1, int y1, softgl_bresenham_step *steps,
                                                  int max);

/* ---- circle (notes: "Drawing a circle") -------------------------------------- */

/* The circle X^2 + Y^2 = R^2 of Cartesian radius R (in units of the pixel
 * HEIGHT) centred on pixel (cx, cy), on a device whose pixels have aspect
 * a = p/q (width/height, p, q > 0). In pixel coordinates it is the curve
 * f(x, y) = p^2 x^2 + q^2 y^2 - q^2 R^2 = 0 (notes (7)): an ellipse of
 * half-width qR/p pixels and half-height R pixels. Midpoint algorithm with
 * the notes' 4*f(A) recurrence (corrected, see circle.c); eight-way symmetry
 * when p == q, four-way otherwise. Returns the number of pixels written in
 * the first quadrant arc (x >= 0, y >= 0), or -1 for bad arguments. */
SOFTGL_COURSE_API int softgl_circle_midpoint(softgl_image *img, int cx, int cy, int R, int p, int q,
                                             softgl_rgba8 colour);
/* The first-quadrant arc from (0, R) to (~qR/p, 0) relative to the centre,
 * in drawing order, as (x, y) pairs; returns the number of pixels. */
SOFTGL_COURSE_API int softgl_circle_midpoint_arc(int R, int p, int q, int *xy, int max);
/* The trace of the walk, relative to the centre, in drawing order: the pixel,
 * its region (1: the notes' T/S choice, 2: U/S) and the decision variable
 * held there, f = 4 f(A) in region 1 and 4 f(B) in region 2, which chooses
 * the next pixel. For p == q only the walked octant (0, R) .. (x <= y) is
 * traced (the rest of the arc is its mirror image, with no decision of its
 * own); for p != q the whole first-quadrant arc. Writes at most max steps,
 * returns the total number, or -1 for bad arguments. */
typedef struct softgl_circle_step {
    int x, y;
    int region;
    int64_t f;
} softgl_circle_step;
SOFTGL_COURSE_API int softgl_circle_midpoint_trace(int R, int p, int q, softgl_circle_step *steps, int max);

/* ---- flood fill (notes: "Flood fill algorithm") -------------------------------- */

/* Boundary fill from seed (x, y): every pixel reachable from the seed
 * through 4- (resp. 8-) neighbours whose colour is neither `boundary` nor
 * `fill` is set to `fill` (the notes' FloodFill with black = boundary,
 * gray = fill). Uses an explicit heap stack of spans, never recursion.
 * Returns the number of pixels filled, or -1 if out of memory. */
SOFTGL_COURSE_API long softgl_flood_fill4(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill);
SOFTGL_COURSE_API long softgl_flood_fill8(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill);
/* The same fill (connectivity 4 or 8) telling trace, if not NULL, every run
 * [x0, x1) of row y as it is filled, in fill order, with the number of
 * seeds then pending on the stack. Returns the number of pixels filled, or
 * -1 if out of memory or connectivity is neither 4 nor 8. */
typedef void (*softgl_flood_span_fn)(void *user, int y, int x0, int x1, long pending);
SOFTGL_COURSE_API long softgl_flood_fill_trace(softgl_image *img, int x, int y, softgl_rgba8 boundary,
                                               softgl_rgba8 fill, int connectivity, softgl_flood_span_fn trace,
                                               void *user);

/* ---- polygon fill (notes: "Filling polygons") --------------------------------- */

typedef struct softgl_vec2 {
    double x, y;
} softgl_vec2;

/* Scan-line fill of a simple or self-intersecting, convex or concave
 * polygon with the even-odd rule and the notes' convention (a)-(d): a pixel
 * centre exactly on an edge belongs to the polygon only on a left or bottom
 * edge; y_min vertices included, y_max excluded; bottom horizontal edges
 * drawn, top ones omitted. Vertices are snapped to 1/256 pixel (like
 * softgl's GL rasterizer) and |x|, |y| must stay below 2^20. Returns the
 * number of pixels written (inside the image), or -1 if out of memory. */
SOFTGL_COURSE_API long softgl_polygon_fill_scanline(softgl_image *img, const softgl_vec2 *v, int n,
                                                    softgl_rgba8 colour);
/* The same fill telling trace (if not NULL) every scanned row y, bottom up,
 * with its n crossings sorted left to right (the notes' steps 1 and 2):
 * exact[i], the crossing's x in pixels, and column[i], the first column
 * whose centre is at or right of it; the row's spans are [column[0],
 * column[1]), [column[2], column[3]), ... before clipping to the image. */
typedef void (*softgl_scan_row_fn)(void *user, int y, int n, const double *exact, const int64_t *column);
SOFTGL_COURSE_API long softgl_polygon_fill_scanline_trace(softgl_image *img, const softgl_vec2 *v, int n,
                                                          softgl_rgba8 colour, softgl_scan_row_fn trace,
                                                          void *user);

/* ---- colour models (notes: "Color in Computer Graphics") ----------------------- */

typedef struct softgl_rgb {
    double r, g, b;
} softgl_rgb; /* each in [0, 1] */
typedef struct softgl_cmy {
    double c, m, y;
} softgl_cmy; /* each in [0, 1] */
typedef struct softgl_hsv {
    double h, s, v;
} softgl_hsv; /* h in degrees [0, 360): 0 red, 120 green, 240 blue; s, v in [0, 1] */
typedef struct softgl_xyz {
    double X, Y, Z;
} softgl_xyz; /* CIE 1931 tristimulus values */
typedef struct softgl_xyY {
    double x, y, Y;
} softgl_xyY; /* chromaticity (x, y) and luminance Y */

SOFTGL_COURSE_API softgl_cmy softgl_rgb_to_cmy(softgl_rgb c);
SOFTGL_COURSE_API softgl_rgb softgl_cmy_to_rgb(softgl_cmy c);
SOFTGL_COURSE_API softgl_hsv softgl_rgb_to_hsv(softgl_rgb c);
SOFTGL_COURSE_API softgl_rgb softgl_hsv_to_rgb(softgl_hsv c);
/* Chromaticity coordinates x = X/(X+Y+Z), y = Y/(X+Y+Z), z = 1 - x - y.
 * Black (X+Y+Z == 0) has no chromaticity: x = y = z = 0 is returned and
 * the function returns -1 (0 otherwise). */
SOFTGL_COURSE_API int softgl_chromaticity(softgl_xyz c, double *x, double *y, double *z);
SOFTGL_COURSE_API softgl_xyY softgl_xyz_to_xyY(softgl_xyz c);
SOFTGL_COURSE_API softgl_xyz softgl_xyY_to_xyz(softgl_xyY c);

/* One of the conversions above on n triples: in and out are 3 * n doubles
 * (the structs' members in order; in == out is allowed). Returns 0, or -1
 * for an unknown op. */
typedef enum softgl_colour_op {
    SOFTGL_RGB_TO_CMY = 1,
    SOFTGL_CMY_TO_RGB,
    SOFTGL_RGB_TO_HSV,
    SOFTGL_HSV_TO_RGB,
    SOFTGL_XYZ_TO_XYY,
    SOFTGL_XYY_TO_XYZ
} softgl_colour_op;
SOFTGL_COURSE_API int softgl_colour_convert(softgl_colour_op op, const double *in, double *out, size_t n);

/* ---- hidden-surface removal (notes: "Hidden surface removal") ------------------- */

typedef struct softgl_vec3 {
    double x, y, z;
} softgl_vec3;

/* A planar polygon with a flat colour. The scene is given after an
 * orthographic projection along z: (x, y) are image coordinates in pixels
 * (sampled at pixel centres as in polygon fill), and z grows TOWARDS the
 * viewer (larger z is nearer, as in the notes' z-buffer test Z >= ReadZ).
 * Vertices are counter-clockwise when the face is seen from its outside. */
typedef struct softgl_polygon3 {
    const softgl_vec3 *v;
    int n;
    softgl_rgba8 colour;
} softgl_polygon3;

/* Back-face removal: N = k x l with k = X1X2, l = X2X3 (the first three
 * vertices), v = the vector from X1 to the viewer; the face is invisible
 * iff <N, v> <= 0. The viewer is homogeneous: w == 0 is a direction
 * (orthographic view, e.g. (0, 0, 1, 0) for this module's projection),
 * w != 0 the point (x/w, y/w, z/w). visible[i] is set to 1 or 0; returns
 * the number of visible faces. */
SOFTGL_COURSE_API int softgl_hsr_backface(const softgl_polygon3 *polys, int n, double vx, double vy, double vz,
                                          double vw, unsigned char *visible);
/* The same, also storing <N, v> of face i in dot[i] (if dot is not NULL;
 * 0 for a face of fewer than three vertices). */
SOFTGL_COURSE_API int softgl_hsr_backface_trace(const softgl_polygon3 *polys, int n, double vx, double vy,
                                                double vz, double vw, unsigned char *visible, double *dot);

typedef struct softgl_depth_sort_stats {
    int swaps;      /* faces moved in front of S (step 3) */
    int splits;     /* faces divided by another face's plane */
    int drawn;      /* pieces painted */
    int unresolved; /* pieces painted without a proven order (0 on sane input) */
} softgl_depth_sort_stats;

/* The three hidden-surface methods draw the polygons over the image's
 * current contents (clear it to the background first, as the notes do) and
 * produce the same image: at every pixel centre the nearest covering face,
 * a tie in depth going to the later face in the list. Return 0, or -1 if
 * out of memory. */
/* Newell-Newell-Sancha depth sort (painter's algorithm) with the notes'
 * tests (a)-(e), swapping, and splitting of cyclic/interpenetrating faces. */
SOFTGL_COURSE_API int softgl_hsr_depth_sort(softgl_image *img, const softgl_polygon3 *polys, int n,
                                            softgl_depth_sort_stats *stats);
/* Scan-line algorithm with the notes' edge list (LE), face list (LF) with
 * plane coefficients and in-out flags, and active edge list (LAE). */
SOFTGL_COURSE_API int softgl_hsr_scanline(softgl_image *img, const softgl_polygon3 *polys, int n);
/* The same telling trace (if not NULL) every piece [x0, x1) of row y it
 * paints, rows bottom up and each row left to right: how many faces had
 * their in-out flag set there and which face (index in polys) was drawn. */
typedef void (*softgl_hsr_span_fn)(void *user, int y, int x0, int x1, int faces_in, int face);
SOFTGL_COURSE_API int softgl_hsr_scanline_trace(softgl_image *img, const softgl_polygon3 *polys, int n,
                                                softgl_hsr_span_fn trace, void *user);
/* z-buffer: one depth per pixel, faces in list order, written if Z >= ReadZ. */
SOFTGL_COURSE_API int softgl_hsr_zbuffer(softgl_image *img, const softgl_polygon3 *polys, int n);
/* The same with the caller's depth buffer, width * height doubles, row 0 at
 * the bottom like the image: on return the depth of the drawn face at every
 * pixel centre, -infinity where none is (the background). */
SOFTGL_COURSE_API int softgl_hsr_zbuffer_depth(softgl_image *img, const softgl_polygon3 *polys, int n,
                                               double *depth);

#ifdef __cplusplus
}
#endif

#endif
