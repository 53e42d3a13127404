/* Textured scenes rendered through OSMesa (GL 2.1 spec 3.8): built once
 * against the system headers and linked with -l:libOSMesa.so.8, then run
 * with LD_LIBRARY_PATH pointing at softgl's build (softgl) or unset (Mesa
 * llvmpipe). argv[1] = output file: for every scene a line
 * "scene <name>\n" followed by W*H*4 bytes of RGBA, then "state" lines of
 * queried values. tex_ref_test compares the two outputs. */
#include "sgl_maps.h"
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96

static unsigned char buf[W * H * 4];
static FILE *out;

static void checker(unsigned char *t, int n, int seed)
{
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            unsigned char *p = t + 4 * (y * n + x);
            int c = ((x ^ y) & 1);
            p[0] = (unsigned char)(c ? 255 : (x * 255) / (n - 1));
            p[1] = (unsigned char)((y * 255) / (n - 1));
            p[2] = (unsigned char)(c ? (seed * 37) & 255 : 64);
            p[3] = (unsigned char)(128 + ((x + y) * 127) / (2 * n - 2));
        }
}

static void upload_checker(int n, GLint internal, GLenum format)
{
    unsigned char *t = malloc((size_t)n * n * 4);
    checker(t, n, 3);
    if (format == GL_RGBA) {
        glTexImage2D(GL_TEXTURE_2D, 0, internal, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    } else {
        /* one or two channels taken from the checker */
        unsigned char *s = malloc((size_t)n * n * 2);
        int k = format == GL_LUMINANCE_ALPHA ? 2 : 1;
        for (int i = 0; i < n * n; i++) {
            s[i * k] = t[i * 4];
            if (k == 2) s[i * k + 1] = t[i * 4 + 3];
        }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, n, n, 0, format, GL_UNSIGNED_BYTE, s);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        free(s);
    }
    free(t);
}

/* Levels of distinct flat colours, to see which level is chosen. */
static void upload_levels(int n)
{
    static const unsigned char col[8][4] = {{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                                            {255, 255, 0, 255}, {255, 0, 255, 255}, {0, 255, 255, 255},
                                            {255, 255, 255, 255}, {128, 128, 128, 255}};
    unsigned char *t = malloc((size_t)n * n * 4);
    for (int l = 0; n >> l; l++) {
        int s = n >> l;
        for (int i = 0; i < s * s; i++) {
            memcpy(t + 4 * i, col[l & 7], 4);
            if (((i % s) + (i / s)) & 1) t[4 * i + 3] = 200; /* a little structure */
            if (((i % s) ^ (i / s)) & 2) t[4 * i + 1] = (unsigned char)(t[4 * i + 1] / 2 + 60);
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    }
    free(t);
}

static void setup_view(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* A quad receding in perspective, texture coordinates s0..s1 x t0..t1. */
static void quad(float s0, float s1, float t0, float t1)
{
    glPushMatrix();
    glTranslatef(0, -0.2f, -3.0f);
    glRotatef(-62, 1, 0, 0);
    glRotatef(17, 0, 0, 1);
    glBegin(GL_QUADS);
    /* One colour for the quad: softgl and llvmpipe split a quad into
     * triangles differently, which shows with per-vertex colours in
     * perspective (not a texturing matter). */
    glColor4f(1, 0.8f, 0.6f, 0.75f);
    glTexCoord2f(s0, t0); glVertex3f(-2.5f, -2.5f, 0);
    glTexCoord2f(s1, t0); glVertex3f(2.5f, -2.5f, 0);
    glTexCoord2f(s1, t1); glVertex3f(2.5f, 2.5f, 0);
    glTexCoord2f(s0, t1); glVertex3f(-2.5f, 2.5f, 0);
    glEnd();
    glPopMatrix();
}

static void emit(const char *name)
{
    glFinish();
    fprintf(out, "scene %s\n", name);
    fwrite(buf, 1, sizeof(buf), out);
}

static void state_i(const char *name, GLint v) { fprintf(out, "state %s %d\n", name, v); }

static GLuint tex_obj(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    return t;
}

static void filt(GLenum minf, GLenum magf)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)minf);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)magf);
}

