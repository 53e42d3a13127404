/* Clipping in homogeneous clip space (GL 2.1 spec 2.12). */
#ifndef SGL_CLIP_H
#define SGL_CLIP_H

#include "state/context.h"

/* Frustum planes are bits 0..5, user planes 6..11. */
#define SGL_CLIP_FRUSTUM_XY 0x0fu
#define SGL_CLIP_FRUSTUM_Z 0x30u
#define SGL_CLIP_USER_SHIFT 6
#define SGL_CLIP_MAX_VERTS (3 + 12)
/* A vertex with a non-finite clip coordinate: its primitive is dropped
 * (the spec gives such input no meaning; it must only never crash). */
#define SGL_CLIP_INVALID (1u << 31)

/* Signed distance of v from clip plane `plane` (>= 0 inside). */
SGL_HIDDEN float sgl_clip_distance(const sgl_context *ctx, const sgl_vertex *v, int plane);
/* Vertex on the segment a->b at parameter t, every attribute interpolated
 * (the user varyings: the first ctx->program.vertex_varyings). */
SGL_HIDDEN void sgl_clip_lerp(const sgl_context *ctx, sgl_vertex *out, const sgl_vertex *a, const sgl_vertex *b,
                              float t);
/* Sutherland–Hodgman clipping of the convex polygon in[0..n-1] against the
 * planes in `planes`. Each vertex's `edge` flag is the boundary flag of the
 * edge that starts at it; edges created along a clip plane are boundary
 * edges (spec 2.12). Returns the number of output vertices written to out
 * (0 if nothing is left). */
SGL_HIDDEN int sgl_clip_polygon(const sgl_context *ctx, unsigned planes, const sgl_vertex *const *in, int n,
                                sgl_vertex *out);
/* Clip segment a-b; false if nothing remains. */
SGL_HIDDEN bool sgl_clip_line(const sgl_context *ctx, unsigned planes, sgl_vertex *a, sgl_vertex *b);

#endif
