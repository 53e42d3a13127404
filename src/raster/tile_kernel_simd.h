/* The block kernels of raster/tile_kernel.c, written once for any vector
 * width and included once per instruction set (the "one template" of
 * DESIGN.md's seam for speed). Before including, define
 *   KW      lanes per vector: 4 (SSE2, the x86-64 baseline; NEON) or 8 (AVX2)
 *   KNAME(x) a name for this instruction set's copy of x
 *   KTARGET  the function attribute that enables it (empty for the baseline)
 * A block row of 8 pixels is 8 / KW vectors. Every lane computes the same
 * expressions, in the same order, as fragment/'s general path for one
 * pixel, so the kernels of every width give the same bytes. */

typedef float KNAME(vf) __attribute__((vector_size(4 * KW)));
typedef int32_t KNAME(vi) __attribute__((vector_size(4 * KW)));
typedef uint32_t KNAME(vu) __attribute__((vector_size(4 * KW)));
#define VF KNAME(vf)
#define VI KNAME(vi)
#define VU KNAME(vu)
#define KINLINE static inline __attribute__((always_inline)) KTARGET

#if KW == 4
static const VF KNAME(lane_index)[2] = {{0, 1, 2, 3}, {4, 5, 6, 7}};
static const VI KNAME(lane_bit)[2] = {{1, 2, 4, 8}, {16, 32, 64, 128}};
#else
static const VF KNAME(lane_index)[1] = {{0, 1, 2, 3, 4, 5, 6, 7}};
static const VI KNAME(lane_bit)[1] = {{1, 2, 4, 8, 16, 32, 64, 128}};
#endif

/* sgl_clampf per lane: x > 0 ? x : 0, then x < 1 ? x : 1, so NaN falls to
 * 0. SSE's and AVX's max/min return their second operand when unordered,
 * which is exactly that. */
KINLINE VF KNAME(clamp01)(VF x)
{
#if KW == 8
    return (VF)_mm256_min_ps(_mm256_max_ps((__m256)x, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
#elif defined(__SSE2__)
    return (VF)_mm_min_ps(_mm_max_ps((__m128)x, _mm_setzero_ps()), _mm_set1_ps(1.0f));
#else
    const VF zero = {0}, one = zero + 1.0f;
    VI m = x > zero;
    x = (VF)(((VI)x & m) | ((VI)zero & ~m));
    m = x < one;
    return (VF)(((VI)x & m) | ((VI)one & ~m));
#endif
}

/* a < b ? a : b and a > b ? a : b per lane (SGL_MIN, SGL_MAX) */
KINLINE VF KNAME(vmin)(VF a, VF b)
{
#if KW == 8
    return (VF)_mm256_min_ps((__m256)a, (__m256)b);
#elif defined(__SSE2__)
    return (VF)_mm_min_ps((__m128)a, (__m128)b);
#else
    VI m = a < b;
    return (VF)(((VI)a & m) | ((VI)b & ~m));
#endif
}
KINLINE VF KNAME(vmax)(VF a, VF b)
{
#if KW == 8
    return (VF)_mm256_max_ps((__m256)a, (__m256)b);
#elif defined(__SSE2__)
    return (VF)_mm_max_ps((__m128)a, (__m128)b);
#else
    VI m = a > b;
    return (VF)(((VI)a & m) | ((VI)b & ~m));
#endif
}

/* Colours in [0,1] to bytes, rounding half to even as sgl_float_to_unorm8
 * does (the sum with 2^23 + 2^22 rounds in the FPU's mode). */
KINLINE VI KNAME(to_bytes)(VF c)
{
    const VF k = (VF){0} + 12582912.0f;
    return __builtin_convertvector((c * 255.0f + k) - k, VI);
}

/* Window z in [0,1] to the depth buffer's integers exactly as
 * sgl_depth_from_float computes them (in double: z * (2^bits - 1) + 0.5,
 * truncated), so every path stores the same value for the same z. */
KINLINE VU KNAME(depth_quantize)(VF z, double zmax)
{
    if (zmax < 2147483647.0) {
#if KW == 8
        const __m256d m = _mm256_set1_pd(zmax), h = _mm256_set1_pd(0.5);
        __m256d lo = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128((__m256)z)), m), h);
        __m256d hi = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps((__m256)z, 1)), m), h);
        return (VU)_mm256_set_m128i(_mm256_cvttpd_epi32(hi), _mm256_cvttpd_epi32(lo));
