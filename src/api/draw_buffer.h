/* glDrawBuffer/glReadBuffer state -> framebuffer buffer selection. */
#ifndef SGL_API_DRAW_BUFFER_H
#define SGL_API_DRAW_BUFFER_H

#include "state/context.h"

/* Point the bound framebuffers' draw_index/read_index/draw_both at the
 * buffers ctx->fragment.draw_buffer/read_buffer name. The window system
 * calls it after binding a framebuffer: the selection is context state,
 * the indices live in the (per-drawable) framebuffer. */
SGL_HIDDEN void sgl_apply_draw_read_buffers(sgl_context *ctx);

#endif
