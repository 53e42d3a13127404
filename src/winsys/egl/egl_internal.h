/* EGL 1.5 (issue 12), sharing the one GL state of the process with GLX and
 * OSMesa. Window and pixmap surfaces on the X11 platform are GLX drawables
 * (src/winsys/glx/: their XImage colour buffers, presentation, resize and
 * swap); pbuffers are softgl memory on every platform. This header is
 * shared by the files of src/winsys/egl/ only:
 *   egl_error.c     the calling thread's error (EGL 1.5 §3.1), eglGetError
 *   egl_display.c   platforms (X11, surfaceless, device), displays, handles,
 *                   eglInitialize/eglTerminate (§3.2)
 *   egl_device.c    the one software device (EGL_EXT_device_*)
 *   egl_config.c    configs, matching and sorting (§3.4; no display needed)
 *   egl_config_api.c eglGetConfigs, eglChooseConfig, eglGetConfigAttrib
 *   egl_surface.c   window, pixmap and pbuffer surfaces (§3.5), swap (§3.10)
 *   egl_context.c   eglBindAPI, contexts, make-current (§3.7), waits (§3.8)
 *   egl_sync.c      fence syncs (§3.8.1, EGL_KHR_fence_sync)
 *   egl_proc.c      eglGetProcAddress (§3.10)
 *   egl_strings.c   eglQueryString, client and display extensions (§3.3) */
#ifndef SGL_EGL_INTERNAL_H
#define SGL_EGL_INTERNAL_H

#include "common.h"
#include "fb/framebuffer.h"
#include "winsys/glx/glx_internal.h"

#define EGL_EGLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>

struct sgl_context;

/* One EGL framebuffer configuration (EGL 1.5 §3.4, table 3.1). Its address
 * is the EGLConfig handle clients see. */
typedef struct sgl_egl_config {
    EGLint id;                 /* EGL_CONFIG_ID, 1-based */
    sgl_pixel_format format;   /* pbuffer colour buffers */
    EGLint red, green, blue, alpha;
    EGLint depth, stencil;
    EGLint samples;            /* EGL_SAMPLES: 0, or SGL_SAMPLES with a multisample buffer (fb/sample_store.h) */
    EGLint surface_types;      /* EGL_WINDOW_BIT | EGL_PIXMAP_BIT | EGL_PBUFFER_BIT | ... */
    EGLint native_visual_id;   /* X11: the visual of its windows and pixmaps; 0 without one */
    EGLint native_visual_type; /* TrueColor on X11, EGL_NONE elsewhere */
    /* X11 window/pixmap surfaces (has_glx): the GLX configs of that visual
     * with the same ancillary buffers, double- and single-buffered. Copies,
     * so they outlive the client's XCloseDisplay (the GLX drawables of
     * current surfaces point at them). */
    bool has_glx;
    sgl_glx_config glx_double, glx_single;
} sgl_egl_config;

typedef struct sgl_egl_surface sgl_egl_surface;
typedef struct sgl_egl_context sgl_egl_context;
typedef struct sgl_egl_sync sgl_egl_sync;

typedef struct sgl_egl_display {
    struct sgl_egl_display *next;
    EGLenum platform;          /* EGL_PLATFORM_X11_KHR, _SURFACELESS_MESA, _DEVICE_EXT */
    void *native;              /* what the display was got for (Display*, device, NULL) */
    int screen;                /* X11: EGL_PLATFORM_X11_SCREEN_KHR */
    bool initialized;
    Display *dpy;              /* X11, while initialized */
    bool own_dpy;              /* opened by eglInitialize (EGL_DEFAULT_DISPLAY) */
    sgl_egl_config *configs;
    int nconfigs;
    sgl_egl_surface *surfaces; /* live (not destroyed) objects, for handle checks */
    sgl_egl_context *contexts;
    sgl_egl_sync *syncs;
} sgl_egl_display;

struct sgl_egl_surface {
    sgl_egl_surface *next;
    sgl_egl_display *disp;
    EGLint type;               /* EGL_WINDOW_BIT, EGL_PIXMAP_BIT, EGL_PBUFFER_BIT */
    const sgl_egl_config *config;
    int refcount;              /* 1 until destroyed, +1 per context it is current to */
    sgl_glx_drawable *drawable;/* window and pixmap surfaces */
    sgl_framebuffer own_fb;    /* pbuffers */
    void *color_memory;
    sgl_framebuffer *fb;       /* &drawable->fb or &own_fb */
    EGLint render_buffer;      /* EGL_BACK_BUFFER or EGL_SINGLE_BUFFER */
    EGLint swap_behavior;      /* EGL_BUFFER_PRESERVED or EGL_BUFFER_DESTROYED */
    EGLint largest_pbuffer;
    EGLint texture_format, texture_target, mipmap_texture, mipmap_level;
    EGLint multisample_resolve;
    EGLint gl_colorspace;
    EGLNativeWindowType native; /* window or pixmap XID */
};

