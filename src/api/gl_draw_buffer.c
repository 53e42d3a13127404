/* glDrawBuffer and glReadBuffer (OpenGL 2.1 §4.2.1 "Selecting a Buffer for
 * Writing", §4.3.2 "Reading Pixels"). softgl's window framebuffers have a
 * front-left and, when double-buffered, a back-left colour buffer: no
 * stereo (right) buffers and no auxiliary buffers. */
#include "api/draw_buffer.h"
#include "api/dlist_wrap.h"
#include "api/framebuffer_object.h"

/* Which of front/back a buffer name reaches. Returns false for names that
 * are not buffer names at all (GL_INVALID_ENUM). */
static bool buffer_targets(GLenum mode, bool *front, bool *back)
{
    *front = *back = false;
    switch (mode) {
    case GL_NONE: return true;
    case GL_FRONT_LEFT:
    case GL_FRONT: *front = true; return true;
    case GL_BACK_LEFT:
    case GL_BACK: *back = true; return true;
    case GL_LEFT:
    case GL_FRONT_AND_BACK: *front = *back = true; return true;
    /* Right (stereo) and auxiliary buffers are valid names that name
     * buffers softgl's framebuffers never have (table 4.4). */
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
    case GL_RIGHT: return true;
    default:
        if (mode >= GL_AUX0 && mode <= GL_AUX0 + 255) return true;
        return false;
    }
}

/* Does a buffer named by mode exist in fb? (GL 2.1 §4.2.1: "If a buffer
 * ... does not exist ... the error INVALID_OPERATION is generated.") With
 * no framebuffer bound every named buffer is accepted: nothing to check. */
static bool buffer_exists(const sgl_framebuffer *fb, GLenum mode)
{
    if (mode == GL_NONE) return true;
    bool front, back;
    buffer_targets(mode, &front, &back);
    if (!front && !back) return false;           /* right / aux */
    if (!fb) return true;
    bool has_back = fb->double_buffered && fb->color[SGL_FB_BACK].base;
    /* Names that reach several buffers need at least one present; BACK on
     * a single-buffered framebuffer reaches none. */
    return front || (back && has_back);
}

void sgl_apply_draw_read_buffers(sgl_context *ctx)
{
    /* A bound framebuffer object selects its colour attachment itself. */
    if (sgl_fbo_draw_bound(ctx) || sgl_fbo_read_bound(ctx)) sgl_fbo_apply_buffers(ctx);
    sgl_framebuffer *fb = sgl_fbo_draw_bound(ctx) ? NULL : ctx->draw_fb;
    if (fb) {
        bool front, back;
        buffer_targets(ctx->fragment.draw_buffer, &front, &back);
        bool has_back = fb->double_buffered && fb->color[SGL_FB_BACK].base;
        if (!has_back) back = false;
        fb->draw_both = front && back;
        fb->draw_index = back && !front ? SGL_FB_BACK : SGL_FB_FRONT;
        if (!front && !back && has_back) fb->draw_index = SGL_FB_BACK;
        /* GL_NONE: "no color buffers are written" (GL 2.1 §4.2.1); a
         * negative index is what every colour writer (fragment/, glClear,
         * the accumulation return) already skips. Depth and stencil are
         * still written. */
        if (ctx->fragment.draw_buffer == GL_NONE) fb->draw_index = -1;
        /* The rest of glDrawBuffers' list: single buffers (front-left or
         * back-left here), checked when they were given. */
        fb->more_draw_count = 0;
        for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++) {
            bool f, b;
            buffer_targets(ctx->fragment.draw_buffers_more[k], &f, &b);
            if (f) fb->more_draw[fb->more_draw_count] = &fb->color[SGL_FB_FRONT];
            else if (b && has_back) fb->more_draw[fb->more_draw_count] = &fb->color[SGL_FB_BACK];
            else continue;
            fb->more_draw_buffer[fb->more_draw_count++] = k + 1;
        }
    }
    sgl_framebuffer *rf = sgl_fbo_read_bound(ctx) ? NULL : ctx->read_fb;
    if (rf) {
        bool front, back;
        buffer_targets(ctx->fragment.read_buffer, &front, &back);
        bool has_back = rf->double_buffered && rf->color[SGL_FB_BACK].base;
        rf->read_index = back && has_back && !front ? SGL_FB_BACK : SGL_FB_FRONT;
        /* GL_LEFT / GL_FRONT_AND_BACK are not valid read buffers (checked
         * by glReadBuffer); a double-buffered default reads the back. */
    }
}

