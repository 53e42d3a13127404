/* Texture application (GL 2.1 spec 3.8.8-3.8.9 sampling, 3.8.13 texture
 * environments, 3.8.15 enables): for every active unit the fragment's
 * (s, t, r, q) is sampled with the level of detail computed from the
 * coordinates' screen derivatives, then the units' environments are
 * applied in order, each taking the previous unit's colour. */
#include "texture/texture.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

unsigned sgl_texture_active_units(const sgl_context *ctx)
{
    unsigned m = 0;
    if (!ctx->tex) return 0;
    /* Asked per primitive and per fragment batch: the common answer, no
     * texture target enabled on any unit, without looking at objects. */
    static const bool none[sizeof ctx->texture_enabled] = {false};
    if (memcmp(ctx->texture_enabled, none, sizeof none) == 0) return 0;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
        int t = sgl_tex_unit_target(ctx, u);
        if (t < 0) continue;
        sgl_tex_object *o = ctx->tex->unit[u].bound[t];
        /* 3.8.10: a unit whose texture is not complete behaves as if
         * texturing were disabled for it. */
        if (sgl_tex_complete(o)) m |= 1u << u;
    }
    return m;
}

/* ---- wrap modes (3.8.7) and texel selection (3.8.8) ---- */

static inline float mirror(float s)
{
    float f = floorf(s);
    float fr = s - f;
    return ((int)f & 1) ? 1.0f - fr : fr;
}

/* Index of the nearest texel along one dimension of size n; n and -1
 * mean the border. */
static inline int wrap_nearest(GLenum wrap, float s, int n)
{
    int i;
    switch (wrap) {
    case GL_REPEAT:
        i = (int)floorf(s * (float)n);
        i %= n;
        return i < 0 ? i + n : i;
    case GL_MIRRORED_REPEAT:
        i = (int)floorf(mirror(s) * (float)n);
        return SGL_CLAMP(i, 0, n - 1);
    case GL_CLAMP:
        i = (int)floorf(sgl_clampf(s, 0.0f, 1.0f) * (float)n);
        return SGL_MIN(i, n - 1);
    case GL_CLAMP_TO_BORDER: {
        float u = sgl_clampf(s, -1.0f, 2.0f) * (float)n;
        i = (int)floorf(u);
        return SGL_CLAMP(i, -1, n);
    }
    default: /* GL_CLAMP_TO_EDGE */
        i = (int)floorf(sgl_clampf(s, -1.0f, 2.0f) * (float)n);
        return SGL_CLAMP(i, 0, n - 1);
    }
}

/* The two texels i0, i0 + 1 and the weight of the second for linear
 * filtering along one dimension. */
static inline void wrap_linear(GLenum wrap, float s, int n, int *i0, int *i1, float *frac)
{
    float u;
    switch (wrap) {
    case GL_REPEAT: {
        u = s * (float)n - 0.5f;
        float f = floorf(u);
        *frac = u - f;
        int i = (int)f % n;
        if (i < 0) i += n;
        *i0 = i;
        *i1 = i + 1 == n ? 0 : i + 1;
        return;
    }
    case GL_MIRRORED_REPEAT: u = mirror(s) * (float)n - 0.5f; break;
    case GL_CLAMP: u = sgl_clampf(s, 0.0f, 1.0f) * (float)n - 0.5f; break;
    case GL_CLAMP_TO_BORDER: u = sgl_clampf(s * (float)n, -0.5f, (float)n + 0.5f) - 0.5f; break;
    default: u = sgl_clampf(s * (float)n, 0.5f, (float)n - 0.5f) - 0.5f; break; /* CLAMP_TO_EDGE */
    }
    float f = floorf(u);
    *frac = u - f;
    int i = (int)f;
    if (wrap == GL_MIRRORED_REPEAT) {
        *i0 = SGL_CLAMP(i, 0, n - 1);
        *i1 = SGL_CLAMP(i + 1, 0, n - 1);
    } else {
        *i0 = SGL_CLAMP(i, -1, n);
        *i1 = SGL_CLAMP(i + 1, -1, n);
    }
}

/* Texel (i, j, k) of img, or the border colour for an index outside the
 * image (and its border texels, if any). */
static inline const uint8_t *texel_or_border(const sgl_tex_object *o, const sgl_tex_image *img, int i, int j, int k)
{
    if (i < -img->bx || i >= img->width + img->bx || j < -img->by || j >= img->height + img->by ||
        k < -img->bz || k >= img->depth + img->bz)
        return o->border_ub;
    return sgl_tex_texel(img, i, j, k);
}

