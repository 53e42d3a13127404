/* eglQueryString (EGL 1.5 §3.3) and the extension strings. The client
 * extensions (EGL_EXT_client_extensions) are those of EGL itself, asked
 * with EGL_NO_DISPLAY; the display extensions are those of an initialized
 * display. Both list only what softgl implements. */
#include "winsys/egl/egl_internal.h"

static const char client_extensions[] =
    "EGL_EXT_client_extensions EGL_EXT_device_base EGL_EXT_device_enumeration EGL_EXT_device_query "
    "EGL_EXT_platform_base EGL_EXT_platform_device EGL_EXT_platform_x11 EGL_KHR_client_get_all_proc_addresses "
    "EGL_KHR_platform_x11 EGL_MESA_platform_surfaceless";

static const char display_extensions[] =
    "EGL_KHR_config_attribs EGL_KHR_create_context EGL_KHR_fence_sync EGL_KHR_get_all_proc_addresses "
    "EGL_KHR_no_config_context EGL_KHR_surfaceless_context EGL_KHR_wait_sync EGL_MESA_configless_context";

const char *sgl_egl_client_extensions(void) { return client_extensions; }

SGL_EXPORT const char *EGLAPIENTRY eglQueryString(EGLDisplay dpy, EGLint name)
{
    if (dpy == EGL_NO_DISPLAY) {
        /* EGL_EXT_client_extensions and EGL 1.5 §3.3: EGL_NO_DISPLAY
         * answers EGL_EXTENSIONS (the client extensions) and EGL_VERSION;
         * anything else is EGL_BAD_DISPLAY. */
        if (name == EGL_EXTENSIONS) return sgl_egl_ok(client_extensions);
        if (name == EGL_VERSION) return sgl_egl_ok("1.5 softgl");
        return sgl_egl_fail(EGL_BAD_DISPLAY, NULL);
    }
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_unlock();
    if (!d) return NULL;
    switch (name) {
    case EGL_CLIENT_APIS: return sgl_egl_ok("OpenGL OpenGL_ES");
    case EGL_EXTENSIONS: return sgl_egl_ok(display_extensions);
    case EGL_VENDOR: return sgl_egl_ok("softgl");
    case EGL_VERSION: return sgl_egl_ok("1.5 softgl");
    default: return sgl_egl_fail(EGL_BAD_PARAMETER, NULL);
    }
}

/* EGLImage (EGL 1.5 §3.9): none of the image sources (GL textures and
 * renderbuffers) can be made into an image yet, so every request is refused
 * with the error for an unsupported target, and no image can exist to be
 * destroyed. The display and context are checked first, as §3.9.1 says. */
SGL_EXPORT EGLImage EGLAPIENTRY eglCreateImage(EGLDisplay dpy, EGLContext ctx, EGLenum target,
                                               EGLClientBuffer buffer, const EGLAttrib *attrib_list)
{
    (void)target;
    (void)buffer;
    (void)attrib_list;
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        if (ctx != EGL_NO_CONTEXT && !sgl_egl_context_check(d, ctx)) sgl_egl_set_error(EGL_BAD_CONTEXT);
        else sgl_egl_set_error(EGL_BAD_PARAMETER);
    }
    sgl_egl_unlock();
    return EGL_NO_IMAGE;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglDestroyImage(EGLDisplay dpy, EGLImage image)
{
    (void)image;
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) sgl_egl_set_error(EGL_BAD_PARAMETER);
    sgl_egl_unlock();
    return EGL_FALSE;
}
