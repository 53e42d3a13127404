/* glLight*, glLightModel*, glMaterial*, glColorMaterial and the light and
 * material queries (GL 2.1 spec 2.14.2, 2.14.3, 6.1.8; state tables 6.11,
 * 6.12). The equation itself is in geom/light.c.
 *
 * Every command validates all of its arguments before touching state, so an
 * erroneous call changes nothing (spec 2.5). */
#include <math.h>
#include "api/dlist_wrap.h"

#include "geom/light.h"
#include "state/context.h"

/* Integer colour component -> float, table 2.9 of the GL 2.1 spec:
 * (2c + 1) / (2^32 - 1), so the most positive int maps to 1.0 and the most
 * negative to -1.0 (used for colour parameters of the i/iv forms, 2.14.2). */
static float int_to_color(GLint c)
{
    return (float)((2.0 * (double)c + 1.0) / 4294967295.0);
}

/* Inverse mapping for integer queries of colours (spec 6.1.2): the float is
 * mapped linearly so that 1.0 -> the most positive int, -1.0 -> the most
 * negative, rounded to nearest. */
static GLint color_to_int(float f)
{
    double v = floor(((4294967295.0 * (double)f) - 1.0) / 2.0 + 0.5);
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return (GLint)-2147483647 - 1;
    return (GLint)v;
}

/* Other state queried as an integer is rounded to the nearest integer
 * (spec 6.1.2). */
static GLint float_to_int(float f)
{
    double v = floor((double)f + 0.5);
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return (GLint)-2147483647 - 1;
    return (GLint)v;
}

static bool is_color_pname(GLenum pname)
{
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
           pname == GL_AMBIENT_AND_DIFFUSE;
}

static const sgl_mat4 *modelview_top(const sgl_context *ctx)
{
    return &ctx->transform.modelview.m[ctx->transform.modelview.depth];
}

/* ---------------------------------------------------------------- glLight */

/* Number of values of a light parameter, 0 for an unknown pname. */
static int light_pname_size(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
    }
}

static void light_param(sgl_context *ctx, GLenum light, GLenum pname, const float *v)
{
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + SGL_MAX_LIGHTS) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "light is not GL_LIGHTi for a light softgl has");
        return;
    }
    /* glLight{if} are meant for the single-valued parameters (2.14.2); like
     * Mesa, the reference, a vector parameter given through them is taken as
     * (param, 0, 0, 0) instead of raising an error (docs/LIGHTING.md). */
    if (light_pname_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a light parameter");
        return;
    }
    sgl_light *l = &ctx->lighting.light[light - GL_LIGHT0];
    switch (pname) {
    case GL_AMBIENT:
        for (int k = 0; k < 4; k++) l->ambient[k] = v[k];
        break;
    case GL_DIFFUSE:
        for (int k = 0; k < 4; k++) l->diffuse[k] = v[k];
        break;
    case GL_SPECULAR:
        for (int k = 0; k < 4; k++) l->specular[k] = v[k];
        break;
    case GL_POSITION:
        /* Transformed by the model-view matrix in force now (2.14.2). */
        sgl_mat4_transform(l->position, modelview_top(ctx), v);
        break;
    case GL_SPOT_DIRECTION: {
        /* Transformed by the upper 3x3 of the model-view matrix. */
        const float *m = modelview_top(ctx)->m;
        float d[3] = {v[0], v[1], v[2]};
        for (int r = 0; r < 3; r++) l->spot_direction[r] = m[r] * d[0] + m[4 + r] * d[1] + m[8 + r] * d[2];
        break;
    }
    case GL_SPOT_EXPONENT:
        if (!(v[0] >= 0.0f && v[0] <= 128.0f)) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the spot exponent is not in [0, 128]");
            return;
        }
        l->spot_exponent = v[0];
        break;
    case GL_SPOT_CUTOFF:
        if (!((v[0] >= 0.0f && v[0] <= 90.0f) || v[0] == 180.0f)) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "the spot cutoff is not in [0, 90] or 180");
            return;
        }
        l->spot_cutoff = v[0];
        break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
        if (!(v[0] >= 0.0f)) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "an attenuation factor is negative");
            return;
        }
        if (pname == GL_CONSTANT_ATTENUATION) l->constant_attenuation = v[0];
        else if (pname == GL_LINEAR_ATTENUATION) l->linear_attenuation = v[0];
        else l->quadratic_attenuation = v[0];
        break;
    default: break;
    }
    sgl_light_derive(l);
}

/* Integer parameters (iv zero-padded to 4): colours through table 2.9, the
 * rest converted directly (2.14.2). */
static void light_param_i(sgl_context *ctx, GLenum light, GLenum pname, const GLint *iv)
{
    float v[4] = {0, 0, 0, 0};
    int size = light_pname_size(pname);
    for (int k = 0; k < size; k++) v[k] = is_color_pname(pname) ? int_to_color(iv[k]) : (float)iv[k];
    light_param(ctx, light, pname, v);
}

