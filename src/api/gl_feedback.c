/* Render modes, feedback and selection (GL 2.1 spec 5.2, 5.3):
 * glRenderMode, glFeedbackBuffer, glPassThrough, glSelectBuffer and the
 * name stack. The primitives themselves are fed back / hit in
 * geom/feedback.c. */
#include "api/dlist_wrap.h"
#include "geom/feedback.h"

static void reset_select(sgl_context *ctx)
{
    ctx->select.count = 0;
    ctx->select.hits = 0;
    ctx->select.hit = false;
    ctx->select.zmin = 1.0f;
    ctx->select.zmax = 0.0f;
}

SGL_API(glRenderMode)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    switch (mode) {
    case GL_RENDER: break;
    /* Spec 5.2/5.3: entering selection or feedback mode before a buffer
     * was given is INVALID_OPERATION; like Mesa, a buffer of size 0 counts
     * as none. Unlike Mesa (which changes the mode anyway), the erroneous
     * call has no effect (spec 2.5). */
    case GL_SELECT:
        if (ctx->select.size == 0 || !ctx->select.buffer) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "GL_SELECT without a selection buffer (glSelectBuffer)");
            return 0;
        }
        break;
    case GL_FEEDBACK:
        if (ctx->feedback.size == 0 || !ctx->feedback.buffer) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "GL_FEEDBACK without a feedback buffer (glFeedbackBuffer)");
            return 0;
        }
        break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_RENDER, GL_SELECT or GL_FEEDBACK"); return 0;
    }

    /* The value returned describes the mode being left (spec 5.2, 5.3):
     * hit records or feedback values written, -1 if the buffer overflowed. */
    GLint result = 0;
    if (ctx->render_mode == GL_SELECT) {
        sgl_select_flush_hit(ctx);
        result = ctx->select.count > ctx->select.size ? -1 : (GLint)ctx->select.hits;
        reset_select(ctx);
        ctx->select.depth = 0;
    } else if (ctx->render_mode == GL_FEEDBACK) {
        result = ctx->feedback.count > ctx->feedback.size ? -1 : ctx->feedback.count;
    }
    ctx->feedback.count = 0;
    reset_select(ctx);
    ctx->render_mode = mode;
    return result;
}

SGL_API(glFeedbackBuffer)(GLsizei size, GLenum type, GLfloat *buffer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Errors in Mesa's order (tests/eval measures them). */
    if (ctx->render_mode == GL_FEEDBACK) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the render mode is GL_FEEDBACK");
        return;
    }
    if (size < 0 || (!buffer && size > 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "size is negative, or buffer is NULL with a positive size");
        return;
    }
    switch (type) {
    case GL_2D: case GL_3D: case GL_3D_COLOR: case GL_3D_COLOR_TEXTURE: case GL_4D_COLOR_TEXTURE: break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "type is not a feedback type"); return;
    }
    ctx->feedback.type = type;
    ctx->feedback.buffer = buffer;
    ctx->feedback.size = size;
    ctx->feedback.count = 0;
}

SGL_API(glPassThrough)(GLfloat token)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode != GL_FEEDBACK) return;
    /* Spec 5.3: a marker in the feedback stream, ignored in other modes. */
    float v[2] = {(float)GL_PASS_THROUGH_TOKEN, token};
    for (int i = 0; i < 2; i++) {
        if (ctx->feedback.count < ctx->feedback.size) ctx->feedback.buffer[ctx->feedback.count] = v[i];
        ctx->feedback.count++;
    }
}

SGL_API(glSelectBuffer)(GLsizei size, GLuint *buffer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode == GL_SELECT) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the render mode is GL_SELECT");
        return;
    }
    if (size < 0 || (!buffer && size > 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "size is negative, or buffer is NULL with a positive size");
        return;
    }
    ctx->select.buffer = buffer;
    ctx->select.size = size;
    reset_select(ctx);
}

/* The name stack (spec 5.2). Outside selection mode the commands are
 * ignored, without an error (Mesa agrees). Each change of the stack first
 * writes the hit record of the primitives hit under the old names. */
SGL_API(glInitNames)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode != GL_SELECT) return;
    sgl_select_flush_hit(ctx);
    ctx->select.depth = 0;
}

SGL_API(glLoadName)(GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode != GL_SELECT) return;
    if (ctx->select.depth == 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the name stack is empty");
        return;
    }
    sgl_select_flush_hit(ctx);
    ctx->select.names[ctx->select.depth - 1] = name;
}

SGL_API(glPushName)(GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode != GL_SELECT) return;
    sgl_select_flush_hit(ctx);
    if (ctx->select.depth >= SGL_MAX_NAME_STACK) {
        sgl_error_why(ctx, GL_STACK_OVERFLOW, "the name stack is full");
        return;
    }
    ctx->select.names[ctx->select.depth++] = name;
}

SGL_API(glPopName)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->render_mode != GL_SELECT) return;
    sgl_select_flush_hit(ctx);
    if (ctx->select.depth == 0) {
        sgl_error_why(ctx, GL_STACK_UNDERFLOW, "the name stack is empty");
        return;
    }
    ctx->select.depth--;
}
