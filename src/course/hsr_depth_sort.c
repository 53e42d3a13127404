/* Depth sort, Newell, Newell and Sancha 1972 (notes, "Depthsort"): paint
 * the faces from the most distant to the nearest, reordering and splitting
 * them until the order is right.
 *
 * Depth convention: z grows towards the viewer here (course.h), so the
 * notes' "sort with respect to z_max ... from the furthest" — where z is
 * the distance from the viewer — is a sort by the farthest point, z_min,
 * ascending.
 *
 * Loop: S = the first face of the list. For every other face T whose
 * z-extent overlaps S's (T not wholly nearer than S), S may be painted
 * before T if one of the notes' tests holds:
 *   (a) the x-extents of S and T are disjoint;
 *   (b) the y-extents are disjoint;
 *   (c) S lies wholly on the far side of T's plane;
 *   (d) T lies wholly on the near side of S's plane;
 *   (e) the projections of S and T on the xy-plane are disjoint (separating
 *       axis test on the edge normals of both: sufficient for any polygons,
 *       exact for convex ones; "not shown disjoint" only costs a swap).
 * If one holds for every T, S is painted and removed. Otherwise, for the
 * first T failing all five, the notes swap T and S and start again. Two
 * refinements make this terminate:
 *   - T is moved to the front only if it can go before S: (c') T wholly
 *     behind S's plane or (d') S wholly in front of T's plane; and only
 *     once (a face moved before is "marked": meeting it again means the
 *     faces overlap cyclically);
 *   - otherwise (a cycle, or S and T interpenetrate) the faces are divided,
 *     the notes' "we divide faces to smaller ones": S is cut by T's plane
 *     (or, if S does not cross that plane, T by S's), and the two pieces
 *     replace it in the list. Each piece lies on one side of the plane, so
 *     the pair can then be ordered by (c)/(d).
 * A piece is painted as its original face restricted to the pixel centres
 * on its side of every cutting plane (evaluated at the face's own depth at
 * that centre). So the pieces of a face tile exactly the pixels of the face,
 * with no crack or overlap where they meet, and the image equals the
 * z-buffer's except where two faces have equal depth at a pixel centre (a
 * tie, which here goes to the piece in front of the cutting plane).
 *
 * The ordering is sgl_hsr_depth_sort_run (course/hsr.h), which hands each
 * piece to a painter: softgl_hsr_depth_sort below paints the face's colour
 * into the image; the GL pipeline (raster/hsr.c, SOFTGL_HSR=depth_sort)
 * draws the face's triangle through the rasterizer, keeping the fragments
 * sgl_hsr_cuts_keep keeps.
 *
 * Bookkeeping that keeps the loop near linear on scenes that need little
 * reordering (the notes' algorithm checks every remaining face for every
 * S): the list is a front part (faces moved before S, and S's own pieces)
 * followed by a part kept sorted by z_min, so the scan for a T that S may
 * obscure stops at the first face of the sorted part wholly nearer than S
 * (every later one is too); painted faces leave from the head of the list
 * without moving the rest. */
#include "course/course_internal.h"
#include "course/hsr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define EPS 1e-9 /* plane distances (planes are normalised) */

typedef struct sgl_hsr_cut {
    sgl_course_plane plane;
    int side; /* +1: keep centres with plane value >= 0, -1: < 0 */
    int next; /* parent's chain, -1 at the end */
} clip_node;

typedef struct piece {
    int face; /* original face */
    int n;
    softgl_vec3 *v;
    double xmin, xmax, ymin, ymax, zmin, zmax;
    int clip; /* chain of cutting planes, -1 for none */
    bool marked;
} piece;

typedef struct ds {
    sgl_course_plane *planes; /* per original face */
    piece *pieces;
    int npieces, cap;
    clip_node *clips;
    int nclips, clip_cap;
} ds;

static void extents(piece *p)
{
    p->xmin = p->ymin = p->zmin = INFINITY;
    p->xmax = p->ymax = p->zmax = -INFINITY;
    for (int i = 0; i < p->n; i++) {
        const softgl_vec3 *v = &p->v[i];
        p->xmin = fmin(p->xmin, v->x), p->xmax = fmax(p->xmax, v->x);
        p->ymin = fmin(p->ymin, v->y), p->ymax = fmax(p->ymax, v->y);
        p->zmin = fmin(p->zmin, v->z), p->zmax = fmax(p->zmax, v->z);
    }
}

