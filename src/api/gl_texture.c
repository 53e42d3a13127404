/* Texture objects and images (GL 2.1 spec 3.8.1-3.8.3, 3.8.12):
 * glGenTextures ... glPrioritizeTextures, glTexImage{1,2,3}D,
 * glTexSubImage{1,2,3}D, glCopyTex{Sub}Image*, glGetTexImage. Pixel data is
 * converted by api/pixel_format.c; the objects live in texture/. */
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <stdlib.h>
#include "raster/bins.h"
#include <string.h>

#include "api/pixel_buffer.h"
#include "api/pixel_format.h"
#include "api/framebuffer_object.h"
#include "api/dlist_wrap.h"
#include "api/gles1.h"
#include "state/context.h"
#include "texture/texture.h"

static sgl_tex_object *bound_object(sgl_context *ctx, int t)
{
    return ctx->tex->unit[ctx->active_texture].bound[t];
}

/* ---- objects (3.8.12) ---- */

SGL_API(glGenTextures)(GLsizei n, GLuint *textures)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        /* The name is marked used; the object gets its target (and
         * becomes a texture for glIsTexture) when first bound. */
        sgl_tex_object *o = sgl_tex_gen(ctx->shared);
        if (!o) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a texture object");
            return;
        }
        textures[i] = o->name;
    }
}

SGL_API(glDeleteTextures)(GLsizei n, const GLuint *textures)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    sgl_texture_state *ts = ctx->tex;
    for (GLsizei i = 0; i < n; i++) {
        GLuint name = textures[i];
        if (name == 0) continue; /* silently ignored (3.8.12) */
        sgl_tex_object *o = sgl_tex_remove(ctx->shared, name);
        if (!o) continue;
        /* A texture bound in this context reverts to the default binding
         * of its target; other contexts of the share group keep theirs
         * (3.8.12: only the current context's bindings revert). */
        for (int u = 0; u < SGL_MAX_TEX_UNITS; u++)
            for (int t = 0; t < SGL_TEX_TARGETS; t++)
                if (ts->unit[u].bound[t] == o) {
                    ts->unit[u].bound[t] = ts->default_obj[t];
                    sgl_tex_ref(ts->default_obj[t]);
                    sgl_tex_unref(o);
                }
        /* fbo 4.4.2.3: and it is detached from the bound framebuffers. */
        sgl_fbo_texture_deleted(ctx, o);
        sgl_tex_unref(o);
    }
}

SGL_API(glBindTexture)(GLenum target, GLuint texture)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int t = sgl_tex_target_index(target);
    if (t < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target");
        return;
    }
    sgl_texture_state *ts = ctx->tex;
    sgl_tex_object *o;
    if (texture == 0) {
        o = ts->default_obj[t];
    } else {
        o = sgl_tex_lookup(ctx->shared, texture);
        if (o && o->target != 0 && o->target != target) {
            /* 3.8.12: binding an object to a target other than its own. */
            sgl_error_why(ctx, GL_INVALID_OPERATION, "the texture was first bound to another target");
            return;
        }
        if (!o) o = sgl_tex_create(ctx->shared, texture);
        if (!o) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a texture object");
            return;
        }
        if (o->target == 0) sgl_tex_set_target(o, target);
    }
    sgl_tex_unit *tu = &ts->unit[ctx->active_texture];
    sgl_tex_ref(o);
    sgl_tex_unref(tu->bound[t]);
    tu->bound[t] = o;
}

SGL_API(glIsTexture)(GLuint texture)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    if (texture == 0) return GL_FALSE;
    const sgl_tex_object *o = sgl_tex_lookup(ctx->shared, texture);
    return o && o->target != 0 ? GL_TRUE : GL_FALSE;
}

SGL_API(glAreTexturesResident)(GLsizei n, const GLuint *textures, GLboolean *residences)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    (void)residences;
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return GL_FALSE;
    }
    for (GLsizei i = 0; i < n; i++) {
        const sgl_tex_object *o = textures[i] ? sgl_tex_lookup(ctx->shared, textures[i]) : NULL;
        if (!o || o->target == 0) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "a name is not a texture");
            return GL_FALSE;
        }
    }
    /* Every texture is resident in system memory: TRUE, and residences is
     * left alone (3.8.12). */
    return GL_TRUE;
}

SGL_API(glPrioritizeTextures)(GLsizei n, const GLuint *textures, const GLclampf *priorities)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        if (textures[i] == 0) continue;
        sgl_tex_object *o = sgl_tex_lookup(ctx->shared, textures[i]);
        if (o) o->priority = sgl_clampf(priorities[i], 0.0f, 1.0f);
    }
}

/* ---- images ---- */

/* Where a TexImage-like command stores: the object, the face (cube maps,
 * else 0) and whether it is a proxy. */
typedef struct tex_dest {
    sgl_tex_object *o;
    int face;
    bool proxy;
    bool cube;                 /* a cube map face or GL_PROXY_TEXTURE_CUBE_MAP */
    bool rect;                 /* GL_[PROXY_]TEXTURE_RECTANGLE_ARB: level 0, no border */
} tex_dest;

