/* Framebuffer objects and renderbuffers: EXT_framebuffer_object (its
 * sections are cited as "fbo 4.4.x"; GL 3.0 section 4.4 says the same for
 * ARB_framebuffer_object), EXT_packed_depth_stencil's DEPTH24_STENCIL8
 * renderbuffers and EXT_framebuffer_blit's glBlitFramebuffer.
 *
 * The seam with the rest of softgl (api/framebuffer_object.h): each object
 * owns an sgl_framebuffer that is a view of its attached images, rebuilt
 * by validate() whenever an attachment, a renderbuffer's storage, a
 * texture image's storage or the draw/read buffer changes; ctx->draw_fb and
 * ctx->read_fb point at that view while the object is bound and complete
 * (NULL while it is incomplete, so nothing is drawn or read: fbo 4.4.4.4). */
#include "api/framebuffer_object.h"
#include "raster/bins.h"
#include "api/dlist_wrap.h"
#include "api/draw_buffer.h"
#include "api/pixel_format.h"
#include "fragment/fragment.h"
#include "texture/texture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ARB_framebuffer_object's rules (GL 3.0 4.4.4), advertised, instead of
 * EXT's: no INCOMPLETE_DIMENSIONS/FORMATS; attachments of different sizes
 * make a framebuffer as large as the smallest, and DEPTH_STENCIL_ATTACHMENT
 * exists. Mesa applies these rules to the EXT entry points as well (they
 * are the same objects), and so does softgl. INCOMPLETE_DRAW_BUFFER and
 * READ_BUFFER stay: GL 3.0 has them, only ARB_ES2_compatibility (GL 4.1),
 * which Mesa has and softgl has not, drops them. */
#ifndef SGL_FBO_ARB_RULES
#define SGL_FBO_ARB_RULES 1
#endif

/* ---- helpers ---- */

static sgl_fbo_state *st(sgl_context *ctx) { return ctx->fbo; }

static bool fb_target_ok(GLenum target)
{
    return target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER || target == GL_READ_FRAMEBUFFER;
}

/* The object bound to target (NULL: framebuffer 0). READ_FRAMEBUFFER is
 * the read binding; FRAMEBUFFER and DRAW_FRAMEBUFFER the draw binding
 * (EXT_framebuffer_blit, "FRAMEBUFFER_EXT ... is equivalent to
 * DRAW_FRAMEBUFFER_EXT" for queries and attachment). */
static sgl_fbo *bound_to(sgl_context *ctx, GLenum target)
{
    return target == GL_READ_FRAMEBUFFER ? st(ctx)->read : st(ctx)->draw;
}

/* The level image an attachment names, or NULL. */
static sgl_tex_image *att_image(const sgl_fbo_attachment *a)
{
    if (a->type != GL_TEXTURE || !a->tex || a->level < 0 || a->level >= SGL_MAX_TEXTURE_LEVELS) return NULL;
    int face = 0;
    if (a->textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a->textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
        face = (int)(a->textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
    return &a->tex->image[face][a->level];
}

/* What an internal format can be attached as (fbo 4.4.4: colour-,
 * depth- and stencil-renderable formats). */
enum { K_NONE = 0, K_COLOR = 1, K_DEPTH = 2, K_STENCIL = 4, K_DS = K_DEPTH | K_STENCIL, K_UNSUPPORTED_COLOR = 8 };

static void rb_release(sgl_renderbuffer *rb)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    free(rb->color_mem);
    free(rb->depth);
    free(rb->stencil);
    sgl_sample_store_free(rb->ms);
    rb->ms = NULL;
    rb->samples = 0;
    rb->color_mem = NULL;
    rb->depth = NULL;
    rb->stencil = NULL;
    memset(&rb->color, 0, sizeof(rb->color));
}

static void rb_unref(sgl_renderbuffer *rb)
{
    if (rb && --rb->refcount == 0) {
        rb_release(rb);
        free(rb);
    }
}

static int rb_kind(const sgl_renderbuffer *rb)
{
    if (rb->unsupported) return K_UNSUPPORTED_COLOR;
    return (rb->color.base ? K_COLOR : 0) | (rb->depth ? K_DEPTH : 0) | (rb->stencil ? K_STENCIL : 0);
}

static int tex_kind(const sgl_tex_image *img)
{
    switch (img->base_format) {
    case GL_RGB:
    case GL_RGBA: return K_COLOR;
    case GL_DEPTH_COMPONENT: return img->stencil ? K_DS : K_DEPTH;
    /* ALPHA, LUMINANCE(_ALPHA), INTENSITY: colour-renderable under
     * ARB_framebuffer_object, but softgl draws no such colour buffer. */
    case GL_ALPHA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: case GL_INTENSITY: return K_UNSUPPORTED_COLOR;
    default: return K_NONE;
    }
}

static void att_clear(sgl_fbo_attachment *a)
{
    if (a->type == GL_RENDERBUFFER) rb_unref(a->rb);
    else if (a->type == GL_TEXTURE) sgl_tex_unref(a->tex);
    memset(a, 0, sizeof(*a));
    a->type = GL_NONE;
}

static int att_width(const sgl_fbo_attachment *a)
{
    if (a->type == GL_RENDERBUFFER) return a->rb->width;
    const sgl_tex_image *img = att_image(a);
    return img ? img->width : 0;
}

static int att_height(const sgl_fbo_attachment *a)
{
    if (a->type == GL_RENDERBUFFER) return a->rb->height;
    const sgl_tex_image *img = att_image(a);
    return img ? img->height : 0;
}

static GLenum att_format(const sgl_fbo_attachment *a)
{
    if (a->type == GL_RENDERBUFFER) return a->rb->internal_format;
    const sgl_tex_image *img = att_image(a);
    return img ? img->internal_format : 0;
}

/* A colour attachment as the pipeline sees it (fb/framebuffer.h). Texture
 * images are RGBA8 texels with the border around them, row 0 at t = 0,
 * which is window row 0 (fbo 4.4.2.3: texel (i, j) is window (x, y)). */
static bool att_colorbuf(const sgl_fbo_attachment *a, sgl_colorbuf *cb, int bits[4])
{
    if (a->type == GL_RENDERBUFFER && a->rb->color.base) {
        *cb = a->rb->color;
        memcpy(bits, a->rb->bits, 4 * sizeof(int));
        return true;
    }
    const sgl_tex_image *img = att_image(a);
    if (!img || !img->data || tex_kind(img) != K_COLOR) return false;
    int z = img->depth > 1 ? a->zoffset : 0;
    sgl_colorbuf_init(cb, sgl_tex_texel(img, 0, 0, z), img->width, img->height, (ptrdiff_t)img->row_texels * 4,
                      img->base_format == GL_RGB ? SGL_FMT_RGBX8 : SGL_FMT_RGBA8, true);
    for (int i = 0; i < 4; i++) bits[i] = img->bits[i];
    if (img->base_format == GL_RGB) bits[3] = 0;
    return true;
}

static int color_index(GLenum buf)
{
    if (buf >= GL_COLOR_ATTACHMENT0 && buf < GL_COLOR_ATTACHMENT0 + SGL_MAX_COLOR_ATTACHMENTS)
        return (int)(buf - GL_COLOR_ATTACHMENT0);
    return -1;
}

bool sgl_fbo_is_color_attachment(GLenum buf) { return color_index(buf) >= 0; }

/* The attached texture's levels base..q form a mipmap chain (3.8.10,
 * whatever the filters say), for the face the attachment names. */
static bool mipmap_complete(const sgl_fbo_attachment *a)
{
    sgl_fbo_attachment t = *a;
    t.level = a->tex->base_level;
    const sgl_tex_image *b = att_image(&t);
    if (!b || !b->data) return false;
    int w = b->width, h = b->height, d = b->depth > 0 ? b->depth : 1;
    for (int l = t.level + 1; l <= a->tex->max_level && l < SGL_MAX_TEXTURE_LEVELS && (w > 1 || h > 1 || d > 1);
         l++) {
        w = SGL_MAX(w / 2, 1);
        h = SGL_MAX(h / 2, 1);
        d = SGL_MAX(d / 2, 1);
        t.level = l;
        const sgl_tex_image *img = att_image(&t);
        if (!img || !img->data || img->width != w || img->height != h || (img->depth > 0 ? img->depth : 1) != d ||
            img->internal_format != b->internal_format || img->border != b->border)
            return false;
    }
    return true;
}

/* fbo 4.4.4.2 "Framebuffer Completeness". */
static GLenum fbo_status(const sgl_fbo *f)
{
    int minw = 0, minh = 0;
    bool any = false, dims_differ = false, formats_differ = false, unsupported = false;
    GLenum color_format = 0;
    int first_samples = 0;
    for (int i = 0; i < SGL_ATT_COUNT; i++) {
        const sgl_fbo_attachment *a = &f->att[i];
        if (a->type == GL_NONE) continue;
        int kind;
        if (a->type == GL_RENDERBUFFER) {
            kind = rb_kind(a->rb);
        } else {
            const sgl_tex_image *img = att_image(a);
            if (!img || !img->data) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
            if (a->zoffset >= (img->depth > 0 ? img->depth : 1)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
            kind = tex_kind(img);
            /* A level above the base level needs a mipmap-complete
             * texture (GL 4.5 9.4.1; Mesa applies it to every version,
             * and a level outside the complete chain could never be
             * sampled anyway). */
            if (a->level > a->tex->base_level && !mipmap_complete(a))
                return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
            /* Depth textures are drawn through an integer copy (see
             * sgl_fbo.tex_depth) of one 2D image: 3D depth textures do
             * not exist (3.8.1). */
            if (kind == K_DEPTH && img->depth > 1) unsupported = true;
        }
        int w = att_width(a), h = att_height(a);
        if (w <= 0 || h <= 0) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        if (kind == K_UNSUPPORTED_COLOR && i < SGL_MAX_COLOR_ATTACHMENTS) {
            unsupported = true;
            kind = K_COLOR;
        }
        int need = i < SGL_MAX_COLOR_ATTACHMENTS ? K_COLOR : i == SGL_ATT_DEPTH ? K_DEPTH : K_STENCIL;
        if (!(kind & need)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        if (!any) {
            minw = w;
            minh = h;
        } else {
            if (w != minw || h != minh) dims_differ = true;
            minw = SGL_MIN(minw, w);
            minh = SGL_MIN(minh, h);
        }
        /* EXT_framebuffer_multisample 4.4.4.2: one sample count for all. */
        int samples = a->type == GL_RENDERBUFFER ? a->rb->samples : 0;
        if (any && samples != first_samples) return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
        first_samples = samples;
        any = true;
        if (i < SGL_MAX_COLOR_ATTACHMENTS) {
            GLenum fmt = att_format(a);
            if (color_format && fmt != color_format) formats_differ = true;
            color_format = fmt;
        }
    }
    if (!any) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
#if SGL_FBO_ARB_RULES
    (void)formats_differ;
    (void)dims_differ;
    /* fragment/ indexes depth and stencil with the framebuffer's width as
     * the row length: a wider single-sample renderbuffer is drawn through a
     * copy (load_rb_copy); a wider texture or multisample renderbuffer is
     * UNSUPPORTED (GL 3.0 4.4.4.2 allows it for any implementation-dependent
     * combination). */
    for (int i = SGL_ATT_DEPTH; i <= SGL_ATT_STENCIL; i++)
        if (f->att[i].type != GL_NONE && att_width(&f->att[i]) != minw &&
            (f->att[i].type != GL_RENDERBUFFER || f->att[i].rb->ms))
            unsupported = true;
#else
    if (dims_differ) return GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT;
    if (formats_differ) return GL_FRAMEBUFFER_INCOMPLETE_FORMATS_EXT;
#endif
    int d = color_index(f->draw_buffer), r = color_index(f->read_buffer);
    if (f->draw_buffer != GL_NONE && (d < 0 || f->att[d].type == GL_NONE))
        return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++) {
        int dk = color_index(f->draw_buffers_more[k]);
        if (f->draw_buffers_more[k] != GL_NONE && (dk < 0 || f->att[dk].type == GL_NONE))
            return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    }
    if (f->read_buffer != GL_NONE && (r < 0 || f->att[r].type == GL_NONE))
        return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
    /* Two different stencil-holding images at DEPTH and STENCIL are fine:
     * the view keeps separate depth and stencil pointers. */
    if (unsupported) return GL_FRAMEBUFFER_UNSUPPORTED;
    return GL_FRAMEBUFFER_COMPLETE;
}

/* The depth texture image at f's depth attachment point, or NULL. */
static sgl_tex_image *depth_tex_image(const sgl_fbo *f)
{
    sgl_tex_image *img = att_image(&f->att[SGL_ATT_DEPTH]);
    return img && img->data && img->base_format == GL_DEPTH_COMPONENT ? img : NULL;
}

static double depth_max(int bits) { return bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1); }

/* Copy the depth texture into f->tex_depth (integer depths, as fragment/
 * keeps them, of the image's depth_bits). */
static void load_tex_depth(sgl_fbo *f, const sgl_tex_image *img)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    if (n > f->tex_depth_cap) {
        uint32_t *p = realloc(f->tex_depth, n * sizeof(uint32_t));
        if (!p) return;
        f->tex_depth = p;
        f->tex_depth_cap = n;
    }
    const double max = depth_max(img->depth_bits);
    for (int j = 0; j < img->height; j++)
        for (int i = 0; i < img->width; i++) {
            double z = sgl_tex_depth_texel(sgl_tex_texel(img, i, j, 0));
            z = z < 0.0 ? 0.0 : z > 1.0 ? 1.0 : z;
            f->tex_depth[(size_t)j * (size_t)img->width + (size_t)i] = (uint32_t)(z * max + 0.5);
        }
    f->tex_depth_src = img->data;
}

