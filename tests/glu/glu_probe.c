/*
 * glu_probe LIBGLU SCENARIO [args] — run one GLU scenario in its own process on
 * the recording GL layer (record.c) and print what GLU did.
 *
 * LIBGLU is dlopened by path, so the system's Mesa GLU and softgl's GLU can be
 * driven identically and their outputs compared by test_reference.cpp.  The
 * probe exports the recording gl* functions (ENABLE_EXPORTS), and the dlopened
 * library's gl* references bind to them before its own GL dependency.
 */
#include "record.h"
#include "shapes.h"

#include <GL/glu.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void *lib;

static void *sym(const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "glu_probe: %s missing\n", name);
        exit(2);
    }
    return p;
}
#define GLU(name) ((__typeof__(&name))sym(#name))

static void scenario_matrix(void)
{
    GLint vp[4] = { 10, 20, 640, 480 };
    struct { const char *name; int which; } cases[] = {
        {"perspective_course", 0}, {"perspective_wide", 1}, {"perspective_neg", 2},
        {"perspective_zero_depth", 3}, {"ortho2d", 4}, {"lookat", 5}, {"lookat_tilted_up", 6},
        {"lookat_degenerate", 7}, {"pick", 8}, {"pick_zero", 9},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        rec_reset();
        switch (cases[i].which) {
        case 0: GLU(gluPerspective)(45, 640.0 / 480.0, 1.0, 500.0); break;
        case 1: GLU(gluPerspective)(120, 0.5, 0.01, 1000.0); break;
        case 2: GLU(gluPerspective)(30, 2.0, 10.0, 1.0); break;
        case 3: GLU(gluPerspective)(30, 2.0, 5.0, 5.0); break;
        case 4: GLU(gluOrtho2D)(-3, 5, 2, 11); break;
        case 5: GLU(gluLookAt)(0, 0, 5, 0, 0, 0, 0, 1, 0); break;
        case 6: GLU(gluLookAt)(1, 2, 3, -4, 5, -6, 0.3, 1, 0.2); break;
        case 7: GLU(gluLookAt)(1, 1, 1, 1, 1, 1, 0, 1, 0); break;
        case 8: GLU(gluPickMatrix)(100, 200, 5, 7, vp); break;
        case 9: GLU(gluPickMatrix)(100, 200, 0, 7, vp); break;
        }
        printf("%s ", cases[i].name);
        rec_dump_matrix(stdout);
    }
}

static void scenario_project(void)
{
    const GLdouble model[16] = { 0.9, 0.1, -0.2, 0, -0.1, 0.8, 0.3, 0, 0.25, -0.3, 1.1, 0, 1, -2, -8, 1 };
    const GLdouble proj[16] = { 1.8, 0, 0, 0, 0, 2.4, 0, 0, 0.1, -0.05, -1.002, -1, 0, 0, -0.2002, 0 };
    const GLdouble singular[16] = { 1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    const GLdouble ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    const GLdouble wzero[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0 };
    const GLint vp[4] = { 5, 7, 320, 200 };
    double pts[][3] = { {0, 0, 0}, {1, 2, -3}, {-2.5, 0.5, 4}, {10, -10, 1} };
    for (size_t i = 0; i < 4; i++) {
        double wx = 0, wy = 0, wz = 0, ox = 0, oy = 0, oz = 0, ow = 0;
        GLint r = GLU(gluProject)(pts[i][0], pts[i][1], pts[i][2], model, proj, vp, &wx, &wy, &wz);
        printf("project %d %.17g %.17g %.17g\n", r, wx, wy, wz);
        r = GLU(gluUnProject)(wx, wy, wz, model, proj, vp, &ox, &oy, &oz);
        printf("unproject %d %.17g %.17g %.17g\n", r, ox, oy, oz);
        r = GLU(gluUnProject4)(wx, wy, wz, 0.7, model, proj, vp, 0.0, 1.0, &ox, &oy, &oz, &ow);
        printf("unproject4 %d %.17g %.17g %.17g %.17g\n", r, ox, oy, oz, ow);
        r = GLU(gluUnProject4)(wx, wy, 0.3, 1.0, model, proj, vp, 0.2, 0.9, &ox, &oy, &oz, &ow);
        printf("unproject4b %d %.17g %.17g %.17g %.17g\n", r, ox, oy, oz, ow);
    }
    double x, y, z, w;
    printf("project_w0 %d\n", GLU(gluProject)(1, 2, 3, ident, wzero, vp, &x, &y, &z));
    printf("unproject_singular %d\n", GLU(gluUnProject)(1, 2, 0.5, singular, ident, vp, &x, &y, &z));
    printf("unproject4_singular %d\n",
           GLU(gluUnProject4)(1, 2, 0.5, 1, ident, singular, vp, 0, 1, &x, &y, &z, &w));
}

static void scenario_strings(void)
{
    GLenum codes[] = { GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION,
                       GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY, 0x8031,
                       0x0506, GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY,
                       GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_OPERATION, 12345, 100905 };
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++)
        printf("error %u %s\n", codes[i], GLU(gluErrorString)(codes[i]) ? "string" : "null");
    for (GLenum e = GLU_TESS_ERROR1; e <= GLU_TESS_ERROR6; e++)
        printf("error %u %s\n", e, GLU(gluErrorString)(e) ? "string" : "null");
    for (GLenum e = GLU_NURBS_ERROR1; e <= GLU_NURBS_ERROR37; e++)
        printf("error %u %s\n", e, GLU(gluErrorString)(e) ? "string" : "null");
    printf("version %s\n", (const char *)GLU(gluGetString)(GLU_VERSION));
    printf("badname %s\n", GLU(gluGetString)(12345) ? "string" : "null");
    const char *list = "GL_ARB_multitexture GL_EXT_abgr GL_EXT_texture3D";
    const char *names[] = { "GL_EXT_abgr", "GL_EXT_ab", "GL_ARB_multitexture", "GL_EXT_texture3D",
                            "GL_EXT_texture", "texture3D", "" };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        printf("check '%s' %d\n", names[i],
               GLU(gluCheckExtension)((const GLubyte *)names[i], (const GLubyte *)list));
}

