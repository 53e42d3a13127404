/* Primitive assembly (GL 2.1 spec 2.6.1, figure 2.2/2.3; course notes
 * Part I, the primitive list): turns the vertex stream between glBegin and
 * glEnd into points, lines and triangles, with the spec's provoking vertex
 * (table 2.? "provoking vertex": the last vertex of each line, triangle and
 * quad, the first of a polygon) and edge flags. Incomplete primitives are
 * dropped (spec 2.6.1: "extra vertices are ignored"). Only a few vertices
 * are kept, so arbitrarily long strips and polygons need no storage. */
#include "geom/geom.h"
#include "geom/vertex_program.h"
#include "trace/trace.h"

#include <stdlib.h>
#include <string.h>

/* Quadrilaterals are split into two triangles along a diagonal the spec
 * leaves open. Mesa splits along 0-2 when no vertex of the draw needs
 * clipping and along 1-3 (v0 v1 v3, v1 v2 v3) when one does (its clipping
 * path decomposes primitives differently). With smooth shading the
 * diagonal shows, so softgl holds the quads of a glBegin/glEnd (or of a
 * vertex-array draw) until the end and splits them the same way. (Quad
 * strips are split along 2i - 2i+3 on both of Mesa's paths; they are held
 * too, to share the code.) */
static void emit_quad(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *c,
                      const sgl_vertex *d, const sgl_vertex *provoking, bool ea, bool eb, bool ec, bool ed,
                      bool split13);

/* Fill slot out with the vertex: processed from obj, or copied from pre
 * (already processed). */
static void produce(sgl_context *ctx, const float *obj, const sgl_vertex *pre, sgl_vertex *out)
{
    if (pre)
        sgl_vertex_copy(ctx, out, pre);
    else
        sgl_geom_process_vertex(ctx, obj, out);
    ctx->assembly.last = out;
}

static bool hold_vertex(sgl_context *ctx, const float obj[4], const sgl_vertex *pre)
{
    sgl_assembly *as = &ctx->assembly;
    unsigned n = as->count - 1;
    if (n >= as->held_cap) {
        unsigned cap = as->held_cap ? as->held_cap * 2 : 64;
        sgl_vertex *nb = realloc(as->held, (size_t)cap * sizeof(*nb));
        if (!nb) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to hold the primitive's vertices");
            as->count--;
            return false;
        }
        as->held = nb;
        as->held_cap = cap;
    }
    produce(ctx, obj, pre, &as->held[n]);
    if (as->held[n].clipmask) as->held_clipped = true;
    return true;
}

static void emit_held(sgl_context *ctx)
{
    sgl_assembly *as = &ctx->assembly;
    const sgl_vertex *h = as->held;
    unsigned n = as->count;
    /* Mesa's 1-3 split of quads: whenever the draw needs clipping or is
     * flat shaded (measured: tests/ref quads, flat_provoking). */
    bool split13 = as->held_clipped || ctx->raster.shade_model == GL_FLAT;
    if (as->mode == GL_QUADS) {
        for (unsigned i = 0; i + 3 < n; i += 4)
            emit_quad(ctx, &h[i], &h[i + 1], &h[i + 2], &h[i + 3], &h[i + 3], h[i].edge, h[i + 1].edge,
                      h[i + 2].edge, h[i + 3].edge, split13);
    } else {
        /* quad strip: quad (2i, 2i+1, 2i+3, 2i+2), every edge a boundary;
         * Mesa splits these along 2i - 2i+3 on both of its paths */
        for (unsigned i = 0; i + 3 < n; i += 2)
            emit_quad(ctx, &h[i], &h[i + 1], &h[i + 3], &h[i + 2], &h[i + 3], true, true, true, true, false);
    }
}

static void emit_tri(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *c,
                     const sgl_vertex *provoking, bool e0, bool e1, bool e2)
{
    sgl_triangle t = {{a, b, c}, provoking, {e0, e1, e2}};
    sgl_geom_triangle(ctx, &t);
}

void sgl_geom_begin(sgl_context *ctx, GLenum mode)
{
    sgl_geom_polygon_end(ctx); /* none is open across glBegin/glEnd pairs */
    sgl_update_derived(ctx);
    /* Fixed function through and through (the common case) skips the
     * call; it resets the frozen program state after a program's draw. */
    if (ctx->program.executable || ctx->program.vertex_running || ctx->program.fragment_tex_units)
        sgl_vertex_program_begin(ctx);
    ctx->assembly.inside = true;
    ctx->assembly.mode = mode;
    ctx->assembly.count = 0;
    ctx->assembly.stipple_counter = 0;
    ctx->assembly.held_clipped = false;
    SGL_TRACE(sgl_trace_draw(ctx, mode));
}

