/* glXGetProcAddress / glXGetProcAddressARB (GLX 1.4 §3.3.12,
 * GLX_ARB_get_proc_address). SDL2 fetches nearly every GLX and core GL
 * function this way, so the answer must cover GLX and core GL, not only
 * extensions; and it is NULL for what softgl does not implement, so
 * clients never call into nothing. The table is the API layer's
 * (api/proc_table.c), shared with OSMesaGetProcAddress. */
#include "winsys/glx/glx_internal.h"
#include "api/proc_table.h"

SGL_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte *procName)
{
    if (!procName) return NULL;
    return (__GLXextFuncPtr)sgl_proc_lookup((const char *)procName);
}

SGL_EXPORT __GLXextFuncPtr glXGetProcAddress(const GLubyte *procName)
{
    return glXGetProcAddressARB(procName);
}
