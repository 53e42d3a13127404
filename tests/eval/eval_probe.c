/* Evaluators, feedback and selection as a plain OSMesa client of the
 * SYSTEM headers and libOSMesa.so.8 (no rpath): eval_mesa_test runs it
 * twice, with LD_LIBRARY_PATH unset (Mesa's llvmpipe) and pointing at
 * softgl's build/lib, and compares the output.
 *
 * Output, one item per line:
 *   S <name>                      a scene starts
 *   P <kind> <n> v...             a fed-back primitive, canonical (below)
 *   H <names> <zmin> <zmax> n...  a hit record
 *   R <value>                     glRenderMode's return value
 *   E <hex>                       glGetError after the scene
 *   I <w> <h> <hex RGBA rows>     a rendered image
 *   V ...                         other values (must be equal)
 *
 * Canonical primitives, so that choices the spec leaves open do not count
 * as differences: polygons as the triangles of the fan from their first
 * vertex (llvmpipe reports clipped polygons as such a fan); each triangle
 * rotated to start at its smallest vertex (llvmpipe rotates the vertices);
 * GL_LINE_RESET_TOKEN as GL_LINE_TOKEN (llvmpipe emits the reset token only
 * for edges of unfilled polygons, softgl whenever the stipple is reset, as
 * spec 5.3 says). With `sorted` the primitives of a scene are sorted too
 * (the order of a polygon's edges in GL_LINE mode). */
#define GL_GLEXT_PROTOTYPES
#include "sgl_maps.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96
static unsigned char pixels[W * H * 4];
static GLfloat fb[1 << 16];

typedef struct prim {
    int kind; /* 1 point, 2 line, 3 triangle, 4 pass-through, 5 bitmap, 6 draw, 7 copy pixels */
    int n;    /* values */
    float v[64];
} prim;
static prim prims[8192];
static int nprims;

static int vsize(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12; /* GL_4D_COLOR_TEXTURE */
    }
}

static int vcmp(const float *a, const float *b, int k)
{
    for (int i = 0; i < k; i++) {
        /* compare on a coarse grid so float noise cannot reorder */
        long x = lroundf(a[i] * 64), y = lroundf(b[i] * 64);
        if (x != y) return x < y ? -1 : 1;
    }
    return 0;
}

static void add_tri(const float *a, const float *b, const float *c, int k)
{
    const float *t[3] = {a, b, c};
    int s = 0;
    for (int i = 1; i < 3; i++)
        if (vcmp(t[i], t[s], k) < 0) s = i;
    prim *p = &prims[nprims++];
    p->kind = 3;
    p->n = 3 * k;
    for (int i = 0; i < 3; i++) memcpy(&p->v[i * k], t[(s + i) % 3], (size_t)k * sizeof(float));
}

static void parse(int count, GLenum type)
{
    int k = vsize(type), i = 0;
    nprims = 0;
    while (i < count) {
        int tok = (int)fb[i++];
        prim *p;
        switch (tok) {
        case GL_POINT_TOKEN:
        case GL_BITMAP_TOKEN:
        case GL_DRAW_PIXEL_TOKEN:
        case GL_COPY_PIXEL_TOKEN:
            p = &prims[nprims++];
            p->kind = tok == GL_POINT_TOKEN ? 1 : tok == GL_BITMAP_TOKEN ? 5 : tok == GL_DRAW_PIXEL_TOKEN ? 6 : 7;
            p->n = k;
            memcpy(p->v, &fb[i], (size_t)k * sizeof(float));
            i += k;
            break;
        case GL_LINE_TOKEN:
        case GL_LINE_RESET_TOKEN:
            p = &prims[nprims++];
            p->kind = 2;
            p->n = 2 * k;
            memcpy(p->v, &fb[i], (size_t)(2 * k) * sizeof(float));
            i += 2 * k;
            break;
        case GL_POLYGON_TOKEN: {
            int n = (int)fb[i++];
            for (int j = 1; j + 1 < n; j++) add_tri(&fb[i], &fb[i + j * k], &fb[i + (j + 1) * k], k);
            i += n * k;
            break;
        }
        case GL_PASS_THROUGH_TOKEN:
            p = &prims[nprims++];
            p->kind = 4;
            p->n = 1;
            p->v[0] = fb[i++];
            break;
        default:
            printf("X bad token %d at %d\n", tok, i - 1);
            return;
        }
    }
}

