/* glFlush and glFinish (GL 2.1 spec 5.5): the binned primitives are
 * rasterized (raster/bins.h), so every command is complete when they
 * return; these are also the points where the window system presents
 * single-buffered drawables. */
#include "state/context.h"
#include "raster/bins.h"
#include "export/export.h"
#include "raster/hsr.h"
#include "trace/trace.h"

SGL_EXPORT void GLAPIENTRY glFlush(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    if (ctx->hsr) sgl_hsr_frame_end(ctx); /* SOFTGL_DEBUG's line of the frame */
    if (ctx->export_rec && ctx->fragment.draw_buffer == GL_FRONT) sgl_export_frame_end(ctx); /* single-buffered frame */
    if (ctx->winsys_flush) ctx->winsys_flush(ctx);
}

SGL_EXPORT void GLAPIENTRY glFinish(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    if (sgl_trace_enabled) sgl_trace_frame_end(ctx); /* SOFTGL_TRACE's frame boundary */
    if (ctx->hsr) sgl_hsr_frame_end(ctx); /* SOFTGL_DEBUG's line of the frame */
    if (ctx->export_rec) sgl_export_frame_end(ctx); /* SOFTGL_EXPORT's page (export/export.h) */
    if (ctx->winsys_flush) ctx->winsys_flush(ctx);
}
