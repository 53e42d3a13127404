/* Texturing (GL 2.1 spec 3.8), the fragment stage's first step, and the
 * texture objects, images and coordinate generation behind it. */
#ifndef SGL_TEXTURE_H
#define SGL_TEXTURE_H

#include <string.h>

#include "fragment/fragment_batch.h"
#include "state/context.h"
#include "texture/texture_state.h"

/* EXT_packed_depth_stencil (GL 3.0) values, registry numbers, for the
 * depth-stencil data a depth texture accepts (api/gl_texture.c) until the
 * generated glext.h carries them. */
#ifndef GL_DEPTH_STENCIL
#define GL_DEPTH_STENCIL 0x84F9
#endif
#ifndef GL_UNSIGNED_INT_24_8
#define GL_UNSIGNED_INT_24_8 0x84FA
#endif
#ifndef GL_DEPTH24_STENCIL8
#define GL_DEPTH24_STENCIL8 0x88F0
#endif
/* EXT_texture_compression_s3tc's formats (registry values). */
#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#define GL_COMPRESSED_RGBA_S3TC_DXT1_EXT 0x83F1
#define GL_COMPRESSED_RGBA_S3TC_DXT3_EXT 0x83F2
#define GL_COMPRESSED_RGBA_S3TC_DXT5_EXT 0x83F3
#endif

/* EXT_texture_sRGB's S3TC formats (registry values), until the generated
 * glext.h carries them. */
#ifndef GL_COMPRESSED_SRGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_SRGB_S3TC_DXT1_EXT 0x8C4C
#define GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT 0x8C4D
#define GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT 0x8C4E
#define GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT 0x8C4F
#endif

/* Bit u is set when texture unit u is enabled with a complete texture, so
 * raster/ must interpolate its coordinates (spec 3.8.10: an incomplete or
 * disabled unit passes the colour through). */
SGL_HIDDEN unsigned sgl_texture_active_units(const sgl_context *ctx);
/* Replace each fragment's colour by the texture environment's result for
 * every active unit in turn (spec 3.8.13), using b->tex and b->tex_deriv. */
SGL_HIDDEN void sgl_texture_shade(sgl_context *ctx, sgl_frag_batch *b, unsigned units);

/* One lookup of object o as texturing does it (3.8.6-3.8.9, 3.8.14): at
 * (s, t, r) already divided by q (a direction for cube maps), with the
 * level of detail from d -- the derivatives ds/dx dt/dx dr/dx dq/dx ds/dy
 * dt/dy dr/dy dq/dy, as in sgl_frag_batch.tex_deriv -- plus bias, or
 * lambda = bias when d is NULL; depth textures compare and expand as their
 * parameters say. o must be complete. */
SGL_HIDDEN void sgl_texture_sample(const struct sgl_tex_object *o, const float str[3], const float *d, float bias,
                                   float out[4]);

/* Texturing that raster/'s tile kernels do (raster/bins.h): unit 0 alone,
 * a 2D texture whose minification and magnification filters are the same
 * NEAREST or LINEAR (no level of detail), not a depth texture, and the
 * GL_MODULATE or GL_REPLACE environment. */
typedef struct sgl_texture_lookup {
    const struct sgl_tex_object *object;
    GLenum env_mode;
    bool rgb, alpha;           /* the base format has colour / alpha (3.8.13 table 3.22) */
    /* `direct`: the base image has no border texels and both wraps are
     * CLAMP_TO_EDGE or a REPEAT of a power-of-two size, so a kernel may
     * sample it lane-parallel with the same arithmetic as texture.c's
     * sample_linear_2d_fast / wrap_nearest (texels R,G,B,A bytes). */
    bool direct, linear;
    const uint8_t *texels;     /* texel (0, 0) */
    int width, height, row_texels;
    GLenum wrap_s, wrap_t;
    const uint8_t *border;     /* the border colour texel */
} sgl_texture_lookup;
/* True, and *lookup filled, when the current texturing is such. */
SGL_HIDDEN bool sgl_texture_simple_unit0(const sgl_context *ctx, sgl_texture_lookup *lookup);
/* The texel colour sgl_texture_shade samples from such a texture at
 * (s, t) (already divided by q). */
SGL_HIDDEN void sgl_texture_sample_2d(const struct sgl_tex_object *o, float s, float t, float out[4]);

