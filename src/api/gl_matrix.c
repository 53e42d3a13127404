/* Matrices and the viewport (GL 2.1 spec 2.11; course notes Part I,
 * "Order of transformations in OpenGL"): every command multiplies the
 * current matrix C on the right, C = C * M, so the transformation written
 * last in the program is applied to vertices first. */
#include "state/context.h"
#include "api/dlist_wrap.h"
#include "trace/trace.h"

#include <math.h>

static void mult_current(sgl_context *ctx, const sgl_mat4 *m)
{
    sgl_matrix_stack *s = sgl_current_matrix_stack(ctx);
    if (sgl_trace_enabled) sgl_trace_matrix_op(s, m, false); /* the inspector's I·T·R·S */
    sgl_mat4_mul(&s->m[s->depth], &s->m[s->depth], m);
    sgl_invalidate(ctx);
}

static void load_current(sgl_context *ctx, const sgl_mat4 *m)
{
    sgl_matrix_stack *s = sgl_current_matrix_stack(ctx);
    if (sgl_trace_enabled) sgl_trace_matrix_op(s, m, true);
    s->m[s->depth] = *m;
    sgl_invalidate(ctx);
}

SGL_API(glMatrixMode)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE");
        return;
    }
    ctx->transform.matrix_mode = mode;
}

SGL_API(glLoadIdentity)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_mat4 m;
    sgl_mat4_identity(&m);
    load_current(ctx, &m);
}

#define MATRIX_FROM(type, src, transpose)                                                                 \
    sgl_mat4 m;                                                                                           \
    for (int i = 0; i < 16; i++) m.m[i] = (float)(src)[i];                                                \
    if (transpose) sgl_mat4_transpose(&m, &m)

SGL_API(glLoadMatrixf)(const GLfloat *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLfloat, v, false);
    load_current(ctx, &m);
}

SGL_API(glLoadMatrixd)(const GLdouble *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLdouble, v, false);
    load_current(ctx, &m);
}

SGL_API(glMultMatrixf)(const GLfloat *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLfloat, v, false);
    mult_current(ctx, &m);
}

SGL_API(glMultMatrixd)(const GLdouble *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLdouble, v, false);
    mult_current(ctx, &m);
}

SGL_API(glLoadTransposeMatrixf)(const GLfloat *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLfloat, v, true);
    load_current(ctx, &m);
}

SGL_API(glLoadTransposeMatrixd)(const GLdouble *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLdouble, v, true);
    load_current(ctx, &m);
}

SGL_API(glMultTransposeMatrixf)(const GLfloat *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLfloat, v, true);
    mult_current(ctx, &m);
}

SGL_API(glMultTransposeMatrixd)(const GLdouble *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    MATRIX_FROM(GLdouble, v, true);
    mult_current(ctx, &m);
}

/* ARB_transpose_matrix names of the same commands. */
SGL_API(glLoadTransposeMatrixfARB)(const GLfloat *v) { glLoadTransposeMatrixf(v); }
SGL_API(glLoadTransposeMatrixdARB)(const GLdouble *v) { glLoadTransposeMatrixd(v); }
SGL_API(glMultTransposeMatrixfARB)(const GLfloat *v) { glMultTransposeMatrixf(v); }
SGL_API(glMultTransposeMatrixdARB)(const GLdouble *v) { glMultTransposeMatrixd(v); }

SGL_API(glTranslatef)(GLfloat x, GLfloat y, GLfloat z)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_mat4 m;
    sgl_mat4_translation(&m, x, y, z);
    mult_current(ctx, &m);
}

SGL_API(glTranslated)(GLdouble x, GLdouble y, GLdouble z)
{
    sgl_impl_glTranslatef((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

SGL_API(glScalef)(GLfloat x, GLfloat y, GLfloat z)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_mat4 m;
    sgl_mat4_scaling(&m, x, y, z);
    mult_current(ctx, &m);
}

SGL_API(glScaled)(GLdouble x, GLdouble y, GLdouble z)
{
    sgl_impl_glScalef((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

SGL_API(glRotatef)(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_mat4 m;
    sgl_mat4_rotation(&m, angle, x, y, z);
    mult_current(ctx, &m);
}

SGL_API(glRotated)(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    sgl_impl_glRotatef((GLfloat)angle, (GLfloat)x, (GLfloat)y, (GLfloat)z);
}

SGL_API(glFrustum)(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Spec 2.11.1: INVALID_VALUE if n or f <= 0, l == r, b == t or n == f. */
    if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "near or far <= 0, left == right, bottom == top or near == far");
        return;
    }
    sgl_mat4 m;
    sgl_mat4_frustum(&m, l, r, b, t, n, f);
    mult_current(ctx, &m);
}

SGL_API(glOrtho)(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (l == r || b == t || n == f) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "left == right, bottom == top or near == far");
        return;
    }
    sgl_mat4 m;
    sgl_mat4_ortho(&m, l, r, b, t, n, f);
    mult_current(ctx, &m);
}

SGL_API(glPushMatrix)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_matrix_stack *s = sgl_current_matrix_stack(ctx);
    if (s->depth + 1 >= s->max_depth) {
        sgl_error_why(ctx, GL_STACK_OVERFLOW, "the current matrix stack is full");
        return;
    }
    s->m[s->depth + 1] = s->m[s->depth];
    s->depth++;
    if (sgl_trace_enabled) sgl_trace_matrix_push(s);
}

SGL_API(glPopMatrix)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_matrix_stack *s = sgl_current_matrix_stack(ctx);
    if (s->depth == 0) {
        sgl_error_why(ctx, GL_STACK_UNDERFLOW, "the current matrix stack holds one matrix only");
        return;
    }
    s->depth--;
    sgl_invalidate(ctx);
}

SGL_API(glViewport)(GLint x, GLint y, GLsizei w, GLsizei h)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (w < 0 || h < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    /* Width and height are silently clamped to GL_MAX_VIEWPORT_DIMS. */
    int *vp = ctx->transform.viewport;
    vp[0] = x;
    vp[1] = y;
    vp[2] = SGL_MIN(w, SGL_MAX_VIEWPORT);
    vp[3] = SGL_MIN(h, SGL_MAX_VIEWPORT);
    sgl_invalidate(ctx);
}

SGL_API(glDepthRange)(GLclampd n, GLclampd f)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->transform.depth_range[0] = n != n ? 0.0 : SGL_CLAMP(n, 0.0, 1.0);
    ctx->transform.depth_range[1] = f != f ? 0.0 : SGL_CLAMP(f, 0.0, 1.0);
    sgl_invalidate(ctx);
}
