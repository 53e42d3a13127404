/* EGL displays (EGL 1.5 §3.2) on three platforms: X11 (an Xlib Display*,
 * EGL_KHR_platform_x11 / EGL_EXT_platform_x11), surfaceless
 * (EGL_MESA_platform_surfaceless: pbuffers and surfaceless contexts only)
 * and device (EGL_EXT_platform_device on the one software device). A
 * display handle stays valid for the life of the process (§3.2: getting
 * the same native display again gives the same handle); eglTerminate only
 * takes it back to the uninitialized state. Also where handles clients
 * pass back are checked. */
#include "winsys/egl/egl_internal.h"

#include <stdlib.h>
#include <string.h>

static sgl_egl_display *displays;

sgl_egl_display *sgl_egl_display_lookup(EGLDisplay dpy)
{
    for (sgl_egl_display *d = displays; d; d = d->next)
        if ((EGLDisplay)d == dpy) return d;
    return NULL;
}

sgl_egl_display *sgl_egl_display_check(EGLDisplay dpy)
{
    sgl_egl_display *d = sgl_egl_display_lookup(dpy);
    if (!d) return sgl_egl_fail(EGL_BAD_DISPLAY, NULL);
    if (!d->initialized) return sgl_egl_fail(EGL_NOT_INITIALIZED, NULL);
    return d;
}

const sgl_egl_config *sgl_egl_config_check(const sgl_egl_display *d, EGLConfig config)
{
    const sgl_egl_config *c = config;
    if (!d->configs || c < d->configs || c >= d->configs + d->nconfigs) return NULL;
    return c;
}

sgl_egl_surface *sgl_egl_surface_check(const sgl_egl_display *d, EGLSurface surface)
{
    for (sgl_egl_surface *s = d->surfaces; s; s = s->next)
        if ((EGLSurface)s == surface) return s;
    return NULL;
}

sgl_egl_context *sgl_egl_context_check(const sgl_egl_display *d, EGLContext ctx)
{
    for (sgl_egl_context *c = d->contexts; c; c = c->next)
        if ((EGLContext)c == ctx) return c;
    return NULL;
}

/* The one display per (platform, native display, screen). */
static EGLDisplay get_display(EGLenum platform, void *native, int screen)
{
    sgl_egl_display *d;
    for (d = displays; d; d = d->next)
        if (d->platform == platform && d->native == native && d->screen == screen) return sgl_egl_ok((EGLDisplay)d);
    d = calloc(1, sizeof(*d));
    if (!d) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_DISPLAY);
    d->platform = platform;
    d->native = native;
    d->screen = screen;
    d->next = displays;
    displays = d;
    return sgl_egl_ok((EGLDisplay)d);
}

/* EGL_DEFAULT_DISPLAY (and eglGetDisplay in general) has no platform of
 * its own: EGL_PLATFORM chooses one as it does for Mesa ("x11",
 * "surfaceless", "device"); otherwise the X server named by DISPLAY, and
 * with no DISPLAY the surfaceless platform, so headless programs work
 * with no X server at all. */
static EGLenum default_platform(void)
{
    const char *p = getenv("EGL_PLATFORM");
    if (p && strcmp(p, "x11") == 0) return EGL_PLATFORM_X11_KHR;
    if (p && strcmp(p, "surfaceless") == 0) return EGL_PLATFORM_SURFACELESS_MESA;
    if (p && strcmp(p, "device") == 0) return EGL_PLATFORM_DEVICE_EXT;
    const char *x = getenv("DISPLAY");
    return x && *x ? EGL_PLATFORM_X11_KHR : EGL_PLATFORM_SURFACELESS_MESA;
}

SGL_EXPORT EGLDisplay EGLAPIENTRY eglGetDisplay(EGLNativeDisplayType display_id)
{
    sgl_egl_lock();
    EGLDisplay r;
    if (display_id == EGL_DEFAULT_DISPLAY) {
        EGLenum p = default_platform();
        r = get_display(p, p == EGL_PLATFORM_DEVICE_EXT ? sgl_egl_the_device() : NULL,
                        p == EGL_PLATFORM_X11_KHR ? -1 : 0);
    } else {
        /* On this EGL a native display is an Xlib Display* (eglplatform.h). */
        r = get_display(EGL_PLATFORM_X11_KHR, display_id, -1);
    }
    sgl_egl_unlock();
    return r;
}

