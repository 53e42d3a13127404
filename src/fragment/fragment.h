/* The per-fragment stage (DESIGN.md, fragment/; GL 2.1 spec chapter 4.1):
 * raster/ produces batches of fragments, this stage applies fog, colour
 * sum, alpha, stencil and depth tests (the course's z-buffer), blending,
 * logic op and the colour mask, and writes the framebuffer. */
#ifndef SGL_FRAGMENT_H
#define SGL_FRAGMENT_H

#include "state/context.h"
#include "fragment/fragment_batch.h"



/* Which optional inputs the fragment stage will read for the current
 * state, so raster/ interpolates only those. */
typedef struct sgl_frag_needs {
    bool spec;
    bool fog;
    unsigned tex_units;        /* bit u: texture unit u is active */
} sgl_frag_needs;

SGL_HIDDEN sgl_frag_needs sgl_fragment_needs(const sgl_context *ctx);
/* Run the batch through the per-fragment operations and reset it. */
SGL_HIDDEN void sgl_fragment_flush(sgl_context *ctx, sgl_frag_batch *b);

/* True when the current state lets primary-colour-only primitives be
 * drawn by raster/'s tile kernels (raster/bins.h): no fog, colour sum,
 * alpha, stencil or logic op, no active occlusion query, all channels
 * written, one 8-bit RGBA-like colour buffer (blending allowed, and
 * texturing on unit 0 only). */
SGL_HIDDEN bool sgl_fragment_binnable(const sgl_context *ctx, const sgl_frag_needs *needs);

/* The depth (and stencil) comparison `func` of a against b (spec 4.1.5,
 * 4.1.6). */
static inline bool sgl_fragment_compare(GLenum func, uint32_t a, uint32_t b)
{
    switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < b;
    case GL_EQUAL: return a == b;
    case GL_LEQUAL: return a <= b;
    case GL_GREATER: return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL: return a >= b;
    default: return true; /* GL_ALWAYS */
    }
}
/* Blending (spec 4.1.8) of source c with destination d, in place: factors
 * and equations [0] RGB, [1] alpha, constant colour cc; clamped. */
SGL_HIDDEN void sgl_fragment_blend_with(const GLenum src[2], const GLenum dst[2], const GLenum eq[2], const float cc[4],
                                        float c[4], const float d[4]);

/* The blend constant colour as blending uses it: at the colour buffer's
 * 8-bit precision, as llvmpipe's blend does. */
SGL_HIDDEN void sgl_fragment_blend_constant(const sgl_fragment_state *fs, float cc[4]);

/* The region fragments may be written to: framebuffer ∩ scissor, as
 * [x0,x1) x [y0,y1). Empty when no framebuffer is bound. */
typedef struct sgl_rect {
    int x0, y0, x1, y1;
} sgl_rect;
SGL_HIDDEN sgl_rect sgl_fragment_bounds(const sgl_context *ctx);
/* r ∩ the box (x, y, w, h) of GL's glScissor/glViewport form; an empty
 * result keeps x0 == x1 or y0 == y1. */
static inline sgl_rect sgl_rect_clip_box(sgl_rect r, const int box[4])
{
    r.x0 = SGL_MAX(r.x0, box[0]);
    r.y0 = SGL_MAX(r.y0, box[1]);
    r.x1 = SGL_MIN(r.x1, box[0] + box[2]);
    r.y1 = SGL_MIN(r.y1, box[1] + box[3]);
    if (r.x1 < r.x0) r.x1 = r.x0;
    if (r.y1 < r.y0) r.y1 = r.y0;
    return r;
}

/* Depth value of window z in [0,1] for a buffer with `bits` bits (spec 2.11.1:
 * z_w scaled by 2^m - 1). */
SGL_HIDDEN uint32_t sgl_depth_from_float(double z, int bits);

#endif
