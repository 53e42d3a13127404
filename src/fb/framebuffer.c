/* Colour buffer pixel formats and the ancillary (depth, stencil, accum)
 * buffers. Conversions follow GL 2.1 spec 2.14.9 (float -> unsigned
 * normalised: round(c * (2^b - 1))) and 3.6.4/4.3.2 for reading back. */
#include "fb/framebuffer.h"
#include "fb/sample_store.h"

#include <stdlib.h>
#include <string.h>

int sgl_pixel_format_bytes(sgl_pixel_format format)
{
    switch (format) {
    case SGL_FMT_RGBA8:
    case SGL_FMT_BGRA8:
    case SGL_FMT_ARGB8:
    case SGL_FMT_RGBX8: return 4;
    case SGL_FMT_RGB8:
    case SGL_FMT_BGR8: return 3;
    case SGL_FMT_RGB565: return 2;
    case SGL_FMT_RGBA_FLOAT: return 16;
    }
    return 4;
}

void sgl_colorbuf_init(sgl_colorbuf *cb, void *memory, int width, int height,
                       ptrdiff_t bytes_per_row, sgl_pixel_format format, bool y_up)
{
    (void)width;
    cb->format = format;
    cb->bytes_per_pixel = sgl_pixel_format_bytes(format);
    cb->clamp = true;
    if (y_up || height <= 0) {
        cb->base = memory;
        cb->stride = bytes_per_row;
    } else {
        cb->base = (uint8_t *)memory + (ptrdiff_t)(height - 1) * bytes_per_row;
        cb->stride = -bytes_per_row;
    }
}

void sgl_framebuffer_free_ancillary(sgl_framebuffer *fb)
{
    free(fb->depth);
    free(fb->stencil);
    free(fb->accum);
    sgl_samples_free(fb);
    fb->depth = NULL;
    fb->stencil = NULL;
    fb->accum = NULL;
}

bool sgl_framebuffer_alloc_ancillary(sgl_framebuffer *fb, int width, int height,
                                     int depth_bits, int stencil_bits, int accum_bits)
{
    size_t n = (size_t)(width > 0 ? width : 0) * (size_t)(height > 0 ? height : 0);
    if (n == 0) n = 1;
    /* All new storage first: on failure the framebuffer keeps its old size
     * and buffers, so nothing drawn before is lost and the caller (a
     * resize) can report failure with the old state intact. */
    uint32_t *depth = NULL;
    uint8_t *stencil = NULL;
    float *accum = NULL;
    if ((depth_bits > 0 && !(depth = calloc(n, sizeof(uint32_t)))) ||
        (stencil_bits > 0 && !(stencil = calloc(n, 1))) ||
        (accum_bits > 0 && !(accum = calloc(n * 4, sizeof(float))))) {
        free(depth);
        free(stencil);
        free(accum);
        return false;
    }
    sgl_framebuffer_free_ancillary(fb);
    fb->width = width;
    fb->height = height;
    fb->depth_bits = depth_bits;
    fb->stencil_bits = stencil_bits;
    fb->accum_bits = accum_bits;
    fb->depth = depth;
    fb->stencil = stencil;
    fb->accum = accum;
    return true;
}

static inline uint8_t float_to_ub(float c) { return sgl_float_to_unorm8(c); }

static inline float ub_to_float(uint8_t c) { return c * (1.0f / 255.0f); }

void sgl_colorbuf_read(const sgl_colorbuf *cb, int x, int y, float rgba[4])
{
    const uint8_t *p = sgl_colorbuf_pixel(cb, x, y);
    switch (cb->format) {
    case SGL_FMT_RGBA8:
        for (int i = 0; i < 4; i++) rgba[i] = ub_to_float(p[i]);
        break;
    case SGL_FMT_BGRA8:
        rgba[0] = ub_to_float(p[2]);
        rgba[1] = ub_to_float(p[1]);
        rgba[2] = ub_to_float(p[0]);
        rgba[3] = ub_to_float(p[3]);
        break;
    case SGL_FMT_ARGB8:
        rgba[0] = ub_to_float(p[1]);
        rgba[1] = ub_to_float(p[2]);
        rgba[2] = ub_to_float(p[3]);
        rgba[3] = ub_to_float(p[0]);
        break;
    case SGL_FMT_RGB8:
        for (int i = 0; i < 3; i++) rgba[i] = ub_to_float(p[i]);
        rgba[3] = 1.0f;
        break;
    case SGL_FMT_BGR8:
        rgba[0] = ub_to_float(p[2]);
        rgba[1] = ub_to_float(p[1]);
        rgba[2] = ub_to_float(p[0]);
        rgba[3] = 1.0f;
        break;
    case SGL_FMT_RGB565: {
        uint16_t v;
        memcpy(&v, p, 2);
        /* widened by bit replication (exactly c/31 or c/63 to 8 bits) */
        unsigned r = (v >> 11) & 31, g = (v >> 5) & 63, b = v & 31;
        rgba[0] = ub_to_float((uint8_t)((r << 3) | (r >> 2)));
        rgba[1] = ub_to_float((uint8_t)((g << 2) | (g >> 4)));
        rgba[2] = ub_to_float((uint8_t)((b << 3) | (b >> 2)));
        rgba[3] = 1.0f;
        break;
    }
    case SGL_FMT_RGBA_FLOAT:
        memcpy(rgba, p, 16);
        break;
    case SGL_FMT_RGBX8:
        for (int i = 0; i < 3; i++) rgba[i] = ub_to_float(p[i]);
        rgba[3] = 1.0f;
        break;
    }
}

