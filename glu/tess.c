/*
 * softgl GLU — the polygon tessellator (GLU 1.3 specification §5).
 *
 * gluTessEndPolygon runs these stages on the collected contours:
 *  1. project every vertex onto the plane perpendicular to the tessellation
 *     normal (given by gluTessNormal, else Newell's normal of the input);
 *  2. make the contours a planar graph: merge coincident vertices, split every
 *     edge where another edge crosses it or a vertex lies on it (crossings get
 *     a new vertex from the COMBINE callback), merge overlapping edges and sum
 *     their directions;
 *  3. classify: the winding number on both sides of every edge (ray casting,
 *     §5.3 "winding number") and the winding rule decide which edges bound the
 *     region; they are kept oriented with the region on their left;
 *  4. GLU_TESS_BOUNDARY_ONLY: emit the boundary loops as GL_LINE_LOOPs;
 *     otherwise a top-to-bottom sweep line splits the region into y-monotone
 *     pieces (adding diagonals at split and merge vertices, the classic
 *     monotone-decomposition sweep, with per-interval helpers so that any
 *     number of boundary loops may meet at a vertex), the pieces are walked as
 *     faces of the planar graph (half-edges ordered by exact angular
 *     comparisons, not atan2) and each is cut into triangles by the monotone
 *     stack algorithm (ear clipping only as a fallback), emitted as
 *     GL_TRIANGLES with edge flags marking boundary edges.
 * All stages are bounded loops over finite arrays; degenerate input produces
 * fewer (or no) triangles, never a hang.
 */
#include "glu_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


typedef void (GLAPIENTRY *cb_begin)(GLenum);
typedef void (GLAPIENTRY *cb_begin_d)(GLenum, void *);
typedef void (GLAPIENTRY *cb_vertex)(void *);
typedef void (GLAPIENTRY *cb_vertex_d)(void *, void *);
typedef void (GLAPIENTRY *cb_end)(void);
typedef void (GLAPIENTRY *cb_end_d)(void *);
typedef void (GLAPIENTRY *cb_error)(GLenum);
typedef void (GLAPIENTRY *cb_error_d)(GLenum, void *);
typedef void (GLAPIENTRY *cb_edge)(GLboolean);
typedef void (GLAPIENTRY *cb_edge_d)(GLboolean, void *);
typedef void (GLAPIENTRY *cb_combine)(GLdouble[3], void *[4], GLfloat[4], void **);
typedef void (GLAPIENTRY *cb_combine_d)(GLdouble[3], void *[4], GLfloat[4], void **, void *);

typedef struct {
    double xyz[3];
    void *data;
    double x, y;     /* projected */
    int contour;
} tvert;

enum { ST_IDLE, ST_POLYGON, ST_CONTOUR };

struct GLUtesselator {
    int state;
    void *poly_data;
    double normal[3];
    GLenum winding;
    GLboolean boundary_only;
    double tolerance;
    cb_begin begin; cb_begin_d begin_d;
    cb_vertex vertex; cb_vertex_d vertex_d;
    cb_end end; cb_end_d end_d;
    cb_error error; cb_error_d error_d;
    cb_edge edge; cb_edge_d edge_d;
    cb_combine combine; cb_combine_d combine_d;
    tvert *v;
    int nv, capv;
    int ncontours;
    int *cstart;     /* first vertex of each contour */
    int capc;
};

/* ------------------------------------------------------------- callbacks */

static void t_error(GLUtesselator *t, GLenum e)
{
    if (t->error_d)
        t->error_d(e, t->poly_data);
    else if (t->error)
        t->error(e);
}
static void t_begin(GLUtesselator *t, GLenum p)
{
    if (t->begin_d) t->begin_d(p, t->poly_data);
    else if (t->begin) t->begin(p);
}
static void t_vertex(GLUtesselator *t, void *d)
{
    if (t->vertex_d) t->vertex_d(d, t->poly_data);
    else if (t->vertex) t->vertex(d);
}
static void t_end(GLUtesselator *t)
{
    if (t->end_d) t->end_d(t->poly_data);
    else if (t->end) t->end();
}
static int t_has_edge(GLUtesselator *t) { return t->edge_d || t->edge; }
static void t_edge(GLUtesselator *t, GLboolean f)
{
    if (t->edge_d) t->edge_d(f, t->poly_data);
    else if (t->edge) t->edge(f);
}
static int t_combine(GLUtesselator *t, double xyz[3], void *d[4], float w[4], void **out)
{
    *out = NULL;
    if (t->combine_d)
        t->combine_d(xyz, d, w, out, t->poly_data);
    else if (t->combine)
        t->combine(xyz, d, w, out);
    else
        return 0;
    return 1;
}

/* ------------------------------------------------------------ object / API */

GLUAPI GLUtesselator *GLAPIENTRY gluNewTess(void)
{
    GLUtesselator *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->winding = GLU_TESS_WINDING_ODD;
    t->boundary_only = GL_FALSE;
    t->tolerance = 0.0;
    return t;
}

static void reset_input(GLUtesselator *t)
{
    t->nv = 0;
    t->ncontours = 0;
}

GLUAPI void GLAPIENTRY gluDeleteTess(GLUtesselator *t)
{
    if (!t)
        return;
    free(t->v);
    free(t->cstart);
    free(t);
}

GLUAPI void GLAPIENTRY gluTessProperty(GLUtesselator *t, GLenum which, GLdouble value)
{
    if (!t)
        return;
    switch (which) {
    case GLU_TESS_WINDING_RULE: {
        GLenum r = (GLenum)value;
        if ((double)r != value || r < GLU_TESS_WINDING_ODD || r > GLU_TESS_WINDING_ABS_GEQ_TWO) {
            t_error(t, GLU_INVALID_VALUE);
            return;
        }
        t->winding = r;
        return;
    }
    case GLU_TESS_BOUNDARY_ONLY:
        t->boundary_only = value != 0.0;
        return;
    case GLU_TESS_TOLERANCE:
        if (!(value >= 0.0 && value <= 1.0)) {
            t_error(t, GLU_INVALID_VALUE);
            return;
        }
        /* A hint only (§5.4): coincident vertices are merged exactly. */
        t->tolerance = value;
        return;
    default:
        t_error(t, GLU_INVALID_ENUM);
    }
}

