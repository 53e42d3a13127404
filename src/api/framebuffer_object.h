/* Framebuffer and renderbuffer objects (EXT_framebuffer_object,
 * ARB_framebuffer_object, EXT_packed_depth_stencil, EXT_framebuffer_blit;
 * the GL 3.0 spec section 4.4 describes the same objects in core terms).
 *
 * An application framebuffer object looks to the rest of softgl like any
 * window-system framebuffer: it owns an sgl_framebuffer whose colour
 * buffers, depth and stencil pointers are views of the attached images
 * (renderbuffer storage, or a texture level's texels), rebuilt whenever an
 * attachment or its storage changes. ctx->draw_fb / ctx->read_fb point at
 * that view while the object is bound and complete, so fragment/, fb/ and
 * the pixel paths need no change. Objects are per context (as texture
 * objects still are, texture/texture_state.h), renderbuffers included. */
#ifndef SGL_API_FRAMEBUFFER_OBJECT_H
#define SGL_API_FRAMEBUFFER_OBJECT_H

#include "state/context.h"
#include "api/get_table.h"
#include "state/shared.h"
#include "fb/sample_store.h"

#define SGL_MAX_COLOR_ATTACHMENTS 8      /* GL_MAX_COLOR_ATTACHMENTS, as Mesa */
#define SGL_MAX_RENDERBUFFER_SIZE 4096   /* = SGL_MAX_TEXTURE_SIZE */

struct sgl_tex_object;
struct sgl_tex_image;
struct sgl_pixel_layout;

typedef struct sgl_renderbuffer {
    GLuint name;
    int refcount;              /* the name (until deleted) + every attachment */
    bool created;              /* bound once: glIsRenderbuffer is true */
    GLenum internal_format;    /* GL_RENDERBUFFER_INTERNAL_FORMAT (GL_RGBA initially) */
    int width, height;
    bool unsupported;          /* ALPHA/LUMINANCE/INTENSITY formats: no storage, UNSUPPORTED when attached */
    int bits[6];               /* R, G, B, A, depth, stencil as stored */
    sgl_colorbuf color;        /* colour formats: base == NULL otherwise */
    void *color_mem;
    uint32_t *depth;           /* depth formats (and DEPTH24_STENCIL8) */
    uint8_t *stencil;          /* stencil formats (and DEPTH24_STENCIL8) */
    /* GL_RENDERBUFFER_SAMPLES (EXT_framebuffer_multisample): 0, or
     * SGL_SAMPLES with the samples in *ms beside the images above, which
     * are kept resolved (fb/sample_store.h). */
    int samples;
    struct sgl_sample_store *ms;
} sgl_renderbuffer;

typedef struct sgl_fbo_attachment {
    GLenum type;               /* GL_NONE, GL_RENDERBUFFER or GL_TEXTURE */
    sgl_renderbuffer *rb;
    struct sgl_tex_object *tex;
    GLenum textarget;          /* GL_TEXTURE_1D/2D/3D or a cube map face */
    int level, zoffset;
} sgl_fbo_attachment;

enum { SGL_ATT_DEPTH = SGL_MAX_COLOR_ATTACHMENTS, SGL_ATT_STENCIL, SGL_ATT_COUNT };

typedef struct sgl_fbo {
    GLuint name;
    bool created;
    sgl_fbo_attachment att[SGL_ATT_COUNT];
    GLenum draw_buffer, read_buffer;   /* GL_COLOR_ATTACHMENT0 initially */
    /* Draw buffers 1.. of glDrawBuffers (GL 2.0 spec 4.2.1; GL_NONE, 0,
     * initially) and the views of the attachments they name. */
    GLenum draw_buffers_more[SGL_FB_MAX_DRAW_BUFFERS - 1];
    sgl_colorbuf more_color[SGL_FB_MAX_DRAW_BUFFERS - 1];
    GLenum status;                     /* ARB completeness, recomputed by validation */
    sgl_framebuffer fb;                /* the view the pipeline draws into */
    /* With multisample attachments: fb.ms points here, at their samples. */
    struct sgl_sample_store ms_view;
    /* A depth texture at DEPTH_ATTACHMENT: texture/ keeps its texels as
     * floats, fragment/ tests integer depths, so the view draws into this
     * integer copy, loaded from the texture when the object is bound (or
     * the image changes) and stored back when it stops being the draw
     * framebuffer or the attachment changes. */
    uint32_t *tex_depth;
    size_t tex_depth_cap;              /* values allocated */
    const void *tex_depth_src;         /* the texel memory tex_depth was loaded from (NULL: reload) */
    /* The same for the stencil indices of a depth-stencil texture at
     * STENCIL_ATTACHMENT (fragment/ wants width x height bytes). */
    uint8_t *tex_stencil;
    size_t tex_stencil_cap;
    const void *tex_stencil_src;
    /* A renderbuffer's depth or stencil wider than the framebuffer is drawn
     * through these copies as well: its copy_w x copy_h corner. */
    int copy_w, copy_h;
} sgl_fbo;

