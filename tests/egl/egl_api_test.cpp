// softgl's EGL through its exported entry points, with no X server
// (DISPLAY unset): the program is linked the ordinary way against the
// system's libEGL.so.1 and libOpenGL.so.0 and runs with softgl's build/lib
// first on LD_LIBRARY_PATH, as an unmodified program would. Errors of
// every call (EGL 1.5), per-thread error state, pbuffer rendering read
// back with glReadPixels, surfaceless contexts rendering into framebuffer
// objects, the device platform, objects destroyed while current, fence
// syncs, eglGetProcAddress, and which libraries the process mapped.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>
#include "egl_scene.h"

namespace {

// Extension functions, as clients get them: eglGetProcAddress (glvnd's
// libEGL.so.1, linked against here, exports only core EGL).
template <typename F> F proc(const char *name)
{
    F f = (F)eglGetProcAddress(name);
    EXPECT_NE((void *)f, nullptr) << name;
    return f;
}
#define eglGetPlatformDisplayEXT proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT")
#define eglQueryDevicesEXT proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT")
#define eglQueryDeviceStringEXT proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT")
#define eglQueryDeviceAttribEXT proc<PFNEGLQUERYDEVICEATTRIBEXTPROC>("eglQueryDeviceAttribEXT")
#define eglQueryDisplayAttribEXT proc<PFNEGLQUERYDISPLAYATTRIBEXTPROC>("eglQueryDisplayAttribEXT")

const EGLint kPbufferGL[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_RED_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};

struct Egl : ::testing::Test {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    void SetUp() override
    {
        dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        ASSERT_NE(dpy, EGL_NO_DISPLAY);
        EGLint major = 0, minor = 0;
        ASSERT_TRUE(eglInitialize(dpy, &major, &minor));
        EXPECT_EQ(major * 10 + minor, 15);
        EGLint n = 0;
        ASSERT_TRUE(eglChooseConfig(dpy, kPbufferGL, &config, 1, &n));
        ASSERT_EQ(n, 1);
        ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
    }
    void TearDown() override
    {
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglTerminate(dpy);
    }
    EGLSurface pbuffer(int w, int h)
    {
        const EGLint a[] = {EGL_WIDTH, w, EGL_HEIGHT, h, EGL_NONE};
        return eglCreatePbufferSurface(dpy, config, a);
    }
};

void expect_error(EGLint e) { EXPECT_EQ(eglGetError(), e) << std::hex << "0x" << e; }

std::vector<unsigned char> read_rgba(int x, int y, int w, int h)
{
    std::vector<unsigned char> p((size_t)w * h * 4);
    glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
}


TEST(EglHeadless, NoXServer)
{
    const char *d = getenv("DISPLAY");
    EXPECT_TRUE(!d || !*d) << "the headless tests must run with DISPLAY unset";
}

TEST(EglHeadless, ClientExtensionsAndVersionWithoutDisplay)
{
    const char *ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    ASSERT_NE(ext, nullptr);
    for (const char *e : {"EGL_EXT_client_extensions", "EGL_EXT_platform_base", "EGL_KHR_platform_x11",
                          "EGL_EXT_platform_x11", "EGL_MESA_platform_surfaceless", "EGL_EXT_platform_device",
                          "EGL_EXT_device_enumeration", "EGL_EXT_device_query", "EGL_KHR_client_get_all_proc_addresses"})
        EXPECT_NE(strstr(ext, e), nullptr) << e;
    expect_error(EGL_SUCCESS);
    EXPECT_EQ(std::string(eglQueryString(EGL_NO_DISPLAY, EGL_VERSION)).substr(0, 3), "1.5");
    EXPECT_EQ(eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR), nullptr);
    expect_error(EGL_BAD_DISPLAY);
}

TEST_F(Egl, DisplayStrings)
{
    EXPECT_STREQ(eglQueryString(dpy, EGL_CLIENT_APIS), "OpenGL OpenGL_ES");
    EXPECT_STREQ(eglQueryString(dpy, EGL_VENDOR), "softgl");
    const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
    for (const char *e : {"EGL_KHR_create_context", "EGL_KHR_surfaceless_context", "EGL_KHR_fence_sync",
                          "EGL_KHR_get_all_proc_addresses"})
        EXPECT_NE(strstr(ext, e), nullptr) << e;
    EXPECT_EQ(eglQueryString(dpy, 0x1234), nullptr);
    expect_error(EGL_BAD_PARAMETER);
}

