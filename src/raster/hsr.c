/* Selectable hidden-surface removal in the pipeline: batches of
 * depth-tested triangles drawn by the course's depth sort or scan-line
 * engine instead of the depth buffer test (raster/hsr.h says what and
 * when; docs/HIDDEN_SURFACE.md). */
#include "raster/hsr.h"

#include "common/env.h"
#include "course/hsr.h"
#include "texture/texture_state.h"

#include <softgl/softgl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The state fragment/ (and the rasterizer's attribute gathering) reads for
 * a triangle; a batch has one. Everything before the rasterizer (lighting,
 * shading model, culling, offset) is already in the stored vertices. */
typedef struct snapshot {
    sgl_fragment_state fragment;
    bool polygon_stipple;
    GLubyte polygon_stipple_pattern[128];
    sgl_fog_state fog;
    bool lighting_enabled;
    GLenum color_control;
    bool texture_enabled[SGL_MAX_TEXTURE_UNITS][5];
    sgl_tex_unit unit[SGL_MAX_TEX_UNITS];
    const sgl_framebuffer *fb;
    const struct sgl_query *query;
} snapshot;

typedef struct stored_tri {
    int v;           /* first of its vertices in verts: 0..2, and 3 the flat-shading one when `flat` */
    bool flat;
    int color_index;
    bool front_facing;
    float z_offset;
    sgl_rect bounds;
} stored_tri;

typedef struct span {
    int y, x0, x1;
} span;

typedef struct sgl_hsr {
    bool drawing; /* a batch is being drawn: triangles go to the rasterizer */
    bool debug;   /* SOFTGL_DEBUG: one line per frame */

    bool have_batch;
    snapshot snap;
    stored_tri *tris;
    int ntris, tris_cap;
    sgl_vertex *verts;
    int nverts, verts_cap;

    /* The depth buffer holds one value everywhere (a full glClear). */
    bool depth_known;
    uint32_t depth_value;
    const sgl_framebuffer *depth_fb;

    /* The filter of the triangle being drawn (sgl_hsr_filter). */
    GLenum zfunc;        /* the batch's depth function, against depth_value */
    int depth_bits;
    const sgl_hsr_cuts *cuts; /* depth sort: the piece's part of the face */
    const span *sp, *sp_end;  /* scan-line: the face's spans, in row order */

    sgl_hsr_counts frame, last;
} sgl_hsr;

_Static_assert(SGL_HSR_ZBUFFER == GL_ZBUFFER_SOFTGL, "raster/hsr.h spells GL_ZBUFFER_SOFTGL");

static const char *const method_words[] = {"zbuffer", "depth_sort", "scanline"};
static const GLenum method_enums[] = {GL_ZBUFFER_SOFTGL, GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL};

GLenum sgl_hsr_default_method(void)
{
    static int method = -1; /* read once: every context starts with the same */
    if (method < 0) method = sgl_env_choice("SOFTGL_HSR", 0, method_words, 3);
    return method_enums[method];
}

static const char *method_name(GLenum m)
{
    for (int i = 0; i < 3; i++)
        if (method_enums[i] == m) return method_words[i];
    return "?";
}

const char *sgl_hsr_reason_name(int reason)
{
    static const char *const names[SGL_HSR_FALLBACK_COUNT] = {
        "depth buffer not cleared", "depth func", "depth writes off", "blending",
        "stencil",                  "occlusion query", "no depth buffer", "out of memory",
        "unresolved cycle"};
    return reason >= 0 && reason < SGL_HSR_FALLBACK_COUNT ? names[reason] : "?";
}

static sgl_hsr *get(sgl_context *ctx)
{
    if (!ctx->hsr) {
        ctx->hsr = calloc(1, sizeof *ctx->hsr);
        if (ctx->hsr) ctx->hsr->debug = sgl_env_bool("SOFTGL_DEBUG", false);
    }
    return ctx->hsr;
}

static void take_snapshot(const sgl_context *ctx, snapshot *s)
{
    memset(s, 0, sizeof *s);
    s->fragment = ctx->fragment;
    s->polygon_stipple = ctx->raster.polygon_stipple;
    memcpy(s->polygon_stipple_pattern, ctx->raster.polygon_stipple_pattern, sizeof s->polygon_stipple_pattern);
    s->fog = ctx->fog;
    s->lighting_enabled = ctx->lighting.enabled;
    s->color_control = ctx->lighting.color_control;
    memcpy(s->texture_enabled, ctx->texture_enabled, sizeof s->texture_enabled);
    memcpy(s->unit, ctx->tex->unit, sizeof s->unit);
    s->fb = ctx->draw_fb;
    s->query = ctx->query.active;
}

