/* EGL surfaces (EGL 1.5 §3.5) and what is done to them: window and pixmap
 * surfaces are GLX drawables of the config's X visual (their XImage
 * colour buffers, presentation, resize and swap are glx_drawable.c,
 * glx_present.c and glx_swap.c's), pbuffers are softgl memory on every
 * platform; eglQuerySurface, eglSurfaceAttrib, eglSwapBuffers (§3.10.1),
 * eglSwapInterval (§3.10.3), eglCopyBuffers (§3.10.2), and the
 * render-to-texture calls (§3.6), which no config supports. A surface
 * destroyed while current lives until it is released (§3.5.5). */
#include "winsys/egl/egl_internal.h"
#include "state/context.h"
#include "trace/trace.h"
#include "raster/bins.h"
#include "fb/sample_store.h"

#include <stdlib.h>
#include <string.h>

#pragma weak glFlush

static void surface_free(sgl_egl_surface *s)
{
    if (s->drawable) {
        sgl_glx_drawable *dr = s->drawable;
        /* Still known to its X connection (no XCloseDisplay since): take
         * it off the connection's list and drop the "alive" reference;
         * then the surface's own. */
        if (dr->disp) {
            sgl_glx_drawable_unlink(dr);
            sgl_glx_drawable_release(dr);
        }
        sgl_glx_drawable_release(dr);
    } else {
        sgl_bins_flush_current(); /* binned drawing may point at this memory (raster/bins.h) */
        sgl_framebuffer_free_ancillary(&s->own_fb);
        free(s->color_memory);
    }
    free(s);
}

void sgl_egl_surface_unref(sgl_egl_surface *s)
{
    if (s && --s->refcount == 0) surface_free(s);
}

static void unlink_surface(sgl_egl_surface *s)
{
    sgl_egl_surface **p = &s->disp->surfaces;
    while (*p && *p != s) p = &(*p)->next;
    if (*p) *p = s->next;
    s->next = NULL;
}

void sgl_egl_surfaces_terminate(sgl_egl_display *d)
{
    while (d->surfaces) {
        sgl_egl_surface *s = d->surfaces;
        unlink_surface(s);
        sgl_egl_surface_unref(s);
    }
}

static sgl_egl_surface *surface_new(sgl_egl_display *d, EGLint type, const sgl_egl_config *c)
{
    sgl_egl_surface *s = calloc(1, sizeof(*s));
    if (!s) return NULL;
    s->disp = d;
    s->type = type;
    s->config = c;
    s->refcount = 1;
    s->render_buffer = type == EGL_PIXMAP_BIT ? EGL_SINGLE_BUFFER : EGL_BACK_BUFFER;
    s->swap_behavior = EGL_BUFFER_DESTROYED;
    s->texture_format = EGL_NO_TEXTURE;
    s->texture_target = EGL_NO_TEXTURE;
    s->multisample_resolve = EGL_MULTISAMPLE_RESOLVE_DEFAULT;
    s->gl_colorspace = EGL_GL_COLORSPACE_LINEAR;
    return s;
}

static void link_surface(sgl_egl_surface *s)
{
    s->next = s->disp->surfaces;
    s->disp->surfaces = s;
}

/* The creation attributes of §3.5.1-3.5.4, read into s. type says which
 * are allowed for this kind of surface. Returns EGL_SUCCESS or the error. */
