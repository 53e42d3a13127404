/* EGL framebuffer configurations (EGL 1.5 §3.4, table 3.1) and
 * eglChooseConfig's matching (table 3.4) and sorting (§3.4.1.2). Pure
 * functions over arrays: no display, so they are unit-tested as they are. */
#include "winsys/egl/egl_internal.h"
#include "state/context.h" /* SGL_MAX_VIEWPORT */
#include "fb/sample_store.h"

#include <stdlib.h>
#include <string.h>

/* Colour layouts: 8888 with alpha, 8888 without (the X depth-24 visual's
 * layout), 565. Pbuffers store 8888 as bytes B,G,R,A: the layout of an
 * X TrueColor visual on a little-endian host, so all surfaces of a config
 * hold the same bytes. */
static const struct {
    sgl_pixel_format format;
    EGLint r, g, b, a;
} layouts[] = {
    {SGL_FMT_BGRA8, 8, 8, 8, 8},
    {SGL_FMT_BGRA8, 8, 8, 8, 0},
    {SGL_FMT_RGB565, 5, 6, 5, 0},
};

/* Depth/stencil pairs: what fb/ stores and what clients ask for (the same
 * pairs GLX offers, so each has a GLX config for window surfaces). */
static const struct { EGLint depth, stencil; } ancillary[] = {
    {0, 0}, {16, 0}, {24, 0}, {24, 8},
};

static const sgl_glx_config *find_glx(const sgl_glx_config *g, int n, const sgl_egl_config *c, bool double_buffer)
{
    for (int i = 0; i < n; i++)
        if (g[i].visualid && g[i].visual_class == TrueColor && g[i].red_bits == c->red && g[i].green_bits == c->green &&
            g[i].blue_bits == c->blue && g[i].alpha_bits == c->alpha && g[i].depth_bits == c->depth &&
            g[i].stencil_bits == c->stencil && g[i].accum_bits == 0 && g[i].samples == c->samples &&
            g[i].double_buffer == double_buffer)
            return &g[i];
    return NULL;
}

int sgl_egl_configs_build(sgl_egl_config *out, int cap, const sgl_glx_config *glx_configs, int nglx)
{
    int n = 0;
    /* Each layout and ancillary pair without and with a multisample buffer. */
    for (int samples = 0; samples <= SGL_SAMPLES; samples += SGL_SAMPLES)
    for (size_t l = 0; l < SGL_ARRAY_SIZE(layouts); l++)
        for (size_t a = 0; a < SGL_ARRAY_SIZE(ancillary); a++) {
            if (n >= cap) return n;
            sgl_egl_config *c = &out[n];
            memset(c, 0, sizeof(*c));
            c->id = n + 1;
            c->format = layouts[l].format;
            c->red = layouts[l].r;
            c->green = layouts[l].g;
            c->blue = layouts[l].b;
            c->alpha = layouts[l].a;
            c->depth = ancillary[a].depth;
            c->stencil = ancillary[a].stencil;
            c->samples = samples;
            c->surface_types = EGL_PBUFFER_BIT;
            c->native_visual_type = EGL_NONE;
            const sgl_glx_config *gd = NULL, *gs = NULL;
            if (glx_configs) {
                gd = find_glx(glx_configs, nglx, c, true);
                gs = find_glx(glx_configs, nglx, c, false);
            }
            if (gd && gs && gd->visualid == gs->visualid) {
                /* Window surfaces keep their back buffer across a swap
                 * (glx_swap.c copies it to the front), so preserving swaps
                 * are offered (EGL 1.5 §3.5.6). */
                c->surface_types |= EGL_WINDOW_BIT | EGL_PIXMAP_BIT | EGL_SWAP_BEHAVIOR_PRESERVED_BIT;
                c->native_visual_id = (EGLint)gd->visualid;
                c->native_visual_type = TrueColor;
                c->has_glx = true;
                c->glx_double = *gd;
                c->glx_single = *gs;
            }
            n++;
        }
    return n;
}

