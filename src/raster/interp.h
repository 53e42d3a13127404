/* Attribute interpolation over a primitive (GL 2.1 spec 3.5.1, eq. 3.6:
 * perspective-correct barycentric interpolation; 3.4.1 for lines). */
#ifndef SGL_INTERP_H
#define SGL_INTERP_H

#include "fragment/fragment.h"
#include "raster/raster.h"

#include <math.h>

/* Attribute slots interpolated for a fragment: color(4), spec(4), fog(1),
 * then (s,t,r,q) of each texture unit. Only the leading `count` slots
 * that the current state needs are interpolated. */
#define SGL_INTERP_COLOR 0
#define SGL_INTERP_SPEC 4
#define SGL_INTERP_FOG 8
#define SGL_INTERP_TEX0 9
#define SGL_INTERP_COUNT (SGL_INTERP_TEX0 + 4 * SGL_MAX_TEXTURE_UNITS)
/* Unit 0's s, t and q (k = 0, 1, 2): what the tile kernels interpolate. */
#define SGL_INTERP_TEX0_STQ(k) (SGL_INTERP_TEX0 + ((k) < 2 ? (k) : 3))

typedef struct sgl_interp {
    int count;                 /* attributes in use (leading slots) */
    bool perspective;          /* 1/w differs between the vertices */
    bool flat;                 /* colours are constant */
    float flat_color[4], flat_spec[4];
    /* a(x,y) = a0 + dadx * x + dady * y, for a/w (perspective) or a */
    float a0[SGL_INTERP_COUNT], dadx[SGL_INTERP_COUNT], dady[SGL_INTERP_COUNT];
    float w0, dwdx, dwdy;      /* 1/w plane */
    float z0, dzdx, dzdy;      /* window z plane (always linear) */
} sgl_interp;

/* A triangle's attribute planes (spec 3.5.1, eq. 3.6) in window
 * coordinates: a(x, y) = a0 + dadx x + dady y through the values at the
 * three vertices, from vertex 0's position and the edges to vertices 1 and
 * 2. */
typedef struct sgl_plane_frame {
    float x0, y0, x10, y10, x20, y20, inv_area;
} sgl_plane_frame;

static inline void sgl_plane_frame_init(sgl_plane_frame *f, const sgl_vertex *v0, const sgl_vertex *v1,
                                        const sgl_vertex *v2, int64_t snapped_area2)
{
    f->x0 = v0->win[0];
    f->y0 = v0->win[1];
    f->x10 = v1->win[0] - f->x0;
    f->y10 = v1->win[1] - f->y0;
    f->x20 = v2->win[0] - f->x0;
    f->y20 = v2->win[1] - f->y0;
    float farea = f->x10 * f->y20 - f->x20 * f->y10;
    if (farea == 0.0f || !isfinite(farea))
        farea = (float)snapped_area2 / (float)(SGL_SUBPIXEL_ONE * SGL_SUBPIXEL_ONE);
    f->inv_area = 1.0f / farea;
}

static inline void sgl_plane_setup(const sgl_plane_frame *f, float f0, float f1, float f2, float *a0, float *dadx,
                                   float *dady)
{
    float d1 = f1 - f0, d2 = f2 - f0;
    *dadx = (d1 * f->y20 - d2 * f->y10) * f->inv_area;
    *dady = (d2 * f->x10 - d1 * f->x20) * f->inv_area;
    *a0 = f0 - *dadx * f->x0 - *dady * f->y0;
}

/* Fill the per-vertex values of vertex v into vals[] (the slots above). */
SGL_HIDDEN int sgl_interp_gather(const sgl_frag_needs *needs, const sgl_vertex *v, int color_index,
                                 float vals[SGL_INTERP_COUNT]);
/* Evaluate n fragments of row y starting at pixel x0 (centres x0+0.5 ...,
 * y+0.5) into the batch from index b->n on, stepping the planes
 * incrementally. The batch must have room for n fragments. */
SGL_HIDDEN void sgl_interp_span(const sgl_interp *ip, int x0, int y, int n, sgl_frag_batch *b);
/* Store interpolated values (the slots above, `count` of them) as fragment
 * i's colour, secondary colour, fog and texture coordinates; colours come
 * from `flat` instead when it is not NULL. Texture derivatives are set to
 * zero (the caller may overwrite them). */
SGL_HIDDEN void sgl_interp_store(const float *vals, int count, const sgl_vertex *flat, int color_index,
                                 sgl_frag_batch *b, int i);
/* Evaluate at window position (x,y) into fragment i of batch b. */
SGL_HIDDEN void sgl_interp_fragment(const sgl_interp *ip, float x, float y, sgl_frag_batch *b, int i);

#endif
