/* The multisample buffer (GL 2.1 spec 3.2.1, 4.1.3): for a framebuffer with
 * SAMPLE_BUFFERS 1, SGL_SAMPLES colour, depth and stencil values per pixel,
 * kept beside the single-sample images of sgl_framebuffer. Sample s of every
 * buffer is an ordinary image (a "sample plane"): a sgl_framebuffer view of
 * plane s (sgl_samples_view) can be written by the same code as a
 * single-sample framebuffer.
 *
 * The single-sample colour image is kept resolved: whatever writes samples
 * resolves the pixels it wrote (sgl_samples_resolve_pixel), so every reader
 * (glReadPixels, glCopyPixels, glCopyTexImage, glAccum, presenting, the
 * application's OSMesa memory) sees the resolved colour without knowing about
 * samples (spec 4.3.2: the colour read from a multisample buffer is a
 * function of its samples). Depth and stencil read back as sample 0's
 * values. */
#ifndef SGL_SAMPLE_STORE_H
#define SGL_SAMPLE_STORE_H

#include "fb/framebuffer.h"

/* GL_SAMPLES of a multisample framebuffer and GL_MAX_SAMPLES: 4, as llvmpipe. */
#define SGL_SAMPLES 4

typedef struct sgl_sample_store {
    /* A framebuffer object's view borrows its attachments' samples
     * (api/gl_framebuffer.c): then nothing here is freed with it. */
    bool borrowed;
    int width, height;
    uint8_t *color_memory[2];               /* front, back: SGL_SAMPLES planes each (NULL: no such buffer) */
    sgl_colorbuf color[2][SGL_SAMPLES];
    uint32_t *depth[SGL_SAMPLES];           /* NULL without a depth buffer */
    uint8_t *stencil[SGL_SAMPLES];          /* NULL without a stencil buffer */
} sgl_sample_store;

/* Give fb (its size, colour buffers and ancillary buffers already set up)
 * a multisample buffer of SGL_SAMPLES samples, replacing any it had; the
 * samples start as copies of the single-sample images. False on out of
 * memory (fb then keeps its old sample store). */
SGL_HIDDEN bool sgl_samples_alloc(sgl_framebuffer *fb);
SGL_HIDDEN void sgl_samples_free(sgl_framebuffer *fb);
SGL_HIDDEN void sgl_sample_store_free(sgl_sample_store *ms);

/* fb as seen by sample s: every colour buffer, depth and stencil buffer
 * replaced by plane s (draw selection and sizes kept); the view has no
 * sample store of its own. Colour buffers fb does not own (FBO
 * attachments in more_draw) are left out. */
SGL_HIDDEN void sgl_samples_view(const sgl_framebuffer *fb, int s, sgl_framebuffer *view);

/* The plane of sample s for one of fb's colour buffers, NULL if cb is not
 * fb->color[0] or fb->color[1]. */
SGL_HIDDEN const sgl_colorbuf *sgl_samples_plane(const sgl_framebuffer *fb, const sgl_colorbuf *cb, int s);

/* Write the resolve of pixel (x, y) of colour buffer cb (one of fb's own)
 * into cb: the average of its samples, rounded to nearest (as llvmpipe's
 * resolve); and copy sample 0's depth and stencil into the single-sample
 * depth and stencil buffers. */
SGL_HIDDEN void sgl_samples_resolve_pixel(const sgl_framebuffer *fb, const sgl_colorbuf *cb, int x, int y);
SGL_HIDDEN void sgl_samples_resolve_depth_stencil(const sgl_framebuffer *fb, int x, int y);

/* Copy the single-sample images of the rectangle [x0,x1) x [y0,y1) into
 * every sample: for commands that write whole pixels directly (glDrawPixels
 * of depth or stencil, glAccum's return, a blit into a multisample
 * framebuffer), whose result covers every sample with one value. */
/* Copy every sample of colour buffer `from` (SGL_FB_FRONT/BACK) into the
 * samples of `to`: a swap that copies the back buffer to the front. */
SGL_HIDDEN void sgl_samples_copy_color(const sgl_framebuffer *fb, int from, int to);

enum { SGL_SAMPLES_COLOR = 1, SGL_SAMPLES_DEPTH = 2, SGL_SAMPLES_STENCIL = 4 };
SGL_HIDDEN void sgl_samples_broadcast(const sgl_framebuffer *fb, int x0, int y0, int x1, int y1, unsigned what);

#endif
