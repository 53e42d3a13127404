/* The pname table for glGet{Boolean,Integer,Float,Double}v: every state
 * variable of state/context.h and geom/light_state.h that the GL 2.1 state
 * tables (spec 6.2, tables 6.5-6.38) list, with where it lives and what kind
 * of value it is. Enable caps are not repeated here: every cap that
 * glEnable accepts (api/enable.h) is answered as a boolean too (spec 6.1.1:
 * "a boolean state variable ... may also be queried with Get"). */
#include "api/get_table.h"

#include <limits.h>
#include <math.h>
#include <stddef.h>

#include "api/buffer.h"
#include "api/enable.h"
#include "api/framebuffer_object.h"
#include "api/impl_limits.h"
#include "fb/sample_store.h"
#include "api/shader_object.h"
#include "api/texture_get.h"
#include "api/version.h"

#include <softgl/softgl.h>

typedef enum storage {
    ST_BOOL,   /* bool */
    ST_INT,    /* GLint / int / GLsizei */
    ST_UINT,   /* GLuint */
    ST_ENUM,   /* GLenum */
    ST_USHORT, /* GLushort */
    ST_FLOAT,  /* float */
    ST_DOUBLE, /* double */
} storage;

typedef enum base {
    B_CTX,   /* offset into sgl_context */
    B_FB,    /* offset into the draw framebuffer; all zero when none is bound */
    B_CONST, /* the entry's constants */
    B_FN,    /* computed by the entry's function */
} base;

typedef enum unit_sel {
    U_NONE,
    U_ACTIVE, /* + active_texture * stride (server texture unit, glActiveTexture) */
    U_CLIENT, /* + client_active_texture * stride (glClientActiveTexture) */
} unit_sel;

typedef struct entry {
    GLenum pname;
    unsigned char storage, kind, count, base, unit;
    size_t offset, stride;
    double k[2];
    void (*fn)(sgl_context *ctx, GLenum pname, sgl_get_values *out);
} entry;

#define CTX_FIELD(pn, st, kd, n, field) \
    {.pname = pn, .storage = st, .kind = kd, .count = n, .base = B_CTX, .offset = offsetof(sgl_context, field)}
#define BOOLV(pn, n, field) CTX_FIELD(pn, ST_BOOL, SGL_GET_KIND_BOOL, n, field)
#define INTV(pn, n, field) CTX_FIELD(pn, ST_INT, SGL_GET_KIND_INT, n, field)
#define UINTV(pn, field) CTX_FIELD(pn, ST_UINT, SGL_GET_KIND_UINT, 1, field)
#define ENUMV(pn, n, field) CTX_FIELD(pn, ST_ENUM, SGL_GET_KIND_INT, n, field)
#define FLOATV(pn, n, field) CTX_FIELD(pn, ST_FLOAT, SGL_GET_KIND_FLOAT, n, field)
#define NORMV(pn, n, field) CTX_FIELD(pn, ST_FLOAT, SGL_GET_KIND_NORM, n, field)
#define NORMDV(pn, n, field) CTX_FIELD(pn, ST_DOUBLE, SGL_GET_KIND_NORM, n, field)

/* A field of the vertex array of the client active texture unit. */
#define TEXARRAY(pn, st, kd, member)                                                           \
    {.pname = pn, .storage = st, .kind = kd, .count = 1, .base = B_CTX, .unit = U_CLIENT,      \
     .offset = offsetof(sgl_context, arrays.texcoord[0].member), .stride = sizeof(sgl_array)}
/* One client vertex array's enable, size, type and stride. */
#define ARRAY_ENABLE(pn, arr) BOOLV(pn, 1, arrays.arr.enabled)
#define ARRAY_SIZE(pn, arr) INTV(pn, 1, arrays.arr.size)
#define ARRAY_TYPE(pn, arr) ENUMV(pn, 1, arrays.arr.type)
#define ARRAY_STRIDE(pn, arr) INTV(pn, 1, arrays.arr.stride)

#define FB_INT(pn, field) \
    {.pname = pn, .storage = ST_INT, .kind = SGL_GET_KIND_INT, .count = 1, .base = B_FB, .offset = offsetof(sgl_framebuffer, field)}
#define FB_BOOL(pn, field) \
    {.pname = pn, .storage = ST_BOOL, .kind = SGL_GET_KIND_BOOL, .count = 1, .base = B_FB, .offset = offsetof(sgl_framebuffer, field)}

#define CONST1(pn, kd, a) {.pname = pn, .kind = kd, .count = 1, .base = B_CONST, .k = {a, 0}}
#define CONST2(pn, kd, a, b) {.pname = pn, .kind = kd, .count = 2, .base = B_CONST, .k = {a, b}}
#define FN(pn, kd, n, f) {.pname = pn, .kind = kd, .count = n, .base = B_FN, .fn = f}

/* ---- computed values ---- */

