/* Functions (GLSL 1.20 §6.1): parameters, prototypes and definitions,
 * main, and the external declarations of a translation unit (§9). */
#include <stdio.h>
#include <string.h>

#include "glsl/parser.h"

/* parameter: [const] [in|out|inout] type [name [ [size] ]] */
static sgl_glsl_var *parameter(sgl_glsl_parser *p, bool *named)
{
    const sgl_glsl_token *first = sgl_glsl_p_peek(p, 0);
    sgl_glsl_quals q = sgl_glsl_p_qualifiers(p);
    sgl_glsl_storage s = q.storage;
    char b[96];
    if (s == SGL_GLSL_STORAGE_NONE)
        s = SGL_GLSL_STORAGE_IN;
    else if (s == SGL_GLSL_STORAGE_CONST)
        s = SGL_GLSL_STORAGE_CONST_IN;
    else if (s != SGL_GLSL_STORAGE_IN && s != SGL_GLSL_STORAGE_OUT && s != SGL_GLSL_STORAGE_INOUT &&
             s != SGL_GLSL_STORAGE_CONST_IN)
        sgl_glsl_p_error(p, q.loc, "`%s' cannot qualify a function parameter", sgl_glsl_storage_name(s));
    if (q.centroid || q.invariant)
        sgl_glsl_p_error(p, q.loc, "`%s' cannot qualify a function parameter", q.centroid ? "centroid" : "invariant");
    bool unsized;
    const sgl_glsl_type *t = sgl_glsl_p_type_specifier(p, &unsized);
    const sgl_glsl_token *name = NULL;
    *named = false;
    if (sgl_glsl_p_peek(p, 0)->kind == T_IDENT) {
        name = sgl_glsl_p_next(p);
        sgl_glsl_p_check_name(p, name);
        *named = true;
    }
    if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET) {
        const sgl_glsl_token *lb = sgl_glsl_p_next(p);
        if (t->base == SGL_GLSL_ARRAY)
            sgl_glsl_p_error(p, lb->loc, "arrays of arrays are not allowed");
        if (sgl_glsl_p_accept(p, T_RBRACKET)) {
            unsized = true;
            t = sgl_glsl_type_array(p->a, t, 0);
        } else {
            int n = sgl_glsl_p_array_size(p);
            sgl_glsl_p_expect(p, T_RBRACKET);
            t = sgl_glsl_type_array(p->a, t, n ? n : 1);
        }
        if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACKET)
            sgl_glsl_p_fatal(p, lb->loc, "arrays of arrays are not allowed");
    }
    if (!p->builtins) {
        if (t->base == SGL_GLSL_VOID)
            sgl_glsl_p_error(p, first->loc, "function parameters cannot be void");
        if (unsized)
            sgl_glsl_p_error(p, first->loc, "function parameters must have a size");
        if (t->base == SGL_GLSL_ARRAY && p->version < 120 &&
            (s == SGL_GLSL_STORAGE_OUT || s == SGL_GLSL_STORAGE_INOUT))
            /* Arrays are copied out of functions only since 1.20, where
             * whole arrays became assignable. */
            sgl_glsl_p_error(p, first->loc, "arrays cannot be %s parameters in GLSL 1.10", sgl_glsl_storage_name(s));
        if (sgl_glsl_type_contains_sampler(t) && (s == SGL_GLSL_STORAGE_OUT || s == SGL_GLSL_STORAGE_INOUT))
            sgl_glsl_p_error(p, first->loc, "samplers cannot be %s parameters (%s)", sgl_glsl_storage_name(s),
                             sgl_glsl_type_name(t, b, sizeof b));
    }
    sgl_glsl_var *v = sgl_glsl_alloc(p->a, sizeof *v);
    v->name = name ? name->text : "";
    v->type = t;
    v->storage = s;
    v->max_index = -1;
    v->location = -1;
    v->loc = name ? name->loc : first->loc;
    return v;
}

