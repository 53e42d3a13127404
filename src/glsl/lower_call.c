/* Calls (GLSL 1.20 §6.1): built-in functions through the library
 * (lower_builtin.c), user functions inlined. Arguments are evaluated once,
 * in order; `in` parameters are copies (or the argument's registers, when
 * the body never writes the parameter), out and inout ones are copied
 * back to their l-values after the body (§6.1.1: copy-in at the call,
 * copy-out at the return, left to right). A `return` that is not the
 * body's last statement runs in the IR's one-iteration loop (glsl/ir.h). */
#include "glsl/lower_internal.h"

/* Calls nested this deep (a checked program has no recursion, so only a
 * very long call chain gets here), and calls inlined in all: functions
 * calling others twice, 30 levels deep, would otherwise be a billion
 * copies. */
#define SGL_LOWER_INLINE_MAX 64
#define SGL_LOWER_INLINE_TOTAL 65536u

static void builtin_call(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    int n = e->arg_count;
    sgl_lower_value *args = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *args);
    for (int i = 0; i < n; i++)
        sgl_lower_expr(L, e->args[i], &args[i]);
    sgl_lower_value_init(L, out, e->type);
    if (sgl_lower_failed(L))
        return;
    if (!sgl_lower_builtin_call(L, e->fn, args, n, out) && !sgl_lower_failed(L))
        sgl_lower_error(L, "the built-in function `%s' cannot be run", e->fn->name);
}

/* The body needs the wrapper loop unless its only return is its last statement. */
static bool needs_wrapper(const sgl_glsl_stmt *body)
{
    if (!body)
        return false;
    if (body->kind != SGL_GLSL_STMT_BLOCK)
        return body->kind != SGL_GLSL_STMT_RETURN && sgl_lower_stmt_has_return(body);
    for (int i = 0; i < body->body_count; i++) {
        const sgl_glsl_stmt *s = body->body[i];
        bool last = i == body->body_count - 1;
        if (last && s && s->kind == SGL_GLSL_STMT_RETURN)
            return false;
        if (sgl_lower_stmt_has_return(s))
            return true;
    }
    return false;
}

void sgl_lower_function_body(sgl_lower *L, sgl_lower_fn *f, const sgl_glsl_stmt *body)
{
    f->outer = L->fn;
    L->fn = f;
    if (!f->is_main && needs_wrapper(body)) {
        f->wrapped = true;
        f->returned = sgl_lower_temp(L, SGL_IR_BOOL);
        sgl_ir_mov(L->b, f->returned, sgl_ir_const_b(L->b, false));
        sgl_ir_loop(L->b);
    }
    sgl_lower_stmt(L, body);
    if (f->wrapped) {
        sgl_ir_break(L->b, SGL_IR_NOREG);
        sgl_ir_endloop(L->b);
    }
    L->fn = f->outer;
}

/* v converted component-wise to type t (an out parameter's copy-out into
 * an argument of another base, §6.1's conversions). */
static void convert_to(sgl_lower *L, const sgl_lower_value *v, const sgl_glsl_type *t, sgl_lower_value *out)
{
    if (sgl_glsl_type_equal(v->type, t) || !sgl_glsl_type_is_basic(t)) {
        *out = *v;
        return;
    }
    sgl_lower_value_init(L, out, t);
    for (uint32_t i = 0; i < out->n && i < v->n; i++)
        out->reg[i] = sgl_lower_convert(L, v->reg[i], t->base);
}

/* The argument is (part of) a global the body could assign while it still
 * reads the parameter: such a parameter is a copy. */
static bool reads_writable_global(const sgl_glsl_expr *e)
{
    while (e->kind == SGL_GLSL_EXPR_FIELD || e->kind == SGL_GLSL_EXPR_INDEX || e->kind == SGL_GLSL_EXPR_SWIZZLE)
        e = e->args[0];
    if (e->kind != SGL_GLSL_EXPR_VAR || !e->var->global)
        return false;
    /* written in this shader, or a plain global another shader may write */
    return e->var->written || e->var->storage == SGL_GLSL_STORAGE_NONE;
}

/* An out/inout argument's run-time indices are read at the call (§6.1.1:
 * the l-value is evaluated once, before the body): the copy-out must not
 * see a body's writes to the index variable (f(i, v[i]) with i inout). */
