/* softgl's shader IR: what a GLSL shader is lowered to, and what the
 * interpreter (glsl/interp.c) runs over a block of fragments or vertices.
 *
 * Scalarized registers. A register holds one 32-bit value -- a float, an
 * int or a bool (0 or 1) -- per lane, for SGL_IR_LANES lanes at once
 * (structure of arrays: register r is SGL_IR_LANES consecutive values). A
 * vec4 is four registers; a mat3 nine, column by column. Every
 * instruction does one operation in every lane.
 *
 * Lanes. In the fragment stage the 64 lanes are one 8x8 block of pixels,
 * laid out so that each 2x2 quad is 4 consecutive lanes:
 *     quad = (y / 2) * 4 + x / 2,   lane = quad * 4 + (y % 2) * 2 + x % 2
 * (sgl_ir_lane() below), which is what dFdx/dFdy and the texture LOD read
 * (GLSL 1.20 §8.8: the derivative is the difference to the neighbour in
 * the quad). In the vertex stage the lanes are up to 64 vertices.
 *
 * Masks. The interpreter keeps an execution mask, one bit per lane
 * (uint64_t, bit i = lane i). A run starts with the mask the pipeline
 * passes (covered pixels and the helper pixels completing their quads; the
 * vertices present). if/else/loop/break/continue/return/discard narrow it;
 * an instruction writes only the lanes of the mask -- except that while
 * the mask is still the whole entry mask, lanes outside it are written too
 * (their values are never used, and unmasked stores are cheaper).
 * discard also takes the lanes out of the "live" mask that sgl_ir_exec_run
 * returns: the fragments that are written.
 *
 * Loop bound (issue 9: a runaway loop cannot hang the process). One loop
 * instance -- from entering its LOOP to leaving its ENDLOOP -- runs at most
 * SGL_IR_LOOP_MAX_ITERATIONS iterations, and all loops of one run together
 * at most SGL_IR_RUN_MAX_ITERATIONS; at the bound the loop is left as if
 * every lane had broken out of it, and sgl_ir_stats.loops_cut counts it.
 * A GLSL program cannot tell (the spec has no bound); piglit's loops run
 * far fewer iterations.
 *
 * Indexing. A register array is count * stride consecutive registers
 * (element k, component c is base + k * stride + c). LOAD_INDEX and
 * UNIFORM_INDEX clamp the per-lane index to [0, count - 1] (GLSL 1.20 §4.1.9
 * leaves an out-of-range index undefined; a clamped read is never a memory
 * error); STORE_INDEX drops the lanes whose index is out of range.
 *
 * Arithmetic is IEEE single precision, each operation rounded once (the
 * interpreter is built with -ffp-contract=off), and every built-in is the
 * function of glsl/builtin_math.h, so a lane computes exactly what the
 * constant folder computes with sgl_ir_run_single.
 */
#ifndef SGL_GLSL_IR_H
#define SGL_GLSL_IR_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "common.h"
#include "glsl/glsl_stage.h"

#define SGL_IR_LANES 64
#define SGL_IR_QUADS (SGL_IR_LANES / 4)
#define SGL_IR_LOOP_MAX_ITERATIONS 65536u
#define SGL_IR_RUN_MAX_ITERATIONS (1u << 20)
/* if/loop nesting (deeper is a builder error, which the front end reports) */
#define SGL_IR_MAX_DEPTH 64
/* registers per program (a register file is SGL_IR_LANES * 4 bytes each) */
#define SGL_IR_MAX_REGS 65536u

/* The lane of pixel (x, y), 0 <= x, y < 8, of a fragment block. */
static inline int sgl_ir_lane(int x, int y) { return ((y >> 1) * 4 + (x >> 1)) * 4 + (y & 1) * 2 + (x & 1); }

typedef uint32_t sgl_ir_reg;
#define SGL_IR_NOREG UINT32_MAX

typedef enum sgl_ir_type {
    SGL_IR_FLOAT,
    SGL_IR_INT,
    SGL_IR_BOOL, /* 0 or 1 */
} sgl_ir_type;

/* Where a register's value comes from. */
typedef enum sgl_ir_reg_class {
    SGL_IR_TEMP,    /* written by instructions */
    SGL_IR_CONST,   /* filled when an execution context is created */
    SGL_IR_UNIFORM, /* filled from the uniform block by sgl_ir_exec_set_uniforms */
    SGL_IR_INPUT,   /* written by the pipeline before each run (sgl_ir_exec_input) */
    SGL_IR_OUTPUT,  /* a temp the pipeline reads after the run; 0 in lanes never written */
} sgl_ir_reg_class;

