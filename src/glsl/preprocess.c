/* The GLSL 1.10/1.20 preprocessor (GLSL 1.20 §3.3): the line loop, the
 * diagnostics and the output. See preprocess.h for the contract with the
 * front end; the pieces are pp_source.c (concatenation, splicing,
 * comments), pp_token.c (preprocessing tokens), pp_macro.c (the macro
 * table), pp_expand.c (macro expansion), pp_directive.c (the directives)
 * and pp_expr.c (#if expressions). */
#include "glsl/preprocess.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/pp_state.h"

/* The expanded text may grow past the source by macro expansion, up to
 * this many bytes for one shader; beyond, it is an error. */
#define SGL_PP_MAX_OUTPUT (64u * 1024u * 1024u)

/* ---- diagnostics ---- */

static sgl_glsl_loc loc_of(const sgl_pp *p, int pos)
{
    int phys = sgl_pp_source_line_of(&p->src, pos);
    sgl_glsl_loc loc = {p->source_no, phys + p->line_delta, sgl_pp_source_column_of(&p->src, pos)};
    if (p->out->origin) {
        loc.source = p->out->origin[phys].source;
        loc.line = p->out->origin[phys].line;
    }
    return loc;
}

/* Mesa's glcpp says "preprocessor error"; so do we, so that logs read the same. */
void sgl_pp_error(sgl_pp *p, int pos, const char *fmt, ...)
{
    sgl_glsl_loc loc = loc_of(p, pos);
    va_list ap;
    va_start(ap, fmt);
    p->log->errors++;
    sgl_glsl_log_vmessage(p->log, &loc, "preprocessor error", fmt, ap);
    va_end(ap);
}

void sgl_pp_warning(sgl_pp *p, int pos, const char *fmt, ...)
{
    sgl_glsl_loc loc = loc_of(p, pos);
    va_list ap;
    va_start(ap, fmt);
    p->log->warnings++;
    sgl_glsl_log_vmessage(p->log, &loc, "preprocessor warning", fmt, ap);
    va_end(ap);
}

void sgl_pp_out_of_memory(sgl_pp *p, int pos)
{
    if (!p->oom)
        sgl_pp_error(p, pos, "out of memory");
    p->oom = true;
}

/* ---- output ---- */

static void emit_text(sgl_pp *p, const char *s, size_t n)
{
    if (p->oom || p->too_large)
        return;
    if (p->len + n + 1 > SGL_PP_MAX_OUTPUT) {
        p->too_large = true;
        sgl_pp_error(p, p->src.line_start[p->line ? p->line->first : 0],
                     "the expanded shader is larger than %u bytes", SGL_PP_MAX_OUTPUT);
        return;
    }
    if (p->len + n + 1 > p->cap) {
        size_t cap = p->cap ? p->cap : 4096;
        while (cap < p->len + n + 1)
            cap *= 2;
        char *grown = realloc(p->text, cap);
        if (!grown) {
            sgl_pp_out_of_memory(p, 0);
            return;
        }
        p->text = grown;
        p->cap = cap;
    }
    memcpy(p->text + p->len, s, n);
    p->len += n;
    p->text[p->len] = '\0';
}

static void emit_newlines(sgl_pp *p, int count)
{
    for (int i = 0; i < count; i++)
        emit_text(p, "\n", 1);
}

static bool is_word_token(const sgl_pp_token *t)
{
    return t->kind == SGL_PP_IDENT || t->kind == SGL_PP_NUMBER;
}

/* Whether b written right after a would be read back as other tokens: two
 * words ("a" "1"), a number and a dot, or two operators that start a
 * longer one ("+" "+", "/" "*"). */
static bool would_merge(const sgl_pp_token *a, const sgl_pp_token *b)
{
    char last = a->text[a->len - 1], first = b->text[0];
    if (is_word_token(a) && is_word_token(b))
        return true;
    bool exponent = (last == 'e' || last == 'E') && (first == '+' || first == '-');
    if ((a->kind == SGL_PP_NUMBER && (first == '.' || exponent)) || (last == '.' && b->kind == SGL_PP_NUMBER))
        return true;
    if (a->kind != SGL_PP_PUNCT || b->kind != SGL_PP_PUNCT)
        return false;
    static const char *const pairs[] = {"<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^", "++", "--", "+=",
                                        "-=", "*=", "/=", "%=", "&=", "|=", "^=", "##", "..", "//", "/*"};
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
        if (pairs[i][0] == last && pairs[i][1] == first)
            return true;
    return false;
}

/* Expanded tokens as text: a space where the source had one, and where two
 * tokens would otherwise run together into one. */