static const float inv255 = 1.0f / 255.0f;

/* ---- sRGB textures (GL 2.1 3.8.15, EXT_texture_sRGB) ----
 * R, G and B of each texel of an sRGB image are converted to linear before
 * filtering (equation 3.27: cs / 12.92 for cs <= 0.04045, else
 * ((cs + 0.055) / 1.055)^2.4); A is not. Texels are 8-bit, so one table
 * holds every conversion, scaled by 255 like the other texel values here.
 * The border colour is not converted: it is given in linear terms, and
 * llvmpipe does not convert it either. */
static float srgb_table[256];
static pthread_once_t srgb_once = PTHREAD_ONCE_INIT;

static void srgb_init(void)
{
    for (int i = 0; i < 256; i++) {
        double cs = i / 255.0;
        double cl = cs <= 0.04045 ? cs / 12.92 : pow((cs + 0.055) / 1.055, 2.4);
        srgb_table[i] = (float)(cl * 255.0);
    }
}

/* Texel t's four values (0..255 scale) as filtering sees them. */
static inline void texel_values(const sgl_tex_object *o, const sgl_tex_image *img, const uint8_t *t, float v[4])
{
    if (img->srgb && t != o->border_ub) {
        v[0] = srgb_table[t[0]];
        v[1] = srgb_table[t[1]];
        v[2] = srgb_table[t[2]];
    } else {
        v[0] = (float)t[0];
        v[1] = (float)t[1];
        v[2] = (float)t[2];
    }
    v[3] = (float)t[3];
}

/* ---- depth textures (ARB_depth_texture, ARB_shadow; GL 2.1 3.8.14) ---- */

static inline bool depth_compare(GLenum func, float r, float z)
{
    switch (func) {
    case GL_LEQUAL: return r <= z;
    case GL_GEQUAL: return r >= z;
    case GL_LESS: return r < z;
    case GL_GREATER: return r > z;
    case GL_EQUAL: return r == z;
    case GL_NOTEQUAL: return r != z;
    case GL_ALWAYS: return true;
    default: return false; /* GL_NEVER */
    }
}

/* Texel (i, j) of a depth image as the value filtering works on: its
 * depth, or with GL_COMPARE_R_TO_TEXTURE the comparison's 0 or 1 (3.8.14:
 * with LINEAR filters the results of the comparisons are what is
 * filtered, as llvmpipe does too). r is already clamped to [0, 1]. */
static inline float depth_texel(const sgl_tex_object *o, const sgl_tex_image *img, int i, int j, float r)
{
    float z;
    if (i < -img->bx || i >= img->width + img->bx || j < -img->by || j >= img->height + img->by)
        z = o->border_depth;
    else
        z = sgl_tex_depth_texel(sgl_tex_texel(img, i, j, 0));
    if (o->compare_mode != GL_COMPARE_R_TO_TEXTURE) return z;
    return depth_compare(o->compare_func, r, z) ? 1.0f : 0.0f;
}

static void sample_nearest(const sgl_tex_object *o, const sgl_tex_image *img, const float c[3], float out[4])
{
    int i = wrap_nearest(o->wrap_s, c[0], img->width);
    int j = o->dims >= 2 ? wrap_nearest(o->wrap_t, c[1], img->height) : 0;
    if (img->base_format == GL_DEPTH_COMPONENT) {
        /* Depth textures are 1D or 2D only (3.8.1). */
        out[0] = depth_texel(o, img, i, j, sgl_clampf(c[2], 0.0f, 1.0f));
        return;
    }
    int k = o->dims >= 3 ? wrap_nearest(o->wrap_r, c[2], img->depth) : 0;
    float v[4];
    texel_values(o, img, texel_or_border(o, img, i, j, k), v);
    for (int ch = 0; ch < 4; ch++) out[ch] = v[ch] * inv255;
}

static void sample_linear_depth(const sgl_tex_object *o, const sgl_tex_image *img, const float c[3], float out[4])
{
    int i0, i1, j0 = 0, j1 = 0;
    float a, b = 0.0f;
    wrap_linear(o->wrap_s, c[0], img->width, &i0, &i1, &a);
    if (o->dims >= 2) wrap_linear(o->wrap_t, c[1], img->height, &j0, &j1, &b);
    float r = sgl_clampf(c[2], 0.0f, 1.0f);
    float v0 = (1.0f - a) * depth_texel(o, img, i0, j0, r) + a * depth_texel(o, img, i1, j0, r);
    if (o->dims < 2) {
        out[0] = v0;
        return;
    }
    float v1 = (1.0f - a) * depth_texel(o, img, i0, j1, r) + a * depth_texel(o, img, i1, j1, r);
    out[0] = (1.0f - b) * v0 + b * v1;
}

