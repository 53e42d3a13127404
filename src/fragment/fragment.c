/* Per-fragment operations in the order of GL 2.1 spec chapter 4.1:
 * (scissor — applied by raster/ clamping to sgl_fragment_bounds), alpha
 * test, stencil test, depth buffer test, blending, logic op, masks.
 * The depth test is the course's z-buffer (Part II, "Z-buffer"), with GL's
 * convention that smaller window z is nearer and glDepthFunc choosing the
 * comparison. */
#include "fragment/fragment.h"
#include "fragment/multisample.h"
#include "geom/vertex_program.h"
#include "api/query.h"
#include "raster/bins.h"
#include "geom/light.h"
#include "texture/texture.h"
#include "trace/trace.h"

#include <math.h>
#include <string.h>

sgl_frag_needs sgl_fragment_needs(const sgl_context *ctx)
{
    sgl_frag_needs n;
    /* 3.9: colour sum adds the secondary colour when GL_COLOR_SUM is on,
     * and always while fixed-function lighting is (its secondary colour
     * is zero unless the specular colour is separate). */
    bool lit = ctx->lighting.enabled && !sgl_vertex_program_in_use(ctx);
    n.spec = ctx->fog.color_sum || (lit && ctx->lighting.color_control == GL_SEPARATE_SPECULAR_COLOR);
    n.fog = ctx->fog.enabled;
    n.tex_units = sgl_texture_active_units(ctx);
    return n;
}

sgl_rect sgl_fragment_bounds(const sgl_context *ctx)
{
    sgl_rect r = {0, 0, 0, 0};
    const sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb) return r;
    r.x1 = fb->width;
    r.y1 = fb->height;
    return ctx->fragment.scissor_test ? sgl_rect_clip_box(r, ctx->fragment.scissor) : r;
}

uint32_t sgl_depth_from_float(double z, int bits)
{
    if (!(z > 0.0)) return 0;
    if (z >= 1.0) z = 1.0;
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    return (uint32_t)(z * max + 0.5);
}

static bool compare(GLenum func, uint32_t a, uint32_t b) { return sgl_fragment_compare(func, a, b); }

static bool compare_f(GLenum func, float a, float b)
{
    switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < b;
    case GL_EQUAL: return a == b;
    case GL_LEQUAL: return a <= b;
    case GL_GREATER: return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL: return a >= b;
    default: return true;
    }
}

static uint8_t stencil_op(GLenum op, uint8_t s, uint8_t ref)
{
    switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return ref;
    case GL_INCR: return s == 255 ? 255 : (uint8_t)(s + 1);
    case GL_DECR: return s == 0 ? 0 : (uint8_t)(s - 1);
    case GL_INVERT: return (uint8_t)~s;
    case GL_INCR_WRAP: return (uint8_t)(s + 1);
    case GL_DECR_WRAP: return (uint8_t)(s - 1);
    default: return s; /* GL_KEEP */
    }
}

