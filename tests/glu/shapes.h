/* Test polygons shared by the in-process tests and glu_probe, so both GLUs
 * tessellate exactly the same input.  Coordinates lie in [0, 64)^2. */
#ifndef GLU_TEST_SHAPES_H
#define GLU_TEST_SHAPES_H
#ifdef __cplusplus
extern "C" {
#endif

#define SHAPE_MAX_CONTOURS 8
#define SHAPE_MAX_POINTS 512

typedef struct {
    int ncontours;
    int npoints[SHAPE_MAX_CONTOURS];
    double pts[SHAPE_MAX_CONTOURS][SHAPE_MAX_POINTS][3];
} shape;

enum {
    SHAPE_STAR = 0,          /* pentagram: self-intersecting, winding 2 in the middle */
    SHAPE_SQUARE_HOLE,       /* outer CCW, hole CW */
    SHAPE_SQUARE_HOLE_SAME,  /* outer CCW, inner CCW (winding 2 inside) */
    SHAPE_SPIRAL,            /* thick concave spiral */
    SHAPE_COINCIDENT,        /* repeated vertices and contours touching at a vertex */
    SHAPE_COMB,              /* concave comb with many reflex vertices */
    SHAPE_OVERLAP,           /* two overlapping squares, opposite orientations */
    SHAPE_COLLINEAR,         /* collinear and zero-length edges, a spike */
    SHAPE_NUM_FIXED,
    SHAPE_RANDOM_BASE = 1000 /* 1000 + seed: random self-intersecting contours */
};

/* Fills *s; returns 0 for an unknown id. */
int shape_get(int id, shape *s);

#ifdef __cplusplus
}
#endif
#endif
