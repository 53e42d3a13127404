/*
 * glu_render LIBGLU — render lit quadrics with the given libGLU on softgl and
 * print one line per case: its name and an FNV-1a hash of the RGBA image
 * (plus the number of non-background pixels, so an empty image is visible).
 *
 * The same-renderer comparison: Debian's libGLU.so.1 calls GL through
 * libOpenGL.so.0, and with build/lib first on the library path that is
 * softgl (every libGL/libOpenGL/libOSMesa name there is a filter on libsoftgl.so.0), so the
 * system GLU and softgl's GLU, dlopened by path, draw into the same kind of
 * softgl OSMesa context.  test_quadric.cpp runs this twice and compares.
 *
 * Cases: every shape in every draw style, normal mode and orientation, with
 * and without texture coordinates (which must not change the image, but the
 * primitive order changes with them), lit by one directional light with
 * smooth shading, or flat shading for GLU_FLAT, and two-sided lighting so the
 * inside orientation is lit too.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96

static void *lib;
static void *sym(const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "glu_render: %s missing\n", name);
        exit(2);
    }
    return p;
}
#define GLU(name) ((__typeof__(&name))sym(#name))

static unsigned char buf[W * H * 4];

static void setup(GLenum normals)
{
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat pos[4] = { 0.4f, 0.7f, 1.0f, 0.0f };
    GLfloat dif[4] = { 0.9f, 0.8f, 0.7f, 1.0f };
    GLfloat amb[4] = { 0.15f, 0.15f, 0.15f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glShadeModel(normals == GLU_FLAT ? GL_FLAT : GL_SMOOTH);
    glNormal3f(0.0f, 0.0f, 1.0f);   /* what GLU_NONE leaves in effect */
}

static void emit(const char *name)
{
    glFinish();
    uint64_t h = 1469598103934665603ull;
    int lit = 0;
    for (int i = 0; i < W * H; i++) {
        const unsigned char *p = buf + 4 * i;
        if (p[0] != 26 || p[1] != 26 || p[2] != 51)
            lit++;
        for (int k = 0; k < 4; k++) {
            h ^= p[k];
            h *= 1099511628211ull;
        }
    }
    printf("%s %016llx %d\n", name, (unsigned long long)h, lit);
}

/*
 * glu_render LIBGLU mipmap — a quad receding in perspective, textured with
 * gluBuild2DMipmaps levels (GL_LINEAR_MIPMAP_LINEAR, so every level shows),
 * for several square power-of-two images, formats and types; one hash line
 * per case, and one per level read back with glGetTexImage.
 */
