/*
 * softgl GLU — NURBS evaluation, sampling, trimming and output
 * (GLU 1.3 chapter 7).  Written from the mathematics, not from SGI's code:
 *
 *  - Evaluation: Cox-de Boor basis functions and their first derivatives at
 *    a parameter, summed over the order x order control points of the span
 *    (de Boor's recurrence in the triangular form).  Rational maps
 *    (GL_MAP*_VERTEX_4, GLU_MAP1_TRIM_3) are divided by w after summing, and
 *    their derivatives follow the quotient rule.
 *  - Sampling: every non-empty knot span gets its own number of segments
 *    from the derivative bounds of its control points (below), and the
 *    surface is sampled on the tensor grid of those per-span subdivisions, so
 *    neighbouring spans share their boundary samples (no cracks).
 *  - Untrimmed surfaces are emitted as GL_QUAD_STRIP rows, the sequence of
 *    glEvalMesh2 (GL 2.1 §5.1) over a grid whose v runs from the top down:
 *    for each row, (u_i, v_j+1), (u_i, v_j).  The quads then turn
 *    counter-clockwise in (u, v), so with n = dS/du x dS/dv a face's normal
 *    points to its front side (the reference GLU orients its grids the same).
 *  - Trimmed surfaces: each grid cell wholly inside the trimmed region is a
 *    quad of those strips; every cell a trimming curve crosses is clipped
 *    (Sutherland-Hodgman against the cell, which is exact for a convex
 *    window) and triangulated by this library's own tessellator with the
 *    positive winding rule, so the region to the left of the trimming curves
 *    is kept (§7.5: outer loops counter-clockwise, holes clockwise).
 *  - Renderer mode calls GL directly (glBegin / glNormal / glColor /
 *    glTexCoord / glVertex); tessellator mode (GLU_NURBS_TESSELLATOR) hands
 *    the same primitives to the GLU_NURBS_* callbacks (§7.7).
 */
#include "nurbs_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAXO 24          /* NURBS_MAX_ORDER of nurbs.c */
#define MAX_SEG 128      /* segments per span at most */

/* ------------------------------------------------------------ evaluation */

static int find_span(const double *kn, int ncp, int order, double u)
{
    int d = order - 1, k;
    if (u >= kn[ncp]) {
        k = ncp - 1;
        while (k > d && !(kn[k] < kn[k + 1])) k--;
        return k;
    }
    k = d;
    while (k + 1 < ncp && kn[k + 1] <= u) k++;
    return k;
}