/* The depth-stencil texture image at f's stencil attachment point, or NULL. */
static sgl_tex_image *stencil_tex_image(const sgl_fbo *f)
{
    sgl_tex_image *img = att_image(&f->att[SGL_ATT_STENCIL]);
    return img && img->data && img->stencil ? img : NULL;
}

/* Copy the texture's stencil indices into f->tex_stencil. */
static void load_tex_stencil(sgl_fbo *f, const sgl_tex_image *img)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    if (n > f->tex_stencil_cap) {
        uint8_t *p = realloc(f->tex_stencil, n);
        if (!p) return;
        f->tex_stencil = p;
        f->tex_stencil_cap = n;
    }
    for (int j = 0; j < img->height; j++)
        memcpy(f->tex_stencil + (size_t)j * (size_t)img->width, sgl_tex_stencil_texel(img, 0, j, 0),
               (size_t)img->width);
    f->tex_stencil_src = img->stencil;
}

/* A renderbuffer's depths (or stencil indices) wider than the framebuffer
 * (GL 3.0 allows mixed sizes; fragment/ indexes them with the framebuffer's
 * width): its w x h corner is drawn through the same copies as textures. */
static void load_rb_copy(sgl_fbo *f, const sgl_renderbuffer *rb, int w, int h, bool stencil)
{
    size_t n = (size_t)w * (size_t)h, esize = stencil ? 1 : sizeof(uint32_t);
    void **buf = stencil ? (void **)&f->tex_stencil : (void **)&f->tex_depth;
    size_t *cap = stencil ? &f->tex_stencil_cap : &f->tex_depth_cap;
    if (n > *cap) {
        void *p = realloc(*buf, n * esize);
        if (!p) return;
        *buf = p;
        *cap = n;
    }
    const uint8_t *src = stencil ? (const uint8_t *)rb->stencil : (const uint8_t *)rb->depth;
    for (int j = 0; j < h; j++)
        memcpy((uint8_t *)*buf + (size_t)j * (size_t)w * esize, src + (size_t)j * (size_t)rb->width * esize,
               (size_t)w * esize);
    f->copy_w = w;
    f->copy_h = h;
    if (stencil) f->tex_stencil_src = rb->stencil;
    else f->tex_depth_src = rb->depth;
}

static void store_rb_copy(const sgl_fbo *f, sgl_renderbuffer *rb, bool stencil)
{
    size_t esize = stencil ? 1 : sizeof(uint32_t);
    const uint8_t *buf = stencil ? (const uint8_t *)f->tex_stencil : (const uint8_t *)f->tex_depth;
    uint8_t *dst = stencil ? (uint8_t *)rb->stencil : (uint8_t *)rb->depth;
    for (int j = 0; j < f->copy_h && j < rb->height; j++)
        memcpy(dst + (size_t)j * (size_t)rb->width * esize, buf + (size_t)j * (size_t)f->copy_w * esize,
               (size_t)SGL_MIN(f->copy_w, rb->width) * esize);
}

/* The copies must be loaded from the textures again (at the next validation). */
static void forget_tex_copies(sgl_fbo *f)
{
    f->tex_depth_src = NULL;
    f->tex_stencil_src = NULL;
}

/* Store what was drawn into f->tex_depth and f->tex_stencil back into the
 * depth (and depth-stencil) textures; the copies stay valid. */
static void store_tex_copies(sgl_fbo *f)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    sgl_tex_image *img = depth_tex_image(f);
    if (img && f->tex_depth && f->tex_depth_src == img->data) {
        const double max = depth_max(img->depth_bits);
        for (int j = 0; j < img->height; j++)
            for (int i = 0; i < img->width; i++)
                sgl_tex_store_depth(img, sgl_tex_texel(img, i, j, 0),
                                    (float)(f->tex_depth[(size_t)j * (size_t)img->width + (size_t)i] / max));
    }
    const sgl_fbo_attachment *da = &f->att[SGL_ATT_DEPTH], *sa = &f->att[SGL_ATT_STENCIL];
    if (da->type == GL_RENDERBUFFER && da->rb->depth && f->tex_depth && f->tex_depth_src == da->rb->depth)
        store_rb_copy(f, da->rb, false);
    if (sa->type == GL_RENDERBUFFER && sa->rb->stencil && f->tex_stencil && f->tex_stencil_src == sa->rb->stencil)
        store_rb_copy(f, sa->rb, true);
    sgl_tex_image *simg = stencil_tex_image(f);
    if (simg && f->tex_stencil && f->tex_stencil_src == simg->stencil)
        for (int j = 0; j < simg->height; j++)
            memcpy(sgl_tex_stencil_texel(simg, 0, j, 0), f->tex_stencil + (size_t)j * (size_t)simg->width,
                   (size_t)simg->width);
}