GLUAPI void GLAPIENTRY gluGetTessProperty(GLUtesselator *t, GLenum which, GLdouble *value)
{
    if (!t || !value)
        return;
    switch (which) {
    case GLU_TESS_WINDING_RULE: *value = t->winding; break;
    case GLU_TESS_BOUNDARY_ONLY: *value = t->boundary_only; break;
    case GLU_TESS_TOLERANCE: *value = t->tolerance; break;
    default: *value = 0.0; t_error(t, GLU_INVALID_ENUM); break;
    }
}

GLUAPI void GLAPIENTRY gluTessNormal(GLUtesselator *t, GLdouble x, GLdouble y, GLdouble z)
{
    if (!t)
        return;
    t->normal[0] = x;
    t->normal[1] = y;
    t->normal[2] = z;
}

GLUAPI void GLAPIENTRY gluTessCallback(GLUtesselator *t, GLenum which, _GLUfuncptr fn)
{
    if (!t)
        return;
    switch (which) {
    case GLU_TESS_BEGIN: t->begin = (cb_begin)fn; break;
    case GLU_TESS_BEGIN_DATA: t->begin_d = (cb_begin_d)fn; break;
    case GLU_TESS_VERTEX: t->vertex = (cb_vertex)fn; break;
    case GLU_TESS_VERTEX_DATA: t->vertex_d = (cb_vertex_d)fn; break;
    case GLU_TESS_END: t->end = (cb_end)fn; break;
    case GLU_TESS_END_DATA: t->end_d = (cb_end_d)fn; break;
    case GLU_TESS_ERROR: t->error = (cb_error)fn; break;
    case GLU_TESS_ERROR_DATA: t->error_d = (cb_error_d)fn; break;
    case GLU_TESS_EDGE_FLAG: t->edge = (cb_edge)fn; break;
    case GLU_TESS_EDGE_FLAG_DATA: t->edge_d = (cb_edge_d)fn; break;
    case GLU_TESS_COMBINE: t->combine = (cb_combine)fn; break;
    case GLU_TESS_COMBINE_DATA: t->combine_d = (cb_combine_d)fn; break;
    default: t_error(t, GLU_INVALID_ENUM); break;
    }
}

static void end_contour_internal(GLUtesselator *t) { t->state = ST_POLYGON; }

GLUAPI void GLAPIENTRY gluTessBeginPolygon(GLUtesselator *t, GLvoid *data)
{
    if (!t)
        return;
    if (t->state != ST_IDLE) {
        /* §5.6: a missing gluTessEndPolygon; the old polygon is dropped. */
        t_error(t, GLU_TESS_MISSING_END_POLYGON);
    }
    reset_input(t);
    t->poly_data = data;
    t->state = ST_POLYGON;
}

static int begin_contour_internal(GLUtesselator *t)
{
    if (t->ncontours == t->capc) {
        int nc = t->capc ? t->capc * 2 : 8;
        int *p = realloc(t->cstart, (size_t)nc * sizeof *p);
        if (!p) {
            t_error(t, GLU_OUT_OF_MEMORY);
            return 0;
        }
        t->cstart = p;
        t->capc = nc;
    }
    t->cstart[t->ncontours++] = t->nv;
    t->state = ST_CONTOUR;
    return 1;
}

GLUAPI void GLAPIENTRY gluTessBeginContour(GLUtesselator *t)
{
    if (!t)
        return;
    if (t->state == ST_IDLE) {
        t_error(t, GLU_TESS_MISSING_BEGIN_POLYGON);
        gluTessBeginPolygon(t, NULL);
    } else if (t->state == ST_CONTOUR) {
        t_error(t, GLU_TESS_MISSING_END_CONTOUR);
        end_contour_internal(t);
    }
    begin_contour_internal(t);
}

GLUAPI void GLAPIENTRY gluTessVertex(GLUtesselator *t, GLdouble *loc, GLvoid *data)
{
    if (!t || !loc)
        return;
    if (t->state != ST_CONTOUR) {
        t_error(t, GLU_TESS_MISSING_BEGIN_CONTOUR);
        if (t->state == ST_IDLE)
            gluTessBeginPolygon(t, NULL);
        if (!begin_contour_internal(t))
            return;
    }
    if (t->nv == t->capv) {
        int nc = t->capv ? t->capv * 2 : 64;
        tvert *p = realloc(t->v, (size_t)nc * sizeof *p);
        if (!p) {
            t_error(t, GLU_OUT_OF_MEMORY);
            return;
        }
        t->v = p;
        t->capv = nc;
    }
    tvert *v = &t->v[t->nv++];
    int big = 0;
    for (int i = 0; i < 3; i++) {
        double c = loc[i];
        if (!(c >= -GLU_TESS_MAX_COORD)) { c = -GLU_TESS_MAX_COORD; big = 1; }
        if (c > GLU_TESS_MAX_COORD) { c = GLU_TESS_MAX_COORD; big = 1; }
        v->xyz[i] = c;
    }
    if (big)
        t_error(t, GLU_TESS_COORD_TOO_LARGE);
    v->data = data;
    v->contour = t->ncontours - 1;
}

GLUAPI void GLAPIENTRY gluTessEndContour(GLUtesselator *t)
{
    if (!t)
        return;
    if (t->state != ST_CONTOUR) {
        t_error(t, GLU_TESS_MISSING_BEGIN_CONTOUR);
        return;
    }
    end_contour_internal(t);
}

static void tessellate(GLUtesselator *t);

GLUAPI void GLAPIENTRY gluTessEndPolygon(GLUtesselator *t)
{
    if (!t)
        return;
    if (t->state == ST_IDLE) {
        t_error(t, GLU_TESS_MISSING_BEGIN_POLYGON);
        return;
    }
    if (t->state == ST_CONTOUR) {
        t_error(t, GLU_TESS_MISSING_END_CONTOUR);
        end_contour_internal(t);
    }
    tessellate(t);
    reset_input(t);
    t->state = ST_IDLE;
}

/* Obsolete GLU 1.1 interface (§5.7). */
GLUAPI void GLAPIENTRY gluBeginPolygon(GLUtesselator *t)
{
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
}

GLUAPI void GLAPIENTRY gluNextContour(GLUtesselator *t, GLenum type)
{
    (void)type;   /* contour type hints are ignored, as §5.7 allows */
    if (!t)
        return;
    if (t->state == ST_CONTOUR)
        gluTessEndContour(t);
    gluTessBeginContour(t);
}

GLUAPI void GLAPIENTRY gluEndPolygon(GLUtesselator *t)
{
    if (t && t->state == ST_CONTOUR)
        gluTessEndContour(t);
    gluTessEndPolygon(t);
}

/* ================================================================ geometry */

