/* The rasterizer threads cost nothing while the application is idle
 * (issue 14: "no spinning at 100% CPU between frames"): after a frame
 * rendered by the pool (SOFTGL_THREADS=4 from the test), the process may
 * use only a little CPU time during half a second of sleep -- the workers
 * spin briefly after a job, then block. CPU time, not wall time: the
 * machine's load does not change it. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double cpu_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + (double)t.tv_nsec / 1e9;
}

int main(void)
{
    enum { W = 512, H = 512 };
    static unsigned char px[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, W, H)) return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 20; i++) {
        glColor3f(1, 0, (float)i / 20);
        glVertex2f(-1, -1);
        glColor3f(0, 1, 0);
        glVertex2f(1, -1);
        glColor3f(0, 0, 1);
        glVertex2f(0, 1);
    }
    glEnd();
    glFinish(); /* the bins run on the pool here */
    if (px[(H / 2 * W + W / 2) * 4 + 2] == 0) {
        fprintf(stderr, "nothing drawn\n");
        return 1;
    }
    double before = cpu_seconds();
    struct timespec half = {0, 500000000};
    nanosleep(&half, NULL);
    double used = cpu_seconds() - before;
    printf("CPU time while idle for 0.5 s: %.4f s\n", used);
    OSMesaDestroyContext(ctx);
    return used < 0.05 ? 0 : 1;
}
