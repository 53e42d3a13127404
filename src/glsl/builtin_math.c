/* GLSL 1.20 §8 built-in functions, per component (see builtin_math.h for
 * what the undefined cases return). The C library's float functions
 * (sinf, expf, powf, ...) do the transcendental work: they are the same
 * code for the interpreter and the constant folder, so the two agree, and
 * glibc's are within an ulp or two, better than §4.1.1's "as the IEEE
 * single-precision" asks for. */
#include "glsl/builtin_math.h"

#include <float.h>
#include <math.h>

float sgl_glsl_sin(float x) { return sinf(x); }
float sgl_glsl_cos(float x) { return cosf(x); }
float sgl_glsl_tan(float x) { return tanf(x); }
float sgl_glsl_asin(float x) { return asinf(x); }
float sgl_glsl_acos(float x) { return acosf(x); }
float sgl_glsl_atan(float y_over_x) { return atanf(y_over_x); }
/* §8.1: "the signs of x and y are used to determine what quadrant the angle
 * is in"; atan2f does exactly that, and at (0, 0), undefined in GLSL, gives
 * +-0 or +-pi from the zeros' signs instead of NaN. */
float sgl_glsl_atan2(float y, float x) { return atan2f(y, x); }

/* §8.2: "Results are undefined if x < 0" -- powf would return a value for
 * an integral y; NaN is what the exp2(y * log2(x)) definition gives, and
 * what a GPU returns. */
float sgl_glsl_pow(float x, float y)
{
    if (x < 0.0f)
        return NAN;
    /* a denormal result is flushed to 0, as GPUs and llvmpipe do (GLSL
     * leaves denormals to the implementation; piglit
     * fs-underflow-pow-compare-zero expects 2^-150 to be 0) */
    float r = powf(x, y);
    return r > 0.0f && r < FLT_MIN ? 0.0f : r;
}
float sgl_glsl_exp(float x) { return expf(x); }
float sgl_glsl_ln(float x) { return logf(x); }
float sgl_glsl_exp2(float x) { return exp2f(x); }
float sgl_glsl_log2(float x) { return log2f(x); }


float sgl_glsl_dot(const float *x, const float *y, int n)
{
    float s = x[0] * y[0];
    for (int i = 1; i < n; i++) s = s + x[i] * y[i];
    return s;
}
float sgl_glsl_length(const float *x, int n) { return sqrtf(sgl_glsl_dot(x, x, n)); }
float sgl_glsl_distance(const float *p0, const float *p1, int n)
{
    float d[4] = {0, 0, 0, 0};
    for (int i = 0; i < n && i < 4; i++) d[i] = p0[i] - p1[i];
    return sgl_glsl_length(d, n);
}
void sgl_glsl_cross(const float x[3], const float y[3], float out[3])
{
    float r0 = x[1] * y[2] - y[1] * x[2];
    float r1 = x[2] * y[0] - y[2] * x[0];
    float r2 = x[0] * y[1] - y[0] * x[1];
    out[0] = r0, out[1] = r1, out[2] = r2;
}
void sgl_glsl_normalize(const float *x, int n, float *out)
{
    float len = sgl_glsl_length(x, n);
    for (int i = 0; i < n; i++) out[i] = x[i] / len;
}
/* §8.4: "If dot(Nref, I) < 0 return N, otherwise return -N." */
void sgl_glsl_faceforward(const float *N, const float *I, const float *Nref, int n, float *out)
{
    bool keep = sgl_glsl_dot(Nref, I, n) < 0.0f;
    for (int i = 0; i < n; i++) out[i] = keep ? N[i] : -N[i];
}
/* §8.4: I - 2.0 * dot(N, I) * N, evaluated as written: (2 * dot) first. */
void sgl_glsl_reflect(const float *I, const float *N, int n, float *out)
{
    float k = 2.0f * sgl_glsl_dot(N, I, n);
    for (int i = 0; i < n; i++) out[i] = I[i] - k * N[i];
}
/* §8.4: k = 1.0 - eta * eta * (1.0 - dot(N, I) * dot(N, I));
 * k < 0: 0.0, else eta * I - (eta * dot(N, I) + sqrt(k)) * N. */
void sgl_glsl_refract(const float *I, const float *N, float eta, int n, float *out)
{
    float d = sgl_glsl_dot(N, I, n);
    float k = 1.0f - eta * eta * (1.0f - d * d);
    if (k < 0.0f) {
        for (int i = 0; i < n; i++) out[i] = 0.0f;
        return;
    }
    float s = eta * d + sqrtf(k);
    for (int i = 0; i < n; i++) out[i] = eta * I[i] - s * N[i];
}

void sgl_glsl_matrix_comp_mult(const float *x, const float *y, int cols, int rows, float *out)
{
    for (int i = 0; i < cols * rows; i++) out[i] = x[i] * y[i];
}
void sgl_glsl_outer_product(const float *c, int rows, const float *r, int cols, float *out)
{
    for (int j = 0; j < cols; j++)
        for (int i = 0; i < rows; i++) out[j * rows + i] = c[i] * r[j];
}
/* m is cols x rows; out is rows x cols (out's column r is m's row r). */
void sgl_glsl_transpose(const float *m, int cols, int rows, float *out)
{
    for (int c = 0; c < cols; c++)
        for (int r = 0; r < rows; r++) out[r * cols + c] = m[c * rows + r];
}

bool sgl_glsl_any(const bool *x, int n)
{
    for (int i = 0; i < n; i++)
        if (x[i]) return true;
    return false;
}
bool sgl_glsl_all(const bool *x, int n)
{
    for (int i = 0; i < n; i++)
        if (!x[i]) return false;
    return true;
}

float sgl_glsl_noise1(const float *x, int n)
{
    (void)x, (void)n;
    return 0.0f;
}
void sgl_glsl_noise_n(const float *x, int n, int out_n, float *out)
{
    (void)x, (void)n;
    for (int i = 0; i < out_n; i++) out[i] = 0.0f;
}