/* ---- state and objects (texture_obj.c) ---- */
SGL_HIDDEN sgl_texture_state *sgl_texture_state_create(void);
SGL_HIDDEN void sgl_texture_state_destroy(sgl_texture_state *ts);
/* SGL_TEX_1D/2D/3D/CUBE for GL_TEXTURE_1D/2D/3D/CUBE_MAP, else -1. */
SGL_HIDDEN int sgl_tex_target_index(GLenum target);
/* Give an object its target (first bind): dims and faces follow. */
SGL_HIDDEN void sgl_tex_set_target(sgl_tex_object *o, GLenum target);
/* The face index 0..5 of a cube map face target, else -1. */
static inline int sgl_tex_cube_face(GLenum target)
{
    return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
               ? (int)(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X)
               : -1;
}
/* Texture names are the share group's (state/shared.h); these take its lock. */
SGL_HIDDEN sgl_tex_object *sgl_tex_lookup(struct sgl_shared *s, GLuint name);
/* The object called name (> 0), made if the name is unused (glBindTexture
 * of a new name); NULL on out of memory. */
SGL_HIDDEN sgl_tex_object *sgl_tex_create(struct sgl_shared *s, GLuint name);
/* A new object under an unused name (glGenTextures); NULL on out of memory. */
SGL_HIDDEN sgl_tex_object *sgl_tex_gen(struct sgl_shared *s);
/* Takes the name away (glDeleteTextures): the object, marked deleted, with
 * the map's reference now the caller's; NULL if the name was unused. */
SGL_HIDDEN sgl_tex_object *sgl_tex_remove(struct sgl_shared *s, GLuint name);
SGL_HIDDEN void sgl_tex_object_init(sgl_tex_object *o, GLuint name, GLenum target);
SGL_HIDDEN void sgl_tex_ref(sgl_tex_object *o);
SGL_HIDDEN void sgl_tex_unref(sgl_tex_object *o);
/* The texture a unit uses for target index t (its binding). */
static inline sgl_tex_object *sgl_tex_bound(const sgl_context *ctx, int unit, int t)
{
    return ctx->tex->unit[unit].bound[t];
}
/* The highest-priority enabled target of unit u (cube > 3D > 2D > 1D, 3.8.15), or -1. */
SGL_HIDDEN int sgl_tex_unit_target(const sgl_context *ctx, int unit);
/* Completeness (3.8.10), cached in the object. */
SGL_HIDDEN bool sgl_tex_complete(sgl_tex_object *o);
/* "Cube complete" (3.8.10): six square base images alike. */
SGL_HIDDEN bool sgl_tex_cube_complete(const sgl_tex_object *o);
/* (Re)allocate level's storage; false on out of memory (image cleared). */
SGL_HIDDEN bool sgl_tex_image_alloc(sgl_tex_image *img, int dims, int w, int h, int d, int border,
                                    GLenum internal_format, bool proxy);
SGL_HIDDEN void sgl_tex_image_free(sgl_tex_image *img);
/* Texel (i, j, k) with -border <= i < width + border etc. */
static inline uint8_t *sgl_tex_texel(const sgl_tex_image *img, int i, int j, int k)
{
    return img->data + 4 * ((size_t)(k + img->bz) * (size_t)img->image_texels +
                            (size_t)(j + img->by) * (size_t)img->row_texels + (size_t)(i + img->bx));
}
/* The depth a DEPTH_COMPONENT texel holds. */
static inline float sgl_tex_depth_texel(const uint8_t *t)
{
    float z;
    memcpy(&z, t, sizeof z);
    return z;
}
/* Is f a depth-stencil internal format (EXT_packed_depth_stencil)? */
static inline bool sgl_tex_is_depth_stencil(GLenum f) { return f == GL_DEPTH_STENCIL || f == GL_DEPTH24_STENCIL8; }
/* The stencil index of texel (i, j, k) of a depth-stencil image. */
static inline uint8_t *sgl_tex_stencil_texel(const sgl_tex_image *img, int i, int j, int k)
{
    return img->stencil + ((size_t)(k + img->bz) * (size_t)img->image_texels +
                           (size_t)(j + img->by) * (size_t)img->row_texels + (size_t)(i + img->bx));
}
/* Store depth z (clamped, quantised to img's depth_bits) as texel t. */
SGL_HIDDEN void sgl_tex_store_depth(const sgl_tex_image *img, uint8_t *t, float z);
/* ---- S3TC (texture/s3tc.c, EXT_texture_compression_s3tc) ---- */
/* The S3TC format whose blocks an sRGB S3TC format has (EXT_texture_sRGB:
 * the same encoding, read as sRGB); any other format as it is. */
