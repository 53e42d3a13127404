/* Texture parameters, environments and coordinate generation (GL 2.1 spec
 * 3.8.4, 3.8.13, 2.11.4) and their queries (6.1.3-6.1.4), plus the texture
 * state glGet reports. */
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <math.h>
#include "raster/bins.h"

#include "api/texture_get.h"
#include "math/mat4.h"
#include "api/dlist_wrap.h"
#include "state/context.h"
#include "texture/texture.h"

/* Integer colour -> float, table 2.9: (2c + 1) / (2^32 - 1). */
static float int_to_color(GLint c) { return (float)((2.0 * (double)c + 1.0) / 4294967295.0); }

static sgl_tex_object *param_object(sgl_context *ctx, GLenum target)
{
    int t = sgl_tex_target_index(target);
    if (t < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target");
        return NULL;
    }
    return ctx->tex->unit[ctx->active_texture].bound[t];
}

static bool is_wrap(GLenum e)
{
    return e == GL_REPEAT || e == GL_CLAMP || e == GL_CLAMP_TO_EDGE || e == GL_CLAMP_TO_BORDER ||
           e == GL_MIRRORED_REPEAT;
}

/* v: the value(s) as floats; e: the first as an enum (when integral). */
static void tex_parameter(GLenum target, GLenum pname, const float *v, int count)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx); /* binned textured triangles sample with the parameters they were drawn with */
    sgl_tex_object *o = param_object(ctx, target);
    if (!o) return;
    GLenum e = (GLenum)(GLint)v[0];
    bool is_enum = (float)(GLint)v[0] == v[0];
    if (target == GL_TEXTURE_RECTANGLE_ARB) {
        /* ARB_texture_rectangle: no mipmap minification filters, only the
         * clamping wrap modes, base level 0. */
        if ((pname == GL_TEXTURE_MIN_FILTER && e != GL_NEAREST && e != GL_LINEAR) ||
            ((pname == GL_TEXTURE_WRAP_S || pname == GL_TEXTURE_WRAP_T || pname == GL_TEXTURE_WRAP_R) &&
             (e == GL_REPEAT || e == GL_MIRRORED_REPEAT))) {
            sgl_error_why(ctx, GL_INVALID_ENUM, "a rectangle texture takes no mipmap filter or repeating wrap");
            return;
        }
        if (pname == GL_TEXTURE_BASE_LEVEL && lroundf(v[0]) != 0) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "a rectangle texture's base level is 0");
            return;
        }
    }
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        if (!is_enum || (e != GL_NEAREST && e != GL_LINEAR && e != GL_NEAREST_MIPMAP_NEAREST &&
                         e != GL_LINEAR_MIPMAP_NEAREST && e != GL_NEAREST_MIPMAP_LINEAR && e != GL_LINEAR_MIPMAP_LINEAR))
            break;
        o->min_filter = e;
        o->dirty = true;
        return;
    case GL_TEXTURE_MAG_FILTER:
        if (!is_enum || (e != GL_NEAREST && e != GL_LINEAR)) break;
        o->mag_filter = e;
        return;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
        if (!is_enum || !is_wrap(e)) break;
        if (pname == GL_TEXTURE_WRAP_S) o->wrap_s = e;
        else if (pname == GL_TEXTURE_WRAP_T) o->wrap_t = e;
        else o->wrap_r = e;
        return;
    case GL_TEXTURE_BORDER_COLOR:
        if (count < 4) break;
        /* Clamped to [0,1] when specified (3.8.4). */
        for (int k = 0; k < 4; k++) o->border_color[k] = sgl_clampf(v[k], 0.0f, 1.0f);
        o->dirty = true;
        return;
    case GL_TEXTURE_MIN_LOD: o->min_lod = v[0]; return;
    case GL_TEXTURE_MAX_LOD: o->max_lod = v[0]; return;
    case GL_TEXTURE_LOD_BIAS: o->lod_bias = v[0]; return;
    case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL: {
        /* Integer state: rounded; negative values are an error (3.8.4). */
        int iv = (int)lroundf(v[0]);
        if (iv < 0) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the level is negative");
            return;
        }
        if (pname == GL_TEXTURE_BASE_LEVEL) o->base_level = iv;
        else o->max_level = iv;
        o->dirty = true;
        return;
    }
    case GL_TEXTURE_PRIORITY: o->priority = sgl_clampf(v[0], 0.0f, 1.0f); return;
    case GL_GENERATE_MIPMAP:
        o->generate_mipmap = v[0] != 0.0f;
        return;
    /* ARB_depth_texture, ARB_shadow, EXT_shadow_funcs (3.8.4, table 3.18). */
    case GL_DEPTH_TEXTURE_MODE:
        if (!is_enum || (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA)) break;
        o->depth_mode = e;
        return;
    case GL_TEXTURE_COMPARE_MODE:
        if (!is_enum || (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE)) break;
        o->compare_mode = e;
        return;
    case GL_TEXTURE_COMPARE_FUNC:
        if (!is_enum || e < GL_NEVER || e > GL_ALWAYS) break;
        o->compare_func = e;
        return;
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "pname or its value is not accepted");
}