/* Target of a TexImage command with dims dimensions; false (error raised)
 * for a bad target. The six cube map face targets are two-dimensional
 * targets (3.8.1, 3.8.6). */
static bool image_target(sgl_context *ctx, GLenum target, int dims, bool allow_proxy, tex_dest *d)
{
    static const GLenum tex[3] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D};
    static const GLenum prx[3] = {GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D};
    d->face = 0;
    d->proxy = false;
    d->cube = false;
    d->rect = false;
    if (dims == 2 && (target == GL_TEXTURE_RECTANGLE_ARB || (allow_proxy && target == GL_PROXY_TEXTURE_RECTANGLE_ARB))) {
        d->rect = true;
        d->proxy = target == GL_PROXY_TEXTURE_RECTANGLE_ARB;
        d->o = d->proxy ? ctx->tex->proxy[SGL_TEX_RECT] : bound_object(ctx, SGL_TEX_RECT);
        return true;
    }
    if (target == tex[dims - 1]) {
        d->o = bound_object(ctx, dims - 1);
        return true;
    }
    if (allow_proxy && target == prx[dims - 1]) {
        d->proxy = true;
        d->o = ctx->tex->proxy[dims - 1];
        return true;
    }
    if (dims == 2 && sgl_tex_cube_face(target) >= 0) {
        d->cube = true;
        d->face = sgl_tex_cube_face(target);
        d->o = bound_object(ctx, SGL_TEX_CUBE);
        return true;
    }
    if (dims == 2 && allow_proxy && target == GL_PROXY_TEXTURE_CUBE_MAP) {
        d->cube = true;
        d->proxy = true;
        d->o = ctx->tex->proxy[SGL_TEX_CUBE];
        return true;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target of this dimension");
    return false;
}

static int max_levels(int dims) { return dims == 3 ? SGL_MAX_3D_TEXTURE_LEVELS : SGL_MAX_TEXTURE_LEVELS; }
static int max_size(int dims, bool cube)
{
    return dims == 3 ? SGL_MAX_3D_TEXTURE_SIZE : cube ? SGL_MAX_CUBE_TEXTURE_SIZE : SGL_MAX_TEXTURE_SIZE;
}

/* Size check of one dimension (GL 2.0 spec 3.8.1): 0 <= size - 2b. Any
 * size is allowed, not only 2^n + 2b (ARB_texture_non_power_of_two, in
 * the core from GL 2.0; every target, level and wrap mode takes it). Too
 * large for the implementation is reported separately, since a proxy
 * turns it into zero state instead of an error. */
static bool size_valid(int size, int border)
{
    int s = size - 2 * border;
    return size >= 0 && s >= 0;
}

/* Common validation of glTexImage* and glCopyTexImage*. */
static bool check_image(sgl_context *ctx, const tex_dest *dst, int dims, GLint level, GLint internalformat,
                        GLsizei width, GLsizei height, GLsizei depth, GLint border)
{
    if (level < 0 || level >= max_levels(dims)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "level is negative or above log2 of the largest size");
        return false;
    }
    if (dst->rect && level != 0) {
        /* ARB_texture_rectangle: rectangle textures have level 0 only. */
        sgl_error_why(ctx, GL_INVALID_VALUE, "a rectangle texture has level 0 only");
        return false;
    }
    GLenum base = sgl_tex_base_format(internalformat);
    if (base == 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "internalformat is not a texture format");
        return false;
    }
    if ((border != 0 && border != 1) || (dst->rect && border != 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "border is not 0 or 1 (0 for a rectangle texture)");
        return false;
    }
    if (!size_valid(width, border) || (dims >= 2 && !size_valid(height, border)) ||
        (dims >= 3 && !size_valid(depth, border))) {
        sgl_error_why(ctx, GL_INVALID_VALUE,
                      "a size is negative or less than 2*border");
        return false;
    }
    if (dst->cube && width != height) {
        /* 3.8.6: the images of a cube map face are square. */
        sgl_error_why(ctx, GL_INVALID_VALUE, "a cube map face is not square");
        return false;
    }
    if (base == GL_DEPTH_COMPONENT && (dims == 3 || dst->cube)) {
        /* 3.8.1: DEPTH_COMPONENT only with the 1D and 2D (proxy) targets. */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "depth textures are 1D or 2D only");
        return false;
    }
    if (sgl_tex_is_s3tc((GLenum)internalformat)) {
        /* EXT_texture_compression_s3tc: two-dimensional images (2D and cube
         * map faces) without a border only. */
        if (dst->rect) {
            /* ARB_texture_rectangle: no compressed rectangle textures. */
            sgl_error_why(ctx, GL_INVALID_ENUM, "rectangle textures are not compressed");
            return false;
        }
        if (dims != 2) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "S3TC formats are for two-dimensional images only");
            return false;
        }
        if (border != 0) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "an S3TC image has no border");
            return false;
        }
    }
    return true;
}

