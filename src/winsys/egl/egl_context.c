/* EGL rendering contexts (EGL 1.5 §3.7): the client APIs (OpenGL, and
 * OpenGL ES 1.1: an ES 1.1 common profile context of the same pipeline),
 * context creation with EGL_KHR_create_context's attributes (and EGL 1.5's
 * core names for them), EGL_KHR_no_config_context, make-current with its
 * error rules and EGL_KHR_surfaceless_context, current-state queries, the
 * waits (§3.8) and eglReleaseThread (§3.11). An EGL context wraps one
 * softgl context; the thread's current one is softgl's thread-local one. */
#include "winsys/egl/egl_internal.h"
#include "api/draw_buffer.h"
#include "api/gles2.h"
#include "state/context.h"
#include "winsys/context_version.h"

#include <stdlib.h>

#pragma weak glFlush
#pragma weak glFinish

/* EGL 1.5 §3.7: the bound API starts as EGL_OPENGL_ES_API "unless OpenGL
 * ES is not supported by the implementation" (it is: ES 1.1), and
 * eglReleaseThread returns it to that value. */
#define INITIAL_API EGL_OPENGL_ES_API
static _Thread_local EGLenum bound_api = INITIAL_API;
static _Thread_local sgl_egl_context *current;

sgl_egl_context *sgl_egl_current_context(void) { return current; }
EGLenum sgl_egl_bound_api(void) { return bound_api; }

