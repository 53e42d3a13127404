/* Expressions (GLSL 1.20 §5): constants, operators (§5.9 with the linear
 * algebra of §5.10 and component-wise arithmetic elsewhere), logical
 * operators with their short circuit (§5.9: the right operand of && and ||
 * is evaluated only when needed), ?: (§5.9), assignments (§5.8), ++/--,
 * the comma operator, constructors (§5.4) and conversions (§4.1.10,
 * §5.4.1). Selections go through lower_access.c, calls lower_call.c. */
#include "glsl/lower_internal.h"

bool sgl_lower_has_side_effects(const sgl_glsl_expr *e)
{
    if (!e)
        return false;
    switch (e->kind) {
    case SGL_GLSL_EXPR_ASSIGN:
        return true;
    case SGL_GLSL_EXPR_UNARY:
        if (e->op == SGL_GLSL_OP_PREINC || e->op == SGL_GLSL_OP_PREDEC || e->op == SGL_GLSL_OP_POSTINC ||
            e->op == SGL_GLSL_OP_POSTDEC)
            return true;
        break;
    case SGL_GLSL_EXPR_CALL:
        if (!e->fn || !e->fn->builtin)
            return true;
        break;
    default:
        break;
    }
    for (int i = 0; i < e->arg_count; i++)
        if (sgl_lower_has_side_effects(e->args[i]))
            return true;
    return false;
}

bool sgl_lower_fresh_value(const sgl_glsl_expr *e)
{
    if (e->value)
        return false;
    switch (e->kind) {
    case SGL_GLSL_EXPR_BINARY:
        return e->op == SGL_GLSL_OP_ADD || e->op == SGL_GLSL_OP_SUB || e->op == SGL_GLSL_OP_MUL ||
               e->op == SGL_GLSL_OP_DIV;
    case SGL_GLSL_EXPR_UNARY:
        return e->op == SGL_GLSL_OP_NEG || e->op == SGL_GLSL_OP_NOT;
    case SGL_GLSL_EXPR_CONVERT:
        return true;
    case SGL_GLSL_EXPR_CALL:
        /* an inlined function's result registers belong to that call */
        return e->fn && !e->fn->builtin && e->fn->return_type->base != SGL_GLSL_VOID;
    default:
        return false;
    }
}

sgl_ir_reg sgl_lower_convert(sgl_lower *L, sgl_ir_reg r, sgl_glsl_base to)
{
    sgl_ir_type from = sgl_ir_reg_type(L->b, r), want = sgl_lower_ir_type(to);
    if (from == want || r == SGL_IR_NOREG)
        return r;
    static const sgl_ir_op conv[3][3] = {
        /* from float */ {SGL_IR_MOV, SGL_IR_F2I, SGL_IR_F2B},
        /* from int */ {SGL_IR_I2F, SGL_IR_MOV, SGL_IR_I2B},
        /* from bool */ {SGL_IR_B2F, SGL_IR_B2I, SGL_IR_MOV},
    };
    return sgl_lower_op1(L, conv[from][want], r);
}

sgl_ir_reg sgl_lower_cond(sgl_lower *L, const sgl_glsl_expr *e)
{
    sgl_lower_value v;
    sgl_lower_expr(L, e, &v);
    return v.n ? v.reg[0] : SGL_IR_NOREG;
}

static sgl_ir_reg one(sgl_lower *L, sgl_glsl_base base)
{
    return base == SGL_GLSL_FLOAT ? sgl_ir_const_f(L->b, 1.0f) : sgl_ir_const_i(L->b, 1);
}

/* ---- arithmetic ---- */

static sgl_ir_op arith_op(sgl_glsl_op op, sgl_glsl_base base)
{
    bool f = base == SGL_GLSL_FLOAT;
    switch (op) {
    case SGL_GLSL_OP_ADD: return f ? SGL_IR_FADD : SGL_IR_IADD;
    case SGL_GLSL_OP_SUB: return f ? SGL_IR_FSUB : SGL_IR_ISUB;
    case SGL_GLSL_OP_MUL: return f ? SGL_IR_FMUL : SGL_IR_IMUL;
    default: return f ? SGL_IR_FDIV : SGL_IR_IDIV;
    }
}

