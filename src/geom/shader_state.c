/* The built-in uniform state of GLSL 1.20 §7.5 from the fixed-function
 * state (geom/shader_state.h). Each built-in is written by one function
 * that produces its whole flattened value (glsl/program.h's block layout:
 * struct members in declaration order, array elements one after another,
 * matrices column by column), looked up by name; the uniform's words are
 * the first `words` of that value (an array the program declares shorter
 * takes its leading elements). */
#include "geom/shader_state.h"
#include "texture/texture_state.h"

#include <math.h>
#include <string.h>

/* The largest value: gl_LightSource, 8 lights of 29 floats. */
#define STATE_MAX_FLOATS (SGL_MAX_LIGHTS * 29)

typedef int (*state_writer)(const sgl_context *ctx, float *out);

static const sgl_mat4 *modelview(const sgl_context *ctx)
{
    return &ctx->transform.modelview.m[ctx->transform.modelview.depth];
}
static const sgl_mat4 *projection(const sgl_context *ctx)
{
    return &ctx->transform.projection.m[ctx->transform.projection.depth];
}
static const sgl_mat4 *texture_matrix(const sgl_context *ctx, int u)
{
    return &ctx->transform.texture[u].m[ctx->transform.texture[u].depth];
}
static void mvp(const sgl_context *ctx, sgl_mat4 *out) { sgl_mat4_mul(out, projection(ctx), modelview(ctx)); }

/* A matrix in one of §7.5's four forms. */
enum { PLAIN = 0, INVERSE = 1, TRANSPOSE = 2 };
static int put_matrix(const sgl_mat4 *m, int form, float *out)
{
    sgl_mat4 a = *m, b;
    if (form & INVERSE) {
        sgl_mat4_invert(&b, &a);
        a = b;
    }
    if (form & TRANSPOSE) {
        sgl_mat4_transpose(&b, &a);
        a = b;
    }
    memcpy(out, a.m, sizeof a.m);
    return 16;
}

#define MATRIX_WRITERS(form_name, form)                                                                         \
    static int mv_##form_name(const sgl_context *ctx, float *out) { return put_matrix(modelview(ctx), form, out); } \
    static int p_##form_name(const sgl_context *ctx, float *out) { return put_matrix(projection(ctx), form, out); } \
    static int mvp_##form_name(const sgl_context *ctx, float *out)                                              \
    {                                                                                                           \
        sgl_mat4 m;                                                                                             \
        mvp(ctx, &m);                                                                                           \
        return put_matrix(&m, form, out);                                                                       \
    }                                                                                                           \
    static int tex_##form_name(const sgl_context *ctx, float *out)                                              \
    {                                                                                                           \
        int n = 0;                                                                                              \
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) n += put_matrix(texture_matrix(ctx, u), form, out + n); \
        return n;                                                                                               \
    }
MATRIX_WRITERS(plain, PLAIN)
MATRIX_WRITERS(inverse, INVERSE)
MATRIX_WRITERS(transpose, TRANSPOSE)
MATRIX_WRITERS(inverse_transpose, INVERSE | TRANSPOSE)

/* gl_NormalMatrix: the transpose of the inverse of the model-view's upper
 * 3x3, as fixed function transforms normals (spec 2.11.3: the upper 3x3 of
 * the inverse model-view, which is the same for every model-view whose
 * bottom row is (0, 0, 0, 1)). */
static int normal_matrix(const sgl_context *ctx, float *out)
{
    sgl_mat4 inv, it;
    sgl_mat4_invert(&inv, modelview(ctx));
    sgl_mat4_transpose(&it, &inv);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) out[c * 3 + r] = it.m[c * 4 + r];
    return 9;
}

/* gl_NormalScale: spec 2.11.3's rescale factor, 1 / |third row of the
 * inverse model-view|. */
static int normal_scale(const sgl_context *ctx, float *out)
{
    sgl_mat4 inv;
    sgl_mat4_invert(&inv, modelview(ctx));
    const float *m = inv.m;
    out[0] = 1.0f / sqrtf(m[2] * m[2] + m[6] * m[6] + m[10] * m[10]);
    return 1;
}

static int depth_range(const sgl_context *ctx, float *out)
{
    double n = ctx->transform.depth_range[0], f = ctx->transform.depth_range[1];
    out[0] = (float)n;
    out[1] = (float)f;
    out[2] = (float)(f - n);
    return 3;
}

/* gl_ClipPlane: the planes as stored, in eye coordinates (spec 2.12). */
static int clip_planes(const sgl_context *ctx, float *out)
{
    for (int i = 0; i < SGL_MAX_CLIP_PLANES; i++)
        for (int k = 0; k < 4; k++) out[i * 4 + k] = (float)ctx->transform.clip_plane[i][k];
    return 4 * SGL_MAX_CLIP_PLANES;
}

