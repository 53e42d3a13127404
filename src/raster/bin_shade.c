/* Shaded triangles in the tiles (raster/bin_shade.h): the program
 * snapshot, and the tile kernel that walks a triangle's part of a tile in
 * 8x8 blocks, packs the covered quads 16 to a run (as shade_triangle.c
 * does), runs the program and sends the fragments it kept through the
 * per-fragment operations of the record's target, with fragment/'s
 * arithmetic (spec 4.1.6 depth test, 4.1.8 blending). */
#include "raster/bin_shade.h"
#include "texture/shader_sample.h"

#include <stdlib.h>
#include <string.h>

#define BLOCK 8

bool sgl_bin_shade_supported(const sgl_context *ctx)
{
    const sgl_glsl_program *p = ctx->program.executable;
    return p && p->ir[SGL_GLSL_STAGE_FRAGMENT];
}

sgl_bin_program *sgl_bin_program_create(const sgl_context *ctx, sgl_fs_state *s)
{
    sgl_glsl_program *p = ctx->program.executable;
    sgl_bin_program *bp = calloc(1, sizeof *bp);
    if (!bp) return NULL;
    bp->uniforms = malloc((p->block_words ? p->block_words : 1) * sizeof *bp->uniforms);
    if (!bp->uniforms) {
        free(bp);
        return NULL;
    }
    if (p->block_words) memcpy(bp->uniforms, p->block, p->block_words * sizeof *bp->uniforms);
    bp->uniform_words = p->block_words;
    bp->block_generation = p->block_generation;
    bp->program = sgl_glsl_program_ref(p);
    bp->varyings = *sgl_fs_varyings_of(s);
    const sgl_ir_program *ir = p->ir[SGL_GLSL_STAGE_FRAGMENT];
    /* gl_FragColor when the program writes it, else gl_FragData[0]
     * (fragment_program.c's choice for draw buffer 0) */
    bp->color_slot = SGL_FS_OUT_DATA0;
    for (uint32_t c = 0; c < 4; c++)
        if (SGL_FS_OUT_COLOR + c < ir->noutput_slots && ir->output_reg[SGL_FS_OUT_COLOR + c] != SGL_IR_NOREG)
            bp->color_slot = SGL_FS_OUT_COLOR;
    bp->writes_depth = p->fragment_writes_depth;
    if (p->sampler_count) {
        bp->sampler_object = calloc((size_t)p->sampler_count, sizeof *bp->sampler_object);
        bp->sampler_unit_bias = calloc((size_t)p->sampler_count, sizeof *bp->sampler_unit_bias);
        if (!bp->sampler_object || !bp->sampler_unit_bias) {
            sgl_bin_program_destroy(bp);
            return NULL;
        }
        bp->sampler_count = p->sampler_count;
        /* the bindings now (completeness is computed here, on this thread) */
        const sgl_shader_sampling now = {.ctx = ctx, .program = p, .stage = SGL_GLSL_STAGE_FRAGMENT};
        for (int i = 0; i < p->sampler_count; i++)
            bp->sampler_object[i] = sgl_shader_sampler_object(&now, (uint32_t)i, &bp->sampler_unit_bias[i]);
    }
    return bp;
}

/* The IR's texture callback for a snapshot: the objects resolved when it
 * was taken. */
static void sample_snapshot(void *user, const sgl_ir_tex_request *rq, float *const out[4])
{
    const sgl_bin_program *bp = user;
    const bool known = rq->sampler < (uint32_t)bp->sampler_count;
    sgl_shader_sample_object(known ? bp->sampler_object[rq->sampler] : NULL,
                             known ? bp->sampler_unit_bias[rq->sampler] : 0.0f, rq, out);
}

bool sgl_bin_program_is_current(const sgl_bin_program *bp, const sgl_context *ctx)
{
    const sgl_glsl_program *p = ctx->program.executable;
    if (bp->program != p || bp->block_generation != p->block_generation) return false;
    /* the same objects bound to the samplers' units (glBindTexture does
     * not flush) */
    const sgl_shader_sampling now = {.ctx = ctx, .program = p, .stage = SGL_GLSL_STAGE_FRAGMENT};
    for (int i = 0; i < bp->sampler_count; i++) {
        float bias = 0.0f;
        if (sgl_shader_sampler_object(&now, (uint32_t)i, &bias) != bp->sampler_object[i] ||
            bias != bp->sampler_unit_bias[i])
            return false;
    }
    return true;
}

