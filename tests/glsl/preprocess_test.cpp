// The GLSL preprocessor (src/glsl/preprocess.c), one rule per test: the
// expanded text, the origin of every line and the info log are checked
// exactly. The rules are GLSL 1.20 §3.1-3.3 (and C99 6.10 where §3.3 defers
// to the C++ preprocessor); where the spec leaves a choice, Mesa's
// behaviour as piglit's tests expect it (noted at the test).
#include <gtest/gtest.h>

#include <string>
#include <vector>

extern "C" {
#include "glsl/preprocess.h"
}

namespace {

struct Pp {
    bool ok = false;
    sgl_glsl_pp_output out{};
    sgl_glsl_log log{};
    std::string text() const { return out.text ? out.text : "<null>"; }
    std::string log_text() const { return sgl_glsl_log_text(&log); }
    ~Pp()
    {
        sgl_glsl_pp_output_free(&out);
        sgl_glsl_log_free(&log);
    }
};

struct Opts {
    std::vector<const char *> extensions;
    int max_version = 120;
    sgl_glsl_stage stage = SGL_GLSL_STAGE_VERTEX;
    bool es = false;
};

void run_pp(Pp &r, const std::vector<std::string> &sources, const Opts &o = Opts())
{
    std::vector<const char *> strings;
    for (const std::string &s : sources)
        strings.push_back(s.c_str());
    sgl_glsl_pp_options opt{};
    opt.stage = o.stage;
    opt.extensions = o.extensions.data();
    opt.extension_count = (int)o.extensions.size();
    opt.max_version = o.max_version;
    opt.es = o.es;
    r.ok = sgl_glsl_preprocess(strings.data(), nullptr, (int)strings.size(), &opt, &r.out, &r.log);
}

#define PP(r, ...) \
    Pp r;          \
    run_pp(r, __VA_ARGS__)

// origin of output line `line` (1-based) as "source:line".
std::string origin(const Pp &r, int line)
{
    if (line < 1 || line > r.out.line_count)
        return "out of range";
    return std::to_string(r.out.origin[line - 1].source) + ":" + std::to_string(r.out.origin[line - 1].line);
}

// ---- text, lines, comments (§3.1-3.2) ----

TEST(GlslPreprocess, EmptyShaderIsOneEmptyLine)
{
    PP(r, {""});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "");
    EXPECT_EQ(r.out.line_count, 1);
    EXPECT_EQ(r.out.version, 110);
    EXPECT_FALSE(r.out.version_explicit);
    EXPECT_EQ(r.log_text(), "");
}