typedef float v4f __attribute__((vector_size(16)));
typedef uint8_t v4u8 __attribute__((vector_size(4)));

/* floorf(x) for |x| < 2^30 (the callers check), without a libm call on
 * x86-64's baseline (SSE2 has no rounding instruction). */
static inline float floor_small(float x)
{
    float t = (float)(int32_t)x;
    return t > x ? t - 1.0f : t;
}

/* wrap_linear for REPEAT and CLAMP_TO_EDGE, the common wraps, with the
 * same arithmetic; false (nothing set) for other wraps or out-of-range
 * coordinates, which take wrap_linear itself. */
static inline bool wrap_linear_fast(GLenum wrap, float s, int n, int *i0, int *i1, float *frac)
{
    float u;
    if (wrap == GL_REPEAT) u = s * (float)n - 0.5f;
    else if (wrap == GL_CLAMP_TO_EDGE) u = sgl_clampf(s * (float)n, 0.5f, (float)n - 0.5f) - 0.5f;
    else return false;
    if (!(fabsf(u) < 1073741824.0f)) return false;
    float f = floor_small(u);
    *frac = u - f;
    int i = (int)f;
    if (wrap == GL_REPEAT) {
        if ((n & (n - 1)) == 0) {
            i &= n - 1; /* the same non-negative remainder, without a division */
        } else {
            i %= n;
            if (i < 0) i += n;
        }
        *i0 = i;
        *i1 = i + 1 == n ? 0 : i + 1;
    } else {
        *i0 = SGL_CLAMP(i, -1, n);
        *i1 = SGL_CLAMP(i + 1, -1, n);
    }
    return true;
}

/* sample_linear for a 2D image without border texels and the common
 * wraps: the same weights and sums, without the general texel lookup. */
static inline bool sample_linear_2d_fast(const sgl_tex_object *o, const sgl_tex_image *img, const float c[3],
                                         float out[4])
{
    int i0, i1, j0, j1;
    float a, b;
    if (o->dims != 2 || img->bx || img->by || img->srgb || !wrap_linear_fast(o->wrap_s, c[0], img->width, &i0, &i1, &a) ||
        !wrap_linear_fast(o->wrap_t, c[1], img->height, &j0, &j1, &b))
        return false;
    const int js[2] = {j0, j1}, is[2] = {i0, i1};
    v4f tx[2][2];
    for (int jj = 0; jj < 2; jj++)
        for (int ii = 0; ii < 2; ii++) {
            const int i = is[ii], j = js[jj];
            const uint8_t *p = (unsigned)i >= (unsigned)img->width || (unsigned)j >= (unsigned)img->height
                                   ? o->border_ub
                                   : img->data + 4 * ((size_t)j * (size_t)img->row_texels + (size_t)i);
            v4u8 b8;
            memcpy(&b8, p, sizeof b8);
            tx[jj][ii] = __builtin_convertvector(b8, v4f);
        }
    /* As sample_linear, per channel (four lanes): weights (1 - b) and b
     * per row, acc = 0 + row 0, then + row 1. */
    const float w00 = (1.0f - b) * (1.0f - a), w01 = (1.0f - b) * a, w10 = b * (1.0f - a), w11 = b * a;
    v4f acc = (v4f){0} + (w00 * tx[0][0] + w01 * tx[0][1]);
    acc += w10 * tx[1][0] + w11 * tx[1][1];
    acc *= inv255;
    memcpy(out, &acc, sizeof acc);
    return true;
}

