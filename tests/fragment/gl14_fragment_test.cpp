// GL 1.4 fragment-side features and the known differences of issue 11,
// through the public API on an OSMesa context (softgl_internal). The
// expected values are the spec's (GL 2.1 3.3, 4.1.5, 4.1.8, 4.2.1, 5.2) and,
// where the spec leaves a choice, what Mesa llvmpipe answered to the same
// calls (noted at each).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <string>
#include <vector>

extern "C" {
#include "state/context.h"
}

namespace {

constexpr int N = 32;

struct Frag14 : ::testing::Test {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buf = std::vector<unsigned char>(N * N * 4);
    void SetUp() override
    {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        ASSERT_TRUE(ctx);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, N, N));
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, N, 0, N, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    void TearDown() override { OSMesaDestroyContext(ctx); }
    const unsigned char *px(int x, int y) const { return &buf[(size_t(y) * N + size_t(x)) * 4]; }
    static std::vector<GLfloat> getf(GLenum pname, int n)
    {
        std::vector<GLfloat> v(16, -99.0f);
        glGetFloatv(pname, v.data());
        v.resize(size_t(n));
        return v;
    }
    static GLint geti(GLenum pname)
    {
        GLint v[4] = {-99, -99, -99, -99};
        glGetIntegerv(pname, v);
        return v[0];
    }
    // A w x w block of pixels drawn around (x, y)? Counts lit pixels in row y.
    int lit_in_row(int y) const
    {
        int n = 0;
        for (int x = 0; x < N; x++) n += px(x, y)[0] != 0;
        return n;
    }
    void point_at(float x, float y)
    {
        glBegin(GL_POINTS);
        glVertex2f(x, y);
        glEnd();
        glFinish();
    }
};

using V = std::vector<GLfloat>;

// ---- point parameters (spec 3.3, table 6.12) ----

TEST_F(Frag14, PointParametersInitialValues)
{
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({0.0f}));
    EXPECT_EQ(getf(GL_POINT_SIZE_MAX, 1), V({255.0f}));  // the largest supported size (llvmpipe: 255 too)
    EXPECT_EQ(getf(GL_POINT_FADE_THRESHOLD_SIZE, 1), V({1.0f}));
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({1.0f, 0.0f, 0.0f}));
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Frag14, PointParameterEveryForm)
{
    glPointParameterf(GL_POINT_SIZE_MIN, 2.5f);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    const GLfloat fade = 3.0f;
    glPointParameterfv(GL_POINT_FADE_THRESHOLD_SIZE, &fade);
    const GLint att[3] = {1, 2, 3};
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, att);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({2.5f}));
    EXPECT_EQ(getf(GL_POINT_SIZE_MAX, 1), V({9.0f}));
    EXPECT_EQ(getf(GL_POINT_FADE_THRESHOLD_SIZE, 1), V({3.0f}));
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({1.0f, 2.0f, 3.0f}));
    const GLfloat attf[3] = {-1.0f, 0.5f, 0.25f};  // coefficients are not range-checked
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attf);
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({-1.0f, 0.5f, 0.25f}));
    // The scalar form with the vector name sets (param, 0, 0), as llvmpipe.
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0f);
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({2.0f, 0.0f, 0.0f}));
    // min > max is allowed.
    glPointParameterf(GL_POINT_SIZE_MIN, 20.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(geti(GL_POINT_SIZE_MIN), 20);
}

TEST_F(Frag14, PointParameterErrorsChangeNothing)
{
    const GLenum sizes[] = {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE};
    for (GLenum p : sizes) {
        V before = getf(p, 1);
        glPointParameterf(p, -0.5f);
        EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE) << p;
        glPointParameteri(p, -1);
        EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE) << p;
        EXPECT_EQ(getf(p, 1), before) << p;
    }
    glPointParameterf(GL_POINT_SIZE, 2.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    const GLfloat v[3] = {4, 4, 4};
    glPointParameterfv(GL_FOG, v);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    // POINT_SPRITE_COORD_ORIGIN (GL 2.0 3.3.1) takes LOWER_LEFT or UPPER_LEFT only.
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_FRONT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 4.0f);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({0.0f}));
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({1.0f, 0.0f, 0.0f}));
}

