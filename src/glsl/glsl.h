/* The GLSL 1.10/1.20 compiler's front end, as glCompileShader (OpenGL 2.1
 * §2.15.1) and the linker use it: the sources of one shader in, the
 * compile status, the info log and the typed tree out.
 *
 *   sgl_glsl_log log = {0};
 *   sgl_glsl_shader *sh = sgl_glsl_compile(SGL_GLSL_STAGE_FRAGMENT, strings, lengths, count, NULL, &log);
 *   sh->compiled                    GL_COMPILE_STATUS
 *   sgl_glsl_log_text(&log)         glGetShaderInfoLog
 *   sh->unit                        the tree, for the linker and the IR
 *   sgl_glsl_shader_free(sh);
 *
 * The shader owns its tree (one arena); the log is the caller's. NULL only
 * when memory ran out before anything could be recorded. */
#ifndef SGL_GLSL_H
#define SGL_GLSL_H

#include <stdbool.h>

#include "common.h"
#include "glsl/arena.h"
#include "glsl/ast.h"
#include "glsl/builtin_text.h"
#include "glsl/glsl_stage.h"
#include "glsl/info_log.h"

typedef struct sgl_glsl_compile_options {
    /* §7.4 constants; NULL: softgl's (sgl_glsl_default_limits) */
    const sgl_glsl_limits *limits;
    /* Extensions a shader may #extension; NULL: softgl's list
     * (sgl_glsl_supported_extensions). */
    const char *const *extensions;
    int extension_count;
    /* GLSL ES 1.00 (the shaders of an OpenGL ES 2.0 context): version 100
     * and its keywords, precision qualifiers and built-ins. */
    bool es;
} sgl_glsl_compile_options;

typedef struct sgl_glsl_shader {
    sgl_glsl_stage stage;
    bool compiled;        /* GL_COMPILE_STATUS */
    int version;          /* 110 or 120 (#version, §3.3); 100: GLSL ES 1.00 */
    sgl_glsl_unit *unit;  /* the typed tree; NULL when not compiled */
    sgl_glsl_limits limits;
    sgl_glsl_arena arena;
} sgl_glsl_shader;

SGL_HIDDEN sgl_glsl_shader *sgl_glsl_compile(sgl_glsl_stage stage, const char *const *strings, const int *lengths,
                                             int count, const sgl_glsl_compile_options *options, sgl_glsl_log *log);
SGL_HIDDEN void sgl_glsl_shader_free(sgl_glsl_shader *shader);

/* The extensions softgl's shaders may name in #extension. */
SGL_HIDDEN const char *const *sgl_glsl_supported_extensions(int *count);

/* The link checks one compiled shader allows alone (GLSL 1.20 §6.1, GL 2.1
 * §2.15.2): main defined once, no recursion, every called function
 * defined, the sampler count within the limits. Errors go to log without
 * location ("error: ..."), as Mesa's link log has them. A program with
 * both stages adds the interface checks (the linker's part). */
SGL_HIDDEN bool sgl_glsl_link_check_single(const sgl_glsl_shader *shader, sgl_glsl_log *log);

#endif