static void sample_linear(const sgl_tex_object *o, const sgl_tex_image *img, const float c[3], float out[4])
{
    if (img->base_format == GL_DEPTH_COMPONENT) {
        sample_linear_depth(o, img, c, out);
        return;
    }
    if (sample_linear_2d_fast(o, img, c, out)) return;
    int i0, i1, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
    float a, b = 0.0f, g = 0.0f;
    wrap_linear(o->wrap_s, c[0], img->width, &i0, &i1, &a);
    if (o->dims >= 2) wrap_linear(o->wrap_t, c[1], img->height, &j0, &j1, &b);
    if (o->dims >= 3) wrap_linear(o->wrap_r, c[2], img->depth, &k0, &k1, &g);
    float acc[4] = {0, 0, 0, 0};
    const int nk = o->dims >= 3 ? 2 : 1, nj = o->dims >= 2 ? 2 : 1;
    for (int kk = 0; kk < nk; kk++) {
        float wk = nk == 1 ? 1.0f : (kk ? g : 1.0f - g);
        for (int jj = 0; jj < nj; jj++) {
            float wj = wk * (nj == 1 ? 1.0f : (jj ? b : 1.0f - b));
            float t0[4], t1[4];
            texel_values(o, img, texel_or_border(o, img, i0, jj ? j1 : j0, kk ? k1 : k0), t0);
            texel_values(o, img, texel_or_border(o, img, i1, jj ? j1 : j0, kk ? k1 : k0), t1);
            float w0 = wj * (1.0f - a), w1 = wj * a;
            for (int ch = 0; ch < 4; ch++) acc[ch] += w0 * t0[ch] + w1 * t1[ch];
        }
    }
    for (int ch = 0; ch < 4; ch++) out[ch] = acc[ch] * inv255;
}

static inline void sample_level(const sgl_tex_object *o, const sgl_tex_image *levels, int level, bool linear,
                                const float c[3], float out[4])
{
    if (linear) sample_linear(o, &levels[level], c, out);
    else sample_nearest(o, &levels[level], c, out);
}

/* Level of detail lambda (3.8.8, equations 3.17-3.19): rho is the larger
 * of the two scale factors |d(u,v,w)/dx| and |d(u,v,w)/dy|. Without
 * derivatives (d NULL: a vertex program's lookups, GL 2.0 §2.15.4.1) the
 * level is the bias alone. */
static float compute_lambda(const sgl_tex_object *o, const sgl_tex_image *base, const float *d, float bias)
{
    if (!d) return sgl_clampf(bias, o->min_lod, o->max_lod);
    float w = (float)base->width, h = (float)base->height, dp = (float)base->depth;
    float ux = d[0] * w, uy = d[4] * w;
    float vx = o->dims >= 2 ? d[1] * h : 0.0f, vy = o->dims >= 2 ? d[5] * h : 0.0f;
    float wx = o->dims >= 3 ? d[2] * dp : 0.0f, wy = o->dims >= 3 ? d[6] * dp : 0.0f;
    float rx = ux * ux + vx * vx + wx * wx, ry = uy * uy + vy * vy + wy * wy;
    float rho2 = SGL_MAX(rx, ry);
    /* log2(sqrt(x)) = log2(x) / 2 */
    float lambda = rho2 > 0.0f ? 0.5f * log2f(rho2) : -1000.0f;
    lambda += bias;
    return sgl_clampf(lambda, o->min_lod, o->max_lod);
}

static void sample_filtered(const sgl_tex_object *o, const sgl_tex_image *levels, const float c[3], const float *d,
                            float bias, float out[4])
{
    const int base = o->base_level;
    GLenum minf = o->min_filter, magf = o->mag_filter;
    if (minf == magf && (minf == GL_NEAREST || minf == GL_LINEAR)) {
        /* Magnification and minification filter alike: no LOD needed. */
        sample_level(o, levels, base, minf == GL_LINEAR, c, out);
        return;
    }
    float lambda = compute_lambda(o, &levels[base], d, bias);
    /* The switch-over point c (3.8.9): 0.5 when magnifying with LINEAR and
     * minifying with a NEAREST-level mipmap filter, else 0. */
    float cth = (magf == GL_LINEAR && (minf == GL_NEAREST_MIPMAP_NEAREST || minf == GL_LINEAR_MIPMAP_NEAREST)) ? 0.5f
                                                                                                            : 0.0f;
    if (lambda <= cth) {
        sample_level(o, levels, base, magf == GL_LINEAR, c, out);
        return;
    }
    const int q = o->last_level;
    switch (minf) {
    case GL_NEAREST: case GL_LINEAR: sample_level(o, levels, base, minf == GL_LINEAR, c, out); return;
    case GL_NEAREST_MIPMAP_NEAREST: case GL_LINEAR_MIPMAP_NEAREST: {
        /* d = b if lambda <= 1/2, else b + ceil(lambda + 1/2) - 1, clamped to q. */
        int lv = lambda <= 0.5f ? base : base + (int)ceilf(lambda + 0.5f) - 1;
        if (lv > q) lv = q;
        sample_level(o, levels, lv, minf == GL_LINEAR_MIPMAP_NEAREST, c, out);
        return;
    }
    default: { /* GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR */
        bool lin = minf == GL_LINEAR_MIPMAP_LINEAR;
        float fl = floorf(lambda);
        int d1 = base + (int)fl;
        if (d1 >= q) {
            sample_level(o, levels, q, lin, c, out);
            return;
        }
        float f = lambda - fl;
        float t1[4], t2[4];
        sample_level(o, levels, d1, lin, c, t1);
        sample_level(o, levels, d1 + 1, lin, c, t2);
        for (int ch = 0; ch < 4; ch++) out[ch] = (1.0f - f) * t1[ch] + f * t2[ch];
        return;
    }
    }
}

