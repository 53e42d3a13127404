/* Tile kernels: a binned command run on the part of it inside one tile
 * (raster/bins.h).
 *
 * Triangles are walked in 8x8 blocks. A block is rejected when one edge
 * function is negative at all its corners, accepted whole when all three
 * are non-negative at all its corners (edge functions are linear, so the
 * corners bound them), and otherwise tested pixel by pixel with the same
 * integer inequality as raster/triangle.c's rule, so coverage is exactly
 * the course's fill convention whichever way a pixel is reached. Each row
 * of a block is then shaded by a kernel specialised for the depth function
 * and write mask, perspective and flat shading, computing the same
 * expressions per pixel as fragment/'s general path (spec 3.5.1 eq. 3.6
 * interpolation, 2.11.1 depth conversion, 4.1.6 depth test). */
#include "raster/bins.h"

#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#define LANES static inline __attribute__((always_inline))

#define BLOCK 8

/* Four lanes per vector in GCC/Clang vector types (native on SSE2, the
 * x86-64 baseline, and on NEON); a block row of 8 pixels is two of them. */
typedef float v4sf __attribute__((vector_size(16)));
typedef int32_t v4si __attribute__((vector_size(16)));
typedef uint32_t v4su __attribute__((vector_size(16)));

static const v4sf lane_index[2] = {{0, 1, 2, 3}, {4, 5, 6, 7}};
static const v4si lane_bit[2] = {{1, 2, 4, 8}, {16, 32, 64, 128}};

/* sgl_clampf per lane: x > 0 ? x : 0, then x < 1 ? x : 1, so NaN falls to
 * 0. SSE's maxps/minps return their second operand when unordered, which
 * is exactly that. */
LANES v4sf clamp01(v4sf x)
{
#ifdef __SSE2__
    return _mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), _mm_set1_ps(1.0f));
#else
    const v4sf zero = {0}, one = zero + 1.0f;
    v4si m = x > zero;
    x = (v4sf)(((v4si)x & m) | ((v4si)zero & ~m));
    m = x < one;
    return (v4sf)(((v4si)x & m) | ((v4si)one & ~m));
#endif
}

/* Colours in [0,1] to bytes, rounding half to even as sgl_float_to_unorm8
 * does (the sum with 2^23 + 2^22 rounds in the FPU's mode). */
LANES v4si to_bytes(v4sf c)
{
    const v4sf k = (v4sf){0} + 12582912.0f;
    return __builtin_convertvector((c * 255.0f + k) - k, v4si);
}

/* Window z in [0,1] to the depth buffer's integers exactly as
 * sgl_depth_from_float computes them (in double: z * (2^bits - 1) + 0.5,
 * truncated), so both paths store the same value for the same z. */
LANES v4su depth_quantize(v4sf z, double zmax)
{
#ifdef __SSE2__
    if (zmax < 2147483647.0) {
        const __m128d m = _mm_set1_pd(zmax), h = _mm_set1_pd(0.5);
        __m128d lo = _mm_add_pd(_mm_mul_pd(_mm_cvtps_pd((__m128)z), m), h);
        __m128d hi = _mm_add_pd(_mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps((__m128)z, (__m128)z)), m), h);
        return (v4su)_mm_unpacklo_epi64(_mm_cvttpd_epi32(lo), _mm_cvttpd_epi32(hi));
    }
#endif
    v4su q;
    for (int i = 0; i < 4; i++) q[i] = (uint32_t)((double)z[i] * zmax + 0.5);
    return q;
}

enum depth_kind { DEPTH_OFF, DEPTH_LESS, DEPTH_LEQUAL, DEPTH_OTHER };

