/* OpenGL ES 1.1 common profile (the "OpenGL ES 1.1.12 Full Specification",
 * "ES 1.1" below) on softgl's one pipeline. An ES context is an sgl_context
 * whose api is SGL_API_GLES1 (set by EGL, winsys/egl/egl_context.c); ES 1.1
 * is a subset of the GL 1.5 fixed-function pipeline, so ES commands are the
 * desktop ones, and this layer adds only what ES has and desktop GL lacks
 * (docs/GLES1.md):
 *   gles1_fixed.c     the fixed-point (GLfixed, S15.16) commands, each
 *                     converting and calling the float command; glGetFixedv
 *   gles1_float.c     the single-precision forms desktop GL has only in
 *                     double (glClearDepthf, glOrthof ...)
 *   gles1_state.c     the ES differences of shared commands: strings,
 *                     glGet state only ES has, array types, the texture
 *                     image rules, the point size array
 *   gles1_paletted.c  GL_OES_compressed_paletted_texture (ES 1.1 §3.7.3)
 * Desktop-only features stay reachable through their desktop entry points
 * (libsoftgl exports them; libGLESv1_CM.so.1 does not): ES 1.1 leaves
 * their behaviour in an ES context undefined, softgl runs them. This header
 * includes no GLES header, so desktop sources can include it. */
#ifndef SGL_API_GLES1_H
#define SGL_API_GLES1_H

#include "state/context.h"

/* The ES enums desktop sources need (values: ES 1.1 and its OES
 * extensions; GLES/gl.h, GLES/glext.h). */
#ifndef GL_FIXED
#define GL_FIXED 0x140C
#endif
#define SGL_GL_POINT_SIZE_ARRAY_OES 0x8B9C
#define SGL_GL_POINT_SIZE_ARRAY_TYPE_OES 0x898A
#define SGL_GL_POINT_SIZE_ARRAY_STRIDE_OES 0x898B
#define SGL_GL_POINT_SIZE_ARRAY_POINTER_OES 0x898C
#define SGL_GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES 0x8B9F

static inline bool sgl_is_gles1(const sgl_context *ctx) { return ctx->api == SGL_API_GLES1; }

/* A GLfixed (S15.16) as a float, and back with rounding and saturation
 * (ES 1.1 §2.1.2). */
static inline float sgl_fixed_to_float(GLint x) { return (float)x * (1.0f / 65536.0f); }
SGL_HIDDEN GLint sgl_float_to_fixed(double f);

/* glGetString in an ES context: GL_VERSION, GL_EXTENSIONS (api/version.h's
 * ES table); NULL for a name ES does not have (the caller raises
 * GL_INVALID_ENUM). */
SGL_HIDDEN const GLubyte *sgl_gles1_string(GLenum name);

/* State only an ES context has, for glGet (GL_IMPLEMENTATION_COLOR_READ_*,
 * the point size array, the matrices as float bits): false if pname is not
 * one of it. */
struct sgl_get_values;
SGL_HIDDEN bool sgl_gles1_get_lookup(sgl_context *ctx, GLenum pname, struct sgl_get_values *out);

/* ES 1.1 table 2.4: may array (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,
 * GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_POINT_SIZE_ARRAY_OES) take
 * components of type? And size of them (*size_ok)? */
SGL_HIDDEN bool sgl_gles1_array_type_ok(GLenum array, GLint size, GLenum type, bool *size_ok);

/* ES 1.1 §3.7.1 for glTexImage2D / glCopyTexImage2D / glTexSubImage2D:
 * raises the error ES names and returns false for an internal format,
 * format or type ES does not have, or an internal format that is not the
 * format. format/type 0: not checked (copies). */
SGL_HIDDEN bool sgl_gles1_tex_image_ok(sgl_context *ctx, GLint internalformat, GLenum format, GLenum type);

/* GL_OES_compressed_paletted_texture: is format one of the ten
 * GL_PALETTE*_OES formats, and glCompressedTexImage2D of one (decoded to
 * an uncompressed image, every level given). */
SGL_HIDDEN bool sgl_gles1_is_paletted(GLenum format);
SGL_HIDDEN void sgl_gles1_compressed_paletted(sgl_context *ctx, GLenum target, GLint level, GLenum internalformat,
                                              GLsizei width, GLsizei height, GLint border, GLsizei image_size,
                                              const void *data);

#endif
