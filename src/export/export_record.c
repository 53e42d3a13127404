/* SOFTGL_EXPORT's recorder: the frame's primitives as the rasterizer gets
 * them, put in painting order at the frame's end (export/export.h).
 *
 * Order. Primitives are kept in submission order. A run of consecutive
 * depth-tested primitives (ended by one drawn without the depth test or by
 * a depth clear) is a group: its triangles are ordered farthest first by
 * the course's Newell-Newell-Sancha depth sort (course/hsr.h, the engine
 * SOFTGL_HSR=depth_sort uses), pieces of faces it cut included, each piece
 * a polygon of its own; a line or point of the group is painted just before
 * the first piece, in that order, that overlaps it on the page and lies
 * wholly nearer. Primitives without the depth test are painted in
 * submission order over what came before, as the spec draws them. */
#include "export/export.h"

#include "common/env.h"
#include "course/hsr.h"
#include "raster/hsr.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct item {
    int kind;
    bool depth_tested;
    bool smooth;    /* point: round */
    float width;
    GLushort stipple;
    int stipple_factor;
    int nv;
    sgl_export_vertex v[3];
    sgl_export_image *image; /* SGL_EXPORT_IMAGE: owned */
} item;

typedef struct image_pixel {
    int x, y;
    unsigned char rgba[4];
} image_pixel;

typedef struct sgl_export {
    char *path;      /* SOFTGL_EXPORT, %d for the frame number */
    double tolerance;
    bool debug;
    bool dirty;      /* drawn or cleared since the last page */
    int page[4];     /* x0, y0, x1, y1: the viewports primitives were drawn in since the last page */
    bool have_page;
    bool cleared;
    float clear[4];
    item *items;
    int nitems, items_cap;
    /* the pixel rectangle being drawn */
    image_pixel *pixels;
    int npixels, pixels_cap;
    bool in_image;
    /* the page being built */
    sgl_export_op *ops;
    int nops, ops_cap;
    sgl_export_vertex *verts;
    int nverts, verts_cap;
    bool failed;     /* out of memory while building: the page is not written */
} sgl_export;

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

static void forget_items(sgl_export *e)
{
    for (int i = 0; i < e->nitems; i++) {
        if (!e->items[i].image) continue;
        free(e->items[i].image->rgba);
        free(e->items[i].image);
    }
    e->nitems = 0;
}

sgl_export *sgl_export_create(void)
{
    /* A file name, not a value to parse: read as given (common/env.h
     * parses the variables that have a syntax). */
    const char *path = getenv("SOFTGL_EXPORT");
    if (!path || !*path) return NULL;
    sgl_export *e = calloc(1, sizeof *e);
    if (!e) return NULL;
    e->path = strdup(path);
    if (!e->path) {
        free(e);
        return NULL;
    }
    /* in 1/255 steps of a colour channel */
    e->tolerance = sgl_env_double("SOFTGL_EXPORT_TOLERANCE", 4.0, 0.5, 64.0) / 255.0;
    e->debug = sgl_env_bool("SOFTGL_DEBUG", false);
    return e;
}

void sgl_export_free(sgl_export *e)
{
    if (!e) return;
    forget_items(e);
    free(e->path);
    free(e->items);
    free(e->pixels);
    free(e->ops);
    free(e->verts);
    free(e);
}

static float clamp01(float c) { return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f; }

static sgl_export_vertex page_vertex(const sgl_context *ctx, const sgl_vertex *v, const float *colour, float z_offset)
{
    sgl_export_vertex o;
    o.x = v->win[0];
    o.y = v->win[1];
    o.z = (double)v->win[2] + z_offset;
    o.q = v->win[3] > 0.0f && isfinite(v->win[3]) ? v->win[3] : 1.0;
    for (int c = 0; c < 4; c++) o.rgba[c] = clamp01(colour[c]);
    if (!ctx->fragment.blend) o.rgba[3] = 1.0f;
    return o;
}

/* The page is the viewport; a frame drawn in several (panels) gets the box
 * around them all. */