TEST_F(Frag14, PointParametersArePointBitState)
{
    glPushAttrib(GL_POINT_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 3.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 7.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 5.0f);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 4.0f);
    glPopAttrib();
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({0.0f}));
    EXPECT_EQ(getf(GL_POINT_SIZE_MAX, 1), V({255.0f}));
    EXPECT_EQ(getf(GL_POINT_FADE_THRESHOLD_SIZE, 1), V({1.0f}));
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({1.0f, 0.0f, 0.0f}));
    // ... and not of another group.
    glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 5.0f);
    glPopAttrib();
    EXPECT_EQ(getf(GL_POINT_FADE_THRESHOLD_SIZE, 1), V({5.0f}));
}

TEST_F(Frag14, PointParametersCompileIntoLists)
{
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPointParameterf(GL_POINT_SIZE_MIN, 6.0f);
    const GLfloat att[3] = {0.0f, 0.0f, 2.0f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glEndList();
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({0.0f}));  // compiled, not executed
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({1.0f, 0.0f, 0.0f}));
    glCallList(l);
    EXPECT_EQ(getf(GL_POINT_SIZE_MIN, 1), V({6.0f}));
    EXPECT_EQ(getf(GL_POINT_DISTANCE_ATTENUATION, 3), V({0.0f, 0.0f, 2.0f}));
    glDeleteLists(l, 1);
}

TEST_F(Frag14, PointSizeClampedToMinAndMax)
{
    glColor3f(1, 1, 1);
    glPointSize(1.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0f);
    point_at(16.5f, 16.5f);
    EXPECT_EQ(lit_in_row(16), 5);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointSize(9.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0f);
    point_at(16.5f, 16.5f);
    EXPECT_EQ(lit_in_row(16), 3);
    // min above max: max wins (min is applied first), as llvmpipe.
    glClear(GL_COLOR_BUFFER_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 7.0f);
    point_at(16.5f, 16.5f);
    EXPECT_EQ(lit_in_row(16), 3);
}

// A non-integer size rounds to the nearest integer, halves down (as
// llvmpipe; tests/ref points_rounding compares the images).
TEST_F(Frag14, PointSizeRoundsHalvesDown)
{
    glColor3f(1, 1, 1);
    const struct {
        float size;
        int width;
    } cases[] = {{0.3f, 1}, {1.5f, 1}, {1.6f, 2}, {2.5f, 2}, {2.51f, 3}, {4.7f, 5}, {5.2f, 5}};
    for (const auto &c : cases) {
        glClear(GL_COLOR_BUFFER_BIT);
        glPointSize(c.size);
        point_at(16.3f, 16.3f);
        EXPECT_EQ(lit_in_row(16), c.width) << c.size;
    }
}

TEST_F(Frag14, PointSizeAttenuatesWithEyeDistance)
{
    glColor3f(1, 1, 1);
    glPointSize(8.0f);
    // size * 1/sqrt(a + b d + c d^2), d the eye distance: the point at eye
    // (0, 0, -3), window (16, 16), with c = 4/9: 8 / sqrt(4) = 4 pixels.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-16, 16, -16, 16, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    const GLfloat att[3] = {0.0f, 0.0f, 4.0f / 9.0f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, -3.0f);
    glEnd();
    glFinish();
    EXPECT_EQ(lit_in_row(16), 4);
    // Distance 1.5: 8 / sqrt(1) = 8.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, -1.5f);
    glEnd();
    glFinish();
    EXPECT_EQ(lit_in_row(16), 8);
    // Back to (1,0,0): the plain size again.
    glClear(GL_COLOR_BUFFER_BIT);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, -3.0f);
    glEnd();
    glFinish();
    EXPECT_EQ(lit_in_row(16), 8);
}