static int point(const sgl_context *ctx, float *out)
{
    const sgl_raster_state *r = &ctx->raster;
    out[0] = r->point_size;
    out[1] = r->point_size_min;
    out[2] = r->point_size_max;
    out[3] = r->point_fade_threshold;
    out[4] = r->point_atten[0];
    out[5] = r->point_atten[1];
    out[6] = r->point_atten[2];
    return 7;
}

static int put4(float *out, const float v[4])
{
    memcpy(out, v, 4 * sizeof(float));
    return 4;
}

/* gl_MaterialParameters: emission, ambient, diffuse, specular, shininess. */
static int material(const sgl_material *m, float *out)
{
    int n = put4(out, m->emission);
    n += put4(out + n, m->ambient);
    n += put4(out + n, m->diffuse);
    n += put4(out + n, m->specular);
    out[n++] = m->shininess;
    return n;
}
static int front_material(const sgl_context *ctx, float *out) { return material(&ctx->lighting.material[0], out); }
static int back_material(const sgl_context *ctx, float *out) { return material(&ctx->lighting.material[1], out); }

static void normalize3(float v[3])
{
    float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0f)
        for (int k = 0; k < 3; k++) v[k] /= len;
}

/* gl_LightSourceParameters (§7.5): the light's parameters in eye
 * coordinates, and the derived halfVector (the half vector of a
 * directional light for a viewer at infinity, spec 2.14.1's h with
 * P_e = (0, 0, 1): normalize(normalize(VP) + (0, 0, 1)), w 1) and
 * spotCosCutoff = cos(spotCutoff). */
static int light_sources(const sgl_context *ctx, float *out)
{
    int n = 0;
    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        const sgl_light *l = &ctx->lighting.light[i];
        n += put4(out + n, l->ambient);
        n += put4(out + n, l->diffuse);
        n += put4(out + n, l->specular);
        n += put4(out + n, l->position);
        float h[3] = {l->position[0], l->position[1], l->position[2]};
        normalize3(h);
        h[2] += 1.0f;
        normalize3(h);
        out[n++] = h[0];
        out[n++] = h[1];
        out[n++] = h[2];
        out[n++] = 1.0f;
        for (int k = 0; k < 3; k++) out[n++] = l->spot_direction[k];
        out[n++] = l->spot_exponent;
        out[n++] = l->spot_cutoff;
        out[n++] = cosf(l->spot_cutoff * (float)(M_PI / 180.0));
        out[n++] = l->constant_attenuation;
        out[n++] = l->linear_attenuation;
        out[n++] = l->quadratic_attenuation;
    }
    return n;
}

static int light_model(const sgl_context *ctx, float *out) { return put4(out, ctx->lighting.model_ambient); }

/* gl_LightModelProducts.sceneColor: e_cm + a_cm * a_cs (§7.5); its alpha
 * the material's diffuse alpha, the alpha fixed-function lighting gives
 * (spec 2.14.1). */
static int scene_color(const sgl_context *ctx, int face, float *out)
{
    const sgl_material *m = &ctx->lighting.material[face];
    for (int k = 0; k < 3; k++) out[k] = m->emission[k] + m->ambient[k] * ctx->lighting.model_ambient[k];
    out[3] = m->diffuse[3];
    return 4;
}
static int front_scene(const sgl_context *ctx, float *out) { return scene_color(ctx, 0, out); }
static int back_scene(const sgl_context *ctx, float *out) { return scene_color(ctx, 1, out); }

/* gl_LightProducts: material times light, per component (§7.5). */
static int light_products(const sgl_context *ctx, int face, float *out)
{
    const sgl_material *m = &ctx->lighting.material[face];
    int n = 0;
    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        const sgl_light *l = &ctx->lighting.light[i];
        for (int k = 0; k < 4; k++) out[n++] = m->ambient[k] * l->ambient[k];
        for (int k = 0; k < 4; k++) out[n++] = m->diffuse[k] * l->diffuse[k];
        for (int k = 0; k < 4; k++) out[n++] = m->specular[k] * l->specular[k];
    }
    return n;
}
static int front_products(const sgl_context *ctx, float *out) { return light_products(ctx, 0, out); }
static int back_products(const sgl_context *ctx, float *out) { return light_products(ctx, 1, out); }

static int env_colors(const sgl_context *ctx, float *out)
{
    int n = 0;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) n += put4(out + n, ctx->tex->unit[u].env_color);
    return n;
}