/* store_tex_copies, then reload them at the next binding. */
static void store_tex_depth(sgl_fbo *f)
{
    store_tex_copies(f);
    forget_tex_copies(f);
}

/* With multisample renderbuffers (complete: all attachments have
 * samples), the view's sample store borrows their samples: colour buffer
 * 0 is the draw attachment's, 1 the read attachment's. The other draw
 * buffers of glDrawBuffers are written only to their resolved images. */
static void set_multisample_view(sgl_fbo *f, int d, int r)
{
    sgl_framebuffer *fb = &f->fb;
    sgl_sample_store *v = &f->ms_view;
    const sgl_renderbuffer *any = NULL;
    for (int i = 0; i < SGL_ATT_COUNT && !any; i++)
        if (f->att[i].type == GL_RENDERBUFFER && f->att[i].rb->ms) any = f->att[i].rb;
    if (!any) return;
    memset(v, 0, sizeof(*v));
    v->borrowed = true;
    v->width = fb->width;
    v->height = fb->height;
    const int which[2] = {fb->draw_index == 0 ? d : -1, fb->read_index == 1 ? r : -1};
    for (int i = 0; i < 2; i++) {
        if (which[i] < 0 || f->att[which[i]].type != GL_RENDERBUFFER) continue;
        const sgl_sample_store *m = f->att[which[i]].rb->ms;
        v->color_memory[i] = m->color_memory[0];
        memcpy(v->color[i], m->color[0], sizeof(v->color[i]));
    }
    const sgl_fbo_attachment *da = &f->att[SGL_ATT_DEPTH], *sa = &f->att[SGL_ATT_STENCIL];
    for (int s = 0; s < SGL_SAMPLES; s++) {
        if (fb->depth && da->type == GL_RENDERBUFFER) v->depth[s] = da->rb->ms->depth[s];
        if (fb->stencil && sa->type == GL_RENDERBUFFER) v->stencil[s] = sa->rb->ms->stencil[s];
    }
    fb->ms = v;
}

/* Rebuild f's status and its framebuffer view. */
static void validate(sgl_fbo *f)
{
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    sgl_framebuffer *fb = &f->fb;
    memset(fb, 0, sizeof(*fb));
    fb->draw_index = -1;
    fb->read_index = -1;
    f->status = fbo_status(f);
    if (f->status != GL_FRAMEBUFFER_COMPLETE) return;
    int w = 0, h = 0;
    bool first = true;
    for (int i = 0; i < SGL_ATT_COUNT; i++) {
        if (f->att[i].type == GL_NONE) continue;
        int aw = att_width(&f->att[i]), ah = att_height(&f->att[i]);
        w = first ? aw : SGL_MIN(w, aw);
        h = first ? ah : SGL_MIN(h, ah);
        first = false;
    }
    fb->width = w;
    fb->height = h;
    int bits[4];
    int d = color_index(f->draw_buffer), r = color_index(f->read_buffer);
    /* color[0] is the draw buffer and color[1] the read buffer (they may
     * be different attachments); never double-buffered. */
    if (d >= 0 && att_colorbuf(&f->att[d], &fb->color[0], bits)) {
        fb->draw_index = 0;
        fb->red_bits = bits[0];
        fb->green_bits = bits[1];
        fb->blue_bits = bits[2];
        fb->alpha_bits = bits[3];
    }
    if (r >= 0 && att_colorbuf(&f->att[r], &fb->color[1], bits)) fb->read_index = 1;
    /* The other draw buffers of glDrawBuffers (GL 2.0 spec 4.2.1). */
    for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++) {
        int dk = color_index(f->draw_buffers_more[k]);
        if (dk >= 0 && att_colorbuf(&f->att[dk], &f->more_color[k], bits)) {
            fb->more_draw_buffer[fb->more_draw_count] = k + 1;
            fb->more_draw[fb->more_draw_count++] = &f->more_color[k];
        }
    }
    const sgl_fbo_attachment *da = &f->att[SGL_ATT_DEPTH], *sa = &f->att[SGL_ATT_STENCIL];
    if (da->type == GL_RENDERBUFFER && da->rb->depth) {
        fb->depth_bits = da->rb->bits[4];
        if (da->rb->width == w) {
            fb->depth = da->rb->depth;
        } else {
            if (f->tex_depth_src != da->rb->depth) load_rb_copy(f, da->rb, w, h, false);
            if (f->tex_depth_src == da->rb->depth) fb->depth = f->tex_depth;
        }
    } else if (depth_tex_image(f)) {
        const sgl_tex_image *img = depth_tex_image(f);
        if (f->tex_depth_src != img->data) load_tex_depth(f, img);
        if (f->tex_depth_src == img->data) {
            fb->depth = f->tex_depth;
            fb->depth_bits = img->depth_bits;
        }
    }
    if (sa->type == GL_RENDERBUFFER && sa->rb->stencil) {
        fb->stencil_bits = 8;
        if (sa->rb->width == w) {
            fb->stencil = sa->rb->stencil;
        } else {
            if (f->tex_stencil_src != sa->rb->stencil) load_rb_copy(f, sa->rb, w, h, true);
            if (f->tex_stencil_src == sa->rb->stencil) fb->stencil = f->tex_stencil;
        }
    } else if (stencil_tex_image(f)) {
        const sgl_tex_image *img = stencil_tex_image(f);
        if (f->tex_stencil_src != img->stencil) load_tex_stencil(f, img);
        if (f->tex_stencil_src == img->stencil) {
            fb->stencil = f->tex_stencil;
            fb->stencil_bits = 8;
        }
    }
    set_multisample_view(f, d, r);
}

/* Point ctx->draw_fb/read_fb at what is bound now. */
static void refresh(sgl_context *ctx)
{
    sgl_fbo_state *s = st(ctx);
    if (s->draw) validate(s->draw);
    if (s->read && s->read != s->draw) validate(s->read);
    ctx->draw_fb = s->draw ? (s->draw->status == GL_FRAMEBUFFER_COMPLETE ? &s->draw->fb : NULL) : s->winsys_draw;
    ctx->read_fb = s->read ? (s->read->status == GL_FRAMEBUFFER_COMPLETE ? &s->read->fb : NULL) : s->winsys_read;
    sgl_invalidate(ctx);
}

/* ---- life cycle and the seams (api/framebuffer_object.h) ---- */

bool sgl_fbo_context_init(sgl_context *ctx)
{
    sgl_fbo_state *s = calloc(1, sizeof(*s));
    if (!s) return false;
    s->winsys_draw_buffer = GL_FRONT;
    s->winsys_read_buffer = GL_FRONT;
    ctx->fbo = s;
    return true;
}

static void fbo_free(sgl_fbo *f)
{
    if (!f) return;
    sgl_bins_flush_current(); /* binned drawing may write this memory */
    for (int i = 0; i < SGL_ATT_COUNT; i++) att_clear(&f->att[i]);
    free(f->tex_depth);
    free(f->tex_stencil);
    free(f);
}

void sgl_fbo_context_free(sgl_context *ctx)
{
    sgl_fbo_state *s = ctx->fbo;
    if (!s) return;
    for (size_t i = 0; i < s->fbos.count; i++) fbo_free(s->fbos.e[i].obj);
    free(s->fbos.e);
    for (size_t i = 0; i < s->rbs.count; i++) rb_unref(s->rbs.e[i].obj);
    free(s->rbs.e);
    rb_unref(s->rb);
    free(s);
    ctx->fbo = NULL;
}

void sgl_fbo_winsys_bound(sgl_context *ctx, sgl_framebuffer *draw, sgl_framebuffer *read)
{
    sgl_fbo_state *s = st(ctx);
    if (!s) {
        ctx->draw_fb = draw;
        ctx->read_fb = read;
        return;
    }
    s->winsys_draw = draw;
    s->winsys_read = read;
    refresh(ctx);
}

/* Is img one of the images of a texture attached to f? (Any level: the
 * others decide mipmap completeness, see fbo_status.) */
static bool uses_image(const sgl_fbo *f, const sgl_tex_image *img)
{
    if (!f) return false;
    const char *p = (const char *)img;
    for (int i = 0; i < SGL_ATT_COUNT; i++) {
        const sgl_tex_object *o = f->att[i].type == GL_TEXTURE ? f->att[i].tex : NULL;
        if (o && p >= (const char *)o && p < (const char *)(o + 1)) return true;
    }
    return false;
}

void sgl_fbo_texture_storage_changed(const sgl_tex_image *img)
{
    sgl_context *ctx = sgl_current_context();
    if (!ctx || !ctx->fbo) return;
    sgl_fbo_state *s = ctx->fbo;
    bool d = uses_image(s->draw, img), r = uses_image(s->read, img);
    /* A new image: the integer depth copy must be loaded from it again
     * (its memory may even sit where the old one was). */
    if (d) forget_tex_copies(s->draw);
    if (r) forget_tex_copies(s->read);
    if (d || r) refresh(ctx);
}