static int render_mipmap(void)
{
    static const struct { int size; GLenum format, type; const char *n; } cases[] = {
        { 64, GL_RGB, GL_UNSIGNED_BYTE, "rgb_ubyte64" },
        { 32, GL_RGBA, GL_UNSIGNED_BYTE, "rgba_ubyte32" },
        { 16, GL_LUMINANCE, GL_UNSIGNED_SHORT, "lum_ushort16" },
        { 32, GL_RGBA, GL_FLOAT, "rgba_float32" },
        { 32, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "rgb_565_32" },
    };
    static unsigned char src[64 * 64 * 16], lvl[64 * 64 * 16];
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        int n = cases[c].format == GL_RGBA ? 4 : cases[c].format == GL_RGB ? 3 : 1;
        int bpc = cases[c].type == GL_UNSIGNED_SHORT ? 2 : cases[c].type == GL_FLOAT ? 4 : 1;
        if (cases[c].type == GL_UNSIGNED_SHORT_5_6_5) { n = 1; bpc = 2; }
        size_t bytes = (size_t)cases[c].size * cases[c].size * n * bpc;
        unsigned st = 99 + (unsigned)c;
        for (size_t i = 0; i < bytes; i++) {
            st = st * 1103515245u + 12345u;
            /* checker of 4x4 blocks plus noise, so that every level differs */
            size_t px = i / ((size_t)n * bpc), x = px % cases[c].size, y = px / cases[c].size;
            src[i] = (unsigned char)((((x / 4) ^ (y / 4)) & 1 ? 200 : 40) + (int)((st >> 16) % 50));
        }
        if (cases[c].type == GL_FLOAT)
            for (size_t i = 0; i < bytes / 4; i++)
                ((float *)src)[i] = (float)(src[4 * i] % 251) / 250.0f;
        glViewport(0, 0, W, H);
        glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 60.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        GLint r = GLU(gluBuild2DMipmaps)(GL_TEXTURE_2D, GL_RGBA, cases[c].size, cases[c].size,
                                         cases[c].format, cases[c].type, src);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex3f(-1.5f, -0.6f, -1.2f);
        glTexCoord2f(8, 0); glVertex3f(1.5f, -0.6f, -1.2f);
        glTexCoord2f(8, 40); glVertex3f(1.5f, -0.6f, -50.0f);
        glTexCoord2f(0, 40); glVertex3f(-1.5f, -0.6f, -50.0f);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        char name[96];
        snprintf(name, sizeof name, "mipmap/%s/result%d/glerror%u", cases[c].n, r, glGetError());
        emit(name);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (int l = 0; (cases[c].size >> l) > 0; l++) {
            memset(lvl, 0, sizeof lvl);
            glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, lvl);
            uint64_t h = 1469598103934665603ull;
            size_t nb = (size_t)(cases[c].size >> l) * (cases[c].size >> l) * 4;
            for (size_t i = 0; i < nb; i++) {
                h ^= lvl[i];
                h *= 1099511628211ull;
            }
            printf("mipmap/%s/level%d %016llx\n", cases[c].n, l, (unsigned long long)h);
        }
        glDeleteTextures(1, &tex);
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: glu_render LIBGLU [dump-case]\n");
        return 2;
    }
    lib = dlopen(argv[1], RTLD_LAZY | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "glu_render: %s\n", dlerror());
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "glu_render: no OSMesa context\n");
        return 3;
    }
    if (argc > 2 && !strcmp(argv[2], "mipmap"))
        return render_mipmap();
    static const struct { GLenum v; const char *n; } styles[] = {
        { GLU_FILL, "fill" }, { GLU_LINE, "line" }, { GLU_SILHOUETTE, "silhouette" }, { GLU_POINT, "point" } };
    static const struct { GLenum v; const char *n; } norms[] = {
        { GLU_SMOOTH, "smooth" }, { GLU_FLAT, "flat" }, { GLU_NONE, "none" } };
    static const struct { GLenum v; const char *n; } orients[] = {
        { GLU_OUTSIDE, "outside" }, { GLU_INSIDE, "inside" } };
    const char *shapes[] = { "sphere", "sphere_coarse", "cylinder", "cone", "disk", "annulus",
                             "partialdisk", "partialdisk_neg" };
    GLUquadric *q = GLU(gluNewQuadric)();
    for (size_t s = 0; s < sizeof shapes / sizeof *shapes; s++)
        for (size_t st = 0; st < 4; st++)
            for (size_t nm = 0; nm < 3; nm++)
                for (size_t o = 0; o < 2; o++)
                    for (int tex = 0; tex < 2; tex++) {
                        GLU(gluQuadricDrawStyle)(q, styles[st].v);
                        GLU(gluQuadricNormals)(q, norms[nm].v);
                        GLU(gluQuadricOrientation)(q, orients[o].v);
                        GLU(gluQuadricTexture)(q, (GLboolean)tex);
                        setup(norms[nm].v);
                        switch (s) {
                        case 0: GLU(gluSphere)(q, 1.2, 24, 16); break;
                        case 1: GLU(gluSphere)(q, 1.0, 7, 4); break;
                        case 2: GLU(gluCylinder)(q, 0.8, 0.8, 1.5, 20, 3); break;
                        case 3: GLU(gluCylinder)(q, 1.1, 0.2, 1.4, 13, 4); break;
                        case 4: GLU(gluDisk)(q, 0.0, 1.3, 18, 3); break;
                        case 5: GLU(gluDisk)(q, 0.5, 1.3, 11, 2); break;
                        case 6: GLU(gluPartialDisk)(q, 0.3, 1.3, 12, 3, 30.0, 235.0); break;
                        case 7: GLU(gluPartialDisk)(q, 0.0, 1.2, 9, 2, 200.0, -120.0); break;
                        }
                        char name[128];
                        snprintf(name, sizeof name, "%s/%s/%s/%s%s", shapes[s], styles[st].n,
                                 norms[nm].n, orients[o].n, tex ? "/tex" : "");
                        if (argc > 2 && !strcmp(argv[2], name)) {
                            /* raw RGBA for debugging */
                            glFinish();
                            fwrite(buf, 1, sizeof buf, stdout);
                            return 0;
                        }
                        if (argc <= 2)
                            emit(name);
                    }
    GLU(gluDeleteQuadric)(q);
    OSMesaDestroyContext(ctx);
    return 0;
}
