/* The built-in functions of GLSL 1.10/1.20 (§8) as IR, for lowering
 * (glsl/lower.h). This file dispatches and does the component-wise ones:
 * §8.1 angle and trigonometry, §8.2 exponential, §8.3 common, §8.6 vector
 * relational, §8.8 derivatives and §8.9 noise. Geometry and matrices are
 * in lower_builtin_vector.c, texture lookups in lower_builtin_texture.c.
 *
 * Every arithmetic built-in is one IR operation per component, and each
 * of those operations is the function of glsl/builtin_math.h that the
 * constant folder (glsl/const_builtin.c) calls, so a call computed at run
 * time gives the bits the folder gives for the same constant arguments. */
#include <string.h>

#include "glsl/lower_builtin_impl.h"
#include "glsl/types.h"

sgl_ir_type sgl_lower_builtin_ir_type(const sgl_glsl_type *t)
{
    return t->base == SGL_GLSL_INT ? SGL_IR_INT : t->base == SGL_GLSL_BOOL ? SGL_IR_BOOL : SGL_IR_FLOAT;
}

bool sgl_lower_builtin_result(sgl_lower *L, const sgl_glsl_function *fn, sgl_lower_value *result)
{
    result->type = fn->return_type;
    result->n = fn->return_type->base == SGL_GLSL_VOID ? 0 : (uint32_t)sgl_glsl_type_components(fn->return_type);
    result->sampler = -1;
    result->reg = result->n ? sgl_lower_regs(L, result->n) : NULL;
    if (result->n && !result->reg) {
        sgl_lower_error(L, "out of memory lowering a call of %s", fn->name);
        result->n = 0;
        return false;
    }
    return true;
}

void sgl_lower_builtin_zero(sgl_lower *L, sgl_lower_value *result)
{
    sgl_ir_builder *b = sgl_lower_builder(L);
    sgl_ir_type t = sgl_lower_builtin_ir_type(result->type);
    sgl_ir_reg zero = t == SGL_IR_FLOAT ? sgl_ir_const_f(b, 0.0f)
                      : t == SGL_IR_INT ? sgl_ir_const_i(b, 0)
                                        : sgl_ir_const_b(b, false);
    for (uint32_t i = 0; i < result->n; i++)
        result->reg[i] = zero;
}

bool sgl_lower_builtin_bad_args(sgl_lower *L, const sgl_glsl_function *fn, sgl_lower_value *result)
{
    sgl_lower_error(L, "the arguments of built-in function %s do not match its declaration", fn->name);
    if (sgl_lower_builtin_result(L, fn, result))
        sgl_lower_builtin_zero(L, result);
    return true;
}

/* ---- §8.1-§8.3: float component-wise functions ----
 * A float argument where the declaration has genType is broadcast (mod,
 * min, max, clamp, mix, step, smoothstep have such overloads, §8.3). */
static const struct {
    const char *name;
    int nargs;
    sgl_ir_op op;
} componentwise[] = {
    /* §8.1 */
    {"radians", 1, SGL_IR_FRADIANS}, {"degrees", 1, SGL_IR_FDEGREES},
    {"sin", 1, SGL_IR_FSIN}, {"cos", 1, SGL_IR_FCOS}, {"tan", 1, SGL_IR_FTAN},
    {"asin", 1, SGL_IR_FASIN}, {"acos", 1, SGL_IR_FACOS},
    {"atan", 1, SGL_IR_FATAN}, {"atan", 2, SGL_IR_FATAN2},
    /* §8.2 */
    {"pow", 2, SGL_IR_FPOW}, {"exp", 1, SGL_IR_FEXP}, {"log", 1, SGL_IR_FLOG},
    {"exp2", 1, SGL_IR_FEXP2}, {"log2", 1, SGL_IR_FLOG2},
    {"sqrt", 1, SGL_IR_FSQRT}, {"inversesqrt", 1, SGL_IR_FINVSQRT},
    /* §8.3 */
    {"abs", 1, SGL_IR_FABS}, {"sign", 1, SGL_IR_FSIGN}, {"floor", 1, SGL_IR_FFLOOR},
    {"ceil", 1, SGL_IR_FCEIL}, {"fract", 1, SGL_IR_FFRACT}, {"mod", 2, SGL_IR_FMOD},
    {"min", 2, SGL_IR_FMIN}, {"max", 2, SGL_IR_FMAX}, {"clamp", 3, SGL_IR_FCLAMP},
    {"mix", 3, SGL_IR_FMIX}, {"step", 2, SGL_IR_FSTEP}, {"smoothstep", 3, SGL_IR_FSMOOTHSTEP},
    /* §8.8 (declared for the fragment stage only; 0 in the vertex stage) */
    {"dFdx", 1, SGL_IR_DDX}, {"dFdy", 1, SGL_IR_DDY}, {"fwidth", 1, SGL_IR_FWIDTH},
};

