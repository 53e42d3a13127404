/* The GLX 1.3 drawable calls (GLX 1.4 §3.3.4–3.3.6): glXCreateWindow,
 * glXCreatePixmap, glXCreateGLXPixmap (GLX 1.2), glXCreatePbuffer, their
 * destroy calls, glXQueryDrawable and glXSelectEvent/glXGetSelectedEvent.
 * The drawable objects themselves are in glx_drawable.c. */
#include "winsys/glx/glx_internal.h"

#include <stdlib.h>
#include <string.h>

static void destroy_drawable(Display *dpy, GLXDrawable xid, sgl_glx_drawable_kind kind, int error, int op)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, xid);
    if (!dr || dr->kind != kind) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + error, xid, op);
        return;
    }
    /* The XID stops naming a GLX drawable now; a context that has it
     * current keeps rendering into it until released (§3.3.5). */
    sgl_glx_drawable_unlink(dr);
    /* A GLXWindow dies with its X window (windows are not reference
     * counted): if the X window is already gone, so was the GLXWindow, and
     * destroying it is GLXBadWindow. softgl's GLX lives in the client, so
     * it asks the server now rather than being told. */
    bool window_gone = false;
    if (kind == SGL_GLX_WINDOW && !dr->dead) {
        XWindowAttributes wa;
        sgl_glx_trap_begin(dpy);
        Status ok = XGetWindowAttributes(dpy, dr->x_drawable, &wa);
        int err = sgl_glx_trap_end(dpy);
        window_gone = !ok || err != 0;
        if (window_gone) dr->dead = true;
    } else if (kind == SGL_GLX_WINDOW) {
        window_gone = true;
    }
    sgl_glx_drawable_release(dr);
    if (window_gone) sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + error, xid, op);
}

SGL_EXPORT GLXWindow glXCreateWindow(Display *dpy, GLXFBConfig config, Window win, const int *attrib_list)
{
    (void)attrib_list;  /* GLX 1.4 defines no window attributes */
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = (const sgl_glx_config *)config;
    if (!sgl_glx_config_valid(d, c)) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadFBConfig, 0, X_GLXCreateWindow);
        return None;
    }
    XWindowAttributes wa;
    sgl_glx_trap_begin(dpy);
    Status ok = XGetWindowAttributes(dpy, win, &wa);
    int err = sgl_glx_trap_end(dpy);
    if (!ok || err) {
        sgl_glx_error(dpy, BadWindow, win, X_GLXCreateWindow);
        return None;
    }
    if (XVisualIDFromVisual(wa.visual) != c->visualid) {
        sgl_glx_error(dpy, BadMatch, win, X_GLXCreateWindow);
        return None;
    }
    sgl_glx_drawable *old = sgl_glx_drawable_find(d, win);
    if (old) {
        if (!old->implicit) {
            /* "If win is already associated with a GLXWindow, BadAlloc" */
            sgl_glx_error(dpy, BadAlloc, win, X_GLXCreateWindow);
            return None;
        }
        sgl_glx_drawable_unlink(old);
        sgl_glx_drawable_release(old);
    }
    /* The GLXWindow's XID is the window's own: one X resource, one name,
     * so glXMakeCurrent(win) and glXMakeCurrent(glxwin) agree. */
    sgl_glx_drawable *dr = sgl_glx_drawable_create(d, win, win, SGL_GLX_WINDOW, c, wa.width, wa.height);
    if (!dr) {
        sgl_glx_error(dpy, BadAlloc, win, X_GLXCreateWindow);
        return None;
    }
    dr->visual = wa.visual;
    return win;
}

SGL_EXPORT void glXDestroyWindow(Display *dpy, GLXWindow win)
{
    destroy_drawable(dpy, win, SGL_GLX_WINDOW, GLXBadWindow, X_GLXDestroyWindow);
}

static GLXPixmap create_pixmap(Display *dpy, const sgl_glx_config *c, Pixmap pixmap, int op)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    Window root;
    int x, y;
    unsigned w, h, border, depth;
    sgl_glx_trap_begin(dpy);
    Status ok = XGetGeometry(dpy, pixmap, &root, &x, &y, &w, &h, &border, &depth);
    int err = sgl_glx_trap_end(dpy);
    if (!ok || err) {
        sgl_glx_error(dpy, BadPixmap, pixmap, op);
        return None;
    }
    if ((int)depth != c->depth) {
        sgl_glx_error(dpy, BadMatch, pixmap, op);
        return None;
    }
    XID xid = XAllocID(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_create(d, xid, pixmap, SGL_GLX_PIXMAP, c, (int)w, (int)h);
    if (!dr) {
        sgl_glx_error(dpy, BadAlloc, pixmap, op);
        return None;
    }
    /* Rendering starts from the pixmap's current pixels (the GLX pixmap
     * is the X pixmap's image with GL buffers attached). */
    sgl_glx_trap_begin(dpy);
    XGetSubImage(dpy, pixmap, 0, 0, w, h, AllPlanes, ZPixmap, dr->img[SGL_FB_FRONT].image, 0, 0);
    sgl_glx_trap_end(dpy);
    return xid;
}