/* The operations. "f" operands are float registers, "i" int, "b" bool, "x"
 * any type (the same for all x of one instruction). */
typedef enum sgl_ir_op {
    SGL_IR_MOV,      /* d = x */
    SGL_IR_SELECT,   /* d = b ? x : x */
    /* float arithmetic */
    SGL_IR_FADD, SGL_IR_FSUB, SGL_IR_FMUL, SGL_IR_FDIV, SGL_IR_FNEG,
    /* d = a * b + c, rounded twice (not fused): what sgl_ir_finish makes of
     * an FMUL whose only use is the FADD right after it, one pass over the
     * lanes instead of two */
    SGL_IR_FMAD,
    /* built-ins that are a few IEEE operations (inlined from builtin_math.h, vectorized) */
    SGL_IR_FABS, SGL_IR_FSIGN, SGL_IR_FFLOOR, SGL_IR_FCEIL, SGL_IR_FFRACT,
    SGL_IR_FMOD,        /* mod(a, b) */
    SGL_IR_FMIN, SGL_IR_FMAX,
    SGL_IR_FCLAMP,      /* clamp(a, lo, hi) */
    SGL_IR_FMIX,        /* mix(a, b, t) */
    SGL_IR_FSTEP,       /* step(edge, x) */
    SGL_IR_FSMOOTHSTEP, /* smoothstep(e0, e1, x) */
    SGL_IR_FSQRT, SGL_IR_FINVSQRT, SGL_IR_FRADIANS, SGL_IR_FDEGREES,
    /* built-ins calling the C library, one lane at a time */
    SGL_IR_FSIN, SGL_IR_FCOS, SGL_IR_FTAN, SGL_IR_FASIN, SGL_IR_FACOS, SGL_IR_FATAN,
    SGL_IR_FATAN2, /* atan(y, x) */
    SGL_IR_FPOW, SGL_IR_FEXP, SGL_IR_FLOG, SGL_IR_FEXP2, SGL_IR_FLOG2,
    /* int arithmetic (two's complement, wrapping; division: sgl_glsl_idiv) */
    SGL_IR_IADD, SGL_IR_ISUB, SGL_IR_IMUL, SGL_IR_IDIV, SGL_IR_INEG,
    /* comparisons, to bool */
    SGL_IR_FLT, SGL_IR_FLE, SGL_IR_FGT, SGL_IR_FGE, SGL_IR_FEQ, SGL_IR_FNE,
    SGL_IR_ILT, SGL_IR_ILE, SGL_IR_IGT, SGL_IR_IGE,
    SGL_IR_IEQ, SGL_IR_INE, /* also for bools */
    /* bool logic */
    SGL_IR_BAND, SGL_IR_BOR, SGL_IR_BXOR, SGL_IR_BNOT,
    /* conversions (GLSL 1.20 §5.4.1) */
    SGL_IR_I2F, SGL_IR_F2I, /* F2I: sgl_glsl_f2i (truncation, INT_MIN out of range) */
    SGL_IR_B2F, SGL_IR_F2B, SGL_IR_B2I, SGL_IR_I2B,
    /* derivatives over the 2x2 quad (fragment stage; 0 in the vertex stage
     * and in sgl_ir_run_single). One value per quad: dFdx is lane 1 - lane 0,
     * dFdy lane 2 - lane 0 of the quad, fwidth = abs(dFdx) + abs(dFdy). */
    SGL_IR_DDX, SGL_IR_DDY, SGL_IR_FWIDTH,
    /* d = array[clamp(i, 0, count - 1)]: src0 = index (int), src1 = the
     * array's first register, imm = count, aux = stride */
    SGL_IR_LOAD_INDEX,
    /* array[i] = x where 0 <= i < count: src0 = index, src1 = first register,
     * src2 = value, imm = count, aux = stride; no dst */
    SGL_IR_STORE_INDEX,
    /* d = uniform block word [off + clamp(i, 0, count - 1) * stride]:
     * src0 = index, src1 = off (a word offset, not a register), imm = count,
     * aux = stride */
    SGL_IR_UNIFORM_INDEX,
    /* texture lookup (§8.7) through the pipeline's callback: dst .. dst+3 =
     * r, g, b, a (four consecutive float registers); src0..2 = s, t, r
     * (SGL_IR_NOREG past the target's coordinates; the shadow targets'
     * depth reference is r); src3 = bias or lod (SGL_IR_NOREG for implicit);
     * imm = sampler index; aux = target | lod kind << 4 */
    SGL_IR_TEX,
    /* structured control flow; "target" is filled by the builder */
    SGL_IR_IF,       /* src0 = b */
    SGL_IR_ELSE,
    SGL_IR_ENDIF,
    SGL_IR_LOOP,
    /* optional, once per loop at the loop's own level, before a for's
     * increment: the lanes that took `continue` rejoin here */
    SGL_IR_CONTINUE_POINT,
    SGL_IR_ENDLOOP,
    SGL_IR_BREAK,    /* src0 = b or SGL_IR_NOREG (all active lanes) */
    SGL_IR_CONTINUE, /* src0 = b or SGL_IR_NOREG */
    SGL_IR_DISCARD,  /* src0 = b or SGL_IR_NOREG (fragment stage) */
    SGL_IR_RETURN,   /* from main: the active lanes stop, keeping their outputs */
    SGL_IR_END,      /* last instruction, added by sgl_ir_finish */
    SGL_IR_OP_COUNT
} sgl_ir_op;