SGL_API(glTexParameterf)(GLenum target, GLenum pname, GLfloat param)
{
    float v[4] = {param, 0, 0, 0};
    tex_parameter(target, pname, v, 1);
}

SGL_API(glTexParameteri)(GLenum target, GLenum pname, GLint param)
{
    float v[4] = {(float)param, 0, 0, 0};
    tex_parameter(target, pname, v, 1);
}

SGL_API(glTexParameterfv)(GLenum target, GLenum pname, const GLfloat *params)
{
    float v[4] = {params[0], 0, 0, 0};
    int n = 1;
    if (pname == GL_TEXTURE_BORDER_COLOR) {
        for (int k = 1; k < 4; k++) v[k] = params[k];
        n = 4;
    }
    tex_parameter(target, pname, v, n);
}

SGL_API(glTexParameteriv)(GLenum target, GLenum pname, const GLint *params)
{
    float v[4] = {(float)params[0], 0, 0, 0};
    int n = 1;
    if (pname == GL_TEXTURE_BORDER_COLOR) {
        for (int k = 0; k < 4; k++) v[k] = int_to_color(params[k]);
        n = 4;
    }
    tex_parameter(target, pname, v, n);
}

/* One query answered as doubles with a get kind, converted by the caller. */
static bool get_tex_parameter(sgl_context *ctx, GLenum target, GLenum pname, sgl_get_values *out)
{
    sgl_tex_object *o = param_object(ctx, target);
    if (!o) return false;
    out->count = 1;
    out->kind = SGL_GET_KIND_INT;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out->v[0] = o->min_filter; break;
    case GL_TEXTURE_MAG_FILTER: out->v[0] = o->mag_filter; break;
    case GL_TEXTURE_WRAP_S: out->v[0] = o->wrap_s; break;
    case GL_TEXTURE_WRAP_T: out->v[0] = o->wrap_t; break;
    case GL_TEXTURE_WRAP_R: out->v[0] = o->wrap_r; break;
    case GL_TEXTURE_BORDER_COLOR:
        out->kind = SGL_GET_KIND_NORM;
        out->count = 4;
        for (int k = 0; k < 4; k++) out->v[k] = o->border_color[k];
        break;
    case GL_TEXTURE_MIN_LOD: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = o->min_lod; break;
    case GL_TEXTURE_MAX_LOD: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = o->max_lod; break;
    case GL_TEXTURE_LOD_BIAS: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = o->lod_bias; break;
    case GL_TEXTURE_BASE_LEVEL: out->v[0] = o->base_level; break;
    case GL_TEXTURE_MAX_LEVEL: out->v[0] = o->max_level; break;
    case GL_TEXTURE_PRIORITY: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = o->priority; break;
    case GL_TEXTURE_RESIDENT: out->kind = SGL_GET_KIND_BOOL; out->v[0] = 1; break;
    case GL_GENERATE_MIPMAP: out->kind = SGL_GET_KIND_BOOL; out->v[0] = o->generate_mipmap; break;
    case GL_DEPTH_TEXTURE_MODE: out->v[0] = o->depth_mode; break;
    case GL_TEXTURE_COMPARE_MODE: out->v[0] = o->compare_mode; break;
    case GL_TEXTURE_COMPARE_FUNC: out->v[0] = o->compare_func; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture parameter"); return false;
    }
    return true;
}