/* N[r] = N_{k-d+r,d}(u), D[r] = its derivative, r = 0..d (d = order - 1). */
static void basis(const double *kn, int k, int d, double u, double *N, double *D)
{
    double left[MAXO + 1], right[MAXO + 1], low[MAXO + 1];
    N[0] = 1.0;
    low[0] = 1.0;
    for (int j = 1; j <= d; j++) {
        left[j] = u - kn[k + 1 - j];
        right[j] = kn[k + j] - u;
        if (j == d)
            memcpy(low, N, sizeof *N * (size_t)j);   /* degree d - 1 values */
        double saved = 0.0;
        for (int r = 0; r < j; r++) {
            double den = right[r + 1] + left[j - r];
            double t = den != 0.0 ? N[r] / den : 0.0;
            N[r] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        N[j] = saved;
    }
    if (!D)
        return;
    if (d == 0) {
        D[0] = 0.0;
        return;
    }
    /* N'_{i,d} = d (N_{i,d-1} / (t_{i+d} - t_i) - N_{i+1,d-1} / (t_{i+d+1} - t_{i+1})) */
    for (int r = 0; r <= d; r++) {
        int i = k - d + r;
        double a = 0.0, b = 0.0;
        if (r >= 1 && kn[i + d] != kn[i]) a = low[r - 1] / (kn[i + d] - kn[i]);
        if (r < d && kn[i + d + 1] != kn[i + 1]) b = low[r] / (kn[i + d + 1] - kn[i + 1]);
        D[r] = d * (a - b);
    }
}

/* Homogeneous value and partials of a map (curves: v, Pv unused). */
static void eval_raw(const glu_nurbs_map *m, double u, double v, double *P, double *Pu, double *Pv)
{
    double Nu[MAXO], Du[MAXO], Nv[MAXO], Dv[MAXO];
    int du = m->uorder - 1;
    int ku = find_span(m->uknots, m->nu, m->uorder, u);
    basis(m->uknots, ku, du, u, Nu, Du);
    for (int c = 0; c < m->dim; c++) {
        P[c] = 0.0;
        if (Pu) Pu[c] = 0.0;
        if (Pv) Pv[c] = 0.0;
    }
    if (m->nv == 0) {
        for (int a = 0; a <= du; a++) {
            const double *q = m->ctl + (size_t)(ku - du + a) * m->dim;
            for (int c = 0; c < m->dim; c++) {
                P[c] += Nu[a] * q[c];
                if (Pu) Pu[c] += Du[a] * q[c];
            }
        }
        return;
    }
    int dv = m->vorder - 1;
    int kv = find_span(m->vknots, m->nv, m->vorder, v);
    basis(m->vknots, kv, dv, v, Nv, Dv);
    for (int a = 0; a <= du; a++)
        for (int b = 0; b <= dv; b++) {
            const double *q = m->ctl + ((size_t)(ku - du + a) * m->nv + (kv - dv + b)) * m->dim;
            double wuv = Nu[a] * Nv[b], wu = Du[a] * Nv[b], wv = Nu[a] * Dv[b];
            for (int c = 0; c < m->dim; c++) {
                P[c] += wuv * q[c];
                if (Pu) Pu[c] += wu * q[c];
                if (Pv) Pv[c] += wv * q[c];
            }
        }
}

static int is_rational(GLenum t)
{
    return t == GL_MAP1_VERTEX_4 || t == GL_MAP2_VERTEX_4 || t == GLU_MAP1_TRIM_3;
}

/* Affine point (3 coordinates, or 2 for trims) and its partials. */
static void eval_point(const glu_nurbs_map *m, double u, double v, double p[3], double pu[3], double pv[3])
{
    double P[4], Pu[4], Pv[4];
    eval_raw(m, u, v, P, Pu, Pv);
    int n = is_rational(m->type) ? m->dim - 1 : m->dim;
    double w = is_rational(m->type) ? P[n] : 1.0;
    if (w == 0.0) w = 1e-300;
    for (int c = 0; c < 3; c++) {
        if (c >= n) { p[c] = 0.0; if (pu) pu[c] = 0.0; if (pv) pv[c] = 0.0; continue; }
        p[c] = P[c] / w;
        if (is_rational(m->type)) {
            if (pu) pu[c] = (Pu[c] - p[c] * Pu[n]) / w;
            if (pv) pv[c] = m->nv ? (Pv[c] - p[c] * Pv[n]) / w : 0.0;
        } else {
            if (pu) pu[c] = Pu[c];
            if (pv) pv[c] = m->nv ? Pv[c] : 0.0;
        }
    }
}

/* ------------------------------------------------------------ sampling */

typedef struct {
    GLUnurbs *n;
    double M[16];        /* projection x modelview */
    int view[4];
    int screen;          /* sampling method measures in window coordinates */
} sampler;

static void mat_mul(const double a[16], const double b[16], double o[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
            o[c * 4 + r] = s;
        }
}

static void load_matrices(GLUnurbs *n, double M[16], int view[4])
{
    double mv[16], pr[16];
    if (n->auto_load) {
        /* GLU_AUTO_LOAD_MATRIX: the GL's current matrices and viewport (§7.6) */
        glGetDoublev(GL_MODELVIEW_MATRIX, mv);
        glGetDoublev(GL_PROJECTION_MATRIX, pr);
        glGetIntegerv(GL_VIEWPORT, view);
    } else {
        memcpy(mv, n->model, sizeof mv);
        memcpy(pr, n->proj, sizeof pr);
        memcpy(view, n->view, sizeof n->view);
    }
    mat_mul(pr, mv, M);
}

static void clip_coords(const double M[16], const double p[4], double o[4])
{
    for (int r = 0; r < 4; r++)
        o[r] = M[r] * p[0] + M[4 + r] * p[1] + M[8 + r] * p[2] + M[12 + r] * p[3];
}

/* Control point i (curves) / (i, j) of a vertex map in the sampling metric:
 * window pixels (x, y) or object coordinates; 0 if behind the eye. */
static int metric_point(const sampler *s, const glu_nurbs_map *m, const double *q, double o[3])
{
    /* vertex maps only: (x, y, z) or homogeneous (x, y, z, w) */
    double h[4] = { q[0], q[1], q[2], m->dim == 4 ? q[3] : 1.0 };
    if (!s->screen) {
        double w = h[3] != 0.0 ? h[3] : 1.0;
        o[0] = h[0] / w; o[1] = h[1] / w; o[2] = h[2] / w;
        return 1;
    }
    double c[4];
    clip_coords(s->M, h, c);
    if (!(c[3] > 0.0))
        return 0;
    o[0] = s->view[2] * 0.5 * (c[0] / c[3] + 1.0);
    o[1] = s->view[3] * 0.5 * (c[1] / c[3] + 1.0);
    o[2] = 0.0;
    return 1;
}

static double dist3(const double *a, const double *b)
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* Segments for a span of width h from bounds m1 >= |C'|, m2 >= |C''|. */
static int seg_from_bounds(const GLUnurbs *n, double h, double m1, double m2)
{
    double seg;
    if (n->sampling_method == GLU_PARAMETRIC_ERROR || n->sampling_method == GLU_OBJECT_PARAMETRIC_ERROR)
        seg = h * sqrt(m2 / (8.0 * n->parametric_tolerance));
    else
        seg = 2.0 * h * m1 / n->sampling_tolerance;
    if (!(seg < MAX_SEG)) return MAX_SEG;
    int r = (int)ceil(seg - 1e-9);
    return r < 1 ? 1 : r;
}

/*
 * Segments for span k of a row of control points Q (in the metric):
 * D_i = d (Q_{i+1} - Q_i) / (t_{i+d+1} - t_{i+1}) are the control points of
 * the derivative, so |C'| <= max |D_i| on the span and a chord of a span of
 * width h/n is at most h max|D| / n long (GLU_PATH_LENGTH: at most the
 * tolerance).  The second derivative's control points E_i bound the chord's
 * distance from the curve by (h/n)^2 max|E| / 8 (GLU_PARAMETRIC_ERROR).
 */
static int span_segments(const sampler *s, const double *kn, int d, int k, const double (*Q)[3], int ok)
{
    GLUnurbs *n = s->n;
    double h = kn[k + 1] - kn[k];
    if (!ok)
        return -1;   /* a control point behind the eye: the caller samples the span */
    if (d == 0)
        return 1;
    double D[MAXO][3], m1 = 0.0, m2 = 0.0;
    for (int i = k - d; i < k; i++) {
        double den = kn[i + d + 1] - kn[i + 1];
        for (int c = 0; c < 3; c++)
            D[i - (k - d)][c] = den != 0.0 ? d * (Q[i + 1 - (k - d)][c] - Q[i - (k - d)][c]) / den : 0.0;
        double l = sqrt(D[i - (k - d)][0] * D[i - (k - d)][0] + D[i - (k - d)][1] * D[i - (k - d)][1] +
                        D[i - (k - d)][2] * D[i - (k - d)][2]);
        if (l > m1) m1 = l;
    }
    for (int i = k - d; i < k - 1; i++) {
        double den = kn[i + d + 1] - kn[i + 2];
        double e[3];
        for (int c = 0; c < 3; c++)
            e[c] = den != 0.0 ? (d - 1) * (D[i + 1 - (k - d)][c] - D[i - (k - d)][c]) / den : 0.0;
        double l = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (l > m2) m2 = l;
    }
    return seg_from_bounds(n, h, m1, m2);
}

/* Sample parameters of one direction: for each non-empty span, nseg[span]
 * segments; fills *out (caller frees), returns the count of samples. */
static int build_samples(const double *kn, int ncp, int order, const int *nseg, double **out)
{
    int d = order - 1, total = 1;
    for (int k = d; k < ncp; k++)
        if (kn[k] < kn[k + 1]) total += nseg[k];
    double *t = malloc(sizeof *t * (size_t)total);
    if (!t) return 0;
    int c = 0;
    t[c++] = kn[d];
    for (int k = d; k < ncp; k++) {
        if (!(kn[k] < kn[k + 1])) continue;
        for (int i = 1; i <= nseg[k]; i++)
            t[c++] = i == nseg[k] ? kn[k + 1] : kn[k] + (kn[k + 1] - kn[k]) * i / nseg[k];
    }
    *out = t;
    return c;
}

/*
 * Window-space sampling of span k when some of its control points lie
 * behind the eye (their projections say nothing about the visible surface),
 * and a check of the control points' estimate otherwise:
 * the surface itself is evaluated at 17 parameters across the span on 9
 * iso-lines of the other direction, and first / second differences of the
 * projected points in front of the eye stand in for |C'| and |C''|.
 */
static int sampled_segments(const sampler *s, const glu_nurbs_map *m, int dir, int k)
{
    enum { STEPS = 16 };
    const double *kn = dir ? m->vknots : m->uknots;
    double o0 = 0.0, o1 = 0.0;
    if (m->nv) {
        const double *okn = dir ? m->uknots : m->vknots;
        o0 = okn[(dir ? m->uorder : m->vorder) - 1];
        o1 = okn[dir ? m->nu : m->nv];
    }
    int lines = m->nv ? 9 : 1;
    double h = kn[k + 1] - kn[k], dt = h / STEPS, m1 = 0.0, m2 = 0.0;
    for (int l = 0; l < lines; l++) {
        double ov = lines > 1 ? o0 + (o1 - o0) * l / (lines - 1) : 0.0;
        double w[STEPS + 1][2];
        int front[STEPS + 1];
        for (int i = 0; i <= STEPS; i++) {
            double t = kn[k] + dt * i, p[3], c[4];
            eval_point(m, dir ? ov : t, dir ? t : ov, p, NULL, NULL);
            double hp[4] = { p[0], p[1], p[2], 1.0 };
            clip_coords(s->M, hp, c);
            front[i] = c[3] > 0.0;
            if (front[i]) {
                w[i][0] = s->view[2] * 0.5 * (c[0] / c[3] + 1.0);
                w[i][1] = s->view[3] * 0.5 * (c[1] / c[3] + 1.0);
            }
        }
        for (int i = 0; i < STEPS; i++)
            if (front[i] && front[i + 1]) {
                double d = hypot(w[i + 1][0] - w[i][0], w[i + 1][1] - w[i][1]) / dt;
                if (d > m1) m1 = d;
                if (i + 2 <= STEPS && front[i + 2]) {
                    double e = hypot(w[i + 2][0] - 2 * w[i + 1][0] + w[i][0],
                                     w[i + 2][1] - 2 * w[i + 1][1] + w[i][1]) / (dt * dt);
                    if (e > m2) m2 = e;
                }
            }
    }
    return seg_from_bounds(s->n, h, m1, m2);
}

#define MAX_TOTAL_SEG 1024   /* per direction of a whole curve / surface */

/* Segments per span along u (dir 0) or v (dir 1) of a vertex map: the
 * largest need over all rows of control points of the other direction.
 * The total is kept to MAX_TOTAL_SEG (many spans, or a control point behind
 * the eye, could otherwise ask for millions of samples). */
static void direction_segments(const sampler *s, const glu_nurbs_map *m, int dir, int *nseg)
{
    int ncp = dir ? m->nv : m->nu, order = dir ? m->vorder : m->uorder;
    int rows = m->nv == 0 ? 1 : (dir ? m->nu : m->nv);
    const double *kn = dir ? m->vknots : m->uknots;
    int d = order - 1;
    for (int k = 0; k < ncp; k++) nseg[k] = 0;
    for (int k = d; k < ncp; k++) {
        if (!(kn[k] < kn[k + 1])) continue;
        if (s->n->sampling_method == GLU_DOMAIN_DISTANCE) {
            double step = dir ? s->n->v_step : s->n->u_step;
            double seg = step * (kn[k + 1] - kn[k]);
            nseg[k] = seg >= MAX_SEG ? MAX_SEG : (int)ceil(seg - 1e-9);
            if (nseg[k] < 1) nseg[k] = 1;
            continue;
        }
        int behind = 0;
        for (int r = 0; r < rows && !behind; r++) {
            double Q[MAXO][3];
            int ok = 1;
            for (int a = 0; a <= d; a++) {
                int i = k - d + a;
                size_t idx = m->nv == 0 ? (size_t)i : dir ? (size_t)r * m->nv + i : (size_t)i * m->nv + r;
                ok &= metric_point(s, m, m->ctl + idx * m->dim, Q[a]);
            }
            int sg = span_segments(s, kn, d, k, (const double (*)[3])Q, ok);
            if (sg < 0) behind = 1;
            else if (sg > nseg[k]) nseg[k] = sg;
        }
        if (behind) {
            nseg[k] = sampled_segments(s, m, dir, k);
        } else if (s->screen && nseg[k] >= MAX_SEG) {
            /* Under perspective the control points' bound is not a strict
             * bound, and a control point just in front of the eye plane
             * (the molehill's green peak, 0.01 from it) inflates it without
             * limit while the surface stays far away: then take twice what
             * the surface itself shows. */
            int est = 2 * sampled_segments(s, m, dir, k);
            if (est < nseg[k]) nseg[k] = est;
        }
    }
    long total = 0;
    for (int k = d; k < ncp; k++) total += nseg[k];
    if (total > MAX_TOTAL_SEG)
        for (int k = d; k < ncp; k++)
            if (nseg[k]) {
                nseg[k] = (int)((long)nseg[k] * MAX_TOTAL_SEG / total);
                if (nseg[k] < 1) nseg[k] = 1;
            }
}

/* GLU_CULLING: every control point outside one clip plane (§7.6). */
static int culled(const sampler *s, const glu_nurbs_map *m)
{
    int cnt = m->nu * (m->nv ? m->nv : 1);
    for (int plane = 0; plane < 6; plane++) {
        int all = 1;
        for (int i = 0; i < cnt && all; i++) {
            const double *q = m->ctl + (size_t)i * m->dim;
            double h[4] = { q[0], q[1], m->dim > 2 ? q[2] : 0.0, 1.0 }, c[4];
            if (m->dim == 4) h[3] = q[3];
            clip_coords(s->M, h, c);
            double v = c[plane / 2] * (plane & 1 ? -1.0 : 1.0);
            all = v < -c[3];
        }
        if (all)
            return 1;
    }
    return 0;
}

/* ------------------------------------------------------------ output */

typedef struct {
    GLUnurbs *n;
    int tess;                 /* GLU_NURBS_TESSELLATOR */
    const glu_nurbs_map *vert, *norm, *color, *tex, *index;
    int auto_normal;          /* compute normals from the partials */
} out_ctx;

static void o_begin(out_ctx *o, GLenum mode)
{
    GLUnurbs *n = o->n;
    if (!o->tess) glBegin(mode);
    else if (n->begin_d) n->begin_d(mode, n->user_data);
    else if (n->begin_cb) n->begin_cb(mode);
}

static void o_end(out_ctx *o)
{
    GLUnurbs *n = o->n;
    if (!o->tess) glEnd();
    else if (n->end_d) n->end_d(n->user_data);
    else if (n->end_cb) n->end_cb();
}

static void o_attr(out_ctx *o, int which, GLfloat *f, int cnt)
{
    GLUnurbs *n = o->n;
    if (!o->tess) {
        switch (which) {
        case 0: glNormal3fv(f); break;
        case 1: glColor4fv(f); break;
        case 2:
            if (cnt == 1) glTexCoord1fv(f);
            else if (cnt == 2) glTexCoord2fv(f);
            else if (cnt == 3) glTexCoord3fv(f);
            else glTexCoord4fv(f);
            break;
        case 3: glIndexf(f[0]); break;
        default: glVertex3fv(f); break;
        }
        return;
    }
    switch (which) {
    case 0: if (n->normal_d) n->normal_d(f, n->user_data); else if (n->normal_cb) n->normal_cb(f); break;
    case 1: if (n->color_d) n->color_d(f, n->user_data); else if (n->color_cb) n->color_cb(f); break;
    case 2: if (n->texcoord_d) n->texcoord_d(f, n->user_data); else if (n->texcoord_cb) n->texcoord_cb(f); break;
    case 3: break;   /* color index: no tessellator callback exists */
    default: if (n->vertex_d) n->vertex_d(f, n->user_data); else if (n->vertex_cb) n->vertex_cb(f); break;
    }
}

static void o_map_attr(out_ctx *o, const glu_nurbs_map *m, int which, double u, double v)
{
    double P[4];
    GLfloat f[4] = { 0, 0, 0, 1 };
    if (!m) return;
    eval_raw(m, u, v, P, NULL, NULL);
    for (int c = 0; c < m->dim; c++) f[c] = (GLfloat)P[c];
    o_attr(o, which, f, m->dim);
}

/* One vertex at (u, v) with its attributes (curves: v unused). */
static void o_vertex(out_ctx *o, double u, double v)
{
    double p[3], pu[3], pv[3];
    eval_point(o->vert, u, v, p, pu, pv);
    if (o->norm) {
        o_map_attr(o, o->norm, 0, u, v);
    } else if (o->auto_normal && o->vert->nv) {
        /* GL 2.1 §5.1 (GL_AUTO_NORMAL) and the GLU_NURBS_NORMAL page:
         * n = dp/du x dp/dv, normalised.  Where the partials degenerate
         * (a collapsed edge) take them a little inside the domain. */
        double nn[3], len = 0.0;
        for (int tries = 0; tries < 3; tries++) {
            nn[0] = pu[1] * pv[2] - pu[2] * pv[1];
            nn[1] = pu[2] * pv[0] - pu[0] * pv[2];
            nn[2] = pu[0] * pv[1] - pu[1] * pv[0];
            len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            if (len > 1e-12) break;
            const glu_nurbs_map *m = o->vert;
            double uc = 0.5 * (m->uknots[m->uorder - 1] + m->uknots[m->nu]);
            double vc = 0.5 * (m->vknots[m->vorder - 1] + m->vknots[m->nv]);
            double f = tries == 0 ? 1e-6 : 1e-4;
            double tmp[3];
            eval_point(m, u + (uc - u) * f, v + (vc - v) * f, tmp, pu, pv);
        }
        GLfloat f[3] = { 0, 0, 1 };
        if (len > 1e-12)
            for (int c = 0; c < 3; c++) f[c] = (GLfloat)(nn[c] / len);
        o_attr(o, 0, f, 3);
    }
    o_map_attr(o, o->color, 1, u, v);
    o_map_attr(o, o->tex, 2, u, v);
    if (!o->tess) o_map_attr(o, o->index, 3, u, v);
    GLfloat f[3] = { (GLfloat)p[0], (GLfloat)p[1], (GLfloat)p[2] };
    o_attr(o, 4, f, 3);
}

static const glu_nurbs_map *find_map(GLUnurbs *n, int (*pred)(GLenum))
{
    for (int i = 0; i < n->nmaps; i++)
        if (pred(n->maps[i].type)) return &n->maps[i];
    return NULL;
}
static int p_vert(GLenum t) { return t == GL_MAP1_VERTEX_3 || t == GL_MAP1_VERTEX_4 || t == GL_MAP2_VERTEX_3 || t == GL_MAP2_VERTEX_4; }
static int p_norm(GLenum t) { return t == GL_MAP1_NORMAL || t == GL_MAP2_NORMAL; }
static int p_color(GLenum t) { return t == GL_MAP1_COLOR_4 || t == GL_MAP2_COLOR_4; }
static int p_index(GLenum t) { return t == GL_MAP1_INDEX || t == GL_MAP2_INDEX; }
static int p_tex(GLenum t)
{
    return (t >= GL_MAP1_TEXTURE_COORD_1 && t <= GL_MAP1_TEXTURE_COORD_4) ||
           (t >= GL_MAP2_TEXTURE_COORD_1 && t <= GL_MAP2_TEXTURE_COORD_4);
}

static int setup_output(GLUnurbs *n, out_ctx *o, sampler *s)
{
    memset(o, 0, sizeof *o);
    o->n = n;
    o->tess = n->nurbs_mode == GLU_NURBS_TESSELLATOR;
    o->vert = find_map(n, p_vert);
    if (!o->vert) {
        glu_nurbs_error(n, 8);   /* missing geometric data */
        return 0;
    }
    o->norm = find_map(n, p_norm);
    o->color = find_map(n, p_color);
    o->tex = find_map(n, p_tex);
    o->index = find_map(n, p_index);
    /* Renderer mode follows GL_AUTO_NORMAL as the evaluators would;
     * tessellator mode always reports surface normals (GLU_NURBS_NORMAL). */
    o->auto_normal = o->tess ? 1 : glIsEnabled(GL_AUTO_NORMAL) == GL_TRUE;
    memset(s, 0, sizeof *s);
    s->n = n;
    s->screen = n->sampling_method == GLU_PATH_LENGTH || n->sampling_method == GLU_PARAMETRIC_ERROR;
    if (s->screen || n->culling)
        load_matrices(n, s->M, s->view);
    if (n->culling && culled(s, o->vert))
        return 0;
    return 1;
}

/* ------------------------------------------------------------ curves */

/* Renderer mode leaves the current normal, colour and texture coordinates
 * as they were, as drawing through the evaluators would (GL 2.1 §5.1:
 * evaluated values do not become current). */
static void save_current(const out_ctx *o)
{
    if (!o->tess) glPushAttrib(GL_CURRENT_BIT);
}
static void restore_current(const out_ctx *o)
{
    if (!o->tess) glPopAttrib();
}

void glu_nurbs_draw_curve(GLUnurbs *n)
{
    out_ctx o;
    sampler s;
    if (!setup_output(n, &o, &s))
        return;
    save_current(&o);
    const glu_nurbs_map *m = o.vert;
    int *nseg = calloc((size_t)m->nu, sizeof *nseg);
    double *t = NULL;
    if (!nseg) { restore_current(&o); return; }
    direction_segments(&s, m, 0, nseg);
    int cnt = build_samples(m->uknots, m->nu, m->uorder, nseg, &t);
    free(nseg);
    if (!cnt) { restore_current(&o); return; }
    o_begin(&o, GL_LINE_STRIP);
    for (int i = 0; i < cnt; i++)
        o_vertex(&o, t[i], 0.0);
    o_end(&o);
    free(t);
    restore_current(&o);
}

/* ------------------------------------------------------------ trimming */

typedef struct {
    double *p;     /* n points (u, v), closed implicitly */
    int n;
    double bb[4];  /* umin, vmin, umax, vmax */
    double area;
} tpoly;

static int push_pt(double **p, int *n, int *cap, double u, double v)
{
    if (*n > 0 && (*p)[2 * *n - 2] == u && (*p)[2 * *n - 1] == v)
        return 1;
    if (*n == *cap) {
        int nc = *cap ? *cap * 2 : 64;
        double *q = realloc(*p, sizeof *q * 2 * (size_t)nc);
        if (!q) return 0;
        *p = q;
        *cap = nc;
    }
    (*p)[2 * *n] = u;
    (*p)[2 * *n + 1] = v;
    (*n)++;
    return 1;
}

/* One trimming loop as a polyline in the domain; 0 and error 31 when its
 * pieces do not join end to end (§7.5: a loop is closed and connected). */
static int loop_polyline(GLUnurbs *n, const glu_nurbs_loop *l, double cell, double eps, tpoly *out)
{
    double *p = NULL;
    int np = 0, cap = 0;
    double first[2] = { 0, 0 }, last[2] = { 0, 0 };
    for (int k = 0; k < l->npieces; k++) {
        const glu_nurbs_piece *pc = &l->pieces[k];
        double a[2], b[2];
        if (pc->is_pwl) {
            a[0] = pc->pts[0]; a[1] = pc->pts[1];
            b[0] = pc->pts[2 * pc->npts - 2]; b[1] = pc->pts[2 * pc->npts - 1];
        } else {
            const glu_nurbs_map *m = &pc->map;
            double q[3];
            eval_point(m, m->uknots[m->uorder - 1], 0, q, NULL, NULL);
            a[0] = q[0]; a[1] = q[1];
            eval_point(m, m->uknots[m->nu], 0, q, NULL, NULL);
            b[0] = q[0]; b[1] = q[1];
        }
        if (k == 0) {
            first[0] = a[0]; first[1] = a[1];
        } else if (fabs(a[0] - last[0]) > eps || fabs(a[1] - last[1]) > eps) {
            free(p);
            glu_nurbs_error(n, 31);
            return 0;
        }
        if (pc->is_pwl) {
            for (int i = 0; i < pc->npts; i++)
                if (!push_pt(&p, &np, &cap, i == 0 && k > 0 ? last[0] : pc->pts[2 * i],
                             i == 0 && k > 0 ? last[1] : pc->pts[2 * i + 1])) { free(p); return 0; }
        } else {
            /* A trimming curve is sampled so that no chord is longer than half
             * a grid cell in the domain: the trimmed edge then follows the
             * curve as finely as the surface itself is sampled. */
            const glu_nurbs_map *m = &pc->map;
            int d = m->uorder - 1;
            for (int ks = d; ks < m->nu; ks++) {
                const double *kn = m->uknots;
                if (!(kn[ks] < kn[ks + 1])) continue;
                double len = 0.0, prev[3], q[3];
                for (int i = 0; i <= d; i++) {
                    const double *c = m->ctl + (size_t)(ks - d + i) * m->dim;
                    double w = m->dim == 3 && c[2] != 0.0 ? c[2] : 1.0;
                    q[0] = c[0] / w; q[1] = c[1] / w; q[2] = 0.0;
                    if (i) len += dist3(prev, q);
                    memcpy(prev, q, sizeof q);
                }
                int seg = (int)ceil(len / (0.5 * cell));
                if (seg < 4) seg = 4;
                if (seg > 4 * MAX_SEG) seg = 4 * MAX_SEG;
                for (int i = (ks == d ? 0 : 1); i <= seg; i++) {
                    double t = i == seg ? kn[ks + 1] : kn[ks] + (kn[ks + 1] - kn[ks]) * i / seg;
                    eval_point(m, t, 0, q, NULL, NULL);
                    if (i == 0 && k > 0) { q[0] = last[0]; q[1] = last[1]; }
                    if (!push_pt(&p, &np, &cap, q[0], q[1])) { free(p); return 0; }
                }
            }
        }
        last[0] = b[0]; last[1] = b[1];
    }
    if (fabs(first[0] - last[0]) > eps || fabs(first[1] - last[1]) > eps) {
        free(p);
        glu_nurbs_error(n, 31);
        return 0;
    }
    if (np > 1 && fabs(p[2 * np - 2] - p[0]) <= eps && fabs(p[2 * np - 1] - p[1]) <= eps)
        np--;
    if (np < 3) {
        free(p);
        glu_nurbs_error(n, 18);
        return 0;
    }
    out->p = p;
    out->n = np;
    out->bb[0] = out->bb[2] = p[0];
    out->bb[1] = out->bb[3] = p[1];
    double a = 0.0;
    for (int i = 0; i < np; i++) {
        int j = (i + 1) % np;
        a += p[2 * i] * p[2 * j + 1] - p[2 * j] * p[2 * i + 1];
        if (p[2 * i] < out->bb[0]) out->bb[0] = p[2 * i];
        if (p[2 * i] > out->bb[2]) out->bb[2] = p[2 * i];
        if (p[2 * i + 1] < out->bb[1]) out->bb[1] = p[2 * i + 1];
        if (p[2 * i + 1] > out->bb[3]) out->bb[3] = p[2 * i + 1];
    }
    out->area = 0.5 * a;
    return 1;
}

/* Winding number of a polygon around (x, y). */
static int winding(const tpoly *t, double x, double y)
{
    if (x < t->bb[0] || x > t->bb[2] || y < t->bb[1] || y > t->bb[3])
        return 0;
    int w = 0;
    for (int i = 0; i < t->n; i++) {
        const double *a = t->p + 2 * i, *b = t->p + 2 * ((i + 1) % t->n);
        if (a[1] <= y) {
            if (b[1] > y && (b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1]) > 0) w++;
        } else if (b[1] <= y && (b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1]) < 0) {
            w--;
        }
    }
    return w;
}