static int add_piece(ds *d, int face, softgl_vec3 *v, int n, int clip)
{
    if (d->npieces == d->cap) {
        int cap = d->cap ? 2 * d->cap : 16;
        piece *g = realloc(d->pieces, (size_t)cap * sizeof *g);
        if (!g) return -1;
        d->pieces = g;
        d->cap = cap;
    }
    piece *p = &d->pieces[d->npieces];
    p->face = face;
    p->v = v;
    p->n = n;
    p->clip = clip;
    p->marked = false;
    extents(p);
    return d->npieces++;
}

static int add_clip(ds *d, sgl_course_plane plane, int side, int next)
{
    if (d->nclips == d->clip_cap) {
        int cap = d->clip_cap ? 2 * d->clip_cap : 16;
        clip_node *g = realloc(d->clips, (size_t)cap * sizeof *g);
        if (!g) return -1;
        d->clips = g;
        d->clip_cap = cap;
    }
    d->clips[d->nclips] = (clip_node){plane, side, next};
    return d->nclips++;
}

/* All vertices of p have sign * plane value >= -EPS. */
static bool all_on_side(const piece *p, const sgl_course_plane *pl, int sign)
{
    for (int i = 0; i < p->n; i++)
        if (sign * sgl_course_plane_eval(pl, p->v[i].x, p->v[i].y, p->v[i].z) < -EPS) return false;
    return true;
}

static bool separated_on_axes_of(const piece *a, const piece *b, const piece *edges)
{
    for (int i = 0; i < edges->n; i++) {
        const softgl_vec3 *p = &edges->v[i], *q = &edges->v[(i + 1) % edges->n];
        double nx = p->y - q->y, ny = q->x - p->x;
        if (nx == 0 && ny == 0) continue;
        double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
        for (int k = 0; k < a->n; k++) {
            double t = nx * a->v[k].x + ny * a->v[k].y;
            amin = fmin(amin, t), amax = fmax(amax, t);
        }
        for (int k = 0; k < b->n; k++) {
            double t = nx * b->v[k].x + ny * b->v[k].y;
            bmin = fmin(bmin, t), bmax = fmax(bmax, t);
        }
        if (amax <= bmin || bmax <= amin) return true;
    }
    return false;
}

/* May S be painted before T? (the notes' tests (a)-(e), cheapest first) */
static bool s_before_t(const ds *d, const piece *S, const piece *T)
{
    if (T->zmin >= S->zmax) return true;                          /* z-extents: T wholly nearer */
    if (S->xmax <= T->xmin || T->xmax <= S->xmin) return true;    /* (a) */
    if (S->ymax <= T->ymin || T->ymax <= S->ymin) return true;    /* (b) */
    if (all_on_side(S, &d->planes[T->face], -1)) return true;     /* (c) S behind T's plane */
    if (all_on_side(T, &d->planes[S->face], +1)) return true;     /* (d) T in front of S's plane */
    if (separated_on_axes_of(S, T, S) || separated_on_axes_of(S, T, T)) return true; /* (e) */
    return false;
}

static bool crosses(const piece *p, const sgl_course_plane *pl)
{
    bool pos = false, neg = false;
    for (int i = 0; i < p->n; i++) {
        double e = sgl_course_plane_eval(pl, p->v[i].x, p->v[i].y, p->v[i].z);
        pos |= e > EPS;
        neg |= e < -EPS;
    }
    return pos && neg;
}

/* Cut piece k by plane pl (Sutherland-Hodgman against both half-spaces);
 * back (value < 0) and front pieces are appended. Returns 0 or -1. */
static int split(ds *d, int k, const sgl_course_plane *pl, int *back, int *front)
{
    int n = d->pieces[k].n;
    softgl_vec3 *bv = malloc((size_t)(2 * n) * sizeof *bv), *fv = malloc((size_t)(2 * n) * sizeof *fv);
    double *e = malloc((size_t)n * sizeof *e);
    if (!bv || !fv || !e) goto fail;
    const softgl_vec3 *v = d->pieces[k].v;
    for (int i = 0; i < n; i++) {
        e[i] = sgl_course_plane_eval(pl, v[i].x, v[i].y, v[i].z);
        if (fabs(e[i]) <= EPS) e[i] = 0; /* on the plane: a vertex of both */
    }
    int nb = 0, nf = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        if (e[i] >= 0) fv[nf++] = v[i];
        if (e[i] <= 0) bv[nb++] = v[i];
        if ((e[i] > 0 && e[j] < 0) || (e[i] < 0 && e[j] > 0)) {
            double t = e[i] / (e[i] - e[j]);
            softgl_vec3 x = {v[i].x + t * (v[j].x - v[i].x), v[i].y + t * (v[j].y - v[i].y),
                             v[i].z + t * (v[j].z - v[i].z)};
            fv[nf++] = x;
            bv[nb++] = x;
        }
    }
    free(e);
    e = NULL;
    int face = d->pieces[k].face, chain = d->pieces[k].clip;
    int cb = add_clip(d, *pl, -1, chain), cf = cb < 0 ? -1 : add_clip(d, *pl, +1, chain);
    if (cf < 0) goto fail;
    if ((*back = add_piece(d, face, bv, nb, cb)) < 0) goto fail;
    bv = NULL;
    if ((*front = add_piece(d, face, fv, nf, cf)) < 0) goto fail;
    return 0;
