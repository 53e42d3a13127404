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

/* A format/type pair of client memory (spec 3.6.4). */
typedef struct sgl_pixel_layout {
    GLenum format, type;
    int components;
    int elem_size;            /* bytes per component (per group if packed); 0 for bitmaps */
    bool packed, bitmap;
    size_t group_bytes;       /* 0 for bitmaps */
} sgl_pixel_layout;

/* Where a w x h (x depth) image is in client memory under a pixel-store
 * state (spec 3.6.4 "Unpacking", 4.3.2 for packing). */
typedef struct sgl_pixel_addr {
    size_t skip_bytes;        /* offset of the first group (skip images/rows/pixels) */
    size_t row_bytes;         /* distance of consecutive rows */
    size_t image_bytes;       /* distance of consecutive images (3D) */
    int skip_bits;            /* bitmaps: first bit within the byte at skip_bytes */
} sgl_pixel_addr;

/* Any format/type pair: GL_NO_ERROR, GL_INVALID_ENUM (not a format or
 * type) or GL_INVALID_OPERATION (a packed type the format does not allow,
 * GL_BITMAP with a non-index format). */
SGL_HIDDEN GLenum sgl_pixel_layout_init(GLenum format, GLenum type, sgl_pixel_layout *l);
/* GL_DEPTH_STENCIL / GL_UNSIGNED_INT_24_8 (EXT_packed_depth_stencil):
 * one packed 32-bit group per pixel. The callers check the pair; each
 * answers other types with its own command's error. */
SGL_HIDDEN void sgl_pixel_depth_stencil_layout(sgl_pixel_layout *l);
/* The same for colour formats only (RED ... BGRA, LUMINANCE[_ALPHA]):
 * index, depth and stencil formats are GL_INVALID_ENUM. */
SGL_HIDDEN GLenum sgl_pixel_color_layout(GLenum format, GLenum type, sgl_pixel_layout *l);
SGL_HIDDEN sgl_pixel_addr sgl_pixel_address(const sgl_pixel_store *ps, const sgl_pixel_layout *l, int width,
                                            int height);
/* One row of w groups <-> RGBA colours. Unpacking converts to RGBA as spec
 * 3.6.4 "Conversion to RGBA" says; packing takes the format's components
 * from RGBA, with L = R + G + B clamped when sum_luminance (glReadPixels,
 * spec 4.3.2) or L = R otherwise (glGetTexImage, spec 6.1.4). */
SGL_HIDDEN void sgl_pixel_unpack_rgba(const sgl_pixel_layout *l, bool swap, const uint8_t *src, int w,
                                      float (*rgba)[4]);
SGL_HIDDEN void sgl_pixel_pack_rgba(const sgl_pixel_layout *l, bool swap, bool sum_luminance,
                                    const float (*rgba)[4], int w, uint8_t *dst);
/* One row of single values (depth, stencil or colour indices): unpacked
 * as floats (normalised, for depth) and integers (for indices). Bitmaps
 * read w bits from bit `bit` of src, MSB first unless lsb_first. */
SGL_HIDDEN void sgl_pixel_unpack_values(const sgl_pixel_layout *l, bool swap, bool lsb_first, int bit,
                                        const uint8_t *src, int w, float *value, uint32_t *index);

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
