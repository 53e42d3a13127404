/* glReadPixels (GL 2.1 spec 4.3.2): read a rectangle of the read buffer's
 * colour, depth or stencil values, convert them (float -> type, spec
 * 2.14.9 for unsigned and signed normalised integers), and pack them into
 * client memory with the pack modes (spec 3.6.4 / 4.3.2: alignment, row
 * length, skip pixels and rows, swap bytes). The format/type tables and
 * conversions are api/pixel_format.c's, shared with the unpack side. */
#include "api/pixel_buffer.h"
#include "api/pixel_format.h"
#include "raster/bins.h"
#include "api/framebuffer_object.h"

#include <stdlib.h>
#include <string.h>

/* Depth as GL_UNSIGNED_INT: the stored value widened exactly (bit
 * replication), so a 24-bit buffer reads back as v * (2^32-1)/(2^24-1). */
static uint32_t widen_depth(uint32_t v, int bits)
{
    int shift = 32 - bits;
    uint32_t w = v << shift;
    while (shift > 0) {
        shift -= bits;
        w |= shift >= 0 ? v << shift : v >> -shift;
    }
    return w;
}

/* Pixel transfer of a stencil index read back (GL 2.1 4.3.2 / 3.6.5
 * "Arithmetic on components" and "Stencil index lookup"): shift, offset,
 * then GL_PIXEL_MAP_S_TO_S (context.h: map 1) when GL_MAP_STENCIL. */
static uint32_t transfer_stencil(const sgl_context *ctx, uint32_t v)
{
    int sh = ctx->pixel.index_shift;
    int64_t w = (int64_t)v;
    w = sh >= 0 ? w << (sh > 31 ? 31 : sh) : w >> (-sh > 31 ? 31 : -sh);
    v = (uint32_t)(w + ctx->pixel.index_offset);
    if (ctx->pixel.map_stencil) {
        int size = ctx->pixel.map_size[1];
        v = (uint32_t)ctx->pixel.map[1][v & (uint32_t)(size - 1)];
    }
    return v;
}

SGL_EXPORT void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                        GLenum type, GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    sgl_pixel_layout l;
    GLenum err = sgl_fbo_pixel_layout(format, type, &l);
    if (err == GL_INVALID_ENUM) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format or type is not accepted");
        return;
    }
    if (width < 0 || height < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    if (err != GL_NO_ERROR || l.bitmap || format == GL_COLOR_INDEX) {
        /* packed type with the wrong format; GL_BITMAP; colour index in RGBA mode */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "type does not go with format, GL_BITMAP, or GL_COLOR_INDEX in RGBA mode");
        return;
    }
    if (!sgl_fbo_check_read_pixels(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_framebuffer *fb = ctx->read_fb;
    if (!fb) return;
    if ((format == GL_DEPTH_COMPONENT && !fb->depth) || (format == GL_STENCIL_INDEX && !fb->stencil) ||
        (format == GL_DEPTH_STENCIL && (!fb->depth || !fb->stencil))) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffer has no depth or stencil buffer to read");
        return;
    }
    bool nocolor = format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX || format == GL_DEPTH_STENCIL;
    if (fb->read_index < 0 && !nocolor) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the read buffer is GL_NONE");
        return;
    }
    /* 4.3.2 "Placement in Pixel Pack Buffer or Client Memory". */
    if (!sgl_pbo_pack_image(ctx, pixels, &l, width, height, 1, &pixels)) return;
    if (width == 0 || height == 0 || !pixels) return;

    const sgl_pixel_store *ps = &ctx->pack;
    sgl_pixel_addr a = sgl_pixel_address(ps, &l, width, height);
    uint8_t *base = (uint8_t *)pixels + a.skip_bytes;
    const sgl_colorbuf *cb = &fb->color[fb->read_index];
    double depth_max = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
    /* Only the part of a row inside the window is written (outside it the
     * values are undefined; softgl leaves client memory untouched). */
    int i0 = SGL_MAX(0, -x), i1 = SGL_MIN(width, fb->width - x);
    if (i1 <= i0) return;
    float (*rgba)[4] = NULL;
    if (!nocolor) {
        rgba = malloc(sizeof(float[4]) * (size_t)(i1 - i0));
        if (!rgba) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a row of pixels");
            return;
        }
    }

    for (int j = 0; j < height; j++) {
        int sy = y + j;
        if (sy < 0 || sy >= fb->height) continue;
        uint8_t *row = base + (size_t)j * a.row_bytes;
        if (rgba) {
            for (int i = i0; i < i1; i++) sgl_colorbuf_read(cb, x + i, sy, rgba[i - i0]);
            /* spec 4.3.2: luminance is R + G + B, clamped */
            sgl_pixel_pack_rgba(&l, ps->swap_bytes, true, (const float (*)[4])rgba, i1 - i0,
                                row + (size_t)i0 * l.group_bytes);
            continue;
        }
        for (int i = i0; i < i1; i++) {
            uint8_t *dst = row + (size_t)i * l.group_bytes;
            size_t idx = (size_t)sy * (size_t)fb->width + (size_t)(x + i);
            if (format == GL_DEPTH_STENCIL) {
                /* EXT_packed_depth_stencil: depth in the upper 24 bits,
                 * each part through its pixel transfer (depth scale and
                 * bias, stencil shift/offset/map). */
                uint32_t d = fb->depth[idx];
                if (fb->depth_bits != 24 || ctx->pixel.depth_scale != 1.0f || ctx->pixel.depth_bias != 0.0f) {
                    double z = fb->depth[idx] / depth_max * ctx->pixel.depth_scale + ctx->pixel.depth_bias;
                    z = z < 0.0 ? 0.0 : z > 1.0 ? 1.0 : z;
                    d = (uint32_t)(z * 16777215.0 + 0.5);
                }
                uint32_t w = d << 8 | (transfer_stencil(ctx, fb->stencil[idx]) & 0xffu);
                memcpy(dst, &w, 4);
            } else if (format == GL_STENCIL_INDEX) {
                sgl_pixel_store_value(dst, type, 0.0f, true, fb->stencil[idx]);
            } else if (type == GL_UNSIGNED_INT && fb->depth_bits < 32) {
                uint32_t w = widen_depth(fb->depth[idx], fb->depth_bits);
                memcpy(dst, &w, 4);
            } else {
                sgl_pixel_store_value(dst, type, (float)(fb->depth[idx] / depth_max), false, 0);
            }
            if (ps->swap_bytes) sgl_pixel_swap_bytes(dst, l.elem_size);
        }
    }
    free(rgba);
}
