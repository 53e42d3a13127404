/*
 * glu_nurbs_render LIBGLU — draw NURBS scenes with the given libGLU on softgl
 * (an OSMesa buffer) and write, for each scene, a line "name W H" followed by
 * W*H*4 bytes of RGBA.  test_nurbs.cpp runs it with the system GLU (Mesa's
 * SGI-derived libGLU, reaching softgl through libOpenGL.so.0 in build/lib, as
 * glu_render does for quadrics) and with ours, and compares the images.
 *
 * Scenes:
 *   molehill          the GLUT/PyOpenGL "molehill" demo: four bicubic Bezier
 *                     patches (knots {0,0,0,0,1,1,1,1}, 4x4 control points),
 *                     lit, GL_AUTO_NORMAL, GLU_SAMPLING_TOLERANCE 25, GLU_FILL
 *   molehill_outline  the same in GLU_OUTLINE_POLYGON
 *   molehill_patch    the same in GLU_OUTLINE_PATCH
 *   trimmed           a lit bicubic patch with a square outer trim and a
 *                     clockwise hole made of a piecewise-linear and a NURBS piece
 *   curve             a cubic B-spline curve of 7 control points (GL_MAP1_VERTEX_3)
 *
 * With NURBS_TRACE set, glMapGrid2f calls are echoed to stderr (the system GLU
 * draws untrimmed patches through the evaluators), which shows the reference's
 * sample counts.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 200
#define H 200

static void *lib;
static void *sym(const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "glu_nurbs_render: %s missing\n", name);
        exit(2);
    }
    return p;
}
#define GLU(name) ((__typeof__(&name))sym(#name))

/* Diagnostic interposition: see the file comment. */
static int tracing(void) { return getenv("NURBS_TRACE") != NULL; }
#define REAL(name) static __typeof__(&name) real; if (!real) real = (__typeof__(&name))dlsym(RTLD_NEXT, #name)
__attribute__((visibility("default"))) void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1,
                                                        GLfloat v2)
{
    REAL(glMapGrid2f);
    if (tracing()) fprintf(stderr, "glMapGrid2f %d %g %g %d %g %g\n", un, u1, u2, vn, v1, v2);
    real(un, u1, u2, vn, v1, v2);
}
__attribute__((visibility("default"))) void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                                                        GLdouble v2)
{
    REAL(glMapGrid2d);
    if (tracing()) fprintf(stderr, "glMapGrid2d %d %g %g %d %g %g\n", un, u1, u2, vn, v1, v2);
    real(un, u1, u2, vn, v1, v2);
}
__attribute__((visibility("default"))) void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    REAL(glEvalMesh2);
    if (tracing()) fprintf(stderr, "glEvalMesh2 %#x %d %d %d %d\n", mode, i1, i2, j1, j2);
    real(mode, i1, i2, j1, j2);
}
__attribute__((visibility("default"))) void glBegin(GLenum mode)
{
    REAL(glBegin);
    if (tracing()) fprintf(stderr, "glBegin %#x\n", mode);
    real(mode);
}

static unsigned char buf[W * H * 4];
static GLenum last_error;
static void GLAPIENTRY on_error(GLenum e) { last_error = e; }

static void emit(const char *name)
{
    glFinish();
    printf("%s %d %d %u\n", name, W, H, last_error);
    fwrite(buf, 1, sizeof buf, stdout);
    last_error = 0;
}

static GLUnurbs *new_nurbs(void)
{
    GLUnurbs *n = GLU(gluNewNurbsRenderer)();
    GLU(gluNurbsCallback)(n, GLU_NURBS_ERROR, (_GLUfuncptr)on_error);
    return n;
}

