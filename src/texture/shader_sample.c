/* The IR's texture callback (texture/shader_sample.h): a program's sampler
 * to its unit's texture object, and each lane's lookup through
 * fixed-function texturing's sampler (sgl_texture_sample), so filtering,
 * wrapping, levels of detail and depth comparison are the same code. */
#include "texture/shader_sample.h"
#include "texture/texture.h"

/* The texture target a sampler type reads (GLSL 1.20 §4.1.7, and
 * ARB_texture_rectangle's sampler2DRect[Shadow]). */
static int sampler_target(sgl_glsl_sampler_dim dim)
{
    switch (dim) {
    case SGL_GLSL_SAMPLER_1D:
    case SGL_GLSL_SAMPLER_1D_SHADOW: return SGL_TEX_1D;
    case SGL_GLSL_SAMPLER_2D:
    case SGL_GLSL_SAMPLER_2D_SHADOW: return SGL_TEX_2D;
    case SGL_GLSL_SAMPLER_3D: return SGL_TEX_3D;
    case SGL_GLSL_SAMPLER_CUBE: return SGL_TEX_CUBE;
    case SGL_GLSL_SAMPLER_2D_RECT:
    case SGL_GLSL_SAMPLER_2D_RECT_SHADOW: return SGL_TEX_RECT;
    default: return -1;
    }
}

/* The texture object sampler `index` reads, or NULL when the lookup
 * returns (0, 0, 0, 1): an out-of-range unit, no target for the sampler
 * type, or an incomplete texture (§3.8.10). *unit_bias: the unit's LOD
 * bias (GL_TEXTURE_LOD_BIAS of GL_TEXTURE_FILTER_CONTROL). */
const struct sgl_tex_object *sgl_shader_sampler_object(const sgl_shader_sampling *s, uint32_t index, float *unit_bias)
{
    const sgl_glsl_program *p = s->program;
    if (!p || index >= (uint32_t)p->sampler_count || !s->ctx->tex) return NULL;
    const sgl_glsl_sampler *smp = &p->samplers[index];
    if (smp->unit_word >= p->block_words) return NULL;
    const int32_t unit = (int32_t)p->block[smp->unit_word];
    const int target = sampler_target(smp->dim);
    if (unit < 0 || unit >= SGL_MAX_TEX_UNITS || target < 0) return NULL;
    sgl_tex_object *o = s->ctx->tex->unit[unit].bound[target];
    if (!o || !sgl_tex_complete(o)) return NULL;
    *unit_bias = s->ctx->tex->unit[unit].lod_bias;
    return o;
}

void sgl_shader_sample(void *user, const sgl_ir_tex_request *rq, float *const out[4])
{
    const sgl_shader_sampling *s = user;
    float unit_bias = 0.0f;
    const sgl_tex_object *o = sgl_shader_sampler_object(s, rq->sampler, &unit_bias);
    sgl_shader_sample_object(o, unit_bias, rq, out);
}

void sgl_shader_sample_object(const struct sgl_tex_object *o, float unit_bias, const sgl_ir_tex_request *rq,
                              float *const out[4])
{
    /* §3.8.8: the object's and the unit's biases, then the shader's. */
    const float fixed_bias = o ? o->lod_bias + unit_bias : 0.0f;
    const bool derivatives = rq->lod_kind != SGL_IR_LOD_EXPLICIT && rq->ddx[0] != NULL;
    for (int lane = 0; lane < rq->lanes; lane++) {
        if (!((rq->mask >> lane) & 1)) continue;
        if (!o) {
            out[0][lane] = out[1][lane] = out[2][lane] = 0.0f;
            out[3][lane] = 1.0f;
            continue;
        }
        float str[3], d[8] = {0};
        for (int c = 0; c < 3; c++) str[c] = rq->coord[c] ? rq->coord[c][lane] : 0.0f;
        float bias = fixed_bias + (rq->lod ? rq->lod[lane] : 0.0f);
        if (derivatives) {
            /* One level of detail per quad (§3.8.8's rho from the quad's
             * differences, GLSL 1.20 §8.8). */
            const int quad = lane / 4;
            for (int c = 0; c < 3; c++) {
                d[c] = rq->ddx[c] ? rq->ddx[c][quad] : 0.0f;
                d[4 + c] = rq->ddy[c] ? rq->ddy[c][quad] : 0.0f;
            }
        }
        float texel[4];
        sgl_texture_sample(o, str, derivatives ? d : NULL, bias, texel);
        for (int c = 0; c < 4; c++) out[c][lane] = texel[c];
    }
}