#elif defined(__SSE2__)
        const __m128d m = _mm_set1_pd(zmax), h = _mm_set1_pd(0.5);
        __m128d lo = _mm_add_pd(_mm_mul_pd(_mm_cvtps_pd((__m128)z), m), h);
        __m128d hi = _mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps((__m128)z, (__m128)z)), m), h);
        return (VU)_mm_unpacklo_epi64(_mm_cvttpd_epi32(lo), _mm_cvttpd_epi32(hi));
#endif
    }
    VU q;
    for (int i = 0; i < KW; i++) q[i] = (uint32_t)((double)z[i] * zmax + 0.5);
    return q;
}

KINLINE VI KNAME(depth_pass)(enum depth_kind kind, GLenum func, VU z, VU d)
{
    const VI all = (VI){0} - 1, none = {0};
    switch (kind) {
    case DEPTH_OFF: return all;
    case DEPTH_LESS: return z < d;
    case DEPTH_LEQUAL: return z <= d;
    default: break;
    }
    switch (func) {
    case GL_NEVER: return none;
    case GL_LESS: return z < d;
    case GL_EQUAL: return z == d;
    case GL_LEQUAL: return z <= d;
    case GL_GREATER: return z > d;
    case GL_NOTEQUAL: return z != d;
    case GL_GEQUAL: return z >= d;
    default: return all;
    }
}

/* Blend factor f for channel i (spec 4.1.8, table 4.1), as fragment/'s
 * blend_factor computes it per pixel. */