SGL_API(glGetTexParameterfv)(GLenum target, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_get_values v;
    if (!get_tex_parameter(ctx, target, pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = (GLfloat)v.v[i];
}

SGL_API(glGetTexParameteriv)(GLenum target, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_get_values v;
    if (!get_tex_parameter(ctx, target, pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = sgl_get_to_integer(v.kind, v.v[i]);
}

static bool get_level_parameter(sgl_context *ctx, GLenum target, GLint level, GLenum pname, double *out)
{
    const sgl_tex_object *o;
    int dims, face = 0;
    bool proxy = false;
    switch (target) {
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D:
        dims = sgl_tex_target_index(target) + 1;
        o = ctx->tex->unit[ctx->active_texture].bound[dims - 1];
        break;
    /* 6.1.3: a cube map's levels are asked per face (not with
     * GL_TEXTURE_CUBE_MAP), its proxy with GL_PROXY_TEXTURE_CUBE_MAP. */
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X: case GL_TEXTURE_CUBE_MAP_NEGATIVE_X:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Y: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Y:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Z: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Z:
        face = sgl_tex_cube_face(target);
        o = ctx->tex->unit[ctx->active_texture].bound[SGL_TEX_CUBE];
        dims = 2;
        break;
    case GL_PROXY_TEXTURE_1D: o = ctx->tex->proxy[0]; dims = 1; proxy = true; break;
    case GL_PROXY_TEXTURE_2D: o = ctx->tex->proxy[1]; dims = 2; proxy = true; break;
    case GL_PROXY_TEXTURE_3D: o = ctx->tex->proxy[2]; dims = 3; proxy = true; break;
    case GL_PROXY_TEXTURE_CUBE_MAP: o = ctx->tex->proxy[SGL_TEX_CUBE]; dims = 2; proxy = true; break;
    /* ARB_texture_rectangle: level 0 only. */
    case GL_TEXTURE_RECTANGLE_ARB: o = ctx->tex->unit[ctx->active_texture].bound[SGL_TEX_RECT]; dims = 2; break;
    case GL_PROXY_TEXTURE_RECTANGLE_ARB: o = ctx->tex->proxy[SGL_TEX_RECT]; dims = 2; proxy = true; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture or proxy target"); return false;
    }
    int maxl = dims == 3 ? SGL_MAX_3D_TEXTURE_LEVELS : SGL_MAX_TEXTURE_LEVELS;
    if (o->target == GL_TEXTURE_RECTANGLE_ARB) maxl = 1;
    if (level < 0 || level >= maxl) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "level is negative or above the largest level");
        return false;
    }
    const sgl_tex_image *img = &o->image[face][level];
    bool there = img->width > 0;
    GLenum base = img->base_format;
    switch (pname) {
    case GL_TEXTURE_WIDTH: *out = there ? img->width + 2 * img->bx : 0; break;
    case GL_TEXTURE_HEIGHT: *out = there ? img->height + 2 * img->by : 0; break;
    case GL_TEXTURE_DEPTH: *out = there ? img->depth + 2 * img->bz : 0; break;
    case GL_TEXTURE_BORDER: *out = img->border; break;
    /* Table 6.18: initially 1 (GL_TEXTURE_COMPONENTS is the same pname). */
    case GL_TEXTURE_INTERNAL_FORMAT: *out = there ? img->internal_format : 1; break;
    case GL_TEXTURE_RED_SIZE: *out = there && (base == GL_RGB || base == GL_RGBA) ? img->bits[0] : 0; break;
    case GL_TEXTURE_GREEN_SIZE: *out = there && (base == GL_RGB || base == GL_RGBA) ? img->bits[1] : 0; break;
    case GL_TEXTURE_BLUE_SIZE: *out = there && (base == GL_RGB || base == GL_RGBA) ? img->bits[2] : 0; break;
    case GL_TEXTURE_ALPHA_SIZE:
        *out = there && (base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA) ? img->bits[3] : 0;
        break;
    case GL_TEXTURE_LUMINANCE_SIZE: *out = there && (base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA) ? 8 : 0; break;
    case GL_TEXTURE_INTENSITY_SIZE: *out = there && base == GL_INTENSITY ? 8 : 0; break;
    case GL_TEXTURE_DEPTH_SIZE: *out = there ? img->depth_bits : 0; break;
    /* EXT_packed_depth_stencil / ARB_framebuffer_object. */
    case GL_TEXTURE_STENCIL_SIZE: *out = there && sgl_tex_is_depth_stencil(img->internal_format) ? 8 : 0; break;
    /* Only S3TC images are stored compressed (the generic COMPRESSED_*
     * formats are kept uncompressed, 3.8.1). */
    case GL_TEXTURE_COMPRESSED: *out = there && sgl_tex_is_s3tc(img->internal_format); break;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        /* 6.1.3: not for uncompressed images nor proxies. */
        if (proxy || !img->blocks) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "the image is not compressed, or a proxy");
            return false;
        }
        *out = (double)img->blocks_size;
        break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture level parameter"); return false;
    }
    return true;
}

