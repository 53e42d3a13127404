/* glfw's EGL context creation (GLFW_EGL_CONTEXT_API) on X11, an unmodified
 * use of a real toolkit: glfw dlopens libEGL.so.1 itself, picks a config by
 * its native visual, makes the window with that visual and a window
 * surface on it. Run by tests/glx/run_x.sh --softgl, which checks that
 * every GL library loaded came from softgl's folder. Draws a green frame,
 * swaps, and checks the pixels in the X window (XGetImage). Exit 0: pass. */
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <string.h>

static void on_error(int code, const char *what) { fprintf(stderr, "glfw error 0x%x: %s\n", code, what); }

int main(void)
{
    glfwSetErrorCallback(on_error);
    if (!glfwInit()) return 1;
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    GLFWwindow *w = glfwCreateWindow(64, 48, "glfw EGL", NULL, NULL);
    if (!w) return 1;
    glfwMakeContextCurrent(w);
    const GLubyte *(*get_string)(GLenum) = (const GLubyte *(*)(GLenum))glfwGetProcAddress("glGetString");
    void (*clear_color)(float, float, float, float) =
        (void (*)(float, float, float, float))glfwGetProcAddress("glClearColor");
    void (*clear)(GLbitfield) = (void (*)(GLbitfield))glfwGetProcAddress("glClear");
    if (!get_string || !clear_color || !clear) return 1;
    printf("GL_RENDERER: %s\n", get_string(GL_RENDERER));
    int ok = strncmp((const char *)get_string(GL_RENDERER), "softgl", 6) == 0;
    for (int frame = 0; frame < 3; frame++) {
        clear_color(0, 1, 0, 1);
        clear(GL_COLOR_BUFFER_BIT);
        glfwSwapBuffers(w);
        glfwPollEvents();
    }
    Display *dpy = glfwGetX11Display();
    XSync(dpy, False);
    XImage *im = XGetImage(dpy, glfwGetX11Window(w), 10, 10, 1, 1, AllPlanes, ZPixmap);
    unsigned long p = im ? XGetPixel(im, 0, 0) & 0xffffff : 0;
    if (im) XDestroyImage(im);
    printf("window pixel: 0x%06lx\n", p);
    ok = ok && p == 0x00ff00;
    glfwDestroyWindow(w);
    glfwTerminate();
    return ok ? 0 : 1;
}
