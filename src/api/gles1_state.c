/* The OpenGL ES 1.1 differences of commands both APIs share (api/gles1.h):
 * the strings, the state only ES has (glGet), the array types of ES 1.1
 * table 2.4 and the texture image rules of §3.7.1. */
#include "api/gles1.h"
#include "api/buffer.h"
#include "api/get_table.h"
#include "api/version.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <math.h>
#include <string.h>

GLint sgl_float_to_fixed(double f)
{
    /* ES 1.1 §2.1.2: S15.16, the nearest value; out of range saturates. */
    double x = nearbyint(f * 65536.0);
    if (isnan(x)) return 0;
    if (x <= -2147483648.0) return INT32_MIN;
    if (x >= 2147483647.0) return INT32_MAX;
    return (GLint)x;
}

const GLubyte *sgl_gles1_string(GLenum name)
{
    /* ES 1.1 §6.1.5: VENDOR, RENDERER, VERSION and EXTENSIONS (no
     * shading language). */
    switch (name) {
    case GL_VERSION: return (const GLubyte *)SGL_GLES1_VERSION_STRING;
    case GL_EXTENSIONS: return (const GLubyte *)SGL_GLES1_EXTENSIONS_STRING;
    default: return NULL;
    }
}

/* The compressed formats glCompressedTexImage2D takes in an ES context
 * (GL_COMPRESSED_TEXTURE_FORMATS, ES 1.1 table 6.20). */
static const GLenum compressed_formats[] = {
    GL_PALETTE4_RGB8_OES,  GL_PALETTE4_RGBA8_OES,  GL_PALETTE4_R5_G6_B5_OES, GL_PALETTE4_RGBA4_OES,
    GL_PALETTE4_RGB5_A1_OES, GL_PALETTE8_RGB8_OES, GL_PALETTE8_RGBA8_OES,    GL_PALETTE8_R5_G6_B5_OES,
    GL_PALETTE8_RGBA4_OES, GL_PALETTE8_RGB5_A1_OES,
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, /* GL_EXT_texture_compression_dxt1 */
};

static bool matrix_bits(sgl_context *ctx, GLenum matrix, sgl_get_values *out)
{
    /* OES_matrix_get: the matrix's floats, their bits read as integers. */
    if (!sgl_get_lookup(ctx, matrix, out)) return false;
    for (int i = 0; i < out->count; i++) {
        float f = (float)out->v[i];
        int32_t bits;
        memcpy(&bits, &f, sizeof(bits));
        out->v[i] = bits;
    }
    out->kind = SGL_GET_KIND_INT;
    return true;
}

bool sgl_gles1_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const sgl_array *ps = &ctx->arrays.point_size;
    out->kind = SGL_GET_KIND_INT;
    out->count = 1;
    switch (pname) {
    /* OES_read_format: the format and type glReadPixels takes besides
     * RGBA/UNSIGNED_BYTE; softgl reads any, so it names that pair. */
    case GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES: out->v[0] = GL_RGBA; return true;
    case GL_IMPLEMENTATION_COLOR_READ_TYPE_OES: out->v[0] = GL_UNSIGNED_BYTE; return true;
    case GL_POINT_SIZE_ARRAY_OES:
        out->kind = SGL_GET_KIND_BOOL;
        out->v[0] = ps->enabled;
        return true;
    case GL_POINT_SIZE_ARRAY_TYPE_OES: out->v[0] = ps->type; return true;
    case GL_POINT_SIZE_ARRAY_STRIDE_OES: out->v[0] = ps->stride; return true;
    case GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES: out->v[0] = ps->buffer ? ps->buffer->name : 0; return true;
    case GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES: return matrix_bits(ctx, GL_MODELVIEW_MATRIX, out);
    case GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES: return matrix_bits(ctx, GL_PROJECTION_MATRIX, out);
    case GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES: return matrix_bits(ctx, GL_TEXTURE_MATRIX, out);
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: out->v[0] = SGL_ARRAY_SIZE(compressed_formats); return true;
    case GL_COMPRESSED_TEXTURE_FORMATS:
        _Static_assert(SGL_ARRAY_SIZE(compressed_formats) <= SGL_GET_MAX_VALUES, "too many formats for glGet");
        out->count = (int)SGL_ARRAY_SIZE(compressed_formats);
        for (int i = 0; i < out->count; i++) out->v[i] = compressed_formats[i];
        return true;
    default: return false;
    }
}

bool sgl_gles1_array_type_ok(GLenum array, GLint size, GLenum type, bool *size_ok)
{
    /* ES 1.1 table 2.4 (with OES_byte_coordinates' bytes for vertices and
     * texture coordinates, which ES 1.1 made core). */
    switch (array) {
    case GL_VERTEX_ARRAY:
    case GL_TEXTURE_COORD_ARRAY:
        *size_ok = size >= 2 && size <= 4;
        return type == GL_BYTE || type == GL_SHORT || type == GL_FIXED || type == GL_FLOAT;
    case GL_NORMAL_ARRAY:
        *size_ok = true;
        return type == GL_BYTE || type == GL_SHORT || type == GL_FIXED || type == GL_FLOAT;
    case GL_COLOR_ARRAY:
        *size_ok = size == 4;
        return type == GL_UNSIGNED_BYTE || type == GL_FIXED || type == GL_FLOAT;
    case GL_POINT_SIZE_ARRAY_OES:
        *size_ok = true;
        return type == GL_FIXED || type == GL_FLOAT;
    default: *size_ok = false; return false;
    }
}

static bool base_format(GLenum f)
{
    return f == GL_ALPHA || f == GL_RGB || f == GL_RGBA || f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA;
}

bool sgl_gles1_tex_image_ok(sgl_context *ctx, GLint internalformat, GLenum format, GLenum type)
{
    /* ES 1.1 §3.7.1: internalformat is one of the five base formats
     * (INVALID_VALUE) ... */
    if (!base_format((GLenum)internalformat)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "internalformat is not a base format of OpenGL ES 1.1");
        return false;
    }
    if (!format) return true;
    /* ... format and type of table 3.4 (INVALID_ENUM), in one of its
     * combinations (INVALID_OPERATION) ... */
    bool type_ok = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_4_4_4_4 ||
                   type == GL_UNSIGNED_SHORT_5_5_5_1;
    if (!base_format(format) || !type_ok) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format or type is not one of OpenGL ES 1.1");
        return false;
    }
    bool combo = type == GL_UNSIGNED_BYTE || (type == GL_UNSIGNED_SHORT_5_6_5 && format == GL_RGB) ||
                 (type != GL_UNSIGNED_SHORT_5_6_5 && format == GL_RGBA);
    if (!combo) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "format and type are not a combination of OpenGL ES 1.1");
        return false;
    }
    /* ... and "internalformat must match format": no conversion is
     * specified (INVALID_OPERATION). */
    if ((GLenum)internalformat != format) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "internalformat does not match format");
        return false;
    }
    return true;
}
