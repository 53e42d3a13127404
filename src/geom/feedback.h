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

/* The token and one vertex of a raster position (glBitmap, glDrawPixels,
 * glCopyPixels: GL_BITMAP_TOKEN, ...) for those commands once they exist:
 * v holds the raster position's window coordinates, colour and texture
 * coordinates. */
SGL_HIDDEN void sgl_feedback_raster_token(sgl_context *ctx, GLenum token, const sgl_vertex *v);

/* Selection (spec 5.2): write the pending hit record, if any. */
SGL_HIDDEN void sgl_select_flush_hit(sgl_context *ctx);

#endif
