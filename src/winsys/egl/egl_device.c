/* The one EGL device of softgl, a software renderer
 * (EGL_EXT_device_base = EGL_EXT_device_enumeration + EGL_EXT_device_query,
 * and EGL_MESA_device_software, which says that it is one): every display
 * is on it, and EGL_EXT_platform_device makes displays from it. */
#include "winsys/egl/egl_internal.h"

/* The handle is the address of this object; it has no state. */
static const int the_device = 1;

EGLDeviceEXT sgl_egl_the_device(void) { return (EGLDeviceEXT)&the_device; }

SGL_EXPORT EGLBoolean EGLAPIENTRY eglQueryDevicesEXT(EGLint max_devices, EGLDeviceEXT *devices,
                                                     EGLint *num_devices)
{
    /* EGL_EXT_device_enumeration: "EGL_BAD_PARAMETER if num_devices is
     * NULL, or devices is not NULL and max_devices <= 0". */
    if (!num_devices || (devices && max_devices <= 0)) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
    if (devices) devices[0] = sgl_egl_the_device();
    *num_devices = 1;
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT const char *EGLAPIENTRY eglQueryDeviceStringEXT(EGLDeviceEXT device, EGLint name)
{
    if (device != sgl_egl_the_device()) return sgl_egl_fail(EGL_BAD_DEVICE_EXT, NULL);
    if (name != EGL_EXTENSIONS) return sgl_egl_fail(EGL_BAD_PARAMETER, NULL);
    /* No DRM node, no vendor string of its own: a software device. */
    return sgl_egl_ok("EGL_MESA_device_software");
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglQueryDeviceAttribEXT(EGLDeviceEXT device, EGLint attribute, EGLAttrib *value)
{
    (void)attribute;
    (void)value;
    if (device != sgl_egl_the_device()) return sgl_egl_fail(EGL_BAD_DEVICE_EXT, EGL_FALSE);
    /* EGL_EXT_device_query defines no device attributes itself; the ones
     * other extensions add (EGL_CUDA_DEVICE_NV, ...) this device has not. */
    return sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglQueryDisplayAttribEXT(EGLDisplay dpy, EGLint attribute, EGLAttrib *value)
{
    sgl_egl_lock();
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    EGLBoolean r = EGL_FALSE;
    if (d) {
        if (attribute != EGL_DEVICE_EXT) r = sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
        else if (!value) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        else {
            *value = (EGLAttrib)sgl_egl_the_device();
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}