static inline bool has_rgb(GLenum base) { return base != GL_ALPHA; }
static inline bool has_alpha(GLenum base) { return base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA || base == GL_INTENSITY; }

void sgl_texture_sample_2d(const sgl_tex_object *o, float s, float t, float out[4])
{
    pthread_once(&srgb_once, srgb_init);
    const float c[3] = {s, t, 0.0f};
    sample_level(o, o->image[0], o->base_level, o->min_filter == GL_LINEAR, c, out);
}

bool sgl_texture_simple_unit0(const sgl_context *ctx, sgl_texture_lookup *lk)
{
    if (sgl_texture_active_units(ctx) != 1u || sgl_tex_unit_target(ctx, 0) != SGL_TEX_2D) return false;
    const sgl_tex_unit *tu = &ctx->tex->unit[0];
    const sgl_tex_object *o = tu->bound[SGL_TEX_2D];
    if (o->faces != 1 || o->min_filter != o->mag_filter ||
        (o->min_filter != GL_NEAREST && o->min_filter != GL_LINEAR))
        return false;
    const GLenum base = o->image[0][o->base_level].base_format;
    if (base == GL_DEPTH_COMPONENT || (tu->env_mode != GL_MODULATE && tu->env_mode != GL_REPLACE)) return false;
    /* The kernels' direct lookups read texel bytes as linear values; sRGB
     * images (3.8.15) take the general path, which converts them. */
    if (o->image[0][o->base_level].srgb) return false;
    lk->object = o;
    lk->env_mode = tu->env_mode;
    lk->rgb = has_rgb(base);
    lk->alpha = has_alpha(base);
    const sgl_tex_image *img = &o->image[0][o->base_level];
    const bool pot_w = (img->width & (img->width - 1)) == 0, pot_h = (img->height & (img->height - 1)) == 0;
    lk->direct = o->dims == 2 && !img->bx && !img->by &&
                 (o->wrap_s == GL_CLAMP_TO_EDGE || (o->wrap_s == GL_REPEAT && pot_w)) &&
                 (o->wrap_t == GL_CLAMP_TO_EDGE || (o->wrap_t == GL_REPEAT && pot_h));
    lk->linear = o->min_filter == GL_LINEAR;
    lk->texels = img->data;
    lk->width = img->width;
    lk->height = img->height;
    lk->row_texels = img->row_texels;
    lk->wrap_s = o->wrap_s;
    lk->wrap_t = o->wrap_t;
    lk->border = o->border_ub;
    return true;
}

/* The base format a unit's environment sees: a depth texture's is its
 * GL_DEPTH_TEXTURE_MODE (3.8.14: LUMINANCE, INTENSITY or ALPHA). */
static inline GLenum env_base_format(const sgl_tex_object *o)
{
    GLenum base = o->image[0][o->base_level].base_format;
    return base == GL_DEPTH_COMPONENT ? o->depth_mode : base;
}

static void sample(const sgl_tex_object *o, const sgl_tex_image *levels, const float c[3], const float *d,
                   float bias, float out[4])
{
    sample_filtered(o, levels, c, d, bias, out);
    if (levels[o->base_level].base_format != GL_DEPTH_COMPONENT) return;
    /* The filtered depth (or comparison result) v becomes a texel of the
     * depth texture mode's base format (3.8.14, table 3.21). */
    float v = out[0];
    switch (o->depth_mode) {
    case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = v; break;
    case GL_ALPHA: out[0] = out[1] = out[2] = 0.0f; out[3] = v; break;
    default: out[0] = out[1] = out[2] = v; out[3] = 1.0f; break; /* GL_LUMINANCE */
    }
}

