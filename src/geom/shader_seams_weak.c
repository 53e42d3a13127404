/* TEMPORARY, until the branches that own these functions are merged:
 * weak stand-ins so that the vertex stage links on its own. The linker's
 * sgl_glsl_program_ref/unref (glsl/link.c, branch glsl-link) and the
 * texture callback sgl_shader_sample (texture/shader_sample.c, branch
 * shader-fragment) replace them as soon as they are in; delete this file
 * then. The stand-ins only count references (the tests own their
 * programs) and sample (0, 0, 0, 1), an incomplete texture's value. */
#include "glsl/program.h"
#include "texture/shader_sample.h"

__attribute__((weak)) sgl_glsl_program *sgl_glsl_program_ref(sgl_glsl_program *p)
{
    if (p) p->refcount++;
    return p;
}

__attribute__((weak)) void sgl_glsl_program_unref(sgl_glsl_program *p)
{
    if (p) p->refcount--;
}

__attribute__((weak)) void sgl_shader_sample(void *user, const sgl_ir_tex_request *rq, float *const out[4])
{
    (void)user;
    for (int k = 0; k < rq->lanes; k++) {
        out[0][k] = out[1][k] = out[2][k] = 0.0f;
        out[3][k] = 1.0f;
    }
}
