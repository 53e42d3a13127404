/* The client-visible config and visual calls (GLX 1.4 §3.3.3, §3.4):
 * glXGetFBConfigs, glXChooseFBConfig, glXGetFBConfigAttrib,
 * glXGetVisualFromFBConfig, glXChooseVisual, glXGetConfig. Matching rules
 * are in glx_config.c. */
#include "winsys/glx/glx_internal.h"

#include <stdlib.h>
#include <string.h>

static bool screen_ok(sgl_glx_display *d, int screen)
{
    return d && screen >= 0 && screen < d->nscreens;
}

SGL_EXPORT GLXFBConfig *glXGetFBConfigs(Display *dpy, int screen, int *nelements)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    *nelements = 0;
    if (!screen_ok(d, screen) || d->nconfigs[screen] == 0) return NULL;
    int n = d->nconfigs[screen];
    /* The client frees the list with XFree, which is free(). */
    GLXFBConfig *list = malloc((size_t)n * sizeof(*list));
    if (!list) return NULL;
    for (int i = 0; i < n; i++) list[i] = (GLXFBConfig)&d->configs[screen][i];
    *nelements = n;
    return list;
}

SGL_EXPORT GLXFBConfig *glXChooseFBConfig(Display *dpy, int screen, const int *attrib_list, int *nelements)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    *nelements = 0;
    if (!screen_ok(d, screen)) return NULL;
    int n = d->nconfigs[screen];
    const sgl_glx_config **out = malloc((size_t)(n ? n : 1) * sizeof(*out));
    if (!out) return NULL;
    int found = 0;
    if (!sgl_glx_choose(d->configs[screen], n, attrib_list, true, out, &found)) {
        free(out);
        sgl_glx_error(dpy, BadValue, 0, X_GLXGetFBConfigs);
        return NULL;
    }
    if (found == 0) {
        free(out);
        return NULL;
    }
    *nelements = found;
    return (GLXFBConfig *)out;
}

SGL_EXPORT int glXGetFBConfigAttrib(Display *dpy, GLXFBConfig config, int attribute, int *value)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = (const sgl_glx_config *)config;
    if (!sgl_glx_config_valid(d, c)) return GLX_BAD_VISUAL;
    return sgl_glx_config_attrib(c, attribute, value) ? Success : GLX_BAD_ATTRIBUTE;
}

static XVisualInfo *visual_info(Display *dpy, const sgl_glx_config *c)
{
    XVisualInfo tmpl = {.visualid = c->visualid, .screen = c->screen};
    int n = 0;
    XVisualInfo *vi = XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &tmpl, &n);
    return n > 0 ? vi : NULL;
}

SGL_EXPORT XVisualInfo *glXGetVisualFromFBConfig(Display *dpy, GLXFBConfig config)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    const sgl_glx_config *c = (const sgl_glx_config *)config;
    if (!sgl_glx_config_valid(d, c) || !c->visualid) return NULL;
    XVisualInfo *vi = visual_info(dpy, c);
    /* A context later made with glXCreateContext on this visual gets this
     * config's buffers. */
    if (vi) sgl_glx_bind_visual(d, c->screen, c->visualid, c);
    return vi;
}

SGL_EXPORT XVisualInfo *glXChooseVisual(Display *dpy, int screen, int *attrib_list)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    if (!screen_ok(d, screen)) return NULL;
    int n = d->nconfigs[screen];
    const sgl_glx_config **out = malloc((size_t)(n ? n : 1) * sizeof(*out));
    if (!out) return NULL;
    int found = 0;
    bool ok = sgl_glx_choose(d->configs[screen], n, attrib_list, false, out, &found);
    const sgl_glx_config *best = ok && found ? out[0] : NULL;
    free(out);
    if (!ok) {
        sgl_glx_error(dpy, BadValue, 0, 0);
        return NULL;
    }
    if (!best) return NULL;
    XVisualInfo *vi = visual_info(dpy, best);
    if (vi) sgl_glx_bind_visual(d, screen, best->visualid, best);
    return vi;
}

SGL_EXPORT int glXGetConfig(Display *dpy, XVisualInfo *vis, int attrib, int *value)
{
    sgl_glx_display *d = sgl_glx_display_get(dpy);
    if (!d || !vis) return GLX_NO_EXTENSION;
    if (!screen_ok(d, vis->screen)) return GLX_BAD_SCREEN;
    const sgl_glx_config *c = sgl_glx_config_for_visual(d, vis->screen, vis->visualid);
    if (!c) {
        /* GLX 1.4 §3.4: a visual without GL support answers GLX_USE_GL
         * with False and everything else with GLX_BAD_VISUAL. */
        if (attrib == GLX_USE_GL) {
            *value = False;
            return Success;
        }
        return GLX_BAD_VISUAL;
    }
    if (attrib == GLX_FBCONFIG_ID || attrib == GLX_DRAWABLE_TYPE || attrib == GLX_RENDER_TYPE ||
        attrib == GLX_X_RENDERABLE || attrib == GLX_VISUAL_ID || attrib == GLX_MAX_PBUFFER_WIDTH ||
        attrib == GLX_MAX_PBUFFER_HEIGHT || attrib == GLX_MAX_PBUFFER_PIXELS || attrib == GLX_SCREEN) {
        /* FBConfig-only attributes are not glXGetConfig attributes. */
        if (attrib != GLX_VISUAL_ID && attrib != GLX_FBCONFIG_ID) return GLX_BAD_ATTRIBUTE;
    }
    return sgl_glx_config_attrib(c, attrib, value) ? Success : GLX_BAD_ATTRIBUTE;
}
