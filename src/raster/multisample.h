/* Multisample rasterization (GL 2.1 spec 3.2.1, 3.3.3, 3.4.4, 3.5.6):
 * while sgl_multisampling(ctx) (fragment/multisample.h), each primitive
 * produces a fragment for every pixel one of whose sample points
 * (sgl_sample_offset16) lies inside it, with the mask of those samples.
 * Colours and texture coordinates are evaluated once, at the pixel centre;
 * depth at each sample (fragment/ evaluates the z plane there). Point, line
 * and polygon antialiasing (POINT_SMOOTH ...) are ignored meanwhile. */
#ifndef SGL_RASTER_MULTISAMPLE_H
#define SGL_RASTER_MULTISAMPLE_H

#include "fragment/multisample.h"
#include "raster/interp.h"

/* A triangle snapped to the sub-pixel grid (X, Y as raster/triangle.c
 * snaps them, doubled signed area area2 != 0) with its attribute planes:
 * the same exact integer edge test as single-sample rasterization, made
 * at the sample points instead of the pixel centre (3.5.6). */
SGL_HIDDEN void sgl_raster_ms_triangle(sgl_context *ctx, const sgl_raster_prim *p, const sgl_interp *ip,
                                       const int64_t X[3], const int64_t Y[3], int64_t area2);
/* 3.4.4: the rectangle of width `width` centred on the segment, its short
 * sides through the end points. */
SGL_HIDDEN void sgl_raster_ms_line(sgl_context *ctx, const sgl_raster_prim *p, float width);
/* Bit s set when sample s of pixel (px, py) lies inside the point region of
 * 3.3.3: the circle of diameter `size` centred on (x, y), or (point
 * sprites) the square of side `size`. */
SGL_HIDDEN unsigned sgl_raster_ms_point_mask(float x, float y, float size, bool square, int px, int py);

#endif
