/* OES_compressed_paletted_texture (required by ES 1.1, §3.7.3): an image
 * given as a palette of 16 or 256 colours and 4- or 8-bit indices, for
 * level 0 and, with a negative level, |level| further mipmap levels. The
 * images are decoded at upload into uncompressed ones of the palette's
 * format (there is nothing to keep compressed: they cannot be read back
 * compressed nor modified, and GL_TEXTURE_INTERNAL_FORMAT is not ES state). */
#include "api/gles1.h"

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* What a palette format's entries are, and what its decoded image is. */
typedef struct palette_layout {
    int index_bits;    /* 4 or 8 */
    int entry_bytes;   /* 2, 3 or 4 */
    GLenum format;     /* GL_RGB or GL_RGBA: the image's format and internal format */
    GLenum type;       /* GL_UNSIGNED_BYTE or a packed 16-bit type: the entries as they are */
} palette_layout;

static bool layout_of(GLenum f, palette_layout *l)
{
    switch (f) {
    case GL_PALETTE4_RGB8_OES: *l = (palette_layout){4, 3, GL_RGB, GL_UNSIGNED_BYTE}; return true;
    case GL_PALETTE4_RGBA8_OES: *l = (palette_layout){4, 4, GL_RGBA, GL_UNSIGNED_BYTE}; return true;
    case GL_PALETTE4_R5_G6_B5_OES: *l = (palette_layout){4, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5}; return true;
    case GL_PALETTE4_RGBA4_OES: *l = (palette_layout){4, 2, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4}; return true;
    case GL_PALETTE4_RGB5_A1_OES: *l = (palette_layout){4, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1}; return true;
    case GL_PALETTE8_RGB8_OES: *l = (palette_layout){8, 3, GL_RGB, GL_UNSIGNED_BYTE}; return true;
    case GL_PALETTE8_RGBA8_OES: *l = (palette_layout){8, 4, GL_RGBA, GL_UNSIGNED_BYTE}; return true;
    case GL_PALETTE8_R5_G6_B5_OES: *l = (palette_layout){8, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5}; return true;
    case GL_PALETTE8_RGBA4_OES: *l = (palette_layout){8, 2, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4}; return true;
    case GL_PALETTE8_RGB5_A1_OES: *l = (palette_layout){8, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1}; return true;
    default: return false;
    }
}

bool sgl_gles1_is_paletted(GLenum format)
{
    palette_layout l;
    return layout_of(format, &l);
}

static GLsizei level_size(GLsizei size, int level) { return size >> level > 0 ? size >> level : 1; }

/* Bytes of a level's indices: packed with no padding between rows (the
 * extension's size formula), each level starting on a byte. */
static size_t index_bytes(const palette_layout *l, GLsizei w, GLsizei h)
{
    return ((size_t)w * (size_t)h * (size_t)l->index_bits + 7) / 8;
}

void sgl_gles1_compressed_paletted(sgl_context *ctx, GLenum target, GLint level, GLenum internalformat,
                                   GLsizei width, GLsizei height, GLint border, GLsizei image_size, const void *data)
{
    palette_layout l = {0, 0, 0, 0};
    if (!layout_of(internalformat, &l)) return; /* the caller asked sgl_gles1_is_paletted */
    /* "level must be zero or negative" and the border zero (INVALID_VALUE);
     * sizes are checked by glTexImage2D for each level. */
    if (level > 0 || border != 0 || width < 0 || height < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "a paletted image has level <= 0 and no border");
        return;
    }
    /* -level more levels than the 1x1 one are not there to be given. */
    int max_levels = 1;
    while (max_levels < 31 && (width >> max_levels > 0 || height >> max_levels > 0)) max_levels++;
    if (1 - (long)level > max_levels) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "-level is more mipmap levels than the image has");
        return;
    }
    const int levels = 1 - level;
    const size_t palette = (size_t)(1 << l.index_bits) * (size_t)l.entry_bytes;
    size_t need = palette;
    for (int i = 0; i < levels; i++) need += index_bytes(&l, level_size(width, i), level_size(height, i));
    if (image_size < 0 || (size_t)image_size != need) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "imageSize is not the size of the palette and the indices");
        return;
    }
    if (!data) {
        /* No data: the images' contents are undefined, as for glTexImage2D. */
        for (int i = 0; i < levels; i++)
            glTexImage2D(target, i, (GLint)l.format, level_size(width, i), level_size(height, i), 0, l.format,
                         l.type, NULL);
        return;
    }
    uint8_t *texels = malloc((size_t)SGL_MAX((GLsizei)1, width) * (size_t)SGL_MAX((GLsizei)1, height) *
                             (size_t)l.entry_bytes);
    if (!texels) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to decode the paletted image");
        return;
    }
    /* The decoded rows are tightly packed: upload them with an unpack
     * alignment of 1, and leave the application's pixel-store state as it
     * was (ES 1.1 has no other unpack state, and no unpack buffers). */
    const GLint saved_alignment = ctx->unpack.alignment;
    ctx->unpack.alignment = 1;
    const uint8_t *pal = data, *idx = pal + palette;
    for (int i = 0; i < levels; i++) {
        const GLsizei w = level_size(width, i), h = level_size(height, i);
        const size_t n = (size_t)w * (size_t)h;
        for (size_t t = 0; t < n; t++) {
            /* 4-bit indices: the first texel of a byte in its high nibble. */
            unsigned k = l.index_bits == 8 ? idx[t] : (idx[t / 2] >> (t % 2 ? 0 : 4)) & 15u;
            memcpy(texels + t * (size_t)l.entry_bytes, pal + (size_t)k * (size_t)l.entry_bytes,
                   (size_t)l.entry_bytes);
        }
        glTexImage2D(target, i, (GLint)l.format, w, h, 0, l.format, l.type, texels);
        idx += index_bytes(&l, w, h);
    }
    ctx->unpack.alignment = saved_alignment;
    free(texels);
}
