/*
 * softgl GLU — NURBS (GLU 1.3 chapter 7): the renderer object and the data
 * shared by nurbs.c (API, state, validation) and nurbs_tess.c (evaluation,
 * sampling, trimming, output).
 */
#ifndef SOFTGL_GLU_NURBS_INTERNAL_H
#define SOFTGL_GLU_NURBS_INTERNAL_H

#include "glu_internal.h"

/* One B-spline map (curve: nv == 0) copied into doubles at the call, since
 * the caller may reuse its arrays before gluEnd* (GLU 1.3 §7.2 draws at the
 * end of the block). */
typedef struct {
    GLenum type;       /* GL_MAP1_* / GL_MAP2_* / GLU_MAP1_TRIM_2/3 */
    int dim;           /* coordinates per control point */
    int uorder, vorder;
    int nu, nv;        /* control points per direction (nv = 0 for curves) */
    double *uknots, *vknots;
    double *ctl;       /* nu x nv x dim, u major: ctl[(i * nv + j) * dim] (curves: i * dim) */
} glu_nurbs_map;

/* A trimming loop piece: a NURBS trim curve or a piecewise-linear one
 * (stored as a map of order 2 is not exact for the knots, so kept apart). */
typedef struct {
    int is_pwl;
    glu_nurbs_map map;    /* NURBS piece */
    int npts, dim;        /* pwl piece: npts points of dim 2 or 3 */
    double *pts;
} glu_nurbs_piece;

typedef struct {
    glu_nurbs_piece *pieces;
    int npieces;
} glu_nurbs_loop;

enum { GLU_NURBS_MAXMAPS = 8 };

enum glu_nurbs_state { NS_NONE, NS_CURVE, NS_SURFACE, NS_TRIM };

struct GLUnurbs {
    /* properties (GLU 1.3 §7.6, defaults from the gluNurbsProperty page) */
    GLenum sampling_method;
    double sampling_tolerance, parametric_tolerance, u_step, v_step;
    GLenum display_mode, nurbs_mode;
    GLboolean culling, auto_load;
    double model[16], proj[16];   /* gluLoadSamplingMatrices */
    int view[4];

    /* callbacks (§7.7) */
    void (GLAPIENTRY *error_cb)(GLenum);
    void (GLAPIENTRY *begin_cb)(GLenum);
    void (GLAPIENTRY *vertex_cb)(GLfloat *);
    void (GLAPIENTRY *normal_cb)(GLfloat *);
    void (GLAPIENTRY *color_cb)(GLfloat *);
    void (GLAPIENTRY *texcoord_cb)(GLfloat *);
    void (GLAPIENTRY *end_cb)(void);
    void (GLAPIENTRY *begin_d)(GLenum, void *);
    void (GLAPIENTRY *vertex_d)(GLfloat *, void *);
    void (GLAPIENTRY *normal_d)(GLfloat *, void *);
    void (GLAPIENTRY *color_d)(GLfloat *, void *);
    void (GLAPIENTRY *texcoord_d)(GLfloat *, void *);
    void (GLAPIENTRY *end_d)(void *);
    void *user_data;

    /* the block being specified */
    enum glu_nurbs_state state;
    int implicit;            /* curve/surface begun by the data call itself */
    int bad;                 /* an error discarded the block */
    glu_nurbs_map maps[GLU_NURBS_MAXMAPS];
    int nmaps;
    glu_nurbs_loop *loops;
    int nloops;
    glu_nurbs_loop cur;      /* loop between gluBeginTrim / gluEndTrim */
};

/* nurbs.c */
GLU_HIDDEN void glu_nurbs_error(GLUnurbs *n, int code /* 1..37 */);
GLU_HIDDEN void glu_nurbs_free_map(glu_nurbs_map *m);
GLU_HIDDEN void glu_nurbs_free_loop(glu_nurbs_loop *l);

/* nurbs_tess.c: draw (renderer mode) or deliver (tessellator mode) the
 * curve / surface block held in n; reports errors itself. */
GLU_HIDDEN void glu_nurbs_draw_curve(GLUnurbs *n);
GLU_HIDDEN void glu_nurbs_draw_surface(GLUnurbs *n);
/* Evaluation, exposed for the tests' reasoning only through the API. */
GLU_HIDDEN int glu_nurbs_map_dim(GLenum type);

#endif
