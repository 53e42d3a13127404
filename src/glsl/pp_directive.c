/* The directives of the GLSL preprocessor (GLSL 1.20 §3.3): conditionals,
 * #define/#undef, #error, #pragma, #extension, #version and #line, behind
 * one dispatcher, sgl_pp_directive. */
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/pp_expr.h"
#include "glsl/pp_state.h"

/* ---- conditionals (GLSL 1.20 §3.3, C99 6.10.1) ---- */

bool sgl_pp_active(const sgl_pp *p)
{
    return p->cond_count == 0 || p->conds[p->cond_count - 1].taking;
}

/* Whether the group around the innermost #if is processed: a skipped
 * #if's directives are not checked for junk. */
static bool outer_active(const sgl_pp *p)
{
    return p->cond_count < 2 || p->conds[p->cond_count - 2].taking;
}

static bool push_cond(sgl_pp *p, int pos, bool taking, bool taken)
{
    if (p->cond_count == p->cond_cap) {
        int cap = p->cond_cap ? p->cond_cap * 2 : 16;
        sgl_pp_cond *grown = realloc(p->conds, (size_t)cap * sizeof *grown);
        if (!grown) {
            sgl_pp_out_of_memory(p, pos);
            return false;
        }
        p->conds = grown;
        p->cond_cap = cap;
    }
    p->conds[p->cond_count++] = (sgl_pp_cond){pos, taking, taken, false};
    return true;
}

/* The value of the #if / #elif expression toks[from, n); false after an error. */
static bool eval_condition(sgl_pp *p, const sgl_pp_token_list *toks, int from, bool *value)
{
    const sgl_pp_token *directive = &toks->v[1];
    if (from >= toks->n) {
        sgl_pp_error(p, sgl_pp_end_pos(toks), "#" TOK_FMT " with no expression", TOK_ARG(directive));
        return false;
    }
    sgl_pp_token_list expanded = {0};
    p->x.eval_defined = true;
    bool ok = sgl_pp_expand(&p->x, toks->v + from, toks->n - from, false, &expanded);
    p->x.eval_defined = false;
    p->x.failed = false;
    if (ok) {
        int at = 0;
        int64_t v;
        sgl_pp_expr_error err;
        if (!sgl_pp_eval(expanded.v, expanded.n, &at, true, &v, &err)) {
            sgl_pp_error(p, err.pos >= 0 ? err.pos : sgl_pp_end_pos(toks), "%s", err.msg);
            ok = false;
        } else if (at < expanded.n) {
            sgl_pp_error(p, expanded.v[at].pos, "syntax error at `" TOK_FMT "' in #" TOK_FMT " expression",
                         TOK_ARG(&expanded.v[at]), TOK_ARG(directive));
            ok = false;
        }
        *value = ok && v != 0;
    }
    sgl_pp_tokens_free(&expanded);
    sgl_pp_expander_release(&p->x);
    return ok;
}

static void directive_if(sgl_pp *p, const sgl_pp_token_list *toks)
{
    const sgl_pp_token *name = &toks->v[1];
    if (!sgl_pp_active(p)) {
        /* A skipped group's conditionals only nest (C99 6.10.1p6). */
        push_cond(p, toks->v[0].pos, false, true);
        return;
    }
    bool value = false;
    if (sgl_pp_token_is(name, "if")) {
        eval_condition(p, toks, 2, &value);
    } else {
        if (toks->n < 3 || toks->v[2].kind != SGL_PP_IDENT) {
            sgl_pp_error(p, toks->n < 3 ? sgl_pp_end_pos(toks) : toks->v[2].pos, "#" TOK_FMT " needs a macro name",
                         TOK_ARG(name));
        } else {
            if (toks->n > 3)
                sgl_pp_warning(p, toks->v[3].pos, "extra tokens after #" TOK_FMT, TOK_ARG(name));
            bool defined = sgl_pp_macro_find(&p->macros, toks->v[2].text, toks->v[2].len) != NULL;
            value = sgl_pp_token_is(name, "ifdef") ? defined : !defined;
        }
    }
    push_cond(p, toks->v[0].pos, value, value);
}

