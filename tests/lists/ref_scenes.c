/* Reference scenes for display lists, bitmaps and pixel rectangles, run
 * once on softgl and once on Mesa (separate processes; the test picks the
 * library with LD_LIBRARY_PATH). Writes one binary RGBA image per scene
 * (W*H*4 bytes, bottom row first) to DIR/NAME.rgba and prints state
 * values to stdout, one "name value..." line each, for comparison.
 * Usage: ref_scenes DIR */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 120

static unsigned char buf[W * H * 4];
static const char *dir;

static void save(const char *name)
{
    glFinish();
    char path[512];
    snprintf(path, sizeof path, "%s/%s.rgba", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) exit(2);
    fwrite(buf, 1, sizeof buf, f);
    fclose(f);
}

static void clear(void)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

static void window_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A gear of `teeth` teeth between radii r0 (hole) and r2 (tips), of
 * thickness `width`: flat faces, the outward faces of the teeth and the
 * inner cylinder, with normals for lighting (the geometry of glxgears,
 * written out here from its description). */
static void gear(float r0, float r1, float r2, float width, int teeth, float tooth_depth)
{
    const float pi = 3.14159265f;
    float da = 2.0f * pi / (float)teeth / 4.0f;
    (void)tooth_depth;
    glShadeModel(GL_FLAT);
    glNormal3f(0, 0, 1);
    for (int side = 0; side < 2; side++) {
        float z = side ? -width * 0.5f : width * 0.5f;
        if (side) glNormal3f(0, 0, -1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= teeth; i++) {
            float a = (float)i * 2.0f * pi / (float)teeth;
            glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
            glVertex3f(r1 * cosf(a), r1 * sinf(a), z);
            if (i < teeth) {
                glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), z);
            }
        }
        glEnd();
        glBegin(GL_QUADS);
        for (int i = 0; i < teeth; i++) {
            float a = (float)i * 2.0f * pi / (float)teeth;
            glVertex3f(r1 * cosf(a), r1 * sinf(a), z);
            glVertex3f(r2 * cosf(a + da), r2 * sinf(a + da), z);
            glVertex3f(r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da), z);
            glVertex3f(r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da), z);
        }
        glEnd();
    }
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        float pts[4][2] = {{r1 * cosf(a), r1 * sinf(a)},
                           {r2 * cosf(a + da), r2 * sinf(a + da)},
                           {r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da)},
                           {r1 * cosf(a + 3 * da), r1 * sinf(a + 3 * da)}};
        for (int k = 0; k < 4; k++) {
            float nx = pts[(k + 1) % 4][1] - pts[k][1], ny = -(pts[(k + 1) % 4][0] - pts[k][0]);
            glNormal3f(nx, ny, 0);
            glVertex3f(pts[k][0], pts[k][1], width * 0.5f);
            glVertex3f(pts[k][0], pts[k][1], -width * 0.5f);
        }
    }
    glVertex3f(r1, 0, width * 0.5f);
    glVertex3f(r1, 0, -width * 0.5f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glNormal3f(-cosf(a), -sinf(a), 0);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -width * 0.5f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), width * 0.5f);
    }
    glEnd();
}