TEST(EglErrors, DisplayHandlesAndInitialization)
{
    int bogus;
    EXPECT_FALSE(eglInitialize((EGLDisplay)&bogus, nullptr, nullptr));
    expect_error(EGL_BAD_DISPLAY);
    expect_error(EGL_SUCCESS); // eglGetError resets
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EXPECT_EQ(eglGetDisplay(EGL_DEFAULT_DISPLAY), d); // the same handle every time
    eglTerminate(d);
    EGLint n;
    EXPECT_FALSE(eglGetConfigs(d, nullptr, 0, &n));
    expect_error(EGL_NOT_INITIALIZED);
    EXPECT_FALSE(eglChooseConfig(d, kPbufferGL, nullptr, 0, &n));
    expect_error(EGL_NOT_INITIALIZED);
    EXPECT_EQ(eglQueryString(d, EGL_VENDOR), nullptr);
    expect_error(EGL_NOT_INITIALIZED);
    EXPECT_FALSE(eglTerminate((EGLDisplay)&bogus));
    expect_error(EGL_BAD_DISPLAY);
    EXPECT_TRUE(eglTerminate(d)); // terminating twice is fine
    EXPECT_TRUE(eglInitialize(d, nullptr, nullptr));
    EXPECT_FALSE(eglGetConfigs(d, nullptr, 0, nullptr));
    expect_error(EGL_BAD_PARAMETER);
    eglTerminate(d);
}

TEST(EglErrors, PlatformDisplayArguments)
{
    EXPECT_EQ(eglGetPlatformDisplay(0x1234, nullptr, nullptr), EGL_NO_DISPLAY);
    expect_error(EGL_BAD_PARAMETER);
    int x;
    EXPECT_EQ(eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, &x, nullptr), EGL_NO_DISPLAY);
    expect_error(EGL_BAD_PARAMETER);
    const EGLAttrib bad[] = {EGL_PLATFORM_X11_SCREEN_KHR, 0, EGL_NONE};
    EXPECT_EQ(eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, nullptr, bad), EGL_NO_DISPLAY);
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_EQ(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, &x, nullptr), EGL_NO_DISPLAY);
    expect_error(EGL_BAD_PARAMETER);
    EGLDisplay s = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EXPECT_NE(s, EGL_NO_DISPLAY);
    EXPECT_EQ(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), s);
    // With no X server the X11 platform's default display cannot initialize.
    EGLDisplay x11 = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, EGL_DEFAULT_DISPLAY, nullptr);
    ASSERT_NE(x11, EGL_NO_DISPLAY);
    EXPECT_FALSE(eglInitialize(x11, nullptr, nullptr));
    expect_error(EGL_NOT_INITIALIZED);
}

TEST(EglErrors, PerThread)
{
    int bogus;
    eglInitialize((EGLDisplay)&bogus, nullptr, nullptr); // EGL_BAD_DISPLAY on this thread
    EGLint other = 0;
    std::thread t([&] { other = eglGetError(); });
    t.join();
    EXPECT_EQ(other, EGL_SUCCESS);
    expect_error(EGL_BAD_DISPLAY);
}

