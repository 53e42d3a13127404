/* Texture coordinate generation (GL 2.1 spec 2.11.4), applied per vertex
 * before the texture matrix. */
#include <math.h>

#include "texture/texture.h"

bool sgl_texgen_enabled(const sgl_context *ctx, int unit)
{
    const bool *g = ctx->tex->unit[unit].gen_enabled;
    return g[0] || g[1] || g[2] || g[3];
}

bool sgl_texgen_needs_normal(const sgl_context *ctx, int unit)
{
    const sgl_tex_unit *u = &ctx->tex->unit[unit];
    for (int c = 0; c < 4; c++) {
        if (!u->gen_enabled[c]) continue;
        GLenum m = u->gen[c].mode;
        if (m == GL_SPHERE_MAP || m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) return true;
    }
    return false;
}

bool sgl_texgen_needs_eye(const sgl_context *ctx)
{
    if (!ctx->tex) return false;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++)
        if (sgl_texgen_enabled(ctx, u)) return true;
    return false;
}

bool *sgl_texture_enable_flag(sgl_context *ctx, GLenum cap)
{
    sgl_tex_unit *u = &ctx->tex->unit[ctx->active_texture];
    switch (cap) {
    case GL_TEXTURE_GEN_S: return &u->gen_enabled[0];
    case GL_TEXTURE_GEN_T: return &u->gen_enabled[1];
    case GL_TEXTURE_GEN_R: return &u->gen_enabled[2];
    case GL_TEXTURE_GEN_Q: return &u->gen_enabled[3];
    default: return NULL;
    }
}

static float dot4(const float a[4], const float b[4]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

void sgl_texgen_vertex(const sgl_context *ctx, int unit, const float obj[4], const float eye[4],
                       const float eye_normal[3], float tc[4])
{
    const sgl_tex_unit *u = &ctx->tex->unit[unit];
    /* Sphere and reflection maps share r = u - 2 n (n . u), with u the unit
     * vector from the origin to the vertex in eye coordinates (2.11.4,
     * equations 2.8-2.9); computed once if any coordinate uses it. */
    float r[3] = {0, 0, 0}, m = 0.0f;
    bool have_r = false;
    for (int c = 0; c < 4; c++) {
        if (!u->gen_enabled[c]) continue;
        const sgl_texgen *g = &u->gen[c];
        switch (g->mode) {
        case GL_OBJECT_LINEAR: tc[c] = dot4(g->object_plane, obj); break;
        case GL_EYE_LINEAR: tc[c] = dot4(g->eye_plane, eye); break;
        case GL_SPHERE_MAP:
        case GL_REFLECTION_MAP:
            if (!have_r) {
                float ux = eye[0], uy = eye[1], uz = eye[2];
                float len = sqrtf(ux * ux + uy * uy + uz * uz);
                if (len > 0.0f) {
                    ux /= len;
                    uy /= len;
                    uz /= len;
                }
                float nu = eye_normal[0] * ux + eye_normal[1] * uy + eye_normal[2] * uz;
                r[0] = ux - 2.0f * eye_normal[0] * nu;
                r[1] = uy - 2.0f * eye_normal[1] * nu;
                r[2] = uz - 2.0f * eye_normal[2] * nu;
                m = 2.0f * sqrtf(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0f) * (r[2] + 1.0f));
                have_r = true;
            }
            if (g->mode == GL_REFLECTION_MAP) tc[c] = c < 3 ? r[c] : tc[c];
            else if (c < 2) tc[c] = m != 0.0f ? r[c] / m + 0.5f : 0.5f;
            break;
        case GL_NORMAL_MAP:
            if (c < 3) tc[c] = eye_normal[c];
            break;
        default: break;
        }
    }
}