static void put_snapshot(sgl_context *ctx, const snapshot *s)
{
    ctx->fragment = s->fragment;
    ctx->raster.polygon_stipple = s->polygon_stipple;
    memcpy(ctx->raster.polygon_stipple_pattern, s->polygon_stipple_pattern, sizeof s->polygon_stipple_pattern);
    ctx->fog = s->fog;
    ctx->lighting.enabled = s->lighting_enabled;
    ctx->lighting.color_control = s->color_control;
    memcpy(ctx->texture_enabled, s->texture_enabled, sizeof s->texture_enabled);
    memcpy(ctx->tex->unit, s->unit, sizeof s->unit);
}

static bool grow(void **p, int *cap, int need, size_t elem)
{
    if (need <= *cap) return true;
    int c = *cap ? *cap : 256;
    while (c < need) c *= 2;
    void *g = realloc(*p, (size_t)c * elem);
    if (!g) return false;
    *p = g;
    *cap = c;
    return true;
}

bool sgl_hsr_collect(sgl_context *ctx, const sgl_raster_prim *p)
{
    sgl_hsr *h = get(ctx);
    if (!h || h->drawing) return false;
    if (!ctx->fragment.depth_test) {
        /* Not depth-tested: drawn now, in order, after the batch. */
        sgl_hsr_flush(ctx);
        return false;
    }
    snapshot cur;
    take_snapshot(ctx, &cur);
    if (h->have_batch && memcmp(&cur, &h->snap, sizeof cur) != 0) sgl_hsr_flush(ctx);
    int nv = p->flat ? 4 : 3;
    if (!grow((void **)&h->tris, &h->tris_cap, h->ntris + 1, sizeof *h->tris) ||
        !grow((void **)&h->verts, &h->verts_cap, h->nverts + nv, sizeof *h->verts)) {
        sgl_hsr_flush(ctx); /* what fits is drawn; this one at once */
        return false;
    }
    if (!h->have_batch) {
        h->snap = cur;
        h->have_batch = true;
    }
    stored_tri *t = &h->tris[h->ntris++];
    t->v = h->nverts;
    t->flat = p->flat != NULL;
    t->color_index = p->color_index;
    t->front_facing = p->front_facing;
    t->z_offset = p->z_offset;
    t->bounds = p->bounds;
    for (int i = 0; i < 3; i++) h->verts[h->nverts++] = *p->v[i];
    if (p->flat) h->verts[h->nverts++] = *p->flat;
    return true;
}

bool sgl_hsr_replaying(const sgl_context *ctx) { return ctx->hsr && ctx->hsr->drawing; }

void sgl_hsr_depth_cleared(sgl_context *ctx, uint32_t value)
{
    sgl_hsr *h = get(ctx);
    if (!h) return;
    h->depth_known = true;
    h->depth_value = value;
    h->depth_fb = ctx->draw_fb;
}

/* ---- drawing a batch ---- */

static void draw_tri(sgl_context *ctx, const sgl_hsr *h, int i)
{
    const stored_tri *t = &h->tris[i];
    const sgl_vertex *v = &h->verts[t->v];
    sgl_raster_prim p = {{&v[0], &v[1], &v[2]}, t->flat ? &v[3] : NULL, t->color_index, t->front_facing,
                         t->z_offset, t->bounds};
    sgl_raster_triangle(ctx, &p);
}

/* Why the batch cannot be ordered (-1: it can). */
static int fallback_reason(const sgl_context *ctx, const sgl_hsr *h)
{
    const sgl_fragment_state *fs = &h->snap.fragment;
    const sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb || !fb->depth) return SGL_HSR_FALLBACK_NO_DEPTH;
    if (fs->depth_func != GL_LESS && fs->depth_func != GL_LEQUAL) return SGL_HSR_FALLBACK_DEPTH_FUNC;
    if (!fs->depth_mask) return SGL_HSR_FALLBACK_DEPTH_WRITES;
    if (fs->blend) return SGL_HSR_FALLBACK_BLEND;
    if (fs->stencil_test && fb->stencil) return SGL_HSR_FALLBACK_STENCIL;
    if (h->snap.query) return SGL_HSR_FALLBACK_QUERY;
    if (!h->depth_known || h->depth_fb != fb) return SGL_HSR_FALLBACK_DEPTH_UNKNOWN;
    return -1;
}