TEST_F(Egl, ClientApisAreOpenGLAndOpenGLES1)
{
    std::thread t([&] {
        // EGL 1.5 §3.7: a thread starts with EGL_OPENGL_ES_API bound, and
        // a context made without attributes is OpenGL ES 1.x.
        EXPECT_EQ(eglQueryAPI(), (EGLenum)EGL_OPENGL_ES_API);
        EGLContext es = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
        ASSERT_NE(es, EGL_NO_CONTEXT);
        EGLint v = 0;
        EXPECT_TRUE(eglQueryContext(dpy, es, EGL_CONTEXT_CLIENT_TYPE, &v));
        EXPECT_EQ(v, EGL_OPENGL_ES_API);
        EXPECT_TRUE(eglQueryContext(dpy, es, EGL_CONTEXT_CLIENT_VERSION, &v));
        EXPECT_EQ(v, 1);
        EXPECT_TRUE(eglDestroyContext(dpy, es));
        EXPECT_TRUE(eglReleaseThread());
        EXPECT_EQ(eglQueryAPI(), (EGLenum)EGL_OPENGL_ES_API);
    });
    t.join();
    EXPECT_FALSE(eglBindAPI(EGL_OPENVG_API));
    expect_error(EGL_BAD_PARAMETER);
    EXPECT_EQ(eglQueryAPI(), (EGLenum)EGL_OPENGL_API);
    // OpenGL ES 2.0 on every config (api/gles2.h), no ES 3.
    const EGLint es[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint n = -1, all = -1;
    EXPECT_TRUE(eglChooseConfig(dpy, es, nullptr, 0, &n));
    const EGLint pbuffers[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EXPECT_TRUE(eglChooseConfig(dpy, pbuffers, nullptr, 0, &all));
    EXPECT_EQ(n, all);
    const EGLint es3[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT_KHR, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EXPECT_TRUE(eglChooseConfig(dpy, es3, nullptr, 0, &n));
    EXPECT_EQ(n, 0);
}

// EGL 1.5 §3.7.1 for OpenGL ES requests: the versions, the attributes
// that are OpenGL's only, and sharing only within one client API.
TEST_F(Egl, OpenGLESContextErrors)
{
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr); // OpenGL
    ASSERT_NE(c, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglBindAPI(EGL_OPENGL_ES_API));
    const EGLint es1[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 1, EGL_NONE};
    EGLContext es = eglCreateContext(dpy, config, EGL_NO_CONTEXT, es1);
    ASSERT_NE(es, EGL_NO_CONTEXT);
    // ES 2.0 with a config or without one (api/gles2.h); ES 3 exists, but
    // no config has its bit: EGL_BAD_CONFIG; without a config the version
    // cannot be met: EGL_BAD_MATCH; ES 2.1 does not exist.
    const EGLint es2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    for (EGLConfig cfg : {config, (EGLConfig)EGL_NO_CONFIG_KHR}) {
        EGLContext c2 = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, es2);
        EXPECT_NE(c2, EGL_NO_CONTEXT);
        EGLint v = 0;
        EXPECT_TRUE(eglQueryContext(dpy, c2, EGL_CONTEXT_CLIENT_VERSION, &v));
        EXPECT_EQ(v, 2);
        EXPECT_TRUE(eglDestroyContext(dpy, c2));
    }
    const EGLint es21[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1, EGL_NONE};
    EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, es21), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH);
    const EGLint es3[] = {EGL_CONTEXT_CLIENT_VERSION, 3, EGL_NONE};
    EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, es3), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_CONFIG);
    EXPECT_EQ(eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, es3), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH);
    for (EGLint minor : {2, 5}) {
        const EGLint a[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, minor, EGL_NONE};
        EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, a), EGL_NO_CONTEXT);
        expect_error(EGL_BAD_MATCH);
    }
    const EGLint profile[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, profile), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_ATTRIBUTE);
    const EGLint fwd[] = {EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE, EGL_NONE};
    EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, fwd), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_ATTRIBUTE);
    for (EGLint flag : {EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR, EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR, 8}) {
        const EGLint a[] = {EGL_CONTEXT_FLAGS_KHR, flag, EGL_NONE};
        EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, a), EGL_NO_CONTEXT);
        expect_error(EGL_BAD_ATTRIBUTE);
    }
    const EGLint debug_flag[] = {EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR, EGL_NONE};
    EGLContext dbgf = eglCreateContext(dpy, config, EGL_NO_CONTEXT, debug_flag);
    EXPECT_NE(dbgf, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, dbgf);
    const EGLint debug[] = {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE};
    EGLContext dbg = eglCreateContext(dpy, config, es, debug);
    EXPECT_NE(dbg, EGL_NO_CONTEXT); // ES 1.0 by default, sharing with an ES context
    eglDestroyContext(dpy, dbg);
    // Sharing across APIs (§2.4, §3.7.1): EGL_BAD_CONTEXT both ways.
    ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
    EXPECT_EQ(eglCreateContext(dpy, config, es, nullptr), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_CONTEXT);
    ASSERT_TRUE(eglBindAPI(EGL_OPENGL_ES_API));
    EXPECT_EQ(eglCreateContext(dpy, config, c, nullptr), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_CONTEXT);
    // The ES context draws: strings of OpenGL ES 1.1.
    EGLSurface s = pbuffer(8, 8);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, es));
    EXPECT_STREQ((const char *)glGetString(GL_VERSION), "OpenGL ES-CM 1.1 softgl 0.1");
    EXPECT_EQ(glGetString(0x8B8C /* GL_SHADING_LANGUAGE_VERSION */), nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, es);
    eglDestroyContext(dpy, c);
    eglBindAPI(EGL_OPENGL_API);
}