/* ARB_texture_rectangle's lookups (texture2DRect*, shadow2DRect*) are
 * the 2D and SHADOW2D targets: the request's sampler index belongs to a
 * sampler2DRect / sampler2DRectShadow (sgl_glsl_program.samplers[i].dim),
 * whose s, t are in texels (not normalized) and whose level is always 0. */
typedef enum sgl_ir_tex_target {
    SGL_IR_TEX_1D, SGL_IR_TEX_2D, SGL_IR_TEX_3D, SGL_IR_TEX_CUBE,
    SGL_IR_TEX_SHADOW1D, SGL_IR_TEX_SHADOW2D,
} sgl_ir_tex_target;

typedef enum sgl_ir_lod_kind {
    SGL_IR_LOD_IMPLICIT, /* from the quad's derivatives (fragment), level 0 (vertex) */
    SGL_IR_LOD_BIAS,     /* implicit + a per-lane bias (fragment stage, §8.7) */
    SGL_IR_LOD_EXPLICIT, /* the *Lod functions: a per-lane level */
} sgl_ir_lod_kind;

typedef struct sgl_ir_insn {
    uint16_t op;  /* sgl_ir_op */
    uint16_t aux;
    sgl_ir_reg dst;
    sgl_ir_reg src[4];
    int32_t imm;
    int32_t target; /* control flow: where to go (see interp_core.h) */
} sgl_ir_insn;

typedef struct sgl_ir_program {
    sgl_glsl_stage stage;
    sgl_ir_insn *code;
    uint32_t ncode;
    uint32_t nregs;
    uint8_t *reg_type;  /* sgl_ir_type per register */
    uint8_t *reg_class; /* sgl_ir_reg_class per register */
    uint32_t *reg_data; /* CONST: the value's bits; UNIFORM: word offset; INPUT/OUTPUT: slot */
    uint32_t uniform_words; /* the uniform block words the program reads */
    uint32_t ninput_slots, noutput_slots;
    sgl_ir_reg *input_reg, *output_reg; /* per slot, SGL_IR_NOREG if unused */
    /* temps and outputs that a lane could read or leave unwritten (a temp
     * read before its first write, or read after the branch of its first
     * write has ended; an output first written inside an if/loop, after a
     * return, or never): zeroed at each run, so no lane sees another
     * block's values */
    uint32_t nzero;
    sgl_ir_reg *zero_reg;
    uint32_t max_depth;  /* nesting of if/loop */
} sgl_ir_program;

/* ---- Texture lookups: the pipeline's side ----
 * One call per TEX instruction per run, for all lanes at once. */
typedef struct sgl_ir_tex_request {
    uint32_t sampler;          /* the instruction's sampler index (the pipeline maps it to a unit) */
    sgl_ir_tex_target target;
    sgl_ir_lod_kind lod_kind;
    int lanes;                 /* SGL_IR_LANES, or 1 in sgl_ir_run_single */
    uint64_t mask;             /* the active lanes; the others' results are not used */
    const float *coord[3];     /* s, t, r per lane; NULL past the target's coordinates */
    const float *lod;          /* BIAS: the bias, EXPLICIT: the level, per lane; else NULL */
    /* IMPLICIT and BIAS in the fragment stage: per quad (lanes / 4 values),
     * the coordinates' differences along x and y in the quad, from which
     * the pipeline computes one LOD per quad (§3.8.8's rho). NULL in the
     * vertex stage (the level is then 0 + lod). */
    const float *ddx[3], *ddy[3];
} sgl_ir_tex_request;
typedef void (*sgl_ir_sample_fn)(void *user, const sgl_ir_tex_request *rq, float *const out[4]);

