// softgl's EGL on the X11 platform, run by tests/glx/run_x.sh under a
// private Xvfb without the GLX extension: window surfaces presented as GLX
// presents them (read back from the X server with XGetImage: what the
// window really shows), single-buffered windows, resize, pixmap surfaces,
// eglCopyBuffers, and native windows that are not there or go away.
// gtest first: Xlib's macros (None, Bool, Status) clash with its templates.
#include <gtest/gtest.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstring>
#include "egl_scene.h"

namespace {

int ignore_x_error(Display *, XErrorEvent *) { return 0; }

struct EglX11 : ::testing::Test {
    Display *x = nullptr;
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    EGLContext ctx = EGL_NO_CONTEXT;
    XVisualInfo vi{};
    void SetUp() override
    {
        x = XOpenDisplay(nullptr);
        ASSERT_NE(x, nullptr);
        dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, nullptr);
        ASSERT_NE(dpy, EGL_NO_DISPLAY);
        ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
        const EGLint a[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT | EGL_PIXMAP_BIT | EGL_PBUFFER_BIT,
                            EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
        EGLint n = 0;
        ASSERT_TRUE(eglChooseConfig(dpy, a, &config, 1, &n));
        ASSERT_EQ(n, 1);
        EGLint vid = 0;
        ASSERT_TRUE(eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &vid));
        XVisualInfo t{};
        t.visualid = (VisualID)vid;
        int nv = 0;
        XVisualInfo *v = XGetVisualInfo(x, VisualIDMask, &t, &nv);
        ASSERT_TRUE(v && nv == 1);
        vi = v[0];
        XFree(v);
        ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
        ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
        ASSERT_NE(ctx, EGL_NO_CONTEXT);
    }
    void TearDown() override
    {
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglTerminate(dpy);
        if (x) XCloseDisplay(x);
    }
    Window window(int w, int h)
    {
        XSetWindowAttributes swa{};
        swa.colormap = XCreateColormap(x, RootWindow(x, vi.screen), vi.visual, AllocNone);
        swa.event_mask = StructureNotifyMask;
        swa.border_pixel = 0;
        Window win = XCreateWindow(x, RootWindow(x, vi.screen), 0, 0, (unsigned)w, (unsigned)h, 0, vi.depth,
                                   InputOutput, vi.visual, CWColormap | CWEventMask | CWBorderPixel, &swa);
        XMapWindow(x, win);
        XEvent ev;
        do XNextEvent(x, &ev);
        while (ev.type != MapNotify || ev.xmap.window != win);
        return win;
    }
    // The pixel the X server has at (px, py), top-left origin, as 0xRRGGBB.
    unsigned long shown(Drawable d, int px, int py)
    {
        XSync(x, False);
        XImage *im = XGetImage(x, d, px, py, 1, 1, AllPlanes, ZPixmap);
        EXPECT_NE(im, nullptr);
        if (!im) return 0xdeadbeef;
        unsigned long p = XGetPixel(im, 0, 0) & 0xffffff;
        XDestroyImage(im);
        return p;
    }
};


TEST_F(EglX11, DisplaysOfTheSameConnection)
{
    EXPECT_EQ(eglGetDisplay(x), eglGetDisplay(x));
    auto get_ext = (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    ASSERT_NE(get_ext, nullptr);
    EXPECT_EQ(get_ext(EGL_PLATFORM_X11_EXT, x, nullptr), eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, nullptr));
    // EGL_DEFAULT_DISPLAY with DISPLAY set: this X server, windows included.
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    ASSERT_TRUE(eglInitialize(d, nullptr, nullptr));
    const EGLint a[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    EXPECT_TRUE(eglChooseConfig(d, a, nullptr, 0, &n));
    EXPECT_EQ(n, 16); // 8 window layouts, without and with 4 samples
    eglTerminate(d);
    const EGLAttrib bad[] = {EGL_PLATFORM_X11_SCREEN_KHR, 5, EGL_NONE};
    EGLDisplay b = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, bad);
    ASSERT_NE(b, EGL_NO_DISPLAY);
    EXPECT_FALSE(eglInitialize(b, nullptr, nullptr)); // no screen 5
    EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
}