TEST_F(Egl, ConfigQueries)
{
    EGLint n = 0;
    ASSERT_TRUE(eglGetConfigs(dpy, nullptr, 0, &n));
    EXPECT_EQ(n, 24); // 12 single-sample configs and the same with 4 samples
    std::vector<EGLConfig> all(n);
    EGLint got = 0;
    ASSERT_TRUE(eglGetConfigs(dpy, all.data(), 3, &got));
    EXPECT_EQ(got, 3);
    EGLint v = 0;
    EXPECT_TRUE(eglGetConfigAttrib(dpy, config, EGL_DEPTH_SIZE, &v));
    EXPECT_EQ(v, 24);
    EXPECT_TRUE(eglGetConfigAttrib(dpy, config, EGL_ALPHA_SIZE, &v));
    EXPECT_EQ(v, 8);
    EXPECT_FALSE(eglGetConfigAttrib(dpy, config, 0x1234, &v));
    expect_error(EGL_BAD_ATTRIBUTE);
    int bogus;
    EXPECT_FALSE(eglGetConfigAttrib(dpy, (EGLConfig)&bogus, EGL_DEPTH_SIZE, &v));
    expect_error(EGL_BAD_CONFIG);
    const EGLint bad[] = {EGL_LEVEL, EGL_DONT_CARE, EGL_NONE};
    EXPECT_FALSE(eglChooseConfig(dpy, bad, nullptr, 0, &n));
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_FALSE(eglChooseConfig(dpy, kPbufferGL, nullptr, 0, nullptr));
    expect_error(EGL_BAD_PARAMETER);
}

