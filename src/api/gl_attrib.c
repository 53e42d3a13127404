/* glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib
 * (GL 2.1 spec 6.1.14; which state belongs to which GL_*_BIT group is the
 * "Attribute" column of the state tables 6.5-6.41). A push copies the state
 * structs into a frame (storage at the end of sgl_context); a pop puts back
 * only the groups the frame's mask named, so state outside them keeps any
 * change made since the push. */
#include <string.h>
#include "api/dlist_wrap.h"

#include "api/buffer.h"
#include "api/draw_buffer.h"
#include "api/enable.h"
#include "api/eval.h"
#include "state/context.h"
#include "texture/texture_attrib.h"

/* The caps of the enable group (GL_ENABLE_BIT) that are not per texture
 * unit, in the order of sgl_attrib_frame.enables. Caps glEnable does not
 * know (yet) are skipped at run time, so a cap the lead adds to api/enable.h
 * is saved as soon as it is listed here (tests/api check that every cap
 * glEnable accepts is restored). */
static const GLenum enable_caps[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP,
    GL_COLOR_MATERIAL, GL_COLOR_SUM, GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG,
    GL_LIGHTING,
    GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
    GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
    GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_POINT_SMOOTH,
    GL_POINT_SPRITE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
    GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_STENCIL_TEST_TWO_SIDE_EXT,
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
    GL_VERTEX_PROGRAM_POINT_SIZE, GL_VERTEX_PROGRAM_TWO_SIDE,
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
};
_Static_assert(SGL_ARRAY_SIZE(enable_caps) <= SGL_ATTRIB_MAX_ENABLES,
               "sgl_attrib_frame.enables is too small for the enable group");

/* The per-unit texgen enables (GL_TEXTURE_GEN_S..Q of each unit, in the
 * enable and texture groups), through glEnable's table for that unit. */
static bool *texgen_flag(sgl_context *ctx, int unit, int coord)
{
    int active = ctx->active_texture;
    ctx->active_texture = unit;
    bool *flag = sgl_enable_flag(ctx, (GLenum)(GL_TEXTURE_GEN_S + coord));
    ctx->active_texture = active;
    return flag;
}

static void save_texgen(sgl_context *ctx, bool out[SGL_MAX_TEXTURE_UNITS][4])
{
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        for (int k = 0; k < 4; k++) {
            bool *flag = texgen_flag(ctx, u, k);
            out[u][k] = flag && *flag;
        }
}

static void restore_texgen(sgl_context *ctx, const bool in[SGL_MAX_TEXTURE_UNITS][4])
{
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        for (int k = 0; k < 4; k++) {
            bool *flag = texgen_flag(ctx, u, k);
            if (flag) *flag = in[u][k];
        }
}

static void save(sgl_context *ctx, struct sgl_attrib_frame *f, GLbitfield mask)
{
    f->mask = mask;
    f->current = ctx->current;
    f->rasterpos = ctx->rasterpos;
    f->pixel = ctx->pixel;
    f->list_base = ctx->dlist.base;
    f->raster = ctx->raster;
    f->fragment = ctx->fragment;
    f->lighting = ctx->lighting;
    f->fog = ctx->fog;
    f->hints = ctx->hints;
    const sgl_transform_state *t = &ctx->transform;
    f->matrix_mode = t->matrix_mode;
    memcpy(f->viewport, t->viewport, sizeof(f->viewport));
    memcpy(f->depth_range, t->depth_range, sizeof(f->depth_range));
    f->normalize = t->normalize;
    f->rescale_normal = t->rescale_normal;
    memcpy(f->clip_plane_enabled, t->clip_plane_enabled, sizeof(f->clip_plane_enabled));
    memcpy(f->clip_plane, t->clip_plane, sizeof(f->clip_plane));
    f->active_texture = ctx->active_texture;
    memcpy(f->texture_enabled, ctx->texture_enabled, sizeof(f->texture_enabled));
    save_texgen(ctx, f->texgen_enabled);
    for (size_t i = 0; i < SGL_ARRAY_SIZE(enable_caps); i++) {
        bool *flag = sgl_enable_flag(ctx, enable_caps[i]);
        f->enables[i] = flag ? *flag : false;
    }
}