static void page_add_viewport(sgl_export *e, const int *vp)
{
    int b[4] = {vp[0], vp[1], vp[0] + vp[2], vp[1] + vp[3]};
    if (b[2] <= b[0] || b[3] <= b[1]) return;
    if (!e->have_page) {
        memcpy(e->page, b, sizeof b);
        e->have_page = true;
        return;
    }
    e->page[0] = b[0] < e->page[0] ? b[0] : e->page[0];
    e->page[1] = b[1] < e->page[1] ? b[1] : e->page[1];
    e->page[2] = b[2] > e->page[2] ? b[2] : e->page[2];
    e->page[3] = b[3] > e->page[3] ? b[3] : e->page[3];
}

static item *new_item(sgl_context *ctx, int kind)
{
    sgl_export *e = ctx->export_rec;
    if (kind >= 0) page_add_viewport(e, ctx->transform.viewport);
    if (!grow((void **)&e->items, &e->items_cap, e->nitems + 1, sizeof *e->items)) {
        e->failed = true;
        return NULL;
    }
    item *it = &e->items[e->nitems++];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    it->depth_tested = ctx->fragment.depth_test && ctx->draw_fb && ctx->draw_fb->depth;
    it->stipple = 0xffff;
    it->stipple_factor = 1;
    e->dirty = true;
    return it;
}

void sgl_export_triangle(sgl_context *ctx, const sgl_raster_prim *p)
{
    if (sgl_hsr_replaying(ctx)) return; /* a SOFTGL_HSR batch drawn: recorded when it was submitted */
    item *it = new_item(ctx, SGL_EXPORT_POLYGON);
    if (!it) return;
    it->nv = 3;
    for (int i = 0; i < 3; i++) {
        const sgl_vertex *cv = p->flat ? p->flat : p->v[i];
        it->v[i] = page_vertex(ctx, p->v[i], cv->color[p->color_index], p->z_offset);
    }
}

void sgl_export_line(sgl_context *ctx, const sgl_raster_prim *p)
{
    item *it = new_item(ctx, SGL_EXPORT_LINE);
    if (!it) return;
    it->nv = 2;
    for (int i = 0; i < 2; i++)
        it->v[i] = page_vertex(ctx, p->v[i], (p->flat ? p->flat : p->v[i])->color[0], p->z_offset);
    it->width = ctx->raster.line_width >= 1.0f ? ctx->raster.line_width : 1.0f;
    if (ctx->raster.line_stipple) {
        it->stipple = ctx->raster.line_stipple_pattern;
        it->stipple_factor = ctx->raster.line_stipple_factor;
    }
}

void sgl_export_point(sgl_context *ctx, const sgl_raster_prim *p)
{
    item *it = new_item(ctx, SGL_EXPORT_POINT);
    if (!it) return;
    const sgl_vertex *v = p->v[0];
    it->nv = 1;
    it->v[0] = page_vertex(ctx, v, v->color[0], p->z_offset);
    float size = v->point_size;
    if (size < ctx->raster.point_size_min) size = ctx->raster.point_size_min;
    if (size > ctx->raster.point_size_max) size = ctx->raster.point_size_max;
    it->width = size >= 1.0f ? size : 1.0f;
    it->smooth = ctx->raster.point_smooth;
}

void sgl_export_image_begin(sgl_context *ctx)
{
    sgl_export *e = ctx->export_rec;
    e->in_image = true;
    e->npixels = 0;
}

void sgl_export_image_pixel(sgl_context *ctx, int x, int y, const float rgba[4])
{
    sgl_export *e = ctx->export_rec;
    if (!e->in_image) return;
    if (!grow((void **)&e->pixels, &e->pixels_cap, e->npixels + 1, sizeof *e->pixels)) {
        e->failed = true;
        return;
    }
    image_pixel *p = &e->pixels[e->npixels++];
    p->x = x;
    p->y = y;
    for (int c = 0; c < 4; c++) p->rgba[c] = (unsigned char)lrintf(clamp01(rgba[c]) * 255.0f);
    if (!ctx->fragment.blend) p->rgba[3] = 255;
}