static void detach_tex(sgl_fbo *f, const sgl_tex_object *o)
{
    if (!f) return;
    for (int i = 0; i < SGL_ATT_COUNT; i++)
        if (f->att[i].type == GL_TEXTURE && f->att[i].tex == o) {
            if (i >= SGL_ATT_DEPTH) store_tex_depth(f);
            att_clear(&f->att[i]);
        }
}

void sgl_fbo_texture_deleted(sgl_context *ctx, const sgl_tex_object *o)
{
    sgl_fbo_state *s = ctx->fbo;
    if (!s || (!s->draw && !s->read)) return;
    detach_tex(s->draw, o);
    detach_tex(s->read, o);
    refresh(ctx);
}

void sgl_fbo_texture_sync(const sgl_tex_image *img)
{
    sgl_context *ctx = sgl_current_context();
    if (ctx && ctx->fbo && uses_image(ctx->fbo->draw, img)) store_tex_copies(ctx->fbo->draw);
}

bool sgl_fbo_draw_bound(const sgl_context *ctx) { return ctx->fbo && ctx->fbo->draw; }
bool sgl_fbo_read_bound(const sgl_context *ctx) { return ctx->fbo && ctx->fbo->read; }

void sgl_fbo_apply_buffers(sgl_context *ctx)
{
    sgl_fbo_state *s = st(ctx);
    if (s->draw) {
        s->draw->draw_buffer = ctx->fragment.draw_buffer;
        memcpy(s->draw->draw_buffers_more, ctx->fragment.draw_buffers_more, sizeof(s->draw->draw_buffers_more));
    }
    if (s->read) s->read->read_buffer = ctx->fragment.read_buffer;
    refresh(ctx);
}

/* fbo 4.2.1 (modified DrawBuffer and ReadBuffer): with an FBO bound, the
 * buffer is NONE or COLOR_ATTACHMENTi; the window-system names are
 * INVALID_OPERATION, and so are attachment names on framebuffer 0. False
 * when the window system's rules apply; otherwise the error is raised or
 * *buffer set. */
static bool fbo_set_buffer(sgl_context *ctx, GLenum mode, bool bound, GLenum *buffer)
{
    bool is_att = mode >= GL_COLOR_ATTACHMENT0 && mode <= GL_COLOR_ATTACHMENT15;
    if (!bound) {
        if (is_att) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "COLOR_ATTACHMENTi names no buffer of framebuffer 0");
            return true;
        }
        return false;
    }
    if (mode != GL_NONE && !is_att) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "a framebuffer object has only NONE and COLOR_ATTACHMENTi");
        return true;
    }
    if (is_att && color_index(mode) < 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "COLOR_ATTACHMENTi beyond GL_MAX_COLOR_ATTACHMENTS");
        return true;
    }
    *buffer = mode;
    /* glDrawBuffer names one buffer: DRAW_BUFFER1.. become NONE. */
    if (buffer == &ctx->fragment.draw_buffer)
        for (int k = 0; k < SGL_FB_MAX_DRAW_BUFFERS - 1; k++) ctx->fragment.draw_buffers_more[k] = GL_NONE;
    sgl_fbo_apply_buffers(ctx);
    return true;
}

bool sgl_fbo_draw_buffer(sgl_context *ctx, GLenum mode)
{
    return fbo_set_buffer(ctx, mode, sgl_fbo_draw_bound(ctx), &ctx->fragment.draw_buffer);
}

bool sgl_fbo_read_buffer(sgl_context *ctx, GLenum mode)
{
    return fbo_set_buffer(ctx, mode, sgl_fbo_read_bound(ctx), &ctx->fragment.read_buffer);
}

bool sgl_fbo_check_draw(sgl_context *ctx)
{
    if (sgl_fbo_draw_bound(ctx) && !ctx->draw_fb) {
        sgl_error_why(ctx, GL_INVALID_FRAMEBUFFER_OPERATION, "the draw framebuffer object is not complete");
        return false;
    }
    return true;
}

bool sgl_fbo_check_read(sgl_context *ctx)
{
    if (sgl_fbo_read_bound(ctx) && !ctx->read_fb) {
        sgl_error_why(ctx, GL_INVALID_FRAMEBUFFER_OPERATION, "the read framebuffer object is not complete");
        return false;
    }
    return true;
}

bool sgl_fbo_check_read_pixels(sgl_context *ctx)
{
    if (!sgl_fbo_check_read(ctx)) return false;
    /* EXT_framebuffer_multisample 4.3.2: pixels are not read from a
     * multisample framebuffer object (blit it to a single-sample one). */
    if (sgl_fbo_read_bound(ctx) && ctx->read_fb->ms) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the read framebuffer object is multisampled");
        return false;
    }
    return true;
}

void sgl_fbo_get(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    sgl_fbo_state *s = st(ctx);
    out->count = 1;
    out->kind = SGL_GET_KIND_INT;
    switch (pname) {
    case GL_DRAW_FRAMEBUFFER_BINDING: out->v[0] = s->draw ? s->draw->name : 0; break;
    case GL_READ_FRAMEBUFFER_BINDING: out->v[0] = s->read ? s->read->name : 0; break;
    case GL_RENDERBUFFER_BINDING: out->v[0] = s->rb ? s->rb->name : 0; break;
    case GL_MAX_COLOR_ATTACHMENTS: out->v[0] = SGL_MAX_COLOR_ATTACHMENTS; break;
    case GL_MAX_RENDERBUFFER_SIZE: out->v[0] = SGL_MAX_RENDERBUFFER_SIZE; break;
    default: out->v[0] = 0; break;
    }
}

GLenum sgl_fbo_pixel_layout(GLenum format, GLenum type, sgl_pixel_layout *l)
{
    if (format != GL_DEPTH_STENCIL) {
        if (type != GL_UNSIGNED_INT_24_8) return sgl_pixel_layout_init(format, type, l);
        /* The packed type with another format (as Mesa: INVALID_OPERATION
         * once the format is a format at all). */
        return sgl_pixel_layout_init(format, GL_UNSIGNED_BYTE, l) == GL_INVALID_ENUM ? GL_INVALID_ENUM
                                                                                     : GL_INVALID_OPERATION;
    }
    /* EXT_packed_depth_stencil: DEPTH_STENCIL takes UNSIGNED_INT_24_8 only;
     * any other type is INVALID_ENUM (as Mesa answers). */
    if (type != GL_UNSIGNED_INT_24_8) return GL_INVALID_ENUM;
    sgl_pixel_depth_stencil_layout(l);
    return GL_NO_ERROR;
}

/* ---- names ---- */

/* glGen*: n names of unused runs, each holding a not-yet-created object
 * (glIs* is false until the first bind, fbo 4.4.1). */
static void gen_names(sgl_context *ctx, sgl_name_map *m, GLsizei n, GLuint *ids, bool fbo)
{
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        GLuint name = sgl_name_map_free_run(m, 1);
        void *obj = fbo ? calloc(1, sizeof(sgl_fbo)) : calloc(1, sizeof(sgl_renderbuffer));
        if (!name || !obj || sgl_name_map_set(m, name, obj) == (void *)-1) {
            free(obj);
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for an object name");
            return;
        }
        if (fbo) {
            sgl_fbo *f = obj;
            f->name = name;
        } else {
            sgl_renderbuffer *rb = obj;
            rb->name = name;
            rb->refcount = 1;
        }
        if (ids) ids[i] = name;
    }
}

static void init_fbo(sgl_fbo *f)
{
    f->created = true;
    for (int i = 0; i < SGL_ATT_COUNT; i++) f->att[i].type = GL_NONE;
    /* fbo 4.2.1/4.3.2: a new object's draw and read buffers are
     * COLOR_ATTACHMENT0. */
    f->draw_buffer = GL_COLOR_ATTACHMENT0;
    f->read_buffer = GL_COLOR_ATTACHMENT0;
    validate(f);
}

static void init_rb(sgl_renderbuffer *rb)
{
    rb->created = true;
    rb->internal_format = GL_RGBA; /* table 6.31 (fbo): initial GL_RENDERBUFFER_INTERNAL_FORMAT */
}

/* ---- framebuffer objects ---- */

/* Make f the draw and/or read framebuffer. The draw and read buffers are
 * state of each framebuffer (fbo 4.2.1): ctx->fragment keeps the bound
 * one's, so glGet and the pipeline see it; the outgoing one is saved. */
