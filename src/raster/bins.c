/* The bins: per-tile command lists of one context, run at flush points
 * (raster/bins.h).
 *
 * A context has two scenes. Commands go into the current one; when it is
 * full (MAX_TRIANGLES and friends) and the pool has worker threads, it is
 * handed to them to run while this thread goes on binning into the other
 * (so geometry and rasterization overlap); a scene is handed over only
 * after the previous one has finished, and a flush point waits for the
 * running scene (helping with its remaining tiles) before it runs the
 * current one. Each tile still sees every command in submission order. */
#include "raster/bins.h"
#include "raster/bin_shade.h"
#include "raster/hsr.h"
#include "raster/workers.h"

#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

/* A scene holds at most this many triangles (about 1.6 MB of records)
 * before it is run: small enough to stay in the last-level cache while the
 * workers run it, large enough that handing it over is rare. */
#define MAX_TRIANGLES 8192
#define MAX_CLEARS 256
#define MAX_TARGETS 64
#define MAX_PROGRAMS 64
/* Below this many pixels of estimated work a scene runs on the calling
 * thread alone: waking the pool costs more than it saves. */
#define PARALLEL_MIN_PIXELS 16384

#define CMD_CLEAR 0x80000000u
#define CMD_SHADED 0x40000000u /* a fragment-program triangle (raster/bin_shade.h) */

typedef struct tile_list {
    uint32_t *cmd;
    uint32_t n, cap;
} tile_list;

typedef struct scene {
    const sgl_framebuffer *fb;  /* the framebuffer the commands draw into */
    int width, height, tiles_x, tiles_y;
    tile_list *tiles;
    int tile_capacity;
    sgl_bin_tri *tris;
    uint32_t ntris, cap_tris;
    sgl_bin_clear clears[MAX_CLEARS];
    uint32_t nclears;
    sgl_bin_target targets[MAX_TARGETS];
    int ntargets;
    sgl_bin_shaded *shaded;
    uint32_t nshaded, cap_shaded;
    float *planes;              /* the shaded triangles' input planes */
    uint32_t nplanes, cap_planes;
    sgl_bin_program *programs[MAX_PROGRAMS];
    int nprograms;
    int64_t work;               /* pixels, estimated from the commands' boxes */
    bool empty;
} scene;

typedef struct run_job {
    const scene *sc;
    atomic_int next;
} run_job;

struct sgl_bins {
    scene s[2];
    int cur;                    /* the scene commands go into */
    bool running;               /* s[cur ^ 1] is being run by the pool */
    run_job job;                /* the running scene's */
};

static void run_tile(const scene *b, int t, int band)
{
    const tile_list *l = &b->tiles[t];
    if (l->n == 0) return;
    int tx = t % b->tiles_x, ty = t / b->tiles_x;
    sgl_rect r = {tx << SGL_TILE_SHIFT, ty << SGL_TILE_SHIFT, 0, 0};
    r.x1 = SGL_MIN(r.x0 + SGL_TILE_SIZE, b->width);
    r.y1 = SGL_MIN(r.y0 + SGL_TILE_SIZE, b->height);
    sgl_tile_shader ts; /* shaded commands' quads, run together (raster/bin_shade.h) */
    bool shading = false;
    for (uint32_t i = 0; i < l->n; i++) {
        uint32_t c = l->cmd[i];
        if (c & CMD_SHADED) {
            if (!shading) sgl_tile_shader_begin(&ts, b->planes, band);
            sgl_tile_shaded(&ts, &b->shaded[c & ~CMD_SHADED], r);
            shading = true;
            continue;
        }
        if (shading) sgl_tile_shader_flush(&ts);
        shading = false;
        if (c & CMD_CLEAR)
            sgl_tile_clear(&b->clears[c & ~CMD_CLEAR], r);
        else
            sgl_tile_triangle(&b->tris[c], r);
    }
    if (shading) sgl_tile_shader_flush(&ts);
}

/* Each participant takes the next tile from a shared counter: a tile is
 * run by exactly one thread, its commands in order. */
static void run_tiles(void *arg, int band, int bands)
{
    (void)bands;
    run_job *j = arg;
    const int n = j->sc->tiles_x * j->sc->tiles_y;
    for (;;) {
        int t = atomic_fetch_add_explicit(&j->next, 1, memory_order_relaxed);
        if (t >= n) break;
        run_tile(j->sc, t, band);
    }
}