/* The rectangle's fragments as an image of their bounding box. */
void sgl_export_image_end(sgl_context *ctx)
{
    sgl_export *e = ctx->export_rec;
    if (!e->in_image) return;
    e->in_image = false;
    if (e->npixels == 0) return;
    int x0 = e->pixels[0].x, x1 = x0, y0 = e->pixels[0].y, y1 = y0;
    for (int i = 1; i < e->npixels; i++) {
        const image_pixel *p = &e->pixels[i];
        x0 = p->x < x0 ? p->x : x0, x1 = p->x > x1 ? p->x : x1;
        y0 = p->y < y0 ? p->y : y0, y1 = p->y > y1 ? p->y : y1;
    }
    sgl_export_image *img = malloc(sizeof *img);
    unsigned char *rgba = img ? calloc((size_t)(x1 - x0 + 1) * (size_t)(y1 - y0 + 1), 4) : NULL;
    item *it = rgba ? new_item(ctx, SGL_EXPORT_IMAGE) : NULL;
    if (!it) {
        free(rgba);
        free(img);
        e->failed = true;
        return;
    }
    *img = (sgl_export_image){x0, y0, x1 - x0 + 1, y1 - y0 + 1, rgba};
    for (int i = 0; i < e->npixels; i++) {
        const image_pixel *p = &e->pixels[i];
        memcpy(rgba + 4 * ((size_t)(p->y - y0) * (size_t)img->w + (size_t)(p->x - x0)), p->rgba, 4);
    }
    it->image = img;
    it->depth_tested = false; /* painted in submission order (its depth is not compared) */
}

void sgl_export_clear(sgl_context *ctx, GLbitfield mask)
{
    sgl_export *e = ctx->export_rec;
    if ((mask & GL_COLOR_BUFFER_BIT) && !ctx->fragment.scissor_test) {
        /* everything before is painted over */
        forget_items(e);
        e->cleared = true;
        for (int c = 0; c < 3; c++) e->clear[c] = clamp01(ctx->fragment.clear_color[c]);
        e->clear[3] = 1.0f; /* the window shows the frame opaque whatever its alpha */
        e->dirty = true;
    }
    if (mask & GL_DEPTH_BUFFER_BIT) {
        /* a group boundary: a depth-tested primitive after it is not
         * ordered with those before (a marker item that paints nothing) */
        item *it = new_item(ctx, -1);
        if (it) it->depth_tested = false;
    }
}

/* ---- the page ---- */

static bool emit(sgl_export *e, int kind, const sgl_export_vertex *v, int n, const item *it)
{
    if (!grow((void **)&e->ops, &e->ops_cap, e->nops + 1, sizeof *e->ops) ||
        !grow((void **)&e->verts, &e->verts_cap, e->nverts + n, sizeof *e->verts)) {
        e->failed = true;
        return false;
    }
    sgl_export_op *op = &e->ops[e->nops++];
    op->kind = kind;
    op->first = e->nverts;
    op->n = n;
    op->width = it->width;
    op->stipple = it->stipple;
    op->stipple_factor = it->stipple_factor;
    op->smooth = it->smooth;
    op->image = it->image;
    if (kind == SGL_EXPORT_POLYGON) {
        op->smooth = false;
        for (int i = 1; i < n; i++)
            for (int c = 0; c < 4; c++)
                if (v[i].rgba[c] != v[0].rgba[c]) op->smooth = true;
    }
    memcpy(e->verts + e->nverts, v, (size_t)n * sizeof *v);
    e->nverts += n;
    return true;
}

/* The triangle's vertex at window (x, y): colour and 1/w interpolated as
 * the rasterizer does (perspective-correct, spec 3.5.1 eq. 3.7). */
static sgl_export_vertex at(const item *t, double x, double y, double z)
{
    const sgl_export_vertex *a = &t->v[0], *b = &t->v[1], *c = &t->v[2];
    double area = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
    double wa = ((b->x - x) * (c->y - y) - (c->x - x) * (b->y - y)) / area;
    double wb = ((c->x - x) * (a->y - y) - (a->x - x) * (c->y - y)) / area;
    double wc = 1.0 - wa - wb;
    double pa = wa * a->q, pb = wb * b->q, pc = wc * c->q, s = pa + pb + pc;
    sgl_export_vertex o = {x, y, z, s, {0, 0, 0, 0}};
    for (int k = 0; k < 4; k++)
        o.rgba[k] = clamp01((float)((pa * a->rgba[k] + pb * b->rgba[k] + pc * c->rgba[k]) / s));
    return o;
}