// glPointSize(NaN), glLineWidth(NaN): size <= 0 is the error, NaN is not
// (llvmpipe agrees); the NaN is stored and rasterizes as size 1.
TEST_F(Frag14, NaNPointSizeAndLineWidthAreNoError)
{
    glPointSize(NAN);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_TRUE(std::isnan(getf(GL_POINT_SIZE, 1)[0]));
    glLineWidth(NAN);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_TRUE(std::isnan(getf(GL_LINE_WIDTH, 1)[0]));
    glPointSize(0.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glLineWidth(-1.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glColor3f(1, 1, 1);
    point_at(16.5f, 16.5f);
    EXPECT_EQ(lit_in_row(16), 1);
}

// ---- blending (spec 4.1.8) ----

TEST_F(Frag14, BlendStateQueriesListsAndAttrib)
{
    EXPECT_EQ(geti(GL_BLEND_EQUATION), GL_FUNC_ADD);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_COLOR);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    glBlendColor(2.0f, -1.0f, 0.5f, 0.25f);  // clamped to [0,1]
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(geti(GL_BLEND_SRC_RGB), GL_CONSTANT_COLOR);
    EXPECT_EQ(geti(GL_BLEND_DST_RGB), GL_ONE_MINUS_CONSTANT_ALPHA);
    EXPECT_EQ(geti(GL_BLEND_SRC_ALPHA), GL_CONSTANT_ALPHA);
    EXPECT_EQ(geti(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_CONSTANT_COLOR);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_FUNC_REVERSE_SUBTRACT);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_ALPHA), GL_MAX);
    EXPECT_EQ(getf(GL_BLEND_COLOR, 4), V({1.0f, 0.0f, 0.5f, 0.25f}));
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_MIN);
    glBlendColor(0, 0, 0, 0);
    glPopAttrib();
    EXPECT_EQ(geti(GL_BLEND_SRC_RGB), GL_CONSTANT_COLOR);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_ALPHA), GL_MAX);
    EXPECT_EQ(getf(GL_BLEND_COLOR, 4), V({1.0f, 0.0f, 0.5f, 0.25f}));
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBlendEquationSeparate(GL_MIN, GL_FUNC_SUBTRACT);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ZERO);
    glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
    glEndList();
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_FUNC_REVERSE_SUBTRACT);
    glCallList(l);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_MIN);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_ALPHA), GL_FUNC_SUBTRACT);
    EXPECT_EQ(geti(GL_BLEND_DST_ALPHA), GL_ZERO);
    EXPECT_EQ(getf(GL_BLEND_COLOR, 4), V({0.5f, 0.5f, 0.5f, 0.5f}));
    // Errors change nothing.
    glBlendEquation(GL_LOGIC_OP);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA_SATURATE, GL_ONE, GL_ONE);  // a source factor only
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_MIN);
    EXPECT_EQ(geti(GL_BLEND_DST_RGB), GL_ONE);
}

TEST_F(Frag14, BlendEquationsOnPixels)
{
    struct Case {
        GLenum eq_rgb, eq_a;
        unsigned char expect[4];
    };
    // dst = (0.4, 0.8, 0.2, 0.6), src = (0.6, 0.2, 0.6, 0.2), factors ONE, ONE.
    const Case cases[] = {
        {GL_FUNC_ADD, GL_FUNC_ADD, {255, 255, 204, 204}},
        {GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, {51, 0, 102, 102}},
        {GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_SUBTRACT, {0, 153, 0, 0}},
        {GL_MIN, GL_MAX, {102, 51, 51, 153}},
        {GL_MAX, GL_MIN, {153, 204, 153, 51}},
    };
    for (const Case &c : cases) {
        glDisable(GL_BLEND);
        glClearColor(0.4f, 0.8f, 0.2f, 0.6f);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        glBlendEquationSeparate(c.eq_rgb, c.eq_a);
        glColor4f(0.6f, 0.2f, 0.6f, 0.2f);
        glRectf(0, 0, 4, 4);
        glFinish();
        for (int i = 0; i < 4; i++) EXPECT_NEAR(px(1, 1)[i], c.expect[i], 1) << c.eq_rgb << " channel " << i;
    }
}

TEST_F(Frag14, BlendFuncSeparateAndConstantColour)
{
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    // rgb = src * Cc + dst * (1 - Ac); alpha = src * Ac + dst * 0.
    glBlendColor(0.2f, 0.4f, 0.6f, 0.8f);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ZERO);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glRectf(0, 0, 4, 4);
    glFinish();
    const unsigned char *p = px(1, 1);
    EXPECT_NEAR(p[0], 255 * (0.2 + 0.5 * 0.2), 1);
    EXPECT_NEAR(p[1], 255 * (0.4 + 0.5 * 0.2), 1);
    EXPECT_NEAR(p[2], 255 * (0.6 + 0.5 * 0.2), 1);
    EXPECT_NEAR(p[3], 255 * 0.8, 1);
}