SGL_EXPORT GLXPixmap glXCreateGLXPixmap(Display *dpy, XVisualInfo *vis, Pixmap pixmap)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = vis ? sgl_glx_config_for_visual(d, vis->screen, vis->visualid) : NULL;
    if (!c) {
        sgl_glx_error(dpy, BadValue, 0, X_GLXCreateGLXPixmap);
        return None;
    }
    return create_pixmap(dpy, c, pixmap, X_GLXCreateGLXPixmap);
}

SGL_EXPORT void glXDestroyGLXPixmap(Display *dpy, GLXPixmap pix)
{
    destroy_drawable(dpy, pix, SGL_GLX_PIXMAP, GLXBadPixmap, X_GLXDestroyGLXPixmap);
}

SGL_EXPORT GLXPixmap glXCreatePixmap(Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *attrib_list)
{
    (void)attrib_list;
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = (const sgl_glx_config *)config;
    if (!sgl_glx_config_valid(d, c)) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadFBConfig, 0, X_GLXCreatePixmap);
        return None;
    }
    return create_pixmap(dpy, c, pixmap, X_GLXCreatePixmap);
}

SGL_EXPORT void glXDestroyPixmap(Display *dpy, GLXPixmap pix)
{
    destroy_drawable(dpy, pix, SGL_GLX_PIXMAP, GLXBadPixmap, X_GLXDestroyPixmap);
}

SGL_EXPORT GLXPbuffer glXCreatePbuffer(Display *dpy, GLXFBConfig config, const int *attrib_list)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = (const sgl_glx_config *)config;
    if (!sgl_glx_config_valid(d, c)) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadFBConfig, 0, X_GLXCreatePbuffer);
        return None;
    }
    int w = 0, h = 0;
    bool preserved = true, largest = false;
    for (const int *a = attrib_list; a && *a != None; a += 2) {
        switch (a[0]) {
        case GLX_PBUFFER_WIDTH: w = a[1]; break;
        case GLX_PBUFFER_HEIGHT: h = a[1]; break;
        case GLX_PRESERVED_CONTENTS: preserved = a[1] != 0; break;
        case GLX_LARGEST_PBUFFER: largest = a[1] != 0; break;
        default:
            sgl_glx_error(dpy, BadValue, (XID)a[0], X_GLXCreatePbuffer);
            return None;
        }
    }
    int maxdim;
    sgl_glx_config_attrib(c, GLX_MAX_PBUFFER_WIDTH, &maxdim);
    if (w < 0 || h < 0 || ((w > maxdim || h > maxdim) && !largest)) {
        sgl_glx_error(dpy, BadAlloc, 0, X_GLXCreatePbuffer);
        return None;
    }
    if (w > maxdim) w = maxdim;
    if (h > maxdim) h = maxdim;
    XID xid = XAllocID(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_create(d, xid, None, SGL_GLX_PBUFFER, c, w, h);
    if (!dr) {
        sgl_glx_error(dpy, BadAlloc, 0, X_GLXCreatePbuffer);
        return None;
    }
    dr->preserved = preserved;
    return xid;
}

SGL_EXPORT void glXDestroyPbuffer(Display *dpy, GLXPbuffer pbuf)
{
    destroy_drawable(dpy, pbuf, SGL_GLX_PBUFFER, GLXBadPbuffer, X_GLXDestroyPbuffer);
}

SGL_EXPORT void glXQueryDrawable(Display *dpy, GLXDrawable draw, int attribute, unsigned int *value)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, draw);
    if (!dr) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
        return;
    }
    switch (attribute) {
    case GLX_WIDTH: *value = (unsigned)dr->fb.width; break;
    case GLX_HEIGHT: *value = (unsigned)dr->fb.height; break;
    case GLX_PRESERVED_CONTENTS: *value = dr->kind == SGL_GLX_PBUFFER ? dr->preserved : False; break;
    case GLX_LARGEST_PBUFFER: *value = False; break;
    case GLX_FBCONFIG_ID: *value = (unsigned)dr->config->id; break;
    case GLX_EVENT_MASK: *value = (unsigned)dr->event_mask; break;
    case GLX_SWAP_INTERVAL_EXT: *value = (unsigned)dr->swap_interval; break;
    case GLX_MAX_SWAP_INTERVAL_EXT: *value = 1000; break;
    default:
        /* "If attribute is not one of the attributes listed above, a
         * BadValue error is generated." */
        sgl_glx_error(dpy, BadValue, (XID)attribute, X_GLXGetDrawableAttributes);
        break;
    }
}

SGL_EXPORT void glXSelectEvent(Display *dpy, GLXDrawable draw, unsigned long event_mask)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, draw);
    if (!dr) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadDrawable, draw, X_GLXChangeDrawableAttributes);
        return;
    }
    /* Only GLX_PBUFFER_CLOBBER_MASK exists; softgl's pbuffers are plain
     * memory that is never clobbered, so the event never fires. */
    dr->event_mask = event_mask;
}

SGL_EXPORT void glXGetSelectedEvent(Display *dpy, GLXDrawable draw, unsigned long *event_mask)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, draw);
    if (!dr) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
        return;
    }
    *event_mask = dr->event_mask;
}