/* The engines' faces: window x, y on the rasterizer's snapped grid (so the
 * engines see the very triangle the rasterizer covers; pixel centres at
 * i + 0.5 in both), z = -window depth (the course's z grows towards the
 * viewer). Polygon offset is part of the depth, as the fragments have it. */
static int build_faces(const sgl_hsr *h, softgl_vec3 **pts, softgl_polygon3 **polys)
{
    *pts = malloc((size_t)(h->ntris > 0 ? h->ntris : 1) * 3 * sizeof **pts);
    *polys = malloc((size_t)(h->ntris > 0 ? h->ntris : 1) * sizeof **polys);
    if (!*pts || !*polys) return -1;
    for (int i = 0; i < h->ntris; i++) {
        const stored_tri *t = &h->tris[i];
        for (int k = 0; k < 3; k++) {
            const sgl_vertex *v = &h->verts[t->v + k];
            softgl_vec3 *q = &(*pts)[3 * i + k];
            q->x = (double)(sgl_raster_snap(v->win[0]) + SGL_SUBPIXEL_ONE / 2) / SGL_SUBPIXEL_ONE;
            q->y = (double)(sgl_raster_snap(v->win[1]) + SGL_SUBPIXEL_ONE / 2) / SGL_SUBPIXEL_ONE;
            q->z = -((double)v->win[2] + (double)t->z_offset);
        }
        (*polys)[i] = (softgl_polygon3){&(*pts)[3 * i], 3, {0, 0, 0, 0}};
    }
    return 0;
}

typedef struct painter {
    sgl_context *ctx;
    sgl_hsr *h;
} painter;

static int paint_nothing(void *user, int face, const sgl_hsr_cuts *cuts)
{
    (void)user, (void)face, (void)cuts;
    return 0;
}

static int paint_piece(void *user, int face, const sgl_hsr_cuts *cuts)
{
    painter *p = user;
    p->h->cuts = cuts;
    draw_tri(p->ctx, p->h, face);
    p->h->cuts = NULL;
    return 0;
}

typedef struct span_list {
    span *s;
    int *face;
    long n, cap;
    bool failed;
} span_list;

static void add_span(void *user, int y, int x0, int x1, int faces_in, int face)
{
    (void)faces_in;
    span_list *l = user;
    if (l->failed) return;
    if (l->n == l->cap) {
        long cap = l->cap ? 2 * l->cap : 1024;
        span *s = realloc(l->s, (size_t)cap * sizeof *s);
        if (s) l->s = s;
        int *f = s ? realloc(l->face, (size_t)cap * sizeof *f) : NULL;
        if (f) l->face = f;
        if (!s || !f) {
            l->failed = true;
            return;
        }
        l->cap = cap;
    }
    l->s[l->n] = (span){y, x0, x1};
    l->face[l->n++] = face;
}

/* The scan-line engine finds the visible face of every span; each face is
 * then drawn once, keeping its fragments on its own spans. */
static int draw_scanline(sgl_context *ctx, sgl_hsr *h, const softgl_polygon3 *polys, sgl_hsr_counts *c)
{
    const sgl_framebuffer *fb = ctx->draw_fb;
    span_list l = {NULL, NULL, 0, 0, false};
    int rc = sgl_hsr_scanline_run(polys, h->ntris, fb->width, fb->height, add_span, &l);
    /* spans of each face together, in the engine's (row) order: a counting sort */
    long *start = calloc((size_t)h->ntris + 1, sizeof *start);
    span *by_face = malloc((size_t)(l.n > 0 ? l.n : 1) * sizeof *by_face);
    if (rc < 0 || l.failed || !start || !by_face) {
        rc = -1;
        goto out;
    }
    for (long i = 0; i < l.n; i++) start[l.face[i] + 1]++;
    for (int f = 0; f < h->ntris; f++) start[f + 1] += start[f];
    {
        long *next = l.n ? malloc((size_t)h->ntris * sizeof *next) : NULL;
        if (l.n && !next) {
            rc = -1;
            goto out;
        }
        if (next) memcpy(next, start, (size_t)h->ntris * sizeof *next);
        for (long i = 0; i < l.n; i++) by_face[next[l.face[i]]++] = l.s[i];
        free(next);
    }
    size_t bytes = (size_t)l.cap * (sizeof(span) + sizeof(int)) + (size_t)l.n * sizeof(span) +
                   ((size_t)h->ntris + 1) * sizeof(long);
    if (bytes > c->peak_bytes) c->peak_bytes = bytes;
    c->spans = l.n;
    for (int f = 0; f < h->ntris; f++) {
        if (start[f] == start[f + 1]) continue; /* seen nowhere */
        h->sp = by_face + start[f];
        h->sp_end = by_face + start[f + 1];
        draw_tri(ctx, h, f);
    }
    h->sp = h->sp_end = NULL;
out:
    free(start);
    free(by_face);
    free(l.s);
    free(l.face);
    return rc;
}

