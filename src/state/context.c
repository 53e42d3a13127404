/* Context creation with the initial state of the GL 2.1 specification's
 * state tables (chapter 6.2), the current-context pointer and errors. */
#include "state/context.h"
#include "texture/texture_attrib.h"
#include "state/shared.h"
#include "raster/bins.h"
#include "raster/raster.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "fragment/fragment_program.h"
#include "api/buffer.h"
#include "api/eval.h"
#include "api/framebuffer_object.h"
#include "api/impl_limits.h"
#include "api/query.h"
#include "api/shader_object.h"
#include "api/raster_pos.h"
#include "texture/texture.h"
#include "geom/vertex_program.h"
#include "common/gl_debug.h"
#include "trace/trace.h"

#include <stdlib.h>
#include <string.h>

/* initial-exec (context.h): one load from the thread pointer per GL call
 * instead of a __tls_get_addr call. */
SGL_THREAD_LOCAL sgl_context *sgl_current_context_tls SGL_TLS_INITIAL_EXEC;
#define current_context sgl_current_context_tls
void sgl_set_current_context(sgl_context *ctx)
{
    /* A context's deferred drawing is done when it stops being current:
     * its window system may present or the application read its buffers. */
    if (current_context && current_context != ctx) sgl_bins_flush(current_context);
    current_context = ctx;
}

void sgl_error_at(sgl_context *ctx, GLenum code, const char *func, const char *why)
{
    GLenum kept = ctx->error;
    if (kept == GL_NO_ERROR) ctx->error = code;
    if (sgl_gl_debug_on()) sgl_gl_debug_report(code, kept, func, why);
}

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

static void init_stack(sgl_matrix_stack *s, int max_depth)
{
    s->depth = 0;
    s->max_depth = max_depth;
    sgl_mat4_identity(&s->m[0]);
}

static void init_lighting(sgl_lighting_state *l)
{
    /* Table 6.11/6.12 initial values. */
    l->enabled = false;
    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        sgl_light *li = &l->light[i];
        li->enabled = false;
        set4(li->ambient, 0, 0, 0, 1);
        if (i == 0) {
            set4(li->diffuse, 1, 1, 1, 1);
            set4(li->specular, 1, 1, 1, 1);
        } else {
            set4(li->diffuse, 0, 0, 0, 1);
            set4(li->specular, 0, 0, 0, 1);
        }
        set4(li->position, 0, 0, 1, 0);
        li->spot_direction[0] = 0;
        li->spot_direction[1] = 0;
        li->spot_direction[2] = -1;
        li->spot_exponent = 0;
        li->spot_cutoff = 180;
        li->constant_attenuation = 1;
        li->linear_attenuation = 0;
        li->quadratic_attenuation = 0;
    }
    for (int f = 0; f < 2; f++) {
        sgl_material *m = &l->material[f];
        set4(m->ambient, 0.2f, 0.2f, 0.2f, 1);
        set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1);
        set4(m->specular, 0, 0, 0, 1);
        set4(m->emission, 0, 0, 0, 1);
        m->shininess = 0;
        m->color_indexes[0] = 0;
        m->color_indexes[1] = 1;
        m->color_indexes[2] = 1;
    }
    set4(l->model_ambient, 0.2f, 0.2f, 0.2f, 1);
    l->local_viewer = false;
    l->two_side = false;
    l->color_control = GL_SINGLE_COLOR;
    l->color_material = false;
    l->color_material_face = GL_FRONT_AND_BACK;
    l->color_material_mode = GL_AMBIENT_AND_DIFFUSE;
}

static void init_pixel_store(sgl_pixel_store *p)
{
    memset(p, 0, sizeof(*p));
    p->alignment = 4;
}

