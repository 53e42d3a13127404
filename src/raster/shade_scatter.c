/* Fragments of lines, points and pixel rectangles through a fragment
 * program (raster/shade.h): one quad per fragment, its helpers evaluated
 * one pixel to the right and above. */
#include "raster/shade.h"

#include <math.h>
#include <string.h>

#define SCATTER_QUADS (SGL_IR_LANES / 4)

void sgl_fs_scatter_begin(sgl_fs_scatter *q, sgl_context *ctx, sgl_fs_state *s, sgl_fs_eval_fn eval,
                          const void *prim, bool front_facing, bool antialiased)
{
    q->ctx = ctx;
    q->s = s;
    q->eval = eval;
    q->prim = prim;
    q->quads = 0;
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(s);
    for (int j = 0; j < vy->count; j++) q->in[j] = sgl_fs_input(s, vy->slot[j]);
    for (int c = 0; c < 4; c++) q->in[vy->count + c] = sgl_fs_input(s, SGL_FS_IN_FRAG_COORD + (uint32_t)c);
    for (int c = 0; c < 2; c++) q->in[vy->count + 4 + c] = sgl_fs_input(s, SGL_FS_IN_POINT_COORD + (uint32_t)c);
    q->lanes.covered = 0;
    q->lanes.front_facing = front_facing;
    q->lanes.antialiased = antialiased;
}

void sgl_fs_scatter_add(sgl_fs_scatter *q, int x, int y, float z, float coverage)
{
    sgl_fs_scatter_add_at(q, q->prim, x, y, (float)x + 0.5f, (float)y + 0.5f, z, coverage);
}

void sgl_fs_scatter_add_at(sgl_fs_scatter *q, const void *prim, int x, int y, float ex, float ey, float z,
                           float coverage)
{
    const int nv = sgl_fs_varyings_of(q->s)->count;
    float vals[SGL_FS_IN_COUNT];
    sgl_fs_lanes *l = &q->lanes;
    for (int k = 0; k < 4; k++) {
        /* lane 4q + k is (x + k % 2, y + k / 2): glsl/ir.h's quad order */
        const int lane = 4 * q->quads + k, dx = k & 1, dy = k >> 1;
        const float fx = (float)(x + dx) + 0.5f, fy = (float)(y + dy) + 0.5f;
        sgl_fs_position_inputs pi;
        q->eval(prim, ex + (float)dx, ey + (float)dy, vals, &pi);
        for (int j = 0; j < nv; j++) q->in[j][lane] = vals[j];
        const float fc[4] = {fx, fy, k == 0 ? z : sgl_clampf(pi.frag_z, 0.0f, 1.0f), pi.frag_w};
        for (int c = 0; c < 4; c++)
            if (q->in[nv + c]) q->in[nv + c][lane] = fc[c];
        for (int c = 0; c < 2; c++)
            if (q->in[nv + 4 + c]) q->in[nv + 4 + c][lane] = pi.point_coord[c];
        l->x[lane] = x + dx;
        l->y[lane] = y + dy;
        l->z[lane] = z;
        l->coverage[lane] = coverage;
    }
    l->covered |= 1ull << (4 * q->quads);
    if (++q->quads == SCATTER_QUADS) sgl_fs_scatter_end(q);
}

void sgl_fs_scatter_end(sgl_fs_scatter *q)
{
    if (q->quads) sgl_fs_shade(q->ctx, q->s, &q->lanes);
    q->quads = 0;
    q->lanes.covered = 0;
}

/* ---- lines ---- */

static void gather(const sgl_fs_state *s, const sgl_vertex *v, const sgl_vertex *flat, float *vals)
{
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(s);
    for (int j = 0; j < vy->count; j++) {
        const uint32_t slot = vy->slot[j];
        vals[j] = sgl_fs_vertex_value(flat && sgl_fs_is_color_slot(slot) ? flat : v, 0, slot);
    }
}

void sgl_fs_line_setup(const sgl_fs_state *s, const sgl_raster_prim *p, bool projected, sgl_fs_line *l)
{
    const sgl_vertex *a = p->v[0], *b = p->v[1];
    l->s = s;
    l->projected = projected;
    l->ax = a->win[0];
    l->ay = a->win[1];
    l->dx = (double)(b->win[0] - a->win[0]);
    l->dy = (double)(b->win[1] - a->win[1]);
    l->len2 = l->dx * l->dx + l->dy * l->dy;
    l->x_major = fabs(l->dx) >= fabs(l->dy);
    l->wa = a->win[3];
    l->wb = b->win[3];
    l->za = a->win[2] + p->z_offset;
    l->zb = b->win[2] + p->z_offset;
    gather(s, a, p->flat, l->va);
    gather(s, b, p->flat, l->vb);
}

