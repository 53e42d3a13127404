// Multisample rendering (GL_ARB_multisample, GL 2.1 spec 3.2.1, 3.3.3,
// 3.4.4, 3.5.6, 4.1.3, 4.2.3, 4.3.2) through softgl's EGL, headless: a
// pbuffer of a config with EGL_SAMPLE_BUFFERS 1 and EGL_SAMPLES 4, read
// back with glReadPixels (the resolve). The program is linked the ordinary
// way against the system's libEGL.so.1 and libGL.so.1 and runs with
// softgl's build/lib first on LD_LIBRARY_PATH; without it, the same
// program runs on Mesa's llvmpipe, which is how the expected values
// (sample positions, resolve rounding, coverage masks) were measured.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <vector>

namespace {

const int W = 16, H = 16;

struct Multisample : ::testing::Test {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLSurface surf = EGL_NO_SURFACE;
    EGLContext ctx = EGL_NO_CONTEXT;
    void SetUp() override { make(4); }
    void make(int samples)
    {
        dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        ASSERT_NE(dpy, EGL_NO_DISPLAY);
        ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
        const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                  EGL_DEPTH_SIZE, 24, EGL_SAMPLE_BUFFERS, samples ? 1 : 0, EGL_SAMPLES, samples,
                                  EGL_NONE};
        EGLConfig config = nullptr;
        EGLint n = 0;
        ASSERT_TRUE(eglChooseConfig(dpy, attribs, &config, 1, &n));
        ASSERT_EQ(n, 1);
        EGLint sb = -1, s = -1;
        eglGetConfigAttrib(dpy, config, EGL_SAMPLE_BUFFERS, &sb);
        eglGetConfigAttrib(dpy, config, EGL_SAMPLES, &s);
        EXPECT_EQ(sb, samples ? 1 : 0);
        EXPECT_EQ(s, samples);
        ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
        const EGLint pa[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
        surf = eglCreatePbufferSurface(dpy, config, pa);
        ASSERT_NE(surf, EGL_NO_SURFACE);
        ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
        ASSERT_NE(ctx, EGL_NO_CONTEXT);
        ASSERT_TRUE(eglMakeCurrent(dpy, surf, surf, ctx));
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1); // one unit = one pixel, window coordinates
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    void TearDown() override
    {
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (ctx != EGL_NO_CONTEXT) eglDestroyContext(dpy, ctx);
        if (surf != EGL_NO_SURFACE) eglDestroySurface(dpy, surf);
        eglTerminate(dpy);
    }
};

std::vector<unsigned char> pixel(int x, int y)
{
    std::vector<unsigned char> p(4);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
}

int red(int x, int y) { return pixel(x, y)[0]; }

void rect(float x0, float y0, float x1, float y1, float z = 0.0f)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

TEST_F(Multisample, QueriesAndState)
{
    GLint sb = -1, s = -1;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &sb);
    glGetIntegerv(GL_SAMPLES, &s);
    EXPECT_EQ(sb, 1);
    EXPECT_EQ(s, 4);
    EXPECT_TRUE(glIsEnabled(GL_MULTISAMPLE));
    EXPECT_FALSE(glIsEnabled(GL_SAMPLE_COVERAGE));
    GLfloat v = -1;
    GLboolean inv = GL_TRUE;
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
    EXPECT_EQ(v, 1.0f);
    EXPECT_EQ(inv, GL_FALSE);
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glSampleCoverage(2.0f, GL_TRUE); // clamped to 1
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_MULTISAMPLE);
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    EXPECT_EQ(v, 1.0f);
    glSampleCoverage(0.25f, GL_TRUE);
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    EXPECT_EQ(v, 0.25f);
    glPopAttrib();
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
    EXPECT_EQ(v, 1.0f);
    EXPECT_EQ(inv, GL_FALSE);
    EXPECT_TRUE(glIsEnabled(GL_MULTISAMPLE));
    EXPECT_FALSE(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE));
    // Recorded in display lists (GL 2.1 spec 5.4 excludes it from nothing).
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glSampleCoverage(0.5f, GL_TRUE);
    glEndList();
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    EXPECT_EQ(v, 1.0f);
    glCallList(list);
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
    EXPECT_EQ(v, 0.5f);
    EXPECT_EQ(inv, GL_TRUE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

// Each rectangle covers one quarter of pixel (4, 4): exactly one of the
// four samples of the standard pattern lies in each quarter, so each
// resolves to a quarter of full red.
TEST_F(Multisample, OneSamplePerQuarter)
{
    glColor3f(1, 0, 0);
    const float q[4][2] = {{0, 0}, {0.5f, 0}, {0, 0.5f}, {0.5f, 0.5f}};
    for (int i = 0; i < 4; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        rect(4 + q[i][0], 4 + q[i][1], 4.5f + q[i][0], 4.5f + q[i][1]);
        EXPECT_EQ(red(4, 4), 64) << "quarter " << i;
    }
    // The left quarter column (x < 4.25) holds one sample, the left half two.
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4, 4.25f, 5);
    EXPECT_EQ(red(4, 4), 64);
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4, 4.5f, 5);
    EXPECT_EQ(red(4, 4), 128);
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4, 4.75f, 5);
    EXPECT_EQ(red(4, 4), 191);
    // Bottom quarter row (y < 4.25): one sample.
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4, 5, 4.25f);
    EXPECT_EQ(red(4, 4), 64);
    // Which one: the sample in the left quarter column is not the bottom one.
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4, 4.25f, 4.5f);
    EXPECT_EQ(red(4, 4), 64);
    glClear(GL_COLOR_BUFFER_BIT);
    rect(4, 4.5f, 4.25f, 5);
    EXPECT_EQ(red(4, 4), 0);
}

