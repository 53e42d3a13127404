/* Types and checks of operators, indexing, field selection and assignment
 * (GLSL 1.20 §5.5-§5.11, 1.10 likewise), with constant folding through
 * const_value.c when the operands are constant expressions (§4.3.3). */
#include <string.h>

#include "glsl/parser.h"

static bool is_error(const sgl_glsl_expr *e)
{
    return e->type->base == SGL_GLSL_ERROR;
}

static char *tname(const sgl_glsl_type *t, char *buf)
{
    return (char *)sgl_glsl_type_name(t, buf, 96);
}

sgl_glsl_expr *sgl_glsl_e_new(sgl_glsl_parser *p, sgl_glsl_expr_kind kind, const sgl_glsl_type *t, sgl_glsl_loc loc,
                              int nargs)
{
    sgl_glsl_expr *e = sgl_glsl_alloc(p->a, sizeof *e);
    e->kind = kind;
    e->type = t;
    e->loc = loc;
    e->arg_count = nargs;
    if (nargs)
        e->args = sgl_glsl_alloc(p->a, (size_t)nargs * sizeof *e->args);
    return e;
}

static sgl_glsl_expr *error_expr(sgl_glsl_parser *p, sgl_glsl_loc loc)
{
    return sgl_glsl_e_new(p, SGL_GLSL_EXPR_CONST, &sgl_glsl_type_error, loc, 0);
}

sgl_glsl_expr *sgl_glsl_e_const(sgl_glsl_parser *p, const sgl_glsl_const *c, sgl_glsl_loc loc)
{
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_CONST, c->type, loc, 0);
    e->value = c;
    return e;
}

sgl_glsl_expr *sgl_glsl_e_var(sgl_glsl_parser *p, sgl_glsl_var *v, sgl_glsl_loc loc)
{
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_VAR, v->type, loc, 0);
    e->var = v;
    if (v->storage == SGL_GLSL_STORAGE_CONST)
        e->value = v->value;
    if (v->builtin && !v->read && !v->written)
        sgl_glsl_ptrvec_push(p->a, &p->builtin_vars, v);
    v->read = true;
    return e;
}

bool sgl_glsl_can_convert(const sgl_glsl_parser *p, const sgl_glsl_type *from, const sgl_glsl_type *to)
{
    if (sgl_glsl_type_equal(from, to))
        return true;
    return p->version >= 120 && from->base == SGL_GLSL_INT && to->base == SGL_GLSL_FLOAT && from->cols == to->cols &&
           from->rows == to->rows;
}

sgl_glsl_expr *sgl_glsl_convert(sgl_glsl_parser *p, sgl_glsl_expr *e, const sgl_glsl_type *t)
{
    if (sgl_glsl_type_equal(e->type, t) || is_error(e))
        return e;
    sgl_glsl_expr *c = sgl_glsl_e_new(p, SGL_GLSL_EXPR_CONVERT, t, e->loc, 1);
    c->args[0] = e;
    if (e->value)
        c->value = sgl_glsl_const_convert(p->a, e->value, t);
    return c;
}

/* Operands of a whole-value operation (arrays, structs, samplers and void
 * take part only in the operations that say so). */
static bool plain_operand(const sgl_glsl_expr *e)
{
    return sgl_glsl_type_is_basic(e->type);
}

static const char *op_spelling(sgl_glsl_op op)
{
    switch (op) {
    case SGL_GLSL_OP_NEG: return "-";
    case SGL_GLSL_OP_POS: return "+";
    case SGL_GLSL_OP_NOT: return "!";
    case SGL_GLSL_OP_PREINC: case SGL_GLSL_OP_POSTINC: return "++";
    case SGL_GLSL_OP_PREDEC: case SGL_GLSL_OP_POSTDEC: return "--";
    default: return "?";
    }
}

