/* Rasterization state (GL 2.1 spec 3.3–3.5, 2.14.7): point size, line
 * width and stipple, culling, front face, polygon mode, offset, stipple,
 * shade model. */
#include "state/context.h"
#include "api/dlist_wrap.h"

#include <string.h>

SGL_API(glPointSize)(GLfloat size)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!(size > 0.0f)) {
        sgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->raster.point_size = size;
}

SGL_API(glLineWidth)(GLfloat width)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!(width > 0.0f)) {
        sgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->raster.line_width = width;
}

SGL_API(glLineStipple)(GLint factor, GLushort pattern)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* factor is clamped to [1, 256] (spec 3.4.2). */
    ctx->raster.line_stipple_factor = SGL_CLAMP(factor, 1, 256);
    ctx->raster.line_stipple_pattern = pattern;
}

SGL_API(glCullFace)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->raster.cull_face_mode = mode;
}

SGL_API(glFrontFace)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_CW && mode != GL_CCW) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->raster.front_face = mode;
}

SGL_API(glPolygonMode)(GLenum face, GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (face != GL_BACK) ctx->raster.polygon_mode[0] = mode;
    if (face != GL_FRONT) ctx->raster.polygon_mode[1] = mode;
}

SGL_API(glPolygonOffset)(GLfloat factor, GLfloat units)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->raster.offset_factor = factor;
    ctx->raster.offset_units = units;
}

SGL_API(glPolygonStipple)(const GLubyte *mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Stored as given; unpacking with GL_UNPACK_LSB_FIRST and the polygon
     * stipple test belong with glBitmap-style unpacking (not done yet). */
    memcpy(ctx->raster.polygon_stipple_pattern, mask, 128);
}

SGL_EXPORT void GLAPIENTRY glGetPolygonStipple(GLubyte *mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    memcpy(mask, ctx->raster.polygon_stipple_pattern, 128);
}

SGL_API(glShadeModel)(GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FLAT && mode != GL_SMOOTH) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->raster.shade_model = mode;
}
