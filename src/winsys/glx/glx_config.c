/* GLX framebuffer configurations derived from the X server's visuals, and
 * the attribute matching of glXChooseFBConfig (GLX 1.4 §3.3.3, tables 3.1
 * and 3.4) and glXChooseVisual (GLX 1.4 §3.4, GLX 1.2 rules). Pure
 * functions over arrays: no X connection, so they are unit-tested without
 * a display. */
#include "winsys/glx/glx_internal.h"
#include "fb/sample_store.h"

#include <stdlib.h>
#include <string.h>

/* DONT_CARE is 0xFFFFFFFF: an int in attribute lists. */
#define DONT_CARE ((int)GLX_DONT_CARE)
#ifndef GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB
#define GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB 0x20B2 /* GLX_ARB_framebuffer_sRGB */
#endif

static int mask_bits(unsigned long m)
{
    return __builtin_popcountl(m);
}

bool sgl_glx_visual_format(int visual_class, int depth, int bits_per_pixel, unsigned long red_mask,
                           unsigned long green_mask, unsigned long blue_mask, bool host_lsb_first,
                           sgl_pixel_format *format, int rgba_bits[4])
{
    if (visual_class != TrueColor && visual_class != DirectColor) return false;
    /* softgl's pixel formats are byte orders of 8-bit channels (listed as
     * they lie in memory) and native-endian 565; an XImage created with the
     * host's byte order holds a 32-bit pixel value as a native integer, so
     * masks translate to memory order for a little-endian host as below.
     * Big-endian hosts are not handled (no such target). */
    if (!host_lsb_first) return false;
    if (bits_per_pixel == 32 && (depth == 24 || depth == 32)) {
        if (red_mask == 0xff0000 && green_mask == 0xff00 && blue_mask == 0xff)
            *format = SGL_FMT_BGRA8;      /* value 0xAARRGGBB = bytes B,G,R,A */
        else if (red_mask == 0xff && green_mask == 0xff00 && blue_mask == 0xff0000)
            *format = SGL_FMT_RGBA8;      /* value 0xAABBGGRR = bytes R,G,B,A */
        else
            return false;
        rgba_bits[0] = rgba_bits[1] = rgba_bits[2] = 8;
        /* A depth-32 visual's fourth byte is alpha the compositor sees; a
         * depth-24 visual has no alpha planes (GLX 1.4 §3.3.3: sizes are
         * those of the visual). */
        rgba_bits[3] = depth == 32 ? 8 : 0;
        return true;
    }
    if (bits_per_pixel == 24 && depth == 24) {
        if (red_mask == 0xff0000 && green_mask == 0xff00 && blue_mask == 0xff)
            *format = SGL_FMT_BGR8;
        else if (red_mask == 0xff && green_mask == 0xff00 && blue_mask == 0xff0000)
            *format = SGL_FMT_RGB8;
        else
            return false;
        rgba_bits[0] = rgba_bits[1] = rgba_bits[2] = 8;
        rgba_bits[3] = 0;
        return true;
    }
    if (bits_per_pixel == 16 && depth == 16 && red_mask == 0xf800 && green_mask == 0x7e0 && blue_mask == 0x1f) {
        *format = SGL_FMT_RGB565;
        rgba_bits[0] = mask_bits(red_mask);
        rgba_bits[1] = mask_bits(green_mask);
        rgba_bits[2] = mask_bits(blue_mask);
        rgba_bits[3] = 0;
        return true;
    }
    return false;
}

/* Ancillary buffer combinations offered for every visual: what fb/ can
 * store (depth 16/24/32, stencil 8) and what clients ask for in practice. */
static const struct { int depth, stencil; } ancillary[] = {
    {24, 8}, {0, 0}, {16, 0}, {24, 0}, {32, 0},
};

int sgl_glx_configs_for_visual(sgl_glx_config *out, int cap, VisualID vid, int visual_class, int depth,
                               int screen, sgl_pixel_format format, int bits_per_pixel, const int rgba_bits[4])
{
    int n = 0;
    /* The multisample configs (GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 4) come
     * after the others, each ancillary combination without accumulation
     * buffer (as llvmpipe offers them). */
    for (int samples = 0; samples <= SGL_SAMPLES; samples += SGL_SAMPLES)
    for (int db = 1; db >= 0; db--)
        for (int accum = 0; accum <= (samples ? 0 : 16); accum += 16)
            for (size_t a = 0; a < SGL_ARRAY_SIZE(ancillary); a++) {
                if (n >= cap) return n;
                sgl_glx_config *c = &out[n++];
                memset(c, 0, sizeof(*c));
                c->visualid = vid;
                c->visual_class = visual_class;
                c->depth = depth;
                c->screen = screen;
                c->format = format;
                c->bits_per_pixel = bits_per_pixel;
                c->red_bits = rgba_bits[0];
                c->green_bits = rgba_bits[1];
                c->blue_bits = rgba_bits[2];
                c->alpha_bits = rgba_bits[3];
                c->double_buffer = db;
                c->depth_bits = ancillary[a].depth;
                c->stencil_bits = ancillary[a].stencil;
                c->accum_bits = accum;
                c->samples = samples;
                /* The accumulation buffer is four floats per pixel kept in
                 * memory and walked per glAccum: slower and bigger than
                 * everything else, so it sorts last unless asked for. */
                c->caveat = accum ? GLX_SLOW_CONFIG : GLX_NONE;
                c->drawable_types = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT;
            }
    return n;
}

