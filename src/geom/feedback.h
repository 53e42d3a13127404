/* Feedback and selection (GL 2.1 spec 5.2, 5.3): where primitives go
 * instead of raster/ when the render mode is not GL_RENDER. Called by
 * geom/primitive.c after clipping, the window transform, facing, culling
 * and the polygon mode; the vertices' win[] are set. */
#ifndef SGL_GEOM_FEEDBACK_H
#define SGL_GEOM_FEEDBACK_H

#include "state/context.h"

SGL_HIDDEN void sgl_feedback_point(sgl_context *ctx, const sgl_vertex *v);
/* reset: the line stipple counter is reset for this segment (spec 3.4.2),
 * reported as GL_LINE_RESET_TOKEN. */
SGL_HIDDEN void sgl_feedback_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, bool reset);
/* A polygon piece of n vertices (a triangle after clipping), in polygon
 * mode `mode` of its face; colours from color[color_index]; z_offset is the
 * polygon offset (added to window z, spec 3.5.5). */
SGL_HIDDEN void sgl_feedback_polygon(sgl_context *ctx, const sgl_vertex *const *v, int n, int color_index,
                                     GLenum mode, float z_offset);

/* glBitmap (GL_BITMAP_TOKEN), glDrawPixels (GL_DRAW_PIXEL_TOKEN) and
 * glCopyPixels (GL_COPY_PIXEL_TOKEN) when the render mode is not
 * GL_RENDER, instead of drawing: in feedback mode the token and the
 * current raster position as a vertex, if it is valid (spec 5.3); in
 * selection mode nothing (the raster position made its hit when it was
 * set; Mesa agrees). */
SGL_HIDDEN void sgl_feedback_pixels(sgl_context *ctx, GLenum token);
/* glRasterPos/glWindowPos: in selection mode a valid raster position is a
 * hit at its window z (spec 5.2). */
SGL_HIDDEN void sgl_select_raster_pos(sgl_context *ctx);

/* Selection (spec 5.2): write the pending hit record, if any. */
SGL_HIDDEN void sgl_select_flush_hit(sgl_context *ctx);

#endif
