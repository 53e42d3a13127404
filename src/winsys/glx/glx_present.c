/* Presentation: a colour buffer of a GLX drawable is the pixel memory of an
 * XImage in the visual's own layout, so showing a frame is one XPutImage
 * (or XShmPutImage when the MIT-SHM extension is usable: the server reads
 * the pixels from shared memory instead of the socket). Nothing is
 * converted per frame. */
#include "winsys/glx/glx_internal.h"
#include "raster/bins.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "common/env.h"

#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

bool sgl_glx_shm_probe(Display *dpy)
{
    if (sgl_env_bool("SOFTGL_NO_SHM", false)) return false;
    int major, minor;
    Bool pixmaps;
    if (!XShmQueryExtension(dpy) || !XShmQueryVersion(dpy, &major, &minor, &pixmaps)) return false;
    /* XShmPutImage sends the memory as is: the server must use the
     * client's byte order, as it does on a local connection. */
    const int one = 1;
    int host = *(const char *)&one == 1 ? LSBFirst : MSBFirst;
    return ImageByteOrder(dpy) == host;
}

static bool alloc_shm(sgl_glx_display *d, Visual *visual, const sgl_glx_config *c, sgl_glx_image *img, int w,
                      int h)
{
    XImage *im = XShmCreateImage(d->dpy, visual, (unsigned)c->depth, ZPixmap, NULL, &img->shm, (unsigned)w,
                                 (unsigned)h);
    if (!im) return false;
    size_t size = (size_t)im->bytes_per_line * (size_t)h;
    img->shm.shmid = shmget(IPC_PRIVATE, size ? size : 1, IPC_CREAT | 0600);
    if (img->shm.shmid < 0) {
        XDestroyImage(im);
        return false;
    }
    img->shm.shmaddr = shmat(img->shm.shmid, NULL, 0);
    if (img->shm.shmaddr == (char *)-1) {
        shmctl(img->shm.shmid, IPC_RMID, NULL);
        XDestroyImage(im);
        return false;
    }
    img->shm.readOnly = True;
    im->data = img->shm.shmaddr;
    /* A remote or sandboxed server refuses the segment with an error, not
     * a return value: trap it and fall back to XPutImage. */
    sgl_glx_trap_begin(d->dpy);
    Status ok = XShmAttach(d->dpy, &img->shm);
    int err = sgl_glx_trap_end(d->dpy);
    /* Marked for removal now: it disappears once both sides detach, even
     * if the process dies. */
    shmctl(img->shm.shmid, IPC_RMID, NULL);
    if (!ok || err) {
        shmdt(img->shm.shmaddr);
        im->data = NULL;
        XDestroyImage(im);
        d->shm_available = false;
        return false;
    }
    img->image = im;
    img->memory = im->data;
    img->is_shm = true;
    return true;
}

bool sgl_glx_image_alloc(sgl_glx_display *d, const sgl_glx_config *c, sgl_glx_image *img, int w, int h,
                         bool try_shm)
{
    memset(img, 0, sizeof(*img));
    if (w < 1) w = 1;
    if (h < 1) h = 1;
    Visual *visual = NULL;
    XVisualInfo tmpl = {.visualid = c->visualid, .screen = c->screen};
    int n = 0;
    XVisualInfo *vi = c->visualid ? XGetVisualInfo(d->dpy, VisualIDMask | VisualScreenMask, &tmpl, &n) : NULL;
    if (vi && n > 0) visual = vi[0].visual;
    if (vi) XFree(vi);
    if (try_shm && d->shm_available && visual && alloc_shm(d, visual, c, img, w, h)) return true;

    int bpp_bytes = c->bits_per_pixel / 8;
    int bpl = (w * bpp_bytes + 3) & ~3;
    img->memory = calloc((size_t)bpl, (size_t)h);
    if (!img->memory) return false;
    img->image = XCreateImage(d->dpy, visual, (unsigned)c->depth, ZPixmap, 0, img->memory, (unsigned)w,
                              (unsigned)h, 32, bpl);
    if (!img->image) {
        free(img->memory);
        img->memory = NULL;
        return false;
    }
    /* softgl writes pixels in the host's order; Xlib's XPutImage swaps
     * bytes itself if the server wants the other order. */
    const int one = 1;
    img->image->byte_order = *(const char *)&one == 1 ? LSBFirst : MSBFirst;
    return true;
}

void sgl_glx_image_free(Display *dpy, sgl_glx_image *img)
{
    if (!img->image) return;
    if (img->is_shm) {
        if (dpy) XShmDetach(dpy, &img->shm);
        if (dpy) XSync(dpy, False);
        shmdt(img->shm.shmaddr);
        img->image->data = NULL;
    } else {
        /* XDestroyImage frees data with free(), which is what we allocated. */
    }
    XDestroyImage(img->image);
    memset(img, 0, sizeof(*img));
}

void sgl_glx_present(sgl_glx_drawable *dr, int which)
{
    sgl_bins_flush_current(); /* what is shown is complete (raster/bins.h) */
    sgl_context *cur = sgl_current_context();
    if (cur && cur->hsr) sgl_hsr_frame_end(cur); /* SOFTGL_DEBUG's line of the frame */
    if (cur && cur->export_rec) sgl_export_frame_end(cur); /* SOFTGL_EXPORT's page (export/export.h) */
    if (dr->dead || !dr->disp || dr->kind == SGL_GLX_PBUFFER || dr->x_drawable == None) return;
    sgl_glx_image *img = &dr->img[which];
    if (!img->image) return;
    Display *dpy = dr->disp->dpy;
    unsigned w = (unsigned)dr->fb.width, h = (unsigned)dr->fb.height;
    /* The window may be gone (destroyed by the client before
     * glXDestroyWindow): trap the error instead of dying of it. The sync
     * at the end also guarantees the server has read a shared-memory
     * image before softgl draws the next frame into it. */
    sgl_glx_trap_begin(dpy);
    if (!dr->gc) dr->gc = XCreateGC(dpy, dr->x_drawable, 0, NULL);
    if (img->is_shm)
        XShmPutImage(dpy, dr->x_drawable, dr->gc, img->image, 0, 0, 0, 0, w, h, False);
    else
        XPutImage(dpy, dr->x_drawable, dr->gc, img->image, 0, 0, 0, 0, w, h);
    int err = sgl_glx_trap_end(dpy);
    if (err == BadDrawable || err == BadWindow || err == BadPixmap || err == BadGC) dr->dead = true;
}

/* A flush of rendering into dr (GLX 1.4 §2.2; EGL 1.5 §3.8 for EGL's
 * window and pixmap surfaces, which are GLX drawables): front-buffer
 * rendering becomes visible; back-buffer rendering waits for the swap. */
void sgl_glx_drawable_flush(sgl_glx_drawable *dr)
{
    if (!dr->fb.double_buffered || dr->fb.draw_index == SGL_FB_FRONT || dr->fb.draw_both)
        sgl_glx_present(dr, SGL_FB_FRONT);
    else if (dr->disp && !dr->dead)
        XFlush(dr->disp->dpy);
}
