/* The calling thread's EGL error (EGL 1.5 §3.1): every EGL call records
 * its outcome, EGL_SUCCESS when it succeeds; eglGetError returns the last
 * one and resets it to EGL_SUCCESS. Also the lock every entry point holds
 * around EGL's objects. */
#include "winsys/egl/egl_internal.h"

#include <pthread.h>

static _Thread_local EGLint last_error = EGL_SUCCESS;

void sgl_egl_set_error(EGLint code) { last_error = code; }

SGL_EXPORT EGLint EGLAPIENTRY eglGetError(void)
{
    EGLint e = last_error;
    last_error = EGL_SUCCESS;
    return e;
}

static pthread_mutex_t egl_lock;
static pthread_once_t egl_lock_once = PTHREAD_ONCE_INIT;

static void lock_init(void)
{
    pthread_mutexattr_t a;
    pthread_mutexattr_init(&a);
    pthread_mutexattr_settype(&a, PTHREAD_MUTEX_RECURSIVE);
    pthread_mutex_init(&egl_lock, &a);
    pthread_mutexattr_destroy(&a);
}

void sgl_egl_lock(void)
{
    pthread_once(&egl_lock_once, lock_init);
    pthread_mutex_lock(&egl_lock);
}

void sgl_egl_unlock(void) { pthread_mutex_unlock(&egl_lock); }