void sgl_colorbuf_write_ub(const sgl_colorbuf *cb, int x, int y, const uint8_t c[4], const bool mask[4])
{
    uint8_t *p = sgl_colorbuf_pixel(cb, x, y);
    static const int order_rgba[4] = {0, 1, 2, 3}, order_bgra[4] = {2, 1, 0, 3},
                     order_argb[4] = {1, 2, 3, 0};
    const int *order = NULL;
    switch (cb->format) {
    case SGL_FMT_RGBA8: order = order_rgba; break;
    case SGL_FMT_BGRA8: order = order_bgra; break;
    case SGL_FMT_ARGB8: order = order_argb; break;
    case SGL_FMT_RGB8: order = order_rgba; break;
    case SGL_FMT_RGBX8:
        for (int i = 0; i < 3; i++)
            if (mask[i]) p[i] = c[i];
        p[3] = 255; /* texture/ keeps RGB texels' alpha at 255 (table 3.21 expansion) */
        return;
    case SGL_FMT_BGR8: order = order_bgra; break;
    case SGL_FMT_RGB565: {
        uint16_t v;
        memcpy(&v, p, 2);
        /* 8-bit to 5/6-bit by dropping the low bits, as llvmpipe stores
         * 565 (measured: tests/ref fmt_rgb565; the spec asks only for the
         * nearest representable value in some implementation-chosen way) */
        unsigned r = c[0] >> 3, g = c[1] >> 2, b = c[2] >> 3;
        if (mask[0]) v = (uint16_t)((v & ~0xf800u) | (r << 11));
        if (mask[1]) v = (uint16_t)((v & ~0x07e0u) | (g << 5));
        if (mask[2]) v = (uint16_t)((v & ~0x001fu) | b);
        memcpy(p, &v, 2);
        return;
    }
    case SGL_FMT_RGBA_FLOAT: {
        float f[4];
        memcpy(f, p, 16);
        for (int i = 0; i < 4; i++)
            if (mask[i]) f[i] = ub_to_float(c[i]);
        memcpy(p, f, 16);
        return;
    }
    }
    int channels = cb->bytes_per_pixel;
    for (int i = 0; i < channels; i++)
        if (mask[i]) p[order[i]] = c[i];
}

void sgl_colorbuf_write(const sgl_colorbuf *cb, int x, int y, const float rgba[4], const bool mask[4])
{
    if (cb->format == SGL_FMT_RGBA_FLOAT) {
        uint8_t *p = sgl_colorbuf_pixel(cb, x, y);
        float f[4];
        memcpy(f, p, 16);
        for (int i = 0; i < 4; i++)
            if (mask[i]) f[i] = cb->clamp ? sgl_clampf(rgba[i], 0.0f, 1.0f) : rgba[i];
        memcpy(p, f, 16);
        return;
    }
    uint8_t c[4] = {float_to_ub(rgba[0]), float_to_ub(rgba[1]), float_to_ub(rgba[2]), float_to_ub(rgba[3])};
    sgl_colorbuf_write_ub(cb, x, y, c, mask);
}

const int *sgl_colorbuf_rgba8_order(sgl_pixel_format format)
{
    static const int rgba[4] = {0, 1, 2, 3}, bgra[4] = {2, 1, 0, 3}, argb[4] = {1, 2, 3, 0};
    switch (format) {
    case SGL_FMT_RGBA8: return rgba;
    case SGL_FMT_BGRA8: return bgra;
    case SGL_FMT_ARGB8: return argb;
    default: return NULL;
    }
}
