/* Client pixel formats and types (GL 2.1 spec 3.6.4 tables 3.5/3.6/3.8,
 * 4.3.2), the one description of them that both directions use: unpacking
 * (glDrawPixels, glBitmap, display lists) and packing (glReadPixels). */
#ifndef SGL_PIXEL_FORMAT_H
#define SGL_PIXEL_FORMAT_H

#include "state/context.h"

/* Values per group of a format (table 3.5); 0 if not a format. */
SGL_HIDDEN int sgl_pixel_format_components(GLenum format);
/* Bytes per component, or per group of a packed type; 0 for a bad enum,
 * -1 for a packed type the format does not allow, -2 for GL_BITMAP with
 * an index format. *packed says the type is a packed one. */
SGL_HIDDEN int sgl_pixel_type_size(GLenum type, GLenum format, bool *packed);

/* Where the groups of an image are in client memory under a pixel-store
 * state (spec 3.6.4, "Unpacking"; 4.3.2 for packing). */
typedef struct sgl_pixel_layout {
    int components;
    int elem_size;            /* bytes per component (per group if packed); 0 for bitmaps */
    bool packed, bitmap;
    size_t group_bytes;       /* 0 for bitmaps */
    size_t row_bytes;         /* distance of consecutive rows */
    size_t image_bytes;       /* distance of consecutive images (3D) */
    size_t offset;            /* byte offset of the first group (skips) */
    int bit_offset;           /* bitmaps: first bit in the byte at offset */
} sgl_pixel_layout;

/* false if format/type are not a valid pair (no layout). */
SGL_HIDDEN bool sgl_pixel_layout_init(sgl_pixel_layout *l, const sgl_pixel_store *ps, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type);
/* Bytes of a tightly packed image (alignment 1, no skips). */
SGL_HIDDEN size_t sgl_pixel_tight_bytes(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type);
/* Copy an image from client memory (read with ps) into tight form: host
 * byte order, bitmaps with the most significant bit first. */
SGL_HIDDEN void sgl_pixel_copy_tight(const sgl_pixel_store *ps, void *dst, const void *src, GLsizei w,
                                     GLsizei h, GLsizei d, GLenum format, GLenum type);

/* Conversions of one value (spec 2.14.9 / table 3.6 and their inverses). */
SGL_HIDDEN uint32_t sgl_pixel_unorm(float c, int bits);
SGL_HIDDEN int32_t sgl_pixel_snorm(float c, int bits);
/* Store a colour component (or an index) as `type`. */
SGL_HIDDEN void sgl_pixel_store_value(uint8_t *dst, GLenum type, float v, bool is_index, uint32_t index);
/* Read a component as `type`: normalised to [0,1]/[-1,1] for colours
 * (table 3.6), the integer value in *index for indices. */
SGL_HIDDEN float sgl_pixel_load_value(const uint8_t *src, GLenum type, bool swap, uint32_t *index);
/* Packed types: components (in the format's order) <-> one group. */
SGL_HIDDEN uint32_t sgl_pixel_pack_group(GLenum type, const float c[4]);
SGL_HIDDEN void sgl_pixel_unpack_group(GLenum type, uint32_t v, float c[4]);
SGL_HIDDEN void sgl_pixel_swap_bytes(uint8_t *p, int size);
/* The components a format takes from an RGBA colour (glReadPixels, spec
 * 4.3.2: L = R + G + B clamped), and the RGBA colour of a format's
 * components when unpacking (spec 3.6.4 "Conversion to RGBA": missing
 * colour components 0, missing alpha 1, L -> R = G = B). */
SGL_HIDDEN void sgl_pixel_rgba_to_format(GLenum format, const float rgba[4], float out[4]);
SGL_HIDDEN void sgl_pixel_format_to_rgba(GLenum format, const float in[4], float rgba[4]);

#endif