static void bind_fbo(sgl_context *ctx, bool draw, bool read, sgl_fbo *f)
{
    sgl_fbo_state *s = st(ctx);
    if (draw && s->draw != f) {
        GLenum *more = ctx->fragment.draw_buffers_more;
        if (s->draw) {
            s->draw->draw_buffer = ctx->fragment.draw_buffer;
            memcpy(s->draw->draw_buffers_more, more, sizeof(s->draw->draw_buffers_more));
            store_tex_depth(s->draw); /* what was drawn becomes the texture's */
        } else {
            s->winsys_draw_buffer = ctx->fragment.draw_buffer;
            memcpy(s->winsys_draw_buffers_more, more, sizeof(s->winsys_draw_buffers_more));
        }
        /* The texture may have changed while f was not bound. */
        if (f && f != s->read) forget_tex_copies(f);
        s->draw = f;
        ctx->fragment.draw_buffer = f ? f->draw_buffer : s->winsys_draw_buffer;
        memcpy(more, f ? f->draw_buffers_more : s->winsys_draw_buffers_more, sizeof(ctx->fragment.draw_buffers_more));
    }
    if (read && s->read != f) {
        if (f && f != s->draw) forget_tex_copies(f);
        if (s->read) s->read->read_buffer = ctx->fragment.read_buffer;
        else s->winsys_read_buffer = ctx->fragment.read_buffer;
        s->read = f;
        ctx->fragment.read_buffer = f ? f->read_buffer : s->winsys_read_buffer;
    }
    refresh(ctx);
    /* Framebuffer 0's front/back selection lives in its sgl_framebuffer. */
    sgl_apply_draw_read_buffers(ctx);
}

static void bind_framebuffer(GLenum target, GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!fb_target_ok(target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER or GL_READ_FRAMEBUFFER");
        return;
    }
    sgl_fbo *f = NULL;
    if (name) {
        sgl_fbo_state *s = st(ctx);
        f = sgl_name_map_find(&s->fbos, name);
        if (!f) {
            /* fbo 4.4.1: binding an unused name creates the object. */
            f = calloc(1, sizeof(*f));
            if (!f || sgl_name_map_set(&s->fbos, name, f) == (void *)-1) {
                free(f);
                sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a framebuffer object");
                return;
            }
            f->name = name;
        }
        if (!f->created) init_fbo(f);
    }
    bind_fbo(ctx, target != GL_READ_FRAMEBUFFER, target != GL_DRAW_FRAMEBUFFER, f);
}

SGL_EXPORT void GLAPIENTRY glBindFramebufferEXT(GLenum target, GLuint framebuffer) { bind_framebuffer(target, framebuffer); }
SGL_EXPORT void GLAPIENTRY glBindFramebuffer(GLenum target, GLuint framebuffer) { bind_framebuffer(target, framebuffer); }

static void gen_framebuffers(GLsizei n, GLuint *ids)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    gen_names(ctx, &st(ctx)->fbos, n, ids, true);
}

SGL_EXPORT void GLAPIENTRY glGenFramebuffersEXT(GLsizei n, GLuint *ids) { gen_framebuffers(n, ids); }
SGL_EXPORT void GLAPIENTRY glGenFramebuffers(GLsizei n, GLuint *ids) { gen_framebuffers(n, ids); }

static void delete_framebuffers(GLsizei n, const GLuint *ids)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    sgl_fbo_state *s = st(ctx);
    for (GLsizei i = 0; i < n; i++) {
        if (ids[i] == 0) continue;
        sgl_fbo *f = sgl_name_map_find(&s->fbos, ids[i]);
        if (!f) continue;
        /* fbo 4.4.1: deleting a bound framebuffer binds 0 in its place. */
        bind_fbo(ctx, s->draw == f, s->read == f, NULL);
        sgl_name_map_remove(&s->fbos, ids[i]);
        fbo_free(f);
    }
}

SGL_EXPORT void GLAPIENTRY glDeleteFramebuffersEXT(GLsizei n, const GLuint *ids) { delete_framebuffers(n, ids); }
SGL_EXPORT void GLAPIENTRY glDeleteFramebuffers(GLsizei n, const GLuint *ids) { delete_framebuffers(n, ids); }

static GLboolean is_framebuffer(GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    if (!name) return GL_FALSE;
    sgl_fbo *f = sgl_name_map_find(&st(ctx)->fbos, name);
    return f && f->created ? GL_TRUE : GL_FALSE;
}

SGL_EXPORT GLboolean GLAPIENTRY glIsFramebufferEXT(GLuint name) { return is_framebuffer(name); }
SGL_EXPORT GLboolean GLAPIENTRY glIsFramebuffer(GLuint name) { return is_framebuffer(name); }

static GLenum check_framebuffer_status(GLenum target)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    if (!fb_target_ok(target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a framebuffer target");
        return 0;
    }
    sgl_fbo *f = bound_to(ctx, target);
    if (!f) {
        /* The window system's framebuffer is complete; GL 3.0 4.4.4.2:
         * UNDEFINED when there is none (a surfaceless context). */
        const sgl_framebuffer *w = target == GL_READ_FRAMEBUFFER ? st(ctx)->winsys_read : st(ctx)->winsys_draw;
        return w ? GL_FRAMEBUFFER_COMPLETE : GL_FRAMEBUFFER_UNDEFINED;
    }
    /* Texture parameters (the base level, completeness) may have changed
     * since the last validation: redo it for what is bound. */
    refresh(ctx);
    return f->status;
}

SGL_EXPORT GLenum GLAPIENTRY glCheckFramebufferStatusEXT(GLenum target) { return check_framebuffer_status(target); }
SGL_EXPORT GLenum GLAPIENTRY glCheckFramebufferStatus(GLenum target) { return check_framebuffer_status(target); }

/* The attachment point(s) attachment names: first (and second for
 * DEPTH_STENCIL_ATTACHMENT). False and the error raised otherwise. */
static bool attachment_points(sgl_context *ctx, GLenum attachment, int *first, int *second)
{
    *second = -1;
    if (attachment >= GL_COLOR_ATTACHMENT0 && attachment <= GL_COLOR_ATTACHMENT15) {
        *first = color_index(attachment);
        if (*first < 0) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "COLOR_ATTACHMENTi beyond GL_MAX_COLOR_ATTACHMENTS");
            return false;
        }
        return true;
    }
    switch (attachment) {
    case GL_DEPTH_ATTACHMENT: *first = SGL_ATT_DEPTH; return true;
    case GL_STENCIL_ATTACHMENT: *first = SGL_ATT_STENCIL; return true;
    case GL_DEPTH_STENCIL_ATTACHMENT:
        if (SGL_FBO_ARB_RULES) {
            *first = SGL_ATT_DEPTH;
            *second = SGL_ATT_STENCIL;
            return true;
        }
        break;
    default: break;
    }
    sgl_error_why(ctx, GL_INVALID_ENUM, "attachment is not an attachment point");
    return false;
}

/* The framebuffer object bound to target for attaching or querying; NULL
 * with the error raised when target is bad or framebuffer 0 is bound. */
static sgl_fbo *target_fbo(sgl_context *ctx, GLenum target)
{
    if (!fb_target_ok(target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a framebuffer target");
        return NULL;
    }
    sgl_fbo *f = bound_to(ctx, target);
    if (!f) sgl_error_why(ctx, GL_INVALID_OPERATION, "framebuffer 0 is bound: it has no attachments to change");
    return f;
}

static int floor_log2(int v)
{
    int l = 0;
    while (v > 1) {
        v >>= 1;
        l++;
    }
    return l;
}

/* glFramebufferTexture{1,2,3}D (fbo 4.4.2.3); dims 1, 2 or 3; layer_api:
 * glFramebufferTextureLayer (no textarget, the object's own). */
static void framebuffer_texture(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level,
                                GLint zoffset, int dims)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_fbo *f = target_fbo(ctx, target);
    if (!f) return;
    int p, q;
    if (!attachment_points(ctx, attachment, &p, &q)) return;
    sgl_tex_object *o = NULL;
    if (texture) {
        bool is_face = textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
        bool known = textarget == GL_TEXTURE_1D || textarget == GL_TEXTURE_2D || textarget == GL_TEXTURE_3D || is_face ||
                     textarget == GL_TEXTURE_RECTANGLE_ARB;
        if (!known) {
            sgl_error_why(ctx, GL_INVALID_ENUM, "textarget is not a texture image target");
            return;
        }
        o = sgl_tex_lookup(ctx->shared, texture);
        if (!o || o->target == 0) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "texture names no texture object");
            return;
        }
        bool ok = dims == 1   ? textarget == GL_TEXTURE_1D && o->target == GL_TEXTURE_1D
                  : dims == 3 ? textarget == GL_TEXTURE_3D && o->target == GL_TEXTURE_3D
                              : (textarget == GL_TEXTURE_2D && o->target == GL_TEXTURE_2D) ||
                                    (is_face && o->target == GL_TEXTURE_CUBE_MAP) ||
                                    (textarget == GL_TEXTURE_RECTANGLE_ARB && o->target == GL_TEXTURE_RECTANGLE_ARB);
        if (!ok) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "textarget does not match the command or the texture's target");
            return;
        }
        int max_level = floor_log2(dims == 3 ? SGL_MAX_3D_TEXTURE_SIZE : SGL_MAX_TEXTURE_SIZE);
        if (o->target == GL_TEXTURE_RECTANGLE_ARB) max_level = 0; /* ARB_texture_rectangle: level 0 only */
        if (level < 0 || level > max_level) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "level is outside 0..log2(max texture size)");
            return;
        }
        if (dims == 3 && (zoffset < 0 || zoffset >= SGL_MAX_3D_TEXTURE_SIZE)) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "zoffset is outside 0..GL_MAX_3D_TEXTURE_SIZE-1");
            return;
        }
    }
    if ((p >= SGL_ATT_DEPTH || q >= SGL_ATT_DEPTH) && f == st(ctx)->draw) store_tex_depth(f);
    for (int k = 0; k < 2; k++) {
        int i = k ? q : p;
        if (i < 0) continue;
        sgl_fbo_attachment *a = &f->att[i];
        att_clear(a);
        if (o) {
            sgl_tex_ref(o); /* the attachment keeps the object alive (fbo 4.4.2.3) */
            a->type = GL_TEXTURE;
            a->tex = o;
            a->textarget = textarget;
            a->level = level;
            a->zoffset = dims == 3 ? zoffset : 0;
        }
    }
    refresh(ctx);
}