sgl_glsl_expr *sgl_glsl_e_unary(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *x, sgl_glsl_loc loc)
{
    if (is_error(x))
        return x;
    char b1[96];
    bool ok;
    if (op == SGL_GLSL_OP_NOT)
        ok = x->type == sgl_glsl_type_scalar(SGL_GLSL_BOOL);
    else
        ok = plain_operand(x) && sgl_glsl_type_is_numeric(x->type);
    if (!ok) {
        sgl_glsl_p_error(p, loc, "operand of unary `%s' has invalid type %s", op_spelling(op), tname(x->type, b1));
        return error_expr(p, loc);
    }
    bool incdec = op == SGL_GLSL_OP_PREINC || op == SGL_GLSL_OP_PREDEC || op == SGL_GLSL_OP_POSTINC ||
                  op == SGL_GLSL_OP_POSTDEC;
    if (incdec && !sgl_glsl_check_lvalue(p, x, op_spelling(op)))
        return error_expr(p, loc);
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_UNARY, x->type, loc, 1);
    e->op = op;
    e->args[0] = x;
    if (!incdec && x->value)
        e->value = sgl_glsl_const_unary(p->a, op, e->type, x->value);
    return e;
}

/* 1.20 §4.1.10: in a binary arithmetic or comparison, an int operand next
 * to a float one is converted. */
static void balance(sgl_glsl_parser *p, sgl_glsl_expr **x, sgl_glsl_expr **y)
{
    if (p->version < 120)
        return;
    const sgl_glsl_type *a = (*x)->type, *b = (*y)->type;
    if (a->base == SGL_GLSL_INT && b->base == SGL_GLSL_FLOAT)
        *x = sgl_glsl_convert(p, *x, sgl_glsl_type_with_base(a, SGL_GLSL_FLOAT));
    else if (a->base == SGL_GLSL_FLOAT && b->base == SGL_GLSL_INT)
        *y = sgl_glsl_convert(p, *y, sgl_glsl_type_with_base(b, SGL_GLSL_FLOAT));
}

/* The result type of arithmetic x op y (§5.9), NULL when invalid. */
static const sgl_glsl_type *arith_type(sgl_glsl_op op, const sgl_glsl_type *a, const sgl_glsl_type *b)
{
    if (!sgl_glsl_type_is_numeric(a) || !sgl_glsl_type_is_numeric(b) || a->base != b->base)
        return NULL;
    if (op == SGL_GLSL_OP_MUL && (sgl_glsl_type_is_matrix(a) || sgl_glsl_type_is_matrix(b)) &&
        !sgl_glsl_type_is_scalar(a) && !sgl_glsl_type_is_scalar(b)) {
        /* Linear algebra: a's columns meet b's rows. A vector on the
         * left is a row vector, on the right a column vector. */
        if (sgl_glsl_type_is_matrix(a) && sgl_glsl_type_is_matrix(b))
            return a->cols == b->rows ? sgl_glsl_type_basic(SGL_GLSL_FLOAT, b->cols, a->rows) : NULL;
        if (sgl_glsl_type_is_matrix(a))
            return a->cols == b->rows ? sgl_glsl_type_vector(SGL_GLSL_FLOAT, a->rows) : NULL;
        return a->rows == b->rows ? sgl_glsl_type_vector(SGL_GLSL_FLOAT, b->cols) : NULL;
    }
    if (sgl_glsl_type_is_scalar(a))
        return b;
    if (sgl_glsl_type_is_scalar(b))
        return a;
    return a == b ? a : NULL;
}

