/* Fragment programs (GL 2.1 §3.11 "Fragment Shaders"): a linked
 * program's fragment IR replaces texturing, colour sum and fog (§3.8-3.10)
 * for the fragments raster/ produces; everything after (pixel ownership,
 * scissor, alpha test, stencil, depth, occlusion count, blending, dither,
 * logic op, masks) stays fixed function (fragment.c, fed a batch whose
 * colour the program computed).
 *
 * raster/ hands the program 64 lanes at a time, laid out as glsl/ir.h's
 * 2x2 quads (sgl_fs_lanes): the fragments (`covered`) and the helper lanes
 * that complete their quads, which run (so dFdx/dFdy and the texture
 * level of detail see neighbours) but are never written. The producer
 * fills the program's input slots (sgl_fs_input) before sgl_fs_shade. The
 * program runs in the calling thread, after the binned primitives before it
 * are drawn. */
#ifndef SGL_FRAGMENT_PROGRAM_H
#define SGL_FRAGMENT_PROGRAM_H

#include "fragment/fragment.h"
#include "glsl/program.h"
#include "texture/shader_sample.h"

typedef struct sgl_fs_state sgl_fs_state;

/* The varying slots of a program that come from the vertices (colours,
 * texture coordinates, fog, user varyings: everything but gl_FragCoord,
 * gl_FrontFacing and gl_PointCoord), in increasing slot order. */
typedef struct sgl_fs_varyings {
    int count;
    uint16_t slot[SGL_FS_IN_COUNT];
} sgl_fs_varyings;

/* The fragment program to run for the context's current state, ready
 * (uniforms copied, sampler bound), or NULL when fixed function shades the
 * fragments (no program, or a program without a fragment shader). Asked
 * once per primitive. */
SGL_HIDDEN sgl_fs_state *sgl_fs_begin(sgl_context *ctx);
SGL_HIDDEN const sgl_fs_varyings *sgl_fs_varyings_of(const sgl_fs_state *s);
/* The SGL_IR_LANES values of input slot `slot`, NULL when the program
 * does not read it (for the bool gl_FrontFacing, 0/1 as int32_t). */
SGL_HIDDEN float *sgl_fs_input(sgl_fs_state *s, uint32_t slot);

/* The execution the inputs go into (for raster/shade.h's fill). */
SGL_HIDDEN sgl_ir_exec *sgl_fs_exec(sgl_fs_state *s);

/* One run's lanes: window position (of the fragments; helpers' are not
 * used), depth as the fixed-function path would use it (clamped to
 * [0,1]), coverage of an antialiased primitive. */
typedef struct sgl_fs_lanes {
    int x[SGL_IR_LANES], y[SGL_IR_LANES];
    float z[SGL_IR_LANES];
    float coverage[SGL_IR_LANES];
    uint64_t covered;          /* the fragments */
    bool front_facing;
    bool antialiased;          /* coverage[] multiplies the program's alpha (§3.12) */
} sgl_fs_lanes;

/* The lanes a run needs for `covered`: every lane of a quad with a
 * fragment. */
static inline uint64_t sgl_fs_quad_mask(uint64_t covered)
{
    uint64_t t = covered | (covered >> 1);
    t |= t >> 2;
    return (t & 0x1111111111111111ull) * 0xF;
}

/* Runs the program on the quads of l->covered (the inputs filled), then
 * sends the fragments it did not discard through the per-fragment
 * operations: colour gl_FragColor (every draw buffer) or gl_FragData[i]
 * (draw buffer i), clamped to [0,1] (§3.11.6); depth gl_FragDepth clamped
 * to [0,1] when the program writes it, else l->z. gl_FrontFacing is filled
 * here from l->front_facing. */
SGL_HIDDEN void sgl_fs_shade(sgl_context *ctx, sgl_fs_state *s, const sgl_fs_lanes *l);

SGL_HIDDEN void sgl_fs_free(sgl_context *ctx);

#endif
