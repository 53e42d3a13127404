/* glXQueryExtension, glXQueryVersion and the GLX strings (GLX 1.4 §3.3.1,
 * §3.3.2). GLX here lives entirely in the client, so every query answers
 * for the client: the X server is never asked about GLX. */
#include "winsys/glx/glx_internal.h"

/* Advertise only what is implemented in full (issue 5: sdl12-compat
 * changes behaviour on what is listed). */
static const char extensions[] =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_ARB_multisample "
    "GLX_EXT_swap_control GLX_EXT_visual_info GLX_MESA_swap_control GLX_SGI_swap_control";

SGL_EXPORT Bool glXQueryExtension(Display *dpy, int *error_base, int *event_base)
{
    if (!dpy) return False;
    if (error_base) *error_base = SGL_GLX_ERROR_BASE;
    if (event_base) *event_base = SGL_GLX_EVENT_BASE;
    return True;
}

SGL_EXPORT Bool glXQueryVersion(Display *dpy, int *major, int *minor)
{
    if (!dpy) return False;
    if (major) *major = 1;
    if (minor) *minor = 4;
    return True;
}

static const char *string_for(int name)
{
    switch (name) {
    case GLX_VENDOR: return "softgl";
    case GLX_VERSION: return "1.4";
    case GLX_EXTENSIONS: return extensions;
    default: return NULL;
    }
}

SGL_EXPORT const char *glXQueryExtensionsString(Display *dpy, int screen)
{
    if (!dpy || screen < 0 || screen >= ScreenCount(dpy)) return NULL;
    return extensions;
}

SGL_EXPORT const char *glXQueryServerString(Display *dpy, int screen, int name)
{
    if (!dpy || screen < 0 || screen >= ScreenCount(dpy)) return NULL;
    return string_for(name);
}

SGL_EXPORT const char *glXGetClientString(Display *dpy, int name)
{
    (void)dpy;
    return string_for(name);
}