bool sgl_egl_config_attrib(const sgl_egl_config *c, EGLint attribute, EGLint *value)
{
    switch (attribute) {
    case EGL_BUFFER_SIZE: *value = c->red + c->green + c->blue + c->alpha; return true;
    case EGL_RED_SIZE: *value = c->red; return true;
    case EGL_GREEN_SIZE: *value = c->green; return true;
    case EGL_BLUE_SIZE: *value = c->blue; return true;
    case EGL_ALPHA_SIZE: *value = c->alpha; return true;
    case EGL_LUMINANCE_SIZE: *value = 0; return true;
    case EGL_ALPHA_MASK_SIZE: *value = 0; return true;
    case EGL_DEPTH_SIZE: *value = c->depth; return true;
    case EGL_STENCIL_SIZE: *value = c->stencil; return true;
    case EGL_BIND_TO_TEXTURE_RGB:
    case EGL_BIND_TO_TEXTURE_RGBA: *value = EGL_FALSE; return true;
    case EGL_COLOR_BUFFER_TYPE: *value = EGL_RGB_BUFFER; return true;
    case EGL_CONFIG_CAVEAT: *value = EGL_NONE; return true;
    case EGL_CONFIG_ID: *value = c->id; return true;
    /* OpenGL, OpenGL ES 1.x and 2.0 on every config (no OpenGL ES 3, no
     * OpenVG); EGL_CONFORMANT names the same APIs, as Mesa's configs do. */
    case EGL_CONFORMANT:
    case EGL_RENDERABLE_TYPE: *value = EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT | EGL_OPENGL_ES2_BIT; return true;
    case EGL_LEVEL: *value = 0; return true;
    case EGL_MAX_PBUFFER_WIDTH:
    case EGL_MAX_PBUFFER_HEIGHT: *value = SGL_MAX_VIEWPORT; return true;
    case EGL_MAX_PBUFFER_PIXELS: *value = SGL_MAX_VIEWPORT * SGL_MAX_VIEWPORT; return true;
    /* The intervals SOFTGL_SWAP_INTERVAL and the GLX swap calls accept. */
    case EGL_MAX_SWAP_INTERVAL: *value = 100; return true;
    case EGL_MIN_SWAP_INTERVAL: *value = 0; return true;
    /* softgl renders into its own memory and never reads what Xlib drew
     * into a window or pixmap: no native rendering into its surfaces. */
    case EGL_NATIVE_RENDERABLE: *value = EGL_FALSE; return true;
    case EGL_NATIVE_VISUAL_ID: *value = c->native_visual_id; return true;
    case EGL_NATIVE_VISUAL_TYPE: *value = c->native_visual_type; return true;
    case EGL_SAMPLE_BUFFERS: *value = c->samples ? 1 : 0; return true;
    case EGL_SAMPLES: *value = c->samples; return true;
    case EGL_SURFACE_TYPE: *value = c->surface_types; return true;
    case EGL_TRANSPARENT_TYPE: *value = EGL_NONE; return true;
    case EGL_TRANSPARENT_RED_VALUE:
    case EGL_TRANSPARENT_GREEN_VALUE:
    case EGL_TRANSPARENT_BLUE_VALUE: *value = 0; return true;
    default: return false;
    }
}

/* How table 3.4 compares an attribute. */
typedef enum { AT_LEAST, EXACT, MASK, IGNORED, SPECIAL } criterion;

typedef struct {
    EGLint attr;
    criterion crit;
    EGLint def;      /* default value in eglChooseConfig */
} rule;

#define DONT_CARE EGL_DONT_CARE

