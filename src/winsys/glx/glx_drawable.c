/* GLX drawables: windows (implicit, from glXMakeCurrent on a bare Window,
 * or explicit from glXCreateWindow), GLX pixmaps and pbuffers. Each owns a
 * softgl framebuffer whose colour buffers are XImages in the visual's pixel
 * layout (glx_present.c) and whose depth/stencil/accum buffers fb/
 * allocates. Windows are resized when the X server reports a new size,
 * checked when made current and after every swap. */
#include "winsys/glx/glx_internal.h"
#include "raster/bins.h"
#include "fb/sample_store.h"
#include "common/env.h"

#include <stdlib.h>
#include <string.h>

sgl_glx_drawable *sgl_glx_drawable_find(sgl_glx_display *d, XID xid)
{
    if (!d || xid == None) return NULL;
    for (sgl_glx_drawable *dr = d->drawables; dr; dr = dr->next)
        if (dr->xid == xid) return dr;
    return NULL;
}

static void free_buffers(sgl_glx_drawable *dr)
{
    sgl_bins_flush_current(); /* binned drawing may point at these buffers */
    Display *dpy = dr->disp ? dr->disp->dpy : NULL;
    for (int i = 0; i < 2; i++) sgl_glx_image_free(dpy, &dr->img[i]);
    sgl_framebuffer_free_ancillary(&dr->fb);
    memset(dr->fb.color, 0, sizeof(dr->fb.color));
}

bool sgl_glx_drawable_resize(sgl_glx_drawable *dr, int width, int height)
{
    if (width < 1) width = 1;
    if (height < 1) height = 1;
    const sgl_glx_config *c = dr->config;
    free_buffers(dr);
    int nbuf = c->double_buffer ? 2 : 1;
    /* Pixmaps and pbuffers never go through XShmPutImage (pbuffers are
     * never shown; pixmap updates are rare): plain memory. */
    bool shm = dr->kind == SGL_GLX_WINDOW;
    for (int i = 0; i < nbuf; i++) {
        if (!sgl_glx_image_alloc(dr->disp, c, &dr->img[i], width, height, shm)) {
            free_buffers(dr);
            dr->fb.width = dr->fb.height = 0;
            return false;
        }
        XImage *im = dr->img[i].image;
        sgl_colorbuf_init(&dr->fb.color[i], im->data, width, height, im->bytes_per_line, c->format, false);
    }
    if (!sgl_framebuffer_alloc_ancillary(&dr->fb, width, height, c->depth_bits, c->stencil_bits, c->accum_bits)) {
        free_buffers(dr);
        dr->fb.width = dr->fb.height = 0;
        return false;
    }
    dr->fb.width = width;
    dr->fb.height = height;
    if (c->samples && !sgl_samples_alloc(&dr->fb)) {
        free_buffers(dr);
        dr->fb.width = dr->fb.height = 0;
        return false;
    }
    return true;
}

sgl_glx_drawable *sgl_glx_drawable_create(sgl_glx_display *d, XID xid, Drawable x, sgl_glx_drawable_kind kind,
                                          const sgl_glx_config *c, int width, int height)
{
    sgl_glx_drawable *dr = calloc(1, sizeof(*dr));
    if (!dr) return NULL;
    dr->disp = d;
    dr->xid = xid;
    dr->x_drawable = x;
    dr->kind = kind;
    dr->config = c;
    dr->refcount = 1;
    /* No display refresh exists to synchronise with (a virtual X server, a
     * software renderer): swaps are unthrottled by default, as Mesa's
     * software GLX on Xvfb is; clients asking for an interval get swaps
     * spaced that many 60 Hz periods apart (glx_swap.c).
     * SOFTGL_SWAP_INTERVAL sets another default. */
    dr->swap_interval = sgl_env_int("SOFTGL_SWAP_INTERVAL", 0, 0, 100);
    sgl_framebuffer *fb = &dr->fb;
    fb->double_buffered = c->double_buffer;
    fb->draw_index = fb->read_index = c->double_buffer ? SGL_FB_BACK : SGL_FB_FRONT;
    fb->red_bits = c->red_bits;
    fb->green_bits = c->green_bits;
    fb->blue_bits = c->blue_bits;
    fb->alpha_bits = c->alpha_bits;
    if (!sgl_glx_drawable_resize(dr, width, height)) {
        free(dr);
        return NULL;
    }
    dr->next = d->drawables;
    d->drawables = dr;
    return dr;
}

void sgl_glx_drawable_unlink(sgl_glx_drawable *dr)
{
    if (!dr->disp) return;
    sgl_glx_drawable **p = &dr->disp->drawables;
    while (*p && *p != dr) p = &(*p)->next;
    if (*p) *p = dr->next;
    dr->next = NULL;
}

/* Drop one reference; the last one frees the buffers. A drawable that is
 * still current to a context lives on (GLX 1.4 §3.3.5: destroying a
 * current GLXWindow takes effect when it is no longer current). */
void sgl_glx_drawable_release(sgl_glx_drawable *dr)
{
    if (!dr || --dr->refcount > 0) return;
    if (dr->gc && dr->disp) {
        /* Also for a drawable whose window is gone: the GC outlives it on
         * the server (or never existed there, when made for a window
         * already destroyed), and Xlib's side of it is freed only here;
         * an error of the request is softgl's to swallow. */
        sgl_glx_trap_begin(dr->disp->dpy);
        XFreeGC(dr->disp->dpy, dr->gc);
        sgl_glx_trap_end(dr->disp->dpy);
    }
    free_buffers(dr);
    free(dr);
}

void sgl_glx_drawable_update_size(sgl_glx_drawable *dr)
{
    if (dr->kind != SGL_GLX_WINDOW || dr->dead || !dr->disp) return;
    Window root;
    int x, y;
    unsigned w, h, border, depth;
    sgl_glx_trap_begin(dr->disp->dpy);
    Status ok = XGetGeometry(dr->disp->dpy, dr->x_drawable, &root, &x, &y, &w, &h, &border, &depth);
    int err = sgl_glx_trap_end(dr->disp->dpy);
    if (!ok || err) {
        dr->dead = true;
        return;
    }
    if ((int)w != dr->fb.width || (int)h != dr->fb.height) sgl_glx_drawable_resize(dr, (int)w, (int)h);
}

/* XCloseDisplay: every drawable of the connection goes. Ones still current
 * to a context keep their pixel memory (rendering into it stays safe) until
 * released, but never touch X again. */
void sgl_glx_drawable_destroy_all(sgl_glx_display *d)
{
    sgl_glx_drawable *dr = d->drawables;
    d->drawables = NULL;
    while (dr) {
        sgl_glx_drawable *next = dr->next;
        dr->next = NULL;
        /* The X side goes now, while the connection is still open. */
        if (dr->gc) XFreeGC(d->dpy, dr->gc);
        dr->gc = NULL;
        for (int i = 0; i < 2; i++)
            if (dr->img[i].is_shm) {
                XShmDetach(d->dpy, &dr->img[i].shm);
            }
        dr->dead = true;
        dr->disp = NULL;
        sgl_glx_drawable_release(dr);
        dr = next;
    }
    XSync(d->dpy, False);
}