bool sgl_glx_config_attrib(const sgl_glx_config *c, int attribute, int *value)
{
    switch (attribute) {
    case GLX_USE_GL: *value = True; return true;
    case GLX_FBCONFIG_ID: *value = c->id; return true;
    case GLX_BUFFER_SIZE: *value = c->red_bits + c->green_bits + c->blue_bits + c->alpha_bits; return true;
    case GLX_LEVEL: *value = 0; return true;
    case GLX_RGBA: *value = True; return true;
    case GLX_DOUBLEBUFFER: *value = c->double_buffer; return true;
    case GLX_STEREO: *value = False; return true;
    case GLX_AUX_BUFFERS: *value = 0; return true;
    case GLX_RED_SIZE: *value = c->red_bits; return true;
    case GLX_GREEN_SIZE: *value = c->green_bits; return true;
    case GLX_BLUE_SIZE: *value = c->blue_bits; return true;
    case GLX_ALPHA_SIZE: *value = c->alpha_bits; return true;
    case GLX_DEPTH_SIZE: *value = c->depth_bits; return true;
    case GLX_STENCIL_SIZE: *value = c->stencil_bits; return true;
    case GLX_ACCUM_RED_SIZE:
    case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE: *value = c->accum_bits; return true;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_BIT; return true;
    case GLX_DRAWABLE_TYPE: *value = c->drawable_types; return true;
    case GLX_X_RENDERABLE: *value = c->visualid != 0; return true;
    case GLX_VISUAL_ID: *value = (int)c->visualid; return true;
    case GLX_X_VISUAL_TYPE: *value = c->visual_class == DirectColor ? GLX_DIRECT_COLOR : GLX_TRUE_COLOR; return true;
    case GLX_CONFIG_CAVEAT: *value = c->caveat; return true;
    case GLX_TRANSPARENT_TYPE: *value = GLX_NONE; return true;
    case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: *value = 0; return true;
    /* Pbuffers are plain memory; the limit is the viewport limit. */
    case GLX_MAX_PBUFFER_WIDTH:
    case GLX_MAX_PBUFFER_HEIGHT: *value = 16384; return true;
    case GLX_MAX_PBUFFER_PIXELS: *value = 16384 * 16384; return true;
    case GLX_SAMPLE_BUFFERS: *value = c->samples ? 1 : 0; return true;
    case GLX_SAMPLES: *value = c->samples; return true;
    case GLX_SCREEN: *value = c->screen; return true;
    default: return false;
    }
}

/* ---- matching ---- */

typedef struct request {
    int id, buffer_size, level, doublebuffer, stereo, aux;
    int rgba[4], depth, stencil, accum[4];
    int render_type, drawable_type, x_renderable, visual_type, caveat, transparent;
    int sample_buffers, samples;
    bool rgba_mode;      /* glXChooseVisual: GLX_RGBA given */
    bool visual_syntax;
} request;

