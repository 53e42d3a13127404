/* glReadPixels (GL 2.1 spec 4.3.2): read a rectangle of the read buffer's
 * colour, depth or stencil values, convert them (table 4.x: float ->
 * type, spec 2.14.9 for unsigned and signed normalised integers), and pack
 * them into client memory with the pack modes (spec 3.6.4 / 4.3.2:
 * alignment, row length, skip pixels and rows, swap bytes). */
#include "state/context.h"

#include <math.h>
#include <string.h>

typedef struct pack_layout {
    int components;      /* values per group (1 for packed types) */
    int elem_size;       /* bytes per component, or per packed group */
    bool packed;
} pack_layout;

static int format_components(GLenum format)
{
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: case GL_COLOR_INDEX: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
    }
}

/* 0: bad enum; -1: type/format mismatch (INVALID_OPERATION); else bytes. */
static int type_size(GLenum type, GLenum format, bool *packed)
{
    *packed = false;
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    case GL_BITMAP: return format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX ? -2 : -1;
    default: break;
    }
    *packed = true;
    switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
        return format == GL_RGB ? 1 : -1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
        return format == GL_RGB ? 2 : -1;
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
        return (format == GL_RGBA || format == GL_BGRA) ? 2 : -1;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
        return (format == GL_RGBA || format == GL_BGRA) ? 4 : -1;
    default: return 0;
    }
}

static uint32_t unorm(float c, int bits)
{
    c = sgl_clampf(c, 0.0f, 1.0f);
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    return (uint32_t)floor(c * max + 0.5);
}

static int32_t snorm(float c, int bits)
{
    /* spec 2.14.9 inverse of (2c+1)/(2^b-1): c' = ((2^b - 1) f - 1) / 2 */
    c = sgl_clampf(c, -1.0f, 1.0f);
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    return (int32_t)floor((max * c - 1.0) / 2.0 + 0.5);
}

static void store_value(uint8_t *dst, GLenum type, float v, bool is_index, uint32_t index)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *dst = is_index ? (uint8_t)index : (uint8_t)unorm(v, 8); break;
    case GL_BYTE: *(int8_t *)dst = is_index ? (int8_t)(index & 0x7f) : (int8_t)snorm(v, 8); break;
    case GL_UNSIGNED_SHORT: { uint16_t x = is_index ? (uint16_t)index : (uint16_t)unorm(v, 16); memcpy(dst, &x, 2); break; }
    case GL_SHORT: { int16_t x = is_index ? (int16_t)(index & 0x7fff) : (int16_t)snorm(v, 16); memcpy(dst, &x, 2); break; }
    case GL_UNSIGNED_INT: { uint32_t x = is_index ? index : unorm(v, 32); memcpy(dst, &x, 4); break; }
    case GL_INT: { int32_t x = is_index ? (int32_t)(index & 0x7fffffff) : snorm(v, 32); memcpy(dst, &x, 4); break; }
    case GL_FLOAT: { float x = is_index ? (float)index : v; memcpy(dst, &x, 4); break; }
    default: break;
    }
}

static uint32_t pack_group(GLenum type, const float c[4])
{
    /* c is in component order of the format (RGBA or BGRA, or RGB). */
    switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: return (unorm(c[0], 3) << 5) | (unorm(c[1], 3) << 2) | unorm(c[2], 2);
    case GL_UNSIGNED_BYTE_2_3_3_REV: return unorm(c[0], 3) | (unorm(c[1], 3) << 3) | (unorm(c[2], 2) << 6);
    case GL_UNSIGNED_SHORT_5_6_5: return (unorm(c[0], 5) << 11) | (unorm(c[1], 6) << 5) | unorm(c[2], 5);
    case GL_UNSIGNED_SHORT_5_6_5_REV: return unorm(c[0], 5) | (unorm(c[1], 6) << 5) | (unorm(c[2], 5) << 11);
    case GL_UNSIGNED_SHORT_4_4_4_4:
        return (unorm(c[0], 4) << 12) | (unorm(c[1], 4) << 8) | (unorm(c[2], 4) << 4) | unorm(c[3], 4);
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
        return unorm(c[0], 4) | (unorm(c[1], 4) << 4) | (unorm(c[2], 4) << 8) | (unorm(c[3], 4) << 12);
    case GL_UNSIGNED_SHORT_5_5_5_1:
        return (unorm(c[0], 5) << 11) | (unorm(c[1], 5) << 6) | (unorm(c[2], 5) << 1) | unorm(c[3], 1);
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
        return unorm(c[0], 5) | (unorm(c[1], 5) << 5) | (unorm(c[2], 5) << 10) | (unorm(c[3], 1) << 15);
    case GL_UNSIGNED_INT_8_8_8_8:
        return (unorm(c[0], 8) << 24) | (unorm(c[1], 8) << 16) | (unorm(c[2], 8) << 8) | unorm(c[3], 8);
    case GL_UNSIGNED_INT_8_8_8_8_REV:
        return unorm(c[0], 8) | (unorm(c[1], 8) << 8) | (unorm(c[2], 8) << 16) | (unorm(c[3], 8) << 24);
    case GL_UNSIGNED_INT_10_10_10_2:
        return (unorm(c[0], 10) << 22) | (unorm(c[1], 10) << 12) | (unorm(c[2], 10) << 2) | unorm(c[3], 2);
    case GL_UNSIGNED_INT_2_10_10_10_REV:
        return unorm(c[0], 10) | (unorm(c[1], 10) << 10) | (unorm(c[2], 10) << 20) | (unorm(c[3], 2) << 30);
    default: return 0;
    }
}