/* eglGetPlatformDisplay with its attributes already read as EGLAttrib. */
static EGLDisplay platform_display(EGLenum platform, void *native, const EGLAttrib *attribs, bool int_attribs,
                                   const EGLint *iattribs)
{
    int screen = -1;
    for (int i = 0;; i += 2) {
        EGLAttrib name = int_attribs ? (iattribs ? iattribs[i] : EGL_NONE) : (attribs ? attribs[i] : EGL_NONE);
        if (name == EGL_NONE) break;
        EGLAttrib value = int_attribs ? iattribs[i + 1] : attribs[i + 1];
        /* EGL_KHR_platform_x11: the screen is the only attribute, and only
         * on X11; anything else is EGL_BAD_ATTRIBUTE. */
        if (platform == EGL_PLATFORM_X11_KHR && name == EGL_PLATFORM_X11_SCREEN_KHR) {
            if (value < 0) return sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_NO_DISPLAY);
            screen = (int)value;
            continue;
        }
        return sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_NO_DISPLAY);
    }
    switch (platform) {
    case EGL_PLATFORM_X11_KHR:
        /* EGL_DEFAULT_DISPLAY opens the X server named by DISPLAY at
         * eglInitialize; screen -1: the display's default screen. */
        return get_display(EGL_PLATFORM_X11_KHR, native, screen);
    case EGL_PLATFORM_SURFACELESS_MESA:
        /* "native_display must be EGL_DEFAULT_DISPLAY" */
        if (native != EGL_DEFAULT_DISPLAY) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
        return get_display(platform, NULL, 0);
    case EGL_PLATFORM_DEVICE_EXT:
        /* EGL_EXT_platform_device: native_display is an EGLDeviceEXT. */
        if (native != sgl_egl_the_device()) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
        return get_display(platform, native, 0);
    default:
        /* EGL 1.5 §3.2: "EGL_BAD_PARAMETER is generated if platform has
         * an invalid value". */
        return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
    }
}

SGL_EXPORT EGLDisplay EGLAPIENTRY eglGetPlatformDisplay(EGLenum platform, void *native_display,
                                                        const EGLAttrib *attrib_list)
{
    sgl_egl_lock();
    EGLDisplay r = platform_display(platform, native_display, attrib_list, false, NULL);
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLDisplay EGLAPIENTRY eglGetPlatformDisplayEXT(EGLenum platform, void *native_display,
                                                           const EGLint *attrib_list)
{
    sgl_egl_lock();
    EGLDisplay r = platform_display(platform, native_display, NULL, true, attrib_list);
    sgl_egl_unlock();
    return r;
}

static bool init_x11(sgl_egl_display *d)
{
    if (!d->dpy) {
        if (d->native) {
            d->dpy = d->native;
        } else {
            d->dpy = XOpenDisplay(NULL);
            if (!d->dpy) return false;
            d->own_dpy = true;
        }
    }
    int screen = d->screen < 0 ? DefaultScreen(d->dpy) : d->screen;
    if (screen >= ScreenCount(d->dpy)) return false;
    sgl_glx_display *g = sgl_glx_display_get(d->dpy);
    if (!g || !g->configs) return false;
    d->configs = calloc(SGL_EGL_MAX_CONFIGS, sizeof(*d->configs));
    if (!d->configs) return false;
    d->nconfigs = sgl_egl_configs_build(d->configs, SGL_EGL_MAX_CONFIGS, g->configs[screen], g->nconfigs[screen]);
    return true;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglInitialize(EGLDisplay dpy, EGLint *major, EGLint *minor)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_lookup(dpy);
    EGLBoolean ok = EGL_FALSE;
    if (!d) {
        sgl_egl_set_error(EGL_BAD_DISPLAY);
        goto out;
    }
    if (!d->initialized) {
        /* The configs are made once and kept across eglTerminate: current
         * surfaces that outlive it still point at theirs. */
        if (!d->configs) {
            if (d->platform == EGL_PLATFORM_X11_KHR) {
                if (!init_x11(d)) {
                    if (d->own_dpy) XCloseDisplay(d->dpy);
                    d->dpy = NULL;
                    d->own_dpy = false;
                    free(d->configs);
                    d->configs = NULL;
                    /* §3.2: "EGL_NOT_INITIALIZED if dpy cannot be initialized" */
                    sgl_egl_set_error(EGL_NOT_INITIALIZED);
                    goto out;
                }
            } else {
                d->configs = calloc(SGL_EGL_MAX_CONFIGS, sizeof(*d->configs));
                if (!d->configs) {
                    sgl_egl_set_error(EGL_BAD_ALLOC);
                    goto out;
                }
                d->nconfigs = sgl_egl_configs_build(d->configs, SGL_EGL_MAX_CONFIGS, NULL, 0);
            }
        } else if (d->platform == EGL_PLATFORM_X11_KHR && !d->dpy) {
            /* Re-initialized after eglTerminate closed its own connection. */
            d->dpy = XOpenDisplay(NULL);
            if (!d->dpy) {
                sgl_egl_set_error(EGL_NOT_INITIALIZED);
                goto out;
            }
            d->own_dpy = true;
        }
        d->initialized = true;
    }
    if (major) *major = 1;
    if (minor) *minor = 5;
    ok = sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return ok;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglTerminate(EGLDisplay dpy)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_lookup(dpy);
    EGLBoolean ok = EGL_FALSE;
    if (!d) {
        sgl_egl_set_error(EGL_BAD_DISPLAY);
    } else {
        if (d->initialized) {
            /* §3.2: every object of the display is marked for deletion;
             * contexts and surfaces current to some thread are deleted
             * when they are released, and their handles are invalid now. */
            sgl_egl_syncs_terminate(d);
            sgl_egl_contexts_terminate(d);
            sgl_egl_surfaces_terminate(d);
            d->initialized = false;
            if (d->own_dpy) {
                /* GLX's close hook marks drawables still current dead:
                 * their memory stays for rendering until released. */
                XCloseDisplay(d->dpy);
                d->dpy = NULL;
                d->own_dpy = false;
            }
        }
        ok = sgl_egl_ok(EGL_TRUE);
    }
    sgl_egl_unlock();
    return ok;
}
