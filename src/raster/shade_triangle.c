/* A triangle's fragment-program inputs over 8x8 blocks (raster/shade.h):
 * the attribute planes of triangle.c (raster/interp.h sgl_plane_setup),
 * evaluated at each lane's pixel centre with the same expressions as
 * fixed function's sgl_interp_fragment, so gl_Color is bit for bit the
 * colour fixed function would have used. */
#include "raster/interp.h"
#include "raster/shade.h"

#include <string.h>

/* Position of lane `lane` in its 8x8 block (the inverse of sgl_ir_lane). */
static inline int lane_x(int lane) { return ((lane >> 2) & 3) * 2 + (lane & 1); }
static inline int lane_y(int lane) { return (lane >> 4) * 2 + ((lane >> 1) & 1); }

void sgl_fs_triangle_setup(const sgl_fs_state *s, const sgl_raster_prim *p, int64_t snapped_area2,
                           sgl_fs_triangle *t)
{
    const sgl_vertex *v0 = p->v[0], *v1 = p->v[1], *v2 = p->v[2];
    sgl_plane_frame fr;
    sgl_plane_frame_init(&fr, v0, v1, v2, snapped_area2);
    const float w[3] = {v0->win[3], v1->win[3], v2->win[3]};
    t->s = s;
    t->perspective = !(w[0] == w[1] && w[1] == w[2]);
    t->front_facing = p->front_facing;
    t->quads = 0;
    t->lanes.covered = 0;
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(s);
    for (int j = 0; j < vy->count; j++) {
        const uint32_t slot = vy->slot[j];
        if (p->flat && sgl_fs_is_color_slot(slot)) {
            /* Flat shading (§2.14.7): the provoking vertex's colours. */
            t->constant[j] = true;
            t->a0[j] = sgl_fs_vertex_value(p->flat, p->color_index, slot);
            t->dadx[j] = t->dady[j] = 0.0f;
            continue;
        }
        float f0 = sgl_fs_vertex_value(v0, p->color_index, slot);
        float f1 = sgl_fs_vertex_value(v1, p->color_index, slot);
        float f2 = sgl_fs_vertex_value(v2, p->color_index, slot);
        if (t->perspective) {
            f0 *= w[0];
            f1 *= w[1];
            f2 *= w[2];
        }
        t->constant[j] = false;
        sgl_plane_setup(&fr, f0, f1, f2, &t->a0[j], &t->dadx[j], &t->dady[j]);
    }
    sgl_plane_setup(&fr, w[0], w[1], w[2], &t->w0, &t->dwdx, &t->dwdy);
    sgl_plane_setup(&fr, v0->win[2] + p->z_offset, v1->win[2] + p->z_offset, v2->win[2] + p->z_offset, &t->z0,
                    &t->dzdx, &t->dzdy);
}

/* The pixels of the block the polygon stipple (§3.5.6) keeps. */
static uint64_t stipple_mask(const sgl_context *ctx, int bx, int by)
{
    uint64_t m = 0;
    for (int lane = 0; lane < SGL_IR_LANES; lane++)
        if (sgl_fs_stipple_keeps(ctx, bx + lane_x(lane), by + lane_y(lane))) m |= 1ull << lane;
    return m;
}

void sgl_fs_triangle_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi)
{
    const sgl_fs_triangle *t = prim;
    const float w = t->w0 + t->dwdx * x + t->dwdy * y;
    const float inv = t->perspective ? (w != 0.0f ? 1.0f / w : 0.0f) : 1.0f;
    const int n = sgl_fs_varyings_of(t->s)->count;
    for (int j = 0; j < n; j++)
        vals[j] = t->constant[j] ? t->a0[j] : (t->a0[j] + t->dadx[j] * x + t->dady[j] * y) * inv;
    pi->frag_z = t->z0 + t->dzdx * x + t->dzdy * y;
    pi->frag_w = w;
    pi->point_coord[0] = pi->point_coord[1] = 0.0f;
}

void sgl_fs_triangle_planes(const sgl_fs_triangle *t, sgl_fs_planes *pl)
{
    pl->perspective = t->perspective;
    pl->w0 = t->w0;
    pl->dwdx = t->dwdx;
    pl->dwdy = t->dwdy;
    pl->z0 = t->z0;
    pl->dzdx = t->dzdx;
    pl->dzdy = t->dzdy;
    pl->a0 = t->a0;
    pl->dadx = t->dadx;
    pl->dady = t->dady;
    pl->constant[0] = pl->constant[1] = 0;
    const int n = sgl_fs_varyings_of(t->s)->count;
    for (int j = 0; j < n; j++)
        if (t->constant[j]) pl->constant[j >> 6] |= 1ull << (j & 63);
}