static bool parse(const int *attribs, bool fbconfig_syntax, request *r)
{
    memset(r, 0, sizeof(*r));
    r->visual_syntax = !fbconfig_syntax;
    r->id = DONT_CARE;
    r->level = 0;
    r->stereo = False;
    r->render_type = GLX_RGBA_BIT;
    r->drawable_type = GLX_WINDOW_BIT;
    r->x_renderable = DONT_CARE;
    r->visual_type = DONT_CARE;
    r->caveat = DONT_CARE;
    r->transparent = GLX_NONE;
    /* GLX 1.3 table 3.4 default for GLX_DOUBLEBUFFER is "don't care";
     * glXChooseVisual (GLX 1.4 §3.4) considers single-buffered visuals only
     * unless the GLX_DOUBLEBUFFER token is present. */
    r->doublebuffer = fbconfig_syntax ? DONT_CARE : False;
    if (!attribs) return true;
    for (const int *a = attribs; *a != None; a++) {
        int name = *a;
        if (!fbconfig_syntax) {
            /* Boolean tokens without a value in glXChooseVisual. */
            if (name == GLX_USE_GL) continue;
            if (name == GLX_RGBA) { r->rgba_mode = true; continue; }
            if (name == GLX_DOUBLEBUFFER) { r->doublebuffer = True; continue; }
            if (name == GLX_STEREO) { r->stereo = True; continue; }
        }
        int v = a[1];
        a++;
        switch (name) {
        case GLX_FBCONFIG_ID: r->id = v; break;
        case GLX_BUFFER_SIZE: r->buffer_size = v; break;
        case GLX_LEVEL: r->level = v; break;
        case GLX_DOUBLEBUFFER: r->doublebuffer = v; break;
        case GLX_STEREO: r->stereo = v; break;
        case GLX_AUX_BUFFERS: r->aux = v; break;
        case GLX_RED_SIZE: r->rgba[0] = v; break;
        case GLX_GREEN_SIZE: r->rgba[1] = v; break;
        case GLX_BLUE_SIZE: r->rgba[2] = v; break;
        case GLX_ALPHA_SIZE: r->rgba[3] = v; break;
        case GLX_DEPTH_SIZE: r->depth = v; break;
        case GLX_STENCIL_SIZE: r->stencil = v; break;
        case GLX_ACCUM_RED_SIZE: r->accum[0] = v; break;
        case GLX_ACCUM_GREEN_SIZE: r->accum[1] = v; break;
        case GLX_ACCUM_BLUE_SIZE: r->accum[2] = v; break;
        case GLX_ACCUM_ALPHA_SIZE: r->accum[3] = v; break;
        case GLX_RENDER_TYPE: r->render_type = v; break;
        case GLX_DRAWABLE_TYPE: r->drawable_type = v; break;
        case GLX_X_RENDERABLE: r->x_renderable = v; break;
        /* GLX_EXT_visual_info lets glXChooseVisual name the visual type too
         * (SDL2 asks for GLX_DIRECT_COLOR that way). */
        case GLX_X_VISUAL_TYPE: r->visual_type = v; break;
        case GLX_CONFIG_CAVEAT: r->caveat = v; break;
        case GLX_TRANSPARENT_TYPE: r->transparent = v; break;
        case GLX_TRANSPARENT_INDEX_VALUE:
        case GLX_TRANSPARENT_RED_VALUE:
        case GLX_TRANSPARENT_GREEN_VALUE:
        case GLX_TRANSPARENT_BLUE_VALUE:
        case GLX_TRANSPARENT_ALPHA_VALUE: break;  /* only matter for transparent configs: none */
        case GLX_SAMPLE_BUFFERS: r->sample_buffers = v; break;
        case GLX_SAMPLES: r->samples = v; break;
        case GLX_VISUAL_ID: break;                 /* not a selection criterion (table 3.4) */
        case GLX_MAX_PBUFFER_WIDTH:
        case GLX_MAX_PBUFFER_HEIGHT:
        case GLX_MAX_PBUFFER_PIXELS: break;        /* ignored for selection (table 3.4) */
        /* sRGB-capable framebuffers (asked for by SDL2 and GLFW) are not
         * offered; a request for one matches nothing, "don't care" passes. */
        case GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB:
            if (v == True) r->caveat = -1;  /* impossible: matches no config */
            break;
        default:
            return false;
        }
    }
    return true;
}

static bool at_least(int have, int want)
{
    return want == DONT_CARE || have >= want;
}

static bool matches(const sgl_glx_config *c, const request *r)
{
    if (r->visual_syntax && !r->rgba_mode) return false;  /* colour-index visuals: none offered */
    if (r->id != DONT_CARE && c->id != r->id) return false;
    if (!at_least(c->red_bits + c->green_bits + c->blue_bits + c->alpha_bits, r->buffer_size)) return false;
    if (r->level != 0) return false;
    if (r->doublebuffer != DONT_CARE && (bool)r->doublebuffer != c->double_buffer) return false;
    if (r->stereo != DONT_CARE && r->stereo) return false;
    if (!at_least(0, r->aux)) return false;
    if (!at_least(c->red_bits, r->rgba[0]) || !at_least(c->green_bits, r->rgba[1]) ||
        !at_least(c->blue_bits, r->rgba[2]) || !at_least(c->alpha_bits, r->rgba[3]))
        return false;
    if (!at_least(c->depth_bits, r->depth) || !at_least(c->stencil_bits, r->stencil)) return false;
    for (int i = 0; i < 4; i++)
        if (!at_least(c->accum_bits, r->accum[i])) return false;
    if (r->render_type != DONT_CARE && !(r->render_type & GLX_RGBA_BIT)) return false;
    if (r->drawable_type != DONT_CARE && (r->drawable_type & ~c->drawable_types)) return false;
    if (r->x_renderable != DONT_CARE && r->x_renderable && !c->visualid) return false;
    if (r->visual_type != DONT_CARE) {
        int t = c->visual_class == DirectColor ? GLX_DIRECT_COLOR : GLX_TRUE_COLOR;
        if (t != r->visual_type) return false;
    }
    if (r->caveat != DONT_CARE && c->caveat != r->caveat) return false;
    if (r->transparent != DONT_CARE && r->transparent != GLX_NONE) return false;
    if (!at_least(c->samples ? 1 : 0, r->sample_buffers) || !at_least(c->samples, r->samples)) return false;
    return true;
}

