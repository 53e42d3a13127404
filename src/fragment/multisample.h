/* Multisample fragment operations (GL 2.1 spec 4.1.3) and the per-sample
 * targets fragment/ writes through when the draw framebuffer has a
 * multisample buffer (fb/sample_store.h). */
#ifndef SGL_FRAGMENT_MULTISAMPLE_H
#define SGL_FRAGMENT_MULTISAMPLE_H

#include "fb/sample_store.h"
#include "fragment/fragment_batch.h"
#include "state/context.h"

/* The sample positions inside a pixel, as offsets from its centre in
 * 1/16 pixel (GL window coordinates, y up): llvmpipe's 4x pattern. */
extern SGL_HIDDEN const int sgl_sample_offset16[SGL_SAMPLES][2];

/* True while fragments are rasterized with multisampling (3.2.1): the
 * draw framebuffer has a multisample buffer and GL_MULTISAMPLE is on. */
static inline bool sgl_multisampling(const sgl_context *ctx)
{
    return ctx->draw_fb && ctx->draw_fb->ms && ctx->fragment.multisample;
}

/* The draw framebuffer as each sample sees it, with its draw targets. */
typedef struct sgl_ms_views {
    sgl_framebuffer view[SGL_SAMPLES];
    const sgl_colorbuf *targets[SGL_SAMPLES][SGL_FB_MAX_DRAW_BUFFERS + 1];
    int more_index[SGL_SAMPLES][SGL_FB_MAX_DRAW_BUFFERS + 1];
    int ntargets;
} sgl_ms_views;
SGL_HIDDEN void sgl_ms_views_init(const sgl_framebuffer *fb, sgl_ms_views *v);

/* Fragment i's samples after spec 4.1.3 (SAMPLE_ALPHA_TO_COVERAGE,
 * SAMPLE_ALPHA_TO_ONE -- which sets c[3] to 1 -- and SAMPLE_COVERAGE),
 * starting from the samples rasterization gave it (all of them for
 * fragments rasterized without multisampling). */
SGL_HIDDEN unsigned sgl_ms_fragment_mask(const sgl_context *ctx, const sgl_frag_batch *b, int i, float c[4]);

/* Window z of fragment i at sample s: its plane at the sample's position. */
SGL_HIDDEN float sgl_ms_sample_z(const sgl_frag_batch *b, int i, int s);

/* The mask of the first floor(value * SGL_SAMPLES) samples (spec 4.1.3:
 * the number of samples of a coverage value), complemented if invert. */
SGL_HIDDEN unsigned sgl_ms_value_mask(float value, bool invert);

#endif