SGL_API(glLightf)(GLenum light, GLenum pname, GLfloat param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float v[4] = {param, 0, 0, 0};
    light_param(ctx, light, pname, v);
}

SGL_API(glLighti)(GLenum light, GLenum pname, GLint param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLint v[4] = {param, 0, 0, 0};
    light_param_i(ctx, light, pname, v);
}

SGL_API(glLightfv)(GLenum light, GLenum pname, const GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    float v[4] = {0, 0, 0, 0};
    int size = light_pname_size(pname);
    for (int k = 0; k < size; k++) v[k] = params[k];
    light_param(ctx, light, pname, v);
}

SGL_API(glLightiv)(GLenum light, GLenum pname, const GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    GLint v[4] = {0, 0, 0, 0};
    int size = light_pname_size(pname);
    for (int k = 0; k < size; k++) v[k] = params[k];
    light_param_i(ctx, light, pname, v);
}

/* ----------------------------------------------------------- glLightModel */

static void light_model(sgl_context *ctx, GLenum pname, const float *v)
{
    sgl_lighting_state *L = &ctx->lighting;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        /* scalar form: (param, 0, 0, 0), as Mesa does */
        for (int k = 0; k < 4; k++) L->model_ambient[k] = v[k];
        return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: L->local_viewer = v[0] != 0.0f; return;
    case GL_LIGHT_MODEL_TWO_SIDE: L->two_side = v[0] != 0.0f; return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
        GLenum e = (GLenum)v[0];
        if ((float)e != v[0] || (e != GL_SINGLE_COLOR && e != GL_SEPARATE_SPECULAR_COLOR)) break;
        L->color_control = e;
        return;
    }
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "pname or its value is not accepted");
}

SGL_API(glLightModelf)(GLenum pname, GLfloat param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float v[4] = {param, 0, 0, 0};
    light_model(ctx, pname, v);
}

SGL_API(glLightModeli)(GLenum pname, GLint param)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    float v[4] = {(float)param, 0, 0, 0};
    light_model(ctx, pname, v);
}

SGL_API(glLightModelfv)(GLenum pname, const GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    float v[4] = {params[0], 0, 0, 0};
    if (pname == GL_LIGHT_MODEL_AMBIENT)
        for (int k = 1; k < 4; k++) v[k] = params[k];
    light_model(ctx, pname, v);
}

SGL_API(glLightModeliv)(GLenum pname, const GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params) return;
    float v[4] = {(float)params[0], 0, 0, 0};
    if (pname == GL_LIGHT_MODEL_AMBIENT)
        for (int k = 0; k < 4; k++) v[k] = int_to_color(params[k]);
    light_model(ctx, pname, v);
}

/* ------------------------------------------------------------- glMaterial */

static int material_pname_size(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_COLOR_INDEXES: return 3;
    case GL_SHININESS: return 1;
    default: return 0;
    }
}

static void material(sgl_context *ctx, GLenum face, GLenum pname, const float *v)
{
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
        return;
    }
    /* A vector parameter through glMaterial{if} is taken as
     * (param, 0, 0, 0): Mesa raises no error there either. */
    if (material_pname_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a material parameter");
        return;
    }
    if (pname == GL_SHININESS && !(v[0] >= 0.0f && v[0] <= 128.0f)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "the shininess is not in [0, 128]");
        return;
    }
    const sgl_lighting_state *L = &ctx->lighting;
    for (int f = 0; f < 2; f++) {
        if (face == (f == 0 ? GL_BACK : GL_FRONT)) continue;
        sgl_material *m = &ctx->lighting.material[f];
        /* The properties that track the current colour (2.14.3) keep
         * following it: a glMaterial of them is ignored, as Mesa does, so
         * they still hold the colour when tracking is disabled. */
        GLenum tracked = 0;
        if (L->color_material &&
            (L->color_material_face == GL_FRONT_AND_BACK || L->color_material_face == (f == 0 ? GL_FRONT : GL_BACK)))
            tracked = L->color_material_mode;
        bool keep_ambient = tracked == GL_AMBIENT || tracked == GL_AMBIENT_AND_DIFFUSE;
        bool keep_diffuse = tracked == GL_DIFFUSE || tracked == GL_AMBIENT_AND_DIFFUSE;
        switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_AMBIENT_AND_DIFFUSE:
            for (int k = 0; k < 4; k++) {
                if (pname != GL_DIFFUSE && !keep_ambient) m->ambient[k] = v[k];
                if (pname != GL_AMBIENT && !keep_diffuse) m->diffuse[k] = v[k];
            }
            break;
        case GL_SPECULAR:
            if (tracked == GL_SPECULAR) break;
            for (int k = 0; k < 4; k++) m->specular[k] = v[k];
            break;
        case GL_EMISSION:
            if (tracked == GL_EMISSION) break;
            for (int k = 0; k < 4; k++) m->emission[k] = v[k];
            break;
        case GL_SHININESS: m->shininess = v[0]; break;
        case GL_COLOR_INDEXES:
            for (int k = 0; k < 3; k++) m->color_indexes[k] = v[k];
            break;
        default: break;
        }
    }
}