SGL_EXPORT EGLBoolean EGLAPIENTRY eglBindAPI(EGLenum api)
{
    /* "EGL_BAD_PARAMETER if api is not one of the accepted tokens, or if
     * the specified client API is not supported": OpenVG is not
     * (EGL_CLIENT_APIS is "OpenGL OpenGL_ES"). */
    if (api != EGL_OPENGL_API && api != EGL_OPENGL_ES_API) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
    bound_api = api;
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT EGLenum EGLAPIENTRY eglQueryAPI(void) { return sgl_egl_ok(bound_api); }

/* ctx->winsys_flush: after glFlush/glFinish, front-buffer rendering into
 * a window or pixmap surface is shown, as GLX shows it. */
static void flush_hook(struct sgl_context *gl)
{
    sgl_egl_context *c = gl ? gl->winsys : NULL;
    if (c && c->draw && c->draw->drawable) sgl_glx_drawable_flush(c->draw->drawable);
}

static void context_free(sgl_egl_context *c)
{
    sgl_context_destroy(c->gl);
    free(c);
}

static void unlink_context(sgl_egl_context *c)
{
    sgl_egl_context **p = &c->disp->contexts;
    while (*p && *p != c) p = &(*p)->next;
    if (*p) *p = c->next;
    c->next = NULL;
}

/* Mark for deletion: at once if current to no thread, else at release. */
static void context_destroy(sgl_egl_context *c)
{
    unlink_context(c);
    if (c->current) c->destroyed = true;
    else context_free(c);
}

void sgl_egl_contexts_terminate(sgl_egl_display *d)
{
    while (d->contexts) context_destroy(d->contexts);
}

/* The context attributes (EGL 1.5 §3.7.1.1, EGL_KHR_create_context) of a
 * context of c->api: EGL_SUCCESS or the error the list calls for. */
static EGLint read_attribs(sgl_egl_context *c, const EGLint *attribs)
{
    bool es = c->api == EGL_OPENGL_ES_API;
    EGLint major = 1, minor = 0, flags = 0, profile = EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
    EGLint reset = EGL_NO_RESET_NOTIFICATION;
    for (const EGLint *a = attribs; a && a[0] != EGL_NONE; a += 2) {
        EGLint v = a[1];
        switch (a[0]) {
        case EGL_CONTEXT_MAJOR_VERSION: major = v; break; /* = EGL_CONTEXT_CLIENT_VERSION */
        case EGL_CONTEXT_MINOR_VERSION: minor = v; break;
        case EGL_CONTEXT_FLAGS_KHR:
            /* "If flags contains any bits other than these,
             * EGL_BAD_ATTRIBUTE" (EGL_KHR_create_context). */
            if (v & ~(EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR |
                      EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR))
                return EGL_BAD_ATTRIBUTE;
            /* "Flags are only defined for OpenGL context creation"
             * (EGL_KHR_create_context); EGL 1.5 §3.7.1.1 adds the debug
             * bit for OpenGL ES, the only one an ES context may have. */
            if (es && (v & ~EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR)) return EGL_BAD_ATTRIBUTE;
            flags = v;
            break;
        case EGL_CONTEXT_OPENGL_PROFILE_MASK:
            /* §3.7.1.2: the profile and forward compatibility "are only
             * meaningful for OpenGL contexts, and specifying [them] for
             * other types of contexts, including OpenGL ES contexts, will
             * generate an error". */
            if (es) return EGL_BAD_ATTRIBUTE;
            profile = v;
            break;
        case EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE:
            if (es) return EGL_BAD_ATTRIBUTE;
            /* fall through */
        case EGL_CONTEXT_OPENGL_DEBUG:
        case EGL_CONTEXT_OPENGL_ROBUST_ACCESS: {
            EGLint bit = a[0] == EGL_CONTEXT_OPENGL_DEBUG ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR
                         : a[0] == EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE ? EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR
                                                                         : EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
            if (v != EGL_TRUE && v != EGL_FALSE) return EGL_BAD_ATTRIBUTE;
            flags = v ? flags | bit : flags & ~bit;
            break;
        }
        case EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY:
            if (v != EGL_NO_RESET_NOTIFICATION && v != EGL_LOSE_CONTEXT_ON_RESET) return EGL_BAD_ATTRIBUTE;
            reset = v;
            break;
        default:
            return EGL_BAD_ATTRIBUTE;
        }
    }
    /* What softgl cannot give in either API: robust buffer access and
     * reset notification (no GL_ARB_robustness / GL_EXT_robustness). */
    if ((flags & EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR) || reset != EGL_NO_RESET_NOTIFICATION) return EGL_BAD_MATCH;
    if (es) {
        /* §3.7.1: "EGL_BAD_CONFIG ... if config does not support the
         * requested client API (this includes requesting creation of an
         * OpenGL ES 1.x, 2.0 or 3.0 context when the EGL_RENDERABLE_TYPE
         * attribute of config does not contain EGL_OPENGL_ES_BIT,
         * EGL_OPENGL_ES2_BIT, or EGL_OPENGL_ES3_BIT respectively)": no
         * config has the ES3 bit. Without a config, a version that is not
         * defined or cannot be provided is EGL_BAD_MATCH. OpenGL ES 1.0
         * and 1.1 get an ES 1.1 context, 2.0 an ES 2.0 one (api/gles2.h). */
        if (c->config && major == 3 && sgl_gles_version_defined(major, minor)) return EGL_BAD_CONFIG;
        if (!sgl_gles_version_provided(major, minor)) return EGL_BAD_MATCH;
        c->major = major;
        c->minor = major == 1 ? 1 : 0;
        c->flags = flags;
        c->profile = 0;
        return EGL_SUCCESS;
    }
    /* "specify an OpenGL version and feature set that are not defined":
     * EGL_BAD_MATCH; forward-compatible contexts exist from 3.0 on. */
    if (!sgl_gl_version_defined(major, minor)) return EGL_BAD_MATCH;
    if ((flags & EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR) && major < 3) return EGL_BAD_MATCH;
    /* The profile mask counts from 3.2 on: exactly one known bit. */
    if ((major > 3 || (major == 3 && minor >= 2)) && profile != EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT &&
        profile != EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT)
        return EGL_BAD_MATCH;
    /* Nor a version above GL_VERSION (api/version.h). */
    if (!sgl_gl_version_provided(major, minor)) return EGL_BAD_MATCH;
    c->major = major;
    c->minor = minor;
    c->flags = flags;
    /* Below 3.2 there are no profiles: the context is what a
     * compatibility profile would be. */
    c->profile = EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
    return EGL_SUCCESS;
}

SGL_EXPORT EGLContext EGLAPIENTRY eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext share_context,
                                                   const EGLint *attrib_list)
{
    sgl_egl_lock();
    EGLContext r = EGL_NO_CONTEXT;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) goto out;
    /* "If the current rendering API is EGL_NONE, EGL_BAD_MATCH" */
    if (bound_api != EGL_OPENGL_API && bound_api != EGL_OPENGL_ES_API) {
        sgl_egl_set_error(EGL_BAD_MATCH);
        goto out;
    }
    /* EGL_KHR_no_config_context: EGL_NO_CONFIG_KHR makes a context that
     * any compatible surface can be bound to. */
    const sgl_egl_config *cfg = NULL;
    if (config != EGL_NO_CONFIG_KHR && !(cfg = sgl_egl_config_check(d, config))) {
        sgl_egl_set_error(EGL_BAD_CONFIG);
        goto out;
    }
    /* "EGL_BAD_CONFIG if config ... does not support the requested client
     * API" (§3.7.1). */
    EGLint renderable = 0;
    if (cfg) sgl_egl_config_attrib(cfg, EGL_RENDERABLE_TYPE, &renderable);
    if (cfg && !(renderable & (bound_api == EGL_OPENGL_API ? EGL_OPENGL_BIT : EGL_OPENGL_ES_BIT))) {
        sgl_egl_set_error(EGL_BAD_CONFIG);
        goto out;
    }
    /* "EGL_BAD_CONTEXT if share_context is neither EGL_NO_CONTEXT nor a
     * valid context of the same client API type as the newly created
     * context" (§3.7.1; state is shared only between contexts of one API,
     * §2.4). */
    sgl_egl_context *share = NULL;
    if (share_context != EGL_NO_CONTEXT &&
        (!(share = sgl_egl_context_check(d, share_context)) || share->api != bound_api)) {
        sgl_egl_set_error(EGL_BAD_CONTEXT);
        goto out;
    }
    sgl_egl_context *c = calloc(1, sizeof(*c));
    if (!c) {
        sgl_egl_set_error(EGL_BAD_ALLOC);
        goto out;
    }
    c->api = bound_api;
    c->config = cfg;
    EGLint err = read_attribs(c, attrib_list);
    if (err == EGL_SUCCESS && !(c->gl = sgl_context_create())) err = EGL_BAD_ALLOC;
    if (err != EGL_SUCCESS) {
        free(c);
        sgl_egl_set_error(err);
        goto out;
    }
    c->disp = d;
    c->config = cfg;
    c->gl->api = c->api == EGL_OPENGL_ES_API ? SGL_API_GLES1 : SGL_API_OPENGL;
    if (c->api == EGL_OPENGL_ES_API && c->major == 2) sgl_gles2_init_context(c->gl);
    c->gl->winsys = c;
    c->gl->winsys_flush = flush_hook;
    /* Display lists and the other shared objects (§3.7.1.1). */
    if (share) sgl_context_share(c->gl, share->gl);
    c->next = d->contexts;
    d->contexts = c;
    r = sgl_egl_ok((EGLContext)c);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglDestroyContext(EGLDisplay dpy, EGLContext ctx)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (d) {
        sgl_egl_context *c = sgl_egl_context_check(d, ctx);
        if (!c) {
            r = sgl_egl_fail(EGL_BAD_CONTEXT, EGL_FALSE);
        } else {
            context_destroy(c);
            r = sgl_egl_ok(EGL_TRUE);
        }
    }
    sgl_egl_unlock();
    return r;
}