/* Cube map face selection (3.8.6, table 3.19): the major axis of the
 * direction (rx, ry, rz) picks the face, whose (sc, tc) / |ma| give
 * s = (sc/|ma| + 1) / 2, t = (tc/|ma| + 1) / 2. The derivatives follow by
 * the quotient rule, so the level of detail is that of the face's (s, t).
 * Ties go to X, then Y, as in llvmpipe. */
static int cube_coords(const float r[3], const float dr[8], float c[3], float d[8])
{
    float ax = fabsf(r[0]), ay = fabsf(r[1]), az = fabsf(r[2]);
    int face, is, it, im;   /* face; axis of sc, tc, ma */
    float ss, st;           /* signs of sc, tc */
    if (ax >= ay && ax >= az) {
        face = r[0] >= 0.0f ? 0 : 1;
        is = 2; it = 1; im = 0;
        ss = r[0] >= 0.0f ? -1.0f : 1.0f;
        st = -1.0f;
    } else if (ay >= az) {
        face = r[1] >= 0.0f ? 2 : 3;
        is = 0; it = 2; im = 1;
        ss = 1.0f;
        st = r[1] >= 0.0f ? 1.0f : -1.0f;
    } else {
        face = r[2] >= 0.0f ? 4 : 5;
        is = 0; it = 1; im = 2;
        ss = r[2] >= 0.0f ? 1.0f : -1.0f;
        st = -1.0f;
    }
    float ma = fabsf(r[im]);
    float sgn = r[im] >= 0.0f ? 1.0f : -1.0f; /* d|ma| = sgn * d(r[im]) */
    float sc = ss * r[is], tc = st * r[it];
    if (ma == 0.0f) {
        c[0] = c[1] = 0.5f;
        c[2] = 0.0f;
        memset(d, 0, sizeof(float[8]));
        return face;
    }
    float inv = 1.0f / ma;
    c[0] = 0.5f * (sc * inv + 1.0f);
    c[1] = 0.5f * (tc * inv + 1.0f);
    c[2] = 0.0f;
    for (int k = 0; k < 2; k++) {
        const float *dd = dr + 4 * k;
        float dma = sgn * dd[im];
        d[4 * k + 0] = 0.5f * (ss * dd[is] * ma - sc * dma) * inv * inv;
        d[4 * k + 1] = 0.5f * (st * dd[it] * ma - tc * dma) * inv * inv;
        d[4 * k + 2] = d[4 * k + 3] = 0.0f;
    }
    return face;
}

void sgl_texture_sample(const sgl_tex_object *o, const float str[3], const float *d, float bias, float out[4])
{
    pthread_once(&srgb_once, srgb_init);
    if (o->faces == SGL_TEX_FACES) {
        /* Cube maps: (s, t, r) is a direction (3.8.6). */
        static const float no_deriv[8];
        float c[3], dc[8];
        int face = cube_coords(str, d ? d : no_deriv, c, dc);
        sample(o, o->image[face], c, d ? dc : NULL, bias, out);
        return;
    }
    if (o->target == GL_TEXTURE_RECTANGLE_ARB) {
        /* ARB_texture_rectangle: s in [0, w], t in [0, h] (unnormalized);
         * scaled to [0, 1] the lookup is the 2D one (the wrap modes are
         * clamps only, so nothing depends on the scale). */
        const sgl_tex_image *img = &o->image[0][0];
        const float iw = 1.0f / (float)img->width, ih = 1.0f / (float)img->height;
        const float c[3] = {str[0] * iw, str[1] * ih, str[2]};
        float dn[8];
        if (d) {
            for (int k = 0; k < 8; k++) dn[k] = d[k];
            dn[0] *= iw, dn[4] *= iw, dn[1] *= ih, dn[5] *= ih;
        }
        sample(o, o->image[0], c, d ? dn : NULL, bias, out);
        return;
    }
    sample(o, o->image[0], str, d, bias, out);
}

/* ---- texture environments (3.8.13, tables 3.22-3.24) ---- */