/* §5.10 matrix * matrix, matrix * column vector, row vector * matrix,
 * column-major, in the constant folder's order (const_value.c): element
 * (c, row) sums x(k, row) * y(c, k) over k from 0. */
static void linear_product(sgl_lower *L, const sgl_lower_value *x, const sgl_lower_value *y, sgl_lower_value *out)
{
    const sgl_glsl_type *tx = x->type, *ty = y->type;
    int xr = sgl_glsl_type_is_matrix(tx) ? tx->rows : 1, xc = sgl_glsl_type_is_matrix(tx) ? tx->cols : tx->rows;
    int yc = sgl_glsl_type_is_matrix(ty) ? ty->cols : 1;
    for (int c = 0; c < yc; c++)
        for (int row = 0; row < xr; row++) {
            sgl_ir_reg s = SGL_IR_NOREG;
            for (int k = 0; k < xc; k++) {
                sgl_ir_reg m = sgl_lower_op2(L, SGL_IR_FMUL, x->reg[k * xr + row], y->reg[c * ty->rows + k]);
                s = k ? sgl_lower_op2(L, SGL_IR_FADD, s, m) : m;
            }
            if ((uint32_t)(c * xr + row) < out->n)
                out->reg[c * xr + row] = s;
        }
}

static void arith(sgl_lower *L, sgl_glsl_op op, const sgl_glsl_type *rt, const sgl_lower_value *x,
                  const sgl_lower_value *y, sgl_lower_value *out)
{
    sgl_lower_value_init(L, out, rt);
    if (sgl_lower_failed(L))
        return;
    bool xs = sgl_glsl_type_is_scalar(x->type), ys = sgl_glsl_type_is_scalar(y->type);
    if (op == SGL_GLSL_OP_MUL && !xs && !ys && (sgl_glsl_type_is_matrix(x->type) || sgl_glsl_type_is_matrix(y->type))) {
        linear_product(L, x, y, out);
        return;
    }
    sgl_ir_op iop = arith_op(op, rt->base);
    for (uint32_t i = 0; i < out->n; i++)
        out->reg[i] = sgl_lower_op2(L, iop, x->reg[xs ? 0 : i], y->reg[ys ? 0 : i]);
}

/* == over whole values (§5.9: one bool, every component equal). */
static sgl_ir_reg all_equal(sgl_lower *L, const sgl_lower_value *x, const sgl_lower_value *y)
{
    sgl_ir_reg r = SGL_IR_NOREG;
    for (uint32_t i = 0; i < x->n && i < y->n; i++) {
        sgl_ir_type t = sgl_ir_reg_type(L->b, x->reg[i]);
        sgl_ir_reg eq = sgl_lower_op2(L, t == SGL_IR_FLOAT ? SGL_IR_FEQ : SGL_IR_IEQ, x->reg[i], y->reg[i]);
        r = i ? sgl_lower_op2(L, SGL_IR_BAND, r, eq) : eq;
    }
    return r == SGL_IR_NOREG ? sgl_ir_const_b(L->b, true) : r;
}

static sgl_ir_reg compare(sgl_lower *L, sgl_glsl_op op, sgl_ir_reg a, sgl_ir_reg b)
{
    bool f = sgl_ir_reg_type(L->b, a) == SGL_IR_FLOAT;
    switch (op) {
    case SGL_GLSL_OP_LT: return sgl_lower_op2(L, f ? SGL_IR_FLT : SGL_IR_ILT, a, b);
    case SGL_GLSL_OP_GT: return sgl_lower_op2(L, f ? SGL_IR_FGT : SGL_IR_IGT, a, b);
    case SGL_GLSL_OP_LE: return sgl_lower_op2(L, f ? SGL_IR_FLE : SGL_IR_ILE, a, b);
    default: return sgl_lower_op2(L, f ? SGL_IR_FGE : SGL_IR_IGE, a, b);
    }
}

