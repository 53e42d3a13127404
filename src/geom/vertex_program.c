/* Running a vertex program over blocks of vertices (GL 2.1 spec 2.15;
 * geom/vertex_program.h). Inputs are gathered per vertex into the IR's
 * structure-of-arrays input registers, one lane per vertex; a block runs
 * when it is full or the draw ends. */
#include "geom/vertex_program.h"
#include "geom/geom.h"
#include "geom/shader_state.h"
#include "glsl/program.h"
#include "texture/shader_sample.h"

#include <stdlib.h>
#include <string.h>

/* One input component the program reads: lane k of `dst` takes *src, or
 * component `comp` of the vertex (generic attribute 0) when src is NULL. */
typedef struct vp_input {
    float *dst;
    const float *src;
    int comp;
} vp_input;

typedef struct sgl_vertex_program {
    sgl_glsl_program *program;  /* one reference: the executable `exec` was made for */
    sgl_ir_exec *exec;
    uint64_t block_generation;  /* of the uniforms copied into exec */
    sgl_shader_sampling sampling;
    vp_input inputs[SGL_VS_IN_COUNT];
    int ninputs;
    const float *out[SGL_VARY_COUNT]; /* output slot values, NULL: not written (0) */
    /* the queued block */
    int count;
    float obj[SGL_IR_LANES][4];
    bool edge[SGL_IR_LANES];
    sgl_vertex done[SGL_IR_LANES];
} sgl_vertex_program;

/* Where the current value of input slot `slot` lives; NULL for generic
 * attribute 0, which is the vertex itself (GL 2.0 spec 2.7). */
static const float *input_source(const sgl_context *ctx, uint32_t slot, int *comp)
{
    const sgl_current *cur = &ctx->current;
    *comp = (int)(slot % 4);
    if (slot < SGL_VS_IN_NORMAL) return slot < 4 ? NULL : &cur->attrib[slot / 4][slot % 4];
    if (slot < SGL_VS_IN_COLOR) return &cur->normal[slot - SGL_VS_IN_NORMAL];
    if (slot < SGL_VS_IN_SECONDARY_COLOR) return &cur->color[slot - SGL_VS_IN_COLOR];
    if (slot < SGL_VS_IN_FOG_COORD) return &cur->secondary[slot - SGL_VS_IN_SECONDARY_COLOR];
    if (slot == SGL_VS_IN_FOG_COORD) return &cur->fogcoord;
    uint32_t t = slot - SGL_VS_IN_MULTI_TEXCOORD0;
    return &cur->tex[t / 4][t % 4];
}

static void release(sgl_vertex_program *vp)
{
    if (vp->exec) sgl_ir_exec_destroy(vp->exec);
    vp->exec = NULL;
    if (vp->program) sgl_glsl_program_unref(vp->program);
    vp->program = NULL;
}

/* The execution for program p: created anew when p is not the one the
 * current execution was made for. */
static bool bind_program(sgl_context *ctx, sgl_vertex_program *vp, sgl_glsl_program *p)
{
    if (vp->program == p && vp->exec) return true;
    release(vp);
    vp->exec = sgl_ir_exec_create(p->ir[SGL_GLSL_STAGE_VERTEX]);
    if (!vp->exec) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the vertex program's registers");
        return false;
    }
    vp->program = sgl_glsl_program_ref(p);
    vp->block_generation = p->block_generation - 1; /* copy the uniforms below */
    vp->sampling = (sgl_shader_sampling){ctx, p, SGL_GLSL_STAGE_VERTEX};
    sgl_ir_exec_set_sampler(vp->exec, sgl_shader_sample, &vp->sampling);

    const sgl_ir_program *ir = p->ir[SGL_GLSL_STAGE_VERTEX];
    vp->ninputs = 0;
    for (uint32_t s = 0; s < ir->ninput_slots && s < SGL_VS_IN_COUNT; s++) {
        float *dst = sgl_ir_exec_input(vp->exec, s);
        if (!dst) continue;
        vp_input *in = &vp->inputs[vp->ninputs++];
        in->dst = dst;
        in->src = input_source(ctx, s, &in->comp);
    }
    for (uint32_t s = 0; s < SGL_VARY_COUNT; s++)
        vp->out[s] = s < ir->noutput_slots ? sgl_ir_exec_output(vp->exec, s) : NULL;
    return true;
}