static void restore(sgl_context *ctx, const struct sgl_attrib_frame *f)
{
    GLbitfield m = f->mask;
    sgl_raster_state *r = &ctx->raster;
    const sgl_raster_state *fr = &f->raster;
    sgl_fragment_state *o = &ctx->fragment;
    const sgl_fragment_state *fo = &f->fragment;
    sgl_transform_state *t = &ctx->transform;

    if (m & GL_CURRENT_BIT) {
        ctx->current = f->current;
        ctx->rasterpos = f->rasterpos;
    }
    if (m & GL_PIXEL_MODE_BIT) ctx->pixel = f->pixel;
    if (m & GL_LIST_BIT) ctx->dlist.base = f->list_base;
    if (m & GL_POINT_BIT) {
        r->point_size = fr->point_size;
        r->point_smooth = fr->point_smooth;
        /* Table 6.12: the point parameters are GL_POINT_BIT state. */
        r->point_size_min = fr->point_size_min;
        r->point_size_max = fr->point_size_max;
        r->point_fade_threshold = fr->point_fade_threshold;
        memcpy(r->point_atten, fr->point_atten, sizeof(r->point_atten));
        r->point_sprite = fr->point_sprite;
        r->point_sprite_origin = fr->point_sprite_origin;
        memcpy(r->point_coord_replace, fr->point_coord_replace, sizeof(r->point_coord_replace));
    }
    if (m & GL_LINE_BIT) {
        r->line_width = fr->line_width;
        r->line_smooth = fr->line_smooth;
        r->line_stipple = fr->line_stipple;
        r->line_stipple_factor = fr->line_stipple_factor;
        r->line_stipple_pattern = fr->line_stipple_pattern;
    }
    if (m & GL_POLYGON_BIT) {
        r->cull_face = fr->cull_face;
        r->cull_face_mode = fr->cull_face_mode;
        r->front_face = fr->front_face;
        r->polygon_mode[0] = fr->polygon_mode[0];
        r->polygon_mode[1] = fr->polygon_mode[1];
        r->polygon_smooth = fr->polygon_smooth;
        r->polygon_stipple = fr->polygon_stipple;
        r->offset_fill = fr->offset_fill;
        r->offset_line = fr->offset_line;
        r->offset_point = fr->offset_point;
        r->offset_factor = fr->offset_factor;
        r->offset_units = fr->offset_units;
    }
    if (m & GL_POLYGON_STIPPLE_BIT)
        memcpy(r->polygon_stipple_pattern, fr->polygon_stipple_pattern, sizeof(r->polygon_stipple_pattern));
    if (m & GL_LIGHTING_BIT) {
        /* Table 6.11: the shading model belongs to the lighting group. */
        ctx->lighting = f->lighting;
        r->shade_model = fr->shade_model;
    }
    if (m & GL_FOG_BIT) ctx->fog = f->fog;
    if (m & GL_DEPTH_BUFFER_BIT) {
        o->depth_test = fo->depth_test;
        o->depth_func = fo->depth_func;
        o->depth_mask = fo->depth_mask;
        o->clear_depth = fo->clear_depth;
    }
    if (m & GL_ACCUM_BUFFER_BIT) memcpy(o->clear_accum, fo->clear_accum, sizeof(o->clear_accum));
    if (m & GL_STENCIL_BUFFER_BIT) {
        o->stencil_test = fo->stencil_test;
        /* EXT_stencil_two_side: the enable and the active face are in the
         * stencil-buffer group too. */
        o->stencil_two_side = fo->stencil_two_side;
        o->active_stencil_face = fo->active_stencil_face;
        for (int i = 0; i < SGL_STENCIL_SETS; i++) {
            o->stencil_func[i] = fo->stencil_func[i];
            o->stencil_ref[i] = fo->stencil_ref[i];
            o->stencil_value_mask[i] = fo->stencil_value_mask[i];
            o->stencil_writemask[i] = fo->stencil_writemask[i];
            o->stencil_fail[i] = fo->stencil_fail[i];
            o->stencil_zfail[i] = fo->stencil_zfail[i];
            o->stencil_zpass[i] = fo->stencil_zpass[i];
        }
        o->clear_stencil = fo->clear_stencil;
    }
    if (m & GL_VIEWPORT_BIT) {
        memcpy(t->viewport, f->viewport, sizeof(t->viewport));
        memcpy(t->depth_range, f->depth_range, sizeof(t->depth_range));
    }
    if (m & GL_TRANSFORM_BIT) {
        t->matrix_mode = f->matrix_mode;
        t->normalize = f->normalize;
        t->rescale_normal = f->rescale_normal;
        memcpy(t->clip_plane_enabled, f->clip_plane_enabled, sizeof(t->clip_plane_enabled));
        memcpy(t->clip_plane, f->clip_plane, sizeof(t->clip_plane));
    }
    if (m & GL_COLOR_BUFFER_BIT) {
        o->alpha_test = fo->alpha_test;
        o->alpha_func = fo->alpha_func;
        o->alpha_ref = fo->alpha_ref;
        o->blend = fo->blend;
        o->blend_src_rgb = fo->blend_src_rgb;
        o->blend_dst_rgb = fo->blend_dst_rgb;
        o->blend_src_alpha = fo->blend_src_alpha;
        o->blend_dst_alpha = fo->blend_dst_alpha;
        o->blend_eq_rgb = fo->blend_eq_rgb;
        o->blend_eq_alpha = fo->blend_eq_alpha;
        memcpy(o->blend_color, fo->blend_color, sizeof(o->blend_color));
        o->dither = fo->dither;
        o->color_logic_op = fo->color_logic_op;
        o->logic_op = fo->logic_op;
        o->draw_buffer = fo->draw_buffer;
        memcpy(o->draw_buffers_more, fo->draw_buffers_more, sizeof(o->draw_buffers_more));
        memcpy(o->color_mask, fo->color_mask, sizeof(o->color_mask));
        memcpy(o->clear_color, fo->clear_color, sizeof(o->clear_color));
    }
    if (m & GL_MULTISAMPLE_BIT) {
        /* Table 6.17: the enables and glSampleCoverage's state. */
        o->multisample = fo->multisample;
        o->sample_alpha_to_coverage = fo->sample_alpha_to_coverage;
        o->sample_alpha_to_one = fo->sample_alpha_to_one;
        o->sample_coverage = fo->sample_coverage;
        o->sample_coverage_value = fo->sample_coverage_value;
        o->sample_coverage_invert = fo->sample_coverage_invert;
    }
    if (m & GL_HINT_BIT) ctx->hints = f->hints;
    if (m & GL_SCISSOR_BIT) {
        o->scissor_test = fo->scissor_test;
        memcpy(o->scissor, fo->scissor, sizeof(o->scissor));
    }
    /* Table 6.27: the read buffer is in the pixel group. */
    if (m & GL_PIXEL_MODE_BIT) o->read_buffer = fo->read_buffer;
    /* The bound framebuffers cache which colour buffers draw_buffer and
     * read_buffer select; re-derive them (api/draw_buffer.h). */
    if (m & (GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)) sgl_apply_draw_read_buffers(ctx);
    /* Texture enables are in both the enable and the texture groups. */
    if (m & (GL_ENABLE_BIT | GL_TEXTURE_BIT)) {
        memcpy(ctx->texture_enabled, f->texture_enabled, sizeof(ctx->texture_enabled));
        restore_texgen(ctx, f->texgen_enabled);
    }
    if (m & GL_TEXTURE_BIT) {
        ctx->active_texture = f->active_texture;
        sgl_tex_attrib_restore(ctx->tex, f->texture);
    }
    if (m & GL_ENABLE_BIT) {
        for (size_t i = 0; i < SGL_ARRAY_SIZE(enable_caps); i++) {
            bool *flag = sgl_enable_flag(ctx, enable_caps[i]);
            if (flag) *flag = f->enables[i];
        }
    }
    sgl_invalidate(ctx);
}

