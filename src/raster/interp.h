/* Attribute interpolation over a primitive (GL 2.1 spec 3.5.1, eq. 3.6:
 * perspective-correct barycentric interpolation; 3.4.1 for lines). */
#ifndef SGL_INTERP_H
#define SGL_INTERP_H

#include "fragment/fragment.h"
#include "raster/raster.h"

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
