/* Vertex programs (GL 2.1 spec 2.15 "Vertex Shaders"): while the
 * executable in use has a vertex stage, vertices are not transformed, lit
 * or texgen'd by fixed function; the program's IR runs over blocks of up
 * to SGL_IR_LANES vertices instead. The attributes it reads (generic
 * attribute i in slots 4 i.., attribute 0 the vertex as submitted, the
 * conventional gl_Normal, gl_Color, ... at SGL_VS_IN_*; glsl/program.h) are
 * taken from the current values when each vertex is specified -- vertex
 * arrays set them per element (api/gl_array.c) -- and the outputs become
 * an sgl_vertex (context.h says which field holds which varying), which
 * primitive assembly receives in submission order. */
#ifndef SGL_GEOM_VERTEX_PROGRAM_H
#define SGL_GEOM_VERTEX_PROGRAM_H

#include "glsl/program.h"
#include "state/context.h"

/* The executable in use has a vertex stage (asked before a draw begins;
 * during one, ctx->program.vertex_running holds the frozen answer). */
static inline bool sgl_vertex_program_in_use(const sgl_context *ctx)
{
    return ctx->program.executable && ctx->program.executable->ir[SGL_GLSL_STAGE_VERTEX];
}

/* At sgl_geom_begin: freezes ctx->program.vertex_running, vertex_varyings
 * and fragment_tex_units for the draw; with a vertex program, makes its
 * execution ready (recreated when the executable changed, the built-in
 * state and the uniforms copied when they changed). False (and fixed
 * function) when there is no vertex program or no memory for it. */
SGL_HIDDEN bool sgl_vertex_program_begin(sgl_context *ctx);
/* A vertex with object coordinates obj (generic attribute 0) and the
 * current values of the other attributes: queued; a full block runs and
 * is assembled. */
SGL_HIDDEN void sgl_vertex_program_queue(sgl_context *ctx, const float obj[4]);
/* Runs the queued vertices and hands them to assembly (at glEnd, the end
 * of a draw, before anything that must see them drawn). */
SGL_HIDDEN void sgl_vertex_program_flush(sgl_context *ctx);
/* One vertex through the program, outside glBegin/glEnd (glRasterPos,
 * GL 2.0 spec 2.13): its outputs in *out, clipmask included. False when
 * there is no vertex program. */
SGL_HIDDEN bool sgl_vertex_program_run_one(sgl_context *ctx, const float obj[4], sgl_vertex *out);
/* Frees the context's vertex-stage execution (context teardown). */
SGL_HIDDEN void sgl_vertex_program_free(sgl_context *ctx);

#endif