/* The built-in state into the program's block, and the block into the
 * execution when it changed. Once per glBegin/glEnd or draw: uniforms do
 * not change within a primitive (GLSL 1.20 §4.3.5), so glMaterial and
 * colour-material tracking between glBegin and glEnd reach the program at
 * the next glBegin (as in Mesa; piglit gl-2.0-shader-materials). */
static void refresh_uniforms(sgl_context *ctx, sgl_vertex_program *vp)
{
    sgl_glsl_program *p = vp->program;
    sgl_shader_state_write(ctx, p);
    if (vp->block_generation != p->block_generation) {
        sgl_ir_exec_set_uniforms(vp->exec, p->block, p->block_words);
        vp->block_generation = p->block_generation;
    }
}

/* The execution of the current executable's vertex stage, ready to run
 * (built-in state and uniforms current); NULL when there is none. */
static sgl_vertex_program *prepare(sgl_context *ctx)
{
    sgl_glsl_program *p = ctx->program.executable;
    sgl_vertex_program *vp = ctx->program.vertex;
    if (!sgl_vertex_program_in_use(ctx)) {
        /* a program no longer in use is not kept alive by its execution */
        if (vp) release(vp);
        return NULL;
    }
    if (!vp) {
        vp = calloc(1, sizeof *vp);
        if (!vp) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the vertex program's state");
            return NULL;
        }
        ctx->program.vertex = vp;
    }
    if (!bind_program(ctx, vp, p)) return NULL;
    refresh_uniforms(ctx, vp);
    vp->count = 0;
    return vp;
}

/* The texture units whose gl_TexCoord a fragment program reads. */
static unsigned fragment_tex_units(const sgl_glsl_program *p)
{
    const sgl_ir_program *fs = p ? p->ir[SGL_GLSL_STAGE_FRAGMENT] : NULL;
    if (!fs) return 0;
    unsigned m = 0;
    for (uint32_t u = 0; u < SGL_GLSL_MAX_TEXCOORDS && u < SGL_MAX_TEXTURE_UNITS; u++)
        for (uint32_t c = 0; c < 4; c++) {
            uint32_t s = SGL_FS_IN_TEXCOORD0 + 4 * u + c;
            if (s < fs->ninput_slots && fs->input_reg[s] != SGL_IR_NOREG) m |= 1u << u;
        }
    return m;
}

bool sgl_vertex_program_begin(sgl_context *ctx)
{
    sgl_glsl_program *p = ctx->program.executable;
    sgl_vertex_program *vp = prepare(ctx);
    /* A fragment program alone reads the built-in state too. */
    if (p && !vp) sgl_shader_state_write(ctx, p);
    ctx->program.vertex_running = vp != NULL;
    ctx->program.vertex_varyings = vp ? p->user_varying_floats : 0;
    /* With a vertex program, its outputs are the coordinates. */
    ctx->program.fragment_tex_units = vp ? 0 : fragment_tex_units(p);
    return vp != NULL;
}

void sgl_vertex_program_queue(sgl_context *ctx, const float obj[4])
{
    sgl_vertex_program *vp = ctx->program.vertex;
    int k = vp->count++;
    memcpy(vp->obj[k], obj, sizeof vp->obj[k]);
    vp->edge[k] = ctx->current.edge;
    for (int i = 0; i < vp->ninputs; i++) {
        const vp_input *in = &vp->inputs[i];
        in->dst[k] = in->src ? *in->src : obj[in->comp];
    }
    if (vp->count == SGL_IR_LANES) sgl_vertex_program_flush(ctx);
}

static inline float lane(const sgl_vertex_program *vp, uint32_t slot, int k)
{
    const float *o = vp->out[slot];
    return o ? o[k] : 0.0f;
}