// A triangle's diagonal edge through pixels: partial coverage, resolved
// to values strictly between the background and the triangle colour.
TEST_F(Multisample, EdgeGivesPartialColour)
{
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(16, 0);
    glVertex2f(0, 16.3f);
    glEnd();
    int partial = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int r = red(x, y);
            if (x + y < 14) {
                EXPECT_EQ(r, 255) << x << "," << y;
            }
            if (x + y > 17) {
                EXPECT_EQ(r, 0) << x << "," << y;
            }
            if (r > 0 && r < 255) partial++;
        }
    EXPECT_GE(partial, 8);
    // Without GL_MULTISAMPLE every pixel is in or out (one value written to all samples).
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_MULTISAMPLE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(16, 0);
    glVertex2f(0, 16.3f);
    glEnd();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int r = red(x, y);
            EXPECT_TRUE(r == 0 || r == 255) << x << "," << y << ": " << r;
        }
}

// SAMPLE_COVERAGE (4.1.3): value 0.5 keeps two of the four samples, its
// inverse the other two; the two together cover the pixel exactly once.
TEST_F(Multisample, SampleCoverageMask)
{
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.5f, GL_FALSE);
    glColor3f(1, 0, 0);
    rect(0, 0, W, H);
    EXPECT_EQ(red(3, 3), 128);
    glSampleCoverage(0.5f, GL_TRUE);
    glColor3f(0, 1, 0);
    rect(0, 0, W, H);
    std::vector<unsigned char> p = pixel(3, 3);
    EXPECT_EQ(p[0], 128);
    EXPECT_EQ(p[1], 128);
    glSampleCoverage(0.25f, GL_FALSE);
    glColor3f(0, 0, 1);
    rect(0, 0, W, H);
    p = pixel(3, 3);
    EXPECT_EQ(p[0] + p[1], 192);
    EXPECT_EQ(p[2], 64);
    glSampleCoverage(0.0f, GL_FALSE);
    glColor3f(1, 1, 1);
    rect(0, 0, W, H);
    EXPECT_EQ(pixel(3, 3)[2], 64); // nothing written
    // Disabled multisampling: no coverage operation applies.
    glDisable(GL_MULTISAMPLE);
    rect(0, 0, W, H);
    EXPECT_EQ(pixel(3, 3)[2], 255);
}

// SAMPLE_ALPHA_TO_COVERAGE: alpha 0.5 covers half the samples; with
// SAMPLE_ALPHA_TO_ONE the written alpha is 1.
TEST_F(Multisample, AlphaToCoverageAndOne)
{
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColor4f(1, 0, 0, 0.5f);
    rect(0, 0, W, H);
    std::vector<unsigned char> p = pixel(2, 2);
    EXPECT_EQ(p[0], 128);
    EXPECT_EQ(p[3], 64); // alpha 0.5 stored in two samples of four
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    rect(0, 0, W, H);
    p = pixel(2, 2);
    EXPECT_EQ(p[0], 128);
    EXPECT_EQ(p[3], 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0, 1);
    rect(0, 0, W, H);
    EXPECT_EQ(pixel(2, 2)[0], 255);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0, 0);
    rect(0, 0, W, H);
    EXPECT_EQ(pixel(2, 2)[0], 0);
}

// glClear sets every sample: a partly covered pixel cleared reads as the
// clear colour, and drawing a quarter over it again mixes with the clear
// colour only.
TEST_F(Multisample, ClearSetsEverySample)
{
    glColor3f(1, 0, 0);
    rect(4, 4, 4.5f, 5);
    EXPECT_EQ(red(4, 4), 128);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<unsigned char> p = pixel(4, 4);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[2], 255);
    rect(4, 4, 4.25f, 5);
    p = pixel(4, 4);
    EXPECT_EQ(p[0], 64);
    EXPECT_EQ(p[2], 191);
}