static void swap_bytes(uint8_t *p, int size)
{
    for (int i = 0; i < size / 2; i++) {
        uint8_t t = p[i];
        p[i] = p[size - 1 - i];
        p[size - 1 - i] = t;
    }
}

static void color_components(GLenum format, const float rgba[4], float out[4])
{
    switch (format) {
    case GL_RED: out[0] = rgba[0]; break;
    case GL_GREEN: out[0] = rgba[1]; break;
    case GL_BLUE: out[0] = rgba[2]; break;
    case GL_ALPHA: out[0] = rgba[3]; break;
    case GL_LUMINANCE: out[0] = sgl_clampf(rgba[0] + rgba[1] + rgba[2], 0, 1); break;
    case GL_LUMINANCE_ALPHA: out[0] = sgl_clampf(rgba[0] + rgba[1] + rgba[2], 0, 1); out[1] = rgba[3]; break;
    case GL_RGB: out[0] = rgba[0]; out[1] = rgba[1]; out[2] = rgba[2]; break;
    case GL_BGR: out[0] = rgba[2]; out[1] = rgba[1]; out[2] = rgba[0]; break;
    case GL_BGRA: out[0] = rgba[2]; out[1] = rgba[1]; out[2] = rgba[0]; out[3] = rgba[3]; break;
    default: memcpy(out, rgba, 4 * sizeof(float)); break;
    }
}

SGL_EXPORT void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                        GLenum type, GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int n = format_components(format);
    bool packed;
    int size = type_size(type, format, &packed);
    if (n == 0 || size == 0) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (width < 0 || height < 0) {
        sgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (size < 0 || format == GL_COLOR_INDEX) {
        /* packed type with the wrong format; GL_BITMAP; colour index in RGBA mode */
        sgl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    sgl_framebuffer *fb = ctx->read_fb;
    if (!fb) return;
    if ((format == GL_DEPTH_COMPONENT && !fb->depth) || (format == GL_STENCIL_INDEX && !fb->stencil)) {
        sgl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (fb->read_index < 0) {
        sgl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (width == 0 || height == 0 || !pixels) return;

    const sgl_pixel_store *ps = &ctx->pack;
    int groups_per_row = ps->row_length > 0 ? ps->row_length : width;
    size_t group_bytes = packed ? (size_t)size : (size_t)n * (size_t)size;
    size_t row_bytes = group_bytes * (size_t)groups_per_row;
    size_t a = (size_t)ps->alignment;
    if ((size_t)size < a || packed) row_bytes = (row_bytes + a - 1) / a * a;
    uint8_t *base = (uint8_t *)pixels + (size_t)ps->skip_rows * row_bytes + (size_t)ps->skip_pixels * group_bytes;
    const sgl_colorbuf *cb = &fb->color[fb->read_index];
    double depth_max = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);

    for (int j = 0; j < height; j++) {
        int sy = y + j;
        uint8_t *row = base + (size_t)j * row_bytes;
        if (sy < 0 || sy >= fb->height) continue; /* outside the window: undefined, left untouched */
        for (int i = 0; i < width; i++) {
            int sx = x + i;
            if (sx < 0 || sx >= fb->width) continue;
            uint8_t *dst = row + (size_t)i * group_bytes;
            size_t idx = (size_t)sy * (size_t)fb->width + (size_t)sx;
            if (format == GL_DEPTH_COMPONENT) {
                float d = (float)(fb->depth[idx] / depth_max);
                if (type == GL_UNSIGNED_INT && fb->depth_bits < 32) {
                    /* Exact widening of the stored value (bit replication). */
                    uint32_t v = fb->depth[idx], bits = (uint32_t)fb->depth_bits, w = 0;
                    int shift = 32 - (int)bits;
                    w = v << shift;
                    while (shift > 0) {
                        shift -= (int)bits;
                        w |= shift >= 0 ? v << shift : v >> -shift;
                    }
                    memcpy(dst, &w, 4);
                } else {
                    store_value(dst, type, d, false, 0);
                }
                if (ps->swap_bytes) swap_bytes(dst, size);
                continue;
            }
            if (format == GL_STENCIL_INDEX) {
                store_value(dst, type, 0.0f, true, fb->stencil[idx]);
                if (ps->swap_bytes) swap_bytes(dst, size);
                continue;
            }
            float rgba[4], comp[4];
            sgl_colorbuf_read(cb, sx, sy, rgba);
            color_components(format, rgba, comp);
            if (packed) {
                uint32_t v = pack_group(type, comp);
                if (size == 1) *dst = (uint8_t)v;
                else if (size == 2) { uint16_t s16 = (uint16_t)v; memcpy(dst, &s16, 2); }
                else memcpy(dst, &v, 4);
                if (ps->swap_bytes) swap_bytes(dst, size);
            } else {
                for (int c = 0; c < n; c++) {
                    store_value(dst + (size_t)c * (size_t)size, type, comp[c], false, 0);
                    if (ps->swap_bytes) swap_bytes(dst + (size_t)c * (size_t)size, size);
                }
            }
        }
    }
}