/* ctx->fbo: the context's objects and bindings. */
typedef struct sgl_fbo_state {
    sgl_name_map fbos;                 /* sgl_fbo * (glGenFramebuffers names too) */
    sgl_name_map rbs;                  /* sgl_renderbuffer * */
    sgl_fbo *draw, *read;              /* bound objects; NULL: the window system's */
    sgl_renderbuffer *rb;              /* GL_RENDERBUFFER binding */
    sgl_framebuffer *winsys_draw, *winsys_read;
    GLenum winsys_draw_buffer, winsys_read_buffer; /* framebuffer 0's, while an FBO is bound */
    GLenum winsys_draw_buffers_more[SGL_FB_MAX_DRAW_BUFFERS - 1];
} sgl_fbo_state;

/* Context life cycle (state/context.c). */
SGL_HIDDEN bool sgl_fbo_context_init(sgl_context *ctx);
SGL_HIDDEN void sgl_fbo_context_free(sgl_context *ctx);
/* The window system bound (or rebound) its framebuffers: keep them for
 * framebuffer 0 and re-point ctx->draw_fb/read_fb. */
SGL_HIDDEN void sgl_fbo_winsys_bound(sgl_context *ctx, sgl_framebuffer *draw, sgl_framebuffer *read);
/* A texture image's storage was (re)allocated or freed (texture/): views
 * of it in the current context's bound framebuffer objects are rebuilt. */
SGL_HIDDEN void sgl_fbo_texture_storage_changed(const struct sgl_tex_image *img);
/* img's texels are about to be written (glTex(Sub)Image, glCopyTex(Sub)Image):
 * what the bound draw framebuffer drew into its copies of img's texture
 * (sgl_fbo.tex_depth/tex_stencil) is stored into it first. */
SGL_HIDDEN void sgl_fbo_texture_sync(const struct sgl_tex_image *img);
/* glDeleteTextures deleted o: detach it from the context's bound
 * framebuffer objects (fbo 4.4.2.3; other objects keep it). */
SGL_HIDDEN void sgl_fbo_texture_deleted(sgl_context *ctx, const struct sgl_tex_object *o);
/* Is an application framebuffer object bound for drawing / reading? */
SGL_HIDDEN bool sgl_fbo_draw_bound(const sgl_context *ctx);
SGL_HIDDEN bool sgl_fbo_read_bound(const sgl_context *ctx);
/* glDrawBuffer/glReadBuffer with an FBO bound (api/gl_draw_buffer.c):
 * validate mode (raising the error) and store it; true when handled. */
SGL_HIDDEN bool sgl_fbo_draw_buffer(sgl_context *ctx, GLenum mode);
/* Is buf a COLOR_ATTACHMENTi name below GL_MAX_COLOR_ATTACHMENTS? */
SGL_HIDDEN bool sgl_fbo_is_color_attachment(GLenum buf);
SGL_HIDDEN bool sgl_fbo_read_buffer(sgl_context *ctx, GLenum mode);
/* Re-derive the bound FBO views' colour buffer selection from
 * ctx->fragment.draw_buffer/read_buffer. */
SGL_HIDDEN void sgl_fbo_apply_buffers(sgl_context *ctx);
/* Raise GL_INVALID_FRAMEBUFFER_OPERATION and return false when the bound
 * draw (or read) framebuffer object is not complete (EXT_fbo 4.4.4.4). */
SGL_HIDDEN bool sgl_fbo_check_draw(sgl_context *ctx);
SGL_HIDDEN bool sgl_fbo_check_read(sgl_context *ctx);
/* sgl_fbo_check_read, and INVALID_OPERATION for a multisample framebuffer
 * object: glReadPixels, glCopyPixels, glCopyTex(Sub)Image. */
SGL_HIDDEN bool sgl_fbo_check_read_pixels(sgl_context *ctx);
/* sgl_pixel_layout_init for glReadPixels and glDrawPixels with
 * EXT_packed_depth_stencil's DEPTH_STENCIL format (type UNSIGNED_INT_24_8
 * only: 24 bits of depth above 8 of stencil in one word) and that type. */
SGL_HIDDEN GLenum sgl_fbo_pixel_layout(GLenum format, GLenum type, struct sgl_pixel_layout *l);
/* glGet of the FBO state variables (api/get_table.c). */
SGL_HIDDEN void sgl_fbo_get(sgl_context *ctx, GLenum pname, sgl_get_values *out);

#endif