SGL_API(glGetTexLevelParameteriv)(GLenum target, GLint level, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    double v;
    if (get_level_parameter(ctx, target, level, pname, &v)) params[0] = (GLint)v;
}

SGL_API(glGetTexLevelParameterfv)(GLenum target, GLint level, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    double v;
    if (get_level_parameter(ctx, target, level, pname, &v)) params[0] = (GLfloat)v;
}

/* ---- texture environment (3.8.13) ---- */

static bool is_source(GLenum e)
{
    return e == GL_TEXTURE || e == GL_CONSTANT || e == GL_PRIMARY_COLOR || e == GL_PREVIOUS ||
           (e >= GL_TEXTURE0 && e < GL_TEXTURE0 + SGL_MAX_TEX_UNITS); /* crossbar, GL 1.4 */
}

static void tex_env(GLenum target, GLenum pname, const float *v, int count)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_tex_unit *tu = &ctx->tex->unit[ctx->active_texture];
    if (target == GL_TEXTURE_FILTER_CONTROL) {
        if (pname != GL_TEXTURE_LOD_BIAS) {
            sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not GL_TEXTURE_LOD_BIAS");
            return;
        }
        tu->lod_bias = v[0];
        return;
    }
    if (target == GL_POINT_SPRITE) {
        /* GL 2.0 spec 3.3.1: the unit's coordinates are replaced on point
         * sprites; the value is a boolean. */
        if (pname != GL_COORD_REPLACE) {
            sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not GL_COORD_REPLACE");
            return;
        }
        if (v[0] != 0.0f && v[0] != 1.0f) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "GL_COORD_REPLACE is not GL_TRUE or GL_FALSE");
            return;
        }
        ctx->raster.point_coord_replace[ctx->active_texture] = v[0] != 0.0f;
        return;
    }
    if (target != GL_TEXTURE_ENV) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL or GL_POINT_SPRITE");
        return;
    }
    GLenum e = (GLenum)(GLint)v[0];
    switch (pname) {
    case GL_TEXTURE_ENV_MODE:
        if (e != GL_MODULATE && e != GL_REPLACE && e != GL_DECAL && e != GL_BLEND && e != GL_ADD && e != GL_COMBINE)
            break;
        tu->env_mode = e;
        return;
    case GL_TEXTURE_ENV_COLOR:
        if (count < 4) break;
        for (int k = 0; k < 4; k++) tu->env_color[k] = sgl_clampf(v[k], 0.0f, 1.0f);
        return;
    case GL_COMBINE_RGB:
        if (e != GL_REPLACE && e != GL_MODULATE && e != GL_ADD && e != GL_ADD_SIGNED && e != GL_INTERPOLATE &&
            e != GL_SUBTRACT && e != GL_DOT3_RGB && e != GL_DOT3_RGBA)
            break;
        tu->combine_rgb = e;
        return;
    case GL_COMBINE_ALPHA:
        if (e != GL_REPLACE && e != GL_MODULATE && e != GL_ADD && e != GL_ADD_SIGNED && e != GL_INTERPOLATE &&
            e != GL_SUBTRACT)
            break;
        tu->combine_alpha = e;
        return;
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB:
        if (!is_source(e)) break;
        tu->source_rgb[pname - GL_SRC0_RGB] = e;
        return;
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
        if (!is_source(e)) break;
        tu->source_alpha[pname - GL_SRC0_ALPHA] = e;
        return;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
        if (e != GL_SRC_COLOR && e != GL_ONE_MINUS_SRC_COLOR && e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA) break;
        tu->operand_rgb[pname - GL_OPERAND0_RGB] = e;
        return;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
        if (e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA) break;
        tu->operand_alpha[pname - GL_OPERAND0_ALPHA] = e;
        return;
    case GL_RGB_SCALE: case GL_ALPHA_SCALE:
        if (v[0] != 1.0f && v[0] != 2.0f && v[0] != 4.0f) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the scale is not 1, 2 or 4");
            return;
        }
        if (pname == GL_RGB_SCALE) tu->rgb_scale = v[0];
        else tu->alpha_scale = v[0];
        return;
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "pname or its value is not accepted");
}

