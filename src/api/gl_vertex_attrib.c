/* Generic vertex attributes (GL 2.0 spec 2.7, 6.1.14): glVertexAttrib*
 * and the glGetVertexAttrib* queries. The arrays (glVertexAttribPointer,
 * glEnable/DisableVertexAttribArray) are with the other vertex arrays in
 * gl_array.c.
 *
 * Setting generic attribute 0 is a glVertex (compatibility aliasing, 2.7:
 * "setting generic vertex attribute zero specifies a vertex") that also
 * sets a value for draws without an attribute-0 array; the others
 * only set their current value, which no fixed-function stage reads (2.7:
 * there is no aliasing between the other generic attributes and the
 * conventional ones). glVertexAttrib* are compiled into display lists
 * (5.4); the GL_ARB_vertex_shader names (glVertexAttrib*ARB) are exported
 * as these functions (cmake/gen_alias_defsyms.cmake). */
#include "api/vertex_attrib.h"
#include "api/dlist_wrap.h"
#include "state/shared.h"

void sgl_attrib_generic(sgl_context *ctx, GLuint index, float x, float y, float z, float w)
{
    float *c = ctx->current.attrib[index];
    c[0] = x;
    c[1] = y;
    c[2] = z;
    c[3] = w;
    /* attribute 0 also keeps its last value, which a vertex program reads
     * when no array feeds it (as Mesa does; piglit gl-2.0-vertex-const-attr) */
    if (index == 0) sgl_attrib_vertex(ctx, x, y, z, w);
}