/* ---- The builder: what the front end's lowering calls ----
 *
 * Usage:
 *   sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
 *   sgl_ir_reg u = sgl_ir_input(b, 0);            // a varying component
 *   sgl_ir_reg k = sgl_ir_const_f(b, 0.5f);
 *   sgl_ir_reg t = sgl_ir_op2(b, SGL_IR_FMUL, u, k);
 *   sgl_ir_if(b, sgl_ir_op2(b, SGL_IR_FLT, t, k));
 *     sgl_ir_discard(b, SGL_IR_NOREG);
 *   sgl_ir_endif(b);
 *   sgl_ir_mov(b, sgl_ir_output(b, 0), t);        // gl_FragColor.r
 *   sgl_ir_program *p = sgl_ir_finish(b, &err);   // NULL + message on misuse
 *
 * Registers: sgl_ir_op1/2/3 allocate a fresh temp for the result (its type
 * from the operation); sgl_ir_emit writes an existing register (a
 * variable), which is how assignments inside if/loop are expressed --
 * the write is masked. A GLSL variable is one temp per component
 * (sgl_ir_temp), an array of them sgl_ir_temp_array. Constants are
 * deduplicated by value and type, uniforms by offset.
 *
 * Lowering notes for the front end:
 *  - while/for/do: sgl_ir_loop, the condition as sgl_ir_break(b, !cond)
 *    at the top (or bottom for do-while), sgl_ir_endloop. A for's
 *    increment goes after sgl_ir_continue_point, where the lanes that
 *    took `continue` rejoin, just before sgl_ir_endloop.
 *  - functions are inlined; a `return` inside one is a break out of a
 *    one-iteration loop wrapped around the inlined body (LOOP ... BREAK
 *    ENDLOOP), and the return value a temp assigned before the break.
 *    sgl_ir_return is main's return.
 *  - dot/length/normalize/cross/... : the sgl_ir_build_* helpers emit the
 *    operations in the order builtin_math.c computes them, so folded and
 *    run-time results agree.
 *  - the *Proj texture functions: pass proj (q) to sgl_ir_tex, which
 *    divides s, t (and r) by it first.
 *  - matrix products: the front end's loop over MUL/ADD; keep one order
 *    (the folder runs the same IR, so any fixed order agrees).
 * Errors (a type mismatch, a write to a constant, an unmatched else, out
 * of memory) make sgl_ir_finish return NULL with a message; the builder
 * keeps accepting calls until then, so the caller checks once. */
typedef struct sgl_ir_builder sgl_ir_builder;

SGL_HIDDEN sgl_ir_builder *sgl_ir_builder_create(sgl_glsl_stage stage);
SGL_HIDDEN void sgl_ir_builder_destroy(sgl_ir_builder *b); /* if not finished */

SGL_HIDDEN sgl_ir_reg sgl_ir_temp(sgl_ir_builder *b, sgl_ir_type type);
SGL_HIDDEN sgl_ir_reg sgl_ir_temp_array(sgl_ir_builder *b, sgl_ir_type type, uint32_t nregs);
SGL_HIDDEN sgl_ir_reg sgl_ir_const_f(sgl_ir_builder *b, float v);
SGL_HIDDEN sgl_ir_reg sgl_ir_const_i(sgl_ir_builder *b, int32_t v);
SGL_HIDDEN sgl_ir_reg sgl_ir_const_b(sgl_ir_builder *b, bool v);
/* A uniform component: word `offset` of the uniform block (floats and ints
 * as their bits, bools 0/1), the same in every lane. */
SGL_HIDDEN sgl_ir_reg sgl_ir_uniform(sgl_ir_builder *b, sgl_ir_type type, uint32_t offset);
/* An input component (varying, attribute, gl_FragCoord...) by slot. */
SGL_HIDDEN sgl_ir_reg sgl_ir_input(sgl_ir_builder *b, sgl_ir_type type, uint32_t slot);
/* An output component (gl_FragColor.r, a varying ...) by slot. */
SGL_HIDDEN sgl_ir_reg sgl_ir_output(sgl_ir_builder *b, sgl_ir_type type, uint32_t slot);
SGL_HIDDEN sgl_ir_type sgl_ir_reg_type(const sgl_ir_builder *b, sgl_ir_reg r);

