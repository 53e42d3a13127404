// GLX against a live X server (run by run_x.sh under an Xvfb without the
// GLX extension): visuals, contexts, windows with swap and flush, resize,
// several windows/contexts/threads, pbuffers, pixmaps, GLX_ARB_create_context
// errors, glXGetProcAddress, and teardown paths. Pixels are read back from
// the X server with XGetImage: what the window really shows.
// gtest first: Xlib's macros (None, Bool, Status) clash with its templates.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstring>
#include <thread>
#include <vector>

namespace {

int g_last_error = 0, g_errors = 0;
int record_error(Display *, XErrorEvent *ev)
{
    g_last_error = ev->error_code;
    g_errors++;
    return 0;
}

struct GlxTest : ::testing::Test {
    Display *dpy = nullptr;
    int error_base = 0, event_base = 0;
    XErrorHandler old_handler = nullptr;
    void SetUp() override
    {
        dpy = XOpenDisplay(nullptr);
        ASSERT_NE(dpy, nullptr) << "DISPLAY not usable";
        ASSERT_TRUE(glXQueryExtension(dpy, &error_base, &event_base));
        g_last_error = g_errors = 0;
        old_handler = XSetErrorHandler(record_error);
    }
    void TearDown() override
    {
        if (dpy) {
            glXMakeCurrent(dpy, None, nullptr);
            XCloseDisplay(dpy);
        }
        XSetErrorHandler(old_handler);
    }
    XVisualInfo *choose(bool db)
    {
        int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, GLX_DEPTH_SIZE, 1,
                         db ? GLX_DOUBLEBUFFER : (int)None, (int)None};
        return glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    }
    Window window(XVisualInfo *vi, int w, int h, int x = 0, int y = 0)
    {
        XSetWindowAttributes swa{};
        swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
        swa.border_pixel = 0;
        Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), x, y, (unsigned)w, (unsigned)h, 0, vi->depth,
                                   InputOutput, vi->visual, CWColormap | CWBorderPixel, &swa);
        XMapWindow(dpy, win);
        XSync(dpy, False);
        return win;
    }
    // RGB of the pixel at (x, y) from the top-left, as the X server holds it.
    unsigned long pixel(Drawable d, int x, int y)
    {
        XSync(dpy, False);
        XImage *im = XGetImage(dpy, d, x, y, 1, 1, AllPlanes, ZPixmap);
        if (!im) return 0xdeadbeef;
        unsigned long p = XGetPixel(im, 0, 0) & 0xffffff;
        XDestroyImage(im);
        return p;
    }
};

TEST_F(GlxTest, VersionAndStrings)
{
    int major = 0, minor = 0;
    ASSERT_TRUE(glXQueryVersion(dpy, &major, &minor));
    EXPECT_EQ(major, 1);
    EXPECT_EQ(minor, 4);
    EXPECT_STREQ(glXGetClientString(dpy, GLX_VENDOR), "softgl");
    EXPECT_STREQ(glXQueryServerString(dpy, 0, GLX_VENDOR), "softgl");
    const char *ext = glXQueryExtensionsString(dpy, 0);
    ASSERT_NE(ext, nullptr);
    EXPECT_NE(strstr(ext, "GLX_ARB_create_context"), nullptr);
    EXPECT_NE(strstr(ext, "GLX_ARB_get_proc_address"), nullptr);
    EXPECT_NE(strstr(ext, "GLX_EXT_swap_control"), nullptr);
}

TEST_F(GlxTest, VisualsAndConfigs)
{
    XVisualInfo *vi = choose(true);
    ASSERT_NE(vi, nullptr);
    int v = -1;
    EXPECT_EQ(glXGetConfig(dpy, vi, GLX_USE_GL, &v), 0);
    EXPECT_EQ(v, True);
    EXPECT_EQ(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &v), 0);
    EXPECT_EQ(v, True);
    EXPECT_EQ(glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &v), 0);
    EXPECT_GE(v, 1);
    EXPECT_EQ(glXGetConfig(dpy, vi, GLX_RED_SIZE, &v), 0);
    EXPECT_EQ(v, 8);
    XFree(vi);
    vi = choose(false);
    ASSERT_NE(vi, nullptr);
    EXPECT_EQ(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &v), 0);
    EXPECT_EQ(v, False);
    XFree(vi);

    int n = 0;
    GLXFBConfig *all = glXGetFBConfigs(dpy, 0, &n);
    ASSERT_GT(n, 0);
    for (int i = 0; i < n; i++) {
        int id, vid;
        ASSERT_EQ(glXGetFBConfigAttrib(dpy, all[i], GLX_FBCONFIG_ID, &id), 0);
        ASSERT_EQ(glXGetFBConfigAttrib(dpy, all[i], GLX_VISUAL_ID, &vid), 0);
        XVisualInfo *fvi = glXGetVisualFromFBConfig(dpy, all[i]);
        ASSERT_NE(fvi, nullptr);
        EXPECT_EQ((int)fvi->visualid, vid);
        XFree(fvi);
    }
    XFree(all);
    int attribs[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_DOUBLEBUFFER, True, GLX_STENCIL_SIZE, 8, None};
    GLXFBConfig *cs = glXChooseFBConfig(dpy, 0, attribs, &n);
    ASSERT_NE(cs, nullptr);
    int s = 0;
    glXGetFBConfigAttrib(dpy, cs[0], GLX_STENCIL_SIZE, &s);
    EXPECT_EQ(s, 8);
    EXPECT_EQ(glXGetFBConfigAttrib(dpy, cs[0], 0x7777, &s), GLX_BAD_ATTRIBUTE);
    XFree(cs);
}

