/* Multisample rasterization of triangles, lines and points (raster/multisample.h). */
#include "raster/multisample.h"
#include "raster/hsr.h"

#include <math.h>

/* A sample's offset from the pixel centre on the sub-pixel grid (1/256). */
static inline int64_t sample_dx(int s) { return (int64_t)sgl_sample_offset16[s][0] * (SGL_SUBPIXEL_ONE / 16); }
static inline int64_t sample_dy(int s) { return (int64_t)sgl_sample_offset16[s][1] * (SGL_SUBPIXEL_ONE / 16); }

static void emit(sgl_context *ctx, sgl_frag_batch *b)
{
    if (sgl_hsr_filtering(ctx)) sgl_hsr_filter(ctx, b);
    sgl_fragment_flush(ctx, b);
}

/* e(x, y) = dx*(y - y0) - dy*(x - x0) on the sub-pixel grid: >= bias inside
 * (bias 0 for the left and bottom edges of the counter-clockwise triangle,
 * 1 for the others: raster/triangle.c's fill convention). */
typedef struct ms_edge {
    int64_t x0, y0, dx, dy, bias;
} ms_edge;

static inline bool edge_inside(const ms_edge *e, int64_t x, int64_t y)
{
    return e->dx * (y - e->y0) - e->dy * (x - e->x0) >= e->bias;
}

void sgl_raster_ms_triangle(sgl_context *ctx, const sgl_raster_prim *p, const sgl_interp *ip, const int64_t X[3],
                            const int64_t Y[3], int64_t area2)
{
    const int64_t S = SGL_SUBPIXEL_ONE;
    int order[3] = {0, 1, 2};
    if (area2 < 0) {
        order[1] = 2;
        order[2] = 1;
    }
    ms_edge e[3];
    for (int i = 0; i < 3; i++) {
        int a = order[i], c = order[(i + 1) % 3];
        e[i].x0 = X[a];
        e[i].y0 = Y[a];
        e[i].dx = X[c] - X[a];
        e[i].dy = Y[c] - Y[a];
        e[i].bias = (e[i].dy < 0 || (e[i].dy == 0 && e[i].dx > 0)) ? 0 : 1;
    }
    /* Pixel (px, py)'s centre is (px*S, py*S) on this grid (sgl_raster_snap);
     * its samples lie within half a pixel of it. */
    int64_t xmin = SGL_MIN(X[0], SGL_MIN(X[1], X[2])), xmax = SGL_MAX(X[0], SGL_MAX(X[1], X[2]));
    int64_t ymin = SGL_MIN(Y[0], SGL_MIN(Y[1], Y[2])), ymax = SGL_MAX(Y[0], SGL_MAX(Y[1], Y[2]));
    sgl_rect r = p->bounds;
    int64_t col0 = SGL_MAX((int64_t)floor((double)(xmin - S / 2) / (double)S), (int64_t)r.x0);
    int64_t col1 = SGL_MIN((int64_t)ceil((double)(xmax + S / 2) / (double)S), (int64_t)r.x1 - 1);
    int64_t row0 = SGL_MAX((int64_t)floor((double)(ymin - S / 2) / (double)S), (int64_t)r.y0);
    int64_t row1 = SGL_MIN((int64_t)ceil((double)(ymax + S / 2) / (double)S), (int64_t)r.y1 - 1);
    if (col0 > col1 || row0 > row1) return;
    sgl_frag_batch *b = sgl_raster_batch_start(ctx, p->front_facing, true, false);
    b->multisample = true;
    b->dzdx = ip->dzdx;
    b->dzdy = ip->dzdy;
    for (int64_t py = row0; py <= row1; py++) {
        for (int64_t px = col0; px <= col1; px++) {
            unsigned mask = 0;
            for (int s = 0; s < SGL_SAMPLES; s++) {
                int64_t sx = px * S + sample_dx(s), sy = py * S + sample_dy(s);
                if (edge_inside(&e[0], sx, sy) && edge_inside(&e[1], sx, sy) && edge_inside(&e[2], sx, sy))
                    mask |= 1u << s;
            }
            if (!mask) continue;
            int i = b->n++;
            b->x[i] = (int)px;
            b->y[i] = (int)py;
            b->sample_mask[i] = (uint8_t)mask;
            sgl_interp_fragment(ip, (float)px + 0.5f, (float)py + 0.5f, b, i);
            if (b->n == SGL_FRAG_MAX) {
                emit(ctx, b);
                b->multisample = true;
            }
        }
    }
    emit(ctx, b);
}

