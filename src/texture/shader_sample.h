/* Texture lookups of GLSL shaders (GLSL 1.20 §8.7, GL 2.1 §3.8 and
 * §3.11.2 "Texture Access"): the IR's sampler callback (glsl/ir.h,
 * sgl_ir_sample_fn) for both stages. A sampler index of the program maps
 * to the texture unit its uniform names (sgl_glsl_program.samplers, the
 * unit in the uniform block); the unit's texture object of the sampler's
 * target is sampled with that object's filters and wrap modes, whether or
 * not fixed function enables the target. Fragment stage: one level of
 * detail per 2x2 quad from the request's derivatives (§3.8.8), plus the
 * bias; vertex stage: level 0 plus the bias or the explicit level. An
 * incomplete texture, or a sampler whose dimensionality differs from the
 * object's target, returns (0, 0, 0, 1) (§3.8.10, §2.15.4). Shadow
 * samplers compare as the object's GL_TEXTURE_COMPARE_MODE/FUNC say. */
#ifndef SGL_TEXTURE_SHADER_SAMPLE_H
#define SGL_TEXTURE_SHADER_SAMPLE_H

#include "glsl/program.h"
#include "state/context.h"

typedef struct sgl_shader_sampling {
    const sgl_context *ctx;
    const sgl_glsl_program *program;
    sgl_glsl_stage stage;
} sgl_shader_sampling;

/* user: an sgl_shader_sampling. */
SGL_HIDDEN void sgl_shader_sample(void *user, const sgl_ir_tex_request *rq, float *const out[4]);
/* Its two halves, for a caller that resolves the samplers once and
 * samples later (raster/bin_shade.c, from the tile workers): the complete
 * texture object sampler `index` reads now, and its unit's LOD bias (NULL:
 * lookups return (0, 0, 0, 1)); and the lookups of rq from such an object,
 * which only read it. */
SGL_HIDDEN const struct sgl_tex_object *sgl_shader_sampler_object(const sgl_shader_sampling *s, uint32_t index,
                                                                  float *unit_bias);
SGL_HIDDEN void sgl_shader_sample_object(const struct sgl_tex_object *o, float unit_bias, const sgl_ir_tex_request *rq,
                                         float *const out[4]);

#endif
