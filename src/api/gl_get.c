/* glGetError, glGetString, glGet{Boolean,Integer,Float,Double}v and
 * glGetPointerv (GL 2.1 spec 2.5, 6.1.1-6.1.2, 6.1.11). The four typed
 * queries share one lookup (api/get_table.c) and differ only in the spec's
 * 6.1.2 conversion of each value. */
#include "api/get_table.h"
#include "api/version.h"
#include "api/gles1.h"
#include "api/gles2.h"

SGL_EXPORT GLenum GLAPIENTRY glGetError(void)
{
    /* glGetError is not one of the commands allowed between glBegin and
     * glEnd (spec 2.6.3): it records GL_INVALID_OPERATION and returns 0,
     * leaving the error for a later glGetError (Mesa does the same). */
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    GLenum e = ctx->error;
    ctx->error = GL_NO_ERROR;
    return e;
}

SGL_EXPORT const GLubyte *GLAPIENTRY glGetString(GLenum name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, NULL);
    if (sgl_is_gles1(ctx) && name != GL_VENDOR && name != GL_RENDERER) {
        const GLubyte *s = sgl_gles1_string(name);
        if (!s) sgl_error_why(ctx, GL_INVALID_ENUM, "name is not a string name of OpenGL ES 1.1");
        return s;
    }
    if (sgl_is_gles2(ctx) && name != GL_VENDOR && name != GL_RENDERER) {
        const GLubyte *s = sgl_gles2_string(name);
        if (!s) sgl_error_why(ctx, GL_INVALID_ENUM, "name is not a string name of OpenGL ES 2.0");
        return s;
    }
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)SGL_GL_VENDOR_STRING;
    case GL_RENDERER: return (const GLubyte *)SGL_GL_RENDERER_STRING;
    case GL_VERSION: return (const GLubyte *)SGL_GL_VERSION_STRING;
    case GL_EXTENSIONS: return (const GLubyte *)SGL_GL_EXTENSIONS_STRING;
    /* GL_ARB_shading_language_100's name (= GL 2.0's GL_SHADING_LANGUAGE_VERSION) */
    case GL_SHADING_LANGUAGE_VERSION_ARB: return (const GLubyte *)SGL_GLSL_VERSION_STRING;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "name is not a string name"); return NULL;
    }
}

/* Common prologue: look pname up, or raise GL_INVALID_ENUM writing nothing
 * (spec 2.5: the erroneous command has no other effect). */
static bool lookup(GLenum pname, sgl_get_values *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, false);
    if (sgl_is_gles1(ctx) && sgl_gles1_get_lookup(ctx, pname, v)) return true;
    if (sgl_is_gles2(ctx) && sgl_gles2_get_lookup(ctx, pname, v)) return true;
    if (!sgl_get_lookup(ctx, pname, v)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a state variable");
        return false;
    }
    return true;
}

SGL_EXPORT void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean *params)
{
    sgl_get_values v;
    if (!lookup(pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = sgl_get_to_boolean(v.kind, v.v[i]);
}

SGL_EXPORT void GLAPIENTRY glGetIntegerv(GLenum pname, GLint *params)
{
    sgl_get_values v;
    if (!lookup(pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = sgl_get_to_integer(v.kind, v.v[i]);
}

/* Spec 6.1.2: booleans become 1.0/0.0, integers and enums their value;
 * both are already stored that way in the doubles. */
SGL_EXPORT void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat *params)
{
    sgl_get_values v;
    if (!lookup(pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = (GLfloat)v.v[i];
}

SGL_EXPORT void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble *params)
{
    sgl_get_values v;
    if (!lookup(pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = v.v[i];
}

SGL_EXPORT void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid **params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const sgl_array_state *a = &ctx->arrays;
    const void *p;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: p = a->vertex.pointer; break;
    case GL_NORMAL_ARRAY_POINTER: p = a->normal.pointer; break;
    case GL_COLOR_ARRAY_POINTER: p = a->color.pointer; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: p = a->secondary.pointer; break;
    case GL_FOG_COORD_ARRAY_POINTER: p = a->fogcoord.pointer; break;
    case GL_INDEX_ARRAY_POINTER: p = a->index.pointer; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: p = a->edgeflag.pointer; break;
    /* Table 6.8: the client active texture unit's array. */
    case GL_TEXTURE_COORD_ARRAY_POINTER: p = a->texcoord[a->client_active_texture].pointer; break;
    /* Table 6.31 (spec 5.2, 5.3) */
    case GL_FEEDBACK_BUFFER_POINTER: p = ctx->feedback.buffer; break;
    case GL_SELECTION_BUFFER_POINTER: p = ctx->select.buffer; break;
    /* ES 1.1 table 6.6 (OES_point_size_array) */
    case SGL_GL_POINT_SIZE_ARRAY_POINTER_OES:
        if (!sgl_is_gles1(ctx)) goto bad;
        p = a->point_size.pointer;
        break;
    default:
    bad: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a pointer name"); return;
    }
    *params = (GLvoid *)p;
}
