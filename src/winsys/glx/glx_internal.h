/* GLX over Xlib, entirely on the client side (issue 5). softgl renders into
 * its own memory and copies finished frames into X windows with XPutImage or
 * MIT-SHM XShmPutImage, so the X server needs no GLX extension, no DRI and
 * no GPU. This header is shared by the files of src/winsys/glx/ only:
 *   glx_config.c    X visuals -> GLX configs, attribute matching (GLX 1.4 §3.3.3)
 *   glx_display.c   per-Display bookkeeping, cleanup at XCloseDisplay
 *   glx_context.c   contexts, make-current, GLX_ARB_create_context
 *   glx_drawable.c  windows, pixmaps, pbuffers, their softgl framebuffers, resize
 *   glx_present.c   copying a colour buffer to the X drawable
 *   glx_swap.c      glXSwapBuffers, swap control, glXWaitGL/X, flush hook
 *   glx_proc.c      glXGetProcAddress(ARB)
 *   glx_strings.c   version, extension and vendor strings
 *   glx_error.c     delivering GLX protocol errors to the client's handler */
#ifndef SGL_GLX_INTERNAL_H
#define SGL_GLX_INTERNAL_H

#include "common.h"
#include "fb/framebuffer.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <GL/glx.h>
#include <time.h>

/* One GLX framebuffer configuration (GLX 1.4 §3.3.3, table 3.1). The
 * struct's address is the GLXFBConfig handle clients see. */
typedef struct sgl_glx_config {
    int id;                   /* GLX_FBCONFIG_ID, 1-based, unique per screen list */
    VisualID visualid;        /* X visual the config renders for (0: none) */
    int visual_class;         /* TrueColor / DirectColor */
    int depth;                /* X depth of the visual */
    int screen;
    sgl_pixel_format format;  /* how a pixel of that visual is laid out in an XImage */
    int bits_per_pixel;       /* of the XImage (32, 24 or 16) */
    int red_bits, green_bits, blue_bits, alpha_bits;
    bool double_buffer;
    int depth_bits, stencil_bits;
    int accum_bits;           /* per channel, red = green = blue = alpha */
    int caveat;               /* GLX_NONE or GLX_SLOW_CONFIG */
    int drawable_types;       /* GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT */
    int samples;              /* GLX_SAMPLES: 0, or SGL_SAMPLES with a multisample buffer (fb/sample_store.h) */
} sgl_glx_config;

/* Everything softgl knows about one X connection. */
typedef struct sgl_glx_display {
    Display *dpy;
    struct sgl_glx_display *next;
    XExtCodes *codes;         /* from XAddExtension: close-display hook */
    int nscreens;
    sgl_glx_config **configs; /* per screen: array of nconfigs[s] */
    int *nconfigs;
    /* glXChooseVisual/glXCreateContext speak in XVisualInfo, which names an
     * X visual, not a config: remember which config each visual last stood
     * for (per screen, a small list). */
    struct sgl_glx_visual_binding {
        VisualID visualid;
        int screen;
        const sgl_glx_config *config;
    } *bindings;
    int nbindings, cap_bindings;
    bool shm_available;       /* MIT-SHM usable (local connection, same byte order) */
    struct sgl_glx_drawable *drawables;
} sgl_glx_display;

typedef enum { SGL_GLX_WINDOW, SGL_GLX_PIXMAP, SGL_GLX_PBUFFER } sgl_glx_drawable_kind;

/* A colour buffer shaped as an XImage, so it can be presented directly. */
typedef struct sgl_glx_image {
    XImage *image;
    XShmSegmentInfo shm;
    bool is_shm;
    void *memory;             /* pixel memory (owned here) */
} sgl_glx_image;

