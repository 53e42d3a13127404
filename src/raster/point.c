/* Points (GL 2.1 spec 3.3). Aliased: a square of w x w pixels around the
 * point; every pixel whose centre lies in the square is produced.
 * Antialiased: the circle, with coverage (3.3.1). */
#include "api/impl_limits.h"
#include "raster/coverage.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "raster/interp.h"
#include "raster/multisample.h"
#include "raster/shade.h"

#include <math.h>
#include <string.h>

/* The derived size of spec 3.3 (GL 1.4 point parameters): the point size
 * times 1/sqrt(a + b d + c d^2), clamped to [POINT_SIZE_MIN,
 * POINT_SIZE_MAX]. The eye coordinates are valid whenever the attenuation
 * is not (1, 0, 0): that makes ctx->need_eye true (sgl_update_derived). The
 * fade threshold only applies with multisampling (sgl_raster_point). */
static bool attenuated(const sgl_context *ctx)
{
    const float *a = ctx->raster.point_atten;
    return a[0] != 1.0f || a[1] != 0.0f || a[2] != 0.0f;
}

static float derived_point_size(const sgl_context *ctx, const sgl_vertex *v)
{
    const sgl_raster_state *r = &ctx->raster;
    float size = v->point_size;
    const float *a = r->point_atten;
    if (attenuated(ctx)) {
        float d = fabsf(v->eye[2]);
        size *= 1.0f / sqrtf(a[0] + a[1] * d + a[2] * d * d);
    }
    /* min before max: with min > max the result is max, as llvmpipe does. */
    if (size < r->point_size_min) size = r->point_size_min;
    if (size > r->point_size_max) size = r->point_size_max;
    return size;
}

/* The shape a point covers: the pixels [x0,x1) x [y0,y1) (within
 * p->bounds), each fully covered, or, for an antialiased point, those the
 * disc of radius `disc_radius` centred on the point meets, each with the
 * area of the intersection as its coverage (spec 3.3.1). */
typedef struct point_shape {
    long x0, x1, y0, y1;
    double disc_radius; /* 0: a square */
    /* Multisample rasterization (3.3.3): > 0, the size of the region whose
     * samples the fragments cover -- a circle, or a square for sprites. */
    float ms_size;
    bool ms_square;
    float ms_fade; /* the fade factor (1: none) alpha is multiplied by */
} point_shape;

/* The fragments of a point, all with the point's attributes. `sprite`
 * (point sprites, GL 2.0 spec 3.3.1): each unit with COORD_REPLACE gets
 * s = 1/2 + (x_f + 1/2 - x_w) / size and t = 1/2 -+ (y_f + 1/2 - y_w) / size
 * (minus for the UPPER_LEFT origin), r = 0, q = 1, with the matching
 * derivatives for the level of detail. */
static void emit_point(sgl_context *ctx, const sgl_raster_prim *p, const point_shape *sh, bool sprite, float size)
{
    const sgl_vertex *v = p->v[0];
    const float x = v->win[0], y = v->win[1];
    const bool smooth = sh->disc_radius > 0.0;
    sgl_rect r = p->bounds;
    long xs = SGL_MAX(sh->x0, (long)r.x0), xe = SGL_MIN(sh->x1, (long)r.x1);
    long ys = SGL_MAX(sh->y0, (long)r.y0), ye = SGL_MIN(sh->y1, (long)r.y1);
    float vals[SGL_INTERP_COUNT];
    const sgl_frag_needs needs = sgl_fragment_needs(ctx);
    int count = sgl_interp_gather(&needs, v, 0, vals);
    unsigned replace = 0;
    for (int u = 0; sprite && u < SGL_MAX_TEXTURE_UNITS; u++)
        if ((needs.tex_units & (1u << u)) && ctx->raster.point_coord_replace[u]) replace |= 1u << u;
    const float inv = 1.0f / size;
    const float tsign = ctx->raster.point_sprite_origin == GL_LOWER_LEFT ? 1.0f : -1.0f;
    sgl_frag_batch *b = sgl_raster_batch_start(ctx, p->front_facing, false, smooth);
    const bool ms = sh->ms_size > 0.0f;
    b->multisample = ms;
    if (ms && sh->ms_fade < 1.0f) b->antialiased = true;
    b->dzdx = b->dzdy = 0.0f;
    float z = sgl_clampf(v->win[2] + p->z_offset, 0.0f, 1.0f);
    sgl_fs_state *fs = sgl_fs_begin(ctx);
    sgl_fs_point fs_point;
    sgl_fs_scatter fs_queue;
    if (fs) {
        sgl_fs_point_setup(fs, ctx, p, sprite, size, &fs_point);
        sgl_fs_scatter_begin(&fs_queue, ctx, fs, sgl_fs_point_eval, &fs_point, p->front_facing, smooth);
    }
    for (long py = ys; py < ye; py++) {
        for (long px = xs; px < xe; px++) {
            double a = 1.0;
            unsigned mask = 0;
            if (ms && !(mask = sgl_raster_ms_point_mask(x, y, sh->ms_size, sh->ms_square, (int)px, (int)py)))
                continue;
            if (smooth) {
                a = sgl_coverage_disc(x, y, sh->disc_radius, (double)px, (double)py, (double)px + 1.0,
                                      (double)py + 1.0);
                if (!(a > 0.0)) continue;
            }
            if (fs) {
                sgl_fs_scatter_add(&fs_queue, (int)px, (int)py, z, (float)SGL_MIN(a, 1.0));
                continue;
            }
            int i = b->n++;
            b->x[i] = (int)px;
            b->y[i] = (int)py;
            b->z[i] = z;
            b->coverage[i] = ms ? sh->ms_fade : (float)SGL_MIN(a, 1.0);
            b->sample_mask[i] = (uint8_t)mask;
            sgl_interp_store(vals, count, NULL, 0, b, i);
            for (int u = 0; replace && u < SGL_MAX_TEXTURE_UNITS; u++) {
                if (!(replace & (1u << u))) continue;
                float *tc = b->tex[u][i], *d = b->tex_deriv[u][i];
                tc[0] = 0.5f + ((float)px + 0.5f - x) * inv;
                tc[1] = 0.5f + tsign * ((float)py + 0.5f - y) * inv;
                tc[2] = 0.0f;
                tc[3] = 1.0f;
                memset(d, 0, 8 * sizeof(float));
                d[0] = inv;          /* ds/dx */
                d[5] = tsign * inv;  /* dt/dy */
            }
            if (b->n == SGL_FRAG_MAX) sgl_fragment_flush(ctx, b);
        }
    }
    if (fs) sgl_fs_scatter_end(&fs_queue);
    sgl_fragment_flush(ctx, b);
}

