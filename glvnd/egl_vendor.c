/* libEGL_softgl.so.0: softgl as a vendor library of libglvnd's libEGL.so.1
 * (the EGL vendor ABI of glvnd/libeglabi.h, version 0.x), chosen per
 * process with __EGL_VENDOR_LIBRARY_FILENAMES=<its JSON file>. glvnd's
 * libEGL.so.1 implements the core EGL functions, the platform and device
 * client extensions itself and calls the vendor's functions, which
 * getProcAddress gives (softgl's eglGetProcAddress: every EGL and GL entry
 * point softgl has). Display and device extension functions glvnd does not
 * know need a dispatch function of the vendor's (getDispatchAddress): it
 * finds the vendor of its EGLDisplay or EGLDeviceEXT through glvnd's
 * exports and calls that vendor's implementation from the dispatch table
 * slot glvnd assigned (setDispatchIndex). */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glvnd/libeglabi.h>

#include <string.h>

#include "softgl_dl.h"

static const __EGLapiExports *glvnd;

typedef void *(*get_proc_fn)(const char *);

static void *softgl_proc(const char *name)
{
    static get_proc_fn get;
    if (!get) get = (get_proc_fn)sgl_glvnd_softgl_sym("eglGetProcAddress");
    return get ? get(name) : NULL;
}

/* softgl's display and device extension functions that glvnd's
 * libEGL.so.1 does not implement (EGL_KHR_fence_sync, EGL_KHR_wait_sync,
 * EGL_EXT_device_query). */
enum { CREATE_SYNC, DESTROY_SYNC, CLIENT_WAIT_SYNC, GET_SYNC_ATTRIB, WAIT_SYNC, DEVICE_STRING, DEVICE_ATTRIB, NEXT };
static const char *const ext_names[NEXT] = {
    "eglCreateSyncKHR", "eglDestroySyncKHR", "eglClientWaitSyncKHR", "eglGetSyncAttribKHR", "eglWaitSyncKHR",
    "eglQueryDeviceStringEXT", "eglQueryDeviceAttribEXT",
};
static int ext_index[NEXT] = {-1, -1, -1, -1, -1, -1, -1};

/* The vendor's function for `which`, with glvnd told which vendor the
 * call went to (eglGetError asks that one); EGL_BAD_DISPLAY or
 * EGL_BAD_DEVICE_EXT when the object belongs to no vendor. */
static __eglMustCastToProperFunctionPointerType entry(__EGLvendorInfo *vendor, int which, EGLint error)
{
    __eglMustCastToProperFunctionPointerType f =
        vendor && ext_index[which] >= 0 ? glvnd->fetchDispatchEntry(vendor, ext_index[which]) : NULL;
    if (!f) {
        glvnd->setEGLError(error);
        return NULL;
    }
    glvnd->setLastVendor(vendor);
    return f;
}
#define DISPLAY_ENTRY(dpy, which) entry(glvnd->getVendorFromDisplay(dpy), which, EGL_BAD_DISPLAY)
#define DEVICE_ENTRY(dev, which) entry(glvnd->getVendorFromDevice(dev), which, EGL_BAD_DEVICE_EXT)

static EGLSyncKHR d_eglCreateSyncKHR(EGLDisplay dpy, EGLenum type, const EGLint *attribs)
{
    PFNEGLCREATESYNCKHRPROC f = (PFNEGLCREATESYNCKHRPROC)DISPLAY_ENTRY(dpy, CREATE_SYNC);
    return f ? f(dpy, type, attribs) : EGL_NO_SYNC_KHR;
}

static EGLBoolean d_eglDestroySyncKHR(EGLDisplay dpy, EGLSyncKHR sync)
{
    PFNEGLDESTROYSYNCKHRPROC f = (PFNEGLDESTROYSYNCKHRPROC)DISPLAY_ENTRY(dpy, DESTROY_SYNC);
    return f ? f(dpy, sync) : EGL_FALSE;
}

static EGLint d_eglClientWaitSyncKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint flags, EGLTimeKHR timeout)
{
    PFNEGLCLIENTWAITSYNCKHRPROC f = (PFNEGLCLIENTWAITSYNCKHRPROC)DISPLAY_ENTRY(dpy, CLIENT_WAIT_SYNC);
    return f ? f(dpy, sync, flags, timeout) : EGL_FALSE;
}

static EGLBoolean d_eglGetSyncAttribKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint attribute, EGLint *value)
{
    PFNEGLGETSYNCATTRIBKHRPROC f = (PFNEGLGETSYNCATTRIBKHRPROC)DISPLAY_ENTRY(dpy, GET_SYNC_ATTRIB);
    return f ? f(dpy, sync, attribute, value) : EGL_FALSE;
}