static EGLint read_attribs(sgl_egl_surface *s, const EGLAttrib *attribs, EGLint *width, EGLint *height)
{
    for (const EGLAttrib *a = attribs; a && a[0] != EGL_NONE; a += 2) {
        EGLAttrib v = a[1];
        switch (a[0]) {
        case EGL_GL_COLORSPACE:
            /* Only linear colour buffers (no sRGB-capable configs). */
            if (v == EGL_GL_COLORSPACE_SRGB) return EGL_BAD_MATCH;
            if (v != EGL_GL_COLORSPACE_LINEAR) return EGL_BAD_ATTRIBUTE;
            break;
        case EGL_VG_COLORSPACE:
            /* OpenVG attributes: valid names, but no config is OpenVG
             * renderable, so only their defaults can be met. */
            if (v == EGL_VG_COLORSPACE_sRGB) return EGL_BAD_MATCH;
            if (v != EGL_VG_COLORSPACE_LINEAR) return EGL_BAD_ATTRIBUTE;
            break;
        case EGL_VG_ALPHA_FORMAT:
            if (v == EGL_VG_ALPHA_FORMAT_PRE) return EGL_BAD_MATCH;
            if (v != EGL_VG_ALPHA_FORMAT_NONPRE) return EGL_BAD_ATTRIBUTE;
            break;
        case EGL_RENDER_BUFFER:
            if (s->type != EGL_WINDOW_BIT) return EGL_BAD_ATTRIBUTE;
            if (v != EGL_BACK_BUFFER && v != EGL_SINGLE_BUFFER) return EGL_BAD_ATTRIBUTE;
            s->render_buffer = (EGLint)v;
            break;
        case EGL_WIDTH:
        case EGL_HEIGHT:
            if (s->type != EGL_PBUFFER_BIT) return EGL_BAD_ATTRIBUTE;
            /* §3.5.2: "EGL_BAD_PARAMETER if width or height is negative" */
            if (v < 0) return EGL_BAD_PARAMETER;
            *(a[0] == EGL_WIDTH ? width : height) = (EGLint)v;
            break;
        case EGL_LARGEST_PBUFFER:
            if (s->type != EGL_PBUFFER_BIT) return EGL_BAD_ATTRIBUTE;
            s->largest_pbuffer = v ? EGL_TRUE : EGL_FALSE;
            break;
        case EGL_TEXTURE_FORMAT:
            if (s->type != EGL_PBUFFER_BIT) return EGL_BAD_ATTRIBUTE;
            if (v != EGL_NO_TEXTURE && v != EGL_TEXTURE_RGB && v != EGL_TEXTURE_RGBA) return EGL_BAD_ATTRIBUTE;
            s->texture_format = (EGLint)v;
            break;
        case EGL_TEXTURE_TARGET:
            if (s->type != EGL_PBUFFER_BIT) return EGL_BAD_ATTRIBUTE;
            if (v != EGL_NO_TEXTURE && v != EGL_TEXTURE_2D) return EGL_BAD_ATTRIBUTE;
            s->texture_target = (EGLint)v;
            break;
        case EGL_MIPMAP_TEXTURE:
            if (s->type != EGL_PBUFFER_BIT) return EGL_BAD_ATTRIBUTE;
            s->mipmap_texture = v ? EGL_TRUE : EGL_FALSE;
            break;
        default:
            return EGL_BAD_ATTRIBUTE;
        }
    }
    /* §3.5.2: a texture format without a target or the reverse is
     * EGL_BAD_MATCH, and so is any texture format: no config has
     * EGL_BIND_TO_TEXTURE_RGB(A). */
    if ((s->texture_format == EGL_NO_TEXTURE) != (s->texture_target == EGL_NO_TEXTURE)) return EGL_BAD_MATCH;
    if (s->texture_format != EGL_NO_TEXTURE) return EGL_BAD_MATCH;
    return EGL_SUCCESS;
}

/* The EGLint attribute lists of the EGL 1.4 calls and the EXT platform
 * calls, as EGLAttrib (EGL 1.5 §3.5.1). */
static EGLAttrib *widen(const EGLint *attribs, bool *ok)
{
    *ok = true;
    if (!attribs) return NULL;
    size_t n = 0;
    while (attribs[n] != EGL_NONE) n += 2;
    EGLAttrib *w = malloc((n + 1) * sizeof(*w));
    if (!w) {
        *ok = false;
        return NULL;
    }
    for (size_t i = 0; i < n; i++) w[i] = attribs[i];
    w[n] = EGL_NONE;
    return w;
}

static bool has_surface_for(const sgl_egl_display *d, EGLNativeWindowType native)
{
    for (const sgl_egl_surface *s = d->surfaces; s; s = s->next)
        if (s->type != EGL_PBUFFER_BIT && s->native == native) return true;
    return false;
}

/* Window and pixmap surfaces: a GLX drawable of the config's visual. */
/* The config g rendered as it is (buffers, alpha) and shown through the
 * window's visual w of the same pixel layout but another X depth. */
static sgl_glx_config presented_through(const sgl_glx_config *g, const sgl_glx_config *w)
{
    sgl_glx_config c = *g;
    c.visualid = w->visualid;
    c.visual_class = w->visual_class;
    c.depth = w->depth;
    c.bits_per_pixel = w->bits_per_pixel;
    return c;
}