static void emit_tokens(sgl_pp *p, const sgl_pp_token *toks, int n)
{
    for (int i = 0; i < n; i++) {
        const sgl_pp_token *t = &toks[i];
        if (i > 0 && ((t->flags & SGL_PP_SPACE_BEFORE) || would_merge(&toks[i - 1], t)))
            emit_text(p, " ", 1);
        emit_text(p, t->text, (size_t)t->len);
    }
}

/* ---- the origin of physical lines (#line) ---- */

static void set_origins(sgl_pp *p, const sgl_pp_line *l)
{
    for (int phys = l->first; phys <= l->last; phys++) {
        p->out->origin[phys].source = p->source_no;
        p->out->origin[phys].line = phys + p->line_delta;
    }
}

/* ---- expansion hooks ---- */

static void tokenize_line(sgl_pp *p, const sgl_pp_line *l, sgl_pp_token_list *into)
{
    if (!sgl_pp_tokenize(p->src.clean + l->start, p->src.clean_pos + l->start, l->len, into))
        sgl_pp_out_of_memory(p, p->src.clean_pos[l->start]);
}

static bool hook_more_tokens(void *user, sgl_pp_token_list *into)
{
    sgl_pp *p = user;
    if (p->next_line >= p->src.count || p->oom)
        return false;
    const sgl_pp_line *l = &p->src.lines[p->next_line];
    sgl_pp_token_list toks = {0};
    tokenize_line(p, l, &toks);
    /* A directive ends the invocation: C99 6.10.3p11 leaves it undefined,
     * and it is most likely a missing ')'. */
    bool directive = toks.n > 0 && sgl_pp_token_is(&toks.v[0], "#");
    bool ok = !directive && !p->oom;
    for (int i = 0; ok && i < toks.n; i++)
        ok = sgl_pp_tokens_push(into, &toks.v[i]);
    if (!ok && !directive)
        sgl_pp_out_of_memory(p, p->src.clean_pos[l->start]);
    sgl_pp_tokens_free(&toks);
    if (!ok)
        return false;
    set_origins(p, l);
    p->next_line++;
    p->last_phys = l->last;
    return true;
}

static bool hook_next_line_opens(void *user)
{
    sgl_pp *p = user;
    bool opens = false;
    sgl_pp_token_list toks = {0};
    for (int i = p->next_line; i < p->src.count && !p->oom; i++) {
        toks.n = 0;
        tokenize_line(p, &p->src.lines[i], &toks);
        if (toks.n > 0) {
            opens = sgl_pp_token_is(&toks.v[0], "(");
            break;
        }
    }
    sgl_pp_tokens_free(&toks);
    return opens;
}

static int64_t hook_builtin_value(void *user, sgl_pp_builtin builtin, int pos)
{
    sgl_pp *p = user;
    switch (builtin) {
    case SGL_PP_LINE:
        return p->out->origin[sgl_pp_source_line_of(&p->src, pos)].line;
    case SGL_PP_FILE:
        return p->source_no;
    case SGL_PP_VERSION:
        return p->out->version;
    case SGL_PP_USER:
    case SGL_PP_EXTENSION:
        break;
    }
    return 0;
}

static void hook_error(void *user, int pos, const char *msg)
{
    sgl_pp_error(user, pos, "%s", msg);
}

/* ---- text lines ---- */

/* Whether expansion left the line as it was (no macro met), so that its
 * text can go out as written, columns and all. */
static bool unchanged(const sgl_pp_token_list *in, const sgl_pp_token_list *out)
{
    if (in->n != out->n)
        return false;
    for (int i = 0; i < in->n; i++)
        if (in->v[i].text != out->v[i].text)
            return false;
    return true;
}

static void text_line(sgl_pp *p, const sgl_pp_line *l, const sgl_pp_token_list *toks)
{
    p->content_seen = true;
    sgl_pp_token_list expanded = {0};
    bool ok = sgl_pp_expand(&p->x, toks->v, toks->n, true, &expanded);
    p->x.failed = false;
    if (ok && p->last_phys == l->last && unchanged(toks, &expanded)) {
        emit_text(p, p->src.clean + l->start, (size_t)l->len);
    } else if (ok) {
        /* The line's indentation, then the expanded tokens. */
        emit_text(p, p->src.clean + l->start, (size_t)(toks->v[0].text - (p->src.clean + l->start)));
        emit_tokens(p, expanded.v, expanded.n);
    }
    sgl_pp_tokens_free(&expanded);
    sgl_pp_expander_release(&p->x);
}

/* ---- the whole shader ---- */

static bool define_builtin(sgl_pp *p, const char *name, sgl_pp_builtin builtin)
{
    static const sgl_pp_token one = {.text = "1", .len = 1, .kind = SGL_PP_NUMBER, .flags = SGL_PP_SPACE_BEFORE};
    if (sgl_pp_macro_find(&p->macros, name, (int)strlen(name)))
        return true; /* an extension listed twice */
    sgl_pp_macro *m = sgl_pp_macro_new(name, (int)strlen(name), builtin, false, NULL, 0, &one,
                                       builtin == SGL_PP_EXTENSION ? 1 : 0);
    return m && sgl_pp_macro_add(&p->macros, m);
}