/* dst = op(a, b, c) into an existing register (NOREG for unused sources). */
SGL_HIDDEN void sgl_ir_emit(sgl_ir_builder *b, sgl_ir_op op, sgl_ir_reg dst, sgl_ir_reg a, sgl_ir_reg bb,
                            sgl_ir_reg c);
SGL_HIDDEN void sgl_ir_mov(sgl_ir_builder *b, sgl_ir_reg dst, sgl_ir_reg src);
/* A fresh temp = op(...). */
SGL_HIDDEN sgl_ir_reg sgl_ir_op1(sgl_ir_builder *b, sgl_ir_op op, sgl_ir_reg a);
SGL_HIDDEN sgl_ir_reg sgl_ir_op2(sgl_ir_builder *b, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg bb);
SGL_HIDDEN sgl_ir_reg sgl_ir_op3(sgl_ir_builder *b, sgl_ir_op op, sgl_ir_reg a, sgl_ir_reg bb, sgl_ir_reg c);

SGL_HIDDEN sgl_ir_reg sgl_ir_load_index(sgl_ir_builder *b, sgl_ir_reg base, uint32_t count, uint32_t stride,
                                        sgl_ir_reg index);
SGL_HIDDEN void sgl_ir_store_index(sgl_ir_builder *b, sgl_ir_reg base, uint32_t count, uint32_t stride,
                                   sgl_ir_reg index, sgl_ir_reg value);
SGL_HIDDEN sgl_ir_reg sgl_ir_uniform_index(sgl_ir_builder *b, sgl_ir_type type, uint32_t offset, uint32_t count,
                                           uint32_t stride, sgl_ir_reg index);
/* out[0..3] receive the four result registers. coord has the target's
 * coordinates (1D 1, 2D 2, 3D/cube 3, shadow1D s and ref as coord[0] and
 * coord[2], shadow2D 3); proj is q for the *Proj forms, else NOREG; lod is
 * the bias or level (NOREG for implicit). */
SGL_HIDDEN void sgl_ir_tex(sgl_ir_builder *b, uint32_t sampler, sgl_ir_tex_target target, sgl_ir_lod_kind kind,
                           const sgl_ir_reg coord[3], sgl_ir_reg proj, sgl_ir_reg lod, sgl_ir_reg out[4]);

SGL_HIDDEN void sgl_ir_if(sgl_ir_builder *b, sgl_ir_reg cond);
SGL_HIDDEN void sgl_ir_else(sgl_ir_builder *b);
SGL_HIDDEN void sgl_ir_endif(sgl_ir_builder *b);
SGL_HIDDEN void sgl_ir_loop(sgl_ir_builder *b);
SGL_HIDDEN void sgl_ir_continue_point(sgl_ir_builder *b);
SGL_HIDDEN void sgl_ir_endloop(sgl_ir_builder *b);
SGL_HIDDEN void sgl_ir_break(sgl_ir_builder *b, sgl_ir_reg cond);    /* cond NOREG: unconditional */
SGL_HIDDEN void sgl_ir_continue(sgl_ir_builder *b, sgl_ir_reg cond);
SGL_HIDDEN void sgl_ir_discard(sgl_ir_builder *b, sgl_ir_reg cond);
SGL_HIDDEN void sgl_ir_return(sgl_ir_builder *b);

/* Geometric built-ins (§8.4) on n-component vectors of float registers, in
 * builtin_math.c's order of operations. */
SGL_HIDDEN sgl_ir_reg sgl_ir_build_dot(sgl_ir_builder *b, const sgl_ir_reg *x, const sgl_ir_reg *y, int n);
SGL_HIDDEN sgl_ir_reg sgl_ir_build_length(sgl_ir_builder *b, const sgl_ir_reg *x, int n);
SGL_HIDDEN sgl_ir_reg sgl_ir_build_distance(sgl_ir_builder *b, const sgl_ir_reg *p0, const sgl_ir_reg *p1, int n);
SGL_HIDDEN void sgl_ir_build_normalize(sgl_ir_builder *b, const sgl_ir_reg *x, int n, sgl_ir_reg *out);
SGL_HIDDEN void sgl_ir_build_cross(sgl_ir_builder *b, const sgl_ir_reg x[3], const sgl_ir_reg y[3], sgl_ir_reg out[3]);
SGL_HIDDEN void sgl_ir_build_faceforward(sgl_ir_builder *b, const sgl_ir_reg *N, const sgl_ir_reg *I,
                                         const sgl_ir_reg *Nref, int n, sgl_ir_reg *out);