SGL_EXPORT void GLAPIENTRY glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget,
                                                     GLuint texture, GLint level)
{
    framebuffer_texture(target, attachment, textarget, texture, level, 0, 1);
}
SGL_EXPORT void GLAPIENTRY glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                  GLint level)
{
    framebuffer_texture(target, attachment, textarget, texture, level, 0, 1);
}
SGL_EXPORT void GLAPIENTRY glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget,
                                                     GLuint texture, GLint level)
{
    framebuffer_texture(target, attachment, textarget, texture, level, 0, 2);
}
SGL_EXPORT void GLAPIENTRY glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                  GLint level)
{
    framebuffer_texture(target, attachment, textarget, texture, level, 0, 2);
}
SGL_EXPORT void GLAPIENTRY glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget,
                                                     GLuint texture, GLint level, GLint zoffset)
{
    framebuffer_texture(target, attachment, textarget, texture, level, zoffset, 3);
}
SGL_EXPORT void GLAPIENTRY glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                                  GLint level, GLint zoffset)
{
    framebuffer_texture(target, attachment, textarget, texture, level, zoffset, 3);
}

/* ARB_framebuffer_object: a layer of a 3D texture (softgl has no array
 * textures); other targets are INVALID_OPERATION as for a mismatched
 * glFramebufferTexture3D. */
SGL_EXPORT void GLAPIENTRY glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level,
                                                     GLint layer)
{
    framebuffer_texture(target, attachment, GL_TEXTURE_3D, texture, level, layer, 3);
}

static void framebuffer_renderbuffer(GLenum target, GLenum attachment, GLenum rbtarget, GLuint renderbuffer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_fbo *f = target_fbo(ctx, target);
    if (!f) return;
    int p, q;
    if (!attachment_points(ctx, attachment, &p, &q)) return;
    if (rbtarget != GL_RENDERBUFFER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "renderbuffertarget is not GL_RENDERBUFFER");
        return;
    }
    sgl_renderbuffer *rb = NULL;
    if (renderbuffer) {
        rb = sgl_name_map_find(&st(ctx)->rbs, renderbuffer);
        if (!rb || !rb->created) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "renderbuffer names no renderbuffer object");
            return;
        }
    }
    if ((p >= SGL_ATT_DEPTH || q >= SGL_ATT_DEPTH) && f == st(ctx)->draw) store_tex_depth(f);
    for (int k = 0; k < 2; k++) {
        int i = k ? q : p;
        if (i < 0) continue;
        sgl_fbo_attachment *a = &f->att[i];
        att_clear(a);
        if (rb) {
            rb->refcount++;
            a->type = GL_RENDERBUFFER;
            a->rb = rb;
        }
    }
    refresh(ctx);
}

SGL_EXPORT void GLAPIENTRY glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum rbtarget,
                                                        GLuint renderbuffer)
{
    framebuffer_renderbuffer(target, attachment, rbtarget, renderbuffer);
}
SGL_EXPORT void GLAPIENTRY glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum rbtarget,
                                                     GLuint renderbuffer)
{
    framebuffer_renderbuffer(target, attachment, rbtarget, renderbuffer);
}

/* The format queries of glGetFramebufferAttachmentParameteriv (GL 3.0
 * 6.1.13, ARB_framebuffer_object) for an attached image at point p. */
static GLint att_format_query(const sgl_fbo_attachment *a, int p, GLenum pname)
{
    int bits[6] = {0, 0, 0, 0, 0, 0};
    bool srgb = false;
    if (a->type == GL_RENDERBUFFER) {
        memcpy(bits, a->rb->bits, sizeof(bits));
    } else {
        const sgl_tex_image *img = att_image(a);
        if (img && img->width > 0) {
            if (img->base_format == GL_DEPTH_COMPONENT) {
                bits[4] = img->depth_bits;
                bits[5] = img->stencil ? 8 : 0;
            } else {
                for (int i = 0; i < 4; i++) bits[i] = img->bits[i];
                if (img->base_format == GL_RGB) bits[3] = 0;
                srgb = img->srgb;
            }
        }
    }
    switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: return srgb ? GL_SRGB : GL_LINEAR;
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        /* Every stored format is unsigned normalised; stencil is an index. */
        return p == SGL_ATT_STENCIL ? GL_INDEX : GL_UNSIGNED_NORMALIZED;
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: return bits[0];
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: return bits[1];
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: return bits[2];
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: return bits[3];
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: return bits[4];
    default: return bits[5];
    }
}

/* glGetFramebufferAttachmentParameteriv with framebuffer 0 bound (GL 3.0
 * 6.1.13): its colour buffers, depth and stencil are FRAMEBUFFER_DEFAULT
 * images (NONE when the window system gave none). */
static void get_default_attachment_parameter(sgl_context *ctx, const sgl_framebuffer *fb, GLenum attachment,
                                             GLenum pname, GLint *params)
{
    bool there;
    switch (attachment) {
    case GL_FRONT_LEFT: there = fb != NULL; break;
    case GL_BACK_LEFT: there = fb && fb->double_buffered; break;
    case GL_FRONT_RIGHT: case GL_BACK_RIGHT: there = false; break; /* no stereo */
    case GL_DEPTH: there = fb && fb->depth_bits > 0; break;
    case GL_STENCIL: there = fb && fb->stencil_bits > 0; break;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "attachment is not a buffer of the default framebuffer");
        return;
    }
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) {
        *params = there ? GL_FRAMEBUFFER_DEFAULT : GL_NONE;
        return;
    }
    if (!there) {
        if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) *params = 0;
        else sgl_error_why(ctx, GL_INVALID_OPERATION, "the default framebuffer has no such buffer");
        return;
    }
    const bool color = attachment != GL_DEPTH && attachment != GL_STENCIL;
    switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: *params = color ? fb->red_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: *params = color ? fb->green_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: *params = color ? fb->blue_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: *params = color ? fb->alpha_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: *params = attachment == GL_DEPTH ? fb->depth_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *params = attachment == GL_STENCIL ? fb->stencil_bits : 0; break;
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        *params = attachment == GL_STENCIL ? GL_INDEX : GL_UNSIGNED_NORMALIZED;
        break;
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *params = GL_LINEAR; break;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a parameter of this buffer");
        break;
    }
}

static void get_attachment_parameter(GLenum target, GLenum attachment, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (fb_target_ok(target) && !bound_to(ctx, target)) {
        const sgl_fbo_state *s = st(ctx);
        get_default_attachment_parameter(ctx, target == GL_READ_FRAMEBUFFER ? s->winsys_read : s->winsys_draw,
                                         attachment, pname, params);
        return;
    }
    sgl_fbo *f = target_fbo(ctx, target);
    if (!f) return;
    int p, q;
    if (!attachment_points(ctx, attachment, &p, &q)) return;
    const sgl_fbo_attachment *a = &f->att[p];
    if (q >= 0) {
        const sgl_fbo_attachment *b = &f->att[q];
        if (a->type != b->type || a->rb != b->rb || a->tex != b->tex) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH and STENCIL attachments differ");
            return;
        }
    }
    switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: *params = (GLint)a->type; return;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
        /* GL 3.0 6.1.13: zero with no image attached. */
        *params = a->type == GL_NONE ? 0 : (GLint)(a->type == GL_RENDERBUFFER ? a->rb->name : a->tex->name);
        return;
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE:
        if (a->type == GL_NONE) break;
        /* GL 3.0 6.1.13: DEPTH_STENCIL_ATTACHMENT has no single type. */
        if (q >= 0 && pname == GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "DEPTH_STENCIL_ATTACHMENT has no single component type");
            return;
        }
        *params = att_format_query(a, p, pname);
        return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
        if (a->type != GL_TEXTURE) break;
        *params = a->level;
        return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
        if (a->type != GL_TEXTURE) break;
        *params = a->textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a->textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
                      ? (GLint)a->textarget
                      : 0;
        return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT:
        if (a->type != GL_TEXTURE) break;
        *params = a->zoffset;
        return;
    default: break;
    }
    /* GL 3.0 6.1.13: with no image attached every pname but the type and
     * name is INVALID_OPERATION; otherwise an unknown one INVALID_ENUM. */
    if (a->type == GL_NONE) sgl_error_why(ctx, GL_INVALID_OPERATION, "no image is attached there");
    else sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a parameter of this attachment");
}