/* Vertex k of the block that just ran, as the rest of the pipeline takes
 * it (the fields of sgl_vertex that hold each varying: context.h). */
static void make_vertex(const sgl_context *ctx, const sgl_vertex_program *vp, int k, sgl_vertex *v)
{
    const sgl_glsl_program *p = vp->program;
    memcpy(v->obj, vp->obj[k], sizeof v->obj);
    for (int c = 0; c < 4; c++) {
        v->clip[c] = lane(vp, SGL_VARY_POSITION + c, k);
        /* Spec 2.12: user clip planes compare with gl_ClipVertex; when the
         * program does not write it the result is undefined, and the
         * position takes its place (what Mesa's clip lowering does). */
        v->eye[c] = p->writes_clip_vertex ? lane(vp, SGL_VARY_CLIP_VERTEX + c, k) : v->clip[c];
        /* The colours are clamped to [0, 1] (GL 2.0 spec 2.15.3, "Color
         * and Texture Coordinate Clamping"? -- 2.14.6's clamp applies to
         * the shader's colours as well). */
        v->color[0][c] = sgl_clampf(lane(vp, SGL_VARY_FRONT_COLOR + c, k), 0.0f, 1.0f);
        v->color[1][c] = sgl_clampf(lane(vp, SGL_VARY_BACK_COLOR + c, k), 0.0f, 1.0f);
        v->spec[0][c] = sgl_clampf(lane(vp, SGL_VARY_FRONT_SECONDARY + c, k), 0.0f, 1.0f);
        v->spec[1][c] = sgl_clampf(lane(vp, SGL_VARY_BACK_SECONDARY + c, k), 0.0f, 1.0f);
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS && u < SGL_GLSL_MAX_TEXCOORDS; u++)
            v->tex[u][c] = lane(vp, SGL_VARY_TEXCOORD0 + 4 * (uint32_t)u + c, k);
    }
    v->fog = lane(vp, SGL_VARY_FOG, k);
    /* Spec 3.3: gl_PointSize in vertex program point size mode, else the
     * GL point size. */
    v->point_size = ctx->program.vertex_point_size && p->writes_point_size ? lane(vp, SGL_VARY_POINT_SIZE, k)
                                                                           : ctx->raster.point_size;
    v->edge = vp->edge[k];
    int nvary = p->user_varying_floats;
    for (int i = 0; i < nvary; i++) v->vary[i] = lane(vp, SGL_VARY_USER0 + (uint32_t)i, k);
    v->clipmask = sgl_geom_clipmask(ctx, v);
}

static void run_block(sgl_context *ctx, sgl_vertex_program *vp, int n)
{
    uint64_t lanes = n >= 64 ? ~0ull : (1ull << n) - 1;
    sgl_ir_exec_run(vp->exec, lanes);
    for (int k = 0; k < n; k++) make_vertex(ctx, vp, k, &vp->done[k]);
}

void sgl_vertex_program_flush(sgl_context *ctx)
{
    sgl_vertex_program *vp = ctx->program.vertex;
    if (!ctx->program.vertex_running || !vp || vp->count == 0) return;
    int n = vp->count;
    vp->count = 0;
    run_block(ctx, vp, n);
    for (int k = 0; k < n; k++) sgl_geom_vertex_processed(ctx, &vp->done[k]);
}

bool sgl_vertex_program_run_one(sgl_context *ctx, const float obj[4], sgl_vertex *out)
{
    sgl_vertex_program *vp = prepare(ctx);
    if (!vp) return false;
    /* The current values of the attributes, as a vertex would take them. */
    sgl_vertex_program_queue(ctx, obj);
    vp->count = 0;
    run_block(ctx, vp, 1);
    *out = vp->done[0];
    return true;
}

void sgl_vertex_program_free(sgl_context *ctx)
{
    sgl_vertex_program *vp = ctx->program.vertex;
    if (!vp) return;
    release(vp);
    free(vp);
    ctx->program.vertex = NULL;
}
