/* The built-ins of GLSL ES 1.00 (version 100): §7's variables and
 * constants, which are a small set of their own (no fixed-function state,
 * attributes or varyings), and §8's functions, which are the 1.10 ones
 * without the 1D, 3D, shadow and rectangle lookups, ftransform and noise
 * (ES 1.00 §8.7 has 2D and cube lookups only, §8.8's derivatives need
 * OES_standard_derivatives, which softgl does not offer). Precisions are
 * those of §7.1-§7.2 (written as comments: every precision is highp here,
 * parse_precision.c). */
#include <string.h>

#include "glsl/builtin_text.h"

void sgl_glsl_builtin_es_variables(sgl_glsl_strbuf *b, int stage, const sgl_glsl_limits *l)
{
    /* §7.4, in vectors where 1.10 counts components; gl_MaxDrawBuffers is
     * 1: an ES 2.0 framebuffer has one colour attachment. */
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexAttribs = %d;\n", l->max_vertex_attribs);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexUniformVectors = %d;\n", l->max_vertex_uniform_components / 4);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVaryingVectors = %d;\n", l->max_varying_floats / 4);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxVertexTextureImageUnits = %d;\n", l->max_vertex_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxCombinedTextureImageUnits = %d;\n",
                           l->max_combined_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxTextureImageUnits = %d;\n", l->max_texture_image_units);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxFragmentUniformVectors = %d;\n",
                           l->max_fragment_uniform_components / 4);
    sgl_glsl_strbuf_printf(b, "const int gl_MaxDrawBuffers = 1;\n");
    /* §7.5 */
    sgl_glsl_strbuf_printf(b, "struct gl_DepthRangeParameters { float near; float far; float diff; };\n"
                              "uniform gl_DepthRangeParameters gl_DepthRange;\n");
    if (stage == 0)
        /* §7.1: highp gl_Position, mediump gl_PointSize */
        sgl_glsl_strbuf_printf(b, "vec4 gl_Position;\nfloat gl_PointSize;\n");
    else
        /* §7.2: mediump gl_FragCoord, gl_FragColor, gl_FragData,
         * gl_PointCoord; bool gl_FrontFacing; no gl_FragDepth */
        sgl_glsl_strbuf_printf(b, "varying vec4 gl_FragCoord;\nvarying bool gl_FrontFacing;\nvec4 gl_FragColor;\n"
                                  "vec4 gl_FragData[gl_MaxDrawBuffers];\nvarying vec2 gl_PointCoord;\n");
}

bool sgl_glsl_builtin_es_has_function(const char *declaration)
{
    static const char *const absent[] = {
        "sampler1D", "sampler3D", "Shadow", "sampler2DRect", "ftransform", "noise", "dFdx", "dFdy", "fwidth",
    };
    for (size_t i = 0; i < sizeof absent / sizeof absent[0]; i++)
        if (strstr(declaration, absent[i]))
            return false;
    return true;
}