void sgl_fs_line_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi)
{
    const sgl_fs_line *l = prim;
    float t;
    if (l->projected) {
        double td = (((double)x - l->ax) * l->dx + ((double)y - l->ay) * l->dy) / l->len2;
        t = (float)(td < 0.0 ? 0.0 : td > 1.0 ? 1.0 : td);
    } else {
        /* line.c's parameter: float arithmetic along the major axis */
        const float ax = (float)l->ax, ay = (float)l->ay, dx = (float)l->dx, dy = (float)l->dy;
        t = sgl_clampf(l->x_major ? (x - ax) / dx : (y - ay) / dy, 0.0f, 1.0f);
    }
    float tp = t;
    if (l->wa != l->wb) { /* eq. 3.5 */
        float denom = (1.0f - t) * l->wa + t * l->wb;
        tp = denom != 0.0f ? t * l->wb / denom : t;
    }
    const int n = sgl_fs_varyings_of(l->s)->count;
    for (int j = 0; j < n; j++) vals[j] = l->va[j] + (l->vb[j] - l->va[j]) * tp;
    pi->frag_z = (1.0f - t) * l->za + t * l->zb;
    pi->frag_w = (1.0f - t) * l->wa + t * l->wb;
    pi->point_coord[0] = pi->point_coord[1] = 0.0f;
}

/* ---- points and the raster position ---- */

void sgl_fs_point_setup(const sgl_fs_state *s, const sgl_context *ctx, const sgl_raster_prim *p, bool sprite,
                        float size, sgl_fs_point *pt)
{
    const sgl_vertex *v = p->v[0];
    pt->s = s;
    pt->xw = v->win[0];
    pt->yw = v->win[1];
    pt->inv_size = 1.0f / size;
    pt->t_sign = ctx->raster.point_sprite_origin == GL_LOWER_LEFT ? 1.0f : -1.0f;
    pt->z = v->win[2] + p->z_offset;
    pt->w = v->win[3];
    pt->replace = 0;
    for (int u = 0; sprite && u < SGL_MAX_TEXTURE_UNITS; u++)
        if (ctx->raster.point_coord_replace[u]) pt->replace |= 1u << u;
    gather(s, v, NULL, pt->vals);
}

void sgl_fs_point_eval(const void *prim, float x, float y, float *vals, sgl_fs_position_inputs *pi)
{
    const sgl_fs_point *pt = prim;
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(pt->s);
    const float sc = 0.5f + (x - pt->xw) * pt->inv_size, tc = 0.5f + pt->t_sign * (y - pt->yw) * pt->inv_size;
    memcpy(vals, pt->vals, sizeof(float) * (size_t)vy->count);
    for (int j = 0; pt->replace && j < vy->count; j++) {
        const uint32_t slot = vy->slot[j];
        if (slot < SGL_FS_IN_TEXCOORD0 || slot >= SGL_FS_IN_FOG) continue;
        const uint32_t unit = (slot - SGL_FS_IN_TEXCOORD0) / 4, c = (slot - SGL_FS_IN_TEXCOORD0) % 4;
        if (!(pt->replace & (1u << unit))) continue;
        vals[j] = c == 0 ? sc : c == 1 ? tc : c == 2 ? 0.0f : 1.0f;
    }
    pi->frag_z = pt->z;
    pi->frag_w = pt->w;
    pi->point_coord[0] = sc;
    pi->point_coord[1] = tc;
}

void sgl_fs_raster_pos_setup(const sgl_fs_state *s, const sgl_context *ctx, sgl_fs_point *pt)
{
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(s);
    pt->s = s;
    pt->xw = ctx->rasterpos.win[0];
    pt->yw = ctx->rasterpos.win[1];
    pt->inv_size = 0.0f; /* gl_PointCoord: (1/2, 1/2) */
    pt->t_sign = 1.0f;
    pt->z = ctx->rasterpos.win[2];
    pt->w = ctx->rasterpos.win[3] != 0.0f ? 1.0f / ctx->rasterpos.win[3] : 0.0f; /* win[3] is the clip w */
    pt->replace = 0;
    for (int j = 0; j < vy->count; j++) {
        const uint32_t slot = vy->slot[j];
        float v = 0.0f;
        if (slot < SGL_FS_IN_SECONDARY_COLOR) v = ctx->rasterpos.color[slot - SGL_FS_IN_COLOR];
        else if (slot < SGL_FS_IN_TEXCOORD0) v = ctx->rasterpos.secondary[slot - SGL_FS_IN_SECONDARY_COLOR];
        else if (slot < SGL_FS_IN_FOG)
            v = ctx->rasterpos.tex[(slot - SGL_FS_IN_TEXCOORD0) / 4][(slot - SGL_FS_IN_TEXCOORD0) % 4];
        else if (slot == SGL_FS_IN_FOG) v = ctx->rasterpos.distance;
        pt->vals[j] = v;
    }
}

void sgl_fs_raster_pos_color(sgl_fs_point *pt, const float color[4])
{
    const sgl_fs_varyings *vy = sgl_fs_varyings_of(pt->s);
    for (int j = 0; j < vy->count && vy->slot[j] < SGL_FS_IN_SECONDARY_COLOR; j++)
        pt->vals[j] = color[vy->slot[j] - SGL_FS_IN_COLOR];
}