static int prim_cmp(const void *a, const void *b)
{
    const prim *p = a, *q = b;
    if (p->kind != q->kind) return p->kind - q->kind;
    if (p->n != q->n) return p->n - q->n;
    return vcmp(p->v, q->v, p->n);
}

static void print_prims(int sorted)
{
    if (sorted) qsort(prims, (size_t)nprims, sizeof(prim), prim_cmp);
    for (int i = 0; i < nprims; i++) {
        printf("P %d %d", prims[i].kind, prims[i].n);
        for (int j = 0; j < prims[i].n; j++) printf(" %.6g", prims[i].v[j]);
        printf("\n");
    }
}

static GLenum fb_type;
static void begin_fb(const char *name, GLenum type)
{
    printf("S %s\n", name);
    fb_type = type;
    glFeedbackBuffer(sizeof(fb) / sizeof(fb[0]), type, fb);
    glRenderMode(GL_FEEDBACK);
}

static void end_fb(int sorted)
{
    int n = glRenderMode(GL_RENDER);
    printf("R %d\n", n < 0 ? -1 : 0);
    if (n > 0) parse(n, fb_type);
    else nprims = 0;
    print_prims(sorted);
    printf("E %x\n", glGetError());
}

static void image(void)
{
    glFinish();
    printf("I %d %d ", W, H);
    for (int i = 0; i < W * H * 4; i++) printf("%02x", pixels[i]);
    printf("\n");
}

static void reset_state(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_AUTO_NORMAL);
    for (GLenum t = GL_MAP1_COLOR_4; t <= GL_MAP1_VERTEX_4; t++) glDisable(t);
    for (GLenum t = GL_MAP2_COLOR_4; t <= GL_MAP2_VERTEX_4; t++) glDisable(t);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* ---- the maps used by several scenes ---- */

static const GLfloat curve[5][3] = {{-0.9f, -0.8f, 0}, {-0.5f, 0.9f, 0.3f}, {0.1f, -0.9f, -0.2f}, {0.5f, 0.8f, 0.5f}, {0.9f, -0.3f, 0}};
static const GLfloat curve_color[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0.2f, 0.3f, 1, 1}};

static GLfloat patch[4][4][3];
static GLfloat patch_color[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0.2f, 1}}};
static GLfloat patch_tex[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};
static GLfloat rational[3][3][4];

static void make_maps(void)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = -0.85f + 0.57f * i + 0.05f * (j == 2);
            patch[i][j][1] = -0.8f + 0.53f * j + 0.07f * (i == 1);
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.7f : -0.3f + 0.1f * i;
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            float w = (i == 1 || j == 1) ? 0.7071f : 1.0f;
            rational[i][j][0] = (-0.8f + 0.8f * i) * w;
            rational[i][j][1] = (-0.8f + 0.8f * j) * w;
            rational[i][j][2] = (i == 1 && j == 1 ? 0.6f : 0.0f) * w;
            rational[i][j][3] = w;
        }
}

