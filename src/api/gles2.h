/* OpenGL ES 2.0 (the "OpenGL ES Common Profile Specification Version
 * 2.0.25", "ES 2.0" below) on softgl's one pipeline. ES 2.0 is a subset of
 * OpenGL 2.1 without the fixed-function pipeline, so an ES 2.0 context is
 * an sgl_context whose api is SGL_API_GLES2 (set by EGL,
 * winsys/egl/egl_context.c) running the desktop commands; this layer adds
 * what ES 2.0 has and desktop GL lacks, and the shading language is GLSL
 * ES 1.00 (glsl/, docs/GLES2.md):
 *   gles2_state.c  the strings, the state only ES 2.0 has (glGet),
 *                  glGetShaderPrecisionFormat, glReleaseShaderCompiler,
 *                  glShaderBinary
 * glClearDepthf and glDepthRangef are api/gles1_float.c's. */
#ifndef SGL_API_GLES2_H
#define SGL_API_GLES2_H

#include "state/context.h"

static inline bool sgl_is_gles2(const sgl_context *ctx) { return ctx->api == SGL_API_GLES2; }

/* glGetString in an ES 2.0 context: GL_VERSION, GL_SHADING_LANGUAGE_VERSION,
 * GL_EXTENSIONS; NULL for another name but GL_VENDOR/GL_RENDERER (the
 * caller raises GL_INVALID_ENUM). */
SGL_HIDDEN const GLubyte *sgl_gles2_string(GLenum name);

/* State only an ES 2.0 context has (ES 2.0 table 6.18-6.20:
 * GL_SHADER_COMPILER, the binary formats, the uniform and varying vector
 * limits, GL_IMPLEMENTATION_COLOR_READ_*): false if pname is not one. */
struct sgl_get_values;
SGL_HIDDEN bool sgl_gles2_get_lookup(sgl_context *ctx, GLenum pname, struct sgl_get_values *out);

/* Makes a new context an ES 2.0 one (api = SGL_API_GLES2) and sets the
 * state ES 2.0 fixes where GL 2.1 has a switch: points are always point
 * sprites with gl_PointCoord, sized by gl_PointSize (ES 2.0 §3.3; there is
 * no GL_POINT_SPRITE or GL_VERTEX_PROGRAM_POINT_SIZE to enable). */
SGL_HIDDEN void sgl_gles2_init_context(sgl_context *ctx);

#endif
