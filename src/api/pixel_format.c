/* Client pixel formats and types: tables and conversions shared by the
 * pack (glReadPixels) and unpack (glDrawPixels, glBitmap, display lists)
 * paths. GL 2.1 spec 3.6.4 (tables 3.5, 3.6, 3.8), 4.3.2, 2.14.9. */
#include "api/pixel_format.h"

#include <math.h>
#include <string.h>

int sgl_pixel_format_components(GLenum format)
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

int sgl_pixel_type_size(GLenum type, GLenum format, bool *packed)
{
    *packed = false;
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    /* spec 3.6.4: GL_BITMAP with a format other than COLOR_INDEX or
     * STENCIL_INDEX is INVALID_ENUM (not a bad format/type pairing) */
    case GL_BITMAP: return format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX ? -2 : 0;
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

GLenum sgl_pixel_layout_init(GLenum format, GLenum type, sgl_pixel_layout *l)
{
    memset(l, 0, sizeof(*l));
    l->format = format;
    l->type = type;
    l->components = sgl_pixel_format_components(format);
    bool packed;
    int size = sgl_pixel_type_size(type, format, &packed);
    if (l->components == 0 || size == 0) return GL_INVALID_ENUM;
    if (size == -1) return GL_INVALID_OPERATION;
    if (size == -2) {
        l->bitmap = true;
        return GL_NO_ERROR;
    }
    l->packed = packed;
    l->elem_size = size;
    l->group_bytes = packed ? (size_t)size : (size_t)l->components * (size_t)size;
    return GL_NO_ERROR;
}

GLenum sgl_pixel_color_layout(GLenum format, GLenum type, sgl_pixel_layout *l)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: return GL_INVALID_ENUM;
    default: return sgl_pixel_layout_init(format, type, l);
    }
}

sgl_pixel_addr sgl_pixel_address(const sgl_pixel_store *ps, const sgl_pixel_layout *l, int width, int height)
{
    sgl_pixel_addr a = {0, 0, 0, 0};
    size_t al = (size_t)ps->alignment;
    size_t groups_per_row = ps->row_length > 0 ? (size_t)ps->row_length : (size_t)(width > 0 ? width : 0);
    size_t rows_per_image = ps->image_height > 0 ? (size_t)ps->image_height : (size_t)(height > 0 ? height : 0);
    if (l->bitmap) {
        /* k = a * ceil(l / 8a) (spec 3.6.4, bitmaps) */
        a.row_bytes = (groups_per_row + 8 * al - 1) / (8 * al) * al;
        a.image_bytes = a.row_bytes * rows_per_image;
        a.skip_bytes = (size_t)ps->skip_images * a.image_bytes + (size_t)ps->skip_rows * a.row_bytes +
                       (size_t)ps->skip_pixels / 8;
        a.skip_bits = ps->skip_pixels % 8;
        return a;
    }
    size_t row = l->group_bytes * groups_per_row;
    /* Rows start on multiples of the alignment unless the components are
     * larger than it (spec 3.6.4: k = a/s * ceil(s n l / a) for s < a). */
    if ((size_t)l->elem_size < al || l->packed) row = (row + al - 1) / al * al;
    a.row_bytes = row;
    a.image_bytes = row * rows_per_image;
    a.skip_bytes = (size_t)ps->skip_images * a.image_bytes + (size_t)ps->skip_rows * row +
                   (size_t)ps->skip_pixels * l->group_bytes;
    return a;
}

static uint32_t load_group(const uint8_t *p, int size, bool swap)
{
    uint8_t b[4];
    memcpy(b, p, (size_t)size);
    if (swap) sgl_pixel_swap_bytes(b, size);
    if (size == 1) return b[0];
    if (size == 2) {
        uint16_t v;
        memcpy(&v, b, 2);
        return v;
    }
    uint32_t v;
    memcpy(&v, b, 4);
    return v;
}

void sgl_pixel_unpack_rgba(const sgl_pixel_layout *l, bool swap, const uint8_t *src, int w, float (*rgba)[4])
{
    for (int i = 0; i < w; i++, src += l->group_bytes) {
        float c[4] = {0, 0, 0, 0};
        if (l->packed) {
            sgl_pixel_unpack_group(l->type, load_group(src, l->elem_size, swap), c);
        } else {
            uint32_t idx;
            for (int k = 0; k < l->components; k++)
                c[k] = sgl_pixel_load_value(src + (size_t)k * (size_t)l->elem_size, l->type, swap, &idx);
        }
        sgl_pixel_format_to_rgba(l->format, c, rgba[i]);
    }
}