static void directive_elif(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (p->cond_count == 0) {
        sgl_pp_error(p, toks->v[1].pos, "#elif without #if");
        return;
    }
    sgl_pp_cond *c = &p->conds[p->cond_count - 1];
    if (c->seen_else) {
        sgl_pp_error(p, toks->v[1].pos, "#elif after #else");
        return;
    }
    if (c->taken) {
        /* An earlier group was taken (or the #if is skipped): this one is
         * not evaluated at all (C99 6.10.1p6). */
        c->taking = false;
        return;
    }
    bool value = false;
    eval_condition(p, toks, 2, &value);
    c = &p->conds[p->cond_count - 1];
    c->taking = value;
    c->taken = value;
}

static void directive_else(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (p->cond_count == 0) {
        sgl_pp_error(p, toks->v[1].pos, "#else without #if");
        return;
    }
    sgl_pp_cond *c = &p->conds[p->cond_count - 1];
    if (c->seen_else) {
        sgl_pp_error(p, toks->v[1].pos, "#else after #else");
        return;
    }
    if (toks->n > 2 && outer_active(p))
        sgl_pp_warning(p, toks->v[2].pos, "extra tokens after #else");
    c->seen_else = true;
    c->taking = !c->taken;
    c->taken = true;
}

static void directive_endif(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (p->cond_count == 0) {
        sgl_pp_error(p, toks->v[1].pos, "#endif without #if");
        return;
    }
    if (toks->n > 2 && outer_active(p))
        sgl_pp_warning(p, toks->v[2].pos, "extra tokens after #endif");
    p->cond_count--;
}

/* ---- #define / #undef (GLSL 1.20 §3.3) ---- */

/* Parameters of one macro (C99 5.2.4.1 asks for 127 at least); the
 * definition's checks are quadratic in it. */
#define SGL_PP_MAX_PARAMS 1024

/* GLSL 1.20 §3.3: "All macro names containing two consecutive underscores
 * ( __ ) are reserved for future use as predefined macro names. All macro
 * names prefixed with "GL_" ... are also reserved." Like Mesa (and piglit's
 * glsl-1.30/preprocessor/reserved tests, which expect such a shader to
 * compile), "__" is a warning and "GL_" an error: every extension macro is
 * a GL_ name; #undef of a GL_ name is an error too (Mesa: predefined names
 * cannot be undefined). false when the name may not be used. */
static bool check_macro_name(sgl_pp *p, const sgl_pp_token *name, const char *what, bool warn_reserved)
{
    if (name->len >= 3 && memcmp(name->text, "GL_", 3) == 0) {
        sgl_pp_error(p, name->pos, "macro names starting with \"GL_\" are reserved (#%s " TOK_FMT ")", what,
                     TOK_ARG(name));
        return false;
    }
    if (sgl_pp_token_is(name, "defined")) {
        sgl_pp_error(p, name->pos, "`defined' cannot be used as a macro name");
        return false;
    }
    for (int i = 0; warn_reserved && i + 1 < name->len; i++) {
        if (name->text[i] == '_' && name->text[i + 1] == '_') {
            sgl_pp_warning(p, name->pos, "macro names containing \"__\" are reserved for use by the implementation");
            break;
        }
    }
    return true;
}