static void freeze_indices(sgl_lower *L, sgl_lower_lval *lv)
{
    for (int t = 0; t < lv->ndyn && !sgl_lower_failed(L); t++) {
        sgl_ir_reg r = sgl_lower_temp(L, SGL_IR_INT);
        sgl_ir_mov(L->b, r, lv->dyn[t].index);
        lv->dyn[t].index = r;
    }
}

static void user_call(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    const sgl_glsl_function *fn = e->fn;
    if (!fn->defined || !fn->body)
        fn = L->rq->resolve ? L->rq->resolve(L->rq->user, fn) : NULL;
    sgl_lower_value_init(L, out, e->type);
    if (!fn || !fn->body) {
        sgl_lower_error(L, "function `%s' has no definition", e->fn->name);
        return;
    }
    if (fn->param_count != e->arg_count) {
        sgl_lower_error(L, "internal: call of `%s' with %d arguments", fn->name, e->arg_count);
        return;
    }
    if (L->inline_depth >= SGL_LOWER_INLINE_MAX) {
        sgl_lower_error(L, "function calls nested too deeply (`%s')", fn->name);
        return;
    }
    if (++L->inlined > SGL_LOWER_INLINE_TOTAL) {
        sgl_lower_error(L, "too many function calls to inline (`%s')", fn->name);
        return;
    }
    int n = e->arg_count;
    sgl_lower_value *in = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *in);
    sgl_lower_lval *ref = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *ref);
    /* arguments once, in order */
    for (int i = 0; i < n && !sgl_lower_failed(L); i++) {
        sgl_glsl_storage st = fn->params[i]->storage;
        if (st == SGL_GLSL_STORAGE_OUT || st == SGL_GLSL_STORAGE_INOUT) {
            if (!sgl_lower_access(L, e->args[i], &ref[i]))
                return;
            freeze_indices(L, &ref[i]);
            if (st == SGL_GLSL_STORAGE_INOUT)
                sgl_lower_read(L, &ref[i], &in[i]);
        } else {
            sgl_lower_expr(L, e->args[i], &in[i]);
        }
    }
    if (sgl_lower_failed(L))
        return;
    /* the parameters */
    sgl_lower_var **param = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *param);
    for (int i = 0; i < n; i++) {
        const sgl_glsl_var *pv = fn->params[i];
        bool indexed = sgl_lower_map_get(&L->dyn_indexed, pv) != NULL;
        bool copy_in = pv->storage != SGL_GLSL_STORAGE_OUT;
        if (copy_in && !pv->written && !indexed && pv->storage != SGL_GLSL_STORAGE_INOUT &&
            !reads_writable_global(e->args[i])) {
            param[i] = sgl_lower_wrap_value(L, &in[i]); /* read-only: the argument's registers */
        } else {
            param[i] = sgl_lower_new_local(L, pv->type, indexed);
            if (copy_in) {
                sgl_lower_lval lv;
                sgl_lower_lval_whole(L, param[i], &lv);
                sgl_lower_write(L, &lv, &in[i]);
            }
        }
        sgl_lower_map_put(L, &L->vars, pv, param[i]);
    }
    /* the return value's registers come with the first return (lower_stmt.c) */
    sgl_lower_fn f = {.fn = fn, .returned = SGL_IR_NOREG};
    f.ret.type = fn->return_type;
    f.ret.sampler = -1;
    L->inline_depth++;
    sgl_lower_function_body(L, &f, fn->body);
    L->inline_depth--;
    /* copy-out, left to right */
    for (int i = 0; i < n && !sgl_lower_failed(L); i++) {
        sgl_glsl_storage st = fn->params[i]->storage;
        if (st != SGL_GLSL_STORAGE_OUT && st != SGL_GLSL_STORAGE_INOUT)
            continue;
        sgl_lower_lval lv;
        sgl_lower_value v, conv;
        sgl_lower_lval_whole(L, param[i], &lv);
        sgl_lower_read(L, &lv, &v);
        convert_to(L, &v, ref[i].type, &conv);
        sgl_lower_write(L, &ref[i], &conv);
    }
    if (fn->return_type->base == SGL_GLSL_VOID)
        return;
    if (!f.ret.reg)
        sgl_lower_return_regs(L, &f); /* no return reached: a value never written (0) */
    *out = f.ret;
}

void sgl_lower_call(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    if (e->fn && e->fn->builtin)
        builtin_call(L, e, out);
    else if (e->fn)
        user_call(L, e, out);
    else {
        sgl_lower_error(L, "internal: a call without its function");
        sgl_lower_value_init(L, out, e->type);
    }
}