void sgl_raster_point(sgl_context *ctx, const sgl_raster_prim *p)
{
    if (ctx->export_rec) sgl_export_point(ctx, p); /* SOFTGL_EXPORT (export/export.h) */
    if (ctx->hsr) sgl_hsr_flush(ctx); /* the polygons before it are drawn before it (raster/hsr.h) */
    const sgl_vertex *v = p->v[0];
    float x = v->win[0], y = v->win[1];
    if (!isfinite(x) || !isfinite(y)) return;
    point_shape sh = {0, 0, 0, 0, 0.0, 0.0f, false, 1.0f};
    if (sgl_multisampling(ctx) && !ctx->program.executable) { /* programs: not multisampled yet */
        /* 3.3.3: whatever POINT_SMOOTH says, the samples inside the circle
         * of diameter `size` (the square, for point sprites) are covered. */
        const bool sprite = ctx->raster.point_sprite;
        float size = sgl_clampf(derived_point_size(ctx, v), SGL_POINT_SIZE_MIN, SGL_POINT_SIZE_MAX);
        /* GL 1.4 spec 3.3: below the fade threshold the point is drawn at
         * the threshold size with alpha scaled by (size / threshold)^2. */
        const float fade = ctx->raster.point_fade_threshold;
        if (size < fade) {
            sh.ms_fade = (size / fade) * (size / fade);
            size = fade;
        }
        const float half = 0.5f * size;
        sh.x0 = (long)floorf(x - half) - 1;
        sh.y0 = (long)floorf(y - half) - 1;
        sh.x1 = (long)ceilf(x + half) + 1;
        sh.y1 = (long)ceilf(y + half) + 1;
        sh.ms_size = size;
        sh.ms_square = sprite;
        emit_point(ctx, p, &sh, sprite, size);
        return;
    }
    if (ctx->raster.point_sprite) {
        /* GL 2.0 spec 3.3.1: a fragment for each pixel whose centre lies
         * inside the square of side `size` (the derived size, not rounded)
         * centred on the point, whatever POINT_SMOOTH says: centres c with
         * x - size/2 <= c < x + size/2 (the coverage matches llvmpipe's,
         * tests/ref gl20_point_sprites). */
        float size = sgl_clampf(derived_point_size(ctx, v), SGL_POINT_SIZE_MIN, SGL_POINT_SIZE_MAX);
        const float half = 0.5f * size;
        sh.x0 = (long)ceilf(x - half - 0.5f);
        sh.x1 = (long)ceilf(x + half - 0.5f);
        sh.y0 = (long)ceilf(y - half - 0.5f);
        sh.y1 = (long)ceilf(y + half - 0.5f);
        emit_point(ctx, p, &sh, true, size);
        return;
    }
    if (ctx->raster.point_smooth) {
        /* Spec 3.3.1, antialiased: a fragment for every pixel square the
         * circle of diameter `size` centred at (x, y) meets, its coverage
         * the area of the intersection. The size is not rounded: every size
         * in GL_SMOOTH_POINT_SIZE_RANGE is drawn as it is. */
        float size = sgl_clampf(derived_point_size(ctx, v), SGL_SMOOTH_POINT_SIZE_MIN, SGL_SMOOTH_POINT_SIZE_MAX);
        sh.disc_radius = 0.5 * (double)size;
        sh.x0 = (long)floor(x - sh.disc_radius);
        sh.y0 = (long)floor(y - sh.disc_radius);
        sh.x1 = (long)floor(x + sh.disc_radius) + 1;
        sh.y1 = (long)floor(y + sh.disc_radius) + 1;
        emit_point(ctx, p, &sh, false, size);
        return;
    }
    /* Spec 3.3: a square of side w, the size rounded to an integer, centred
     * on the pixel centre nearest the point for odd w and on the nearest
     * pixel corner for even w. llvmpipe rounds halves down (4.5 draws as 4,
     * 4.51 as 5; measured by tests/ref points_subpixel, points_rounding and
     * point_params), for glPointSize and attenuated sizes alike; softgl
     * rounds the same way. */
    float size = sgl_clampf(derived_point_size(ctx, v), SGL_POINT_SIZE_MIN, SGL_POINT_SIZE_MAX);
    int w = (int)ceilf(size - 0.5f);
    if (w & 1) {
        sh.x0 = (long)floorf(x) - (w - 1) / 2;
        sh.y0 = (long)floorf(y) - (w - 1) / 2;
    } else {
        sh.x0 = (long)floorf(x + 0.5f) - w / 2;
        sh.y0 = (long)floorf(y + 0.5f) - w / 2;
    }
    sh.x1 = sh.x0 + w;
    sh.y1 = sh.y0 + w;
    emit_point(ctx, p, &sh, false, size);
}