static void directive_define(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (toks->n < 3 || toks->v[2].kind != SGL_PP_IDENT) {
        sgl_pp_error(p, toks->n < 3 ? sgl_pp_end_pos(toks) : toks->v[2].pos, "#define needs a macro name");
        return;
    }
    const sgl_pp_token *name = &toks->v[2];
    const sgl_pp_macro *old = sgl_pp_macro_find(&p->macros, name->text, name->len);
    if (old && old->builtin != SGL_PP_USER) {
        sgl_pp_error(p, name->pos, "built-in macro `" TOK_FMT "' cannot be redefined", TOK_ARG(name));
        return;
    }
    if (!check_macro_name(p, name, "define", true))
        return;
    int at = 3;
    bool function_like = false;
    int params_at = 0, param_count = 0;
    /* A '(' right after the name, with no space, makes a function-like
     * macro (C99 6.10.3p3). */
    if (at < toks->n && sgl_pp_token_is(&toks->v[at], "(") && !(toks->v[at].flags & SGL_PP_SPACE_BEFORE)) {
        function_like = true;
        at++;
        params_at = at;
        if (at < toks->n && sgl_pp_token_is(&toks->v[at], ")")) {
            at++;
        } else {
            for (;;) {
                if (at >= toks->n) {
                    sgl_pp_error(p, sgl_pp_end_pos(toks), "missing `)' in the parameter list of `" TOK_FMT "'",
                                 TOK_ARG(name));
                    return;
                }
                const sgl_pp_token *param = &toks->v[at];
                if (param_count == SGL_PP_MAX_PARAMS) {
                    sgl_pp_error(p, param->pos, "more than %d macro parameters", SGL_PP_MAX_PARAMS);
                    return;
                }
                if (sgl_pp_token_is(param, "...")) {
                    sgl_pp_error(p, param->pos, "variadic macros are not part of GLSL");
                    return;
                }
                if (param->kind != SGL_PP_IDENT) {
                    sgl_pp_error(p, param->pos, "expected a parameter name, not `" TOK_FMT "'", TOK_ARG(param));
                    return;
                }
                for (int k = params_at; k < at; k += 2) {
                    if (toks->v[k].len == param->len && memcmp(toks->v[k].text, param->text, (size_t)param->len) == 0) {
                        sgl_pp_error(p, param->pos, "duplicate macro parameter `" TOK_FMT "'", TOK_ARG(param));
                        return;
                    }
                }
                param_count++;
                at++;
                if (at >= toks->n) {
                    sgl_pp_error(p, sgl_pp_end_pos(toks), "missing `)' in the parameter list of `" TOK_FMT "'",
                                 TOK_ARG(name));
                    return;
                }
                if (sgl_pp_token_is(&toks->v[at], ")")) {
                    at++;
                    break;
                }
                if (!sgl_pp_token_is(&toks->v[at], ",")) {
                    sgl_pp_error(p, toks->v[at].pos,
                                 "expected `,' or `)' in the parameter list of `" TOK_FMT "'", TOK_ARG(name));
                    return;
                }
                at++;
            }
        }
    }
    /* GLSL 1.10/1.20 have neither # nor ## (§3.3 lists the directives and
     * operators it keeps from C; piglit's stringification.frag). */
    for (int i = at; i < toks->n; i++) {
        const sgl_pp_token *t = &toks->v[i];
        if (sgl_pp_token_is(t, "#")) {
            sgl_pp_error(p, t->pos, "`#' (stringification) is not part of GLSL");
            return;
        }
        if (sgl_pp_token_is(t, "##")) {
            sgl_pp_error(p, t->pos, "`##' (token pasting) is not part of GLSL 1.10/1.20");
            return;
        }
    }
    sgl_pp_token params[256];
    sgl_pp_token *param_v = param_count <= 256 ? params : malloc((size_t)param_count * sizeof *param_v);
    if (!param_v) {
        sgl_pp_out_of_memory(p, name->pos);
        return;
    }
    for (int i = 0; i < param_count; i++)
        param_v[i] = toks->v[params_at + 2 * i];
    sgl_pp_macro *m = sgl_pp_macro_new(name->text, name->len, SGL_PP_USER, function_like, param_v, param_count,
                                       toks->v + at, toks->n - at);
    if (param_v != params)
        free(param_v);
    if (!m) {
        sgl_pp_out_of_memory(p, name->pos);
        return;
    }
    if (old) {
        /* C99 6.10.3p2: a redefinition must be the same (piglit redefine-0N). */
        if (!sgl_pp_macro_same(old, m))
            sgl_pp_error(p, name->pos, "redefinition of macro `" TOK_FMT "' with a different body", TOK_ARG(name));
        sgl_pp_macro_delete(m);
        return;
    }
    if (!sgl_pp_macro_add(&p->macros, m))
        sgl_pp_out_of_memory(p, name->pos);
}