static void assemble(sgl_context *ctx, const float *obj, const sgl_vertex *pre)
{
    sgl_assembly *as = &ctx->assembly;
    if (ctx->derived_dirty) sgl_update_derived(ctx);
    sgl_vertex *v = as->v;
    unsigned n = as->count++;

    switch (as->mode) {
    case GL_POINTS:
        produce(ctx, obj, pre, &v[0]);
        sgl_geom_point(ctx, &v[0]);
        break;
    case GL_LINES:
        produce(ctx, obj, pre, &v[n & 1]);
        if (n & 1) sgl_geom_line(ctx, &v[0], &v[1], &v[1], true);
        break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: {
        /* slot 0: first vertex (for the loop), slots 1/2 alternate. */
        if (n == 0) {
            produce(ctx, obj, pre, &v[0]);
            sgl_geom_polygon_begin(ctx);
            break;
        }
        sgl_vertex *prev = (n == 1) ? &v[0] : &v[1 + ((n - 1) & 1)];
        sgl_vertex *cur = &v[1 + (n & 1)];
        produce(ctx, obj, pre, cur);
        sgl_geom_line(ctx, prev, cur, cur, n == 1);
        break;
    }
    case GL_TRIANGLES: {
        unsigned k = n % 3;
        produce(ctx, obj, pre, &v[k]);
        if (k == 2)
            emit_tri(ctx, &v[0], &v[1], &v[2], &v[2], v[0].edge, v[1].edge, v[2].edge);
        break;
    }
    case GL_TRIANGLE_STRIP: {
        sgl_vertex *cur = &v[n % 3];
        produce(ctx, obj, pre, cur);
        if (n >= 2) {
            const sgl_vertex *a = &v[(n - 2) % 3], *b = &v[(n - 1) % 3];
            /* Odd triangles swap their first two vertices so every triangle
             * of the strip has the orientation of the first (spec 2.6.1). */
            if (n & 1)
                emit_tri(ctx, b, a, cur, cur, true, true, true);
            else
                emit_tri(ctx, a, b, cur, cur, true, true, true);
        }
        break;
    }
    case GL_TRIANGLE_FAN: {
        if (n == 0) {
            produce(ctx, obj, pre, &v[0]);
            sgl_geom_polygon_begin(ctx);
            break;
        }
        sgl_vertex *cur = &v[1 + (n & 1)];
        produce(ctx, obj, pre, cur);
        if (n >= 2) emit_tri(ctx, &v[0], &v[1 + ((n - 1) & 1)], cur, cur, true, true, true);
        break;
    }
    case GL_QUADS:
    case GL_QUAD_STRIP:
        hold_vertex(ctx, obj, pre);
        break;
    case GL_POLYGON: {
        /* A convex polygon as a fan around its first vertex (spec 2.6.1).
         * The newest triangle is kept pending until the next vertex or
         * glEnd, because only then is it known whether its closing edge
         * (back to vertex 0) is a boundary edge. slot 0: first vertex;
         * slots 1,2,3 rotate. */
        if (n == 0) {
            produce(ctx, obj, pre, &v[0]);
            sgl_geom_polygon_begin(ctx);
            break;
        }
        sgl_vertex *cur = &v[1 + (n - 1) % 3];
        produce(ctx, obj, pre, cur);
        if (n >= 3) {
            const sgl_vertex *a = &v[1 + (n - 3) % 3], *b = &v[1 + (n - 2) % 3];
            emit_tri(ctx, &v[0], a, b, &v[0], n == 3 ? v[0].edge : false, a->edge, false);
        }
        break;
    }
    default:
        break;
    }
}

void sgl_geom_vertex(sgl_context *ctx, const float obj[4])
{
    if (ctx->program.vertex_running)
        sgl_vertex_program_queue(ctx, obj); /* assembled when its block has run */
    else
        assemble(ctx, obj, NULL);
}

void sgl_geom_vertex_processed(sgl_context *ctx, const sgl_vertex *v) { assemble(ctx, NULL, v); }

void sgl_geom_end(sgl_context *ctx)
{
    if (ctx->program.vertex_running) sgl_vertex_program_flush(ctx);
    sgl_assembly *as = &ctx->assembly;
    sgl_vertex *v = as->v;
    unsigned n = as->count;
    if (as->mode == GL_QUADS || as->mode == GL_QUAD_STRIP) {
        emit_held(ctx);
    } else if (as->mode == GL_LINE_LOOP && n >= 2) {
        sgl_vertex *last = &v[1 + ((n - 1) & 1)];
        sgl_geom_line(ctx, last, &v[0], &v[0], false);
    } else if (as->mode == GL_POLYGON && n >= 3) {
        /* the pending triangle (0, n-2, n-1) closes the polygon */
        const sgl_vertex *a = &v[1 + (n - 3) % 3], *b = &v[1 + (n - 2) % 3];
        emit_tri(ctx, &v[0], a, b, &v[0], n == 3 ? v[0].edge : false, a->edge, b->edge);
    }
    if (as->mode == GL_POLYGON && n >= 1) sgl_geom_polygon_end(ctx);
    as->inside = false;
    as->count = 0;
}

/* The quad a b c d (its vertices in order around it), split along a-c or,
 * with split13, along b-d. */
static void emit_quad(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, const sgl_vertex *c,
                      const sgl_vertex *d, const sgl_vertex *provoking, bool ea, bool eb, bool ec, bool ed,
                      bool split13)
{
    sgl_geom_polygon_begin(ctx);
    if (split13) {
        emit_tri(ctx, a, b, d, provoking, ea, false, ed);
        emit_tri(ctx, b, c, d, provoking, eb, ec, false);
    } else {
        emit_tri(ctx, a, b, c, provoking, ea, eb, false);
        emit_tri(ctx, a, c, d, provoking, false, ec, ed);
    }
    sgl_geom_polygon_end(ctx);
}