static EGLint d_eglWaitSyncKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint flags)
{
    PFNEGLWAITSYNCKHRPROC f = (PFNEGLWAITSYNCKHRPROC)DISPLAY_ENTRY(dpy, WAIT_SYNC);
    return f ? f(dpy, sync, flags) : EGL_FALSE;
}

static const char *d_eglQueryDeviceStringEXT(EGLDeviceEXT dev, EGLint name)
{
    PFNEGLQUERYDEVICESTRINGEXTPROC f = (PFNEGLQUERYDEVICESTRINGEXTPROC)DEVICE_ENTRY(dev, DEVICE_STRING);
    return f ? f(dev, name) : NULL;
}

static EGLBoolean d_eglQueryDeviceAttribEXT(EGLDeviceEXT dev, EGLint attribute, EGLAttrib *value)
{
    PFNEGLQUERYDEVICEATTRIBEXTPROC f = (PFNEGLQUERYDEVICEATTRIBEXTPROC)DEVICE_ENTRY(dev, DEVICE_ATTRIB);
    return f ? f(dev, attribute, value) : EGL_FALSE;
}

static void *const ext_dispatch[NEXT] = {
    (void *)d_eglCreateSyncKHR, (void *)d_eglDestroySyncKHR, (void *)d_eglClientWaitSyncKHR,
    (void *)d_eglGetSyncAttribKHR, (void *)d_eglWaitSyncKHR, (void *)d_eglQueryDeviceStringEXT,
    (void *)d_eglQueryDeviceAttribEXT,
};

static int ext_find(const char *name)
{
    for (int i = 0; i < NEXT; i++)
        if (strcmp(name, ext_names[i]) == 0) return i;
    return -1;
}

static EGLDisplay get_platform_display(EGLenum platform, void *native, const EGLAttrib *attribs)
{
    /* EGL_NONE: the application called eglGetDisplay, and glvnd could not
     * tell the platform (EGL_DEFAULT_DISPLAY among others): softgl's own
     * eglGetDisplay decides, as it does without glvnd. */
    if (platform == EGL_NONE) {
        PFNEGLGETDISPLAYPROC get = (PFNEGLGETDISPLAYPROC)softgl_proc("eglGetDisplay");
        return get ? get((EGLNativeDisplayType)native) : EGL_NO_DISPLAY;
    }
    PFNEGLGETPLATFORMDISPLAYPROC get = (PFNEGLGETPLATFORMDISPLAYPROC)softgl_proc("eglGetPlatformDisplay");
    return get ? get(platform, native, attribs) : EGL_NO_DISPLAY;
}

/* softgl's client APIs: OpenGL and OpenGL ES (1.1 and 2.0, docs/GLES1.md, docs/GLES2.md). */
static EGLBoolean get_supports_api(EGLenum api) { return api == EGL_OPENGL_API || api == EGL_OPENGL_ES_API; }

static const char *get_vendor_string(int name)
{
    /* The platform client extensions, which glvnd merges into the client
     * extension string it reports. */
    if (name == __EGL_VENDOR_STRING_PLATFORM_EXTENSIONS)
        return "EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless EGL_EXT_platform_device";
    return NULL;
}

static void *get_proc_address(const char *name) { return softgl_proc(name); }

static void *get_dispatch_address(const char *name)
{
    int i = ext_find(name);
    return i >= 0 ? ext_dispatch[i] : NULL;
}

static void set_dispatch_index(const char *name, int index)
{
    int i = ext_find(name);
    if (i >= 0) ext_index[i] = index;
}

__attribute__((visibility("default"))) EGLBoolean __egl_Main(uint32_t version, const __EGLapiExports *exports,
                                                              __EGLvendorInfo *vendor, __EGLapiImports *imports)
{
    (void)vendor;
    /* The major version this was built for, and at least its minor one. */
    if (EGL_VENDOR_ABI_GET_MAJOR_VERSION(version) != EGL_VENDOR_ABI_MAJOR_VERSION || version < EGL_VENDOR_ABI_VERSION)
        return EGL_FALSE;
    if (!sgl_glvnd_softgl_sym("eglGetProcAddress")) return EGL_FALSE;
    glvnd = exports;
    imports->getPlatformDisplay = get_platform_display;
    imports->getSupportsAPI = get_supports_api;
    imports->getVendorString = get_vendor_string;
    imports->getProcAddress = get_proc_address;
    imports->getDispatchAddress = get_dispatch_address;
    imports->setDispatchIndex = set_dispatch_index;
    /* Optional: no entry-point patching, no guessing of native displays
     * (glvnd then passes EGL_NONE and softgl's eglGetDisplay decides). */
    imports->isPatchSupported = NULL;
    imports->initiatePatch = NULL;
    imports->releasePatch = NULL;
    imports->patchThreadAttach = NULL;
    imports->findNativeDisplayPlatform = NULL;
    return EGL_TRUE;
}
