/* A headless EGL client as packaged programs are built: linked against the
 * system's glvnd libEGL.so.1 and libOpenGL.so.0 (-lEGL -lOpenGL), no X
 * server. It renders into a pbuffer on EGL_DEFAULT_DISPLAY, checks two
 * pixels, and prints the renderer and every GL/EGL library it mapped, so
 * the test sees which vendor glvnd chose (install_test.sh glvnd). */
#include <EGL/egl.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

static void print_gl_mappings(void)
{
    FILE *f = fopen("/proc/self/maps", "r");
    char line[4096], last[4096] = "";
    while (f && fgets(line, sizeof line, f)) {
        char *path = strchr(line, '/');
        if (!path) continue;
        path[strcspn(path, "\n")] = '\0';
        const char *base = strrchr(path, '/') + 1;
        if (!strstr(base, "GL") && !strstr(base, "softgl") && !strstr(base, "glapi") && !strstr(base, "gallium"))
            continue;
        if (strcmp(path, last) != 0) printf("mapped: %s\n", path);
        snprintf(last, sizeof last, "%s", path);
    }
    if (f) fclose(f);
}

int main(void)
{
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (!eglInitialize(d, NULL, NULL)) {
        printf("eglInitialize failed: 0x%x\n", eglGetError());
        print_gl_mappings();
        return 1;
    }
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                              EGL_RED_SIZE, 8, EGL_NONE};
    const EGLint size[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(d, attribs, &config, 1, &n) || n != 1 || !eglBindAPI(EGL_OPENGL_API)) {
        printf("no OpenGL pbuffer config\n");
        return 1;
    }
    EGLSurface s = eglCreatePbufferSurface(d, config, size);
    EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, NULL);
    if (!eglMakeCurrent(d, s, s, c)) {
        printf("eglMakeCurrent failed: 0x%x\n", eglGetError());
        return 1;
    }
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char p[4] = {0};
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("EGL vendor: %s\nrenderer: %s\npixel: %d %d %d %d\n", eglQueryString(d, EGL_VENDOR),
           (const char *)glGetString(GL_RENDERER), p[0], p[1], p[2], p[3]);
    print_gl_mappings();
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(d);
    return p[2] == 255 && p[0] == 0 ? 0 : 1;
}
