/* The glvnd vendor libraries reach libsoftgl.so.0 only through dlsym on
 * their own handle of it: glvnd dlopens a vendor with RTLD_LOCAL, so a
 * plain call to eglGetProcAddress or glXGetProcAddressARB from the vendor
 * would be bound to glvnd's libEGL.so.1 / libGLX.so.0 (the global scope
 * comes first) and come straight back. */
#ifndef SGL_GLVND_SOFTGL_DL_H
#define SGL_GLVND_SOFTGL_DL_H

#include <dlfcn.h>
#include <stdio.h>

/* softgl's own function `name`, or NULL. libsoftgl.so.0 is found with the
 * vendor library's RUNPATH ($ORIGIN and $ORIGIN/..): beside it in the
 * build tree, one folder up when installed in <libdir>/glvnd. */
static inline void *sgl_glvnd_softgl_sym(const char *name)
{
    static void *handle;
    if (!handle) {
        handle = dlopen("libsoftgl.so.0", RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            fprintf(stderr, "softgl glvnd vendor: %s\n", dlerror());
            return NULL;
        }
    }
    return dlsym(handle, name);
}

#endif