TEST(GlslPreprocess, PlainTextPassesThroughUnchanged)
{
    PP(r, {"void main()\n{\n\tgl_Position = vec4(0.0);\n}\n"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "void main()\n{\n\tgl_Position = vec4(0.0);\n}\n");
    EXPECT_EQ(r.out.line_count, 5);
    EXPECT_EQ(origin(r, 1), "0:1");
    EXPECT_EQ(origin(r, 5), "0:5");
}

TEST(GlslPreprocess, CommentsBecomeSpacesKeepingColumns)
{
    PP(r, {"a /* x */ b // c\nd"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "a         b \nd");
}

TEST(GlslPreprocess, CommentOverLinesJoinsThemButKeepsTheLineCount)
{
    // The comment is one space (C99 5.1.1.2 phase 3): "int a = 1;" is one
    // logical line, output on its first line; line 2 stays empty.
    PP(r, {"int a /* one\ntwo */ = 1;\nx"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "int a              = 1;\n\nx");
    EXPECT_EQ(r.out.line_count, 3);
    EXPECT_EQ(origin(r, 3), "0:3");
}

TEST(GlslPreprocess, UnterminatedCommentIsAnError)
{
    PP(r, {"int a;\nint b; /* no end\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:2(8): preprocessor error: unterminated comment\n");
}

TEST(GlslPreprocess, BackslashNewlineJoinsLinesAsInMesa)
{
    PP(r, {"#define A 1 \\\n + 2\nA\n"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n1 + 2\n");
}

TEST(GlslPreprocess, LineContinuationComesBeforeComments)
{
    // GLSL 1.20 §3.2 ... piglit glsl2/comment-continuation-preprocessor.frag:
    // a // comment ending in '\' swallows the next line.
    PP(r, {"a // c \\\nb\nc"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "a \n\nc");
}

TEST(GlslPreprocess, SourceStringsAreConcatenated)
{
    // glShaderSource: no separator between strings (OpenGL 2.1 §2.15.1).
    PP(r, {"#define X 3\nfl", "oat f = X;\n", "int i;"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\nfloat f = 3;\nint i;");
    EXPECT_EQ(r.out.line_count, 3);
}

TEST(GlslPreprocess, ExplicitLengthsAndNulEndTheSource)
{
    const char *strings[] = {"int aXXX", "; float b;", "int c;"};
    const int lengths[] = {5, -1, 3};
    sgl_glsl_pp_options opt{};
    opt.max_version = 120;
    sgl_glsl_pp_output out{};
    sgl_glsl_log log{};
    ASSERT_TRUE(sgl_glsl_preprocess(strings, lengths, 3, &opt, &out, &log));
    EXPECT_STREQ(out.text, "int a; float b;int");
    sgl_glsl_pp_output_free(&out);
    sgl_glsl_log_free(&log);

    // The compiler receives one C string: a NUL inside ends the shader.
    const char with_nul[] = "int a;\0int b;";
    const char *s2[] = {with_nul, "int c;"};
    const int l2[] = {(int)sizeof with_nul - 1, -1};
    ASSERT_TRUE(sgl_glsl_preprocess(s2, l2, 2, &opt, &out, &log));
    EXPECT_STREQ(out.text, "int a;");
    sgl_glsl_pp_output_free(&out);
    sgl_glsl_log_free(&log);
}

// ---- object-like macros ----

TEST(GlslPreprocess, ObjectLikeMacroIsReplaced)
{
    PP(r, {"#define N 4\nfloat a[N];\n#undef N\nint N;"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\nfloat a[4];\n\nint N;");
}

TEST(GlslPreprocess, MacroExpandingToNothing)
{
    PP(r, {"#define E\nE int E x E;"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\nint x;");
}

TEST(GlslPreprocess, RescanExpandsMacrosInTheReplacement)
{
    PP(r, {"#define A B + 1\n#define B 2\nA"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\n2 + 1");
}

TEST(GlslPreprocess, SelfReferenceIsNotExpandedAgain)
{
    // C99 6.10.3.4p2.
    PP(r, {"#define x (4 + x)\n#define y z\n#define z y\nx; y; z;"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\n\n(4 + x); y; z;");
}

TEST(GlslPreprocess, IdenticalRedefinitionIsAllowed)
{
    // piglit glsl-1.10/preprocessor/redefine-03 and -04 (trailing blanks).
    PP(r, {"#define A\n#define A \n#define B 1 +  2\n#define B 1 + 2 \t\nB"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n\n1 + 2");
}

TEST(GlslPreprocess, DifferentRedefinitionIsAnError)
{
    // piglit glsl-1.10/preprocessor/redefine-01 and -02.
    PP(r, {"#define A\n#define A 1\n#define B 1+2\n#define B 1 + 2\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:2(9): preprocessor error: redefinition of macro `A' with a different body\n"
              "0:4(9): preprocessor error: redefinition of macro `B' with a different body\n");
}

TEST(GlslPreprocess, ReservedMacroNames)
{
    // §3.3: GL_ names are reserved (an error, as in Mesa); "__" names are
    // reserved too but, as in Mesa and piglit's
    // glsl-1.30/preprocessor/reserved tests, only warned about.
    PP(r, {"#define GL_FOO 1\n#define MY__NAME 2\n#undef GL_BAR\nMY__NAME"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(9): preprocessor error: macro names starting with \"GL_\" are reserved (#define GL_FOO)\n"
              "0:2(9): preprocessor warning: macro names containing \"__\" are reserved for use by the "
              "implementation\n"
              "0:3(8): preprocessor error: macro names starting with \"GL_\" are reserved (#undef GL_BAR)\n");
    EXPECT_EQ(r.text(), "\n\n\n2");
}

TEST(GlslPreprocess, BuiltinMacrosCannotBeRedefinedOrUndefined)
{
    Opts o;
    o.extensions = {"GL_ARB_texture_rectangle"};
    PP(r, {"#define __LINE__ 1\n#undef __FILE__\n#undef __VERSION__\n#undef GL_ARB_texture_rectangle\n"}, o);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(9): preprocessor error: built-in macro `__LINE__' cannot be redefined\n"
              "0:2(8): preprocessor error: built-in macro `__FILE__' cannot be undefined\n"
              "0:3(8): preprocessor error: built-in macro `__VERSION__' cannot be undefined\n"
              "0:4(8): preprocessor error: built-in macro `GL_ARB_texture_rectangle' cannot be undefined\n");
}

TEST(GlslPreprocess, DefineNeedsAName)
{
    PP(r, {"#define\n#define 3 x\n#undef\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(8): preprocessor error: #define needs a macro name\n"
              "0:2(9): preprocessor error: #define needs a macro name\n"
              "0:3(7): preprocessor error: #undef needs a macro name\n");
}

// ---- predefined macros (§3.3) ----

TEST(GlslPreprocess, LineFileVersionMacros)
{
    PP(r, {"int a = __LINE__;\n\nint b = __LINE__ + __FILE__ + __VERSION__;"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "int a = 1;\n\nint b = 3 + 0 + 110;");
}

TEST(GlslPreprocess, VersionMacroFollowsVersionDirective)
{
    // piglit glsl-1.20/compiler/version-macro.frag.
    PP(r, {"#version 120\n#if __VERSION__ != 120\n#error wrong\n#endif\nint v = __VERSION__;"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n\nint v = 120;");
    EXPECT_TRUE(r.out.version_explicit);
    EXPECT_EQ(r.out.version, 120);
    EXPECT_EQ(r.out.version_out_line, 1);
}

TEST(GlslPreprocess, PredefinedMacrosAreDefined)
{
    // piglit glsl-1.10/compiler/version-macro.frag: `defined __VERSION__`.
    PP(r, {"#if defined __LINE__ && defined(__FILE__) && defined __VERSION__\nyes\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\nyes\n");
}

TEST(GlslPreprocess, GlEsIsNotDefinedOnDesktop)
{
    PP(r, {"#ifdef GL_ES\nes\n#else\ndesktop\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\n\ndesktop\n");
}

TEST(GlslPreprocess, ExtensionMacrosComeFromTheOptions)
{
    Opts o;
    o.extensions = {"GL_ARB_texture_rectangle", "GL_ARB_draw_buffers"};
    PP(r, {"GL_ARB_texture_rectangle GL_ARB_draw_buffers GL_EXT_gpu_shader4"}, o);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "1 1 GL_EXT_gpu_shader4");
    PP(none, {"#ifdef GL_ARB_texture_rectangle\nyes\n#endif"});
    EXPECT_EQ(none.text(), "\n\n");
}

// ---- conditionals ----

TEST(GlslPreprocess, IfdefIfndefElseEndif)
{
    PP(r, {"#define A\n#ifdef A\na\n#else\nnot a\n#endif\n#ifndef A\nb\n#else\nnot b\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\na\n\n\n\n\n\n\nnot b\n");
}

TEST(GlslPreprocess, IfElifChain)
{
    PP(r, {"#if 0\nzero\n#elif 1 + 1 == 2\ntwo\n#elif 1\nnot reached\n#else\nelse\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\n\ntwo\n\n\n\n\n");
}

TEST(GlslPreprocess, NestedConditionalsInSkippedGroupsOnlyNest)
{
    // C99 6.10.1p6: nothing in a skipped group is evaluated, not even an
    // #elif without expression or an unknown directive.
    PP(r, {"#if 0\n#if 1/0\n#elif\n#endif\n#foo\n#error no\n#define A(\n#else\nyes\n#endif"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n\n\n\n\n\nyes\n");
}

TEST(GlslPreprocess, ElifWithoutExpressionOnlyWhenEvaluated)
{
    // piglit glsl2/glsl-pp-elif-no-expression-2.frag (fails) and -1 (passes).
    PP(evaluated, {"#if 0\n#elif\n#endif"});
    EXPECT_FALSE(evaluated.ok);
    EXPECT_EQ(evaluated.log_text(), "0:2(6): preprocessor error: #elif with no expression\n");
    PP(skipped, {"#if 1\n#elif\n#endif"});
    EXPECT_TRUE(skipped.ok);
}

TEST(GlslPreprocess, UndefinedIdentifierInIfIsZero)
{
    // C99 6.10.1p4, as GLSL 4.30 says and Mesa does for every version.
    PP(r, {"#if UNDEFINED\nno\n#elif !UNDEFINED\nyes\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\n\nyes\n");
}

TEST(GlslPreprocess, DefinedWithMacroExpansion)
{
    PP(r, {"#define A\n#define IS_A defined(A)\n#if IS_A && !defined B && defined ( A )\nyes\n#endif"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\nyes\n");
}

TEST(GlslPreprocess, IfExpressionOperatorsAndPrecedence)
{
    PP(r, {"#if (1 + 2 * 3 == 7) && (-1 < 0) && (~0 == -1) && (1 << 4 == 16) && (17 % 5 == 2) && "
           "(6 / 4 == 1) && ((5 & 3) == 1) && ((5 | 3) == 7) && ((5 ^ 3) == 6) && (0x10 == 16) && "
           "(010 == 8) && (!0 == 1) && (2 >= 2) && (3 > 2) && (2 <= 3) && (1 != 2) && (0 || 1) && "
           "(-8 >> 1 == -4) && (+3 == 3)\nyes\n#endif"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\nyes\n");
}

TEST(GlslPreprocess, DivisionByZeroInIfIsAnError)
{
    // piglit glsl-1.10/preprocessor/divide-by-zero.vert, modulus-by-zero.vert.
    PP(r, {"#if 1 / 0\n#endif\n#if 1 % 0\n#endif\n#if 0 && 1 / 0\n#endif\n#if 1 || 1 % 0\n#endif"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(7): preprocessor error: division by zero in preprocessor expression\n"
              "0:3(7): preprocessor error: modulus by zero in preprocessor expression\n");
}

TEST(GlslPreprocess, BadIfExpressions)
{
    PP(r, {"#if\n#endif\n#if 1 +\n#endif\n#if 1.0\n#endif\n#if (1\n#endif\n#if 1 2\n#endif\n#if 1 ? 2 : 3\n#endif\n"
           "#if defined\n#endif"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(4): preprocessor error: #if with no expression\n"
              "0:3(8): preprocessor error: expected an expression before the end of the line\n"
              "0:5(5): preprocessor error: invalid integer constant `1.0' in preprocessor expression\n"
              "0:7(7): preprocessor error: expected `)' in preprocessor expression\n"
              "0:9(7): preprocessor error: syntax error at `2' in #if expression\n"
              "0:11(7): preprocessor error: syntax error at `?' in #if expression\n"
              "0:13(5): preprocessor error: `defined' without a macro name\n");
}

TEST(GlslPreprocess, IntegerConstantsInIf)
{
    // 64-bit arithmetic wraps instead of being undefined; a constant that
    // does not fit is an error (C99 6.4.4.1p5).
    PP(r, {"#if 0x7fffffffffffffff + 1 < 0 && 18446744073709551615 == -1 && -9223372036854775807 - 1 < 0\nyes\n"
           "#endif\n#if 18446744073709551616\n#endif"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.text(), "\nyes\n\n\n");
    EXPECT_EQ(r.log_text(),
              "0:4(5): preprocessor error: invalid integer constant `18446744073709551616' in preprocessor "
              "expression\n");
}

TEST(GlslPreprocess, UnbalancedConditionals)
{
    PP(r, {"#else\n#endif\n#elif 1\n#if 1\n#else\n#else\n#elif 1\n#endif\n#ifdef\n#endif\n#if 1\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(2): preprocessor error: #else without #if\n"
              "0:2(2): preprocessor error: #endif without #if\n"
              "0:3(2): preprocessor error: #elif without #if\n"
              "0:6(2): preprocessor error: #else after #else\n"
              "0:7(2): preprocessor error: #elif after #else\n"
              "0:9(7): preprocessor error: #ifdef needs a macro name\n"
              "0:11(1): preprocessor error: unterminated #if\n");
}

// ---- function-like macros ----

TEST(GlslPreprocess, FunctionLikeMacroWithArguments)
{
    PP(r, {"#define MAD(a, b, c) ((a) * (b) + (c))\nfloat x = MAD(1.0, f(2.0, 3.0), (4.0, 5.0));"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\nfloat x = ((1.0) * (f(2.0, 3.0)) + ((4.0, 5.0)));");
}

TEST(GlslPreprocess, FunctionLikeNameWithoutParenthesisIsNotAnInvocation)
{
    PP(r, {"#define f(x) x\n#define g (y)\nf + f (1) + g"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\nf + 1 + (y)");
}

TEST(GlslPreprocess, ArgumentsAreExpandedFirstAndRecursionStops)
{
    // C99 6.10.3.1 and 6.10.3.4: f's own name in its expansion stays.
    PP(r, {"#define f(x) (x + f(x))\n#define N 2\n#define g f\nf(N) g(1)"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n(2 + f(2)) (1 + f(1))");
}

TEST(GlslPreprocess, NestedInvocations)
{
    PP(r, {"#define SQ(x) ((x) * (x))\n#define ADD(a, b) (a + b)\nSQ(ADD(SQ(1), 2))"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n(((((1) * (1)) + 2)) * ((((1) * (1)) + 2)))");
}

TEST(GlslPreprocess, InvocationOverSeveralLines)
{
    // preprocess.h: expanded on its first line, then the lines it spanned.
    PP(r, {"#define ADD(a, b) (a + b)\nx = ADD(1,\n  2\n);\ny = __LINE__;"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\nx = (1 + 2);\n\n\ny = 5;");
    EXPECT_EQ(r.out.line_count, 5);
}

TEST(GlslPreprocess, ArgumentsMayStartOnALaterLine)
{
    // C99 6.10.3p10 (new-line is white space in an invocation), as Mesa:
    // the name ends line 2, the '(' opens line 4. Line 5 starts with no
    // '(', so it stays where it is.
    PP(r, {"#define f(x) [x]\nf\n\n(1) + f\n+ 2\nf\n#define X\n(3)"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n[1] + f\n\n\n+ 2\nf\n\n(3)");
}

TEST(GlslPreprocess, EmptyArgumentsAndZeroParameters)
{
    PP(r, {"#define Z() zero\n#define ONE(a) [a]\n#define TWO(a, b) [a|b]\nZ() ONE() TWO(,) TWO(1,)"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\nzero [] [|] [1|]");
}

TEST(GlslPreprocess, WrongArgumentCountIsAnError)
{
    PP(r, {"#define TWO(a, b) a b\nTWO(1)\nTWO(1, 2, 3)\n#define Z() z\nZ(1)"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:2(1): preprocessor error: macro `TWO' takes 2 arguments, 1 given\n"
              "0:3(1): preprocessor error: macro `TWO' takes 2 arguments, 3 given\n"
              "0:5(1): preprocessor error: macro `Z' takes 0 arguments, 1 given\n");
}

TEST(GlslPreprocess, UnterminatedInvocationIsAnError)
{
    PP(r, {"#define F(a) a\nF(1,\n#define X\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:2(1): preprocessor error: unterminated argument list of macro `F'\n");
}

TEST(GlslPreprocess, BadParameterLists)
{
    PP(r, {"#define A(x, x) x\n#define B(x\n#define C(1) 1\n#define D(...) 1\n#define E(x y) 1\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(14): preprocessor error: duplicate macro parameter `x'\n"
              "0:2(12): preprocessor error: missing `)' in the parameter list of `B'\n"
              "0:3(11): preprocessor error: expected a parameter name, not `1'\n"
              "0:4(11): preprocessor error: variadic macros are not part of GLSL\n"
              "0:5(13): preprocessor error: expected `,' or `)' in the parameter list of `E'\n");
}

TEST(GlslPreprocess, StringificationAndPastingAreNotGlsl)
{
    // piglit glsl-1.10/compiler/preprocessor/stringification.frag fails,
    // stringification-in-unreachable-branch.frag passes.
    PP(r, {"#define S(a) #a\n#define P(a, b) a ## b\n#if 0\n#define T(a) #a\n#endif\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(14): preprocessor error: `#' (stringification) is not part of GLSL\n"
              "0:2(19): preprocessor error: `##' (token pasting) is not part of GLSL 1.10/1.20\n");
}

// ---- #error, #pragma, #extension, #version, #line ----

TEST(GlslPreprocess, ErrorDirective)
{
    PP(r, {"#if 1\n  #  error  this is  bad /* c */\n#endif\n#error\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:2(3): preprocessor error: #error this is  bad\n"
              "0:4(1): preprocessor error: #error\n");
}

TEST(GlslPreprocess, UnknownDirectiveIsAnError)
{
    PP(r, {"#include \"x\"\n#if 0\n#include \"y\"\n#endif\n# 33\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(2): preprocessor error: invalid directive #include\n"
              "0:5(3): preprocessor error: invalid directive #33\n");
}

TEST(GlslPreprocess, NullDirectiveIsAllowed)
{
    PP(r, {"#\n  #  \nx"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.text(), "\n\nx");
}

TEST(GlslPreprocess, PragmasAreReportedNotExpanded)
{
    PP(r, {"#define on off\n#pragma debug(on)\n#pragma optimize(off)\n#pragma STDGL invariant(all)\n"
           "#pragma something else\n"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n\n\n");
    ASSERT_EQ(r.out.pragma_count, 4);
    EXPECT_EQ(r.out.pragmas[0].kind, SGL_GLSL_PRAGMA_DEBUG);
    EXPECT_EQ(r.out.pragmas[0].out_line, 2);
    EXPECT_EQ(r.out.pragmas[1].kind, SGL_GLSL_PRAGMA_OPTIMIZE);
    EXPECT_EQ(r.out.pragmas[2].kind, SGL_GLSL_PRAGMA_INVARIANT_ALL);
    EXPECT_EQ(r.out.pragmas[3].kind, SGL_GLSL_PRAGMA_OTHER);
    EXPECT_EQ(r.out.pragmas[3].out_line, 5);
}

TEST(GlslPreprocess, ExtensionDirectives)
{
    Opts o;
    o.extensions = {"GL_ARB_texture_rectangle"};
    o.stage = SGL_GLSL_STAGE_FRAGMENT;
    PP(r, {"#extension GL_ARB_texture_rectangle : require\n#extension all : warn\n#extension all : disable\n"
           "#extension GL_FOO_bar : enable\n#extension GL_FOO_bar : warn\n#extension GL_FOO_bar : disable\n"},
       o);
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.log_text(),
              "0:4(12): preprocessor warning: extension `GL_FOO_bar' unsupported in fragment shader\n"
              "0:5(12): preprocessor warning: extension `GL_FOO_bar' unsupported in fragment shader\n"
              "0:6(12): preprocessor warning: extension `GL_FOO_bar' unsupported in fragment shader\n");
    ASSERT_EQ(r.out.extension_count, 6);
    EXPECT_STREQ(r.out.extensions[0].name, "GL_ARB_texture_rectangle");
    EXPECT_EQ(r.out.extensions[0].behavior, SGL_GLSL_EXT_REQUIRE);
    EXPECT_EQ(r.out.extensions[0].out_line, 1);
    EXPECT_STREQ(r.out.extensions[1].name, "all");
    EXPECT_EQ(r.out.extensions[1].behavior, SGL_GLSL_EXT_WARN);
    EXPECT_EQ(r.out.extensions[2].behavior, SGL_GLSL_EXT_DISABLE);
    EXPECT_EQ(r.out.extensions[3].behavior, SGL_GLSL_EXT_ENABLE);
}

TEST(GlslPreprocess, BadExtensionDirectives)
{
    // piglit bogus-extension-test.frag (require of an unknown extension),
    // extension-macro-expansion.vert (no expansion), extension-semicolon.frag.
    PP(r, {"#extension GL_FOO_bar : require\n#define FOO disable\n#extension all : FOO\n"
           "#extension all : enable\n#extension all : require\n#extension GL_X : enable;\n#extension\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(12): preprocessor error: extension `GL_FOO_bar' unsupported in vertex shader\n"
              "0:3(18): preprocessor error: unknown #extension behavior `FOO' (require, enable, warn or disable)\n"
              "0:4(18): preprocessor error: `enable' cannot be used with #extension all\n"
              "0:5(18): preprocessor error: `require' cannot be used with #extension all\n"
              "0:6(1): preprocessor error: #extension must be `#extension name : behavior'\n"
              "0:7(1): preprocessor error: #extension must be `#extension name : behavior'\n");
    EXPECT_EQ(r.out.extension_count, 0);
}

TEST(GlslPreprocess, VersionDirective)
{
    PP(r, {"/* comment */\n  // another\n #version 110\nint x;"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_TRUE(r.out.version_explicit);
    EXPECT_EQ(r.out.version, 110);
    EXPECT_EQ(r.out.version_out_line, 3);
    // Lines left with nothing but blanks come out empty.
    EXPECT_EQ(r.text(), "\n\n\nint x;");
}

TEST(GlslPreprocess, VersionMustComeFirst)
{
    PP(r, {"int x;\n#version 110\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:2(2): preprocessor error: #version must come before anything else in the shader\n");
    PP(twice, {"#version 110\n#version 110\n"});
    EXPECT_FALSE(twice.ok);
    PP(after_define, {"#define A\n#version 110\n"});
    EXPECT_FALSE(after_define.ok);
}

TEST(GlslPreprocess, OnlySupportedVersionsAreAccepted)
{
    // piglit glsl-1.10/compiler/invalid-version-es.vert, version-0,
    // version-4294967295, version-18446744073709551615.
    PP(es, {"#version 100\n"});
    EXPECT_EQ(es.log_text(),
              "0:1(10): preprocessor error: GLSL ES 1.00 is not supported; supported versions are 1.10 and 1.20\n");
    // An OpenGL ES 2.0 context's shaders: GLSL ES 1.00 only, the default
    // too, with GL_ES defined (GLSL ES 1.00 §3.4).
    Opts es_opts;
    es_opts.es = true;
    PP(es100, {"#version 100\n#if GL_ES == 1 && __VERSION__ == 100\nyes\n#endif\n"}, es_opts);
    EXPECT_TRUE(es100.ok) << es100.log_text();
    EXPECT_EQ(es100.out.version, 100);
    EXPECT_NE(es100.text().find("yes"), std::string::npos);
    PP(es_default, {"void main() {}\n"}, es_opts);
    EXPECT_EQ(es_default.out.version, 100);
    PP(es120, {"#version 120\n"}, es_opts);
    EXPECT_EQ(es120.log_text(), "0:1(10): preprocessor error: GLSL 120 is not supported; the supported version is "
                                "GLSL ES 1.00 (100)\n");
    PP(desktop_gl_es, {"#ifdef GL_ES\nyes\n#endif\n"});
    EXPECT_EQ(desktop_gl_es.text().find("yes"), std::string::npos);
    PP(v130, {"#version 130\n"});
    EXPECT_EQ(v130.log_text(),
              "0:1(10): preprocessor error: GLSL 130 is not supported; supported versions are 1.10 and 1.20\n");
    Opts o110;
    o110.max_version = 110;
    PP(v120, {"#version 120\n"}, o110);
    EXPECT_FALSE(v120.ok);
    for (const char *bad : {"#version 0\n", "#version 4294967295\n", "#version 18446744073709551615\n",
                            "#version\n", "#version 1.10\n", "#version 110 core\n", "#version 120 es\n",
                            "#version 0110\n", "#version 18446744073709551726\n"}) {
        PP(r, {bad});
        EXPECT_FALSE(r.ok) << bad;
        EXPECT_EQ(r.out.version, 110) << bad;
    }
}

TEST(GlslPreprocess, LineDirectiveSetsTheNextLine)
{
    // GLSL 1.10/1.20 §3.3: after "#line line" the next line is line + 1.
    PP(r, {"a\n#line 10\nb __LINE__\n#line 20 3\nc __LINE__ __FILE__\nd"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "a\n\nb 11\n\nc 21 3\nd");
    EXPECT_EQ(origin(r, 1), "0:1");
    EXPECT_EQ(origin(r, 2), "0:2");
    EXPECT_EQ(origin(r, 3), "0:11");
    EXPECT_EQ(origin(r, 4), "0:12");
    EXPECT_EQ(origin(r, 5), "3:21");
    EXPECT_EQ(origin(r, 6), "3:22");
}

TEST(GlslPreprocess, LineDirectiveTakesExpressionsAndMacros)
{
    PP(r, {"#define BASE 100\n#line BASE + 1 (2 * 2)\nx"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(origin(r, 3), "4:102");
}

TEST(GlslPreprocess, ErrorsReportTheLineDirectivesNumbers)
{
    PP(r, {"#line 41 7\n#error here\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "7:42(1): preprocessor error: #error here\n");
}

TEST(GlslPreprocess, BadLineDirectives)
{
    PP(r, {"#line\n#line x\n#line 1 2 3\n#line -1\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(6): preprocessor error: #line needs a line number\n"
              "0:2(7): preprocessor error: `x' is not an integer constant in #line\n"
              "0:3(11): preprocessor error: unexpected `3' in #line\n"
              "0:4(7): preprocessor error: #line line -1 is out of range\n");
}

TEST(GlslPreprocess, LineMacroInAReplacementIsTheInvocationsLine)
{
    PP(r, {"#define HERE __LINE__\n#define AT(x) x __LINE__\n\nHERE AT(\n__LINE__)"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\n\n4 5 4\n");
    EXPECT_EQ(origin(r, 4), "0:4");
    EXPECT_EQ(origin(r, 5), "0:5");
}

TEST(GlslPreprocess, CarriageReturnsAreBlanks)
{
    PP(r, {"#define A 1\r\n#if A\r\nint a = A;\r\n#endif\r\nint b; \\\r\nint c;\r\n"});
    EXPECT_TRUE(r.ok) << r.log_text();
    EXPECT_EQ(r.text(), "\n\nint a = 1;\n\nint b; int c;\r\n\n");
}

TEST(GlslPreprocess, FunctionLikeMacroInIf)
{
    PP(r, {"#define F(x) (x * 2)\n#define EMPTY\n#if F(3) == 6\nyes\n#endif\n#if EMPTY\n#endif"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.text(), "\n\n\nyes\n\n\n");
    EXPECT_EQ(r.log_text(), "0:6(10): preprocessor error: expected an expression before the end of the line\n");
}

TEST(GlslPreprocess, ExtraTokensAfterConditionalDirectivesAreWarnings)
{
    PP(r, {"#ifdef A B\n#else C\n#endif D\n#undef A B\n#if 1\n#else E\n#endif\n#if 0\n#if 1\n#else F\n#endif G\n#endif"});
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.log_text(),
              "0:1(10): preprocessor warning: extra tokens after #ifdef\n"
              "0:2(7): preprocessor warning: extra tokens after #else\n"
              "0:3(8): preprocessor warning: extra tokens after #endif\n"
              "0:4(10): preprocessor warning: extra tokens after #undef A\n"
              "0:6(7): preprocessor warning: extra tokens after #else\n");
}

// ---- limits ----

TEST(GlslPreprocess, ExponentialExpansionIsBounded)
{
    std::string src = "#define A0 x x\n";
    for (int i = 1; i < 40; i++)
        src += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" + std::to_string(i - 1) + "\n";
    src += "A39\nA39\nA39\nint after;\n";
    PP(r, {src});
    EXPECT_FALSE(r.ok);
    // One error: the run stops there.
    EXPECT_EQ(r.log_text(),
              "0:41(1): preprocessor error: macro expansion too large (the preprocessor's limit of token steps is "
              "reached)\n");
    EXPECT_EQ(r.out.text, nullptr);
}

TEST(GlslPreprocess, LongShaderWithoutMacrosIsNotLimited)
{
    // The work bound grows with the source: 1.5 million tokens of plain
    // text are fine.
    std::string line;
    for (int i = 0; i < 1000; i++)
        line += "a+";
    std::string src;
    for (int i = 0; i < 750; i++)
        src += line + "\n";
    PP(r, {src});
    EXPECT_TRUE(r.ok) << r.log_text().substr(0, 200);
    EXPECT_EQ(r.text(), src);
}

TEST(GlslPreprocess, ExpandedTextIsBounded)
{
    std::string src = "#define A " + std::string(4096, 'x') + "\n#define B A A A A A A A A\n#define C B B B B B B B B\n"
                      "#define D C C C C C C C C\n#define E D D D D D D D D\n#define F E E E E E E E E\nF\n";
    PP(r, {src});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:7(1): preprocessor error: the expanded shader is larger than 67108864 bytes\n");
    EXPECT_EQ(r.out.text, nullptr);
}

TEST(GlslPreprocess, DeeplyNestedArgumentsAreBounded)
{
    std::string src = "#define F(x) x\n";
    for (int i = 0; i < 1000; i++)
        src += "F(";
    for (int i = 0; i < 1000; i++)
        src += ")";
    PP(r, {src});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.log_text().find("nested too deeply"), std::string::npos) << r.log_text();
    std::string ok_src = "#define F(x) x\n";
    for (int i = 0; i < 50; i++)
        ok_src += "F(";
    ok_src += "1";
    for (int i = 0; i < 50; i++)
        ok_src += ")";
    PP(fine, {ok_src});
    EXPECT_TRUE(fine.ok) << fine.log_text();
    EXPECT_EQ(fine.text(), "\n1");
}

TEST(GlslPreprocess, LongMacroChainsAreBounded)
{
    // Each link makes the hide set one longer; looking through them counts
    // as work, so 20,000 links end in an error instead of 2 * 10^8 steps.
    std::string src;
    for (int i = 0; i < 20000; i++)
        src += "#define A" + std::to_string(i) + " A" + std::to_string(i + 1) + "\n";
    PP(chain, {src + "A0\n"});
    EXPECT_FALSE(chain.ok);
    EXPECT_NE(chain.log_text().find("macro expansion too large"), std::string::npos);
    // 200 links are nothing.
    PP(short_chain, {src + "A19800\n"});
    EXPECT_TRUE(short_chain.ok) << short_chain.log_text();
    EXPECT_EQ(short_chain.text().substr(short_chain.text().size() - 7), "A20000\n");
}

TEST(GlslPreprocess, MacroParametersAreBounded)
{
    std::string params;
    for (int i = 0; i < 1025; i++)
        params += (i ? ",p" : "p") + std::to_string(i);
    PP(r, {"#define F(" + params + ") p0\n"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:1(5045): preprocessor error: more than 1024 macro parameters\n");
}

TEST(GlslPreprocess, DeeplyNestedIfExpressionIsBounded)
{
    std::string src = "#if " + std::string(100000, '(') + "1" + std::string(100000, ')') + "\n#endif\n";
    PP(r, {src});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.log_text(), "0:1(261): preprocessor error: expression nested too deeply\n");
}

} // namespace