static void scalar_result(sgl_lower *L, const sgl_glsl_type *t, sgl_ir_reg r, sgl_lower_value *out)
{
    sgl_lower_value_init(L, out, t);
    if (out->n)
        out->reg[0] = r;
}

/* && and ||: with side effects on the right, the right side runs only in
 * the lanes that need it. */
static void logical(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    bool is_and = e->op == SGL_GLSL_OP_AND;
    sgl_ir_reg a = sgl_lower_cond(L, e->args[0]);
    if (!sgl_lower_has_side_effects(e->args[1])) {
        sgl_ir_reg b = sgl_lower_cond(L, e->args[1]);
        scalar_result(L, e->type, sgl_lower_op2(L, is_and ? SGL_IR_BAND : SGL_IR_BOR, a, b), out);
        return;
    }
    sgl_ir_reg r = sgl_lower_temp(L, SGL_IR_BOOL);
    sgl_ir_mov(L->b, r, a);
    sgl_ir_if(L->b, is_and ? a : sgl_lower_op1(L, SGL_IR_BNOT, a));
    sgl_ir_mov(L->b, r, sgl_lower_cond(L, e->args[1]));
    sgl_ir_endif(L->b);
    scalar_result(L, e->type, r, out);
}

static void binary(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    if (e->op == SGL_GLSL_OP_AND || e->op == SGL_GLSL_OP_OR) {
        logical(L, e, out);
        return;
    }
    sgl_lower_value x, y;
    sgl_lower_expr(L, e->args[0], &x);
    sgl_lower_expr(L, e->args[1], &y);
    if (sgl_lower_failed(L)) {
        sgl_lower_value_init(L, out, e->type);
        return;
    }
    switch (e->op) {
    case SGL_GLSL_OP_ADD:
    case SGL_GLSL_OP_SUB:
    case SGL_GLSL_OP_MUL:
    case SGL_GLSL_OP_DIV:
        arith(L, e->op, e->type, &x, &y, out);
        return;
    case SGL_GLSL_OP_EQ:
        scalar_result(L, e->type, all_equal(L, &x, &y), out);
        return;
    case SGL_GLSL_OP_NE:
        scalar_result(L, e->type, sgl_lower_op1(L, SGL_IR_BNOT, all_equal(L, &x, &y)), out);
        return;
    case SGL_GLSL_OP_XOR:
        scalar_result(L, e->type, sgl_lower_op2(L, SGL_IR_BXOR, x.reg[0], y.reg[0]), out);
        return;
    default:
        scalar_result(L, e->type, compare(L, e->op, x.reg[0], y.reg[0]), out);
        return;
    }
}

/* ---- unary, assignment ---- */

static bool arith_in_place(sgl_lower *L, sgl_glsl_op op, const sgl_glsl_type *rt, const sgl_lower_lval *lv,
                           const sgl_lower_value *x, const sgl_lower_value *y, sgl_lower_value *out);

static void incdec(sgl_lower *L, const sgl_glsl_expr *e, bool value_used, sgl_lower_value *out)
{
    bool inc = e->op == SGL_GLSL_OP_PREINC || e->op == SGL_GLSL_OP_POSTINC;
    bool post = value_used && (e->op == SGL_GLSL_OP_POSTINC || e->op == SGL_GLSL_OP_POSTDEC);
    sgl_lower_lval lv;
    if (!sgl_lower_access(L, e->args[0], &lv)) {
        sgl_lower_value_init(L, out, e->type);
        return;
    }
    sgl_lower_value cur, old, now;
    if (!post) {
        /* in place: x = x + 1 into x's own registers */
        sgl_lower_value k1;
        sgl_lower_value_init(L, &k1, sgl_glsl_type_scalar(e->type->base));
        k1.reg[0] = one(L, e->type->base);
        if (arith_in_place(L, inc ? SGL_GLSL_OP_ADD : SGL_GLSL_OP_SUB, e->type, &lv, NULL, &k1, out))
            return;
    }
    sgl_lower_read(L, &lv, &cur);
    if (post)
        sgl_lower_copy(L, &cur, &old); /* the old value outlives the write */
    else
        old = cur;
    sgl_lower_value_init(L, &now, e->type);
    sgl_ir_reg k = one(L, e->type->base);
    for (uint32_t i = 0; i < now.n; i++)
        now.reg[i] = sgl_lower_op2(L, arith_op(inc ? SGL_GLSL_OP_ADD : SGL_GLSL_OP_SUB, e->type->base), old.reg[i], k);
    sgl_lower_write(L, &lv, &now);
    *out = post ? old : now;
}

