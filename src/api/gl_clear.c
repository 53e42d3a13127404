/* glClear (GL 2.1 spec 4.2.3): every selected buffer is set to its clear
 * value inside the scissor box (when enabled), honouring the colour mask,
 * depth mask and stencil write mask. */
#include "fragment/fragment.h"
#include "api/dlist_wrap.h"
#include "api/framebuffer_object.h"
#include "raster/bins.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "fb/sample_store.h"

#include <string.h>

/* The clear colour as the buffer stores it. */
static void clear_pixel(const sgl_context *ctx, const sgl_colorbuf *cb, uint8_t pixel[16])
{
    sgl_colorbuf tmp = *cb;
    tmp.base = pixel;
    tmp.stride = 0;
    bool all[4] = {true, true, true, true};
    sgl_colorbuf_write(&tmp, 0, 0, ctx->fragment.clear_color, all);
}

static void clear_color(sgl_context *ctx, const sgl_colorbuf *cb, sgl_rect r)
{
    const sgl_fragment_state *fs = &ctx->fragment;
    /* Fast path: build one pixel, then copy it along the row. */
    uint8_t pixel[16];
    clear_pixel(ctx, cb, pixel);
    bool full_mask = fs->color_mask[0] && fs->color_mask[1] && fs->color_mask[2] && fs->color_mask[3];
    int bpp = cb->bytes_per_pixel;
    for (int y = r.y0; y < r.y1; y++) {
        if (full_mask) {
            uint8_t *row = sgl_colorbuf_pixel(cb, r.x0, y);
            for (int x = r.x0; x < r.x1; x++, row += bpp) memcpy(row, pixel, (size_t)bpp);
        } else {
            for (int x = r.x0; x < r.x1; x++) sgl_colorbuf_write(cb, x, y, fs->clear_color, fs->color_mask);
        }
    }
}

/* Record the clear in the bins when the tile kernels can do all of it:
 * one 4-byte colour buffer with every channel written (or no colour),
 * depth, stencil; not the accumulation buffer. */
static bool bin_clear(sgl_context *ctx, GLbitfield mask, sgl_rect r)
{
    const sgl_framebuffer *fb = ctx->draw_fb;
    const sgl_fragment_state *fs = &ctx->fragment;
    sgl_bin_clear c;
    memset(&c, 0, sizeof c);
    c.rect = r;
    c.row_length = fb->width;
    if ((mask & GL_ACCUM_BUFFER_BIT) && fb->accum) return false;
    if (fb->ms) return false; /* every sample is cleared too (clear_buffers) */
    if (mask & GL_COLOR_BUFFER_BIT) {
        if ((fb->draw_both && fb->double_buffered) || fb->more_draw_count) return false;
        if (fb->draw_index >= 0 && fb->color[fb->draw_index].base) {
            const sgl_colorbuf *cb = &fb->color[fb->draw_index];
            if (!sgl_colorbuf_rgba8_order(cb->format)) return false;
            if (!(fs->color_mask[0] && fs->color_mask[1] && fs->color_mask[2] && fs->color_mask[3])) return false;
            uint8_t pixel[16];
            clear_pixel(ctx, cb, pixel);
            memcpy(&c.color_value, pixel, 4);
            c.color = cb->base;
            c.color_stride = cb->stride;
        }
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && fb->depth && fs->depth_mask) {
        c.depth = fb->depth;
        c.depth_value = sgl_depth_from_float(fs->clear_depth, fb->depth_bits);
    }
    if ((mask & GL_STENCIL_BUFFER_BIT) && fb->stencil) {
        c.stencil = fb->stencil;
        c.stencil_value = (uint8_t)(fs->clear_stencil & 0xff);
        c.stencil_mask = (uint8_t)fs->stencil_writemask[0];
    }
    if (!c.color && !c.depth && !c.stencil) return true;
    return sgl_bins_add_clear(ctx, &c);
}