/* The internal format an image is stored in (3.8.1: a generic compressed
 * format is mapped to a specific compressed format if the GL can, else to
 * an uncompressed one, which GL_TEXTURE_INTERNAL_FORMAT then reports). As
 * llvmpipe: GL_COMPRESSED_RGB becomes DXT1 and GL_COMPRESSED_RGBA DXT5 for
 * borderless two-dimensional images; the other generic formats, and those
 * two elsewhere, become their base format. */
static GLenum stored_format(int dims, GLint border, GLenum internalformat)
{
    if (dims == 2 && border == 0) {
        if (internalformat == GL_COMPRESSED_RGB) return GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
        if (internalformat == GL_COMPRESSED_RGBA) return GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
        /* The sRGB ones alike (EXT_texture_sRGB with S3TC). */
        if (internalformat == GL_COMPRESSED_SRGB) return GL_COMPRESSED_SRGB_S3TC_DXT1_EXT;
        if (internalformat == GL_COMPRESSED_SRGB_ALPHA) return GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT;
    }
    /* The sRGB ones too: the query then reports the linear base format,
     * as llvmpipe does (piglit arb_texture_compression-internal-format-
     * query), while the image stays sRGB (keep_srgb). */
    switch (internalformat) {
    case GL_COMPRESSED_ALPHA: case GL_COMPRESSED_LUMINANCE: case GL_COMPRESSED_LUMINANCE_ALPHA:
    case GL_COMPRESSED_INTENSITY: case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA:
    case GL_COMPRESSED_SRGB: case GL_COMPRESSED_SRGB_ALPHA: case GL_COMPRESSED_SLUMINANCE:
    case GL_COMPRESSED_SLUMINANCE_ALPHA:
        return sgl_tex_base_format((GLint)internalformat);
    default: return internalformat;
    }
}

/* An image given a generic sRGB format is sRGB whatever stored_format
 * reports (3.8.15 applies to the format asked for). */
static void keep_srgb(sgl_tex_image *img, GLenum internalformat)
{
    if (sgl_tex_is_srgb(internalformat)) img->srgb = true;
}

/* EXT_texture_compression_s3tc: a sub-image of an S3TC image starts on a
 * block and covers whole blocks, except where it reaches the image's edge. */
static bool s3tc_region_ok(sgl_context *ctx, const sgl_tex_image *img, int x, int y, int w, int h)
{
    if (!img->blocks) return true;
    if ((x & 3) || (y & 3) || ((w & 3) && x + w != img->width) || ((h & 3) && y + h != img->height)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the region of an S3TC image is not made of whole 4x4 blocks");
        return false;
    }
    return true;
}

static bool too_large(int dims, bool cube, int level, int w, int h, int d)
{
    int m = max_size(dims, cube) >> level;
    return w > m || h > m || d > m;
}

enum { DATA_COLOR, DATA_DEPTH, DATA_STENCIL };

/* The client format of a TexImage/TexSubImage/GetTexImage: colour formats,
 * and DEPTH_COMPONENT (ARB_depth_texture), which goes with a depth texture
 * only (3.8.1: either mismatch is INVALID_OPERATION). Depth data may also
 * come as GL_DEPTH_STENCIL / GL_UNSIGNED_INT_24_8 (the texture part of
 * EXT_packed_depth_stencil, not advertised: its depth is used). Returns the
 * error of the format/type pair (GL_INVALID_ENUM first); *kind says what
 * the data is (STENCIL_INDEX: only to tell a depth texture's mismatch). */
static GLenum client_layout(GLenum format, GLenum type, sgl_pixel_layout *l, int *kind)
{
    *kind = format == GL_DEPTH_COMPONENT || format == GL_DEPTH_STENCIL ? DATA_DEPTH
            : format == GL_STENCIL_INDEX                              ? DATA_STENCIL
                                                                      : DATA_COLOR;
    if (format == GL_DEPTH_STENCIL) {
        bool packed;
        if (type != GL_UNSIGNED_INT_24_8)
            return type == GL_BITMAP || sgl_pixel_type_size(type, GL_RGBA, &packed) == 0 ? GL_INVALID_ENUM
                                                                                       : GL_INVALID_OPERATION;
        sgl_pixel_depth_stencil_layout(l);
        return GL_NO_ERROR;
    }
    if (*kind != DATA_COLOR) {
        if (type == GL_BITMAP) return GL_INVALID_ENUM;
        return sgl_pixel_layout_init(format, type, l);
    }
    return sgl_pixel_color_layout(format, type, l);
}

/* A row of w depth values from client memory (table 3.6 normalisation;
 * GL_UNSIGNED_INT_24_8 keeps its depth in the upper 24 bits). */
static void unpack_depth_row(const sgl_pixel_layout *l, bool swap, const uint8_t *src, int w, float *z)
{
    if (l->format != GL_DEPTH_STENCIL) {
        sgl_pixel_unpack_values(l, swap, false, 0, src, w, z, NULL);
        return;
    }
    for (int i = 0; i < w; i++) {
        uint8_t b[4];
        memcpy(b, src + 4 * (size_t)i, 4);
        if (swap) sgl_pixel_swap_bytes(b, 4);
        uint32_t v;
        memcpy(&v, b, 4);
        z[i] = (float)((double)(v >> 8) / 16777215.0);
    }
}