static void unary(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    if (e->op != SGL_GLSL_OP_NEG && e->op != SGL_GLSL_OP_POS && e->op != SGL_GLSL_OP_NOT) {
        incdec(L, e, true, out);
        return;
    }
    sgl_lower_value x;
    sgl_lower_expr(L, e->args[0], &x);
    if (e->op == SGL_GLSL_OP_POS) {
        *out = x;
        return;
    }
    sgl_lower_value_init(L, out, e->type);
    sgl_ir_op op = e->op == SGL_GLSL_OP_NOT ? SGL_IR_BNOT : e->type->base == SGL_GLSL_FLOAT ? SGL_IR_FNEG : SGL_IR_INEG;
    for (uint32_t i = 0; i < out->n && i < x.n; i++)
        out->reg[i] = sgl_lower_op1(L, op, x.reg[i]);
}

static bool is_linear(sgl_glsl_op op, const sgl_lower_value *x, const sgl_lower_value *y)
{
    return op == SGL_GLSL_OP_MUL && !sgl_glsl_type_is_scalar(x->type) && !sgl_glsl_type_is_scalar(y->type) &&
           (sgl_glsl_type_is_matrix(x->type) || sgl_glsl_type_is_matrix(y->type));
}

/* An operand of dst = x op y may read dst's registers only component for
 * component (x = x + y), never another component (v = v.yx + 1.0). */
static bool safe_operand(const sgl_lower_var *var, const sgl_ir_reg *dst, uint32_t n, const sgl_lower_value *x)
{
    if (!sgl_lower_overlaps(var, x))
        return true;
    if (x->n != n)
        return false;
    for (uint32_t k = 0; k < n; k++)
        if (x->reg[k] != dst[k])
            return false;
    return true;
}

/* dst = x op y component-wise straight into the registers of lv (x NULL:
 * lv itself, for x op= y), without a temp and a move per component; false
 * when a run-time index, the storage or an overlap is in the way. */
static bool arith_in_place(sgl_lower *L, sgl_glsl_op op, const sgl_glsl_type *rt, const sgl_lower_lval *lv,
                           const sgl_lower_value *x, const sgl_lower_value *y, sgl_lower_value *out)
{
    if (lv->ndyn || sgl_lower_failed(L) || !sgl_glsl_type_equal(rt, lv->type))
        return false;
    sgl_ir_reg *dst = sgl_lower_regs(L, lv->n);
    for (uint32_t k = 0; k < lv->n; k++)
        if ((dst[k] = sgl_lower_direct_reg(L, lv, k)) == SGL_IR_NOREG)
            return false;
    for (uint32_t j = 0; j < lv->n; j++)
        for (uint32_t k = 0; k < j; k++)
            if (dst[j] == dst[k])
                return false;
    sgl_lower_value self = {.type = lv->type, .n = lv->n, .reg = dst, .sampler = -1};
    if (!x)
        x = &self;
    if (is_linear(op, x, y) || !safe_operand(lv->var, dst, lv->n, x) || !safe_operand(lv->var, dst, lv->n, y))
        return false;
    sgl_ir_op iop = arith_op(op, rt->base);
    bool xs = sgl_glsl_type_is_scalar(x->type), ys = sgl_glsl_type_is_scalar(y->type);
    for (uint32_t k = 0; k < lv->n; k++)
        sgl_ir_emit(L->b, iop, dst[k], x->reg[xs ? 0 : k], y->reg[ys ? 0 : k], SGL_IR_NOREG);
    *out = self;
    return true;
}