SGL_API(glDrawBuffer)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool front, back;
    /* EXT_framebuffer_object 4.2.1: COLOR_ATTACHMENTi and the framebuffer
     * object rules (api/gl_framebuffer.c). */
    bool is_att = mode >= GL_COLOR_ATTACHMENT0 && mode <= GL_COLOR_ATTACHMENT15;
    if (!buffer_targets(mode, &front, &back) && !is_att) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not a colour buffer name");
        return;
    }
    if (sgl_fbo_draw_buffer(ctx, mode)) return;
    if (!buffer_exists(ctx->draw_fb, mode)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffer has none of the buffers named");
        return;
    }
    ctx->fragment.draw_buffer = mode;
    for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++) ctx->fragment.draw_buffers_more[k] = GL_NONE;
    sgl_apply_draw_read_buffers(ctx);
}

/* The error glDrawBuffers raises for bufs[i] (GL 2.0 spec 4.2.1 with
 * EXT_framebuffer_object's and ARB_draw_buffers' rules), or GL_NO_ERROR. */
static GLenum draw_buffers_error(sgl_context *ctx, GLenum b, const char **why)
{
    bool front, back;
    const bool is_att = b >= GL_COLOR_ATTACHMENT0 && b <= GL_COLOR_ATTACHMENT15;
    if (!buffer_targets(b, &front, &back) && !is_att) {
        *why = "a buffer is not a colour buffer name";
        return GL_INVALID_ENUM;
    }
    /* FRONT, BACK, LEFT, RIGHT and FRONT_AND_BACK may name several buffers
     * and are not valid: each entry is one buffer. GL 2.0-3.3 give
     * INVALID_OPERATION for them, GL 4.0 changed it to INVALID_ENUM, which
     * is what llvmpipe raises (and the conformance tests expect) in every
     * version: softgl follows (measured: tests/ref gl20_draw_buffers). */
    if (b == GL_FRONT || b == GL_BACK || b == GL_LEFT || b == GL_RIGHT || b == GL_FRONT_AND_BACK) {
        *why = "FRONT, BACK, LEFT, RIGHT and FRONT_AND_BACK name several buffers";
        return GL_INVALID_ENUM;
    }
    if (b == GL_NONE) return GL_NO_ERROR;
    if (sgl_fbo_draw_bound(ctx)) {
        if (!is_att) {
            *why = "a framebuffer object has only NONE and COLOR_ATTACHMENTi";
            return GL_INVALID_OPERATION;
        }
        if (!sgl_fbo_is_color_attachment(b)) {
            *why = "COLOR_ATTACHMENTi beyond GL_MAX_COLOR_ATTACHMENTS";
            return GL_INVALID_OPERATION;
        }
        return GL_NO_ERROR;
    }
    if (is_att) {
        *why = "COLOR_ATTACHMENTi names no buffer of framebuffer 0";
        return GL_INVALID_OPERATION;
    }
    if (!buffer_exists(ctx->draw_fb, b)) {
        *why = "the framebuffer has no such buffer";
        return GL_INVALID_OPERATION;
    }
    return GL_NO_ERROR;
}

/* GL 2.0 spec 4.2.1 (ARB_draw_buffers): the fragment colour goes to each
 * of the n buffers; with fixed function every one of them gets the same
 * colour. */
SGL_API(glDrawBuffers)(GLsizei n, const GLenum *bufs)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0 || n > SGL_FB_MAX_DRAW_BUFFERS) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative or greater than GL_MAX_DRAW_BUFFERS");
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        const char *why = NULL;
        GLenum err = draw_buffers_error(ctx, bufs[i], &why);
        if (err != GL_NO_ERROR) {
            sgl_error_why(ctx, err, why);
            return;
        }
        for (GLsizei j = 0; j < i; j++)
            if (bufs[i] != GL_NONE && bufs[j] == bufs[i]) {
                sgl_error_why(ctx, GL_INVALID_OPERATION, "a buffer is named more than once");
                return;
            }
    }
    ctx->fragment.draw_buffer = n > 0 ? bufs[0] : GL_NONE;
    for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++)
        ctx->fragment.draw_buffers_more[k] = k + 1 < n ? bufs[k + 1] : GL_NONE;
    sgl_apply_draw_read_buffers(ctx);
}

SGL_API(glReadBuffer)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool front, back;
    bool is_att = mode >= GL_COLOR_ATTACHMENT0 && mode <= GL_COLOR_ATTACHMENT15;
    if ((buffer_targets(mode, &front, &back) || is_att) && sgl_fbo_read_buffer(ctx, mode)) return;
    /* GL 2.1 §4.3.2: the read buffer is one buffer: NONE, FRONT_AND_BACK
     * and LEFT/RIGHT-pairs are not accepted (NONE became legal in 3.0). */
    if (!buffer_targets(mode, &front, &back) || mode == GL_NONE || mode == GL_FRONT_AND_BACK) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not one colour buffer");
        return;
    }
    if (!buffer_exists(ctx->read_fb, mode)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffer has no such buffer");
        return;
    }
    ctx->fragment.read_buffer = mode;
    sgl_apply_draw_read_buffers(ctx);
}