/* Release the calling thread's current context (flushed first, §3.7.3);
 * what was destroyed meanwhile goes now. */
static void release_current(void)
{
    sgl_egl_context *c = current;
    if (!c) return;
    if (glFlush) glFlush();
    sgl_context_bind_framebuffer(c->gl, NULL, NULL);
    sgl_set_current_context(NULL);
    sgl_egl_surface *dr = c->draw, *rd = c->read;
    c->draw = c->read = NULL;
    c->current = false;
    current = NULL;
    sgl_egl_surface_unref(dr);
    sgl_egl_surface_unref(rd);
    if (c->destroyed) context_free(c);
}

/* Can a context of config a render to a surface of config b? (§2.2:
 * compatible = the same colour buffer sizes and the same ancillary
 * buffers.) A context made without a config fits every surface. */
static bool compatible(const sgl_egl_config *a, const sgl_egl_config *b)
{
    return !a || (a->red == b->red && a->green == b->green && a->blue == b->blue && a->alpha == b->alpha &&
                  a->depth == b->depth && a->stencil == b->stencil);
}

static bool bound_elsewhere(const sgl_egl_surface *s, const sgl_egl_context *c)
{
    /* Current to a context of another thread (any context current that
     * is neither c nor this thread's current one). */
    if (!s) return false;
    for (sgl_egl_context *o = s->disp->contexts; o; o = o->next)
        if (o != c && o != current && o->current && (o->draw == s || o->read == s)) return true;
    return false;
}

