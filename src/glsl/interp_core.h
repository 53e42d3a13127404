/* The IR interpreter's loop, written once and included by glsl/interp.c
 * once per lane count and instruction set:
 *   KL        lanes: SGL_IR_LANES, or 1 (sgl_ir_run_single)
 *   KNAME(x)  this copy's name for x
 *   KTARGET   the function attribute enabling its instruction set
 * Each operation is a loop over the KL lanes of plain C expressions --
 * the inline functions of glsl/builtin_math.h for the built-ins -- which
 * GCC vectorizes at -O3 (4 lanes per SSE2 instruction, 8 with AVX2), and
 * which compute per lane exactly what the 1-lane copy computes.
 *
 * Writes: while the mask is the whole entry mask ("full"), d[l] = v in
 * every lane; otherwise a bitwise blend with the lane mask lm (0 or ~0 per
 * lane), d = (v & lm) | (d & ~lm), which vectorizes where a branch would
 * not. The C library's functions (S1, S2) are called for the lanes of
 * the mask only, full or not: no other lane is read after a run. */

typedef union KNAME(lanes) {
    float f[KL];
    int32_t i[KL];
} KNAME(lanes);

typedef struct KNAME(frame) {
    uint64_t saved;  /* the mask at IF / LOOP */
    uint64_t other;  /* IF: the lanes for ELSE; LOOP: the lanes that broke */
    uint64_t cont;   /* LOOP: the lanes that took continue this iteration */
    uint32_t iter;   /* LOOP: iterations of this instance */
    int32_t outer_loop; /* index of the enclosing loop frame, -1 */
} KNAME(frame);

#define KINLINE static inline __attribute__((always_inline)) KTARGET

KINLINE int32_t KNAME(fbits)(float x)
{
    union {
        float f;
        int32_t i;
    } u;
    u.f = x;
    return u.i;
}

KINLINE uint64_t KNAME(bool_bits)(const int32_t *c, uint64_t mask)
{
    uint64_t m = 0;
    for (int l = 0; l < KL; l++) m |= (uint64_t)(c[l] & 1) << l;
    return m & mask;
}

/* Whether every lane of v holds the same value (inactive lanes included). */
KINLINE bool KNAME(same_in_all_lanes)(const int32_t *v)
{
    int32_t diff = 0;
    for (int l = 0; l < KL; l++) diff |= v[l] ^ v[0];
    return diff == 0;
}

/* Whether register r (lanes v) holds one value for every lane: a constant
 * or uniform, or a temp that happens to. */
KINLINE bool KNAME(uniform_reg)(const sgl_ir_program *p, sgl_ir_reg r, const int32_t *v)
{
    const uint8_t c = p->reg_class[r];
    return c == SGL_IR_CONST || c == SGL_IR_UNIFORM || KNAME(same_in_all_lanes)(v);
}

/* Per-lane operation macros, by result type (F float, I int/bool) and
 * number of sources: d, a, b, c are the instruction's registers, decoded
 * only as far as the operation has operands. */
#define K_OPS1 KNAME(lanes) *d = &R[in->dst]; const KNAME(lanes) *a = &R[in->src[0]]; (void)a
#define K_OPS2 K_OPS1; const KNAME(lanes) *b = &R[in->src[1]]; (void)b
#define K_OPS3 K_OPS2; const KNAME(lanes) *c = &R[in->src[2]]; (void)c
#define K_FLOOP(EXPR)                                                                               \
    if (full)                                                                                       \
        for (int l = 0; l < KL; l++) d->f[l] = (EXPR);                                              \
    else                                                                                            \
        for (int l = 0; l < KL; l++) d->i[l] = (KNAME(fbits)(EXPR) & lm[l]) | (d->i[l] & ~lm[l])
#define K_ILOOP(EXPR)                                                                  \
    if (full)                                                                          \
        for (int l = 0; l < KL; l++) d->i[l] = (EXPR);                                 \
    else                                                                               \
        for (int l = 0; l < KL; l++) d->i[l] = ((EXPR) & lm[l]) | (d->i[l] & ~lm[l])
