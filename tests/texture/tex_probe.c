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
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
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
    fclose(out);
    OSMesaDestroyContext(om);
    return 0;
}