static bool is_arith(const sgl_glsl_expr *e)
{
    return e->kind == SGL_GLSL_EXPR_BINARY && !e->value &&
           (e->op == SGL_GLSL_OP_ADD || e->op == SGL_GLSL_OP_SUB || e->op == SGL_GLSL_OP_MUL ||
            e->op == SGL_GLSL_OP_DIV);
}

static void assign(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    sgl_lower_lval lv;
    if (!sgl_lower_access(L, e->args[0], &lv)) {
        sgl_lower_value_init(L, out, e->type);
        return;
    }
    sgl_lower_value r;
    if (e->op == SGL_GLSL_OP_NONE && is_arith(e->args[1])) {
        /* x = a op b: into x when nothing is in the way */
        const sgl_glsl_expr *rhs = e->args[1];
        sgl_lower_value a, b;
        sgl_lower_expr(L, rhs->args[0], &a);
        sgl_lower_expr(L, rhs->args[1], &b);
        if (arith_in_place(L, rhs->op, rhs->type, &lv, &a, &b, out))
            return;
        arith(L, rhs->op, rhs->type, &a, &b, &r);
    } else {
        sgl_lower_expr(L, e->args[1], &r);
    }
    if (e->op != SGL_GLSL_OP_NONE && arith_in_place(L, e->op, e->type, &lv, NULL, &r, out))
        return;
    if (e->op != SGL_GLSL_OP_NONE) {
        sgl_lower_value cur;
        sgl_lower_read(L, &lv, &cur);
        sgl_lower_value v;
        arith(L, e->op, e->type, &cur, &r, &v);
        r = v;
    }
    sgl_lower_write(L, &lv, &r);
    *out = r;
}

/* ?: -- both arms and a select when they cannot change anything, else an
 * if that runs each arm in its lanes only. */
static void conditional(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    sgl_ir_reg c = sgl_lower_cond(L, e->args[0]);
    if (!sgl_lower_has_side_effects(e->args[1]) && !sgl_lower_has_side_effects(e->args[2])) {
        sgl_lower_value x, y;
        sgl_lower_expr(L, e->args[1], &x);
        sgl_lower_expr(L, e->args[2], &y);
        sgl_lower_value_init(L, out, e->type);
        for (uint32_t i = 0; i < out->n && i < x.n && i < y.n; i++)
            out->reg[i] = sgl_lower_op3(L, SGL_IR_SELECT, c, x.reg[i], y.reg[i]);
        return;
    }
    sgl_lower_var *r = sgl_lower_new_local(L, e->type, false);
    sgl_lower_lval lv;
    sgl_lower_lval_whole(L, r, &lv);
    sgl_lower_value v;
    sgl_ir_if(L->b, c);
    sgl_lower_expr(L, e->args[1], &v);
    sgl_lower_write(L, &lv, &v);
    sgl_ir_else(L->b);
    sgl_lower_expr(L, e->args[2], &v);
    sgl_lower_write(L, &lv, &v);
    sgl_ir_endif(L->b);
    sgl_lower_read(L, &lv, out);
}

/* ---- constructors (§5.4) ---- */

