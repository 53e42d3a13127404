/* softgl's main job: the course's Part I listings (course-notes.txt),
 * rendered offscreen through the OSMesa API to PNG files under out/.
 * Each figure is a GL program exactly as the notes write it; figures with
 * several panels draw each panel into its own viewport of one image.
 * 05_primitives is also written as a vector page, 05_primitives.svg.
 * 08_hsr draws one scene with each hidden-surface method of
 * GL_SOFTGL_hidden_surface (docs/HIDDEN_SURFACE.md) and marks where they
 * differ from the z-buffer. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <softgl/softgl.h>

#include "hsr_diff.h"
#include "hsr_scenes.h"
#include "png_out.h"

typedef struct canvas {
    int width, height;
    unsigned char *pixels;
    OSMesaContext ctx;
} canvas;

static int canvas_open(canvas *c, int width, int height)
{
    c->width = width;
    c->height = height;
    c->pixels = calloc((size_t)width * (size_t)height, 4);
    c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c->pixels || !c->ctx || !OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "softgl_course: cannot create a %dx%d OSMesa context\n", width, height);
        return -1;
    }
    return 0;
}

/* canvas_open, and with softgl the figure also as a vector page next to
 * its PNG (SOFTGL_EXPORT, docs/EXPORT.md): the variable is read when the
 * context is created and the page written at canvas_save's glFinish. A
 * SOFTGL_EXPORT of the caller's is left alone. The page's smooth polygons
 * are cut with a colour tolerance of 16/255 unless the caller says. */
static int canvas_open_with_page(canvas *c, int width, int height, const char *dir, const char *page)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, page);
    bool set = !getenv("SOFTGL_EXPORT"), tolerance = !getenv("SOFTGL_EXPORT_TOLERANCE");
    if (set) setenv("SOFTGL_EXPORT", path, 1);
    if (set && tolerance) setenv("SOFTGL_EXPORT_TOLERANCE", "16", 1); /* a 1.6 MB page */
    int rc = canvas_open(c, width, height);
    if (set) unsetenv("SOFTGL_EXPORT");
    if (set && tolerance) unsetenv("SOFTGL_EXPORT_TOLERANCE");
    return rc;
}

static int canvas_save(canvas *c, const char *dir, const char *name)
{
    glFinish();
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    int rc = png_write_rgba_bottom_up(path, c->pixels, c->width, c->height);
    if (rc == 0)
        printf("%s\n", path);
    else
        fprintf(stderr, "softgl_course: cannot write %s\n", path);
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "softgl_course: GL error 0x%x while drawing %s\n", err, name);
        rc = -1;
    }
    OSMesaDestroyContext(c->ctx);
    free(c->pixels);
    return rc;
}

/* One panel of a sheet: viewport and scissor on cell (col, row), row 0 on top. */
static void panel(const canvas *c, int cols, int rows, int col, int row)
{
    int w = c->width / cols, h = c->height / rows;
    int x = col * w, y = c->height - (row + 1) * h;
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
}

/* The notes' init(): clear colour, projection, model-view, depth test. */
static void course_init(float r, float g, float b, double zfar)
{
    glClearColor(r, g, b, 1.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 640.0 / 480.0, 1.0, zfar);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
}

static void course_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0, 0.0, -5.0);
    glVertex3f(0.0, 1.0, -5.0);
    glVertex3f(1.0, 0.0, -5.0);
    glEnd();
}

/* "Colors": the red triangle. */
static int figure_red_triangle(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 640, 480)) return -1;
    course_init(0, 0, 0, 500.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(1.0, 0.0, 0.0);
    course_triangle();
    return canvas_save(&c, dir, "01_red_triangle.png");
}

