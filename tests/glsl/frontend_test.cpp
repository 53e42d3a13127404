// The GLSL front end (src/glsl/glsl.h): parsing to a typed tree, the
// semantic rules of GLSL 1.10/1.20 that differ by version and stage,
// constant folding, the info log's positions, and the single-stage link
// checks. Each test states the rule it checks (spec section).
#include <gtest/gtest.h>

#include <string>

extern "C" {
#include "glsl/glsl.h"
}

namespace {

struct Compiled {
    sgl_glsl_shader *sh = nullptr;
    sgl_glsl_log log{};
    Compiled(sgl_glsl_stage stage, const std::string &src)
    {
        const char *s = src.c_str();
        sh = sgl_glsl_compile(stage, &s, nullptr, 1, nullptr, &log);
    }
    ~Compiled()
    {
        sgl_glsl_shader_free(sh);
        sgl_glsl_log_free(&log);
    }
    bool ok() const { return sh && sh->compiled; }
    std::string text() const { return sgl_glsl_log_text(&log); }
    const sgl_glsl_var *global(const char *name) const
    {
        for (int i = 0; sh->unit && i < sh->unit->global_count; i++)
            if (sh->unit->globals[i].var && !strcmp(sh->unit->globals[i].var->name, name))
                return sh->unit->globals[i].var;
        return nullptr;
    }
    bool link()
    {
        return sgl_glsl_link_check_single(sh, &log);
    }
};

const sgl_glsl_stage V = SGL_GLSL_STAGE_VERTEX, F = SGL_GLSL_STAGE_FRAGMENT;

bool accepts(sgl_glsl_stage st, const std::string &src)
{
    Compiled c(st, src);
    return c.ok();
}

std::string tname(const sgl_glsl_type *t)
{
    char b[96];
    return sgl_glsl_type_name(t, b, sizeof b);
}

TEST(GlslFrontend, TypedTreeOfAValidShader)
{
    Compiled c(F, "#version 120\n"
                  "uniform sampler2D tex;\n"
                  "varying vec2 uv;\n"
                  "struct S { float f; vec3 v; };\n"
                  "uniform S s;\n"
                  "float sq(float x) { return x * x; }\n"
                  "void main() {\n"
                  "  float a[] = float[](1.0, 2.0, 3.0);\n"
                  "  mat2x3 m = mat2x3(1.0);\n"
                  "  gl_FragColor = texture2D(tex, uv) * sq(s.f) + vec4(m * uv, a.length());\n"
                  "}\n");
    ASSERT_TRUE(c.ok()) << c.text();
    EXPECT_EQ(c.text(), "");
    EXPECT_EQ(tname(c.global("tex")->type), "sampler2D");
    EXPECT_EQ(c.global("tex")->storage, SGL_GLSL_STORAGE_UNIFORM);
    EXPECT_EQ(tname(c.global("s")->type), "struct S");
    EXPECT_EQ(c.sh->unit->version, 120);
    // main's body: the declarations of a and m, then the assignment.
    const sgl_glsl_function *main_fn = nullptr;
    for (int i = 0; i < c.sh->unit->function_count; i++)
        if (!strcmp(c.sh->unit->functions[i]->name, "main"))
            main_fn = c.sh->unit->functions[i];
    ASSERT_NE(main_fn, nullptr);
    ASSERT_EQ(main_fn->body->body_count, 3);
    const sgl_glsl_stmt *decl_a = main_fn->body->body[0]->body[0];
    EXPECT_EQ(tname(decl_a->var->type), "float[3]");  // 1.20 §4.1.9: sized by the initializer
    const sgl_glsl_expr *assign = main_fn->body->body[2]->expr;
    ASSERT_EQ(assign->kind, SGL_GLSL_EXPR_ASSIGN);
    const sgl_glsl_expr *sum = assign->args[1];
    EXPECT_EQ(tname(sum->type), "vec4");
    const sgl_glsl_expr *ctor = sum->args[1];
    ASSERT_EQ(ctor->kind, SGL_GLSL_EXPR_CONSTRUCT);
    EXPECT_EQ(tname(ctor->args[0]->type), "vec3");  // mat2x3 * vec2: 3 rows (§5.11)
    ASSERT_NE(ctor->args[1]->value, nullptr);       // a.length() is a constant
    EXPECT_EQ(ctor->args[1]->value->v[0].i, 3);
}

TEST(GlslFrontend, LogHasLineAndColumn)
{
    Compiled c(V, "void main()\n{\n    gl_Position = vec4(foo);\n}\n");
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.text(), "0:3(24): error: `foo' undeclared\n");
}