static void construct(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    const sgl_glsl_type *t = e->type;
    sgl_lower_value_init(L, out, t);
    int n = e->arg_count;
    sgl_lower_value *args = sgl_lower_alloc(L, (size_t)(n ? n : 1) * sizeof *args);
    for (int i = 0; i < n; i++)
        sgl_lower_expr(L, e->args[i], &args[i]);
    if (sgl_lower_failed(L) || n == 0)
        return;
    uint32_t total = out->n, k = 0;
    if (!sgl_glsl_type_is_basic(t)) {
        /* §5.4.3, 1.20 §5.4.4: members or elements in order, of their types */
        for (int i = 0; i < n; i++)
            for (uint32_t j = 0; j < args[i].n && k < total; j++)
                out->reg[k++] = args[i].reg[j];
        return;
    }
    const sgl_glsl_type *a0 = args[0].type;
    if (n == 1 && sgl_glsl_type_is_scalar(a0)) {
        sgl_ir_reg s = sgl_lower_convert(L, args[0].reg[0], t->base);
        if (sgl_glsl_type_is_matrix(t)) {
            /* §5.4.2: the scalar on the diagonal, 0 elsewhere */
            sgl_ir_reg zero = sgl_ir_const_f(L->b, 0.0f);
            for (int c = 0; c < t->cols; c++)
                for (int row = 0; row < t->rows; row++)
                    out->reg[c * t->rows + row] = c == row ? s : zero;
        } else {
            for (uint32_t i = 0; i < total; i++)
                out->reg[i] = s;
        }
        return;
    }
    if (n == 1 && sgl_glsl_type_is_matrix(a0) && sgl_glsl_type_is_matrix(t)) {
        /* 1.20 §5.4.2: the overlap of the matrices, the identity elsewhere */
        sgl_ir_reg zero = sgl_ir_const_f(L->b, 0.0f), unit = sgl_ir_const_f(L->b, 1.0f);
        for (int c = 0; c < t->cols; c++)
            for (int row = 0; row < t->rows; row++)
                out->reg[c * t->rows + row] = c < a0->cols && row < a0->rows ? args[0].reg[c * a0->rows + row]
                                              : c == row                     ? unit
                                                                             : zero;
        return;
    }
    /* components of the arguments in order, converted (§5.4.1) */
    for (int i = 0; i < n && k < total; i++)
        for (uint32_t j = 0; j < args[i].n && k < total; j++)
            out->reg[k++] = sgl_lower_convert(L, args[i].reg[j], t->base);
}

/* ---- the dispatch ---- */

void sgl_lower_expr(sgl_lower *L, const sgl_glsl_expr *e, sgl_lower_value *out)
{
    if (sgl_lower_failed(L)) {
        sgl_lower_value_init(L, out, e->type);
        return;
    }
    if (e->value && !sgl_glsl_type_contains_sampler(e->type)) {
        sgl_lower_const(L, e->value, out);
        return;
    }
    switch (e->kind) {
    case SGL_GLSL_EXPR_VAR:
    case SGL_GLSL_EXPR_FIELD:
    case SGL_GLSL_EXPR_SWIZZLE:
    case SGL_GLSL_EXPR_INDEX: {
        sgl_lower_lval lv;
        if (sgl_lower_access(L, e, &lv))
            sgl_lower_read(L, &lv, out);
        else
            sgl_lower_value_init(L, out, e->type);
        return;
    }
    case SGL_GLSL_EXPR_CALL:
        sgl_lower_call(L, e, out);
        return;
    case SGL_GLSL_EXPR_CONSTRUCT:
        construct(L, e, out);
        return;
    case SGL_GLSL_EXPR_CONVERT: {
        sgl_lower_value x;
        sgl_lower_expr(L, e->args[0], &x);
        sgl_lower_value_init(L, out, e->type);
        for (uint32_t i = 0; i < out->n && i < x.n; i++)
            out->reg[i] = sgl_lower_convert(L, x.reg[i], e->type->base);
        return;
    }
    case SGL_GLSL_EXPR_UNARY:
        unary(L, e, out);
        return;
    case SGL_GLSL_EXPR_BINARY:
        binary(L, e, out);
        return;
    case SGL_GLSL_EXPR_ASSIGN:
        assign(L, e, out);
        return;
    case SGL_GLSL_EXPR_COND:
        conditional(L, e, out);
        return;
    case SGL_GLSL_EXPR_COMMA: {
        sgl_lower_discard_expr(L, e->args[0]);
        sgl_lower_expr(L, e->args[1], out);
        return;
    }
    default:
        sgl_lower_error(L, "internal: an expression lowering does not know");
        sgl_lower_value_init(L, out, e->type);
        return;
    }
}

void sgl_lower_discard_expr(sgl_lower *L, const sgl_glsl_expr *e)
{
    sgl_lower_value drop;
    if (e->kind == SGL_GLSL_EXPR_UNARY && (e->op == SGL_GLSL_OP_POSTINC || e->op == SGL_GLSL_OP_POSTDEC) &&
        !sgl_lower_failed(L))
        incdec(L, e, false, &drop);
    else
        sgl_lower_expr(L, e, &drop);
}
