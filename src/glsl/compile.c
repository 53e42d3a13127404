/* glCompileShader's work: preprocess, declare the built-ins, lex and parse
 * the shader into a typed tree, then the whole-shader checks (see glsl.h). */
#include "glsl/glsl.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/lexer.h"
#include "glsl/parse_unit.h"
#include "glsl/preprocess.h"

static const char *const extensions[] = {
    /* always on in desktop GLSL (Mesa does the same); #extension may name it */
    "GL_ARB_texture_rectangle",
    /* gl_FragData is core in 1.10; the extension's name is accepted */
    "GL_ARB_draw_buffers",
    /* layout(location = N) on vertex inputs (parse_decl.c) */
    "GL_ARB_explicit_attrib_location",
};

const char *const *sgl_glsl_supported_extensions(int *count)
{
    *count = (int)(sizeof extensions / sizeof extensions[0]);
    return extensions;
}

/* The built-in declarations' tokens per version and stage with softgl's
 * limits, lexed once per process: they never change, and lexing them is
 * most of a small shader's compile time. The cache's arena lives as long
 * as the process (names in every tree point into it). */
typedef struct prelude {
    sgl_glsl_lex_result lx;
    bool ready;
} prelude;

static pthread_mutex_t prelude_lock = PTHREAD_MUTEX_INITIALIZER;
static sgl_glsl_arena prelude_arena;
static prelude preludes[3][2]; /* [1.10, 1.20, ES 1.00][vertex, fragment] */

static bool lex_prelude(sgl_glsl_arena *a, int version, int stage, const sgl_glsl_limits *limits,
                        sgl_glsl_lex_result *lx, sgl_glsl_log *log)
{
    sgl_glsl_strbuf b = {0};
    sgl_glsl_builtin_variables(&b, version, stage, limits);
    sgl_glsl_builtin_functions(&b, version, stage);
    bool ok = !b.failed && sgl_glsl_lex(a, b.s, version, NULL, 0, lx, log) && !a->failed;
    free(b.s);
    return ok;
}

/* The built-in declarations into depth 0 of p's symbol table. */
static bool declare_builtins(sgl_glsl_parser *p, const sgl_glsl_limits *limits, bool default_limits,
                             sgl_glsl_log *log)
{
    sgl_glsl_lex_result lx;
    bool ok;
    if (default_limits) {
        prelude *c = &preludes[p->version == 100 ? 2 : p->version >= 120][p->stage == SGL_GLSL_STAGE_FRAGMENT];
        pthread_mutex_lock(&prelude_lock);
        if (!c->ready)
            c->ready = lex_prelude(&prelude_arena, p->version, p->stage, limits, &c->lx, log);
        ok = c->ready;
        lx = c->lx;
        pthread_mutex_unlock(&prelude_lock);
    } else {
        ok = lex_prelude(p->a, p->version, p->stage, limits, &lx, log);
    }
    p->builtins = true;
    ok = ok && sgl_glsl_parse_tokens(p, lx.tokens, lx.count);
    p->builtins = false;
    sgl_glsl_symbol *tc = sgl_glsl_symbol_find(&p->syms, "gl_TexCoord", SGL_GLSL_SYM_VAR);
    if (tc)
        ((sgl_glsl_var *)tc->ptr)->size_limit = limits->max_texture_coords;
    return ok;
}

/* GLSL 1.20 §3.3: "#pragma debug/optimize ... can only be used outside
 * function definitions" (and invariant(all), below). The preprocessor
 * reports each pragma's line. */
static void check_pragmas(sgl_glsl_parser *p, const sgl_glsl_pp_output *pp, sgl_glsl_log *log)
{
    for (int i = 0; i < pp->pragma_count; i++) {
        const sgl_glsl_pragma *pr = &pp->pragmas[i];
        if (pr->kind == SGL_GLSL_PRAGMA_INVARIANT_ALL)
            p->unit->invariant_all = true;
        /* 1.20 §4.6.1 wants invariant(all) before all declarations; as
         * Mesa, only one inside a function body is an error. */
        if (pr->kind == SGL_GLSL_PRAGMA_OTHER)
            continue;
        for (int f = 0; f < p->functions.n; f++) {
            const sgl_glsl_function *fn = p->functions.v[f];
            if (fn->defined && pr->out_line > fn->body_first_line && pr->out_line < fn->body_last_line) {
                sgl_glsl_loc loc = {0, pr->out_line, 1};
                if (pr->out_line >= 1 && pr->out_line <= pp->line_count) {
                    loc.source = pp->origin[pr->out_line - 1].source;
                    loc.line = pp->origin[pr->out_line - 1].line;
                }
                sgl_glsl_log_error(log, loc, "#pragma %s is not allowed inside a function",
                                   pr->kind == SGL_GLSL_PRAGMA_DEBUG      ? "debug"
                                   : pr->kind == SGL_GLSL_PRAGMA_OPTIMIZE ? "optimize"
                                                                          : "STDGL invariant(all)");
                break;
            }
        }
    }
}