typedef struct { int a, b; int w; } tedge;      /* w: net traversals a -> b */

typedef struct {
    GLUtesselator *t;
    tvert *v;          /* all vertices: input (merged) + combined */
    int nv, capv;
    tedge *e;
    int ne, cape;
    int failed;
    double snap_eps;   /* crossings this close to a vertex reuse it */
} graph;

/* Twice the signed area of abc.  In long double (64-bit mantissa on x86):
 * the differences of nearby doubles are then exact and the sign is right for
 * the nearly collinear triples that crossings on one edge produce. */
static double orient(const tvert *a, const tvert *b, const tvert *c)
{
    long double bx = (long double)b->x - a->x, by = (long double)b->y - a->y;
    long double cx = (long double)c->x - a->x, cy = (long double)c->y - a->y;
    return (double)(bx * cy - by * cx);
}

static int g_add_vertex(graph *g, const tvert *src)
{
    if (g->nv == g->capv) {
        int nc = g->capv ? g->capv * 2 : 64;
        tvert *p = realloc(g->v, (size_t)nc * sizeof *p);
        if (!p) { g->failed = 1; return -1; }
        g->v = p;
        g->capv = nc;
    }
    g->v[g->nv] = *src;
    return g->nv++;
}

static int g_add_edge(graph *g, int a, int b, int w)
{
    if (a == b || w == 0)
        return 0;
    if (g->ne == g->cape) {
        int nc = g->cape ? g->cape * 2 : 64;
        tedge *p = realloc(g->e, (size_t)nc * sizeof *p);
        if (!p) { g->failed = 1; return 0; }
        g->e = p;
        g->cape = nc;
    }
    g->e[g->ne].a = a;
    g->e[g->ne].b = b;
    g->e[g->ne].w = w;
    g->ne++;
    return 1;
}

static int same_pos(const tvert *a, const tvert *b) { return a->x == b->x && a->y == b->y; }

/* Strictly inside segment ab's bounding box along its dominant direction. */
static int strictly_between(const tvert *a, const tvert *b, const tvert *p)
{
    if (fabs(b->x - a->x) >= fabs(b->y - a->y))
        return (p->x - a->x) * (p->x - b->x) < 0;
    return (p->y - a->y) * (p->y - b->y) < 0;
}

/* Split edge i at vertex p (which lies on it). */
static void split_edge(graph *g, int i, int p)
{
    tedge e = g->e[i];
    g->e[i].b = p;
    g_add_edge(g, p, e.b, e.w);
}

/* Stage 2: planar graph.  Returns 0 when a crossing needed a COMBINE callback
 * that is missing. */