static void molehill(GLenum mode)
{
    static const GLfloat red[] = { 0.7f, 0.0f, 0.1f, 1.0f }, green[] = { 0.0f, 0.7f, 0.1f, 1.0f },
                         blue[] = { 0.0f, 0.1f, 0.7f, 1.0f }, yellow[] = { 0.7f, 0.8f, 0.1f, 1.0f },
                         spec[] = { 1.0f, 1.0f, 1.0f, 1.0f }, shin[] = { 100.0f };
    GLfloat knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    GLfloat p1[4][4][3], p2[4][4][3], p3[4][4][3], p4[4][4][3];
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            int mid = (u == 1 || u == 2) && (v == 1 || v == 2);
            p1[u][v][0] = 2.0f * u;
            p1[u][v][1] = 2.0f * v;
            p1[u][v][2] = mid ? 6.0f : 0.0f;
            p2[u][v][0] = 2.0f * (u - 3.0f);
            p2[u][v][1] = 2.0f * (v - 3.0f);
            p2[u][v][2] = mid ? (u == 1 && v == 1 ? 15.0f : -2.0f) : 0.0f;
            p3[u][v][0] = 2.0f * (u - 3.0f);
            p3[u][v][1] = 2.0f * v;
            p3[u][v][2] = mid ? (u == 1 && v == 2 ? 11.0f : 2.0f) : 0.0f;
            p4[u][v][0] = 2.0f * u;
            p4[u][v][1] = 2.0f * (v - 3.0f);
            p4[u][v][2] = (u >= 1 && (v == 1 || v == 2)) ? (v == 1 ? -2.0f : 5.0f) : 0.0f;
        }
    p1[3][3][2] = 6.0f;
    p2[0][0][2] = -2.0f;
    p1[0][0][2] = 1.0f;
    p2[3][3][2] = 1.0f;
    p3[3][0][2] = 1.0f;
    p4[0][3][2] = 1.0f;

    glViewport(0, 0, W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_SHININESS, shin);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    GLU(gluPerspective)(55.0, 1.0, 2.0, 24.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -15.0f);
    glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
    GLUnurbs *n = new_nurbs();
    GLU(gluNurbsProperty)(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    GLU(gluNurbsProperty)(n, GLU_DISPLAY_MODE, (GLfloat)mode);
    const GLfloat *mats[4] = { red, green, blue, yellow };
    GLfloat *pts[4] = { &p1[0][0][0], &p2[0][0][0], &p3[0][0][0], &p4[0][0][0] };
    for (int k = 0; k < 4; k++) {
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mats[k]);
        GLU(gluBeginSurface)(n);
        GLU(gluNurbsSurface)(n, 8, knots, 8, knots, 4 * 3, 3, pts[k], 4, 4, GL_MAP2_VERTEX_3);
        GLU(gluEndSurface)(n);
    }
    GLU(gluDeleteNurbsRenderer)(n);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_NORMALIZE);
}

static void trimmed(void)
{
    GLfloat knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    GLfloat ctl[4][4][3];
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
    GLfloat outer[5][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0, 0 } };
    /* clockwise hole: a pwl polyline from (0.75,0.5) down and around to
     * (0.25,0.5), closed by a cubic NURBS arc back over the top */
    GLfloat pwl[4][2] = { { 0.75f, 0.5f }, { 0.75f, 0.25f }, { 0.25f, 0.25f }, { 0.25f, 0.5f } };
    GLfloat cknots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    GLfloat cpts[4][2] = { { 0.25f, 0.5f }, { 0.25f, 0.8f }, { 0.75f, 0.8f }, { 0.75f, 0.5f } };
    static const GLfloat dif[] = { 0.8f, 0.6f, 0.2f, 1.0f };
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    GLU(gluPerspective)(45.0, 1.0, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    GLUnurbs *n = new_nurbs();
    GLU(gluNurbsProperty)(n, GLU_SAMPLING_TOLERANCE, 10.0f);
    GLU(gluBeginSurface)(n);
    GLU(gluNurbsSurface)(n, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    GLU(gluBeginTrim)(n);
    GLU(gluPwlCurve)(n, 5, &outer[0][0], 2, GLU_MAP1_TRIM_2);
    GLU(gluEndTrim)(n);
    GLU(gluBeginTrim)(n);
    GLU(gluPwlCurve)(n, 4, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
    GLU(gluNurbsCurve)(n, 8, cknots, 2, &cpts[0][0], 4, GLU_MAP1_TRIM_2);
    GLU(gluEndTrim)(n);
    GLU(gluEndSurface)(n);
    GLU(gluDeleteNurbsRenderer)(n);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_NORMALIZE);
}

static void curve(void)
{
    GLfloat knots[11] = { 0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4 };
    GLfloat ctl[7][3] = { { -0.9f, -0.5f, 0 }, { -0.6f, 0.8f, 0 }, { -0.3f, -0.8f, 0 }, { 0.0f, 0.7f, 0 },
                          { 0.3f, -0.7f, 0 }, { 0.6f, 0.9f, 0 }, { 0.9f, -0.2f, 0 } };
    glViewport(0, 0, W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 0.0f);
    GLUnurbs *n = new_nurbs();
    GLU(gluNurbsProperty)(n, GLU_SAMPLING_TOLERANCE, 5.0f);
    GLU(gluBeginCurve)(n);
    GLU(gluNurbsCurve)(n, 11, knots, 3, &ctl[0][0], 4, GL_MAP1_VERTEX_3);
    GLU(gluEndCurve)(n);
    GLU(gluDeleteNurbsRenderer)(n);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: glu_nurbs_render LIBGLU\n");
        return 2;
    }
    lib = dlopen(argv[1], RTLD_LAZY | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "glu_nurbs_render: %s\n", dlerror());
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "glu_nurbs_render: no OSMesa context\n");
        return 3;
    }
    molehill(GLU_FILL);
    emit("molehill");
    molehill(GLU_OUTLINE_POLYGON);
    emit("molehill_outline");
    molehill(GLU_OUTLINE_PATCH);
    emit("molehill_patch");
    trimmed();
    emit("trimmed");
    curve();
    emit("curve");
    OSMesaDestroyContext(ctx);
    return 0;
}