static int caveat_rank(int caveat)
{
    return caveat == GLX_NONE ? 0 : caveat == GLX_SLOW_CONFIG ? 1 : 2;
}

static int want(int v) { return v == DONT_CARE ? 0 : v; }

/* The sum of the colour sizes the request asked for (table 3.4 note). */
static int requested_color_bits(const sgl_glx_config *c, const request *r)
{
    int bits[4] = {c->red_bits, c->green_bits, c->blue_bits, c->alpha_bits};
    int sum = 0;
    for (int i = 0; i < 4; i++)
        if (want(r->rgba[i]) > 0) sum += bits[i];
    return sum;
}

/* qsort has no context argument in C11; a thread-local carries the
 * request into compare() and keeps concurrent callers apart. */
static _Thread_local const request *sort_request;

#define CMP(a, b)                                 \
    do {                                          \
        if ((a) != (b)) return (a) < (b) ? -1 : 1; \
    } while (0)

/* Negative: x is better. */
static int compare(const void *pa, const void *pb)
{
    const sgl_glx_config *x = *(const sgl_glx_config *const *)pa;
    const sgl_glx_config *y = *(const sgl_glx_config *const *)pb;
    const request *r = sort_request;
    CMP(caveat_rank(x->caveat), caveat_rank(y->caveat));
    if (r->visual_syntax) {
        /* ARB_multisample: fewer sample buffers and samples first. */
        CMP(x->samples, y->samples);
        /* GLX 1.2 glXChooseVisual: for each size asked as 0 the smallest
         * is preferred, otherwise the largest of at least the minimum
         * (stencil: always the smallest). */
        int xc[4] = {x->red_bits, x->green_bits, x->blue_bits, x->alpha_bits};
        int yc[4] = {y->red_bits, y->green_bits, y->blue_bits, y->alpha_bits};
        for (int i = 0; i < 4; i++) {
            if (want(r->rgba[i]) == 0) CMP(xc[i], yc[i]);
            else CMP(yc[i], xc[i]);
        }
        if (want(r->depth) == 0) CMP(x->depth_bits, y->depth_bits);
        else CMP(y->depth_bits, x->depth_bits);
        CMP(x->stencil_bits, y->stencil_bits);
        int wa = want(r->accum[0]) + want(r->accum[1]) + want(r->accum[2]) + want(r->accum[3]);
        if (wa == 0) CMP(x->accum_bits, y->accum_bits);
        else CMP(y->accum_bits, x->accum_bits);
        CMP(x->visual_class == DirectColor, y->visual_class == DirectColor);
        CMP(x->id, y->id);
        return 0;
    }
    /* GLX 1.4 table 3.4 sort priorities 1..12. */
    CMP(requested_color_bits(y, r), requested_color_bits(x, r));
    CMP(x->red_bits + x->green_bits + x->blue_bits + x->alpha_bits,
        y->red_bits + y->green_bits + y->blue_bits + y->alpha_bits);
    CMP(x->double_buffer, y->double_buffer);
    /* aux buffers (always 0), sample buffers, samples: smaller first */
    CMP(x->samples, y->samples);
    CMP(y->depth_bits, x->depth_bits);
    CMP(x->stencil_bits, y->stencil_bits);
    CMP(y->accum_bits, x->accum_bits);
    CMP(x->visual_class == DirectColor, y->visual_class == DirectColor);
    CMP(x->id, y->id);
    return 0;
}

bool sgl_glx_choose(const sgl_glx_config *configs, int nconfigs, const int *attribs, bool fbconfig_syntax,
                    const sgl_glx_config **out, int *n)
{
    request r;
    *n = 0;
    if (!parse(attribs, fbconfig_syntax, &r)) return false;
    for (int i = 0; i < nconfigs; i++)
        if (matches(&configs[i], &r)) out[(*n)++] = &configs[i];
    sort_request = &r;
    qsort(out, (size_t)*n, sizeof(*out), compare);
    sort_request = NULL;
    return true;
}