TEST_F(Egl, CreateContextAttributes)
{
    auto make = [&](std::vector<EGLint> a) {
        a.push_back(EGL_NONE);
        return eglCreateContext(dpy, config, EGL_NO_CONTEXT, a.data());
    };
    EGLContext ok = make({EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 2,
                          EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR,
                          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT});
    EXPECT_NE(ok, EGL_NO_CONTEXT);
    expect_error(EGL_SUCCESS);
    EGLint v = 0;
    EXPECT_TRUE(eglQueryContext(dpy, ok, EGL_CONTEXT_CLIENT_TYPE, &v));
    EXPECT_EQ(v, EGL_OPENGL_API);
    EXPECT_TRUE(eglQueryContext(dpy, ok, EGL_RENDER_BUFFER, &v));
    EXPECT_EQ(v, EGL_NONE);
    EXPECT_FALSE(eglQueryContext(dpy, ok, 0x1234, &v));
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_TRUE(eglDestroyContext(dpy, ok));
    EXPECT_NE(make({EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE}), EGL_NO_CONTEXT);

    // Versions up to GL_VERSION's (2.1) are provided, later ones are not.
    EGLContext c21 = make({EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1});
    EXPECT_NE(c21, EGL_NO_CONTEXT);
    expect_error(EGL_SUCCESS);
    EXPECT_TRUE(eglDestroyContext(dpy, c21));
    EGLContext c13 = make({EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 3});
    EXPECT_NE(c13, EGL_NO_CONTEXT);
    EXPECT_TRUE(eglDestroyContext(dpy, c13));
    EXPECT_EQ(make({EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH);
    EXPECT_EQ(make({EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH);
    EXPECT_EQ(make({EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 9}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH); // a version that does not exist
    EXPECT_EQ(make({EGL_CONTEXT_FLAGS_KHR, 0x80}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_EQ(make({EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH); // forward-compatible needs 3.0
    EXPECT_EQ(make({EGL_CONTEXT_OPENGL_ROBUST_ACCESS, EGL_TRUE}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_MATCH);
    EXPECT_EQ(make({0x1234, 0}), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_ATTRIBUTE);
    int bogus;
    EXPECT_EQ(eglCreateContext(dpy, (EGLConfig)&bogus, EGL_NO_CONTEXT, nullptr), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_CONFIG);
    EXPECT_EQ(eglCreateContext(dpy, config, (EGLContext)&bogus, nullptr), EGL_NO_CONTEXT);
    expect_error(EGL_BAD_CONTEXT);
    EXPECT_FALSE(eglDestroyContext(dpy, (EGLContext)&bogus));
    expect_error(EGL_BAD_CONTEXT);
}

TEST_F(Egl, PbufferRenderingReadBack)
{
    EGLSurface s = pbuffer(64, 32);
    ASSERT_NE(s, EGL_NO_SURFACE);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_NE(c, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    EXPECT_EQ(eglGetCurrentContext(), c);
    EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), s);
    EXPECT_EQ(eglGetCurrentSurface(EGL_READ), s);
    EXPECT_EQ(eglGetCurrentDisplay(), dpy);
    EXPECT_STREQ((const char *)glGetString(GL_VENDOR), "softgl");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 64);
    EXPECT_EQ(vp[3], 32);
    GLint db = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &db);
    EXPECT_EQ(db, GL_BACK); // pbuffers render to their back buffer
    draw_scene();
    auto p = read_rgba(0, 0, 64, 32);
    auto px = [&](int x, int y) { return &p[((size_t)y * 64 + x) * 4]; };
    EXPECT_EQ(px(2, 2)[1], 255);
    EXPECT_EQ(px(2, 2)[0], 0);
    EXPECT_EQ(px(60, 30)[0], 255);
    EXPECT_EQ(px(60, 30)[1], 0);
    EXPECT_EQ(px(60, 30)[3], 255);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_TRUE(eglSwapBuffers(dpy, s)); // no effect on a pbuffer
    EXPECT_TRUE(eglSwapInterval(dpy, 1));
    EXPECT_TRUE(eglWaitClient());
    EXPECT_TRUE(eglWaitNative(EGL_CORE_NATIVE_ENGINE));
    EXPECT_FALSE(eglWaitNative(0x1234));
    expect_error(EGL_BAD_PARAMETER);
    EGLint v = 0;
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));
    EXPECT_EQ(v, 64);
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_HEIGHT, &v));
    EXPECT_EQ(v, 32);
    EXPECT_TRUE(eglQueryContext(dpy, c, EGL_RENDER_BUFFER, &v));
    EXPECT_EQ(v, EGL_BACK_BUFFER);
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
    EXPECT_FALSE(eglSwapBuffers(dpy, s)); // not current any more
    expect_error(EGL_BAD_SURFACE);
    EXPECT_FALSE(eglSwapInterval(dpy, 1));
    expect_error(EGL_BAD_CONTEXT);
}

TEST_F(Egl, SurfaceErrors)
{
    const EGLint neg[] = {EGL_WIDTH, -1, EGL_NONE};
    EXPECT_EQ(eglCreatePbufferSurface(dpy, config, neg), EGL_NO_SURFACE);
    expect_error(EGL_BAD_PARAMETER);
    const EGLint tex[] = {EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA, EGL_TEXTURE_TARGET, EGL_TEXTURE_2D, EGL_NONE};
    EXPECT_EQ(eglCreatePbufferSurface(dpy, config, tex), EGL_NO_SURFACE);
    expect_error(EGL_BAD_MATCH); // no config binds to textures
    const EGLint rb[] = {EGL_RENDER_BUFFER, EGL_BACK_BUFFER, EGL_NONE};
    EXPECT_EQ(eglCreatePbufferSurface(dpy, config, rb), EGL_NO_SURFACE);
    expect_error(EGL_BAD_ATTRIBUTE); // a window attribute
    const EGLint big[] = {EGL_WIDTH, 1 << 20, EGL_HEIGHT, 4, EGL_LARGEST_PBUFFER, EGL_TRUE, EGL_NONE};
    EGLSurface l = eglCreatePbufferSurface(dpy, config, big);
    ASSERT_NE(l, EGL_NO_SURFACE);
    EGLint v = 0;
    eglQuerySurface(dpy, l, EGL_WIDTH, &v);
    EXPECT_EQ(v, 16384);
    EXPECT_TRUE(eglDestroySurface(dpy, l));
    EXPECT_FALSE(eglDestroySurface(dpy, l));
    expect_error(EGL_BAD_SURFACE);
    EXPECT_FALSE(eglQuerySurface(dpy, l, EGL_WIDTH, &v));
    expect_error(EGL_BAD_SURFACE);
    // No native windows or pixmaps on the surfaceless platform.
    EXPECT_EQ(eglCreateWindowSurface(dpy, config, 0x200001, nullptr), EGL_NO_SURFACE);
    expect_error(EGL_BAD_NATIVE_WINDOW);
    EXPECT_EQ(eglCreatePixmapSurface(dpy, config, 0x200001, nullptr), EGL_NO_SURFACE);
    expect_error(EGL_BAD_NATIVE_PIXMAP);
    EGLSurface s = pbuffer(4, 4);
    EXPECT_FALSE(eglBindTexImage(dpy, s, EGL_BACK_BUFFER));
    expect_error(EGL_BAD_MATCH);
    EXPECT_FALSE(eglSurfaceAttrib(dpy, s, EGL_SWAP_BEHAVIOR, EGL_BUFFER_PRESERVED));
    expect_error(EGL_BAD_MATCH); // pbuffer-only configs have no preserved-swap bit
    EXPECT_FALSE(eglSurfaceAttrib(dpy, s, 0x1234, 0));
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_EQ(eglCreatePbufferFromClientBuffer(dpy, 0x1234, nullptr, config, nullptr), EGL_NO_SURFACE);
    expect_error(EGL_BAD_PARAMETER);
}

TEST_F(Egl, MakeCurrentErrors)
{
    EGLSurface s = pbuffer(8, 8);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, EGL_NO_CONTEXT));
    expect_error(EGL_BAD_MATCH);
    EXPECT_FALSE(eglMakeCurrent(dpy, s, EGL_NO_SURFACE, c));
    expect_error(EGL_BAD_MATCH);
    int bogus;
    EXPECT_FALSE(eglMakeCurrent(dpy, (EGLSurface)&bogus, (EGLSurface)&bogus, c));
    expect_error(EGL_BAD_SURFACE);
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, (EGLContext)&bogus));
    expect_error(EGL_BAD_CONTEXT);
    EXPECT_FALSE(eglMakeCurrent((EGLDisplay)&bogus, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    expect_error(EGL_BAD_DISPLAY);
    // A context of a config with other buffers than the surface's.
    const EGLint other[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig small;
    EGLint n;
    eglChooseConfig(dpy, other, &small, 1, &n);
    EGLContext cs = eglCreateContext(dpy, small, EGL_NO_CONTEXT, nullptr);
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, cs));
    expect_error(EGL_BAD_MATCH);
    // A context current to another thread.
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    std::thread t([&] {
        eglBindAPI(EGL_OPENGL_API);
        EGLSurface s2 = pbuffer(8, 8);
        EXPECT_FALSE(eglMakeCurrent(dpy, s2, s2, c));
        expect_error(EGL_BAD_ACCESS);
        EGLContext c2 = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
        EXPECT_FALSE(eglMakeCurrent(dpy, s, s, c2)); // s is bound to c in the main thread
        expect_error(EGL_BAD_ACCESS);
        EXPECT_TRUE(eglMakeCurrent(dpy, s2, s2, c2));
        EXPECT_TRUE(eglReleaseThread());
        EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
        EXPECT_EQ(eglQueryAPI(), (EGLenum)EGL_OPENGL_ES_API); // §3.11: back to the initial API
    });
    t.join();
}

