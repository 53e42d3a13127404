/* Constructors (GLSL 1.20 §5.4) and function calls with overload
 * resolution (1.20 §6.1: an exact match wins; otherwise one match through
 * the implicit conversions of §4.1.10, else the call is ambiguous). */
#include <stdio.h>
#include <string.h>

#include "glsl/parser.h"

static sgl_glsl_expr *error_expr(sgl_glsl_parser *p, sgl_glsl_loc loc)
{
    return sgl_glsl_e_new(p, SGL_GLSL_EXPR_CONST, &sgl_glsl_type_error, loc, 0);
}

static bool all_constant(sgl_glsl_expr **args, int n)
{
    for (int i = 0; i < n; i++)
        if (!args[i]->value)
            return false;
    return true;
}

static const sgl_glsl_const **values(sgl_glsl_parser *p, sgl_glsl_expr **args, int n)
{
    const sgl_glsl_const **v = sgl_glsl_alloc(p->a, (size_t)(n ? n : 1) * sizeof *v);
    for (int i = 0; i < n; i++)
        v[i] = args[i]->value;
    return v;
}

static sgl_glsl_expr *finish_construct(sgl_glsl_parser *p, const sgl_glsl_type *t, sgl_glsl_expr **args, int n,
                                       sgl_glsl_loc loc)
{
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_CONSTRUCT, t, loc, 0);
    e->args = args;
    e->arg_count = n;
    if (all_constant(args, n))
        e->value = sgl_glsl_const_construct(p->a, t, (sgl_glsl_const *const *)values(p, args, n), n);
    return e;
}

