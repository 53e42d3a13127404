/* raster/'s side of fragment programs (GL 2.1 §3.11, fragment/
 * fragment_program.h): the program's inputs for the fragments of each
 * primitive, 64 lanes of 2x2 quads at a time.
 *
 *   Triangles (shade_triangle.c): 8x8 blocks aligned in window coordinates,
 *   each lane a pixel (glsl/ir.h sgl_ir_lane); triangle.c decides the
 *   coverage with its fill rule, the uncovered pixels of a quad with a
 *   covered one are the helpers; the non-empty quads of the triangle's
 *   blocks are packed 16 to a run. Every input the program reads is the
 *   perspective-correct interpolation at the pixel centre (§3.5.1 eq. 3.6).
 *
 *   Lines, points, pixel rectangles, antialiased polygons
 *   (shade_scatter.c): each fragment is lane 0 of a quad of its own, lanes
 *   1, 2, 3 helpers at (x+1, y), (x, y+1), (x+1, y+1), whose inputs the
 *   primitive evaluates there too (a line's attributes along it, a point's
 *   constant ones, gl_PointCoord's slope), so dFdx/dFdy and the level of
 *   detail are what the primitive's attributes change by per pixel. */
#ifndef SGL_RASTER_SHADE_H
#define SGL_RASTER_SHADE_H

#include "fragment/fragment_program.h"
#include "raster/raster.h"

/* The value of varying slot `slot` (SGL_FS_IN_COLOR and up) at a vertex;
 * color_index picks front or back colours (GL 2.0 §2.15.3). */
static inline float sgl_fs_vertex_value(const sgl_vertex *v, int color_index, uint32_t slot)
{
    if (slot < SGL_FS_IN_SECONDARY_COLOR) return v->color[color_index][slot - SGL_FS_IN_COLOR];
    if (slot < SGL_FS_IN_TEXCOORD0) return v->spec[color_index][slot - SGL_FS_IN_SECONDARY_COLOR];
    if (slot < SGL_FS_IN_FOG) return v->tex[(slot - SGL_FS_IN_TEXCOORD0) / 4][(slot - SGL_FS_IN_TEXCOORD0) % 4];
    if (slot == SGL_FS_IN_FOG) return v->fog;
    return v->vary[slot - SGL_FS_IN_USER0];
}
static inline bool sgl_fs_is_color_slot(uint32_t slot) { return slot < SGL_FS_IN_TEXCOORD0; }

/* ---- triangles ---- */
typedef struct sgl_fs_triangle {
    const sgl_fs_state *s;
    bool perspective;
    bool front_facing;
    float w0, dwdx, dwdy;      /* 1/w_clip plane */
    float z0, dzdx, dzdy;      /* window z plane (polygon offset included) */
    /* per varying of sgl_fs_varyings, in its order: the plane of a/w
     * (perspective) or a, or a constant (flat colours: dadx = dady = 0) */
    float a0[SGL_FS_IN_COUNT], dadx[SGL_FS_IN_COUNT], dady[SGL_FS_IN_COUNT];
    bool constant[SGL_FS_IN_COUNT];
    /* the quads waiting for a run: those of several blocks share one */
    int quads;
    sgl_fs_lanes lanes;
} sgl_fs_triangle;

/* A triangle's planes as the input fill reads them: sgl_fs_triangle's,
 * or a binned copy (raster/bin_shade.h). constant: bit j of varying j. */
typedef struct sgl_fs_planes {
    bool perspective;
    float w0, dwdx, dwdy, z0, dzdx, dzdy;
    const float *a0, *dadx, *dady;
    uint64_t constant[2];
} sgl_fs_planes;
_Static_assert(SGL_FS_IN_COUNT <= 128, "sgl_fs_planes.constant holds a bit per varying");

/* Fill execution e's inputs for lanes lo .. hi-1 of l (positions set):
 * gl_FragCoord, gl_PointCoord (0), the varyings of vy; l->z (clamped) and
 * l->coverage (1) too. Every lane computes what run_quads always has. */
SGL_HIDDEN void sgl_fs_planes_fill(const sgl_fs_planes *pl, const sgl_fs_varyings *vy, sgl_ir_exec *e,
                                   sgl_fs_lanes *l, int lo, int hi);
/* The view of t's planes. */
SGL_HIDDEN void sgl_fs_triangle_planes(const sgl_fs_triangle *t, sgl_fs_planes *pl);

SGL_HIDDEN void sgl_fs_triangle_setup(const sgl_fs_state *s, const sgl_raster_prim *p, int64_t snapped_area2,
                                      sgl_fs_triangle *t);
/* The covered pixels (bit sgl_ir_lane(x - bx, y - by)) of the 8x8 block
 * at (bx, by), after polygon stipple (§3.5.6): their quads go into the
 * next run, which holds 16 quads of any blocks of the triangle (a run's
 * lanes need not be one block: each quad is its pixels' own 2x2), so a
 * small triangle over several blocks is one run. sgl_fs_triangle_end runs
 * the rest. */
SGL_HIDDEN void sgl_fs_triangle_block(sgl_context *ctx, sgl_fs_state *s, sgl_fs_triangle *t, int bx, int by,
                                      uint64_t covered);
