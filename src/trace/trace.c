/* The pipeline inspector's recorder (trace.h): configuration, frames, and
 * the geom/ and fragment/ hooks filling the records of trace_record.h. */
#include "trace/trace_record.h"

#include "fb/framebuffer.h"
#include "geom/geom.h"
#include "raster/bins.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FRAMES 100000      /* frames a list may name */
#define MAX_PRIMS 200000       /* primitives recorded per frame (then "truncated"), ~350 bytes each */
#define LIT_SEARCH 256         /* recent lit vertices a primitive's vertex is looked up in */

sgl_trace *sgl_trace_active;
bool sgl_trace_enabled;
bool sgl_trace_pixel_active;

static struct {
    char *path;
    unsigned char frames[(MAX_FRAMES + 7) / 8];
    int last_frame; /* the highest listed */
    bool pixel;
    int px, py;
    int frame; /* the frame being drawn */
    FILE *file;
    bool wrote_frame, finished;
    sgl_trace rec;
} T;
/* Drawing threads record one at a time (several contexts may draw). */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static bool frame_listed(int k) { return k >= 0 && k < MAX_FRAMES && (T.frames[k / 8] >> (k % 8) & 1); }

static bool parse_uint(const char **s, int *out)
{
    const char *p = *s;
    long v = 0;
    if (*p < '0' || *p > '9') return false;
    while (*p >= '0' && *p <= '9') {
        v = v * 10 + (*p - '0');
        if (v >= MAX_FRAMES) return false;
        p++;
    }
    *s = p;
    *out = (int)v;
    return true;
}

bool sgl_trace_parse_frames(const char *s, unsigned char *bits, int max)
{
    memset(bits, 0, (size_t)(max + 7) / 8);
    if (!s || !*s) return false;
    for (;;) {
        int a, b;
        if (!parse_uint(&s, &a)) return false;
        b = a;
        if (*s == '-') {
            s++;
            if (!parse_uint(&s, &b) || b < a) return false;
        }
        if (b >= max) return false;
        for (int k = a; k <= b; k++) bits[k / 8] |= (unsigned char)(1u << (k % 8));
        if (!*s) return true;
        if (*s++ != ',') return false;
    }
}

static bool parse_pixel(const char *s, int *x, int *y)
{
    return parse_uint(&s, x) && *s++ == ',' && parse_uint(&s, y) && !*s;
}

static void reset_records(void)
{
    T.rec.ndraws = T.rec.nprims = T.rec.nlit = T.rec.nfrags = T.rec.nclipv = 0;
    T.rec.truncated = false;
}

/* Frame T.frame starts: record it if listed. */
static void frame_begin(void)
{
    reset_records();
    T.rec.frame = T.frame;
    T.rec.pixel = T.pixel;
    T.rec.px = T.px;
    T.rec.py = T.py;
    bool on = !T.finished && frame_listed(T.frame);
    sgl_trace_pixel_active = on && T.pixel;
    sgl_trace_active = on ? &T.rec : NULL;
}

static void close_file(void)
{
    if (T.finished) return;
    T.finished = true;
    sgl_trace_active = NULL;
    sgl_trace_pixel_active = false;
    if (!T.path) return;
    if (!T.file) T.file = fopen(T.path, "w");
    if (!T.file) {
        fprintf(stderr, "softgl: SOFTGL_TRACE=\"%s\": cannot write the file\n", T.path);
        return;
    }
    if (!T.wrote_frame) fprintf(T.file, "{\"softgl_trace\": 1, \"frames\": [");
    fprintf(T.file, "\n]}\n");
    fclose(T.file);
    T.file = NULL;
}

void sgl_trace_finish(void)
{
    pthread_mutex_lock(&lock);
    close_file();
    pthread_mutex_unlock(&lock);
}

bool sgl_trace_configure(const char *path, const char *frames, const char *pixel)
{
    pthread_mutex_lock(&lock);
    close_file();
    free(T.path);
    T.path = NULL;
    T.finished = false;
    T.wrote_frame = false;
    T.frame = 0;
    T.pixel = false;
    sgl_trace_enabled = false;
    bool ok = true;
    if (path && *path) {
        if (!sgl_trace_parse_frames(frames && *frames ? frames : "0", T.frames, MAX_FRAMES)) {
            fprintf(stderr, "softgl: SOFTGL_TRACE_FRAMES=\"%s\" is not a list of frames such as 3,10-12 "
                            "(below %d); nothing is traced\n", frames, MAX_FRAMES);
            ok = false;
        }
        if (ok && pixel && *pixel && !(T.pixel = parse_pixel(pixel, &T.px, &T.py))) {
            fprintf(stderr, "softgl: SOFTGL_TRACE_PIXEL=\"%s\" is not x,y; nothing is traced\n", pixel);
            ok = false;
        }
        if (ok) {
            T.path = strdup(path);
            T.last_frame = 0;
            for (int k = 0; k < MAX_FRAMES; k++)
                if (frame_listed(k)) T.last_frame = k;
            sgl_trace_enabled = T.path != NULL;
        }
    }
    if (sgl_trace_enabled)
        frame_begin();
    else
        sgl_trace_active = NULL, sgl_trace_pixel_active = false;
    pthread_mutex_unlock(&lock);
    return ok;
}