TEST_F(GlxTest, SwapShowsBackBufferFlushShowsFront)
{
    XVisualInfo *vi = choose(true);
    ASSERT_NE(vi, nullptr);
    Window win = window(vi, 64, 48);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_NE(ctx, nullptr);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    EXPECT_EQ(glXGetCurrentContext(), ctx);
    EXPECT_EQ(glXGetCurrentDrawable(), win);
    EXPECT_EQ(glXGetCurrentDisplay(), dpy);
    EXPECT_TRUE(glXIsDirect(dpy, ctx));
    unsigned w = 0, h = 0;
    glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, win, GLX_HEIGHT, &h);
    EXPECT_EQ(w, 64u);
    EXPECT_EQ(h, 48u);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_NE(pixel(win, 10, 10), 0xff0000ul) << "back buffer must not show before the swap";
    glXSwapBuffers(dpy, win);
    EXPECT_EQ(pixel(win, 10, 10), 0xff0000ul);
    EXPECT_EQ(pixel(win, 63, 47), 0xff0000ul);
    // Front-buffer rendering appears at glFlush.
    glDrawBuffer(GL_FRONT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    EXPECT_EQ(pixel(win, 10, 10), 0x00ff00ul);
    glXMakeCurrent(dpy, None, nullptr);
    EXPECT_EQ(glXGetCurrentContext(), nullptr);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    EXPECT_EQ(g_errors, 0);
}

TEST_F(GlxTest, SingleBufferedShowsAtFlush)
{
    XVisualInfo *vi = choose(false);
    ASSERT_NE(vi, nullptr);
    Window win = window(vi, 32, 32);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    glDrawBuffer(GL_BACK);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    EXPECT_EQ(pixel(win, 5, 5), 0x0000fful);
    // A triangle covering the lower-left half (GL window coordinates
    // start bottom-left): bottom-left pixel red, top-right still blue.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(-1, 1);
    glEnd();
    glFinish();
    EXPECT_EQ(pixel(win, 2, 29), 0xff0000ul);
    EXPECT_EQ(pixel(win, 29, 2), 0x0000fful);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
}

TEST_F(GlxTest, ResizeReallocatesBuffers)
{
    XVisualInfo *vi = choose(true);
    Window win = window(vi, 40, 30);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    XResizeWindow(dpy, win, 120, 90);
    XSync(dpy, False);
    // The swap after the resize notices the new size for the next frame.
    glXSwapBuffers(dpy, win);
    unsigned w = 0, h = 0;
    glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, win, GLX_HEIGHT, &h);
    EXPECT_EQ(w, 120u);
    EXPECT_EQ(h, 90u);
    glViewport(0, 0, 120, 90);
    glScissor(0, 0, 120, 90);
    glClearColor(0, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    EXPECT_EQ(pixel(win, 119, 89), 0x00fffful);
    EXPECT_EQ(pixel(win, 0, 0), 0x00fffful);
    // Make-current also picks up a new size.
    XResizeWindow(dpy, win, 50, 20);
    XSync(dpy, False);
    glXMakeCurrent(dpy, None, nullptr);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
    EXPECT_EQ(w, 50u);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
}