static void draw_batch(sgl_context *ctx, sgl_hsr *h)
{
    sgl_hsr_counts c;
    memset(&c, 0, sizeof c);
    c.batches = 1;
    c.polygons = h->ntris;
    c.peak_bytes = (size_t)h->tris_cap * sizeof *h->tris + (size_t)h->verts_cap * sizeof *h->verts;

    snapshot saved;
    take_snapshot(ctx, &saved);
    put_snapshot(ctx, &h->snap);
    int reason = fallback_reason(ctx, h);
    bool drawn = false;
    if (reason < 0) {
        softgl_vec3 *pts = NULL;
        softgl_polygon3 *polys = NULL;
        if (build_faces(h, &pts, &polys) == 0) {
            size_t bytes = (size_t)h->ntris * (3 * sizeof *pts + sizeof *polys);
            c.peak_bytes += bytes;
            h->zfunc = h->snap.fragment.depth_func;
            h->depth_bits = ctx->draw_fb->depth_bits;
            /* The order (depth sort) or the spans (scan-line) decide what is
             * seen; the depth buffer is only written (spec 4.1.6 with
             * GL_ALWAYS), so that later batches and reads see the depths. */
            ctx->fragment.depth_func = GL_ALWAYS;
            ctx->hsr_filtering = true;
            int rc = 0;
            if (ctx->hsr_method == GL_DEPTH_SORT_SOFTGL) {
                painter p = {ctx, h};
                softgl_depth_sort_stats st;
                /* The order is found first, painting nothing: on dense
                 * interpenetrating input the course's loop can meet a cycle
                 * that none of the two faces at hand can cut and paints a
                 * piece unordered (st.unresolved). Such a batch is the
                 * z-buffer's, counted; otherwise the same (deterministic)
                 * run paints. */
                rc = sgl_hsr_depth_sort_run(polys, h->ntris, paint_nothing, NULL, &st);
                if (rc == 0 && st.unresolved > 0) {
                    c.unresolved = st.unresolved;
                    reason = SGL_HSR_FALLBACK_CYCLE;
                    ctx->hsr_filtering = false;
                    ctx->fragment.depth_func = h->snap.fragment.depth_func;
                    free(pts);
                    free(polys);
                    goto fallback;
                }
                if (rc == 0) rc = sgl_hsr_depth_sort_run(polys, h->ntris, paint_piece, &p, &st);
                c.splits = st.splits;
                c.swaps = st.swaps;
                c.unresolved = st.unresolved;
                /* the pieces' vertices and cutting planes, at most */
                c.peak_bytes += (size_t)st.drawn * (6 * sizeof(softgl_vec3) + 8 * sizeof(double) + 64);
            } else {
                rc = draw_scanline(ctx, h, polys, &c);
            }
            ctx->hsr_filtering = false;
            ctx->fragment.depth_func = h->snap.fragment.depth_func;
            /* an engine that ran out of memory may have drawn part of the
             * batch: it is counted, and not drawn a second time */
            if (rc < 0) {
                c.fallbacks++;
                c.reason[SGL_HSR_FALLBACK_MEMORY]++;
            }
            drawn = true;
        } else {
            reason = SGL_HSR_FALLBACK_MEMORY;
        }
        free(pts);
        free(polys);
    }
fallback:
    if (!drawn) {
        /* As the spec draws it: submission order through the depth test. */
        c.fallbacks++;
        c.reason[reason]++;
        for (int i = 0; i < h->ntris; i++) draw_tri(ctx, h, i);
    }
    put_snapshot(ctx, &saved);

    h->last = c;
    h->frame.polygons += c.polygons;
    h->frame.splits += c.splits;
    h->frame.swaps += c.swaps;
    h->frame.unresolved += c.unresolved;
    h->frame.spans += c.spans;
    h->frame.fallbacks += c.fallbacks;
    h->frame.batches += c.batches;
    for (int r = 0; r < SGL_HSR_FALLBACK_COUNT; r++) h->frame.reason[r] += c.reason[r];
    if (c.peak_bytes > h->frame.peak_bytes) h->frame.peak_bytes = c.peak_bytes;
}