static void directive_undef(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (toks->n < 3 || toks->v[2].kind != SGL_PP_IDENT) {
        sgl_pp_error(p, toks->n < 3 ? sgl_pp_end_pos(toks) : toks->v[2].pos, "#undef needs a macro name");
        return;
    }
    const sgl_pp_token *name = &toks->v[2];
    const sgl_pp_macro *m = sgl_pp_macro_find(&p->macros, name->text, name->len);
    if (m && m->builtin != SGL_PP_USER) {
        sgl_pp_error(p, name->pos, "built-in macro `" TOK_FMT "' cannot be undefined", TOK_ARG(name));
        return;
    }
    if (!check_macro_name(p, name, "undef", false))
        return;
    if (toks->n > 3)
        sgl_pp_warning(p, toks->v[3].pos, "extra tokens after #undef " TOK_FMT, TOK_ARG(name));
    sgl_pp_macro_remove(&p->macros, name->text, name->len);
}

/* ---- #error, #pragma, #extension, #version, #line ---- */

static void directive_error(sgl_pp *p, const sgl_pp_token_list *toks)
{
    /* The message is the rest of the line as written (comments blanked). */
    const char *line = p->src.clean + p->line->start;
    int from = toks->n > 2 ? (int)(toks->v[2].text - line) : p->line->len;
    int to = p->line->len;
    while (to > from && (line[to - 1] == ' ' || line[to - 1] == '\t' || line[to - 1] == '\r'))
        to--;
    int n = to - from > 900 ? 900 : to - from;
    sgl_pp_error(p, toks->v[0].pos, "#error%s%.*s", n ? " " : "", n, line + from);
}

static bool push_pragma(sgl_pp *p, sgl_glsl_pragma_kind kind)
{
    sgl_glsl_pragma *grown = realloc(p->out->pragmas, ((size_t)p->out->pragma_count + 1) * sizeof *grown);
    if (!grown)
        return false;
    p->out->pragmas = grown;
    grown[p->out->pragma_count++] = (sgl_glsl_pragma){kind, p->line->first + 1};
    return true;
}

/* tok[at..] is  word ( arg )  exactly. */
static bool pragma_call(const sgl_pp_token_list *toks, int at, const char *word, const char *arg1, const char *arg2)
{
    if (toks->n != at + 4 || !sgl_pp_token_is(&toks->v[at], word) || !sgl_pp_token_is(&toks->v[at + 1], "(") ||
        !sgl_pp_token_is(&toks->v[at + 3], ")"))
        return false;
    return sgl_pp_token_is(&toks->v[at + 2], arg1) || (arg2 && sgl_pp_token_is(&toks->v[at + 2], arg2));
}

static void directive_pragma(sgl_pp *p, const sgl_pp_token_list *toks)
{
    /* §3.3: not macro-expanded; debug and optimize take on/off; an
     * unknown pragma is ignored (reported as OTHER). */
    sgl_glsl_pragma_kind kind = SGL_GLSL_PRAGMA_OTHER;
    if (pragma_call(toks, 2, "debug", "on", "off"))
        kind = SGL_GLSL_PRAGMA_DEBUG;
    else if (pragma_call(toks, 2, "optimize", "on", "off"))
        kind = SGL_GLSL_PRAGMA_OPTIMIZE;
    else if (toks->n > 2 && sgl_pp_token_is(&toks->v[2], "STDGL") && pragma_call(toks, 3, "invariant", "all", NULL))
        kind = SGL_GLSL_PRAGMA_INVARIANT_ALL; /* GLSL 1.20 §4.6.1 */
    if (!push_pragma(p, kind))
        sgl_pp_out_of_memory(p, toks->v[0].pos);
}

static bool extension_supported(const sgl_pp *p, const sgl_pp_token *name)
{
    for (int i = 0; i < p->opt->extension_count; i++) {
        const char *e = p->opt->extensions[i];
        if (e && strlen(e) == (size_t)name->len && memcmp(e, name->text, (size_t)name->len) == 0)
            return true;
    }
    return false;
}

