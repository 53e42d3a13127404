/* eglGetProcAddress (EGL 1.5 §3.10): every EGL function and, with
 * EGL_KHR_get_all_proc_addresses / EGL_KHR_client_get_all_proc_addresses,
 * every GL function softgl has, core or extension (api/proc_table.c, the
 * table behind glXGetProcAddress too); NULL for anything else. */
#include "winsys/egl/egl_internal.h"
#include "api/proc_table.h"

#include <string.h>

#define E(name) {#name, (void (*)(void))name}
static const struct {
    const char *name;
    void (*fn)(void);
} egl_functions[] = {
    E(eglBindAPI), E(eglBindTexImage), E(eglChooseConfig), E(eglClientWaitSync), E(eglClientWaitSyncKHR),
    E(eglCopyBuffers), E(eglCreateContext), E(eglCreateImage), E(eglCreatePbufferFromClientBuffer),
    E(eglCreatePbufferSurface), E(eglCreatePixmapSurface), E(eglCreatePlatformPixmapSurface),
    E(eglCreatePlatformPixmapSurfaceEXT), E(eglCreatePlatformWindowSurface), E(eglCreatePlatformWindowSurfaceEXT),
    E(eglCreateSync), E(eglCreateSyncKHR), E(eglCreateWindowSurface), E(eglDestroyContext), E(eglDestroyImage),
    E(eglDestroySurface), E(eglDestroySync), E(eglDestroySyncKHR), E(eglGetConfigAttrib), E(eglGetConfigs),
    E(eglGetCurrentContext), E(eglGetCurrentDisplay), E(eglGetCurrentSurface), E(eglGetDisplay), E(eglGetError),
    E(eglGetPlatformDisplay), E(eglGetPlatformDisplayEXT), E(eglGetProcAddress), E(eglGetSyncAttrib),
    E(eglGetSyncAttribKHR), E(eglInitialize), E(eglMakeCurrent), E(eglQueryAPI), E(eglQueryContext),
    E(eglQueryDeviceAttribEXT), E(eglQueryDeviceStringEXT), E(eglQueryDevicesEXT), E(eglQueryDisplayAttribEXT),
    E(eglQueryString), E(eglQuerySurface), E(eglReleaseTexImage), E(eglReleaseThread), E(eglSurfaceAttrib),
    E(eglSwapBuffers), E(eglSwapInterval), E(eglTerminate), E(eglWaitClient), E(eglWaitGL), E(eglWaitNative),
    E(eglWaitSync), E(eglWaitSyncKHR),
};

SGL_EXPORT __eglMustCastToProperFunctionPointerType EGLAPIENTRY eglGetProcAddress(const char *procname)
{
    if (!procname) return sgl_egl_ok(NULL);
    if (strncmp(procname, "egl", 3) == 0) {
        for (size_t i = 0; i < SGL_ARRAY_SIZE(egl_functions); i++)
            if (strcmp(egl_functions[i].name, procname) == 0) return sgl_egl_ok(egl_functions[i].fn);
        return sgl_egl_ok(NULL);
    }
    return sgl_egl_ok((__eglMustCastToProperFunctionPointerType)sgl_proc_lookup(procname));
}