sgl_context *sgl_context_create(void)
{
    sgl_trace_init_from_env(); /* SOFTGL_TRACE, once per process */
    sgl_context *ctx = calloc(1, sizeof(*ctx));
    if (!ctx) return NULL;
    ctx->shared = sgl_shared_create();
    if (!ctx->shared) {
        free(ctx);
        return NULL;
    }
    ctx->error = GL_NO_ERROR;
    if (!sgl_fbo_context_init(ctx)) {
        sgl_shared_unref(ctx->shared);
        free(ctx);
        return NULL;
    }

    sgl_current *cur = &ctx->current;
    set4(cur->color, 1, 1, 1, 1);
    set4(cur->secondary, 0, 0, 0, 1);
    cur->normal[0] = 0;
    cur->normal[1] = 0;
    cur->normal[2] = 1;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) set4(cur->tex[u], 0, 0, 0, 1);
    cur->fogcoord = 0;
    cur->index = 1;
    cur->edge = true;
    for (int i = 0; i < SGL_MAX_VERTEX_ATTRIBS; i++) set4(cur->attrib[i], 0, 0, 0, 1); /* GL 2.0 table 6.4 */

    sgl_transform_state *t = &ctx->transform;
    t->matrix_mode = GL_MODELVIEW;
    init_stack(&t->modelview, SGL_MAX_MODELVIEW_STACK);
    init_stack(&t->projection, SGL_MAX_PROJECTION_STACK);
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) init_stack(&t->texture[u], SGL_MAX_TEXTURE_STACK);
    t->depth_range[0] = 0.0;
    t->depth_range[1] = 1.0;

    ctx->arrays.vertex = (sgl_array){false, 4, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.normal = (sgl_array){false, 3, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.color = (sgl_array){false, 4, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.secondary = (sgl_array){false, 3, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.fogcoord = (sgl_array){false, 1, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.index = (sgl_array){false, 1, GL_FLOAT, 0, NULL, NULL, false};
    ctx->arrays.edgeflag = (sgl_array){false, 1, GL_BOOL, 0, NULL, NULL, false};
    /* ES 1.1 table 6.6: GL_FLOAT, stride 0 (only an ES context enables it). */
    ctx->arrays.point_size = (sgl_array){false, 1, GL_FLOAT, 0, NULL, NULL, false};
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        ctx->arrays.texcoord[u] = (sgl_array){false, 4, GL_FLOAT, 0, NULL, NULL, false};
    /* GL 2.0 table 6.7: size 4, GL_FLOAT, stride 0, not normalized. */
    for (int i = 0; i < SGL_MAX_VERTEX_ATTRIBS; i++)
        ctx->arrays.attrib[i] = (sgl_array){false, 4, GL_FLOAT, 0, NULL, NULL, false};

    sgl_raster_state *r = &ctx->raster;
    r->point_size = 1.0f;
    /* Table 6.12; POINT_SIZE_MAX starts at the largest supported size. */
    r->point_size_min = 0.0f;
    r->point_size_max = (float)SGL_POINT_SIZE_MAX;
    r->point_fade_threshold = 1.0f;
    r->point_sprite_origin = GL_UPPER_LEFT; /* GL 2.0 table 6.12 */
    r->point_atten[0] = 1.0f;
    r->line_width = 1.0f;
    r->line_stipple_factor = 1;
    r->line_stipple_pattern = 0xffff;
    r->cull_face_mode = GL_BACK;
    r->front_face = GL_CCW;
    r->polygon_mode[0] = r->polygon_mode[1] = GL_FILL;
    memset(r->polygon_stipple_pattern, 0xff, sizeof(r->polygon_stipple_pattern));
    r->shade_model = GL_SMOOTH;

    sgl_fragment_state *f = &ctx->fragment;
    f->alpha_func = GL_ALWAYS;
    f->active_stencil_face = GL_FRONT;
    for (int i = 0; i < SGL_STENCIL_SETS; i++) {
        f->stencil_func[i] = GL_ALWAYS;
        /* Table 6.21: "1's" -- the s bits of softgl's 8-bit stencil
         * buffer, so the masks read back 255 as llvmpipe's do. */
        f->stencil_value_mask[i] = 0xffu;
        f->stencil_writemask[i] = 0xffu;
        f->stencil_fail[i] = f->stencil_zfail[i] = f->stencil_zpass[i] = GL_KEEP;
    }
    f->depth_func = GL_LESS;
    f->depth_mask = true;
    f->blend_src_rgb = f->blend_src_alpha = GL_ONE;
    f->blend_dst_rgb = f->blend_dst_alpha = GL_ZERO;
    f->blend_eq_rgb = f->blend_eq_alpha = GL_FUNC_ADD;
    f->dither = true;
    f->logic_op = GL_COPY;
    for (int i = 0; i < 4; i++) f->color_mask[i] = true;
    f->clear_depth = 1.0;
    f->draw_buffer = GL_FRONT;
    for (int i = 0; i < SGL_FB_MAX_DRAW_BUFFERS - 1; i++) f->draw_buffers_more[i] = GL_NONE;
    f->read_buffer = GL_FRONT;
    f->multisample = true;
    f->sample_coverage_value = 1.0f;

    init_lighting(&ctx->lighting);
    ctx->fog.mode = GL_EXP;
    ctx->fog.density = 1;
    ctx->fog.start = 0;
    ctx->fog.end = 1;
    ctx->fog.coord_src = GL_FRAGMENT_DEPTH;

    init_pixel_store(&ctx->pack);
    init_pixel_store(&ctx->unpack);

    ctx->hints.perspective_correction = ctx->hints.point_smooth = ctx->hints.line_smooth =
        ctx->hints.polygon_smooth = ctx->hints.fog = ctx->hints.generate_mipmap = GL_DONT_CARE;
    ctx->hints.texture_compression = GL_DONT_CARE;
    ctx->hints.fragment_shader_derivative = GL_DONT_CARE;

    ctx->tex = sgl_texture_state_create();
    if (!ctx->tex) {
        free(ctx);
        return NULL;
    }

    sgl_raster_pos_init(ctx);
    sgl_eval_context_init(ctx); /* evaluators, feedback, selection (api/gl_eval.c) */
    ctx->hsr_method = sgl_hsr_default_method();
    ctx->export_rec = sgl_export_create();
    ctx->derived_dirty = true;
    return ctx;
}

void sgl_context_destroy(sgl_context *ctx)
{
    if (!ctx) return;
    if (current_context == ctx) current_context = NULL;
    /* The application may still read the buffers it rendered to. */
    sgl_bins_flush(ctx);
    sgl_bins_free(ctx);
    sgl_raster_smooth_polygon_free(ctx);
    sgl_fs_free(ctx);
    sgl_hsr_free(ctx);
    sgl_export_free(ctx->export_rec);
    sgl_dlist_free(ctx->dlist.building);
    sgl_eval_context_free(ctx);
    /* Before the texture objects: attachments hold references to them. */
    sgl_fbo_context_free(ctx);
    sgl_query_context_free(ctx);
    sgl_buffer_release_context(ctx); /* before the share group may go */
    sgl_vertex_program_free(ctx); /* holds a reference to an executable */
    sgl_program_release_context(ctx);
    sgl_shared_unref(ctx->shared);
    for (int i = 0; i < ctx->attrib_depth; i++) sgl_tex_attrib_free(ctx->attrib_stack[i].texture);
    sgl_texture_state_destroy(ctx->tex);
    free(ctx->assembly.held);
    free(ctx);
}

void sgl_context_share(sgl_context *ctx, sgl_context *share)
{
    if (!share || share->shared == ctx->shared) return;
    sgl_shared_ref(share->shared);
    sgl_shared_unref(ctx->shared);
    ctx->shared = share->shared;
}

void sgl_context_bind_framebuffer(sgl_context *ctx, sgl_framebuffer *draw, sgl_framebuffer *read)
{
    sgl_bins_flush(ctx);
    bool first = !ctx->viewport_initialised;
    /* With a framebuffer object bound, draw_fb/read_fb stay on it and the
     * window system's framebuffers are kept for framebuffer 0. */
    sgl_fbo_winsys_bound(ctx, draw, read);
    if (draw && first) {
        /* GLX 1.4 section 3.3.7 / OSMesaMakeCurrent: the first time a context
         * is bound, viewport and scissor become the drawable's size. */
        ctx->transform.viewport[0] = 0;
        ctx->transform.viewport[1] = 0;
        ctx->transform.viewport[2] = SGL_MIN(draw->width, SGL_MAX_VIEWPORT);
        ctx->transform.viewport[3] = SGL_MIN(draw->height, SGL_MAX_VIEWPORT);
        ctx->fragment.scissor[0] = 0;
        ctx->fragment.scissor[1] = 0;
        ctx->fragment.scissor[2] = draw->width;
        ctx->fragment.scissor[3] = draw->height;
        ctx->viewport_initialised = true;
        if (draw->double_buffered) {
            ctx->fragment.draw_buffer = GL_BACK;
            ctx->fragment.read_buffer = GL_BACK;
        }
    }
    sgl_invalidate(ctx);
}

sgl_matrix_stack *sgl_current_matrix_stack(sgl_context *ctx)
{
    switch (ctx->transform.matrix_mode) {
    case GL_PROJECTION: return &ctx->transform.projection;
    case GL_TEXTURE: return &ctx->transform.texture[ctx->active_texture];
    default: return &ctx->transform.modelview;
    }
}

void sgl_update_derived(sgl_context *ctx)
{
    if (!ctx->derived_dirty) return;
    const sgl_mat4 *mv = &ctx->transform.modelview.m[ctx->transform.modelview.depth];
    const sgl_mat4 *p = &ctx->transform.projection.m[ctx->transform.projection.depth];
    sgl_mat4_mul(&ctx->mvp, p, mv);
    sgl_mat4 inv;
    sgl_mat4_invert(&inv, mv);
    sgl_mat4_transpose(&ctx->normal_matrix, &inv);
    bool clip_planes = false;
    for (int i = 0; i < SGL_MAX_CLIP_PLANES; i++) clip_planes |= ctx->transform.clip_plane_enabled[i];
    /* Texture coordinate generation reads eye coordinates too (2.11.4). */
    /* Point size attenuation reads the eye distance (spec 3.3). */
    const float *pa = ctx->raster.point_atten;
    bool point_atten = pa[0] != 1.0f || pa[1] != 0.0f || pa[2] != 0.0f;
    ctx->need_eye = ctx->lighting.enabled || ctx->fog.enabled || clip_planes || sgl_texgen_needs_eye(ctx) ||
                    point_atten;
    ctx->derived_dirty = false;
}
