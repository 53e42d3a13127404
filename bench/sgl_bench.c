/* sgl_bench: ms/frame of a few fixed scenes on whichever libOSMesa the
 * dynamic loader picks (LD_LIBRARY_PATH), like the reference clients: linked
 * by soname, no rpath. Not a test; bench/run.sh compares implementations.
 *
 *   sgl_bench [--size N] [--frames N] [--runs N] [scene...]
 *
 * Each run renders `frames` frames and ends with glFinish; the printed time
 * is the median over `runs` runs, divided by the frame count. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "sgl_maps.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int W = 512, H = 512;

static uint64_t rng_s = 12345;
static float rnd(void) /* splitmix64, 24 bits */
{
    uint64_t z = (rng_s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (float)((z ^ (z >> 31)) >> 40) / 16777216.0f;
}

static void setup(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* 20 smooth triangles each covering half the window: fill rate */
static void scene_large_tris(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 20; i++) {
        float o = (float)i;
        glColor3f(1, 0, o / 20); glVertex2f(o, o);
        glColor3f(0, 1, 0); glVertex2f((float)W - o, o);
        glColor3f(0, 0, 1); glVertex2f(o, (float)H - o);
    }
    glEnd();
}

/* 20000 smooth triangles of ~20 pixels with depth test: setup rate */
static float small_v[20000][3][3];
static void scene_small_tris(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 20000; i++)
        for (int k = 0; k < 3; k++) {
            glColor3f((float)k * 0.5f, 1.0f - (float)k * 0.5f, 0.5f);
            glVertex3fv(small_v[i][k]);
        }
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

/* 10000 lines of up to 60 pixels */
static float line_v[10000][2][2];
static void scene_lines(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    for (int i = 0; i < 10000; i++) {
        glColor3f(1, (float)(i & 255) / 255.0f, 0);
        glVertex2fv(line_v[i][0]);
        glVertex2fv(line_v[i][1]);
    }
    glEnd();
}

/* 50000 points of size 1 and 3 */
static float point_v[50000][2];
static void scene_points(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    for (int s = 0; s < 2; s++) {
        glPointSize(s ? 3.0f : 1.0f);
        glBegin(GL_POINTS);
        for (int i = s; i < 50000; i += 2) {
            glColor3f(0, 1, (float)(i & 255) / 255.0f);
            glVertex2fv(point_v[i]);
        }
        glEnd();
    }
    glPointSize(1);
}

/* 4 lit spheres, 2 lights: the per-vertex lighting path */
static void sphere(float r, int sl, int st)
{
    for (int i = 0; i < st; i++) {
        float t0 = 3.14159265f * ((float)i / (float)st - 0.5f), t1 = 3.14159265f * ((float)(i + 1) / (float)st - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= sl; j++) {
            float p = 6.2831853f * (float)j / (float)sl;
            glNormal3f(cosf(t1) * cosf(p), cosf(t1) * sinf(p), sinf(t1));
            glVertex3f(r * cosf(t1) * cosf(p), r * cosf(t1) * sinf(p), r * sinf(t1));
            glNormal3f(cosf(t0) * cosf(p), cosf(t0) * sinf(p), sinf(t0));
            glVertex3f(r * cosf(t0) * cosf(p), r * cosf(t0) * sinf(p), r * sinf(t0));
        }
        glEnd();
    }
}
static void scene_lit_spheres(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    GLfloat p0[4] = { 1, 1, 1, 0 }, p1[4] = { -2, 1, -3, 1 }, spec[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, spec);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    for (int i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-1.5f + (float)i, 0, -5);
        sphere(0.6f, 64, 32);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    setup();
}

static const struct { const char *name; void (*fn)(void); } scenes[] = {
    { "large_tris", scene_large_tris }, { "small_tris", scene_small_tris }, { "lines", scene_lines },
    { "points", scene_points }, { "lit_spheres", scene_lit_spheres },
};

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    int frames = 20, runs = 5;
    const char *want[16];
    int nwant = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--size") && i + 1 < argc)
            W = H = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (nwant < 16)
            want[nwant++] = argv[i];
    }
    if (runs < 1 || runs > 99 || frames < 1 || W < 16) {
        fprintf(stderr, "usage: sgl_bench [--size N] [--frames N] [--runs N] [scene...]\n");
        return 2;
    }
    for (int i = 0; i < 20000; i++) {
        float cx = rnd() * (float)W, cy = rnd() * (float)H, z = rnd() * 1.8f - 0.9f;
        for (int k = 0; k < 3; k++) {
            small_v[i][k][0] = cx + rnd() * 7;
            small_v[i][k][1] = cy + rnd() * 7;
            small_v[i][k][2] = z;
        }
    }
    for (int i = 0; i < 10000; i++) {
        line_v[i][0][0] = rnd() * (float)W;
        line_v[i][0][1] = rnd() * (float)H;
        line_v[i][1][0] = line_v[i][0][0] + rnd() * 120 - 60;
        line_v[i][1][1] = line_v[i][0][1] + rnd() * 120 - 60;
    }
    for (int i = 0; i < 50000; i++) {
        point_v[i][0] = rnd() * (float)W;
        point_v[i][1] = rnd() * (float)H;
    }
    void *buf = calloc((size_t)W * (size_t)H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "sgl_bench: no OSMesa context\n");
        return 1;
    }
    /* The implementation really mapped, decided by file name (tests/ref/sgl_maps.c). */
    char lib[1024];
    if (!sgl_mapped_osmesa(lib, sizeof lib)) snprintf(lib, sizeof lib, "(none)");
    printf("# lib %s\n# renderer %s\n# %dx%d, %d frames, median of %d runs\n", lib,
           (const char *)glGetString(GL_RENDERER), W, H, frames, runs);
    setup();
    for (unsigned s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        int sel = nwant == 0;
        for (int i = 0; i < nwant; i++)
            sel |= !strcmp(want[i], scenes[s].name);
        if (!sel)
            continue;
        scenes[s].fn(); /* warm-up (JIT compilation in llvmpipe) */
        glFinish();
        double t[99];
        for (int r = 0; r < runs; r++) {
            double t0 = now_ms();
            for (int f = 0; f < frames; f++)
                scenes[s].fn();
            glFinish();
            t[r] = (now_ms() - t0) / frames;
        }
        qsort(t, (size_t)runs, sizeof t[0], cmp_d);
        printf("%-12s %10.3f ms/frame\n", scenes[s].name, t[runs / 2]);
        fflush(stdout);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