// The EXT names (EXT_blend_color, EXT_blend_minmax) are the same commands:
// same state, same errors, compiled into lists as the core ones.
TEST_F(Frag14, BlendExtAliases)
{
    glBlendColorEXT(0.5f, 0.25f, 2.0f, -1.0f);
    EXPECT_EQ(getf(GL_BLEND_COLOR, 4), V({0.5f, 0.25f, 1.0f, 0.0f}));
    glBlendEquationEXT(GL_MIN);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_MIN);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_ALPHA), GL_MIN);
    glBlendEquationEXT(GL_ZERO);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_MIN);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBlendEquationEXT(GL_FUNC_SUBTRACT);
    glBlendColorEXT(0, 0, 0, 1);
    glEndList();
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_MIN);
    glCallList(l);
    EXPECT_EQ(geti(GL_BLEND_EQUATION_RGB), GL_FUNC_SUBTRACT);
    EXPECT_EQ(getf(GL_BLEND_COLOR, 4), V({0.0f, 0.0f, 0.0f, 1.0f}));
    glDeleteLists(l, 1);
    // Found by name as well.
    EXPECT_NE(OSMesaGetProcAddress("glBlendColorEXT"), nullptr);
    EXPECT_NE(OSMesaGetProcAddress("glBlendEquationEXT"), nullptr);
    EXPECT_NE(OSMesaGetProcAddress("glPointParameterfv"), nullptr);
}

TEST_F(Frag14, ExtensionsAdvertised)
{
    const std::string ext = reinterpret_cast<const char *>(glGetString(GL_EXTENSIONS));
    for (const char *name : {"GL_EXT_blend_color ", "GL_EXT_stencil_wrap ", "GL_ARB_window_pos "})
        EXPECT_NE(ext.find(name), std::string::npos) << name;
}

// ---- stencil (spec 4.1.5) ----

TEST_F(Frag14, StencilWrapOperations)
{
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    glRectf(0, 0, 4, 4);  // 0 - 1 wraps to 255
    GLubyte s = 0;
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    EXPECT_EQ(s, 255);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glRectf(0, 0, 4, 4);  // 255 + 1 wraps to 0
    glRectf(0, 0, 2, 2);  // and 0 + 1 = 1 at (1,1)
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    EXPECT_EQ(s, 1);
    glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    EXPECT_EQ(s, 0);
    // GL_INCR/GL_DECR saturate instead.
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    glRectf(0, 0, 4, 4);
    glRectf(0, 0, 4, 4);
    glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    EXPECT_EQ(s, 0);
    glStencilOpSeparate(GL_BACK, GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP);
    EXPECT_EQ(geti(GL_STENCIL_BACK_FAIL), GL_INCR_WRAP);
    EXPECT_EQ(geti(GL_STENCIL_BACK_PASS_DEPTH_FAIL), GL_DECR_WRAP);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// The reference reads back clamped to [0, 2^s - 1]; masks keep the bits
// given, with the 8 bits of softgl's stencil buffer set initially; a mask
// above INT_MAX reads as INT_MAX through GetIntegerv. All as llvmpipe.
TEST_F(Frag14, StencilReferenceAndMaskQueries)
{
    EXPECT_EQ(geti(GL_STENCIL_VALUE_MASK), 255);
    EXPECT_EQ(geti(GL_STENCIL_WRITEMASK), 255);
    EXPECT_EQ(geti(GL_STENCIL_BACK_WRITEMASK), 255);
    glStencilFunc(GL_ALWAYS, 1000, ~0u);
    EXPECT_EQ(geti(GL_STENCIL_REF), 255);
    EXPECT_EQ(geti(GL_STENCIL_VALUE_MASK), INT_MAX);
    EXPECT_EQ(getf(GL_STENCIL_VALUE_MASK, 1)[0], 4294967295.0f);
    glStencilFuncSeparate(GL_BACK, GL_ALWAYS, -5, 0x1ff);
    EXPECT_EQ(geti(GL_STENCIL_BACK_REF), 0);
    EXPECT_EQ(geti(GL_STENCIL_BACK_VALUE_MASK), 0x1ff);
    glStencilMask(~0u);
    EXPECT_EQ(geti(GL_STENCIL_WRITEMASK), INT_MAX);
    // The stored reference is the one given: a push/pop keeps 1000.
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 3, 0xff);
    glPopAttrib();
    EXPECT_EQ(geti(GL_STENCIL_REF), 255);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Frag14, StencilReferenceWithoutStencilBuffer)
{
    std::vector<unsigned char> b(16 * 16 * 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    ASSERT_TRUE(c);
    ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 16, 16));
    glStencilFunc(GL_ALWAYS, 7, 0xff);
    EXPECT_EQ(geti(GL_STENCIL_REF), 0);  // s = 0: [0, 0]
    OSMesaDestroyContext(c);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, N, N));
}

// ---- glDrawBuffer(GL_NONE) (spec 4.2.1) ----