static void reset(scene *b)
{
    for (int t = 0; t < b->tiles_x * b->tiles_y; t++) b->tiles[t].n = 0;
    b->ntris = 0;
    b->nclears = 0;
    b->ntargets = 0;
    for (int i = 0; i < b->nprograms; i++) sgl_bin_program_destroy(b->programs[i]);
    b->nprograms = 0;
    b->nshaded = 0;
    b->nplanes = 0;
    b->work = 0;
    b->empty = true;
}

/* Wait for the scene the pool is running, helping with its tiles. */
static void finish_running(sgl_bins *b)
{
    if (!b->running) return;
    run_tiles(&b->job, 0, 1);
    sgl_workers_wait();
    b->running = false;
    reset(&b->s[b->cur ^ 1]);
}

static void run_now(scene *sc)
{
    if (sc->empty) return;
    run_job j = {.sc = sc};
    atomic_init(&j.next, 0);
    if (sc->work >= PARALLEL_MIN_PIXELS && sc->tiles_x * sc->tiles_y > 1)
        sgl_workers_run(run_tiles, &j);
    else
        run_tiles(&j, 0, 1);
    reset(sc);
}

void sgl_bins_flush(sgl_context *ctx)
{
    /* A pending hidden-surface batch is drawn first: it was submitted
     * before whatever flushes (raster/hsr.h). */
    if (ctx->hsr) sgl_hsr_flush(ctx);
    sgl_bins *b = ctx->bins;
    if (!b) return;
    finish_running(b);
    run_now(&b->s[b->cur]);
}

void sgl_bins_flush_current(void)
{
    sgl_context *ctx = sgl_current_context();
    if (ctx) sgl_bins_flush(ctx);
}

void sgl_bins_free(sgl_context *ctx)
{
    sgl_bins *b = ctx->bins;
    if (!b) return;
    finish_running(b);
    for (int k = 0; k < 2; k++) {
        scene *sc = &b->s[k];
        reset(sc); /* the program snapshots */
        for (int t = 0; t < sc->tile_capacity; t++) free(sc->tiles[t].cmd);
        free(sc->tiles);
        free(sc->tris);
        free(sc->shaded);
        free(sc->planes);
    }
    free(b);
    ctx->bins = NULL;
}

/* Set scene sc up for framebuffer fb (it must be empty); false on out of
 * memory. */
static bool scene_for(scene *sc, const sgl_framebuffer *fb)
{
    if (sc->fb == fb && sc->width == fb->width && sc->height == fb->height) return true;
    int tx = (fb->width + SGL_TILE_SIZE - 1) >> SGL_TILE_SHIFT, ty = (fb->height + SGL_TILE_SIZE - 1) >> SGL_TILE_SHIFT;
    if (tx * ty > sc->tile_capacity) {
        tile_list *t = realloc(sc->tiles, (size_t)(tx * ty) * sizeof *t);
        if (!t) return false;
        memset(t + sc->tile_capacity, 0, (size_t)(tx * ty - sc->tile_capacity) * sizeof *t);
        sc->tiles = t;
        sc->tile_capacity = tx * ty;
    }
    sc->fb = fb;
    sc->width = fb->width;
    sc->height = fb->height;
    sc->tiles_x = tx;
    sc->tiles_y = ty;
    reset(sc);
    return true;
}

/* The current scene of ctx's bins, set up for its draw framebuffer; NULL on
 * out of memory. */
static scene *scene_for_draw(sgl_context *ctx)
{
    const sgl_framebuffer *fb = ctx->draw_fb;
    sgl_bins *b = ctx->bins;
    if (!b) {
        b = calloc(1, sizeof *b);
        if (!b) return NULL;
        b->s[0].empty = b->s[1].empty = true;
        ctx->bins = b;
    }
    scene *sc = &b->s[b->cur];
    if (sc->fb == fb && sc->width == fb->width && sc->height == fb->height) return sc;
    sgl_bins_flush(ctx);
    return scene_for(sc, fb) ? sc : NULL;
}

/* The current scene is full: hand it to the pool and go on in the other
 * one, or (no worker threads, little work, or no memory for the other)
 * run it here. Returns the scene to bin into. */
static scene *scene_full(sgl_context *ctx)
{
    sgl_bins *b = ctx->bins;
    scene *sc = &b->s[b->cur];
    finish_running(b);
    scene *next = &b->s[b->cur ^ 1];
    if (sgl_workers_count() < 2 || sc->work < PARALLEL_MIN_PIXELS || !scene_for(next, sc->fb)) {
        run_now(sc);
        return sc;
    }
    b->job.sc = sc;
    atomic_init(&b->job.next, 0);
    sgl_workers_start(run_tiles, &b->job);
    b->running = true;
    b->cur ^= 1;
    return next;
}