/* "Colors cont.": one colour per vertex, interpolated. */
static int figure_vertex_colours(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 640, 480)) return -1;
    course_init(0, 0, 0, 500.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 0.0, -5.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex3f(0.0, 1.0, -5.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex3f(1.0, 0.0, -5.0);
    glEnd();
    return canvas_save(&c, dir, "02_vertex_colours.png");
}

/* "OpenGL transformations – example": the green triangle after
 * T(2,1,-7) R(alpha, y) S(1,-2,1), for alpha = 30, 90, ..., 330. */
static int figure_transformations(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 960, 480)) return -1;
    course_init(1, 1, 1, 100.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 6; i++) {
        float angle = 30.0f + 60.0f * (float)i;
        panel(&c, 3, 2, i % 3, i / 3);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(2.0, 1.0, -7.0);
        glRotatef(angle, 0.0, 1.0, 0.0);
        glScalef(1.0, -2.0, 1.0);
        glColor3f(0.0, 1.0, 0.0);
        glBegin(GL_TRIANGLES);
        glVertex3f(0.0, 0.0, 0.0);
        glVertex3f(0.0, 1.0, 0.0);
        glVertex3f(1.0, 0.0, 0.0);
        glEnd();
    }
    return canvas_save(&c, dir, "03_transformed_triangle.png");
}

static void cube(float s)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    static const float col[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        glColor3fv(col[i]);
        for (int k = 0; k < 4; k++) glVertex3f(v[f[i][k]][0] * s, v[f[i][k]][1] * s, v[f[i][k]][2] * s);
    }
    glEnd();
}

static void projection_scene(void)
{
    for (int i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-4.5f + 3.0f * (float)i, -1.0f, -14.0f - 8.0f * (float)i);
        glRotatef(35, 1, 1, 0);
        cube(1.0f);
        glPopMatrix();
    }
}

/* "Projections": one scene under glOrtho and under gluPerspective. */
static int figure_projections(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 1280, 480)) return -1;
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    panel(&c, 2, 1, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10.0 * 4 / 3, 10.0 * 4 / 3, -10.0, 10.0, 1.0, 50.0); /* the notes' glOrtho, widened to 4:3 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    projection_scene();
    panel(&c, 2, 1, 1, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 640.0 / 480.0, 1.0, 500.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    projection_scene();
    return canvas_save(&c, dir, "04_projections.png");
}

/* Every primitive type on the same eight vertices. */
static int figure_primitives(const char *dir)
{
    static const GLenum modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                     GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    canvas c;
    if (canvas_open_with_page(&c, 1000, 400, dir, "05_primitives.svg")) return -1;
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(6);
    glLineWidth(2);
    for (int m = 0; m < 10; m++) {
        panel(&c, 5, 2, m % 5, m / 5);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.2, 1.2, -1.2, 1.2, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBegin(modes[m]);
        for (int i = 0; i < 8; i++) {
            float a, r;
            float x, y;
            if (modes[m] == GL_TRIANGLE_STRIP || modes[m] == GL_QUAD_STRIP) {
                x = -0.9f + 0.6f * (float)(i / 2);
                y = (i % 2) ? 0.6f : -0.6f;
            } else if (modes[m] == GL_TRIANGLE_FAN) {
                a = (float)M_PI * (float)i / 7.0f;
                x = i == 0 ? 0.0f : cosf(a - 0.4f) * 0.95f;
                y = i == 0 ? -0.8f : sinf(a - 0.4f) * 0.95f;
            } else {
                a = 2.0f * (float)M_PI * (float)i / 8.0f;
                r = (modes[m] == GL_POLYGON || modes[m] == GL_LINE_LOOP) ? 0.9f : (i % 2 ? 0.45f : 0.9f);
                x = cosf(a) * r;
                y = sinf(a) * r;
            }
            glColor3f(0.5f + 0.5f * cosf((float)i), 0.5f + 0.5f * sinf((float)i * 1.7f), (float)i / 8.0f);
            glVertex2f(x, y);
        }
        glEnd();
    }
    return canvas_save(&c, dir, "05_primitives.png");
}

/* "Ambient, diffuse and specular light": formula (4) term by term, and a
 * spot light. */