static EGLSurface create_native(EGLDisplay dpy, EGLConfig config, XID native, const EGLAttrib *attribs, EGLint type)
{
    const EGLint bad_native = type == EGL_WINDOW_BIT ? EGL_BAD_NATIVE_WINDOW : EGL_BAD_NATIVE_PIXMAP;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) return EGL_NO_SURFACE;
    /* EGL_MESA_platform_surfaceless (and the device platform alike): no
     * native windows or pixmaps exist, so every one is invalid, whatever
     * the config. */
    if (d->platform != EGL_PLATFORM_X11_KHR) return sgl_egl_fail(bad_native, EGL_NO_SURFACE);
    const sgl_egl_config *c = sgl_egl_config_check(d, config);
    if (!c) return sgl_egl_fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
    sgl_egl_surface *s = surface_new(d, type, c);
    if (!s) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    EGLint w = 0, h = 0;
    EGLint err = read_attribs(s, attribs, &w, &h);
    /* "config does not support rendering to windows/pixmaps" */
    if (err == EGL_SUCCESS && (!(c->surface_types & type) || !c->has_glx)) err = EGL_BAD_MATCH;
    if (err == EGL_SUCCESS && has_surface_for(d, native)) err = EGL_BAD_ALLOC; /* §3.5.1 */
    Window root;
    int x, y;
    unsigned uw = 0, uh = 0, border, depth = 0;
    XWindowAttributes wa;
    if (err == EGL_SUCCESS) {
        /* The native object must exist (a destroyed window is
         * EGL_BAD_NATIVE_WINDOW) and be of the config's visual or pixel
         * layout (EGL_BAD_MATCH). */
        sgl_glx_trap_begin(d->dpy);
        Status ok = native != None && XGetGeometry(d->dpy, native, &root, &x, &y, &uw, &uh, &border, &depth);
        if (ok && type == EGL_WINDOW_BIT) ok = XGetWindowAttributes(d->dpy, native, &wa);
        int xerr = sgl_glx_trap_end(d->dpy);
        if (!ok || xerr) err = bad_native;
    }
    const sgl_glx_config *g = NULL;
    sgl_glx_config window_config = {0};
    /* GLX's bookkeeping of the connection, looked up afresh: it goes with
     * the client's XCloseDisplay and comes back with the next use. */
    sgl_glx_display *glx = err == EGL_SUCCESS ? sgl_glx_display_get(d->dpy) : NULL;
    if (err == EGL_SUCCESS && !glx) err = EGL_BAD_ALLOC;
    if (err == EGL_SUCCESS) {
        g = type == EGL_PIXMAP_BIT || s->render_buffer == EGL_SINGLE_BUFFER ? &c->glx_single : &c->glx_double;
        /* A pixmap must have the config's depth. A window of another
         * visual is taken when softgl stores that visual's pixels in the
         * same layout and the window shows no more than the config has: a
         * config with alpha on a depth-24 window (the root-visual window of
         * `xscreensaver -root`, which Mesa also accepts) renders with alpha
         * and presents the colour; a config without alpha on a depth-32
         * window is EGL_BAD_MATCH (EGL 1.5 §3.5.1). */
        if (type == EGL_PIXMAP_BIT && (int)depth != g->depth) err = EGL_BAD_MATCH;
        if (err == EGL_SUCCESS && type == EGL_WINDOW_BIT && XVisualIDFromVisual(wa.visual) != g->visualid) {
            const sgl_glx_config *wc = sgl_glx_config_for_visual(glx, XScreenNumberOfScreen(wa.screen),
                                                                 XVisualIDFromVisual(wa.visual));
            if (!wc || wc->format != g->format || wc->depth > g->depth) err = EGL_BAD_MATCH;
            else if (wc->depth != g->depth) window_config = presented_through(g, wc);
        }
    }
    if (err == EGL_SUCCESS) {
        const sgl_glx_config *dc = window_config.visualid ? &window_config : g;
        s->drawable = sgl_glx_drawable_create(glx, native, native,
                                              type == EGL_WINDOW_BIT ? SGL_GLX_WINDOW : SGL_GLX_PIXMAP, dc,
                                              (int)uw, (int)uh);
        if (!s->drawable) err = EGL_BAD_ALLOC;
        else if (dc == &window_config) {
            s->drawable->window_config = window_config;
            s->drawable->config = &s->drawable->window_config;
        }
    }
    if (err != EGL_SUCCESS) {
        free(s);
        return sgl_egl_fail(err, EGL_NO_SURFACE);
    }
    if (type == EGL_WINDOW_BIT) s->drawable->visual = wa.visual;
    s->drawable->refcount++; /* the surface's reference, beside the X connection's */
    s->fb = &s->drawable->fb;
    s->native = native;
    link_surface(s);
    return sgl_egl_ok((EGLSurface)s);
}