LANES v4si depth_pass(enum depth_kind kind, GLenum func, v4su z, v4su d)
{
    const v4si all = {-1, -1, -1, -1}, none = {0};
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

/* Lanes 0 .. n-1 of a row from memory (n may be below 4, or 0). */
LANES v4su load_lanes(const uint32_t *p, int n)
{
    v4su v = {0};
    if (n >= 4)
        memcpy(&v, p, sizeof v);
    else
        for (int i = 0; i < n; i++) v[i] = p[i];
    return v;
}

LANES void store_lanes(uint32_t *p, int n, v4su v)
{
    if (n >= 4)
        memcpy(p, &v, sizeof v);
    else
        for (int i = 0; i < n; i++) p[i] = v[i];
}

LANES bool any_lane(v4si m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }

/* Shade the pixels of rows r0 .. r0+rows-1, columns px0 .. px0+n-1 (n <= 8)
 * whose bits are set in cover[row]: depth test and write, interpolate,
 * pack and store. */
LANES void shade_block(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const unsigned *cover,
                       enum depth_kind dk, bool zwrite, bool persp)
{
    const sgl_bin_target *tg = t->target;
    const int halves = n > 4 ? 2 : 1;
    const int nh[2] = {SGL_MIN(n, 4), n - 4};
    v4sf xs[2], zx[2], wx[2], cx[4][2];
    for (int h = 0; h < 2; h++) {
        xs[h] = ((float)px0 + 0.5f) + lane_index[h];
        zx[h] = t->dzdx * xs[h];
        wx[h] = t->dwdx * xs[h];
        for (int k = 0; k < 4; k++) cx[k][h] = t->dcdx[k] * xs[h];
    }
    v4su flat_px = {0};
    if (t->flat) {
        uint32_t v = 0;
        for (int k = 0; k < 4; k++) v |= (uint32_t)to_bytes(clamp01((v4sf){0} + t->flat_color[k]))[0] << tg->shift[k];
        flat_px += v;
    }
    for (int r = 0; r < rows; r++) {
        if (!cover[r]) continue;
        const int py = r0 + r;
        const float fy = (float)py + 0.5f;
        uint32_t *zrow = dk != DEPTH_OFF ? tg->depth + (size_t)py * (size_t)tg->depth_width + (size_t)px0 : NULL;
        uint32_t *crow = (uint32_t *)(void *)(tg->color + (ptrdiff_t)py * tg->color_stride + (ptrdiff_t)px0 * 4);
        const float zrow0 = t->dzdy * fy + t->z0, wrow0 = t->w0 + t->dwdy * fy;
        float crow0[4];
        for (int k = 0; k < 4; k++) crow0[k] = t->c0[k] + t->dcdy[k] * fy;
        for (int h = 0; h < halves; h++) {
            v4si pass = (((v4si){0} + (int32_t)cover[r]) & lane_bit[h]) != 0;
            if (!any_lane(pass)) continue;
            if (dk != DEPTH_OFF) {
                const v4su zq = depth_quantize(clamp01(zrow0 + zx[h]), tg->depth_max);
                const v4su old = load_lanes(zrow + 4 * h, nh[h]);
                pass &= depth_pass(dk, tg->depth_func, zq, old);
                if (!any_lane(pass)) continue;
                if (zwrite) store_lanes(zrow + 4 * h, nh[h], (v4su)(((v4si)zq & pass) | ((v4si)old & ~pass)));
            }
            v4su px;
            if (t->flat) {
                px = flat_px;
            } else {
                v4sf inv = {0};
                if (persp) {
                    const v4sf w = wrow0 + wx[h], zero = {0};
                    const v4si nz = w != zero;
                    inv = (v4sf)((v4si)(1.0f / w) & nz);
                }
                px = (v4su){0};
                for (int k = 0; k < 4; k++) {
                    v4sf c = crow0[k] + cx[k][h];
                    if (persp) c *= inv;
                    px |= (v4su)to_bytes(clamp01(c)) << tg->shift[k];
                }
            }
            const v4su old = load_lanes(crow + 4 * h, nh[h]);
            store_lanes(crow + 4 * h, nh[h], (v4su)(((v4si)px & pass) | ((v4si)old & ~pass)));
        }
    }
}

typedef void (*block_fn)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const unsigned *cover);

#define BLOCK_KERNEL(NAME, DK, ZW, PERSP)                                                                    \
    static void NAME(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const unsigned *cover)          \
    {                                                                                                       \
        shade_block(t, px0, r0, rows, n, cover, DK, ZW, PERSP);                                             \
    }
BLOCK_KERNEL(block_off_l, DEPTH_OFF, false, false)
BLOCK_KERNEL(block_off_p, DEPTH_OFF, false, true)
BLOCK_KERNEL(block_less_w_l, DEPTH_LESS, true, false)
BLOCK_KERNEL(block_less_w_p, DEPTH_LESS, true, true)
BLOCK_KERNEL(block_less_l, DEPTH_LESS, false, false)
BLOCK_KERNEL(block_less_p, DEPTH_LESS, false, true)
BLOCK_KERNEL(block_lequal_w_l, DEPTH_LEQUAL, true, false)
BLOCK_KERNEL(block_lequal_w_p, DEPTH_LEQUAL, true, true)
BLOCK_KERNEL(block_lequal_l, DEPTH_LEQUAL, false, false)
BLOCK_KERNEL(block_lequal_p, DEPTH_LEQUAL, false, true)
BLOCK_KERNEL(block_other_w_l, DEPTH_OTHER, true, false)
BLOCK_KERNEL(block_other_w_p, DEPTH_OTHER, true, true)
BLOCK_KERNEL(block_other_l, DEPTH_OTHER, false, false)
BLOCK_KERNEL(block_other_p, DEPTH_OTHER, false, true)
#undef BLOCK_KERNEL

