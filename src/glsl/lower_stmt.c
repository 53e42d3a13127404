/* Statements (GLSL 1.20 §6): blocks, declarations, if/else, the loops in
 * the IR's recipe (glsl/ir.h: a loop whose condition breaks out, a for's
 * increment after the continue point), break/continue, return (main's
 * sgl_ir_return, an inlined function's break out of its wrapper loop) and
 * discard. */
#include "glsl/lower_internal.h"

bool sgl_lower_stmt_has_return(const sgl_glsl_stmt *s)
{
    if (!s)
        return false;
    if (s->kind == SGL_GLSL_STMT_RETURN)
        return true;
    for (int i = 0; i < s->body_count; i++)
        if (sgl_lower_stmt_has_return(s->body[i]))
            return true;
    return sgl_lower_stmt_has_return(s->then) || sgl_lower_stmt_has_return(s->otherwise) ||
           sgl_lower_stmt_has_return(s->init_stmt);
}

/* ---- which variables are indexed at run time ---- */

static const sgl_glsl_var *root_var(const sgl_glsl_expr *e)
{
    while (e && (e->kind == SGL_GLSL_EXPR_FIELD || e->kind == SGL_GLSL_EXPR_INDEX || e->kind == SGL_GLSL_EXPR_SWIZZLE))
        e = e->args[0];
    return e && e->kind == SGL_GLSL_EXPR_VAR ? e->var : NULL;
}

void sgl_lower_scan_expr(sgl_lower *L, const sgl_glsl_expr *e)
{
    if (!e)
        return;
    if (e->kind == SGL_GLSL_EXPR_INDEX && e->arg_count == 2 && !e->args[1]->value) {
        const sgl_glsl_var *v = root_var(e->args[0]);
        if (v)
            sgl_lower_map_put(L, &L->dyn_indexed, v, (void *)v);
    }
    for (int i = 0; i < e->arg_count; i++)
        sgl_lower_scan_expr(L, e->args[i]);
}

void sgl_lower_scan_stmt(sgl_lower *L, const sgl_glsl_stmt *s)
{
    if (!s)
        return;
    sgl_lower_scan_expr(L, s->expr);
    sgl_lower_scan_expr(L, s->cond);
    sgl_lower_scan_expr(L, s->init);
    sgl_lower_scan_stmt(L, s->init_stmt);
    sgl_lower_scan_stmt(L, s->then);
    sgl_lower_scan_stmt(L, s->otherwise);
    for (int i = 0; i < s->body_count; i++)
        sgl_lower_scan_stmt(L, s->body[i]);
}

/* ---- statements ---- */

static void declaration(sgl_lower *L, const sgl_glsl_stmt *s)
{
    const sgl_glsl_var *var = s->var;
    if (!var)
        return;
    if (var->storage == SGL_GLSL_STORAGE_CONST && var->value) {
        /* every use is folded; a run-time index reads the constant's registers */
        sgl_lower_value c;
        sgl_lower_const(L, var->value, &c);
        sgl_lower_map_put(L, &L->vars, var, sgl_lower_wrap_value(L, &c));
        return;
    }
    /* the initializer first: it cannot see the variable it initializes */
    sgl_lower_value init;
    if (s->init)
        sgl_lower_expr(L, s->init, &init);
    const sgl_glsl_type *t = s->init && var->type->base == SGL_GLSL_ARRAY && var->type->length == 0
                                 ? s->init->type
                                 : sgl_lower_sized_type(L, var);
    bool indexed = sgl_lower_map_get(&L->dyn_indexed, var) != NULL;
    if (s->init && !indexed && sgl_lower_fresh_value(s->init) && !sgl_lower_failed(L)) {
        /* vec3 t = a * b: t is the registers the product was computed in */
        sgl_lower_map_put(L, &L->vars, var, sgl_lower_wrap_value(L, &init));
        return;
    }
    sgl_lower_var *v = sgl_lower_new_local(L, t, indexed);
    sgl_lower_map_put(L, &L->vars, var, v);
    if (s->init) {
        sgl_lower_lval lv;
        sgl_lower_lval_whole(L, v, &lv);
        sgl_lower_write(L, &lv, &init);
    }
}

/* break(!cond): the loop's condition */
static void break_unless(sgl_lower *L, const sgl_glsl_expr *cond)
{
    if (!cond)
        return;
    if (cond->value) {
        if (!cond->value->v[0].b)
            sgl_ir_break(L->b, SGL_IR_NOREG);
        return;
    }
    sgl_ir_reg c = sgl_lower_cond(L, cond);
    sgl_ir_break(L->b, sgl_lower_op1(L, SGL_IR_BNOT, c));
}

/* A loop body; a return inside an inlined function's loop breaks out of
 * every loop up to the function's wrapper. */