static bool index_ok(sgl_context *ctx, GLuint index)
{
    if (index < SGL_MAX_VERTEX_ATTRIBS) return true;
    sgl_error_why(ctx, GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
    return false;
}

/* Between glBegin and glEnd too (2.6.3 lists glVertexAttrib among the
 * commands allowed there). */
static void attrib(GLuint index, float x, float y, float z, float w)
{
    SGL_GET_CONTEXT(ctx);
    if (index_ok(ctx, index)) sgl_attrib_generic(ctx, index, x, y, z, w);
}

/* glVertexAttrib{1,2,3,4}{s,f,d}{,v}: missing components are 0, 0, 1
 * (2.7), values converted straight to floats. */
#define ATTRIB_FUNCS(suffix, type)                                                                         \
    SGL_API(glVertexAttrib1##suffix)(GLuint index, type x) { attrib(index, (float)x, 0.0f, 0.0f, 1.0f); } \
    SGL_API(glVertexAttrib2##suffix)(GLuint index, type x, type y)                                         \
    {                                                                                                      \
        attrib(index, (float)x, (float)y, 0.0f, 1.0f);                                                     \
    }                                                                                                      \
    SGL_API(glVertexAttrib3##suffix)(GLuint index, type x, type y, type z)                                 \
    {                                                                                                      \
        attrib(index, (float)x, (float)y, (float)z, 1.0f);                                                 \
    }                                                                                                      \
    SGL_API(glVertexAttrib4##suffix)(GLuint index, type x, type y, type z, type w)                         \
    {                                                                                                      \
        attrib(index, (float)x, (float)y, (float)z, (float)w);                                             \
    }                                                                                                      \
    SGL_API(glVertexAttrib1##suffix##v)(GLuint index, const type *v)                                       \
    {                                                                                                      \
        attrib(index, (float)v[0], 0.0f, 0.0f, 1.0f);                                                      \
    }                                                                                                      \
    SGL_API(glVertexAttrib2##suffix##v)(GLuint index, const type *v)                                       \
    {                                                                                                      \
        attrib(index, (float)v[0], (float)v[1], 0.0f, 1.0f);                                               \
    }                                                                                                      \
    SGL_API(glVertexAttrib3##suffix##v)(GLuint index, const type *v)                                       \
    {                                                                                                      \
        attrib(index, (float)v[0], (float)v[1], (float)v[2], 1.0f);                                        \
    }

ATTRIB_FUNCS(s, GLshort)
ATTRIB_FUNCS(f, GLfloat)
ATTRIB_FUNCS(d, GLdouble)

/* glVertexAttrib4{b,s,i,f,d,ub,us,ui}v (values as they are) and
 * glVertexAttrib4N{b,s,i,ub,us,ui}v (normalised by table 2.9). */
#define ATTRIB4V(name, type, CONV)                                                                         \
    SGL_API(name)(GLuint index, const type *v) { attrib(index, CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3])); }

ATTRIB4V(glVertexAttrib4bv, GLbyte, F_TO_F)
ATTRIB4V(glVertexAttrib4sv, GLshort, F_TO_F)
ATTRIB4V(glVertexAttrib4iv, GLint, F_TO_F)
ATTRIB4V(glVertexAttrib4fv, GLfloat, F_TO_F)
ATTRIB4V(glVertexAttrib4dv, GLdouble, F_TO_F)
ATTRIB4V(glVertexAttrib4ubv, GLubyte, F_TO_F)
ATTRIB4V(glVertexAttrib4usv, GLushort, F_TO_F)
ATTRIB4V(glVertexAttrib4uiv, GLuint, F_TO_F)
ATTRIB4V(glVertexAttrib4Nbv, GLbyte, B_TO_F)
ATTRIB4V(glVertexAttrib4Nsv, GLshort, S_TO_F)
ATTRIB4V(glVertexAttrib4Niv, GLint, I_TO_F)
ATTRIB4V(glVertexAttrib4Nubv, GLubyte, UB_TO_F)
ATTRIB4V(glVertexAttrib4Nusv, GLushort, US_TO_F)
ATTRIB4V(glVertexAttrib4Nuiv, GLuint, UI_TO_F)

SGL_API(glVertexAttrib4Nub)(GLuint index, GLubyte x, GLubyte y, GLubyte z, GLubyte w)
{
    attrib(index, UB_TO_F(x), UB_TO_F(y), UB_TO_F(z), UB_TO_F(w));
}

/* ---- queries (6.1.14, table 6.7 and 6.4) ---- */

/* The values of pname for attribute index into out (as doubles, exact
 * for every value there is); how many, or 0 after raising the error. */
static int get_attrib(sgl_context *ctx, GLuint index, GLenum pname, double out[4])
{
    if (!index_ok(ctx, index)) return 0;
    const sgl_array *a = &ctx->arrays.attrib[index];
    switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED: out[0] = a->enabled; return 1;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE: out[0] = a->size; return 1;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE: out[0] = a->stride; return 1;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE: out[0] = a->type; return 1;
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: out[0] = a->normalized; return 1;
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING:
        /* 2.9.1; a buffer deleted elsewhere keeps its name here (api/buffer.h). */
        out[0] = a->buffer ? a->buffer->name : 0;
        return 1;
    case GL_CURRENT_VERTEX_ATTRIB:
        /* 6.1.14: attribute 0 has no current value. */
        if (index == 0) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "generic attribute 0 has no current value");
            return 0;
        }
        for (int k = 0; k < 4; k++) out[k] = ctx->current.attrib[index][k];
        return 4;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a vertex attribute parameter");
        return 0;
    }
}

SGL_EXPORT void GLAPIENTRY glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    double v[4];
    int n = get_attrib(ctx, index, pname, v);
    for (int k = 0; k < n; k++) params[k] = v[k];
}

SGL_EXPORT void GLAPIENTRY glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    double v[4];
    int n = get_attrib(ctx, index, pname, v);
    for (int k = 0; k < n; k++) params[k] = (GLfloat)v[k];
}

/* The current value's components as integers are truncated toward zero,
 * as Mesa llvmpipe returns them (the spec leaves the conversion of this
 * query's floats open). */
SGL_EXPORT void GLAPIENTRY glGetVertexAttribiv(GLuint index, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    double v[4];
    int n = get_attrib(ctx, index, pname, v);
    for (int k = 0; k < n; k++) params[k] = v[k] >= 2147483647.0 ? INT32_MAX : v[k] <= -2147483648.0 ? INT32_MIN
                                                                                                     : (GLint)v[k];
}

SGL_EXPORT void GLAPIENTRY glGetVertexAttribPointerv(GLuint index, GLenum pname, GLvoid **pointer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!index_ok(ctx, index)) return;
    if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not GL_VERTEX_ATTRIB_ARRAY_POINTER");
        return;
    }
    *pointer = (GLvoid *)ctx->arrays.attrib[index].pointer;
}