TEST(GlslFrontend, LogFollowsLineDirective)
{
    // GLSL 1.20 §3.3: after "#line 10 2" the next line is line 11 of string 2.
    Compiled c(V, "#line 10 2\nvoid main() { gl_Position = 1; }\n");
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.text(), "2:11(27): error: cannot assign int to vec4\n");
}

TEST(GlslFrontend, SyntaxErrorStopsAtTheFirst)
{
    Compiled c(V, "void main() { float x = ; }\nvoid f() { y; }\n");
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.text(), "0:1(25): error: syntax error, unexpected `;'\n");
}

TEST(GlslFrontend, ConstantFoldingOfOperators)
{
    Compiled c(V, "#version 120\n"
                  "const vec3 v = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0) * vec2(1.0, 10.0);\n"
                  "const int i = (7 / 2) * -3 + ivec2(4, 5).y;\n"
                  "const bool b = vec2(1.0, 2.0) == vec2(1, 2) && !(3.0 < 2.0);\n"
                  "const float s = mat3(2.0)[1].y;\n"
                  "void main() { gl_Position = vec4(v, s); }\n");
    ASSERT_TRUE(c.ok()) << c.text();
    const sgl_glsl_const *v = c.global("v")->value;
    ASSERT_NE(v, nullptr);
    EXPECT_FLOAT_EQ(v->v[0].f, 41.0f);
    EXPECT_FLOAT_EQ(v->v[1].f, 52.0f);
    EXPECT_FLOAT_EQ(v->v[2].f, 63.0f);
    EXPECT_EQ(c.global("i")->value->v[0].i, -4);
    EXPECT_TRUE(c.global("b")->value->v[0].b);
    EXPECT_FLOAT_EQ(c.global("s")->value->v[0].f, 2.0f);
}

TEST(GlslFrontend, BuiltinCallsAreConstantIn120Only)
{
    // GLSL 1.20 §4.3.3 adds built-in calls to the constant expressions.
    Compiled c(V, "#version 120\nconst float x = pow(2.0, 3.0) + max(1, 2.5);\n"
                  "const mat2 t = transpose(mat2(1.0, 2.0, 3.0, 4.0));\n"
                  "void main() { gl_Position = vec4(x); }\n");
    ASSERT_TRUE(c.ok()) << c.text();
    EXPECT_FLOAT_EQ(c.global("x")->value->v[0].f, 10.5f);
    EXPECT_FLOAT_EQ(c.global("t")->value->v[1].f, 3.0f);
    EXPECT_FALSE(accepts(V, "const float x = pow(2.0, 3.0);\nvoid main() { gl_Position = vec4(x); }\n"));
    // §8.8: a constant's derivatives are 0 (piglit glsl-const-builtin-derivatives)
    Compiled d(F, "#version 120\nconst vec2 dx = dFdx(vec2(3.0, -1.0));\nconst float fw = fwidth(2.0) + dFdy(5.0);\n"
                  "void main() { gl_FragColor = vec4(dx, fw, 1.0); }\n");
    ASSERT_TRUE(d.ok()) << d.text();
    EXPECT_EQ(d.global("dx")->value->v[0].f, 0.0f);
    EXPECT_EQ(d.global("dx")->value->v[1].f, 0.0f);
    EXPECT_EQ(d.global("fw")->value->v[0].f, 0.0f);
    // noise is not folded, as in Mesa (piglit const-builtin-noise1).
    EXPECT_FALSE(accepts(V, "#version 120\nconst float n = noise1(1.0);\nvoid main() { gl_Position = vec4(n); }\n"));
}

// §3.6: 1.20 reserves lowp, mediump, highp and precision; in 1.10 they are
// ordinary names (piglit glsl-precision-110).
TEST(GlslFrontend, PrecisionWordsAreReservedFrom120)
{
    EXPECT_TRUE(accepts(F, "void main() { float lowp = 1.0; float precision = lowp; gl_FragColor = vec4(precision); }\n"));
    EXPECT_FALSE(accepts(F, "#version 120\nvoid main() { float lowp = 1.0; gl_FragColor = vec4(lowp); }\n"));
    EXPECT_FALSE(accepts(F, "#version 120\nvoid main() { float highp = 1.0; gl_FragColor = vec4(highp); }\n"));
}

