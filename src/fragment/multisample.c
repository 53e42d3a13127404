/* Multisample fragment operations (GL 2.1 spec 4.1.3; fragment/multisample.h). */
#include "fragment/multisample.h"

/* The standard 4x pattern llvmpipe uses: in gallium's coordinates (y
 * down) the samples lie at (6, 2), (14, 6), (2, 10), (10, 14) sixteenths of
 * a pixel; GL window y points up for window-system buffers. Sample 0 was
 * measured by rendering sub-pixel rectangles on llvmpipe under Xvfb
 * (glReadPixels there returns sample 0, not an average: the edges at x =
 * 6/16 and y = 14/16 of the pixel). */
const int sgl_sample_offset16[SGL_SAMPLES][2] = {
    {-2, 6},
    {6, 2},
    {-6, -2},
    {2, -6},
};

void sgl_ms_views_init(const sgl_framebuffer *fb, sgl_ms_views *v)
{
    for (int s = 0; s < SGL_SAMPLES; s++) {
        sgl_samples_view(fb, s, &v->view[s]);
        v->ntargets = sgl_fb_draw_targets_indexed(&v->view[s], v->targets[s], v->more_index[s]);
    }
}

unsigned sgl_ms_value_mask(float value, bool invert)
{
    /* floor(value * samples) samples, as llvmpipe (measured: 0.125 covers
     * no sample, 0.25 sample 0). */
    int n = (int)(sgl_clampf(value, 0.0f, 1.0f) * SGL_SAMPLES);
    unsigned mask = (1u << n) - 1u;
    return invert ? ~mask & ((1u << SGL_SAMPLES) - 1u) : mask;
}

unsigned sgl_ms_fragment_mask(const sgl_context *ctx, const sgl_frag_batch *b, int i, float c[4])
{
    const sgl_fragment_state *fs = &ctx->fragment;
    unsigned mask = b->multisample ? b->sample_mask[i] : (1u << SGL_SAMPLES) - 1u;
    if (!fs->multisample) return mask;
    /* Alpha to coverage: sample s is kept when alpha > s / samples, as
     * llvmpipe (measured: any alpha above 0 keeps sample 0); the alpha is
     * the fragment's colour after texturing, fog and colour sum. */
    if (fs->sample_alpha_to_coverage) {
        unsigned keep = 0;
        for (int s = 0; s < SGL_SAMPLES; s++)
            if (c[3] > (float)s / SGL_SAMPLES) keep |= 1u << s;
        mask &= keep;
    }
    if (fs->sample_alpha_to_one) c[3] = 1.0f;
    if (fs->sample_coverage) mask &= sgl_ms_value_mask(fs->sample_coverage_value, fs->sample_coverage_invert);
    return mask;
}

float sgl_ms_sample_z(const sgl_frag_batch *b, int i, int s)
{
    if (!b->multisample) return b->z[i];
    const float dx = (float)sgl_sample_offset16[s][0] * (1.0f / 16.0f);
    const float dy = (float)sgl_sample_offset16[s][1] * (1.0f / 16.0f);
    return sgl_clampf(b->z[i] + b->dzdx * dx + b->dzdy * dy, 0.0f, 1.0f);
}