sgl_glsl_expr *sgl_glsl_e_binary(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *x, sgl_glsl_expr *y,
                                 sgl_glsl_loc loc, const char *spelling)
{
    if (is_error(x) || is_error(y))
        return error_expr(p, loc);
    char b1[96], b2[96];
    const sgl_glsl_type *rt = NULL;
    const sgl_glsl_type *boolean = sgl_glsl_type_scalar(SGL_GLSL_BOOL);
    switch (op) {
    case SGL_GLSL_OP_ADD:
    case SGL_GLSL_OP_SUB:
    case SGL_GLSL_OP_MUL:
    case SGL_GLSL_OP_DIV:
        if (plain_operand(x) && plain_operand(y)) {
            balance(p, &x, &y);
            rt = arith_type(op, x->type, y->type);
        }
        break;
    case SGL_GLSL_OP_LT:
    case SGL_GLSL_OP_GT:
    case SGL_GLSL_OP_LE:
    case SGL_GLSL_OP_GE:
        if (plain_operand(x) && plain_operand(y)) {
            balance(p, &x, &y);
            if (sgl_glsl_type_is_scalar(x->type) && x->type == y->type && sgl_glsl_type_is_numeric(x->type))
                rt = boolean;
        }
        break;
    case SGL_GLSL_OP_EQ:
    case SGL_GLSL_OP_NE: {
        /* §5.9: any type but samplers; whole arrays only in 1.20 (and
         * sized, as their size is part of the type). A struct holding an
         * array compares in 1.10 too, as Mesa has it. */
        if (plain_operand(x) && plain_operand(y))
            balance(p, &x, &y);
        const sgl_glsl_type *t = x->type;
        bool ok = sgl_glsl_type_equal(t, y->type) && t->base != SGL_GLSL_VOID && !sgl_glsl_type_contains_sampler(t);
        if (ok && t->base == SGL_GLSL_ARRAY && (p->version < 120 || t->length == 0))
            ok = false;
        if (ok)
            rt = boolean;
        break;
    }
    case SGL_GLSL_OP_AND:
    case SGL_GLSL_OP_OR:
    case SGL_GLSL_OP_XOR:
        if (x->type == boolean && y->type == boolean)
            rt = boolean;
        break;
    default:
        break;
    }
    if (!rt) {
        sgl_glsl_p_error(p, loc, "operands of `%s' have invalid types %s and %s", spelling, tname(x->type, b1),
                         tname(y->type, b2));
        return error_expr(p, loc);
    }
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_BINARY, rt, loc, 2);
    e->op = op;
    e->args[0] = x;
    e->args[1] = y;
    if (x->value && y->value)
        e->value = sgl_glsl_const_binary(p->a, op, rt, x->value, y->value);
    return e;
}

static sgl_glsl_var *root_var(sgl_glsl_expr *x)
{
    while (x->kind == SGL_GLSL_EXPR_FIELD || x->kind == SGL_GLSL_EXPR_INDEX || x->kind == SGL_GLSL_EXPR_SWIZZLE)
        x = x->args[0];
    return x->kind == SGL_GLSL_EXPR_VAR ? x->var : NULL;
}