TEST(GlslFrontend, ArraySizes)
{
    EXPECT_TRUE(accepts(V, "#version 120\nfloat a[int(sqrt(16.0))];\n"
                           "void main() { gl_Position = vec4(a.length()); }\n"));
    EXPECT_FALSE(accepts(V, "float a[2.0];\nvoid main() { gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "float a[0];\nvoid main() { gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "uniform int n;\nfloat a[n];\nvoid main() { gl_Position = vec4(0.0); }\n"));
    // §4.1.9: an unsized array grows with the constant indices used; a
    // later size must cover them, and it cannot take a variable index.
    EXPECT_TRUE(accepts(V, "float a[];\nvoid main() { a[3] = 1.0; gl_Position = vec4(a[3]); }\nfloat a[4];\n"));
    EXPECT_FALSE(accepts(V, "float a[];\nvoid main() { a[3] = 1.0; gl_Position = vec4(a[3]); }\nfloat a[3];\n"));
    EXPECT_FALSE(accepts(V, "uniform int i;\nfloat a[];\nvoid main() { gl_Position = vec4(a[i]); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { vec4 v; gl_Position = vec4(v[4]); }\n"));
}

TEST(GlslFrontend, ImplicitConversionsAre120Only)
{
    // GLSL 1.20 §4.1.10: int -> float; 1.10 has none.
    const char *body = "void main() { float f = 1; gl_Position = vec4(f + 2); }\n";
    EXPECT_TRUE(accepts(V, std::string("#version 120\n") + body));
    EXPECT_FALSE(accepts(V, std::string("#version 110\n") + body));
    // never float -> int, nor for return values (§6.1)
    EXPECT_FALSE(accepts(V, "#version 120\nvoid main() { int i = 1.0; gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "#version 120\nfloat f() { return 1; }\nvoid main() { gl_Position = vec4(f()); }\n"));
}

TEST(GlslFrontend, OverloadResolution)
{
    const char *src = "#version 120\n"
                      "float f(float x) { return x; }\n"
                      "float f(vec2 x) { return x.x; }\n"
                      "float g(float x, int y) { return x; }\n"
                      "float g(int x, float y) { return y; }\n"
                      "void main() { gl_Position = vec4(f(1), f(vec2(1.0)), g(1.0, 1), %s); }\n";
    char buf[512];
    snprintf(buf, sizeof buf, src, "0.0");
    EXPECT_TRUE(accepts(V, buf));
    snprintf(buf, sizeof buf, src, "g(1, 1)");  // two matches by conversion: ambiguous (§6.1)
    Compiled c(V, buf);
    EXPECT_FALSE(c.ok());
    EXPECT_NE(c.text().find("ambiguous"), std::string::npos) << c.text();
}

TEST(GlslFrontend, LoopBodiesShareTheLoopScope)
{
    // "for (int i ...) { int i; }" redeclares i, as in Mesa; a nested
    // block is a new scope.
    EXPECT_FALSE(accepts(V, "void main() { for (int i = 0; i < 2; i++) { int i; } gl_Position = vec4(0.0); }\n"));
    EXPECT_TRUE(accepts(V, "void main() { for (int i = 0; i < 2; i++) { { int i; } } gl_Position = vec4(0.0); }\n"));
    // do-while: the body's names end before the condition
    EXPECT_FALSE(accepts(V, "void main() { do { bool b = false; } while (b); gl_Position = vec4(0.0); }\n"));
}

TEST(GlslFrontend, NameSpacesDifferByVersion)
{
    // GLSL 1.10 keeps functions apart from variables; 1.20 has one name space.
    const char *src = "float x;\nfloat x(float a) { return a; }\nvoid main() { gl_Position = vec4(x(x)); }\n";
    EXPECT_TRUE(accepts(V, std::string("#version 110\n") + src));
    EXPECT_FALSE(accepts(V, std::string("#version 120\n") + src));
    // a shader's function hides the built-ins of its name
    EXPECT_FALSE(accepts(V, "float exp(float x, float y) { return x; }\n"
                            "void main() { gl_Position = vec4(exp(1.0)); }\n"));
}

TEST(GlslFrontend, StorageQualifiers)
{
    EXPECT_FALSE(accepts(V, "attribute int i;\nvoid main() { gl_Position = vec4(0.0); }\n"));  // §4.3.3
    EXPECT_FALSE(accepts(F, "attribute vec4 a;\nvoid main() { gl_FragColor = a; }\n"));
    EXPECT_FALSE(accepts(V, "varying bool b;\nvoid main() { gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { uniform float u; gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { sampler2D s; gl_Position = vec4(0.0); }\n"));  // §4.1.7
    EXPECT_FALSE(accepts(V, "const float c;\nvoid main() { gl_Position = vec4(c); }\n"));
    EXPECT_FALSE(accepts(V, "uniform float u;\nvoid main() { u = 1.0; gl_Position = vec4(u); }\n"));
    EXPECT_FALSE(accepts(F, "varying vec4 v;\nvoid main() { v = vec4(1.0); gl_FragColor = v; }\n"));  // §4.3.6
    EXPECT_TRUE(accepts(V, "varying vec4 v;\nvoid main() { v = vec4(1.0); gl_Position = v; }\n"));
    EXPECT_FALSE(accepts(V, "#version 120\ncentroid uniform vec4 c;\nvoid main() { gl_Position = c; }\n"));
    EXPECT_TRUE(accepts(V, "#version 120\ninvariant centroid varying vec4 c;\nvoid main() { gl_Position = c; }\n"));
    EXPECT_FALSE(accepts(V, "void f(const out float x) { x = 1.0; }\nvoid main() { gl_Position = vec4(0.0); }\n"));
}

TEST(GlslFrontend, BuiltinsPerStage)
{
    EXPECT_TRUE(accepts(V, "void main() { gl_Position = ftransform(); }\n"));
    EXPECT_FALSE(accepts(F, "void main() { gl_FragColor = ftransform(); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { gl_Position = vec4(dFdx(1.0)); }\n"));
    EXPECT_TRUE(accepts(F, "void main() { gl_FragColor = vec4(fwidth(gl_FragCoord.x)); }\n"));
    EXPECT_FALSE(accepts(F, "void main() { gl_FragCoord = vec4(0.0); gl_FragColor = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { gl_Vertex = vec4(0.0); gl_Position = vec4(0.0); }\n"));
    EXPECT_TRUE(accepts(F, "uniform sampler2DRect r;\nvoid main() { gl_FragColor = texture2DRect(r, vec2(0.0)); }\n"));
    EXPECT_TRUE(accepts(V, "void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex\n"
                           "  + gl_LightSource[gl_MaxLights - 1].position * gl_FrontMaterial.shininess\n"
                           "  + vec4(gl_Fog.density, gl_DepthRange.far, gl_Point.size, gl_NormalScale); }\n"));
    // §7.6: gl_TexCoord holds at most gl_MaxTextureCoords
    EXPECT_FALSE(accepts(V, "void main() { gl_TexCoord[gl_MaxTextureCoords] = vec4(0.0);\n"
                            "  gl_Position = vec4(0.0); }\n"));
}

TEST(GlslFrontend, FragColorOrFragData)
{
    // GLSL 1.10 §7.2: not both, even in code that never runs.
    EXPECT_FALSE(accepts(F, "void main() { gl_FragColor = vec4(0.0); if (false) gl_FragData[0] = vec4(1.0); }\n"));
    EXPECT_TRUE(accepts(F, "void main() { gl_FragData[0] = vec4(0.0); }\n"));
}

TEST(GlslFrontend, PragmaDebugOnlyOutsideFunctions)
{
    // GLSL 1.20 §3.3; §4.6.1 for invariant(all)
    EXPECT_TRUE(accepts(V, "#pragma debug(on)\nvoid main() { gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "#version 120\nvoid main() {\n#pragma STDGL invariant(all)\n"
                            " gl_Position = vec4(0.0); }\n"));
    EXPECT_TRUE(accepts(V, "void main() {\n#pragma unknown to us\n gl_Position = vec4(0.0); }\n"));
    Compiled c(V, "void main() {\n#pragma optimize(off)\n gl_Position = vec4(0.0);\n}\n");
    EXPECT_FALSE(c.ok());
    EXPECT_NE(c.text().find("0:2("), std::string::npos) << c.text();
}

TEST(GlslFrontend, ReturnRules)
{
    EXPECT_FALSE(accepts(V, "float f() { }\nvoid main() { gl_Position = vec4(f()); }\n"));
    EXPECT_FALSE(accepts(V, "void f() { return 1.0; }\nvoid main() { f(); gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "int main() { return 0; }\n"));
    EXPECT_FALSE(accepts(V, "void main() { break; }\n"));
    EXPECT_FALSE(accepts(V, "void main() { discard; }\n"));
}

TEST(GlslFrontend, LinkChecksOfOneStage)
{
    {
        Compiled c(V, "float f(float x);\nfloat g(float x) { return f(x); }\nfloat f(float x) { return g(x); }\n"
                      "void main() { gl_Position = vec4(f(1.0)); }\n");
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_FALSE(c.link());  // §6.1: recursion
        EXPECT_NE(c.text().find("recursive"), std::string::npos) << c.text();
    }
    {
        Compiled c(V, "float f(float x);\nvoid main() { gl_Position = vec4(f(1.0)); }\n");
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_FALSE(c.link());
        EXPECT_NE(c.text().find("never defined"), std::string::npos) << c.text();
    }
    {
        Compiled c(V, "void f() { }\n");
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_FALSE(c.link());
    }
    {
        Compiled c(F, "uniform sampler2D s[666];\nvoid main() { gl_FragColor = texture2D(s[0], vec2(0.0)); }\n");
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_FALSE(c.link());
    }
    {
        Compiled c(V, "void main() { gl_Position = vec4(0.0); }\n");
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_TRUE(c.link()) << c.text();
    }
}

TEST(GlslFrontend, DeepNestingIsAnErrorNotACrash)
{
    std::string e(5000, '(');
    e += "1.0";
    e += std::string(5000, ')');
    Compiled c(V, "void main() { gl_Position = vec4(" + e + "); }\n");
    EXPECT_FALSE(c.ok());
    EXPECT_NE(c.text().find("nested too deeply"), std::string::npos);
}

TEST(GlslFrontend, ReservedWords)
{
    // §3.6, per version: 1.20 makes invariant a keyword.
    EXPECT_TRUE(accepts(V, "#version 110\nuniform vec4 invariant;\nvoid main() { gl_Position = invariant; }\n"));
    EXPECT_FALSE(accepts(V, "#version 120\nuniform vec4 invariant;\nvoid main() { gl_Position = invariant; }\n"));
    EXPECT_FALSE(accepts(V, "void main() { double d; gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { float gl_x; gl_Position = vec4(0.0); }\n"));
    EXPECT_FALSE(accepts(V, "void main() { int i = 5 % 2; gl_Position = vec4(0.0); }\n"));
}

TEST(GlslFrontend, BuiltinConstantsFromTheLimits)
{
    // §7.4: softgl's own limits by default, the caller's when given.
    const char *src = "#version 120\nconst int n = gl_MaxLights + gl_MaxTextureCoords * 100;\n"
                      "void main() { gl_Position = vec4(n); }\n";
    sgl_glsl_limits l = sgl_glsl_default_limits();
    {
        Compiled c(V, src);
        ASSERT_TRUE(c.ok()) << c.text();
        EXPECT_EQ(c.global("n")->value->v[0].i, l.max_lights + l.max_texture_coords * 100);
    }
    l.max_lights = 3;
    l.max_texture_coords = 5;
    sgl_glsl_compile_options o{};
    o.limits = &l;
    sgl_glsl_log log{};
    const char *s = src;
    sgl_glsl_shader *sh = sgl_glsl_compile(V, &s, nullptr, 1, &o, &log);
    ASSERT_TRUE(sh && sh->compiled) << sgl_glsl_log_text(&log);
    EXPECT_EQ(sh->unit->globals[0].var->value->v[0].i, 503);
    sgl_glsl_shader_free(sh);
    sgl_glsl_log_free(&log);
}

TEST(GlslFrontend, ExplicitAttribLocation)
{
    // ARB_explicit_attrib_location in 1.10: layout(location) on "in".
    const char *ok = "#extension GL_ARB_explicit_attrib_location : require\n"
                     "layout(location = 3) in vec4 p;\nvoid main() { gl_Position = p; }\n";
    Compiled c(V, ok);
    ASSERT_TRUE(c.ok()) << c.text();
    EXPECT_EQ(c.global("p")->storage, SGL_GLSL_STORAGE_ATTRIBUTE);
    EXPECT_EQ(c.global("p")->location, 3);
    EXPECT_FALSE(accepts(V, "#extension GL_ARB_explicit_attrib_location : require\n"
                            "layout(location = 0) attribute vec4 p;\nvoid main() { gl_Position = p; }\n"));
    // its in/out: a fragment shader's out is an output, its in a varying
    Compiled f(F, "#extension GL_ARB_explicit_attrib_location : require\n"
                  "in vec4 c;\nlayout(location = 1) out vec4 o;\nvoid main() { o = c; }\n");
    ASSERT_TRUE(f.ok()) << f.text();
    EXPECT_EQ(f.global("o")->storage, SGL_GLSL_STORAGE_FRAG_OUT);
    EXPECT_EQ(f.global("c")->storage, SGL_GLSL_STORAGE_VARYING);
    EXPECT_FALSE(accepts(F, "#extension GL_ARB_explicit_attrib_location : require\n"
                            "out vec4 o;\nvoid main() { o = vec4(0.0); gl_FragColor = o; }\n"));
    // without the #extension, layout is an identifier and "in" a parameter qualifier
    EXPECT_FALSE(accepts(V, "layout(location = 3) in vec4 p;\nvoid main() { gl_Position = p; }\n"));
}

}  // namespace