TEST_F(EglX11, WindowSurfaceSwapShowsTheFrame)
{
    Window win = window(64, 48);
    EGLSurface s = eglCreatePlatformWindowSurface(dpy, config, &win, nullptr);
    ASSERT_NE(s, EGL_NO_SURFACE);
    EGLint v = 0;
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_RENDER_BUFFER, &v));
    EXPECT_EQ(v, EGL_BACK_BUFFER);
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));
    EXPECT_EQ(v, 64);
    // One EGL surface per window (EGL 1.5 §3.5.1).
    EXPECT_EQ(eglCreateWindowSurface(dpy, config, win, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
    draw_scene();
    glFlush(); // back buffer: nothing shown before the swap
    EXPECT_NE(shown(win, 2, 45), 0x00ff00ul);
    ASSERT_TRUE(eglSwapBuffers(dpy, s));
    EXPECT_EQ(shown(win, 2, 45), 0x00ff00ul);  // bottom left: green
    EXPECT_EQ(shown(win, 61, 2), 0xff0000ul);  // top right: red
    EXPECT_TRUE(eglSwapInterval(dpy, 0));
    // Resized: the next frame after a swap has the new size.
    XResizeWindow(x, win, 80, 40);
    XSync(x, False);
    ASSERT_TRUE(eglSwapBuffers(dpy, s));
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));
    EXPECT_EQ(v, 80);
    glViewport(0, 0, 80, 40);
    draw_scene();
    ASSERT_TRUE(eglSwapBuffers(dpy, s));
    EXPECT_EQ(shown(win, 77, 2), 0xff0000ul);
    EXPECT_EQ(shown(win, 2, 37), 0x00ff00ul);
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    EXPECT_TRUE(eglDestroySurface(dpy, s));
    XDestroyWindow(x, win);
}

TEST_F(EglX11, SingleBufferedWindowShowsAtFlush)
{
    Window win = window(32, 32);
    const EGLint a[] = {EGL_RENDER_BUFFER, EGL_SINGLE_BUFFER, EGL_NONE};
    EGLSurface s = eglCreateWindowSurface(dpy, config, win, a);
    ASSERT_NE(s, EGL_NO_SURFACE);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
    EGLint v = 0;
    EXPECT_TRUE(eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &v));
    EXPECT_EQ(v, EGL_SINGLE_BUFFER);
    draw_scene();
    glFlush();
    EXPECT_EQ(shown(win, 1, 30), 0x00ff00ul);
    EXPECT_EQ(shown(win, 30, 1), 0xff0000ul);
    XDestroyWindow(x, win);
}