typedef struct piece_ref {
    int face;
    int first, n;   /* in the run's vertex list */
    double xmin, xmax, ymin, ymax, zmin, zmax; /* window z: smaller is nearer */
} piece_ref;

typedef struct sorter {
    sgl_export *e;
    const item *const *faces;
    piece_ref *pieces;
    int npieces, cap;
    sgl_export_vertex *pv;
    int npv, pv_cap;
    bool failed;
} sorter;

static int take_piece(void *user, int face, const sgl_hsr_cuts *cuts)
{
    sorter *s = user;
    if (!grow((void **)&s->pieces, &s->cap, s->npieces + 1, sizeof *s->pieces) ||
        !grow((void **)&s->pv, &s->pv_cap, s->npv + cuts->n, sizeof *s->pv)) {
        s->failed = true;
        return -1;
    }
    piece_ref *r = &s->pieces[s->npieces++];
    r->face = face;
    r->first = s->npv;
    r->n = cuts->n;
    r->xmin = r->ymin = r->zmin = INFINITY;
    r->xmax = r->ymax = r->zmax = -INFINITY;
    for (int i = 0; i < cuts->n; i++) {
        const softgl_vec3 *p = &cuts->v[i];
        sgl_export_vertex v = at(s->faces[face], p->x, p->y, -p->z);
        s->pv[s->npv++] = v;
        r->xmin = fmin(r->xmin, v.x), r->xmax = fmax(r->xmax, v.x);
        r->ymin = fmin(r->ymin, v.y), r->ymax = fmax(r->ymax, v.y);
        r->zmin = fmin(r->zmin, v.z), r->zmax = fmax(r->zmax, v.z);
    }
    return 0;
}

static void item_extent(const item *it, double *x0, double *x1, double *y0, double *y1, double *z0, double *z1)
{
    double r = 0.5 * it->width;
    *x0 = *y0 = *z0 = INFINITY;
    *x1 = *y1 = *z1 = -INFINITY;
    for (int i = 0; i < it->nv; i++) {
        *x0 = fmin(*x0, it->v[i].x - r), *x1 = fmax(*x1, it->v[i].x + r);
        *y0 = fmin(*y0, it->v[i].y - r), *y1 = fmax(*y1, it->v[i].y + r);
        *z0 = fmin(*z0, it->v[i].z), *z1 = fmax(*z1, it->v[i].z);
    }
}

static void emit_item(sgl_export *e, const item *it) { emit(e, it->kind, it->v, it->nv, it); }

/* The depth-tested run items[from, to): triangles depth sorted, lines and
 * points placed among the pieces. */
static void emit_group(sgl_export *e, const item *items, int from, int to)
{
    int ntri = 0;
    for (int i = from; i < to; i++) ntri += items[i].kind == SGL_EXPORT_POLYGON;
    const item **faces = malloc((size_t)(ntri ? ntri : 1) * sizeof *faces);
    softgl_vec3 *pts = malloc((size_t)(ntri ? ntri : 1) * 3 * sizeof *pts);
    softgl_polygon3 *polys = malloc((size_t)(ntri ? ntri : 1) * sizeof *polys);
    sorter s = {e, faces, NULL, 0, 0, NULL, 0, 0, false};
    if (!faces || !pts || !polys) {
        e->failed = true;
        goto out;
    }
    int k = 0;
    for (int i = from; i < to; i++) {
        if (items[i].kind != SGL_EXPORT_POLYGON) continue;
        faces[k] = &items[i];
        for (int j = 0; j < 3; j++)
            pts[3 * k + j] = (softgl_vec3){items[i].v[j].x, items[i].v[j].y, -items[i].v[j].z};
        polys[k] = (softgl_polygon3){&pts[3 * k], 3, {0, 0, 0, 0}};
        k++;
    }
    if (ntri && (sgl_hsr_depth_sort_run(polys, ntri, take_piece, &s, NULL) < 0 || s.failed)) {
        e->failed = true;
        goto out;
    }
    /* where each line and point goes: before the first piece that overlaps
     * it and is wholly nearer (npieces: after all) */
    int nother = (to - from) - ntri;
    int *slot = malloc((size_t)(nother ? nother : 1) * sizeof *slot);
    const item **other = malloc((size_t)(nother ? nother : 1) * sizeof *other);
    if (!slot || !other) {
        free(slot);
        free(other);
        e->failed = true;
        goto out;
    }
    int m = 0;
    for (int i = from; i < to; i++) {
        const item *it = &items[i];
        if (it->kind == SGL_EXPORT_POLYGON || it->kind < 0) continue;
        double x0, x1, y0, y1, z0, z1;
        item_extent(it, &x0, &x1, &y0, &y1, &z0, &z1);
        int at_piece = s.npieces;
        for (int p = 0; p < s.npieces; p++) {
            const piece_ref *r = &s.pieces[p];
            if (r->xmax < x0 || r->xmin > x1 || r->ymax < y0 || r->ymin > y1) continue;
            if (r->zmax < z0) {
                at_piece = p;
                break;
            }
        }
        other[m] = it;
        slot[m++] = at_piece;
    }
    for (int p = 0; p <= s.npieces && !e->failed; p++) {
        for (int j = 0; j < m; j++)
            if (slot[j] == p) emit_item(e, other[j]);
        if (p < s.npieces) emit(e, SGL_EXPORT_POLYGON, s.pv + s.pieces[p].first, s.pieces[p].n, faces[s.pieces[p].face]);
    }
    free(slot);
    free(other);
out:
    free(faces);
    free(pts);
    free(polys);
    free(s.pieces);
    free(s.pv);
}

