/* The fixed-point commands of OpenGL ES 1.1 (§2.1.2, the GLfixed forms of
 * the common profile; OES_fixed_point, OES_query_matrix). Each converts its
 * S15.16 arguments and calls the float (or double) command, so the state,
 * the errors and the display-list rules are those of that command.
 * Parameters that are enums or booleans are not numbers: the integer
 * passed is the enum itself (ES 1.1 §2.3, as for the i forms), so those go
 * to the i command unconverted. Queries convert back, rounding to the
 * nearest fixed value and saturating. The prototypes are Khronos'
 * GLES/gl.h, so the compiler checks each definition against them. */
#include "api/gles1.h"
#include "api/get_table.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <math.h>

#define X(v) sgl_fixed_to_float(v)
#define FX(f) sgl_float_to_fixed(f)

static void to_floats(const GLfixed *in, GLfloat *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = X(in[i]);
}

static void to_fixed(const GLfloat *in, GLfixed *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = FX(in[i]);
}

/* ---- transformation, clipping, current values (ES 1.1 §2.7-2.11) ---- */

SGL_EXPORT void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) { glTranslatef(X(x), X(y), X(z)); }
SGL_EXPORT void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) { glScalef(X(x), X(y), X(z)); }
SGL_EXPORT void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z)
{
    glRotatef(X(angle), X(x), X(y), X(z));
}

SGL_EXPORT void GL_APIENTRY glLoadMatrixx(const GLfixed *m)
{
    GLfloat f[16];
    to_floats(m, f, 16);
    glLoadMatrixf(f);
}

SGL_EXPORT void GL_APIENTRY glMultMatrixx(const GLfixed *m)
{
    GLfloat f[16];
    to_floats(m, f, 16);
    glMultMatrixf(f);
}

SGL_EXPORT void GL_APIENTRY glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    glFrustum(X(l), X(r), X(b), X(t), X(n), X(f));
}

SGL_EXPORT void GL_APIENTRY glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    glOrtho(X(l), X(r), X(b), X(t), X(n), X(f));
}

SGL_EXPORT void GL_APIENTRY glDepthRangex(GLfixed n, GLfixed f) { glDepthRange(X(n), X(f)); }

SGL_EXPORT void GL_APIENTRY glClipPlanex(GLenum plane, const GLfixed *equation)
{
    GLdouble e[4];
    for (int i = 0; i < 4; i++) e[i] = X(equation[i]);
    glClipPlane(plane, e);
}

SGL_EXPORT void GL_APIENTRY glGetClipPlanex(GLenum plane, GLfixed *equation)
{
    GLdouble e[4] = {0, 0, 0, 0};
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetClipPlane(plane, e);
    /* Write nothing when the query raised an error. */
    if (ctx->error != before) return;
    for (int i = 0; i < 4; i++) equation[i] = FX(e[i]);
}

SGL_EXPORT void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) { glColor4f(X(r), X(g), X(b), X(a)); }
SGL_EXPORT void GL_APIENTRY glNormal3x(GLfixed nx, GLfixed ny, GLfixed nz) { glNormal3f(X(nx), X(ny), X(nz)); }
SGL_EXPORT void GL_APIENTRY glMultiTexCoord4x(GLenum texture, GLfixed s, GLfixed t, GLfixed r, GLfixed q)
{
    glMultiTexCoord4f(texture, X(s), X(t), X(r), X(q));
}

/* ---- lighting (§2.12) ---- */

/* Values of a light or material parameter (ES 1.1 table 2.7). */
static int light_values(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_SPOT_DIRECTION: return 3;
    default: return 1;
    }
}

SGL_EXPORT void GL_APIENTRY glLightx(GLenum light, GLenum pname, GLfixed param) { glLightf(light, pname, X(param)); }

SGL_EXPORT void GL_APIENTRY glLightxv(GLenum light, GLenum pname, const GLfixed *params)
{
    GLfloat f[4];
    to_floats(params, f, light_values(pname));
    glLightfv(light, pname, f);
}