static void get_matrix(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const sgl_matrix_stack *s;
    bool transpose = false;
    switch (pname) {
    case GL_TRANSPOSE_MODELVIEW_MATRIX: transpose = true; /* fall through */
    case GL_MODELVIEW_MATRIX: s = &ctx->transform.modelview; break;
    case GL_TRANSPOSE_PROJECTION_MATRIX: transpose = true; /* fall through */
    case GL_PROJECTION_MATRIX: s = &ctx->transform.projection; break;
    case GL_TRANSPOSE_TEXTURE_MATRIX: transpose = true; /* fall through */
    default: s = &ctx->transform.texture[ctx->active_texture]; break;
    }
    /* Stored column-major (math/mat4.h), the order GL returns the plain
     * matrices in; the TRANSPOSE_ forms are row-major (ARB_transpose_matrix,
     * spec 6.1.2: "a transposed matrix ... in row major order"). */
    const float *m = s->m[s->depth].m;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) out->v[transpose ? r * 4 + c : c * 4 + r] = m[c * 4 + r];
}

static void get_stack_depth(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const sgl_matrix_stack *s;
    switch (pname) {
    case GL_MODELVIEW_STACK_DEPTH: s = &ctx->transform.modelview; break;
    case GL_PROJECTION_STACK_DEPTH: s = &ctx->transform.projection; break;
    default: s = &ctx->transform.texture[ctx->active_texture]; break;
    }
    /* The depth counts the current matrix too: 1 initially (table 6.9). */
    out->v[0] = s->depth + 1;
}

/* GL_SAMPLE_BUFFERS and GL_SAMPLES of the draw framebuffer (fb/sample_store.h). */
static void get_samples(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const bool ms = ctx->draw_fb && ctx->draw_fb->ms;
    out->v[0] = !ms ? 0 : pname == GL_SAMPLE_BUFFERS ? 1 : SGL_SAMPLES;
}

static void get_texture_unit(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    int unit = pname == GL_ACTIVE_TEXTURE ? ctx->active_texture : ctx->arrays.client_active_texture;
    out->v[0] = GL_TEXTURE0 + unit;
}

/* The stencil set the non-separate queries (GL_STENCIL_FUNC ...) read:
 * the front set, or EXT_stencil_two_side's back set while
 * GL_ACTIVE_STENCIL_FACE_EXT is GL_BACK; GL_STENCIL_BACK_* read GL 2.0's
 * back set (spec 6.1.1, table 6.21). */
static int stencil_set(const sgl_context *ctx, bool back)
{
    if (back) return SGL_STENCIL_BACK;
    return ctx->fragment.active_stencil_face == GL_BACK ? SGL_STENCIL_BACK_EXT : SGL_STENCIL_FRONT;
}

/* Spec 4.1.5: the reference value is clamped to [0, 2^s - 1], s the
 * stencil bits of the framebuffer; it is stored as given and clamped here,
 * so a later framebuffer with other bits sees the value again (llvmpipe
 * answers the same way). With no framebuffer there is no s: unclamped. */
static void get_stencil(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const sgl_fragment_state *f = &ctx->fragment;
    bool back = false;
    switch (pname) {
    case GL_STENCIL_BACK_FUNC: case GL_STENCIL_BACK_VALUE_MASK: case GL_STENCIL_BACK_REF:
    case GL_STENCIL_BACK_FAIL: case GL_STENCIL_BACK_PASS_DEPTH_FAIL: case GL_STENCIL_BACK_PASS_DEPTH_PASS:
    case GL_STENCIL_BACK_WRITEMASK: back = true; break;
    default: break;
    }
    int s = stencil_set(ctx, back);
    switch (pname) {
    case GL_STENCIL_FUNC: case GL_STENCIL_BACK_FUNC: out->v[0] = f->stencil_func[s]; break;
    case GL_STENCIL_VALUE_MASK: case GL_STENCIL_BACK_VALUE_MASK: out->v[0] = f->stencil_value_mask[s]; break;
    case GL_STENCIL_FAIL: case GL_STENCIL_BACK_FAIL: out->v[0] = f->stencil_fail[s]; break;
    case GL_STENCIL_PASS_DEPTH_FAIL: case GL_STENCIL_BACK_PASS_DEPTH_FAIL: out->v[0] = f->stencil_zfail[s]; break;
    case GL_STENCIL_PASS_DEPTH_PASS: case GL_STENCIL_BACK_PASS_DEPTH_PASS: out->v[0] = f->stencil_zpass[s]; break;
    case GL_STENCIL_WRITEMASK: case GL_STENCIL_BACK_WRITEMASK: out->v[0] = f->stencil_writemask[s]; break;
    default: {
        GLint ref = f->stencil_ref[s];
        if (ctx->draw_fb) {
            int bits = ctx->draw_fb->stencil ? ctx->draw_fb->stencil_bits : 0;
            ref = SGL_CLAMP(ref, 0, (1 << bits) - 1);
        }
        out->v[0] = ref;
        break;
    }
    }
}

