/* X errors. The server has no GLX extension, so the errors GLX 1.4 says a
 * command generates (BadMatch, BadValue, GLXBadContext, …) are made here and
 * handed to the client's error handler exactly as Xlib would hand a
 * server's error: programs such as SDL2 install a handler around context
 * creation and look at what it receives. */
#include "winsys/glx/glx_internal.h"

#include <pthread.h>

void sgl_glx_error(Display *dpy, int error_code, XID resource, int minor_opcode)
{
    XErrorEvent ev = {0};
    ev.type = 0;   /* X_Error */
    ev.display = dpy;
    ev.resourceid = resource;
    ev.serial = NextRequest(dpy) - 1;
    ev.error_code = (unsigned char)error_code;
    ev.request_code = SGL_GLX_MAJOR_OPCODE;
    ev.minor_code = (unsigned char)minor_opcode;
    /* XSetErrorHandler returns the handler it replaces: swap ours in for
     * an instant to learn the client's, then put it back. */
    XErrorHandler h = XSetErrorHandler(NULL);
    XSetErrorHandler(h);
    if (h) h(dpy, &ev);
}

static pthread_mutex_t trap_lock = PTHREAD_MUTEX_INITIALIZER;
static XErrorHandler trap_previous;
static Display *trap_dpy;
static unsigned long trap_first_serial;
static int trap_code;

static int trap_handler(Display *dpy, XErrorEvent *ev)
{
    if (dpy == trap_dpy && ev->serial >= trap_first_serial) {
        if (!trap_code) trap_code = ev->error_code;
        return 0;
    }
    return trap_previous ? trap_previous(dpy, ev) : 0;
}

void sgl_glx_trap_begin(Display *dpy)
{
    pthread_mutex_lock(&trap_lock);
    trap_dpy = dpy;
    trap_code = 0;
    trap_first_serial = NextRequest(dpy);
    trap_previous = XSetErrorHandler(trap_handler);
}

int sgl_glx_trap_end(Display *dpy)
{
    XSync(dpy, False);
    XSetErrorHandler(trap_previous);
    int code = trap_code;
    trap_dpy = NULL;
    pthread_mutex_unlock(&trap_lock);
    return code;
}
