/* softgl — small shared definitions used by every stage. */
#ifndef SGL_COMMON_H
#define SGL_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <GL/gl.h>

/* Everything that is not a GL/GLX/OSMesa/softgl entry point is hidden. */
#define SGL_HIDDEN __attribute__((visibility("hidden")))
/* Entry points are exported whatever -fvisibility says. */
#define SGL_EXPORT __attribute__((visibility("default")))

#define SGL_MIN(a, b) ((a) < (b) ? (a) : (b))
#define SGL_MAX(a, b) ((a) > (b) ? (a) : (b))
#define SGL_CLAMP(x, lo, hi) ((x) < (lo) ? (lo) : ((x) > (hi) ? (hi) : (x)))
#define SGL_ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

static inline float sgl_clampf(float x, float lo, float hi)
{
    /* NaN compares false and falls to lo: a NaN colour or depth never
     * escapes into a buffer. Two selects (maxss/minss), no branches, so
     * per-pixel loops vectorise. */
    x = x > lo ? x : lo;
    return x < hi ? x : hi;
}


/* A colour component in [0,1] as an unsigned normalised integer of `max`
 * = 2^b - 1 (spec 2.14.9: round(c * max)), rounding halves to even as
 * llvmpipe's conversion does (0.3f * 255 = 76.5 -> 76). lrintf under the
 * default rounding mode; vectorises to cvtps2dq with -fno-math-errno. */
static inline uint32_t sgl_float_to_unorm(float c, float max)
{
    /* Adding and removing 1.5 * 2^23 rounds a float in [0, 2^22) to the
     * nearest integer, halves to even, in the default rounding mode — the
     * same result as lrintf, but in plain float arithmetic that vectorises. */
    /* (never build softgl with -ffast-math / -fassociative-math) */
    float v = sgl_clampf(c, 0.0f, 1.0f) * max;
    v = (v + 12582912.0f) - 12582912.0f;
    return (uint32_t)(int32_t)v;
}
static inline uint8_t sgl_float_to_unorm8(float c) { return (uint8_t)sgl_float_to_unorm(c, 255.0f); }

#endif
