/* The OSMesa offscreen API: a GL context that renders into memory the
 * application owns. The application's buffer *is* the colour buffer
 * (nothing is copied), so it holds the image as soon as each command
 * returns — in particular after glFinish/glFlush. */
#include <GL/osmesa.h>
#include "raster/bins.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/proc_table.h"
#include "common/gl_debug.h"
#include "export/export.h"
#include "state/context.h"
#include "winsys/context_version.h"

#define OSMESA_MAX_SIZE SGL_MAX_VIEWPORT

struct osmesa_context {
    sgl_context *gl;
    GLenum format;
    int depth_bits, stencil_bits, accum_bits;
    sgl_framebuffer fb;
    void *buffer;
    GLenum type;
    int width, height;
    int row_length;     /* pixels per row as stored; 0 = width */
    bool y_up;
    bool clamp;
};

static OSMesaContext create(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits)
{
    /* A negative buffer size is no request that can be met: NULL, as
     * Mesa's OSMesaCreateContextExt answers (measured). */
    if (depth_bits < 0 || stencil_bits < 0 || accum_bits < 0) return NULL;
    switch (format) {
    case OSMESA_RGBA: case OSMESA_BGRA: case OSMESA_ARGB: case OSMESA_RGB: case OSMESA_BGR:
    case OSMESA_RGB_565: break;
    default: return NULL; /* colour index and unknown formats */
    }
    OSMesaContext c = calloc(1, sizeof(*c));
    if (!c) return NULL;
    c->gl = sgl_context_create();
    if (!c->gl) {
        free(c);
        return NULL;
    }
    c->gl->winsys = c;
    c->format = format;
    /* Depth: 0, 16, 24 or 32 bits; other requests get the next size up. */
    c->depth_bits = depth_bits <= 0 ? 0 : depth_bits <= 16 ? 16 : depth_bits <= 24 ? 24 : 32;
    c->stencil_bits = stencil_bits > 0 ? 8 : 0;
    c->accum_bits = accum_bits > 0 ? 16 : 0;
    c->y_up = true;
    c->clamp = true;
    c->fb.draw_index = SGL_FB_FRONT;
    c->fb.read_index = SGL_FB_FRONT;
    return c;
}

SGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                           GLint accumBits, OSMesaContext sharelist)
{
    OSMesaContext c = create(format, depthBits, stencilBits, accumBits);
    /* The new context shares display lists (and texture objects) with
     * sharelist's share group. */
    if (c && sharelist) sgl_context_share(c->gl, sharelist->gl);
    return c;
}

SGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    /* Like Mesa: a depth buffer, an 8-bit stencil buffer, no accumulation. */
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

SGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist)
{
    GLenum format = OSMESA_RGBA;
    int depth = 24, stencil = 8, accum = 0, profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
    for (int i = 0; attribList && attribList[i]; i += 2) {
        int v = attribList[i + 1];
        switch (attribList[i]) {
        case OSMESA_FORMAT: format = (GLenum)v; break;
        case OSMESA_DEPTH_BITS: depth = v; break;
        case OSMESA_STENCIL_BITS: stencil = v; break;
        case OSMESA_ACCUM_BITS: accum = v; break;
        case OSMESA_PROFILE: profile = v; break;
        case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
        case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
        default: return NULL;
        }
    }
    /* Only a compatibility context of a version softgl implements (the
     * rule GLX and EGL context requests follow too). */
    if (profile != OSMESA_COMPAT_PROFILE) return NULL;
    if (!sgl_gl_version_provided(major, minor)) return NULL;
    OSMesaContext c = create(format, depth, stencil, accum);
    if (c && sharelist) sgl_context_share(c->gl, sharelist->gl);
    return c;
}

SGL_EXPORT void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c)
{
    if (!c) return;
    if (sgl_current_context() == c->gl) sgl_set_current_context(NULL);
    sgl_framebuffer_free_ancillary(&c->fb);
    sgl_context_destroy(c->gl);
    free(c);
}

static sgl_pixel_format pixel_format(GLenum format, GLenum type)
{
    switch (format) {
    case OSMESA_BGRA: return SGL_FMT_BGRA8;
    case OSMESA_ARGB: return SGL_FMT_ARGB8;
    case OSMESA_RGB: return SGL_FMT_RGB8;
    case OSMESA_BGR: return SGL_FMT_BGR8;
    case OSMESA_RGB_565: return SGL_FMT_RGB565;
    default: return type == GL_FLOAT ? SGL_FMT_RGBA_FLOAT : SGL_FMT_RGBA8;
    }
}

/* Describe the application's buffer with the current pixel-store modes. */
static void map_color_buffer(OSMesaContext c)
{
    sgl_pixel_format pf = pixel_format(c->format, c->type);
    int row_pixels = c->row_length > 0 ? c->row_length : c->width;
    ptrdiff_t row_bytes = (ptrdiff_t)row_pixels * sgl_pixel_format_bytes(pf);
    sgl_colorbuf_init(&c->fb.color[SGL_FB_FRONT], c->buffer, c->width, c->height, row_bytes, pf, c->y_up);
    c->fb.color[SGL_FB_FRONT].clamp = c->clamp;
}