static float blend_factor(GLenum f, const float src[4], const float dst[4], const float cc[4], int i)
{
    switch (f) {
    case GL_ZERO: return 0.0f;
    case GL_ONE: return 1.0f;
    case GL_SRC_COLOR: return src[i];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - src[i];
    case GL_DST_COLOR: return dst[i];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - dst[i];
    case GL_SRC_ALPHA: return src[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - src[3];
    case GL_DST_ALPHA: return dst[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - dst[3];
    case GL_CONSTANT_COLOR: return cc[i];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - cc[i];
    case GL_CONSTANT_ALPHA: return cc[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - cc[3];
    case GL_SRC_ALPHA_SATURATE:
        return i == 3 ? 1.0f : SGL_MIN(src[3], 1.0f - dst[3]);
    default: return 1.0f;
    }
}

void sgl_fragment_blend_constant(const sgl_fragment_state *fs, float cc[4])
{
    for (int i = 0; i < 4; i++) cc[i] = (float)sgl_float_to_unorm8(fs->blend_color[i]) * (1.0f / 255.0f);
}

void sgl_fragment_blend_with(const GLenum src[2], const GLenum dst[2], const GLenum eq[2], const float cc[4],
                             float c[4], const float d[4])
{
    float out[4];
    for (int i = 0; i < 4; i++) {
        const int a = i == 3;
        float s = c[i] * blend_factor(src[a], c, d, cc, i);
        float t = d[i] * blend_factor(dst[a], c, d, cc, i);
        switch (eq[a]) {
        case GL_FUNC_SUBTRACT: out[i] = s - t; break;
        case GL_FUNC_REVERSE_SUBTRACT: out[i] = t - s; break;
        case GL_MIN: out[i] = SGL_MIN(c[i], d[i]); break;
        case GL_MAX: out[i] = SGL_MAX(c[i], d[i]); break;
        default: out[i] = s + t; break;
        }
    }
    for (int i = 0; i < 4; i++) c[i] = sgl_clampf(out[i], 0.0f, 1.0f);
}

static void blend(const sgl_fragment_state *fs, float c[4], const float d[4])
{
    /* Spec 4.1.8. The constant colour is used at the colour buffer's
     * precision (8 bits), as llvmpipe's blend does (measured: tests/ref
     * blend_constant_color). */
    float cc[4];
    sgl_fragment_blend_constant(fs, cc);
    const GLenum src[2] = {fs->blend_src_rgb, fs->blend_src_alpha};
    const GLenum dst[2] = {fs->blend_dst_rgb, fs->blend_dst_alpha};
    const GLenum eq[2] = {fs->blend_eq_rgb, fs->blend_eq_alpha};
    sgl_fragment_blend_with(src, dst, eq, cc, c, d);
}

static uint8_t logic_op(GLenum op, uint8_t s, uint8_t d)
{
    switch (op) {
    case GL_CLEAR: return 0;
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & (uint8_t)~d;
    case GL_AND_INVERTED: return (uint8_t)~s & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return (uint8_t)~(s | d);
    case GL_EQUIV: return (uint8_t)~(s ^ d);
    case GL_INVERT: return (uint8_t)~d;
    case GL_OR_REVERSE: return s | (uint8_t)~d;
    case GL_COPY_INVERTED: return (uint8_t)~s;
    case GL_OR_INVERTED: return (uint8_t)~s | d;
    case GL_NAND: return (uint8_t)~(s & d);
    case GL_SET: return 255;
    default: return s; /* GL_COPY */
    }
}

static void write_color(sgl_context *ctx, const sgl_colorbuf *cb, int x, int y, float c[4])
{
    const sgl_fragment_state *fs = &ctx->fragment;
    if (fs->blend || fs->color_logic_op) {
        float d[4];
        sgl_colorbuf_read(cb, x, y, d);
        if (fs->color_logic_op) {
            uint8_t s8[4], d8[4];
            for (int i = 0; i < 4; i++) {
                s8[i] = sgl_float_to_unorm8(c[i]);
                d8[i] = sgl_float_to_unorm8(d[i]);
                s8[i] = logic_op(fs->logic_op, s8[i], d8[i]);
            }
            sgl_colorbuf_write_ub(cb, x, y, s8, fs->color_mask);
            return;
        }
        blend(fs, c, d);
    }
    sgl_colorbuf_write(cb, x, y, c, fs->color_mask);
}

/* The common state: no texturing, fog, colour sum, alpha, stencil, blend
 * or logic op, every channel written, one 8-bit RGBA-like colour buffer
 * (several draw buffers take the general path);
 * `binned` allows what the tile kernels add: blending, and unit 0's
 * texturing (which raster/bins.c checks further). */
static bool simple_state(const sgl_context *ctx, const sgl_frag_needs *needs, bool binned)
{
    const bool allow_blend = binned;
    const unsigned tex_allowed = binned ? 1u : 0u;
    const sgl_framebuffer *fb = ctx->draw_fb;
    const sgl_fragment_state *fs = &ctx->fragment;
    /* An active occlusion query counts fragments in the general path. */
    if (!fb || fb->ms || sgl_query_counting(ctx) || needs->spec || needs->fog || (needs->tex_units & ~tex_allowed) || fs->alpha_test ||
        ctx->raster.polygon_stipple ||
        (fs->stencil_test && fb->stencil) || (fs->blend && !allow_blend) || fs->color_logic_op || !fs->color_mask[0] ||
        !fs->color_mask[1] || !fs->color_mask[2] || !fs->color_mask[3] || fb->draw_both || fb->draw_index < 0 ||
        fb->more_draw_count)
        return false;
    return sgl_colorbuf_rgba8_order(fb->color[fb->draw_index].format) != NULL;
}

bool sgl_fragment_binnable(const sgl_context *ctx, const sgl_frag_needs *needs)
{
    /* The traced pixel's fragments go through the general path (trace/). */
    return !sgl_trace_pixel_active && simple_state(ctx, needs, true);
}

/* The common state (simple_state) in one tight loop; it computes exactly
 * what the general path computes. Returns false when the state is not that. */
static bool flush_simple(sgl_context *ctx, sgl_frag_batch *b, int n, const sgl_frag_needs *needs)
{
    if (!simple_state(ctx, needs, false)) return false;
    sgl_framebuffer *fb = ctx->draw_fb;
    const sgl_fragment_state *fs = &ctx->fragment;
    const sgl_colorbuf *cb = &fb->color[fb->draw_index];
    const int *ord = sgl_colorbuf_rgba8_order(cb->format);
    const bool depth_test = fs->depth_test && fb->depth;
    const bool depth_write = depth_test && fs->depth_mask;
    const GLenum func = fs->depth_func;
    const int bits = fb->depth_bits;
    const int r = ord[0], g = ord[1], bl = ord[2], a = ord[3];
    const bool aa = b->antialiased;
    for (int i = 0; i < n; i++) {
        int x = b->x[i], y = b->y[i];
        if (depth_test) {
            uint32_t *dp = &fb->depth[(size_t)y * (size_t)fb->width + (size_t)x];
            uint32_t z = sgl_depth_from_float(b->z[i], bits);
            if (!compare(func, z, *dp)) continue;
            if (depth_write) *dp = z;
        }
        uint8_t *p = sgl_colorbuf_pixel(cb, x, y);
        const float *c = b->color[i];
        p[r] = sgl_float_to_unorm8(c[0]);
        p[g] = sgl_float_to_unorm8(c[1]);
        p[bl] = sgl_float_to_unorm8(c[2]);
        p[a] = sgl_float_to_unorm8(aa ? c[3] * b->coverage[i] : c[3]);
    }
    return true;
}

/* The stencil and depth tests of one fragment at one pixel of fb, then
 * its colour written to every draw target (spec 4.1.5-4.1.10). With a
 * multisample buffer fb is one sample's view (fb/sample_store.h). Returns
 * the test that discarded it, or that it was written (the inspector's). */
static sgl_frag_fate write_pixel(sgl_context *ctx, sgl_framebuffer *fb, const sgl_colorbuf *const *targets,
                        const int *more_index, int ntargets, int x, int y, float zf, const float c[4], int face,
                        const sgl_frag_batch *b, int i)
{
    const sgl_fragment_state *fs = &ctx->fragment;
    const bool depth_test = fs->depth_test && fb->depth;
    const bool stencil_test = fs->stencil_test && fb->stencil;
    size_t idx = (size_t)y * (size_t)fb->width + (size_t)x;
    if (stencil_test) {
        uint8_t *sp = &fb->stencil[idx];
        uint8_t s = *sp;
        uint8_t ref = (uint8_t)SGL_CLAMP(fs->stencil_ref[face], 0, 255);
        uint8_t vm = (uint8_t)fs->stencil_value_mask[face];
        uint8_t wm = (uint8_t)fs->stencil_writemask[face];
        if (!compare(fs->stencil_func[face], ref & vm, s & vm)) {
            uint8_t ns = stencil_op(fs->stencil_fail[face], s, ref);
            *sp = (uint8_t)((s & ~wm) | (ns & wm));
            return SGL_FRAG_STENCIL;
        }
        bool zpass = true;
        if (depth_test) {
            uint32_t z = sgl_depth_from_float(zf, fb->depth_bits);
            zpass = compare(fs->depth_func, z, fb->depth[idx]);
        }
        uint8_t ns = stencil_op(zpass ? fs->stencil_zpass[face] : fs->stencil_zfail[face], s, ref);
        *sp = (uint8_t)((s & ~wm) | (ns & wm));
        if (!zpass) return SGL_FRAG_DEPTH;
        if (depth_test && fs->depth_mask) fb->depth[idx] = sgl_depth_from_float(zf, fb->depth_bits);
    } else if (depth_test) {
        uint32_t z = sgl_depth_from_float(zf, fb->depth_bits);
        if (!compare(fs->depth_func, z, fb->depth[idx])) return SGL_FRAG_DEPTH;
        if (fs->depth_mask) fb->depth[idx] = z;
    }
    /* Passed the depth test, or reached it with the test off (spec
     * 4.1.7): one sample for an active occlusion query. */
    if (sgl_query_counting(ctx)) sgl_query_count(ctx);
    if (!(fs->color_mask[0] || fs->color_mask[1] || fs->color_mask[2] || fs->color_mask[3])) return SGL_FRAG_MASKED;
    /* Every draw buffer gets the same colour (GL 2.0 spec 4.2.1, fixed
     * function and gl_FragColor) or a fragment program's gl_FragData for
     * it, each blended with its own destination. */
    for (int k = 0; k < ntargets; k++) {
        const float *src = b->more_color && more_index[k] >= 0 ? b->more_color[more_index[k]][i] : c;
        float ck[4] = {src[0], src[1], src[2], src[3]};
        if (src != c && b->antialiased) ck[3] *= b->coverage[i];
        write_color(ctx, targets[k], x, y, ck);
    }
    return SGL_FRAG_WRITTEN;
}

void sgl_fragment_flush(sgl_context *ctx, sgl_frag_batch *b)
{
    sgl_framebuffer *fb = ctx->draw_fb;
    int n = b->n;
    b->n = 0;
    if (!fb || n == 0) return;
    /* Binned primitives submitted before these fragments come first. */
    sgl_bins_flush(ctx);
    const sgl_fragment_state *fs = &ctx->fragment;
    /* A fragment program's colour replaces texturing, colour sum and fog
     * (GL 2.1 §3.11): the per-fragment operations start from it. */
    const sgl_frag_needs needs = b->shaded ? (sgl_frag_needs){false, false, 0} : sgl_fragment_needs(ctx);
    /* The traced pixel's fragment (SOFTGL_TRACE_PIXEL): checked once per batch. */
    int traced = __builtin_expect(sgl_trace_pixel_active, 0) ? sgl_trace_pixel_index(b, n) : -1;
    if (b->polygon && ctx->raster.polygon_stipple) {
        /* Polygon stipple (spec 3.5.6): keep fragments whose bit at window
         * (x mod 32, y mod 32) is set; the rest are discarded first. */
        const GLubyte *pat = ctx->raster.polygon_stipple_pattern;
        int m = 0;
        for (int i = 0; i < n; i++) {
            int x = b->x[i] & 31, y = b->y[i] & 31;
            if (!((pat[y * 4 + x / 8] >> (7 - x % 8)) & 1)) {
                if (i == traced) sgl_trace_fragment(ctx, b, i, SGL_FRAG_STIPPLE), traced = -1;
                continue;
            }
            if (i == traced) traced = m;
            if (m != i) sgl_frag_batch_move(b, m, i);
            m++;
        }
        n = m;
        if (n == 0) return;
    }
    if (traced < 0 && flush_simple(ctx, b, n, &needs)) return;
    if (needs.tex_units) {
        /* The texture hook shades b->n fragments: hand it the count. */
        b->n = n;
        sgl_texture_shade(ctx, b, needs.tex_units);
        b->n = 0;
    }
    /* Spec 4.1.5: the back set for back-facing polygons, the front set for
     * everything else (b->front_facing is true for points, lines, bitmaps
     * and pixel rectangles); EXT_stencil_two_side's back set while its test
     * is enabled. */
    const int face = b->front_facing ? SGL_STENCIL_FRONT
                                     : fs->stencil_two_side ? SGL_STENCIL_BACK_EXT : SGL_STENCIL_BACK;
    const sgl_colorbuf *targets[SGL_FB_MAX_DRAW_BUFFERS + 1];
    int more_index[SGL_FB_MAX_DRAW_BUFFERS + 1];
    const int ntargets = sgl_fb_draw_targets_indexed(fb, targets, more_index);
    const bool ms = fb->ms != NULL;
    sgl_ms_views views;
    if (ms) sgl_ms_views_init(fb, &views);

    for (int i = 0; i < n; i++) {
        int x = b->x[i], y = b->y[i];
        float *c = b->color[i];
        if (needs.spec) {
            /* Colour sum (spec 3.9): primary + secondary. Clamped after fog
             * rather than before it, as llvmpipe does (the two agree
             * without fog; tests/light measured the difference with it). */
            for (int k = 0; k < 3; k++) c[k] += b->spec[i][k];
        }
        if (needs.fog) sgl_fog_blend(&ctx->fog, b->fog[i], c);
        if (needs.spec)
            for (int k = 0; k < 3; k++) c[k] = sgl_clampf(c[k], 0.0f, 1.0f);
        /* Antialiasing application (spec 3.12), the last step of
         * rasterization: in RGBA mode the coverage multiplies alpha, before
         * any per-fragment test sees it. */
        if (b->antialiased) c[3] *= b->coverage[i];
        /* Multisample fragment operations (spec 4.1.3), before the alpha test. */
        unsigned mask = 0;
        if (ms && !(mask = sgl_ms_fragment_mask(ctx, b, i, c))) {
            if (i == traced) sgl_trace_fragment(ctx, b, i, SGL_FRAG_COVERAGE);
            continue;
        }
        if (fs->alpha_test && !compare_f(fs->alpha_func, sgl_clampf(c[3], 0, 1), sgl_clampf(fs->alpha_ref, 0, 1))) {
            if (i == traced) sgl_trace_fragment(ctx, b, i, SGL_FRAG_ALPHA);
            continue;
        }
        if (!ms) {
            sgl_frag_fate fate = write_pixel(ctx, fb, targets, more_index, ntargets, x, y, b->z[i], c, face, b, i);
            if (i == traced) sgl_trace_fragment(ctx, b, i, fate);
            continue;
        }
        /* Each covered sample is tested and written on its own (spec
         * 3.2.1, 4.1.3), then the pixel's resolve is brought up to date. */
        sgl_frag_fate best = SGL_FRAG_DEPTH;
        for (int s = 0; s < SGL_SAMPLES; s++)
            if (mask & (1u << s)) {
                sgl_frag_fate fate = write_pixel(ctx, &views.view[s], views.targets[s], views.more_index[s],
                                                 views.ntargets, x, y, sgl_ms_sample_z(b, i, s), c, face, b, i);
                best = fate < best ? fate : best;
            }
        if (i == traced) sgl_trace_fragment(ctx, b, i, best);
        for (int k = 0; k < ntargets; k++) sgl_samples_resolve_pixel(fb, targets[k], x, y);
        sgl_samples_resolve_depth_stencil(fb, x, y);
    }
}
