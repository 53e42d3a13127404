/* GLSL ES 1.00's precision qualifiers (§4.5): lowp, mediump and highp
 * before a type, and the default precision statement "precision highp
 * float;" (§4.5.3, grammar §9 declaration). softgl computes every
 * precision as IEEE single precision and 32-bit integers, which §4.5.2
 * allows ("an implementation may ... use a higher precision than
 * requested"), so a qualifier changes no type: it is checked and
 * dropped. The lexer makes these words keywords only in version 100. */
#include <string.h>

#include "glsl/parser.h"

void sgl_glsl_p_skip_precision_qualifier(sgl_glsl_parser *p)
{
    sgl_glsl_p_accept(p, T_PRECISION_QUAL);
}

bool sgl_glsl_p_precision_statement(sgl_glsl_parser *p)
{
    if (sgl_glsl_p_peek(p, 0)->kind != T_PRECISION)
        return false;
    sgl_glsl_p_next(p);
    sgl_glsl_p_expect(p, T_PRECISION_QUAL);
    const sgl_glsl_token *t = sgl_glsl_p_peek(p, 0);
    const sgl_glsl_type *type = sgl_glsl_p_type_name(p, t);
    if (!type)
        sgl_glsl_p_syntax_error(p, t);
    sgl_glsl_p_next(p);
    /* §4.5.3: "The type field can be either int or float ... Any other
     * types or qualifiers will result in an error"; the sampler types
     * have defaults too (the same section's table), so they may be
     * named. */
    bool ok = type->base == SGL_GLSL_FLOAT || type->base == SGL_GLSL_INT;
    if (type->base == SGL_GLSL_SAMPLER)
        ok = type->sampler == SGL_GLSL_SAMPLER_2D || type->sampler == SGL_GLSL_SAMPLER_CUBE;
    if (!ok || (type->base != SGL_GLSL_SAMPLER && type->cols * type->rows != 1))
        sgl_glsl_p_error(p, t->loc, "default precision may only be set for float, int and sampler types");
    sgl_glsl_p_expect(p, T_SEMICOLON);
    return true;
}