static EGLBoolean make_current(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx)
{
    /* EGL 1.5 §3.7.3: releasing (no context, no surfaces) is allowed on a
     * display that is not initialized, e.g. after eglTerminate. */
    if (ctx == EGL_NO_CONTEXT && draw == EGL_NO_SURFACE && read == EGL_NO_SURFACE) {
        if (!sgl_egl_display_lookup(dpy)) return sgl_egl_fail(EGL_BAD_DISPLAY, EGL_FALSE);
        release_current();
        return sgl_egl_ok(EGL_TRUE);
    }
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    if (!d) return EGL_FALSE;
    if (ctx == EGL_NO_CONTEXT) return sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
    sgl_egl_context *c = sgl_egl_context_check(d, ctx);
    if (!c) return sgl_egl_fail(EGL_BAD_CONTEXT, EGL_FALSE);
    /* EGL_KHR_surfaceless_context: both surfaces or neither. */
    if ((draw == EGL_NO_SURFACE) != (read == EGL_NO_SURFACE)) return sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
    sgl_egl_surface *ds = NULL, *rs = NULL;
    if (draw != EGL_NO_SURFACE) {
        ds = sgl_egl_surface_check(d, draw);
        rs = sgl_egl_surface_check(d, read);
        if (!ds || !rs) return sgl_egl_fail(EGL_BAD_SURFACE, EGL_FALSE);
    }
    if (c->current && c != current) return sgl_egl_fail(EGL_BAD_ACCESS, EGL_FALSE);
    if (bound_elsewhere(ds, c) || bound_elsewhere(rs, c)) return sgl_egl_fail(EGL_BAD_ACCESS, EGL_FALSE);
    if (ds && (!compatible(c->config, ds->config) || !compatible(c->config, rs->config)))
        return sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
    /* Draw and read surfaces of different layouts cannot be bound
     * together, with a config or without one. */
    if (ds && !compatible(ds->config, rs->config)) return sgl_egl_fail(EGL_BAD_MATCH, EGL_FALSE);
    /* "If the native window underlying either draw or read is no longer
     * valid, EGL_BAD_NATIVE_WINDOW" */
    for (int i = 0; ds && i < 2; i++) {
        sgl_egl_surface *s = i ? rs : ds;
        if (s->drawable) sgl_glx_drawable_update_size(s->drawable);
        if (s->drawable && s->drawable->dead) return sgl_egl_fail(EGL_BAD_NATIVE_WINDOW, EGL_FALSE);
    }
    /* Take the new references before dropping the old ones: the same
     * surfaces may be bound again. */
    if (ds) {
        ds->refcount++;
        rs->refcount++;
    }
    if (current == c) {
        /* Rebinding the current context: flush, swap its surfaces. */
        if (glFlush) glFlush();
        sgl_egl_surface *od = c->draw, *orr = c->read;
        c->draw = c->read = NULL;
        sgl_egl_surface_unref(od);
        sgl_egl_surface_unref(orr);
    } else {
        release_current();
    }
    c->draw = ds;
    c->read = rs;
    c->current = true;
    current = c;
    sgl_set_current_context(c->gl);
    /* Surfaceless (no surfaces): the default framebuffer is incomplete
     * and drawing goes to framebuffer objects; the viewport is left as
     * it is until a surface is first bound (EGL_KHR_surfaceless_context). */
    sgl_context_bind_framebuffer(c->gl, ds ? ds->fb : NULL, rs ? rs->fb : NULL);
    if (ds) sgl_apply_draw_read_buffers(c->gl);
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx)
{
    sgl_egl_lock();
    EGLBoolean r = make_current(dpy, draw, read, ctx);
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLContext EGLAPIENTRY eglGetCurrentContext(void) { return sgl_egl_ok((EGLContext)current); }

SGL_EXPORT EGLSurface EGLAPIENTRY eglGetCurrentSurface(EGLint readdraw)
{
    if (readdraw != EGL_DRAW && readdraw != EGL_READ) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
    if (!current) return sgl_egl_ok(EGL_NO_SURFACE);
    return sgl_egl_ok((EGLSurface)(readdraw == EGL_DRAW ? current->draw : current->read));
}

SGL_EXPORT EGLDisplay EGLAPIENTRY eglGetCurrentDisplay(void)
{
    return sgl_egl_ok(current ? (EGLDisplay)current->disp : EGL_NO_DISPLAY);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglQueryContext(EGLDisplay dpy, EGLContext ctx, EGLint attribute, EGLint *value)
{
    sgl_egl_lock();
    EGLBoolean r = EGL_FALSE;
    sgl_egl_display *d = sgl_egl_display_check(dpy);
    sgl_egl_context *c = d ? sgl_egl_context_check(d, ctx) : NULL;
    if (!d) goto out;
    if (!c) {
        r = sgl_egl_fail(EGL_BAD_CONTEXT, EGL_FALSE);
        goto out;
    }
    if (!value) {
        r = sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
        goto out;
    }
    switch (attribute) {
    case EGL_CONFIG_ID: *value = c->config ? c->config->id : 0; break;
    case EGL_CONTEXT_CLIENT_TYPE: *value = (EGLint)c->api; break;
    case EGL_CONTEXT_CLIENT_VERSION: *value = c->major; break;
    case EGL_RENDER_BUFFER:
        /* §3.7.4: the buffer rendered to, EGL_NONE with no surface. */
        *value = !c->draw ? EGL_NONE : c->draw->type == EGL_PIXMAP_BIT ? EGL_SINGLE_BUFFER : c->draw->render_buffer;
        break;
    default: r = sgl_egl_fail(EGL_BAD_ATTRIBUTE, EGL_FALSE); goto out;
    }
    r = sgl_egl_ok(EGL_TRUE);
out:
    sgl_egl_unlock();
    return r;
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglWaitClient(void)
{
    /* §3.8: "all rendering calls for the currently bound context are
     * complete": softgl renders synchronously, and glFinish shows
     * front-buffer rendering in a window or pixmap. */
    if (current) {
        if (current->draw && current->draw->drawable && current->draw->drawable->dead)
            return sgl_egl_fail(EGL_BAD_CURRENT_SURFACE, EGL_FALSE);
        if (glFinish) glFinish();
    }
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglWaitGL(void)
{
    /* §3.8: eglWaitClient with OpenGL ES bound. OpenGL and OpenGL ES
     * contexts share one binding here (one current context per thread),
     * and waiting for whichever is current is what programs expect. */
    return eglWaitClient();
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglWaitNative(EGLint engine)
{
    if (engine != EGL_CORE_NATIVE_ENGINE) return sgl_egl_fail(EGL_BAD_PARAMETER, EGL_FALSE);
    if (current && current->draw && current->draw->drawable) {
        sgl_glx_drawable *dr = current->draw->drawable;
        if (dr->dead || !dr->disp) return sgl_egl_fail(EGL_BAD_CURRENT_SURFACE, EGL_FALSE);
        /* Native rendering is Xlib's: done once the server has it. */
        XSync(dr->disp->dpy, False);
    }
    return sgl_egl_ok(EGL_TRUE);
}

SGL_EXPORT EGLBoolean EGLAPIENTRY eglReleaseThread(void)
{
    /* §3.11: release the current context, and the thread's state goes
     * back to its initial values. */
    sgl_egl_lock();
    release_current();
    bound_api = INITIAL_API;
    sgl_egl_unlock();
    return sgl_egl_ok(EGL_TRUE);
}