static inline GLenum sgl_s3tc_linear_format(GLenum f)
{
    switch (f) {
    case GL_COMPRESSED_SRGB_S3TC_DXT1_EXT: return GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT: return GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT: return GL_COMPRESSED_RGBA_S3TC_DXT3_EXT;
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT: return GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    default: return f;
    }
}
static inline bool sgl_tex_is_s3tc(GLenum f)
{
    f = sgl_s3tc_linear_format(f);
    return f == GL_COMPRESSED_RGB_S3TC_DXT1_EXT || f == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT ||
           f == GL_COMPRESSED_RGBA_S3TC_DXT3_EXT || f == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
}
/* Bytes of one 4x4 block (8 for DXT1, 16 for DXT3/5), of a w x h image. */
SGL_HIDDEN int sgl_s3tc_block_bytes(GLenum f);
SGL_HIDDEN size_t sgl_s3tc_image_size(GLenum f, int w, int h);
/* One block <-> 16 RGBA8 texels (row by row); valid marks the texels
 * inside the image (a partial block at an edge). */
SGL_HIDDEN void sgl_s3tc_decode_block(GLenum f, const uint8_t *blk, uint8_t out[16][4]);
SGL_HIDDEN void sgl_s3tc_encode_block(GLenum f, const uint8_t in[16][4], unsigned valid, uint8_t *blk);
/* Decode img's blocks covering the texel rectangle into its texels; encode
 * them from its texels (which then hold what the blocks decode to). */
SGL_HIDDEN void sgl_tex_s3tc_decode(sgl_tex_image *img, int x0, int y0, int w, int h);
SGL_HIDDEN void sgl_tex_s3tc_encode(sgl_tex_image *img, int x0, int y0, int w, int h);

/* GL_GENERATE_MIPMAP (3.8.8, "Automatic mipmap generation"): rebuild
 * levels base+1 .. q of one face (0 unless a cube map) from the base level
 * with a box filter. */
SGL_HIDDEN void sgl_tex_generate_mipmap(sgl_tex_object *o, int face);
/* Base internal format of an internal format (table 3.16/3.17), or 0. */
SGL_HIDDEN GLenum sgl_tex_base_format(GLint internal_format);
/* Whether an internal format is one of the sRGB ones (GL 2.1 table 3.17,
 * EXT_texture_sRGB): SRGB*, SLUMINANCE*, COMPRESSED_S*, the sRGB S3TC. */
SGL_HIDDEN bool sgl_tex_is_srgb(GLenum internal_format);
/* Store one RGBA float texel in img's format (quantised to its sized
 * component resolution, then 8 bits). */
SGL_HIDDEN void sgl_tex_store_texel(const sgl_tex_image *img, uint8_t *dst, const float rgba[4]);
/* Read a stored texel back as RGBA float for glGetTexImage (table 6.1's
 * base format -> RGBA: L -> (L,0,0,1), I -> (I,0,0,1) ...). */
SGL_HIDDEN void sgl_tex_fetch_rgba(const sgl_tex_image *img, const uint8_t *t, float rgba[4]);

/* ---- texture coordinate generation (texgen.c, spec 2.11.4) ---- */
/* Replace the coordinates of tc that unit generates. obj and eye are the
 * vertex's object and eye coordinates, eye_normal its eye-space normal
 * (as lighting uses it). */
SGL_HIDDEN void sgl_texgen_vertex(const sgl_context *ctx, int unit, const float obj[4], const float eye[4],
                                  const float eye_normal[3], float tc[4]);
/* Whether unit generates any coordinate. */
SGL_HIDDEN bool sgl_texgen_enabled(const sgl_context *ctx, int unit);
/* Whether unit's generation needs the eye normal (sphere/reflection/normal map). */
SGL_HIDDEN bool sgl_texgen_needs_normal(const sgl_context *ctx, int unit);
/* Whether any unit generates coordinates (then eye coordinates are needed). */
SGL_HIDDEN bool sgl_texgen_needs_eye(const sgl_context *ctx);
/* The enable flag behind GL_TEXTURE_GEN_S/T/R/Q of the active unit, else NULL. */
SGL_HIDDEN bool *sgl_texture_enable_flag(sgl_context *ctx, GLenum cap);

#endif