static void finish_unit(sgl_glsl_parser *p)
{
    sgl_glsl_unit *u = p->unit;
    u->version = p->version;
    u->stage = p->stage;
    u->global_count = p->globals.n;
    u->globals = sgl_glsl_alloc(p->a, (size_t)(p->globals.n ? p->globals.n : 1) * sizeof *u->globals);
    for (int i = 0; i < p->globals.n; i++)
        u->globals[i] = *(sgl_glsl_global *)p->globals.v[i];
    u->functions = (sgl_glsl_function **)p->functions.v;
    u->function_count = p->functions.n;
    u->builtin_vars = (sgl_glsl_var **)p->builtin_vars.v;
    u->builtin_var_count = p->builtin_vars.n;
}

sgl_glsl_shader *sgl_glsl_compile(sgl_glsl_stage stage, const char *const *strings, const int *lengths, int count,
                                  const sgl_glsl_compile_options *options, sgl_glsl_log *log)
{
    sgl_glsl_shader *sh = calloc(1, sizeof *sh);
    if (!sh)
        return NULL;
    sh->stage = stage;
    sh->limits = options && options->limits ? *options->limits : sgl_glsl_default_limits();
    int errors_before = log->errors;

    sgl_glsl_pp_options ppo = {.stage = stage, .max_version = 120, .es = options && options->es};
    if (options && options->extensions) {
        ppo.extensions = options->extensions;
        ppo.extension_count = options->extension_count;
    } else if (!ppo.es) {
        /* (GLSL ES 1.00 shaders have none of these desktop extensions) */
        ppo.extensions = sgl_glsl_supported_extensions(&ppo.extension_count);
    }
    sgl_glsl_pp_output pp;
    memset(&pp, 0, sizeof pp);
    bool ok = sgl_glsl_preprocess(strings, lengths, count, &ppo, &pp, log);
    sh->version = pp.version ? pp.version : ppo.es ? 100 : 110;
    if (ok && pp.text) {
        sgl_glsl_parser *p = calloc(1, sizeof *p);
        if (!p) {
            sgl_glsl_pp_output_free(&pp);
            sgl_glsl_shader_free(sh);
            return NULL;
        }
        sgl_glsl_parser_init(p, &sh->arena, log, sh->version, stage);
        p->ext = pp.extensions;
        p->ext_count = pp.extension_count;
        p->unit = sgl_glsl_alloc(&sh->arena, sizeof *p->unit);
        sgl_glsl_scope_push(&p->syms);
        ok = declare_builtins(p, &sh->limits, !(options && options->limits), log);
        sgl_glsl_lex_result lx;
        sgl_glsl_scope_push(&p->syms);
        if (ok)
            ok = sgl_glsl_lex(&sh->arena, pp.text, sh->version, pp.origin, pp.line_count, &lx, log);
        if (ok)
            ok = sgl_glsl_parse_tokens(p, lx.tokens, lx.count);
        if (ok) {
            /* GLSL 1.10 §7.2: "If a shader statically assigns a value to
             * gl_FragColor, it may not assign a value to any element of
             * gl_FragData" (and the other way round). */
            if (p->frag_color_written && p->frag_data_written)
                sgl_glsl_log_error(log, p->frag_data_loc,
                                   "a shader cannot statically write both gl_FragColor and gl_FragData");
            else if (p->frag_out_written && (p->frag_color_written || p->frag_data_written))
                /* as GLSL 1.30 §7.2 says of user outputs and gl_FragColor */
                sgl_glsl_log_error(log, p->frag_out_loc, "a shader cannot statically write both %s and its own outputs",
                                   p->frag_color_written ? "gl_FragColor" : "gl_FragData");
            check_pragmas(p, &pp, log);
            finish_unit(p);
        }
        if (sh->arena.failed) {
            sgl_glsl_log_plain(log, "out of memory");
            ok = false;
        }
        if (ok && log->errors == errors_before)
            sh->unit = p->unit;
        free(p);
    }
    sh->compiled = ok && log->errors == errors_before;
    sgl_glsl_pp_output_free(&pp);
    return sh;
}

void sgl_glsl_shader_free(sgl_glsl_shader *shader)
{
    if (!shader)
        return;
    sgl_glsl_arena_free(&shader->arena);
    free(shader);
}