void sgl_pixel_pack_rgba(const sgl_pixel_layout *l, bool swap, bool sum_luminance, const float (*rgba)[4], int w,
                         uint8_t *dst)
{
    for (int i = 0; i < w; i++, dst += l->group_bytes) {
        float c[4];
        sgl_pixel_rgba_to_format(l->format, rgba[i], c);
        if (!sum_luminance && (l->format == GL_LUMINANCE || l->format == GL_LUMINANCE_ALPHA)) c[0] = rgba[i][0];
        if (l->packed) {
            uint32_t v = sgl_pixel_pack_group(l->type, c);
            if (l->elem_size == 1) {
                *dst = (uint8_t)v;
            } else if (l->elem_size == 2) {
                uint16_t s16 = (uint16_t)v;
                memcpy(dst, &s16, 2);
            } else {
                memcpy(dst, &v, 4);
            }
            if (swap) sgl_pixel_swap_bytes(dst, l->elem_size);
        } else {
            for (int k = 0; k < l->components; k++) {
                uint8_t *p = dst + (size_t)k * (size_t)l->elem_size;
                sgl_pixel_store_value(p, l->type, c[k], false, 0);
                if (swap) sgl_pixel_swap_bytes(p, l->elem_size);
            }
        }
    }
}

void sgl_pixel_unpack_values(const sgl_pixel_layout *l, bool swap, bool lsb_first, int bit, const uint8_t *src,
                             int w, float *value, uint32_t *index)
{
    for (int i = 0; i < w; i++) {
        uint32_t idx;
        float v;
        if (l->bitmap) {
            int b = bit + i;
            uint8_t byte = src[b / 8];
            idx = lsb_first ? (byte >> (b % 8)) & 1u : (byte >> (7 - b % 8)) & 1u;
            v = (float)idx;
        } else {
            v = sgl_pixel_load_value(src + (size_t)i * l->group_bytes, l->type, swap, &idx);
        }
        if (value) value[i] = v;
        if (index) index[i] = idx;
    }
}

size_t sgl_pixel_tight_bytes(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type)
{
    if (w <= 0 || h <= 0 || d <= 0) return 0;
    bool packed;
    int n = sgl_pixel_format_components(format);
    int size = sgl_pixel_type_size(type, format, &packed);
    if (n == 0 || size == 0 || size == -1) return 0;
    size_t row = size == -2 ? ((size_t)w + 7) / 8 : (size_t)w * (packed ? (size_t)size : (size_t)n * (size_t)size);
    return row * (size_t)h * (size_t)d;
}

void sgl_pixel_copy_tight(const sgl_pixel_store *ps, void *dst, const void *src, GLsizei w, GLsizei h, GLsizei d,
                          GLenum format, GLenum type)
{
    sgl_pixel_layout l;
    if (w <= 0 || h <= 0 || d <= 0 || sgl_pixel_layout_init(format, type, &l) != GL_NO_ERROR) return;
    sgl_pixel_addr a = sgl_pixel_address(ps, &l, w, h);
    uint8_t *out = dst;
    const uint8_t *base = (const uint8_t *)src + a.skip_bytes;
    if (l.bitmap) {
        size_t out_row = ((size_t)w + 7) / 8;
        memset(out, 0, out_row * (size_t)h * (size_t)d);
        for (GLsizei k = 0; k < d; k++)
            for (GLsizei j = 0; j < h; j++) {
                const uint8_t *row = base + (size_t)k * a.image_bytes + (size_t)j * a.row_bytes;
                uint8_t *orow = out + ((size_t)k * (size_t)h + (size_t)j) * out_row;
                for (GLsizei i = 0; i < w; i++) {
                    int b = a.skip_bits + i;
                    uint8_t byte = row[b / 8];
                    /* GL_UNPACK_LSB_FIRST: bit 0 of a byte is its first pixel. */
                    int on = ps->lsb_first ? (byte >> (b % 8)) & 1 : (byte >> (7 - b % 8)) & 1;
                    if (on) orow[i / 8] |= (uint8_t)(0x80 >> (i % 8));
                }
            }
        return;
    }
    size_t out_row = (size_t)w * l.group_bytes;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++) {
            memcpy(out, base + (size_t)k * a.image_bytes + (size_t)j * a.row_bytes, out_row);
            if (ps->swap_bytes && l.elem_size > 1)
                for (size_t b = 0; b < out_row; b += (size_t)l.elem_size) sgl_pixel_swap_bytes(out + b, l.elem_size);
            out += out_row;
        }
}