static void at_exit(void) { sgl_trace_finish(); }

static void init_once(void)
{
    const char *path = getenv("SOFTGL_TRACE");
    if (!path || !*path) return;
    if (sgl_trace_configure(path, getenv("SOFTGL_TRACE_FRAMES"), getenv("SOFTGL_TRACE_PIXEL"))) atexit(at_exit);
}

void sgl_trace_init_from_env(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, init_once);
}

/* ---- frames ---- */

static void read_image(sgl_context *ctx, sgl_trace_image *img)
{
    memset(img, 0, sizeof *img);
    img->pixel_depth = -1;
    const sgl_framebuffer *fb = ctx ? ctx->draw_fb : NULL;
    if (!fb || fb->width <= 0 || fb->height <= 0) return;
    int idx = fb->draw_index >= 0 ? fb->draw_index : SGL_FB_FRONT;
    const sgl_colorbuf *cb = &fb->color[idx];
    if (!cb->base) return;
    img->rgba = malloc((size_t)fb->width * (size_t)fb->height * 4);
    if (!img->rgba) return;
    img->width = fb->width;
    img->height = fb->height;
    for (int y = 0; y < fb->height; y++) {
        unsigned char *row = img->rgba + (size_t)(fb->height - 1 - y) * (size_t)fb->width * 4;
        for (int x = 0; x < fb->width; x++) {
            float c[4];
            sgl_colorbuf_read(cb, x, y, c);
            for (int k = 0; k < 4; k++) row[x * 4 + k] = sgl_float_to_unorm8(c[k]);
        }
    }
    if (T.pixel && T.px < fb->width && T.py < fb->height) {
        img->pixel_inside = true;
        sgl_colorbuf_read(cb, T.px, T.py, img->pixel_color);
        if (fb->depth && fb->depth_bits) {
            double maxv = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
            img->pixel_depth = fb->depth[(size_t)T.py * (size_t)fb->width + (size_t)T.px] / maxv;
        }
    }
}

void sgl_trace_frame_end(sgl_context *ctx)
{
    if (!sgl_trace_enabled) return;
    if (ctx) sgl_bins_flush(ctx);
    pthread_mutex_lock(&lock);
    if (sgl_trace_active && !T.finished) {
        sgl_trace_image img;
        read_image(ctx, &img);
        if (!T.file) T.file = fopen(T.path, "w");
        if (T.file) {
            if (!T.wrote_frame) fprintf(T.file, "{\"softgl_trace\": 1, \"frames\": [");
            sgl_trace_json_frame(T.file, &T.rec, &img, !T.wrote_frame);
            T.wrote_frame = true;
            fflush(T.file);
        } else {
            fprintf(stderr, "softgl: SOFTGL_TRACE=\"%s\": cannot write the file\n", T.path);
        }
        free(img.rgba);
    }
    T.frame++;
    if (T.frame > T.last_frame)
        close_file();
    else
        frame_begin();
    pthread_mutex_unlock(&lock);
}

/* ---- records ---- */

/* Room for one more element of an array of `size`-byte elements. */
static bool grow(void **a, int n, int *cap, size_t size)
{
    if (n < *cap) return true;
    int nc = *cap ? *cap * 2 : 64;
    void *p = realloc(*a, (size_t)nc * size);
    if (!p) return false;
    *a = p;
    *cap = nc;
    return true;
}