void sgl_bin_program_destroy(sgl_bin_program *bp)
{
    if (!bp) return;
    for (int i = 0; i < SGL_BIN_MAX_BANDS; i++) sgl_ir_exec_destroy(bp->exec[i]);
    if (bp->program) sgl_glsl_program_unref(bp->program);
    free(bp->sampler_object);
    free(bp->sampler_unit_bias);
    free(bp->uniforms);
    free(bp);
}

/* Band's execution context for bp, made on first use. NULL on out of
 * memory. */
static sgl_ir_exec *band_exec(sgl_bin_program *bp, int band)
{
    if (band < 0 || band >= SGL_BIN_MAX_BANDS) return NULL; /* more participants than workers.c starts */
    sgl_ir_exec *e = bp->exec[band];
    if (e) return e;
    e = sgl_ir_exec_create(bp->program->ir[SGL_GLSL_STAGE_FRAGMENT]);
    if (!e) return NULL;
    sgl_ir_exec_set_uniforms(e, bp->uniforms, bp->uniform_words);
    sgl_ir_exec_set_sampler(e, sample_snapshot, bp);
    bp->exec[band] = e;
    return e;
}

static inline float clamp01(float v) { return sgl_clampf(v, 0.0f, 1.0f); }
/* sgl_float_to_unorm8 of a c already in [0,1] (its clamp is then the
 * identity): the same rounding, without the selects that keep the packing
 * loop from vectorising. */
static inline uint32_t unit_to_unorm8(float c)
{
    float v = c * 255.0f;
    v = (v + 12582912.0f) - 12582912.0f;
    return (uint32_t)(int32_t)v;
}

/* The depth test (func: the target's, a constant where inlined), depth
 * write, blending and store of each fragment of `live`, in lane order. */
static inline __attribute__((always_inline)) void store_fragments(const sgl_bin_target *tg, const sgl_fs_lanes *l,
                                                                   float (*c)[SGL_IR_LANES], uint32_t *px,
                                                                   const uint32_t *zq, uint64_t live, GLenum func)
{
    for (uint64_t m = live; m; m &= m - 1) {
        const int i = __builtin_ctzll(m), x = l->x[i], y = l->y[i];
        if (tg->depth) {
            uint32_t *dp = tg->depth + (size_t)y * (size_t)tg->depth_width + (size_t)x;
            if (!sgl_fragment_compare(func, zq[i], *dp)) continue;
            if (tg->depth_write) *dp = zq[i];
        }
        uint8_t *p = tg->color + (ptrdiff_t)y * tg->color_stride + (ptrdiff_t)x * 4;
        if (tg->blend) {
            uint32_t old;
            memcpy(&old, p, 4);
            float sc[4], d[4];
            for (int k = 0; k < 4; k++) {
                sc[k] = c[k][i];
                d[k] = (float)((old >> tg->shift[k]) & 255u) * (1.0f / 255.0f);
            }
            sgl_fragment_blend_with(tg->blend_src, tg->blend_dst, tg->blend_eq, tg->blend_color, sc, d);
            px[i] = 0;
            for (int k = 0; k < 4; k++) px[i] |= (uint32_t)sgl_float_to_unorm8(sc[k]) << tg->shift[k];
        }
        memcpy(p, &px[i], 4);
    }
}

/* The fragments `live` of lanes lo .. hi-1 (one triangle's) through its
 * target's operations: what fragment/ does for them in the state
 * sgl_fragment_binnable accepts. Colours (clamped, §3.11.6; components
 * never written read 0), depths and, without blending, the packed pixels
 * are computed for every lane of the range in loops that vectorise; the
 * tests and stores per fragment, in lane order. */
