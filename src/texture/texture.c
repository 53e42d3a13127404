/* Texture application. softgl has no texture objects or images yet
 * (glTexImage*, glBindTexture are to come), so no unit can be complete and
 * none is active: fragments keep their colour, exactly as the spec says
 * for a unit without a complete texture (3.8.10). */
#include "texture/texture.h"

unsigned sgl_texture_active_units(const sgl_context *ctx)
{
    (void)ctx;
    return 0;
}

void sgl_texture_shade(sgl_context *ctx, sgl_frag_batch *b, unsigned units)
{
    (void)ctx;
    (void)b;
    (void)units;
}
