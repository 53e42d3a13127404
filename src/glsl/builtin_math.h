/* The built-in functions of GLSL 1.10/1.20 (GLSL 1.20 §8), one component at
 * a time.
 *
 * These are the only implementations of the built-ins' arithmetic in
 * softgl: the IR interpreter's lane loops (glsl/interp_core.h) call them per
 * lane and the front end's constant folder calls them (or runs the IR on one
 * lane), so a folded constant and the same expression computed at run time
 * are the same bits. The file is compiled without floating-point contraction
 * (src/CMakeLists.txt: -ffp-contract=off for glsl/), so every a*b+c here is
 * two roundings, as written.
 *
 * The spec leaves some inputs undefined; what each function returns there is
 * written at the function and tested (tests/glsl/builtin_math_test.cpp).
 * In short: NaN where the formula has no real value (asin/acos outside
 * [-1,1], log/log2 of a negative, sqrt of a negative, pow of a negative base),
 * +-infinity where the limit is infinite (log(0) = -inf, inversesqrt(0) =
 * +inf), and the formula's own IEEE result elsewhere (clamp with min > max,
 * smoothstep with edge0 >= edge1, atan(0,0) = 0).
 *
 * The functions whose arithmetic is a few IEEE operations are static inline
 * here, so the interpreter's lane loops inline the same expression and the
 * compiler vectorizes it (SSE2/AVX2 sqrt, min, compare-and-select); the
 * ones that call the C library are in builtin_math.c.
 *
 * Vector functions take float arrays of n components (1..4). Matrices are
 * column-major float arrays: element (col c, row r) of a cols x rows matrix
 * is m[c * rows + r] (GLSL 1.20 §5.6). Output arrays may not overlap the
 * inputs unless said otherwise. */
#ifndef SGL_GLSL_BUILTIN_MATH_H
#define SGL_GLSL_BUILTIN_MATH_H

#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "common.h"

/* §8.1 Angle and trigonometry. radians/degrees multiply by a float constant
 * (pi/180 and 180/pi rounded to float once). */
static inline float sgl_glsl_radians(float degrees) { return degrees * 0.017453292519943295f; }
static inline float sgl_glsl_degrees(float radians) { return radians * 57.29577951308232f; }
SGL_HIDDEN float sgl_glsl_sin(float x);
SGL_HIDDEN float sgl_glsl_cos(float x);
SGL_HIDDEN float sgl_glsl_tan(float x);
SGL_HIDDEN float sgl_glsl_asin(float x);           /* |x| > 1: NaN */
SGL_HIDDEN float sgl_glsl_acos(float x);           /* |x| > 1: NaN */
SGL_HIDDEN float sgl_glsl_atan(float y_over_x);    /* in [-pi/2, pi/2] */
SGL_HIDDEN float sgl_glsl_atan2(float y, float x); /* in [-pi, pi], by quadrant; (0,0): +-0 or +-pi per signs */

/* §8.2 Exponential */
SGL_HIDDEN float sgl_glsl_pow(float x, float y); /* x < 0: NaN (even for integral y); x = 0: y < 0 +inf, y = 0 1, y > 0 0 */
SGL_HIDDEN float sgl_glsl_exp(float x);
SGL_HIDDEN float sgl_glsl_ln(float x);          /* x < 0: NaN, x = 0: -inf */
SGL_HIDDEN float sgl_glsl_exp2(float x);
SGL_HIDDEN float sgl_glsl_log2(float x);         /* x < 0: NaN, x = 0: -inf */
static inline float sgl_glsl_sqrt(float x) { return sqrtf(x); }         /* x < 0: NaN */
static inline float sgl_glsl_inversesqrt(float x) { return 1.0f / sqrtf(x); }  /* 1 / sqrt(x): x = 0 +inf, x < 0 NaN */

/* §8.3 Common */
static inline float sgl_glsl_abs(float x) { return fabsf(x); }
static inline float sgl_glsl_sign(float x) { return x > 0.0f ? 1.0f : x < 0.0f ? -1.0f : 0.0f; } /* 1, 0 or -1 (-0 gives 0, NaN gives 0) */
/* floor and ceil exactly as floorf/ceilf (the tests compare them), in
 * selects that SSE2 and AVX2 both vectorize (floorf needs SSE4.1's
 * roundps, and GCC's AVX2 copy would not if-convert a version through
 * int): below 2^23, adding and subtracting 2^23 (with x's sign) rounds x
 * to an integer, one step fixes the direction, and the result has x's
 * sign (floor(-0) = -0, ceil(-0.5) = -0); from 2^23 on, and NaN, x is
 * already integral. Needs the default rounding mode, which softgl never
 * changes. */