SGL_API(glPushAttrib)(GLbitfield mask)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->attrib_depth >= SGL_MAX_ATTRIB_STACK) {
        sgl_error_why(ctx, GL_STACK_OVERFLOW, "the attribute stack is full");
        return;
    }
    /* Bits naming no group are ignored (spec 6.1.14 defines no error). */
    struct sgl_attrib_frame *f = &ctx->attrib_stack[ctx->attrib_depth];
    f->texture = NULL;
    if (mask & GL_TEXTURE_BIT) {
        f->texture = sgl_tex_attrib_save(ctx->tex);
        if (!f->texture) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to save the texture group");
            return;
        }
    }
    save(ctx, f, mask);
    sgl_eval_attrib_save(ctx, ctx->attrib_depth); /* GL_EVAL_BIT state (api/gl_eval.c) */
    ctx->attrib_depth++;
}

SGL_API(glPopAttrib)(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->attrib_depth == 0) {
        sgl_error_why(ctx, GL_STACK_UNDERFLOW, "the attribute stack is empty");
        return;
    }
    ctx->attrib_depth--;
    restore(ctx, &ctx->attrib_stack[ctx->attrib_depth]);
    sgl_eval_attrib_restore(ctx, ctx->attrib_depth, ctx->attrib_stack[ctx->attrib_depth].mask);
}

