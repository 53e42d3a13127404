/* Type specifiers (GLSL 1.20 §4.1): basic types, struct definitions
 * (§4.1.8, nested ones included), 1.20 array suffixes; names and clashes. */
#include <stdio.h>
#include <string.h>

#include "glsl/parser.h"

const sgl_glsl_type *sgl_glsl_p_type_name(const sgl_glsl_parser *p, const sgl_glsl_token *t)
{
    if (t->kind == T_TYPE)
        return t->type;
    if (t->kind != T_IDENT)
        return NULL;
    sgl_glsl_symbol *s = sgl_glsl_symbol_find(&p->syms, t->text, SGL_GLSL_SYM_VAR | SGL_GLSL_SYM_TYPE);
    return s && s->kind == SGL_GLSL_SYM_TYPE ? s->ptr : NULL;
}

void sgl_glsl_p_check_name(sgl_glsl_parser *p, const sgl_glsl_token *t)
{
    if (p->builtins)
        return;
    /* GLSL 1.20 §3.7: "Identifiers starting with gl_ are reserved". */
    if (!strncmp(t->text, "gl_", 3))
        sgl_glsl_p_error(p, t->loc, "identifier `%s' uses reserved `gl_' prefix", t->text);
}

/* A name already declared in the current scope, which a new declaration
 * of kind would clash with (1.10: functions apart from variables). */
sgl_glsl_symbol *sgl_glsl_p_clash(sgl_glsl_parser *p, const char *name, sgl_glsl_sym_kind kind)
{
    int mask = SGL_GLSL_SYM_VAR | SGL_GLSL_SYM_TYPE | SGL_GLSL_SYM_FUNC;
    if (p->version < 120)
        mask = kind == SGL_GLSL_SYM_FUNC ? SGL_GLSL_SYM_FUNC | SGL_GLSL_SYM_TYPE
               : kind == SGL_GLSL_SYM_TYPE ? mask
                                           : SGL_GLSL_SYM_VAR | SGL_GLSL_SYM_TYPE;
    return sgl_glsl_symbol_find_here(&p->syms, name, mask);
}

static const sgl_glsl_type *struct_specifier(sgl_glsl_parser *p, bool member)
{
    const sgl_glsl_token *kw = sgl_glsl_p_expect(p, T_STRUCT);
    const sgl_glsl_token *name = NULL;
    if (sgl_glsl_p_peek(p, 0)->kind == T_IDENT)
        name = sgl_glsl_p_next(p);
    if (member && !name && p->version >= 120)
        /* An anonymous struct inside a struct: 1.10 takes it, 1.20 does
         * not (piglit's embedded-struct tests, Mesa). */
        sgl_glsl_p_error(p, kw->loc, "embedded structure definitions must have a name");
    sgl_glsl_p_expect(p, T_LBRACE);
    sgl_glsl_ptrvec fields = {0};
    do {
        const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
        if (sgl_glsl_p_is_qualifier(t->kind))
            sgl_glsl_p_fatal(p, t->loc, "syntax error, unexpected %s: struct members have no qualifiers",
                             sgl_glsl_tok_spelling(t->kind));
        bool unsized = false;
        sgl_glsl_p_enter(p, t->loc);
        const sgl_glsl_type *base;
        if (t->kind == T_STRUCT)
            base = struct_specifier(p, true);
        else
            base = sgl_glsl_p_type_specifier(p, &unsized);
        sgl_glsl_p_leave(p);
        if (base->base == SGL_GLSL_VOID)
            sgl_glsl_p_error(p, t->loc, "struct members cannot be void");
        if (sgl_glsl_p_peek(p, 0)->kind == T_SEMICOLON)
            sgl_glsl_p_fatal(p, sgl_glsl_p_peek(p, 0)->loc, "syntax error: anonymous struct members are not allowed");
        do {
            const sgl_glsl_token *fname = sgl_glsl_p_expect(p, T_IDENT);
            sgl_glsl_p_check_name(p, fname);
            const sgl_glsl_type *ft = base;
            if (unsized)
                sgl_glsl_p_error(p, fname->loc, "struct members must have a size");
            if (sgl_glsl_p_accept(p, T_LBRACKET)) {
                if (ft->base == SGL_GLSL_ARRAY)
                    sgl_glsl_p_error(p, fname->loc, "arrays of arrays are not allowed");
                if (sgl_glsl_p_peek(p, 0)->kind == T_RBRACKET) {
                    sgl_glsl_p_error(p, fname->loc, "struct members must have a size");
                    sgl_glsl_p_next(p);
                } else {
                    int n = sgl_glsl_p_array_size(p);
                    sgl_glsl_p_expect(p, T_RBRACKET);
                    ft = sgl_glsl_type_array(p->a, ft, n ? n : 1);
                }
            }
            for (int i = 0; i < fields.n; i++)
                if (!strcmp(((sgl_glsl_field *)fields.v[i])->name, fname->text))
                    sgl_glsl_p_error(p, fname->loc, "duplicate struct member `%s'", fname->text);
            sgl_glsl_field *f = sgl_glsl_alloc(p->a, sizeof *f);
            f->name = fname->text;
            f->type = ft;
            sgl_glsl_ptrvec_push(p->a, &fields, f);
        } while (sgl_glsl_p_accept(p, T_COMMA));
        sgl_glsl_p_expect(p, T_SEMICOLON);
    } while (sgl_glsl_p_peek(p, 0)->kind != T_RBRACE);
    sgl_glsl_p_expect(p, T_RBRACE);
    sgl_glsl_type *st = sgl_glsl_alloc(p->a, sizeof *st);
    st->base = SGL_GLSL_STRUCT;
    st->name = name ? name->text : "#anonymous";
    sgl_glsl_field *fv = sgl_glsl_alloc(p->a, (size_t)fields.n * sizeof *fv);
    for (int i = 0; i < fields.n; i++)
        fv[i] = *(sgl_glsl_field *)fields.v[i];
    st->fields = fv;
    st->field_count = fields.n;
    if (name) {
        sgl_glsl_p_check_name(p, name);
        if (sgl_glsl_p_clash(p, name->text, SGL_GLSL_SYM_TYPE))
            sgl_glsl_p_error(p, name->loc, "`%s' is already declared in this scope", name->text);
        else
            sgl_glsl_symbol_add(&p->syms, name->text, SGL_GLSL_SYM_TYPE, st);
    }
    return st;
}

