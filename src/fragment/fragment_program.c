/* Running a fragment program over 64 lanes and handing its fragments to
 * the per-fragment operations (GL 2.1 §3.11.2 "Shader Execution"). */
#include "fragment/fragment_program.h"
#include "raster/bins.h"

#include <stdlib.h>
#include <string.h>

struct sgl_fs_state {
    sgl_glsl_program *program;     /* referenced while its execution context is kept */
    sgl_ir_exec *exec;
    uint64_t block_generation;
    sgl_shader_sampling sampling;
    sgl_fs_varyings varyings;
    sgl_frag_batch batch;
    /* gl_FragData for fb->more_draw[k] (the batch's colour is draw buffer 0's) */
    float more_color[SGL_GLSL_MAX_DRAW_BUFFERS - 1][SGL_FRAG_MAX][4];
};

static void release(sgl_fs_state *s)
{
    sgl_ir_exec_destroy(s->exec);
    s->exec = NULL;
    if (s->program) sgl_glsl_program_unref(s->program);
    s->program = NULL;
}

void sgl_fs_free(sgl_context *ctx)
{
    if (!ctx->fs) return;
    release(ctx->fs);
    free(ctx->fs);
    ctx->fs = NULL;
}

static bool is_varying_slot(uint32_t slot) { return slot >= SGL_FS_IN_COLOR; }

static bool bind_program(sgl_fs_state *s, sgl_glsl_program *p)
{
    release(s);
    const sgl_ir_program *ir = p->ir[SGL_GLSL_STAGE_FRAGMENT];
    s->exec = sgl_ir_exec_create(ir);
    if (!s->exec) return false;
    s->program = sgl_glsl_program_ref(p);
    s->block_generation = p->block_generation - 1; /* copied below */
    s->varyings.count = 0;
    for (uint32_t slot = 0; slot < ir->ninput_slots && slot < SGL_FS_IN_COUNT; slot++)
        if (ir->input_reg[slot] != SGL_IR_NOREG && is_varying_slot(slot))
            s->varyings.slot[s->varyings.count++] = (uint16_t)slot;
    return true;
}

sgl_fs_state *sgl_fs_begin(sgl_context *ctx)
{
    sgl_glsl_program *p = ctx->program.executable;
    if (!p || !p->ir[SGL_GLSL_STAGE_FRAGMENT]) {
        /* a program no longer in use is not kept alive by its execution */
        if (ctx->fs && ctx->fs->program) release(ctx->fs);
        return NULL;
    }
    if (!ctx->fs) {
        ctx->fs = calloc(1, sizeof *ctx->fs);
        if (!ctx->fs) return NULL;
    }
    sgl_fs_state *s = ctx->fs;
    if (s->program != p && !bind_program(s, p)) return NULL;
    if (s->block_generation != p->block_generation) {
        sgl_ir_exec_set_uniforms(s->exec, p->block, p->block_words);
        s->block_generation = p->block_generation;
    }
    s->sampling.ctx = ctx;
    s->sampling.program = p;
    s->sampling.stage = SGL_GLSL_STAGE_FRAGMENT;
    sgl_ir_exec_set_sampler(s->exec, sgl_shader_sample, &s->sampling);
    return s;
}

const sgl_fs_varyings *sgl_fs_varyings_of(const sgl_fs_state *s) { return &s->varyings; }

float *sgl_fs_input(sgl_fs_state *s, uint32_t slot) { return sgl_ir_exec_input(s->exec, slot); }

sgl_ir_exec *sgl_fs_exec(sgl_fs_state *s) { return s->exec; }

static inline float clamp01(float v) { return sgl_clampf(v, 0.0f, 1.0f); }

/* Lane `lane` of the four output slots from `slot` as a clamped colour;
 * components the program never writes read 0. */
static void output_color(const sgl_ir_exec *e, uint32_t slot, int lane, float out[4])
{
    for (int c = 0; c < 4; c++) {
        const float *o = sgl_ir_exec_output(e, slot + (uint32_t)c);
        out[c] = o ? clamp01(o[lane]) : 0.0f;
    }
}

void sgl_fs_shade(sgl_context *ctx, sgl_fs_state *s, const sgl_fs_lanes *l)
{
    if (!l->covered) return;
    int32_t *facing = (int32_t *)sgl_ir_exec_input(s->exec, SGL_FS_IN_FRONT_FACING);
    if (facing)
        for (int i = 0; i < SGL_IR_LANES; i++) facing[i] = l->front_facing ? 1 : 0;
    const uint64_t live = sgl_ir_exec_run(s->exec, sgl_fs_quad_mask(l->covered)) & l->covered;
    if (!live) return;

    const sgl_ir_exec *e = s->exec;
    /* gl_FragColor goes to every draw buffer; without it gl_FragData[i]
     * to draw buffer i (GL 2.1 §3.11.2 "Shader Outputs", §4.2.1). */
    bool frag_color = false;
    for (int c = 0; c < 4; c++) frag_color |= sgl_ir_exec_output(e, SGL_FS_OUT_COLOR + (uint32_t)c) != NULL;
    const float *depth = s->program->fragment_writes_depth ? sgl_ir_exec_output(e, SGL_FS_OUT_DEPTH) : NULL;
    const sgl_framebuffer *fb = ctx->draw_fb;
    const int more = frag_color || !fb ? 0 : SGL_MIN(fb->more_draw_count, SGL_GLSL_MAX_DRAW_BUFFERS - 1);

    sgl_frag_batch *b = &s->batch;
    b->n = 0;
    b->front_facing = l->front_facing;
    b->polygon = false; /* polygon stipple is applied by the producer, before the program */
    b->antialiased = l->antialiased;
    b->shaded = true;
    b->more_color = NULL;
    for (uint64_t m = live; m; m &= m - 1) {
        const int lane = __builtin_ctzll(m);
        const int i = b->n++;
        b->x[i] = l->x[lane];
        b->y[i] = l->y[lane];
        b->z[i] = depth ? clamp01(depth[lane]) : l->z[lane];
        b->coverage[i] = l->coverage[lane];
        output_color(e, frag_color ? SGL_FS_OUT_COLOR : SGL_FS_OUT_DATA0, lane, b->color[i]);
        for (int k = 0; k < more; k++) {
            /* more_draw[k] is draw buffer more_draw_buffer[k] */
            const int buffer = fb->more_draw_buffer[k];
            output_color(e, SGL_FS_OUT_DATA0 + 4u * (uint32_t)buffer, lane, s->more_color[k][i]);
        }
    }
    if (more) b->more_color = (const float (*)[SGL_FRAG_MAX][4])s->more_color;
    sgl_fragment_flush(ctx, b);
}
