/* glFlush and glFinish (GL 2.1 spec 5.5). softgl renders synchronously,
 * so every command is complete when it returns; these are the points where
 * the window system presents single-buffered drawables. */
#include "state/context.h"

SGL_EXPORT void GLAPIENTRY glFlush(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->winsys_flush) ctx->winsys_flush(ctx);
}

SGL_EXPORT void GLAPIENTRY glFinish(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->winsys_flush) ctx->winsys_flush(ctx);
}