static const entry table[] = {
    /* Table 6.5: current values. */
    NORMV(GL_CURRENT_COLOR, 4, current.color),
    NORMV(GL_CURRENT_SECONDARY_COLOR, 4, current.secondary),
    FLOATV(GL_CURRENT_INDEX, 1, current.index),
    {.pname = GL_CURRENT_TEXTURE_COORDS, .storage = ST_FLOAT, .kind = SGL_GET_KIND_FLOAT, .count = 4,
     .base = B_CTX, .unit = U_ACTIVE, .offset = offsetof(sgl_context, current.tex[0]),
     .stride = sizeof(((sgl_context *)0)->current.tex[0])},
    NORMV(GL_CURRENT_NORMAL, 3, current.normal),
    FLOATV(GL_CURRENT_FOG_COORD, 1, current.fogcoord),
    BOOLV(GL_EDGE_FLAG, 1, current.edge),

    /* Table 6.9 (spec 2.13): the current raster position (api/gl_raster_pos.c). */
    FLOATV(GL_CURRENT_RASTER_POSITION, 4, rasterpos.win),
    BOOLV(GL_CURRENT_RASTER_POSITION_VALID, 1, rasterpos.valid),
    NORMV(GL_CURRENT_RASTER_COLOR, 4, rasterpos.color),
    NORMV(GL_CURRENT_RASTER_SECONDARY_COLOR, 4, rasterpos.secondary),
    FLOATV(GL_CURRENT_RASTER_INDEX, 1, rasterpos.index),
    FLOATV(GL_CURRENT_RASTER_DISTANCE, 1, rasterpos.distance),
    {.pname = GL_CURRENT_RASTER_TEXTURE_COORDS, .storage = ST_FLOAT, .kind = SGL_GET_KIND_FLOAT, .count = 4,
     .base = B_CTX, .unit = U_ACTIVE, .offset = offsetof(sgl_context, rasterpos.tex[0]),
     .stride = sizeof(((sgl_context *)0)->rasterpos.tex[0])},

    /* Display lists (spec 5.4; tables 6.37, 6.38): api/gl_dlist.c. */
    UINTV(GL_LIST_BASE, dlist.base),
    UINTV(GL_LIST_INDEX, dlist.index),
    ENUMV(GL_LIST_MODE, 1, dlist.mode),
    CONST1(GL_MAX_LIST_NESTING, SGL_GET_KIND_INT, 64),

    /* Pixel transfer, maps and zoom (tables 6.17, 6.18, 6.36): api/gl_pixels.c. */
    FLOATV(GL_ZOOM_X, 1, pixel.zoom_x),
    FLOATV(GL_ZOOM_Y, 1, pixel.zoom_y),
    BOOLV(GL_MAP_COLOR, 1, pixel.map_color),
    BOOLV(GL_MAP_STENCIL, 1, pixel.map_stencil),
    INTV(GL_INDEX_SHIFT, 1, pixel.index_shift),
    INTV(GL_INDEX_OFFSET, 1, pixel.index_offset),
    FLOATV(GL_RED_SCALE, 1, pixel.scale[0]),
    FLOATV(GL_GREEN_SCALE, 1, pixel.scale[1]),
    FLOATV(GL_BLUE_SCALE, 1, pixel.scale[2]),
    FLOATV(GL_ALPHA_SCALE, 1, pixel.scale[3]),
    FLOATV(GL_RED_BIAS, 1, pixel.bias[0]),
    FLOATV(GL_GREEN_BIAS, 1, pixel.bias[1]),
    FLOATV(GL_BLUE_BIAS, 1, pixel.bias[2]),
    FLOATV(GL_ALPHA_BIAS, 1, pixel.bias[3]),
    FLOATV(GL_DEPTH_SCALE, 1, pixel.depth_scale),
    FLOATV(GL_DEPTH_BIAS, 1, pixel.depth_bias),
    INTV(GL_PIXEL_MAP_I_TO_I_SIZE, 1, pixel.map_size[0]),
    INTV(GL_PIXEL_MAP_S_TO_S_SIZE, 1, pixel.map_size[1]),
    INTV(GL_PIXEL_MAP_I_TO_R_SIZE, 1, pixel.map_size[2]),
    INTV(GL_PIXEL_MAP_I_TO_G_SIZE, 1, pixel.map_size[3]),
    INTV(GL_PIXEL_MAP_I_TO_B_SIZE, 1, pixel.map_size[4]),
    INTV(GL_PIXEL_MAP_I_TO_A_SIZE, 1, pixel.map_size[5]),
    INTV(GL_PIXEL_MAP_R_TO_R_SIZE, 1, pixel.map_size[6]),
    INTV(GL_PIXEL_MAP_G_TO_G_SIZE, 1, pixel.map_size[7]),
    INTV(GL_PIXEL_MAP_B_TO_B_SIZE, 1, pixel.map_size[8]),
    INTV(GL_PIXEL_MAP_A_TO_A_SIZE, 1, pixel.map_size[9]),
    CONST1(GL_MAX_PIXEL_MAP_TABLE, SGL_GET_KIND_INT, SGL_MAX_PIXEL_MAP),

    /* Tables 6.6-6.8: vertex arrays. */
    FN(GL_CLIENT_ACTIVE_TEXTURE, SGL_GET_KIND_INT, 1, get_texture_unit),
    ARRAY_ENABLE(GL_VERTEX_ARRAY, vertex),
    ARRAY_SIZE(GL_VERTEX_ARRAY_SIZE, vertex),
    ARRAY_TYPE(GL_VERTEX_ARRAY_TYPE, vertex),
    ARRAY_STRIDE(GL_VERTEX_ARRAY_STRIDE, vertex),
    ARRAY_ENABLE(GL_NORMAL_ARRAY, normal),
    ARRAY_TYPE(GL_NORMAL_ARRAY_TYPE, normal),
    ARRAY_STRIDE(GL_NORMAL_ARRAY_STRIDE, normal),
    ARRAY_ENABLE(GL_FOG_COORD_ARRAY, fogcoord),
    ARRAY_TYPE(GL_FOG_COORD_ARRAY_TYPE, fogcoord),
    ARRAY_STRIDE(GL_FOG_COORD_ARRAY_STRIDE, fogcoord),
    ARRAY_ENABLE(GL_COLOR_ARRAY, color),
    ARRAY_SIZE(GL_COLOR_ARRAY_SIZE, color),
    ARRAY_TYPE(GL_COLOR_ARRAY_TYPE, color),
    ARRAY_STRIDE(GL_COLOR_ARRAY_STRIDE, color),
    ARRAY_ENABLE(GL_SECONDARY_COLOR_ARRAY, secondary),
    ARRAY_SIZE(GL_SECONDARY_COLOR_ARRAY_SIZE, secondary),
    ARRAY_TYPE(GL_SECONDARY_COLOR_ARRAY_TYPE, secondary),
    ARRAY_STRIDE(GL_SECONDARY_COLOR_ARRAY_STRIDE, secondary),
    ARRAY_ENABLE(GL_INDEX_ARRAY, index),
    ARRAY_TYPE(GL_INDEX_ARRAY_TYPE, index),
    ARRAY_STRIDE(GL_INDEX_ARRAY_STRIDE, index),
    TEXARRAY(GL_TEXTURE_COORD_ARRAY, ST_BOOL, SGL_GET_KIND_BOOL, enabled),
    TEXARRAY(GL_TEXTURE_COORD_ARRAY_SIZE, ST_INT, SGL_GET_KIND_INT, size),
    TEXARRAY(GL_TEXTURE_COORD_ARRAY_TYPE, ST_ENUM, SGL_GET_KIND_INT, type),
    TEXARRAY(GL_TEXTURE_COORD_ARRAY_STRIDE, ST_INT, SGL_GET_KIND_INT, stride),
    ARRAY_ENABLE(GL_EDGE_FLAG_ARRAY, edgeflag),
    ARRAY_STRIDE(GL_EDGE_FLAG_ARRAY_STRIDE, edgeflag),
    /* The program in use (table 6.30; api/gl_shader.c). */
    FN(GL_CURRENT_PROGRAM, SGL_GET_KIND_INT, 1, sgl_program_get_current),
    /* Buffer object bindings (table 6.8; api/gl_buffer.c). */
    FN(GL_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_ELEMENT_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_PIXEL_PACK_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_PIXEL_UNPACK_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_VERTEX_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_NORMAL_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_COLOR_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_INDEX_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),
    FN(GL_FOG_COORD_ARRAY_BUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_buffer_get_binding),

    /* Table 6.9: transformation state. */
    FN(GL_MODELVIEW_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_PROJECTION_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_TEXTURE_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_TRANSPOSE_MODELVIEW_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_TRANSPOSE_PROJECTION_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_TRANSPOSE_TEXTURE_MATRIX, SGL_GET_KIND_FLOAT, 16, get_matrix),
    FN(GL_MODELVIEW_STACK_DEPTH, SGL_GET_KIND_INT, 1, get_stack_depth),
    FN(GL_PROJECTION_STACK_DEPTH, SGL_GET_KIND_INT, 1, get_stack_depth),
    FN(GL_TEXTURE_STACK_DEPTH, SGL_GET_KIND_INT, 1, get_stack_depth),
    ENUMV(GL_MATRIX_MODE, 1, transform.matrix_mode),
    INTV(GL_VIEWPORT, 4, transform.viewport),
    NORMDV(GL_DEPTH_RANGE, 2, transform.depth_range),

    /* Tables 6.10-6.11: colouring (fog, shading) and lighting. */
    NORMV(GL_FOG_COLOR, 4, fog.color),
    FLOATV(GL_FOG_INDEX, 1, fog.index),
    FLOATV(GL_FOG_DENSITY, 1, fog.density),
    FLOATV(GL_FOG_START, 1, fog.start),
    FLOATV(GL_FOG_END, 1, fog.end),
    ENUMV(GL_FOG_MODE, 1, fog.mode),
    ENUMV(GL_FOG_COORD_SRC, 1, fog.coord_src),
    ENUMV(GL_SHADE_MODEL, 1, raster.shade_model),
    ENUMV(GL_COLOR_MATERIAL_PARAMETER, 1, lighting.color_material_mode),
    ENUMV(GL_COLOR_MATERIAL_FACE, 1, lighting.color_material_face),
    NORMV(GL_LIGHT_MODEL_AMBIENT, 4, lighting.model_ambient),
    BOOLV(GL_LIGHT_MODEL_LOCAL_VIEWER, 1, lighting.local_viewer),
    BOOLV(GL_LIGHT_MODEL_TWO_SIDE, 1, lighting.two_side),
    ENUMV(GL_LIGHT_MODEL_COLOR_CONTROL, 1, lighting.color_control),

    /* Tables 6.13-6.15: rasterization. */
    FLOATV(GL_POINT_SIZE, 1, raster.point_size),
    /* Table 6.12: GL 1.4 point parameters. */
    FLOATV(GL_POINT_SIZE_MIN, 1, raster.point_size_min),
    FLOATV(GL_POINT_SIZE_MAX, 1, raster.point_size_max),
    FLOATV(GL_POINT_FADE_THRESHOLD_SIZE, 1, raster.point_fade_threshold),
    FLOATV(GL_POINT_DISTANCE_ATTENUATION, 3, raster.point_atten),
#if SGL_GL_VERSION_MAJOR >= 2
    /* GL 2.0 state, not ARB_point_sprite's (api/gl_raster_state.c). */
    ENUMV(GL_POINT_SPRITE_COORD_ORIGIN, 1, raster.point_sprite_origin),
#endif
    FLOATV(GL_LINE_WIDTH, 1, raster.line_width),
    CTX_FIELD(GL_LINE_STIPPLE_PATTERN, ST_USHORT, SGL_GET_KIND_INT, 1, raster.line_stipple_pattern),
    INTV(GL_LINE_STIPPLE_REPEAT, 1, raster.line_stipple_factor),
    ENUMV(GL_CULL_FACE_MODE, 1, raster.cull_face_mode),
    ENUMV(GL_FRONT_FACE, 1, raster.front_face),
    ENUMV(GL_POLYGON_MODE, 2, raster.polygon_mode),
    FLOATV(GL_POLYGON_OFFSET_FACTOR, 1, raster.offset_factor),
    FLOATV(GL_POLYGON_OFFSET_UNITS, 1, raster.offset_units),

    /* Table 6.16-6.19: multisample (the draw framebuffer's, table 6.35) and
     * texture units. */
    FN(GL_SAMPLE_BUFFERS, SGL_GET_KIND_INT, 1, get_samples),
    FN(GL_SAMPLES, SGL_GET_KIND_INT, 1, get_samples),
    FLOATV(GL_SAMPLE_COVERAGE_VALUE, 1, fragment.sample_coverage_value),
    BOOLV(GL_SAMPLE_COVERAGE_INVERT, 1, fragment.sample_coverage_invert),
    FN(GL_ACTIVE_TEXTURE, SGL_GET_KIND_INT, 1, get_texture_unit),

    /* Table 6.20: pixel operations. */
    INTV(GL_SCISSOR_BOX, 4, fragment.scissor),
    ENUMV(GL_ALPHA_TEST_FUNC, 1, fragment.alpha_func),
    NORMV(GL_ALPHA_TEST_REF, 1, fragment.alpha_ref),
    FN(GL_STENCIL_FUNC, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_VALUE_MASK, SGL_GET_KIND_UINT, 1, get_stencil),
    FN(GL_STENCIL_REF, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_FAIL, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_PASS_DEPTH_FAIL, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_PASS_DEPTH_PASS, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_BACK_FUNC, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_BACK_VALUE_MASK, SGL_GET_KIND_UINT, 1, get_stencil),
    FN(GL_STENCIL_BACK_REF, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_BACK_FAIL, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_BACK_PASS_DEPTH_FAIL, SGL_GET_KIND_INT, 1, get_stencil),
    FN(GL_STENCIL_BACK_PASS_DEPTH_PASS, SGL_GET_KIND_INT, 1, get_stencil),
    ENUMV(GL_ACTIVE_STENCIL_FACE_EXT, 1, fragment.active_stencil_face),
    ENUMV(GL_DEPTH_FUNC, 1, fragment.depth_func),
    ENUMV(GL_HIDDEN_SURFACE_SOFTGL, 1, hsr_method), /* GL_SOFTGL_hidden_surface (softgl/softgl.h) */
    /* GL_BLEND_SRC/DST are the GL 1.0 names of the RGB factors. */
    ENUMV(GL_BLEND_SRC, 1, fragment.blend_src_rgb),
    ENUMV(GL_BLEND_DST, 1, fragment.blend_dst_rgb),
    ENUMV(GL_BLEND_SRC_RGB, 1, fragment.blend_src_rgb),
    ENUMV(GL_BLEND_DST_RGB, 1, fragment.blend_dst_rgb),
    ENUMV(GL_BLEND_SRC_ALPHA, 1, fragment.blend_src_alpha),
    ENUMV(GL_BLEND_DST_ALPHA, 1, fragment.blend_dst_alpha),
    ENUMV(GL_BLEND_EQUATION_RGB, 1, fragment.blend_eq_rgb), /* == GL_BLEND_EQUATION */
    ENUMV(GL_BLEND_EQUATION_ALPHA, 1, fragment.blend_eq_alpha),
    NORMV(GL_BLEND_COLOR, 4, fragment.blend_color),
    ENUMV(GL_LOGIC_OP_MODE, 1, fragment.logic_op),

    /* Table 6.21: framebuffer control. */
    ENUMV(GL_DRAW_BUFFER, 1, fragment.draw_buffer),
    /* GL 2.0 table 6.21: DRAW_BUFFER0 is DRAW_BUFFER. */
    ENUMV(GL_DRAW_BUFFER0, 1, fragment.draw_buffer),
    ENUMV(GL_DRAW_BUFFER1, 1, fragment.draw_buffers_more[0]),
    ENUMV(GL_DRAW_BUFFER2, 1, fragment.draw_buffers_more[1]),
    ENUMV(GL_DRAW_BUFFER3, 1, fragment.draw_buffers_more[2]),
    ENUMV(GL_DRAW_BUFFER4, 1, fragment.draw_buffers_more[3]),
    ENUMV(GL_DRAW_BUFFER5, 1, fragment.draw_buffers_more[4]),
    ENUMV(GL_DRAW_BUFFER6, 1, fragment.draw_buffers_more[5]),
    ENUMV(GL_DRAW_BUFFER7, 1, fragment.draw_buffers_more[6]),
    CONST1(GL_MAX_DRAW_BUFFERS, SGL_GET_KIND_INT, SGL_FB_MAX_DRAW_BUFFERS),
    BOOLV(GL_COLOR_WRITEMASK, 4, fragment.color_mask),
    BOOLV(GL_DEPTH_WRITEMASK, 1, fragment.depth_mask),
    FN(GL_STENCIL_WRITEMASK, SGL_GET_KIND_UINT, 1, get_stencil),
    FN(GL_STENCIL_BACK_WRITEMASK, SGL_GET_KIND_UINT, 1, get_stencil),
    NORMV(GL_COLOR_CLEAR_VALUE, 4, fragment.clear_color),
    NORMDV(GL_DEPTH_CLEAR_VALUE, 1, fragment.clear_depth),
    INTV(GL_STENCIL_CLEAR_VALUE, 1, fragment.clear_stencil),
    NORMV(GL_ACCUM_CLEAR_VALUE, 4, fragment.clear_accum),

    /* Table 6.22: pixel storage modes. */
    BOOLV(GL_UNPACK_SWAP_BYTES, 1, unpack.swap_bytes),
    BOOLV(GL_UNPACK_LSB_FIRST, 1, unpack.lsb_first),
    INTV(GL_UNPACK_IMAGE_HEIGHT, 1, unpack.image_height),
    INTV(GL_UNPACK_SKIP_IMAGES, 1, unpack.skip_images),
    INTV(GL_UNPACK_ROW_LENGTH, 1, unpack.row_length),
    INTV(GL_UNPACK_SKIP_ROWS, 1, unpack.skip_rows),
    INTV(GL_UNPACK_SKIP_PIXELS, 1, unpack.skip_pixels),
    INTV(GL_UNPACK_ALIGNMENT, 1, unpack.alignment),
    BOOLV(GL_PACK_SWAP_BYTES, 1, pack.swap_bytes),
    BOOLV(GL_PACK_LSB_FIRST, 1, pack.lsb_first),
    INTV(GL_PACK_IMAGE_HEIGHT, 1, pack.image_height),
    INTV(GL_PACK_SKIP_IMAGES, 1, pack.skip_images),
    INTV(GL_PACK_ROW_LENGTH, 1, pack.row_length),
    INTV(GL_PACK_SKIP_ROWS, 1, pack.skip_rows),
    INTV(GL_PACK_SKIP_PIXELS, 1, pack.skip_pixels),
    INTV(GL_PACK_ALIGNMENT, 1, pack.alignment),

    /* Table 6.27: framebuffer read state. */
    ENUMV(GL_READ_BUFFER, 1, fragment.read_buffer),

    /* Table 6.29: hints. */
    ENUMV(GL_PERSPECTIVE_CORRECTION_HINT, 1, hints.perspective_correction),
    ENUMV(GL_POINT_SMOOTH_HINT, 1, hints.point_smooth),
    ENUMV(GL_LINE_SMOOTH_HINT, 1, hints.line_smooth),
    ENUMV(GL_POLYGON_SMOOTH_HINT, 1, hints.polygon_smooth),
    ENUMV(GL_FOG_HINT, 1, hints.fog),
    ENUMV(GL_GENERATE_MIPMAP_HINT, 1, hints.generate_mipmap),
    ENUMV(GL_TEXTURE_COMPRESSION_HINT, 1, hints.texture_compression),
    ENUMV(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, 1, hints.fragment_shader_derivative),

    /* Tables 6.34-6.38: implementation-dependent values. */
    CONST1(GL_MAX_LIGHTS, SGL_GET_KIND_INT, SGL_MAX_LIGHTS),
    CONST1(GL_MAX_CLIP_PLANES, SGL_GET_KIND_INT, SGL_MAX_CLIP_PLANES),
    CONST1(GL_MAX_MODELVIEW_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_MODELVIEW_STACK),
    CONST1(GL_MAX_PROJECTION_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_PROJECTION_STACK),
    CONST1(GL_MAX_TEXTURE_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_TEXTURE_STACK),
    CONST1(GL_SUBPIXEL_BITS, SGL_GET_KIND_INT, SGL_SUBPIXEL_BITS),
    CONST2(GL_MAX_VIEWPORT_DIMS, SGL_GET_KIND_INT, SGL_MAX_VIEWPORT, SGL_MAX_VIEWPORT),
    CONST1(GL_MAX_ATTRIB_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_ATTRIB_STACK),
    CONST1(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_CLIENT_ATTRIB_STACK),
    CONST1(GL_MAX_TEXTURE_UNITS, SGL_GET_KIND_INT, SGL_MAX_TEXTURE_UNITS),
    CONST1(GL_MAX_VERTEX_ATTRIBS, SGL_GET_KIND_INT, SGL_MAX_VERTEX_ATTRIBS), /* GL 2.0 table 6.37 */
    /* GL 2.0 table 6.37: the shader limits the linker enforces (glsl/link*.c) */
    CONST1(GL_MAX_VERTEX_UNIFORM_COMPONENTS, SGL_GET_KIND_INT, SGL_MAX_VERTEX_UNIFORM_COMPONENTS),
    CONST1(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, SGL_GET_KIND_INT, SGL_MAX_FRAGMENT_UNIFORM_COMPONENTS),
    CONST1(GL_MAX_VARYING_FLOATS, SGL_GET_KIND_INT, SGL_MAX_VARYING_FLOATS),
    CONST1(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS, SGL_GET_KIND_INT, SGL_MAX_VERTEX_TEXTURE_IMAGE_UNITS),
    CONST1(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, SGL_GET_KIND_INT, SGL_MAX_COMBINED_TEXTURE_IMAGE_UNITS),
    CONST1(GL_MAX_TEXTURE_IMAGE_UNITS, SGL_GET_KIND_INT, SGL_MAX_TEXTURE_IMAGE_UNITS),
    CONST1(GL_MAX_TEXTURE_COORDS, SGL_GET_KIND_INT, SGL_MAX_TEXTURE_COORDS),
    CONST1(GL_AUX_BUFFERS, SGL_GET_KIND_INT, 0),
    CONST1(GL_RGBA_MODE, SGL_GET_KIND_BOOL, 1),
    CONST1(GL_INDEX_MODE, SGL_GET_KIND_BOOL, 0),
    CONST1(GL_STEREO, SGL_GET_KIND_BOOL, 0),
    CONST2(GL_ALIASED_POINT_SIZE_RANGE, SGL_GET_KIND_FLOAT, SGL_POINT_SIZE_MIN, SGL_POINT_SIZE_MAX),
    CONST2(GL_SMOOTH_POINT_SIZE_RANGE, SGL_GET_KIND_FLOAT, SGL_SMOOTH_POINT_SIZE_MIN, SGL_SMOOTH_POINT_SIZE_MAX),
    CONST1(GL_SMOOTH_POINT_SIZE_GRANULARITY, SGL_GET_KIND_FLOAT, SGL_SMOOTH_POINT_SIZE_GRANULARITY),
    CONST2(GL_ALIASED_LINE_WIDTH_RANGE, SGL_GET_KIND_FLOAT, SGL_LINE_WIDTH_MIN, SGL_LINE_WIDTH_MAX),
    CONST2(GL_SMOOTH_LINE_WIDTH_RANGE, SGL_GET_KIND_FLOAT, SGL_SMOOTH_LINE_WIDTH_MIN, SGL_SMOOTH_LINE_WIDTH_MAX),
    CONST1(GL_SMOOTH_LINE_WIDTH_GRANULARITY, SGL_GET_KIND_FLOAT, SGL_SMOOTH_LINE_WIDTH_GRANULARITY),
    CONST1(GL_MAX_ELEMENTS_VERTICES, SGL_GET_KIND_INT, SGL_MAX_ELEMENTS_VERTICES),
    CONST1(GL_MAX_ELEMENTS_INDICES, SGL_GET_KIND_INT, SGL_MAX_ELEMENTS_INDICES),
    /* The drawable's buffers (table 6.35); 0 while no framebuffer is bound. */
    FB_INT(GL_RED_BITS, red_bits),
    FB_INT(GL_GREEN_BITS, green_bits),
    FB_INT(GL_BLUE_BITS, blue_bits),
    FB_INT(GL_ALPHA_BITS, alpha_bits),
    CONST1(GL_INDEX_BITS, SGL_GET_KIND_INT, 0),
    FB_INT(GL_DEPTH_BITS, depth_bits),
    FB_INT(GL_STENCIL_BITS, stencil_bits),
    /* accum_bits is per component, as OSMesaCreateContextExt's accumBits. */
    FB_INT(GL_ACCUM_RED_BITS, accum_bits),
    FB_INT(GL_ACCUM_GREEN_BITS, accum_bits),
    FB_INT(GL_ACCUM_BLUE_BITS, accum_bits),
    FB_INT(GL_ACCUM_ALPHA_BITS, accum_bits),
    FB_BOOL(GL_DOUBLEBUFFER, double_buffered),
    /* Framebuffer objects (EXT_framebuffer_object table 6.31-6.33;
     * api/gl_framebuffer.c). GL_FRAMEBUFFER_BINDING is the draw binding. */
    FN(GL_DRAW_FRAMEBUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_fbo_get),
    FN(GL_READ_FRAMEBUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_fbo_get),
    FN(GL_RENDERBUFFER_BINDING, SGL_GET_KIND_INT, 1, sgl_fbo_get),
    FN(GL_MAX_COLOR_ATTACHMENTS, SGL_GET_KIND_INT, 1, sgl_fbo_get),
    FN(GL_MAX_RENDERBUFFER_SIZE, SGL_GET_KIND_INT, 1, sgl_fbo_get),
    CONST1(GL_MAX_SAMPLES, SGL_GET_KIND_INT, SGL_SAMPLES), /* EXT_framebuffer_multisample */

    /* Table 6.40-6.41: attribute stacks. */
    INTV(GL_ATTRIB_STACK_DEPTH, 1, attrib_depth),
    INTV(GL_CLIENT_ATTRIB_STACK_DEPTH, 1, client_attrib_depth),

    /* Tables 6.26, 6.31 and 6.38: evaluators, selection and feedback. */
    INTV(GL_MAP1_GRID_SEGMENTS, 1, eval.grid1_un),
    FLOATV(GL_MAP1_GRID_DOMAIN, 2, eval.grid1_u1),     /* u1, u2 */
    INTV(GL_MAP2_GRID_SEGMENTS, 2, eval.grid2_un),     /* un, vn */
    FLOATV(GL_MAP2_GRID_DOMAIN, 4, eval.grid2_u1),     /* u1, u2, v1, v2 */
    CONST1(GL_MAX_EVAL_ORDER, SGL_GET_KIND_INT, SGL_MAX_EVAL_ORDER),
    ENUMV(GL_RENDER_MODE, 1, render_mode),
    INTV(GL_FEEDBACK_BUFFER_SIZE, 1, feedback.size),
    ENUMV(GL_FEEDBACK_BUFFER_TYPE, 1, feedback.type),
    INTV(GL_SELECTION_BUFFER_SIZE, 1, select.size),
    INTV(GL_NAME_STACK_DEPTH, 1, select.depth),
    CONST1(GL_MAX_NAME_STACK_DEPTH, SGL_GET_KIND_INT, SGL_MAX_NAME_STACK),
};

