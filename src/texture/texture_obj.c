/* Texture objects, their images and completeness (GL 2.1 spec 3.8.1,
 * 3.8.10, 3.8.12), automatic mipmap generation (3.8.8). */
#include "texture/texture.h"
#include "raster/bins.h"
#include "api/framebuffer_object.h"
#include "state/shared.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int sgl_tex_target_index(GLenum target)
{
    switch (target) {
    case GL_TEXTURE_1D: return SGL_TEX_1D;
    case GL_TEXTURE_2D: return SGL_TEX_2D;
    case GL_TEXTURE_3D: return SGL_TEX_3D;
    case GL_TEXTURE_CUBE_MAP: return SGL_TEX_CUBE;
    case GL_TEXTURE_RECTANGLE_ARB: return SGL_TEX_RECT;
    default: return -1;
    }
}

static const GLenum target_enums[SGL_TEX_TARGETS] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D,
                                                     GL_TEXTURE_CUBE_MAP, GL_TEXTURE_RECTANGLE_ARB};

void sgl_tex_set_target(sgl_tex_object *o, GLenum target)
{
    o->target = target;
    o->dims = target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_3D ? 3 : 2;
    o->faces = target == GL_TEXTURE_CUBE_MAP ? SGL_TEX_FACES : 1;
    if (target == GL_TEXTURE_RECTANGLE_ARB) {
        /* ARB_texture_rectangle: initially CLAMP_TO_EDGE and LINEAR (a new
         * object's first bind; the default and proxy objects at creation). */
        o->wrap_s = o->wrap_t = o->wrap_r = GL_CLAMP_TO_EDGE;
        o->min_filter = GL_LINEAR;
    }
}

void sgl_tex_object_init(sgl_tex_object *o, GLuint name, GLenum target)
{
    memset(o, 0, sizeof(*o));
    o->name = name;
    /* Table 6.17 initial values. */
    o->min_filter = GL_NEAREST_MIPMAP_LINEAR;
    o->mag_filter = GL_LINEAR;
    o->wrap_s = o->wrap_t = o->wrap_r = GL_REPEAT;
    sgl_tex_set_target(o, target);
    o->min_lod = -1000.0f;
    o->max_lod = 1000.0f;
    o->base_level = 0;
    o->max_level = 1000;
    o->priority = 1.0f;
    o->depth_mode = GL_LUMINANCE;
    o->compare_mode = GL_NONE;
    o->compare_func = GL_LEQUAL;
    o->dirty = true;
    o->refcount = 1;
}

static sgl_tex_object *new_object(GLuint name, GLenum target)
{
    sgl_tex_object *o = malloc(sizeof(*o));
    if (o) sgl_tex_object_init(o, name, target);
    return o;
}

static void free_object(sgl_tex_object *o)
{
    for (int f = 0; f < SGL_TEX_FACES; f++)
        for (int l = 0; l < SGL_MAX_TEXTURE_LEVELS; l++) sgl_tex_image_free(&o->image[f][l]);
    free(o);
}

void sgl_tex_ref(sgl_tex_object *o) { __atomic_add_fetch(&o->refcount, 1, __ATOMIC_RELAXED); }

void sgl_tex_unref(sgl_tex_object *o)
{
    if (o && __atomic_sub_fetch(&o->refcount, 1, __ATOMIC_ACQ_REL) == 0) free_object(o);
}

sgl_texture_state *sgl_texture_state_create(void)
{
    sgl_texture_state *ts = calloc(1, sizeof(*ts));
    if (!ts) return NULL;
    for (int t = 0; t < SGL_TEX_TARGETS; t++) {
        ts->default_obj[t] = new_object(0, target_enums[t]);
        ts->proxy[t] = new_object(0, target_enums[t]);
        if (!ts->default_obj[t] || !ts->proxy[t]) {
            sgl_texture_state_destroy(ts);
            return NULL;
        }
    }
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
        sgl_tex_unit *tu = &ts->unit[u];
        for (int t = 0; t < SGL_TEX_TARGETS; t++) {
            tu->bound[t] = ts->default_obj[t];
            sgl_tex_ref(ts->default_obj[t]);
        }
        /* Table 6.19/6.20 initial values. */
        tu->env_mode = GL_MODULATE;
        tu->combine_rgb = tu->combine_alpha = GL_MODULATE;
        tu->source_rgb[0] = tu->source_alpha[0] = GL_TEXTURE;
        tu->source_rgb[1] = tu->source_alpha[1] = GL_PREVIOUS;
        tu->source_rgb[2] = tu->source_alpha[2] = GL_CONSTANT;
        for (int i = 0; i < 3; i++) tu->operand_alpha[i] = GL_SRC_ALPHA;
        tu->operand_rgb[0] = tu->operand_rgb[1] = GL_SRC_COLOR;
        tu->operand_rgb[2] = GL_SRC_ALPHA;
        tu->rgb_scale = tu->alpha_scale = 1.0f;
        for (int c = 0; c < 4; c++) {
            tu->gen[c].mode = GL_EYE_LINEAR;
        }
        /* Table 6.18: s plane (1,0,0,0), t plane (0,1,0,0), r, q zero. */
        tu->gen[0].object_plane[0] = tu->gen[0].eye_plane[0] = 1.0f;
        tu->gen[1].object_plane[1] = tu->gen[1].eye_plane[1] = 1.0f;
    }
    return ts;
}