KINLINE VF KNAME(blend_factor)(GLenum f, int i, const VF *s, const VF *d, const float *cc)
{
    const VF zero = {0}, one = zero + 1.0f;
    switch (f) {
    case GL_ZERO: return zero;
    case GL_ONE: return one;
    case GL_SRC_COLOR: return s[i];
    case GL_ONE_MINUS_SRC_COLOR: return one - s[i];
    case GL_DST_COLOR: return d[i];
    case GL_ONE_MINUS_DST_COLOR: return one - d[i];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return one - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return one - d[3];
    case GL_CONSTANT_COLOR: return zero + cc[i];
    case GL_ONE_MINUS_CONSTANT_COLOR: return zero + (1.0f - cc[i]);
    case GL_CONSTANT_ALPHA: return zero + cc[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return zero + (1.0f - cc[3]);
    case GL_SRC_ALPHA_SATURATE: return i == 3 ? one : KNAME(vmin)(s[3], one - d[3]);
    default: return one;
    }
}

/* Blend the source colours c[] with the stored pixels `old` in place. */
KINLINE void KNAME(blend)(const sgl_bin_target *tg, VF *c, VU old)
{
    VF d[4], out[4];
    for (int k = 0; k < 4; k++) d[k] = __builtin_convertvector((VI)((old >> tg->shift[k]) & 255u), VF) * (1.0f / 255.0f);
    for (int k = 0; k < 4; k++) {
        const int a = k == 3;
        const VF s = c[k] * KNAME(blend_factor)(tg->blend_src[a], k, c, d, tg->blend_color);
        const VF t = d[k] * KNAME(blend_factor)(tg->blend_dst[a], k, c, d, tg->blend_color);
        switch (tg->blend_eq[a]) {
        case GL_FUNC_SUBTRACT: out[k] = s - t; break;
        case GL_FUNC_REVERSE_SUBTRACT: out[k] = t - s; break;
        case GL_MIN: out[k] = KNAME(vmin)(c[k], d[k]); break;
        case GL_MAX: out[k] = KNAME(vmax)(c[k], d[k]); break;
        default: out[k] = s + t; break;
        }
    }
    for (int k = 0; k < 4; k++) c[k] = KNAME(clamp01)(out[k]);
}

/* Texture the colours c[] (sgl_texture_shade for unit 0's lookup): the
 * coordinates interpolated as raster/interp.c does, divided by q, one
 * texel lookup per covered lane, then GL_MODULATE or GL_REPLACE (3.8.13). */
KINLINE void KNAME(texture)(const sgl_bin_target *tg, const VF (*tx)[BLOCK / KW], const float *ty, int h, VF inv,
                            bool persp, VI pass, VF *c)
{
    VF tc[3];
    for (int k = 0; k < 3; k++) {
        tc[k] = tx[k][h] + ty[k];
        if (persp) tc[k] *= inv;
    }
    const VF zero = {0};
    const VF iq = (VF)((VI)(1.0f / tc[2]) & (VI)(tc[2] != zero));
    const VF s = tc[0] * iq, tt = tc[1] * iq;
    float texel[4][KW] = {{0}};
    for (int i = 0; i < KW; i++) {
        if (!pass[i]) continue;
        float out[4];
        sgl_texture_sample_2d(tg->tex.object, s[i], tt[i], out);
        for (int k = 0; k < 4; k++) texel[k][i] = out[k];
    }
    VF tv[4];
    memcpy(tv, texel, sizeof tv);
    const int first = tg->tex.rgb ? 0 : 3, last = tg->tex.alpha ? 3 : 2;
    for (int k = first; k <= last; k++) c[k] = tg->tex.env_mode == GL_REPLACE ? tv[k] : c[k] * tv[k];
}

/* Lanes 0 .. n-1 of a row from memory (n may be below KW, or 0). */
KINLINE VU KNAME(load_lanes)(const uint32_t *p, int n)
{
    VU v = {0};
    if (n >= KW)
        memcpy(&v, p, sizeof v);
    else
        for (int i = 0; i < n; i++) v[i] = p[i];
    return v;
}

KINLINE void KNAME(store_lanes)(uint32_t *p, int n, VU v)
{
    if (n >= KW)
        memcpy(p, &v, sizeof v);
    else
        for (int i = 0; i < n; i++) p[i] = v[i];
}

KINLINE bool KNAME(any_lane)(VI m)
{
    VI z = {0};
    return memcmp(&m, &z, sizeof m) != 0;
}

/* Shade the pixels of rows r0 .. r0+rows-1, columns px0 .. px0+n-1 (n <= 8)
 * whose bits are set in cover[row]: depth test and write, interpolate,
 * blend, pack and store. */
KINLINE void KNAME(shade_block)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const unsigned *cover,
                                enum depth_kind dk, bool zwrite, bool persp)
{
    enum { PARTS = BLOCK / KW };
    const sgl_bin_target *tg = t->target;
    const int parts = (n + KW - 1) / KW;
    int nh[PARTS];
    /* The planes' x terms per lane, added first: v0 + dvdx * x + dvdy * y
     * in fragment/'s (raster/interp.c's) order, so the sums round alike. */
    VF zx[PARTS], wx[PARTS], cx[4][PARTS], tx[3][PARTS];
    for (int h = 0; h < PARTS; h++) {
        nh[h] = n - KW * h;
        const VF xs = ((float)px0 + 0.5f) + KNAME(lane_index)[h];
        zx[h] = t->z0 + t->dzdx * xs;
        wx[h] = t->w0 + t->dwdx * xs;
        for (int k = 0; k < 4; k++) cx[k][h] = t->c0[k] + t->dcdx[k] * xs;
        for (int k = 0; k < 3; k++) tx[k][h] = t->t0[k] + t->dtdx[k] * xs;
    }
    VF flat_c[4];
    for (int k = 0; k < 4; k++) flat_c[k] = KNAME(clamp01)((VF){0} + t->flat_color[k]);
    for (int r = 0; r < rows; r++) {
        if (!cover[r]) continue;
        const int py = r0 + r;
        const float fy = (float)py + 0.5f;
        uint32_t *zrow = dk != DEPTH_OFF ? tg->depth + (size_t)py * (size_t)tg->depth_width + (size_t)px0 : NULL;
        uint32_t *crow = (uint32_t *)(void *)(tg->color + (ptrdiff_t)py * tg->color_stride + (ptrdiff_t)px0 * 4);
        const float zy = t->dzdy * fy, wy = t->dwdy * fy;
        float cy[4], ty[3];
        for (int k = 0; k < 4; k++) cy[k] = t->dcdy[k] * fy;
        for (int k = 0; k < 3; k++) ty[k] = t->dtdy[k] * fy;
        for (int h = 0; h < parts; h++) {
            VI pass = (((VI){0} + (int32_t)cover[r]) & KNAME(lane_bit)[h]) != 0;
            if (!KNAME(any_lane)(pass)) continue;
            if (dk != DEPTH_OFF) {
                const VU zq = KNAME(depth_quantize)(KNAME(clamp01)(zx[h] + zy), tg->depth_max);
                const VU old = KNAME(load_lanes)(zrow + KW * h, nh[h]);
                pass &= KNAME(depth_pass)(dk, tg->depth_func, zq, old);
                if (!KNAME(any_lane)(pass)) continue;
                if (zwrite) KNAME(store_lanes)(zrow + KW * h, nh[h], (VU)(((VI)zq & pass) | ((VI)old & ~pass)));
            }
            VF c[4], inv = {0};
            if (persp) {
                const VF w = wx[h] + wy, zero = {0};
                inv = (VF)((VI)(1.0f / w) & (VI)(w != zero));
            }
            for (int k = 0; k < 4; k++) {
                if (t->flat) {
                    c[k] = flat_c[k];
                } else {
                    c[k] = cx[k][h] + cy[k];
                    if (persp) c[k] *= inv;
                    c[k] = KNAME(clamp01)(c[k]);
                }
            }
            if (tg->textured) KNAME(texture)(tg, tx, ty, h, inv, persp, pass, c);
            const VU old = KNAME(load_lanes)(crow + KW * h, nh[h]);
            if (tg->blend) KNAME(blend)(tg, c, old);
            VU px = {0};
            for (int k = 0; k < 4; k++) px |= (VU)KNAME(to_bytes)(c[k]) << tg->shift[k];
            KNAME(store_lanes)(crow + KW * h, nh[h], (VU)(((VI)px & pass) | ((VI)old & ~pass)));
        }
    }
}