static int figure_lighting(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 1280, 320)) return -1;
    glClearColor(0, 0, 0, 1);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLUquadric *q = gluNewQuadric();
    for (int p = 0; p < 4; p++) {
        panel(&c, 4, 1, p, 0);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45.0, 1.0, 1.0, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        GLfloat zero[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1}, amb[4] = {0.3f, 0.3f, 0.3f, 1};
        GLfloat pos[4] = {2, 3, 4, p == 3 ? 1.0f : 0.0f};
        GLfloat lamb[4] = {0.4f, 0.4f, 0.4f, 1};
        GLfloat dim[4] = {0.08f, 0.08f, 0.08f, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, p == 0 ? amb : p == 3 ? dim : zero);
        glLightfv(GL_LIGHT0, GL_AMBIENT, p == 0 ? lamb : zero);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, p >= 1 ? white : zero);
        glLightfv(GL_LIGHT0, GL_SPECULAR, p >= 2 ? white : zero);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        if (p == 3) {
            /* aimed at a point on the sphere's upper left, with a cone
             * narrower than the sphere so its edge shows */
            GLfloat dir3[3] = {-2.6f, -2.4f, -8.0f};
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir3);
            glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 9.0f);
            glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
        }
        GLfloat mat_amb[4] = {0.2f, 0.4f, 1.0f, 1}, mat_dif[4] = {0.2f, 0.4f, 1.0f, 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT, mat_amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_dif);
        glMaterialfv(GL_FRONT, GL_SPECULAR, white);
        glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
        glTranslatef(0, 0, -5);
        gluSphere(q, 1.5, 96, 64);
        glDisable(GL_LIGHTING);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    }
    gluDeleteQuadric(q);
    return canvas_save(&c, dir, "06_lighting.png");
}

/* GLU quadrics, lit, in fill style and in line style. */
static int figure_quadrics(const char *dir)
{
    canvas c;
    if (canvas_open(&c, 1200, 480)) return -1;
    glClearColor(0.95f, 0.95f, 0.95f, 1);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    for (int p = 0; p < 10; p++) {
        panel(&c, 5, 2, p % 5, p / 5);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(40.0, 1.0, 1.0, 50.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0, 2.5, 6, 0, 0, 0, 0, 1, 0);
        bool lines = p >= 5;
        gluQuadricDrawStyle(q, lines ? GLU_LINE : GLU_FILL);
        if (lines) {
            glDisable(GL_LIGHTING);
            glColor3f(0.1f, 0.2f, 0.5f);
        } else {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            GLfloat pos[4] = {3, 5, 4, 0}, col[4] = {0.9f, 0.5f, 0.2f, 1}, spec[4] = {1, 1, 1, 1};
            glLightfv(GL_LIGHT0, GL_POSITION, pos);
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, col);
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
        }
        glRotatef(-90, 1, 0, 0);
        switch (p % 5) {
        case 0: gluSphere(q, 1.6, 32, 20); break;
        case 1: glTranslatef(0, 0, -1.2f); gluCylinder(q, 1.0, 1.0, 2.4, 32, 6); break;
        case 2: glTranslatef(0, 0, -1.2f); gluCylinder(q, 1.4, 0.0, 2.6, 32, 6); break;
        case 3: gluDisk(q, 0.6, 1.8, 32, 4); break;
        default: gluPartialDisk(q, 0.6, 1.8, 32, 4, 30, 250); break;
        }
    }
    gluDeleteQuadric(q);
    return canvas_save(&c, dir, "07_quadrics.png");
}

/* One frame of the hidden-surface figure: colour and 24-bit depth. */
typedef struct hsr_frame {
    uint8_t *rgba;
    uint32_t *depth;
} hsr_frame;

/* Draws tests/hsr's lit spheres and tori (depth-tested, none touching
 * another) with `method` and saves the image; the frame is read back first. */