TEST_F(GlxTest, SeveralWindowsAndContexts)
{
    XVisualInfo *vi = choose(true);
    Window a = window(vi, 20, 20, 0, 0), b = window(vi, 20, 20, 30, 0);
    GLXContext ca = glXCreateContext(dpy, vi, nullptr, True);
    GLXContext cb = glXCreateContext(dpy, vi, ca, True);  // shares with ca
    ASSERT_NE(ca, nullptr);
    ASSERT_NE(cb, nullptr);
    ASSERT_TRUE(glXMakeCurrent(dpy, a, ca));
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, a);
    ASSERT_TRUE(glXMakeCurrent(dpy, b, cb));
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, b);
    // Context state is per context: ca's clear colour is still red.
    ASSERT_TRUE(glXMakeCurrent(dpy, b, ca));
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, b);
    EXPECT_EQ(pixel(a, 5, 5), 0xff0000ul);
    EXPECT_EQ(pixel(b, 5, 5), 0xff0000ul);
    // A context current here cannot be made current in another thread.
    bool other_ok = true;
    std::thread t([&] {
        Display *d2 = XOpenDisplay(nullptr);
        other_ok = glXMakeCurrent(dpy, a, ca);
        XCloseDisplay(d2);
    });
    t.join();
    EXPECT_FALSE(other_ok);
    EXPECT_EQ(g_last_error, BadAccess);
    // Destroying a current context defers until it is released.
    glXDestroyContext(dpy, ca);
    EXPECT_EQ(glXGetCurrentContext(), ca);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_TRUE(glXMakeCurrent(dpy, a, cb));
    g_errors = 0;
    EXPECT_FALSE(glXIsDirect(dpy, ca));   // gone now: GLXBadContext
    EXPECT_EQ(g_last_error, error_base + 0);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyContext(dpy, cb);
    XFree(vi);
}

TEST_F(GlxTest, MakeCurrentErrors)
{
    XVisualInfo *vi = choose(true);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    EXPECT_FALSE(glXMakeCurrent(dpy, 0x1234567, ctx));      // no such window
    EXPECT_EQ(g_last_error, error_base + 2);                // GLXBadDrawable
    EXPECT_FALSE(glXMakeContextCurrent(dpy, None, None, ctx));
    EXPECT_EQ(g_last_error, BadMatch);
    EXPECT_FALSE(glXMakeCurrent(dpy, DefaultRootWindow(dpy), nullptr));
    EXPECT_EQ(g_last_error, BadMatch);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
}

TEST_F(GlxTest, CreateContextAttribs)
{
    auto create = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
        glXGetProcAddressARB(reinterpret_cast<const GLubyte *>("glXCreateContextAttribsARB")));
    ASSERT_NE(create, nullptr);
    int n = 0;
    int fbattr[] = {GLX_DOUBLEBUFFER, True, None};
    GLXFBConfig *cs = glXChooseFBConfig(dpy, 0, fbattr, &n);
    ASSERT_GT(n, 0);
    // Versions up to GL_VERSION's (2.1) are provided, later ones are not.
    int compat21[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_MINOR_VERSION_ARB, 1, None};
    GLXContext c = create(dpy, cs[0], nullptr, True, compat21);
    EXPECT_NE(c, nullptr);
    EXPECT_EQ(g_errors, 0);
    int compat30[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 0, None};
    EXPECT_EQ(create(dpy, cs[0], nullptr, True, compat30), nullptr);
    EXPECT_EQ(g_last_error, error_base + 9);  // GLXBadFBConfig
    int core33[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                    GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
    EXPECT_EQ(create(dpy, cs[0], nullptr, True, core33), nullptr);
    EXPECT_EQ(g_last_error, error_base + 9);  // GLXBadFBConfig
    int bad_version[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 6, None};
    EXPECT_EQ(create(dpy, cs[0], nullptr, True, bad_version), nullptr);
    EXPECT_EQ(g_last_error, BadMatch);
    int bad_profile[] = {GLX_CONTEXT_PROFILE_MASK_ARB, 0, None};
    EXPECT_EQ(create(dpy, cs[0], nullptr, True, bad_profile), nullptr);
    EXPECT_EQ(g_last_error, error_base + 13);  // GLXBadProfileARB
    int fwd[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB, None};
    EXPECT_EQ(create(dpy, cs[0], nullptr, True, fwd), nullptr);
    EXPECT_EQ(g_last_error, BadMatch);
    int value = 0;
    EXPECT_EQ(glXQueryContext(dpy, c, GLX_RENDER_TYPE, &value), 0);
    EXPECT_EQ(value, GLX_RGBA_TYPE);
    glXDestroyContext(dpy, c);
    XFree(cs);
}

