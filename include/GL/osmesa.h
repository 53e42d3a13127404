/*
 * GL/osmesa.h -- part of softgl. Written by hand (not generated).
 *
 * The OSMesa off-screen rendering interface: the application hands softgl a
 * block of its own memory and softgl renders into it, with no window system.
 * Names, values and prototypes are those of the established OSMesa API, so
 * programs written for it compile and link against softgl unchanged; the
 * test tests/abi compares every value and prototype here with the system's
 * <GL/osmesa.h> at compile time.
 */

/* The conventional guard, so a later #include <GL/osmesa.h> that finds
 * another copy is a no-op (see the note in GL/gl.h). */
#ifndef OSMESA_H
#define OSMESA_H

#include "gl.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Pixel layouts of the colour buffer (the format argument) ----
 * Colour index and the two GL-named layouts reuse the GL enum values; the
 * others are small private codes. */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* ---- OSMesaPixelStore parameters ---- */
#define OSMESA_ROW_LENGTH 0x10 /* pixels per row in the buffer, 0 = width */
#define OSMESA_Y_UP 0x11       /* nonzero: row 0 is the bottom row (GL's order) */

/* ---- OSMesaGetIntegerv queries ---- */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* ---- OSMesaCreateContextAttribs keys and values ----
 * The attribute list is pairs of (key, value) closed by a single 0. */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An off-screen rendering context. The structure stays private to softgl;
 * only the tag is fixed, because it is part of the type's identity. */
typedef struct osmesa_context *OSMesaContext;

/* What OSMesaGetProcAddress returns: a function pointer to cast to the right
 * type before calling. The empty parameter list (not "void") is deliberate:
 * it is the established type, and in C a typedef may only be repeated with
 * exactly the same type. */
typedef void (*OSMESAproc)();

/* New context rendering pixels of the given layout (OSMESA_RGBA, ...), with
 * the implementation's default depth and stencil buffers. If
 * sharelist is not NULL the new context shares display lists and texture
 * objects with it. Returns NULL on failure. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* As OSMesaCreateContext, choosing the bit depth of each ancillary buffer
 * (0 = no such buffer). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist);

/* As OSMesaCreateContext, with everything given as a 0-terminated list of
 * OSMESA_* key/value pairs (format, buffer depths, profile, version). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);

/* Frees a context. The application's buffer is never freed by softgl. */
GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);

/* Makes ctx current on the calling thread and binds it to buffer, an array
 * of width x height pixels of the context's format; type is the component
 * type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT or, for
 * OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5). Returns GL_TRUE on success. */
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height);

/* The context current on the calling thread, or NULL. */
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);

/* Sets how the current context addresses its buffer: OSMESA_ROW_LENGTH or
 * OSMESA_Y_UP. */
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);

/* Queries the current context: one of the OSMESA_* query names above. */
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);

/* Exposes the depth buffer of context c: its size, the bytes of one depth
 * value and the address of the first value. Returns GL_FALSE if c has no
 * depth buffer. */
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *bytesPerValue, void **buffer);

/* Exposes the colour buffer bound to context c: its size, its pixel layout
 * (OSMESA_FORMAT) and its address. Returns GL_FALSE if none is bound. */
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format, void **buffer);

/* Address of the GL or OSMesa function called funcName, or NULL. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);

/* Whether fragment colours are clamped to [0,1] (matters for GL_FLOAT
 * buffers only). */
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);

/* Enables or disables a named post-processing filter on the context's
 * output. Declared for source compatibility; softgl may implement no
 * filters. */
GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter, unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