uint32_t sgl_pixel_unorm(float c, int bits)
{
    /* 8 bits: the framebuffer's own conversion (halves to even, as Mesa) */
    if (bits == 8) return sgl_float_to_unorm8(c);
    c = sgl_clampf(c, 0.0f, 1.0f);
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    return (uint32_t)floor(c * max + 0.5);
}

int32_t sgl_pixel_snorm(float c, int bits)
{
    /* spec 2.14.9 inverse of (2c+1)/(2^b-1): c' = ((2^b - 1) f - 1) / 2 */
    c = sgl_clampf(c, -1.0f, 1.0f);
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    return (int32_t)floor((max * c - 1.0) / 2.0 + 0.5);
}

void sgl_pixel_store_value(uint8_t *dst, GLenum type, float v, bool is_index, uint32_t index)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *dst = is_index ? (uint8_t)index : (uint8_t)sgl_pixel_unorm(v, 8); break;
    case GL_BYTE: *(int8_t *)dst = is_index ? (int8_t)(index & 0x7f) : (int8_t)sgl_pixel_snorm(v, 8); break;
    case GL_UNSIGNED_SHORT: { uint16_t x = is_index ? (uint16_t)index : (uint16_t)sgl_pixel_unorm(v, 16); memcpy(dst, &x, 2); break; }
    case GL_SHORT: { int16_t x = is_index ? (int16_t)(index & 0x7fff) : (int16_t)sgl_pixel_snorm(v, 16); memcpy(dst, &x, 2); break; }
    case GL_UNSIGNED_INT: { uint32_t x = is_index ? index : sgl_pixel_unorm(v, 32); memcpy(dst, &x, 4); break; }
    case GL_INT: { int32_t x = is_index ? (int32_t)(index & 0x7fffffff) : sgl_pixel_snorm(v, 32); memcpy(dst, &x, 4); break; }
    case GL_FLOAT: { float x = is_index ? (float)index : v; memcpy(dst, &x, 4); break; }
    default: break;
    }
}

float sgl_pixel_load_value(const uint8_t *src, GLenum type, bool swap, uint32_t *index)
{
    uint8_t b[4];
    int size = type == GL_UNSIGNED_BYTE || type == GL_BYTE ? 1 : type == GL_UNSIGNED_SHORT || type == GL_SHORT ? 2 : 4;
    memcpy(b, src, (size_t)size);
    if (swap) sgl_pixel_swap_bytes(b, size);
    switch (type) {
    case GL_UNSIGNED_BYTE: *index = b[0]; return b[0] / 255.0f;
    case GL_BYTE: { int8_t v = (int8_t)b[0]; *index = (uint32_t)v; return (2.0f * v + 1.0f) / 255.0f; }
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, b, 2); *index = v; return v / 65535.0f; }
    case GL_SHORT: { int16_t v; memcpy(&v, b, 2); *index = (uint32_t)v; return (2.0f * v + 1.0f) / 65535.0f; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, b, 4); *index = v; return (float)(v / 4294967295.0); }
    case GL_INT: { int32_t v; memcpy(&v, b, 4); *index = (uint32_t)v; return (float)((2.0 * v + 1.0) / 4294967295.0); }
    case GL_FLOAT: {
        float v;
        memcpy(&v, b, 4);
        /* Indices from floats: the integer part (spec 3.6.4, index conversion). */
        *index = v > 0.0f ? (v < 4294967295.0f ? (uint32_t)v : 0xffffffffu) : 0;
        return v;
    }
    default: *index = 0; return 0.0f;
    }
}

/* Bit fields of the packed types (table 3.8), first component first:
 * {shift, bits} each. */
