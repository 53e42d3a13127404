// GLSL ES 1.00 (the shaders of an OpenGL ES 2.0 context, compile option
// es): version 100, its keywords and reserved words (§3.7), precision
// qualifiers and default precision statements (§4.5), its built-ins (§7,
// §8). Each test states the rule it checks.
#include <gtest/gtest.h>

#include <string>

extern "C" {
#include "glsl/glsl.h"
}

namespace {

const sgl_glsl_stage V = SGL_GLSL_STAGE_VERTEX, F = SGL_GLSL_STAGE_FRAGMENT;

struct EsCompiled {
    sgl_glsl_shader *sh = nullptr;
    sgl_glsl_log log{};
    EsCompiled(sgl_glsl_stage stage, const std::string &src, bool es = true)
    {
        const char *s = src.c_str();
        sgl_glsl_compile_options o{};
        o.es = es;
        sh = sgl_glsl_compile(stage, &s, nullptr, 1, &o, &log);
    }
    ~EsCompiled()
    {
        sgl_glsl_shader_free(sh);
        sgl_glsl_log_free(&log);
    }
    bool ok() const { return sh && sh->compiled; }
    std::string text() const { return sgl_glsl_log_text(&log); }
};

TEST(GlslEs, Version100IsTheDefaultAndTheOnlyOne)
{
    EsCompiled plain(F, "void main() { gl_FragColor = vec4(1.0); }\n");
    ASSERT_TRUE(plain.ok()) << plain.text();
    EXPECT_EQ(plain.sh->version, 100);
    EsCompiled explicit100(F, "#version 100\nvoid main() { gl_FragColor = vec4(1.0); }\n");
    EXPECT_TRUE(explicit100.ok()) << explicit100.text();
    EXPECT_FALSE(EsCompiled(F, "#version 120\nvoid main() {}\n").ok());
    // and a desktop context does not take 100
    EXPECT_FALSE(EsCompiled(F, "#version 100\nvoid main() {}\n", false).ok());
}

TEST(GlslEs, PrecisionQualifiersAndStatements)
{
    // §4.5.2 on declarations, parameters, return types and struct
    // members; §4.5.3 statements at global and block scope.
    EsCompiled c(F, "precision mediump float;\n"
                    "precision lowp int;\n"
                    "precision lowp sampler2D;\n"
                    "uniform highp vec4 u;\n"
                    "varying lowp vec2 tc;\n"
                    "struct S { mediump float a; highp vec3 b; };\n"
                    "uniform S s;\n"
                    "uniform lowp sampler2D t;\n"
                    "highp float f(in mediump float x, const lowp int n) { return x * float(n); }\n"
                    "void main() {\n"
                    "    precision highp float;\n"
                    "    mediump vec4 c = texture2D(t, tc) * u;\n"
                    "    for (lowp int i = 0; i < 2; i++) c.x += f(s.a, i);\n"
                    "    gl_FragColor = c + vec4(s.b, 0.0);\n"
                    "}\n");
    EXPECT_TRUE(c.ok()) << c.text();
    // §4.5.3: "The type field can be either int or float" (and samplers).
    EXPECT_FALSE(EsCompiled(F, "precision mediump vec4;\nvoid main() {}\n").ok());
    EXPECT_FALSE(EsCompiled(F, "precision mediump bool;\nvoid main() {}\n").ok());
    EXPECT_FALSE(EsCompiled(F, "precision float;\nvoid main() {}\n").ok());
    // Desktop GLSL 1.10/1.20 reserves the words (§3.6).
    EXPECT_FALSE(EsCompiled(F, "precision mediump float;\nvoid main() {}\n", false).ok());
    EXPECT_FALSE(EsCompiled(F, "uniform highp vec4 u;\nvoid main() {}\n", false).ok());
}

TEST(GlslEs, KeywordsAndReservedWords)
{
    // §3.7: invariant is a keyword; the 1D, 3D, shadow and rectangle
    // samplers, flat and superp are reserved; 1.20's non-square matrices
    // and centroid are not keywords.
    EXPECT_TRUE(EsCompiled(V, "invariant varying vec4 v;\nvoid main() { v = vec4(0.0); gl_Position = v; }\n").ok());
    for (const char *w : {"sampler1D", "sampler3D", "sampler2DShadow", "sampler2DRect"})
        EXPECT_FALSE(EsCompiled(F, std::string("uniform ") + w + " s;\nvoid main() {}\n").ok()) << w;
    EXPECT_FALSE(EsCompiled(F, "float superp;\nvoid main() {}\n").ok());
    EXPECT_TRUE(EsCompiled(F, "float mat2x3, centroid;\nvoid main() { gl_FragColor = vec4(mat2x3 + centroid); }\n").ok());
    // GL_ES is defined to 1 (§3.4)
    EXPECT_TRUE(EsCompiled(F, "#if GL_ES != 1\n#error no GL_ES\n#endif\nvoid main() {}\n").ok());
}

TEST(GlslEs, OnlyTheEsBuiltIns)
{
    // §7: gl_Position, gl_PointSize; gl_FragCoord, gl_FrontFacing,
    // gl_FragColor, gl_FragData, gl_PointCoord; gl_DepthRange; the
    // vector-counted limits. No fixed-function state, attributes,
    // gl_FragDepth or gl_ClipVertex.
    EsCompiled v(V, "attribute vec4 p;\nvoid main() {\n"
                    "    gl_Position = p * gl_DepthRange.far; gl_PointSize = float(gl_MaxVertexUniformVectors\n"
                    "        + gl_MaxVaryingVectors + gl_MaxFragmentUniformVectors + gl_MaxDrawBuffers);\n}\n");
    EXPECT_TRUE(v.ok()) << v.text();
    EsCompiled f(F, "precision mediump float;\nvoid main() {\n"
                    "    gl_FragData[0] = gl_FragCoord + vec4(gl_PointCoord, 0.0, float(gl_FrontFacing));\n}\n");
    EXPECT_TRUE(f.ok()) << f.text();
    for (const char *src : {"void main() { gl_Position = gl_Vertex; }\n",
                            "void main() { gl_Position = gl_ModelViewMatrix[0]; }\n",
                            "void main() { gl_ClipVertex = vec4(0.0); }\n", "void main() { gl_Position = ftransform(); }\n",
                            "void main() { float x = float(gl_MaxVaryingFloats); }\n"})
        EXPECT_FALSE(EsCompiled(V, src).ok()) << src;
    for (const char *src : {"void main() { gl_FragDepth = 0.0; }\n", "void main() { gl_FragColor = gl_Color; }\n",
                            "uniform vec2 p;\nvoid main() { gl_FragColor = vec4(dFdx(p), 0.0, 1.0); }\n",
                            "void main() { gl_FragColor = vec4(noise1(1.0)); }\n"})
        EXPECT_FALSE(EsCompiled(F, std::string("precision mediump float;\n") + src).ok()) << src;
    // §4.6.4: "It is an error to declare gl_FrontFacing as invariant."
    EXPECT_FALSE(EsCompiled(F, "invariant gl_FrontFacing;\nvoid main() {}\n").ok());
}

} // namespace
