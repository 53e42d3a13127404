/* The built-in declarations of GLSL 1.10/1.20 (§7 variables and constants,
 * §8 functions) as GLSL source text, which the front end parses into the
 * outermost scope before each shader (parse_unit.c). Declaring them in the
 * language itself keeps one parser and one set of type rules for both. */
#ifndef SGL_GLSL_BUILTIN_TEXT_H
#define SGL_GLSL_BUILTIN_TEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "common.h"

/* The implementation-dependent constants of §7.4. */
typedef struct sgl_glsl_limits {
    int max_lights, max_clip_planes, max_texture_units, max_texture_coords;
    int max_vertex_attribs, max_vertex_uniform_components, max_varying_floats;
    int max_vertex_texture_image_units, max_combined_texture_image_units, max_texture_image_units;
    int max_fragment_uniform_components, max_draw_buffers;
} sgl_glsl_limits;

/* softgl's values (src/api/impl_limits.h, state/context.h). */
SGL_HIDDEN sgl_glsl_limits sgl_glsl_default_limits(void);

typedef struct sgl_glsl_strbuf {
    char *s;
    size_t len, cap;
    int failed;
} sgl_glsl_strbuf;

SGL_HIDDEN void sgl_glsl_strbuf_printf(sgl_glsl_strbuf *b, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* Appends template t expanded over the generic types it names:
 *   $G  float vec2 vec3 vec4 (genType, §8)
 *   $V $I $B  vecN ivecN bvecN for N = 2..4, together
 *   $M  the matrices of the version; $T its transpose, $C its column and $R
 *       its row vector type
 * one line per expansion. */
SGL_HIDDEN void sgl_glsl_strbuf_template(sgl_glsl_strbuf *b, const char *t, int version);

/* §8 functions of version and stage (1 fragment), appended to b. */
SGL_HIDDEN void sgl_glsl_builtin_functions(sgl_glsl_strbuf *b, int version, int stage);
/* §7 variables and constants. */
SGL_HIDDEN void sgl_glsl_builtin_variables(sgl_glsl_strbuf *b, int version, int stage, const sgl_glsl_limits *l);

/* GLSL ES 1.00 (version 100, builtin_es.c): its §7 variables and
 * constants, appended to b; whether a 1.10 function declaration of
 * builtin_funcs.c is an ES 1.00 one too (§8). */
SGL_HIDDEN void sgl_glsl_builtin_es_variables(sgl_glsl_strbuf *b, int stage, const sgl_glsl_limits *l);
SGL_HIDDEN bool sgl_glsl_builtin_es_has_function(const char *declaration);

#endif