void sgl_texture_state_destroy(sgl_texture_state *ts)
{
    if (!ts) return;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++)
        for (int t = 0; t < SGL_TEX_TARGETS; t++) sgl_tex_unref(ts->unit[u].bound[t]);
    for (int t = 0; t < SGL_TEX_TARGETS; t++) {
        sgl_tex_unref(ts->default_obj[t]);
        sgl_tex_unref(ts->proxy[t]);
    }
    free(ts);
}

sgl_tex_object *sgl_tex_lookup(sgl_shared *s, GLuint name)
{
    pthread_mutex_lock(&s->lock);
    sgl_tex_object *o = sgl_name_map_find(&s->textures, name);
    pthread_mutex_unlock(&s->lock);
    return o;
}

sgl_tex_object *sgl_tex_create(sgl_shared *s, GLuint name)
{
    sgl_tex_object *o = new_object(name, 0);
    if (!o) return NULL;
    o->dims = 0;
    o->faces = 1;
    pthread_mutex_lock(&s->lock);
    sgl_tex_object *had = sgl_name_map_find(&s->textures, name);
    void *r = had ? (void *)-1 : sgl_name_map_set(&s->textures, name, o);
    if (!had && r != (void *)-1 && name >= s->texture_next_name) s->texture_next_name = name + 1;
    pthread_mutex_unlock(&s->lock);
    if (had) {
        /* Another context of the group made it in the meantime. */
        free_object(o);
        return had;
    }
    if (r == (void *)-1) {
        free_object(o);
        return NULL;
    }
    return o;
}

sgl_tex_object *sgl_tex_remove(sgl_shared *s, GLuint name)
{
    pthread_mutex_lock(&s->lock);
    sgl_tex_object *o = sgl_name_map_remove(&s->textures, name);
    pthread_mutex_unlock(&s->lock);
    if (o) o->deleted = true; /* references (bindings, pushed groups) may outlive the name */
    return o;
}

sgl_tex_object *sgl_tex_gen(sgl_shared *s)
{
    sgl_tex_object *o = new_object(0, 0);
    if (!o) return NULL;
    o->dims = 0;
    o->faces = 1;
    pthread_mutex_lock(&s->lock);
    GLuint name = s->texture_next_name;
    while (name == 0 || sgl_name_map_find(&s->textures, name)) name++;
    o->name = name;
    bool stored = sgl_name_map_set(&s->textures, name, o) != (void *)-1;
    if (stored) s->texture_next_name = name + 1;
    pthread_mutex_unlock(&s->lock);
    if (!stored) {
        free_object(o);
        return NULL;
    }
    return o;
}

int sgl_tex_unit_target(const sgl_context *ctx, int unit)
{
    /* 3.8.15: cube map texturing takes precedence over the others; then
     * "the one with the highest dimensionality is used" (3D, 2D, 1D);
     * ARB_texture_rectangle puts rectangle textures between cube and 3D. */
    const bool *en = ctx->texture_enabled[unit];
    if (en[3]) return SGL_TEX_CUBE;
    if (en[4]) return SGL_TEX_RECT;
    if (en[2]) return SGL_TEX_3D;
    if (en[1]) return SGL_TEX_2D;
    if (en[0]) return SGL_TEX_1D;
    return -1;
}

/* ---- formats ---- */

