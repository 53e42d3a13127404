/* Texture state (GL 2.1 spec 3.8, state tables 6.16-6.19): texture
 * objects with their images and parameters, and per texture unit the
 * bindings, the texture environment and coordinate generation (2.11.4).
 * Reached from sgl_context through ctx->tex (state/context.h).
 *
 * Texture objects are shared between the contexts of a share group (spec
 * 3.8.12): their names live in sgl_shared.textures (state/shared.h); the
 * default objects (name 0), the proxies and the per-unit state here are
 * per context. */
#ifndef SGL_TEXTURE_STATE_H
#define SGL_TEXTURE_STATE_H

#include "common.h"

#define SGL_MAX_TEXTURE_LEVELS 13          /* 4096 = 2^12: levels 0..12 */
#define SGL_MAX_TEXTURE_SIZE 4096
#define SGL_MAX_3D_TEXTURE_LEVELS 9        /* 256 = 2^8 */
#define SGL_MAX_3D_TEXTURE_SIZE 256
#define SGL_MAX_TEX_UNITS 4                /* = SGL_MAX_TEXTURE_UNITS */
#define SGL_MAX_CUBE_TEXTURE_SIZE SGL_MAX_TEXTURE_SIZE
#define SGL_TEX_FACES 6                    /* cube maps: +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + f) */

/* SGL_TEX_RECT: GL_TEXTURE_RECTANGLE_ARB (ARB_texture_rectangle), a 2D
 * image of level 0 only, addressed with unnormalized coordinates. */
enum { SGL_TEX_1D, SGL_TEX_2D, SGL_TEX_3D, SGL_TEX_CUBE, SGL_TEX_RECT, SGL_TEX_TARGETS };
#ifndef GL_TEXTURE_RECTANGLE_ARB
#define GL_TEXTURE_RECTANGLE_ARB 0x84F5
#define GL_TEXTURE_BINDING_RECTANGLE_ARB 0x84F6
#define GL_PROXY_TEXTURE_RECTANGLE_ARB 0x84F7
#define GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB 0x84F8
#endif

/* One mipmap level: texels stored as RGBA8 (the base format's components
 * expanded as in table 3.21: ALPHA -> (0,0,0,A), LUMINANCE -> (L,L,L,1),
 * INTENSITY -> (I,I,I,I), RGB -> (R,G,B,1)), border texels included:
 * (width + 2b) x (height + 2b) x (depth + 2b). A DEPTH_COMPONENT image
 * (ARB_depth_texture, GL 1.4) keeps each texel's depth as one float in the
 * same 4 bytes, quantised to depth_bits, since 8 bits would be too coarse
 * for shadow comparisons (3.8.14). */
typedef struct sgl_tex_image {
    int width, height, depth;  /* without the border; 0 = no image */
    int border;
    int bx, by, bz;            /* border texels per dimension (0 in the unused dimensions) */
    GLenum internal_format;    /* as the application gave it (GL_TEXTURE_INTERNAL_FORMAT) */
    GLenum base_format;        /* GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA,
                                  GL_DEPTH_COMPONENT */
    unsigned char bits[4];     /* stored resolution of R, G, B, A (the sized format's, at most 8) */
    unsigned char depth_bits;  /* DEPTH_COMPONENT images: 16, 24 or 32; else 0 */
    bool srgb;                 /* an sRGB internal format (GL 2.1 3.8.15): texels are kept as given, in
                                  sRGB; sampling converts R, G, B to linear before filtering */
    int row_texels;            /* width + 2 bx */
    int image_texels;          /* (width + 2 bx) * (height + 2 by) */
    uint8_t *data;             /* NULL for proxies */
    /* DEPTH_STENCIL images (EXT_packed_depth_stencil: internal formats
     * DEPTH_STENCIL, DEPTH24_STENCIL8): base format DEPTH_COMPONENT, the
     * depths in data, and one stencil index per texel (border included,
     * image_texels per slice) here. NULL for other formats. */
    uint8_t *stencil;
    /* S3TC images (EXT_texture_compression_s3tc): the compressed blocks as
     * given or made (texture/s3tc.c); data holds them decoded. NULL else. */
    uint8_t *blocks;
    size_t blocks_size;
} sgl_tex_image;

typedef struct sgl_tex_object {
    GLuint name;
    GLenum target;             /* 0 until first bound */
    int dims;                  /* 1, 2, 3 (2 for cube maps: each face is a 2D image) */
    int faces;                 /* 6 for cube maps, else 1 */
    /* image[face][level]; only face 0 is used except by cube maps. */
    sgl_tex_image image[SGL_TEX_FACES][SGL_MAX_TEXTURE_LEVELS];
    GLenum min_filter, mag_filter;
    GLenum wrap_s, wrap_t, wrap_r;
    float border_color[4];
    uint8_t border_ub[4];      /* border colour in the base format's expansion, 8-bit (per base level) */
    float min_lod, max_lod, lod_bias;
    int base_level, max_level;
    float priority;
    bool generate_mipmap;
    /* Depth textures (ARB_depth_texture, ARB_shadow; GL 2.1 3.8.4, 3.8.14). */
    GLenum depth_mode;         /* GL_DEPTH_TEXTURE_MODE: LUMINANCE, INTENSITY, ALPHA */
    GLenum compare_mode;       /* GL_NONE or GL_COMPARE_R_TO_TEXTURE */
    GLenum compare_func;       /* GL_LEQUAL initially; any of the eight depth functions */
    float border_depth;        /* border colour's red, as a depth value (3.8.8) */
    /* Completeness (3.8.10), recomputed when images or parameters change. */
    bool dirty;
    bool complete;
    int last_level;            /* q: the last level used by mipmapping */
    /* The name map's reference while the name exists, and one per binding
     * (units of any context, framebuffer attachments, pushed texture
     * groups); changed atomically (contexts may live in several threads). */
    int refcount;
    bool deleted;
} sgl_tex_object;

typedef struct sgl_texgen {
    GLenum mode;               /* GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP */
    float object_plane[4];
    float eye_plane[4];        /* as transformed by the inverse model-view when given */
} sgl_texgen;

/* Per-unit texture environment (3.8.13) and coordinate generation. */
typedef struct sgl_tex_unit {
    sgl_tex_object *bound[SGL_TEX_TARGETS];
    GLenum env_mode;
    float env_color[4];
    float lod_bias;            /* GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS */
    GLenum combine_rgb, combine_alpha;
    GLenum source_rgb[3], source_alpha[3];
    GLenum operand_rgb[3], operand_alpha[3];
    float rgb_scale, alpha_scale;
    bool gen_enabled[4];       /* S, T, R, Q */
    sgl_texgen gen[4];
} sgl_tex_unit;

typedef struct sgl_texture_state {
    sgl_tex_object *default_obj[SGL_TEX_TARGETS]; /* texture object 0 of each target */
    sgl_tex_unit unit[SGL_MAX_TEX_UNITS];
    /* The proxy targets' single object each (3.8.11). */
    sgl_tex_object *proxy[SGL_TEX_TARGETS];
} sgl_texture_state;

#endif
