/* The linker's working state (glsl/link*.c), shared by its parts:
 *   link.c           the entry point, stages, functions (main, prototypes
 *                    resolved across shader objects, recursion), lowering;
 *   link_vars.c      global variables of a stage gathered across its
 *                    shaders and checked to agree (GLSL 1.20 §4.3), the
 *                    bindings lowering asks for;
 *   link_uniforms.c  the uniform block, active uniform table, locations,
 *                    samplers and built-in state (GL 2.1 §2.15.3);
 *   link_inout.c     attribute locations and varyings (GL 2.1 §2.15.3,
 *                    GLSL 1.20 §4.3.6), fragment outputs.
 * Everything here lives for one sgl_glsl_link call; the program keeps
 * only what it copies. */
#ifndef SGL_GLSL_LINK_INTERNAL_H
#define SGL_GLSL_LINK_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "glsl/program.h"

/* One global variable of a stage: every shader of the stage that declares
 * the name contributes (its read/written flags are or'ed). */
typedef struct sgl_link_var {
    const char *name;               /* the first declaration's (a shader's arena) */
    const sgl_glsl_type *type;      /* the largest size of an implicitly sized array */
    sgl_glsl_storage storage;
    bool builtin;
    bool read, written;
    bool invariant;                 /* declared invariant (varyings) */
    int max_index;                  /* largest constant index, -1 none */
    int used_elements;              /* built-in arrays: elements used (sgl_glsl_var's), 0 unknown */
    int location;                   /* layout(location = N), -1 none */
    const sgl_glsl_const *init;     /* a uniform's initializer value */
    int uniform;                    /* UNIFORM: index in sgl_linker.uniforms */
    sgl_glsl_binding bind;
    bool bound;
} sgl_link_var;

/* One uniform of the program, shared by the stages that declare it. */
typedef struct sgl_link_uniform {
    const char *name;
    const sgl_glsl_type *type;
    bool builtin;
    bool read[2];                   /* per stage */
    int used_elements;              /* built-in arrays of structs: the elements listed, 0 all */
    const sgl_glsl_const *init;
    uint32_t offset;                /* first block word */
    int sampler_base[2];            /* first sampler index per stage, -1 */
} sgl_link_uniform;

typedef struct sgl_linker sgl_linker;

typedef struct sgl_link_stage {
    sgl_linker *linker;             /* the callbacks' user pointer is the stage */
    int index;                      /* sgl_glsl_stage */
    bool present;
    const sgl_glsl_shader **shaders;
    int count;
    const sgl_glsl_function *main_fn;
    sgl_link_var *vars;
    int var_count, var_cap;
    bool calls_ftransform;
} sgl_link_stage;

struct sgl_linker {
    sgl_link_stage stage[2];
    sgl_link_uniform *uniforms;
    int uniform_count, uniform_cap;
    sgl_glsl_program *prog;
    sgl_glsl_arena *arena;          /* the program's: types it keeps (state uniforms) */
    const sgl_glsl_attrib_binding *bindings;
    int binding_count;
    sgl_glsl_limits limits;         /* GL 2.1 table 6.37 (sgl_glsl_default_limits) */
    sgl_glsl_log *log;
    bool oom;
};

static inline const char *sgl_link_stage_name(int stage) { return stage == 0 ? "vertex" : "fragment"; }

/* link_vars.c */
SGL_HIDDEN bool sgl_link_types_match(const sgl_glsl_type *a, const sgl_glsl_type *b);
SGL_HIDDEN void sgl_link_gather_vars(sgl_linker *L, int stage);
SGL_HIDDEN sgl_link_var *sgl_link_find_var(sgl_link_stage *s, const char *name);
SGL_HIDDEN void sgl_link_add_builtin(sgl_linker *L, int stage, const char *name, const sgl_glsl_type *type,
                                     sgl_glsl_storage storage);
SGL_HIDDEN bool sgl_link_bind(void *user, const sgl_glsl_var *var, sgl_glsl_binding *out);
SGL_HIDDEN bool sgl_link_bind_name(void *user, const char *name, sgl_glsl_binding *out, const sgl_glsl_type **type);

/* link_uniforms.c */
SGL_HIDDEN void sgl_link_uniforms(sgl_linker *L);

/* link_inout.c */
SGL_HIDDEN void sgl_link_attributes(sgl_linker *L);
SGL_HIDDEN void sgl_link_varyings(sgl_linker *L);
SGL_HIDDEN void sgl_link_fragment_outputs(sgl_linker *L);

/* GL_FLOAT_VEC3, GL_SAMPLER_2D ... of a basic or sampler type. */
SGL_HIDDEN GLenum sgl_link_gl_type(const sgl_glsl_type *t);

#endif