/* gl_EyePlane{S,T,R,Q} and gl_ObjectPlane{S,T,R,Q}: coordinate `coord`'s
 * plane of every unit (the eye planes as transformed when given, 2.11.4). */
static int planes(const sgl_context *ctx, int coord, bool eye, float *out)
{
    int n = 0;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        const sgl_texgen *g = &ctx->tex->unit[u].gen[coord];
        n += put4(out + n, eye ? g->eye_plane : g->object_plane);
    }
    return n;
}
#define PLANE_WRITERS(c, i)                                                                         \
    static int eye_##c(const sgl_context *ctx, float *out) { return planes(ctx, i, true, out); }    \
    static int object_##c(const sgl_context *ctx, float *out) { return planes(ctx, i, false, out); }
PLANE_WRITERS(s, 0)
PLANE_WRITERS(t, 1)
PLANE_WRITERS(r, 2)
PLANE_WRITERS(q, 3)

/* gl_FogParameters: color, density, start, end, scale = 1 / (end - start). */
static int fog(const sgl_context *ctx, float *out)
{
    const sgl_fog_state *f = &ctx->fog;
    int n = put4(out, f->color);
    out[n++] = f->density;
    out[n++] = f->start;
    out[n++] = f->end;
    out[n++] = 1.0f / (f->end - f->start);
    return n;
}

static const struct {
    const char *name;
    state_writer write;
} writers[] = {
    {"gl_ModelViewMatrix", mv_plain},
    {"gl_ProjectionMatrix", p_plain},
    {"gl_ModelViewProjectionMatrix", mvp_plain},
    {"gl_TextureMatrix", tex_plain},
    {"gl_NormalMatrix", normal_matrix},
    {"gl_ModelViewMatrixInverse", mv_inverse},
    {"gl_ProjectionMatrixInverse", p_inverse},
    {"gl_ModelViewProjectionMatrixInverse", mvp_inverse},
    {"gl_TextureMatrixInverse", tex_inverse},
    {"gl_ModelViewMatrixTranspose", mv_transpose},
    {"gl_ProjectionMatrixTranspose", p_transpose},
    {"gl_ModelViewProjectionMatrixTranspose", mvp_transpose},
    {"gl_TextureMatrixTranspose", tex_transpose},
    {"gl_ModelViewMatrixInverseTranspose", mv_inverse_transpose},
    {"gl_ProjectionMatrixInverseTranspose", p_inverse_transpose},
    {"gl_ModelViewProjectionMatrixInverseTranspose", mvp_inverse_transpose},
    {"gl_TextureMatrixInverseTranspose", tex_inverse_transpose},
    {"gl_NormalScale", normal_scale},
    {"gl_DepthRange", depth_range},
    {"gl_ClipPlane", clip_planes},
    {"gl_Point", point},
    {"gl_FrontMaterial", front_material},
    {"gl_BackMaterial", back_material},
    {"gl_LightSource", light_sources},
    {"gl_LightModel", light_model},
    {"gl_FrontLightModelProduct", front_scene},
    {"gl_BackLightModelProduct", back_scene},
    {"gl_FrontLightProduct", front_products},
    {"gl_BackLightProduct", back_products},
    {"gl_TextureEnvColor", env_colors},
    {"gl_EyePlaneS", eye_s},
    {"gl_EyePlaneT", eye_t},
    {"gl_EyePlaneR", eye_r},
    {"gl_EyePlaneQ", eye_q},
    {"gl_ObjectPlaneS", object_s},
    {"gl_ObjectPlaneT", object_t},
    {"gl_ObjectPlaneR", object_r},
    {"gl_ObjectPlaneQ", object_q},
    {"gl_Fog", fog},
};

static state_writer find_writer(const char *name)
{
    for (size_t i = 0; i < SGL_ARRAY_SIZE(writers); i++)
        if (strcmp(writers[i].name, name) == 0) return writers[i].write;
    return NULL;
}

void sgl_shader_state_write(const sgl_context *ctx, sgl_glsl_program *p)
{
    bool changed = false;
    for (int i = 0; i < p->state_count; i++) {
        const sgl_glsl_state_uniform *s = &p->state[i];
        state_writer w = find_writer(s->name);
        if (!w || s->offset > p->block_words) continue;
        float value[STATE_MAX_FLOATS];
        uint32_t n = (uint32_t)w(ctx, value);
        if (n > s->words) n = s->words;
        if (n > p->block_words - s->offset) n = p->block_words - s->offset;
        uint32_t *dst = p->block + s->offset;
        if (memcmp(dst, value, n * sizeof(uint32_t)) != 0) {
            memcpy(dst, value, n * sizeof(uint32_t));
            changed = true;
        }
    }
    if (changed) p->block_generation++;
}
