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

#endif