/* The stencil indices of a row of GL_UNSIGNED_INT_24_8 (the low 8 bits). */
static void unpack_stencil_row(bool swap, const uint8_t *src, int w, uint8_t *out)
{
    for (int i = 0; i < w; i++) {
        uint8_t b[4];
        memcpy(b, src + 4 * (size_t)i, 4);
        if (swap) sgl_pixel_swap_bytes(b, 4);
        uint32_t v;
        memcpy(&v, b, 4);
        out[i] = (uint8_t)(v & 0xffu);
    }
}

/* Unpack a w x h x d block of client pixels into img at (x0, y0, z0). */
static void unpack_into(sgl_context *ctx, const sgl_pixel_layout *l, const void *pixels, sgl_tex_image *img, int x0,
                        int y0, int z0, int w, int h, int d)
{
    if (!pixels || w <= 0 || h <= 0 || d <= 0) return;
    sgl_fbo_texture_sync(img); /* a framebuffer object's drawing into img lands first */
    const sgl_pixel_store *ps = &ctx->unpack;
    sgl_pixel_addr a = sgl_pixel_address(ps, l, w, h);
    const bool depth = img->base_format == GL_DEPTH_COMPONENT;
    float (*row)[4] = malloc(sizeof(float[4]) * (size_t)w);
    if (!row) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to unpack the image");
        return;
    }
    const uint8_t *base = (const uint8_t *)pixels + a.skip_bytes;
    for (int k = 0; k < d; k++)
        for (int j = 0; j < h; j++) {
            const uint8_t *src = base + (size_t)k * a.image_bytes + (size_t)j * a.row_bytes;
            uint8_t *dst = sgl_tex_texel(img, x0, y0 + j, z0 + k);
            if (depth) {
                /* Depth values, normalised as table 3.6 says (row as scratch). */
                float *z = &row[0][0];
                unpack_depth_row(l, ps->swap_bytes, src, w, z);
                for (int i = 0; i < w; i++) sgl_tex_store_depth(img, dst + 4 * i, z[i]);
                if (img->stencil && l->format == GL_DEPTH_STENCIL) unpack_stencil_row(ps->swap_bytes, src, w,
                                                                     sgl_tex_stencil_texel(img, x0, y0 + j, z0 + k));
                continue;
            }
            sgl_pixel_unpack_rgba(l, ps->swap_bytes, src, w, row);
            for (int i = 0; i < w; i++) sgl_tex_store_texel(img, dst + 4 * i, row[i]);
        }
    free(row);
    sgl_fbo_texture_storage_changed(img); /* views of img see the new texels */
}

static void image_changed(sgl_tex_object *o, int face, int level)
{
    o->dirty = true;
    /* GL_GENERATE_MIPMAP (3.8.8): a change of the base level rebuilds the
     * levels above it (of that face, for a cube map). */
    if (o->generate_mipmap && level == o->base_level && o->target != GL_TEXTURE_RECTANGLE_ARB)
        sgl_tex_generate_mipmap(o, face);
}

static void tex_image(int dims, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                      GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, true, &dst)) return;
    if (sgl_is_gles1(ctx) && !sgl_gles1_tex_image_ok(ctx, internalformat, format, type)) return;
    sgl_tex_object *o = dst.o;
    bool proxy = dst.proxy;
    sgl_pixel_layout l;
    int kind;
    GLenum err = client_layout(format, type, &l, &kind);
    const bool depth_internal = sgl_tex_base_format(internalformat) == GL_DEPTH_COMPONENT;
    if (err == GL_INVALID_ENUM || (kind == DATA_STENCIL && !depth_internal)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format or type is not accepted");
        return;
    }
    if (!check_image(ctx, &dst, dims, level, internalformat, width, height, depth, border)) return;
    if (err != GL_NO_ERROR) {
        sgl_error_why(ctx, err, "type does not go with format");
        return;
    }
    if ((kind == DATA_DEPTH) != depth_internal || kind == DATA_STENCIL) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH_COMPONENT data and a depth internal format go together");
        return;
    }
    /* A bound unpack buffer holds the image (3.8.1: then even a null
     * pointer is an offset); checked before anything changes. */
    if (!proxy && !sgl_pbo_unpack_image(ctx, pixels, &l, width, dims >= 2 ? height : 1, dims >= 3 ? depth : 1,
                                        &pixels))
        return;
    int w = width - 2 * border, h = dims >= 2 ? height - 2 * border : 1, d = dims >= 3 ? depth - 2 * border : 1;
    sgl_tex_image *img = &o->image[dst.face][level];
    if (too_large(dims, dst.cube, level, w, h, d)) {
        if (proxy) {
            sgl_tex_image_free(img); /* 3.8.11: the proxy's state becomes zero */
            return;
        }
        sgl_error_why(ctx, GL_INVALID_VALUE, "the image is larger than the largest texture");
        return;
    }
    if (!sgl_tex_image_alloc(img, dims, w, h, d, border, stored_format(dims, border, (GLenum)internalformat), proxy)) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the texture image");
        return;
    }
    keep_srgb(img, (GLenum)internalformat);
    if (proxy) return;
    if (img->data) unpack_into(ctx, &l, pixels, img, -img->bx, -img->by, -img->bz, width, dims >= 2 ? height : 1,
                               dims >= 3 ? depth : 1);
    if (img->blocks) sgl_tex_s3tc_encode(img, 0, 0, img->width, img->height);
    image_changed(o, dst.face, level);
}

