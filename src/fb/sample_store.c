/* The multisample buffer: one plane per sample for each colour buffer,
 * depth and stencil (fb/sample_store.h). */
#include "fb/sample_store.h"

#include <stdlib.h>
#include <string.h>

void sgl_sample_store_free(sgl_sample_store *ms)
{
    if (!ms || ms->borrowed) return;
    for (int i = 0; i < 2; i++) free(ms->color_memory[i]);
    for (int s = 0; s < SGL_SAMPLES; s++) {
        free(ms->depth[s]);
        free(ms->stencil[s]);
    }
    free(ms);
}

void sgl_samples_free(sgl_framebuffer *fb)
{
    sgl_sample_store_free(fb->ms);
    fb->ms = NULL;
}

bool sgl_samples_alloc(sgl_framebuffer *fb)
{
    const int w = fb->width > 0 ? fb->width : 1, h = fb->height > 0 ? fb->height : 1;
    const size_t n = (size_t)w * (size_t)h;
    sgl_sample_store *ms = calloc(1, sizeof(*ms));
    if (!ms) return false;
    ms->width = fb->width;
    ms->height = fb->height;
    bool ok = true;
    for (int i = 0; i < 2 && ok; i++) {
        const sgl_colorbuf *cb = &fb->color[i];
        if (!cb->base) continue;
        const size_t row = (size_t)w * (size_t)cb->bytes_per_pixel;
        ms->color_memory[i] = malloc(row * (size_t)h * SGL_SAMPLES);
        if (!(ok = ms->color_memory[i] != NULL)) break;
        for (int s = 0; s < SGL_SAMPLES; s++) {
            sgl_colorbuf *plane = &ms->color[i][s];
            sgl_colorbuf_init(plane, ms->color_memory[i] + row * (size_t)h * (size_t)s, w, h, (ptrdiff_t)row,
                              cb->format, true);
            plane->clamp = cb->clamp;
            for (int y = 0; y < fb->height; y++)
                memcpy(sgl_colorbuf_pixel(plane, 0, y), sgl_colorbuf_pixel(cb, 0, y),
                       (size_t)fb->width * (size_t)cb->bytes_per_pixel);
        }
    }
    for (int s = 0; s < SGL_SAMPLES && ok; s++) {
        if (fb->depth) {
            ok = (ms->depth[s] = malloc(n * sizeof(uint32_t))) != NULL;
            if (ok) memcpy(ms->depth[s], fb->depth, n * sizeof(uint32_t));
        }
        if (ok && fb->stencil) {
            ok = (ms->stencil[s] = malloc(n)) != NULL;
            if (ok) memcpy(ms->stencil[s], fb->stencil, n);
        }
    }
    if (!ok) {
        sgl_sample_store_free(ms);
        return false;
    }
    sgl_sample_store_free(fb->ms);
    fb->ms = ms;
    return true;
}

const sgl_colorbuf *sgl_samples_plane(const sgl_framebuffer *fb, const sgl_colorbuf *cb, int s)
{
    const sgl_sample_store *ms = fb->ms;
    if (!ms) return NULL;
    for (int i = 0; i < 2; i++)
        if (cb == &fb->color[i] && ms->color_memory[i]) return &ms->color[i][s];
    return NULL;
}

void sgl_samples_view(const sgl_framebuffer *fb, int s, sgl_framebuffer *view)
{
    const sgl_sample_store *ms = fb->ms;
    *view = *fb;
    view->ms = NULL;
    for (int i = 0; i < 2; i++)
        if (ms->color_memory[i]) view->color[i] = ms->color[i][s];
    int m = 0;
    for (int k = 0; k < fb->more_draw_count; k++) {
        for (int i = 0; i < 2; i++)
            if (fb->more_draw[k] == &fb->color[i]) view->more_draw[m++] = &view->color[i];
    }
    view->more_draw_count = m;
    view->depth = ms->depth[s];
    view->stencil = ms->stencil[s];
}

void sgl_samples_resolve_pixel(const sgl_framebuffer *fb, const sgl_colorbuf *cb, int x, int y)
{
    float sum[4] = {0, 0, 0, 0};
    for (int s = 0; s < SGL_SAMPLES; s++) {
        const sgl_colorbuf *plane = sgl_samples_plane(fb, cb, s);
        if (!plane) return;
        float c[4];
        sgl_colorbuf_read(plane, x, y, c);
        for (int k = 0; k < 4; k++) sum[k] += c[k];
    }
    static const bool all[4] = {true, true, true, true};
    float avg[4];
    for (int k = 0; k < 4; k++) avg[k] = sum[k] * (1.0f / SGL_SAMPLES);
    sgl_colorbuf_write(cb, x, y, avg, all);
}

void sgl_samples_resolve_depth_stencil(const sgl_framebuffer *fb, int x, int y)
{
    const size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
    if (fb->depth && fb->ms->depth[0]) fb->depth[i] = fb->ms->depth[0][i];
    if (fb->stencil && fb->ms->stencil[0]) fb->stencil[i] = fb->ms->stencil[0][i];
}

void sgl_samples_copy_color(const sgl_framebuffer *fb, int from, int to)
{
    const sgl_sample_store *ms = fb->ms;
    if (!ms || !ms->color_memory[from] || !ms->color_memory[to]) return;
    const size_t plane = (size_t)ms->color[from][0].stride * (size_t)(ms->height > 0 ? ms->height : 1);
    memcpy(ms->color_memory[to], ms->color_memory[from], plane * SGL_SAMPLES);
}

void sgl_samples_broadcast(const sgl_framebuffer *fb, int x0, int y0, int x1, int y1, unsigned what)
{
    const sgl_sample_store *ms = fb->ms;
    if (!ms || x0 >= x1 || y0 >= y1) return;
    for (int i = 0; i < 2 && (what & SGL_SAMPLES_COLOR); i++) {
        const sgl_colorbuf *cb = &fb->color[i];
        if (!ms->color_memory[i]) continue;
        for (int s = 0; s < SGL_SAMPLES; s++)
            for (int y = y0; y < y1; y++)
                memcpy(sgl_colorbuf_pixel(&ms->color[i][s], x0, y), sgl_colorbuf_pixel(cb, x0, y),
                       (size_t)(x1 - x0) * (size_t)cb->bytes_per_pixel);
    }
    for (int s = 0; s < SGL_SAMPLES; s++)
        for (int y = y0; y < y1; y++) {
            const size_t i = (size_t)y * (size_t)fb->width + (size_t)x0, n = (size_t)(x1 - x0);
            if ((what & SGL_SAMPLES_DEPTH) && fb->depth && ms->depth[s]) memcpy(ms->depth[s] + i, fb->depth + i, n * sizeof(uint32_t));
            if ((what & SGL_SAMPLES_STENCIL) && fb->stencil && ms->stencil[s]) memcpy(ms->stencil[s] + i, fb->stencil + i, n);
        }
}