#define F1(EXPR) do { K_OPS1; K_FLOOP(EXPR); } while (0)
#define F2(EXPR) do { K_OPS2; K_FLOOP(EXPR); } while (0)
#define F3(EXPR) do { K_OPS3; K_FLOOP(EXPR); } while (0)
#define I1(EXPR) do { K_OPS1; K_ILOOP(EXPR); } while (0)
#define I2(EXPR) do { K_OPS2; K_ILOOP(EXPR); } while (0)
#define I3(EXPR) do { K_OPS3; K_ILOOP(EXPR); } while (0)
/* The C library's functions: one call per lane of the mask only (a run's
 * lanes past its quads are never read, and calls do not vectorise), which
 * writes no other lane, full or not. */
#define K_SLOOP(EXPR)                                                           \
    if (mask == K_ALL_LANES)                                                    \
        for (int l = 0; l < KL; l++) d->f[l] = (EXPR);                          \
    else                                                                        \
        for (uint64_t m_ = mask; m_; m_ &= m_ - 1) {                            \
            const int l = __builtin_ctzll(m_);                                  \
            d->f[l] = (EXPR);                                                   \
        }
#define K_ALL_LANES (KL == 64 ? ~0ull : (1ull << (KL & 63)) - 1)
#define S1(FN) do { K_OPS1; K_SLOOP(FN(AF)); } while (0)
#define S2(FN) do { K_OPS2; K_SLOOP(FN(AF, BF)); } while (0)
#define AF (a->f[l])
#define BF (b->f[l])
#define CF (c->f[l])
#define AI (a->i[l])
#define BI (b->i[l])
#define CI (c->i[l])