static void clear_buffers(sgl_context *ctx, const sgl_framebuffer *fb, GLbitfield mask, sgl_rect r);

SGL_API(glClear)(GLbitfield mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLbitfield valid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~valid) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "mask has bits other than the four buffer bits");
        return;
    }
    if (!sgl_fbo_check_draw(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb) return;
    sgl_rect r = sgl_fragment_bounds(ctx);
    if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
    /* A pending hidden-surface batch was drawn before the clear. */
    if (ctx->hsr) sgl_hsr_flush(ctx);
    if (ctx->export_rec) sgl_export_clear(ctx, mask); /* SOFTGL_EXPORT (export/export.h) */
    /* After the clear, hidden-surface methods that replace the depth test
     * know what every depth is (raster/hsr.h). */
    bool depth_everywhere = sgl_hsr_active(ctx) && (mask & GL_DEPTH_BUFFER_BIT) && fb->depth &&
                            ctx->fragment.depth_mask && r.x0 == 0 && r.y0 == 0 && r.x1 == fb->width &&
                            r.y1 == fb->height;
    if (bin_clear(ctx, mask, r)) {
        if (depth_everywhere)
            sgl_hsr_depth_cleared(ctx, sgl_depth_from_float(ctx->fragment.clear_depth, fb->depth_bits));
        return;
    }
    sgl_bins_flush(ctx); /* what was drawn before is cleared after it */
    const sgl_fragment_state *fs = &ctx->fragment;
    clear_buffers(ctx, fb, mask, r);
    /* Spec 4.2.3: with a multisample buffer, every sample of the selected
     * buffers is cleared as well. */
    for (int s = 0; fb->ms && s < SGL_SAMPLES; s++) {
        sgl_framebuffer view;
        sgl_samples_view(fb, s, &view);
        clear_buffers(ctx, &view, mask, r);
    }
    if ((mask & GL_ACCUM_BUFFER_BIT) && fb->accum) {
        for (int y = r.y0; y < r.y1; y++)
            for (int x = r.x0; x < r.x1; x++)
                memcpy(fb->accum + ((size_t)y * (size_t)fb->width + (size_t)x) * 4, fs->clear_accum,
                       4 * sizeof(float));
    }
    if (depth_everywhere) sgl_hsr_depth_cleared(ctx, sgl_depth_from_float(fs->clear_depth, fb->depth_bits));
}

/* The colour, depth and stencil part of glClear on fb (a framebuffer, or
 * one sample's view of it). */
static void clear_buffers(sgl_context *ctx, const sgl_framebuffer *fb, GLbitfield mask, sgl_rect r)
{
    const sgl_fragment_state *fs = &ctx->fragment;
    if (mask & GL_COLOR_BUFFER_BIT) {
        /* Every draw buffer (GL 2.0 spec 4.2.3). */
        const sgl_colorbuf *targets[SGL_FB_MAX_DRAW_BUFFERS + 1];
        int n = sgl_fb_draw_targets(fb, targets);
        for (int k = 0; k < n; k++) clear_color(ctx, targets[k], r);
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && fb->depth && fs->depth_mask) {
        uint32_t z = sgl_depth_from_float(fs->clear_depth, fb->depth_bits);
        for (int y = r.y0; y < r.y1; y++) {
            uint32_t *row = fb->depth + (size_t)y * (size_t)fb->width;
            for (int x = r.x0; x < r.x1; x++) row[x] = z;
        }
    }
    if ((mask & GL_STENCIL_BUFFER_BIT) && fb->stencil) {
        uint8_t wm = (uint8_t)fs->stencil_writemask[0];
        uint8_t s = (uint8_t)(fs->clear_stencil & 0xff);
        for (int y = r.y0; y < r.y1; y++) {
            uint8_t *row = fb->stencil + (size_t)y * (size_t)fb->width;
            for (int x = r.x0; x < r.x1; x++) row[x] = (uint8_t)((row[x] & ~wm) | (s & wm));
        }
    }
}
