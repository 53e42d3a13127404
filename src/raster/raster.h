/* Rasterization (DESIGN.md, raster/; GL 2.1 spec chapter 3): points, lines
 * and polygons in window coordinates become fragments for fragment/. The
 * vertices' win[] (x, y, z, 1/w) must be set; colours are read from
 * color[color_index] (and spec[color_index]); `flat`, when not NULL, gives
 * the colours of every fragment (flat shading, spec 2.14.7). */
#ifndef SGL_RASTER_H
#define SGL_RASTER_H

#include "state/context.h"
#include "fragment/fragment.h"

/* Sub-pixel precision of vertex positions (GL_SUBPIXEL_BITS). */
#define SGL_SUBPIXEL_BITS 8
#define SGL_SUBPIXEL_ONE (1 << SGL_SUBPIXEL_BITS)

typedef struct sgl_raster_prim {
    const sgl_vertex *v[3];
    const sgl_vertex *flat;
    int color_index;        /* 0 front colours, 1 back colours */
    bool front_facing;
    float z_offset;         /* polygon offset, added to window z */
    sgl_rect bounds;        /* pixels the primitive may produce: [x0,x1) x [y0,y1) */
} sgl_raster_prim;

/* The context's fragment batch, emptied, for a primitive's fragments:
 * every producer says whether they come from a polygon (polygon stipple
 * applies, 3.5.2) and whether they carry coverage (3.12). */
static inline sgl_frag_batch *sgl_raster_batch_start(sgl_context *ctx, bool front_facing, bool polygon,
                                                     bool antialiased)
{
    sgl_frag_batch *b = &ctx->frag_batch;
    b->n = 0;
    b->front_facing = front_facing;
    b->polygon = polygon;
    b->antialiased = antialiased;
    b->multisample = false;
    b->shaded = false;
    b->more_color = NULL;
    return b;
}

SGL_HIDDEN void sgl_raster_triangle(sgl_context *ctx, const sgl_raster_prim *p);
/* *stipple_counter carries the line stipple position across the segments
 * of a strip (spec 3.4.2); NULL restarts the pattern. */
SGL_HIDDEN void sgl_raster_line(sgl_context *ctx, const sgl_raster_prim *p, unsigned *stipple_counter);
SGL_HIDDEN void sgl_raster_point(sgl_context *ctx, const sgl_raster_prim *p);

/* The triangles drawn between these two calls are the pieces of one
 * polygon (a quad's two, a GL_POLYGON's fan): with GL_POLYGON_SMOOTH its
 * coverage is of the whole polygon, not of each piece (spec 3.5.3;
 * raster/smooth_polygon.c). No effect without GL_POLYGON_SMOOTH. */
SGL_HIDDEN void sgl_raster_polygon_begin(sgl_context *ctx);
SGL_HIDDEN void sgl_raster_polygon_end(sgl_context *ctx);
/* An antialiased triangle with its attribute planes: collected until
 * sgl_raster_polygon_end, or drawn at once outside a polygon. */
struct sgl_interp;
SGL_HIDDEN void sgl_raster_smooth_piece(sgl_context *ctx, const sgl_raster_prim *p, const struct sgl_interp *ip);
SGL_HIDDEN void sgl_raster_smooth_polygon_free(sgl_context *ctx);

/* Signed doubled area of the triangle after snapping to the sub-pixel grid
 * (positive: counter-clockwise in window coordinates). The course's
 * back-face test (Part II, "Backface removal") in its 2D form. */
SGL_HIDDEN int64_t sgl_raster_snapped_area2(const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *c);
SGL_HIDDEN int64_t sgl_raster_snap(float window_coord);

#endif