/* Does segment ab touch the closed box? */
static int seg_box(const double *a, const double *b, double x0, double y0, double x1, double y1)
{
    double t0 = 0.0, t1 = 1.0, d[2] = { b[0] - a[0], b[1] - a[1] };
    double lo[2] = { x0, y0 }, hi[2] = { x1, y1 };
    for (int c = 0; c < 2; c++) {
        if (d[c] == 0.0) {
            if (a[c] < lo[c] || a[c] > hi[c]) return 0;
            continue;
        }
        double ta = (lo[c] - a[c]) / d[c], tb = (hi[c] - a[c]) / d[c];
        if (ta > tb) { double t = ta; ta = tb; tb = t; }
        if (ta > t0) t0 = ta;
        if (tb < t1) t1 = tb;
        if (t0 > t1) return 0;
    }
    return 1;
}

/* Sutherland-Hodgman against one half-plane: coordinate c {>=,<=} lim. */
static int clip_half(const double *in, int n, double *out, int c, double lim, int keep_ge)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const double *a = in + 2 * i, *b = in + 2 * ((i + 1) % n);
        int ia = keep_ge ? a[c] >= lim : a[c] <= lim;
        int ib = keep_ge ? b[c] >= lim : b[c] <= lim;
        if (ia) { out[2 * m] = a[0]; out[2 * m + 1] = a[1]; m++; }
        if (ia != ib) {
            double t = (lim - a[c]) / (b[c] - a[c]);
            out[2 * m + c] = lim;
            out[2 * m + 1 - c] = a[1 - c] + t * (b[1 - c] - a[1 - c]);
            m++;
        }
    }
    return m;
}