static const rule rules[] = {
    {EGL_BUFFER_SIZE, AT_LEAST, 0},
    {EGL_RED_SIZE, AT_LEAST, 0},
    {EGL_GREEN_SIZE, AT_LEAST, 0},
    {EGL_BLUE_SIZE, AT_LEAST, 0},
    {EGL_LUMINANCE_SIZE, AT_LEAST, 0},
    {EGL_ALPHA_SIZE, AT_LEAST, 0},
    {EGL_ALPHA_MASK_SIZE, AT_LEAST, 0},
    {EGL_BIND_TO_TEXTURE_RGB, EXACT, DONT_CARE},
    {EGL_BIND_TO_TEXTURE_RGBA, EXACT, DONT_CARE},
    {EGL_COLOR_BUFFER_TYPE, EXACT, EGL_RGB_BUFFER},
    {EGL_CONFIG_CAVEAT, EXACT, DONT_CARE},
    {EGL_CONFIG_ID, EXACT, DONT_CARE},
    {EGL_CONFORMANT, MASK, 0},
    {EGL_DEPTH_SIZE, AT_LEAST, 0},
    {EGL_LEVEL, EXACT, 0},
    {EGL_MATCH_NATIVE_PIXMAP, SPECIAL, EGL_NONE},
    {EGL_MAX_PBUFFER_WIDTH, IGNORED, 0},
    {EGL_MAX_PBUFFER_HEIGHT, IGNORED, 0},
    {EGL_MAX_PBUFFER_PIXELS, IGNORED, 0},
    {EGL_MAX_SWAP_INTERVAL, EXACT, DONT_CARE},
    {EGL_MIN_SWAP_INTERVAL, EXACT, DONT_CARE},
    {EGL_NATIVE_RENDERABLE, EXACT, DONT_CARE},
    {EGL_NATIVE_VISUAL_ID, IGNORED, 0},
    {EGL_NATIVE_VISUAL_TYPE, EXACT, DONT_CARE},
    /* "The default value of EGL_RENDERABLE_TYPE is EGL_OPENGL_ES_BIT",
     * which every config has (OpenGL ES 1.1). */
    {EGL_RENDERABLE_TYPE, MASK, EGL_OPENGL_ES_BIT},
    {EGL_SAMPLE_BUFFERS, AT_LEAST, 0},
    {EGL_SAMPLES, AT_LEAST, 0},
    {EGL_STENCIL_SIZE, AT_LEAST, 0},
    {EGL_SURFACE_TYPE, MASK, EGL_WINDOW_BIT},
    {EGL_TRANSPARENT_TYPE, EXACT, EGL_NONE},
    {EGL_TRANSPARENT_RED_VALUE, EXACT, DONT_CARE},
    {EGL_TRANSPARENT_GREEN_VALUE, EXACT, DONT_CARE},
    {EGL_TRANSPARENT_BLUE_VALUE, EXACT, DONT_CARE},
};
#define NRULES ((int)SGL_ARRAY_SIZE(rules))

static int rule_index(EGLint attr)
{
    for (int i = 0; i < NRULES; i++)
        if (rules[i].attr == attr) return i;
    return -1;
}

/* Is v a value attribute rules[i] can take (EGL 1.5 §3.4.1.1: anything
 * else is EGL_BAD_ATTRIBUTE)? EGL_DONT_CARE is allowed everywhere but for
 * EGL_LEVEL and EGL_MATCH_NATIVE_PIXMAP. */
static bool value_valid(EGLint attr, EGLint v)
{
    if (v == DONT_CARE) return attr != EGL_LEVEL && attr != EGL_MATCH_NATIVE_PIXMAP;
    switch (attr) {
    case EGL_BIND_TO_TEXTURE_RGB:
    case EGL_BIND_TO_TEXTURE_RGBA:
    case EGL_NATIVE_RENDERABLE: return v == EGL_TRUE || v == EGL_FALSE;
    case EGL_COLOR_BUFFER_TYPE: return v == EGL_RGB_BUFFER || v == EGL_LUMINANCE_BUFFER;
    case EGL_CONFIG_CAVEAT: return v == EGL_NONE || v == EGL_SLOW_CONFIG || v == EGL_NON_CONFORMANT_CONFIG;
    case EGL_TRANSPARENT_TYPE: return v == EGL_NONE || v == EGL_TRANSPARENT_RGB;
    case EGL_LEVEL:
    case EGL_MATCH_NATIVE_PIXMAP:
    case EGL_CONFIG_ID:
    case EGL_NATIVE_VISUAL_TYPE:
    case EGL_NATIVE_VISUAL_ID: return true;
    case EGL_CONFORMANT:
    case EGL_RENDERABLE_TYPE:
    case EGL_SURFACE_TYPE: return true; /* any mask; unknown bits simply match nothing */
    default: return v >= 0;               /* sizes, counts, intervals */
    }
}

typedef struct {
    EGLint want[SGL_ARRAY_SIZE(rules)];
    EGLint pixmap_depth;
} request;

static bool matches(const sgl_egl_config *c, const request *rq)
{
    if (rq->want[rule_index(EGL_CONFIG_ID)] != DONT_CARE)
        /* "If EGL_CONFIG_ID is specified, it is the only attribute
         * considered": every other one is ignored. */
        return c->id == rq->want[rule_index(EGL_CONFIG_ID)];
    for (int i = 0; i < NRULES; i++) {
        EGLint w = rq->want[i];
        if (w == DONT_CARE || rules[i].crit == IGNORED) continue;
        if (rules[i].crit == SPECIAL) {
            /* EGL_MATCH_NATIVE_PIXMAP: configs that can render to that
             * pixmap, i.e. of its depth (the caller looked it up). */
            if (w == EGL_NONE) continue;
            if (!c->has_glx || c->glx_single.depth != rq->pixmap_depth) return false;
            continue;
        }
        /* The transparent values are ignored unless a transparent type is
         * asked for (table 3.4 footnote). */
        if ((rules[i].attr == EGL_TRANSPARENT_RED_VALUE || rules[i].attr == EGL_TRANSPARENT_GREEN_VALUE ||
             rules[i].attr == EGL_TRANSPARENT_BLUE_VALUE) &&
            rq->want[rule_index(EGL_TRANSPARENT_TYPE)] == EGL_NONE)
            continue;
        EGLint have = 0;
        sgl_egl_config_attrib(c, rules[i].attr, &have);
        switch (rules[i].crit) {
        case AT_LEAST: if (have < w) return false; break;
        case EXACT: if (have != w) return false; break;
        case MASK: if ((have & w) != w) return false; break;
        default: break;
        }
    }
    return true;
}