static void build_page(sgl_export *e)
{
    e->nops = e->nverts = 0;
    for (int i = 0; i < e->nitems && !e->failed;) {
        if (!e->items[i].depth_tested) {
            if (e->items[i].kind >= 0) emit_item(e, &e->items[i]);
            i++;
            continue;
        }
        int j = i;
        while (j < e->nitems && e->items[j].depth_tested) j++;
        emit_group(e, e->items, i, j);
        i = j;
    }
}

/* Pages of every context of the process are numbered in one sequence, so
 * two contexts never write the same file. */
static atomic_long next_frame;

/* SOFTGL_EXPORT with each "%d" replaced by the frame number. */
static char *frame_path(const sgl_export *e, long frame)
{
    size_t len = strlen(e->path), n = 0;
    for (size_t i = 0; i + 1 < len; i++) n += e->path[i] == '%' && e->path[i + 1] == 'd';
    char *out = malloc(len + n * 20 + 1);
    if (!out) return NULL;
    char *o = out;
    for (size_t i = 0; i < len; i++) {
        if (e->path[i] == '%' && i + 1 < len && e->path[i + 1] == 'd') {
            o += sprintf(o, "%ld", frame);
            i++;
        } else {
            *o++ = e->path[i];
        }
    }
    *o = '\0';
    return out;
}

void sgl_export_frame_end(sgl_context *ctx)
{
    sgl_export *e = ctx->export_rec;
    if (!e->dirty) return;
    build_page(e);
    long frame = atomic_fetch_add(&next_frame, 1);
    char *path = frame_path(e, frame);
    const char *why = "out of memory";
    sgl_export_stats st = {0, 0, 0, 0, 0, 0};
    if (!e->have_page) page_add_viewport(e, ctx->transform.viewport);
    const int vp[4] = {e->page[0], e->page[1], e->page[2] - e->page[0], e->page[3] - e->page[1]};
    sgl_export_page page = {vp[0], vp[1], vp[2], vp[3], e->cleared, {0, 0, 0, 0}, e->ops, e->nops, e->verts,
                            e->tolerance};
    memcpy(page.clear, e->clear, sizeof page.clear);
    int rc = path && !e->failed && vp[2] > 0 && vp[3] > 0 ? sgl_export_write(path, &page, &st, &why) : -1;
    if (rc < 0 && vp[2] <= 0) why = "empty viewport";
    if (rc < 0)
        fprintf(stderr, "softgl: SOFTGL_EXPORT: frame %ld not written to %s: %s\n", frame, path ? path : e->path,
                why);
    else if (e->debug)
        fprintf(stderr, "softgl: export %s: %ld polygons (%ld smooth, as %ld pieces), %ld lines, %ld points, %ld images\n",
                path, st.polygons, st.shaded, st.pieces, st.lines, st.points, st.images);
    free(path);
    forget_items(e);
    e->dirty = false;
    e->failed = false;
    e->have_page = false;
}