static bool tile_push(tile_list *l, uint32_t cmd)
{
    if (l->n == l->cap) {
        uint32_t cap = l->cap ? l->cap * 2 : 64;
        uint32_t *c = realloc(l->cmd, cap * sizeof *c);
        if (!c) return false;
        l->cmd = c;
        l->cap = cap;
    }
    l->cmd[l->n++] = cmd;
    return true;
}

/* Append cmd to every tile the pixel box touches; false on out of memory
 * (the tiles it reached keep it: see unbin_box). `shaded`: the box's
 * pixels count as work for the choice of threads (a clear's do not: it
 * runs at memory speed, faster than the pool wakes up). */
static bool bin_box(scene *b, uint32_t cmd, int x0, int y0, int x1, int y1, bool shaded)
{
    int tx0 = x0 >> SGL_TILE_SHIFT, tx1 = x1 >> SGL_TILE_SHIFT;
    int ty0 = y0 >> SGL_TILE_SHIFT, ty1 = y1 >> SGL_TILE_SHIFT;
    for (int ty = ty0; ty <= ty1; ty++)
        for (int tx = tx0; tx <= tx1; tx++)
            if (!tile_push(&b->tiles[ty * b->tiles_x + tx], cmd)) return false;
    if (shaded) b->work += (int64_t)(x1 - x0 + 1) * (int64_t)(y1 - y0 + 1);
    b->empty = false;
    return true;
}

/* Undo a partly binned command: remove it from the tiles that got it (it
 * is the last command of each). */
static void unbin_box(scene *b, uint32_t cmd, int x0, int y0, int x1, int y1)
{
    for (int ty = y0 >> SGL_TILE_SHIFT; ty <= y1 >> SGL_TILE_SHIFT; ty++)
        for (int tx = x0 >> SGL_TILE_SHIFT; tx <= x1 >> SGL_TILE_SHIFT; tx++) {
            tile_list *l = &b->tiles[ty * b->tiles_x + tx];
            if (l->n && l->cmd[l->n - 1] == cmd) l->n--;
        }
}

bool sgl_bins_target(const sgl_context *ctx, const sgl_frag_needs *needs, sgl_bin_target *t)
{
    const sgl_framebuffer *fb = ctx->draw_fb;
    const sgl_fragment_state *fs = &ctx->fragment;
    const sgl_colorbuf *cb = &fb->color[fb->draw_index];
    const int *ord = sgl_colorbuf_rgba8_order(cb->format);
    if (!ord) return false;
    memset(t, 0, sizeof *t); /* compared with memcmp: padding too */
    if (needs->tex_units) {
        if (!sgl_texture_simple_unit0(ctx, &t->tex)) return false;
        t->textured = true;
    }
    t->color = cb->base;
    t->color_stride = cb->stride;
    for (int k = 0; k < 4; k++) t->shift[k] = 8 * ord[k];
    if (fs->depth_test && fb->depth) {
        t->depth = fb->depth;
        t->depth_width = fb->width;
        t->depth_func = fs->depth_func;
        t->depth_write = fs->depth_mask;
        t->depth_max = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
    }
    if (fs->blend) {
        t->blend = true;
        t->blend_src[0] = fs->blend_src_rgb;
        t->blend_src[1] = fs->blend_src_alpha;
        t->blend_dst[0] = fs->blend_dst_rgb;
        t->blend_dst[1] = fs->blend_dst_alpha;
        t->blend_eq[0] = fs->blend_eq_rgb;
        t->blend_eq[1] = fs->blend_eq_alpha;
        sgl_fragment_blend_constant(fs, t->blend_color);
    }
    return true;
}

/* The scene's copy of *t (the last one is reused while the state stays);
 * *scp may move to the other scene when this one is full. */
static const sgl_bin_target *intern_target(sgl_context *ctx, scene **scp, const sgl_bin_target *t)
{
    scene *b = *scp;
    if (b->ntargets && !memcmp(&b->targets[b->ntargets - 1], t, sizeof *t)) return &b->targets[b->ntargets - 1];
    if (b->ntargets == MAX_TARGETS) *scp = b = scene_full(ctx);
    b->targets[b->ntargets] = *t;
    return &b->targets[b->ntargets++];
}

