/* TEMPORARY, until the branch that owns these functions is merged: weak
 * stand-ins so that the vertex stage links on its own. The linker's
 * sgl_glsl_program_ref/unref (glsl/link.c, branch glsl-link) replace them
 * as soon as it is in; delete this file then. The stand-ins only count
 * references (the tests own their programs). (The texture callback's
 * stand-in went when shader-fragment's texture/shader_sample.c came: a weak
 * definition in the same archive can shadow the real one.) */
#include "glsl/program.h"

__attribute__((weak)) sgl_glsl_program *sgl_glsl_program_ref(sgl_glsl_program *p)
{
    if (p) p->refcount++;
    return p;
}

__attribute__((weak)) void sgl_glsl_program_unref(sgl_glsl_program *p)
{
    if (p) p->refcount--;
}