SGL_API(glTexImage1D)(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                                        GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_image(1, target, level, internalformat, width, 1, 1, border, format, type, pixels);
}

SGL_API(glTexImage2D)(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                        GLsizei height, GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_image(2, target, level, internalformat, width, height, 1, border, format, type, pixels);
}

SGL_API(glTexImage3D)(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                        GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type,
                                        const GLvoid *pixels)
{
    tex_image(3, target, level, internalformat, width, height, depth, border, format, type, pixels);
}

/* Sub-image region checks (3.8.2): the region must lie within the level's
 * image, border included. */
static sgl_tex_image *check_sub(sgl_context *ctx, const tex_dest *dst, int dims, GLint level, GLint x, GLint y,
                                GLint z, GLsizei w, GLsizei h, GLsizei d)
{
    if (level < 0 || level >= max_levels(dims) || (dst->rect && level != 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "level is negative or above log2 of the largest size");
        return NULL;
    }
    sgl_tex_image *img = &dst->o->image[dst->face][level];
    if (!img->data) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the level has no image to update");
        return NULL;
    }
    if (w < 0 || h < 0 || d < 0 || x < -img->bx || x + w > img->width + img->bx || y < -img->by ||
        y + h > img->height + img->by || z < -img->bz || z + d > img->depth + img->bz) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "the region is not inside the image");
        return NULL;
    }
    return img;
}

static void tex_sub_image(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                          GLsizei d, GLenum format, GLenum type, const GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, false, &dst)) return;
    sgl_pixel_layout l;
    int kind;
    GLenum err = client_layout(format, type, &l, &kind);
    if (err == GL_INVALID_ENUM) {
        sgl_error_why(ctx, err, "format or type is not accepted");
        return;
    }
    sgl_tex_image *img = check_sub(ctx, &dst, dims, level, x, y, z, w, h, d);
    if (!img) return;
    const bool depth_internal = img->base_format == GL_DEPTH_COMPONENT;
    if (kind == DATA_STENCIL && !depth_internal) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format is not accepted");
        return;
    }
    if (err != GL_NO_ERROR) {
        sgl_error_why(ctx, err, "type does not go with format");
        return;
    }
    if ((kind == DATA_DEPTH) != depth_internal || kind == DATA_STENCIL) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH_COMPONENT data and a depth texture go together");
        return;
    }
    if (!s3tc_region_ok(ctx, img, x, y, w, h)) return;
    if (!sgl_pbo_unpack_image(ctx, pixels, &l, w, h, d, &pixels)) return;
    unpack_into(ctx, &l, pixels, img, x, y, z, w, h, d);
    if (img->blocks) sgl_tex_s3tc_encode(img, x, y, w, h);
    image_changed(dst.o, dst.face, level);
}

SGL_API(glTexSubImage1D)(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                           GLenum type, const GLvoid *pixels)
{
    tex_sub_image(1, target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}

SGL_API(glTexSubImage2D)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                           GLsizei height, GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_sub_image(2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}

SGL_API(glTexSubImage3D)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                           GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                           const GLvoid *pixels)
{
    tex_sub_image(3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}

/* Whether the read framebuffer has what a copy into img needs: a depth
 * buffer for a depth texture (3.8.2: else INVALID_OPERATION). */
static bool copy_source_ok(sgl_context *ctx, GLenum base)
{
    const sgl_framebuffer *fb = ctx->read_fb;
    if (base == GL_DEPTH_COMPONENT && (!fb || !fb->depth)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "a depth texture is copied from a depth buffer, and there is none");
        return false;
    }
    return true;
}

/* Copy w x h pixels of the read buffer at (x, y) into img at (x0, y0, z0)
 * (3.8.2, "Alternate texture image specification commands"): colours, or
 * the depth buffer's values for a depth texture. Pixels outside the
 * framebuffer are undefined; they read as zero here. */
static void copy_pixels_into(sgl_tex_image *img, const sgl_framebuffer *fb, int x0, int y0, int z0, int x, int y,
                             int w, int h);
static void copy_into(sgl_context *ctx, sgl_tex_image *img, int x0, int y0, int z0, int x, int y, int w, int h)
{
    const sgl_framebuffer *fb = ctx->read_fb;
    if (!fb) return;
    sgl_fbo_texture_sync(img);
    copy_pixels_into(img, fb, x0, y0, z0, x, y, w, h);
    sgl_fbo_texture_storage_changed(img);
}

