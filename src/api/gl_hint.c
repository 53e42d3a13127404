/* glHint (GL 2.1 spec 5.6). softgl renders the same way whatever the hint
 * says (the *_SMOOTH hints too: antialiasing coverage is always the exact
 * area, raster/coverage.c, which is what NICEST could ask for); the hints
 * are still state, queried with glGet and saved by GL_HINT_BIT. */
#include "state/context.h"
#include "api/dlist_wrap.h"

SGL_API(glHint)(GLenum target, GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Spec 5.6: mode is FASTEST, NICEST or DONT_CARE; anything else, or an
     * unknown target, is INVALID_ENUM (table 2.6 lists both). */
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_FASTEST, GL_NICEST or GL_DONT_CARE");
        return;
    }
    sgl_hints *h = &ctx->hints;
    GLenum *slot;
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: slot = &h->perspective_correction; break;
    case GL_POINT_SMOOTH_HINT: slot = &h->point_smooth; break;
    case GL_LINE_SMOOTH_HINT: slot = &h->line_smooth; break;
    case GL_POLYGON_SMOOTH_HINT: slot = &h->polygon_smooth; break;
    case GL_FOG_HINT: slot = &h->fog; break;
    case GL_GENERATE_MIPMAP_HINT: slot = &h->generate_mipmap; break;
    case GL_TEXTURE_COMPRESSION_HINT: slot = &h->texture_compression; break; /* accepted, no effect */
    /* dFdx/dFdy are exact quad differences whatever the hint (GLSL 1.20 §8.8) */
    case GL_FRAGMENT_SHADER_DERIVATIVE_HINT: slot = &h->fragment_shader_derivative; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a hint"); return;
    }
    *slot = mode;
}
