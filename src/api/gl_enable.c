/* glEnable, glDisable, glIsEnabled (GL 2.1 spec 2.x; each cap's section). */
#include "api/enable.h"
#include "texture/texture.h"
#include "api/dlist_wrap.h"
#include "geom/light.h"
#include "api/eval.h"

bool *sgl_enable_flag(sgl_context *ctx, GLenum cap)
{
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + SGL_MAX_LIGHTS)
        return &ctx->lighting.light[cap - GL_LIGHT0].enabled;
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + SGL_MAX_CLIP_PLANES)
        return &ctx->transform.clip_plane_enabled[cap - GL_CLIP_PLANE0];
    bool *eval_flag = sgl_eval_enable_flag(ctx, cap); /* GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL (5.1) */
    if (eval_flag) return eval_flag;
    switch (cap) {
    case GL_LIGHTING: return &ctx->lighting.enabled;
    case GL_COLOR_MATERIAL: return &ctx->lighting.color_material;
    case GL_FOG: return &ctx->fog.enabled;
    case GL_COLOR_SUM: return &ctx->fog.color_sum;
    case GL_NORMALIZE: return &ctx->transform.normalize;
    case GL_RESCALE_NORMAL: return &ctx->transform.rescale_normal;
    case GL_CULL_FACE: return &ctx->raster.cull_face;
    case GL_POINT_SMOOTH: return &ctx->raster.point_smooth;
    case GL_POINT_SPRITE: return &ctx->raster.point_sprite;
    case GL_LINE_SMOOTH: return &ctx->raster.line_smooth;
    case GL_LINE_STIPPLE: return &ctx->raster.line_stipple;
    case GL_POLYGON_SMOOTH: return &ctx->raster.polygon_smooth;
    case GL_POLYGON_STIPPLE: return &ctx->raster.polygon_stipple;
    case GL_POLYGON_OFFSET_FILL: return &ctx->raster.offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &ctx->raster.offset_line;
    case GL_POLYGON_OFFSET_POINT: return &ctx->raster.offset_point;
    case GL_SCISSOR_TEST: return &ctx->fragment.scissor_test;
    case GL_ALPHA_TEST: return &ctx->fragment.alpha_test;
    case GL_STENCIL_TEST: return &ctx->fragment.stencil_test;
    case GL_STENCIL_TEST_TWO_SIDE_EXT: return &ctx->fragment.stencil_two_side;
    case GL_DEPTH_TEST: return &ctx->fragment.depth_test;
    case GL_BLEND: return &ctx->fragment.blend;
    case GL_DITHER: return &ctx->fragment.dither;
    case GL_COLOR_LOGIC_OP: return &ctx->fragment.color_logic_op;
    case GL_MULTISAMPLE: return &ctx->fragment.multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &ctx->fragment.sample_alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &ctx->fragment.sample_alpha_to_one;
    case GL_SAMPLE_COVERAGE: return &ctx->fragment.sample_coverage;
    case GL_VERTEX_PROGRAM_POINT_SIZE: return &ctx->program.vertex_point_size;
    case GL_VERTEX_PROGRAM_TWO_SIDE: return &ctx->program.vertex_two_side;
    case GL_TEXTURE_1D: return &ctx->texture_enabled[ctx->active_texture][0];
    case GL_TEXTURE_2D: return &ctx->texture_enabled[ctx->active_texture][1];
    case GL_TEXTURE_3D: return &ctx->texture_enabled[ctx->active_texture][2];
    case GL_TEXTURE_CUBE_MAP: return &ctx->texture_enabled[ctx->active_texture][3];
    case GL_TEXTURE_RECTANGLE_ARB: return &ctx->texture_enabled[ctx->active_texture][4];
    default: return sgl_texture_enable_flag(ctx, cap); /* GL_TEXTURE_GEN_S/T/R/Q (texture/texgen.c) */
    }
}

static void set_cap(GLenum cap, bool value)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool *flag = sgl_enable_flag(ctx, cap);
    /* The client arrays are not glEnable caps in the spec, but Mesa (the
     * reference) takes them in compatibility contexts, as
     * glEnableClientState, and programs (piglit's among them) rely on it. */
    if (!flag) flag = sgl_client_array_flag(ctx, cap);
    if (!flag) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "cap is not a capability");
        return;
    }
    *flag = value;
    /* Spec 2.14.3: while GL_COLOR_MATERIAL is enabled the tracked material
     * properties take the current colour, from the moment it is enabled. */
    if (cap == GL_COLOR_MATERIAL && value) sgl_lighting_track_color(ctx, ctx->current.color);
    sgl_invalidate(ctx);
}

SGL_API(glEnable)(GLenum cap) { set_cap(cap, true); }
SGL_API(glDisable)(GLenum cap) { set_cap(cap, false); }

SGL_EXPORT GLboolean GLAPIENTRY glIsEnabled(GLenum cap)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    bool *flag = sgl_enable_flag(ctx, cap);
    /* Client-side array enables are queried with glIsEnabled too (spec 6.1.1). */
    if (!flag) flag = sgl_client_array_flag(ctx, cap);
    if (flag) return *flag ? GL_TRUE : GL_FALSE;
    sgl_error_why(ctx, GL_INVALID_ENUM, "cap is not a capability");
    return GL_FALSE;
}