static void directive_extension(sgl_pp *p, const sgl_pp_token_list *toks)
{
    /* GLSL 1.20 §3.3: "#extension extension_name : behavior", without macro
     * expansion (piglit's extension-macro-expansion.vert). */
    if (toks->n != 5 || toks->v[2].kind != SGL_PP_IDENT || !sgl_pp_token_is(&toks->v[3], ":") ||
        toks->v[4].kind != SGL_PP_IDENT) {
        sgl_pp_error(p, toks->v[0].pos, "#extension must be `#extension name : behavior'");
        return;
    }
    static const char *const behaviors[] = {"disable", "warn", "enable", "require"};
    const sgl_pp_token *name = &toks->v[2], *how = &toks->v[4];
    int b = -1;
    for (int i = 0; i < 4; i++)
        if (sgl_pp_token_is(how, behaviors[i]))
            b = i;
    if (b < 0) {
        sgl_pp_error(p, how->pos, "unknown #extension behavior `" TOK_FMT "' (require, enable, warn or disable)",
                     TOK_ARG(how));
        return;
    }
    bool all = sgl_pp_token_is(name, "all");
    if (all && (b == SGL_GLSL_EXT_ENABLE || b == SGL_GLSL_EXT_REQUIRE)) {
        sgl_pp_error(p, how->pos, "`%s' cannot be used with #extension all", behaviors[b]);
        return;
    }
    if (!all && !extension_supported(p, name)) {
        const char *stage = p->opt->stage == SGL_GLSL_STAGE_VERTEX ? "vertex" : "fragment";
        if (b == SGL_GLSL_EXT_REQUIRE) {
            sgl_pp_error(p, name->pos, "extension `" TOK_FMT "' unsupported in %s shader", TOK_ARG(name), stage);
            return;
        }
        sgl_pp_warning(p, name->pos, "extension `" TOK_FMT "' unsupported in %s shader", TOK_ARG(name), stage);
    }
    sgl_glsl_pp_output *out = p->out;
    sgl_glsl_extension_directive *grown = realloc(out->extensions, ((size_t)out->extension_count + 1) * sizeof *grown);
    char *copy = malloc((size_t)name->len + 1);
    if (grown)
        out->extensions = grown;
    if (!grown || !copy) {
        free(copy);
        sgl_pp_out_of_memory(p, name->pos);
        return;
    }
    memcpy(copy, name->text, (size_t)name->len);
    copy[name->len] = '\0';
    grown[out->extension_count++] = (sgl_glsl_extension_directive){copy, (sgl_glsl_ext_behavior)b, p->line->first + 1};
}

static void directive_version(sgl_pp *p, const sgl_pp_token_list *toks)
{
    /* GLSL 1.20 §3.3: "The #version directive must occur in a shader before
     * anything else, except for comments and white space." */
    if (p->content_seen) {
        sgl_pp_error(p, toks->v[1].pos, "#version must come before anything else in the shader");
        return;
    }
    uint64_t v = 0;
    if (toks->n < 3 || toks->v[2].kind != SGL_PP_NUMBER || !sgl_pp_parse_int(&toks->v[2], &v) ||
        toks->v[2].text[0] == '0') {
        sgl_pp_error(p, toks->n < 3 ? sgl_pp_end_pos(toks) : toks->v[2].pos, "#version needs a decimal version number");
        return;
    }
    const sgl_pp_token *num = &toks->v[2];
    /* GLSL ES 1.00 §3.4: "#version 100" (the language of OpenGL ES 2.0
     * contexts, the only one they take); desktop contexts take 1.10 and
     * 1.20. */
    if (p->opt->es && v != 100) {
        sgl_pp_error(p, num->pos, "GLSL " TOK_FMT " is not supported; the supported version is GLSL ES 1.00 (100)",
                     TOK_ARG(num));
        return;
    }
    if (v == 100 && !p->opt->es) {
        sgl_pp_error(p, num->pos, "GLSL ES 1.00 is not supported; supported versions are 1.10 and 1.20");
        return;
    }
    if (!p->opt->es && v != 110 && !(v == 120 && p->opt->max_version >= 120)) {
        sgl_pp_error(p, num->pos, "GLSL " TOK_FMT " is not supported; supported versions are 1.10%s", TOK_ARG(num),
                     p->opt->max_version >= 120 ? " and 1.20" : "");
        return;
    }
    if (toks->n > 3) {
        /* Profiles (core, compatibility, es) came with GLSL 1.50. */
        sgl_pp_error(p, toks->v[3].pos, "unexpected `" TOK_FMT "' after #version " TOK_FMT, TOK_ARG(&toks->v[3]),
                     TOK_ARG(num));
        return;
    }
    p->out->version = (int)v;
    p->out->version_explicit = true;
    p->out->version_out_line = p->line->first + 1;
}