void sgl_trace_draw(sgl_context *ctx, GLenum mode)
{
    pthread_mutex_lock(&lock);
    sgl_trace *t = &T.rec;
    if (grow((void **)&t->draws, t->ndraws, &t->cap_draws, sizeof *t->draws)) {
        sgl_trace_draw_rec *d = &t->draws[t->ndraws++];
        const sgl_transform_state *tr = &ctx->transform;
        const sgl_matrix_stack *st[3] = {&tr->modelview, &tr->projection, &tr->texture[0]};
        d->mode = mode;
        d->modelview = tr->modelview.m[tr->modelview.depth];
        d->projection = tr->projection.m[tr->projection.depth];
        d->texture0 = tr->texture[0].m[tr->texture[0].depth];
        for (int k = 0; k < 3; k++) {
            d->depth[k] = st[k]->depth + 1; /* GL_*_STACK_DEPTH counts the current matrix */
            snprintf(d->composition[k], sizeof d->composition[k], "%s", sgl_trace_matrix_composition(st[k]));
        }
        memcpy(d->viewport, tr->viewport, sizeof d->viewport);
        d->depth_range[0] = tr->depth_range[0];
        d->depth_range[1] = tr->depth_range[1];
        d->scissor_test = ctx->fragment.scissor_test;
        memcpy(d->scissor, ctx->fragment.scissor, sizeof d->scissor);
        d->lighting = ctx->lighting.enabled;
        d->lights = 0;
        for (int i = 0; i < SGL_MAX_LIGHTS; i++)
            if (ctx->lighting.light[i].enabled) d->lights |= 1 << i;
        d->cull = ctx->raster.cull_face;
        d->cull_mode = ctx->raster.cull_face_mode;
        d->front_face = ctx->raster.front_face;
        d->program = ctx->program.executable != NULL;
    }
    pthread_mutex_unlock(&lock);
}

void sgl_trace_vertex(sgl_context *ctx, const sgl_vertex *v)
{
    if (!ctx->lighting.enabled) return;
    sgl_trace_lit lit;
    memcpy(lit.obj, v->obj, sizeof lit.obj);
    memcpy(lit.clip, v->clip, sizeof lit.clip);
    sgl_eye_normal(ctx, ctx->current.normal, lit.normal);
    /* The same equation once more, its terms kept (the result is the
     * vertex's colour again, not used). */
    sgl_vertex scratch;
    sgl_light_vertex_terms(ctx, v->eye, lit.normal, ctx->current.color, &scratch, lit.term);
    pthread_mutex_lock(&lock);
    sgl_trace *t = &T.rec;
    if (grow((void **)&t->lit, t->nlit, &t->cap_lit, sizeof *t->lit)) t->lit[t->nlit++] = lit;
    pthread_mutex_unlock(&lock);
}

static int find_lit(const sgl_trace *t, const sgl_vertex *v)
{
    for (int i = t->nlit - 1; i >= 0 && i >= t->nlit - LIT_SEARCH; i--)
        if (!memcmp(t->lit[i].obj, v->obj, sizeof v->obj) && !memcmp(t->lit[i].clip, v->clip, sizeof v->clip))
            return i;
    return -1;
}

static void stage_values(const sgl_context *ctx, const sgl_trace *t, const sgl_vertex *v, sgl_trace_vertex_rec *o)
{
    memcpy(o->obj, v->obj, sizeof o->obj);
    /* Without lighting, fog or clip planes the vertex stage skips eye
     * coordinates (need_eye); the inspector shows them anyway. */
    if (ctx->need_eye || ctx->program.vertex_running)
        memcpy(o->eye, v->eye, sizeof o->eye);
    else
        sgl_mat4_transform(o->eye, &ctx->transform.modelview.m[ctx->transform.modelview.depth], v->obj);
    memcpy(o->clip, v->clip, sizeof o->clip);
    memcpy(o->color, v->color[0], sizeof o->color);
    o->clipmask = v->clipmask;
    for (int k = 0; k < 3; k++) o->ndc[k] = v->clip[k] / v->clip[3];
    sgl_vertex w;
    memcpy(w.clip, v->clip, sizeof w.clip);
    sgl_geom_to_window(ctx, &w);
    memcpy(o->win, w.win, sizeof o->win);
    o->lit = find_lit(t, v);
}

/* A new primitive of `kind` with n vertices (NULL: the frame is full). */
static sgl_trace_prim *new_prim(const sgl_context *ctx, int kind, const sgl_vertex *const *v, int n)
{
    sgl_trace *t = &T.rec;
    if (t->nprims >= MAX_PRIMS || !grow((void **)&t->prims, t->nprims, &t->cap_prims, sizeof *t->prims)) {
        t->truncated = true;
        return NULL;
    }
    sgl_trace_prim *p = &t->prims[t->nprims++];
    memset(p, 0, sizeof *p);
    p->draw = t->ndraws - 1;
    p->kind = kind;
    unsigned and_mask = ~0u, or_mask = 0;
    for (int i = 0; i < n; i++) {
        stage_values(ctx, t, v[i], &p->v[i]);
        and_mask &= v[i]->clipmask;
        or_mask |= v[i]->clipmask;
    }
    p->feedback = ctx->render_mode != GL_RENDER;
    if (p->feedback)
        p->result = "reported to feedback/selection";
    else if (or_mask & SGL_CLIP_INVALID)
        p->result = "discarded: a coordinate is not finite";
    else if (and_mask)
        p->result = "rejected: every vertex outside one clip plane";
    else
        p->result = or_mask ? "clipped away" : "rasterized";
    return p;
}