static void combine_arg(const sgl_tex_unit *tu, GLenum src, GLenum op, bool alpha, int k, const float *tex,
                        const float (*texall)[4], const float *prim, const float *prev, float out[4])
{
    (void)k;
    const float *s;
    switch (src) {
    case GL_TEXTURE: s = tex; break;
    case GL_CONSTANT: s = tu->env_color; break;
    case GL_PRIMARY_COLOR: s = prim; break;
    case GL_PREVIOUS: s = prev; break;
    default: s = (src >= GL_TEXTURE0 && src < GL_TEXTURE0 + SGL_MAX_TEX_UNITS) ? texall[src - GL_TEXTURE0] : prev; break;
    }
    switch (op) {
    case GL_SRC_COLOR: out[0] = s[0]; out[1] = s[1]; out[2] = s[2]; break;
    case GL_ONE_MINUS_SRC_COLOR: out[0] = 1 - s[0]; out[1] = 1 - s[1]; out[2] = 1 - s[2]; break;
    case GL_SRC_ALPHA: out[0] = out[1] = out[2] = s[3]; break;
    default: out[0] = out[1] = out[2] = 1 - s[3]; break; /* GL_ONE_MINUS_SRC_ALPHA */
    }
    if (alpha) out[3] = op == GL_SRC_ALPHA ? s[3] : 1 - s[3];
}

static void combine(const sgl_tex_unit *tu, const float *tex, const float (*texall)[4], const float *prim,
                    float c[4])
{
    float prev[4] = {c[0], c[1], c[2], c[3]};
    float a[3][4], r[4];
    int nrgb = tu->combine_rgb == GL_REPLACE ? 1 : tu->combine_rgb == GL_INTERPOLATE ? 3 : 2;
    int nalpha = tu->combine_alpha == GL_REPLACE ? 1 : tu->combine_alpha == GL_INTERPOLATE ? 3 : 2;
    for (int k = 0; k < nrgb; k++) combine_arg(tu, tu->source_rgb[k], tu->operand_rgb[k], false, k, tex, texall, prim, prev, a[k]);
    /* RGB function (table 3.23). */
    switch (tu->combine_rgb) {
    case GL_REPLACE: for (int i = 0; i < 3; i++) r[i] = a[0][i]; break;
    case GL_MODULATE: for (int i = 0; i < 3; i++) r[i] = a[0][i] * a[1][i]; break;
    case GL_ADD: for (int i = 0; i < 3; i++) r[i] = a[0][i] + a[1][i]; break;
    case GL_ADD_SIGNED: for (int i = 0; i < 3; i++) r[i] = a[0][i] + a[1][i] - 0.5f; break;
    case GL_INTERPOLATE: for (int i = 0; i < 3; i++) r[i] = a[0][i] * a[2][i] + a[1][i] * (1 - a[2][i]); break;
    case GL_SUBTRACT: for (int i = 0; i < 3; i++) r[i] = a[0][i] - a[1][i]; break;
    default: { /* GL_DOT3_RGB, GL_DOT3_RGBA */
        float d = 4.0f * ((a[0][0] - 0.5f) * (a[1][0] - 0.5f) + (a[0][1] - 0.5f) * (a[1][1] - 0.5f) +
                          (a[0][2] - 0.5f) * (a[1][2] - 0.5f));
        r[0] = r[1] = r[2] = d;
        break;
    }
    }
    if (tu->combine_rgb == GL_DOT3_RGBA) {
        /* The dot product goes to alpha as well; the alpha function is not
         * used (ARB_texture_env_dot3). */
        r[3] = r[0];
        for (int i = 0; i < 4; i++) c[i] = sgl_clampf(r[i] * tu->rgb_scale, 0.0f, 1.0f);
        return;
    }
    float b[3][4];
    for (int k = 0; k < nalpha; k++) combine_arg(tu, tu->source_alpha[k], tu->operand_alpha[k], true, k, tex, texall, prim, prev, b[k]);
    float ra;
    switch (tu->combine_alpha) {
    case GL_REPLACE: ra = b[0][3]; break;
    case GL_MODULATE: ra = b[0][3] * b[1][3]; break;
    case GL_ADD: ra = b[0][3] + b[1][3]; break;
    case GL_ADD_SIGNED: ra = b[0][3] + b[1][3] - 0.5f; break;
    case GL_INTERPOLATE: ra = b[0][3] * b[2][3] + b[1][3] * (1 - b[2][3]); break;
    default: ra = b[0][3] - b[1][3]; break; /* GL_SUBTRACT */
    }
    for (int i = 0; i < 3; i++) c[i] = sgl_clampf(r[i] * tu->rgb_scale, 0.0f, 1.0f);
    c[3] = sgl_clampf(ra * tu->alpha_scale, 0.0f, 1.0f);
}

/* The classic functions, table 3.22 (Cf, Af the incoming colour; Cs, As
 * the texture's; Cc, Ac the environment colour). */
