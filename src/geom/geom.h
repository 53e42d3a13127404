/* The geometry stage (DESIGN.md, geom/): per-vertex processing, primitive
 * assembly, clipping, perspective division, viewport mapping, culling and
 * polygon mode. It hands screen-space primitives to raster/. */
#ifndef SGL_GEOM_H
#define SGL_GEOM_H

#include "state/context.h"

#include <stddef.h>
#include <string.h>

/* A triangle in clip space as it leaves primitive assembly. edge[i] is the
 * boundary flag of the edge from v[i] to v[(i+1)%3] (spec 2.6.2, 3.5.4). */
typedef struct sgl_triangle {
    const sgl_vertex *v[3];
    const sgl_vertex *provoking;
    bool edge[3];
} sgl_triangle;

/* *d = *s without the user varyings no vertex program of this draw
 * writes (all of them without one): vary[] is most of sgl_vertex, and the
 * hot paths copy vertices a few times each. */
static inline void sgl_vertex_copy(const sgl_context *ctx, sgl_vertex *d, const sgl_vertex *s)
{
    memcpy(d, s, offsetof(sgl_vertex, vary));
    int n = ctx->program.vertex_varyings;
    if (n) memcpy(d->vary, s->vary, (size_t)n * sizeof(float));
}

/* Called once at glBegin/draw-call time: freezes derived state. */
SGL_HIDDEN void sgl_geom_begin(sgl_context *ctx, GLenum mode);
SGL_HIDDEN void sgl_geom_end(sgl_context *ctx);
/* Process one vertex whose object coordinates are obj, with the context's
 * current attributes (spec 2.7), and feed it to primitive assembly. */
SGL_HIDDEN void sgl_geom_vertex(sgl_context *ctx, const float obj[4]);
/* The same for a vertex processed before in this glBegin/glEnd (a
 * post-transform cache hit of an element draw): assembled as it is. */
SGL_HIDDEN void sgl_geom_vertex_processed(sgl_context *ctx, const sgl_vertex *v);

/* Per-vertex transform and colouring without assembly. */
/* The same, with the texture coordinates (texgen, texture matrix) of only
 * the units in tex_units computed; the others keep the current
 * coordinates untransformed. */
SGL_HIDDEN void sgl_geom_process_vertex_units(sgl_context *ctx, const float obj[4], sgl_vertex *out,
                                              unsigned tex_units);
/* The units whose coordinates a vertex must carry: those with a texture
 * target enabled or that a fragment program reads (nothing else reads them
 * in GL_RENDER mode), and unit 0 in feedback mode (spec 5.3 returns its
 * coordinates). */
static inline unsigned sgl_geom_tex_coord_units(const sgl_context *ctx)
{
    /* A fragment program reads gl_TexCoord[u] whether or not unit u has
     * a target enabled (frozen at sgl_geom_begin). */
    unsigned m = (ctx->render_mode == GL_FEEDBACK ? 1u : 0u) | ctx->program.fragment_tex_units;
    /* Per vertex: a unit's four enables (1D..cube) read as one word, and
     * the rectangle one. */
    _Static_assert(sizeof ctx->texture_enabled[0] == 5, "five bool enables per unit");
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        uint32_t e;
        memcpy(&e, ctx->texture_enabled[u], sizeof e);
        m |= (unsigned)(e != 0 || ctx->texture_enabled[u][4]) << u;
    }
    return m;
}
static inline void sgl_geom_process_vertex(sgl_context *ctx, const float obj[4], sgl_vertex *out)
{
    sgl_geom_process_vertex_units(ctx, obj, out, sgl_geom_tex_coord_units(ctx));
}

/* Primitive back end (geom/primitive.c): clip, divide, viewport, cull, rasterize. */
SGL_HIDDEN void sgl_geom_point(sgl_context *ctx, const sgl_vertex *v);
SGL_HIDDEN void sgl_geom_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b,
                              const sgl_vertex *provoking, bool reset_stipple);
SGL_HIDDEN void sgl_geom_triangle(sgl_context *ctx, const sgl_triangle *tri);
/* The triangles between these calls are one polygon's decomposition (a
 * quad's two, a GL_POLYGON's fan): antialiasing covers the polygon as a
 * whole (spec 3.5.3). */
SGL_HIDDEN void sgl_geom_polygon_begin(sgl_context *ctx);
SGL_HIDDEN void sgl_geom_polygon_end(sgl_context *ctx);

/* Clip-space to window-space mapping (spec 2.11.1): perspective division
 * then viewport and depth range. */
SGL_HIDDEN void sgl_geom_to_window(const sgl_context *ctx, sgl_vertex *v);
/* Outcodes of v against the frustum planes (bits 0..5) and enabled user
 * clip planes (bits 6..11). */
SGL_HIDDEN unsigned sgl_geom_clipmask(const sgl_context *ctx, const sgl_vertex *v);

#endif