SGL_EXPORT void GLAPIENTRY glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname,
                                                                    GLint *params)
{
    get_attachment_parameter(target, attachment, pname, params);
}
SGL_EXPORT void GLAPIENTRY glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname,
                                                                 GLint *params)
{
    get_attachment_parameter(target, attachment, pname, params);
}

/* ---- renderbuffers (fbo 4.4.2.1) ---- */

static void bind_renderbuffer(GLenum target, GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_RENDERBUFFER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_RENDERBUFFER");
        return;
    }
    sgl_fbo_state *s = st(ctx);
    sgl_renderbuffer *rb = NULL;
    if (name) {
        rb = sgl_name_map_find(&s->rbs, name);
        if (!rb) {
            rb = calloc(1, sizeof(*rb));
            if (!rb || sgl_name_map_set(&s->rbs, name, rb) == (void *)-1) {
                free(rb);
                sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a renderbuffer object");
                return;
            }
            rb->name = name;
            rb->refcount = 1;
        }
        if (!rb->created) init_rb(rb);
        rb->refcount++;
    }
    rb_unref(s->rb);
    s->rb = rb;
}

SGL_EXPORT void GLAPIENTRY glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) { bind_renderbuffer(target, renderbuffer); }
SGL_EXPORT void GLAPIENTRY glBindRenderbuffer(GLenum target, GLuint renderbuffer) { bind_renderbuffer(target, renderbuffer); }

static void gen_renderbuffers(GLsizei n, GLuint *ids)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    gen_names(ctx, &st(ctx)->rbs, n, ids, false);
}

SGL_EXPORT void GLAPIENTRY glGenRenderbuffersEXT(GLsizei n, GLuint *ids) { gen_renderbuffers(n, ids); }
SGL_EXPORT void GLAPIENTRY glGenRenderbuffers(GLsizei n, GLuint *ids) { gen_renderbuffers(n, ids); }

static void detach_rb(sgl_fbo *f, const sgl_renderbuffer *rb)
{
    if (!f) return;
    store_tex_depth(f); /* a copy of rb's depth or stencil goes back first */
    for (int i = 0; i < SGL_ATT_COUNT; i++)
        if (f->att[i].type == GL_RENDERBUFFER && f->att[i].rb == rb) att_clear(&f->att[i]);
}

static void delete_renderbuffers(GLsizei n, const GLuint *ids)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    sgl_fbo_state *s = st(ctx);
    for (GLsizei i = 0; i < n; i++) {
        if (ids[i] == 0) continue;
        sgl_renderbuffer *rb = sgl_name_map_find(&s->rbs, ids[i]);
        if (!rb) continue;
        /* fbo 4.4.2.1: a bound renderbuffer reverts to 0, and the image is
         * detached from the bound framebuffer (only: others keep it). */
        if (s->rb == rb) {
            s->rb = NULL;
            rb_unref(rb);
        }
        detach_rb(s->draw, rb);
        detach_rb(s->read, rb);
        sgl_name_map_remove(&s->rbs, ids[i]);
        rb->name = 0;
        rb_unref(rb);
    }
    refresh(ctx);
}

SGL_EXPORT void GLAPIENTRY glDeleteRenderbuffersEXT(GLsizei n, const GLuint *ids) { delete_renderbuffers(n, ids); }
SGL_EXPORT void GLAPIENTRY glDeleteRenderbuffers(GLsizei n, const GLuint *ids) { delete_renderbuffers(n, ids); }

static GLboolean is_renderbuffer(GLuint name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    if (!name) return GL_FALSE;
    sgl_renderbuffer *rb = sgl_name_map_find(&st(ctx)->rbs, name);
    return rb && rb->created ? GL_TRUE : GL_FALSE;
}

SGL_EXPORT GLboolean GLAPIENTRY glIsRenderbufferEXT(GLuint name) { return is_renderbuffer(name); }
SGL_EXPORT GLboolean GLAPIENTRY glIsRenderbuffer(GLuint name) { return is_renderbuffer(name); }

/* How an internal format is stored: kind, colour format, depth bits;
 * K_NONE for formats RenderbufferStorage does not take (fbo 4.4.2.1:
 * colour-, depth- or stencil-renderable: RGB, RGBA, DEPTH_COMPONENT,
 * STENCIL_INDEX; EXT_packed_depth_stencil adds DEPTH_STENCIL). */
static int rb_format(GLenum f, sgl_pixel_format *fmt, int *depth_bits)
{
    *fmt = SGL_FMT_RGBA8;
    *depth_bits = 0;
    switch (f) {
    case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8:
    case GL_RGB10: case GL_RGB12: case GL_RGB16:
        *fmt = SGL_FMT_RGBX8;
        return K_COLOR;
    case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8:
    case GL_RGB10_A2: case GL_RGBA12: case GL_RGBA16:
        return K_COLOR;
    case GL_DEPTH_COMPONENT16: *depth_bits = 16; return K_DEPTH;
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24: *depth_bits = 24; return K_DEPTH;
    case GL_DEPTH_COMPONENT32: *depth_bits = 32; return K_DEPTH;
    case GL_STENCIL_INDEX: case GL_STENCIL_INDEX1: case GL_STENCIL_INDEX4: case GL_STENCIL_INDEX8:
    case GL_STENCIL_INDEX16:
        return K_STENCIL;
    case GL_DEPTH_STENCIL:
    case GL_DEPTH24_STENCIL8: *depth_bits = 24; return K_DS;
    /* ARB_framebuffer_object's colour-renderable ALPHA, LUMINANCE,
     * LUMINANCE_ALPHA and INTENSITY: accepted, but softgl has no colour
     * buffer of those formats, so a framebuffer with one is UNSUPPORTED
     * (GL 3.0 4.4.4.2 leaves that to the implementation). */
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
    case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
        return K_UNSUPPORTED_COLOR;
    default: return K_NONE;
    }
}

static void renderbuffer_storage(GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_RENDERBUFFER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_RENDERBUFFER");
        return;
    }
    sgl_pixel_format fmt;
    int depth_bits;
    int kind = rb_format(internalformat, &fmt, &depth_bits);
    if (kind == K_NONE) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "internalformat is not colour-, depth- or stencil-renderable");
        return;
    }
    if (width < 0 || height < 0 || width > SGL_MAX_RENDERBUFFER_SIZE || height > SGL_MAX_RENDERBUFFER_SIZE) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative or above GL_MAX_RENDERBUFFER_SIZE");
        return;
    }
    if (samples < 0 || samples > SGL_SAMPLES) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "samples is negative or above GL_MAX_SAMPLES (4)");
        return;
    }
    sgl_fbo_state *s = st(ctx);
    sgl_renderbuffer *rb = s->rb;
    if (!rb) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "renderbuffer 0 is bound");
        return;
    }
    /* Copies of its old image in the bound framebuffers go back first and
     * are reloaded from the new one. */
    if (s->draw) store_tex_depth(s->draw);
    if (s->read) forget_tex_copies(s->read);
    rb_release(rb);
    memset(rb->bits, 0, sizeof(rb->bits));
    rb->width = rb->height = 0;
    rb->internal_format = internalformat;
    rb->unsupported = kind == K_UNSUPPORTED_COLOR;
    size_t n = (size_t)width * (size_t)height;
    bool ok = true;
    if (n > 0) {
        if (kind & K_COLOR) {
            int bpp = sgl_pixel_format_bytes(fmt);
            rb->color_mem = calloc(n, (size_t)bpp);
            ok = rb->color_mem != NULL;
            if (ok) sgl_colorbuf_init(&rb->color, rb->color_mem, width, height, (ptrdiff_t)width * bpp, fmt, true);
            rb->bits[0] = rb->bits[1] = rb->bits[2] = 8;
            rb->bits[3] = fmt == SGL_FMT_RGBX8 ? 0 : 8;
        }
        if (kind & K_DEPTH) {
            rb->depth = calloc(n, sizeof(uint32_t));
            ok = ok && rb->depth;
            rb->bits[4] = depth_bits;
        }
        if (kind & K_STENCIL) {
            rb->stencil = calloc(n, 1);
            ok = ok && rb->stencil;
            rb->bits[5] = 8;
        }
        if (ok && samples > 0) {
            /* EXT_framebuffer_multisample: at least `samples` samples --
             * softgl's one count, SGL_SAMPLES -- beside the resolved image. */
            sgl_framebuffer tmp;
            memset(&tmp, 0, sizeof(tmp));
            tmp.width = width;
            tmp.height = height;
            if (rb->color_mem) tmp.color[0] = rb->color;
            tmp.depth = rb->depth;
            tmp.stencil = rb->stencil;
            ok = sgl_samples_alloc(&tmp);
            rb->ms = tmp.ms;
            rb->samples = ok ? SGL_SAMPLES : 0;
        }
        if (!ok) {
            rb_release(rb);
            memset(rb->bits, 0, sizeof(rb->bits));
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the renderbuffer's image");
        } else {
            rb->width = width;
            rb->height = height;
        }
    }
    refresh(ctx);
}