/* glMaterial is one of the commands allowed between glBegin and glEnd
 * (spec 2.6.3); it applies to the vertices that follow. */
SGL_API(glMaterialf)(GLenum face, GLenum pname, GLfloat param)
{
    SGL_GET_CONTEXT(ctx);
    float v[4] = {param, 0, 0, 0};
    material(ctx, face, pname, v);
}

SGL_API(glMateriali)(GLenum face, GLenum pname, GLint param)
{
    SGL_GET_CONTEXT(ctx);
    float v[4] = {(float)param, 0, 0, 0};
    material(ctx, face, pname, v);
}

SGL_API(glMaterialfv)(GLenum face, GLenum pname, const GLfloat *params)
{
    SGL_GET_CONTEXT(ctx);
    if (!params) return;
    float v[4] = {0, 0, 0, 0};
    int size = material_pname_size(pname);
    for (int k = 0; k < size; k++) v[k] = params[k];
    material(ctx, face, pname, v);
}

SGL_API(glMaterialiv)(GLenum face, GLenum pname, const GLint *params)
{
    SGL_GET_CONTEXT(ctx);
    if (!params) return;
    float v[4] = {0, 0, 0, 0};
    int size = material_pname_size(pname);
    for (int k = 0; k < size; k++) v[k] = is_color_pname(pname) ? int_to_color(params[k]) : (float)params[k];
    material(ctx, face, pname, v);
}

SGL_API(glColorMaterial)(GLenum face, GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
         mode != GL_AMBIENT_AND_DIFFUSE)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face or mode is not accepted");
        return;
    }
    ctx->lighting.color_material_face = face;
    ctx->lighting.color_material_mode = mode;
    /* With tracking on, the newly selected properties take the current
     * colour at once (2.14.3). */
    sgl_lighting_track_color(ctx, ctx->current.color);
}

/* ---------------------------------------------------------------- queries */

SGL_EXPORT void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + SGL_MAX_LIGHTS || light_pname_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "light or pname is not accepted");
        return;
    }
    if (!params) return;
    const sgl_light *l = &ctx->lighting.light[light - GL_LIGHT0];
    const float *src;
    float one;
    switch (pname) {
    case GL_AMBIENT: src = l->ambient; break;
    case GL_DIFFUSE: src = l->diffuse; break;
    case GL_SPECULAR: src = l->specular; break;
    case GL_POSITION: src = l->position; break;
    case GL_SPOT_DIRECTION: src = l->spot_direction; break;
    case GL_SPOT_EXPONENT: one = l->spot_exponent; src = &one; break;
    case GL_SPOT_CUTOFF: one = l->spot_cutoff; src = &one; break;
    case GL_CONSTANT_ATTENUATION: one = l->constant_attenuation; src = &one; break;
    case GL_LINEAR_ATTENUATION: one = l->linear_attenuation; src = &one; break;
    default: one = l->quadratic_attenuation; src = &one; break;
    }
    for (int k = 0; k < light_pname_size(pname); k++) params[k] = src[k];
}

SGL_EXPORT void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + SGL_MAX_LIGHTS || light_pname_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "light or pname is not accepted");
        return;
    }
    if (!params) return;
    float v[4];
    glGetLightfv(light, pname, v);
    bool color = is_color_pname(pname);
    for (int k = 0; k < light_pname_size(pname); k++) params[k] = color ? color_to_int(v[k]) : float_to_int(v[k]);
}

static int get_material_size(GLenum pname)
{
    return pname == GL_AMBIENT_AND_DIFFUSE ? 0 : material_pname_size(pname);
}

SGL_EXPORT void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Queries name exactly one face (spec 6.1.8). */
    if ((face != GL_FRONT && face != GL_BACK) || get_material_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT or GL_BACK, or pname is not a material parameter");
        return;
    }
    if (!params) return;
    const sgl_material *m = &ctx->lighting.material[face == GL_BACK];
    const float *src;
    switch (pname) {
    case GL_AMBIENT: src = m->ambient; break;
    case GL_DIFFUSE: src = m->diffuse; break;
    case GL_SPECULAR: src = m->specular; break;
    case GL_EMISSION: src = m->emission; break;
    case GL_SHININESS: src = &m->shininess; break;
    default: src = m->color_indexes; break;
    }
    for (int k = 0; k < get_material_size(pname); k++) params[k] = src[k];
}

SGL_EXPORT void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if ((face != GL_FRONT && face != GL_BACK) || get_material_size(pname) == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "face is not GL_FRONT or GL_BACK, or pname is not a material parameter");
        return;
    }
    if (!params) return;
    float v[4];
    glGetMaterialfv(face, pname, v);
    bool color = is_color_pname(pname);
    for (int k = 0; k < get_material_size(pname); k++)
        params[k] = color ? color_to_int(v[k]) : float_to_int(v[k]);
}
