/* Constant folding of built-in function calls (GLSL 1.20 §4.3.3: a built-in
 * call whose arguments are constant expressions is one, except the noise
 * functions and the texture lookups, which Mesa and piglit do not fold).
 * Every value comes from builtin_math, the implementation the IR runs. */
#include <string.h>

#include "glsl/builtin_math.h"
#include "glsl/const_value.h"

typedef float (*f1)(float);
typedef float (*f2)(float, float);
typedef float (*f3)(float, float, float);

static float f_radians(float x) { return sgl_glsl_radians(x); }
static float f_degrees(float x) { return sgl_glsl_degrees(x); }
static float f_sqrt(float x) { return sgl_glsl_sqrt(x); }
static float f_inversesqrt(float x) { return sgl_glsl_inversesqrt(x); }
static float f_abs(float x) { return sgl_glsl_abs(x); }
static float f_sign(float x) { return sgl_glsl_sign(x); }
static float f_floor(float x) { return sgl_glsl_floor(x); }
static float f_ceil(float x) { return sgl_glsl_ceil(x); }
static float f_fract(float x) { return sgl_glsl_fract(x); }
static float f_mod(float x, float y) { return sgl_glsl_mod(x, y); }
static float f_min(float x, float y) { return sgl_glsl_min(x, y); }
static float f_max(float x, float y) { return sgl_glsl_max(x, y); }
static float f_step(float e, float x) { return sgl_glsl_step(e, x); }
static float f_clamp(float x, float lo, float hi) { return sgl_glsl_clamp(x, lo, hi); }
static float f_mix(float x, float y, float a) { return sgl_glsl_mix(x, y, a); }
static float f_smoothstep(float a, float b, float x) { return sgl_glsl_smoothstep(a, b, x); }
/* §8.8: a constant does not change from fragment to fragment */
static float f_derivative(float x) { (void)x; return 0.0f; }

static const struct {
    const char *name;
    f1 fn;
} unary[] = {
    {"radians", f_radians}, {"degrees", f_degrees}, {"sin", sgl_glsl_sin}, {"cos", sgl_glsl_cos},
    {"tan", sgl_glsl_tan}, {"asin", sgl_glsl_asin}, {"acos", sgl_glsl_acos}, {"atan", sgl_glsl_atan},
    {"exp", sgl_glsl_exp}, {"log", sgl_glsl_ln}, {"exp2", sgl_glsl_exp2}, {"log2", sgl_glsl_log2},
    {"sqrt", f_sqrt}, {"inversesqrt", f_inversesqrt}, {"abs", f_abs}, {"sign", f_sign},
    {"floor", f_floor}, {"ceil", f_ceil}, {"fract", f_fract},
    {"dFdx", f_derivative}, {"dFdy", f_derivative}, {"fwidth", f_derivative},
};

static const struct {
    const char *name;
    f2 fn;
} binary[] = {
    {"pow", sgl_glsl_pow}, {"atan", sgl_glsl_atan2}, {"mod", f_mod}, {"min", f_min}, {"max", f_max},
    {"step", f_step},
};

