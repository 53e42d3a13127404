/* Lowering's inner seam (issue 9): the core (glsl/lower.c and its
 * lower_*.c: variables, expressions, l-values, statements, inlined user
 * functions) and the built-in function library (glsl/lower_builtin.c,
 * GLSL 1.20 §8) talk through this. The entry point is sgl_glsl_lower
 * (glsl/program.h). */
#ifndef SGL_GLSL_LOWER_H
#define SGL_GLSL_LOWER_H

#include <stdbool.h>
#include <stdint.h>

#include "common.h"
#include "glsl/ast.h"
#include "glsl/ir.h"
#include "glsl/program.h"

typedef struct sgl_lower sgl_lower; /* the core's state for one stage */

/* A lowered r-value: the registers of every scalar component of a value of
 * `type`, in the flattened order of glsl/types.h (struct members in order,
 * array elements in order, matrices column by column). A sampler-typed
 * value has no registers: `sampler` is its sampler index (glsl/program.h,
 * SGL_IR_TEX's imm); -1 for everything else. */
typedef struct sgl_lower_value {
    const sgl_glsl_type *type;
    uint32_t n;        /* sgl_glsl_type_components(type) */
    sgl_ir_reg *reg;   /* n registers; storage from sgl_lower_regs */
    int sampler;
    /* A sampler picked from an array by a run-time index (a loop's
     * counter; GLSL 1.20 asks for a constant one, Mesa unrolls): element
     * j of samplers[0..sampler_count) where sampler_index is j. Count 0:
     * `sampler` alone. */
    const int *samplers;
    uint32_t sampler_count;
    sgl_ir_reg sampler_index;
} sgl_lower_value;

SGL_HIDDEN sgl_ir_builder *sgl_lower_builder(sgl_lower *L);
SGL_HIDDEN sgl_glsl_stage sgl_lower_stage(const sgl_lower *L);
/* n register slots that live until lowering ends. */
SGL_HIDDEN sgl_ir_reg *sgl_lower_regs(sgl_lower *L, uint32_t n);
/* A value of a built-in variable by name (ftransform reads
 * gl_ModelViewProjectionMatrix and gl_Vertex), through the request's
 * bind_name; false (and an error recorded) if the linker has none. */
SGL_HIDDEN bool sgl_lower_builtin_var(sgl_lower *L, const char *name, sgl_lower_value *out);
/* Records a lowering error (reported as a link error; lowering fails). */
SGL_HIDDEN void sgl_lower_error(sgl_lower *L, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* lower_builtin.c: the call of built-in function fn (fn->builtin; every
 * parameter of a GLSL 1.20 built-in is `in`) with its lowered arguments.
 * Writes the result (type fn->return_type; void functions: n = 0) and
 * returns true; false for a name it does not know (the core reports it). */
SGL_HIDDEN bool sgl_lower_builtin_call(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args,
                                       int nargs, sgl_lower_value *result);

#endif
