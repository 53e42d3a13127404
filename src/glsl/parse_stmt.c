/* Statements (GLSL 1.20 §6, grammar §9): compound statements with their
 * scopes, selection, iteration with its condition rules, jumps. */
#include <string.h>

#include "glsl/const_value.h"
#include "glsl/parser.h"

static sgl_glsl_stmt *new_stmt(sgl_glsl_parser *p, sgl_glsl_stmt_kind kind, sgl_glsl_loc loc)
{
    sgl_glsl_stmt *s = sgl_glsl_alloc(p->a, sizeof *s);
    s->kind = kind;
    s->loc = loc;
    return s;
}

/* §6.2, §6.3: conditions are scalar booleans. */
static sgl_glsl_expr *condition(sgl_glsl_parser *p, sgl_glsl_expr *e, const char *what)
{
    if (e->type->base != SGL_GLSL_ERROR && e->type != sgl_glsl_type_scalar(SGL_GLSL_BOOL))
        sgl_glsl_p_error(p, e->loc, "the condition of %s must be a scalar boolean", what);
    return e;
}

/* The value of an if's condition when it is known without being a
 * constant expression: pow(x, 0.0) and pow(1.0, x) are 1 for any x (§8.2
 * leaves x < 0 undefined), compared with constants (piglit
 * glsl-const-folding-01). */
static const sgl_glsl_const *known_value(sgl_glsl_parser *p, const sgl_glsl_expr *e)
{
    if (e->value)
        return e->value;
    if (e->kind == SGL_GLSL_EXPR_CALL && e->fn && e->fn->builtin && !strcmp(e->fn->name, "pow") &&
        e->arg_count == 2 && e->type == sgl_glsl_type_scalar(SGL_GLSL_FLOAT)) {
        const sgl_glsl_const *x = e->args[0]->value, *y = e->args[1]->value;
        bool pure = (x || e->args[0]->kind == SGL_GLSL_EXPR_VAR) && (y || e->args[1]->kind == SGL_GLSL_EXPR_VAR);
        if (pure && ((y && y->v[0].f == 0.0f) || (x && x->v[0].f == 1.0f)))
            return sgl_glsl_const_float(p->a, 1.0f);
    }
    if (e->kind == SGL_GLSL_EXPR_BINARY) {
        const sgl_glsl_const *x = known_value(p, e->args[0]), *y = x ? known_value(p, e->args[1]) : NULL;
        if (x && y)
            return sgl_glsl_const_binary(p->a, e->op, e->type, x, y);
    }
    return NULL;
}

sgl_glsl_stmt *sgl_glsl_p_compound(sgl_glsl_parser *p, bool new_scope)
{
    const sgl_glsl_token *lb = sgl_glsl_p_expect(p, T_LBRACE);
    sgl_glsl_stmt *s = new_stmt(p, SGL_GLSL_STMT_BLOCK, lb->loc);
    sgl_glsl_ptrvec body = {0};
    if (new_scope)
        sgl_glsl_scope_push(&p->syms);
    while (sgl_glsl_p_peek(p, 0)->kind != T_RBRACE) {
        if (sgl_glsl_p_peek(p, 0)->kind == T_EOF)
            sgl_glsl_p_syntax_error(p, sgl_glsl_p_peek(p, 0));
        sgl_glsl_ptrvec_push(p->a, &body, sgl_glsl_p_statement(p));
    }
    sgl_glsl_p_next(p);
    if (new_scope)
        sgl_glsl_scope_pop(&p->syms);
    s->body = (sgl_glsl_stmt **)body.v;
    s->body_count = body.n;
    return s;
}

/* A loop or if body that is not a compound statement still gets its own
 * scope (§6.3: "int i" in a body cannot leak). */
static sgl_glsl_stmt *sub_statement(sgl_glsl_parser *p)
{
    sgl_glsl_scope_push(&p->syms);
    sgl_glsl_stmt *s = sgl_glsl_p_statement(p);
    sgl_glsl_scope_pop(&p->syms);
    return s;
}

/* A loop body shares the scope of the loop's init and condition
 * declarations, a compound body too: "while (bool i = true) float i;" and
 * "for (int i = 0;;) { int i; }" redeclare i (Mesa; piglit loop-05). The
 * caller pushed that scope. */
