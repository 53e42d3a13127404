/* Deferred, binned rasterization (DESIGN.md, "The seam for speed"; issue
 * 14). Primitives whose state the tile kernels cover are not drawn when
 * they are submitted: their set-up records (integer edge functions on the
 * snapped sub-pixel grid, attribute planes, a pointer to an immutable
 * snapshot of the state they need) are appended to the bins of the 64x64
 * tiles their box touches, and glClear is recorded the same way. The bins
 * run at the next flush point; each tile runs its own commands in
 * submission order, one thread per tile at a time, so every pixel sees the
 * same sequence of operations whatever the thread count, and the image is
 * identical for any SOFTGL_THREADS.
 *
 * Flush points (sgl_bins_flush): anything that reads or writes the
 * framebuffer outside the bins (the general fragment path, pixel
 * transfers, accumulation, readback, copies), glFlush/glFinish, swaps, a
 * change of current context or of the bound framebuffer, and anything that
 * frees or reallocates memory a bin may point at (framebuffer resize,
 * texture images, renderbuffers). */
#ifndef SGL_BINS_H
#define SGL_BINS_H

#include "state/context.h"
#include "fb/framebuffer.h"
#include "fragment/fragment.h"
#include "texture/texture.h"

#define SGL_TILE_SHIFT 6
#define SGL_TILE_SIZE (1 << SGL_TILE_SHIFT)

/* What a binned command writes and how: captured when it is binned. */
typedef struct sgl_bin_target {
    uint8_t *color;            /* colour buffer pixel (0,0) (4 bytes per pixel) */
    ptrdiff_t color_stride;
    int shift[4];              /* bit position of R, G, B, A in the little-endian pixel word */
    uint32_t *depth;           /* NULL: no depth test */
    int depth_width;           /* row length of the depth (and stencil) buffer */
    GLenum depth_func;
    bool depth_write;
    double depth_max;          /* 2^bits - 1 */
    /* Blending (spec 4.1.8), when `blend`: factors and equations for RGB
     * and alpha, the constant colour at the buffer's 8-bit precision. */
    bool blend;
    GLenum blend_src[2], blend_dst[2], blend_eq[2]; /* [0] RGB, [1] alpha */
    float blend_color[4];
    /* Texturing (texture/texture.h: unit 0, one level, MODULATE/REPLACE),
     * when `textured`; the object stays as it is until the bins run
     * (every change to it flushes them). */
    bool textured;
    sgl_texture_lookup tex;
} sgl_bin_target;

/* One triangle in the fast state (primary colour only). Edge i covers
 * pixel (px, py) when c[i] + a[i]*px + b[i]*py >= 0 (raster/triangle.c
 * derives these from the fill convention). Planes are evaluated at pixel
 * centres: v(x, y) = v0 + dvdx * x + dvdy * y with x = px + 0.5. */
typedef struct sgl_bin_tri {
    int64_t a[3], b[3], c[3];
    int x0, y0, x1, y1;        /* pixel box, inclusive, inside the bounds */
    const sgl_bin_target *target;
    bool perspective, flat;
    float z0, dzdx, dzdy;
    float w0, dwdx, dwdy;      /* 1/w, when perspective */
    float c0[4], dcdx[4], dcdy[4];
    float flat_color[4];
    float t0[3], dtdx[3], dtdy[3]; /* s, t, q of unit 0 (s/w, t/w, q/w when perspective) */
} sgl_bin_tri;

/* A glClear of a rectangle. */
typedef struct sgl_bin_clear {
    sgl_rect rect;
    uint8_t *color;            /* NULL: colour not cleared */
    ptrdiff_t color_stride;
    uint32_t color_value;      /* the clear colour as stored */
    uint32_t *depth;           /* NULL: depth not cleared */
    uint32_t depth_value;
    uint8_t *stencil;          /* NULL: stencil not cleared */
    uint8_t stencil_value, stencil_mask;
    int row_length;            /* of the depth and stencil buffers */
} sgl_bin_clear;

/* The bins of one context; created on first use, freed with the context. */
typedef struct sgl_bins sgl_bins;

/* Run and empty the bins of ctx (a no-op when they are empty). */
SGL_HIDDEN void sgl_bins_flush(sgl_context *ctx);
/* The same for the calling thread's current context, if any: for code
 * that frees memory a bin may point at without knowing the context. */
SGL_HIDDEN void sgl_bins_flush_current(void);
SGL_HIDDEN void sgl_bins_free(sgl_context *ctx);

/* The state snapshot for a triangle in the current state, which must be
 * one sgl_fragment_binnable accepts; false when the tile kernels do not
 * cover it (the caller then draws through fragment/). */
SGL_HIDDEN bool sgl_bins_target(const sgl_context *ctx, const sgl_frag_needs *needs, sgl_bin_target *target);
/* A record to fill (all but its box and target) for a triangle with the
 * given pixel box, binned at once; NULL on out of memory, after flushing,
 * so the caller can draw it through fragment/. */
SGL_HIDDEN sgl_bin_tri *sgl_bins_add_triangle(sgl_context *ctx, const sgl_bin_target *target, int x0, int y0,
                                              int x1, int y1);
/* Record a clear; false when it could not be recorded (out of memory),
 * after flushing: the caller clears directly. */
SGL_HIDDEN bool sgl_bins_add_clear(sgl_context *ctx, const sgl_bin_clear *clear);

/* Tile kernels (raster/tile_kernel.c): run one command on the part of it
 * inside tile rectangle `tile`. */
SGL_HIDDEN void sgl_tile_triangle(const sgl_bin_tri *t, sgl_rect tile);
SGL_HIDDEN void sgl_tile_clear(const sgl_bin_clear *c, sgl_rect tile);

#endif