static bool define_builtins(sgl_pp *p)
{
    /* GLSL 1.20 §3.3: __LINE__, __FILE__, __VERSION__; GL_ES only in ES. */
    bool ok = define_builtin(p, "__LINE__", SGL_PP_LINE) && define_builtin(p, "__FILE__", SGL_PP_FILE) &&
              define_builtin(p, "__VERSION__", SGL_PP_VERSION);
    if (ok && p->opt->es)
        ok = define_builtin(p, "GL_ES", SGL_PP_EXTENSION);
    /* "each extension ... has a macro of its name defined to 1" (§3.3). */
    for (int i = 0; ok && i < p->opt->extension_count; i++)
        if (p->opt->extensions[i])
            ok = define_builtin(p, p->opt->extensions[i], SGL_PP_EXTENSION);
    return ok;
}

static void run(sgl_pp *p)
{
    sgl_pp_token_list toks = {0};
    /* Out of memory, output or expansion work: one error, then stop. */
    while (p->next_line < p->src.count && !p->oom && !p->too_large && p->x.work_left >= 0) {
        const sgl_pp_line *l = &p->src.lines[p->next_line++];
        p->line = l;
        p->last_phys = l->last;
        set_origins(p, l);
        toks.n = 0;
        tokenize_line(p, l, &toks);
        if (p->oom)
            break;
        if (toks.n > 0 && sgl_pp_token_is(&toks.v[0], "#"))
            sgl_pp_directive(p, &toks);
        else if (toks.n > 0 && sgl_pp_active(p))
            text_line(p, l, &toks);
        /* One newline per physical line, the last one's dropped at the end. */
        emit_newlines(p, p->last_phys - l->first + 1);
    }
    sgl_pp_tokens_free(&toks);
    if (p->oom || p->too_large || p->x.work_left < 0)
        return;
    if (p->src.unterminated_comment >= 0)
        sgl_pp_error(p, p->src.unterminated_comment, "unterminated comment");
    for (int i = p->cond_count - 1; i >= 0; i--)
        sgl_pp_error(p, p->conds[i].pos, "unterminated #if");
    if (p->len > 0)
        p->text[--p->len] = '\0';
}

bool sgl_glsl_preprocess(const char *const *strings, const int *lengths, int count,
                         const sgl_glsl_pp_options *options, sgl_glsl_pp_output *out, sgl_glsl_log *log)
{
    static const sgl_glsl_pp_options defaults = {SGL_GLSL_STAGE_VERTEX, NULL, 0, 120, false};
    if (!options)
        options = &defaults;
    memset(out, 0, sizeof *out);
    out->version = options->es ? 100 : 110;
    int errors_before = log->errors;
    sgl_pp p = {.opt = options, .log = log, .out = out, .line_delta = 1};
    static const sgl_glsl_loc nowhere = {0, 1, 0};
    if (!sgl_pp_source_init(&p.src, strings, lengths, count)) {
        bool too_big = p.src.raw == NULL && p.src.raw_len == 0;
        sgl_glsl_log_error(log, nowhere, too_big ? "the shader source is too large or out of memory" : "out of memory");
        sgl_pp_source_free(&p.src);
        return false;
    }
    out->origin = calloc((size_t)p.src.line_count, sizeof *out->origin);
    out->line_count = p.src.line_count;
    sgl_pp_expand_hooks hooks = {&p, hook_more_tokens, hook_next_line_opens, hook_builtin_value, hook_error};
    sgl_pp_expander_init(&p.x, &p.macros, &hooks, p.src.raw_len);
    if (!out->origin || !define_builtins(&p))
        sgl_pp_out_of_memory(&p, 0);
    else
        run(&p);
    if (!p.oom && !p.too_large && !p.text)
        emit_text(&p, "", 0); /* an empty shader is "" */
    out->text = p.text;
    p.text = NULL;
    if (p.oom || p.too_large || p.x.work_left < 0) /* stopped early: no partial text */
        sgl_glsl_pp_output_free(out);
    sgl_pp_expander_release(&p.x);
    sgl_pp_macro_table_free(&p.macros);
    sgl_pp_source_free(&p.src);
    free(p.conds);
    free(p.text);
    return log->errors == errors_before;
}

void sgl_glsl_pp_output_free(sgl_glsl_pp_output *out)
{
    free(out->text);
    free(out->origin);
    for (int i = 0; i < out->extension_count; i++)
        free(out->extensions[i].name);
    free(out->extensions);
    free(out->pragmas);
    memset(out, 0, sizeof *out);
}
