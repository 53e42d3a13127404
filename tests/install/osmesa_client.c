/* A client built against an installed softgl (pkg-config osmesa gl, or the
 * CMake package): clears to red through OSMesa, prints the renderer and
 * the library it really runs, and checks the pixel. Its NEEDED entries
 * must be libOSMesa.so.8 / libGL.so.1 only, so it runs on Mesa as well. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

static void print_softgl_mapping(void)
{
    FILE *f = fopen("/proc/self/maps", "r");
    char line[4096];
    while (f && fgets(line, sizeof line, f)) {
        char *path = strchr(line, '/');
        if (!path) continue;
        path[strcspn(path, "\n")] = '\0';
        if (strncmp(strrchr(path, '/') + 1, "libsoftgl.so", 12) == 0) {
            printf("mapped: %s\n", path);
            break;
        }
    }
    if (f) fclose(f);
}

int main(void)
{
    static unsigned char buf[32 * 32 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 32, 32)) return 1;
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    /* A GLX entry point from libGL.so.1 (no display needed). */
    printf("glXGetProcAddress(glClear): %s\n", glXGetProcAddress((const GLubyte *)"glClear") ? "found" : "NULL");
    print_softgl_mapping();
    OSMesaDestroyContext(c);
    if (buf[0] != 255 || buf[1] != 0 || buf[2] != 0 || buf[3] != 255) {
        printf("pixel %d,%d,%d,%d, expected 255,0,0,255\n", buf[0], buf[1], buf[2], buf[3]);
        return 1;
    }
    return 0;
}
