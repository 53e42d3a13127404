/* glXSwapBuffers (GLX 1.4 §3.3.10), swap control (GLX_EXT_swap_control,
 * GLX_MESA_swap_control, GLX_SGI_swap_control) and the synchronisation
 * calls glXWaitGL/glXWaitX (§3.3.9). */
#include "winsys/glx/glx_internal.h"
#include "state/context.h"
#include "common/env.h"
#include "fb/sample_store.h"
#include "trace/trace.h"


#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#pragma weak glFlush
#pragma weak glFinish

/* Throttling: a virtual X server has no vertical retrace to wait for, so
 * a swap interval n > 0 is kept by spacing swaps at least n refresh
 * periods apart on the monotonic clock. The period is that of a 60 Hz
 * display unless SOFTGL_REFRESH_HZ says otherwise. */
static void throttle(sgl_glx_drawable *dr, struct timespec *last)
{
    if (dr->swap_interval <= 0) return;
    static double period = 0;
    if (period == 0) {
        period = 1.0 / sgl_env_double("SOFTGL_REFRESH_HZ", 60.0, 1.0, 1000.0);
    }
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    double elapsed = (double)(now.tv_sec - last->tv_sec) + (double)(now.tv_nsec - last->tv_nsec) * 1e-9;
    double wait = period * dr->swap_interval - elapsed;
    if (last->tv_sec != 0 && wait > 0) {
        struct timespec ts = {(time_t)wait, (long)((wait - (double)(time_t)wait) * 1e9)};
        while (nanosleep(&ts, &ts) == -1 && errno == EINTR) {
        }
    }
    clock_gettime(CLOCK_MONOTONIC, last);
}

SGL_EXPORT void glXSwapBuffers(Display *dpy, GLXDrawable drawable)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, drawable);
    if (!dr) {
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadDrawable, drawable, X_GLXSwapBuffers);
        return;
    }
    sgl_glx_context *cur = sgl_glx_current();
    /* "glXSwapBuffers performs an implicit glFlush" when the drawable is
     * current to the calling thread. */
    if (cur && cur->draw == dr) {
        if (glFlush) glFlush();
        if (sgl_trace_enabled) sgl_trace_frame_end(sgl_current_context()); /* SOFTGL_TRACE's frame boundary */
    }
    sgl_glx_drawable_swap(dr);
}

void sgl_glx_drawable_swap(sgl_glx_drawable *dr)
{
    if (!dr->fb.double_buffered || dr->kind != SGL_GLX_WINDOW) return;   /* "no effect" */
    throttle(dr, &dr->last_swap);
    sgl_glx_present(dr, SGL_FB_BACK);
    /* The front buffer now holds what the window shows; the back buffer
     * keeps its contents (GLX leaves them undefined, copying is what
     * clients that redraw only damage expect). */
    if (dr->img[0].image && dr->img[1].image)
        memcpy(dr->img[0].image->data, dr->img[1].image->data,
               (size_t)dr->img[1].image->bytes_per_line * (size_t)dr->fb.height);
    sgl_samples_copy_color(&dr->fb, SGL_FB_BACK, SGL_FB_FRONT);
    /* A resized window gets buffers of its new size for the next frame. */
    sgl_glx_drawable_update_size(dr);
}

static int set_interval(Display *dpy, GLXDrawable drawable, int interval)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    sgl_glx_drawable *dr = sgl_glx_drawable_find(d, drawable);
    if (!dr) return GLX_BAD_CONTEXT;
    dr->swap_interval = interval;
    return 0;
}

SGL_EXPORT void glXSwapIntervalEXT(Display *dpy, GLXDrawable drawable, int interval)
{
    if (interval < 0) {
        sgl_glx_error(dpy, BadValue, (XID)interval, 0);
        return;
    }
    if (set_interval(dpy, drawable, interval) != 0)
        sgl_glx_error(dpy, SGL_GLX_ERROR_BASE + GLXBadDrawable, drawable, 0);
}

SGL_EXPORT int glXSwapIntervalMESA(unsigned int interval)
{
    sgl_glx_context *c = sgl_glx_current();
    if (!c || !c->draw) return GLX_BAD_CONTEXT;
    if ((int)interval < 0) return GLX_BAD_VALUE;
    c->draw->swap_interval = (int)interval;
    return 0;
}

SGL_EXPORT int glXGetSwapIntervalMESA(void)
{
    sgl_glx_context *c = sgl_glx_current();
    return c && c->draw ? c->draw->swap_interval : 0;
}

SGL_EXPORT int glXSwapIntervalSGI(int interval)
{
    sgl_glx_context *c = sgl_glx_current();
    /* GLX_SGI_swap_control: 0 and negative intervals are GLX_BAD_VALUE. */
    if (interval <= 0) return GLX_BAD_VALUE;
    if (!c || !c->draw) return GLX_BAD_CONTEXT;
    c->draw->swap_interval = interval;
    return 0;
}

SGL_EXPORT void glXWaitGL(void)
{
    sgl_glx_context *c = sgl_glx_current();
    if (!c) return;
    /* "equivalent to glFinish" (GLX 1.4 §3.3.9); the flush hook then puts
     * front-buffer rendering into the window or pixmap. */
    if (glFinish) glFinish();
    else sgl_glx_flush_current(c->gl);
}

SGL_EXPORT void glXWaitX(void)
{
    sgl_glx_context *c = sgl_glx_current();
    if (!c) return;
    /* Rendering reads nothing from the X server, so waiting for X is
     * waiting for the requests already sent. */
    XSync(c->dpy, False);
}