static void reset(void)
{
    for (int u = 3; u >= 0; u--) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_1D);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_3D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
}

/* ---- cube maps (GL 1.3) and depth textures (GL 1.4) ---- */

static const GLenum cube_faces[6] = {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
                                     GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                     GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};

/* A cube map of n x n faces, each its own base colour with a gradient
 * and a marked corner, so both the face and the (s, t) orientation show. */
static GLuint upload_cube(int n, bool mipmaps)
{
    static const unsigned char base[6][3] = {{230, 40, 40},  {40, 230, 40},  {40, 40, 230},
                                             {230, 230, 40}, {230, 40, 230}, {40, 230, 230}};
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    if (mipmaps) glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    unsigned char *px = malloc((size_t)n * n * 4);
    for (int f = 0; f < 6; f++) {
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                unsigned char *p = px + 4 * (y * n + x);
                int band = ((x * 4) / n + (y * 4) / n) & 1;
                p[0] = (unsigned char)(base[f][0] * (band ? 3 : 4) / 4);
                p[1] = (unsigned char)(base[f][1] * (n + x) / (2 * n));
                p[2] = (unsigned char)(base[f][2] * (n + y) / (2 * n));
                p[3] = 255;
                if (x < n / 4 && y < n / 4) p[0] = p[1] = p[2] = 250; /* the (0, 0) corner */
            }
        glTexImage2D(cube_faces[f], 0, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    }
    free(px);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

/* A sphere-like mesh (a tessellated ball of radius rad around the eye's
 * view axis) with per-vertex normals. */
static void ball(float rad, int slices, int stacks)
{
    glPushMatrix();
    glTranslatef(0, 0, -3.2f);
    glRotatef(25, 1, 0, 0);
    glRotatef(-30, 0, 1, 0);
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; i++)
            for (int k = 0; k < 2; k++) {
                float th = 3.14159265f * (float)(j + k) / (float)stacks;
                float ph = 2.0f * 3.14159265f * (float)i / (float)slices;
                float nx = sinf(th) * cosf(ph), ny = cosf(th), nz = sinf(th) * sinf(ph);
                glNormal3f(nx, ny, nz);
                glVertex3f(rad * nx, rad * ny, rad * nz);
            }
        glEnd();
    }
    glPopMatrix();
}

/* A depth texture of n x n: a tilted plane of depths with a raised block,
 * the shape a shadow map has. */
static void upload_depth(int n, GLint internal)
{
    float *z = malloc(sizeof(float) * (size_t)n * n);
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            float v = 0.3f + 0.4f * (float)(x + y) / (float)(2 * n - 2);
            if (x >= n / 4 && x < n / 2 && y >= n / 3 && y < (3 * n) / 4) v = 0.15f;
            z[y * n + x] = v;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, internal, n, n, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    free(z);
}

/* A quad with r rising across it (0.1 .. 0.9 from one corner to the other). */
static void quad_r(void)
{
    glPushMatrix();
    glTranslatef(0, -0.2f, -3.0f);
    glRotatef(-50, 1, 0, 0);
    glRotatef(11, 0, 0, 1);
    glBegin(GL_QUADS);
    glColor4f(1, 0.8f, 0.6f, 0.75f);
    glTexCoord3f(-0.1f, -0.1f, 0.1f); glVertex3f(-2.2f, -2.2f, 0);
    glTexCoord3f(1.1f, -0.1f, 0.5f); glVertex3f(2.2f, -2.2f, 0);
    glTexCoord3f(1.1f, 1.1f, 0.9f); glVertex3f(2.2f, 2.2f, 0);
    glTexCoord3f(-0.1f, 1.1f, 0.5f); glVertex3f(-2.2f, 2.2f, 0);
    glEnd();
    glPopMatrix();
}