void sgl_hsr_flush(sgl_context *ctx)
{
    sgl_hsr *h = ctx->hsr;
    if (!h || h->drawing) return;
    if (h->have_batch && h->ntris > 0) {
        h->drawing = true;
        /* The batch is drawn through the context's fragment scratch; a
         * caller may be holding fragments in it (sgl_fragment_flush flushes
         * the bins, and so this, with its fragments counted out of b->n). */
        sgl_frag_batch *held = malloc(sizeof *held);
        if (held) memcpy(held, &ctx->frag_batch, sizeof *held);
        draw_batch(ctx, h);
        if (held) {
            memcpy(&ctx->frag_batch, held, sizeof *held);
            free(held);
        }
        h->drawing = false;
    }
    h->have_batch = false;
    h->ntris = h->nverts = 0;
    /* Whatever made the caller flush may write depths (lines, points, pixel
     * rectangles, triangles not collected); a later batch takes nothing
     * for granted until the next full clear. */
    h->depth_known = false;
}

void sgl_hsr_filter(sgl_context *ctx, sgl_frag_batch *b)
{
    sgl_hsr *h = ctx->hsr;
    int m = 0;
    for (int i = 0; i < b->n; i++) {
        /* the depth test against what the buffer was cleared to */
        uint32_t z = sgl_depth_from_float(b->z[i], h->depth_bits);
        if (h->zfunc == GL_LESS ? !(z < h->depth_value) : !(z <= h->depth_value)) continue;
        int x = b->x[i], y = b->y[i];
        if (h->cuts) {
            if (!sgl_hsr_cuts_keep(h->cuts, x + 0.5, y + 0.5, -(double)b->z[i])) continue;
        } else {
            /* fragments come row by row, left to right, like the spans */
            while (h->sp < h->sp_end && (h->sp->y < y || (h->sp->y == y && h->sp->x1 <= x))) h->sp++;
            if (!(h->sp < h->sp_end && h->sp->y == y && h->sp->x0 <= x)) continue;
        }
        if (m != i) sgl_frag_batch_move(b, m, i);
        m++;
    }
    b->n = m;
}

void sgl_hsr_frame_end(sgl_context *ctx)
{
    sgl_hsr *h = ctx->hsr;
    if (!h) return;
    const sgl_hsr_counts *c = &h->frame;
    /* A frame end with nothing drawn since the last (glFinish right after
     * a swap, a swap that flushes twice) is not a frame of its own. */
    if (h->debug && c->batches > 0) {
        char why[256] = "";
        size_t n = 0;
        for (int r = 0; r < SGL_HSR_FALLBACK_COUNT && n < sizeof why; r++) {
            if (!c->reason[r]) continue;
            n += (size_t)snprintf(why + n, sizeof why - n, "%s%ld %s", n ? ", " : " (", c->reason[r],
                                  sgl_hsr_reason_name(r));
        }
        if (n && n < sizeof why) snprintf(why + n, sizeof why - n, ")");
        /* one fprintf: the line is not interleaved with another thread's */
        fprintf(stderr, "softgl: hsr %s: %ld polygons, %ld splits, %ld fallbacks%s\n", method_name(ctx->hsr_method),
                c->polygons, c->splits, c->fallbacks, why);
    }
    memset(&h->frame, 0, sizeof h->frame);
}

sgl_hsr_counts sgl_hsr_last_batch(const sgl_context *ctx)
{
    sgl_hsr_counts c;
    memset(&c, 0, sizeof c);
    return ctx->hsr ? ctx->hsr->last : c;
}

sgl_hsr_counts sgl_hsr_frame_counts(const sgl_context *ctx)
{
    sgl_hsr_counts c;
    memset(&c, 0, sizeof c);
    return ctx->hsr ? ctx->hsr->frame : c;
}

void sgl_hsr_free(sgl_context *ctx)
{
    sgl_hsr *h = ctx->hsr;
    if (!h) return;
    free(h->tris);
    free(h->verts);
    free(h);
    ctx->hsr = NULL;
}