SGL_EXPORT void GLAPIENTRY glRenderbufferStorageEXT(GLenum target, GLenum internalformat, GLsizei width,
                                                    GLsizei height)
{
    renderbuffer_storage(target, 0, internalformat, width, height);
}
SGL_EXPORT void GLAPIENTRY glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width, GLsizei height)
{
    renderbuffer_storage(target, 0, internalformat, width, height);
}
/* ARB_framebuffer_object and EXT_framebuffer_multisample (GL 3.0 4.4.2.1:
 * samples above GL_MAX_SAMPLES is INVALID_VALUE). */
SGL_EXPORT void GLAPIENTRY glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalformat,
                                                            GLsizei width, GLsizei height)
{
    renderbuffer_storage(target, samples, internalformat, width, height);
}
SGL_EXPORT void GLAPIENTRY glRenderbufferStorageMultisampleEXT(GLenum target, GLsizei samples, GLenum internalformat,
                                                               GLsizei width, GLsizei height)
{
    renderbuffer_storage(target, samples, internalformat, width, height);
}

static void get_renderbuffer_parameter(GLenum target, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_RENDERBUFFER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_RENDERBUFFER");
        return;
    }
    const sgl_renderbuffer *rb = st(ctx)->rb;
    int v;
    switch (pname) {
    case GL_RENDERBUFFER_WIDTH: v = 0; break;
    case GL_RENDERBUFFER_HEIGHT: v = 1; break;
    case GL_RENDERBUFFER_INTERNAL_FORMAT: v = 2; break;
    case GL_RENDERBUFFER_RED_SIZE: v = 3; break;
    case GL_RENDERBUFFER_GREEN_SIZE: v = 4; break;
    case GL_RENDERBUFFER_BLUE_SIZE: v = 5; break;
    case GL_RENDERBUFFER_ALPHA_SIZE: v = 6; break;
    case GL_RENDERBUFFER_DEPTH_SIZE: v = 7; break;
    case GL_RENDERBUFFER_STENCIL_SIZE: v = 8; break;
    case GL_RENDERBUFFER_SAMPLES: v = 9; break;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a renderbuffer parameter");
        return;
    }
    if (!rb) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "renderbuffer 0 is bound");
        return;
    }
    switch (v) {
    case 0: *params = rb->width; break;
    case 1: *params = rb->height; break;
    case 2: *params = (GLint)rb->internal_format; break;
    case 9: *params = rb->samples; break;
    default: *params = rb->width ? rb->bits[v - 3] : 0; break;
    }
}

SGL_EXPORT void GLAPIENTRY glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint *params)
{
    get_renderbuffer_parameter(target, pname, params);
}
SGL_EXPORT void GLAPIENTRY glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint *params)
{
    get_renderbuffer_parameter(target, pname, params);
}

/* ---- glGenerateMipmap (fbo 3.8.8) ---- */

static void generate_mipmap(GLenum target)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int t = sgl_tex_target_index(target);
    if (t < 0 || t == SGL_TEX_RECT) { /* rectangle textures have no mipmaps */
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a mipmapped texture target");
        return;
    }
    sgl_tex_object *o = sgl_tex_bound(ctx, ctx->active_texture, t);
    if (!o) return;
    for (int face = 0; face < o->faces; face++) sgl_tex_generate_mipmap(o, face);
    o->dirty = true;
}

SGL_EXPORT void GLAPIENTRY glGenerateMipmapEXT(GLenum target) { generate_mipmap(target); }
SGL_EXPORT void GLAPIENTRY glGenerateMipmap(GLenum target) { generate_mipmap(target); }

/* ---- glBlitFramebuffer (EXT_framebuffer_blit 4.3.2) ---- */

/* Map destination pixel centre d (in [d0, d1)) to a source coordinate. */
static double blit_src(int d, int d0, int d1, int s0, int s1)
{
    return s0 + ((d + 0.5) - d0) * (double)(s1 - s0) / (double)(d1 - d0);
}

static void blit(sgl_context *ctx, GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1,
                 GLint dy1, GLbitfield mask, GLenum filter)
{
    sgl_bins_flush(ctx);
    /* The order of the checks is Mesa's (the spec gives none). */
    if (!sgl_fbo_check_draw(ctx) || !sgl_fbo_check_read(ctx)) return;
    if (filter != GL_NEAREST && filter != GL_LINEAR) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "filter is not GL_NEAREST or GL_LINEAR");
        return;
    }
    if (mask & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "mask has bits other than COLOR, DEPTH and STENCIL");
        return;
    }
    if (filter == GL_LINEAR && (mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "depth and stencil blits take GL_NEAREST only");
        return;
    }
    const sgl_framebuffer *src = ctx->read_fb;
    sgl_framebuffer *dst = ctx->draw_fb;
    if (!src || !dst) return;
    if ((mask & GL_DEPTH_BUFFER_BIT) && src->depth && dst->depth && src->depth_bits != dst->depth_bits) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the depth buffers' formats differ");
        return;
    }
    /* GL 3.0 spec 4.3.3 (EXT_framebuffer_multisample): with samples on
     * either side the rectangles must have the same size; a multisample
     * source is read resolved. */
    if ((src->ms || dst->ms) && (sx1 - sx0 != dx1 - dx0 || sy1 - sy0 != dy1 - dy0)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "a multisample blit must not scale or flip");
        return;
    }
    if (dx0 == dx1 || dy0 == dy1 || sx0 == sx1 || sy0 == sy1) return;
    /* Only the scissor test (and pixel ownership) apply to a blit. */
    sgl_rect r = sgl_fragment_bounds(ctx);
    int x0 = SGL_MAX(r.x0, SGL_MIN(dx0, dx1)), x1 = SGL_MIN(r.x1, SGL_MAX(dx0, dx1));
    int y0 = SGL_MAX(r.y0, SGL_MIN(dy0, dy1)), y1 = SGL_MIN(r.y1, SGL_MAX(dy0, dy1));
    if (x0 >= x1 || y0 >= y1) return;
    const bool all[4] = {true, true, true, true};
    const sgl_colorbuf *scb = src->read_index >= 0 ? &src->color[src->read_index] : NULL;
    /* Every draw buffer of the destination (GL 3.0 spec 4.3.3). */
    const sgl_colorbuf *targets[SGL_FB_MAX_DRAW_BUFFERS + 1];
    const int ntargets = sgl_fb_draw_targets(dst, targets);
    bool color = (mask & GL_COLOR_BUFFER_BIT) && scb && scb->base && ntargets > 0;
    bool depth = (mask & GL_DEPTH_BUFFER_BIT) && src->depth && dst->depth;
    bool stencil = (mask & GL_STENCIL_BUFFER_BIT) && src->stencil && dst->stencil;
    /* Overlapping rectangles of one buffer give undefined results
     * (EXT_framebuffer_blit 4.3.2); pixels are read and written in place. */
    for (int y = y0; y < y1; y++) {
        double fy = blit_src(y, dy0, dy1, sy0, sy1);
        for (int x = x0; x < x1; x++) {
            double fx = blit_src(x, dx0, dx1, sx0, sx1);
            int ix = (int)floor(fx), iy = (int)floor(fy);
            bool inside = ix >= 0 && iy >= 0 && ix < src->width && iy < src->height;
            if (color) {
                float c[4];
                bool have = inside;
                if (filter == GL_LINEAR) {
                    /* Bilinear between the four nearest texel centres,
                     * clamped to the source image's edge. */
                    double u = fx - 0.5, v = fy - 0.5;
                    int i0 = (int)floor(u), j0 = (int)floor(v);
                    float a = (float)(u - i0), b = (float)(v - j0);
                    if (inside) {
                        float t[4][4];
                        for (int k = 0; k < 4; k++) {
                            int ii = SGL_CLAMP(i0 + (k & 1), 0, src->width - 1);
                            int jj = SGL_CLAMP(j0 + (k >> 1), 0, src->height - 1);
                            sgl_colorbuf_read(scb, ii, jj, t[k]);
                        }
                        for (int ch = 0; ch < 4; ch++)
                            c[ch] = (1 - a) * (1 - b) * t[0][ch] + a * (1 - b) * t[1][ch] + (1 - a) * b * t[2][ch] +
                                    a * b * t[3][ch];
                    }
                } else if (inside) {
                    sgl_colorbuf_read(scb, ix, iy, c);
                }
                if (have)
                    for (int k = 0; k < ntargets; k++) sgl_colorbuf_write(targets[k], x, y, c, all);
            }
            if (!inside) continue;
            size_t si = (size_t)iy * (size_t)src->width + (size_t)ix, di = (size_t)y * (size_t)dst->width + (size_t)x;
            if (depth) dst->depth[di] = src->depth[si];
            if (stencil) dst->stencil[di] = src->stencil[si];
        }
    }
    /* Into a multisample framebuffer: every sample gets the value. */
    sgl_samples_broadcast(dst, x0, y0, x1, y1, (color ? SGL_SAMPLES_COLOR : 0) | (depth ? SGL_SAMPLES_DEPTH : 0) |
                                                   (stencil ? SGL_SAMPLES_STENCIL : 0));
}

SGL_API(glBlitFramebufferEXT)(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0,
                              GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blit(ctx, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter);
}

SGL_API(glBlitFramebuffer)(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0,
                           GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blit(ctx, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter);
}