TEST_F(GlxTest, PbufferAndPixmap)
{
    int n = 0;
    int fbattr[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_PIXMAP_BIT, GLX_DOUBLEBUFFER, False, None};
    GLXFBConfig *cs = glXChooseFBConfig(dpy, 0, fbattr, &n);
    ASSERT_GT(n, 0);
    int pattr[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 8, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, cs[0], pattr);
    ASSERT_NE(pb, (GLXPbuffer)None);
    GLXContext ctx = glXCreateNewContext(dpy, cs[0], GLX_RGBA_TYPE, nullptr, True);
    ASSERT_NE(ctx, nullptr);
    ASSERT_TRUE(glXMakeContextCurrent(dpy, pb, pb, ctx));
    EXPECT_EQ(glXGetCurrentReadDrawable(), pb);
    unsigned w = 0;
    glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
    EXPECT_EQ(w, 16u);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    auto readpixels = reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *)>(
        glXGetProcAddress(reinterpret_cast<const GLubyte *>("glReadPixels")));
    if (readpixels) {
        unsigned char px[4] = {0};
        readpixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        EXPECT_EQ(px[0], 0);
        EXPECT_EQ(px[1], 255);
    }
    // A GLX pixmap shows GL rendering in the X pixmap after glXWaitGL.
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cs[0]);
    ASSERT_NE(vi, nullptr);
    Pixmap pm = XCreatePixmap(dpy, DefaultRootWindow(dpy), 10, 10, (unsigned)vi->depth);
    GLXPixmap gp = glXCreatePixmap(dpy, cs[0], pm, nullptr);
    ASSERT_NE(gp, (GLXPixmap)None);
    ASSERT_TRUE(glXMakeCurrent(dpy, gp, ctx));
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXWaitGL();
    EXPECT_EQ(pixel(pm, 4, 4), 0xff00fful);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyPixmap(dpy, gp);
    glXDestroyPbuffer(dpy, pb);
    glXDestroyPbuffer(dpy, pb);     // twice: GLXBadPbuffer
    EXPECT_EQ(g_last_error, error_base + 10);
    XFreePixmap(dpy, pm);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XFree(cs);
}

TEST_F(GlxTest, GetProcAddress)
{
    auto gpa = [](const char *n) { return glXGetProcAddressARB(reinterpret_cast<const GLubyte *>(n)); };
    EXPECT_EQ(reinterpret_cast<void *>(gpa("glClear")), reinterpret_cast<void *>(&glClear));
    EXPECT_EQ(reinterpret_cast<void *>(gpa("glXSwapBuffers")), reinterpret_cast<void *>(&glXSwapBuffers));
    EXPECT_NE(gpa("glXChooseFBConfig"), nullptr);
    EXPECT_NE(gpa("glXSwapIntervalEXT"), nullptr);
    EXPECT_NE(gpa("glXSwapIntervalMESA"), nullptr);
    EXPECT_EQ(gpa("glNoSuchFunction"), nullptr);
    EXPECT_EQ(gpa("XOpenDisplay"), nullptr);
}

TEST_F(GlxTest, SwapControl)
{
    XVisualInfo *vi = choose(true);
    Window win = window(vi, 16, 16);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    unsigned v = 99;
    glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &v);
    EXPECT_EQ(v, 0u);  // unthrottled by default: there is no retrace to wait for
    auto ext = reinterpret_cast<PFNGLXSWAPINTERVALEXTPROC>(
        glXGetProcAddressARB(reinterpret_cast<const GLubyte *>("glXSwapIntervalEXT")));
    ext(dpy, win, 0);
    glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &v);
    EXPECT_EQ(v, 0u);
    auto sgi = reinterpret_cast<PFNGLXSWAPINTERVALSGIPROC>(
        glXGetProcAddressARB(reinterpret_cast<const GLubyte *>("glXSwapIntervalSGI")));
    EXPECT_EQ(sgi(0), GLX_BAD_VALUE);
    EXPECT_EQ(sgi(2), 0);
    auto getmesa = reinterpret_cast<int (*)(void)>(
        glXGetProcAddressARB(reinterpret_cast<const GLubyte *>("glXGetSwapIntervalMESA")));
    EXPECT_EQ(getmesa(), 2);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
}

TEST_F(GlxTest, WindowDestroyedUnderneath)
{
    XVisualInfo *vi = choose(true);
    Window win = window(vi, 16, 16);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    XDestroyWindow(dpy, win);
    XSync(dpy, False);
    g_errors = 0;
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);     // must neither crash nor report softgl's own X error
    glFlush();
    EXPECT_EQ(g_errors, 0);
    glXMakeCurrent(dpy, None, nullptr);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
}

TEST_F(GlxTest, CloseDisplayWhileCurrent)
{
    XVisualInfo *vi = choose(true);
    Window win = window(vi, 16, 16);
    GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
    XFree(vi);
    XCloseDisplay(dpy);
    dpy = nullptr;
    // Rendering into the orphaned drawable is harmless; releasing works.
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    Display *d2 = XOpenDisplay(nullptr);
    ASSERT_NE(d2, nullptr);
    EXPECT_TRUE(glXMakeCurrent(d2, None, nullptr));
    glXDestroyContext(d2, ctx);
    XCloseDisplay(d2);
}

}  // namespace
