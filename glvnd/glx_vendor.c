/* libGLX_softgl.so.0: softgl as a vendor library of libglvnd's libGLX.so.0
 * (the GLX vendor ABI of glvnd/libglxabi.h, version 1.x), chosen per
 * process with __GLX_VENDOR_LIBRARY_NAME=softgl. glvnd's libGLX.so.0
 * implements GLX 1.4 itself and calls the vendor's functions, which
 * getProcAddress gives (softgl's glXGetProcAddressARB: every GLX and GL
 * entry point softgl has). GLX extension functions that glvnd does not
 * know need a dispatch function of the vendor's (getDispatchAddress):
 * they find the vendor of their display object through glvnd's exports
 * and call its implementation from the dispatch table slot glvnd assigned
 * (setDispatchIndex). */
#include <GL/glx.h>
#include <glvnd/libglxabi.h>

#include <string.h>

#include "softgl_dl.h"

static const __GLXapiExports *glvnd;

typedef void *(*get_proc_fn)(const GLubyte *);

static void *softgl_proc(const GLubyte *name)
{
    static get_proc_fn get;
    if (!get) get = (get_proc_fn)sgl_glvnd_softgl_sym("glXGetProcAddressARB");
    return get ? get(name) : NULL;
}

/* The extension functions softgl exports that glvnd's libGLX.so.0 does
 * not implement, each with its dispatch table index. */
enum { CREATE_CONTEXT_ATTRIBS, SWAP_INTERVAL_EXT, SWAP_INTERVAL_MESA, GET_SWAP_INTERVAL_MESA, SWAP_INTERVAL_SGI, NEXT };
static const char *const ext_names[NEXT] = {
    "glXCreateContextAttribsARB", "glXSwapIntervalEXT", "glXSwapIntervalMESA", "glXGetSwapIntervalMESA",
    "glXSwapIntervalSGI",
};
static int ext_index[NEXT] = {-1, -1, -1, -1, -1};

static __GLXextFuncPtr entry(__GLXvendorInfo *vendor, int which)
{
    return vendor && ext_index[which] >= 0 ? glvnd->fetchDispatchEntry(vendor, ext_index[which]) : NULL;
}

typedef GLXContext (*create_attribs_fn)(Display *, GLXFBConfig, GLXContext, Bool, const int *);
static GLXContext d_glXCreateContextAttribsARB(Display *dpy, GLXFBConfig config, GLXContext share, Bool direct,
                                               const int *attribs)
{
    /* The vendor of the config creates the context, and glvnd must learn
     * that the context is this vendor's (libglxabi.h,
     * addVendorContextMapping). */
    __GLXvendorInfo *v = glvnd->vendorFromFBConfig(dpy, config);
    create_attribs_fn f = (create_attribs_fn)entry(v, CREATE_CONTEXT_ATTRIBS);
    if (!f) return NULL;
    GLXContext c = f(dpy, config, share, direct, attribs);
    if (c && glvnd->addVendorContextMapping(dpy, c, v) != 0) {
        void (*destroy)(Display *, GLXContext) = (void (*)(Display *, GLXContext))softgl_proc((const GLubyte *)"glXDestroyContext");
        if (destroy) destroy(dpy, c);
        return NULL;
    }
    return c;
}

static void d_glXSwapIntervalEXT(Display *dpy, GLXDrawable drawable, int interval)
{
    void (*f)(Display *, GLXDrawable, int) =
        (void (*)(Display *, GLXDrawable, int))entry(glvnd->vendorFromDrawable(dpy, drawable), SWAP_INTERVAL_EXT);
    if (f) f(dpy, drawable, interval);
}

/* The MESA and SGI swap calls act on the current context's drawable. */
static int d_glXSwapIntervalMESA(unsigned interval)
{
    int (*f)(unsigned) = (int (*)(unsigned))entry(glvnd->getCurrentDynDispatch(), SWAP_INTERVAL_MESA);
    return f ? f(interval) : GLX_BAD_CONTEXT;
}

static int d_glXGetSwapIntervalMESA(void)
{
    int (*f)(void) = (int (*)(void))entry(glvnd->getCurrentDynDispatch(), GET_SWAP_INTERVAL_MESA);
    return f ? f() : 0;
}

static int d_glXSwapIntervalSGI(int interval)
{
    int (*f)(int) = (int (*)(int))entry(glvnd->getCurrentDynDispatch(), SWAP_INTERVAL_SGI);
    return f ? f(interval) : GLX_BAD_CONTEXT;
}

static void *const ext_dispatch[NEXT] = {
    (void *)d_glXCreateContextAttribsARB, (void *)d_glXSwapIntervalEXT, (void *)d_glXSwapIntervalMESA,
    (void *)d_glXGetSwapIntervalMESA, (void *)d_glXSwapIntervalSGI,
};

static int ext_find(const GLubyte *name)
{
    for (int i = 0; i < NEXT; i++)
        if (strcmp((const char *)name, ext_names[i]) == 0) return i;
    return -1;
}

/* softgl's GLX is all on the client side (XPutImage/MIT-SHM): every screen
 * of every server works, with or without a GLX extension there. */
static Bool is_screen_supported(Display *dpy, int screen)
{
    (void)dpy;
    (void)screen;
    return True;
}

static void *get_proc_address(const GLubyte *name) { return softgl_proc(name); }

static void *get_dispatch_address(const GLubyte *name)
{
    int i = ext_find(name);
    return i >= 0 ? ext_dispatch[i] : NULL;
}

static void set_dispatch_index(const GLubyte *name, int index)
{
    int i = ext_find(name);
    if (i >= 0) ext_index[i] = index;
}

__attribute__((visibility("default"))) Bool __glx_Main(uint32_t version, const __GLXapiExports *exports,
                                                        __GLXvendorInfo *vendor, __GLXapiImports *imports)
{
    (void)vendor;
    /* The major version this was built for, and at least its minor one. */
    if (GLX_VENDOR_ABI_GET_MAJOR_VERSION(version) != GLX_VENDOR_ABI_MAJOR_VERSION || version < GLX_VENDOR_ABI_VERSION)
        return False;
    if (!sgl_glvnd_softgl_sym("glXGetProcAddressARB")) return False;
    glvnd = exports;
    imports->isScreenSupported = is_screen_supported;
    imports->getProcAddress = get_proc_address;
    imports->getDispatchAddress = get_dispatch_address;
    imports->setDispatchIndex = set_dispatch_index;
    /* No error notification and no entry-point patching (optional). */
    imports->notifyError = NULL;
    imports->isPatchSupported = NULL;
    imports->initiatePatch = NULL;
    imports->releasePatch = NULL;
    imports->patchThreadAttach = NULL;
    return True;
}