static sgl_trace_prim *last_prim(void)
{
    return T.rec.nprims && !T.rec.truncated ? &T.rec.prims[T.rec.nprims - 1] : NULL;
}

/* One more vertex of p's clipped polygon or line. */
static void add_clipped(sgl_trace_prim *p, unsigned planes, const sgl_vertex *v)
{
    sgl_trace *t = &T.rec;
    if (!grow((void **)&t->clipv, t->nclipv, &t->cap_clipv, sizeof *t->clipv)) return;
    if (!p->nclipped) p->clipped = t->nclipv;
    float(*c)[4] = t->clipv[t->nclipv++];
    memcpy(c[0], v->clip, sizeof c[0]);
    for (int k = 0; k < 3; k++) c[1][k] = v->clip[k] / v->clip[3];
    c[1][3] = 1.0f;
    memcpy(c[2], v->win, sizeof c[2]);
    p->planes = planes;
    p->nclipped++;
}

void sgl_trace_point(sgl_context *ctx, const sgl_vertex *v)
{
    pthread_mutex_lock(&lock);
    sgl_trace_prim *p = new_prim(ctx, 1, &v, 1);
    /* A point is clipped by its position only (spec 2.12). */
    if (p && v->clipmask && ctx->render_mode == GL_RENDER) p->result = "rejected: its position is outside a clip plane";
    pthread_mutex_unlock(&lock);
}

void sgl_trace_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b)
{
    const sgl_vertex *v[2] = {a, b};
    pthread_mutex_lock(&lock);
    new_prim(ctx, 2, v, 2);
    pthread_mutex_unlock(&lock);
}

void sgl_trace_line_drawn(const sgl_vertex *a, const sgl_vertex *b)
{
    pthread_mutex_lock(&lock);
    sgl_trace_prim *p = last_prim();
    if (p && p->kind == 2) {
        /* Clipped when an end moved (inside the guard band x/y are not
         * clipped: the outcodes then only say where the ends are). */
        unsigned planes = p->v[0].clipmask | p->v[1].clipmask;
        const sgl_vertex *v[2] = {a, b};
        if (memcmp(a->clip, p->v[0].clip, sizeof a->clip) || memcmp(b->clip, p->v[1].clip, sizeof b->clip))
            for (int i = 0; i < 2; i++) add_clipped(p, planes, v[i]);
        if (!p->feedback) p->result = "rasterized";
    }
    pthread_mutex_unlock(&lock);
}

void sgl_trace_triangle(sgl_context *ctx, const sgl_vertex *const v[3])
{
    pthread_mutex_lock(&lock);
    new_prim(ctx, 3, v, 3);
    pthread_mutex_unlock(&lock);
}

void sgl_trace_clipped(unsigned planes, const sgl_vertex *verts, int n)
{
    pthread_mutex_lock(&lock);
    sgl_trace_prim *p = last_prim();
    if (p) {
        if (planes)
            for (int i = 0; i < n; i++) add_clipped(p, planes, &verts[i]);
        /* Facing comes next; without it the area was zero. */
        p->result = "discarded: zero area";
    }
    pthread_mutex_unlock(&lock);
}

void sgl_trace_facing(int64_t area2, bool front, bool culled)
{
    pthread_mutex_lock(&lock);
    sgl_trace_prim *p = last_prim();
    if (p) {
        p->have_area = true;
        p->area2 = area2;
        p->front = front;
        p->culled = culled;
        p->result = culled ? "culled" : p->feedback ? "reported to feedback/selection" : "rasterized";
    }
    pthread_mutex_unlock(&lock);
}

int sgl_trace_pixel_index(const sgl_frag_batch *b, int n)
{
    for (int i = 0; i < n; i++)
        if (b->x[i] == T.px && b->y[i] == T.py) return i;
    return -1;
}

void sgl_trace_fragment(sgl_context *ctx, const sgl_frag_batch *b, int i, sgl_frag_fate fate)
{
    (void)ctx;
    pthread_mutex_lock(&lock);
    sgl_trace *t = &T.rec;
    if (grow((void **)&t->frags, t->nfrags, &t->cap_frags, sizeof *t->frags)) {
        sgl_trace_frag *f = &t->frags[t->nfrags++];
        f->prim = t->nprims - 1;
        f->z = b->z[i];
        memcpy(f->color, b->color[i], sizeof f->color);
        f->front = b->front_facing;
        f->fate = fate;
    }
    pthread_mutex_unlock(&lock);
}