static void scene_gears(void)
{
    static const GLfloat pos[4] = {5, 5, 10, 0};
    static const GLfloat red[4] = {0.8f, 0.1f, 0, 1}, green[4] = {0, 0.8f, 0.2f, 1}, blue[4] = {0.2f, 0.2f, 1, 1};
    clear();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    GLuint base = glGenLists(3);
    glNewList(base, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gear(1.0f, 4.0f, 5.0f, 1.0f, 20, 0.7f);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gear(0.5f, 2.0f, 2.7f, 2.0f, 10, 0.7f);
    glEndList();
    /* COMPILE_AND_EXECUTE draws while compiling: draw it off screen. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.3, 1.3, -1, 1, 5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(100, 0, -40);
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gear(1.3f, 2.0f, 2.7f, 0.5f, 10, 0.7f);
    glEndList();
    glLoadIdentity();
    glTranslatef(0, 0, -40);
    glRotatef(20, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    glPushMatrix();
    glTranslatef(-3, -2, 0);
    glRotatef(15, 0, 0, 1);
    glCallList(base);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2, 0);
    glRotatef(-2 * 15 - 9, 0, 0, 1);
    glCallList(base + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0);
    glRotatef(-2 * 15 - 25, 0, 0, 1);
    glCallList(base + 2);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    save("gears");
    glDeleteLists(base, 3);
}

/* 8x12 glyphs of a tiny font, MSB first. */
static const GLubyte glyph_A[12] = {0x00, 0xc3, 0xc3, 0xc3, 0xff, 0xc3, 0xc3, 0x66, 0x3c, 0x18, 0x00, 0x00};
static const GLubyte glyph_F[12] = {0x00, 0xc0, 0xc0, 0xc0, 0xc0, 0xfc, 0xc0, 0xc0, 0xc0, 0xff, 0x00, 0x00};
static const GLubyte glyph_T[12] = {0x00, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0xff, 0x00, 0x00};

static GLubyte reverse(GLubyte b)
{
    GLubyte r = 0;
    for (int i = 0; i < 8; i++) r |= (GLubyte)(((b >> i) & 1) << (7 - i));
    return r;
}

static void scene_bitmap(void)
{
    clear();
    window_ortho();
    GLuint base = glGenLists(128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(base + 'A', GL_COMPILE);
    glBitmap(8, 12, 0, 2, 10, 0, glyph_A);
    glEndList();
    glNewList(base + 'F', GL_COMPILE);
    glBitmap(8, 12, 0, 2, 10, 0, glyph_F);
    glEndList();
    /* LSB-first storage, compiled: the list must not depend on the unpack
     * state at execution time. */
    GLubyte t_lsb[12];
    for (int i = 0; i < 12; i++) t_lsb[i] = reverse(glyph_T[i]);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(base + 'T', GL_COMPILE);
    glBitmap(8, 12, 0, 2, 10, 0, t_lsb);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glListBase(base);
    glColor3f(1, 1, 0);
    glRasterPos2i(10, 90);
    glCallLists(6, GL_UNSIGNED_BYTE, "AFTFAT");
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    printf("bitmap_rasterpos_after_text %g %g %g %g\n", rp[0], rp[1], rp[2], rp[3]);
    /* colour is latched by glRasterPos, not by glBitmap */
    glColor3f(0, 1, 1);
    glRasterPos2f(20.5f, 60.25f);
    glColor3f(1, 0, 0);
    glCallLists(3, GL_UNSIGNED_BYTE, "FAT");
    GLfloat rc[4];
    glGetFloatv(GL_CURRENT_RASTER_COLOR, rc);
    printf("bitmap_raster_color %g %g %g %g\n", rc[0], rc[1], rc[2], rc[3]);
    /* An invalid raster position: nothing drawn; does the position move? */
    glRasterPos3f(50, 30, 5); /* outside the depth range */
    GLboolean valid;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    glBitmap(8, 12, 0, 0, 10, 0, glyph_A);
    printf("bitmap_invalid valid=%d\n", valid);
    /* Unpack modes directly (not compiled): row length, skips, alignment. */
    GLubyte big[4 * 20];
    memset(big, 0, sizeof big);
    for (int j = 0; j < 12; j++) big[(j + 3) * 4 + 1] = glyph_A[j], big[(j + 3) * 4 + 2] = glyph_F[j];
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(100, 20);
    glBitmap(16, 12, 0, 0, 0, 0, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* glWindowPos */
    glColor3f(0.5f, 1, 0.5f);
    glWindowPos2i(130, 100);
    glBitmap(8, 12, 0, 0, 0, 0, glyph_T);
    save("bitmap");
    glListBase(0);
    glDeleteLists(base, 128);
}

static void scene_pixels(void)
{
    clear();
    window_ortho();
    static GLubyte img[16 * 12 * 4];
    for (int j = 0; j < 12; j++)
        for (int i = 0; i < 16; i++) {
            GLubyte *p = &img[(j * 16 + i) * 4];
            p[0] = (GLubyte)(i * 16);
            p[1] = (GLubyte)(j * 20);
            p[2] = (GLubyte)((i ^ j) * 16);
            p[3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(2.0f, 3.0f);
    glRasterPos2i(30, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(90, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    /* RGB, BGR, luminance, packed 5_6_5 */
    GLubyte rgb[16 * 12 * 3], lum[16 * 12];
    GLushort p565[16 * 12];
    for (int k = 0; k < 16 * 12; k++) {
        rgb[k * 3] = img[k * 4];
        rgb[k * 3 + 1] = img[k * 4 + 1];
        rgb[k * 3 + 2] = img[k * 4 + 2];
        lum[k] = img[k * 4 + 1];
        p565[k] = (GLushort)(((img[k * 4] >> 3) << 11) | ((img[k * 4 + 1] >> 2) << 5) | (img[k * 4 + 2] >> 3));
    }
    glRasterPos2i(4, 50);
    glDrawPixels(16, 12, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glRasterPos2i(24, 50);
    glDrawPixels(16, 12, GL_BGR, GL_UNSIGNED_BYTE, rgb);
    glRasterPos2i(44, 50);
    glDrawPixels(16, 12, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glRasterPos2i(64, 50);
    glDrawPixels(16, 12, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
    /* scale and bias */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    glRasterPos2i(84, 50);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    /* float data and a display list of a DrawPixels with row length */
    static GLfloat fimg[8 * 8 * 4];
    for (int k = 0; k < 64; k++) {
        fimg[k * 4] = (float)(k % 8) / 7.0f;
        fimg[k * 4 + 1] = 0.5f;
        fimg[k * 4 + 2] = (float)(k / 8) / 7.0f;
        fimg[k * 4 + 3] = 1;
    }
    GLuint l = glGenLists(1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glNewList(l, GL_COMPILE);
    glDrawPixels(6, 8, GL_RGBA, GL_FLOAT, fimg);
    glEndList();
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glRasterPos2i(110, 50);
    glCallList(l);
    glDeleteLists(l, 1);
    /* CopyPixels of the first image, zoomed */
    glRasterPos2i(110, 80);
    glPixelZoom(2, 2);
    glCopyPixels(4, 4, 16, 12, GL_COLOR);
    glPixelZoom(1, 1);
    /* depth: draw a depth ramp, then a red quad at z=0 with GL_LESS */
    glEnable(GL_DEPTH_TEST);
    GLfloat depth[20 * 10];
    for (int k = 0; k < 200; k++) depth[k] = (float)(k % 20) / 19.0f;
    glRasterPos2i(4, 80);
    glColorMask(0, 0, 0, 0);
    glDrawPixels(20, 10, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glColorMask(1, 1, 1, 1);
    glColor3f(1, 0, 0);
    glRectf(4, 80, 24, 90); /* z = 0.5 in window coordinates */
    /* copy the depth next to it and draw green over it */
    glRasterPos2i(30, 80);
    glCopyPixels(4, 80, 20, 10, GL_DEPTH);
    glColor3f(0, 1, 0);
    glRectf(30, 80, 50, 90);
    glDisable(GL_DEPTH_TEST);
    /* stencil: write a pattern, then draw where stencil == 1 */
    GLubyte st[16 * 8];
    for (int k = 0; k < 128; k++) st[k] = (GLubyte)(((k % 16) / 4 + (k / 16) / 2) & 1);
    glRasterPos2i(60, 80);
    glDrawPixels(16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glRasterPos2i(80, 80);
    glCopyPixels(60, 80, 16, 8, GL_STENCIL);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(1, 1, 1);
    glRectf(58, 78, 100, 92);
    glDisable(GL_STENCIL_TEST);
    save("pixels");
}

static void scene_arrays(void)
{
    clear();
    window_ortho();
    GLfloat v[8] = {10, 10, 70, 10, 70, 70, 10, 70};
    GLubyte c[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    /* Triangles only: how a quad is split is up to the implementation
     * (and Mesa splits quads differently inside display lists). */
    GLushort idx[6] = {0, 1, 2, 0, 2, 3};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glEndList();
    glNewList(l + 1, GL_COMPILE);
    glTranslatef(80, 0, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
    glTranslatef(0, 40, 0);
    glCallList(l); /* nested */
    glEndList();
    /* the arrays were dereferenced at compile time */
    memset(v, 0, sizeof v);
    glDisableClientState(GL_VERTEX_ARRAY);
    glCallList(l);
    glCallList(l + 1);
    glDeleteLists(l, 2);
    save("arrays");
}

static void scene_nesting(void)
{
    /* 100 lists each translating by 1 and calling the next: at most
     * GL_MAX_LIST_NESTING levels execute. */
    GLuint base = glGenLists(100);
    for (int i = 0; i < 100; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        glTranslatef(1, 0, 0);
        if (i < 99) glCallList(base + (GLuint)i + 1);
        glEndList();
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glCallList(base);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    GLint nest;
    glGetIntegerv(GL_MAX_LIST_NESTING, &nest);
    printf("nesting max=%d translated=%g\n", nest, m[12]);
    glDeleteLists(base, 100);
    /* glCallLists name types */
    GLuint b2 = glGenLists(300);
    for (int i = 0; i < 300; i++) {
        glNewList(b2 + (GLuint)i, GL_COMPILE);
        glTranslatef((float)i, 0, 0);
        glEndList();
    }
    glLoadIdentity();
    glListBase(b2);
    GLubyte two[4] = {0, 1, 1, 2};            /* 2_BYTES: 1, 258 */
    GLubyte three[3] = {0, 0, 7};             /* 3_BYTES: 7 */
    GLfloat fl[2] = {3.0f, 5.0f};
    GLshort sh[2] = {11, 13};
    glCallLists(2, GL_2_BYTES, two);
    glCallLists(1, GL_3_BYTES, three);
    glCallLists(2, GL_FLOAT, fl);
    glCallLists(2, GL_SHORT, sh);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("calllists_types translated=%g\n", m[12]);
    glListBase(0);
    glDeleteLists(b2, 300);
    GLenum e = glGetError();
    printf("errors_end %u\n", e);
}

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    dir = argv[1];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 3;
    printf("renderer %s\n", (const char *)glGetString(GL_RENDERER));
    /* Errors after each scene: none are expected. */
    scene_gears();
    printf("error_gears %u\n", glGetError());
    scene_bitmap();
    printf("error_bitmap %u\n", glGetError());
    scene_pixels();
    printf("error_pixels %u\n", glGetError());
    scene_arrays();
    printf("error_arrays %u\n", glGetError());
    scene_nesting();
    OSMesaDestroyContext(ctx);
    return 0;
}
