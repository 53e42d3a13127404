/* Fragment programs in the tiles (issues 9 and 14): triangles shaded by a
 * GLSL fragment program are binned like fixed-function ones (raster/
 * bins.h) when the per-fragment operations after the program are the tile
 * kernels' (sgl_fragment_binnable: depth test, blending, one 8-bit colour
 * buffer). The record holds the edge functions, the input planes
 * (raster/shade.h sgl_fs_planes, the varyings' in the scene's plane pool)
 * and a pointer to an immutable snapshot of the program: its IR,
 * referenced, a copy of its uniform block taken when binned (uniforms may
 * change before the bins run) and the texture object each sampler reads
 * then (bindings may change too; the objects' contents do not without a
 * flush). Each participant of a scene's run (raster/workers.h band) shades
 * with an execution context of its own, made from the snapshot on first
 * use: the same program, uniforms and inputs in every lane whichever
 * thread runs a tile, so the image is identical for any SOFTGL_THREADS,
 * and the same as fragment/'s path. */
#ifndef SGL_BIN_SHADE_H
#define SGL_BIN_SHADE_H

#include "raster/bins.h"
#include "raster/shade.h"

/* At least the pool's participants (raster/workers.c). */
#define SGL_BIN_MAX_BANDS 16

typedef struct sgl_bin_program {
    sgl_glsl_program *program;     /* referenced while binned */
    uint64_t block_generation;     /* of the uniforms copied */
    uint32_t *uniforms;
    uint32_t uniform_words;
    sgl_fs_varyings varyings;
    uint32_t color_slot;           /* SGL_FS_OUT_COLOR (gl_FragColor) or SGL_FS_OUT_DATA0 */
    bool writes_depth;
    /* per sampler index: the texture object it reads, resolved when
     * binned (NULL: (0, 0, 0, 1)), and its unit's LOD bias; every change
     * to an object's images or parameters flushes the bins first */
    const struct sgl_tex_object **sampler_object;
    float *sampler_unit_bias;
    int sampler_count;
    sgl_ir_exec *exec[SGL_BIN_MAX_BANDS]; /* band i's, made by band i */
} sgl_bin_program;

typedef struct sgl_bin_shaded {
    int64_t a[3], b[3], c[3];      /* edge functions, as sgl_bin_tri's */
    int x0, y0, x1, y1;            /* pixel box, inclusive */
    const sgl_bin_target *target;  /* untextured: the program did the texturing */
    sgl_bin_program *program;
    bool front_facing;
    sgl_fs_planes planes;          /* a0, dadx, dady: NULL here, see `pool` */
    uint32_t pool;                 /* a0 of varying j at pool + j, dadx at + n, dady at + 2n */
} sgl_bin_shaded;

/* Whether the current program's triangles can be binned (the fragment
 * state must also be sgl_fragment_binnable with no needs). */
SGL_HIDDEN bool sgl_bin_shade_supported(const sgl_context *ctx);
/* A snapshot of the current program (s: its sgl_fs_begin), NULL on out of
 * memory; and whether an earlier one is still the current state. */
SGL_HIDDEN sgl_bin_program *sgl_bin_program_create(const sgl_context *ctx, sgl_fs_state *s);
SGL_HIDDEN bool sgl_bin_program_is_current(const sgl_bin_program *bp, const sgl_context *ctx);
SGL_HIDDEN void sgl_bin_program_destroy(sgl_bin_program *bp);

/* A record to fill (edges, front_facing, planes, and nfloats floats at
 * *planes) for a shaded triangle with the given pixel box, binned at once;
 * NULL when it could not be (out of memory, after flushing): the caller
 * then draws it through fragment/ (raster/bins.c). */
SGL_HIDDEN sgl_bin_shaded *sgl_bins_add_shaded(sgl_context *ctx, const sgl_bin_target *target, sgl_fs_state *s,
                                               int x0, int y0, int x1, int y1, int nfloats, float **planes);

/* The tile kernel. The quads of consecutive shaded commands of a tile
 * with the same snapshot share runs of the program (16 quads, any
 * triangles'), so small triangles do not each pay for 64 lanes; their
 * fragments then go through the per-fragment operations in submission
 * order. raster/bins.c's tile loop: sgl_tile_shader_begin (pool: the
 * scene's plane pool, band: the participant), sgl_tile_shaded for each
 * shaded command (the part of t inside tile rectangle `tile`), and
 * sgl_tile_shader_flush before any other command and at the tile's end. */
typedef struct sgl_tile_shader {
    sgl_bin_program *bp;           /* of the quads collected */
    sgl_ir_exec *e;                /* band's execution of bp */
    const float *pool;
    int band;
    int quads;
    const sgl_bin_shaded *quad_tri[SGL_IR_QUADS]; /* each quad's triangle */
    sgl_fs_lanes lanes;
} sgl_tile_shader;
SGL_HIDDEN void sgl_tile_shader_begin(sgl_tile_shader *ts, const float *pool, int band);
SGL_HIDDEN void sgl_tile_shaded(sgl_tile_shader *ts, const sgl_bin_shaded *t, sgl_rect tile);
SGL_HIDDEN void sgl_tile_shader_flush(sgl_tile_shader *ts);

#endif
