/*
 * softgl GLU — gluErrorString, gluGetString, gluCheckExtension
 * (GLU 1.3 specification §2 "Initialization" and §8 "Errors").
 */
#include "glu_internal.h"

#include <string.h>

#ifndef GL_TABLE_TOO_LARGE
#define GL_TABLE_TOO_LARGE 0x8031
#endif
#ifndef GL_INVALID_FRAMEBUFFER_OPERATION
#define GL_INVALID_FRAMEBUFFER_OPERATION 0x0506
#endif

/* Wording is softgl's own; the spec only requires a printable string. */
static const char *const nurbs_errors[37] = {
    "NURBS: spline order not supported",
    "NURBS: too few knots",
    "NURBS: empty valid knot range",
    "NURBS: knot sequence decreases",
    "NURBS: knot multiplicity exceeds the spline order",
    "NURBS: gluEndCurve without a matching gluBeginCurve",
    "NURBS: gluBeginCurve must come before gluEndCurve",
    "NURBS: geometric data missing or extra",
    "NURBS: piecewise linear trimming curves cannot be drawn",
    "NURBS: domain data missing or extra",
    "NURBS: domain data missing or extra",
    "NURBS: gluEndTrim must come before gluEndSurface",
    "NURBS: gluBeginSurface must come before gluEndSurface",
    "NURBS: trimming curve has the wrong type",
    "NURBS: gluBeginSurface must come before gluBeginTrim",
    "NURBS: gluEndTrim without a matching gluBeginTrim",
    "NURBS: gluBeginTrim must come before gluEndTrim",
    "NURBS: trimming curve invalid or missing",
    "NURBS: gluBeginTrim must come before gluPwlCurve",
    "NURBS: piecewise linear trimming curve used twice",
    "NURBS: piecewise linear trimming curve mixed with a NURBS curve",
    "NURBS: trimming data type used wrongly",
    "NURBS: NURBS curve used twice",
    "NURBS: NURBS curve mixed with a piecewise linear trimming curve",
    "NURBS: NURBS surface used twice",
    "NURBS: invalid property",
    "NURBS: gluEndSurface without a matching gluBeginSurface",
    "NURBS: trimming curves intersect or are misoriented",
    "NURBS: trimming curves intersect",
    "NURBS: unused error code",
    "NURBS: trimming curves are not connected",
    "NURBS: unknown knot error",
    "NURBS: negative vertex count",
    "NURBS: negative byte stride",
    "NURBS: unknown type descriptor",
    "NURBS: null control point",
    "NURBS: duplicate point on a piecewise linear trimming curve",
};

static const char *const tess_errors[8] = {
    "tessellation: gluTessBeginPolygon missing",
    "tessellation: gluTessBeginContour missing",
    "tessellation: gluTessEndPolygon missing",
    "tessellation: gluTessEndContour missing",
    "tessellation: coordinate too large",
    "tessellation: intersecting edges need a combine callback",
    "tessellation: error 7",
    "tessellation: error 8",
};

GLUAPI const GLubyte *GLAPIENTRY gluErrorString(GLenum error)
{
    const char *s = NULL;
    switch (error) {
    /* GL errors, GL 2.1 §2.5 table 2.3 (plus the FBO error of GL 3.0). */
    case GL_NO_ERROR:                      s = "no error"; break;
    case GL_INVALID_ENUM:                  s = "invalid enumerant"; break;
    case GL_INVALID_VALUE:                 s = "invalid value"; break;
    case GL_INVALID_OPERATION:             s = "invalid operation"; break;
    case GL_STACK_OVERFLOW:                s = "stack overflow"; break;
    case GL_STACK_UNDERFLOW:               s = "stack underflow"; break;
    case GL_OUT_OF_MEMORY:                 s = "out of memory"; break;
    case GL_TABLE_TOO_LARGE:               s = "table too large"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION: s = "invalid framebuffer operation"; break;
    /* GLU errors, GLU 1.3 §8. */
    case GLU_INVALID_ENUM:                 s = "invalid enumerant"; break;
    case GLU_INVALID_VALUE:                s = "invalid value"; break;
    case GLU_OUT_OF_MEMORY:                s = "out of memory"; break;
    case GLU_INCOMPATIBLE_GL_VERSION:      s = "incompatible GL version"; break;
    case GLU_INVALID_OPERATION:            s = "invalid operation"; break;
    default:
        if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
            s = nurbs_errors[error - GLU_NURBS_ERROR1];
        else if (error >= GLU_TESS_ERROR1 && error <= GLU_TESS_ERROR8)
            s = tess_errors[error - GLU_TESS_ERROR1];
        break;
    }
    return (const GLubyte *)s;
}

/* GLU 1.3 §2: GLU_VERSION is "1.3".  The two registered GLU extensions are
 * both NURBS ones and both are implemented (glu/nurbs*.c): the tessellator
 * mode with its callbacks, and the object-space sampling methods. */
GLUAPI const GLubyte *GLAPIENTRY gluGetString(GLenum name)
{
    switch (name) {
    case GLU_VERSION:    return (const GLubyte *)"1.3";
    case GLU_EXTENSIONS: return (const GLubyte *)"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess";
    default:             return NULL;
    }
}

/* GLU 1.3 §2: true when extName is one of the space-separated words of
 * extString (a prefix of a longer name does not count). */
GLUAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte *extName,
                                              const GLubyte *extString)
{
    if (!extName || !extString)
        return GL_FALSE;
    const char *name = (const char *)extName;
    size_t n = strlen(name);
    if (n == 0 || strchr(name, ' '))
        return GL_FALSE;
    const char *p = (const char *)extString;
    while (*p) {
        while (*p == ' ')
            p++;
        const char *end = p;
        while (*end && *end != ' ')
            end++;
        if ((size_t)(end - p) == n && memcmp(p, name, n) == 0)
            return GL_TRUE;
        p = end;
    }
    return GL_FALSE;
}