static uint64_t KTARGET KNAME(run)(const sgl_ir_program *p, KNAME(lanes) *R, const uint32_t *uniforms,
                                   sgl_ir_sample_fn sample, void *user, sgl_ir_stats *st, uint64_t entry)
{
    _Alignas(64) int32_t lm[KL] = {0};
    KNAME(frame) fr[SGL_IR_MAX_DEPTH];
    int depth = 0, loop = -1;
    uint64_t mask = entry, live = entry, dead = 0;
    uint32_t run_iterations = 0;
    bool full = true;
    const bool fragment = p->stage == SGL_GLSL_STAGE_FRAGMENT && KL >= 4;
    if (!entry) return 0;

/* the mask changed: recompute full and, when partial, the lane mask */
#define SET_MASK(m)                                                             \
    do {                                                                        \
        mask = (m);                                                             \
        full = mask == entry;                                                   \
        if (!full)                                                              \
            for (int l = 0; l < KL; l++) lm[l] = -(int32_t)((mask >> l) & 1u);  \
    } while (0)
/* continue at the instruction's boundary if no lane is left */
#define SKIP_IF_EMPTY()                 \
    if (!mask) {                        \
        pc = (uint32_t)in->target - 1;  \
        break;                          \
    }

    for (uint32_t pc = 0;; pc++) {
        const sgl_ir_insn *in = &p->code[pc];
        switch ((sgl_ir_op)in->op) {
        case SGL_IR_MOV: I1(AI); break;
        case SGL_IR_SELECT: I3((BI & -(AI & 1)) | (CI & ~-(AI & 1))); break;
        case SGL_IR_FADD: F2(AF + BF); break;
        case SGL_IR_FSUB: F2(AF - BF); break;
        case SGL_IR_FMUL: F2(AF * BF); break;
        case SGL_IR_FDIV: F2(AF / BF); break;
        case SGL_IR_FNEG: F1(-AF); break;
        case SGL_IR_FMAD: F3(AF * BF + CF); break;
        case SGL_IR_FABS: F1(sgl_glsl_abs(AF)); break;
        case SGL_IR_FSIGN: F1(sgl_glsl_sign(AF)); break;
        case SGL_IR_FFLOOR: F1(sgl_glsl_floor(AF)); break;
        case SGL_IR_FCEIL: F1(sgl_glsl_ceil(AF)); break;
        case SGL_IR_FFRACT: F1(sgl_glsl_fract(AF)); break;
        case SGL_IR_FMOD: F2(sgl_glsl_mod(AF, BF)); break;
        case SGL_IR_FMIN: F2(sgl_glsl_min(AF, BF)); break;
        case SGL_IR_FMAX: F2(sgl_glsl_max(AF, BF)); break;
        case SGL_IR_FCLAMP: F3(sgl_glsl_clamp(AF, BF, CF)); break;
        case SGL_IR_FMIX: F3(sgl_glsl_mix(AF, BF, CF)); break;
        case SGL_IR_FSTEP: F2(sgl_glsl_step(AF, BF)); break;
        case SGL_IR_FSMOOTHSTEP: F3(sgl_glsl_smoothstep(AF, BF, CF)); break;
        case SGL_IR_FSQRT: F1(sgl_glsl_sqrt(AF)); break;
        case SGL_IR_FINVSQRT: F1(sgl_glsl_inversesqrt(AF)); break;
        case SGL_IR_FRADIANS: F1(sgl_glsl_radians(AF)); break;
        case SGL_IR_FDEGREES: F1(sgl_glsl_degrees(AF)); break;
        case SGL_IR_FSIN: S1(sgl_glsl_sin); break;
        case SGL_IR_FCOS: S1(sgl_glsl_cos); break;
        case SGL_IR_FTAN: S1(sgl_glsl_tan); break;
        case SGL_IR_FASIN: S1(sgl_glsl_asin); break;
        case SGL_IR_FACOS: S1(sgl_glsl_acos); break;
        case SGL_IR_FATAN: S1(sgl_glsl_atan); break;
        case SGL_IR_FATAN2: S2(sgl_glsl_atan2); break;
        case SGL_IR_FPOW: S2(sgl_glsl_pow); break;
        case SGL_IR_FEXP: S1(sgl_glsl_exp); break;
        case SGL_IR_FLOG: S1(sgl_glsl_ln); break;
        case SGL_IR_FEXP2: S1(sgl_glsl_exp2); break;
        case SGL_IR_FLOG2: S1(sgl_glsl_log2); break;
        /* wrapping: in unsigned, where C defines overflow */
        case SGL_IR_IADD: I2((int32_t)((uint32_t)AI + (uint32_t)BI)); break;
        case SGL_IR_ISUB: I2((int32_t)((uint32_t)AI - (uint32_t)BI)); break;
        case SGL_IR_IMUL: I2((int32_t)((uint32_t)AI * (uint32_t)BI)); break;
        case SGL_IR_IDIV: I2(sgl_glsl_idiv(AI, BI)); break;
        case SGL_IR_INEG: I1((int32_t)(0u - (uint32_t)AI)); break;
        case SGL_IR_FLT: I2(AF < BF); break;
        case SGL_IR_FLE: I2(AF <= BF); break;
        case SGL_IR_FGT: I2(AF > BF); break;
        case SGL_IR_FGE: I2(AF >= BF); break;
        case SGL_IR_FEQ: I2(AF == BF); break;
        case SGL_IR_FNE: I2(AF != BF); break;
        case SGL_IR_ILT: I2(AI < BI); break;
        case SGL_IR_ILE: I2(AI <= BI); break;
        case SGL_IR_IGT: I2(AI > BI); break;
        case SGL_IR_IGE: I2(AI >= BI); break;
        case SGL_IR_IEQ: I2(AI == BI); break;
        case SGL_IR_INE: I2(AI != BI); break;
        case SGL_IR_BAND: I2(AI & BI); break;
        case SGL_IR_BOR: I2(AI | BI); break;
        case SGL_IR_BXOR: I2(AI ^ BI); break;
        case SGL_IR_BNOT: I1(AI ^ 1); break;
        case SGL_IR_I2F: F1((float)AI); break;
        case SGL_IR_F2I: I1(sgl_glsl_f2i(AF)); break;
        case SGL_IR_B2F: F1((float)AI); break;
        case SGL_IR_F2B: I1(AF != 0.0f); break;
        case SGL_IR_B2I: I1(AI); break;
        case SGL_IR_I2B: I1(AI != 0); break;

        case SGL_IR_DDX:
        case SGL_IR_DDY:
        case SGL_IR_FWIDTH: {
            /* one value per quad: lane 1 - lane 0 along x, lane 2 - lane 0
             * along y (§8.8; the same difference for the whole quad, as
             * the texture LOD uses) */
            _Alignas(64) float t[KL];
            K_OPS1;
            for (int q = 0; q < KL / 4; q++) {
                const float *v = &a->f[q * 4];
                float dx = v[1] - v[0], dy = v[2] - v[0];
                float r = in->op == SGL_IR_DDX ? dx : in->op == SGL_IR_DDY ? dy : sgl_glsl_abs(dx) + sgl_glsl_abs(dy);
                t[q * 4] = t[q * 4 + 1] = t[q * 4 + 2] = t[q * 4 + 3] = fragment ? r : 0.0f;
            }
            if (KL < 4) t[0] = 0.0f;
            K_FLOOP(t[l]);
            break;
        }

        case SGL_IR_LOAD_INDEX: {
            _Alignas(64) int32_t t[KL];
            const int32_t n = in->imm, stride = in->aux;
            K_OPS1;
            if (KNAME(uniform_reg)(p, in->src[0], a->i)) {
                /* one element for every lane (a constant or uniform index):
                 * that register, not a gather */
                const int32_t k = a->i[0] < 0 ? 0 : a->i[0] >= n ? n - 1 : a->i[0];
                const KNAME(lanes) *src = &R[in->src[1] + (uint32_t)(k * stride)];
                K_ILOOP(src->i[l]);
                break;
            }
            for (int l = 0; l < KL; l++) {
                int32_t k = a->i[l] < 0 ? 0 : a->i[l] >= n ? n - 1 : a->i[l];
                t[l] = R[in->src[1] + (uint32_t)(k * stride)].i[l];
            }
            K_ILOOP(t[l]);
            break;
        }
        case SGL_IR_STORE_INDEX: {
            const int32_t n = in->imm, stride = in->aux;
            const KNAME(lanes) *a = &R[in->src[0]], *c = &R[in->src[2]];
            for (int l = 0; l < KL; l++) {
                int32_t k = a->i[l];
                if ((mask >> l & 1u) && k >= 0 && k < n) R[in->src[1] + (uint32_t)(k * stride)].i[l] = c->i[l];
            }
            break;
        }
        case SGL_IR_UNIFORM_INDEX: {
            _Alignas(64) int32_t t[KL];
            const int32_t n = in->imm, stride = in->aux;
            K_OPS1;
            if (KNAME(uniform_reg)(p, in->src[0], a->i)) {
                /* the usual case (gl_LightSource[i] with i constant or
                 * uniform): one word broadcast */
                const int32_t k = a->i[0] < 0 ? 0 : a->i[0] >= n ? n - 1 : a->i[0];
                const int32_t v = (int32_t)uniforms[in->src[1] + (uint32_t)(k * stride)];
                K_ILOOP(v);
                break;
            }
            for (int l = 0; l < KL; l++) {
                int32_t k = a->i[l] < 0 ? 0 : a->i[l] >= n ? n - 1 : a->i[l];
                t[l] = (int32_t)uniforms[in->src[1] + (uint32_t)(k * stride)];
            }
            K_ILOOP(t[l]);
            break;
        }

        case SGL_IR_TEX: {
            _Alignas(64) float out[4][KL];
            _Alignas(64) float ddx[3][KL / 4 + 1], ddy[3][KL / 4 + 1];
            memset(out, 0, sizeof out);
            sgl_ir_tex_request rq = {
                .sampler = (uint32_t)in->imm,
                .target = (sgl_ir_tex_target)(in->aux & 15),
                .lod_kind = (sgl_ir_lod_kind)(in->aux >> 4),
                .lanes = KL,
                .mask = mask,
                .lod = in->src[3] != SGL_IR_NOREG ? R[in->src[3]].f : NULL,
            };
            const bool derivs = fragment && rq.lod_kind != SGL_IR_LOD_EXPLICIT;
            for (int i = 0; i < 3; i++) {
                if (in->src[i] == SGL_IR_NOREG) continue;
                const float *v = R[in->src[i]].f;
                rq.coord[i] = v;
                if (!derivs) continue;
                for (int q = 0; q < KL / 4; q++) {
                    ddx[i][q] = v[q * 4 + 1] - v[q * 4];
                    ddy[i][q] = v[q * 4 + 2] - v[q * 4];
                }
                rq.ddx[i] = ddx[i];
                rq.ddy[i] = ddy[i];
            }
            float *const o[4] = {out[0], out[1], out[2], out[3]};
            if (sample) sample(user, &rq, o);
            for (int k = 0; k < 4; k++) {
                KNAME(lanes) *dk = &R[in->dst + (uint32_t)k];
                if (full)
                    for (int l = 0; l < KL; l++) dk->f[l] = out[k][l];
                else
                    for (int l = 0; l < KL; l++)
                        dk->i[l] = (KNAME(fbits)(out[k][l]) & lm[l]) | (dk->i[l] & ~lm[l]);
            }
            break;
        }

        /* ---- control flow (see glsl/ir.c for the targets) ---- */
        case SGL_IR_IF: {
            uint64_t yes = KNAME(bool_bits)(R[in->src[0]].i, mask);
            fr[depth++] = (KNAME(frame)){.saved = mask, .other = mask & ~yes, .outer_loop = loop};
            SET_MASK(yes);
            SKIP_IF_EMPTY();
            break;
        }
        case SGL_IR_ELSE:
            /* the else lanes, less any discarded or returned since */
            SET_MASK(fr[depth - 1].other & ~dead);
            SKIP_IF_EMPTY();
            break;
        case SGL_IR_ENDIF: {
            /* back to the lanes at IF, less those that left the if by
             * break, continue, discard or return */
            uint64_t m = fr[--depth].saved & ~dead;
            if (loop >= 0) m &= ~(fr[loop].other | fr[loop].cont);
            SET_MASK(m);
            SKIP_IF_EMPTY();
            break;
        }
        case SGL_IR_LOOP:
            fr[depth] = (KNAME(frame)){.saved = mask, .outer_loop = loop};
            loop = depth++;
            break;
        case SGL_IR_BREAK:
        case SGL_IR_CONTINUE:
        case SGL_IR_DISCARD:
        case SGL_IR_RETURN: {
            uint64_t m = in->src[0] != SGL_IR_NOREG ? KNAME(bool_bits)(R[in->src[0]].i, mask) : mask;
            if (!m) break;
            if (in->op == SGL_IR_BREAK) fr[loop].other |= m;
            else if (in->op == SGL_IR_CONTINUE) fr[loop].cont |= m;
            else {
                dead |= m;
                if (in->op == SGL_IR_DISCARD) live &= ~m;
            }
            SET_MASK(mask & ~m);
            SKIP_IF_EMPTY();
            break;
        }
        case SGL_IR_CONTINUE_POINT: {
            KNAME(frame) *f = &fr[loop];
            SET_MASK((mask | f->cont) & ~dead);
            f->cont = 0;
            SKIP_IF_EMPTY();
            break;
        }
        case SGL_IR_ENDLOOP: {
            KNAME(frame) *f = &fr[loop];
            uint64_t again = (mask | f->cont) & ~dead;
            f->cont = 0;
            if (again) {
                f->iter++;
                run_iterations++;
                if (f->iter < SGL_IR_LOOP_MAX_ITERATIONS && run_iterations < SGL_IR_RUN_MAX_ITERATIONS) {
                    if (st) st->loop_iterations++;
                    SET_MASK(again);
                    pc = (uint32_t)in->imm; /* the LOOP; its body follows */
                    break;
                }
                if (st) st->loops_cut++;
            }
            /* leave: the lanes at LOOP, less the discarded and returned */
            uint64_t m = f->saved & ~dead;
            loop = f->outer_loop;
            depth--;
            if (loop >= 0) m &= ~(fr[loop].other | fr[loop].cont);
            SET_MASK(m);
            SKIP_IF_EMPTY();
            break;
        }
        case SGL_IR_END:
            if (st) st->runs++;
            return live;
        case SGL_IR_OP_COUNT:
            return live; /* never built */
        }
    }
#undef SET_MASK
#undef SKIP_IF_EMPTY
}

#undef K_OPS1
#undef K_OPS2
#undef K_OPS3
#undef K_FLOOP
#undef K_ILOOP
#undef F1
#undef F2
#undef F3
#undef I1
#undef I2
#undef I3
#undef S1
#undef S2
#undef K_SLOOP
#undef K_ALL_LANES
#undef AF
#undef BF
#undef CF
#undef AI
#undef BI
#undef CI
#undef KINLINE