typedef struct sgl_glx_drawable {
    struct sgl_glx_drawable *next;
    sgl_glx_display *disp;
    XID xid;                  /* the GLX drawable's XID as the client sees it */
    Drawable x_drawable;      /* X window/pixmap pixels go to (None for pbuffers) */
    sgl_glx_drawable_kind kind;
    const sgl_glx_config *config;
    /* An EGL window of a visual other than its config's, in the same
     * layout: the config with the window's visual and depth, which config
     * then points to (egl_surface.c). */
    sgl_glx_config window_config;
    bool implicit;            /* created by glXMakeCurrent on a bare Window */
    bool dead;                /* X resource vanished: render, never present */
    bool preserved;           /* pbuffer GLX_PRESERVED_CONTENTS */
    int refcount;             /* contexts that have it current (+1 while alive) */
    unsigned long event_mask; /* glXSelectEvent */
    int swap_interval;
    struct timespec last_swap; /* for swap-interval throttling */
    GC gc;
    Visual *visual;
    sgl_framebuffer fb;
    sgl_glx_image img[2];     /* front, back */
} sgl_glx_drawable;

typedef struct sgl_glx_share_group {
    int refcount;
} sgl_glx_share_group;

typedef struct sgl_glx_context {
    struct sgl_context *gl;
    Display *dpy;
    const sgl_glx_config *config;
    sgl_glx_share_group *share;
    int render_type;
    bool current;             /* current to some thread */
    bool destroy_pending;     /* glXDestroyContext while current (GLX 1.4 §3.3.7) */
    XID context_id;           /* GLX_CONTEXT_ID_EXT */
    sgl_glx_drawable *draw, *read;
    XID draw_xid, read_xid;
} sgl_glx_context;

/* ---- glx_display.c ---- */
SGL_HIDDEN sgl_glx_display *sgl_glx_display_get(Display *dpy);
SGL_HIDDEN const sgl_glx_config *sgl_glx_config_for_visual(sgl_glx_display *d, int screen, VisualID vid);
SGL_HIDDEN void sgl_glx_bind_visual(sgl_glx_display *d, int screen, VisualID vid, const sgl_glx_config *c);
SGL_HIDDEN bool sgl_glx_config_valid(sgl_glx_display *d, const sgl_glx_config *c);

/* ---- glx_config.c (no X connection needed: unit-testable) ---- */
/* Describe an X visual as a pixel format; false if softgl cannot render it. */
SGL_HIDDEN bool sgl_glx_visual_format(int visual_class, int depth, int bits_per_pixel,
                                      unsigned long red_mask, unsigned long green_mask,
                                      unsigned long blue_mask, bool host_lsb_first,
                                      sgl_pixel_format *format, int rgba_bits[4]);
/* All configs for one visual appended to out (capacity cap); returns count. */
SGL_HIDDEN int sgl_glx_configs_for_visual(sgl_glx_config *out, int cap, VisualID vid, int visual_class,
                                          int depth, int screen, sgl_pixel_format format,
                                          int bits_per_pixel, const int rgba_bits[4]);
/* Which configs match an attribute list; fbconfig_syntax: glXChooseFBConfig
 * (pairs, GLX 1.3 defaults) vs glXChooseVisual (booleans without values,
 * GLX 1.2 defaults). Returns the matches sorted best first (GLX 1.4 table
 * 3.4) in out, count in *n; false on a bad attribute (BadValue). */
SGL_HIDDEN bool sgl_glx_choose(const sgl_glx_config *configs, int nconfigs, const int *attribs,
                               bool fbconfig_syntax, const sgl_glx_config **out, int *n);
/* glXGetFBConfigAttrib: false for an unknown attribute. */
SGL_HIDDEN bool sgl_glx_config_attrib(const sgl_glx_config *c, int attribute, int *value);

/* ---- glx_drawable.c ---- */
SGL_HIDDEN sgl_glx_drawable *sgl_glx_drawable_find(sgl_glx_display *d, XID xid);
SGL_HIDDEN sgl_glx_drawable *sgl_glx_drawable_create(sgl_glx_display *d, XID xid, Drawable x, sgl_glx_drawable_kind kind,
                                                     const sgl_glx_config *c, int width, int height);
