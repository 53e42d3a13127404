/* An ordinary freeglut program (nothing in it knows of SOFTGL_EXPORT): a
 * 320x240 frame with smooth-shaded polygons that pierce each other, a flat
 * lit-looking solid behind them, wide and stippled lines, points, and a 2D
 * overlay drawn without the depth test: a rectangle, bitmap text
 * (glutBitmapString: glBitmap) and a glDrawPixels image. It reads its own back buffer with
 * glReadPixels just before glutSwapBuffers, writes it as a binary PPM to
 * argv[1], and exits after that one frame: the raster frame that
 * tests/export compares the exported vector page with.
 * bench/export/scene_gl2ps.c builds the same scene with gl2ps (defining
 * EXPORT_SCENE_DRAW_ONLY: draw_scene alone). */
#include <GL/freeglut.h>

#include <stdio.h>
#include <stdlib.h>

#define W 320
#define H 240

static void draw_scene(void);

#ifndef EXPORT_SCENE_DRAW_ONLY
static const char *ppm_path;

static void write_frame(void)
{
    static unsigned char px[W * H * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, px);
    FILE *f = fopen(ppm_path, "wb");
    if (!f) exit(2);
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--) fwrite(px + (size_t)y * W * 3, 1, W * 3, f);
    fclose(f);
}

static void display(void)
{
    draw_scene();
    write_frame();
    glutSwapBuffers();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s frame.ppm\n", argv[0]);
        return 2;
    }
    ppm_path = argv[1];
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(W, H);
    glutCreateWindow("export scene");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
#endif

static void draw_scene(void)
{
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);

    /* a flat grey box behind (GL_FLAT: one colour a face) */
    glShadeModel(GL_FLAT);
    static const float face_grey[6] = {0.35f, 0.45f, 0.55f, 0.65f, 0.75f, 0.5f};
    static const float cube[6][4][3] = {
        {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}}, {{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}},
        {{-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}}, {{1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1}},
        {{-1, -1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, -1, -1}}, {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}}};
    glPushMatrix();
    glTranslatef(-0.9f, -0.3f, -1.5f);
    glScalef(0.8f, 0.8f, 0.8f);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3f(face_grey[f], face_grey[f], face_grey[f] * 0.9f);
        for (int k = 0; k < 4; k++) glVertex3fv(cube[f][k]);
    }
    glEnd();
    glPopMatrix();

    /* two smooth quads piercing each other */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(-1.6f, -0.8f, 0.0f);
    glColor3f(1.0f, 0.9f, 0.1f); glVertex3f(1.6f, -0.8f, 0.0f);
    glColor3f(0.1f, 0.9f, 0.2f); glVertex3f(1.6f, 0.8f, 0.0f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(-1.6f, 0.8f, 0.0f);
    glColor3f(0.1f, 0.3f, 1.0f); glVertex3f(0.0f, -1.0f, -1.2f);
    glColor3f(0.1f, 1.0f, 1.0f); glVertex3f(0.0f, -1.0f, 1.2f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.0f, 1.0f, 1.2f);
    glColor3f(0.2f, 0.2f, 0.6f); glVertex3f(0.0f, 1.0f, -1.2f);
    glEnd();

    /* a wide line and a stippled one, in front; points */
    glLineWidth(3.0f);
    glColor3f(1.0f, 0.6f, 0.0f);
    glBegin(GL_LINES);
    glVertex3f(-1.8f, 1.1f, 0.6f); glVertex3f(1.8f, 1.1f, 0.6f);
    glEnd();
    glLineWidth(1.0f);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex3f(-1.8f, -1.2f, 0.6f); glVertex3f(1.8f, -1.2f, 0.6f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glPointSize(6.0f);
    glColor3f(0.2f, 1.0f, 0.4f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 5; i++) glVertex3f(-1.2f + 0.6f * (float)i, 1.4f, 0.6f);
    glEnd();

    /* a 2D overlay without the depth test, drawn over everything */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.95f, 0.95f, 0.2f);
    glRectf(8, 8, 72, 28);
    /* bitmap text and a pixel rectangle (glBitmap, glDrawPixels) */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(80, 12);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"softgl export");
    static unsigned char checker[16 * 16 * 3];
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            unsigned char *c = checker + 3 * (j * 16 + i);
            c[0] = ((i / 4 + j / 4) & 1) ? 255 : 40;
            c[1] = (unsigned char)(i * 16);
            c[2] = (unsigned char)(j * 16);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(292, 8);
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, checker);
}
