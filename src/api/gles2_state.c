/* The OpenGL ES 2.0 differences of commands both APIs share (api/gles2.h):
 * the strings and the state only ES 2.0 has, and the three commands ES 2.0
 * has and OpenGL 2.1 does not (ES 2.0 §2.10, §6.1.8). */
#include "api/gles2.h"
#include "api/get_table.h"
#include "api/impl_limits.h"
#include "api/version.h"

#include <GLES2/gl2.h>

void sgl_gles2_init_context(sgl_context *ctx)
{
    ctx->api = SGL_API_GLES2;
    ctx->raster.point_sprite = true;
    ctx->program.vertex_point_size = true;
}

const GLubyte *sgl_gles2_string(GLenum name)
{
    /* ES 2.0 §6.1.5: VENDOR, RENDERER, VERSION, SHADING_LANGUAGE_VERSION,
     * EXTENSIONS. */
    switch (name) {
    case GL_VERSION: return (const GLubyte *)SGL_GLES2_VERSION_STRING;
    case GL_SHADING_LANGUAGE_VERSION: return (const GLubyte *)SGL_GLES2_GLSL_VERSION_STRING;
    case GL_EXTENSIONS: return (const GLubyte *)SGL_GLES2_EXTENSIONS_STRING;
    default: return NULL;
    }
}

bool sgl_gles2_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    (void)ctx;
    out->kind = SGL_GET_KIND_INT;
    out->count = 1;
    switch (pname) {
    /* ES 2.0 §2.10: an online compiler, no binary formats. */
    case GL_SHADER_COMPILER:
        out->kind = SGL_GET_KIND_BOOL;
        out->v[0] = 1;
        return true;
    case GL_NUM_SHADER_BINARY_FORMATS: out->v[0] = 0; return true;
    case GL_SHADER_BINARY_FORMATS: out->count = 0; return true;
    /* Table 6.20: the limits in vectors of four (GL 2.1's counts
     * components). */
    case GL_MAX_VERTEX_UNIFORM_VECTORS: out->v[0] = SGL_MAX_VERTEX_UNIFORM_COMPONENTS / 4; return true;
    case GL_MAX_FRAGMENT_UNIFORM_VECTORS: out->v[0] = SGL_MAX_FRAGMENT_UNIFORM_COMPONENTS / 4; return true;
    case GL_MAX_VARYING_VECTORS: out->v[0] = SGL_MAX_VARYING_FLOATS / 4; return true;
    /* §4.3.1: the format and type glReadPixels takes besides
     * RGBA/UNSIGNED_BYTE; softgl reads any, so it names that pair. */
    case GL_IMPLEMENTATION_COLOR_READ_FORMAT: out->v[0] = GL_RGBA; return true;
    case GL_IMPLEMENTATION_COLOR_READ_TYPE: out->v[0] = GL_UNSIGNED_BYTE; return true;
    default: return false;
    }
}

SGL_EXPORT void GL_APIENTRY glGetShaderPrecisionFormat(GLenum shadertype, GLenum precisiontype, GLint *range,
                                                        GLint *precision)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* §6.1.8: INVALID_ENUM for a shader type or precision type that is
     * not one. */
    if (shadertype != GL_VERTEX_SHADER && shadertype != GL_FRAGMENT_SHADER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "shadertype is not GL_VERTEX_SHADER or GL_FRAGMENT_SHADER");
        return;
    }
    switch (precisiontype) {
    case GL_LOW_FLOAT:
    case GL_MEDIUM_FLOAT:
    case GL_HIGH_FLOAT:
        /* Every precision is IEEE single precision: the range is log2 of
         * the magnitudes (2^-126 .. 2^127 representable: 127, 127), the
         * precision 23 bits of mantissa. */
        range[0] = 127;
        range[1] = 127;
        *precision = 23;
        return;
    case GL_LOW_INT:
    case GL_MEDIUM_INT:
    case GL_HIGH_INT:
        /* 32-bit integers: (-2^31, 2^31) reported as log2 31, 31; integers
         * have precision 0. */
        range[0] = 31;
        range[1] = 30;
        *precision = 0;
        return;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "precisiontype is not a precision type"); return;
    }
}

SGL_EXPORT void GL_APIENTRY glReleaseShaderCompiler(void)
{
    /* §2.10: a hint that the compiler's resources may be freed; softgl's
     * compiler holds none between compiles. */
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    (void)ctx;
}

SGL_EXPORT void GL_APIENTRY glShaderBinary(GLsizei count, const GLuint *shaders, GLenum binaryformat,
                                           const void *binary, GLsizei length)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    (void)shaders;
    (void)binary;
    /* §2.10.1: no binary formats (GL_NUM_SHADER_BINARY_FORMATS is 0), so
     * every format is INVALID_ENUM; a negative count or length is
     * INVALID_VALUE. */
    if (count < 0 || length < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "count or length is negative");
        return;
    }
    (void)binaryformat;
    sgl_error_why(ctx, GL_INVALID_ENUM, "binaryformat is not a supported shader binary format (there are none)");
}