SGL_EXPORT GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type, GLsizei width,
                                                  GLsizei height)
{
    if (!c) {
        sgl_set_current_context(NULL);
        return GL_TRUE;
    }
    if (!buffer || width < 1 || height < 1 || width > OSMESA_MAX_SIZE || height > OSMESA_MAX_SIZE)
        return GL_FALSE;
    /* As Mesa: 565 only with its packed type, float only for RGBA. */
    bool type_ok = c->format == OSMESA_RGB_565 ? type == GL_UNSIGNED_SHORT_5_6_5
                                               : (type == GL_UNSIGNED_BYTE || (type == GL_FLOAT && c->format == OSMESA_RGBA));
    if (!type_ok) return GL_FALSE;
    /* Drawing binned for the previous buffer or size goes there first. */
    sgl_bins_flush(c->gl);

    if (c->fb.width != width || c->fb.height != height || (!c->fb.depth && c->depth_bits) ||
        (!c->fb.stencil && c->stencil_bits)) {
        if (!sgl_framebuffer_alloc_ancillary(&c->fb, width, height, c->depth_bits, c->stencil_bits,
                                             c->accum_bits))
            return GL_FALSE;
    }
    c->buffer = buffer;
    c->type = type;
    c->width = width;
    c->height = height;
    c->fb.width = width;
    c->fb.height = height;
    c->fb.double_buffered = false;
    int bits = c->format == OSMESA_RGB_565 ? 5 : (type == GL_FLOAT ? 32 : 8);
    c->fb.red_bits = c->fb.blue_bits = bits;
    c->fb.green_bits = c->format == OSMESA_RGB_565 ? 6 : bits;
    c->fb.alpha_bits = (c->format == OSMESA_RGB || c->format == OSMESA_BGR || c->format == OSMESA_RGB_565) ? 0 : bits;
    map_color_buffer(c);
    sgl_context_bind_framebuffer(c->gl, &c->fb, &c->fb);
    sgl_set_current_context(c->gl);
    return GL_TRUE;
}

SGL_EXPORT OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void)
{
    sgl_context *gl = sgl_current_context();
    return gl ? (OSMesaContext)gl->winsys : NULL;
}

static OSMesaContext current_osmesa(void)
{
    sgl_context *gl = sgl_current_context();
    return gl ? (OSMesaContext)gl->winsys : NULL;
}

static void unknown_pname(const char *func, GLint pname)
{
    if (sgl_gl_debug_on()) fprintf(stderr, "softgl: %s: pname 0x%x is not accepted (ignored)\n", func, (unsigned)pname);
}

SGL_EXPORT void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value)
{
    OSMesaContext c = current_osmesa();
    if (!c) return;
    sgl_bins_flush(c->gl); /* binned drawing keeps the layout it was binned with */
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value < 0) {
            sgl_error_why(c->gl, GL_INVALID_VALUE, "OSMESA_ROW_LENGTH is negative");
            return;
        }
        c->row_length = value;
        break;
    case OSMESA_Y_UP:
        c->y_up = value != 0;
        break;
    default:
        /* OSMesa calls are not GL commands: an unknown name raises no GL
         * error (llvmpipe's OSMesa only prints a warning), so glGetError
         * after it answers as with Mesa. SOFTGL_DEBUG says it. */
        unknown_pname("OSMesaPixelStore", pname);
        return;
    }
    if (c->buffer) map_color_buffer(c);
}

SGL_EXPORT void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value)
{
    OSMesaContext c = current_osmesa();
    switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; return;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; return;
    case OSMESA_FORMAT: *value = c ? (GLint)c->format : 0; return;
    case OSMESA_TYPE: *value = c ? (GLint)c->type : 0; return;
    case OSMESA_ROW_LENGTH: *value = c ? c->row_length : 0; return;
    case OSMESA_Y_UP: *value = c ? c->y_up : 0; return;
    case OSMESA_MAX_WIDTH: *value = OSMESA_MAX_SIZE; return;
    case OSMESA_MAX_HEIGHT: *value = OSMESA_MAX_SIZE; return;
    default:
        /* As OSMesaPixelStore: no GL error, *value untouched (as Mesa). */
        unknown_pname("OSMesaGetIntegerv", pname);
        return;
    }
}

SGL_EXPORT GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                     GLint *bytesPerValue, void **buffer)
{
    if (!c || !c->fb.depth) {
        *width = *height = *bytesPerValue = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    *width = c->width;
    *height = c->height;
    *bytesPerValue = (GLint)sizeof(uint32_t);
    sgl_bins_flush(c->gl); /* the caller reads it now */
    *buffer = c->fb.depth;
    return GL_TRUE;
}

SGL_EXPORT GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format,
                                                     void **buffer)
{
    if (!c || !c->buffer) {
        *width = *height = *format = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    *width = c->width;
    *height = c->height;
    *format = (GLint)c->format;
    sgl_bins_flush(c->gl); /* the caller reads it now */
    if (c->gl->export_rec) sgl_export_frame_end(c->gl); /* SOFTGL_EXPORT's page (export/export.h) */
    *buffer = c->buffer;
    return GL_TRUE;
}

SGL_EXPORT OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName)
{
    if (!funcName) return NULL;
    return (OSMESAproc)sgl_proc_lookup(funcName);
}

SGL_EXPORT void GLAPIENTRY OSMesaColorClamp(GLboolean enable)
{
    OSMesaContext c = current_osmesa();
    if (!c) return;
    c->clamp = enable != GL_FALSE;
    if (c->buffer) map_color_buffer(c);
}
