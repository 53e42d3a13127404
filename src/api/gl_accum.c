/* The accumulation buffer (GL 2.1 spec 4.2.4): glAccum combines the colour
 * read buffer into the accumulation buffer, or writes the accumulation
 * buffer back into the colour draw buffers, within the scissor box. Values
 * are kept as floats clamped to [-1, 1], the range a signed fixed-point
 * accumulation buffer holds. */
#include "fragment/fragment.h"
#include "raster/bins.h"
#include "fb/sample_store.h"
#include "api/dlist_wrap.h"
#include "api/framebuffer_object.h"

static void write_return(sgl_context *ctx, const sgl_colorbuf *cb, sgl_rect r, float value)
{
    const sgl_framebuffer *fb = ctx->draw_fb;
    for (int y = r.y0; y < r.y1; y++)
        for (int x = r.x0; x < r.x1; x++) {
            const float *a = fb->accum + ((size_t)y * (size_t)fb->width + (size_t)x) * 4;
            float c[4];
            for (int k = 0; k < 4; k++) c[k] = sgl_clampf(a[k] * value, 0.0f, 1.0f);
            sgl_colorbuf_write(cb, x, y, c, ctx->fragment.color_mask);
        }
}

SGL_API(glAccum)(GLenum op, GLfloat value)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "op is not an accumulation operation");
        return;
    }
    if (!sgl_fbo_check_draw(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb || !fb->accum) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffer has no accumulation buffer");
        return;
    }
    sgl_rect r = sgl_fragment_bounds(ctx);
    if (op == GL_RETURN) {
        /* Every draw buffer (GL 2.0 spec 4.2.4). */
        const sgl_colorbuf *targets[SGL_FB_MAX_DRAW_BUFFERS + 1];
        int n = sgl_fb_draw_targets(fb, targets);
        for (int k = 0; k < n; k++) write_return(ctx, targets[k], r, value);
        /* The returned colour covers every sample of the pixel. */
        sgl_samples_broadcast(fb, r.x0, r.y0, r.x1, r.y1, SGL_SAMPLES_COLOR);
        return;
    }
    const sgl_framebuffer *rfb = ctx->read_fb;
    bool reads = op == GL_ACCUM || op == GL_LOAD;
    if (reads && (!rfb || rfb->read_index < 0 || !rfb->color[rfb->read_index].base)) return;
    for (int y = r.y0; y < r.y1; y++)
        for (int x = r.x0; x < r.x1; x++) {
            float *a = fb->accum + ((size_t)y * (size_t)fb->width + (size_t)x) * 4;
            float c[4] = {0, 0, 0, 0};
            if (reads && x < rfb->width && y < rfb->height) sgl_colorbuf_read(&rfb->color[rfb->read_index], x, y, c);
            for (int k = 0; k < 4; k++) {
                float v;
                switch (op) {
                case GL_ACCUM: v = a[k] + c[k] * value; break;
                case GL_LOAD: v = c[k] * value; break;
                case GL_MULT: v = a[k] * value; break;
                default: v = a[k] + value; break; /* GL_ADD */
                }
                a[k] = sgl_clampf(v, -1.0f, 1.0f);
            }
        }
}