static inline float sgl_glsl_floor(float x)
{
    float m = copysignf(8388608.0f, x);
    float r = (x + m) - m;
    r = r > x ? r - 1.0f : r;
    return fabsf(x) < 8388608.0f ? copysignf(r, x) : x;
}
static inline float sgl_glsl_ceil(float x)
{
    float m = copysignf(8388608.0f, x);
    float r = (x + m) - m;
    r = r < x ? r + 1.0f : r;
    return fabsf(x) < 8388608.0f ? copysignf(r, x) : x;
}
static inline float sgl_glsl_fract(float x) { return x - sgl_glsl_floor(x); }          /* x - floor(x) */
static inline float sgl_glsl_mod(float x, float y) { return x - y * sgl_glsl_floor(x / y); }   /* x - y * floor(x / y); y = 0: NaN */
/* min/max with one NaN operand give the other (as C's fminf/fmaxf; GLSL
 * leaves NaN undefined, applications count on it) */
static inline float sgl_glsl_min(float x, float y) { return y < x || x != x ? y : x; }
static inline float sgl_glsl_max(float x, float y) { return x < y || x != x ? y : x; }
static inline float sgl_glsl_clamp(float x, float lo, float hi) { return sgl_glsl_min(sgl_glsl_max(x, lo), hi); } /* min(max(x, lo), hi) */
static inline float sgl_glsl_mix(float x, float y, float a) { return x * (1.0f - a) + y * a; }     /* x * (1 - a) + y * a */
static inline float sgl_glsl_step(float edge, float x) { return x < edge ? 0.0f : 1.0f; }          /* x < edge ? 0 : 1 */
/* t = clamp((x - e0) / (e1 - e0), 0, 1); t * t * (3 - 2 * t) (§8.3) */
static inline float sgl_glsl_smoothstep(float e0, float e1, float x)
{
    float t = sgl_glsl_clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

/* §8.4 Geometric, on n components (1..4). dot sums left to right:
 * ((x0*y0 + x1*y1) + x2*y2) + x3*y3; length = sqrt(dot(x, x)); normalize
 * divides each component by length (a zero vector gives NaN, 0/0). */
SGL_HIDDEN float sgl_glsl_dot(const float *x, const float *y, int n);
SGL_HIDDEN float sgl_glsl_length(const float *x, int n);
SGL_HIDDEN float sgl_glsl_distance(const float *p0, const float *p1, int n);
SGL_HIDDEN void sgl_glsl_cross(const float x[3], const float y[3], float out[3]);
SGL_HIDDEN void sgl_glsl_normalize(const float *x, int n, float *out);
SGL_HIDDEN void sgl_glsl_faceforward(const float *N, const float *I, const float *Nref, int n, float *out);
SGL_HIDDEN void sgl_glsl_reflect(const float *I, const float *N, int n, float *out);
SGL_HIDDEN void sgl_glsl_refract(const float *I, const float *N, float eta, int n, float *out);

/* §8.5 Matrix (GLSL 1.20: outerProduct, transpose). outerProduct(c, r) is
 * the rows(c) x cols(r) matrix whose column j is c * r[j]. */
SGL_HIDDEN void sgl_glsl_matrix_comp_mult(const float *x, const float *y, int cols, int rows, float *out);
SGL_HIDDEN void sgl_glsl_outer_product(const float *c, int rows, const float *r, int cols, float *out);
SGL_HIDDEN void sgl_glsl_transpose(const float *m, int cols, int rows, float *out);

/* §8.6 Vector relational, per component (any/all/not over n components). */
SGL_HIDDEN bool sgl_glsl_any(const bool *x, int n);
SGL_HIDDEN bool sgl_glsl_all(const bool *x, int n);

/* §8.9 Noise. The spec allows any function with the listed properties;
 * softgl returns 0.0 in every component for noise1..noise4, as Mesa does
 * (within [-1,1], average 0, repeatable; not "visually" noisy). */
SGL_HIDDEN float sgl_glsl_noise1(const float *x, int n);
SGL_HIDDEN void sgl_glsl_noise_n(const float *x, int n, int out_n, float *out);

/* Integer division as the IR computes it (GLSL 1.20 §5.9 leaves division
 * by zero undefined): x / 0 is 0, INT_MIN / -1 is INT_MIN (wraps), else
 * truncation toward zero as C does. Float to int conversion (§5.4.1):
 * truncation; NaN and out-of-range values give INT_MIN, what x86's
 * cvttss2si / cvttps2dq return and so what llvmpipe returns. */
static inline int sgl_glsl_idiv(int x, int y)
{
    if (y == 0) return 0;
    if (y == -1) return (int)(0u - (unsigned)x); /* INT_MIN / -1 wraps to INT_MIN */
    return x / y;
}
static inline int sgl_glsl_f2i(float x)
{
    /* -2^31 - 256 is the float below -2^31: everything strictly between it
     * and 2^31 truncates into range. */
    return x > -2147483904.0f && x < 2147483648.0f ? (int)x : INT_MIN;
}

#endif