#define BLOCK_KERNEL(NAME, DK, ZW, PERSP)                                                                        \
    static KTARGET void KNAME(NAME)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const unsigned *cover) \
    {                                                                                                           \
        KNAME(shade_block)(t, px0, r0, rows, n, cover, DK, ZW, PERSP);                                          \
    }
BLOCK_KERNEL(off_l, DEPTH_OFF, false, false)
BLOCK_KERNEL(off_p, DEPTH_OFF, false, true)
BLOCK_KERNEL(less_w_l, DEPTH_LESS, true, false)
BLOCK_KERNEL(less_w_p, DEPTH_LESS, true, true)
BLOCK_KERNEL(less_l, DEPTH_LESS, false, false)
BLOCK_KERNEL(less_p, DEPTH_LESS, false, true)
BLOCK_KERNEL(lequal_w_l, DEPTH_LEQUAL, true, false)
BLOCK_KERNEL(lequal_w_p, DEPTH_LEQUAL, true, true)
BLOCK_KERNEL(lequal_l, DEPTH_LEQUAL, false, false)
BLOCK_KERNEL(lequal_p, DEPTH_LEQUAL, false, true)
BLOCK_KERNEL(other_w_l, DEPTH_OTHER, true, false)
BLOCK_KERNEL(other_w_p, DEPTH_OTHER, true, true)
BLOCK_KERNEL(other_l, DEPTH_OTHER, false, false)
BLOCK_KERNEL(other_p, DEPTH_OTHER, false, true)
#undef BLOCK_KERNEL

/* [depth: off, LESS, LEQUAL, other][depth write][perspective] */
static const block_fn KNAME(kernels)[4][2][2] = {
    {{KNAME(off_l), KNAME(off_p)}, {KNAME(off_l), KNAME(off_p)}},
    {{KNAME(less_l), KNAME(less_p)}, {KNAME(less_w_l), KNAME(less_w_p)}},
    {{KNAME(lequal_l), KNAME(lequal_p)}, {KNAME(lequal_w_l), KNAME(lequal_w_p)}},
    {{KNAME(other_l), KNAME(other_p)}, {KNAME(other_w_l), KNAME(other_w_p)}},
};

#undef VF
#undef VI
#undef VU
#undef KINLINE