bool sgl_glsl_check_lvalue(sgl_glsl_parser *p, sgl_glsl_expr *x, const char *what)
{
    if (is_error(x))
        return false;
    for (sgl_glsl_expr *e = x; e->kind != SGL_GLSL_EXPR_VAR; e = e->args[0]) {
        if (e->kind == SGL_GLSL_EXPR_SWIZZLE) {
            for (int i = 0; i < e->swizzle_count; i++)
                for (int j = 0; j < i; j++)
                    if (e->swizzle[i] == e->swizzle[j]) {
                        sgl_glsl_p_error(p, x->loc, "invalid l-value in %s: a swizzle with repeated components",
                                         what);
                        return false;
                    }
        } else if (e->kind != SGL_GLSL_EXPR_FIELD && e->kind != SGL_GLSL_EXPR_INDEX) {
            sgl_glsl_p_error(p, x->loc, "invalid l-value in %s", what);
            return false;
        }
    }
    sgl_glsl_var *v = root_var(x);
    const char *why = NULL;
    switch (v->storage) {
    case SGL_GLSL_STORAGE_CONST:
    case SGL_GLSL_STORAGE_CONST_IN: why = "read-only variable"; break;
    case SGL_GLSL_STORAGE_UNIFORM: why = "uniform"; break;
    case SGL_GLSL_STORAGE_ATTRIBUTE: why = "attribute"; break;
    case SGL_GLSL_STORAGE_VARYING:
        /* §4.3.6: varyings are read-only in the fragment shader. */
        if (p->stage == 1)
            why = "varying in a fragment shader";
        break;
    default: break;
    }
    if (why) {
        sgl_glsl_p_error(p, x->loc, "invalid l-value in %s: `%s' is a %s", what, v->name, why);
        return false;
    }
    if (v->builtin && !v->read && !v->written)
        sgl_glsl_ptrvec_push(p->a, &p->builtin_vars, v);
    v->written = true;
    if (v->builtin && !strcmp(v->name, "gl_FragColor") && !p->frag_color_written) {
        p->frag_color_written = true;
        p->frag_color_loc = x->loc;
    }
    if (v->storage == SGL_GLSL_STORAGE_FRAG_OUT && !p->frag_out_written) {
        p->frag_out_written = true;
        p->frag_out_loc = x->loc;
    }
    if (v->builtin && !strcmp(v->name, "gl_FragData") && !p->frag_data_written) {
        p->frag_data_written = true;
        p->frag_data_loc = x->loc;
    }
    return true;
}

sgl_glsl_expr *sgl_glsl_e_assign(sgl_glsl_parser *p, sgl_glsl_op op, sgl_glsl_expr *l, sgl_glsl_expr *r,
                                 sgl_glsl_loc loc, const char *spelling)
{
    if (is_error(l) || is_error(r))
        return error_expr(p, loc);
    char b1[96], b2[96];
    if (l->type->base == SGL_GLSL_ARRAY && p->version < 120) {
        /* GLSL 1.10 §5.8: arrays are assigned element by element only. */
        sgl_glsl_p_error(p, loc, "whole arrays cannot be assigned in GLSL 1.10");
        return error_expr(p, loc);
    }
    if (l->type->base == SGL_GLSL_ARRAY && l->type->length == 0) {
        sgl_glsl_p_error(p, loc, "an unsized array cannot be assigned");
        return error_expr(p, loc);
    }
    const sgl_glsl_type *lt = l->type;
    if (op != SGL_GLSL_OP_NONE) {
        sgl_glsl_expr *rr = r;
        if (plain_operand(l) && plain_operand(r) && p->version >= 120 && lt->base == SGL_GLSL_FLOAT &&
            r->type->base == SGL_GLSL_INT)
            rr = sgl_glsl_convert(p, r, sgl_glsl_type_with_base(r->type, SGL_GLSL_FLOAT));
        const sgl_glsl_type *rt = plain_operand(l) && plain_operand(rr) ? arith_type(op, lt, rr->type) : NULL;
        if (!rt || rt != lt) {
            sgl_glsl_p_error(p, loc, "operands of `%s' have invalid types %s and %s", spelling, tname(lt, b1),
                             tname(r->type, b2));
            return error_expr(p, loc);
        }
        r = rr;
    } else {
        if (lt->base == SGL_GLSL_VOID || lt->base == SGL_GLSL_SAMPLER || !sgl_glsl_can_convert(p, r->type, lt)) {
            sgl_glsl_p_error(p, loc, "cannot assign %s to %s", tname(r->type, b2), tname(lt, b1));
            return error_expr(p, loc);
        }
        r = sgl_glsl_convert(p, r, lt);
    }
    if (!sgl_glsl_check_lvalue(p, l, "assignment"))
        return error_expr(p, loc);
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_ASSIGN, lt, loc, 2);
    e->op = op;
    e->args[0] = l;
    e->args[1] = r;
    return e;
}