static bool same_params(const sgl_glsl_function *a, const sgl_glsl_function *b)
{
    if (a->param_count != b->param_count)
        return false;
    for (int i = 0; i < a->param_count; i++)
        if (!sgl_glsl_type_equal(a->params[i]->type, b->params[i]->type))
            return false;
    return true;
}

/* After "type name (": the parameters, then ';' or a body. */
void sgl_glsl_p_function(sgl_glsl_parser *p, const sgl_glsl_quals *q, const sgl_glsl_type *rt,
                         const sgl_glsl_token *name)
{
    char b[96];
    sgl_glsl_p_expect(p, T_LPAREN);
    sgl_glsl_function *fn = sgl_glsl_alloc(p->a, sizeof *fn);
    fn->name = name->text;
    fn->return_type = rt;
    fn->builtin = p->builtins;
    fn->loc = name->loc;
    sgl_glsl_ptrvec params = {0};
    bool all_named = true;
    if (sgl_glsl_p_peek(p, 0)->kind == T_TYPE && !strcmp(sgl_glsl_p_peek(p, 0)->text, "void") &&
        sgl_glsl_p_peek(p, 1)->kind == T_RPAREN) {
        sgl_glsl_p_next(p);
    } else if (sgl_glsl_p_peek(p, 0)->kind != T_RPAREN) {
        do {
            bool named;
            sgl_glsl_ptrvec_push(p->a, &params, parameter(p, &named));
            all_named = all_named && named;
        } while (sgl_glsl_p_accept(p, T_COMMA));
    }
    sgl_glsl_p_expect(p, T_RPAREN);
    fn->params = (sgl_glsl_var **)params.v;
    fn->param_count = params.n;
    bool body = sgl_glsl_p_peek(p, 0)->kind == T_LBRACE;
    if (!body)
        sgl_glsl_p_expect(p, T_SEMICOLON);

    if (!p->builtins) {
        sgl_glsl_p_check_name(p, name);
        if (q->any)
            sgl_glsl_p_error(p, q->loc, "function return types cannot have qualifiers");
        if (rt->base == SGL_GLSL_ARRAY && (p->version < 120 || rt->length == 0))
            sgl_glsl_p_error(p, name->loc, "function `%s' cannot return %s", name->text,
                             sgl_glsl_type_name(rt, b, sizeof b));
        if (sgl_glsl_type_contains_sampler(rt))
            sgl_glsl_p_error(p, name->loc, "function `%s' cannot return a sampler", name->text);
        if (!strcmp(name->text, "main") && (rt->base != SGL_GLSL_VOID || fn->param_count))
            sgl_glsl_p_error(p, name->loc, "main() must be void main(void)");
    }
    /* The declaration this one repeats, if any (§6.1: prototypes, then
     * one definition). */
    sgl_glsl_function *same = NULL;
    int depth = p->fn ? 1 : p->syms.depth;  /* 1.10 local prototypes are global */
    sgl_glsl_symbol *s = sgl_glsl_symbol_find_at(&p->syms, name->text, SGL_GLSL_SYM_FUNC, depth);
    sgl_glsl_symbol *other = p->fn ? NULL : sgl_glsl_p_clash(p, name->text, SGL_GLSL_SYM_FUNC);
    if (other && other->kind != SGL_GLSL_SYM_FUNC)
        sgl_glsl_p_error(p, name->loc, "`%s' is already declared in this scope", name->text);
    if (s)
        for (sgl_glsl_function *f = s->ptr; f; f = f->next_overload)
            if (same_params(f, fn))
                same = f;
    if (same) {
        if (!sgl_glsl_type_equal(same->return_type, rt))
            sgl_glsl_p_error(p, name->loc, "function `%s' redeclared with a different return type", name->text);
        for (int i = 0; i < fn->param_count; i++)
            if (same->params[i]->storage != fn->params[i]->storage)
                sgl_glsl_p_error(p, name->loc, "function `%s' redeclared with different parameter qualifiers",
                                 name->text);
        if (body && same->defined)
            sgl_glsl_p_error(p, name->loc, "function `%s' redefined", name->text);
        if (body)
            same->params = fn->params;
        fn = same;
    } else if (s) {
        fn->next_overload = s->ptr;
        s->ptr = fn;
        sgl_glsl_ptrvec_push(p->a, &p->functions, fn);
    } else {
        sgl_glsl_symbol_add_at(&p->syms, name->text, SGL_GLSL_SYM_FUNC, fn, depth);
        if (!p->builtins)
            sgl_glsl_ptrvec_push(p->a, &p->functions, fn);
    }
    if (!body)
        return;
    if (p->fn)
        sgl_glsl_p_fatal(p, name->loc, "function `%s' defined inside a function", name->text);
    if (!all_named)
        sgl_glsl_p_error(p, name->loc, "parameters of a function definition must have names");
    fn->defined = true;
    sgl_glsl_scope_push(&p->syms);
    for (int i = 0; i < fn->param_count; i++) {
        sgl_glsl_var *v = fn->params[i];
        if (!v->name[0])
            continue;
        if (sgl_glsl_symbol_find_here(&p->syms, v->name, SGL_GLSL_SYM_VAR))
            sgl_glsl_p_error(p, v->loc, "parameter `%s' redeclared", v->name);
        sgl_glsl_symbol_add(&p->syms, v->name, SGL_GLSL_SYM_VAR, v);
    }
    p->fn = fn;
    p->fn_has_return = false;
    fn->body_first_line = sgl_glsl_p_peek(p, 0)->out_line;
    fn->body = sgl_glsl_p_compound(p, false);
    fn->body_last_line = sgl_glsl_p_peek(p, -1)->out_line;
    if (!p->fn_has_return && rt->base != SGL_GLSL_VOID && rt->base != SGL_GLSL_ERROR)
        /* §6.1: a non-void function returns a value; Mesa rejects a body
         * without any return statement, and so does piglit. */
        sgl_glsl_p_error(p, name->loc, "function `%s' has non-void return type %s, but no return statement",
                         name->text, sgl_glsl_type_name(rt, b, sizeof b));
    p->fn = NULL;
    sgl_glsl_scope_pop(&p->syms);
    sgl_glsl_global *g = sgl_glsl_alloc(p->a, sizeof *g);
    g->fn = fn;
    sgl_glsl_ptrvec_push(p->a, &p->globals, g);
}