static int color_bits(const sgl_egl_config *c, const request *rq)
{
    /* "the sum of the values of EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE
     * and EGL_ALPHA_SIZE" counting only the components requested as
     * nonzero and not EGL_DONT_CARE. */
    int sum = 0;
    const struct { EGLint attr; EGLint have; } comp[] = {
        {EGL_RED_SIZE, c->red}, {EGL_GREEN_SIZE, c->green}, {EGL_BLUE_SIZE, c->blue}, {EGL_ALPHA_SIZE, c->alpha},
    };
    for (size_t i = 0; i < SGL_ARRAY_SIZE(comp); i++) {
        EGLint w = rq->want[rule_index(comp[i].attr)];
        if (w != 0 && w != DONT_CARE) sum += comp[i].have;
    }
    return sum;
}

/* §3.4.1.2's sort keys, most important first: <0 if a sorts before b. */
static int compare(const sgl_egl_config *a, const sgl_egl_config *b, const request *rq)
{
    /* 1. EGL_CONFIG_CAVEAT (EGL_NONE < SLOW < NON_CONFORMANT) and 2.
     * EGL_COLOR_BUFFER_TYPE (RGB first) are the same for all of softgl's
     * configs. 3. More colour bits among the requested components first. */
    int ca = color_bits(a, rq), cb = color_bits(b, rq);
    if (ca != cb) return cb - ca;
    /* 4. smaller EGL_BUFFER_SIZE, 5./6. fewer sample buffers and samples, 7.
     * smaller EGL_DEPTH_SIZE, 8. smaller EGL_STENCIL_SIZE, 9. smaller alpha
     * mask (none), 10. EGL_NATIVE_VISUAL_TYPE (implementation-defined: not
     * used), 11. smaller EGL_CONFIG_ID. */
    int ba = a->red + a->green + a->blue + a->alpha, bb = b->red + b->green + b->blue + b->alpha;
    if (ba != bb) return ba - bb;
    if (a->samples != b->samples) return a->samples - b->samples;
    if (a->depth != b->depth) return a->depth - b->depth;
    if (a->stencil != b->stencil) return a->stencil - b->stencil;
    return a->id - b->id;
}

EGLint sgl_egl_choose(const sgl_egl_config *configs, int nconfigs, const EGLint *attribs, EGLint pixmap_depth,
                      const sgl_egl_config **out, int cap, int *n)
{
    request rq = {.pixmap_depth = pixmap_depth};
    for (int i = 0; i < NRULES; i++) rq.want[i] = rules[i].def;
    for (const EGLint *a = attribs; a && a[0] != EGL_NONE; a += 2) {
        int i = rule_index(a[0]);
        if (i < 0 || !value_valid(a[0], a[1])) return EGL_BAD_ATTRIBUTE;
        rq.want[i] = a[1];
    }
    const sgl_egl_config **all = malloc((size_t)(nconfigs ? nconfigs : 1) * sizeof(*all));
    if (!all) return EGL_BAD_ALLOC;
    int m = 0;
    for (int i = 0; i < nconfigs; i++)
        if (matches(&configs[i], &rq)) all[m++] = &configs[i];
    /* Insertion sort: a stable order over a dozen configs, and the keys
     * depend on the request (which qsort could not be given). */
    for (int i = 1; i < m; i++) {
        const sgl_egl_config *c = all[i];
        int j = i;
        for (; j > 0 && compare(c, all[j - 1], &rq) < 0; j--) all[j] = all[j - 1];
        all[j] = c;
    }
    if (out)
        for (int i = 0; i < m && i < cap; i++) out[i] = all[i];
    *n = out ? SGL_MIN(m, cap) : m;
    free(all);
    return EGL_SUCCESS;
}