static EGLSurface locked_native(EGLDisplay dpy, EGLConfig config, XID native, const EGLAttrib *attribs, EGLint type)
{
    sgl_egl_lock();
    EGLSurface r = create_native(dpy, config, native, attribs, type);
    sgl_egl_unlock();
    return r;
}

static EGLSurface locked_native_i(EGLDisplay dpy, EGLConfig config, XID native, const EGLint *attribs, EGLint type)
{
    bool ok;
    EGLAttrib *w = widen(attribs, &ok);
    if (!ok) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    EGLSurface r = locked_native(dpy, config, native, w, type);
    free(w);
    return r;
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config, EGLNativeWindowType win,
                                                         const EGLint *attrib_list)
{
    return locked_native_i(dpy, config, win, attrib_list, EGL_WINDOW_BIT);
}

/* EGL_KHR_platform_x11: "native_window must point to a Window". */
SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePlatformWindowSurface(EGLDisplay dpy, EGLConfig config,
                                                                 void *native_window, const EGLAttrib *attrib_list)
{
    return locked_native(dpy, config, native_window ? *(Window *)native_window : None, attrib_list, EGL_WINDOW_BIT);
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePlatformWindowSurfaceEXT(EGLDisplay dpy, EGLConfig config,
                                                                    void *native_window, const EGLint *attrib_list)
{
    return locked_native_i(dpy, config, native_window ? *(Window *)native_window : None, attrib_list,
                           EGL_WINDOW_BIT);
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePixmapSurface(EGLDisplay dpy, EGLConfig config, EGLNativePixmapType pixmap,
                                                         const EGLint *attrib_list)
{
    return locked_native_i(dpy, config, pixmap, attrib_list, EGL_PIXMAP_BIT);
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePlatformPixmapSurface(EGLDisplay dpy, EGLConfig config,
                                                                 void *native_pixmap, const EGLAttrib *attrib_list)
{
    return locked_native(dpy, config, native_pixmap ? *(Pixmap *)native_pixmap : None, attrib_list, EGL_PIXMAP_BIT);
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePlatformPixmapSurfaceEXT(EGLDisplay dpy, EGLConfig config,
                                                                    void *native_pixmap, const EGLint *attrib_list)
{
    return locked_native_i(dpy, config, native_pixmap ? *(Pixmap *)native_pixmap : None, attrib_list,
                           EGL_PIXMAP_BIT);
}

/* A pbuffer's colour buffers: front and back in the config's layout,
 * stored top-down like an XImage (so eglCopyBuffers can send them as one),
 * back first as a window surface's are. */
static bool pbuffer_alloc(sgl_egl_surface *s, int w, int h)
{
    const sgl_egl_config *c = s->config;
    int bpp = sgl_pixel_format_bytes(c->format);
    int aw = SGL_MAX(w, 1), ah = SGL_MAX(h, 1);
    size_t bpl = ((size_t)aw * (size_t)bpp + 3) & ~(size_t)3;
    s->color_memory = calloc(2, bpl * (size_t)ah);
    if (!s->color_memory) return false;
    sgl_framebuffer *fb = &s->own_fb;
    for (int i = 0; i < 2; i++)
        sgl_colorbuf_init(&fb->color[i], (uint8_t *)s->color_memory + (size_t)i * bpl * (size_t)ah, aw, ah,
                          (ptrdiff_t)bpl, c->format, false);
    if (!sgl_framebuffer_alloc_ancillary(fb, aw, ah, c->depth, c->stencil, 0)) {
        free(s->color_memory);
        s->color_memory = NULL;
        return false;
    }
    /* A pbuffer renders to its back buffer (§3.5.2: EGL_RENDER_BUFFER is
     * EGL_BACK_BUFFER), as GL_DRAW_BUFFER GL_BACK on Mesa. */
    fb->double_buffered = true;
    fb->draw_index = fb->read_index = SGL_FB_BACK;
    fb->width = w;
    fb->height = h;
    fb->red_bits = c->red;
    fb->green_bits = c->green;
    fb->blue_bits = c->blue;
    fb->alpha_bits = c->alpha;
    if (c->samples && !sgl_samples_alloc(fb)) {
        sgl_framebuffer_free_ancillary(fb);
        free(s->color_memory);
        s->color_memory = NULL;
        return false;
    }
    s->fb = fb;
    return true;
}

static EGLSurface create_pbuffer(EGLDisplay dpy, EGLConfig config, const EGLAttrib *attribs)
{
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) return EGL_NO_SURFACE;
    const sgl_egl_config *c = sgl_egl_config_check(d, config);
    if (!c) return sgl_egl_fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
    sgl_egl_surface *s = surface_new(d, EGL_PBUFFER_BIT, c);
    if (!s) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    EGLint w = 0, h = 0;
    EGLint err = read_attribs(s, attribs, &w, &h);
    if (err == EGL_SUCCESS && !(c->surface_types & EGL_PBUFFER_BIT)) err = EGL_BAD_MATCH;
    if (err == EGL_SUCCESS && (w > SGL_MAX_VIEWPORT || h > SGL_MAX_VIEWPORT)) {
        /* EGL_LARGEST_PBUFFER: "the largest available pbuffer" instead of
         * failing; otherwise there are not the resources (§3.5.2). */
        if (s->largest_pbuffer) {
            w = SGL_MIN(w, SGL_MAX_VIEWPORT);
            h = SGL_MIN(h, SGL_MAX_VIEWPORT);
        } else {
            err = EGL_BAD_ALLOC;
        }
    }
    if (err == EGL_SUCCESS && !pbuffer_alloc(s, w, h)) err = EGL_BAD_ALLOC;
    if (err != EGL_SUCCESS) {
        free(s);
        return sgl_egl_fail(err, EGL_NO_SURFACE);
    }
    link_surface(s);
    return sgl_egl_ok((EGLSurface)s);
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig config, const EGLint *attrib_list)
{
    bool ok;
    EGLAttrib *w = widen(attrib_list, &ok);
    if (!ok) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    sgl_egl_lock();
    EGLSurface r = create_pbuffer(dpy, config, w);
    sgl_egl_unlock();
    free(w);
    return r;
}

SGL_EXPORT EGLSurface EGLAPIENTRY eglCreatePbufferFromClientBuffer(EGLDisplay dpy, EGLenum buftype,
                                                                   EGLClientBuffer buffer, EGLConfig config,
                                                                   const EGLint *attrib_list)
{
    (void)buffer;
    (void)attrib_list;
    sgl_egl_lock();
    EGLSurface r = EGL_NO_SURFACE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        if (!sgl_egl_config_check(d, config)) sgl_egl_set_error(EGL_BAD_CONFIG);
        /* §3.5.3: the only client buffer type is EGL_OPENVG_IMAGE, and
         * there is no OpenVG: no config supports it (EGL_BAD_ACCESS is for
         * a valid image in use, which cannot exist). */
        else if (buftype != EGL_OPENVG_IMAGE) sgl_egl_set_error(EGL_BAD_PARAMETER);
        else sgl_egl_set_error(EGL_BAD_MATCH);
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglDestroySurface(EGLDisplay dpy, EGLSurface surface)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_surface *s = sgl_egl_surface_check(d, surface);
        if (!s) {
            r = sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
        } else {
            /* The handle is invalid from now on; the surface itself waits
             * for the contexts it is current to (§3.5.5). */
            unlink_surface(s);
            sgl_egl_surface_unref(s);
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglQuerySurface(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint *value)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_surface *s = d ? sgl_egl_surface_check(d, surface) : NULL;
    if (!d) goto out;
    if (!s) {
        r = sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
        goto out;
    }
    if (!value) {
        r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        goto out;
    }
    bool pb = s->type == EGL_PBUFFER_BIT;
    switch (attribute) {
    case EGL_CONFIG_ID: *value = s->config->id; break;
    case EGL_WIDTH: *value = s->fb->width; break;
    case EGL_HEIGHT: *value = s->fb->height; break;
    /* Pbuffer-only attributes leave value unchanged on other surfaces. */
    case EGL_LARGEST_PBUFFER: if (pb) *value = s->largest_pbuffer; break;
    case EGL_TEXTURE_FORMAT: if (pb) *value = s->texture_format; break;
    case EGL_TEXTURE_TARGET: if (pb) *value = s->texture_target; break;
    case EGL_MIPMAP_TEXTURE: if (pb) *value = s->mipmap_texture; break;
    case EGL_MIPMAP_LEVEL: if (pb) *value = s->mipmap_level; break;
    case EGL_RENDER_BUFFER: *value = s->render_buffer; break;
    case EGL_SWAP_BEHAVIOR: *value = s->swap_behavior; break;
    case EGL_MULTISAMPLE_RESOLVE: *value = s->multisample_resolve; break;
    /* No physical display: resolution and aspect are unknown (§3.5.6). */
    case EGL_HORIZONTAL_RESOLUTION:
    case EGL_VERTICAL_RESOLUTION:
    case EGL_PIXEL_ASPECT_RATIO: *value = EGL_UNKNOWN; break;
    case EGL_GL_COLORSPACE: *value = s->gl_colorspace; break;
    case EGL_VG_ALPHA_FORMAT: *value = EGL_VG_ALPHA_FORMAT_NONPRE; break;
    case EGL_VG_COLORSPACE: *value = EGL_VG_COLORSPACE_LINEAR; break;
    default: r = sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE); goto out;
    }
    r = sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglSurfaceAttrib(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint value)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_surface *s = d ? sgl_egl_surface_check(d, surface) : NULL;
    EGLint err = EGL_SUCCESS;
    if (!d) goto out;
    if (!s) err = EGL_BAD_SURFACE;
    else switch (attribute) {
    case EGL_MIPMAP_LEVEL:
        /* No effect unless the surface is a mipmapped texture, which no
         * pbuffer can be here. */
        s->mipmap_level = value;
        break;
    case EGL_MULTISAMPLE_RESOLVE:
        if (value == EGL_MULTISAMPLE_RESOLVE_BOX) err = EGL_BAD_MATCH; /* no config has the bit */
        else if (value != EGL_MULTISAMPLE_RESOLVE_DEFAULT) err = EGL_BAD_PARAMETER;
        else s->multisample_resolve = value;
        break;
    case EGL_SWAP_BEHAVIOR:
        if (value != EGL_BUFFER_PRESERVED && value != EGL_BUFFER_DESTROYED) err = EGL_BAD_PARAMETER;
        else if (value == EGL_BUFFER_PRESERVED && !(s->config->surface_types & EGL_SWAP_BEHAVIOR_PRESERVED_BIT))
            err = EGL_BAD_MATCH;
        else s->swap_behavior = value;
        break;
    default: err = EGL_BAD_ATTRIBUTE; break;
    }
    r = err == EGL_SUCCESS ? sgl_egl_ok(EGL_TRUE) : sgl_egl_fail(err, EGL_FALSE);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglSwapBuffers(EGLDisplay dpy, EGLSurface surface)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_surface *s = d ? sgl_egl_surface_check(d, surface) : NULL;
    sgl_egl_context *cur = sgl_egl_current_context();
    if (!d) goto out;
    /* §3.10.1: the surface must be the draw surface of the calling
     * thread's current context. */
    if (!s || !cur || cur->disp != d || cur->draw != s) {
        r = sgl_egl_fail(!s ? EGL_BAD_SURFACE : cur && cur->disp != d ? EGL_BAD_CONTEXT : EGL_BAD_SURFACE, EGL_FALSE);
        goto out;
    }
    /* "an implicit flush operation on the context bound to surface" */
    if (glFlush) glFlush();
    if (sgl_trace_enabled) sgl_trace_frame_end(sgl_current_context()); /* SOFTGL_TRACE's frame boundary */
    if (s->drawable) {
        if (s->type == EGL_WINDOW_BIT && s->render_buffer == EGL_BACK_BUFFER) sgl_glx_drawable_swap(s->drawable);
        if (s->drawable->dead) {
            /* The window was destroyed under the surface. */
            r = sgl_egl_fail(EGL_BAD_NATIVE_WINDOW, EGL_FALSE);
            goto out;
        }
    }
    /* Pixmaps, pbuffers and single-buffered windows: no effect. */
    r = sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglSwapInterval(EGLDisplay dpy, EGLint interval)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_context *cur = sgl_egl_current_context();
    if (!d) goto out;
    if (!cur || cur->disp != d) {
        r = sgl_egl_fail(EGL_BAD_CONTEXT, EGL_FALSE);
        goto out;
    }
    if (!cur->draw) {
        r = sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
        goto out;
    }
    /* §3.10.3: clamped to the config's [EGL_MIN_SWAP_INTERVAL,
     * EGL_MAX_SWAP_INTERVAL]; only windows have swaps to space. */
    EGLint lo = 0, hi = 0;
    sgl_egl_config_attrib(cur->draw->config, EGL_MIN_SWAP_INTERVAL, &lo);
    sgl_egl_config_attrib(cur->draw->config, EGL_MAX_SWAP_INTERVAL, &hi);
    if (cur->draw->type == EGL_WINDOW_BIT) cur->draw->drawable->swap_interval = SGL_CLAMP(interval, lo, hi);
    r = sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglCopyBuffers(EGLDisplay dpy, EGLSurface surface, EGLNativePixmapType target)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_surface *s = d ? sgl_egl_surface_check(d, surface) : NULL;
    if (!d) goto out;
    if (!s) {
        r = sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
        goto out;
    }
    if (!d->dpy) {
        /* No native pixmaps without an X server. */
        r = sgl_egl_fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
        goto out;
    }
    Window root;
    int x, y;
    unsigned w, h, border, depth;
    sgl_glx_trap_begin(d->dpy);
    Status ok = target != None && XGetGeometry(d->dpy, target, &root, &x, &y, &w, &h, &border, &depth);
    int err = sgl_glx_trap_end(d->dpy);
    if (!ok || err) {
        r = sgl_egl_fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
        goto out;
    }
    /* §3.10.2: the pixmap must have the surface's colour layout (its depth
     * here) and its size. */
    if (!s->config->has_glx || (int)depth != s->config->glx_single.depth || (int)w != s->fb->width ||
        (int)h != s->fb->height) {
        r = sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
        goto out;
    }
    /* "implicit flush", then the colour buffer rendered to is sent as an
     * XImage (window/pixmap surfaces' buffers are XImages already; a
     * pbuffer's memory has the same layout). */
    sgl_egl_context *cur = sgl_egl_current_context();
    if (cur && cur->draw == s && glFlush) glFlush();
    const sgl_colorbuf *cb = &s->fb->color[s->fb->draw_index];
    int bpp = sgl_pixel_format_bytes(cb->format);
    int bpl = s->drawable ? s->drawable->img[s->fb->draw_index].image->bytes_per_line
                          : (int)((((size_t)SGL_MAX(s->fb->width, 1) * (size_t)bpp) + 3) & ~(size_t)3);
    char *top = (char *)sgl_colorbuf_pixel(cb, 0, s->fb->height - 1);
    XImage *im = XCreateImage(d->dpy, NULL, depth, ZPixmap, 0, top, w, h, 32, bpl);
    if (!im) {
        r = sgl_egl_fail(EGL_BAD_ALLOC, EGL_FALSE);
        goto out;
    }
    const int one = 1;
    im->byte_order = *(const char *)&one == 1 ? LSBFirst : MSBFirst;
    sgl_glx_trap_begin(d->dpy);
    GC gc = XCreateGC(d->dpy, target, 0, NULL);
    XPutImage(d->dpy, target, gc, im, 0, 0, 0, 0, w, h);
    XFreeGC(d->dpy, gc);
    err = sgl_glx_trap_end(d->dpy);
    im->data = NULL; /* not Xlib's to free */
    XDestroyImage(im);
    r = err ? sgl_egl_fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE) : sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return r;
}

/* Render to texture (§3.6.1): only pbuffers made with a texture format can
 * be bound, and no config supports one (EGL_BIND_TO_TEXTURE_RGB(A) is
 * false), so every valid surface is EGL_BAD_MATCH. */
static EGLBoolean tex_image(EGLDisplay dpy, EGLSurface surface, EGLint buffer)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_surface *s = sgl_egl_surface_check(d, surface);
        if (!s) r = sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
        else if (buffer != EGL_BACK_BUFFER) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        else r = sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglBindTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer)
{
    return tex_image(dpy, surface, buffer);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglReleaseTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer)
{
    return tex_image(dpy, surface, buffer);
}