GLenum sgl_tex_base_format(GLint f)
{
    switch (f) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: return GL_ALPHA;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
        return GL_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
        return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
        return GL_INTENSITY;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16:
        return GL_RGB;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16:
        return GL_RGBA;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
    case GL_DEPTH_STENCIL: case GL_DEPTH24_STENCIL8: /* EXT_packed_depth_stencil: depth, stencil beside it */
        return GL_DEPTH_COMPONENT;
    /* Generic compressed formats (GL 1.3, 3.8.1, table 3.17): softgl keeps
     * them uncompressed, as the spec allows. */
    case GL_COMPRESSED_ALPHA: return GL_ALPHA;
    case GL_COMPRESSED_LUMINANCE: return GL_LUMINANCE;
    case GL_COMPRESSED_LUMINANCE_ALPHA: return GL_LUMINANCE_ALPHA;
    case GL_COMPRESSED_INTENSITY: return GL_INTENSITY;
    case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGB_S3TC_DXT1_EXT: return GL_RGB;
    case GL_COMPRESSED_RGBA: case GL_COMPRESSED_RGBA_S3TC_DXT1_EXT: case GL_COMPRESSED_RGBA_S3TC_DXT3_EXT:
    case GL_COMPRESSED_RGBA_S3TC_DXT5_EXT:
        return GL_RGBA;
    /* sRGB formats (GL 2.1 3.8.1 table 3.17, EXT_texture_sRGB). */
    case GL_SRGB: case GL_SRGB8: case GL_COMPRESSED_SRGB: case GL_COMPRESSED_SRGB_S3TC_DXT1_EXT: return GL_RGB;
    case GL_SRGB_ALPHA: case GL_SRGB8_ALPHA8: case GL_COMPRESSED_SRGB_ALPHA:
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT: case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT:
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT:
        return GL_RGBA;
    case GL_SLUMINANCE: case GL_SLUMINANCE8: case GL_COMPRESSED_SLUMINANCE: return GL_LUMINANCE;
    case GL_SLUMINANCE_ALPHA: case GL_SLUMINANCE8_ALPHA8: case GL_COMPRESSED_SLUMINANCE_ALPHA:
        return GL_LUMINANCE_ALPHA;
    default: return 0;
    }
}

bool sgl_tex_is_srgb(GLenum f)
{
    switch (f) {
    case GL_SRGB: case GL_SRGB8: case GL_SRGB_ALPHA: case GL_SRGB8_ALPHA8:
    case GL_SLUMINANCE: case GL_SLUMINANCE8: case GL_SLUMINANCE_ALPHA: case GL_SLUMINANCE8_ALPHA8:
    case GL_COMPRESSED_SRGB: case GL_COMPRESSED_SRGB_ALPHA: case GL_COMPRESSED_SLUMINANCE:
    case GL_COMPRESSED_SLUMINANCE_ALPHA:
    case GL_COMPRESSED_SRGB_S3TC_DXT1_EXT: case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT:
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT: case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT:
        return true;
    default: return false;
    }
}

/* Stored resolution: the sized formats below 8 bits keep their precision
 * (the chosen formats of an 8-bit-per-channel implementation: R3G3B2,
 * RGB5 for RGB4/RGB5, RGBA4 for RGBA2/RGBA4, RGB5A1); everything else is
 * 8 bits per component. */
static void format_bits(GLenum internal, GLenum base, unsigned char bits[4])
{
    unsigned char r = 8, g = 8, b = 8, a = 8;
    switch (internal) {
    case GL_R3_G3_B2: r = 3; g = 3; b = 2; break;
    case GL_RGB4: case GL_RGB5: r = g = b = 5; break;
    case GL_RGBA2: case GL_RGBA4: r = g = b = a = 4; break;
    case GL_RGB5_A1: r = g = b = 5; a = 1; break;
    default: break;
    }
    switch (base) {
    case GL_ALPHA: r = g = b = 0; break;
    case GL_LUMINANCE: case GL_INTENSITY: g = b = 0; a = base == GL_INTENSITY ? 0 : 0; break;
    case GL_LUMINANCE_ALPHA: g = b = 0; break;
    case GL_RGB: a = 0; break;
    case GL_DEPTH_COMPONENT: r = g = b = a = 0; break;
    default: break;
    }
    bits[0] = r;
    bits[1] = g;
    bits[2] = b;
    bits[3] = a;
}

static uint8_t quant(float c, int bits)
{
    c = sgl_clampf(c, 0.0f, 1.0f);
    if (bits >= 8 || bits == 0) return (uint8_t)(c * 255.0f + 0.5f);
    int m = (1 << bits) - 1;
    int q = (int)(c * (float)m + 0.5f);
    return (uint8_t)((q * 255 * 2 + m) / (2 * m));
}

