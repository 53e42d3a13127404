/* Texturing (GL 2.1 spec 3.8), the fragment stage's first step. */
#ifndef SGL_TEXTURE_H
#define SGL_TEXTURE_H

#include "fragment/fragment_batch.h"
#include "state/context.h"

/* Bit u is set when texture unit u is enabled with a complete texture, so
 * raster/ must interpolate its coordinates (spec 3.8.10: an incomplete or
 * disabled unit passes the colour through). */
SGL_HIDDEN unsigned sgl_texture_active_units(const sgl_context *ctx);
/* Replace each fragment's colour by the texture environment's result for
 * every active unit in turn (spec 3.8.13), using b->tex and b->tex_deriv. */
SGL_HIDDEN void sgl_texture_shade(sgl_context *ctx, sgl_frag_batch *b, unsigned units);

#endif
