/* GLSL 1.20 §8.4 geometric functions (with the vertex stage's ftransform)
 * and §8.5 matrix functions as IR. The geometric ones go through ir.h's
 * sgl_ir_build_* helpers, which emit builtin_math.c's order of operations,
 * so a run-time result is the folder's (glsl/const_builtin.c). */
#include <string.h>

#include "glsl/lower_builtin_impl.h"
#include "glsl/types.h"

static bool floats(const sgl_lower_value *a, uint32_t n)
{
    return a->type && a->type->base == SGL_GLSL_FLOAT && a->n == n && a->reg;
}

/* length, distance, dot, normalize, faceforward, reflect, refract (genType
 * arguments of one size, refract's eta a float) and cross (vec3). */
static bool lower_geometric(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                            sgl_lower_value *result)
{
    static const struct {
        const char *name;
        int nargs;
    } known[] = {
        {"length", 1}, {"distance", 2}, {"dot", 2}, {"cross", 2}, {"normalize", 1},
        {"faceforward", 3}, {"reflect", 2}, {"refract", 3},
    };
    int k = -1;
    for (int i = 0; i < (int)(sizeof(known) / sizeof(known[0])); i++)
        if (!strcmp(fn->name, known[i].name))
            k = i;
    if (k < 0)
        return false;
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    int n = nargs >= 1 && args[0].type ? (int)args[0].n : 0;
    bool refract = !strcmp(fn->name, "refract");
    bool ok = nargs == known[k].nargs && n >= 1 && n <= 4;
    for (int i = 0; ok && i < nargs; i++)
        ok = floats(&args[i], refract && i == 2 ? 1u : (uint32_t)n);
    bool scalar_result = !strcmp(fn->name, "length") || !strcmp(fn->name, "distance") || !strcmp(fn->name, "dot");
    if (!ok || result->n != (scalar_result ? 1u : (uint32_t)n) || (!strcmp(fn->name, "cross") && n != 3))
        return sgl_lower_builtin_bad_args(L, fn, result);

    sgl_ir_builder *b = sgl_lower_builder(L);
    const sgl_ir_reg *x = args[0].reg, *y = nargs >= 2 ? args[1].reg : NULL, *z = nargs >= 3 ? args[2].reg : NULL;
    switch (k) {
    case 0: result->reg[0] = sgl_ir_build_length(b, x, n); break;
    case 1: result->reg[0] = sgl_ir_build_distance(b, x, y, n); break;
    case 2: result->reg[0] = sgl_ir_build_dot(b, x, y, n); break;
    case 3: sgl_ir_build_cross(b, x, y, result->reg); break;
    case 4: sgl_ir_build_normalize(b, x, n, result->reg); break;
    case 5: sgl_ir_build_faceforward(b, x, y, z, n, result->reg); break;
    case 6: sgl_ir_build_reflect(b, x, y, n, result->reg); break;
    default: sgl_ir_build_refract(b, x, y, z[0], n, result->reg); break;
    }
    return true;
}

/* §8.4 ftransform(): "the same transform as fixed functionality" -- the
 * vertex gl_ModelViewProjectionMatrix * gl_Vertex, each row summed as
 * fixed function's vertex transform sums it (geom/vertex.c transforms by
 * ctx->mvp with math/mat4.c's sgl_mat4_transform: row r is
 * ((m[r] v0 + m[4+r] v1) + m[8+r] v2) + m[12+r] v3, every product and sum
 * rounded once), so a shader's ftransform() is fixed function's clip
 * position bit for bit (GLSL 1.20 §4.6.1's invariance for ftransform). */
static bool lower_ftransform(sgl_lower *L, const sgl_glsl_function *fn, int nargs, sgl_lower_value *result)
{
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    sgl_lower_value m, v;
    if (nargs != 0 || result->n != 4)
        return sgl_lower_builtin_bad_args(L, fn, result);
    if (!sgl_lower_builtin_var(L, "gl_ModelViewProjectionMatrix", &m) || !sgl_lower_builtin_var(L, "gl_Vertex", &v)) {
        sgl_lower_builtin_zero(L, result); /* the error is recorded */
        return true;
    }
    if (!floats(&m, 16) || !floats(&v, 4))
        return sgl_lower_builtin_bad_args(L, fn, result);
    sgl_ir_builder *b = sgl_lower_builder(L);
    for (int row = 0; row < 4; row++) {
        sgl_ir_reg s = sgl_ir_op2(b, SGL_IR_FMUL, m.reg[row], v.reg[0]);
        for (int col = 1; col < 4; col++)
            s = sgl_ir_op2(b, SGL_IR_FADD, s, sgl_ir_op2(b, SGL_IR_FMUL, m.reg[4 * col + row], v.reg[col]));
        result->reg[row] = s;
    }
    return true;
}

/* §8.5 matrixCompMult, and GLSL 1.20's outerProduct and transpose, in
 * builtin_math.c's element order (column-major, glsl/types.h). */
static bool lower_matrix(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                         sgl_lower_value *result)
{
    bool comp_mult = !strcmp(fn->name, "matrixCompMult"), outer = !strcmp(fn->name, "outerProduct");
    bool transpose = !strcmp(fn->name, "transpose");
    if (!comp_mult && !outer && !transpose)
        return false;
    if (!sgl_lower_builtin_result(L, fn, result))
        return true;
    const sgl_glsl_type *rt = fn->return_type;
    sgl_ir_builder *b = sgl_lower_builder(L);
    if (comp_mult) {
        if (nargs != 2 || !floats(&args[0], result->n) || !floats(&args[1], result->n))
            return sgl_lower_builtin_bad_args(L, fn, result);
        for (uint32_t i = 0; i < result->n; i++)
            result->reg[i] = sgl_ir_op2(b, SGL_IR_FMUL, args[0].reg[i], args[1].reg[i]);
        return true;
    }
    if (outer) {
        /* column j of the rows(c) x cols(r) result is c * r[j] */
        int rows = rt->rows, cols = rt->cols;
        if (nargs != 2 || !floats(&args[0], (uint32_t)rows) || !floats(&args[1], (uint32_t)cols))
            return sgl_lower_builtin_bad_args(L, fn, result);
        for (int j = 0; j < cols; j++)
            for (int i = 0; i < rows; i++)
                result->reg[j * rows + i] = sgl_ir_op2(b, SGL_IR_FMUL, args[0].reg[i], args[1].reg[j]);
        return true;
    }
    /* transpose: m is cols x rows, the result rows x cols; copies (a fresh
     * register per element, so the result never aliases the argument's
     * variable: m = transpose(m) reads every element before any write) */
    if (nargs != 1 || !floats(&args[0], result->n) || args[0].type->cols != rt->rows ||
        args[0].type->rows != rt->cols)
        return sgl_lower_builtin_bad_args(L, fn, result);
    int cols = args[0].type->cols, rows = args[0].type->rows;
    for (int c = 0; c < cols; c++)
        for (int r = 0; r < rows; r++)
            result->reg[r * cols + c] = sgl_ir_op1(b, SGL_IR_MOV, args[0].reg[c * rows + r]);
    return true;
}

bool sgl_lower_builtin_vector(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args, int nargs,
                              sgl_lower_value *result)
{
    if (!strcmp(fn->name, "ftransform"))
        return lower_ftransform(L, fn, nargs, result);
    return lower_geometric(L, fn, args, nargs, result) || lower_matrix(L, fn, args, nargs, result);
}