static int packed_fields(GLenum type, int shift[4], int bits[4])
{
#define F(i, s, b) (shift[i] = (s), bits[i] = (b))
    switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: F(0, 5, 3); F(1, 2, 3); F(2, 0, 2); return 3;
    case GL_UNSIGNED_BYTE_2_3_3_REV: F(0, 0, 3); F(1, 3, 3); F(2, 6, 2); return 3;
    case GL_UNSIGNED_SHORT_5_6_5: F(0, 11, 5); F(1, 5, 6); F(2, 0, 5); return 3;
    case GL_UNSIGNED_SHORT_5_6_5_REV: F(0, 0, 5); F(1, 5, 6); F(2, 11, 5); return 3;
    case GL_UNSIGNED_SHORT_4_4_4_4: F(0, 12, 4); F(1, 8, 4); F(2, 4, 4); F(3, 0, 4); return 4;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: F(0, 0, 4); F(1, 4, 4); F(2, 8, 4); F(3, 12, 4); return 4;
    case GL_UNSIGNED_SHORT_5_5_5_1: F(0, 11, 5); F(1, 6, 5); F(2, 1, 5); F(3, 0, 1); return 4;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: F(0, 0, 5); F(1, 5, 5); F(2, 10, 5); F(3, 15, 1); return 4;
    case GL_UNSIGNED_INT_8_8_8_8: F(0, 24, 8); F(1, 16, 8); F(2, 8, 8); F(3, 0, 8); return 4;
    case GL_UNSIGNED_INT_8_8_8_8_REV: F(0, 0, 8); F(1, 8, 8); F(2, 16, 8); F(3, 24, 8); return 4;
    case GL_UNSIGNED_INT_10_10_10_2: F(0, 22, 10); F(1, 12, 10); F(2, 2, 10); F(3, 0, 2); return 4;
    case GL_UNSIGNED_INT_2_10_10_10_REV: F(0, 0, 10); F(1, 10, 10); F(2, 20, 10); F(3, 30, 2); return 4;
    default: return 0;
    }
#undef F
}

uint32_t sgl_pixel_pack_group(GLenum type, const float c[4])
{
    int shift[4], bits[4];
    int n = packed_fields(type, shift, bits);
    uint32_t v = 0;
    for (int i = 0; i < n; i++) v |= sgl_pixel_unorm(c[i], bits[i]) << shift[i];
    return v;
}

void sgl_pixel_unpack_group(GLenum type, uint32_t v, float c[4])
{
    int shift[4], bits[4];
    int n = packed_fields(type, shift, bits);
    for (int i = 0; i < n; i++) {
        uint32_t max = (1u << bits[i]) - 1;
        c[i] = (float)((v >> shift[i]) & max) / (float)max;
    }
}

void sgl_pixel_swap_bytes(uint8_t *p, int size)
{
    for (int i = 0; i < size / 2; i++) {
        uint8_t t = p[i];
        p[i] = p[size - 1 - i];
        p[size - 1 - i] = t;
    }
}

void sgl_pixel_rgba_to_format(GLenum format, const float rgba[4], float out[4])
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

void sgl_pixel_format_to_rgba(GLenum format, const float in[4], float rgba[4])
{
    rgba[0] = rgba[1] = rgba[2] = 0.0f;
    rgba[3] = 1.0f;
    switch (format) {
    case GL_RED: rgba[0] = in[0]; break;
    case GL_GREEN: rgba[1] = in[0]; break;
    case GL_BLUE: rgba[2] = in[0]; break;
    case GL_ALPHA: rgba[3] = in[0]; break;
    case GL_LUMINANCE: rgba[0] = rgba[1] = rgba[2] = in[0]; break;
    case GL_LUMINANCE_ALPHA: rgba[0] = rgba[1] = rgba[2] = in[0]; rgba[3] = in[1]; break;
    case GL_RGB: rgba[0] = in[0]; rgba[1] = in[1]; rgba[2] = in[2]; break;
    case GL_BGR: rgba[0] = in[2]; rgba[1] = in[1]; rgba[2] = in[0]; break;
    case GL_BGRA: rgba[0] = in[2]; rgba[1] = in[1]; rgba[2] = in[0]; rgba[3] = in[3]; break;
    default: memcpy(rgba, in, 4 * sizeof(float)); break;
    }
}

void sgl_pixel_depth_stencil_layout(sgl_pixel_layout *l)
{
    memset(l, 0, sizeof(*l));
    l->format = GL_DEPTH_STENCIL;
    l->type = GL_UNSIGNED_INT_24_8;
    l->components = 1;
    l->elem_size = 4;
    l->packed = true;
    l->group_bytes = 4;
}