TEST_F(EglX11, NativeWindowsThatAreNotThere)
{
    Window win = window(16, 16);
    XDestroyWindow(x, win);
    XSync(x, False);
    EXPECT_EQ(eglCreateWindowSurface(dpy, config, win, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
    EXPECT_EQ(eglCreatePlatformWindowSurface(dpy, config, nullptr, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
    // A window destroyed under a current surface: rendering stays safe,
    // the swap reports it.
    XErrorHandler old = XSetErrorHandler(ignore_x_error);
    Window w2 = window(16, 16);
    EGLSurface s = eglCreateWindowSurface(dpy, config, w2, nullptr);
    ASSERT_NE(s, EGL_NO_SURFACE);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
    XDestroyWindow(x, w2);
    XSync(x, False);
    draw_scene();
    EXPECT_FALSE(eglSwapBuffers(dpy, s));
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    EXPECT_FALSE(eglMakeCurrent(dpy, s, s, ctx));
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
    XSetErrorHandler(old);
}

TEST_F(EglX11, WindowOfAnotherDepthIsBadMatch)
{
    // A depth-32 visual's window for a config of the depth-24 visual.
    XVisualInfo t{};
    t.depth = 32;
    t.c_class = TrueColor;
    int nv = 0;
    XVisualInfo *v = XGetVisualInfo(x, VisualDepthMask | VisualClassMask, &t, &nv);
    if (!v || nv == 0) GTEST_SKIP() << "no depth-32 visual";
    EGLint alpha = 0;
    eglGetConfigAttrib(dpy, config, EGL_ALPHA_SIZE, &alpha);
    ASSERT_EQ(alpha, 0);
    XSetWindowAttributes swa{};
    swa.colormap = XCreateColormap(x, RootWindow(x, v[0].screen), v[0].visual, AllocNone);
    swa.border_pixel = 0;
    Window win = XCreateWindow(x, RootWindow(x, v[0].screen), 0, 0, 8, 8, 0, 32, InputOutput, v[0].visual,
                               CWColormap | CWBorderPixel, &swa);
    XFree(v);
    EXPECT_EQ(eglCreateWindowSurface(dpy, config, win, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
    XDestroyWindow(x, win);
}

TEST_F(EglX11, ConfigWithAlphaOnADepth24Window)
{
    // The screen's default (depth-24) visual, as `xscreensaver -root` draws
    // on the root window, with an 8888 config whose own visual is depth 32:
    // rendered with alpha, the colour shown (Mesa accepts it too).
    const EGLint a[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                        EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLConfig alpha_config = nullptr;
    EGLint n = 0;
    ASSERT_TRUE(eglChooseConfig(dpy, a, &alpha_config, 1, &n));
    ASSERT_EQ(n, 1);
    EGLint vid = 0;
    ASSERT_TRUE(eglGetConfigAttrib(dpy, alpha_config, EGL_NATIVE_VISUAL_ID, &vid));
    Visual *def = DefaultVisual(x, DefaultScreen(x));
    if ((VisualID)vid == XVisualIDFromVisual(def) || DefaultDepth(x, DefaultScreen(x)) != 24)
        GTEST_SKIP() << "the default visual is the alpha config's own";
    Window win = XCreateSimpleWindow(x, DefaultRootWindow(x), 0, 0, 32, 24, 0, 0, 0);
    XMapWindow(x, win);
    XSync(x, False);
    EGLSurface s = eglCreateWindowSurface(dpy, alpha_config, win, nullptr);
    ASSERT_NE(s, EGL_NO_SURFACE) << eglGetError();
    EGLContext c = eglCreateContext(dpy, alpha_config, EGL_NO_CONTEXT, nullptr);
    ASSERT_NE(c, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, c));
    GLint alpha_bits = 0;
    glGetIntegerv(GL_ALPHA_BITS, &alpha_bits);
    EXPECT_EQ(alpha_bits, 8);
    glViewport(0, 0, 32, 24);
    draw_scene();
    ASSERT_TRUE(eglSwapBuffers(dpy, s));
    EXPECT_EQ(shown(win, 2, 21), 0x00ff00ul); // bottom left: green
    EXPECT_EQ(shown(win, 29, 2), 0xff0000ul); // top right: red
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    eglDestroyContext(dpy, c);
    eglDestroySurface(dpy, s);
    XDestroyWindow(x, win);
}

TEST_F(EglX11, PixmapSurfaceAndCopyBuffers)
{
    Pixmap pm = XCreatePixmap(x, RootWindow(x, vi.screen), 24, 24, (unsigned)vi.depth);
    EGLSurface s = eglCreatePixmapSurface(dpy, config, pm, nullptr);
    ASSERT_NE(s, EGL_NO_SURFACE);
    EGLint v = 0;
    EXPECT_TRUE(eglQuerySurface(dpy, s, EGL_RENDER_BUFFER, &v));
    EXPECT_EQ(v, EGL_SINGLE_BUFFER);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
    draw_scene();
    EXPECT_TRUE(eglWaitClient());
    EXPECT_EQ(shown(pm, 1, 22), 0x00ff00ul);
    EXPECT_EQ(shown(pm, 22, 1), 0xff0000ul);

    // eglCopyBuffers: a pbuffer's frame into another pixmap of its size.
    const EGLint pa[] = {EGL_WIDTH, 24, EGL_HEIGHT, 24, EGL_NONE};
    EGLSurface pb = eglCreatePbufferSurface(dpy, config, pa);
    ASSERT_NE(pb, EGL_NO_SURFACE);
    ASSERT_TRUE(eglMakeCurrent(dpy, pb, pb, ctx));
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    Pixmap dst = XCreatePixmap(x, RootWindow(x, vi.screen), 24, 24, (unsigned)vi.depth);
    EXPECT_TRUE(eglCopyBuffers(dpy, pb, dst));
    EXPECT_EQ(shown(dst, 5, 5), 0x0000fful);
    Pixmap wrong = XCreatePixmap(x, RootWindow(x, vi.screen), 10, 10, (unsigned)vi.depth);
    EXPECT_FALSE(eglCopyBuffers(dpy, pb, wrong));
    EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
    EXPECT_FALSE(eglCopyBuffers(dpy, pb, 0));
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_PIXMAP);
    // EGL_MATCH_NATIVE_PIXMAP: configs of the pixmap's depth.
    const EGLint m[] = {EGL_MATCH_NATIVE_PIXMAP, (EGLint)dst, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                        EGL_SURFACE_TYPE, EGL_PIXMAP_BIT, EGL_NONE};
    EGLint n = 0;
    EXPECT_TRUE(eglChooseConfig(dpy, m, nullptr, 0, &n));
    EXPECT_EQ(n, 8); // 4 of the depth, without and with samples
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    XFreePixmap(x, pm);
    XFreePixmap(x, dst);
    XFreePixmap(x, wrong);
}

TEST_F(EglX11, ClosingTheConnectionWhileCurrentIsSafe)
{
    Window win = window(16, 16);
    EGLSurface s = eglCreateWindowSurface(dpy, config, win, nullptr);
    ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
    // The client closes its Display while the surface is current: GLX's
    // close hook marks the drawable dead; rendering into it stays safe.
    XCloseDisplay(x);
    x = nullptr;
    draw_scene();
    glFinish();
    EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    // Programs often terminate EGL after closing the connection.
    EXPECT_TRUE(eglTerminate(dpy));
    dpy = EGL_NO_DISPLAY; // TearDown: nothing left to do
}

} // namespace
