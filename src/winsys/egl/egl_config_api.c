/* eglGetConfigs, eglChooseConfig and eglGetConfigAttrib (EGL 1.5 §3.4):
 * the display and argument checks around egl_config.c. */
#include "winsys/egl/egl_internal.h"

#include <stdlib.h>

SGL_EXPORT EGLBoolean EGLAPIENTRY eglGetConfigs(EGLDisplay dpy, EGLConfig *configs, EGLint config_size,
                                                EGLint *num_config)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    EGLBoolean r = EGL_FALSE;
    if (d) {
        if (!num_config) {
            r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        } else {
            /* configs NULL: only the number of configs is returned. */
            int n = configs ? SGL_MIN(SGL_MAX(config_size, 0), d->nconfigs) : d->nconfigs;
            for (int i = 0; configs && i < n; i++) configs[i] = (EGLConfig)&d->configs[i];
            *num_config = n;
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}

/* EGL_MATCH_NATIVE_PIXMAP names an X pixmap: its depth decides which
 * configs can render to it. -1 for an attribute list without it, 0 with
 * a handle that is no pixmap (table 3.4: then nothing matches). */
static EGLint pixmap_depth(sgl_egl_display *d, const EGLint *attribs)
{
    for (const EGLint *a = attribs; a && a[0] != EGL_NONE; a += 2) {
        if (a[0] != EGL_MATCH_NATIVE_PIXMAP || a[1] == EGL_NONE || a[1] == EGL_DONT_CARE) continue;
        if (!d->dpy) return 0;
        Window root;
        int x, y;
        unsigned w, h, border, depth;
        sgl_glx_trap_begin(d->dpy);
        Status ok = XGetGeometry(d->dpy, (Drawable)(unsigned)a[1], &root, &x, &y, &w, &h, &border, &depth);
        int err = sgl_glx_trap_end(d->dpy);
        return ok && !err ? (EGLint)depth : 0;
    }
    return -1;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglChooseConfig(EGLDisplay dpy, const EGLint *attrib_list, EGLConfig *configs,
                                                  EGLint config_size, EGLint *num_config)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    EGLBoolean r = EGL_FALSE;
    if (d) {
        if (!num_config) {
            r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        } else {
            const sgl_egl_config **out = malloc((size_t)(d->nconfigs ? d->nconfigs : 1) * sizeof(*out));
            int n = 0;
            EGLint err = out ? sgl_egl_choose(d->configs, d->nconfigs, attrib_list, pixmap_depth(d, attrib_list),
                                              configs ? out : NULL, SGL_MAX(config_size, 0), &n)
                             : EGL_BAD_ALLOC;
            if (err == EGL_SUCCESS) {
                for (int i = 0; configs && i < n; i++) configs[i] = (EGLConfig)out[i];
                *num_config = n;
                r = sgl_egl_ok(EGL_TRUE);
            } else {
                r = sgl_egl_fail(err, EGL_FALSE);
            }
            free(out);
        }
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglGetConfigAttrib(EGLDisplay dpy, EGLConfig config, EGLint attribute,
                                                     EGLint *value)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    EGLBoolean r = EGL_FALSE;
    if (d) {
        const sgl_egl_config *c = sgl_egl_config_check(d, config);
        EGLint v;
        if (!c) r = sgl_egl_fail(EGL_BAD_CONFIG, EGL_FALSE);
        else if (!sgl_egl_config_attrib(c, attribute, &v)) r = sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
        else if (!value) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        else {
            *value = v;
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}