/* A depth value as a DEPTH_COMPONENT image stores it: clamped to [0, 1]
 * and rounded to the format's resolution (an unsigned normalised depth,
 * 2.14.9), kept as a float. */
static float quant_depth(float z, int bits)
{
    double d = sgl_clampf(z, 0.0f, 1.0f);
    if (bits >= 32) return (float)d;
    double m = (double)((1u << bits) - 1u);
    return (float)(floor(d * m + 0.5) / m);
}

void sgl_tex_store_depth(const sgl_tex_image *img, uint8_t *t, float z)
{
    float q = quant_depth(z, img->depth_bits);
    memcpy(t, &q, sizeof q);
}

void sgl_tex_store_texel(const sgl_tex_image *img, uint8_t *t, const float c[4])
{
    const unsigned char *bits = img->bits;
    switch (img->base_format) {
    case GL_DEPTH_COMPONENT: sgl_tex_store_depth(img, t, c[0]); break;
    case GL_ALPHA: t[0] = t[1] = t[2] = 0; t[3] = quant(c[3], 8); break;
    case GL_LUMINANCE: t[0] = t[1] = t[2] = quant(c[0], 8); t[3] = 255; break;
    case GL_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = quant(c[0], 8); t[3] = quant(c[3], 8); break;
    case GL_INTENSITY: t[0] = t[1] = t[2] = t[3] = quant(c[0], 8); break;
    case GL_RGB:
        t[0] = quant(c[0], bits[0]); t[1] = quant(c[1], bits[1]); t[2] = quant(c[2], bits[2]); t[3] = 255;
        break;
    default:
        for (int k = 0; k < 4; k++) t[k] = quant(c[k], bits[k]);
        break;
    }
}

void sgl_tex_fetch_rgba(const sgl_tex_image *img, const uint8_t *t, float c[4])
{
    const float s = 1.0f / 255.0f;
    c[0] = t[0] * s;
    c[1] = t[1] * s;
    c[2] = t[2] * s;
    c[3] = t[3] * s;
    switch (img->base_format) {
    case GL_DEPTH_COMPONENT: c[0] = sgl_tex_depth_texel(t); c[1] = c[2] = 0.0f; c[3] = 1.0f; break;
    case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: c[1] = c[2] = 0.0f; break;
    case GL_INTENSITY: c[1] = c[2] = 0.0f; c[3] = 1.0f; break;
    default: break;
    }
}

void sgl_tex_image_free(sgl_tex_image *img)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    free(img->blocks);
    free(img->data);
    free(img->stencil);
    memset(img, 0, sizeof(*img));
    sgl_fbo_texture_storage_changed(img); /* a framebuffer object may view it */
}

bool sgl_tex_image_alloc(sgl_tex_image *img, int dims, int w, int h, int d, int border, GLenum internal_format,
                         bool proxy)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    /* The new storage first: when it cannot be had the level keeps its
     * image and state (spec 2.5, GL_OUT_OF_MEMORY changes nothing). */
    void *data = NULL;
    if (!proxy && w != 0 && h != 0 && d != 0) {
        size_t b = (size_t)border;
        size_t n = ((size_t)w + 2 * b) * ((size_t)h + (dims >= 2 ? 2 * b : 0)) * ((size_t)d + (dims >= 3 ? 2 * b : 0));
        if (!(data = calloc(n, 4))) return false;
    }
    /* An S3TC image also keeps its blocks (texture/s3tc.c). */
    void *blocks = NULL;
    size_t blocks_size = sgl_tex_is_s3tc(internal_format) ? sgl_s3tc_image_size(internal_format, w, h) : 0;
    if (data && blocks_size && !(blocks = calloc(blocks_size, 1))) {
        free(data);
        return false;
    }
    /* A depth-stencil image keeps its stencil indices beside the depths. */
    void *stencil = NULL;
    if (data && sgl_tex_is_depth_stencil(internal_format)) {
        size_t b = (size_t)border;
        size_t n = ((size_t)w + 2 * b) * ((size_t)h + (dims >= 2 ? 2 * b : 0)) * ((size_t)d + (dims >= 3 ? 2 * b : 0));
        if (!(stencil = calloc(n, 1))) {
            free(data);
            free(blocks);
            return false;
        }
    }
    sgl_tex_image_free(img);
    if (w == 0 || h == 0 || d == 0) return true; /* a zero-sized image: the level is "not there" */
    img->width = w;
    img->height = h;
    img->depth = d;
    img->border = border;
    img->bx = border;
    img->by = dims >= 2 ? border : 0;
    img->bz = dims >= 3 ? border : 0;
    img->internal_format = internal_format;
    img->base_format = sgl_tex_base_format((GLint)internal_format);
    format_bits(internal_format, img->base_format, img->bits);
    img->srgb = sgl_tex_is_srgb(internal_format);
    if (img->base_format == GL_DEPTH_COMPONENT)
        /* The resolution llvmpipe picks as well: 16 bits for DEPTH_COMPONENT16,
         * 32 for DEPTH_COMPONENT32, 24 for the others. */
        img->depth_bits = internal_format == GL_DEPTH_COMPONENT16 ? 16
                          : internal_format == GL_DEPTH_COMPONENT32 ? 32 : 24;
    img->row_texels = w + 2 * img->bx;
    img->image_texels = img->row_texels * (h + 2 * img->by);
    if (proxy) return true;
    img->data = data;
    img->stencil = stencil;
    img->blocks = blocks;
    img->blocks_size = blocks ? blocks_size : 0;
    sgl_fbo_texture_storage_changed(img);
    return true;
}