/* ---- §8.6: vector relational ---- */
static const struct {
    const char *name;
    sgl_ir_op fop, iop; /* float, int (and bool, for equal/notEqual) */
} relational[] = {
    {"lessThan", SGL_IR_FLT, SGL_IR_ILT}, {"lessThanEqual", SGL_IR_FLE, SGL_IR_ILE},
    {"greaterThan", SGL_IR_FGT, SGL_IR_IGT}, {"greaterThanEqual", SGL_IR_FGE, SGL_IR_IGE},
    {"equal", SGL_IR_FEQ, SGL_IR_IEQ}, {"notEqual", SGL_IR_FNE, SGL_IR_INE},
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Argument a fits a component-wise call of n components: n of them, or
 * one to broadcast. */
static bool fits(const sgl_lower_value *a, uint32_t n, sgl_glsl_base base)
{
    return a->type && a->type->base == base && (a->n == n || a->n == 1) && a->reg;
}

static sgl_ir_reg comp(const sgl_lower_value *a, uint32_t i) { return a->n == 1 ? a->reg[0] : a->reg[i]; }

static bool lower_componentwise(sgl_lower *L, const sgl_glsl_function *fn, sgl_ir_op op, const sgl_lower_value *args,
                                int nargs, sgl_lower_value *result)
{
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    for (int k = 0; k < nargs; k++)
        if (!fits(&args[k], result->n, SGL_GLSL_FLOAT))
            return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_builder *b = sgl_lower_builder(L);
    for (uint32_t i = 0; i < result->n; i++) {
        sgl_ir_reg s[3] = {SGL_IR_NOREG, SGL_IR_NOREG, SGL_IR_NOREG};
        for (int k = 0; k < nargs; k++)
            s[k] = comp(&args[k], i);
        result->reg[i] = nargs == 1   ? sgl_ir_op1(b, op, s[0])
                         : nargs == 2 ? sgl_ir_op2(b, op, s[0], s[1])
                                      : sgl_ir_op3(b, op, s[0], s[1], s[2]);
    }
    return true;
}

static bool lower_relational(sgl_lower *L, const sgl_glsl_function *fn, int which, const sgl_lower_value *args,
                             int nargs, sgl_lower_value *result)
{
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    sgl_glsl_base base = nargs == 2 && args[0].type ? args[0].type->base : SGL_GLSL_ERROR;
    bool eq = relational[which].fop == SGL_IR_FEQ || relational[which].fop == SGL_IR_FNE;
    if (nargs != 2 || !(base == SGL_GLSL_FLOAT || base == SGL_GLSL_INT || (eq && base == SGL_GLSL_BOOL)) ||
        args[0].n != result->n || !fits(&args[1], result->n, base) || args[1].n != result->n)
        return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_builder *b = sgl_lower_builder(L);
    sgl_ir_op op = base == SGL_GLSL_FLOAT ? relational[which].fop : relational[which].iop;
    for (uint32_t i = 0; i < result->n; i++)
        result->reg[i] = sgl_ir_op2(b, op, args[0].reg[i], args[1].reg[i]);
    return true;
}

/* any, all: or/and of the components left to right; not: per component. */
static bool lower_bool_reduce(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                              sgl_lower_value *result)
{
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    if (nargs != 1 || !args[0].type || args[0].type->base != SGL_GLSL_BOOL || !args[0].n || !args[0].reg)
        return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_builder *b = sgl_lower_builder(L);
    const sgl_lower_value *x = &args[0];
    if (!strcmp(fn->name, "not")) {
        if (x->n != result->n)
            return sgl_lower_builtin_bad_args(L, fn, result);
        for (uint32_t i = 0; i < result->n; i++)
            result->reg[i] = sgl_ir_op1(b, SGL_IR_BNOT, x->reg[i]);
        return true;
    }
    if (result->n != 1)
        return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_op op = !strcmp(fn->name, "any") ? SGL_IR_BOR : SGL_IR_BAND;
    sgl_ir_reg r = x->reg[0];
    for (uint32_t i = 1; i < x->n; i++)
        r = sgl_ir_op2(b, op, r, x->reg[i]);
    result->reg[0] = r;
    return true;
}

/* §8.9: "The noise functions noise1, noise2, noise3, and noise4 ... return
 * ... values in [-1, 1]", average 0, repeatable. Mesa lowers every noise
 * call to the constant 0.0 (its lower_noise pass), and so does softgl
 * (glsl/builtin_math.h's sgl_glsl_noise1/_n, which the folder would use):
 * 0 in every component, whatever x. The argument is still lowered by the
 * core (it may have side effects); it is simply not read here. */
static bool lower_noise(sgl_lower *L, const sgl_glsl_function *fn, int nargs, sgl_lower_value *result)
{
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    if (nargs != 1)
        return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_reg zero = sgl_ir_const_f(sgl_lower_builder(L), 0.0f);
    for (uint32_t i = 0; i < result->n; i++)
        result->reg[i] = zero;
    return true;
}

static bool is_noise(const char *name)
{
    return !strncmp(name, "noise", 5) && name[5] >= '1' && name[5] <= '4' && !name[6];
}

bool sgl_lower_builtin_call(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                            sgl_lower_value *result)
{
    if (!fn || !fn->name || !fn->return_type || nargs < 0 || (nargs && !args))
        return false;
    bool componentwise_name = false; /* atan has two arities; the others one */
    for (size_t k = 0; k < COUNT(componentwise); k++) {
        if (strcmp(fn->name, componentwise[k].name))
            continue;
        if (nargs == componentwise[k].nargs)
            return lower_componentwise(L, fn, componentwise[k].op, args, nargs, result);
        componentwise_name = true;
    }
    if (componentwise_name)
        return sgl_lower_builtin_bad_args(L, fn, result);
    for (size_t k = 0; k < COUNT(relational); k++)
        if (!strcmp(fn->name, relational[k].name))
            return lower_relational(L, fn, (int)k, args, nargs, result);
    if (!strcmp(fn->name, "any") || !strcmp(fn->name, "all") || !strcmp(fn->name, "not"))
        return lower_bool_reduce(L, fn, args, nargs, result);
    if (is_noise(fn->name))
        return lower_noise(L, fn, nargs, result);
    return sgl_lower_builtin_vector(L, fn, args, nargs, result) ||
           sgl_lower_builtin_texture(L, fn, args, nargs, result);
}