SGL_HIDDEN void sgl_glx_drawable_release(sgl_glx_drawable *dr);
SGL_HIDDEN void sgl_glx_drawable_unlink(sgl_glx_drawable *dr);
SGL_HIDDEN bool sgl_glx_drawable_resize(sgl_glx_drawable *dr, int width, int height);
/* Ask the X server for the window's size and resize when it changed. */
SGL_HIDDEN void sgl_glx_drawable_update_size(sgl_glx_drawable *dr);
SGL_HIDDEN void sgl_glx_drawable_destroy_all(sgl_glx_display *d);

/* ---- glx_present.c ---- */
SGL_HIDDEN bool sgl_glx_image_alloc(sgl_glx_display *d, const sgl_glx_config *c, sgl_glx_image *img,
                                    int width, int height, bool try_shm);
SGL_HIDDEN void sgl_glx_image_free(Display *dpy, sgl_glx_image *img);
/* Copy colour buffer `which` (SGL_FB_FRONT/BACK) to the X drawable. */
SGL_HIDDEN void sgl_glx_present(sgl_glx_drawable *dr, int which);
SGL_HIDDEN bool sgl_glx_shm_probe(Display *dpy);
/* After glFlush/glFinish with dr the draw drawable: present front-buffer
 * rendering (shared with EGL's window and pixmap surfaces). */
SGL_HIDDEN void sgl_glx_drawable_flush(sgl_glx_drawable *dr);

/* ---- glx_swap.c ---- */
/* The swap itself, after the caller's implicit flush (glXSwapBuffers,
 * eglSwapBuffers): throttle to the swap interval, present the back
 * buffer, follow a window resize. No effect on single-buffered ones. */
SGL_HIDDEN void sgl_glx_drawable_swap(sgl_glx_drawable *dr);

/* ---- glx_context.c ---- */
SGL_HIDDEN sgl_glx_context *sgl_glx_current(void);
SGL_HIDDEN void sgl_glx_flush_current(struct sgl_context *gl);

/* ---- glx_error.c ---- */
/* Error base reported by glXQueryExtension: this server has no GLX
 * extension, so softgl picks codes in the extension range itself. */
#define SGL_GLX_ERROR_BASE 230
#define SGL_GLX_EVENT_BASE 90
#define SGL_GLX_MAJOR_OPCODE 150
/* GLX protocol error numbers and request minor opcodes (GLX 1.4 protocol
 * specification), used to label the errors softgl raises. */
enum {
    GLXBadContext = 0, GLXBadDrawable = 2, GLXBadPixmap = 3, GLXBadFBConfig = 9, GLXBadPbuffer = 10,
    GLXBadWindow = 12, GLXBadProfileARB = 13,
};
enum {
    X_GLXCreateContext = 3, X_GLXDestroyContext = 4, X_GLXMakeCurrent = 5, X_GLXIsDirect = 6,
    X_GLXCopyContext = 10, X_GLXSwapBuffers = 11, X_GLXCreateGLXPixmap = 13, X_GLXDestroyGLXPixmap = 15,
    X_GLXGetFBConfigs = 21, X_GLXCreatePixmap = 22, X_GLXDestroyPixmap = 23, X_GLXCreateNewContext = 24,
    X_GLXQueryContext = 25, X_GLXMakeContextCurrent = 26, X_GLXCreatePbuffer = 27, X_GLXDestroyPbuffer = 28,
    X_GLXGetDrawableAttributes = 29, X_GLXChangeDrawableAttributes = 30, X_GLXCreateWindow = 31,
    X_GLXDestroyWindow = 32, X_GLXCreateContextAttribsARB = 34,
};
SGL_HIDDEN void sgl_glx_error(Display *dpy, int error_code, XID resource, int minor_opcode);
/* Catch X errors caused by softgl's own requests between begin and end
 * (end syncs); errors of other requests still reach the client's handler.
 * Returns the first caught error code, 0 if none. */
SGL_HIDDEN void sgl_glx_trap_begin(Display *dpy);
SGL_HIDDEN int sgl_glx_trap_end(Display *dpy);

#endif