sgl_glsl_expr *sgl_glsl_e_construct(sgl_glsl_parser *p, const sgl_glsl_type *t, sgl_glsl_expr **args, int n,
                                    sgl_glsl_loc loc)
{
    char b1[96], b2[96];
    for (int i = 0; i < n; i++)
        if (args[i]->type->base == SGL_GLSL_ERROR)
            return error_expr(p, loc);
    if (t->base == SGL_GLSL_ERROR)
        return error_expr(p, loc);
    if (t->base == SGL_GLSL_VOID || t->base == SGL_GLSL_SAMPLER) {
        sgl_glsl_p_error(p, loc, "cannot construct %s", sgl_glsl_type_name(t, b1, sizeof b1));
        return error_expr(p, loc);
    }
    if (n == 0) {
        sgl_glsl_p_error(p, loc, "constructor of %s has no arguments", sgl_glsl_type_name(t, b1, sizeof b1));
        return error_expr(p, loc);
    }
    if (t->base == SGL_GLSL_ARRAY) {
        /* 1.20 §5.4.4: one argument per element, of the element type. */
        if (t->length == 0)
            t = sgl_glsl_type_array(p->a, t->elem, n);
        if (n != t->length) {
            sgl_glsl_p_error(p, loc, "array constructor of %s has %d arguments", sgl_glsl_type_name(t, b1, sizeof b1),
                             n);
            return error_expr(p, loc);
        }
        for (int i = 0; i < n; i++) {
            if (!sgl_glsl_can_convert(p, args[i]->type, t->elem)) {
                sgl_glsl_p_error(p, args[i]->loc, "array constructor argument %d is %s, not %s", i + 1,
                                 sgl_glsl_type_name(args[i]->type, b1, sizeof b1),
                                 sgl_glsl_type_name(t->elem, b2, sizeof b2));
                return error_expr(p, loc);
            }
            args[i] = sgl_glsl_convert(p, args[i], t->elem);
        }
        return finish_construct(p, t, args, n, loc);
    }
    if (t->base == SGL_GLSL_STRUCT) {
        /* §5.4.3: the members in order, of their types. */
        if (n != t->field_count) {
            sgl_glsl_p_error(p, loc, "constructor of %s takes %d arguments, not %d",
                             sgl_glsl_type_name(t, b1, sizeof b1), t->field_count, n);
            return error_expr(p, loc);
        }
        for (int i = 0; i < n; i++) {
            if (!sgl_glsl_can_convert(p, args[i]->type, t->fields[i].type)) {
                sgl_glsl_p_error(p, args[i]->loc, "constructor argument %d is %s, not %s", i + 1,
                                 sgl_glsl_type_name(args[i]->type, b1, sizeof b1),
                                 sgl_glsl_type_name(t->fields[i].type, b2, sizeof b2));
                return error_expr(p, loc);
            }
            args[i] = sgl_glsl_convert(p, args[i], t->fields[i].type);
        }
        return finish_construct(p, t, args, n, loc);
    }
    /* scalars, vectors, matrices (§5.4.1, §5.4.2) */
    int need = sgl_glsl_type_components(t), have = 0;
    for (int i = 0; i < n; i++) {
        const sgl_glsl_type *at = args[i]->type;
        if (!sgl_glsl_type_is_basic(at)) {
            sgl_glsl_p_error(p, args[i]->loc, "cannot construct %s from %s", sgl_glsl_type_name(t, b1, sizeof b1),
                             sgl_glsl_type_name(at, b2, sizeof b2));
            return error_expr(p, loc);
        }
        if (sgl_glsl_type_is_matrix(at) && sgl_glsl_type_is_matrix(t)) {
            if (p->version < 120) {
                sgl_glsl_p_error(p, args[i]->loc, "a matrix cannot be constructed from a matrix in GLSL 1.10");
                return error_expr(p, loc);
            }
            if (n != 1) {
                sgl_glsl_p_error(p, args[i]->loc, "a matrix argument must be the only one of a matrix constructor");
                return error_expr(p, loc);
            }
            return finish_construct(p, t, args, n, loc);
        }
        if (have >= need) {
            sgl_glsl_p_error(p, args[i]->loc, "too many arguments to the constructor of %s",
                             sgl_glsl_type_name(t, b1, sizeof b1));
            return error_expr(p, loc);
        }
        have += sgl_glsl_type_components(at);
    }
    if (n == 1 && sgl_glsl_type_is_scalar(args[0]->type))
        return finish_construct(p, t, args, n, loc);
    if (have < need && !sgl_glsl_type_is_scalar(t)) {
        sgl_glsl_p_error(p, loc, "too few components to construct %s", sgl_glsl_type_name(t, b1, sizeof b1));
        return error_expr(p, loc);
    }
    return finish_construct(p, t, args, n, loc);
}

/* How well args fit fn: 0 no, 1 with conversions, 2 exactly. */
static int fit(const sgl_glsl_parser *p, const sgl_glsl_function *fn, sgl_glsl_expr **args, int n)
{
    if (fn->param_count != n)
        return 0;
    int score = 2;
    for (int i = 0; i < n; i++) {
        const sgl_glsl_type *pt = fn->params[i]->type, *at = args[i]->type;
        if (sgl_glsl_type_equal(pt, at))
            continue;
        sgl_glsl_storage s = fn->params[i]->storage;
        /* §6.1: in parameters convert from the argument's type, out
         * parameters to it; inout needs both. */
        bool in = s != SGL_GLSL_STORAGE_OUT, out = s == SGL_GLSL_STORAGE_OUT || s == SGL_GLSL_STORAGE_INOUT;
        if ((in && !sgl_glsl_can_convert(p, at, pt)) || (out && !sgl_glsl_can_convert(p, pt, at)))
            return 0;
        score = 1;
    }
    return score;
}

static void note_call(sgl_glsl_parser *p, sgl_glsl_function *callee, sgl_glsl_loc loc)
{
    if (p->dead_code)
        return; /* never run nor lowered: no definition needed */
    if (!callee->called) {
        callee->called = true;
        callee->first_call_loc = loc;
    }
    sgl_glsl_function *caller = p->fn;
    if (!caller)
        return;
    for (int i = 0; i < caller->callee_count; i++)
        if (caller->callees[i] == callee)
            return;
    if (caller->callee_count == caller->callee_cap) {
        int cap = caller->callee_cap ? caller->callee_cap * 2 : 4;
        sgl_glsl_function **v = sgl_glsl_alloc(p->a, (size_t)cap * sizeof *v);
        if (caller->callee_count)
            memcpy(v, caller->callees, (size_t)caller->callee_count * sizeof *v);
        caller->callees = v;
        caller->callee_cap = cap;
    }
    caller->callees[caller->callee_count++] = callee;
}