void sgl_glsl_p_external_declaration(sgl_glsl_parser *p)
{
    const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
    if (t->kind == T_SEMICOLON) {
        sgl_glsl_p_next(p);   /* a stray ';' at global scope, as Mesa takes it */
        return;
    }
    if (t->kind == T_INVARIANT && sgl_glsl_p_peek(p, 1)->kind == T_IDENT &&
        !sgl_glsl_p_type_name(p, sgl_glsl_p_peek(p, 1))) {
        sgl_glsl_p_invariant_redeclaration(p);
        return;
    }
    if (sgl_glsl_p_precision_statement(p))
        return;
    if (!sgl_glsl_p_at_declaration(p))
        sgl_glsl_p_syntax_error(p, t);
    sgl_glsl_quals q = sgl_glsl_p_qualifiers(p);
    bool unsized;
    const sgl_glsl_type *type = sgl_glsl_p_type_specifier(p, &unsized);
    if (sgl_glsl_p_accept(p, T_SEMICOLON))
        return;
    if (sgl_glsl_p_peek(p, 0)->kind == T_IDENT && sgl_glsl_p_peek(p, 1)->kind == T_LPAREN) {
        sgl_glsl_p_function(p, &q, type, sgl_glsl_p_next(p));
        return;
    }
    do {
        sgl_glsl_expr *init;
        sgl_glsl_var *v = sgl_glsl_p_declarator(p, &q, type, true, &init);
        sgl_glsl_global *g = sgl_glsl_alloc(p->a, sizeof *g);
        g->var = v;
        g->init = init;
        if (!p->builtins)
            sgl_glsl_ptrvec_push(p->a, &p->globals, g);
    } while (sgl_glsl_p_accept(p, T_COMMA));
    sgl_glsl_p_expect(p, T_SEMICOLON);
}

