/* glFog* and glFogCoord* (GL 2.1 spec 3.10, 2.7). The fog computation is in
 * geom/light.c (sgl_fog_vertex_coord, sgl_fog_blend). */
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include "state/context.h"
#include "api/dlist_wrap.h"

/* Integer colour -> float, table 2.9: (2c + 1) / (2^32 - 1). */
static float int_to_color(GLint c)
{
    return (float)((2.0 * (double)c + 1.0) / 4294967295.0);
}

/* v holds the parameter's value(s) as floats (4, zero-padded). */
static void fog_param(sgl_context *ctx, GLenum pname, const float *v)
{
    sgl_fog_state *fog = &ctx->fog;
    switch (pname) {
    case GL_FOG_MODE: {
        GLenum e = (GLenum)v[0];
        if ((float)e != v[0] || (e != GL_LINEAR && e != GL_EXP && e != GL_EXP2)) break;
        fog->mode = e;
        return;
    }
    case GL_FOG_DENSITY:
        if (!(v[0] >= 0.0f)) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the density is negative");
            return;
        }
        fog->density = v[0];
        return;
    case GL_FOG_START: fog->start = v[0]; return;
    case GL_FOG_END: fog->end = v[0]; return;
    case GL_FOG_INDEX: fog->index = v[0]; return;
    case GL_FOG_COORD_SRC: {
        GLenum e = (GLenum)v[0];
        if ((float)e != v[0] || (e != GL_FOG_COORD && e != GL_FRAGMENT_DEPTH)) break;
        fog->coord_src = e;
        return;
    }
    case GL_FOG_COLOR:
        /* glFog{if} with GL_FOG_COLOR: (param, 0, 0, 0), as Mesa does. The
         * fog colour is clamped to [0,1] when specified (3.10). */
        for (int k = 0; k < 4; k++) fog->color[k] = sgl_clampf(v[k], 0.0f, 1.0f);
        return;
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "pname or its value is not accepted");
}

SGL_API(glFogf)(GLenum pname, GLfloat param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float v[4] = {param, 0, 0, 0};
    fog_param(ctx, pname, v);
}

SGL_API(glFogi)(GLenum pname, GLint param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float v[4] = {(float)param, 0, 0, 0};
    fog_param(ctx, pname, v);
}

SGL_API(glFogfv)(GLenum pname, const GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    float v[4] = {params[0], 0, 0, 0};
    if (pname == GL_FOG_COLOR)
        for (int k = 1; k < 4; k++) v[k] = params[k];
    fog_param(ctx, pname, v);
}

SGL_API(glFogiv)(GLenum pname, const GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    float v[4] = {(float)params[0], 0, 0, 0};
    if (pname == GL_FOG_COLOR)
        for (int k = 0; k < 4; k++) v[k] = int_to_color(params[k]);
    fog_param(ctx, pname, v);
}

/* glFogCoord sets the current fog coordinate; allowed between glBegin and
 * glEnd (spec 2.6.3, 2.7). */
SGL_API(glFogCoordf)(GLfloat coord)
{
    SGL_GET_CONTEXT(ctx);
    ctx->current.fogcoord = coord;
}

SGL_API(glFogCoordd)(GLdouble coord)
{
    SGL_GET_CONTEXT(ctx);
    ctx->current.fogcoord = (float)coord;
}

SGL_API(glFogCoordfv)(const GLfloat *coord)
{
    SGL_GET_CONTEXT(ctx);
    if (coord) ctx->current.fogcoord = coord[0];
}

SGL_API(glFogCoorddv)(const GLdouble *coord)
{
    SGL_GET_CONTEXT(ctx);
    if (coord) ctx->current.fogcoord = (float)coord[0];
}

/* EXT_fog_coord names of the same commands. */
SGL_API(glFogCoordfEXT)(GLfloat coord) { glFogCoordf(coord); }
SGL_API(glFogCoorddEXT)(GLdouble coord) { glFogCoordd(coord); }
SGL_API(glFogCoordfvEXT)(const GLfloat *coord) { glFogCoordfv(coord); }
SGL_API(glFogCoorddvEXT)(const GLdouble *coord) { glFogCoorddv(coord); }