static int hsr_draw(const char *dir, const char *name, GLenum method, int w, int h, hsr_frame *f)
{
    canvas c;
    if (canvas_open(&c, w, h)) return -1;
    softglHiddenSurface(method);
    hsr_scene_solids(w, h, 32);
    f->rgba = malloc((size_t)w * (size_t)h * 4);
    f->depth = malloc((size_t)w * (size_t)h * sizeof *f->depth);
    if (f->rgba && f->depth) {
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, f->rgba);
        glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f->depth);
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++) f->depth[i] >>= 8; /* the 24 bits, replicated into 32 */
    }
    int rc = canvas_save(&c, dir, name);
    return f->rgba && f->depth ? rc : -1;
}

/* "Hidden surface removal": one scene with the z-buffer, depth sort and
 * scan-line, and the pixels where the two others differ from the z-buffer
 * (the z-buffer's image in grey, red where depth sort differs, blue where
 * scan-line does, magenta where both), with one line of counts. */
static int figure_hidden_surface(const char *dir)
{
    enum { W = 640, H = 480 };
    static const GLenum methods[3] = {GL_ZBUFFER_SOFTGL, GL_DEPTH_SORT_SOFTGL, GL_SCANLINE_SOFTGL};
    static const char *names[3] = {"08_hsr_zbuffer.png", "08_hsr_depth_sort.png", "08_hsr_scanline.png"};
    hsr_frame f[3] = {{NULL, NULL}, {NULL, NULL}, {NULL, NULL}};
    uint8_t *differs[2] = {malloc(W * H), malloc(W * H)}, *marks = malloc(W * H * 4);
    int rc = differs[0] && differs[1] && marks ? 0 : -1;
    for (int m = 0; m < 3 && rc == 0; m++) rc = hsr_draw(dir, names[m], methods[m], W, H, &f[m]);
    if (rc == 0) {
        hsr_diff d[2];
        for (int m = 0; m < 2; m++)
            d[m] = hsr_compare(f[0].rgba, f[0].depth, f[m + 1].rgba, f[m + 1].depth, W * H, 16, differs[m]);
        for (size_t i = 0; i < W * H; i++) {
            const uint8_t *p = &f[0].rgba[4 * i];
            uint8_t grey = (uint8_t)(64 + (p[0] * 30 + p[1] * 59 + p[2] * 11) / 200);
            uint8_t *q = &marks[4 * i];
            q[0] = differs[0][i] ? 255 : differs[1][i] ? 0 : grey;
            q[1] = differs[0][i] || differs[1][i] ? 0 : grey;
            q[2] = differs[1][i] ? 255 : differs[0][i] ? 0 : grey;
            q[3] = 255;
        }
        char path[4096];
        snprintf(path, sizeof path, "%s/08_hsr_differences.png", dir);
        rc = png_write_rgba_bottom_up(path, marks, W, H);
        if (rc == 0) printf("%s\n", path);
        else fprintf(stderr, "softgl_course: cannot write %s\n", path);
        printf("hsr: pixels differing from the z-buffer: depth_sort %d (%d at equal depth, %d near, %d wrong), "
               "scanline %d (%d at equal depth, %d near, %d wrong)\n",
               d[0].colour, d[0].equal, d[0].near, d[0].wrong, d[1].colour, d[1].equal, d[1].near, d[1].wrong);
    }
    for (int m = 0; m < 3; m++) free(f[m].rgba), free(f[m].depth);
    free(differs[0]), free(differs[1]), free(marks);
    return rc;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "out";
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "softgl_course: cannot create %s\n", dir);
        return 1;
    }
    int failures = 0;
    failures += figure_red_triangle(dir) != 0;
    failures += figure_vertex_colours(dir) != 0;
    failures += figure_transformations(dir) != 0;
    failures += figure_projections(dir) != 0;
    failures += figure_primitives(dir) != 0;
    failures += figure_lighting(dir) != 0;
    failures += figure_quadrics(dir) != 0;
    failures += figure_hidden_surface(dir) != 0;
    return failures ? 1 : 0;
}
