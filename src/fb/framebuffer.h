/* Colour, depth and stencil buffers (DESIGN.md, fb/). A colour buffer can
 * live in memory the application owns (OSMesa) or in memory softgl owns
 * (GLX back/front buffers); either way the rest of the pipeline writes
 * pixels only through the functions here. Row 0 is the bottom row of the
 * window (GL window coordinates, spec 2.11.1); a negative stride stores the
 * image top-down. */
#ifndef SGL_FRAMEBUFFER_H
#define SGL_FRAMEBUFFER_H

#include "common.h"

typedef enum sgl_pixel_format {
    SGL_FMT_RGBA8,        /* bytes R,G,B,A */
    SGL_FMT_BGRA8,        /* bytes B,G,R,A */
    SGL_FMT_ARGB8,        /* bytes A,R,G,B */
    SGL_FMT_RGB8,         /* bytes R,G,B */
    SGL_FMT_BGR8,         /* bytes B,G,R */
    SGL_FMT_RGB565,       /* native uint16: r in bits 15..11, g 10..5, b 4..0 */
    SGL_FMT_RGBA_FLOAT,   /* 4 floats */
    SGL_FMT_RGBX8,        /* bytes R,G,B,255: an RGB image stored in 4 bytes (RGB texture
                             images, texture/texture_state.h); alpha reads as 1 */
} sgl_pixel_format;

typedef struct sgl_colorbuf {
    uint8_t *base;        /* address of pixel (0,0), the bottom-left one */
    ptrdiff_t stride;     /* bytes from row y to row y+1 (negative: top-down storage) */
    sgl_pixel_format format;
    int bytes_per_pixel;
    bool clamp;           /* float buffers: clamp written colours to [0,1] */
} sgl_colorbuf;

#define SGL_FB_FRONT 0
#define SGL_FB_BACK 1
/* GL_MAX_DRAW_BUFFERS (GL 2.0 spec 4.2.1), 8 as llvmpipe. */
#define SGL_FB_MAX_DRAW_BUFFERS 8

typedef struct sgl_framebuffer {
    int width, height;
    sgl_colorbuf color[2];     /* front, back (back.base == NULL when single-buffered) */
    bool double_buffered;
    int draw_index;            /* which colour buffer draws go to (SGL_FB_FRONT/BACK) */
    int read_index;
    bool draw_both;            /* GL_FRONT_AND_BACK */
    /* The colour buffers named by glDrawBuffers after the first (GL 2.0
     * spec 4.2.1): written with the same colour as the draw_index /
     * draw_both selection, which is the first one's. */
    int more_draw_count;
    const sgl_colorbuf *more_draw[SGL_FB_MAX_DRAW_BUFFERS - 1];
    int more_draw_buffer[SGL_FB_MAX_DRAW_BUFFERS - 1]; /* the draw buffer (1..) more_draw[k] is, for gl_FragData */
    int depth_bits;            /* 0, 16, 24 or 32 */
    uint32_t *depth;           /* width*height values in [0, 2^depth_bits - 1], row 0 = bottom */
    int stencil_bits;          /* 0 or 8 */
    uint8_t *stencil;
    int accum_bits;
    float *accum;              /* RGBA float accumulation buffer, or NULL */
    int red_bits, green_bits, blue_bits, alpha_bits;
    /* The multisample buffer (fb/sample_store.h): NULL when SAMPLE_BUFFERS
     * is 0, the window system's choice otherwise. */
    struct sgl_sample_store *ms;
} sgl_framebuffer;

/* Describe a colour buffer in caller-owned memory. bytes_per_row is the
 * distance between rows as stored; y_up false means row 0 of the memory is
 * the top of the image. */
SGL_HIDDEN void sgl_colorbuf_init(sgl_colorbuf *cb, void *memory, int width, int height,
                                  ptrdiff_t bytes_per_row, sgl_pixel_format format, bool y_up);
SGL_HIDDEN int sgl_pixel_format_bytes(sgl_pixel_format format);

/* Allocate (or reallocate, keeping nothing) the depth/stencil/accum
 * buffers for width x height; false on out of memory (buffers then freed). */
SGL_HIDDEN bool sgl_framebuffer_alloc_ancillary(sgl_framebuffer *fb, int width, int height,
                                                int depth_bits, int stencil_bits, int accum_bits);
SGL_HIDDEN void sgl_framebuffer_free_ancillary(sgl_framebuffer *fb);

static inline uint8_t *sgl_colorbuf_pixel(const sgl_colorbuf *cb, int x, int y)
{
    return cb->base + (ptrdiff_t)y * cb->stride + (ptrdiff_t)x * cb->bytes_per_pixel;
}

/* Byte positions of R, G, B, A in a 4-byte pixel of the format, or NULL
 * if it is not one of those (RGBA8, BGRA8, ARGB8). */
SGL_HIDDEN const int *sgl_colorbuf_rgba8_order(sgl_pixel_format format);

/* Every colour buffer fragments are written to, in draw-buffer order: the
 * draw_index or draw_both selection, then more_draw. Returns how many.
 * more_index, when not NULL, receives for each the k of more_draw[k] it
 * is, or -1 for the first selection. */
static inline int sgl_fb_draw_targets_indexed(const sgl_framebuffer *fb,
                                              const sgl_colorbuf *out[SGL_FB_MAX_DRAW_BUFFERS + 1], int *more_index)
{
    int n = 0;
    if (fb->draw_both && fb->double_buffered) {
        out[n++] = &fb->color[SGL_FB_FRONT];
        out[n++] = &fb->color[SGL_FB_BACK];
    } else if (fb->draw_index >= 0 && fb->color[fb->draw_index].base) {
        out[n++] = &fb->color[fb->draw_index];
    }
    if (more_index)
        for (int k = 0; k < n; k++) more_index[k] = -1;
    for (int k = 0; k < fb->more_draw_count; k++)
        if (fb->more_draw[k]->base) {
            if (more_index) more_index[n] = k;
            out[n++] = fb->more_draw[k];
        }
    return n;
}
static inline int sgl_fb_draw_targets(const sgl_framebuffer *fb, const sgl_colorbuf *out[SGL_FB_MAX_DRAW_BUFFERS + 1])
{
    return sgl_fb_draw_targets_indexed(fb, out, NULL);
}

/* Read/write one pixel as RGBA float in [0,1] (unclamped float buffers
 * keep their values). */
SGL_HIDDEN void sgl_colorbuf_read(const sgl_colorbuf *cb, int x, int y, float rgba[4]);
SGL_HIDDEN void sgl_colorbuf_write(const sgl_colorbuf *cb, int x, int y, const float rgba[4],
                                   const bool mask[4]);
/* Write a pixel given as 8-bit RGBA, honouring the colour mask. */
SGL_HIDDEN void sgl_colorbuf_write_ub(const sgl_colorbuf *cb, int x, int y, const uint8_t rgba[4],
                                      const bool mask[4]);

#endif