/* The kernel for a triangle's state, chosen once per triangle and tile. */
static block_fn select_kernel(const sgl_bin_tri *t)
{
    const sgl_bin_target *tg = t->target;
    const bool p = t->perspective && !t->flat;
    if (!tg->depth) return p ? block_off_p : block_off_l;
    static const block_fn table[3][2][2] = {
        {{block_less_l, block_less_p}, {block_less_w_l, block_less_w_p}},
        {{block_lequal_l, block_lequal_p}, {block_lequal_w_l, block_lequal_w_p}},
        {{block_other_l, block_other_p}, {block_other_w_l, block_other_w_p}},
    };
    int k = tg->depth_func == GL_LESS ? 0 : tg->depth_func == GL_LEQUAL ? 1 : 2;
    return table[k][tg->depth_write][p];
}

void sgl_tile_triangle(const sgl_bin_tri *t, sgl_rect tile)
{
    const int x0 = SGL_MAX(t->x0, tile.x0), x1 = SGL_MIN(t->x1, tile.x1 - 1);
    const int y0 = SGL_MAX(t->y0, tile.y0), y1 = SGL_MIN(t->y1, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    const block_fn kernel = select_kernel(t);
    for (int by = y0 & ~(BLOCK - 1); by <= y1; by += BLOCK) {
        const int r0 = SGL_MAX(by, y0), r1 = SGL_MIN(by + BLOCK - 1, y1), rows = r1 - r0 + 1;
        for (int bx = x0 & ~(BLOCK - 1); bx <= x1; bx += BLOCK) {
            const int c0 = SGL_MAX(bx, x0), c1 = SGL_MIN(bx + BLOCK - 1, x1);
            const int n = c1 - c0 + 1;
            /* Classify the block by its corners. */
            bool full = true, out = false;
            int64_t e[3];
            for (int i = 0; i < 3; i++) {
                const int64_t a = t->a[i], b = t->b[i];
                e[i] = t->c[i] + a * c0 + b * r0;
                const int64_t ax = a * (c1 - c0), by_ = b * (r1 - r0);
                const int64_t lo = e[i] + SGL_MIN(ax, 0) + SGL_MIN(by_, 0);
                const int64_t hi = e[i] + SGL_MAX(ax, 0) + SGL_MAX(by_, 0);
                if (hi < 0) out = true;
                if (lo < 0) full = false;
            }
            if (out) continue;
            unsigned cover[BLOCK];
            if (full) {
                for (int r = 0; r < rows; r++) cover[r] = (1u << n) - 1;
            } else {
                unsigned any = 0;
                for (int r = 0; r < rows; r++) {
                    int64_t e0 = e[0], e1 = e[1], e2 = e[2];
                    unsigned m = 0;
                    for (int i = 0; i < n; i++) {
                        m |= (unsigned)((e0 | e1 | e2) >= 0) << i;
                        e0 += t->a[0];
                        e1 += t->a[1];
                        e2 += t->a[2];
                    }
                    cover[r] = m;
                    any |= m;
                    e[0] += t->b[0];
                    e[1] += t->b[1];
                    e[2] += t->b[2];
                }
                if (!any) continue;
            }
            kernel(t, c0, r0, rows, n, cover);
        }
    }
}

void sgl_tile_clear(const sgl_bin_clear *c, sgl_rect tile)
{
    const int x0 = SGL_MAX(c->rect.x0, tile.x0), x1 = SGL_MIN(c->rect.x1, tile.x1);
    const int y0 = SGL_MAX(c->rect.y0, tile.y0), y1 = SGL_MIN(c->rect.y1, tile.y1);
    if (x0 >= x1 || y0 >= y1) return;
    const int n = x1 - x0;
    for (int y = y0; y < y1; y++) {
        if (c->color) {
            uint8_t *p = c->color + (ptrdiff_t)y * c->color_stride + (ptrdiff_t)x0 * 4;
            for (int x = 0; x < n; x++) memcpy(p + (size_t)x * 4, &c->color_value, 4);
        }
        const size_t row = (size_t)y * (size_t)c->row_length + (size_t)x0;
        if (c->depth) {
            uint32_t *d = c->depth + row;
            for (int x = 0; x < n; x++) d[x] = c->depth_value;
        }
        if (c->stencil) {
            uint8_t *s = c->stencil + row;
            if (c->stencil_mask == 0xff)
                memset(s, c->stencil_value, (size_t)n);
            else
                for (int x = 0; x < n; x++)
                    s[x] = (uint8_t)((s[x] & ~c->stencil_mask) | (c->stencil_value & c->stencil_mask));
        }
    }
}