const sgl_glsl_type *sgl_glsl_p_type_specifier(sgl_glsl_parser *p, bool *unsized)
{
    sgl_glsl_p_skip_precision_qualifier(p);
    const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
    const sgl_glsl_type *type;
    *unsized = false;
    if (t->kind == T_STRUCT) {
        type = struct_specifier(p, false);
    } else {
        type = sgl_glsl_p_type_name(p, t);
        if (!type) {
            if (t->kind == T_IDENT)
                sgl_glsl_p_fatal(p, t->loc, "syntax error, unexpected IDENTIFIER `%s': not a type", t->text);
            sgl_glsl_p_syntax_error(p, t);
        }
        if (type->base == SGL_GLSL_SAMPLER && (type->sampler == SGL_GLSL_SAMPLER_2D_RECT ||
                                               type->sampler == SGL_GLSL_SAMPLER_2D_RECT_SHADOW) &&
            !sgl_glsl_p_ext_enabled(p, "GL_ARB_texture_rectangle", true, t->out_line))
            sgl_glsl_p_error(p, t->loc, "`%s' needs GL_ARB_texture_rectangle, which is disabled", t->text);
        sgl_glsl_p_next(p);
    }
    /* GLSL 1.20 §4.1.9: "float[5]" is a type specifier too. */
    if (p->version >= 120 && sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET) {
        const sgl_glsl_token *lb = sgl_glsl_p_next(p);
        if (sgl_glsl_p_accept(p, T_RBRACKET)) {
            *unsized = true;
            type = sgl_glsl_type_array(p->a, type, 0);
        } else {
            int n = sgl_glsl_p_array_size(p);
            sgl_glsl_p_expect(p, T_RBRACKET);
            type = sgl_glsl_type_array(p->a, type, n ? n : 1);
        }
        if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET)
            sgl_glsl_p_error(p, lb->loc, "arrays of arrays are not allowed");
    }
    return type;
}

/* Index of the token after a balanced [...] starting at ahead. */
static int skip_brackets(const sgl_glsl_parser *p, int ahead)
{
    int depth = 0;
    for (;; ahead++) {
        sgl_glsl_tok k = sgl_glsl_p_peek(p, ahead)->kind;
        if (k == T_EOF)
            return ahead;
        if (k == T_LBRACKET)
            depth++;
        else if (k == T_RBRACKET && --depth == 0)
            return ahead + 1;
    }
}

bool sgl_glsl_p_at_declaration(const sgl_glsl_parser *p)
{
    const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
    if (sgl_glsl_p_is_qualifier(t->kind) || t->kind == T_STRUCT || t->kind == T_PRECISION_QUAL ||
        sgl_glsl_p_at_layout(p))
        return true;
    if (!sgl_glsl_p_type_name(p, t))
        return false;
    int after = 1;
    if (sgl_glsl_p_peek(p, 1)->kind == T_LBRACKET)
        after = skip_brackets(p, 1);
    sgl_glsl_tok k = sgl_glsl_p_peek(p, after)->kind;
    return k != T_LPAREN && k != T_DOT;
}