static double read_value(const unsigned char *p, storage st, int i)
{
    switch (st) {
    case ST_BOOL: return ((const bool *)p)[i] ? 1.0 : 0.0;
    case ST_INT: return ((const GLint *)p)[i];
    case ST_UINT: return ((const GLuint *)p)[i];
    case ST_ENUM: return ((const GLenum *)p)[i];
    case ST_USHORT: return ((const GLushort *)p)[i];
    case ST_FLOAT: return ((const float *)p)[i];
    case ST_DOUBLE: return ((const double *)p)[i];
    }
    return 0.0;
}

bool sgl_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    /* A linear scan: ~170 entries, and glGet is not on any hot path. */
    for (size_t i = 0; i < SGL_ARRAY_SIZE(table); i++) {
        const entry *e = &table[i];
        if (e->pname != pname) continue;
        out->kind = (sgl_get_kind)e->kind;
        out->count = e->count;
        switch ((base)e->base) {
        case B_CONST:
            for (int j = 0; j < e->count; j++) out->v[j] = e->k[j];
            break;
        case B_FN:
            e->fn(ctx, pname, out);
            break;
        case B_FB:
            for (int j = 0; j < e->count; j++)
                out->v[j] = ctx->draw_fb
                                ? read_value((const unsigned char *)ctx->draw_fb + e->offset, e->storage, j)
                                : 0.0;
            break;
        case B_CTX: {
            size_t off = e->offset;
            if (e->unit == U_ACTIVE) off += (size_t)ctx->active_texture * e->stride;
            if (e->unit == U_CLIENT) off += (size_t)ctx->arrays.client_active_texture * e->stride;
            for (int j = 0; j < e->count; j++)
                out->v[j] = read_value((const unsigned char *)ctx + off, e->storage, j);
            break;
        }
        }
        return true;
    }
    /* Texture bindings and limits (tables 6.16-6.20, 6.36): api/gl_texture_param.c. */
    if (sgl_texture_get_lookup(ctx, pname, out)) return true;
    /* Every enable cap is a boolean state variable (spec 6.1.1). */
    bool *flag = sgl_enable_flag(ctx, pname);
    if (flag) {
        out->kind = SGL_GET_KIND_BOOL;
        out->count = 1;
        out->v[0] = *flag ? 1.0 : 0.0;
        return true;
    }
    return false;
}