static void set_curve(void)
{
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 5, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &curve_color[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
}

static void set_patch(void)
{
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &patch_color[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &patch_tex[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
}

static void lights(void)
{
    GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, dif[4] = {0.9f, 0.8f, 0.7f, 1}, amb[4] = {0.1f, 0.1f, 0.1f, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 6);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -2.8f);
    glRotatef(-35, 1, 0.2f, 0);
}

/* ---- scenes ---- */

static void scenes(void)
{
    static GLuint sel[4096];
    make_maps();

    /* Evaluated curve: points, lines, a grid off the domain, EvalPoint, EvalCoord. */
    reset_state();
    set_curve();
    begin_fb("curve_mesh_points", GL_3D_COLOR);
    glMapGrid1f(17, 0.0f, 1.0f);
    glEvalMesh1(GL_POINT, 0, 17);
    end_fb(0);
    begin_fb("curve_mesh_line", GL_3D_COLOR);
    glMapGrid1f(23, 0.1f, 0.95f);
    glEvalMesh1(GL_LINE, 2, 21);
    end_fb(0);
    begin_fb("curve_evalcoord", GL_4D_COLOR_TEXTURE);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 10; i++) glEvalCoord1f(i / 10.0f);
    glEvalCoord1d(1.2);
    GLdouble u = 0.33;
    glEvalCoord1dv(&u);
    glEnd();
    glBegin(GL_POINTS);
    glEvalPoint1(3);
    glEvalPoint1(-2);
    glEnd();
    end_fb(0);
    /* Map domain other than [0,1] and reversed. */
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, -1.0f, 3, 5, &curve[0][0]);
    begin_fb("curve_reversed_domain", GL_3D);
    glMapGrid1f(9, -1.0f, 2.0f);
    glEvalMesh1(GL_LINE, 0, 9);
    end_fb(0);

    /* Patch: fill, line, point meshes with colour and texture maps. */
    reset_state();
    set_patch();
    begin_fb("patch_fill", GL_3D_COLOR_TEXTURE);
    glMapGrid2f(6, 0, 1, 5, 0, 1);
    glEvalMesh2(GL_FILL, 0, 6, 0, 5);
    end_fb(0);
    begin_fb("patch_line", GL_3D_COLOR);
    glMapGrid2f(4, 0.1f, 0.9f, 3, 0.2f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 4, 1, 3);
    end_fb(0);
    begin_fb("patch_point", GL_3D_COLOR);
    glEvalMesh2(GL_POINT, 1, 3, 0, 2);
    glBegin(GL_POINTS);
    glEvalPoint2(2, 1);
    glEvalCoord2f(0.25f, 0.75f);
    glEnd();
    end_fb(0);
    /* Perspective, lit, AUTO_NORMAL (normals seen through the lighting). */
    reset_state();
    set_patch();
    glDisable(GL_MAP2_COLOR_4);
    perspective();
    lights();
    glEnable(GL_AUTO_NORMAL);
    begin_fb("patch_autonormal_lit", GL_4D_COLOR_TEXTURE);
    glMapGrid2f(5, 0, 1, 5, 0, 1);
    glEvalMesh2(GL_FILL, 0, 5, 0, 5);
    end_fb(0);
    /* Normal map instead of AUTO_NORMAL. */
    glDisable(GL_AUTO_NORMAL);
    {
        GLfloat nrm[2][2][3] = {{{0, 0, 1}, {0.6f, 0, 0.8f}}, {{0, 0.6f, 0.8f}, {-0.6f, 0, 0.8f}}};
        glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 2, 0, 1, 3, 2, &nrm[0][0][0]);
        glEnable(GL_MAP2_NORMAL);
    }
    begin_fb("patch_normal_map_lit", GL_3D_COLOR);
    glEvalMesh2(GL_FILL, 0, 5, 0, 5);
    end_fb(0);
    /* Rational (VERTEX_4) patch with AUTO_NORMAL. */
    reset_state();
    perspective();
    lights();
    glEnable(GL_AUTO_NORMAL);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 12, 3, 0, 1, 4, 3, &rational[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    begin_fb("rational_patch_lit", GL_4D_COLOR_TEXTURE);
    glMapGrid2f(4, 0, 1, 4, 0, 1);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    end_fb(0);
    /* Reversed v domain with AUTO_NORMAL: the normal's orientation. */
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 12, 3, 1, 0, 4, 3, &rational[0][0][0]);
    begin_fb("rational_reversed_lit", GL_3D_COLOR);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    end_fb(0);

    /* Display lists: maps and meshes compiled, then executed. */
    reset_state();
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &patch[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        glMapGrid2f(3, 0, 1, 3, 0, 1);
        glEvalMesh2(GL_FILL, 0, 3, 0, 3);
        glBegin(GL_POINTS);
        glEvalCoord2f(0.5f, 0.5f);
        glEvalPoint2(1, 2);
        glEnd();
        glEndList();
        glDisable(GL_MAP2_VERTEX_3);
        begin_fb("display_list", GL_3D);
        glCallList(l);
        end_fb(0);
        glDeleteLists(l, 1);
    }

    /* Plain primitives in feedback. */
    reset_state();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    begin_fb("prims_ortho", GL_3D_COLOR);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glVertex3f(3, 4, 0.5f);
    glVertex3f(-3, 4, 0);
    glVertex3f(95.5f, 4, 0);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(0, 1, 0);
    glVertex2f(1, 1);
    glVertex2f(50, 60);
    glVertex2f(-10, 20);
    glVertex2f(120, 30);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(10, 10);
    glColor3f(0, 0, 1);
    glVertex2f(20, 80);
    glVertex2f(150, 40);
    glEnd();
    glPassThrough(42.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(10, 10, 0.2f);
    glColor3f(0, 1, 1);
    glVertex3f(80, 20, -0.4f);
    glColor3f(1, 0, 1);
    glVertex3f(30, 70, 0.9f);
    glVertex3f(60, 10, 0);   /* clipped by x = W */
    glVertex3f(140, 10, 0);
    glVertex3f(60, 50, 0);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 6; i++) glVertex2f(10.0f + 15 * (i / 2), 20.0f + 30 * (i & 1));
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(50, 50);
    glVertex2f(70, 52);
    glVertex2f(75, 70);
    glVertex2f(60, 85);
    glVertex2f(45, 70);
    glEnd();
    end_fb(0);
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    begin_fb("prims_cull_line_mode", GL_2D);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(80, 20);
    glVertex2f(30, 70);
    glVertex2f(10, 10);   /* clockwise: culled */
    glVertex2f(30, 70);
    glVertex2f(80, 20);
    glEnd();
    end_fb(1);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    begin_fb("prims_point_mode", GL_3D);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(80, 20);
    glVertex2f(30, 70);
    glEnd();
    end_fb(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* overflow */
    printf("S overflow\n");
    glFeedbackBuffer(10, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(80, 20);
    glVertex2f(30, 70);
    glEnd();
    printf("R %d\n", glRenderMode(GL_RENDER));
    printf("E %x\n", glGetError());

    /* Selection. */
    printf("S select\n");
    glSelectBuffer(4096, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    glBegin(GL_TRIANGLES);
    glVertex3f(10, 10, 0.5f);
    glVertex3f(30, 10, 0.1f);
    glVertex3f(30, 30, -0.7f);
    glEnd();
    glLoadName(8);
    glBegin(GL_POINTS);
    glVertex3f(-10, 10, 0.5f); /* outside: no hit */
    glEnd();
    glPushName(9);
    glBegin(GL_LINES);
    glVertex3f(-10, 10, 0.9f); /* clipped: z of the clipped end */
    glVertex3f(50, 40, -0.3f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(20, 20, 0.25f);
    glEnd();
    glPopName();
    glPushName(10);
    glPushName(11);
    glRectf(5, 5, 20, 20);
    glInitNames();
    glPushName(12);
    {
        GLfloat pts[2][3] = {{10, 10, 0.3f}, {40, 50, -0.3f}};
        glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &pts[0][0]);
        glEnable(GL_MAP1_VERTEX_3);
        glMapGrid1f(4, 0, 1);
        glEvalMesh1(GL_LINE, 0, 4);
        glDisable(GL_MAP1_VERTEX_3);
    }
    int hits = glRenderMode(GL_RENDER);
    printf("R %d\n", hits);
    for (int h = 0, i = 0; h < hits; h++) {
        GLuint n = sel[i];
        printf("H %u %u %u", n, sel[i + 1], sel[i + 2]);
        for (GLuint j = 0; j < n; j++) printf(" %u", sel[i + 3 + j]);
        printf("\n");
        i += 3 + (int)n;
    }
    printf("E %x\n", glGetError());


    /* Pixel rectangles and the raster position in feedback and selection. */
    reset_state();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    {
        static const GLubyte bits[8] = {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff};
        static const GLubyte rgba[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};
        begin_fb("pixels_feedback", GL_4D_COLOR_TEXTURE);
        glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
        glTexCoord4f(1, 2, 3, 4);
        glRasterPos3f(10, 20, 0.5f);
        glBitmap(8, 8, 0, 0, 5, 3, bits);
        glBitmap(8, 8, 0, 0, 5, 3, bits); /* at the moved position */
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glCopyPixels(0, 0, 2, 2, GL_COLOR);
        glRasterPos2f(-5, 10); /* invalid: nothing */
        glBitmap(8, 8, 0, 0, 5, 3, bits);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glWindowPos2f(30, 40);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        end_fb(0);
        glLoadIdentity();
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        perspective();
        begin_fb("pixels_feedback_perspective", GL_4D_COLOR_TEXTURE);
        glRasterPos3f(0.1f, 0.2f, 0.3f);
        glCopyPixels(0, 0, 2, 2, GL_COLOR);
        end_fb(0);
        reset_state();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        printf("S pixels_select\n");
        glSelectBuffer(4096, sel);
        glRenderMode(GL_SELECT);
        glPushName(1);
        glRasterPos3f(10, 20, 0.5f);
        glBitmap(8, 8, 0, 0, 5, 3, bits);
        glLoadName(2);
        glRasterPos2f(-5, 10);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glLoadName(3);
        glWindowPos3f(3, 4, 0.25f);
        glLoadName(4);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        int h = glRenderMode(GL_RENDER);
        printf("R %d\n", h);
        for (int k = 0, i = 0; k < h; k++) {
            printf("H %u %u %u", sel[i], sel[i + 1], sel[i + 2]);
            for (GLuint j = 0; j < sel[i]; j++) printf(" %u", sel[i + 3 + j]);
            printf("\n");
            i += 3 + (int)sel[i];
        }
        printf("E %x\n", glGetError());
    }

    /* Rendered: the lit patch, the coloured flat patch, the curve. */
    reset_state();
    set_patch();
    glEnable(GL_DEPTH_TEST);
    printf("S render_patch_color\n");
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    image();
    reset_state();
    set_patch();
    glDisable(GL_MAP2_COLOR_4);
    glEnable(GL_DEPTH_TEST);
    perspective();
    lights();
    glEnable(GL_AUTO_NORMAL);
    printf("S render_patch_lit\n");
    glMapGrid2f(10, 0, 1, 10, 0, 1);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    image();
    reset_state();
    set_curve();
    printf("S render_curve\n");
    glMapGrid1f(40, 0, 1);
    glEvalMesh1(GL_LINE, 0, 40);
    glPointSize(3);
    glMapGrid1f(8, 0, 1);
    glEvalMesh1(GL_POINT, 0, 8);
    glPointSize(1);
    image();
    reset_state();
    set_patch();
    printf("S render_patch_wire\n");
    glMapGrid2f(7, 0, 1, 7, 0, 1);
    glEvalMesh2(GL_LINE, 0, 7, 0, 7);
    image();
}


/* A real client of the evaluators: Debian's libGLU, opened by its full
 * path (SYSTEM_LIBGLU, found by the build where the loader finds it) (so build/lib's own libGLU cannot stand in) with RTLD_NOW, which
 * fails if the GL library lacks any symbol it imports. Its NURBS renderer
 * draws through glMap2f/glMapGrid2f/glEvalMesh2 inside
 * glPushAttrib(GL_EVAL_BIT). */
static void glu_nurbs(void)
{
    void *glu = dlopen(SYSTEM_LIBGLU, RTLD_NOW | RTLD_GLOBAL);
    printf("S glu_dlopen\nV %s\n", glu ? "ok" : "failed");
    if (!glu) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return;
    }
    GLUnurbs *(*new_nurbs)(void) = (GLUnurbs * (*)(void)) dlsym(glu, "gluNewNurbsRenderer");
    void (*del_nurbs)(GLUnurbs *) = (void (*)(GLUnurbs *))dlsym(glu, "gluDeleteNurbsRenderer");
    void (*prop)(GLUnurbs *, GLenum, GLfloat) = (void (*)(GLUnurbs *, GLenum, GLfloat))dlsym(glu, "gluNurbsProperty");
    void (*bsurf)(GLUnurbs *) = (void (*)(GLUnurbs *))dlsym(glu, "gluBeginSurface");
    void (*esurf)(GLUnurbs *) = (void (*)(GLUnurbs *))dlsym(glu, "gluEndSurface");
    void (*surf)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLint, GLfloat *, GLint, GLint, GLenum) =
        (void (*)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLint, GLfloat *, GLint, GLint, GLenum))dlsym(glu, "gluNurbsSurface");
    void (*bcurve)(GLUnurbs *) = (void (*)(GLUnurbs *))dlsym(glu, "gluBeginCurve");
    void (*ecurve)(GLUnurbs *) = (void (*)(GLUnurbs *))dlsym(glu, "gluEndCurve");
    void (*ncurve)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLenum) =
        (void (*)(GLUnurbs *, GLint, GLfloat *, GLint, GLfloat *, GLint, GLenum))dlsym(glu, "gluNurbsCurve");
    if (!new_nurbs || !del_nurbs || !prop || !bsurf || !esurf || !surf || !bcurve || !ecurve || !ncurve) return;
    static GLfloat ctl[5][4][3];
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 4; j++) {
            ctl[i][j][0] = -0.85f + 0.42f * i;
            ctl[i][j][1] = -0.8f + 0.53f * j;
            ctl[i][j][2] = ((i >= 1 && i <= 3) && (j == 1 || j == 2)) ? 0.6f - 0.2f * (i == 2) : -0.2f;
        }
    GLfloat uk[9] = {0, 0, 0, 0, 0.5f, 1, 1, 1, 1}, vk[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat cp[4][3] = {{-0.9f, 0.8f, 0}, {-0.3f, -0.9f, 0}, {0.3f, 0.9f, 0}, {0.9f, -0.8f, 0}};
    for (int pass = 0; pass < 2; pass++) {
        reset_state();
        perspective();
        lights();
        glEnable(GL_AUTO_NORMAL);
        glEnable(GL_DEPTH_TEST);
        if (pass == 0) begin_fb("glu_nurbs_feedback", GL_3D_COLOR);
        GLUnurbs *n = new_nurbs();
        prop(n, GLU_SAMPLING_TOLERANCE, 20.0f);
        bsurf(n);
        surf(n, 9, uk, 8, vk, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        esurf(n);
        glDisable(GL_LIGHTING);
        bcurve(n);
        ncurve(n, 8, vk, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3);
        ecurve(n);
        del_nurbs(n);
        if (pass == 0) {
            end_fb(0);
            /* GLU enabled the maps inside glPushAttrib(GL_EVAL_BIT) */
            printf("S glu_nurbs_state\nV %d %d\n", glIsEnabled(GL_MAP2_VERTEX_3), glIsEnabled(GL_MAP1_VERTEX_3));
        } else {
            printf("S render_glu_nurbs\n");
            image();
        }
    }
}

/* The library really mapped for OSMesa: the system's, or softgl's
 * (tests/ref/sgl_maps.c decides by file names). */
static void which_osmesa(void)
{
    char lib[1024];
    int n = sgl_mapped_osmesa(lib, sizeof lib);
    fprintf(stderr, "osmesa: %s (%d implementation%s)\n", n ? lib : "?", n, n == 1 ? "" : "s");
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, W, H)) return 2;
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    which_osmesa();
    scenes();
    glu_nurbs();
    OSMesaDestroyContext(c);
    return 0;
}