fail:
    free(bv);
    free(fv);
    free(e);
    return -1;
}

bool sgl_hsr_cuts_keep(const sgl_hsr_cuts *cuts, double x, double y, double z)
{
    for (int k = cuts->first; k >= 0; k = cuts->cut[k].next) {
        double e = sgl_course_plane_eval(&cuts->cut[k].plane, x, y, z);
        if (cuts->cut[k].side > 0 ? !(e >= 0) : !(e < 0)) return false;
    }
    return true;
}

static int paint(const ds *d, const piece *p, sgl_hsr_paint_fn fn, void *user)
{
    sgl_hsr_cuts cuts = {d->clips, p->clip, p->v, p->n};
    return fn(user, p->face, &cuts);
}

typedef struct order_key {
    double zmin;
    int face, piece;
} order_key;

static int cmp_zmin(const void *pa, const void *pb)
{
    const order_key *a = pa, *b = pb;
    if (a->zmin != b->zmin) return (a->zmin > b->zmin) - (a->zmin < b->zmin);
    return (a->face > b->face) - (a->face < b->face);
}

/* Where a piece with this z_min goes in the sorted part list[from, len). */
static int sorted_slot(const ds *d, const int *list, int from, int len, double zmin)
{
    int lo = from, hi = len;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (d->pieces[list[mid]].zmin <= zmin) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

static void insert_at(int *list, int *len, int pos, int value)
{
    memmove(list + pos + 1, list + pos, (size_t)(*len - pos) * sizeof *list);
    list[pos] = value;
    (*len)++;
}

int sgl_hsr_depth_sort_run(const softgl_polygon3 *polys, int n, sgl_hsr_paint_fn paint_fn, void *user,
                           softgl_depth_sort_stats *stats)
{
    softgl_depth_sort_stats st = {0, 0, 0, 0};
    ds d = {NULL, NULL, 0, 0, NULL, 0, 0};
    /* list[head, len): faces still to paint; list[sorted, len) is sorted by z_min */
    int *list = NULL, head = 0, sorted = 0, len = 0, list_cap = 0, rc = -1;
    d.planes = malloc((size_t)(n > 0 ? n : 1) * sizeof *d.planes);
    if (!d.planes) goto out;
    for (int i = 0; i < n; i++) {
        d.planes[i] = sgl_course_face_plane(polys[i].v, polys[i].n);
        if (!sgl_course_face_drawable(&d.planes[i], polys[i].v, polys[i].n)) continue;
        softgl_vec3 *v = malloc((size_t)polys[i].n * sizeof *v);
        if (!v) goto out;
        memcpy(v, polys[i].v, (size_t)polys[i].n * sizeof *v);
        if (add_piece(&d, i, v, polys[i].n, -1) < 0) {
            free(v);
            goto out;
        }
    }
    list_cap = d.npieces + 16;
    list = malloc((size_t)list_cap * sizeof *list);
    if (!list) goto out;
    /* Step 1: farthest first. */
    {
        order_key *keys = malloc((size_t)(d.npieces > 0 ? d.npieces : 1) * sizeof *keys);
        if (!keys) goto out;
        for (int i = 0; i < d.npieces; i++) keys[i] = (order_key){d.pieces[i].zmin, d.pieces[i].face, i};
        qsort(keys, (size_t)d.npieces, sizeof *keys, cmp_zmin);
        for (int i = 0; i < d.npieces; i++) list[len++] = keys[i].piece;
        free(keys);
    }

    /* A generous bound on the work, so that degenerate input (faces that
     * touch within EPS in ways no split resolves) still terminates. */
    long budget = 1000 + 64L * n * n;
    while (head < len) {
        int s = list[head], bad = -1;
        double s_zmax = d.pieces[s].zmax;
        for (int k = head + 1; k < len; k++) {
            const piece *T = &d.pieces[list[k]];
            if (k >= sorted && T->zmin >= s_zmax) break; /* this and every later T wholly nearer */
            if (!s_before_t(&d, &d.pieces[s], T)) {
                bad = k;
                break;
            }
        }
        if (bad >= 0 && --budget < 0) {
            st.unresolved++;
            bad = -1;
        }
        if (bad < 0) { /* step 3: S obscures no other face: paint it */
            if (paint(&d, &d.pieces[s], paint_fn, user) < 0) goto out;
            st.drawn++;
            head++;
            if (sorted < head) sorted = head;
            continue;
        }
        int t = list[bad];
        piece *S = &d.pieces[s], *T = &d.pieces[t];
        const sgl_course_plane *ps = &d.planes[S->face], *pt = &d.planes[T->face];
        if (!T->marked && (all_on_side(T, ps, -1) || all_on_side(S, pt, +1))) {
            /* T can be painted before S: move it to the front (the notes' swap) */
            T->marked = true;
            memmove(list + head + 1, list + head, (size_t)(bad - head) * sizeof *list);
            list[head] = t;
            if (bad >= sorted) sorted++; /* the sorted part lost T and moved up by one */
            st.swaps++;
            continue;
        }
        /* Cyclic overlap or interpenetration: divide. */
        int victim, pos;
        const sgl_course_plane *cut;
        if (crosses(S, pt)) {
            victim = s, pos = head, cut = pt;
        } else if (crosses(T, ps)) {
            victim = t, pos = bad, cut = ps;
        } else { /* nothing to cut along (touching within EPS): accept S */
            st.unresolved++;
            if (paint(&d, &d.pieces[s], paint_fn, user) < 0) goto out;
            st.drawn++;
            head++;
            if (sorted < head) sorted = head;
            continue;
        }
        sgl_course_plane cutp = *cut;
        int back, front;
        if (len + 1 > list_cap) {
            int cap = 2 * list_cap;
            int *g = realloc(list, (size_t)cap * sizeof *g);
            if (!g) goto out;
            list = g;
            list_cap = cap;
        }
        if (split(&d, victim, &cutp, &back, &front) < 0) goto out;
        if (pos < sorted) {
            /* the two pieces take the victim's place, the back one first */
            list[pos] = back;
            insert_at(list, &len, pos + 1, front);
            sorted++;
        } else {
            /* a face of the sorted part: its pieces go where their z_min puts them */
            memmove(list + pos, list + pos + 1, (size_t)(len - pos - 1) * sizeof *list);
            len--;
            insert_at(list, &len, sorted_slot(&d, list, sorted, len, d.pieces[back].zmin), back);
            insert_at(list, &len, sorted_slot(&d, list, sorted, len, d.pieces[front].zmin), front);
        }
        st.splits++;
    }
    rc = 0;
out:
    for (int i = 0; i < d.npieces; i++) free(d.pieces[i].v);
    free(d.pieces);
    free(d.clips);
    free(d.planes);
    free(list);
    if (stats) *stats = st;
    return rc;
}

/* The course API's painter: the face's colour at the pixel centres of its
 * image that the piece keeps, depth taken on the face's own plane. */
typedef struct paint_ctx {
    softgl_image *img;
    const softgl_polygon3 *face;
    sgl_course_plane plane;
    const sgl_hsr_cuts *cuts;
} paint_ctx;

static void paint_span(void *user, int y, int x0, int x1)
{
    paint_ctx *c = user;
    for (int x = x0; x < x1; x++) {
        double px = x + 0.5, py = y + 0.5, pz = sgl_course_plane_z(&c->plane, px, py);
        if (sgl_hsr_cuts_keep(c->cuts, px, py, pz)) sgl_course_pixel_put(c->img, x, y, c->face->colour);
    }
}

typedef struct image_painter {
    softgl_image *img;
    const softgl_polygon3 *polys;
} image_painter;

static int paint_into_image(void *user, int face, const sgl_hsr_cuts *cuts)
{
    image_painter *ip = user;
    const softgl_polygon3 *f = &ip->polys[face];
    paint_ctx c = {ip->img, f, sgl_course_face_plane(f->v, f->n), cuts};
    softgl_vec2 *v2 = sgl_course_face_project(f->v, f->n);
    long r = v2 ? sgl_course_scan_polygon(v2, f->n, ip->img->width, ip->img->height, paint_span, &c) : -1;
    free(v2);
    return r < 0 ? -1 : 0;
}

SGL_EXPORT int softgl_hsr_depth_sort(softgl_image *img, const softgl_polygon3 *polys, int n,
                                     softgl_depth_sort_stats *stats)
{
    image_painter ip = {img, polys};
    return sgl_hsr_depth_sort_run(polys, n, paint_into_image, &ip, stats);
}