/* uv triangles collected from the tessellator */
typedef struct vblock { struct vblock *next; int used; double v[256][3]; } vblock;
typedef struct {
    vblock *blocks;
    double *tri;     /* 6 doubles per triangle */
    int ntri, cap;
    GLenum mode;
    double *vs[3];
    int nv, fan_flip;
    int failed;
} tess_sink;

static double *sink_alloc(tess_sink *k)
{
    if (!k->blocks || k->blocks->used == 256) {
        vblock *b = malloc(sizeof *b);
        if (!b) { k->failed = 1; return NULL; }
        b->next = k->blocks;
        b->used = 0;
        k->blocks = b;
    }
    return k->blocks->v[k->blocks->used++];
}

static void sink_tri(tess_sink *k, const double *a, const double *b, const double *c)
{
    if (k->ntri == k->cap) {
        int nc = k->cap ? k->cap * 2 : 256;
        double *t = realloc(k->tri, sizeof *t * 6 * (size_t)nc);
        if (!t) { k->failed = 1; return; }
        k->tri = t;
        k->cap = nc;
    }
    double *t = k->tri + 6 * k->ntri++;
    t[0] = a[0]; t[1] = a[1]; t[2] = b[0]; t[3] = b[1]; t[4] = c[0]; t[5] = c[1];
}