void sgl_raster_ms_line(sgl_context *ctx, const sgl_raster_prim *p, float width)
{
    const sgl_vertex *va = p->v[0], *vb = p->v[1];
    const float ax = va->win[0], ay = va->win[1], bx = vb->win[0], by = vb->win[1];
    if (!isfinite(ax) || !isfinite(ay) || !isfinite(bx) || !isfinite(by)) return;
    const float dx = bx - ax, dy = by - ay;
    const float len2 = dx * dx + dy * dy;
    if (!(len2 > 0.0f)) return;
    const float len = sqrtf(len2), half = 0.5f * width;
    /* The rectangle: 0 <= along < len, |across| <= half (3.4.4). */
    const float ux = dx / len, uy = dy / len;
    const sgl_frag_needs needs = sgl_fragment_needs(ctx);
    float a0[SGL_INTERP_COUNT], a1[SGL_INTERP_COUNT];
    int count = sgl_interp_gather(&needs, va, p->color_index, a0);
    sgl_interp_gather(&needs, vb, p->color_index, a1);
    const float wa = va->win[3], wb = vb->win[3];
    const float za = va->win[2] + p->z_offset, zb = vb->win[2] + p->z_offset;
    sgl_rect r = p->bounds;
    const float ex = fabsf(uy) * half, ey = fabsf(ux) * half;
    int x0 = SGL_MAX((int)floorf(SGL_MIN(ax, bx) - ex) - 1, r.x0), x1 = SGL_MIN((int)ceilf(SGL_MAX(ax, bx) + ex) + 1, r.x1);
    int y0 = SGL_MAX((int)floorf(SGL_MIN(ay, by) - ey) - 1, r.y0), y1 = SGL_MIN((int)ceilf(SGL_MAX(ay, by) + ey) + 1, r.y1);
    sgl_frag_batch *b = sgl_raster_batch_start(ctx, p->front_facing, false, false);
    b->multisample = true;
    /* z along the segment only: its slope in x and y. */
    b->dzdx = (zb - za) * ux / len;
    b->dzdy = (zb - za) * uy / len;
    for (int py = y0; py < y1; py++) {
        for (int px = x0; px < x1; px++) {
            unsigned mask = 0;
            for (int s = 0; s < SGL_SAMPLES; s++) {
                float sx = (float)px + 0.5f + (float)sgl_sample_offset16[s][0] / 16.0f - ax;
                float sy = (float)py + 0.5f + (float)sgl_sample_offset16[s][1] / 16.0f - ay;
                float along = sx * ux + sy * uy, across = sy * ux - sx * uy;
                if (along >= 0.0f && along < len && fabsf(across) <= half) mask |= 1u << s;
            }
            if (!mask) continue;
            /* Attributes at the centre's projection on the segment (3.4.1). */
            float cx = (float)px + 0.5f - ax, cy = (float)py + 0.5f - ay;
            float t = sgl_clampf((cx * ux + cy * uy) / len, 0.0f, 1.0f), tp = t;
            if (wa != wb) {
                float denom = (1.0f - t) * wa + t * wb;
                tp = denom != 0.0f ? t * wb / denom : t;
            }
            float vals[SGL_INTERP_COUNT];
            for (int k = 0; k < count; k++) vals[k] = a0[k] + (a1[k] - a0[k]) * tp;
            int i = b->n++;
            b->x[i] = px;
            b->y[i] = py;
            b->z[i] = sgl_clampf(za + (zb - za) * t, 0.0f, 1.0f);
            b->sample_mask[i] = (uint8_t)mask;
            sgl_interp_store(vals, count, p->flat, p->color_index, b, i);
            if (b->n == SGL_FRAG_MAX) {
                sgl_fragment_flush(ctx, b);
                b->multisample = true;
            }
        }
    }
    sgl_fragment_flush(ctx, b);
}

unsigned sgl_raster_ms_point_mask(float x, float y, float size, bool square, int px, int py)
{
    const float half = 0.5f * size;
    unsigned mask = 0;
    for (int s = 0; s < SGL_SAMPLES; s++) {
        float dx = (float)px + 0.5f + (float)sgl_sample_offset16[s][0] / 16.0f - x;
        float dy = (float)py + 0.5f + (float)sgl_sample_offset16[s][1] / 16.0f - y;
        bool in = square ? (dx >= -half && dx < half && dy >= -half && dy < half) : (dx * dx + dy * dy <= half * half);
        if (in) mask |= 1u << s;
    }
    return mask;
}
