/* Raster position and pixel-rectangle state (api/gl_raster_pos.c,
 * api/gl_pixels.c). */
#ifndef SGL_RASTER_POS_H
#define SGL_RASTER_POS_H

#include "state/context.h"

/* Initial values of the raster position, pixel transfer and zoom state. */
SGL_HIDDEN void sgl_raster_pos_init(sgl_context *ctx);

#endif