/* quadric KIND STYLE NORMALS ORIENT TEXTURE a b c d e f */
static void scenario_quadric(int argc, char **argv)
{
    if (argc < 7) {
        fprintf(stderr, "quadric: need kind style normals orient texture params\n");
        exit(2);
    }
    const char *kind = argv[0];
    GLUquadric *q = GLU(gluNewQuadric)();
    GLU(gluQuadricDrawStyle)(q, (GLenum)atoi(argv[1]));
    GLU(gluQuadricNormals)(q, (GLenum)atoi(argv[2]));
    GLU(gluQuadricOrientation)(q, (GLenum)atoi(argv[3]));
    GLU(gluQuadricTexture)(q, (GLboolean)atoi(argv[4]));
    double p[6] = {0};
    for (int i = 5; i < argc && i < 11; i++)
        p[i - 5] = atof(argv[i]);
    rec_reset();
    if (!strcmp(kind, "sphere"))
        GLU(gluSphere)(q, p[0], (GLint)p[1], (GLint)p[2]);
    else if (!strcmp(kind, "cylinder"))
        GLU(gluCylinder)(q, p[0], p[1], p[2], (GLint)p[3], (GLint)p[4]);
    else if (!strcmp(kind, "disk"))
        GLU(gluDisk)(q, p[0], p[1], (GLint)p[2], (GLint)p[3]);
    else if (!strcmp(kind, "partialdisk"))
        GLU(gluPartialDisk)(q, p[0], p[1], (GLint)p[2], (GLint)p[3], p[4], p[5]);
    rec_dump_events(stdout);
    GLU(gluDeleteQuadric)(q);
}

/* ---- tessellation: print each emitted triangle or boundary loop ---- */
static GLenum cur_prim;
static double *cur_v[4096];
static int cur_n;
static void tb(GLenum p) { cur_prim = p; cur_n = 0; }
static void tv(void *d) { if (cur_n < 4096) cur_v[cur_n++] = d; }
static void te(void)
{
    if (cur_prim == GL_LINE_LOOP) {
        printf("L %d", cur_n);
        for (int i = 0; i < cur_n; i++)
            printf(" %.17g %.17g", cur_v[i][0], cur_v[i][1]);
        printf("\n");
        return;
    }
    for (int i = 0; i + 2 < cur_n; i++) {
        double *a, *b, *c;
        if (cur_prim == GL_TRIANGLES) {
            if (i % 3)
                continue;
            a = cur_v[i]; b = cur_v[i + 1]; c = cur_v[i + 2];
        } else if (cur_prim == GL_TRIANGLE_FAN) {
            a = cur_v[0]; b = cur_v[i + 1]; c = cur_v[i + 2];
        } else {
            a = cur_v[i]; b = cur_v[i + 1]; c = cur_v[i + 2];
        }
        printf("T %.17g %.17g %.17g %.17g %.17g %.17g\n", a[0], a[1], b[0], b[1], c[0], c[1]);
    }
}
static double pool[65536][3];
static int npool;
static void tc(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d; (void)w;
    double *v = pool[npool++ & 65535];
    v[0] = c[0]; v[1] = c[1]; v[2] = c[2];
    *out = v;
}
static void terr(GLenum e) { printf("error %u\n", e); }