/* ---- completeness (3.8.10) ---- */

static int floor_log2(int v)
{
    int l = 0;
    while (v > 1) {
        v >>= 1;
        l++;
    }
    return l;
}

/* Whether face f's levels base+1 .. q match the base level (the mipmap
 * completeness conditions of 3.8.10). */
static bool face_mipmap_complete(const sgl_tex_object *o, int f, int q)
{
    const sgl_tex_image *b = &o->image[f][o->base_level];
    for (int l = o->base_level + 1; l <= q; l++) {
        const sgl_tex_image *im = &o->image[f][l];
        int k = l - o->base_level;
        int w = SGL_MAX(1, b->width >> k);
        int h = o->dims >= 2 ? SGL_MAX(1, b->height >> k) : 1;
        int d = o->dims >= 3 ? SGL_MAX(1, b->depth >> k) : 1;
        if (!im->data || im->width != w || im->height != h || im->depth != d) return false;
        if (im->internal_format != b->internal_format || im->border != b->border) return false;
    }
    return true;
}

bool sgl_tex_cube_complete(const sgl_tex_object *o)
{
    /* 3.8.10 "cube complete": the six base images have the same positive,
     * square size, and the same internal format and border. */
    if (o->base_level >= SGL_MAX_TEXTURE_LEVELS) return false;
    const sgl_tex_image *b = &o->image[0][o->base_level];
    if (b->width == 0 || !b->data || b->width != b->height) return false;
    for (int f = 1; f < SGL_TEX_FACES; f++) {
        const sgl_tex_image *im = &o->image[f][o->base_level];
        if (!im->data || im->width != b->width || im->height != b->height ||
            im->internal_format != b->internal_format || im->border != b->border)
            return false;
    }
    return true;
}

bool sgl_tex_complete(sgl_tex_object *o)
{
    if (!o->dirty) return o->complete;
    o->dirty = false;
    o->complete = false;
    o->last_level = o->base_level;
    if (o->base_level >= SGL_MAX_TEXTURE_LEVELS || o->base_level > o->max_level) return false;
    const sgl_tex_image *b = &o->image[0][o->base_level];
    if (b->width == 0 || !b->data) return false;
    if (o->faces == SGL_TEX_FACES && !sgl_tex_cube_complete(o)) return false;
    /* Border colour as the base format shows it (3.8.9: the border colour
     * is treated as a texel of the base internal format); a depth
     * texture's is the red component as a depth (3.8.8). */
    if (b->base_format == GL_DEPTH_COMPONENT) {
        o->border_depth = sgl_clampf(o->border_color[0], 0.0f, 1.0f);
        memset(o->border_ub, 0, sizeof o->border_ub);
    } else {
        sgl_tex_store_texel(b, o->border_ub, o->border_color);
    }
    if (o->min_filter == GL_NEAREST || o->min_filter == GL_LINEAR) {
        o->complete = true;
        return true;
    }
    int size = SGL_MAX(b->width, SGL_MAX(o->dims >= 2 ? b->height : 1, o->dims >= 3 ? b->depth : 1));
    int p = floor_log2(size) + o->base_level;
    int q = SGL_MIN(p, o->max_level);
    if (q >= SGL_MAX_TEXTURE_LEVELS) q = SGL_MAX_TEXTURE_LEVELS - 1;
    /* Cube maps: "cube mipmap complete", each face mipmap complete (and the
     * faces cube complete, checked above). */
    for (int f = 0; f < o->faces; f++)
        if (!face_mipmap_complete(o, f, q)) return false;
    o->last_level = q;
    o->complete = true;
    return true;
}