static void copy_pixels_into(sgl_tex_image *img, const sgl_framebuffer *fb, int x0, int y0, int z0, int x, int y,
                             int w, int h)
{
    if (img->base_format == GL_DEPTH_COMPONENT) {
        if (!fb->depth) return;
        double zmax = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                int sx = x + i, sy = y + j;
                float z = 0.0f;
                bool in = sx >= 0 && sy >= 0 && sx < fb->width && sy < fb->height;
                if (in) z = (float)(fb->depth[(size_t)sy * (size_t)fb->width + (size_t)sx] / zmax);
                sgl_tex_store_depth(img, sgl_tex_texel(img, x0 + i, y0 + j, z0), z);
                /* A depth-stencil texture takes the stencil buffer too (GL 3.0 3.8.2). */
                if (img->stencil)
                    *sgl_tex_stencil_texel(img, x0 + i, y0 + j, z0) =
                        in && fb->stencil ? fb->stencil[(size_t)sy * (size_t)fb->width + (size_t)sx] : 0;
            }
        return;
    }
    if (fb->read_index < 0) return;
    const sgl_colorbuf *cb = &fb->color[fb->read_index];
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            float c[4] = {0, 0, 0, 0};
            int sx = x + i, sy = y + j;
            if (sx >= 0 && sy >= 0 && sx < fb->width && sy < fb->height) sgl_colorbuf_read(cb, sx, sy, c);
            sgl_tex_store_texel(img, sgl_tex_texel(img, x0 + i, y0 + j, z0), c);
        }
}

static void copy_tex_image(int dims, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                           GLsizei width, GLsizei height, GLint border)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, false, &dst)) return;
    if (sgl_is_gles1(ctx) && !sgl_gles1_tex_image_ok(ctx, (GLint)internalformat, 0, 0)) return;
    if (!sgl_fbo_check_read_pixels(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_tex_object *o = dst.o;
    if (internalformat >= 1 && internalformat <= 4) {
        /* 3.8.2: CopyTexImage's internalformat "may not be specified as 1,
         * 2, 3, or 4"; an enum that is not accepted, as Mesa treats it. */
        sgl_error_why(ctx, GL_INVALID_ENUM, "internalformat 1, 2, 3, 4 are not accepted by glCopyTexImage");
        return;
    }
    if (!check_image(ctx, &dst, dims, level, (GLint)internalformat, width, height, 1, border)) return;
    if (!copy_source_ok(ctx, sgl_tex_base_format((GLint)internalformat))) return;
    int w = width - 2 * border, h = dims >= 2 ? height - 2 * border : 1;
    if (too_large(dims, dst.cube, level, w, h, 1)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "the image is larger than the largest texture");
        return;
    }
    sgl_tex_image *img = &o->image[dst.face][level];
    if (!sgl_tex_image_alloc(img, dims, w, h, 1, border, stored_format(dims, border, internalformat), false)) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the texture image");
        return;
    }
    keep_srgb(img, internalformat);
    if (img->data) copy_into(ctx, img, -img->bx, -img->by, 0, x, y, width, dims >= 2 ? height : 1);
    if (img->blocks) sgl_tex_s3tc_encode(img, 0, 0, img->width, img->height);
    image_changed(o, dst.face, level);
}

SGL_API(glCopyTexImage1D)(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                            GLsizei width, GLint border)
{
    copy_tex_image(1, target, level, internalformat, x, y, width, 1, border);
}

SGL_API(glCopyTexImage2D)(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                            GLsizei width, GLsizei height, GLint border)
{
    copy_tex_image(2, target, level, internalformat, x, y, width, height, border);
}

static void copy_tex_sub_image(int dims, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x, GLint y,
                               GLsizei w, GLsizei h)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, false, &dst)) return;
    if (!sgl_fbo_check_read_pixels(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_tex_image *img = check_sub(ctx, &dst, dims, level, xo, yo, zo, w, h, 1);
    if (!img) return;
    if (!copy_source_ok(ctx, img->base_format)) return;
    if (!s3tc_region_ok(ctx, img, xo, yo, w, h)) return;
    copy_into(ctx, img, xo, yo, zo, x, y, w, h);
    if (img->blocks) sgl_tex_s3tc_encode(img, xo, yo, w, h);
    image_changed(dst.o, dst.face, level);
}

SGL_API(glCopyTexSubImage1D)(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                               GLsizei width)
{
    copy_tex_sub_image(1, target, level, xoffset, 0, 0, x, y, width, 1);
}

SGL_API(glCopyTexSubImage2D)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                                               GLint y, GLsizei width, GLsizei height)
{
    copy_tex_sub_image(2, target, level, xoffset, yoffset, 0, x, y, width, height);
}

SGL_API(glCopyTexSubImage3D)(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                               GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height)
{
    copy_tex_sub_image(3, target, level, xoffset, yoffset, zoffset, x, y, width, height);
}