SGL_EXPORT void GL_APIENTRY glLightModelx(GLenum pname, GLfixed param) { glLightModelf(pname, X(param)); }

SGL_EXPORT void GL_APIENTRY glLightModelxv(GLenum pname, const GLfixed *params)
{
    GLfloat f[4];
    to_floats(params, f, light_values(pname));
    glLightModelfv(pname, f);
}

SGL_EXPORT void GL_APIENTRY glMaterialx(GLenum face, GLenum pname, GLfixed param)
{
    glMaterialf(face, pname, X(param));
}

SGL_EXPORT void GL_APIENTRY glMaterialxv(GLenum face, GLenum pname, const GLfixed *params)
{
    GLfloat f[4];
    to_floats(params, f, light_values(pname));
    glMaterialfv(face, pname, f);
}

SGL_EXPORT void GL_APIENTRY glGetLightxv(GLenum light, GLenum pname, GLfixed *params)
{
    GLfloat f[4] = {0, 0, 0, 0};
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetLightfv(light, pname, f);
    if (ctx->error == before) to_fixed(f, params, light_values(pname));
}

SGL_EXPORT void GL_APIENTRY glGetMaterialxv(GLenum face, GLenum pname, GLfixed *params)
{
    GLfloat f[4] = {0, 0, 0, 0};
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetMaterialfv(face, pname, f);
    if (ctx->error == before) to_fixed(f, params, light_values(pname));
}

/* ---- rasterization and per-fragment state (§3, §4) ---- */

SGL_EXPORT void GL_APIENTRY glPointSizex(GLfixed size) { glPointSize(X(size)); }
SGL_EXPORT void GL_APIENTRY glLineWidthx(GLfixed width) { glLineWidth(X(width)); }
SGL_EXPORT void GL_APIENTRY glPolygonOffsetx(GLfixed factor, GLfixed units) { glPolygonOffset(X(factor), X(units)); }
SGL_EXPORT void GL_APIENTRY glAlphaFuncx(GLenum func, GLfixed ref) { glAlphaFunc(func, X(ref)); }
SGL_EXPORT void GL_APIENTRY glClearColorx(GLfixed r, GLfixed g, GLfixed b, GLfixed a)
{
    glClearColor(X(r), X(g), X(b), X(a));
}
SGL_EXPORT void GL_APIENTRY glClearDepthx(GLfixed depth) { glClearDepth(X(depth)); }

SGL_EXPORT void GL_APIENTRY glSampleCoveragex(GLclampx value, GLboolean invert)
{
    glSampleCoverage(X(value), invert);
}

SGL_EXPORT void GL_APIENTRY glPointParameterx(GLenum pname, GLfixed param) { glPointParameterf(pname, X(param)); }

SGL_EXPORT void GL_APIENTRY glPointParameterxv(GLenum pname, const GLfixed *params)
{
    GLfloat f[3];
    to_floats(params, f, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1);
    glPointParameterfv(pname, f);
}

SGL_EXPORT void GL_APIENTRY glFogx(GLenum pname, GLfixed param)
{
    if (pname == GL_FOG_MODE) glFogf(pname, (GLfloat)param); /* an enum */
    else glFogf(pname, X(param));
}

SGL_EXPORT void GL_APIENTRY glFogxv(GLenum pname, const GLfixed *params)
{
    GLfloat f[4];
    if (pname == GL_FOG_MODE) f[0] = (GLfloat)params[0];
    else to_floats(params, f, pname == GL_FOG_COLOR ? 4 : 1);
    glFogfv(pname, f);
}

/* ---- texturing (§3.7) ---- */

/* Is a texture environment or parameter value an enum or boolean (passed
 * as it is) rather than a number? The numbers of the environment: the
 * scales, the colour, EXT_texture_lod_bias's bias. */
