/* The OpenGL versions a context-creation request may name, shared by
 * GLX_ARB_create_context and EGL_KHR_create_context / EGL 1.5 §3.7.1.1:
 * asking for a version that does not exist is an error (BadMatch,
 * EGL_BAD_MATCH), and so is one softgl does not provide. */
#ifndef SGL_WINSYS_CONTEXT_VERSION_H
#define SGL_WINSYS_CONTEXT_VERSION_H

#include "api/version.h"

#include <stdbool.h>

/* The OpenGL versions that were ever defined (1.0-1.5, 2.0-2.1, 3.0-3.3,
 * 4.0-4.6). */
static inline bool sgl_gl_version_defined(int major, int minor)
{
    switch (major) {
    case 1: return minor >= 0 && minor <= 5;
    case 2: return minor >= 0 && minor <= 1;
    case 3: return minor >= 0 && minor <= 3;
    case 4: return minor >= 0 && minor <= 6;
    default: return false;
    }
}

/* A context of the requested version "or any later version that is
 * backwards compatible with it" (GLX_ARB_create_context,
 * EGL_KHR_create_context): softgl's one kind of context, whose
 * GL_VERSION is SGL_GL_VERSION_MAJOR.MINOR (api/version.h), provides the
 * versions up to that one; a later one (a program asking for 2.1 when
 * GL_VERSION says 1.2) cannot be given. */
static inline bool sgl_gl_version_provided(int major, int minor)
{
    return sgl_gl_version_defined(major, minor) &&
           (major < SGL_GL_VERSION_MAJOR || (major == SGL_GL_VERSION_MAJOR && minor <= SGL_GL_VERSION_MINOR));
}

/* The OpenGL ES versions that were ever defined (1.0, 1.1, 2.0, 3.0-3.2)
 * and those softgl provides: an OpenGL ES 1.1 common profile context
 * (api/gles1.h), which is also what a 1.0 request gets (ES 1.1 is
 * backwards compatible with 1.0), and OpenGL ES 2.0 (api/gles2.h). There
 * is no OpenGL ES 3 here: a request for one is EGL_BAD_MATCH (EGL 1.5
 * §3.7.1.1). */
static inline bool sgl_gles_version_defined(int major, int minor)
{
    switch (major) {
    case 1: return minor == 0 || minor == 1;
    case 2: return minor == 0;
    case 3: return minor >= 0 && minor <= 2;
    default: return false;
    }
}

static inline bool sgl_gles_version_provided(int major, int minor)
{
    return sgl_gles_version_defined(major, minor) && (major == 1 || major == 2);
}

#endif