TEST_F(Egl, DestroyedWhileCurrentStayValidUntilReleased)
{
    EGLSurface s = pbuffer(16, 16);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    EXPECT_TRUE(eglDestroySurface(dpy, s));
    EXPECT_TRUE(eglDestroyContext(dpy, c));
    // Still current and rendering (EGL 1.5 §3.5.5, §3.7.2) ...
    EXPECT_EQ(eglGetCurrentContext(), c);
    EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), s);
    draw_scene();
    EXPECT_EQ(read_rgba(1, 1, 1, 1)[1], 255);
    // ... but the handles are no longer valid for other calls.
    EGLint v;
    EXPECT_FALSE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));
    expect_error(EGL_BAD_SURFACE);
    EXPECT_FALSE(eglQueryContext(dpy, c, EGL_CONFIG_ID, &v));
    expect_error(EGL_BAD_CONTEXT);
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, c));
    expect_error(EGL_BAD_CONTEXT);
}

TEST_F(Egl, TerminateWhileCurrentThenRelease)
{
    EGLSurface s = pbuffer(16, 16);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    EXPECT_TRUE(eglTerminate(dpy));
    draw_scene(); // still current: rendering is safe
    EXPECT_EQ(read_rgba(1, 1, 1, 1)[1], 255);
    // Releasing on a terminated display is allowed (EGL 1.5 §3.7.3).
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    expect_error(EGL_SUCCESS);
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, c));
    expect_error(EGL_NOT_INITIALIZED);
}

TEST_F(Egl, SurfacelessContextRendersIntoFramebufferObject)
{
    const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
    ASSERT_NE(strstr(ext, "EGL_KHR_surfaceless_context"), nullptr);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c));
    EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), EGL_NO_SURFACE);
    auto gen_fb = (PFNGLGENFRAMEBUFFERSEXTPROC)eglGetProcAddress("glGenFramebuffersEXT");
    auto bind_fb = (PFNGLBINDFRAMEBUFFEREXTPROC)eglGetProcAddress("glBindFramebufferEXT");
    auto gen_rb = (PFNGLGENRENDERBUFFERSEXTPROC)eglGetProcAddress("glGenRenderbuffersEXT");
    auto bind_rb = (PFNGLBINDRENDERBUFFEREXTPROC)eglGetProcAddress("glBindRenderbufferEXT");
    auto storage = (PFNGLRENDERBUFFERSTORAGEEXTPROC)eglGetProcAddress("glRenderbufferStorageEXT");
    auto attach = (PFNGLFRAMEBUFFERRENDERBUFFEREXTPROC)eglGetProcAddress("glFramebufferRenderbufferEXT");
    auto status = (PFNGLCHECKFRAMEBUFFERSTATUSEXTPROC)eglGetProcAddress("glCheckFramebufferStatusEXT");
    ASSERT_TRUE(gen_fb && bind_fb && gen_rb && bind_rb && storage && attach && status);
    // With no surface the default framebuffer is incomplete: drawing to
    // it does nothing (and does not crash).
    draw_scene();
    GLuint fb, rb;
    gen_fb(1, &fb);
    bind_fb(GL_FRAMEBUFFER_EXT, fb);
    gen_rb(1, &rb);
    bind_rb(GL_RENDERBUFFER_EXT, rb);
    storage(GL_RENDERBUFFER_EXT, GL_RGBA8, 32, 32);
    attach(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb);
    ASSERT_EQ(status(GL_FRAMEBUFFER_EXT), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    glViewport(0, 0, 32, 32);
    draw_scene();
    auto p = read_rgba(0, 0, 32, 32);
    EXPECT_EQ(p[(2 * 32 + 2) * 4 + 1], 255);  // green corner
    EXPECT_EQ(p[(30 * 32 + 30) * 4 + 0], 255); // red corner
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    // A surface bound later gets its size as viewport only if none was set.
    EGLSurface s = pbuffer(8, 8);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
}

