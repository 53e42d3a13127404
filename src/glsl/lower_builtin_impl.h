/* The built-in function library's own parts (GLSL 1.20 §8), behind
 * lower.h's sgl_lower_builtin_call (glsl/lower_builtin.c dispatches):
 *   lower_builtin.c          §8.1-§8.3 component-wise, §8.6, §8.8, §8.9
 *   lower_builtin_vector.c   §8.4 geometric, ftransform, §8.5 matrix
 *   lower_builtin_texture.c  §8.7 texture lookups
 * Each returns false for a name that is not its own; a call it knows
 * but whose arguments do not fit the declaration (which the front end's
 * overload resolution rules out) records a lowering error and returns
 * true with a zero result. */
#ifndef SGL_GLSL_LOWER_BUILTIN_IMPL_H
#define SGL_GLSL_LOWER_BUILTIN_IMPL_H

#include "glsl/lower.h"

/* result = a value of fn->return_type with fresh register slots (not yet
 * assigned: the caller fills every one). False when out of registers
 * (an error is recorded). */
SGL_HIDDEN bool sgl_lower_builtin_result(sgl_lower *L, const sgl_glsl_function *fn, sgl_lower_value *result);
/* Every register of result (already made by sgl_lower_builtin_result) the
 * constant 0 of its type. */
SGL_HIDDEN void sgl_lower_builtin_zero(sgl_lower *L, sgl_lower_value *result);
/* The answer to arguments that do not fit fn's declaration: records a
 * lowering error and makes result fn's return type with every register
 * the constant 0 of its type. Returns true (the call was known). */
SGL_HIDDEN bool sgl_lower_builtin_bad_args(sgl_lower *L, const sgl_glsl_function *fn, sgl_lower_value *result);
/* The IR type of a basic GLSL type's components. */
SGL_HIDDEN sgl_ir_type sgl_lower_builtin_ir_type(const sgl_glsl_type *t);

SGL_HIDDEN bool sgl_lower_builtin_vector(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args,
                                         int nargs, sgl_lower_value *result);
SGL_HIDDEN bool sgl_lower_builtin_texture(sgl_lower *L, const sgl_glsl_function *fn, const sgl_lower_value *args,
                                          int nargs, sgl_lower_value *result);

#endif
