/* SOFTGL_DEBUG=1: every GL error is printed on stderr as it is raised,
 * one line naming the GL command, the error and why:
 *
 *   softgl: GL_INVALID_ENUM in glBegin: mode is not a primitive type (first error kept: yes)
 *
 * GL keeps only the first error until glGetError (spec 2.5); the line is
 * printed for every error raised, and says whether this one was kept.
 * sgl_error_at (state/context.c) asks sgl_gl_debug_on() and calls the
 * report only when it is on: when off, an error costs one load of a cached
 * flag more than before. C only (the flag is a C11 atomic). */
#ifndef SGL_COMMON_GL_DEBUG_H
#define SGL_COMMON_GL_DEBUG_H

#include "common.h"

#include <stdatomic.h>

/* -1 until SOFTGL_DEBUG has been read, then 0 or 1. */
SGL_HIDDEN extern atomic_int sgl_gl_debug_state;
SGL_HIDDEN bool sgl_gl_debug_read_env(void);

static inline bool sgl_gl_debug_on(void)
{
    int s = atomic_load_explicit(&sgl_gl_debug_state, memory_order_relaxed);
    return __builtin_expect(s > 0, 0) || (__builtin_expect(s < 0, 0) && sgl_gl_debug_read_env());
}

/* Print the line for `code`, raised by the C function `func` (its
 * __func__) for the reason `why` (NULL: none given). `kept` is the error
 * that was pending before: GL_NO_ERROR means this one is the one kept. */
SGL_HIDDEN void sgl_gl_debug_report(GLenum code, GLenum kept, const char *func, const char *why);

/* "GL_INVALID_ENUM" etc.; NULL for a value that is no GL error. */
SGL_HIDDEN const char *sgl_gl_error_name(GLenum code);

#endif