static void GLAPIENTRY cb_begin(GLenum mode, void *d)
{
    tess_sink *k = d;
    k->mode = mode;
    k->nv = 0;
    k->fan_flip = 0;
}
static void GLAPIENTRY cb_vertex(void *v, void *d)
{
    tess_sink *k = d;
    double *p = v;
    if (k->mode == GL_TRIANGLES) {
        k->vs[k->nv++] = p;
        if (k->nv == 3) { sink_tri(k, k->vs[0], k->vs[1], k->vs[2]); k->nv = 0; }
    } else if (k->nv < 2) {
        k->vs[k->nv++] = p;
    } else if (k->mode == GL_TRIANGLE_FAN) {
        sink_tri(k, k->vs[0], k->vs[1], p);
        k->vs[1] = p;
    } else if (k->mode == GL_TRIANGLE_STRIP) {
        if (k->fan_flip) sink_tri(k, k->vs[1], k->vs[0], p);
        else sink_tri(k, k->vs[0], k->vs[1], p);
        k->fan_flip ^= 1;
        k->vs[0] = k->vs[1];
        k->vs[1] = p;
    }
}
static void GLAPIENTRY cb_edge(GLboolean f, void *d) { (void)f; (void)d; }
static void GLAPIENTRY cb_combine(GLdouble c[3], void *in[4], GLfloat w[4], void **out, void *d)
{
    (void)in; (void)w;
    double *p = sink_alloc(d);
    if (p) { p[0] = c[0]; p[1] = c[1]; p[2] = 0.0; }
    *out = p;
}

