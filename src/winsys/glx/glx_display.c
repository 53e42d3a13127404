/* Per-Display bookkeeping: the configs of every screen (derived once from
 * the server's visuals), the visual -> config bindings glXChooseVisual
 * makes, the GLX drawables, and cleanup when the client closes the
 * connection (an Xlib close-display hook, so XCloseDisplay never leaves
 * softgl with dangling pointers). */
#include "winsys/glx/glx_internal.h"

#include <X11/Xlibint.h> /* XESetCloseDisplay */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

static pthread_mutex_t displays_lock = PTHREAD_MUTEX_INITIALIZER;
static sgl_glx_display *displays;

static int bits_per_pixel_for_depth(Display *dpy, int depth)
{
    int n = 0, bpp = 0;
    XPixmapFormatValues *f = XListPixmapFormats(dpy, &n);
    for (int i = 0; f && i < n; i++)
        if (f[i].depth == depth) bpp = f[i].bits_per_pixel;
    if (f) XFree(f);
    return bpp;
}

static void build_configs(sgl_glx_display *d)
{
    Display *dpy = d->dpy;
    d->nscreens = ScreenCount(dpy);
    d->configs = calloc((size_t)d->nscreens, sizeof(*d->configs));
    d->nconfigs = calloc((size_t)d->nscreens, sizeof(*d->nconfigs));
    if (!d->configs || !d->nconfigs) return;
    const int one = 1;
    bool lsb_first = *(const char *)&one == 1;
    int next_id = 1;
    for (int s = 0; s < d->nscreens; s++) {
        XVisualInfo tmpl = {.screen = s};
        int nv = 0;
        XVisualInfo *vis = XGetVisualInfo(dpy, VisualScreenMask, &tmpl, &nv);
        int cap = nv * 32;
        sgl_glx_config *cs = calloc((size_t)(cap ? cap : 1), sizeof(*cs));
        int n = 0;
        for (int i = 0; cs && i < nv; i++) {
            sgl_pixel_format fmt;
            int bits[4];
            int bpp = bits_per_pixel_for_depth(dpy, vis[i].depth);
            if (!sgl_glx_visual_format(vis[i].class, vis[i].depth, bpp, vis[i].red_mask, vis[i].green_mask,
                                       vis[i].blue_mask, lsb_first, &fmt, bits))
                continue;
            n += sgl_glx_configs_for_visual(cs + n, cap - n, vis[i].visualid, vis[i].class, vis[i].depth, s,
                                            fmt, bpp, bits);
        }
        for (int i = 0; i < n; i++) cs[i].id = next_id++;
        d->configs[s] = cs;
        d->nconfigs[s] = n;
        if (vis) XFree(vis);
    }
}

static void free_display(sgl_glx_display *d)
{
    for (int s = 0; d->configs && s < d->nscreens; s++) free(d->configs[s]);
    free(d->configs);
    free(d->nconfigs);
    free(d->bindings);
    free(d);
}

/* Xlib calls this from XCloseDisplay while the connection still works. */
static int close_display(Display *dpy, XExtCodes *codes)
{
    (void)codes;
    pthread_mutex_lock(&displays_lock);
    sgl_glx_display **p = &displays;
    while (*p && (*p)->dpy != dpy) p = &(*p)->next;
    sgl_glx_display *d = *p;
    if (d) *p = d->next;
    pthread_mutex_unlock(&displays_lock);
    if (!d) return 0;
    sgl_glx_drawable_destroy_all(d);
    free_display(d);
    return 0;
}

sgl_glx_display *sgl_glx_display_get(Display *dpy)
{
    if (!dpy) return NULL;
    pthread_mutex_lock(&displays_lock);
    sgl_glx_display *d = displays;
    while (d && d->dpy != dpy) d = d->next;
    if (!d) {
        d = calloc(1, sizeof(*d));
        if (d) {
            d->dpy = dpy;
            build_configs(d);
            d->shm_available = sgl_glx_shm_probe(dpy);
            d->codes = XAddExtension(dpy);
            if (d->codes) XESetCloseDisplay(dpy, d->codes->extension, close_display);
            d->next = displays;
            displays = d;
        }
    }
    pthread_mutex_unlock(&displays_lock);
    return d;
}

bool sgl_glx_config_valid(sgl_glx_display *d, const sgl_glx_config *c)
{
    if (!d || !c) return false;
    for (int s = 0; s < d->nscreens; s++)
        if (d->nconfigs[s] && c >= d->configs[s] && c < d->configs[s] + d->nconfigs[s]) return true;
    return false;
}

void sgl_glx_bind_visual(sgl_glx_display *d, int screen, VisualID vid, const sgl_glx_config *c)
{
    for (int i = 0; i < d->nbindings; i++)
        if (d->bindings[i].visualid == vid && d->bindings[i].screen == screen) {
            d->bindings[i].config = c;
            return;
        }
    if (d->nbindings == d->cap_bindings) {
        int cap = d->cap_bindings ? d->cap_bindings * 2 : 8;
        void *nb = realloc(d->bindings, (size_t)cap * sizeof(*d->bindings));
        if (!nb) return;
        d->bindings = nb;
        d->cap_bindings = cap;
    }
    d->bindings[d->nbindings++] = (struct sgl_glx_visual_binding){vid, screen, c};
}

const sgl_glx_config *sgl_glx_config_for_visual(sgl_glx_display *d, int screen, VisualID vid)
{
    if (!d || screen < 0 || screen >= d->nscreens) return NULL;
    for (int i = 0; i < d->nbindings; i++)
        if (d->bindings[i].visualid == vid && d->bindings[i].screen == screen) return d->bindings[i].config;
    /* A visual nobody chose through glXChooseVisual (e.g. the window's
     * visual found with XGetVisualInfo): the richest config of that
     * visual, double-buffered with depth and stencil, as GLX 1.2 visuals
     * with "GLX_USE_GL" are. */
    const sgl_glx_config *best = NULL;
    for (int i = 0; i < d->nconfigs[screen]; i++) {
        const sgl_glx_config *c = &d->configs[screen][i];
        if (c->visualid != vid) continue;
        if (!best || (c->double_buffer && !best->double_buffer) ||
            (c->double_buffer == best->double_buffer &&
             c->depth_bits + c->stencil_bits + c->accum_bits >
                 best->depth_bits + best->stencil_bits + best->accum_bits))
            best = c;
    }
    return best;
}