SGL_HIDDEN void sgl_ir_build_reflect(sgl_ir_builder *b, const sgl_ir_reg *I, const sgl_ir_reg *N, int n,
                                     sgl_ir_reg *out);
SGL_HIDDEN void sgl_ir_build_refract(sgl_ir_builder *b, const sgl_ir_reg *I, const sgl_ir_reg *N, sgl_ir_reg eta,
                                     int n, sgl_ir_reg *out);

/* The program, or NULL with *error set to a static message (the builder is
 * freed either way). */
SGL_HIDDEN sgl_ir_program *sgl_ir_finish(sgl_ir_builder *b, const char **error);
SGL_HIDDEN void sgl_ir_program_free(sgl_ir_program *p);
/* The operation's name ("fadd"), for dumps and tests. */
SGL_HIDDEN const char *sgl_ir_op_name(sgl_ir_op op);
/* The program as text, one instruction a line ("  12  fadd r7 = r3, c2"
 * with registers named by class: r temp, c const, u uniform, i input,
 * o output, and "-> 15" for jump targets), malloc'd; NULL when out of
 * memory. For debugging the lowering and for test failures. */
SGL_HIDDEN char *sgl_ir_dump(const sgl_ir_program *p);

/* ---- Running a program ---- */
typedef struct sgl_ir_stats {
    uint64_t runs;
    uint64_t loop_iterations; /* back edges taken */
    uint64_t loops_cut;       /* loop instances stopped by the bound */
} sgl_ir_stats;

typedef struct sgl_ir_exec sgl_ir_exec;

/* An execution context: the register file of one program (one per thread).
 * NULL when out of memory. */
SGL_HIDDEN sgl_ir_exec *sgl_ir_exec_create(const sgl_ir_program *p);
SGL_HIDDEN void sgl_ir_exec_destroy(sgl_ir_exec *e);
/* Copies the uniform block (nwords 32-bit words; the words past nwords that
 * the program reads are 0) and fills the uniform registers. */
SGL_HIDDEN void sgl_ir_exec_set_uniforms(sgl_ir_exec *e, const uint32_t *block, size_t nwords);
SGL_HIDDEN void sgl_ir_exec_set_sampler(sgl_ir_exec *e, sgl_ir_sample_fn fn, void *user);
/* The SGL_IR_LANES values of an input slot, for the pipeline to fill before
 * a run (NULL if the program does not read the slot; for an int input,
 * cast to int32_t *). */
SGL_HIDDEN float *sgl_ir_exec_input(sgl_ir_exec *e, uint32_t slot);
/* The SGL_IR_LANES values of an output slot after a run (NULL if unused). */
SGL_HIDDEN const float *sgl_ir_exec_output(const sgl_ir_exec *e, uint32_t slot);
/* Runs the program on the lanes of `lanes` (bit i = lane i); returns the
 * lanes not discarded. 4-lane SSE2 or 8-lane AVX2 code, chosen once at run
 * time (SOFTGL_AVX2=0 keeps SSE2), with identical results. */
SGL_HIDDEN uint64_t sgl_ir_exec_run(sgl_ir_exec *e, uint64_t lanes);
SGL_HIDDEN const sgl_ir_stats *sgl_ir_exec_stats(const sgl_ir_exec *e);

/* One lane, for the constant folder: regs has p->nregs words. The caller
 * sets the INPUT registers' words (if any); constants and uniforms (from
 * `uniforms`, nwords words, may be NULL) are filled here, the rest zeroed,
 * then the program runs once and every register's final value is in regs.
 * Derivatives are 0; TEX returns 0 without a sampler. Returns false if the
 * lane was discarded. stats may be NULL. */
SGL_HIDDEN bool sgl_ir_run_single(const sgl_ir_program *p, const uint32_t *uniforms, size_t nwords, uint32_t *regs,
                                  sgl_ir_sample_fn sampler, void *user, sgl_ir_stats *stats);

#endif