static bool texenv_enum(GLenum pname)
{
    return pname != GL_RGB_SCALE && pname != GL_ALPHA_SCALE && pname != GL_TEXTURE_ENV_COLOR &&
           pname != GL_TEXTURE_LOD_BIAS_EXT;
}
static bool texparam_enum(GLenum pname)
{
    /* ES 1.1 table 3.10: filters, wraps and GENERATE_MIPMAP; the desktop
     * numbers (LOD, priority, border colour) convert. */
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: case GL_TEXTURE_MAG_FILTER: case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T:
    case GL_GENERATE_MIPMAP: return true;
    default: return false;
    }
}

SGL_EXPORT void GL_APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed param)
{
    if (texenv_enum(pname)) glTexEnvi(target, pname, param);
    else glTexEnvf(target, pname, X(param));
}

SGL_EXPORT void GL_APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed *params)
{
    if (texenv_enum(pname)) {
        glTexEnviv(target, pname, params);
        return;
    }
    GLfloat f[4];
    to_floats(params, f, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
    glTexEnvfv(target, pname, f);
}

SGL_EXPORT void GL_APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed *params)
{
    if (texenv_enum(pname)) {
        glGetTexEnviv(target, pname, params);
        return;
    }
    GLfloat f[4] = {0, 0, 0, 0};
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetTexEnvfv(target, pname, f);
    if (ctx->error == before) to_fixed(f, params, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
}

SGL_EXPORT void GL_APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed param)
{
    if (texparam_enum(pname)) glTexParameteri(target, pname, param);
    else glTexParameterf(target, pname, X(param));
}

SGL_EXPORT void GL_APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed *params)
{
    if (texparam_enum(pname)) {
        glTexParameteriv(target, pname, params);
        return;
    }
    GLfloat f[4];
    to_floats(params, f, pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1);
    glTexParameterfv(target, pname, f);
}

SGL_EXPORT void GL_APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed *params)
{
    if (texparam_enum(pname)) {
        glGetTexParameteriv(target, pname, params);
        return;
    }
    GLfloat f[4] = {0, 0, 0, 0};
    SGL_GET_CONTEXT(ctx);
    GLenum before = ctx->error;
    glGetTexParameterfv(target, pname, f);
    if (ctx->error == before) to_fixed(f, params, pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1);
}

/* ---- state queries (§6.1.2) ---- */

SGL_EXPORT void GL_APIENTRY glGetFixedv(GLenum pname, GLfixed *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_get_values v;
    if (!(sgl_is_gles1(ctx) && sgl_gles1_get_lookup(ctx, pname, &v)) && !sgl_get_lookup(ctx, pname, &v)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a state variable");
        return;
    }
    /* Booleans are 0 or 1.0, integers and enums their value, floats
     * rounded to fixed: GetFloatv's values, in S15.16. */
    for (int i = 0; i < v.count; i++) params[i] = FX(v.v[i]);
}

/* OES_query_matrix: the current matrix as mantissas in [0.5, 1) (fixed)
 * and exponents; every value is representable, so the status is 0. */
SGL_EXPORT GLbitfield GL_APIENTRY glQueryMatrixxOES(GLfixed *mantissa, GLint *exponent)
{
    SGL_GET_CONTEXT_RET(ctx, ~0u);
    GLenum mode = ctx->transform.matrix_mode;
    GLenum which = mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                   : mode == GL_TEXTURE  ? GL_TEXTURE_MATRIX
                                         : GL_MODELVIEW_MATRIX;
    sgl_get_values v;
    if (!sgl_get_lookup(ctx, which, &v)) return ~0u;
    GLbitfield status = 0;
    for (int i = 0; i < 16; i++) {
        if (!isfinite(v.v[i])) status |= 1u << i; /* "not a number or infinite" */
        int e = 0;
        double m = isfinite(v.v[i]) ? frexp(v.v[i], &e) : 0.0;
        mantissa[i] = FX(m);
        exponent[i] = e;
    }
    return status;
}