static void emit_strip_run(out_ctx *o, const double *us, const double *vs, int j, int i0, int i1)
{
    o_begin(o, GL_QUAD_STRIP);
    for (int i = i0; i <= i1; i++) {
        o_vertex(o, us[i], vs[j + 1]);
        o_vertex(o, us[i], vs[j]);
    }
    o_end(o);
}

static void emit_outline(out_ctx *o, const double *pts, int n, int closed)
{
    o_begin(o, GL_LINE_STRIP);
    for (int i = 0; i < n; i++) o_vertex(o, pts[2 * i], pts[2 * i + 1]);
    if (closed) o_vertex(o, pts[0], pts[1]);
    o_end(o);
}

/* ------------------------------------------------------------ surfaces */

void glu_nurbs_draw_surface(GLUnurbs *n)
{
    out_ctx o;
    sampler s;
    if (!setup_output(n, &o, &s))
        return;
    const glu_nurbs_map *m = o.vert;
    if (m->nv == 0) return;
    save_current(&o);
    int *su = calloc((size_t)m->nu, sizeof *su), *sv = calloc((size_t)m->nv, sizeof *sv);
    double *us = NULL, *vs = NULL;
    tpoly *loops = NULL;
    int nl = 0;
    if (!su || !sv) goto done;
    direction_segments(&s, m, 0, su);
    direction_segments(&s, m, 1, sv);
    int nus = build_samples(m->uknots, m->nu, m->uorder, su, &us);
    int nvs = build_samples(m->vknots, m->nv, m->vorder, sv, &vs);
    if (!nus || !nvs) goto done;
    double u0 = us[0], u1 = us[nus - 1], v0 = vs[0], v1 = vs[nvs - 1];

    /* trimming loops as polylines; their nesting decides their orientation */
    if (n->nloops) {
        double cell = INFINITY;
        for (int i = 0; i + 1 < nus; i++) if (us[i + 1] - us[i] < cell) cell = us[i + 1] - us[i];
        for (int j = 0; j + 1 < nvs; j++) if (vs[j + 1] - vs[j] < cell) cell = vs[j + 1] - vs[j];
        double eps = 1e-5 * fmax(u1 - u0, v1 - v0);
        loops = calloc((size_t)n->nloops, sizeof *loops);
        if (!loops) goto done;
        for (int l = 0; l < n->nloops; l++) {
            if (!loop_polyline(n, &n->loops[l], cell, eps, &loops[nl]))
                goto done;   /* error already reported; the surface is not drawn */
            nl++;
        }
        /* §7.5: loops nested an even number of times are counter-clockwise,
         * the others clockwise; anything else is error 28. */
        for (int l = 0; l < nl; l++) {
            double x = 0.5 * (loops[l].p[0] + loops[l].p[2]), y = 0.5 * (loops[l].p[1] + loops[l].p[3]);
            int depth = 0;
            for (int q = 0; q < nl; q++)
                if (q != l && winding(&loops[q], x, y) != 0) depth++;
            if ((depth % 2 == 0) != (loops[l].area > 0.0)) {
                glu_nurbs_error(n, 28);
                goto done;
            }
        }
    }

    if (n->display_mode == GLU_OUTLINE_PATCH) {
        if (nl) {
            for (int l = 0; l < nl; l++) emit_outline(&o, loops[l].p, loops[l].n, 1);
        } else {
            /* the boundaries of the spans (the Bezier patches) */
            double *line = malloc(sizeof *line * 2 * (size_t)(nus > nvs ? nus : nvs));
            if (!line) goto done;
            for (int k = m->vorder - 1; k <= m->nv; k++) {
                if (k > m->vorder - 1 && !(m->vknots[k] > m->vknots[k - 1])) continue;
                for (int i = 0; i < nus; i++) { line[2 * i] = us[i]; line[2 * i + 1] = m->vknots[k]; }
                emit_outline(&o, line, nus, 0);
            }
            for (int k = m->uorder - 1; k <= m->nu; k++) {
                if (k > m->uorder - 1 && !(m->uknots[k] > m->uknots[k - 1])) continue;
                for (int j = 0; j < nvs; j++) { line[2 * j] = m->uknots[k]; line[2 * j + 1] = vs[j]; }
                emit_outline(&o, line, nvs, 0);
            }
            free(line);
        }
        goto done;
    }

    int outline = n->display_mode == GLU_OUTLINE_POLYGON;
    if (!nl) {
        if (outline) {
            /* glEvalMesh2(GL_LINE)'s lines: every row, then every column */
            double *line = malloc(sizeof *line * 2 * (size_t)(nus > nvs ? nus : nvs));
            if (!line) goto done;
            for (int j = 0; j < nvs; j++) {
                for (int i = 0; i < nus; i++) { line[2 * i] = us[i]; line[2 * i + 1] = vs[j]; }
                emit_outline(&o, line, nus, 0);
            }
            for (int i = 0; i < nus; i++) {
                for (int j = 0; j < nvs; j++) { line[2 * j] = us[i]; line[2 * j + 1] = vs[j]; }
                emit_outline(&o, line, nvs, 0);
            }
            free(line);
        } else {
            for (int j = nvs - 2; j >= 0; j--) emit_strip_run(&o, us, vs, j, 0, nus - 1);
        }
        goto done;
    }

    /* trimmed: classify each cell */
    tess_sink sink;
    memset(&sink, 0, sizeof sink);
    GLUtesselator *tess = gluNewTess();
    if (!tess) goto done;
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessNormal(tess, 0.0, 0.0, 1.0);
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)cb_begin);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)cb_vertex);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)cb_edge);
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)cb_combine);
    int maxn = 0;
    for (int l = 0; l < nl; l++) if (loops[l].n > maxn) maxn = loops[l].n;
    double *b1 = malloc(sizeof *b1 * 2 * (size_t)(16 * maxn + 16));
    double *b2 = malloc(sizeof *b2 * 2 * (size_t)(16 * maxn + 16));
    char *inside = malloc((size_t)nus);
    if (!b1 || !b2 || !inside) goto trim_done;
    for (int j = nvs - 2; j >= 0; j--) {
        double y0 = vs[j], y1 = vs[j + 1];
        for (int i = 0; i + 1 < nus; i++) {
            double x0 = us[i], x1 = us[i + 1];
            int crossed = 0;
            for (int l = 0; l < nl && !crossed; l++) {
                const tpoly *t = &loops[l];
                if (t->bb[2] < x0 || t->bb[0] > x1 || t->bb[3] < y0 || t->bb[1] > y1) continue;
                for (int e = 0; e < t->n && !crossed; e++)
                    crossed = seg_box(t->p + 2 * e, t->p + 2 * ((e + 1) % t->n), x0, y0, x1, y1);
            }
            inside[i] = 0;
            if (!crossed) {
                int w = 0;
                for (int l = 0; l < nl; l++) w += winding(&loops[l], 0.5 * (x0 + x1), 0.5 * (y0 + y1));
                inside[i] = w > 0;
                continue;
            }
            /* clip each loop near the cell to it and triangulate the union */
            gluTessBeginPolygon(tess, &sink);
            for (int l = 0; l < nl; l++) {
                const tpoly *t = &loops[l];
                if (t->bb[2] < x0 || t->bb[0] > x1 || t->bb[3] < y0 || t->bb[1] > y1) continue;
                int c = clip_half(t->p, t->n, b1, 0, x0, 1);
                c = clip_half(b1, c, b2, 0, x1, 0);
                c = clip_half(b2, c, b1, 1, y0, 1);
                c = clip_half(b1, c, b2, 1, y1, 0);
                if (c < 3) continue;
                gluTessBeginContour(tess);
                for (int q = 0; q < c; q++) {
                    double *p = sink_alloc(&sink);
                    if (!p) break;
                    p[0] = b2[2 * q]; p[1] = b2[2 * q + 1]; p[2] = 0.0;
                    gluTessVertex(tess, p, p);
                }
                gluTessEndContour(tess);
            }
            gluTessEndPolygon(tess);
        }
        if (!outline) {
            for (int i = 0; i + 1 < nus; i++) {
                if (!inside[i]) continue;
                int e = i;
                while (e + 1 < nus - 1 && inside[e + 1]) e++;
                emit_strip_run(&o, us, vs, j, i, e + 1);
                i = e;
            }
        } else {
            for (int i = 0; i + 1 < nus; i++) {
                if (!inside[i]) continue;
                double q[8] = { us[i], vs[j], us[i], vs[j + 1], us[i + 1], vs[j + 1], us[i + 1], vs[j] };
                emit_outline(&o, q, 4, 1);
            }
        }
    }
    /* The cut cells: triangles turned counter-clockwise in (u, v), the turn
     * of the quads of the strips above, so that faces agree. */
    if (sink.ntri) {
        if (!outline) o_begin(&o, GL_TRIANGLES);
        for (int t = 0; t < sink.ntri; t++) {
            double *p = sink.tri + 6 * t;
            double a = (p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]);
            if (a < 0.0) {
                double x = p[2], y = p[3];
                p[2] = p[4]; p[3] = p[5]; p[4] = x; p[5] = y;
            }
            if (outline) emit_outline(&o, p, 3, 1);
            else for (int k = 0; k < 3; k++) o_vertex(&o, p[2 * k], p[2 * k + 1]);
        }
        if (!outline) o_end(&o);
    }
trim_done:
    free(b1);
    free(b2);
    free(inside);
    gluDeleteTess(tess);
    while (sink.blocks) {
        vblock *b = sink.blocks->next;
        free(sink.blocks);
        sink.blocks = b;
    }
    free(sink.tri);
done:
    restore_current(&o);
    for (int l = 0; l < nl; l++) free(loops[l].p);
    free(loops);
    free(su);
    free(sv);
    free(us);
    free(vs);
}