sgl_glsl_expr *sgl_glsl_e_call(sgl_glsl_parser *p, const char *name, sgl_glsl_expr **args, int n, sgl_glsl_loc loc)
{
    for (int i = 0; i < n; i++)
        if (args[i]->type->base == SGL_GLSL_ERROR)
            return error_expr(p, loc);
    /* GLSL 1.10 keeps functions in their own name space; in 1.20 a
     * variable or struct of the same name in a nearer scope hides them. */
    int mask = SGL_GLSL_SYM_FUNC | (p->version >= 120 ? SGL_GLSL_SYM_VAR | SGL_GLSL_SYM_TYPE : 0);
    sgl_glsl_symbol *s = sgl_glsl_symbol_find(&p->syms, name, mask);
    if (!s || s->kind != SGL_GLSL_SYM_FUNC) {
        if (s)
            sgl_glsl_p_error(p, loc, "`%s' is not a function", name);
        else
            sgl_glsl_p_error(p, loc, "no function with name `%s'", name);
        return error_expr(p, loc);
    }
    /* Candidates: the overloads of the nearest scope that declares the
     * name. A shader's function hides the built-ins of that name (1.20
     * §4.2.2; Mesa does the same in 1.10), so declaring exp(float, float)
     * makes exp(float) unknown. */
    sgl_glsl_function *best = NULL;
    int best_score = 0, ties = 0;
    {
        sgl_glsl_symbol *sym = s;
        for (sgl_glsl_function *f = sym->ptr; f; f = f->next_overload) {
            int score = fit(p, f, args, n);
            if (score > best_score) {
                best = f;
                best_score = score;
                ties = 1;
            } else if (score && score == best_score && score == 1) {
                ties++;
            }
        }
    }
    if (!best) {
        char sig[512];
        int k = snprintf(sig, sizeof sig, "%s(", name);
        for (int i = 0; i < n && k < (int)sizeof sig - 100; i++) {
            char b[96];
            k += snprintf(sig + k, sizeof sig - (size_t)k, "%s%s", i ? ", " : "",
                          sgl_glsl_type_name(args[i]->type, b, sizeof b));
        }
        snprintf(sig + k, sizeof sig - (size_t)k, ")");
        sgl_glsl_p_error(p, loc, "no matching function for call to `%s'", sig);
        return error_expr(p, loc);
    }
    if (best_score == 1 && ties > 1) {
        sgl_glsl_p_error(p, loc, "call to `%s' is ambiguous", name);
        return error_expr(p, loc);
    }
    for (int i = 0; i < n; i++) {
        sgl_glsl_storage st = best->params[i]->storage;
        if (st == SGL_GLSL_STORAGE_OUT || st == SGL_GLSL_STORAGE_INOUT) {
            if (!sgl_glsl_check_lvalue(p, args[i], st == SGL_GLSL_STORAGE_OUT ? "out parameter" : "inout parameter"))
                return error_expr(p, loc);
        } else {
            args[i] = sgl_glsl_convert(p, args[i], best->params[i]->type);
        }
    }
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_CALL, best->return_type, loc, 0);
    e->args = args;
    e->arg_count = n;
    e->fn = best;
    if (best->builtin) {
        /* 1.20 §4.3.3: a built-in call with constant arguments is a
         * constant expression (1.10 has no such rule). */
        if (p->version >= 120 && all_constant(args, n))
            e->value = sgl_glsl_fold_builtin(p->a, best->name, best->return_type, values(p, args, n), n);
    } else {
        note_call(p, best, loc);
    }
    return e;
}
