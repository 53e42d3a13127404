/* glXGetProcAddress / glXGetProcAddressARB (GLX 1.4 §3.3.12,
 * GLX_ARB_get_proc_address). SDL2 fetches nearly every GLX and core GL
 * function this way, so the answer must cover GLX and core GL, not only
 * extensions; and it is NULL for what softgl does not implement, so
 * clients never call into nothing. The table is the API layer's
 * (api/proc_table.c), shared with OSMesaGetProcAddress. */
#include "winsys/glx/glx_internal.h"
#include "api/proc_table.h"
#include "common/env.h"

#include <stdio.h>
#include <stdlib.h>

SGL_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte *procName)
{
    if (!procName) return NULL;
    void *p = sgl_proc_lookup((const char *)procName);
    /* SOFTGL_TRACE_GETPROC=1 lists every name a client asks for (and
     * whether softgl has it): how docs/GLX.md's per-toolkit lists were
     * made. */
    static int trace = -1;
    if (trace < 0) trace = sgl_env_bool("SOFTGL_TRACE_GETPROC", false);
    if (trace) fprintf(stderr, "softgl: glXGetProcAddress(%s) = %s\n", (const char *)procName, p ? "found" : "NULL");
    return (__GLXextFuncPtr)p;
}

SGL_EXPORT __GLXextFuncPtr glXGetProcAddress(const GLubyte *procName)
{
    return glXGetProcAddressARB(procName);
}