/* 16x16 of S3TC blocks from a fixed pseudo-random sequence, with both
 * endpoint orders (DXT1 four- and three-colour blocks) and both DXT5 alpha
 * ramps. */
static void make_blocks(GLenum fmt, unsigned char *b, size_t n)
{
    unsigned v = 12345u + (unsigned)fmt;
    for (size_t i = 0; i < n; i++) {
        v = v * 1103515245u + 12345u;
        b[i] = (unsigned char)(v >> 16);
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    out = fopen(argv[1], "wb");
    if (!out) return 2;
    OSMesaContext om = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!om || !OSMesaMakeCurrent(om, buf, GL_UNSIGNED_BYTE, W, H)) return 3;
    /* Which implementation really runs: the runner checks it per side. */
    char lib[1024];
    int nlib = sgl_mapped_osmesa(lib, sizeof lib);
    fprintf(out, "lib %d %s\n", nlib, lib);
    glEnable(GL_DEPTH_TEST);
    char name[128];

    /* Filters x wraps on a 16x16 RGBA8 texture. */
    static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const char *wrapn[] = {"repeat", "clamp", "edge", "border", "mirror"};
    static const GLenum filters[] = {GL_NEAREST, GL_LINEAR};
    GLuint t = tex_obj();
    upload_checker(16, GL_RGBA, GL_RGBA);
    static const float border[4] = {0.2f, 0.9f, 0.4f, 0.7f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    for (int w = 0; w < 5; w++)
        for (int f = 0; f < 2; f++) {
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_2D, t);
            glEnable(GL_TEXTURE_2D);
            filt(filters[f], filters[f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[w]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[w]);
            quad(-1.3f, 2.2f, -0.7f, 1.9f);
            snprintf(name, sizeof name, "wrap_%s_%s", wrapn[w], f ? "linear" : "nearest");
            emit(name);
        }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);

    /* Mipmapping with distinct levels. */
    static const GLenum minf[] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                  GL_LINEAR_MIPMAP_LINEAR};
    static const char *minn[] = {"nmn", "lmn", "nml", "lml"};
    GLuint tm = tex_obj();
    upload_levels(64);
    for (int m = 0; m < 4; m++)
        for (int mag = 0; mag < 2; mag++) {
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_2D, tm);
            glEnable(GL_TEXTURE_2D);
            filt(minf[m], filters[mag]);
            quad(0, 6, 0, 6);
            snprintf(name, sizeof name, "mip_%s_mag%s", minn[m], mag ? "linear" : "nearest");
            emit(name);
        }
    /* LOD bias through the environment and the object. */
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_2D, tm);
    glEnable(GL_TEXTURE_2D);
    filt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.0f);
    quad(0, 6, 0, 6);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    emit("mip_lod_bias");
    /* Base/max level. */
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_2D, tm);
    glEnable(GL_TEXTURE_2D);
    filt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    quad(0, 6, 0, 6);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    emit("mip_base_max_level");

    /* GL_GENERATE_MIPMAP from a checker. */
    GLuint tg = tex_obj();
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    upload_checker(32, GL_RGBA, GL_RGBA);
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_2D, tg);
    glEnable(GL_TEXTURE_2D);
    filt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    quad(0, 5, 0, 5);
    emit("generate_mipmap");

    /* Environment modes x base formats. */
    static const GLenum modes[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
    static const char *moden[] = {"modulate", "replace", "decal", "blend", "add"};
    static const GLint ifmt[] = {GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY};
    static const GLenum cfmt[] = {GL_RGBA, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_LUMINANCE};
    static const char *ifn[] = {"rgba", "rgb", "alpha", "lum", "lumalpha", "intensity"};
    static const float envc[4] = {0.9f, 0.3f, 0.6f, 0.4f};
    GLuint tf[6];
    for (int i = 0; i < 6; i++) {
        tf[i] = tex_obj();
        upload_checker(8, ifmt[i], cfmt[i]);
        filt(GL_NEAREST, GL_NEAREST);
    }
    for (int m = 0; m < 5; m++)
        for (int i = 0; i < 6; i++) {
            if (modes[m] == GL_DECAL && i >= 2) continue; /* undefined for the others */
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_2D, tf[i]);
            glEnable(GL_TEXTURE_2D);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
            quad(0, 2, 0, 2);
            snprintf(name, sizeof name, "env_%s_%s", moden[m], ifn[i]);
            emit(name);
        }

    /* ARB_texture_env_combine functions. */
    static const GLenum comb[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                                  GL_DOT3_RGB, GL_DOT3_RGBA};
    static const char *combn[] = {"replace", "modulate", "add", "add_signed", "interpolate", "subtract", "dot3_rgb",
                                  "dot3_rgba"};
    for (int c = 0; c < 8; c++) {
        reset();
        setup_view();
        glBindTexture(GL_TEXTURE_2D, tf[0]);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)comb[c]);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, c < 6 ? (GLint)comb[c] : GL_MODULATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, c == 4 ? GL_ONE_MINUS_SRC_COLOR : GL_SRC_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_CONSTANT);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, c == 1 ? 2.0f : 1.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, c == 2 ? 4.0f : 1.0f);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
        quad(0, 2, 0, 2);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
        snprintf(name, sizeof name, "combine_%s", combn[c]);
        emit(name);
    }

    /* Two units: RGB modulate, then luminance add on a rotated texture matrix. */
    reset();
    setup_view();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t);
    filt(GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tf[3]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(0, -0.2f, -3.0f);
    glRotatef(-62, 1, 0, 0);
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 0); glVertex3f(-2.5f, -2.5f, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 0); glVertex3f(2.5f, -2.5f, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2); glMultiTexCoord2f(GL_TEXTURE1, 1, 1); glVertex3f(2.5f, 2.5f, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 2); glMultiTexCoord2f(GL_TEXTURE1, 0, 1); glVertex3f(-2.5f, 2.5f, 0);
    glEnd();
    glPopMatrix();
    emit("two_units");
    glActiveTexture(GL_TEXTURE0);
    filt(GL_NEAREST, GL_NEAREST);

    /* Sphere map on a curved patch (normals vary across it). */
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_2D, t);
    filt(GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glPushMatrix();
    glTranslatef(0, 0, -3.0f);
    for (int j = 0; j < 8; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 8; i++)
            for (int k = 0; k < 2; k++) {
                float a = -1.2f + 2.4f * (float)i / 8, b = -1.2f + 2.4f * (float)(j + k) / 8;
                float nx = sinf(a), ny = sinf(b), nz = sqrtf(fmaxf(0.0f, 1 - nx * nx - ny * ny));
                glNormal3f(nx, ny, nz);
                glVertex3f(1.6f * nx, 1.6f * ny, 1.6f * nz - 1.6f);
            }
        glEnd();
    }
    glPopMatrix();
    emit("texgen_sphere");
    /* Object- and eye-linear generation. */
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_2D, t);
    glEnable(GL_TEXTURE_2D);
    static const float sp[4] = {0.5f, 0.1f, 0, 0.5f}, tp[4] = {0, 0.4f, 0.3f, 0.2f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, sp);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_T, GL_EYE_PLANE, tp);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    quad(0, 0, 0, 0);
    emit("texgen_linear");
    filt(GL_NEAREST, GL_NEAREST);

    /* 1D and 3D textures. */
    reset();
    setup_view();
    GLuint t1;
    glGenTextures(1, &t1);
    glBindTexture(GL_TEXTURE_1D, t1);
    unsigned char line[16 * 4];
    for (int i = 0; i < 16; i++) {
        line[4 * i] = (unsigned char)(i * 16);
        line[4 * i + 1] = (unsigned char)(255 - i * 16);
        line[4 * i + 2] = (unsigned char)((i & 1) * 255);
        line[4 * i + 3] = 255;
    }
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_1D);
    quad(0, 1.5f, 0, 1);
    emit("tex1d_linear");
    reset();
    setup_view();
    GLuint t3;
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    unsigned char vol[8 * 8 * 4 * 4];
    for (int i = 0; i < 8 * 8 * 4; i++) {
        vol[4 * i] = (unsigned char)((i % 8) * 32);
        vol[4 * i + 1] = (unsigned char)(((i / 8) % 8) * 32);
        vol[4 * i + 2] = (unsigned char)((i / 64) * 80);
        vol[4 * i + 3] = 255;
    }
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_3D);
    glMultiTexCoord3f(GL_TEXTURE0, 0, 0, 0.6f);
    glPushMatrix();
    glTranslatef(0, -0.2f, -3.0f);
    glRotatef(-62, 1, 0, 0);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.1f); glVertex3f(-2.5f, -2.5f, 0);
    glTexCoord3f(1, 0, 0.4f); glVertex3f(2.5f, -2.5f, 0);
    glTexCoord3f(1, 1, 0.9f); glVertex3f(2.5f, 2.5f, 0);
    glTexCoord3f(0, 1, 0.6f); glVertex3f(-2.5f, 2.5f, 0);
    glEnd();
    glPopMatrix();
    emit("tex3d_nearest");

    /* Copy the framebuffer into a texture and draw with it. */
    reset();
    GLuint tc = tex_obj();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 64, 64, 0);
    filt(GL_LINEAR, GL_LINEAR);
    setup_view();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    quad(0, 1, 0, 1);
    emit("copy_tex_image");

    /* Sized formats with fewer bits. */
    static const GLint sized[] = {GL_RGBA4, GL_RGB5_A1, GL_R3_G3_B2, GL_RGB5};
    static const char *sizedn[] = {"rgba4", "rgb5_a1", "r3_g3_b2", "rgb5"};
    for (int i = 0; i < 4; i++) {
        reset();
        setup_view();
        glGenTextures(1, &tc);
        glBindTexture(GL_TEXTURE_2D, tc);
        upload_checker(8, sized[i], GL_RGBA);
        filt(GL_NEAREST, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        quad(0, 1, 0, 1);
        snprintf(name, sizeof name, "sized_%s", sizedn[i]);
        emit(name);
    }


    /* Cube maps: reflection-map and normal-map texgen on a ball, nearest
     * and linear, and explicit direction coordinates on a quad. */
    GLuint tcube = upload_cube(16, false);
    static const GLenum cube_gen[] = {GL_REFLECTION_MAP, GL_NORMAL_MAP};
    static const char *cube_genn[] = {"reflection", "normal"};
    for (int g = 0; g < 2; g++)
        for (int f = 0; f < 2; f++) {
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_CUBE_MAP, tcube);
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, (GLint)filters[f]);
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, (GLint)filters[f]);
            glEnable(GL_TEXTURE_CUBE_MAP);
            glEnable(GL_TEXTURE_2D); /* the cube map takes precedence (3.8.15) */
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)cube_gen[g]);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)cube_gen[g]);
            glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, (GLint)cube_gen[g]);
            glEnable(GL_TEXTURE_GEN_S);
            glEnable(GL_TEXTURE_GEN_T);
            glEnable(GL_TEXTURE_GEN_R);
            glColor4f(1, 1, 1, 1);
            ball(1.6f, 24, 16);
            snprintf(name, sizeof name, "cube_%s_%s", cube_genn[g], f ? "linear" : "nearest");
            emit(name);
        }
    /* Mipmapped (GL_GENERATE_MIPMAP per face): the level of detail of the
     * face's (s, t), which llvmpipe approximates per 2x2 quad like 2D ones. */
    GLuint tcubem = upload_cube(32, true);
    for (int m = 0; m < 4; m += 2) {
        reset();
        setup_view();
        glBindTexture(GL_TEXTURE_CUBE_MAP, tcubem);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, (GLint)minf[m]);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glEnable(GL_TEXTURE_CUBE_MAP);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
        glColor4f(1, 1, 1, 1);
        ball(1.6f, 24, 16);
        snprintf(name, sizeof name, "mip_cube_%s", minn[m]);
        emit(name);
    }
    reset();
    setup_view();
    glBindTexture(GL_TEXTURE_CUBE_MAP, tcube);
    /* LINEAR: with NEAREST, the few pixels whose interpolated direction
     * lies within rounding of a texel edge pick the neighbour texel on one
     * side or the other (measured: 10 of 9216 pixels). */
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPushMatrix();
    glTranslatef(0, 0, -3.0f);
    glBegin(GL_QUADS);
    glTexCoord3f(-0.6f, -0.8f, 1.0f); glVertex3f(-2.0f, -2.0f, 0);
    glTexCoord3f(1.0f, -0.7f, 0.5f); glVertex3f(2.0f, -2.0f, 0);
    glTexCoord3f(0.8f, 0.9f, -1.0f); glVertex3f(2.0f, 2.0f, 0);
    glTexCoord3f(-0.9f, 1.0f, -0.4f); glVertex3f(-2.0f, 2.0f, 0);
    glEnd();
    glPopMatrix();
    emit("cube_explicit_coords");

    /* Depth textures: the depth as luminance/intensity/alpha, and
     * ARB_shadow comparisons with nearest and linear filters. */
    GLuint tdep = tex_obj();
    upload_depth(16, GL_DEPTH_COMPONENT24);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    static const GLenum dmodes[] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
    static const char *dmoden[] = {"luminance", "intensity", "alpha"};
    for (int m = 0; m < 3; m++) {
        reset();
        setup_view();
        glBindTexture(GL_TEXTURE_2D, tdep);
        filt(GL_NEAREST, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)dmodes[m]);
        glEnable(GL_TEXTURE_2D);
        quad_r();
        snprintf(name, sizeof name, "depth_mode_%s", dmoden[m]);
        emit(name);
    }
    static const GLenum sfuncs[] = {GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER, GL_ALWAYS, GL_NEVER};
    static const char *sfuncn[] = {"lequal", "gequal", "less", "greater", "always", "never"};
    for (int fn = 0; fn < 6; fn++)
        for (int f = 0; f < 2; f++) {
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_2D, tdep);
            filt(filters[f], filters[f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)sfuncs[fn]);
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, fn == 1 ? GL_INTENSITY : GL_LUMINANCE);
            glEnable(GL_TEXTURE_2D);
            quad_r();
            snprintf(name, sizeof name, "shadow_%s_%s", sfuncn[fn], f ? "linear" : "nearest");
            emit(name);
        }
    /* A shadow map made by glCopyTexImage2D from the depth buffer, then
     * compared with eye-linear r on the scene drawn again. */
    reset();
    setup_view();
    glColor4f(1, 1, 1, 1);
    ball(1.2f, 16, 12);
    GLuint tsh = tex_obj();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 64, 64, 0);
    state_i("copy_depth_error", (GLint)glGetError());
    filt(GL_LINEAR, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    setup_view();
    glEnable(GL_TEXTURE_2D);
    quad_r();
    emit("shadow_copied_depth");
    float *zback = calloc(64 * 64, sizeof(float));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zback);
    state_i("copied_depth_corner_x1e4", (GLint)(zback[0] * 10000.0f + 0.5f));
    state_i("copied_depth_ball_x1e3", (GLint)(zback[60 * 64 + 60] * 1000.0f + 0.5f));
    free(zback);
    (void)tsh;


    /* S3TC blocks given with glCompressedTexImage2D, drawn NEAREST and
     * LINEAR (the decoding must match llvmpipe's exactly). */
    static const GLenum s3tc[] = {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                                  GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT};
    static const char *s3tcn[] = {"dxt1_rgb", "dxt1_rgba", "dxt3", "dxt5"};
    GLuint ts3[4];
    unsigned char blocks[16 * 16];
    for (int i = 0; i < 4; i++) {
        ts3[i] = tex_obj();
        int size = (i < 2 ? 8 : 16) * 16;
        make_blocks(s3tc[i], blocks, (size_t)size);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, s3tc[i], 16, 16, 0, size, blocks);
        for (int f = 0; f < 2; f++) {
            reset();
            setup_view();
            glBindTexture(GL_TEXTURE_2D, ts3[i]);
            filt(filters[f], filters[f]);
            glEnable(GL_TEXTURE_2D);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
            quad(0, 1, 0, 1);
            snprintf(name, sizeof name, "s3tc_%s_%s", s3tcn[i], f ? "linear" : "nearest");
            emit(name);
        }
    }

    /* State. */
    GLint v;
    glBindTexture(GL_TEXTURE_2D, t);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v); state_i("binding_2d_is_t", v == (GLint)t);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v); state_i("level0_width", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v); state_i("level0_internal", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &v); state_i("level1_width", v);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v); state_i("wrap_s", v);
    glBindTexture(GL_TEXTURE_2D, tg);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &v); state_i("generated_level3_width", v);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v); state_i("proxy_64", v);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v); state_i("proxy_huge", v);
    unsigned char back[16 * 16 * 4];
    glBindTexture(GL_TEXTURE_2D, t);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    unsigned char ref[16 * 16 * 4];
    checker(ref, 16, 3);
    state_i("get_tex_image_roundtrip", memcmp(back, ref, sizeof ref) == 0);
    glBindTexture(GL_TEXTURE_2D, tf[3]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    state_i("get_lum_as_rgba_g", back[1]);
    state_i("get_lum_as_rgba_r", back[4]);
    state_i("error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    state_i("bad_border", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, NULL);
    state_i("bad_packed", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_FLOAT + 100, NULL);
    state_i("bad_type", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    state_i("bad_level", (GLint)glGetError());
    glBindTexture(GL_TEXTURE_1D, t);
    state_i("bind_wrong_target", (GLint)glGetError());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    state_i("bad_filter", (GLint)glGetError());
    /* Cube map and depth texture state. */
    glBindTexture(GL_TEXTURE_CUBE_MAP, tcube);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v); state_i("binding_cube_is_tcube", v == (GLint)tcube);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_WIDTH, &v); state_i("cube_negz_width", v);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    state_i("cube_posy_internal", v);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v); state_i("cube_level_query_error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    state_i("cube_target_image_error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    state_i("cube_nonsquare_error", (GLint)glGetError());
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 128, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v); state_i("cube_proxy_128", v);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 1 << 16, 1 << 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v); state_i("cube_proxy_huge", v);
    unsigned char cback[16 * 16 * 4];
    glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGBA, GL_UNSIGNED_BYTE, cback);
    state_i("cube_negx_texel_g", cback[4 * 37 + 1]);
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, cback);
    state_i("cube_get_image_error", (GLint)glGetError());
    glBindTexture(GL_TEXTURE_2D, tdep);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v); state_i("depth24_size", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v); state_i("depth24_internal", v);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v); state_i("depth_compare_mode", v);
    float dback[16 * 16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, dback);
    state_i("depth_texel_37_x1e5", (GLint)(dback[37] * 100000.0f + 0.5f));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, cback);
    state_i("depth_get_rgba_error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_FLOAT, NULL);
    state_i("depth_colour_data_error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v); state_i("depth16_size", v);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_R_TO_TEXTURE);
    state_i("bad_compare_func", (GLint)glGetError());
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGB);
    state_i("bad_depth_mode", (GLint)glGetError());
    /* Uncompressed data for S3TC and generic compressed formats: 4x4 blocks
     * of one 5:6:5-exact colour each (alpha 255 or 0 for DXT1 RGBA, any for
     * DXT3/5 as 4-bit / two-valued), which any S3TC compressor keeps
     * exactly, so softgl's encoder and llvmpipe's agree. */
    static const GLenum upfmt[] = {GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
                                   GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGB};
    static const char *upfmtn[] = {"dxt1_rgba", "dxt3", "dxt5", "generic_rgb"};
    unsigned char flat[16 * 16 * 4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            int b = (y / 4) * 4 + x / 4;
            unsigned char *p = flat + 4 * (y * 16 + x);
            p[0] = (unsigned char)(((b * 5) & 31) * 255 / 31);
            p[1] = (unsigned char)(((b * 11 + 7) & 63) * 255 / 63);
            p[2] = (unsigned char)(((31 - b) & 31) * 255 / 31);
            p[3] = (b % 3) ? 255 : 0;
        }
    for (int i = 0; i < 4; i++) {
        reset();
        setup_view();
        tex_obj();
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)upfmt[i], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, flat);
        filt(GL_NEAREST, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        quad(0, 1, 0, 1);
        snprintf(name, sizeof name, "s3tc_upload_%s", upfmtn[i]);
        emit(name);
    }

    /* Compressed texture state. */
    glBindTexture(GL_TEXTURE_2D, ts3[3]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v); state_i("dxt5_compressed", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v); state_i("dxt5_image_size", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v); state_i("dxt5_internal", v);
    unsigned char bback[16 * 16];
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, bback);
    make_blocks(s3tc[3], blocks, sizeof blocks);
    state_i("dxt5_blocks_roundtrip", memcmp(bback, blocks, sizeof blocks) == 0);
    /* glGetTexImage of it is not compared: Mesa's CPU decoder (used there)
     * rounds some interpolated texels 1 lower than llvmpipe's sampler,
     * which the s3tc_* scenes match exactly. */
    unsigned char dxt_texels[16 * 16 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, dxt_texels);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, 16, 0, 100, blocks);
    state_i("dxt1_bad_size_error", (GLint)glGetError());
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16, blocks);
    state_i("dxt5_unaligned_sub_error", (GLint)glGetError());
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 8, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16, blocks);
    state_i("dxt5_sub_error", (GLint)glGetError());
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, bback);
    state_i("dxt5_sub_block", memcmp(bback + 16 * (2 * 4 + 1), blocks, 16) == 0);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 16, blocks);
    state_i("dxt5_sub_other_format_error", (GLint)glGetError());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, dxt_texels);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v); state_i("teximage_dxt5_compressed", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v);
    state_i("teximage_dxt5_image_size", v);
    GLint nfmt = 0, fmts[64];
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &nfmt);
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, fmts);
    int listed = 0;
    for (int i = 0; i < nfmt && nfmt <= 64; i++)
        listed += (fmts[i] == GL_COMPRESSED_RGB_S3TC_DXT1_EXT) + 2 * (fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT) +
                  4 * (fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT3_EXT) + 8 * (fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
    state_i("s3tc_formats_listed_mask", listed);
    static const GLenum generic[] = {GL_COMPRESSED_ALPHA, GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB};
    for (int i = 0; i < 3; i++) {
        char key[64];
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)generic[i], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, dxt_texels);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        snprintf(key, sizeof key, "generic_%x_internal", generic[i]);
        state_i(key, v);
        glTexImage1D(GL_TEXTURE_1D, 0, (GLint)generic[i], 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, dxt_texels);
        glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        snprintf(key, sizeof key, "generic_%x_1d_internal", generic[i]);
        state_i(key, v);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, dxt_texels);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v); state_i("generic_rgba_compressed", v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v); state_i("generic_rgba_internal", v);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, bback);
    state_i("generic_get_compressed_error", (GLint)glGetError());
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, blocks);
    state_i("generic_compressed_teximage_error", (GLint)glGetError());
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 32, 32, 0, 1024, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v); state_i("dxt3_proxy_width", v);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v); state_i("dxt3_proxy_compressed", v);
    state_i("compress_error", (GLint)glGetError());
    fclose(out);
    OSMesaDestroyContext(om);
    return 0;
}