sgl_bin_tri *sgl_bins_add_triangle(sgl_context *ctx, const sgl_bin_target *target, int x0, int y0, int x1, int y1)
{
    scene *b = scene_for_draw(ctx);
    if (!b) return NULL;
    if (b->ntris == MAX_TRIANGLES) b = scene_full(ctx);
    /* After any hand-over above: the snapshot lives in the triangle's scene. */
    const sgl_bin_target *tg = intern_target(ctx, &b, target);
    if (b->ntris == b->cap_tris) {
        uint32_t cap = b->cap_tris ? b->cap_tris * 2 : 1024;
        sgl_bin_tri *t = realloc(b->tris, cap * sizeof *t);
        if (!t) {
            sgl_bins_flush(ctx);
            return NULL;
        }
        b->tris = t;
        b->cap_tris = cap;
    }
    uint32_t id = b->ntris;
    if (!bin_box(b, id, x0, y0, x1, y1, true)) {
        unbin_box(b, id, x0, y0, x1, y1);
        sgl_bins_flush(ctx);
        return NULL;
    }
    b->ntris++;
    sgl_bin_tri *t = &b->tris[id];
    t->x0 = x0;
    t->y0 = y0;
    t->x1 = x1;
    t->y1 = y1;
    t->target = tg;
    return t;
}

bool sgl_bins_add_clear(sgl_context *ctx, const sgl_bin_clear *clear)
{
    scene *b = scene_for_draw(ctx);
    if (!b) return false;
    if (b->nclears == MAX_CLEARS) b = scene_full(ctx);
    uint32_t id = b->nclears;
    const sgl_rect r = clear->rect;
    if (!bin_box(b, CMD_CLEAR | id, r.x0, r.y0, r.x1 - 1, r.y1 - 1, false)) {
        unbin_box(b, CMD_CLEAR | id, r.x0, r.y0, r.x1 - 1, r.y1 - 1);
        sgl_bins_flush(ctx);
        return false;
    }
    b->clears[id] = *clear;
    b->nclears++;
    return true;
}

/* Grow *p (elements of size `size`, capacity *cap) to hold `need`; false on
 * out of memory. */
static bool reserve(void **p, uint32_t *cap, uint32_t need, size_t size, uint32_t first)
{
    if (need <= *cap) return true;
    uint32_t c = *cap ? *cap : first;
    while (c < need) c *= 2;
    void *n = realloc(*p, (size_t)c * size);
    if (!n) return false;
    *p = n;
    *cap = c;
    return true;
}

sgl_bin_shaded *sgl_bins_add_shaded(sgl_context *ctx, const sgl_bin_target *target, sgl_fs_state *s, int x0,
                                    int y0, int x1, int y1, int nfloats, float **planes)
{
    scene *b = scene_for_draw(ctx);
    if (!b) return NULL;
    /* Room for the record and both snapshots first, so neither interning
     * below moves to the other scene. */
    if (b->nshaded == MAX_TRIANGLES || b->ntargets == MAX_TARGETS || b->nprograms == MAX_PROGRAMS)
        b = scene_full(ctx);
    const sgl_bin_target *tg = intern_target(ctx, &b, target);
    sgl_bin_program *prog = b->nprograms ? b->programs[b->nprograms - 1] : NULL;
    if (!prog || !sgl_bin_program_is_current(prog, ctx)) {
        prog = sgl_bin_program_create(ctx, s);
        if (!prog) {
            sgl_bins_flush(ctx);
            return NULL;
        }
        b->programs[b->nprograms++] = prog;
    }
    if (!reserve((void **)&b->shaded, &b->cap_shaded, b->nshaded + 1, sizeof *b->shaded, 256) ||
        !reserve((void **)&b->planes, &b->cap_planes, b->nplanes + (uint32_t)nfloats, sizeof *b->planes, 4096)) {
        sgl_bins_flush(ctx);
        return NULL;
    }
    const uint32_t id = CMD_SHADED | b->nshaded;
    if (!bin_box(b, id, x0, y0, x1, y1, true)) {
        unbin_box(b, id, x0, y0, x1, y1);
        sgl_bins_flush(ctx);
        return NULL;
    }
    sgl_bin_shaded *t = &b->shaded[b->nshaded++];
    t->x0 = x0;
    t->y0 = y0;
    t->x1 = x1;
    t->y1 = y1;
    t->target = tg;
    t->program = prog;
    t->pool = b->nplanes;
    *planes = b->planes + b->nplanes;
    b->nplanes += (uint32_t)nfloats;
    return t;
}
