/* Selectable hidden-surface removal in the pipeline (GL_SOFTGL_hidden_surface,
 * include/softgl/softgl.h; SOFTGL_HSR; docs/HIDDEN_SURFACE.md).
 *
 * With the z-buffer (the default) nothing here runs. With depth sort or
 * scan-line, raster/triangle.c hands every filled triangle -- after
 * clipping, lighting, culling, polygon mode and offset: the window-space
 * triangle the rasterizer would draw -- to sgl_hsr_collect. Depth-tested
 * triangles drawn in one fragment state are kept as a batch; the batch is
 * drawn when that state changes, before any other drawing, clear or
 * framebuffer access (sgl_bins_flush calls sgl_hsr_flush first, and so do
 * glClear, lines and points), and the course's engine (course/hsr.h)
 * decides visibility: depth sort paints the triangles, split into pieces,
 * farthest first with the depth test replaced by that order; scan-line
 * draws on each span only the face it finds visible there.
 *
 * The depth test is replaced, not run: a fragment is kept if it passes the
 * batch's depth function against the value the depth buffer was cleared
 * to (the one thing the z-buffer would compare it with besides the
 * batch's own surfaces), then written with GL_ALWAYS. So the batch must
 * start on a depth buffer known to hold one value everywhere (a full glClear);
 * a batch that does not, or whose state cannot be ordered honestly (depth
 * function other than LESS/LEQUAL, depth writes off, blending, stencil
 * test, an occlusion query), is drawn as the spec draws it -- through the
 * depth buffer, in submission order -- and counted as a fallback with its
 * reason. */
#ifndef SGL_RASTER_HSR_H
#define SGL_RASTER_HSR_H

#include "raster/raster.h"

/* GL_ZBUFFER_SOFTGL (softgl/softgl.h, checked equal in raster/hsr.c),
 * spelled here so that the entry points of api/ that test the method
 * compile against the system's GL headers alone (tests/abi). */
#define SGL_HSR_ZBUFFER 0x19E11

/* Is a method other than the z-buffer chosen? (one compare: the default
 * path pays nothing more) */
static inline bool sgl_hsr_active(const sgl_context *ctx) { return ctx->hsr_method != SGL_HSR_ZBUFFER; }

/* Reasons a batch was drawn by the z-buffer instead (one bit each). */
enum {
    SGL_HSR_FALLBACK_DEPTH_UNKNOWN, /* the depth buffer did not hold its cleared value */
    SGL_HSR_FALLBACK_DEPTH_FUNC,    /* depth function other than LESS/LEQUAL */
    SGL_HSR_FALLBACK_DEPTH_WRITES,  /* depth mask off */
    SGL_HSR_FALLBACK_BLEND,         /* blending: the result depends on submission order */
    SGL_HSR_FALLBACK_STENCIL,       /* stencil ops see the depth test's result */
    SGL_HSR_FALLBACK_QUERY,         /* an occlusion query counts depth-test passes */
    SGL_HSR_FALLBACK_NO_DEPTH,      /* no depth buffer to take the clear value from */
    SGL_HSR_FALLBACK_MEMORY,        /* out of memory */
    SGL_HSR_FALLBACK_CYCLE,         /* depth sort: a cyclic overlap it could not split (unresolved pieces) */
    SGL_HSR_FALLBACK_COUNT
};

/* Counts of one frame (since the last sgl_hsr_frame_end), or of the last
 * batch (sgl_hsr_last_batch). */
typedef struct sgl_hsr_counts {
    long polygons;  /* triangles handed to the method (fallback batches included) */
    long splits;    /* depth sort: pieces cut */
    long swaps;     /* depth sort: faces moved in front of S */
    long unresolved; /* depth sort: pieces painted without a proven order */
    long spans;     /* scan-line: spans drawn */
    long fallbacks; /* batches drawn by the z-buffer */
    long reason[SGL_HSR_FALLBACK_COUNT];
    long batches;
    size_t peak_bytes; /* largest batch storage (triangles, vertices, engine input, spans) */
} sgl_hsr_counts;

/* The method a new context starts with: SOFTGL_HSR, read once. */
SGL_HIDDEN GLenum sgl_hsr_default_method(void);
/* Keep the triangle for the current batch (true), or let the caller draw
 * it now (false: z-buffer, not depth-tested, out of memory, or the batch
 * being drawn). Called only when ctx->hsr_method is not the z-buffer. */
SGL_HIDDEN bool sgl_hsr_collect(sgl_context *ctx, const sgl_raster_prim *p);
/* Draw the pending batch, if any. The depth buffer is no longer known to
 * hold its cleared value afterwards. */
SGL_HIDDEN void sgl_hsr_flush(sgl_context *ctx);
/* glClear cleared the whole depth buffer to `value` (as stored). */
SGL_HIDDEN void sgl_hsr_depth_cleared(sgl_context *ctx, uint32_t value);
/* A frame ends (glFlush, glFinish, a swap): with SOFTGL_DEBUG=1 print its
 * line if it drew depth-tested triangles, then start counting the next. */
SGL_HIDDEN void sgl_hsr_frame_end(sgl_context *ctx);
SGL_HIDDEN void sgl_hsr_free(sgl_context *ctx);

/* Is a held batch being drawn (its triangles come to the rasterizer a
 * second time: SOFTGL_EXPORT recorded them when they were submitted)? */
SGL_HIDDEN bool sgl_hsr_replaying(const sgl_context *ctx);

/* While a sorted batch is drawn, fragments go through this filter before
 * fragment/ (raster/triangle.c): only the fragments the method gives the
 * triangle stay. */
static inline bool sgl_hsr_filtering(const sgl_context *ctx) { return ctx->hsr_filtering; }
SGL_HIDDEN void sgl_hsr_filter(sgl_context *ctx, sgl_frag_batch *b);

/* Tests and bench: counts of the last batch drawn and of the frame so far;
 * the reason's name as the debug line prints it. */
SGL_HIDDEN sgl_hsr_counts sgl_hsr_last_batch(const sgl_context *ctx);
SGL_HIDDEN sgl_hsr_counts sgl_hsr_frame_counts(const sgl_context *ctx);
SGL_HIDDEN const char *sgl_hsr_reason_name(int reason);

#endif
