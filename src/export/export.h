/* Vector export of each frame (SOFTGL_EXPORT=PATH; docs/EXPORT.md).
 *
 * With SOFTGL_EXPORT unset ctx->export_rec stays NULL and the pipeline pays
 * one NULL test per primitive, clear and frame end. When it is set, every
 * primitive the rasterizer is handed (window-space triangles after
 * clipping, lighting, culling and polygon mode; lines; points) is recorded
 * with its colours (export_record.c); at the frame's end (SwapBuffers,
 * glFinish, glFlush on a front buffer) the depth-tested triangles are
 * ordered back to front by the course's depth sort (course/hsr.h), lines and
 * points are placed among them, and the page is written through cairo,
 * loaded with dlopen only then (export_cairo.c): SVG, PDF, PS or EPS by the
 * file name's extension. */
#ifndef SGL_EXPORT_EXPORT_H
#define SGL_EXPORT_EXPORT_H

#include "raster/raster.h"

/* A recorder when SOFTGL_EXPORT names a file (read once), else NULL. */
SGL_HIDDEN struct sgl_export *sgl_export_create(void);
SGL_HIDDEN void sgl_export_free(struct sgl_export *e);

/* The rasterizer's inputs, recorded (only called when ctx->export_rec). */
SGL_HIDDEN void sgl_export_triangle(sgl_context *ctx, const sgl_raster_prim *p);
SGL_HIDDEN void sgl_export_line(sgl_context *ctx, const sgl_raster_prim *p);
SGL_HIDDEN void sgl_export_point(sgl_context *ctx, const sgl_raster_prim *p);
/* A pixel rectangle's fragments (glBitmap, glDrawPixels, glCopyPixels:
 * api/gl_pixels.c), each at most once, between begin and end: an image. */
SGL_HIDDEN void sgl_export_image_begin(sgl_context *ctx);
SGL_HIDDEN void sgl_export_image_pixel(sgl_context *ctx, int x, int y, const float rgba[4]);
SGL_HIDDEN void sgl_export_image_end(sgl_context *ctx);
/* glClear with this mask (after its own checks). */
SGL_HIDDEN void sgl_export_clear(sgl_context *ctx, GLbitfield mask);
/* A frame ends: write the page if anything was drawn or cleared since the
 * last one. */
SGL_HIDDEN void sgl_export_frame_end(sgl_context *ctx);

/* ---- between the recorder and the writer ---- */

/* A vertex on the page: window x, y (GL's, y up), window z, 1/w for
 * perspective-correct colour, and the colour (clamped, alpha 1 unless
 * blended). */
typedef struct sgl_export_vertex {
    double x, y, z;
    double q;
    float rgba[4];
} sgl_export_vertex;

enum { SGL_EXPORT_POLYGON, SGL_EXPORT_LINE, SGL_EXPORT_POINT, SGL_EXPORT_IMAGE };

/* An image: the window pixels [x, x + w) x [y, y + h), rows bottom up,
 * 8-bit RGBA, alpha 0 where the rectangle drew no fragment. */
typedef struct sgl_export_image {
    int x, y, w, h;
    unsigned char *rgba;
} sgl_export_image;

/* One thing to paint, in painting order: a convex polygon (smooth when its
 * vertex colours differ), a line segment, a point, an image. */
typedef struct sgl_export_op {
    int kind;
    int first, n;        /* vertices in the page's array */
    bool smooth;         /* polygon: colours interpolated; point: round */
    float width;         /* line width, point size (pixels) */
    GLushort stipple;    /* line stipple pattern, 0xffff when off */
    int stipple_factor;
    const sgl_export_image *image;
} sgl_export_op;

typedef struct sgl_export_page {
    double x, y, width, height;  /* the viewport in window coordinates */
    bool cleared;
    float clear[4];
    const sgl_export_op *ops;
    int nops;
    const sgl_export_vertex *verts;
    double tolerance;            /* SVG: largest colour error of a flat piece of a smooth polygon (0..1) */
} sgl_export_page;

typedef struct sgl_export_stats {
    long polygons, shaded, pieces, lines, points, images;
} sgl_export_stats;

/* Write the page to path (format from its extension). 0, or -1 with a
 * reason in *why. */
SGL_HIDDEN int sgl_export_write(const char *path, const sgl_export_page *page, sgl_export_stats *st,
                                const char **why);

#endif