TEST_F(Frag14, DrawBufferNoneWritesNoColour)
{
    glDrawBuffer(GL_NONE);
    EXPECT_EQ(geti(GL_DRAW_BUFFER), GL_NONE);
    glColor3f(1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glRectf(0, 0, N, N);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte white[4] = {255, 255, 255, 255};
    glWindowPos2i(2, 2);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glFinish();
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) ASSERT_EQ(px(x, y)[0] | px(x, y)[1] | px(x, y)[2] | px(x, y)[3], 0) << x << "," << y;
    // Depth is still written: the rectangle (z = 0 -> 0.5) passed GL_LESS.
    GLfloat z = 1.0f;
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    EXPECT_NEAR(z, 0.5f, 1e-6);
    glDrawBuffer(GL_FRONT);
    glDisable(GL_DEPTH_TEST);
    glRectf(0, 0, 2, 2);
    glFinish();
    EXPECT_EQ(px(1, 1)[0], 255);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// ---- glRenderMode (spec 5.2) ----

TEST_F(Frag14, RenderModeSelectWithoutBufferIsAnErrorAndKeepsTheMode)
{
    glRenderMode(GL_SELECT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(geti(GL_RENDER_MODE), GL_RENDER);
    glRenderMode(GL_FEEDBACK);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(geti(GL_RENDER_MODE), GL_RENDER);
    GLuint sel[8];
    glSelectBuffer(8, sel);
    glRenderMode(GL_SELECT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(geti(GL_RENDER_MODE), GL_SELECT);
    glRenderMode(GL_RENDER);
}

// glRasterPos with a NaN coordinate: spec 2.13 makes the position valid
// only when the point lies in the clip volume, and a NaN lies in none, so
// softgl marks it invalid (llvmpipe keeps it valid with NaN coordinates: a
// deliberate difference, so glBitmap/glDrawPixels never see a NaN position).
// glWindowPos takes no clip test: valid, the NaN kept, as llvmpipe.
TEST_F(Frag14, RasterPosWithNaNIsInvalid)
{
    glRasterPos4f(NAN, 0.0f, 0.0f, 1.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(geti(GL_CURRENT_RASTER_POSITION_VALID), GL_FALSE);
    glRasterPos2f(1.0f, 1.0f);
    EXPECT_EQ(geti(GL_CURRENT_RASTER_POSITION_VALID), GL_TRUE);
    glRasterPos4f(0.0f, 0.0f, 0.0f, NAN);
    EXPECT_EQ(geti(GL_CURRENT_RASTER_POSITION_VALID), GL_FALSE);
    glWindowPos3f(NAN, 3.0f, 0.5f);
    EXPECT_EQ(geti(GL_CURRENT_RASTER_POSITION_VALID), GL_TRUE);
    V p = getf(GL_CURRENT_RASTER_POSITION, 4);
    EXPECT_TRUE(std::isnan(p[0]));
    EXPECT_EQ(p[1], 3.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// ---- OSMesa edge cases (as Mesa's OSMesa answers) ----

TEST_F(Frag14, OSMesaUnknownNamesRaiseNoGLError)
{
    OSMesaPixelStore(0x1234, 5);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint v = -7;
    OSMesaGetIntegerv(0x1234, &v);
    EXPECT_EQ(v, -7);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);  // a known name with a bad value still is an error
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
}

TEST_F(Frag14, OSMesaNegativeBufferSizesCreateNoContext)
{
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, -1, 8, 0, nullptr), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 24, -1, 0, nullptr), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, -16, nullptr), nullptr);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    EXPECT_NE(c, nullptr);
    OSMesaDestroyContext(c);
}

}  // namespace

// GL 2.1 spec 3.9 (EXT_secondary_color's COLOR_SUM): without lighting the
// secondary colour is added only while GL_COLOR_SUM is enabled; the enable
// is fog-group and enable-group state (table 6.14). piglit draw-batch.
TEST_F(Frag14, ColorSumAddsTheSecondaryColourWithoutLighting)
{
    auto quad = [] {
        glColor3f(0.5f, 0.0f, 0.0f);
        glSecondaryColor3f(0.0f, 0.25f, 0.0f);
        glRectf(0, 0, N, N);
    };
    EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
    quad();
    glFinish();
    EXPECT_EQ(px(5, 5)[1], 0) << "no sum while disabled";
    glEnable(GL_COLOR_SUM);
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM));
    quad();
    glFinish();
    EXPECT_NEAR(px(5, 5)[0], 128, 1);
    EXPECT_NEAR(px(5, 5)[1], 64, 1);
    glPushAttrib(GL_FOG_BIT);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM)) << "restored by GL_FOG_BIT";
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM)) << "restored by GL_ENABLE_BIT";
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}