sgl_glsl_expr *sgl_glsl_e_cond(sgl_glsl_parser *p, sgl_glsl_expr *c, sgl_glsl_expr *x, sgl_glsl_expr *y,
                               sgl_glsl_loc loc)
{
    if (is_error(c) || is_error(x) || is_error(y))
        return error_expr(p, loc);
    char b1[96], b2[96];
    if (c->type != sgl_glsl_type_scalar(SGL_GLSL_BOOL)) {
        sgl_glsl_p_error(p, c->loc, "the condition of `?:' must be a scalar bool");
        return error_expr(p, loc);
    }
    if (plain_operand(x) && plain_operand(y))
        balance(p, &x, &y);
    if (!sgl_glsl_type_equal(x->type, y->type) || x->type->base == SGL_GLSL_SAMPLER) {
        sgl_glsl_p_error(p, loc, "the operands of `?:' have different types %s and %s", tname(x->type, b1),
                         tname(y->type, b2));
        return error_expr(p, loc);
    }
    if (sgl_glsl_type_contains_array(x->type) && p->version < 120) {
        /* GLSL 1.10 §5.7: only array elements are operands. */
        sgl_glsl_p_error(p, loc, "whole arrays cannot be operands of `?:' in GLSL 1.10");
        return error_expr(p, loc);
    }
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_COND, x->type, loc, 3);
    e->args[0] = c;
    e->args[1] = x;
    e->args[2] = y;
    if (c->value && x->value && y->value)
        e->value = c->value->v[0].b ? x->value : y->value;
    return e;
}

sgl_glsl_expr *sgl_glsl_e_comma(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_expr *y, sgl_glsl_loc loc)
{
    if (is_error(x) || is_error(y))
        return error_expr(p, loc);
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_COMMA, y->type, loc, 2);
    e->args[0] = x;
    e->args[1] = y;
    if (x->value && y->value)
        e->value = y->value;
    return e;
}

sgl_glsl_expr *sgl_glsl_e_index(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_expr *i, sgl_glsl_loc loc)
{
    if (is_error(x) || is_error(i))
        return error_expr(p, loc);
    char b1[96];
    if (i->type != sgl_glsl_type_scalar(SGL_GLSL_INT)) {
        sgl_glsl_p_error(p, i->loc, "array index must be an integer scalar, not %s", tname(i->type, b1));
        return error_expr(p, loc);
    }
    const sgl_glsl_type *t = x->type, *rt;
    int bound;
    if (t->base == SGL_GLSL_ARRAY) {
        rt = t->elem;
        bound = t->length;
    } else if (sgl_glsl_type_is_matrix(t)) {
        rt = sgl_glsl_type_column(t);
        bound = t->cols;
    } else if (sgl_glsl_type_is_vector(t)) {
        rt = sgl_glsl_type_scalar(t->base);
        bound = t->rows;
    } else {
        sgl_glsl_p_error(p, loc, "cannot index a value of type %s", tname(t, b1));
        return error_expr(p, loc);
    }
    sgl_glsl_var *v = x->kind == SGL_GLSL_EXPR_VAR ? x->var : NULL;
    if (v && v->builtin && bound && t->base == SGL_GLSL_ARRAY) {
        int used = i->value ? i->value->v[0].i + 1 : bound;
        if (used > v->used_elements && used <= bound)
            v->used_elements = used;
    }
    if (i->value) {
        int k = i->value->v[0].i;
        if (k < 0) {
            sgl_glsl_p_error(p, i->loc, "index %d is negative", k);
            return error_expr(p, loc);
        }
        if (bound && k >= bound) {
            sgl_glsl_p_error(p, i->loc, "index %d is out of bounds of %s", k, tname(t, b1));
            return error_expr(p, loc);
        }
        if (!bound && v) {
            if (v->size_limit && k >= v->size_limit) {
                sgl_glsl_p_error(p, i->loc, "index %d is out of bounds of `%s' (at most %d elements)", k, v->name,
                                 v->size_limit);
                return error_expr(p, loc);
            }
            if (k > v->max_index)
                v->max_index = k;
        }
    } else if (!bound) {
        /* §4.1.9: an unsized array is indexed by constants only. */
        sgl_glsl_p_error(p, i->loc, "an unsized array can only be indexed by a constant expression");
        return error_expr(p, loc);
    }
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_INDEX, rt, loc, 2);
    e->args[0] = x;
    e->args[1] = i;
    if (x->value && i->value)
        e->value = sgl_glsl_const_slice(p->a, x->value, i->value->v[0].i * sgl_glsl_type_components(rt), rt);
    return e;
}