static sgl_glsl_stmt *loop_body(sgl_glsl_parser *p)
{
    p->loop_depth++;
    sgl_glsl_stmt *s;
    if (sgl_glsl_p_peek(p, 0)->kind == T_LBRACE) {
        sgl_glsl_p_enter(p, sgl_glsl_p_peek(p, 0)->loc);
        s = sgl_glsl_p_compound(p, false);
        sgl_glsl_p_leave(p);
    } else {
        s = sgl_glsl_p_statement(p);
    }
    p->loop_depth--;
    return s;
}

/* while/for conditions: an expression or "type name = init" (§6.3). */
static sgl_glsl_stmt *cond_or_decl(sgl_glsl_parser *p, sgl_glsl_expr **cond, const char *what)
{
    if (sgl_glsl_p_at_declaration(p)) {
        sgl_glsl_stmt *d = sgl_glsl_p_condition_declaration(p);
        *cond = condition(p, sgl_glsl_e_var(p, d->var, d->loc), what);
        return d;
    }
    *cond = condition(p, sgl_glsl_p_expression(p), what);
    return NULL;
}

static sgl_glsl_stmt *statement(sgl_glsl_parser *p)
{
    const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
    sgl_glsl_stmt *s;
    switch (t->kind) {
    case T_LBRACE:
        return sgl_glsl_p_compound(p, true);
    case T_SEMICOLON:
        sgl_glsl_p_next(p);
        return new_stmt(p, SGL_GLSL_STMT_EXPR, t->loc);
    case T_IF:
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_IF, t->loc);
        sgl_glsl_p_expect(p, T_LPAREN);
        s->cond = condition(p, sgl_glsl_p_expression(p), "if");
        sgl_glsl_p_expect(p, T_RPAREN);
        /* a known condition: lowering takes one branch, and the calls in
         * the other need no definition */
        const sgl_glsl_const *known =
            s->cond->type == sgl_glsl_type_scalar(SGL_GLSL_BOOL) ? known_value(p, s->cond) : NULL;
        if (known)
            s->cond->value = known;
        int dead_then = known && !known->v[0].b, dead_else = known && known->v[0].b;
        p->dead_code += dead_then;
        s->then = sub_statement(p);
        p->dead_code -= dead_then;
        if (sgl_glsl_p_accept(p, T_ELSE)) {
            p->dead_code += dead_else;
            s->otherwise = sub_statement(p);
            p->dead_code -= dead_else;
        }
        return s;
    case T_WHILE:
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_WHILE, t->loc);
        sgl_glsl_scope_push(&p->syms);
        sgl_glsl_p_expect(p, T_LPAREN);
        s->init_stmt = cond_or_decl(p, &s->cond, "while");
        sgl_glsl_p_expect(p, T_RPAREN);
        s->then = loop_body(p);
        sgl_glsl_scope_pop(&p->syms);
        return s;
    case T_DO:
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_DO, t->loc);
        sgl_glsl_scope_push(&p->syms);
        s->then = loop_body(p);
        sgl_glsl_scope_pop(&p->syms);
        sgl_glsl_p_expect(p, T_WHILE);
        sgl_glsl_p_expect(p, T_LPAREN);
        s->cond = condition(p, sgl_glsl_p_expression(p), "do-while");
        sgl_glsl_p_expect(p, T_RPAREN);
        sgl_glsl_p_expect(p, T_SEMICOLON);
        return s;
    case T_FOR:
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_FOR, t->loc);
        sgl_glsl_scope_push(&p->syms);
        sgl_glsl_p_expect(p, T_LPAREN);
        /* for-init-statement: an expression or a declaration statement */
        if (sgl_glsl_p_at_declaration(p)) {
            s->init_stmt = sgl_glsl_p_local_declaration(p);
        } else {
            sgl_glsl_stmt *e = new_stmt(p, SGL_GLSL_STMT_EXPR, sgl_glsl_p_peek(p, 0)->loc);
            if (sgl_glsl_p_peek(p, 0)->kind != T_SEMICOLON)
                e->expr = sgl_glsl_p_expression(p);
            sgl_glsl_p_expect(p, T_SEMICOLON);
            s->init_stmt = e;
        }
        {
            sgl_glsl_stmt *cd = NULL;
            if (sgl_glsl_p_peek(p, 0)->kind != T_SEMICOLON)
                cd = cond_or_decl(p, &s->cond, "for");
            if (cd) {
                /* keep both the init and the condition's declaration */
                sgl_glsl_stmt *blk = new_stmt(p, SGL_GLSL_STMT_BLOCK, s->init_stmt->loc);
                blk->body = sgl_glsl_alloc(p->a, 2 * sizeof *blk->body);
                blk->body[0] = s->init_stmt;
                blk->body[1] = cd;
                blk->body_count = 2;
                s->init_stmt = blk;
            }
        }
        sgl_glsl_p_expect(p, T_SEMICOLON);
        if (sgl_glsl_p_peek(p, 0)->kind != T_RPAREN)
            s->expr = sgl_glsl_p_expression(p);
        sgl_glsl_p_expect(p, T_RPAREN);
        s->then = loop_body(p);
        sgl_glsl_scope_pop(&p->syms);
        return s;
    case T_BREAK:
    case T_CONTINUE:
        sgl_glsl_p_next(p);
        s = new_stmt(p, t->kind == T_BREAK ? SGL_GLSL_STMT_BREAK : SGL_GLSL_STMT_CONTINUE, t->loc);
        if (!p->loop_depth)
            sgl_glsl_p_error(p, t->loc, "`%s' may only appear in a loop", t->kind == T_BREAK ? "break" : "continue");
        sgl_glsl_p_expect(p, T_SEMICOLON);
        return s;
    case T_DISCARD:
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_DISCARD, t->loc);
        if (p->stage != 1)
            sgl_glsl_p_error(p, t->loc, "`discard' may only appear in a fragment shader");
        sgl_glsl_p_expect(p, T_SEMICOLON);
        return s;
    case T_RETURN: {
        sgl_glsl_p_next(p);
        s = new_stmt(p, SGL_GLSL_STMT_RETURN, t->loc);
        if (sgl_glsl_p_peek(p, 0)->kind != T_SEMICOLON)
            s->expr = sgl_glsl_p_expression(p);
        sgl_glsl_p_expect(p, T_SEMICOLON);
        const sgl_glsl_type *rt = p->fn->return_type;
        p->fn_has_return = true;
        char b1[96], b2[96];
        if (!s->expr) {
            if (rt->base != SGL_GLSL_VOID)
                sgl_glsl_p_error(p, t->loc, "`return' with no value in function `%s' returning %s", p->fn->name,
                                 sgl_glsl_type_name(rt, b1, sizeof b1));
        } else if (s->expr->type->base != SGL_GLSL_ERROR) {
            if (rt->base == SGL_GLSL_VOID)
                sgl_glsl_p_error(p, t->loc, "`return' with a value in void function `%s'", p->fn->name);
            else if (!sgl_glsl_type_equal(s->expr->type, rt))
                /* §6.4: the type must match exactly (no conversion). */
                sgl_glsl_p_error(p, t->loc, "`return' of %s in function `%s' returning %s",
                                 sgl_glsl_type_name(s->expr->type, b2, sizeof b2), p->fn->name,
                                 sgl_glsl_type_name(rt, b1, sizeof b1));
        }
        return s;
    }
    default:
        break;
    }
    if (sgl_glsl_p_precision_statement(p))
        return new_stmt(p, SGL_GLSL_STMT_BLOCK, t->loc); /* declares nothing (GLSL ES 1.00 §4.5.3) */
    if (sgl_glsl_p_at_declaration(p))
        return sgl_glsl_p_local_declaration(p);
    s = new_stmt(p, SGL_GLSL_STMT_EXPR, t->loc);
    s->expr = sgl_glsl_p_expression(p);
    sgl_glsl_p_expect(p, T_SEMICOLON);
    return s;
}

sgl_glsl_stmt *sgl_glsl_p_statement(sgl_glsl_parser *p)
{
    sgl_glsl_p_enter(p, sgl_glsl_p_peek(p, 0)->loc);
    sgl_glsl_stmt *s = statement(p);
    sgl_glsl_p_leave(p);
    return s;
}
