/* glXUseXFont: the "fixed" X font as display lists, text drawn with
 * glCallLists at a few raster positions, in a 320x100 double-buffered
 * window at (0,0) (plain Xlib + GLX, no toolkit). Runs until killed. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) return 1;
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) return 2;
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    swa.border_pixel = 0;
    swa.override_redirect = True;
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 320, 100, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap | CWBorderPixel | CWOverrideRedirect, &swa);
    XMapWindow(dpy, win);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    glXMakeCurrent(dpy, win, ctx);
    XFontStruct *fs = XLoadQueryFont(dpy, "fixed");
    if (!fs) {
        printf("no font 'fixed'\n");
        return 3;
    }
    GLuint base = glGenLists(256);
    glXUseXFont(fs->fid, 32, 96, (int)base + 32);
    glViewport(0, 0, 320, 100);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 320, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    const char *lines[3] = {"glXUseXFont: softgl", "The quick brown fox 0123", "jumps over {lazy} dogs!"};
    for (;;) {
        glClearColor(0, 0, 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glListBase(base);
        for (int i = 0; i < 3; i++) {
            glColor3f(i == 0 ? 1.0f : 0.0f, 1.0f, i == 2 ? 1.0f : 0.0f);
            glRasterPos2i(8, 75 - 25 * i);
            glCallLists((GLsizei)strlen(lines[i]), GL_UNSIGNED_BYTE, lines[i]);
        }
        glXSwapBuffers(dpy, win);
        usleep(50000);
    }
}