void sgl_fs_planes_fill(const sgl_fs_planes *t, const sgl_fs_varyings *vy, sgl_ir_exec *e, sgl_fs_lanes *l, int lo,
                        int hi)
{
    float fx[SGL_IR_LANES], fy[SGL_IR_LANES], w[SGL_IR_LANES], inv[SGL_IR_LANES];
    /* the planes in locals: the stores to l below cannot change them, so
     * the loops vectorise */
    const float z0 = t->z0, dzdx = t->dzdx, dzdy = t->dzdy, w0 = t->w0, dwdx = t->dwdx, dwdy = t->dwdy;
    for (int i = lo; i < hi; i++) {
        fx[i] = (float)l->x[i] + 0.5f;
        fy[i] = (float)l->y[i] + 0.5f;
    }
    for (int i = lo; i < hi; i++) {
        l->z[i] = sgl_clampf(z0 + dzdx * fx[i] + dzdy * fy[i], 0.0f, 1.0f);
        l->coverage[i] = 1.0f;
    }
    /* 1/w for every lane, then 0 where w is 0: two loops that vectorise */
    for (int i = lo; i < hi; i++) {
        w[i] = w0 + dwdx * fx[i] + dwdy * fy[i];
        inv[i] = 1.0f / w[i];
    }
    for (int i = lo; i < hi; i++) inv[i] = w[i] != 0.0f ? inv[i] : 0.0f;
    /* gl_FragCoord (GL 2.0 §3.11.2): the pixel centre, window z, 1/w_clip. */
    const size_t bytes = sizeof(float) * (size_t)(hi - lo);
    float *fc[4];
    for (int c = 0; c < 4; c++) fc[c] = sgl_ir_exec_input(e, SGL_FS_IN_FRAG_COORD + (uint32_t)c);
    if (fc[0]) memcpy(fc[0] + lo, fx + lo, bytes);
    if (fc[1]) memcpy(fc[1] + lo, fy + lo, bytes);
    if (fc[2]) memcpy(fc[2] + lo, l->z + lo, bytes);
    if (fc[3]) memcpy(fc[3] + lo, w + lo, bytes);
    for (int c = 0; c < 2; c++) { /* gl_PointCoord outside point sprites */
        float *pc = sgl_ir_exec_input(e, SGL_FS_IN_POINT_COORD + (uint32_t)c);
        if (pc) memset(pc + lo, 0, bytes);
    }
    for (int j = 0; j < vy->count; j++) {
        float *in = sgl_ir_exec_input(e, vy->slot[j]);
        const float a0 = t->a0[j], dadx = t->dadx[j], dady = t->dady[j];
        if ((t->constant[j >> 6] >> (j & 63)) & 1) {
            for (int i = lo; i < hi; i++) in[i] = a0;
        } else if (t->perspective) {
            for (int i = lo; i < hi; i++) in[i] = (a0 + dadx * fx[i] + dady * fy[i]) * inv[i];
        } else {
            for (int i = lo; i < hi; i++) in[i] = a0 + dadx * fx[i] + dady * fy[i];
        }
    }
}

/* Runs the program on the quads collected so far. */
static void run_quads(sgl_context *ctx, sgl_fs_state *s, sgl_fs_triangle *t)
{
    sgl_fs_lanes *l = &t->lanes;
    if (!l->covered) return;
    /* Only the lanes of the quads collected are run (and read after). */
    sgl_fs_planes pl;
    sgl_fs_triangle_planes(t, &pl);
    sgl_fs_planes_fill(&pl, sgl_fs_varyings_of(s), sgl_fs_exec(s), l, 0, 4 * t->quads);
    l->front_facing = t->front_facing;
    l->antialiased = false;
    sgl_fs_shade(ctx, s, l);
    l->covered = 0;
    t->quads = 0;
}

void sgl_fs_triangle_block(sgl_context *ctx, sgl_fs_state *s, sgl_fs_triangle *t, int bx, int by, uint64_t covered)
{
    if (ctx->raster.polygon_stipple) covered &= stipple_mask(ctx, bx, by);
    sgl_fs_lanes *l = &t->lanes;
    for (int q = 0; q < SGL_IR_QUADS; q++) {
        const uint64_t quad = (covered >> (4 * q)) & 0xF;
        if (!quad) continue;
        /* the block's quad q becomes the run's quad t->quads, its lanes in
         * the same order (glsl/ir.h: a quad is 4 consecutive lanes) */
        for (int k = 0; k < 4; k++) {
            const int src = 4 * q + k, dst = 4 * t->quads + k;
            l->x[dst] = bx + lane_x(src);
            l->y[dst] = by + lane_y(src);
        }
        l->covered |= quad << (4 * t->quads);
        if (++t->quads == SGL_IR_QUADS) run_quads(ctx, s, t);
    }
}

void sgl_fs_triangle_end(sgl_context *ctx, sgl_fs_state *s, sgl_fs_triangle *t) { run_quads(ctx, s, t); }
