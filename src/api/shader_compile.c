/* The compiler and linker behind glCompileShader, glLinkProgram and
 * glValidateProgram (GL 2.1 spec 2.15.1, 2.15.2, 2.15.4): runs softgl's
 * GLSL front end (glsl/glsl.h) on a shader object's source and keeps the
 * typed tree for the linker, and the linker (glsl/program.h) on a
 * program's shaders. The linked program is reference counted: the program
 * object holds one reference, each context running it another, so a
 * relink or a deletion never pulls an executable from under a context
 * (spec 2.15.2: a failed relink keeps the old executable in use). */
#include "api/shader_object.h"
#include "glsl/program.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sgl_shader_compiled_free(void *compiled) { sgl_glsl_shader_free(compiled); }

void sgl_program_linked_free(sgl_glsl_program *linked) { sgl_glsl_program_unref(linked); }

void sgl_shader_compile(sgl_shader_object *shader, bool es)
{
    sgl_shader_compiled_free(shader->compiled);
    shader->compiled = NULL;
    free(shader->info_log);
    shader->info_log = NULL;
    shader->compile_status = false;

    sgl_glsl_log log = {0};
    const char *src = shader->source ? shader->source : "";
    sgl_glsl_stage stage = shader->type == GL_VERTEX_SHADER ? SGL_GLSL_STAGE_VERTEX : SGL_GLSL_STAGE_FRAGMENT;
    sgl_glsl_compile_options options = {.es = es};
    sgl_glsl_shader *compiled = sgl_glsl_compile(stage, &src, NULL, 1, &options, &log);
    if (compiled && compiled->compiled) {
        shader->compile_status = true;
        shader->compiled = compiled;
    } else {
        sgl_glsl_shader_free(compiled);
        if (!compiled && log.errors == 0) sgl_glsl_log_plain(&log, "out of memory compiling the shader");
    }
    shader->info_log = strdup(sgl_glsl_log_text(&log));
    sgl_glsl_log_free(&log);
}

void sgl_program_link(sgl_program_object *program, bool es)
{
    sgl_program_linked_free(program->linked);
    program->linked = NULL;
    free(program->info_log);
    program->info_log = NULL;
    program->link_status = false;

    sgl_glsl_log log = {0};
    const sgl_glsl_shader **shaders = malloc((size_t)(program->shader_count + 1) * sizeof *shaders);
    sgl_glsl_attrib_binding *bindings = malloc((size_t)(program->binding_count + 1) * sizeof *bindings);
    if (!shaders || !bindings) {
        sgl_glsl_log_plain(&log, "out of memory linking the program");
        goto out;
    }
    /* Spec 2.15.2: linking fails when an attached shader did not compile. */
    for (int i = 0; i < program->shader_count; i++) {
        sgl_shader_object *s = program->shaders[i];
        if (!s->compile_status || !s->compiled)
            sgl_glsl_log_plain(&log, "shader %u is not compiled", s->name);
        shaders[i] = s->compiled;
    }
    /* OpenGL ES 2.0 §2.10.3: linking fails unless the program has both a
     * vertex and a fragment shader (there is no fixed function). */
    bool stage_present[2] = {false, false};
    for (int i = 0; i < program->shader_count; i++)
        stage_present[program->shaders[i]->type == GL_FRAGMENT_SHADER] = true;
    if (es && !(stage_present[0] && stage_present[1]))
        sgl_glsl_log_plain(&log, "an OpenGL ES program needs both a vertex and a fragment shader");
    for (int i = 0; i < program->binding_count; i++) {
        bindings[i].name = program->bindings[i].name;
        bindings[i].index = program->bindings[i].index;
    }
    if (log.errors == 0)
        program->linked = sgl_glsl_link(shaders, program->shader_count, bindings, program->binding_count, &log);
    program->link_status = program->linked != NULL;
out:
    free(shaders);
    free(bindings);
    program->info_log = strdup(sgl_glsl_log_text(&log));
    sgl_glsl_log_free(&log);
}

/* GL 2.0 §2.15.4 "Validation": samplers of different types may not use
 * one texture image unit. */
static bool samplers_conflict(const sgl_glsl_program *x, char *why, size_t n)
{
    for (int i = 0; i < x->sampler_count; i++) {
        for (int k = 0; k < i; k++) {
            uint32_t ui = x->block[x->samplers[i].unit_word], uk = x->block[x->samplers[k].unit_word];
            if (ui == uk && x->samplers[i].dim != x->samplers[k].dim) {
                snprintf(why, n, "error: samplers of different types use texture unit %u\n", ui);
                return true;
            }
        }
    }
    return false;
}

bool sgl_program_check_draw(sgl_context *ctx)
{
    char why[128];
    if (!ctx->program.executable || !samplers_conflict(ctx->program.executable, why, sizeof why)) return true;
    sgl_error_why(ctx, GL_INVALID_OPERATION, "samplers of different types use one texture unit (spec 2.15.4)");
    return false;
}

void sgl_program_validate(sgl_context *ctx, sgl_program_object *program)
{
    (void)ctx;
    char why[128];
    program->validate_status = false;
    /* Spec 2.15.2 / 6.1.14: a program that did not link cannot execute. */
    if (!program->link_status || !program->linked)
        snprintf(why, sizeof why, "error: the program is not linked\n");
    else if (!samplers_conflict(program->linked, why, sizeof why))
        program->validate_status = true;
    if (!program->validate_status) {
        free(program->info_log);
        program->info_log = strdup(why);
    }
}