TEST_F(Egl, FenceSync)
{
    EXPECT_EQ(eglCreateSync(dpy, EGL_SYNC_FENCE, nullptr), EGL_NO_SYNC);
    expect_error(EGL_BAD_MATCH); // no current context
    EGLSurface s = pbuffer(8, 8);
    EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    EXPECT_EQ(eglCreateSync(dpy, 0x1234, nullptr), EGL_NO_SYNC);
    expect_error(EGL_BAD_PARAMETER);
    const EGLAttrib attrs[] = {EGL_SYNC_STATUS, EGL_SIGNALED, EGL_NONE};
    EXPECT_EQ(eglCreateSync(dpy, EGL_SYNC_FENCE, attrs), EGL_NO_SYNC);
    expect_error(EGL_BAD_ATTRIBUTE);
    draw_scene();
    EGLSync f = eglCreateSync(dpy, EGL_SYNC_FENCE, nullptr);
    ASSERT_NE(f, EGL_NO_SYNC);
    EGLAttrib v = 0;
    EXPECT_TRUE(eglGetSyncAttrib(dpy, f, EGL_SYNC_TYPE, &v));
    EXPECT_EQ(v, EGL_SYNC_FENCE);
    EXPECT_TRUE(eglGetSyncAttrib(dpy, f, EGL_SYNC_CONDITION, &v));
    EXPECT_EQ(v, EGL_SYNC_PRIOR_COMMANDS_COMPLETE);
    EXPECT_EQ(eglClientWaitSync(dpy, f, EGL_SYNC_FLUSH_COMMANDS_BIT, EGL_FOREVER), EGL_CONDITION_SATISFIED);
    EXPECT_TRUE(eglGetSyncAttrib(dpy, f, EGL_SYNC_STATUS, &v));
    EXPECT_EQ(v, EGL_SIGNALED);
    EXPECT_FALSE(eglGetSyncAttrib(dpy, f, 0x1234, &v));
    expect_error(EGL_BAD_ATTRIBUTE);
    EXPECT_TRUE(eglWaitSync(dpy, f, 0));
    EXPECT_FALSE(eglWaitSync(dpy, f, 1));
    expect_error(EGL_BAD_PARAMETER);
    // The KHR names (EGL_KHR_fence_sync) work on the same objects.
    auto get_khr = (PFNEGLGETSYNCATTRIBKHRPROC)eglGetProcAddress("eglGetSyncAttribKHR");
    ASSERT_NE(get_khr, nullptr);
    EGLint iv = 0;
    EXPECT_TRUE(get_khr(dpy, f, EGL_SYNC_STATUS_KHR, &iv));
    EXPECT_EQ(iv, EGL_SIGNALED_KHR);
    EXPECT_TRUE(eglDestroySync(dpy, f));
    EXPECT_FALSE(eglDestroySync(dpy, f));
    expect_error(EGL_BAD_PARAMETER);
}

TEST_F(Egl, GetProcAddressCoversEglAndGl)
{
    EXPECT_NE(eglGetProcAddress("eglCreateSyncKHR"), nullptr);
    EXPECT_NE(eglGetProcAddress("eglQueryDevicesEXT"), nullptr);
    EXPECT_NE(eglGetProcAddress("eglGetPlatformDisplayEXT"), nullptr);
    // EGL_KHR_get_all_proc_addresses: core GL functions too.
    auto clear = (void (*)(GLbitfield))eglGetProcAddress("glClear");
    ASSERT_NE(clear, nullptr);
    clear(GL_COLOR_BUFFER_BIT); // no context: ignored, must not crash
    EXPECT_NE(eglGetProcAddress("glBindFramebufferEXT"), nullptr);
    EXPECT_EQ(eglGetProcAddress("glNoSuchFunction"), nullptr);
    EXPECT_EQ(eglGetProcAddress("eglNoSuchFunction"), nullptr);
    EXPECT_EQ(eglGetProcAddress("vgCreatePaint"), nullptr);
}