SGL_EXPORT void GLAPIENTRY glPushClientAttrib(GLbitfield mask)
{
    /* Not among the commands allowed between glBegin and glEnd (spec 2.6.3). */
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->client_attrib_depth >= SGL_MAX_CLIENT_ATTRIB_STACK) {
        sgl_error_why(ctx, GL_STACK_OVERFLOW, "the client attribute stack is full");
        return;
    }
    struct sgl_client_attrib_frame *f = &ctx->client_attrib_stack[ctx->client_attrib_depth++];
    f->mask = mask;
    f->pack = ctx->pack;
    f->unpack = ctx->unpack;
    f->arrays = ctx->arrays;
    /* The frame's array state holds its own buffer references (a buffer
     * deleted meanwhile stays alive for the pop, spec 2.9). */
    sgl_buffer_ref_arrays(ctx, &f->arrays);
    sgl_buffer_ref_pixel_store(ctx, &f->pack);
    sgl_buffer_ref_pixel_store(ctx, &f->unpack);
}

SGL_EXPORT void GLAPIENTRY glPopClientAttrib(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->client_attrib_depth == 0) {
        sgl_error_why(ctx, GL_STACK_UNDERFLOW, "the client attribute stack is empty");
        return;
    }
    const struct sgl_client_attrib_frame *f = &ctx->client_attrib_stack[--ctx->client_attrib_depth];
    /* The pixel pack/unpack buffer bindings are pixel-store state
     * (ARB_pixel_buffer_object issue 7): the frame's references move in,
     * or are dropped with the frame. */
    if (f->mask & GL_CLIENT_PIXEL_STORE_BIT) {
        sgl_buffer_unref_pixel_store(ctx, &ctx->pack);
        sgl_buffer_unref_pixel_store(ctx, &ctx->unpack);
        ctx->pack = f->pack;
        ctx->unpack = f->unpack;
    } else {
        sgl_buffer_unref_pixel_store(ctx, &f->pack);
        sgl_buffer_unref_pixel_store(ctx, &f->unpack);
    }
    /* Table 6.6: the client active texture unit is vertex-array state too. */
    if (f->mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        sgl_buffer_unref_arrays(ctx, &ctx->arrays); /* the frame's references move in */
        ctx->arrays = f->arrays;
    } else {
        sgl_buffer_unref_arrays(ctx, &f->arrays);
    }
}