SGL_API(glTexEnvf)(GLenum target, GLenum pname, GLfloat param)
{
    float v[4] = {param, 0, 0, 0};
    tex_env(target, pname, v, 1);
}

SGL_API(glTexEnvi)(GLenum target, GLenum pname, GLint param)
{
    float v[4] = {(float)param, 0, 0, 0};
    tex_env(target, pname, v, 1);
}

SGL_API(glTexEnvfv)(GLenum target, GLenum pname, const GLfloat *params)
{
    float v[4] = {params[0], 0, 0, 0};
    int n = 1;
    if (pname == GL_TEXTURE_ENV_COLOR) {
        for (int k = 1; k < 4; k++) v[k] = params[k];
        n = 4;
    }
    tex_env(target, pname, v, n);
}

SGL_API(glTexEnviv)(GLenum target, GLenum pname, const GLint *params)
{
    float v[4] = {(float)params[0], 0, 0, 0};
    int n = 1;
    if (pname == GL_TEXTURE_ENV_COLOR) {
        for (int k = 0; k < 4; k++) v[k] = int_to_color(params[k]);
        n = 4;
    }
    tex_env(target, pname, v, n);
}

static bool get_tex_env(sgl_context *ctx, GLenum target, GLenum pname, sgl_get_values *out)
{
    const sgl_tex_unit *tu = &ctx->tex->unit[ctx->active_texture];
    out->count = 1;
    out->kind = SGL_GET_KIND_INT;
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
        out->kind = SGL_GET_KIND_FLOAT;
        out->v[0] = tu->lod_bias;
        return true;
    }
    if (target == GL_POINT_SPRITE && pname == GL_COORD_REPLACE) {
        out->kind = SGL_GET_KIND_BOOL;
        out->v[0] = ctx->raster.point_coord_replace[ctx->active_texture];
        return true;
    }
    if (target != GL_TEXTURE_ENV) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL or GL_POINT_SPRITE");
        return false;
    }
    switch (pname) {
    case GL_TEXTURE_ENV_MODE: out->v[0] = tu->env_mode; break;
    case GL_TEXTURE_ENV_COLOR:
        out->kind = SGL_GET_KIND_NORM;
        out->count = 4;
        for (int k = 0; k < 4; k++) out->v[k] = tu->env_color[k];
        break;
    case GL_COMBINE_RGB: out->v[0] = tu->combine_rgb; break;
    case GL_COMBINE_ALPHA: out->v[0] = tu->combine_alpha; break;
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: out->v[0] = tu->source_rgb[pname - GL_SRC0_RGB]; break;
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
        out->v[0] = tu->source_alpha[pname - GL_SRC0_ALPHA];
        break;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
        out->v[0] = tu->operand_rgb[pname - GL_OPERAND0_RGB];
        break;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
        out->v[0] = tu->operand_alpha[pname - GL_OPERAND0_ALPHA];
        break;
    case GL_RGB_SCALE: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = tu->rgb_scale; break;
    case GL_ALPHA_SCALE: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = tu->alpha_scale; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture environment parameter"); return false;
    }
    return true;
}