SGL_API(glGetTexImage)(GLenum target, GLint level, GLenum format, GLenum type, GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    /* 6.1.4: the 1D, 2D, 3D targets and the six cube map faces (not
     * GL_TEXTURE_CUBE_MAP itself). */
    int t = sgl_tex_target_index(target), face = 0;
    if (sgl_tex_cube_face(target) >= 0) {
        t = SGL_TEX_CUBE;
        face = sgl_tex_cube_face(target);
    } else if (t == SGL_TEX_CUBE) {
        t = -1;
    }
    if (t < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target");
        return;
    }
    sgl_pixel_layout l;
    int kind;
    GLenum err = client_layout(format, type, &l, &kind);
    const bool depth_data = kind == DATA_DEPTH;
    if (err == GL_INVALID_ENUM || kind == DATA_STENCIL) {
        err = GL_INVALID_ENUM;
        sgl_error_why(ctx, err, "format or type is not accepted");
        return;
    }
    int dims = t == SGL_TEX_CUBE || t == SGL_TEX_RECT ? 2 : t + 1;
    if (level < 0 || level >= max_levels(dims) || (t == SGL_TEX_RECT && level != 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "level is negative or above log2 of the largest size");
        return;
    }
    if (err != GL_NO_ERROR) {
        sgl_error_why(ctx, err, "type does not go with format");
        return;
    }
    const sgl_tex_image *img = &bound_object(ctx, t)->image[face][level];
    if (img->width > 0 && depth_data != (img->base_format == GL_DEPTH_COMPONENT)) {
        /* 6.1.4: DEPTH_COMPONENT for depth textures only, and they only as
         * DEPTH_COMPONENT. */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH_COMPONENT is the format of depth textures only");
        return;
    }
    if (img->width > 0 && format == GL_DEPTH_STENCIL && !img->stencil) {
        /* GL 3.0 6.1.4: DEPTH_STENCIL data from depth-stencil images only. */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH_STENCIL is the format of depth-stencil textures only");
        return;
    }
    /* The whole image, border included (6.1.4). */
    int w = img->width + 2 * img->bx, h = img->height + 2 * img->by, d = img->depth + 2 * img->bz;
    /* 6.1.4: into the pack buffer when one is bound (4.3.5's checks). */
    if (img->data && !sgl_pbo_pack_image(ctx, pixels, &l, w, h, d, &pixels)) return;
    if (!img->data || !pixels) return;
    sgl_fbo_texture_sync(img); /* what a bound framebuffer object drew into it */
    const sgl_pixel_store *ps = &ctx->pack;
    sgl_pixel_addr a = sgl_pixel_address(ps, &l, w, h);
    float (*row)[4] = malloc(sizeof(float[4]) * (size_t)w);
    if (!row) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to pack the image");
        return;
    }
    uint8_t *base = (uint8_t *)pixels + a.skip_bytes;
    for (int k = 0; k < d; k++)
        for (int j = 0; j < h; j++) {
            const uint8_t *src = sgl_tex_texel(img, -img->bx, j - img->by, k - img->bz);
            uint8_t *out = base + (size_t)k * a.image_bytes + (size_t)j * a.row_bytes;
            if (depth_data) {
                for (int i = 0; i < w; i++) {
                    uint8_t *p = out + (size_t)i * l.group_bytes;
                    float z = sgl_tex_depth_texel(src + 4 * i);
                    if (format == GL_DEPTH_STENCIL) {
                        /* Depth in the upper 24 bits, stencil in the low 8. */
                        uint32_t v = (uint32_t)((double)z * 16777215.0 + 0.5) << 8;
                        v |= *sgl_tex_stencil_texel(img, i - img->bx, j - img->by, k - img->bz);
                        memcpy(p, &v, 4);
                    } else {
                        sgl_pixel_store_value(p, type, z, false, 0);
                    }
                    if (ps->swap_bytes) sgl_pixel_swap_bytes(p, l.elem_size);
                }
                continue;
            }
            for (int i = 0; i < w; i++) sgl_tex_fetch_rgba(img, src + 4 * i, row[i]);
            sgl_pixel_pack_rgba(&l, ps->swap_bytes, false, (const float (*)[4])row, w, out);
        }
    free(row);
}

/* ---- compressed images (GL 1.3 ARB_texture_compression, 3.8.3;
 *      EXT_texture_compression_s3tc) ---- */

/* The specific compressed formats softgl knows: the four S3TC ones, for
 * two-dimensional images. The generic COMPRESSED_* formats are stored
 * uncompressed and so are not accepted here (3.8.3: INVALID_ENUM). */
static void compressed_tex_image(int dims, GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                 GLsizei height, GLsizei depth, GLint border, GLsizei image_size, const GLvoid *data)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, true, &dst)) return;
    if (dims == 2 && sgl_is_gles1(ctx) && sgl_gles1_is_paletted(internalformat)) {
        sgl_gles1_compressed_paletted(ctx, target, level, internalformat, width, height, border, image_size, data);
        return;
    }
    if (dims != 2 || !sgl_tex_is_s3tc(internalformat)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "internalformat is not a specific compressed format of this target");
        return;
    }
    if (!check_image(ctx, &dst, dims, level, (GLint)internalformat, width, height, depth, border)) return;
    if (image_size < 0 || (size_t)image_size != sgl_s3tc_image_size(internalformat, width, height)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "imageSize is not the size of the blocks of the image");
        return;
    }
    /* 3.8.3: imageSize bytes at data, from the unpack buffer when one is bound. */
    if (!dst.proxy && !sgl_pbo_unpack(ctx, data, (size_t)image_size, 1, &data)) return;
    sgl_tex_object *o = dst.o;
    sgl_tex_image *img = &o->image[dst.face][level];
    if (too_large(dims, dst.cube, level, width, height, 1)) {
        if (dst.proxy) {
            sgl_tex_image_free(img); /* 3.8.11 */
            return;
        }
        sgl_error_why(ctx, GL_INVALID_VALUE, "the image is larger than the largest texture");
        return;
    }
    if (!sgl_tex_image_alloc(img, dims, width, height, 1, 0, internalformat, dst.proxy)) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the texture image");
        return;
    }
    if (dst.proxy) return;
    if (img->blocks && data) {
        memcpy(img->blocks, data, img->blocks_size);
        sgl_tex_s3tc_decode(img, 0, 0, img->width, img->height);
    }
    image_changed(o, dst.face, level);
}

