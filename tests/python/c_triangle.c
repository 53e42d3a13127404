/* The C side of tests/python/test_context.py: the scene below drawn on
 * softgl's OSMesa, straight from C, its RGBA pixels (bottom row first, as
 * OSMesa stores them) written to argv[1]. The Python test draws the same
 * scene through PyOpenGL in a softgl.Context and must get the same bytes.
 * Keep the two scene descriptions identical (test_context.py: draw_scene). */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>

enum { W = 96, H = 72 };

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
        return 2;
    }
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "c_triangle: no OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-0.9f, -0.8f, 0.5f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(0.8f, -0.6f, 0.5f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.1f, 0.9f, 0.5f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-0.5f, 0.6f, -0.2f);
    glVertex3f(0.7f, 0.4f, 0.9f);
    glVertex3f(-0.2f, -0.9f, 0.0f);
    glEnd();
    glFinish();
    if (glGetError() != GL_NO_ERROR) return 1;
    FILE *f = fopen(argv[1], "wb");
    if (!f || fwrite(buf, 1, sizeof buf, f) != sizeof buf || fclose(f) != 0) {
        perror(argv[1]);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