SGL_API(glGetTexEnvfv)(GLenum target, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_get_values v;
    if (!get_tex_env(ctx, target, pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = (GLfloat)v.v[i];
}

SGL_API(glGetTexEnviv)(GLenum target, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_get_values v;
    if (!get_tex_env(ctx, target, pname, &v)) return;
    for (int i = 0; i < v.count; i++) params[i] = sgl_get_to_integer(v.kind, v.v[i]);
}

/* ---- coordinate generation (2.11.4) ---- */

static void tex_gen(GLenum coord, GLenum pname, const double *v, int count)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (coord < GL_S || coord > GL_Q) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "coord is not GL_S, GL_T, GL_R or GL_Q");
        return;
    }
    int c = (int)(coord - GL_S);
    sgl_texgen *g = &ctx->tex->unit[ctx->active_texture].gen[c];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
        GLenum e = (GLenum)(GLint)v[0];
        bool ok = e == GL_OBJECT_LINEAR || e == GL_EYE_LINEAR ||
                  (e == GL_SPHERE_MAP && c < 2) || ((e == GL_REFLECTION_MAP || e == GL_NORMAL_MAP) && c < 3);
        if (!ok) break;
        g->mode = e;
        sgl_invalidate(ctx);
        return;
    }
    case GL_OBJECT_PLANE:
        if (count < 4) break;
        for (int k = 0; k < 4; k++) g->object_plane[k] = (float)v[k];
        return;
    case GL_EYE_PLANE: {
        if (count < 4) break;
        /* Stored as p M^-1 with M the model-view matrix when specified. */
        const sgl_matrix_stack *mv = &ctx->transform.modelview;
        sgl_mat4 inv;
        sgl_mat4_invert(&inv, &mv->m[mv->depth]);
        for (int k = 0; k < 4; k++) {
            double s = 0;
            for (int r = 0; r < 4; r++) s += v[r] * inv.m[k * 4 + r];
            g->eye_plane[k] = (float)s;
        }
        return;
    }
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "pname or its value is not accepted");
}

SGL_API(glTexGeni)(GLenum coord, GLenum pname, GLint param)
{
    double v[4] = {param, 0, 0, 0};
    tex_gen(coord, pname, v, 1);
}
SGL_API(glTexGenf)(GLenum coord, GLenum pname, GLfloat param)
{
    double v[4] = {param, 0, 0, 0};
    tex_gen(coord, pname, v, 1);
}
SGL_API(glTexGend)(GLenum coord, GLenum pname, GLdouble param)
{
    double v[4] = {param, 0, 0, 0};
    tex_gen(coord, pname, v, 1);
}
#define TEXGEN_V(suffix, type)                                                             \
    SGL_API(glTexGen##suffix##v)(GLenum coord, GLenum pname, const type *p) \
    {                                                                                      \
        double v[4] = {p[0], 0, 0, 0};                                                     \
        int n = 1;                                                                         \
        if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) {                           \
            for (int k = 1; k < 4; k++) v[k] = p[k];                                       \
            n = 4;                                                                         \
        }                                                                                  \
        tex_gen(coord, pname, v, n);                                                       \
    }
