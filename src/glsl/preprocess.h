/* The GLSL preprocessor (GLSL 1.20 §3.3; 1.10 §3.3): the sources of one
 * shader in, one expanded text out, for the lexer (front end).
 *
 * Contract with the front end:
 *  - out->text holds the expanded program. Directive lines, comments and
 *    skipped (#if'd-out) lines are blank in it, and it has exactly as many
 *    lines as the concatenated input, so output line i (1-based) came from
 *    input line i; a macro invocation spread over several lines is expanded
 *    on its first line and followed by the newlines it spanned.
 *  - out->origin[i - 1] is where output line i came from for the info log:
 *    the source-string number and line after #line (GLSL 1.20 §3.3:
 *    "#line line source-string-number").
 *  - #version (first non-blank, non-comment token of the shader, else 110),
 *    #extension and #pragma are reported in out, not left in the text; the
 *    front end checks what only it can (a #pragma debug/optimize inside a
 *    function body is an error: it knows the function bodies' lines).
 * Errors (#error, bad directives, bad #if expressions, undefined macros in
 * #if are 0 per C, unterminated #if, #version not first or unsupported,
 * #extension X : require of an unsupported X) go to log with
 * source:line(column); the function returns false when log got an error. */
#ifndef SGL_GLSL_PREPROCESS_H
#define SGL_GLSL_PREPROCESS_H

#include <stdbool.h>

#include "common.h"
#include "glsl/glsl_stage.h"
#include "glsl/info_log.h"

typedef enum sgl_glsl_ext_behavior {
    SGL_GLSL_EXT_DISABLE,
    SGL_GLSL_EXT_WARN,
    SGL_GLSL_EXT_ENABLE,
    SGL_GLSL_EXT_REQUIRE,
} sgl_glsl_ext_behavior;

typedef struct sgl_glsl_extension_directive {
    char *name;                 /* "GL_ARB_texture_rectangle" or "all" */
    sgl_glsl_ext_behavior behavior;
    int out_line;               /* output line of the directive */
} sgl_glsl_extension_directive;

typedef enum sgl_glsl_pragma_kind {
    SGL_GLSL_PRAGMA_DEBUG,            /* #pragma debug(on|off) */
    SGL_GLSL_PRAGMA_OPTIMIZE,         /* #pragma optimize(on|off) */
    SGL_GLSL_PRAGMA_INVARIANT_ALL,    /* #pragma STDGL invariant(all), 1.20 §4.6.1 */
    SGL_GLSL_PRAGMA_OTHER,            /* unknown pragmas are ignored (§3.3) */
} sgl_glsl_pragma_kind;

typedef struct sgl_glsl_pragma {
    sgl_glsl_pragma_kind kind;
    int out_line;
} sgl_glsl_pragma;

typedef struct sgl_glsl_line_origin {
    int source;  /* source-string number (0 unless #line says otherwise) */
    int line;    /* line number as #line / __LINE__ see it */
} sgl_glsl_line_origin;

typedef struct sgl_glsl_pp_options {
    sgl_glsl_stage stage;
    /* The extensions the implementation supports in shaders: each gets a
     * macro defined to 1 (§3.3) and may be enabled/required. */
    const char *const *extensions;
    int extension_count;
    int max_version; /* highest #version accepted (120 for softgl) */
    /* GLSL ES 1.00 (an OpenGL ES 2.0 context's shaders): #version 100
     * only, also the default, and GL_ES defined to 1 (GLSL ES 1.00 §3.4). */
    bool es;
} sgl_glsl_pp_options;

typedef struct sgl_glsl_pp_output {
    char *text;                  /* NUL-terminated */
    int line_count;
    sgl_glsl_line_origin *origin; /* line_count entries */
    int version;                 /* 110 when absent (100 with options->es) */
    bool version_explicit;
    int version_out_line;        /* 0 when absent */
    sgl_glsl_extension_directive *extensions;
    int extension_count;
    sgl_glsl_pragma *pragmas;
    int pragma_count;
} sgl_glsl_pp_output;

/* Preprocesses the concatenation of count strings (lengths[i] < 0 or
 * lengths == NULL: NUL-terminated, as glShaderSource takes them). */
SGL_HIDDEN bool sgl_glsl_preprocess(const char *const *strings, const int *lengths, int count,
                                    const sgl_glsl_pp_options *options, sgl_glsl_pp_output *out,
                                    sgl_glsl_log *log);
SGL_HIDDEN void sgl_glsl_pp_output_free(sgl_glsl_pp_output *out);

#endif