/* Spec 6.1.2: "If GetBooleanv is called, a floating-point or integer value
 * converts to FALSE if and only if it is zero". NaN is not zero. */
GLboolean sgl_get_to_boolean(sgl_get_kind kind, double v)
{
    (void)kind;
    return v != 0.0 ? GL_TRUE : GL_FALSE;
}

GLint sgl_get_to_integer(sgl_get_kind kind, double v)
{
    switch (kind) {
    case SGL_GET_KIND_BOOL:
    case SGL_GET_KIND_INT:
        return (GLint)v;
    case SGL_GET_KIND_UINT:
        /* Masks are unsigned state; a value above INT_MAX cannot be
         * represented and saturates (~0 reads as 2147483647), as llvmpipe
         * answers (measured). */
        return v >= (double)INT_MAX ? INT_MAX : (GLint)v;
    case SGL_GET_KIND_FLOAT:
        /* "A floating-point value is rounded to the nearest integer"
         * (6.1.2); out-of-range values saturate, NaN gives 0. */
        if (isnan(v)) return 0;
        if (v >= (double)INT_MAX) return INT_MAX;
        if (v <= (double)INT_MIN) return INT_MIN;
        return (GLint)lround(v);
    case SGL_GET_KIND_NORM:
        /* "...uses a linear mapping that maps 1.0 to the most positive
         * representable integer value, and -1.0 to the most negative" (6.1.2).
         * That is the inverse of table 2.9's GLint conversion
         * f = (2c + 1) / (2^32 - 1), i.e. c = ((2^32 - 1) f - 1) / 2, rounded
         * to nearest (ties up): floor((2^32 - 1) f / 2), which gives
         * 1 -> 2147483647, -1 -> -2147483648 and 0 -> 0. Values outside
         * [-1,1] (unclamped current colours) saturate. */
        if (isnan(v)) return 0;
        if (v >= 1.0) return INT_MAX;
        if (v <= -1.0) return INT_MIN;
        return (GLint)floor(v * 2147483647.5);
    }
    return 0;
}