static void apply_env(const sgl_tex_unit *tu, GLenum base, const float *t, float c[4])
{
    const bool rgb = has_rgb(base), alpha = has_alpha(base);
    switch (tu->env_mode) {
    case GL_REPLACE:
        if (rgb) { c[0] = t[0]; c[1] = t[1]; c[2] = t[2]; }
        if (alpha) c[3] = t[3];
        return;
    case GL_MODULATE:
        if (rgb) { c[0] *= t[0]; c[1] *= t[1]; c[2] *= t[2]; }
        if (alpha) c[3] *= t[3];
        return;
    case GL_DECAL:
        /* Defined for RGB and RGBA only; the others leave the colour. */
        if (base == GL_RGB) { c[0] = t[0]; c[1] = t[1]; c[2] = t[2]; }
        else if (base == GL_RGBA)
            for (int i = 0; i < 3; i++) c[i] = c[i] * (1 - t[3]) + t[i] * t[3];
        return;
    case GL_BLEND:
        if (rgb)
            for (int i = 0; i < 3; i++) c[i] = c[i] * (1 - t[i]) + tu->env_color[i] * t[i];
        if (base == GL_INTENSITY) c[3] = c[3] * (1 - t[3]) + tu->env_color[3] * t[3];
        else if (alpha) c[3] *= t[3];
        return;
    case GL_ADD:
        if (rgb)
            for (int i = 0; i < 3; i++) c[i] = sgl_clampf(c[i] + t[i], 0.0f, 1.0f);
        if (base == GL_INTENSITY) c[3] = sgl_clampf(c[3] + t[3], 0.0f, 1.0f);
        else if (alpha) c[3] *= t[3];
        return;
    default: return;
    }
}

void sgl_texture_shade(sgl_context *ctx, sgl_frag_batch *b, unsigned units)
{
    pthread_once(&srgb_once, srgb_init);
    const sgl_texture_state *ts = ctx->tex;
    const sgl_tex_object *obj[SGL_MAX_TEX_UNITS] = {0};
    float bias[SGL_MAX_TEX_UNITS];
    bool any_combine = false;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
        if (!(units & (1u << u))) continue;
        int t = sgl_tex_unit_target(ctx, u);
        obj[u] = ts->unit[u].bound[t];
        bias[u] = ts->unit[u].lod_bias + obj[u]->lod_bias;
        any_combine |= ts->unit[u].env_mode == GL_COMBINE;
    }
    const int n = b->n;
    for (int i = 0; i < n; i++) {
        float texc[SGL_MAX_TEX_UNITS][4];
        /* A combiner may name an inactive unit's texture (GL_TEXTUREn,
         * 3.8.13: undefined); it reads zero then. */
        if (any_combine) memset(texc, 0, sizeof(texc));
        for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
            if (!obj[u]) continue;
            const float *tc = b->tex[u][i];
            float q = tc[3];
            float c[3], d[8];
            const float *dv = b->tex_deriv[u][i];
            if (obj[u]->faces == SGL_TEX_FACES) {
                /* Cube maps: q does not enter. */
                sgl_texture_sample(obj[u], tc, dv, bias[u], texc[u]);
                continue;
            }
            if (q == 1.0f) {
                c[0] = tc[0];
                c[1] = tc[1];
                c[2] = tc[2];
                memcpy(d, dv, sizeof(d));
            } else {
                /* The coordinates used are s/q, t/q, r/q (3.8.8); their
                 * derivatives follow the quotient rule. */
                float iq = q != 0.0f ? 1.0f / q : 0.0f;
                for (int k = 0; k < 3; k++) {
                    c[k] = tc[k] * iq;
                    d[k] = (dv[k] - c[k] * dv[3]) * iq;
                    d[4 + k] = (dv[4 + k] - c[k] * dv[7]) * iq;
                }
                d[3] = d[7] = 0.0f;
            }
            sgl_texture_sample(obj[u], c, d, bias[u], texc[u]);
        }
        float *col = b->color[i];
        float prim[4] = {col[0], col[1], col[2], col[3]};
        for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
            if (!obj[u]) continue;
            const sgl_tex_unit *tu = &ts->unit[u];
            if (tu->env_mode == GL_COMBINE) combine(tu, texc[u], (const float (*)[4])texc, prim, col);
            else apply_env(tu, env_base_format(obj[u]), texc[u], col);
        }
    }
}