static void write_fragments(const sgl_tile_shader *ts, const sgl_bin_target *tg, uint64_t live, int lo, int hi)
{
    const sgl_bin_program *bp = ts->bp;
    const sgl_fs_lanes *l = &ts->lanes;
    _Alignas(32) float c[4][SGL_IR_LANES];
    _Alignas(32) uint32_t px[SGL_IR_LANES], zq[SGL_IR_LANES];
    for (uint32_t k = 0; k < 4; k++) {
        const float *o = sgl_ir_exec_output(ts->e, bp->color_slot + k);
        if (o)
            for (int i = lo; i < hi; i++) c[k][i] = clamp01(o[i]);
        else
            for (int i = lo; i < hi; i++) c[k][i] = 0.0f;
    }
    if (tg->depth) {
        /* sgl_depth_from_float of z in [0,1] */
        const float *d = bp->writes_depth ? sgl_ir_exec_output(ts->e, SGL_FS_OUT_DEPTH) : NULL;
        _Alignas(32) float z[SGL_IR_LANES];
        if (d)
            for (int i = lo; i < hi; i++) z[i] = clamp01(d[i]);
        else
            for (int i = lo; i < hi; i++) z[i] = l->z[i];
        const double zmax = tg->depth_max;
        if (zmax < 2147483647.0)
            for (int i = lo; i < hi; i++) zq[i] = (uint32_t)(int32_t)((double)z[i] * zmax + 0.5);
        else
            for (int i = lo; i < hi; i++) zq[i] = (uint32_t)((double)z[i] * zmax + 0.5);
    }
    const int s0 = tg->shift[0], s1 = tg->shift[1], s2 = tg->shift[2], s3 = tg->shift[3];
    if (!tg->blend)
        for (int i = lo; i < hi; i++)
            px[i] = unit_to_unorm8(c[0][i]) << s0 | unit_to_unorm8(c[1][i]) << s1 | unit_to_unorm8(c[2][i]) << s2 |
                    unit_to_unorm8(c[3][i]) << s3;
    switch (tg->depth ? tg->depth_func : GL_ALWAYS) {
    case GL_LESS: store_fragments(tg, l, c, px, zq, live, GL_LESS); break;
    case GL_LEQUAL: store_fragments(tg, l, c, px, zq, live, GL_LEQUAL); break;
    default: store_fragments(tg, l, c, px, zq, live, tg->depth ? tg->depth_func : GL_ALWAYS); break;
    }
}

/* The lanes of quads [q0, q1) as a mask. */
static inline uint64_t quad_range(int q0, int q1)
{
    const uint64_t hi = q1 == SGL_IR_QUADS ? ~0ull : (1ull << (4 * q1)) - 1;
    return hi & ~((1ull << (4 * q0)) - 1);
}

void sgl_tile_shader_begin(sgl_tile_shader *ts, const float *pool, int band)
{
    ts->bp = NULL;
    ts->e = NULL;
    ts->pool = pool;
    ts->band = band;
    ts->quads = 0;
    ts->lanes.covered = 0;
}

/* The planes of triangle t's inputs. */
static void tri_planes(const sgl_tile_shader *ts, const sgl_bin_shaded *t, sgl_fs_planes *pl)
{
    const int n = ts->bp->varyings.count;
    *pl = t->planes;
    pl->a0 = ts->pool + t->pool;
    pl->dadx = ts->pool + t->pool + n;
    pl->dady = ts->pool + t->pool + 2 * n;
}

void sgl_tile_shader_flush(sgl_tile_shader *ts)
{
    sgl_fs_lanes *l = &ts->lanes;
    if (!l->covered) return;
    sgl_ir_exec *e = ts->e;
    int32_t *facing = (int32_t *)sgl_ir_exec_input(e, SGL_FS_IN_FRONT_FACING);
    /* Each triangle's quads are consecutive: its inputs from its planes. */
    for (int q0 = 0, q1; q0 < ts->quads; q0 = q1) {
        const sgl_bin_shaded *t = ts->quad_tri[q0];
        for (q1 = q0 + 1; q1 < ts->quads && ts->quad_tri[q1] == t; q1++) {}
        sgl_fs_planes pl;
        tri_planes(ts, t, &pl);
        sgl_fs_planes_fill(&pl, &ts->bp->varyings, e, l, 4 * q0, 4 * q1);
        if (facing)
            for (int i = 4 * q0; i < 4 * q1; i++) facing[i] = t->front_facing ? 1 : 0;
    }
    const uint64_t live = sgl_ir_exec_run(e, sgl_fs_quad_mask(l->covered)) & l->covered;
    /* The fragments in lane order: triangle by triangle, as submitted. */
    for (int q0 = 0, q1; live && q0 < ts->quads; q0 = q1) {
        const sgl_bin_shaded *t = ts->quad_tri[q0];
        for (q1 = q0 + 1; q1 < ts->quads && ts->quad_tri[q1] == t; q1++) {}
        const uint64_t m = live & quad_range(q0, q1);
        if (m) write_fragments(ts, t->target, m, 4 * q0, 4 * q1);
    }
    l->covered = 0;
    ts->quads = 0;
}