static int swizzle_comp(char c, int *set)
{
    static const char *const sets[3] = {"xyzw", "rgba", "stpq"};
    for (int s = 0; s < 3; s++) {
        const char *at = strchr(sets[s], c);
        if (at && c) {
            *set = s;
            return (int)(at - sets[s]);
        }
    }
    return -1;
}

sgl_glsl_expr *sgl_glsl_e_field(sgl_glsl_parser *p, sgl_glsl_expr *x, const char *name, sgl_glsl_loc loc)
{
    if (is_error(x))
        return x;
    char b1[96];
    const sgl_glsl_type *t = x->type;
    if (t->base == SGL_GLSL_STRUCT) {
        for (int i = 0; i < t->field_count; i++)
            if (!strcmp(t->fields[i].name, name)) {
                sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_FIELD, t->fields[i].type, loc, 1);
                e->args[0] = x;
                e->field = i;
                if (x->value)
                    e->value = sgl_glsl_const_slice(p->a, x->value, sgl_glsl_type_field_offset(t, i),
                                                    t->fields[i].type);
                return e;
            }
        sgl_glsl_p_error(p, loc, "%s has no field `%s'", tname(t, b1), name);
        return error_expr(p, loc);
    }
    if (sgl_glsl_type_is_vector(t)) {
        int n = (int)strlen(name), comps[4], set0 = -1;
        bool ok = n >= 1 && n <= 4;
        for (int i = 0; ok && i < n; i++) {
            int set;
            comps[i] = swizzle_comp(name[i], &set);
            if (comps[i] < 0 || comps[i] >= t->rows || (i && set != set0))
                ok = false;
            set0 = set;
        }
        if (!ok) {
            sgl_glsl_p_error(p, loc, "invalid swizzle `%s' of %s", name, tname(t, b1));
            return error_expr(p, loc);
        }
        sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_SWIZZLE, sgl_glsl_type_vector(t->base, n), loc, 1);
        e->args[0] = x;
        e->swizzle_count = n;
        memcpy(e->swizzle, comps, sizeof comps);
        if (x->value)
            e->value = sgl_glsl_const_swizzle(p->a, x->value, e->type, comps, n);
        return e;
    }
    sgl_glsl_p_error(p, loc, "cannot select `%s' of a value of type %s", name, tname(t, b1));
    return error_expr(p, loc);
}

sgl_glsl_expr *sgl_glsl_e_length(sgl_glsl_parser *p, sgl_glsl_expr *x, sgl_glsl_loc loc)
{
    if (is_error(x))
        return x;
    if (x->type->base != SGL_GLSL_ARRAY) {
        sgl_glsl_p_error(p, loc, "length() called on a value that is not an array");
        return error_expr(p, loc);
    }
    if (!x->type->length) {
        /* GLSL 1.20 §4.1.9: length() of an unsized array is an error. */
        sgl_glsl_p_error(p, loc, "length() called on an unsized array");
        return error_expr(p, loc);
    }
    sgl_glsl_expr *e = sgl_glsl_e_new(p, SGL_GLSL_EXPR_LENGTH, sgl_glsl_type_scalar(SGL_GLSL_INT), loc, 1);
    e->args[0] = x;
    e->value = sgl_glsl_const_int(p->a, x->type->length);
    return e;
}
