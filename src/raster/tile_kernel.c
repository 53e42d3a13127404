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
#include "common/cpu.h"


#include <string.h>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#define BLOCK 8

enum depth_kind { DEPTH_OFF, DEPTH_LESS, DEPTH_LEQUAL, DEPTH_OTHER };
/* What the state adds to the primary colour, fixed in a kernel: nothing,
 * blending, "over" blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD), or
 * whatever the target says (texturing, blending). */
enum shade_kind { SHADE_PLAIN, SHADE_BLEND, SHADE_OVER, SHADE_ANY };

/* e: the edge functions at (px0, r0) of a block whose pixels are tested
 * one by one; NULL: every pixel of the rectangle is covered. */
typedef void (*block_fn)(const sgl_bin_tri *t, int px0, int r0, int rows, int n, const int64_t *e);

/* The baseline kernels: 4 lanes (SSE2 on x86-64, NEON, or plain C). */
#define KW 4
#define KNAME(x) x##_w4
#define KTARGET
#include "raster/tile_kernel_simd.h"
#undef KW
#undef KNAME
#undef KTARGET

#if defined(__x86_64__) && defined(__GNUC__)
/* 8 lanes with AVX2, chosen at run time (no -march in what is shipped).
 * No "fma" in the target: contracting a*b+c would change the rounding,
 * and the kernels must give the general path's bytes. */
#define SGL_TILE_AVX2 1
#define KW 8
#define KNAME(x) x##_avx2
#define KTARGET __attribute__((target("avx2")))
#include "raster/tile_kernel_simd.h"
#undef KW
#undef KNAME
#undef KTARGET
#endif

static const block_fn (*kernel_table(void))[4][2][2][2]
{
#ifdef SGL_TILE_AVX2
    if (sgl_cpu_use_avx2()) return kernels_avx2;
#endif
    return kernels_w4;
}

static bool blend_over(const sgl_bin_target *tg)
{
    for (int a = 0; a < 2; a++)
        if (tg->blend_src[a] != GL_SRC_ALPHA || tg->blend_dst[a] != GL_ONE_MINUS_SRC_ALPHA ||
            tg->blend_eq[a] != GL_FUNC_ADD)
            return false;
    return true;
}

/* The kernels for a triangle's state, chosen once per triangle and tile:
 * [0] for a block with coverage per row, [1] the wide one for a rectangle
 * every pixel of which is covered. */
static const block_fn *select_kernels(const sgl_bin_tri *t)
{
    const sgl_bin_target *tg = t->target;
    /* Flat colours need no 1/w, texture coordinates do. */
    const bool p = t->perspective && (!t->flat || tg->textured);
    int k = !tg->depth ? 0 : tg->depth_func == GL_LESS ? 1 : tg->depth_func == GL_LEQUAL ? 2 : 3;
    /* Only SHADE_ANY kernels handle depth buffers of 31 bits or more. */
    const bool deep = tg->depth && tg->depth_max >= 2147483647.0;
    const enum shade_kind sk = tg->textured || deep ? SHADE_ANY
                               : !tg->blend         ? SHADE_PLAIN
                               : blend_over(tg)     ? SHADE_OVER
                                                    : SHADE_BLEND;
    return kernel_table()[sk][k][tg->depth && tg->depth_write][p];
}

/* Where rectangle [c0,c1] x [r0,r1] lies against the three edges: some
 * edge negative at every corner (out), or all non-negative at every corner
 * (full); e[] receives the edge values at (c0, r0). */
static inline void classify(const sgl_bin_tri *t, int c0, int r0, int c1, int r1, int64_t e[3], bool *full,
                            bool *out)
{
    *full = true;
    *out = false;
    for (int i = 0; i < 3; i++) {
        const int64_t a = t->a[i], b = t->b[i];
        e[i] = t->c[i] + a * c0 + b * r0;
        const int64_t ax = a * (c1 - c0), by = b * (r1 - r0);
        const int64_t lo = e[i] + SGL_MIN(ax, 0) + SGL_MIN(by, 0);
        const int64_t hi = e[i] + SGL_MAX(ax, 0) + SGL_MAX(by, 0);
        if (hi < 0) *out = true;
        if (lo < 0) *full = false;
    }
}

void sgl_tile_triangle(const sgl_bin_tri *t, sgl_rect tile)
{
    const int x0 = SGL_MAX(t->x0, tile.x0), x1 = SGL_MIN(t->x1, tile.x1 - 1);
    const int y0 = SGL_MAX(t->y0, tile.y0), y1 = SGL_MIN(t->y1, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    const block_fn *kernels = select_kernels(t), kernel = kernels[0], wide = kernels[1];
    int64_t e[3];
    bool tile_full, out;
    /* The same test for the whole part of the tile first: inside a large
     * triangle no block needs its own, and all its rows are run at once. */
    if (x1 - x0 >= BLOCK || y1 - y0 >= BLOCK) {
        classify(t, x0, y0, x1, y1, e, &tile_full, &out);
        if (out) return;
        if (tile_full) {
            wide(t, x0, y0, y1 - y0 + 1, x1 - x0 + 1, NULL);
            return;
        }
    }
    /* Runs of whole blocks along a block row go to the wide kernel in
     * one call (a triangle writes each pixel once, so the order of its
     * blocks does not matter). */
    for (int by = y0 & ~(BLOCK - 1); by <= y1; by += BLOCK) {
        const int r0 = SGL_MAX(by, y0), r1 = SGL_MIN(by + BLOCK - 1, y1), rows = r1 - r0 + 1;
        int run0 = 0, run1 = -1; /* columns of the pending run of whole blocks */
        for (int bx = x0 & ~(BLOCK - 1); bx <= x1; bx += BLOCK) {
            const int c0 = SGL_MAX(bx, x0), c1 = SGL_MIN(bx + BLOCK - 1, x1);
            bool full;
            classify(t, c0, r0, c1, r1, e, &full, &out);
            if (full) {
                if (run1 < run0) run0 = c0;
                run1 = c1;
                continue;
            }
            if (run1 >= run0) wide(t, run0, r0, rows, run1 - run0 + 1, NULL);
            run1 = run0 - 1;
            if (!out) kernel(t, c0, r0, rows, c1 - c0 + 1, e);
        }
        if (run1 >= run0) wide(t, run0, r0, rows, run1 - run0 + 1, NULL);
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