/* Position of lane `lane` in its 8x8 block (the inverse of sgl_ir_lane). */
static inline int lane_x(int lane) { return ((lane >> 2) & 3) * 2 + (lane & 1); }
static inline int lane_y(int lane) { return (lane >> 4) * 2 + ((lane >> 1) & 1); }

static void add_block(sgl_tile_shader *ts, const sgl_bin_shaded *t, int bx, int by, uint64_t covered)
{
    sgl_fs_lanes *l = &ts->lanes;
    if (covered == ~0ull && ts->quads == 0) {
        /* a whole block into an empty run: its lanes as they are */
        for (int i = 0; i < SGL_IR_LANES; i++) {
            l->x[i] = bx + lane_x(i);
            l->y[i] = by + lane_y(i);
        }
        for (int q = 0; q < SGL_IR_QUADS; q++) ts->quad_tri[q] = t;
        l->covered = ~0ull;
        ts->quads = SGL_IR_QUADS;
        sgl_tile_shader_flush(ts);
        return;
    }
    for (int q = 0; q < SGL_IR_QUADS; q++) {
        const uint64_t quad = (covered >> (4 * q)) & 0xF;
        if (!quad) continue;
        for (int k = 0; k < 4; k++) {
            const int src = 4 * q + k, dst = 4 * ts->quads + k;
            l->x[dst] = bx + lane_x(src);
            l->y[dst] = by + lane_y(src);
        }
        l->covered |= quad << (4 * ts->quads);
        ts->quad_tri[ts->quads] = t;
        if (++ts->quads == SGL_IR_QUADS) sgl_tile_shader_flush(ts);
    }
}

/* The covered pixels of block (bx, by) inside [x0,x1] x [y0,y1]: bit
 * sgl_ir_lane of each pixel whose edge functions are all >= 0 (the fill
 * convention of raster/triangle.c). */
static uint64_t block_coverage(const sgl_bin_shaded *t, int bx, int by, int x0, int y0, int x1, int y1)
{
    const int c0 = SGL_MAX(bx, x0), c1 = SGL_MIN(bx + BLOCK - 1, x1);
    const int r0 = SGL_MAX(by, y0), r1 = SGL_MIN(by + BLOCK - 1, y1);
    /* Whole block inside all three edges (linear: its corners bound them). */
    bool full = true;
    for (int i = 0; i < 3 && full; i++) {
        const int64_t a = t->a[i], b = t->b[i];
        const int64_t e = t->c[i] + a * c0 + b * r0;
        const int64_t lo = e + SGL_MIN(a * (c1 - c0), 0) + SGL_MIN(b * (r1 - r0), 0);
        full = lo >= 0;
    }
    if (full && c0 == bx && r0 == by && c1 == bx + BLOCK - 1 && r1 == by + BLOCK - 1) return ~0ull;
    uint64_t m = 0;
    for (int y = r0; y <= r1; y++) {
        int64_t e0 = t->c[0] + t->a[0] * c0 + t->b[0] * y;
        int64_t e1 = t->c[1] + t->a[1] * c0 + t->b[1] * y;
        int64_t e2 = t->c[2] + t->a[2] * c0 + t->b[2] * y;
        for (int x = c0; x <= c1; x++) {
            if (full || (e0 | e1 | e2) >= 0) m |= 1ull << sgl_ir_lane(x - bx, y - by);
            e0 += t->a[0];
            e1 += t->a[1];
            e2 += t->a[2];
        }
    }
    return m;
}

void sgl_tile_shaded(sgl_tile_shader *ts, const sgl_bin_shaded *t, sgl_rect tile)
{
    const int x0 = SGL_MAX(t->x0, tile.x0), x1 = SGL_MIN(t->x1, tile.x1 - 1);
    const int y0 = SGL_MAX(t->y0, tile.y0), y1 = SGL_MIN(t->y1, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    if (ts->bp != t->program) {
        /* another program or uniforms: the quads so far run first */
        sgl_tile_shader_flush(ts);
        ts->bp = t->program;
        ts->e = band_exec(t->program, ts->band);
    }
    if (!ts->e) return; /* out of memory in this thread: the triangle's part of the tile is lost */
    for (int by = y0 & ~(BLOCK - 1); by <= y1; by += BLOCK)
        for (int bx = x0 & ~(BLOCK - 1); bx <= x1; bx += BLOCK) {
            const uint64_t covered = block_coverage(t, bx, by, x0, y0, x1, y1);
            if (covered) add_block(ts, t, bx, by, covered);
        }
}