static int make_planar(graph *g)
{
    /* Bounded work: each split adds an edge; stop adding beyond a generous cap
     * so that pathological rounding can never loop forever. */
    long budget = 64L * g->ne * g->ne + 4096;
    int changed = 1, ok = 1;
    while (changed && budget > 0 && !g->failed) {
        changed = 0;
        for (int i = 0; i < g->ne && budget > 0; i++) {
            for (int j = i + 1; j < g->ne && budget > 0; j++) {
                budget--;
                tedge *ei = &g->e[i], *ej = &g->e[j];
                int a = ei->a, b = ei->b, c = ej->a, d = ej->b;
                tvert *A = &g->v[a], *B = &g->v[b], *C = &g->v[c], *D = &g->v[d];
                double o1 = orient(A, B, C), o2 = orient(A, B, D);
                double o3 = orient(C, D, A), o4 = orient(C, D, B);
                /* A vertex of one edge lying inside the other edge. */
                int cand[4][2] = { { c, i }, { d, i }, { a, j }, { b, j } };
                double os[4] = { o1, o2, o3, o4 };
                int did = 0;
                for (int k = 0; k < 4 && !did; k++) {
                    int p = cand[k][0], ed = cand[k][1];
                    tedge *E = &g->e[ed];
                    /* Within snap_eps of the edge counts as on it: input
                     * meant to be collinear (decimal coordinates) is rarely
                     * exactly collinear in binary, and treating such a vertex
                     * as a crossing would create slivers and dangling
                     * vertices.  Splitting bends the edge by at most snap_eps. */
                    const tvert *EA = &g->v[E->a], *EB = &g->v[E->b];
                    double elen = hypot(EB->x - EA->x, EB->y - EA->y);
                    if (fabs(os[k]) <= g->snap_eps * elen && p != E->a && p != E->b &&
                        strictly_between(&g->v[E->a], &g->v[E->b], &g->v[p])) {
                        split_edge(g, ed, p);
                        did = 1;
                    }
                }
                if (did) {
                    changed = 1;
                    continue;
                }
                if (a == c || a == d || b == c || b == d)
                    continue;
                if (!((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)))
                    continue;
                if (!((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
                    continue;
                /* Proper crossing: new vertex via COMBINE (§5.3). */
                double s = o3 / (o3 - o4);      /* along AB */
                double u = o1 / (o1 - o2);      /* along CD */
                tvert P;
                memset(&P, 0, sizeof P);
                P.x = A->x + s * (B->x - A->x);
                P.y = A->y + s * (B->y - A->y);
                /* A crossing on a horizontal or vertical edge lies exactly on
                 * it (grids, rectangles): computed along the other edge it
                 * would be off by rounding and leave zero-area slivers. */
                if (C->y == D->y) P.y = C->y;
                if (C->x == D->x) P.x = C->x;
                for (int k = 0; k < 3; k++)
                    P.xyz[k] = 0.5 * ((A->xyz[k] + s * (B->xyz[k] - A->xyz[k])) +
                                      (C->xyz[k] + u * (D->xyz[k] - C->xyz[k])));
                P.contour = -1;
                /* Several edges crossing at one point give crossings that
                 * differ in the last bits; reuse a vertex that close instead
                 * of creating slivers. */
                int snap = -1;
                for (int k = 0; k < g->nv && snap < 0; k++)
                    if (fabs(g->v[k].x - P.x) <= g->snap_eps && fabs(g->v[k].y - P.y) <= g->snap_eps)
                        snap = k;
                int pi;
                if (snap >= 0) {
                    pi = snap;
                } else {
                    void *data[4] = { A->data, B->data, C->data, D->data };
                    float w[4] = { (float)(0.5 * (1 - s)), (float)(0.5 * s),
                                   (float)(0.5 * (1 - u)), (float)(0.5 * u) };
                    if (!t_combine(g->t, P.xyz, data, w, &P.data)) {
                        t_error(g->t, GLU_TESS_NEED_COMBINE_CALLBACK);
                        ok = 0;
                        return ok;
                    }
                    pi = g_add_vertex(g, &P);
                    if (pi < 0)
                        return 0;
                }
                if (pi != a && pi != b)
                    split_edge(g, i, pi);
                if (pi != c && pi != d)
                    split_edge(g, j, pi);
                changed = 1;
            }
        }
    }
    return ok && !g->failed;
}

static int cmp_edge(const void *pa, const void *pb)
{
    const tedge *a = pa, *b = pb;
    if (a->a != b->a) return a->a < b->a ? -1 : 1;
    if (a->b != b->b) return a->b < b->b ? -1 : 1;
    return 0;
}

/* Overlapping edges (same two vertices) become one, with summed direction. */
static void merge_edges(graph *g)
{
    for (int i = 0; i < g->ne; i++)
        if (g->e[i].a > g->e[i].b) {
            int x = g->e[i].a;
            g->e[i].a = g->e[i].b;
            g->e[i].b = x;
            g->e[i].w = -g->e[i].w;
        }
    if (g->ne == 0)
        return;
    qsort(g->e, (size_t)g->ne, sizeof *g->e, cmp_edge);
    int n = 0;
    for (int i = 0; i < g->ne; i++) {
        if (n > 0 && g->e[n - 1].a == g->e[i].a && g->e[n - 1].b == g->e[i].b)
            g->e[n - 1].w += g->e[i].w;
        else
            g->e[n++] = g->e[i];
    }
    int m = 0;
    for (int i = 0; i < n; i++)
        if (g->e[i].w != 0)
            g->e[m++] = g->e[i];
    g->ne = m;
}

static int rule_inside(GLenum rule, int w)
{
    switch (rule) {
    case GLU_TESS_WINDING_ODD: return (w & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return w != 0;
    case GLU_TESS_WINDING_POSITIVE: return w > 0;
    case GLU_TESS_WINDING_NEGATIVE: return w < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return w >= 2 || w <= -2;
    default: return 0;
    }
}

/* Coordinates of vertex p in the frame used for edge classification: the
 * identity, or rotated by -90 degrees, (x, y) -> (y, -x), chosen so that the
 * edge is steeper than 45 degrees in it.  A rotation changes no winding
 * number. */
static void frame(const tvert *p, int rot, double *X, double *Y)
{
    if (rot) { *X = p->y; *Y = -p->x; }
    else { *X = p->x; *Y = p->y; }
}

/* Winding number just to the +X side of the midpoint of edge k (frame rot),
 * from a ray towards +X with the half-open crossing rule.  Because the edge
 * is steep in this frame, the midpoint's Y lies strictly between the
 * endpoints' Y, so the ray meets edge k in its interior only. */
static int winding_beside(const graph *g, int k, int rot)
{
    double ax, ay, bx, by;
    frame(&g->v[g->e[k].a], rot, &ax, &ay);
    frame(&g->v[g->e[k].b], rot, &bx, &by);
    double y0 = 0.5 * (ay + by);
    double x0 = ax + (y0 - ay) * (bx - ax) / (by - ay);
    int w = 0;
    for (int i = 0; i < g->ne; i++) {
        if (i == k)
            continue;
        double px, py, qx, qy;
        frame(&g->v[g->e[i].a], rot, &px, &py);
        frame(&g->v[g->e[i].b], rot, &qx, &qy);
        int up = py <= y0 && qy > y0, down = qy <= y0 && py > y0;
        if (!up && !down)
            continue;
        double xc = px + (y0 - py) * (qx - px) / (qy - py);
        if (xc > x0)
            w += up ? g->e[i].w : -g->e[i].w;
    }
    return w;
}

/* =========================================================== triangulation */

typedef struct { int from, to; int boundary; int interior; int next; int used; } hedge;

typedef struct {
    graph *g;
    int *bfrom, *bto;   /* boundary edges, region on the left */
    int nb;
    int (*diag)[2];
    int ndiag, capdiag;
} region;

/* Sweep order: from top to bottom, ties left to right. */
static int above(const tvert *p, const tvert *q)
{
    return p->y > q->y || (p->y == q->y && p->x < q->x);
}


static void add_diag(region *r, int a, int b)
{
    if (a == b || same_pos(&r->g->v[a], &r->g->v[b]))
        return;
    for (int e = 0; e < r->nb; e++)         /* never double a boundary edge */
        if ((r->bfrom[e] == a && r->bto[e] == b) || (r->bfrom[e] == b && r->bto[e] == a))
            return;
    for (int d = 0; d < r->ndiag; d++)      /* one diagonal may be found twice */
        if ((r->diag[d][0] == a && r->diag[d][1] == b) || (r->diag[d][0] == b && r->diag[d][1] == a))
            return;
    if (r->ndiag == r->capdiag) {
        int nc = r->capdiag ? r->capdiag * 2 : 32;
        int (*p)[2] = realloc(r->diag, (size_t)nc * sizeof *p);
        if (!p) { r->g->failed = 1; return; }
        r->diag = p;
        r->capdiag = nc;
    }
    r->diag[r->ndiag][0] = a;
    r->diag[r->ndiag][1] = b;
    r->ndiag++;
}

static const graph *sort_graph;
/* Angular order of the directions from -> a and from -> b, counter-clockwise
 * from angle -pi (exclusive) to pi, without atan2: its rounding ties or swaps
 * nearly parallel directions (edges through almost collinear crossings),
 * which breaks the face structure.  Half-plane first, then the sign of the
 * cross product.  <0: a first, >0: b first, 0: the same direction. */
static int dir_half(double dx, double dy) { return dy > 0 || (dy == 0 && dx < 0); }
static int dir_cmp(const graph *g, int from, int a, int b)
{
    double ax = g->v[a].x - g->v[from].x, ay = g->v[a].y - g->v[from].y;
    double bx = g->v[b].x - g->v[from].x, by = g->v[b].y - g->v[from].y;
    int ha = dir_half(ax, ay), hb = dir_half(bx, by);
    if (ha != hb)
        return ha - hb;
    double c = ax * by - ay * bx;
    return c > 0 ? -1 : c < 0 ? 1 : 0;
}

/* Of the directions v -> a and v -> b, which comes first turning clockwise
 * from v -> back (<0: a, >0: b). */
static int cw_from_cmp(const graph *g, int v, int back, int a, int b)
{
    int ca = dir_cmp(g, v, a, back) < 0 ? 0 : 1;   /* 0: a lies below back's angle */
    int cb = dir_cmp(g, v, b, back) < 0 ? 0 : 1;
    if (ca != cb)
        return ca - cb;
    return -dir_cmp(g, v, a, b);                   /* the larger angle first */
}

/* Monotone decomposition sweep (diagonals at split and merge vertices), in
 * the form that allows any number of boundary edges at one vertex (several
 * boundary loops may touch there).
 *
 * Vertices are visited top to bottom (above(): ties left to right, which is
 * a symbolic tilt that makes horizontal edges run "downwards" to the right).
 * The active list holds the boundary edges crossing the sweep line, left to
 * right.  Every active edge bounds the region on exactly one side, so the
 * intervals between consecutive active edges alternate outside / inside; the
 * interval right of edge e is inside iff e runs downwards (the region lies
 * left of every boundary edge).  Each inside interval remembers its helper:
 * the lowest vertex seen on it, and whether that vertex closed an interval
 * from below (a "merge").  At vertex v with upper edges U (ending at v) and
 * lower edges D (starting at v):
 *  - U empty: v lies inside an interval or outside.  Inside, v is a split
 *    vertex and gets a diagonal to the interval's helper;
 *  - U not empty: each inside interval touching v from above whose helper is
 *    a merge vertex gets a diagonal from v to it;
 *  then U is replaced by D in the active list; the interval left of v gets
 *  helper v, a merge when D is empty (its two neighbours join below v).
 * This is the textbook sweep with per-interval helpers; a face of the result
 * has neither split nor merge vertices and so is y-monotone. */
static int sweep_top(const graph *g, const region *r, int e)
{
    return above(&g->v[r->bfrom[e]], &g->v[r->bto[e]]) ? r->bfrom[e] : r->bto[e];
}

static int sweep_bot(const graph *g, const region *r, int e)
{
    return above(&g->v[r->bfrom[e]], &g->v[r->bto[e]]) ? r->bto[e] : r->bfrom[e];
}

static int cmp_vert_sweep(const void *pa, const void *pb)
{
    int a = *(const int *)pa, b = *(const int *)pb;
    if (above(&sort_graph->v[a], &sort_graph->v[b])) return -1;
    if (above(&sort_graph->v[b], &sort_graph->v[a])) return 1;
    return (a > b) - (a < b);
}

static void monotone_diagonals(region *r)
{
    graph *g = r->g;
    int nb = r->nb;
    if (nb == 0)
        return;
    int *verts = malloc((size_t)2 * nb * sizeof *verts);
    int *act = malloc(((size_t)nb + 1) * sizeof *act);
    int *helper = malloc((size_t)nb * sizeof *helper);
    char *hmerge = malloc((size_t)nb);
    int *lower = malloc((size_t)nb * sizeof *lower);
    int *lang = malloc((size_t)nb * sizeof *lang);     /* far end of lower[] */
    int *first = malloc(((size_t)g->nv + 1) * sizeof *first);
    int *nextl = malloc((size_t)nb * sizeof *nextl);
    if (!verts || !act || !helper || !hmerge || !lower || !lang || !first || !nextl) {
        g->failed = 1;
        goto out;
    }
    /* lower edges of each vertex, as linked lists */
    for (int v = 0; v <= g->nv; v++)
        first[v] = -1;
    int nvert = 0;
    for (int e = 0; e < nb; e++) {
        int t = sweep_top(g, r, e);
        if (first[t] == -1)
            verts[nvert++] = t;
        nextl[e] = first[t] >= 0 ? first[t] : -1;
        first[t] = e;
    }
    /* vertices that only end edges */
    for (int e = 0; e < nb; e++) {
        int b = sweep_bot(g, r, e);
        if (first[b] == -1) {
            first[b] = -2;      /* seen, no lower edges */
            verts[nvert++] = b;
        }
    }
    sort_graph = g;
    qsort(verts, (size_t)nvert, sizeof *verts, cmp_vert_sweep);
    int nact = 0;
    for (int k = 0; k < nvert; k++) {
        int v = verts[k];
        const tvert *V = &g->v[v];
        /* upper edges: active edges ending at v */
        int i0 = -1, i1 = -1;
        for (int i = 0; i < nact; i++)
            if (sweep_bot(g, r, act[i]) == v) {
                if (i0 < 0) i0 = i;
                i1 = i;
            }
        /* lower edges, left to right (angles in (-pi, 0]) */
        int nl = 0;
        for (int e = first[v] >= 0 ? first[v] : -1; e >= 0; e = nextl[e]) {
            int o = r->bfrom[e] == v ? r->bto[e] : r->bfrom[e];
            int j = nl++;
            while (j > 0 && dir_cmp(g, v, lang[j - 1], o) > 0) {
                lang[j] = lang[j - 1];
                lower[j] = lower[j - 1];
                j--;
            }
            lang[j] = o;
            lower[j] = e;
        }
        int pos;
        if (i0 < 0) {
            /* insertion point: the number of active edges left of v */
            pos = 0;
            for (int i = 0; i < nact; i++) {
                int e = act[i];
                if (orient(&g->v[sweep_top(g, r, e)], &g->v[sweep_bot(g, r, e)], V) > 0)
                    pos++;
            }
            if (pos > 0) {
                int L = act[pos - 1];
                if (r->bfrom[L] == sweep_top(g, r, L) && helper[L] >= 0) {
                    add_diag(r, v, helper[L]);     /* split vertex */
                    helper[L] = v;
                    hmerge[L] = 0;
                }
            }
        } else {
            int lo = i0 > 0 ? i0 - 1 : i0;
            for (int i = lo; i <= i1; i++) {
                int e = act[i];
                if (r->bfrom[e] == sweep_top(g, r, e) && helper[e] >= 0 && hmerge[e])
                    add_diag(r, v, helper[e]);
            }
            /* remove the upper edges (all of them, even if not contiguous) */
            int m = 0;
            for (int i = 0; i < nact; i++)
                if (sweep_bot(g, r, act[i]) != v)
                    act[m++] = act[i];
            nact = m;
            pos = i0;
            if (pos > nact)
                pos = nact;
            if (pos > 0) {
                helper[act[pos - 1]] = v;
                hmerge[act[pos - 1]] = (char)(nl == 0);
            }
        }
        memmove(act + pos + nl, act + pos, (size_t)(nact - pos) * sizeof *act);
        for (int j = 0; j < nl; j++) {
            act[pos + j] = lower[j];
            helper[lower[j]] = v;
            hmerge[lower[j]] = 0;
        }
        nact += nl;
    }
out:
    free(verts);
    free(act);
    free(helper);
    free(hmerge);
    free(lower);
    free(lang);
    free(first);
    free(nextl);
}

typedef struct {
    GLUtesselator *t;
    graph *g;
    GLboolean last_flag;
    int started;
    int ntri;
} emitter;

static void emit_vertex(emitter *em, int v, GLboolean flag)
{
    if (!em->started) {
        t_begin(em->t, GL_TRIANGLES);
        em->started = 1;
        em->last_flag = !flag;
    }
    if (t_has_edge(em->t) && flag != em->last_flag) {
        t_edge(em->t, flag);
        em->last_flag = flag;
    }
    t_vertex(em->t, em->g->v[v].data);
}

/* Triangulation of one y-monotone face (the textbook stack algorithm, in the
 * sweep order of above()).  ids/bnd as for clip_face, counter-clockwise.
 * Every triangle edge is either a face edge (keeping its boundary flag) or a
 * chord between two face vertices, so a collinear vertex on the boundary is
 * never covered by a triangle edge that also spans an interior chord, which
 * keeps the edge flags exact.  Returns 0 (emitting nothing) if the face is
 * not monotone after all (rounding), so that the caller can fall back. */
static void emit_tri_pos(emitter *em, const int *ids, const int *bnd, int n, int a, int b, int c)
{
    emit_vertex(em, ids[a], (GLboolean)(b == (a + 1) % n && bnd[a]));
    emit_vertex(em, ids[b], (GLboolean)(c == (b + 1) % n && bnd[b]));
    emit_vertex(em, ids[c], (GLboolean)(a == (c + 1) % n && bnd[c]));
    em->ntri++;
}

static int monotone_face(emitter *em, const int *ids, const int *bnd, int n)
{
    const graph *g = em->g;
    int top = 0, bot = 0;
    for (int i = 1; i < n; i++) {
        if (above(&g->v[ids[i]], &g->v[ids[top]])) top = i;
        if (above(&g->v[ids[bot]], &g->v[ids[i]])) bot = i;
    }
    /* forward from top to bottom: the left chain, going down; forward from
     * bottom to top: the right chain, going up */
    for (int i = top; i != bot; i = (i + 1) % n)
        if (!above(&g->v[ids[i]], &g->v[ids[(i + 1) % n]]))
            return 0;
    for (int i = bot; i != top; i = (i + 1) % n)
        if (!above(&g->v[ids[(i + 1) % n]], &g->v[ids[i]]))
            return 0;
    int *u = malloc((size_t)n * 2 * sizeof *u);   /* positions, sweep order */
    if (!u)
        return 0;
    int *st = u + n;
    int l = (top + 1) % n, r = (top + n - 1) % n, k = 0;
    u[k++] = top;
    while (l != bot || r != bot) {
        if (l == bot) { u[k++] = r; r = (r + n - 1) % n; }
        else if (r == bot) { u[k++] = l; l = (l + 1) % n; }
        else if (above(&g->v[ids[l]], &g->v[ids[r]])) { u[k++] = l; l = (l + 1) % n; }
        else { u[k++] = r; r = (r + n - 1) % n; }
    }
    u[k++] = bot;
#define ON_LEFT(p) ((((p) - top + n) % n) < ((bot - top + n) % n))
    int ns = 0;
    st[ns++] = u[0];
    st[ns++] = u[1];
    for (int j = 2; j < n - 1; j++) {
        int p = u[j];
        int pl = ON_LEFT(p);
        if (pl != ON_LEFT(st[ns - 1])) {
            /* opposite chain: fan from p to the whole stack */
            int sl = ON_LEFT(st[ns - 1]);
            for (int q = 0; q + 1 < ns; q++) {
                if (sl) emit_tri_pos(em, ids, bnd, n, st[q], st[q + 1], p);
                else emit_tri_pos(em, ids, bnd, n, p, st[q + 1], st[q]);
            }
            int last = st[ns - 1];
            ns = 0;
            st[ns++] = last;
            st[ns++] = p;
        } else {
            int last = st[--ns];
            while (ns > 0) {
                int s = st[ns - 1];
                const tvert *S = &g->v[ids[s]], *L = &g->v[ids[last]], *P = &g->v[ids[p]];
                double o = pl ? orient(S, L, P) : orient(P, L, S);
                /* Nearly collinear counts as reflex: vertices made by
                 * COMBINE on one input edge are collinear only up to
                 * rounding, and clipping such a flat "ear" would leave a
                 * chord along the boundary beside a zero-area triangle.  (A
                 * chain that folds back keeps the exact sign.) */
                double ls = hypot(L->x - S->x, L->y - S->y), pl2 = hypot(P->x - L->x, P->y - L->y);
                double fwd = (L->x - S->x) * (P->x - L->x) + (L->y - S->y) * (P->y - L->y);
                if (o <= 0 || (fwd > 0 && o <= 1e-10 * ls * pl2))
                    break;
                if (pl) emit_tri_pos(em, ids, bnd, n, s, last, p);
                else emit_tri_pos(em, ids, bnd, n, p, last, s);
                last = s;
                ns--;
            }
            st[ns++] = last;
            st[ns++] = p;
        }
    }
    /* the bottom vertex closes the fan with what is left */
    {
        int p = u[n - 1];
        int sl = ON_LEFT(st[ns - 1]);
        for (int q = 0; q + 1 < ns; q++) {
            if (sl) emit_tri_pos(em, ids, bnd, n, st[q], st[q + 1], p);
            else emit_tri_pos(em, ids, bnd, n, p, st[q + 1], st[q]);
        }
    }
#undef ON_LEFT
    free(u);
    return 1;
}

/* Ear clipping of one face (a simple, y-monotone polygon, counter-clockwise)
 * of the decomposed region.  ids: vertex indices; bnd[i]: edge ids[i] ->
 * ids[i+1] lies on the region's boundary. */
static void clip_face(emitter *em, int *ids, int *bnd, int n)
{
    graph *g = em->g;
    int guard = 0;
    while (n >= 3 && guard++ < 100000) {
        int found = -1;
        for (int i = 0; i < n && found < 0; i++) {
            int ip = (i + n - 1) % n, in = (i + 1) % n;
            const tvert *A = &g->v[ids[ip]], *B = &g->v[ids[i]], *C = &g->v[ids[in]];
            if (orient(A, B, C) <= 0)
                continue;
            int ok = 1;
            for (int k = 0; k < n && ok; k++) {
                if (k == ip || k == i || k == in)
                    continue;
                const tvert *P = &g->v[ids[k]];
                if (same_pos(P, A) || same_pos(P, B) || same_pos(P, C))
                    continue;
                if (orient(A, B, P) >= 0 && orient(B, C, P) >= 0 && orient(C, A, P) >= 0)
                    ok = 0;
            }
            if (ok)
                found = i;
        }
        if (found < 0) {
            /* Only degenerate (zero-area) ears remain: drop one vertex whose
             * corner is flat, or stop. */
            int flat = -1;
            for (int i = 0; i < n && flat < 0; i++) {
                const tvert *A = &g->v[ids[(i + n - 1) % n]], *B = &g->v[ids[i]],
                            *C = &g->v[ids[(i + 1) % n]];
                if (orient(A, B, C) == 0)
                    flat = i;
            }
            if (flat < 0)
                return;
            found = flat;
            int ip = (found + n - 1) % n;
            bnd[ip] = 0;
        } else {
            int ip = (found + n - 1) % n, in = (found + 1) % n;
            emit_vertex(em, ids[ip], (GLboolean)(bnd[ip] != 0));
            emit_vertex(em, ids[found], (GLboolean)(bnd[found] != 0));
            emit_vertex(em, ids[in], (GLboolean)(n == 3 && bnd[in] != 0));
            em->ntri++;
            bnd[ip] = 0;   /* the new edge ids[ip] -> ids[in] is interior */
        }
        memmove(ids + found, ids + found + 1, (size_t)(n - found - 1) * sizeof *ids);
        memmove(bnd + found, bnd + found + 1, (size_t)(n - found - 1) * sizeof *bnd);
        n--;
    }
}

static const graph *hedge_graph;
static int cmp_hedge_from_ang(const void *pa, const void *pb)
{
    const hedge *a = pa, *b = pb;
    if (a->from != b->from) return a->from < b->from ? -1 : 1;
    int c = dir_cmp(hedge_graph, a->from, a->to, b->to);
    if (c) return c;
    return (a->to > b->to) - (a->to < b->to);
}

/* The tail of the fan emitted for the last triangle needs the exact edge flag
 * of its closing edge (ids[in] -> ids[ip]); mark it interior unless the face
 * is a triangle whose closing edge is a boundary edge. */
static void triangulate(GLUtesselator *t, region *r, emitter *em)
{
    graph *g = r->g;
    monotone_diagonals(r);
    if (g->failed)
        return;
    int nh = 2 * r->nb + 2 * r->ndiag;
    hedge *h = calloc((size_t)nh + 1, sizeof *h);
    int *first = malloc(((size_t)g->nv + 1) * sizeof *first);
    int *ids = malloc(((size_t)nh + 1) * sizeof *ids);
    int *bnd = malloc(((size_t)nh + 1) * sizeof *bnd);
    if (!h || !first || !ids || !bnd) {
        g->failed = 1;
        goto out;
    }
    int k = 0;
    for (int e = 0; e < r->nb; e++) {
        h[k++] = (hedge){ r->bfrom[e], r->bto[e], 1, 1, -1, 0 };
        h[k++] = (hedge){ r->bto[e], r->bfrom[e], 1, 0, -1, 0 };
    }
    for (int d = 0; d < r->ndiag; d++) {
        h[k++] = (hedge){ r->diag[d][0], r->diag[d][1], 0, 1, -1, 0 };
        h[k++] = (hedge){ r->diag[d][1], r->diag[d][0], 0, 1, -1, 0 };
    }
    nh = k;
    hedge_graph = g;
    qsort(h, (size_t)nh, sizeof *h, cmp_hedge_from_ang);
    for (int v = 0; v <= g->nv; v++)
        first[v] = -1;
    for (int i = nh - 1; i >= 0; i--)
        first[h[i].from] = i;
    /* next(u->v) = the outgoing half-edge at v just clockwise of v->u. */
    for (int i = 0; i < nh; i++) {
        int v = h[i].to, u = h[i].from;
        int s = first[v];
        if (s < 0)
            continue;
        int cnt = 0;
        while (s + cnt < nh && h[s + cnt].from == v)
            cnt++;
        int twin = -1;
        for (int c = 0; c < cnt; c++)
            if (h[s + c].to == u) {
                twin = c;
                break;
            }
        if (twin < 0)
            continue;
        h[i].next = s + (twin + cnt - 1) % cnt;
    }
    for (int i = 0; i < nh; i++) {
        if (h[i].used || !h[i].interior)
            continue;
        int n = 0, j = i, ok = 1;
        while (!h[j].used) {
            h[j].used = 1;
            if (!h[j].interior)
                ok = 0;
            ids[n] = h[j].from;
            bnd[n] = h[j].boundary;
            n++;
            j = h[j].next;
            if (j < 0 || n > nh) { ok = 0; break; }
        }
        if (ok && j == i && n >= 3)
            if (!monotone_face(em, ids, bnd, n))
                clip_face(em, ids, bnd, n);
    }
out:
    (void)t;
    free(h);
    free(first);
    free(ids);
    free(bnd);
}

/* Stage 1: normal and projection (§5.1: the normal given by gluTessNormal,
 * otherwise computed so that the input's signed area is positive). */
static void project(GLUtesselator *t, graph *g)
{
    double n[3] = { t->normal[0], t->normal[1], t->normal[2] };
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
        for (int c = 0; c < t->ncontours; c++) {
            int s = t->cstart[c], e = c + 1 < t->ncontours ? t->cstart[c + 1] : t->nv;
            for (int i = s; i < e; i++) {
                const double *p = t->v[i].xyz, *q = t->v[i + 1 < e ? i + 1 : s].xyz;
                n[0] += (p[1] - q[1]) * (p[2] + q[2]);
                n[1] += (p[2] - q[2]) * (p[0] + q[0]);
                n[2] += (p[0] - q[0]) * (p[1] + q[1]);
            }
        }
        if (n[0] == 0 && n[1] == 0 && n[2] == 0)
            n[2] = 1;
    }
    double u[3], v[3];
    int ax = fabs(n[0]) > fabs(n[1]) ? (fabs(n[0]) > fabs(n[2]) ? 0 : 2) : (fabs(n[1]) > fabs(n[2]) ? 1 : 2);
    if (n[(ax + 1) % 3] == 0 && n[(ax + 2) % 3] == 0) {
        /* Axis-aligned normal: keep coordinates exact. */
        memset(u, 0, sizeof u);
        memset(v, 0, sizeof v);
        u[(ax + 1) % 3] = 1;
        v[(ax + 2) % 3] = n[ax] > 0 ? 1 : -1;
    } else {
        double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double nn[3] = { n[0] / len, n[1] / len, n[2] / len };
        double a[3] = { 0, 0, 0 };
        a[ax == 0 ? 1 : 0] = 1;
        u[0] = a[1] * nn[2] - a[2] * nn[1];
        u[1] = a[2] * nn[0] - a[0] * nn[2];
        u[2] = a[0] * nn[1] - a[1] * nn[0];
        double ul = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        for (int i = 0; i < 3; i++) u[i] /= ul;
        v[0] = nn[1] * u[2] - nn[2] * u[1];
        v[1] = nn[2] * u[0] - nn[0] * u[2];
        v[2] = nn[0] * u[1] - nn[1] * u[0];
    }
    for (int i = 0; i < g->nv; i++) {
        const double *p = g->v[i].xyz;
        g->v[i].x = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
        g->v[i].y = p[0] * v[0] + p[1] * v[1] + p[2] * v[2];
    }
}

static int cmp_pos_idx(const void *pa, const void *pb)
{
    const tvert *a = &sort_graph->v[*(const int *)pa], *b = &sort_graph->v[*(const int *)pb];
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    return (*(const int *)pa > *(const int *)pb) - (*(const int *)pa < *(const int *)pb);
}

static void emit_boundary(GLUtesselator *t, graph *g, region *r)
{
    int *used = calloc((size_t)r->nb + 1, sizeof *used);
    if (!used)
        return;
    for (int s = 0; s < r->nb; s++) {
        if (used[s])
            continue;
        t_begin(t, GL_LINE_LOOP);
        int e = s, guard = 0;
        while (!used[e] && guard++ <= r->nb) {
            used[e] = 1;
            t_vertex(t, g->v[r->bfrom[e]].data);
            /* continue with the unused edge leaving our end point that turns
             * most to the right relative to the way back, keeping loops that
             * touch at a vertex apart */
            int v = r->bto[e], best = -1;
            for (int f = 0; f < r->nb; f++) {
                if (used[f] || r->bfrom[f] != v)
                    continue;
                if (best < 0 || cw_from_cmp(g, v, r->bfrom[e], r->bto[f], r->bto[best]) < 0)
                    best = f;
            }
            if (best < 0)
                break;
            e = best;
        }
        t_end(t);
    }
    free(used);
}

static void tessellate(GLUtesselator *t)
{
    if (t->nv == 0)
        return;
    graph g;
    memset(&g, 0, sizeof g);
    g.t = t;
    region r;
    memset(&r, 0, sizeof r);
    r.g = &g;
    int *map = NULL, *idx = NULL;
    g.v = malloc((size_t)t->nv * sizeof *g.v);
    map = malloc((size_t)t->nv * sizeof *map);
    idx = malloc((size_t)t->nv * sizeof *idx);
    if (!g.v || !map || !idx) {
        t_error(t, GLU_OUT_OF_MEMORY);
        goto out;
    }
    g.capv = t->nv;
    memcpy(g.v, t->v, (size_t)t->nv * sizeof *g.v);
    g.nv = t->nv;
    project(t, &g);
    /* Merge vertices at the same projected position (first one wins). */
    sort_graph = &g;
    for (int i = 0; i < g.nv; i++)
        idx[i] = i;
    qsort(idx, (size_t)g.nv, sizeof *idx, cmp_pos_idx);
    for (int i = 0; i < g.nv; i++) {
        int k = idx[i];
        map[k] = (i > 0 && same_pos(&g.v[idx[i - 1]], &g.v[k])) ? map[idx[i - 1]] : k;
    }
    for (int c = 0; c < t->ncontours; c++) {
        int s = t->cstart[c], e = c + 1 < t->ncontours ? t->cstart[c + 1] : t->nv;
        for (int i = s; i < e; i++)
            g_add_edge(&g, map[i], map[i + 1 < e ? i + 1 : s], 1);
    }
    {
        double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
        for (int i = 0; i < g.nv; i++) {
            lo[0] = fmin(lo[0], g.v[i].x); hi[0] = fmax(hi[0], g.v[i].x);
            lo[1] = fmin(lo[1], g.v[i].y); hi[1] = fmax(hi[1], g.v[i].y);
        }
        double ext = fmax(hi[0] - lo[0], hi[1] - lo[1]);
        g.snap_eps = isfinite(ext) ? ext * 1e-11 : 0.0;
    }
    if (g.failed || !make_planar(&g))
        goto out;
    merge_edges(&g);
    r.bfrom = malloc(((size_t)g.ne + 1) * sizeof *r.bfrom);
    r.bto = malloc(((size_t)g.ne + 1) * sizeof *r.bto);
    if (!r.bfrom || !r.bto) {
        t_error(t, GLU_OUT_OF_MEMORY);
        goto out;
    }
    for (int k = 0; k < g.ne; k++) {
        const tvert *A = &g.v[g.e[k].a], *B = &g.v[g.e[k].b];
        int rot = fabs(B->x - A->x) > fabs(B->y - A->y);
        double ax, ay, bx, by;
        frame(A, rot, &ax, &ay);
        frame(B, rot, &bx, &by);
        if (ay == by)
            continue;   /* a zero-length edge after rounding: no area */
        int side = winding_beside(&g, k, rot);
        /* side is the winding on the +X side; the region left of a -> b has
         * winding (right) + w. */
        int wl, wr;
        if (by > ay) { wr = side; wl = side + g.e[k].w; }   /* left is -X */
        else { wl = side; wr = side - g.e[k].w; }          /* left is +X */
        int il = rule_inside(t->winding, wl), ir = rule_inside(t->winding, wr);
        if (il == ir)
            continue;
        if (il) { r.bfrom[r.nb] = g.e[k].a; r.bto[r.nb] = g.e[k].b; }
        else { r.bfrom[r.nb] = g.e[k].b; r.bto[r.nb] = g.e[k].a; }
        r.nb++;
    }
    if (r.nb == 0)
        goto out;
    if (t->boundary_only) {
        emit_boundary(t, &g, &r);
        goto out;
    }
    emitter em;
    memset(&em, 0, sizeof em);
    em.t = t;
    em.g = &g;
    triangulate(t, &r, &em);
    if (em.started)
        t_end(t);
    if (g.failed)
        t_error(t, GLU_OUT_OF_MEMORY);
out:
    free(map);
    free(idx);
    free(g.v);
    free(g.e);
    free(r.bfrom);
    free(r.bto);
    free(r.diag);
}