static void directive_line(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (toks->n < 3) {
        sgl_pp_error(p, sgl_pp_end_pos(toks), "#line needs a line number");
        return;
    }
    /* GLSL 1.20 §3.3: "#line line" or "#line line source-string-number",
     * each a constant integer expression after macro substitution. */
    sgl_pp_token_list expanded = {0};
    bool ok = sgl_pp_expand(&p->x, toks->v + 2, toks->n - 2, false, &expanded);
    p->x.failed = false;
    int64_t values[2] = {0, 0};
    int count = 0, at = 0;
    while (ok && at < expanded.n && count < 2) {
        sgl_pp_expr_error err;
        if (!sgl_pp_eval(expanded.v, expanded.n, &at, false, &values[count], &err)) {
            sgl_pp_error(p, err.pos >= 0 ? err.pos : sgl_pp_end_pos(toks), "%s in #line", err.msg);
            ok = false;
        }
        count++;
    }
    if (ok && at < expanded.n) {
        sgl_pp_error(p, expanded.v[at].pos, "unexpected `" TOK_FMT "' in #line", TOK_ARG(&expanded.v[at]));
        ok = false;
    }
    for (int i = 0; ok && i < count; i++) {
        if (values[i] < 0 || values[i] > INT32_MAX - 1 - p->src.line_count) {
            sgl_pp_error(p, toks->v[2].pos, "#line %s %" PRId64 " is out of range", i ? "source" : "line",
                         values[i]);
            ok = false;
        }
    }
    sgl_pp_tokens_free(&expanded);
    sgl_pp_expander_release(&p->x);
    if (!ok)
        return;
    /* GLSL 1.10/1.20 §3.3: after the directive "the implementation will
     * behave as if it is compiling at line number line+1" (from GLSL 3.30
     * on it is line; Mesa follows the version). */
    int next_phys = p->last_phys + 1;
    p->line_delta = (int)values[0] + 1 - next_phys;
    if (count == 2)
        p->source_no = (int)values[1];
}

void sgl_pp_directive(sgl_pp *p, const sgl_pp_token_list *toks)
{
    if (toks->n == 1) {
        p->content_seen = true;
        return; /* the null directive (C99 6.10.7) */
    }
    const sgl_pp_token *name = &toks->v[1];
    bool is = name->kind == SGL_PP_IDENT;
    if (is && (sgl_pp_token_is(name, "if") || sgl_pp_token_is(name, "ifdef") || sgl_pp_token_is(name, "ifndef"))) {
        directive_if(p, toks);
    } else if (is && sgl_pp_token_is(name, "elif")) {
        directive_elif(p, toks);
    } else if (is && sgl_pp_token_is(name, "else")) {
        directive_else(p, toks);
    } else if (is && sgl_pp_token_is(name, "endif")) {
        directive_endif(p, toks);
    } else if (!sgl_pp_active(p)) {
        /* Other directives of a skipped group are not looked at. */
    } else if (is && sgl_pp_token_is(name, "version")) {
        directive_version(p, toks);
    } else if (is && sgl_pp_token_is(name, "define")) {
        directive_define(p, toks);
    } else if (is && sgl_pp_token_is(name, "undef")) {
        directive_undef(p, toks);
    } else if (is && sgl_pp_token_is(name, "error")) {
        directive_error(p, toks);
    } else if (is && sgl_pp_token_is(name, "pragma")) {
        directive_pragma(p, toks);
    } else if (is && sgl_pp_token_is(name, "extension")) {
        directive_extension(p, toks);
    } else if (is && sgl_pp_token_is(name, "line")) {
        directive_line(p, toks);
    } else {
        sgl_pp_error(p, name->pos, "invalid directive #" TOK_FMT, TOK_ARG(name));
    }
    p->content_seen = true;
}