SGL_API(glCompressedTexImage1D)(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border,
                                GLsizei imageSize, const void *data)
{
    compressed_tex_image(1, target, level, internalformat, width, 1, 1, border, imageSize, data);
}

SGL_API(glCompressedTexImage2D)(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height,
                                GLint border, GLsizei imageSize, const void *data)
{
    compressed_tex_image(2, target, level, internalformat, width, height, 1, border, imageSize, data);
}

SGL_API(glCompressedTexImage3D)(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height,
                                GLsizei depth, GLint border, GLsizei imageSize, const void *data)
{
    compressed_tex_image(3, target, level, internalformat, width, height, depth, border, imageSize, data);
}

static void compressed_tex_sub_image(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                     GLsizei h, GLsizei d, GLenum format, GLsizei image_size, const GLvoid *data)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    tex_dest dst;
    if (!image_target(ctx, target, dims, false, &dst)) return;
    if (sgl_is_gles1(ctx) && sgl_gles1_is_paletted(format)) {
        /* OES_compressed_paletted_texture: no sub-images of these. */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "paletted images cannot be modified");
        return;
    }
    if (!sgl_tex_is_s3tc(format)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format is not a specific compressed format");
        return;
    }
    sgl_tex_image *img = check_sub(ctx, &dst, dims, level, x, y, z, w, h, d);
    if (!img) return;
    if (!img->blocks || img->internal_format != format) {
        /* 3.8.3: the image must have been given in this compressed format. */
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the image is not stored in this compressed format");
        return;
    }
    if (image_size < 0 || (size_t)image_size != sgl_s3tc_image_size(format, w, h)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "imageSize is not the size of the blocks of the region");
        return;
    }
    if (!s3tc_region_ok(ctx, img, x, y, w, h)) return;
    if (!sgl_pbo_unpack(ctx, data, (size_t)image_size, 1, &data)) return;
    if (data && w > 0 && h > 0) {
        const int bb = sgl_s3tc_block_bytes(format);
        const size_t row_in = (size_t)((w + 3) / 4) * (size_t)bb, row_img = (size_t)((img->width + 3) / 4) * (size_t)bb;
        for (int by = 0; by < (h + 3) / 4; by++)
            memcpy(img->blocks + (size_t)(y / 4 + by) * row_img + (size_t)(x / 4) * (size_t)bb,
                   (const uint8_t *)data + (size_t)by * row_in, row_in);
        sgl_tex_s3tc_decode(img, x, y, w, h);
    }
    image_changed(dst.o, dst.face, level);
}

SGL_API(glCompressedTexSubImage1D)(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                   GLsizei imageSize, const void *data)
{
    compressed_tex_sub_image(1, target, level, xoffset, 0, 0, width, 1, 1, format, imageSize, data);
}

SGL_API(glCompressedTexSubImage2D)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                   GLsizei height, GLenum format, GLsizei imageSize, const void *data)
{
    compressed_tex_sub_image(2, target, level, xoffset, yoffset, 0, width, height, 1, format, imageSize, data);
}

SGL_API(glCompressedTexSubImage3D)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                   GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize,
                                   const void *data)
{
    compressed_tex_sub_image(3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize,
                             data);
}

SGL_API(glGetCompressedTexImage)(GLenum target, GLint level, void *img)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* 6.1.4: the targets of glGetTexImage. */
    int t = sgl_tex_target_index(target), face = 0;
    if (sgl_tex_cube_face(target) >= 0) {
        t = SGL_TEX_CUBE;
        face = sgl_tex_cube_face(target);
    } else if (t == SGL_TEX_CUBE) {
        t = -1;
    }
    if (t < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target");
        return;
    }
    int dims = t == SGL_TEX_CUBE || t == SGL_TEX_RECT ? 2 : t + 1;
    if (level < 0 || level >= max_levels(dims) || (t == SGL_TEX_RECT && level != 0)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "level is negative or above log2 of the largest size");
        return;
    }
    const sgl_tex_image *im = &bound_object(ctx, t)->image[face][level];
    if (!im->blocks) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the image is not stored compressed");
        return;
    }
    /* The blocks as stored; the pixel pack state does not apply (6.1.4),
     * the pack buffer does. */
    if (!sgl_pbo_pack(ctx, img, im->blocks_size, 1, &img)) return;
    if (img) memcpy(img, im->blocks, im->blocks_size);
}
