/* The OpenGL versions a context-creation request may name, shared by
 * GLX_ARB_create_context and EGL_KHR_create_context / EGL 1.5 §3.7.1.1:
 * asking for a version that does not exist is an error (BadMatch,
 * EGL_BAD_MATCH), and so is one softgl does not provide. */
#ifndef SGL_WINSYS_CONTEXT_VERSION_H
#define SGL_WINSYS_CONTEXT_VERSION_H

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

/* softgl's contexts are compatibility contexts of the fixed-function
 * pipeline: any version up to 2.1 can be given; 3.0 and later (core or
 * compatibility) cannot. */
static inline bool sgl_gl_version_provided(int major, int minor)
{
    return sgl_gl_version_defined(major, minor) && major <= 2;
}

#endif
