/* Fence sync objects (EGL 1.5 §3.8.1, EGL_KHR_fence_sync, and
 * EGL_KHR_wait_sync's server wait). softgl executes every GL command
 * before it returns (api/gl_flush.c), so the commands before a fence are
 * complete when it is created: it is signaled from the start, and waits
 * return at once. */
#include "winsys/egl/egl_internal.h"

#include <stdlib.h>

static sgl_egl_sync *sync_check(const sgl_egl_display *d, EGLSync sync)
{
    for (sgl_egl_sync *s = d->syncs; s; s = s->next)
        if ((EGLSync)s == sync) return s;
    return NULL;
}

static void sync_unlink(sgl_egl_sync *s)
{
    sgl_egl_sync **p = &s->disp->syncs;
    while (*p && *p != s) p = &(*p)->next;
    if (*p) *p = s->next;
}

void sgl_egl_syncs_terminate(sgl_egl_display *d)
{
    while (d->syncs) {
        sgl_egl_sync *s = d->syncs;
        d->syncs = s->next;
        free(s);
    }
}

static EGLSync create_sync(EGLDisplay dpy, EGLenum type, bool has_attribs)
{
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) return EGL_NO_SYNC;
    /* Only fences; "EGL_BAD_ATTRIBUTE if attrib_list ... contains an
     * attribute other than EGL_NONE" for a fence. */
    if (type != EGL_SYNC_FENCE) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_NO_SYNC);
    if (has_attribs) return sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_NO_SYNC);
    /* A fence goes into the command stream of the current context, which
     * must be one of dpy (EGL_BAD_MATCH otherwise). */
    sgl_egl_context *cur = sgl_egl_current_context();
    if (!cur || cur->disp != d) return sgl_egl_fail(EGL_BAD_MATCH, EGL_NO_SYNC);
    sgl_egl_sync *s = calloc(1, sizeof(*s));
    if (!s) return sgl_egl_fail(EGL_BAD_ALLOC, EGL_NO_SYNC);
    s->disp = d;
    s->type = type;
    s->status = EGL_SIGNALED;
    s->next = d->syncs;
    d->syncs = s;
    return sgl_egl_ok((EGLSync)s);
}

SGL_EXPORT EGLSync EGLAPIENTRY eglCreateSync(EGLDisplay dpy, EGLenum type, const EGLAttrib *attrib_list)
{
    sgl_egl_lock();
    EGLSync r = create_sync(dpy, type, attrib_list && attrib_list[0] != EGL_NONE);
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLSyncKHR EGLAPIENTRY eglCreateSyncKHR(EGLDisplay dpy, EGLenum type, const EGLint *attrib_list)
{
    sgl_egl_lock();
    EGLSync r = create_sync(dpy, type, attrib_list && attrib_list[0] != EGL_NONE);
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglDestroySync(EGLDisplay dpy, EGLSync sync)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_sync *s = sync_check(d, sync);
        if (!s) {
            r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        } else {
            sync_unlink(s);
            free(s);
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglDestroySyncKHR(EGLDisplay dpy, EGLSyncKHR sync)
{
    return eglDestroySync(dpy, sync);
}

SGL_EXPORT EGLint EGLAPIENTRY eglClientWaitSync(EGLDisplay dpy, EGLSync sync, EGLint flags, EGLTime timeout)
{
    (void)timeout;
    sgl_egl_lock();
    EGLint r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_sync *s = sync_check(d, sync);
        if (!s) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        /* EGL_SYNC_FLUSH_COMMANDS_BIT is the only flag. */
        else if (flags & ~EGL_SYNC_FLUSH_COMMANDS_BIT) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        else r = sgl_egl_ok(EGL_CONDITION_SATISFIED);
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLint EGLAPIENTRY eglClientWaitSyncKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint flags, EGLTimeKHR timeout)
{
    return eglClientWaitSync(dpy, sync, flags, timeout);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglWaitSync(EGLDisplay dpy, EGLSync sync, EGLint flags)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_sync *s = sync_check(d, sync);
        sgl_egl_context *cur = sgl_egl_current_context();
        if (!s) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        /* §3.8.1.3: flags must be 0; a current context of dpy waits. */
        else if (flags != 0) r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        else if (!cur || cur->disp != d) r = sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
        else r = sgl_egl_ok(EGL_TRUE);
    }
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLint EGLAPIENTRY eglWaitSyncKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint flags)
{
    return eglWaitSync(dpy, sync, flags) ? EGL_TRUE : EGL_FALSE;
}

static EGLBoolean get_attrib(EGLDisplay dpy, EGLSync sync, EGLint attribute, EGLAttrib *value)
{
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) return EGL_FALSE;
    sgl_egl_sync *s = sync_check(d, sync);
    if (!s) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
    if (!value) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
    switch (attribute) {
    case EGL_SYNC_TYPE: *value = s->type; break;
    case EGL_SYNC_STATUS: *value = s->status; break;
    case EGL_SYNC_CONDITION: *value = EGL_SYNC_PRIOR_COMMANDS_COMPLETE; break;
    default: return sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
    }
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglGetSyncAttrib(EGLDisplay dpy, EGLSync sync, EGLint attribute, EGLAttrib *value)
{
    sgl_egl_lock();
    EGLBoolean r = get_attrib(dpy, sync, attribute, value);
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglGetSyncAttribKHR(EGLDisplay dpy, EGLSyncKHR sync, EGLint attribute, EGLint *value)
{
    EGLAttrib v = 0;
    sgl_egl_lock();
    EGLBoolean r = get_attrib(dpy, sync, attribute, value ? &v : NULL);
    sgl_egl_unlock();
    if (r) *value = (EGLint)v;
    return r;
}
