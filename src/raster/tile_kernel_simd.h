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
#if KW == 8
    /* cvtps2dq rounds in the same mode, to the same integer */
    return (VI)_mm256_cvtps_epi32((__m256)(c * 255.0f));
#elif defined(__SSE2__)
    return (VI)_mm_cvtps_epi32((__m128)(c * 255.0f));
#else
    const VF k = (VF){0} + 12582912.0f;
    return __builtin_convertvector((c * 255.0f + k) - k, VI);
#endif
}

/* Window z in [0,1] to the depth buffer's integers exactly as
 * sgl_depth_from_float computes them (in double: z * (2^bits - 1) + 0.5,
 * truncated), so every path stores the same value for the same z. */
KINLINE VU KNAME(depth_quantize)(VF z, double zmax, bool zsmall)
{
    if (zsmall) { /* zmax < 2^31 - 1: the lanes' results fit int32 */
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

/* Blend the source colours c[] with the stored pixels `old` in place.
 * `over`: the factors and equations are known to be SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA, FUNC_ADD for RGB and alpha (the same expressions,
 * without the per-vector dispatch). */
KINLINE void KNAME(blend)(const sgl_bin_target *tg, const int *shift, bool over, VF *c, VU old)
{
    VF d[4], out[4];
    for (int k = 0; k < 4; k++) d[k] = __builtin_convertvector((VI)((old >> shift[k]) & 255u), VF) * (1.0f / 255.0f);
    if (over) {
        const VF one = (VF){0} + 1.0f, sa = c[3], da = one - c[3];
        for (int k = 0; k < 4; k++) c[k] = KNAME(clamp01)(c[k] * sa + d[k] * da);
        return;
    }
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

/* Any lane of mask m (every lane all ones or all zeros) set. */
KINLINE bool KNAME(any_lane)(VI m)
{
#if KW == 8
    return !_mm256_testz_si256((__m256i)m, (__m256i)m);
#elif defined(__SSE2__)
    return _mm_movemask_ps((__m128)m) != 0;
#else
    VI z = {0};
    return memcmp(&m, &z, sizeof m) != 0;
#endif
}

/* floorf per lane for |x| < 2^30 (texture.c's floor_small). */
KINLINE VF KNAME(floor_lanes)(VF x)
{
    const VF t = __builtin_convertvector(__builtin_convertvector(x, VI), VF);
    const VI m = t > x;
    return (VF)(((VI)(t - 1.0f) & m) | ((VI)t & ~m));
}

KINLINE VI KNAME(clamp_int)(VI x, int lo, int hi)
{
    const VI l = (VI){0} + lo, h = (VI){0} + hi;
    VI m = x < l;
    x = (l & m) | (x & ~m);
    m = x > h;
    return (h & m) | (x & ~m);
}

/* One dimension's texel indices and weight, lane-parallel, with
 * wrap_linear_fast's / wrap_nearest's arithmetic; *ok clears lanes whose
 * coordinate is out of the range that arithmetic covers. */
KINLINE void KNAME(wrap_lanes)(GLenum wrap, bool linear, VF s, int n, VI *i0, VI *i1, VF *frac, VI *ok)
{
    const VF fn = (VF){0} + (float)n;
    VF u;
    if (linear) {
        u = wrap == GL_REPEAT ? s * fn - 0.5f : KNAME(vmin)(KNAME(vmax)(s * fn, (VF){0} + 0.5f), fn - 0.5f) - 0.5f;
    } else {
        u = wrap == GL_REPEAT ? s * fn : KNAME(vmin)(KNAME(vmax)(s, (VF){0} - 1.0f), (VF){0} + 2.0f) * fn;
    }
    const VF lim = (VF){0} + 1073741824.0f;
    *ok &= (u < lim) & (u > -lim); /* NaN fails both */
    const VF f = KNAME(floor_lanes)(u);
    *frac = u - f;
    VI i = __builtin_convertvector(f, VI);
    if (wrap == GL_REPEAT) {
        i &= n - 1; /* power-of-two sizes only (sgl_texture_lookup.direct) */
        *i0 = i;
        *i1 = (VI)((VU)(i + 1) & (VU)((i + 1) != n));
    } else if (linear) {
        *i0 = KNAME(clamp_int)(i, -1, n);
        *i1 = KNAME(clamp_int)(i + 1, -1, n);
    } else {
        *i0 = KNAME(clamp_int)(i, 0, n - 1);
    }
}

/* The texels at (i, j) of the lanes in m (others read texel (0, 0)), or
 * the border colour outside the image, as four channel vectors. `inside`:
 * the indices are known to be inside (both wraps GL_REPEAT). */
KINLINE void KNAME(fetch)(const sgl_texture_lookup *lk, VI i, VI j, VI m, bool inside, VF *ch)
{
    VI out = {0};
    if (!inside) out = ((VU)i >= (VU){0} + (uint32_t)lk->width) | ((VU)j >= (VU){0} + (uint32_t)lk->height);
    const VI idx = (j * lk->row_texels + i) & ~out & m;
    VU t;
#if KW == 8
    t = (VU)_mm256_i32gather_epi32((const int *)(const void *)lk->texels, (__m256i)idx, 4);
#else
    for (int l = 0; l < KW; l++) {
        uint32_t v;
        memcpy(&v, lk->texels + 4 * (size_t)(uint32_t)idx[l], 4);
        t[l] = v;
    }
#endif
    if (!inside) {
        uint32_t border;
        memcpy(&border, lk->border, 4);
        t = (VU)(((VI)t & ~out) | ((VI)((VU){0} + border) & out));
    }
    for (int k = 0; k < 3; k++) ch[k] = __builtin_convertvector((VI)((t >> (8 * k)) & 255u), VF);
    ch[3] = __builtin_convertvector((VI)(t >> 24), VF);
}

/* sample_linear_2d_fast / sample_nearest for every lane of `want` at once:
 * returns the lanes done (texel colours in tv[]). */
KINLINE VI KNAME(sample_direct)(const sgl_texture_lookup *lk, VF s, VF t, VI want, VF *tv)
{
    VI ok = want, i0, i1 = {0}, j0, j1 = {0};
    VF a, b;
    KNAME(wrap_lanes)(lk->wrap_s, lk->linear, s, lk->width, &i0, &i1, &a, &ok);
    KNAME(wrap_lanes)(lk->wrap_t, lk->linear, t, lk->height, &j0, &j1, &b, &ok);
    const float inv255 = 1.0f / 255.0f;
    const bool inside = lk->wrap_s == GL_REPEAT && lk->wrap_t == GL_REPEAT;
    if (!lk->linear) {
        KNAME(fetch)(lk, i0, j0, ok, inside, tv);
        for (int k = 0; k < 4; k++) tv[k] *= inv255;
        return ok;
    }
    VF t00[4], t01[4], t10[4], t11[4];
    KNAME(fetch)(lk, i0, j0, ok, inside, t00);
    KNAME(fetch)(lk, i1, j0, ok, inside, t01);
    KNAME(fetch)(lk, i0, j1, ok, inside, t10);
    KNAME(fetch)(lk, i1, j1, ok, inside, t11);
    const VF one = (VF){0} + 1.0f;
    const VF w00 = (one - b) * (one - a), w01 = (one - b) * a, w10 = b * (one - a), w11 = b * a;
    for (int k = 0; k < 4; k++) {
        VF acc = (VF){0} + (w00 * t00[k] + w01 * t01[k]);
        acc += w10 * t10[k] + w11 * t11[k];
        tv[k] = acc * inv255;
    }
    return ok;
}

/* Texture the colours c[] (sgl_texture_shade for unit 0's lookup): the
 * coordinates interpolated as raster/interp.c does, divided by q, one
 * texel lookup per covered lane, then GL_MODULATE or GL_REPLACE (3.8.13). */
KINLINE void KNAME(texture)(const sgl_bin_target *tg, const VF *tx, const float *ty, VF inv, bool persp, VI pass,
                            VF *c)
{
    VF tc[3];
    for (int k = 0; k < 3; k++) {
        tc[k] = tx[k] + ty[k];
        if (persp) tc[k] *= inv;
    }
    const VF zero = {0};
    const VF iq = (VF)((VI)(1.0f / tc[2]) & (VI)(tc[2] != zero));
    const VF s = tc[0] * iq, tt = tc[1] * iq;
    VF tv[4];
    const VI todo = pass & ~(tg->tex.direct ? KNAME(sample_direct)(&tg->tex, s, tt, pass, tv) : (VI){0});
    if (KNAME(any_lane)(todo)) {
        /* Lanes the direct sampler left (or all): texture/'s sampler. */
        float texel[4][KW];
        memcpy(texel, tv, sizeof texel);
        for (int i = 0; i < KW; i++) {
            if (!todo[i]) continue;
            float out[4];
            sgl_texture_sample_2d(tg->tex.object, s[i], tt[i], out);
            for (int k = 0; k < 4; k++) texel[k][i] = out[k];
        }
        memcpy(tv, texel, sizeof tv);
    }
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


/* Block coverage: the three edge functions at a row's 8 pixels, 4 lanes of
 * 64 bits per vector (the values need more than 32 bits). A pixel is
 * covered when all three are >= 0, the integer rule of raster/triangle.c. */
typedef int64_t KNAME(vq) __attribute__((vector_size(32)));
#define VQ KNAME(vq)

/* Bit i set when lane i of v is negative (its sign bit). */
KINLINE unsigned KNAME(sign_bits)(VQ v)
{
#if KW == 8
    return (unsigned)_mm256_movemask_pd((__m256d)v);
#elif defined(__SSE2__)
    __m128i lo, hi;
    memcpy(&lo, &v, 16);
    memcpy(&hi, (const char *)&v + 16, 16);
    return (unsigned)(_mm_movemask_pd((__m128d)lo) | _mm_movemask_pd((__m128d)hi) << 2);
#else
    unsigned m = 0;
    for (int i = 0; i < 4; i++) m |= (unsigned)(v[i] < 0) << i;
    return m;
#endif
}

/* The covered pixels of the row whose edge values at its 8 columns are
 * ev[edge][half] (lanes past n are cleared). */
KINLINE unsigned KNAME(row_cover)(const VQ (*ev)[2], int n)
{
    const unsigned out =
        KNAME(sign_bits)(ev[0][0] | ev[1][0] | ev[2][0]) | KNAME(sign_bits)(ev[0][1] | ev[1][1] | ev[2][1]) << 4;
    return ~out & ((1u << n) - 1);
}

/* The planes' x terms of one vector of a row. */
typedef struct KNAME(xterms) {
    VF z, w, c[4], t[3];
} KNAME(xterms);

/* Shade the pixels of rows r0 .. r0+rows-1, columns px0 .. px0+n-1
 * (n <= KW * maxparts) inside the triangle, whose edge functions at
 * (px0, r0) are e[] (then n <= 8), or all of them when e is NULL: depth
 * test and write, interpolate, blend, pack and store. `sk` fixes at
 * compile time what the state adds to the primary colour (SHADE_ANY asks
 * the target); xt has room for maxparts vectors. */
KINLINE void KNAME(shade_rows)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const int64_t *e,
                               enum depth_kind dk, bool zwrite, bool persp, enum shade_kind sk, int maxparts,
                               KNAME(xterms) *xt)
{
    const sgl_bin_target *tg = t->target;
    const bool textured = sk == SHADE_ANY && tg->textured;
    const bool blend = sk == SHADE_BLEND || sk == SHADE_OVER || (sk == SHADE_ANY && tg->blend);
    /* Without texturing a flat triangle's kernel has no 1/w (select_kernel),
     * so its colour is the plane c = flat + 0 * x + 0 * y, clamped: the
     * same value by the smooth code. */
    const bool flat = sk == SHADE_ANY && t->flat;
    const bool fold_flat = sk != SHADE_ANY && t->flat;
    /* The target's integers in locals: the pixel stores (uint32_t) may
     * alias them, which would reload them for every vector. */
    const double zmax = tg->depth_max;
    const bool zsmall = sk != SHADE_ANY || zmax < 2147483647.0; /* select_kernel */
    const GLenum zfunc = tg->depth_func;
    const size_t zwidth = (size_t)tg->depth_width;
    int shift[4];
    for (int k = 0; k < 4; k++) shift[k] = tg->shift[k];
    unsigned cover[BLOCK];
    if (e) {
        /* Coverage first: a block the corner test keeps may have none. */
        VQ ev[3][2];
        unsigned any = 0;
        for (int i = 0; i < 3; i++) {
            const int64_t a = t->a[i], a2 = a + a;
            ev[i][0] = e[i] + (VQ){0, a, a2, a2 + a};
            ev[i][1] = ev[i][0] + (a2 + a2);
        }
        for (int r = 0; r < rows; r++) {
            cover[r] = KNAME(row_cover)((const VQ(*)[2])ev, n);
            any |= cover[r];
            for (int i = 0; i < 3; i++)
                for (int h = 0; h < 2; h++) ev[i][h] += t->b[i];
        }
        if (!any) return;
    }
    const int parts = maxparts == 1 ? 1 : (n + KW - 1) / KW;
    /* The planes' x terms per lane, added first: v0 + dvdx * x + dvdy * y
     * in fragment/'s (raster/interp.c's) order, so the sums round alike. */
    float dcdy[4];
    for (int k = 0; k < 4; k++) dcdy[k] = fold_flat ? 0.0f : t->dcdy[k];
    for (int h = 0; h < parts; h++) {
        const VF xs = ((float)(px0 + KW * h) + 0.5f) + KNAME(lane_index)[0];
        xt[h].z = t->z0 + t->dzdx * xs;
        if (persp) xt[h].w = t->w0 + t->dwdx * xs;
        for (int k = 0; k < 4; k++)
            xt[h].c[k] = fold_flat ? KNAME(clamp01)((VF){0} + t->flat_color[k]) : t->c0[k] + t->dcdx[k] * xs;
        if (textured)
            for (int k = 0; k < 3; k++) xt[h].t[k] = t->t0[k] + t->dtdx[k] * xs;
    }
    VF flat_c[4];
    if (flat)
        for (int k = 0; k < 4; k++) flat_c[k] = KNAME(clamp01)((VF){0} + t->flat_color[k]);
    for (int r = 0; r < rows; r++) {
        const unsigned cov = e ? cover[r] : 0;
        if (e && !cov) continue;
        const int py = r0 + r;
        const float fy = (float)py + 0.5f;
        uint32_t *zrow = dk != DEPTH_OFF ? tg->depth + (size_t)py * zwidth + (size_t)px0 : NULL;
        uint32_t *crow = (uint32_t *)(void *)(tg->color + (ptrdiff_t)py * tg->color_stride + (ptrdiff_t)px0 * 4);
        const float zy = t->dzdy * fy, wy = persp ? t->dwdy * fy : 0.0f;
        float cy[4], ty[3] = {0};
        for (int k = 0; k < 4; k++) cy[k] = dcdy[k] * fy;
        if (textured)
            for (int k = 0; k < 3; k++) ty[k] = t->dtdy[k] * fy;
        for (int h = 0; h < parts; h++) {
            const int nl = n - KW * h; /* lanes in the row */
            const bool whole = nl >= KW;
            VI pass;
            if (e) {
                const VI bit = KNAME(lane_bit)[h];
                pass = (((VI){0} + (int32_t)cov) & bit) == bit;
                if (maxparts > 1 && !KNAME(any_lane)(pass)) continue;
            } else {
                pass = whole ? (VI){0} - 1 : (VI)(KNAME(lane_index)[0] < (VF){0} + (float)nl);
            }
            if (dk != DEPTH_OFF) {
                const VU zq = KNAME(depth_quantize)(KNAME(clamp01)(xt[h].z + zy), zmax, zsmall);
                const VU old = whole ? KNAME(load_lanes)(zrow + KW * h, KW) : KNAME(load_lanes)(zrow + KW * h, nl);
                pass &= KNAME(depth_pass)(dk, zfunc, zq, old);
                if (!KNAME(any_lane)(pass)) continue;
                if (zwrite) {
                    const VU z = (VU)(((VI)zq & pass) | ((VI)old & ~pass));
                    if (whole)
                        KNAME(store_lanes)(zrow + KW * h, KW, z);
                    else
                        KNAME(store_lanes)(zrow + KW * h, nl, z);
                }
            }
            VF c[4], inv = {0};
            if (persp) {
                const VF w = xt[h].w + wy, zero = {0};
                inv = (VF)((VI)(1.0f / w) & (VI)(w != zero));
            }
            for (int k = 0; k < 4; k++) {
                if (flat) {
                    c[k] = flat_c[k];
                } else {
                    c[k] = xt[h].c[k] + cy[k];
                    if (persp) c[k] *= inv;
                    c[k] = KNAME(clamp01)(c[k]);
                }
            }
            if (textured) KNAME(texture)(tg, xt[h].t, ty, inv, persp, pass, c);
            const VU old = whole ? KNAME(load_lanes)(crow + KW * h, KW) : KNAME(load_lanes)(crow + KW * h, nl);
            if (blend) KNAME(blend)(tg, shift, sk == SHADE_OVER, c, old);
            VU px = {0};
            for (int k = 0; k < 4; k++) px |= (VU)KNAME(to_bytes)(c[k]) << shift[k];
            const VU out = (VU)(((VI)px & pass) | ((VI)old & ~pass));
            if (whole)
                KNAME(store_lanes)(crow + KW * h, KW, out);
            else
                KNAME(store_lanes)(crow + KW * h, nl, out);
        }
    }
}

/* A block kernel (columns within one 8x8 block, coverage per row) and a
 * wide one (up to a tile's width, every pixel covered). */
#define BLOCK_KERNEL(NAME, DK, ZW, PERSP, SK)                                                                    \
    static KTARGET void KNAME(NAME)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const int64_t *e)   \
    {                                                                                                           \
        KNAME(xterms) xt[BLOCK / KW];                                                                           \
        KNAME(shade_rows)(t, px0, r0, rows, n, e, DK, ZW, PERSP, SK, BLOCK / KW, xt);                           \
    }                                                                                                           \
    static KTARGET void KNAME(NAME##_wide)(const sgl_bin_tri *t, int px0, int r0, int rows, int n,              \
                                           const int64_t *e)                                                    \
    {                                                                                                           \
        (void)e;                                                                                                \
        KNAME(xterms) xt[SGL_TILE_SIZE / KW];                                                                   \
        KNAME(shade_rows)(t, px0, r0, rows, n, NULL, DK, ZW, PERSP, SK, SGL_TILE_SIZE / KW, xt);                \
    }
#define BLOCK_KERNELS(NAME, SK)                                                                                  \
    BLOCK_KERNEL(NAME##_off_l, DEPTH_OFF, false, false, SK)                                                     \
    BLOCK_KERNEL(NAME##_off_p, DEPTH_OFF, false, true, SK)                                                      \
    BLOCK_KERNEL(NAME##_less_w_l, DEPTH_LESS, true, false, SK)                                                  \
    BLOCK_KERNEL(NAME##_less_w_p, DEPTH_LESS, true, true, SK)                                                   \
    BLOCK_KERNEL(NAME##_less_l, DEPTH_LESS, false, false, SK)                                                   \
    BLOCK_KERNEL(NAME##_less_p, DEPTH_LESS, false, true, SK)                                                    \
    BLOCK_KERNEL(NAME##_lequal_w_l, DEPTH_LEQUAL, true, false, SK)                                              \
    BLOCK_KERNEL(NAME##_lequal_w_p, DEPTH_LEQUAL, true, true, SK)                                               \
    BLOCK_KERNEL(NAME##_lequal_l, DEPTH_LEQUAL, false, false, SK)                                               \
    BLOCK_KERNEL(NAME##_lequal_p, DEPTH_LEQUAL, false, true, SK)                                                \
    BLOCK_KERNEL(NAME##_other_w_l, DEPTH_OTHER, true, false, SK)                                                \
    BLOCK_KERNEL(NAME##_other_w_p, DEPTH_OTHER, true, true, SK)                                                 \
    BLOCK_KERNEL(NAME##_other_l, DEPTH_OTHER, false, false, SK)                                                 \
    BLOCK_KERNEL(NAME##_other_p, DEPTH_OTHER, false, true, SK)
BLOCK_KERNELS(plain, SHADE_PLAIN)
BLOCK_KERNELS(blend, SHADE_BLEND)
BLOCK_KERNELS(over, SHADE_OVER)
BLOCK_KERNELS(any, SHADE_ANY)
#undef BLOCK_KERNELS
#undef BLOCK_KERNEL

/* [shade kind][depth: off, LESS, LEQUAL, other][depth write][perspective][wide] */
#define KERNEL_PAIR(NAME) {KNAME(NAME), KNAME(NAME##_wide)}
#define KERNEL_ROWS(NAME)                                                                                        \
    {{{KERNEL_PAIR(NAME##_off_l), KERNEL_PAIR(NAME##_off_p)}, {KERNEL_PAIR(NAME##_off_l), KERNEL_PAIR(NAME##_off_p)}}, \
     {{KERNEL_PAIR(NAME##_less_l), KERNEL_PAIR(NAME##_less_p)},                                                  \
      {KERNEL_PAIR(NAME##_less_w_l), KERNEL_PAIR(NAME##_less_w_p)}},                                             \
     {{KERNEL_PAIR(NAME##_lequal_l), KERNEL_PAIR(NAME##_lequal_p)},                                              \
      {KERNEL_PAIR(NAME##_lequal_w_l), KERNEL_PAIR(NAME##_lequal_w_p)}},                                         \
     {{KERNEL_PAIR(NAME##_other_l), KERNEL_PAIR(NAME##_other_p)},                                                \
      {KERNEL_PAIR(NAME##_other_w_l), KERNEL_PAIR(NAME##_other_w_p)}}}
static const block_fn KNAME(kernels)[4][4][2][2][2] = {KERNEL_ROWS(plain), KERNEL_ROWS(blend), KERNEL_ROWS(over),
                                                       KERNEL_ROWS(any)};
#undef KERNEL_PAIR
#undef KERNEL_ROWS

#undef VF
#undef VI
#undef VU
#undef VQ
#undef KINLINE