static void scenario_tess(int argc, char **argv)
{
    if (argc < 3)
        exit(2);
    shape s;
    if (!shape_get(atoi(argv[0]), &s))
        exit(2);
    GLUtesselator *t = GLU(gluNewTess)();
    GLU(gluTessCallback)(t, GLU_TESS_BEGIN, (_GLUfuncptr)tb);
    GLU(gluTessCallback)(t, GLU_TESS_VERTEX, (_GLUfuncptr)tv);
    GLU(gluTessCallback)(t, GLU_TESS_END, (_GLUfuncptr)te);
    GLU(gluTessCallback)(t, GLU_TESS_COMBINE, (_GLUfuncptr)tc);
    GLU(gluTessCallback)(t, GLU_TESS_ERROR, (_GLUfuncptr)terr);
    GLU(gluTessProperty)(t, GLU_TESS_WINDING_RULE, atoi(argv[1]));
    GLU(gluTessProperty)(t, GLU_TESS_BOUNDARY_ONLY, atoi(argv[2]));
    GLU(gluTessNormal)(t, 0, 0, 1);
    GLU(gluTessBeginPolygon)(t, NULL);
    for (int c = 0; c < s.ncontours; c++) {
        GLU(gluTessBeginContour)(t);
        for (int i = 0; i < s.npoints[c]; i++)
            GLU(gluTessVertex)(t, s.pts[c][i], s.pts[c][i]);
        GLU(gluTessEndContour)(t);
    }
    GLU(gluTessEndPolygon)(t);
    GLU(gluDeleteTess)(t);
}

/* Deterministic source pixels: LCG bytes; GL_FLOAT gets values in [0, 1]. */
static unsigned char *make_pixels(size_t bytes, GLenum type)
{
    unsigned char *img = malloc(bytes + 16);
    unsigned st = 12345;
    for (size_t i = 0; i < bytes; i++) {
        st = st * 1103515245u + 12345u;
        img[i] = (unsigned char)(st >> 16);
    }
    if (type == GL_FLOAT)
        for (size_t i = 0; i < bytes / 4; i++)
            ((float *)img)[i] = (float)(i % 97) / 96.0f;
    return img;
}

static void dump_uploads(void)
{
    for (size_t i = 0; i < rec_ntex; i++) {
        rec_teximage *t = &rec_tex[i];
        printf("level %d %dx%dx%d fmt %u type %u ifmt %d target %u:", t->level, t->w, t->h, t->d,
               t->format, t->type, t->internalformat, t->target);
        for (size_t k = 0; k < t->size; k++)
            printf(" %u", t->pixels[k]);
        printf("\n");
    }
}

/*
 * mipmap DIMS W H D FORMAT TYPE [ALIGN ROWLEN SKIPROWS SKIPPIXELS SWAP [LEVEL BASE MAX]]
 * Builds DIMS-dimensional mipmaps (gluBuildNDMipmapLevels when LEVEL BASE MAX
 * are given) of a fixed pattern with the given unpack modes; prints the
 * result, every uploaded level (tightly packed bytes) and the unpack state
 * left behind.
 */