SGL_HIDDEN void sgl_fs_triangle_end(sgl_context *ctx, sgl_fs_state *s, sgl_fs_triangle *t);

/* The pixels of the 8x8 block at (bx, by) the polygon stipple (§3.5.6)
 * keeps (bit sgl_ir_lane), and whether it keeps pixel (x, y). */
static inline bool sgl_fs_stipple_keeps(const sgl_context *ctx, int x, int y)
{
    x &= 31;
    y &= 31;
    return (ctx->raster.polygon_stipple_pattern[y * 4 + x / 8] >> (7 - x % 8)) & 1;
}

/* ---- scattered fragments ----
 * The primitive's inputs at window position (x, y) (pixel-centre
 * coordinates): vals[j] for sgl_fs_varyings slot[j], and gl_FragCoord's
 * z and w and gl_PointCoord there. */
typedef struct sgl_fs_position_inputs {
    float frag_z, frag_w;
    float point_coord[2];
} sgl_fs_position_inputs;
typedef void (*sgl_fs_eval_fn)(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi);

typedef struct sgl_fs_scatter {
    sgl_context *ctx;
    sgl_fs_state *s;
    sgl_fs_eval_fn eval;
    const void *prim;
    int quads;                 /* fragments queued, one quad each */
    float *in[SGL_FS_IN_COUNT]; /* the program's input arrays: varyings, then frag coord, point coord */
    sgl_fs_lanes lanes;
} sgl_fs_scatter;

SGL_HIDDEN void sgl_fs_scatter_begin(sgl_fs_scatter *q, sgl_context *ctx, sgl_fs_state *s, sgl_fs_eval_fn eval,
                                     const void *prim, bool front_facing, bool antialiased);
/* Fragment (x, y) with depth z (in [0,1]) and coverage (1 unless
 * antialiased). */
SGL_HIDDEN void sgl_fs_scatter_add(sgl_fs_scatter *q, int x, int y, float z, float coverage);
/* The same with the inputs of primitive `prim` evaluated at (ex, ey) and
 * one pixel right and up from there instead of at the pixel centres (an
 * antialiased polygon's fragment takes its data at the centroid of its
 * part of the pixel, raster/smooth_polygon.c); gl_FragCoord.xy stays the
 * pixel centre. */
SGL_HIDDEN void sgl_fs_scatter_add_at(sgl_fs_scatter *q, const void *prim, int x, int y, float ex, float ey, float z,
                                      float coverage);
/* Shades what is queued (sgl_fs_scatter_add does when 16 are). */
SGL_HIDDEN void sgl_fs_scatter_end(sgl_fs_scatter *q);

/* A triangle's inputs at any position: its planes (antialiased polygons,
 * raster/smooth_polygon.c; prim is an sgl_fs_triangle). */
SGL_HIDDEN void sgl_fs_triangle_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi);

/* A line segment's inputs (§3.4.1-3.4.2): its end points' values, blended
 * with the perspective-correct weight of eq. 3.5 at the parameter t of the
 * position -- along the major axis (aliased lines, as line.c's walk) or
 * the projection onto the segment (antialiased), clamped to [0, 1]. The
 * colours are front colours, the flat vertex's when flat shaded. */
typedef struct sgl_fs_line {
    const sgl_fs_state *s;
    bool projected, x_major;
    double ax, ay, dx, dy, len2;
    float wa, wb, za, zb;
    float va[SGL_FS_IN_COUNT], vb[SGL_FS_IN_COUNT];
} sgl_fs_line;
SGL_HIDDEN void sgl_fs_line_setup(const sgl_fs_state *s, const sgl_raster_prim *p, bool projected, sgl_fs_line *l);
SGL_HIDDEN void sgl_fs_line_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi);

/* A point's inputs (§3.3): the vertex's values everywhere; gl_PointCoord
 * (GL 2.0 §3.3.1) s = 1/2 + (x - x_w) / size, t = 1/2 -+ (y - y_w) / size
 * (minus for the UPPER_LEFT origin), which point sprites also give the
 * texture coordinates of units with COORD_REPLACE, as (s, t, 0, 1). */
typedef struct sgl_fs_point {
    const sgl_fs_state *s;
    float xw, yw, inv_size, t_sign, z, w;
    unsigned replace;          /* units whose coordinates are replaced */
    float vals[SGL_FS_IN_COUNT];
} sgl_fs_point;
SGL_HIDDEN void sgl_fs_point_setup(const sgl_fs_state *s, const sgl_context *ctx, const sgl_raster_prim *p,
                                   bool sprite, float size, sgl_fs_point *pt);
SGL_HIDDEN void sgl_fs_point_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi);

/* Pixel rectangles and bitmaps (GL 2.0 §3.6.5, §3.7, §3.11): the raster
 * position's values, the colour the pixel's own (sgl_fs_raster_pos_color
 * before each fragment); user varyings read 0. */
SGL_HIDDEN void sgl_fs_raster_pos_setup(const sgl_fs_state *s, const sgl_context *ctx, sgl_fs_point *pt);
SGL_HIDDEN void sgl_fs_raster_pos_color(sgl_fs_point *pt, const float color[4]);

#endif