// Depth per sample: two triangles crossing along a line are both visible
// in the pixels the intersection passes through (each keeps the samples
// where it is nearer), which single-sample depth cannot give.
TEST_F(Multisample, PerSampleDepthAlongIntersection)
{
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Red: z falls from left to right; green: z rises. They cross at x = 8.3.
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(0, 0, -0.83f);
    glVertex3f(16, 0, 0.77f);
    glVertex3f(16, 16, 0.77f);
    glVertex3f(0, 16, -0.83f);
    glColor3f(0, 1, 0);
    glVertex3f(0, 0, 0.83f);
    glVertex3f(16, 0, -0.77f);
    glVertex3f(16, 16, -0.77f);
    glVertex3f(0, 16, 0.83f);
    glEnd();
    // glOrtho(-1, 1) maps z to window depth 0.5 - z/2: larger z is nearer.
    int mixed = 0;
    for (int y = 0; y < H; y++) {
        std::vector<unsigned char> l = pixel(2, y), r = pixel(13, y), m = pixel(8, y);
        EXPECT_EQ(l[1], 255);
        EXPECT_EQ(l[0], 0);
        EXPECT_EQ(r[0], 255);
        EXPECT_EQ(r[1], 0);
        if (m[0] > 0 && m[1] > 0) mixed++;
        EXPECT_EQ(m[0] + m[1], 255) << y;
    }
    EXPECT_EQ(mixed, H);
}

// Points and lines cover samples too (3.3.3, 3.4.4): a point of size 1 at
// a pixel corner touches four pixels, none fully; a horizontal line of
// width 1 along a pixel boundary half-covers two rows.
TEST_F(Multisample, PointsAndLines)
{
    glColor3f(1, 1, 1);
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    glVertex2f(6, 6);
    glEnd();
    int lit = 0;
    for (int y = 5; y <= 6; y++)
        for (int x = 5; x <= 6; x++) {
            int r = red(x, y);
            EXPECT_LT(r, 255);
            if (r) lit++;
        }
    EXPECT_GE(lit, 2);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex2f(2, 10);
    glVertex2f(14, 10);
    glEnd();
    EXPECT_EQ(red(8, 10), 128);
    EXPECT_EQ(red(8, 9), 128);
    EXPECT_EQ(red(8, 11), 0);
    EXPECT_EQ(red(8, 8), 0);
}

// glCopyPixels and glCopyTexImage read the resolved colour.
TEST_F(Multisample, CopiesReadTheResolve)
{
    glColor3f(1, 0, 0);
    rect(4, 4, 4.5f, 5);
    glRasterPos2i(10, 10);
    glCopyPixels(4, 4, 1, 1, GL_COLOR);
    EXPECT_EQ(red(10, 10), 128);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1, 1, 0);
    unsigned char t[4] = {0, 0, 0, 0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    EXPECT_EQ(t[0], 128);
    glDeleteTextures(1, &tex);
}

// EXT_framebuffer_multisample / ARB_framebuffer_object: a multisample
// renderbuffer is drawn with samples and read through glBlitFramebuffer
// into a single-sample one (the resolve); the errors the extension names.
TEST_F(Multisample, RenderbufferMultisampleAndBlitResolve)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max);
    EXPECT_EQ(max, 4);
    GLuint fbo[2], rb[3];
    glGenFramebuffers(2, fbo);
    glGenRenderbuffers(3, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 5, GL_RGBA8, W, H);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 2, GL_RGBA8, W, H);
    GLint samples = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
    EXPECT_EQ(samples, 4); // at least what was asked: softgl's one count
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), (GLenum)GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, W, H);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), (GLenum)GL_FRAMEBUFFER_COMPLETE);
    GLint sb = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &sb);
    EXPECT_EQ(sb, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    rect(4, 4, 4.5f, 5);
    unsigned char p[4];
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // not from a multisample object
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
    glBlitFramebuffer(0, 0, W, H, 0, 0, 2 * W, 2 * H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // no scaling with samples
    glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
    EXPECT_EQ(red(4, 4), 128);
    EXPECT_EQ(red(5, 4), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(2, fbo);
    glDeleteRenderbuffers(3, rb);
}

TEST(MultisampleConfigs, SortedAfterSingleSampleOfTheirSize)
{
    EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig configs[64];
    EGLint n = 0;
    ASSERT_TRUE(eglChooseConfig(dpy, attribs, configs, 64, &n));
    ASSERT_GT(n, 0);
    // EGL 1.5 3.4.1.2: after the colour bits and EGL_BUFFER_SIZE, fewer
    // samples first.
    int last = 0, last_size = -1, with = 0;
    for (int i = 0; i < n; i++) {
        EGLint s = 0, size = 0;
        eglGetConfigAttrib(dpy, configs[i], EGL_SAMPLES, &s);
        eglGetConfigAttrib(dpy, configs[i], EGL_BUFFER_SIZE, &size);
        EXPECT_GE(size, last_size) << "config " << i;
        if (size == last_size) {
            EXPECT_GE(s, last) << "config " << i;
        }
        last = s;
        last_size = size;
        if (s == 4) with++;
    }
    EXPECT_GT(with, 0);
    eglTerminate(dpy);
}

} // namespace

int main(int argc, char **argv)
{
    const char *d = getenv("DISPLAY");
    if (d && !*d) unsetenv("DISPLAY");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