static const struct {
    const char *name;
    f3 fn;
} ternary[] = {
    {"clamp", f_clamp}, {"mix", f_mix}, {"smoothstep", f_smoothstep},
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Component i of a per-component argument (a scalar one is broadcast). */
static float comp(const sgl_glsl_const *c, int i)
{
    return sgl_glsl_type_components(c->type) == 1 ? c->v[0].f : c->v[i].f;
}

static void floats(const sgl_glsl_const *c, float *out)
{
    int n = sgl_glsl_type_components(c->type);
    for (int i = 0; i < n; i++)
        out[i] = c->v[i].f;
}

static sgl_glsl_const *from_floats(sgl_glsl_arena *a, const sgl_glsl_type *t, const float *v)
{
    sgl_glsl_const *r = sgl_glsl_const_new(a, t);
    int n = sgl_glsl_type_components(t);
    for (int i = 0; i < n; i++)
        r->v[i].f = v[i];
    return r;
}

static bool relational(const char *name, const sgl_glsl_const *x, const sgl_glsl_const *y, int i)
{
    sgl_glsl_base b = x->type->base;
    if (!strcmp(name, "equal") || !strcmp(name, "notEqual")) {
        bool eq = b == SGL_GLSL_FLOAT ? x->v[i].f == y->v[i].f
                  : b == SGL_GLSL_INT ? x->v[i].i == y->v[i].i
                                      : x->v[i].b == y->v[i].b;
        return name[0] == 'e' ? eq : !eq;
    }
    double u = b == SGL_GLSL_FLOAT ? x->v[i].f : x->v[i].i, w = b == SGL_GLSL_FLOAT ? y->v[i].f : y->v[i].i;
    if (!strcmp(name, "lessThan"))
        return u < w;
    if (!strcmp(name, "lessThanEqual"))
        return u <= w;
    if (!strcmp(name, "greaterThan"))
        return u > w;
    return u >= w;
}

sgl_glsl_const *sgl_glsl_fold_builtin(sgl_glsl_arena *a, const char *name, const sgl_glsl_type *rt,
                                      const sgl_glsl_const *const *args, int n)
{
    int rn = sgl_glsl_type_components(rt);
    sgl_glsl_const *r;
    for (size_t k = 0; k < COUNT(unary); k++)
        if (n == 1 && !strcmp(name, unary[k].name)) {
            r = sgl_glsl_const_new(a, rt);
            for (int i = 0; i < rn; i++)
                r->v[i].f = unary[k].fn(args[0]->v[i].f);
            return r;
        }
    for (size_t k = 0; k < COUNT(binary); k++)
        if (n == 2 && !strcmp(name, binary[k].name)) {
            r = sgl_glsl_const_new(a, rt);
            for (int i = 0; i < rn; i++)
                r->v[i].f = binary[k].fn(comp(args[0], i), comp(args[1], i));
            return r;
        }
    for (size_t k = 0; k < COUNT(ternary); k++)
        if (n == 3 && !strcmp(name, ternary[k].name)) {
            r = sgl_glsl_const_new(a, rt);
            for (int i = 0; i < rn; i++)
                r->v[i].f = ternary[k].fn(comp(args[0], i), comp(args[1], i), comp(args[2], i));
            return r;
        }
    float x[16], y[16], z[16], out[16];
    int an = n ? sgl_glsl_type_components(args[0]->type) : 0;
    if (an > 16)
        return NULL;
    if (n >= 1 && args[0]->type->base == SGL_GLSL_FLOAT)
        floats(args[0], x);
    if (n >= 2 && args[1]->type->base == SGL_GLSL_FLOAT)
        floats(args[1], y);
    if (n >= 3 && args[2]->type->base == SGL_GLSL_FLOAT)
        floats(args[2], z);
    if (!strcmp(name, "length"))
        return sgl_glsl_const_float(a, sgl_glsl_length(x, an));
    if (!strcmp(name, "distance"))
        return sgl_glsl_const_float(a, sgl_glsl_distance(x, y, an));
    if (!strcmp(name, "dot"))
        return sgl_glsl_const_float(a, sgl_glsl_dot(x, y, an));
    if (!strcmp(name, "cross")) {
        sgl_glsl_cross(x, y, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "normalize")) {
        sgl_glsl_normalize(x, an, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "faceforward")) {
        sgl_glsl_faceforward(x, y, z, an, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "reflect")) {
        sgl_glsl_reflect(x, y, an, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "refract")) {
        sgl_glsl_refract(x, y, args[2]->v[0].f, an, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "matrixCompMult")) {
        sgl_glsl_matrix_comp_mult(x, y, rt->cols, rt->rows, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "outerProduct")) {
        sgl_glsl_outer_product(x, rt->rows, y, rt->cols, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "transpose")) {
        sgl_glsl_transpose(x, args[0]->type->cols, args[0]->type->rows, out);
        return from_floats(a, rt, out);
    }
    if (!strcmp(name, "lessThan") || !strcmp(name, "lessThanEqual") || !strcmp(name, "greaterThan") ||
        !strcmp(name, "greaterThanEqual") || !strcmp(name, "equal") || !strcmp(name, "notEqual")) {
        r = sgl_glsl_const_new(a, rt);
        for (int i = 0; i < rn; i++)
            r->v[i].b = relational(name, args[0], args[1], i);
        return r;
    }
    if (!strcmp(name, "any") || !strcmp(name, "all")) {
        bool b[4];
        for (int i = 0; i < an && i < 4; i++)
            b[i] = args[0]->v[i].b;
        return sgl_glsl_const_bool(a, name[1] == 'n' ? sgl_glsl_any(b, an) : sgl_glsl_all(b, an));
    }
    if (!strcmp(name, "not")) {
        r = sgl_glsl_const_new(a, rt);
        for (int i = 0; i < rn; i++)
            r->v[i].b = !args[0]->v[i].b;
        return r;
    }
    /* noise (Mesa does not fold it), texture lookups, derivatives and
     * ftransform are no constant expressions. */
    return NULL;
}