/* ---- automatic mipmap generation ---- */

/* The two source texels and weights along one dimension of texel i of a
 * level of size dst made from one of size src: the linear sample at the
 * centre of texel i, (i + 1/2) src/dst, clamped to the edge. When src is
 * 2 dst this is the 2x2 box filter (weights 1/2 and 1/2, the rounding of
 * an integer average); for a non-power-of-two size, whose next level is
 * floor(src/2) (GL 2.0 spec 3.8.8), the texels in between are weighted
 * by distance rather than an odd last row being left out, as llvmpipe's
 * generated levels are (measured: tests/ref gl20_npot_mipmap). */
typedef struct mip_tap {
    int i[2];
    float w[2];
} mip_tap;

static mip_tap mip_taps(int i, int src, int dst)
{
    mip_tap t;
    double u = ((double)i + 0.5) * (double)src / (double)dst - 0.5;
    int i0 = (int)floor(u);
    float f = (float)(u - i0);
    t.i[0] = SGL_CLAMP(i0, 0, src - 1);
    t.i[1] = SGL_CLAMP(i0 + 1, 0, src - 1);
    t.w[0] = 1.0f - f;
    t.w[1] = f;
    return t;
}

void sgl_tex_generate_mipmap(sgl_tex_object *o, int face)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    int base = o->base_level;
    if (base >= SGL_MAX_TEXTURE_LEVELS) return;
    sgl_tex_image *lv = o->image[face];
    const sgl_tex_image *b = &lv[base];
    if (!b->data) return;
    int size = SGL_MAX(b->width, SGL_MAX(b->height, b->depth));
    int q = SGL_MIN(floor_log2(size) + base, o->max_level);
    if (q >= SGL_MAX_TEXTURE_LEVELS) q = SGL_MAX_TEXTURE_LEVELS - 1;
    const bool depth = b->base_format == GL_DEPTH_COMPONENT;
    for (int l = base + 1; l <= q; l++) {
        const sgl_tex_image *s = &lv[l - 1];
        sgl_tex_image *d = &lv[l];
        int w = SGL_MAX(1, s->width / 2), h = SGL_MAX(1, s->height / 2), dp = SGL_MAX(1, s->depth / 2);
        /* "derived arrays ... have the same border width as the base" but
         * the border texels are not filtered: GL 2.1 leaves them as the
         * box filter of the interior's edge; they are rebuilt as zero
         * here. */
        if (!sgl_tex_image_alloc(d, o->dims, w, h, dp, s->border, s->internal_format, false)) return;
        d->srgb = s->srgb; /* a generic sRGB format reports its linear base (api/gl_texture.c) */
        for (int k = 0; k < dp; k++) {
            mip_tap tz = mip_taps(k, s->depth, dp);
            for (int j = 0; j < h; j++) {
                mip_tap ty = mip_taps(j, s->height, h);
                for (int i = 0; i < w; i++) {
                    mip_tap tx = mip_taps(i, s->width, w);
                    float acc[4] = {0, 0, 0, 0};
                    double zacc = 0.0;
                    for (int c = 0; c < 2; c++)
                        for (int bb = 0; bb < 2; bb++)
                            for (int a = 0; a < 2; a++) {
                                float wgt = tx.w[a] * ty.w[bb] * tz.w[c];
                                if (wgt == 0.0f) continue;
                                const uint8_t *t = sgl_tex_texel(s, tx.i[a], ty.i[bb], tz.i[c]);
                                if (depth) zacc += (double)wgt * sgl_tex_depth_texel(t);
                                else
                                    for (int ch = 0; ch < 4; ch++) acc[ch] += wgt * (float)t[ch];
                            }
                    uint8_t *out = sgl_tex_texel(d, i, j, k);
                    if (depth) sgl_tex_store_depth(d, out, (float)zacc);
                    else
                        for (int ch = 0; ch < 4; ch++) out[ch] = (uint8_t)floorf(acc[ch] + 0.5f);
                }
            }
        }
        /* An S3TC level is compressed from the filtered texels. */
        if (d->blocks) sgl_tex_s3tc_encode(d, 0, 0, w, h);
    }
    o->dirty = true;
}