static void loop_end(sgl_lower *L, const sgl_glsl_stmt *body)
{
    sgl_ir_endloop(L->b);
    if (!L->fn->is_main && L->fn->wrapped && sgl_lower_stmt_has_return(body))
        sgl_ir_break(L->b, L->fn->returned);
}

static void loop(sgl_lower *L, const sgl_glsl_stmt *s)
{
    switch (s->kind) {
    case SGL_GLSL_STMT_WHILE:
        sgl_ir_loop(L->b);
        if (s->init_stmt)
            sgl_lower_stmt(L, s->init_stmt); /* while (bool b = ...): once per test */
        break_unless(L, s->cond);
        sgl_lower_stmt(L, s->then);
        break;
    case SGL_GLSL_STMT_DO:
        sgl_ir_loop(L->b);
        sgl_lower_stmt(L, s->then);
        sgl_ir_continue_point(L->b); /* continue goes to the test */
        break_unless(L, s->cond);
        break;
    default: /* FOR */
        sgl_lower_stmt(L, s->init_stmt);
        sgl_ir_loop(L->b);
        break_unless(L, s->cond);
        sgl_lower_stmt(L, s->then);
        if (s->expr) {
            sgl_ir_continue_point(L->b);
            sgl_lower_discard_expr(L, s->expr);
        }
        break;
    }
    loop_end(L, s->then);
}

void sgl_lower_return_regs(sgl_lower *L, sgl_lower_fn *f)
{
    if (f->ret.reg)
        return;
    sgl_lower_var *ret = sgl_lower_new_local(L, f->fn->return_type, false);
    f->ret.type = f->fn->return_type;
    f->ret.n = ret->n;
    f->ret.reg = ret->reg;
    f->ret.sampler = -1;
}

static void return_stmt(sgl_lower *L, const sgl_glsl_stmt *s)
{
    sgl_lower_fn *f = L->fn;
    if (f->is_main) {
        if (s->expr) {
            sgl_lower_value drop;
            sgl_lower_expr(L, s->expr, &drop);
        }
        sgl_ir_return(L->b);
        return;
    }
    if (s->expr) {
        sgl_lower_value v;
        sgl_lower_expr(L, s->expr, &v);
        if (!f->ret.reg && !f->wrapped && sgl_lower_fresh_value(s->expr) && !sgl_lower_failed(L)) {
            f->ret = v; /* the body's one return: its value's own registers */
            f->ret.type = f->fn->return_type;
        } else {
            sgl_lower_return_regs(L, f);
            sgl_lower_lval lv;
            sgl_lower_lval_whole(L, sgl_lower_wrap_value(L, &f->ret), &lv);
            sgl_lower_write(L, &lv, &v);
        }
    }
    if (f->wrapped) {
        sgl_ir_mov(L->b, f->returned, sgl_ir_const_b(L->b, true));
        sgl_ir_break(L->b, SGL_IR_NOREG);
    }
}

void sgl_lower_stmt(sgl_lower *L, const sgl_glsl_stmt *s)
{
    if (!s || sgl_lower_failed(L))
        return;
    switch (s->kind) {
    case SGL_GLSL_STMT_EXPR:
        if (s->expr)
            sgl_lower_discard_expr(L, s->expr);
        return;
    case SGL_GLSL_STMT_DECL:
        declaration(L, s);
        return;
    case SGL_GLSL_STMT_BLOCK:
        for (int i = 0; i < s->body_count && !sgl_lower_failed(L); i++)
            sgl_lower_stmt(L, s->body[i]);
        return;
    case SGL_GLSL_STMT_IF:
        if (s->cond->value) {
            /* a constant condition: only the branch taken */
            sgl_lower_stmt(L, s->cond->value->v[0].b ? s->then : s->otherwise);
            return;
        }
        sgl_ir_if(L->b, sgl_lower_cond(L, s->cond));
        sgl_lower_stmt(L, s->then);
        if (s->otherwise) {
            sgl_ir_else(L->b);
            sgl_lower_stmt(L, s->otherwise);
        }
        sgl_ir_endif(L->b);
        return;
    case SGL_GLSL_STMT_WHILE:
    case SGL_GLSL_STMT_DO:
    case SGL_GLSL_STMT_FOR:
        loop(L, s);
        return;
    case SGL_GLSL_STMT_BREAK:
        sgl_ir_break(L->b, SGL_IR_NOREG);
        return;
    case SGL_GLSL_STMT_CONTINUE:
        sgl_ir_continue(L->b, SGL_IR_NOREG);
        return;
    case SGL_GLSL_STMT_RETURN:
        return_stmt(L, s);
        return;
    case SGL_GLSL_STMT_DISCARD:
        if (L->rq->stage == SGL_GLSL_STAGE_FRAGMENT)
            sgl_ir_discard(L->b, SGL_IR_NOREG);
        return;
    }
}