TEXGEN_V(i, GLint)
TEXGEN_V(f, GLfloat)
TEXGEN_V(d, GLdouble)

static bool get_tex_gen(sgl_context *ctx, GLenum coord, GLenum pname, sgl_get_values *out)
{
    if (coord < GL_S || coord > GL_Q) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "coord is not GL_S, GL_T, GL_R or GL_Q");
        return false;
    }
    const sgl_texgen *g = &ctx->tex->unit[ctx->active_texture].gen[coord - GL_S];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: out->kind = SGL_GET_KIND_INT; out->count = 1; out->v[0] = g->mode; return true;
    case GL_OBJECT_PLANE: case GL_EYE_PLANE:
        out->kind = SGL_GET_KIND_FLOAT;
        out->count = 4;
        for (int k = 0; k < 4; k++) out->v[k] = pname == GL_OBJECT_PLANE ? g->object_plane[k] : g->eye_plane[k];
        return true;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture coordinate generation parameter"); return false;
    }
}

#define GET_TEXGEN(suffix, type, conv)                                                   \
    SGL_API(glGetTexGen##suffix##v)(GLenum coord, GLenum pname, type *p) \
    {                                                                                    \
        SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);                                          \
        sgl_get_values v;                                                                \
        if (!get_tex_gen(ctx, coord, pname, &v)) return;                                 \
        for (int i = 0; i < v.count; i++) p[i] = conv;                                   \
    }
GET_TEXGEN(i, GLint, sgl_get_to_integer(v.kind, v.v[i]))
GET_TEXGEN(f, GLfloat, (GLfloat)v.v[i])
GET_TEXGEN(d, GLdouble, v.v[i])

/* ---- glGet (tables 6.16-6.20, 6.36) ---- */

bool sgl_texture_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    out->count = 1;
    out->kind = SGL_GET_KIND_INT;
    const sgl_tex_unit *tu = &ctx->tex->unit[ctx->active_texture];
    switch (pname) {
    case GL_TEXTURE_BINDING_1D: out->v[0] = tu->bound[SGL_TEX_1D]->name; return true;
    case GL_TEXTURE_BINDING_2D: out->v[0] = tu->bound[SGL_TEX_2D]->name; return true;
    case GL_TEXTURE_BINDING_3D: out->v[0] = tu->bound[SGL_TEX_3D]->name; return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: out->v[0] = tu->bound[SGL_TEX_CUBE]->name; return true;
    case GL_TEXTURE_BINDING_RECTANGLE_ARB: out->v[0] = tu->bound[SGL_TEX_RECT]->name; return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: out->v[0] = SGL_MAX_CUBE_TEXTURE_SIZE; return true;
    case GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB: out->v[0] = SGL_MAX_TEXTURE_SIZE; return true;
    /* 6.1.3 / table 6.36: the specific compressed formats "suitable for
     * general-purpose usage" (ARB_texture_compression): S3TC without DXT1
     * RGBA, whose 1-bit alpha is not (Mesa leaves it out too). */
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: out->v[0] = 3; return true;
    case GL_COMPRESSED_TEXTURE_FORMATS:
        out->count = 3;
        out->v[0] = GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
        out->v[1] = GL_COMPRESSED_RGBA_S3TC_DXT3_EXT;
        out->v[2] = GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
        return true;
    case GL_MAX_TEXTURE_SIZE: out->v[0] = SGL_MAX_TEXTURE_SIZE; return true;
    case GL_MAX_3D_TEXTURE_SIZE: out->v[0] = SGL_MAX_3D_TEXTURE_SIZE; return true;
    case GL_MAX_TEXTURE_LOD_BIAS: out->kind = SGL_GET_KIND_FLOAT; out->v[0] = 1000.0; return true;
    default: return false;
    }
}
