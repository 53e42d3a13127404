/* The single-precision commands of OpenGL ES 1.1 that desktop GL has only
 * in double precision (ES 1.1 §2.10-2.11, OES_single_precision): each
 * calls the double command, whose state, errors and display-list rules it
 * shares. */
#include "api/gles1.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

SGL_EXPORT void GL_APIENTRY glClearDepthf(GLfloat d) { glClearDepth(d); }
SGL_EXPORT void GL_APIENTRY glDepthRangef(GLfloat n, GLfloat f) { glDepthRange(n, f); }

SGL_EXPORT void GL_APIENTRY glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f)
{
    glFrustum(l, r, b, t, n, f);
}

SGL_EXPORT void GL_APIENTRY glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f)
{
    glOrtho(l, r, b, t, n, f);
}

SGL_EXPORT void GL_APIENTRY glClipPlanef(GLenum plane, const GLfloat *equation)
{
    GLdouble e[4] = {equation[0], equation[1], equation[2], equation[3]};
    glClipPlane(plane, e);
}

SGL_EXPORT void GL_APIENTRY glGetClipPlanef(GLenum plane, GLfloat *equation)
{
    GLdouble e[4];
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetClipPlane(plane, e);
    if (ctx->error != before) return; /* the query wrote nothing */
    for (int i = 0; i < 4; i++) equation[i] = (GLfloat)e[i];
}