struct sgl_egl_context {
    sgl_egl_context *next;
    sgl_egl_display *disp;
    struct sgl_context *gl;
    const sgl_egl_config *config;
    EGLenum api;               /* EGL_OPENGL_API or EGL_OPENGL_ES_API (OpenGL ES 1.1 or 2.0) */
    EGLint major, minor, flags, profile;
    bool destroyed;            /* eglDestroyContext while current: freed at release */
    bool current;              /* current to some thread */
    sgl_egl_surface *draw, *read;
};

struct sgl_egl_sync {
    sgl_egl_sync *next;
    sgl_egl_display *disp;
    EGLenum type;
    EGLint status;
};

/* Every entry point holds this while it looks at or changes EGL objects
 * (recursive: an entry point may call another's helpers). */
SGL_HIDDEN void sgl_egl_lock(void);
SGL_HIDDEN void sgl_egl_unlock(void);

/* ---- egl_error.c ---- */
/* Record code as the calling thread's error (EGL 1.5 §3.1: every call
 * sets it, EGL_SUCCESS on success). Both return the failure value given,
 * so entry points can write `return sgl_egl_fail(EGL_BAD_DISPLAY, EGL_FALSE)`. */
SGL_HIDDEN void sgl_egl_set_error(EGLint code);
#define sgl_egl_fail(code, value) (sgl_egl_set_error(code), (value))
#define sgl_egl_ok(value) (sgl_egl_set_error(EGL_SUCCESS), (value))

/* ---- egl_display.c ---- */
/* The display for a handle if it is one (else NULL: EGL_BAD_DISPLAY). */
SGL_HIDDEN sgl_egl_display *sgl_egl_display_lookup(EGLDisplay dpy);
/* The display for a handle that must be initialized: sets
 * EGL_BAD_DISPLAY / EGL_NOT_INITIALIZED and returns NULL otherwise. */
SGL_HIDDEN sgl_egl_display *sgl_egl_display_check(EGLDisplay dpy);
SGL_HIDDEN const sgl_egl_config *sgl_egl_config_check(const sgl_egl_display *d, EGLConfig config);
SGL_HIDDEN sgl_egl_surface *sgl_egl_surface_check(const sgl_egl_display *d, EGLSurface surface);
SGL_HIDDEN sgl_egl_context *sgl_egl_context_check(const sgl_egl_display *d, EGLContext ctx);

/* ---- egl_device.c ---- */
SGL_HIDDEN EGLDeviceEXT sgl_egl_the_device(void);

/* ---- egl_config.c (no display needed: unit-testable) ---- */
/* The configs of a display: 8888 with and without alpha and 565, each
 * with the usual depth/stencil pairs. On X11 (glx_configs non-NULL) a
 * config whose layout a visual of the screen has can also make window and
 * pixmap surfaces of that visual. Returns the count written to out. */
/* How many configs sgl_egl_configs_build makes at most: 3 layouts x 4
 * ancillary pairs, without and with a multisample buffer. */
#define SGL_EGL_MAX_CONFIGS 24
SGL_HIDDEN int sgl_egl_configs_build(sgl_egl_config *out, int cap, const sgl_glx_config *glx_configs,
                                     int nglx);
/* eglChooseConfig's matching (table 3.4) and sorting (§3.4.1.2): the
 * matches best first in out (at most cap; out NULL: only count them) and
 * their count in *n. pixmap_depth: the X depth of the pixmap named by
 * EGL_MATCH_NATIVE_PIXMAP, looked up by the caller. Returns EGL_SUCCESS,
 * EGL_BAD_ATTRIBUTE or EGL_BAD_ALLOC. */
SGL_HIDDEN EGLint sgl_egl_choose(const sgl_egl_config *configs, int nconfigs, const EGLint *attribs,
                                 EGLint pixmap_depth, const sgl_egl_config **out, int cap, int *n);
/* eglGetConfigAttrib: false for an attribute that is not one (table 3.1). */
SGL_HIDDEN bool sgl_egl_config_attrib(const sgl_egl_config *c, EGLint attribute, EGLint *value);

/* ---- egl_surface.c ---- */
/* Drop one reference (destroy or release from a context); the last one
 * frees the surface. */
SGL_HIDDEN void sgl_egl_surface_unref(sgl_egl_surface *s);
/* eglTerminate: every surface of d is destroyed (current ones at release). */
SGL_HIDDEN void sgl_egl_surfaces_terminate(sgl_egl_display *d);

/* ---- egl_context.c ---- */
SGL_HIDDEN sgl_egl_context *sgl_egl_current_context(void);
SGL_HIDDEN EGLenum sgl_egl_bound_api(void);
SGL_HIDDEN void sgl_egl_contexts_terminate(sgl_egl_display *d);

/* ---- egl_sync.c ---- */
SGL_HIDDEN void sgl_egl_syncs_terminate(sgl_egl_display *d);

/* ---- egl_strings.c ---- */
SGL_HIDDEN const char *sgl_egl_client_extensions(void);

#endif