static void scenario_mipmap(int argc, char **argv)
{
    if (argc < 6)
        exit(2);
    int dims = atoi(argv[0]), w = atoi(argv[1]), h = atoi(argv[2]), d = atoi(argv[3]);
    GLenum format = (GLenum)atoi(argv[4]), type = (GLenum)atoi(argv[5]);
    int align = argc > 6 ? atoi(argv[6]) : 1, rowlen = argc > 7 ? atoi(argv[7]) : 0;
    int skiprows = argc > 8 ? atoi(argv[8]) : 0, skippix = argc > 9 ? atoi(argv[9]) : 0;
    int swap = argc > 10 ? atoi(argv[10]) : 0;
    int levels = argc > 13;
    GLint level = levels ? atoi(argv[11]) : 0, base = levels ? atoi(argv[12]) : 0;
    GLint max = levels ? atoi(argv[13]) : 0;
    size_t bpp = rec_pixel_size(format, type);
    if (!bpp)
        bpp = 4;
    size_t rl = (size_t)(rowlen > w ? rowlen : w);
    size_t bytes = (rl * bpp + 8) * (size_t)(h + skiprows) * (size_t)d + (size_t)skippix * bpp + 64;
    unsigned char *img = make_pixels(bytes, type);
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, align);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rowlen);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skiprows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skippix);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    GLint r;
    GLenum target = dims == 1 ? GL_TEXTURE_1D : dims == 2 ? GL_TEXTURE_2D : GL_TEXTURE_3D;
    if (!levels)
        r = dims == 1 ? GLU(gluBuild1DMipmaps)(target, GL_RGBA, w, format, type, img)
          : dims == 2 ? GLU(gluBuild2DMipmaps)(target, GL_RGBA, w, h, format, type, img)
          : GLU(gluBuild3DMipmaps)(target, GL_RGBA, w, h, d, format, type, img);
    else
        r = dims == 1 ? GLU(gluBuild1DMipmapLevels)(target, GL_RGBA, w, format, type, level, base, max, img)
          : dims == 2 ? GLU(gluBuild2DMipmapLevels)(target, GL_RGBA, w, h, format, type, level, base, max, img)
          : GLU(gluBuild3DMipmapLevels)(target, GL_RGBA, w, h, d, format, type, level, base, max, img);
    printf("result %d\n", r);
    dump_uploads();
    GLint st[5];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &st[0]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &st[1]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &st[2]);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &st[3]);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &st[4]);
    printf("unpack %d %d %d %d %d\n", st[0], st[1], st[2], st[3], st[4]);
    free(img);
}

/* scale FORMAT WIN HIN TYPEIN WOUT HOUT TYPEOUT — gluScaleImage with
 * alignment 1; prints the result and the output bytes. */
static void scenario_scale(int argc, char **argv)
{
    if (argc < 7)
        exit(2);
    GLenum format = (GLenum)atoi(argv[0]);
    int wi = atoi(argv[1]), hi = atoi(argv[2]);
    GLenum ti = (GLenum)atoi(argv[3]);
    int wo = atoi(argv[4]), ho = atoi(argv[5]);
    GLenum to = (GLenum)atoi(argv[6]);
    size_t bi = rec_pixel_size(format, ti), bo = rec_pixel_size(format, to);
    if (!bi) bi = 4;
    if (!bo) bo = 4;
    unsigned char *in = make_pixels((size_t)(wi > 0 ? wi : 1) * (hi > 0 ? hi : 1) * bi, ti);
    size_t osize = (size_t)(wo > 0 ? wo : 1) * (ho > 0 ? ho : 1) * bo;
    unsigned char *out = calloc(osize + 16, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLint r = GLU(gluScaleImage)(format, wi, hi, ti, in, wo, ho, to, out);
    printf("result %d\n", r);
    printf("out");
    for (size_t k = 0; k < osize; k++)
        printf(" %u", out[k]);
    printf("\n");
    free(in);
    free(out);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: glu_probe LIBGLU SCENARIO [args]\n");
        return 2;
    }
    /* Lazy: on the library path softgl's libOpenGL.so.0 comes first, and the
     * system GLU also references entry points softgl does not have (the
     * evaluators its NURBS code uses); the probe never calls those. */
    lib = dlopen(argv[1], RTLD_LAZY | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "glu_probe: %s\n", dlerror());
        return 2;
    }
    rec_reset();
    const char *sc = argv[2];
    if (!strcmp(sc, "matrix")) scenario_matrix();
    else if (!strcmp(sc, "project")) scenario_project();
    else if (!strcmp(sc, "strings")) scenario_strings();
    else if (!strcmp(sc, "quadric")) scenario_quadric(argc - 3, argv + 3);
    else if (!strcmp(sc, "tess")) scenario_tess(argc - 3, argv + 3);
    else if (!strcmp(sc, "mipmap")) scenario_mipmap(argc - 3, argv + 3);
    else if (!strcmp(sc, "scale")) scenario_scale(argc - 3, argv + 3);
    else {
        fprintf(stderr, "glu_probe: unknown scenario %s\n", sc);
        return 2;
    }
    return 0;
}