TEST(EglDevice, OneSoftwareDevice)
{
    EGLint n = 0;
    EXPECT_TRUE(eglQueryDevicesEXT(0, nullptr, &n));
    EXPECT_EQ(n, 1);
    EGLDeviceEXT dev[4] = {};
    EXPECT_TRUE(eglQueryDevicesEXT(4, dev, &n));
    ASSERT_EQ(n, 1);
    EXPECT_FALSE(eglQueryDevicesEXT(0, dev, &n));
    expect_error(EGL_BAD_PARAMETER);
    EXPECT_FALSE(eglQueryDevicesEXT(4, dev, nullptr));
    expect_error(EGL_BAD_PARAMETER);
    EXPECT_STREQ(eglQueryDeviceStringEXT(dev[0], EGL_EXTENSIONS), "EGL_MESA_device_software");
    EXPECT_EQ(eglQueryDeviceStringEXT(dev[0], EGL_VENDOR), nullptr);
    expect_error(EGL_BAD_PARAMETER);
    int bogus;
    EXPECT_EQ(eglQueryDeviceStringEXT((EGLDeviceEXT)&bogus, EGL_EXTENSIONS), nullptr);
    expect_error(EGL_BAD_DEVICE_EXT);
    EGLAttrib v;
    EXPECT_FALSE(eglQueryDeviceAttribEXT(dev[0], 0x1234, &v));
    expect_error(EGL_BAD_ATTRIBUTE);

    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, dev[0], nullptr);
    ASSERT_NE(d, EGL_NO_DISPLAY);
    ASSERT_TRUE(eglInitialize(d, nullptr, nullptr));
    EXPECT_TRUE(eglQueryDisplayAttribEXT(d, EGL_DEVICE_EXT, &v));
    EXPECT_EQ((EGLDeviceEXT)v, dev[0]);
    EXPECT_FALSE(eglQueryDisplayAttribEXT(d, 0x1234, &v));
    expect_error(EGL_BAD_ATTRIBUTE);
    // Render on it: a pbuffer, read back.
    EGLConfig cfg;
    EXPECT_TRUE(eglChooseConfig(d, kPbufferGL, &cfg, 1, &n));
    ASSERT_EQ(n, 1);
    eglBindAPI(EGL_OPENGL_API);
    const EGLint a[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, cfg, a);
    EGLContext c = eglCreateContext(d, cfg, EGL_NO_CONTEXT, nullptr);
    ASSERT_TRUE(eglMakeCurrent(d, s, s, c));
    draw_scene();
    EXPECT_EQ(read_rgba(1, 1, 1, 1)[1], 255);
    EXPECT_EQ(read_rgba(7, 7, 1, 1)[0], 255);
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(d);
}

TEST(EglMaps, SoftglMappedAndNoMesa)
{
    // Exercise EGL first so that any driver would have been loaded.
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    ASSERT_TRUE(eglInitialize(d, nullptr, nullptr));
    std::ifstream maps("/proc/self/maps");
    std::string line, softgl, mesa;
    while (std::getline(maps, line)) {
        size_t slash = line.find('/');
        if (slash == std::string::npos) continue;
        std::string path = line.substr(slash), base = path.substr(path.rfind('/') + 1);
        if (base.rfind("libsoftgl.so", 0) == 0) softgl = path;
        // Mesa's EGL driver and glvnd's dispatch libraries.
        for (const char *m : {"libEGL_mesa", "libGLX_mesa", "libGLdispatch", "libglapi", "libEGL.so.1.", "libOpenGL.so.0.",
                              "swrast_dri", "libgallium"})
            if (base.rfind(m, 0) == 0) mesa += path + " ";
    }
    EXPECT_NE(softgl, "") << "libsoftgl.so is not mapped";
    EXPECT_EQ(mesa, "") << "Mesa/glvnd libraries are mapped";
    eglTerminate(d);
}

} // namespace

int main(int argc, char **argv)
{
    // ctest cannot unset a variable, only empty it: empty means unset.
    const char *d = getenv("DISPLAY");
    if (d && !*d) unsetenv("DISPLAY");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
