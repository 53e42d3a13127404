/* An OpenGL ES 1.1 client as ES programs are written: linked against
 * libEGL.so.1 and libGLESv1_CM.so.1 only, Khronos headers, an ES 1.1
 * context from eglBindAPI(EGL_OPENGL_ES_API) on a pbuffer of the
 * surfaceless platform (argument "surfaceless") or of an X display
 * ("x11"). It draws one frame with fixed-point and float ES calls
 * (fixed, byte and float arrays, lighting, fog, a user clip plane, a
 * paletted mipmapped texture, a point size array) and writes it as a PPM
 * (argument 2), so that tests/egl/gles1_compare.py can compare the same
 * program's frame on softgl and on Mesa. It also checks what does not
 * depend on the implementation's pixels: the EGL errors for OpenGL ES 2/3
 * requests and cross-API sharing, the context queries, glGetFixedv, the
 * ES texture-image errors. Prints "renderer: ..." and exits non-zero on
 * any failed check. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96
#define FX(f) ((GLfixed)((f) * 65536.0))

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static void check_egl(EGLint want, const char *what)
{
    EGLint got = eglGetError();
    if (got != want) {
        printf("FAIL: %s: EGL error 0x%x, expected 0x%x\n", what, got, want);
        failures++;
    }
}

static void check_gl(GLenum want, const char *what)
{
    GLenum got = glGetError();
    if (got != want) {
        printf("FAIL: %s: GL error 0x%x, expected 0x%x\n", what, got, want);
        failures++;
    }
}

static EGLDisplay open_display(const char *platform)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get) return EGL_NO_DISPLAY;
    if (strcmp(platform, "x11") == 0) return get(EGL_PLATFORM_X11_KHR, EGL_DEFAULT_DISPLAY, NULL);
    return get(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
}

/* EGL 1.5 §3.7.1: an ES 2/3 context exactly when the config has its bit
 * (else EGL_BAD_CONFIG), no ES 1.2, an ES 1.0 request sharing the ES 1
 * context. */
static void context_errors(EGLDisplay d, EGLConfig c, EGLContext es1)
{
    EGLint renderable = 0;
    eglGetConfigAttrib(d, c, EGL_RENDERABLE_TYPE, &renderable);
    for (EGLint v = 2; v <= 3; v++) {
        const EGLint a[] = {EGL_CONTEXT_CLIENT_VERSION, v, EGL_NONE};
        EGLContext x = eglCreateContext(d, c, EGL_NO_CONTEXT, a);
        int has = (renderable & (v == 2 ? EGL_OPENGL_ES2_BIT : EGL_OPENGL_ES3_BIT_KHR)) != 0;
        check((x != EGL_NO_CONTEXT) == has, "an OpenGL ES 2/3 context exactly when the config has its bit");
        if (x != EGL_NO_CONTEXT) eglDestroyContext(d, x);
        else check_egl(EGL_BAD_CONFIG, "OpenGL ES 2/3 request on a config without it");
    }
    const EGLint bad_minor[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 2, EGL_NONE};
    check(eglCreateContext(d, c, EGL_NO_CONTEXT, bad_minor) == EGL_NO_CONTEXT, "no OpenGL ES 1.2");
    check_egl(EGL_BAD_MATCH, "OpenGL ES 1.2 request");
    const EGLint one_zero[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    EGLContext x = eglCreateContext(d, c, es1, one_zero);
    check(x != EGL_NO_CONTEXT, "an OpenGL ES 1.0 request, sharing with an ES context");
    if (x != EGL_NO_CONTEXT) eglDestroyContext(d, x);
}

/* A 4x4 PALETTE4_RGB8 texture with its 2x2 and 1x1 levels: a palette of 16
 * RGB entries, then the levels' 4-bit indices. */
static void paletted_texture(void)
{
    GLubyte data[16 * 3 + 8 + 2 + 1];
    memset(data, 0, sizeof(data));
    for (int i = 0; i < 16; i++) {
        data[3 * i + 0] = (GLubyte)(i * 17);
        data[3 * i + 1] = (GLubyte)(255 - i * 17);
        data[3 * i + 2] = (GLubyte)(i & 1 ? 255 : 40);
    }
    GLubyte *idx = data + 48;
    for (int t = 0; t < 16; t++) idx[t / 2] |= (GLubyte)((t % 2 ? t : (15 - t)) << (t % 2 ? 0 : 4));
    idx[8] = 0x3c;
    idx[9] = 0x5a;
    idx[10] = 0x70;
    glCompressedTexImage2D(GL_TEXTURE_2D, -2, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof(data), data);
    check_gl(GL_NO_ERROR, "glCompressedTexImage2D(PALETTE4_RGB8, 3 levels)");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof(data) - 1, data);
    check_gl(GL_INVALID_VALUE, "a paletted image of the wrong size");
}

/* Each of the ten paletted formats as a 4x2 image (8 indices, a palette
 * whose entries are distinct bytes), drawn magnified in a strip of ten
 * squares along the top of the frame. */
static void paletted_formats(void)
{
    static const struct { GLenum format; int bits, entry; } f[] = {
        {GL_PALETTE4_RGB8_OES, 4, 3},  {GL_PALETTE4_RGBA8_OES, 4, 4}, {GL_PALETTE4_R5_G6_B5_OES, 4, 2},
        {GL_PALETTE4_RGBA4_OES, 4, 2}, {GL_PALETTE4_RGB5_A1_OES, 4, 2}, {GL_PALETTE8_RGB8_OES, 8, 3},
        {GL_PALETTE8_RGBA8_OES, 8, 4}, {GL_PALETTE8_R5_G6_B5_OES, 8, 2}, {GL_PALETTE8_RGBA4_OES, 8, 2},
        {GL_PALETTE8_RGB5_A1_OES, 8, 2},
    };
    static GLubyte data[256 * 4 + 8];
    static const GLbyte tc[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_BYTE, 0, tc);
    for (int i = 0; i < 10; i++) {
        int entries = 1 << f[i].bits, palette = entries * f[i].entry;
        for (int b = 0; b < palette; b++) data[b] = (GLubyte)(b * 37 + i * 11 + 5);
        for (int t = 0; t < 8; t++) {
            int k = (t * 5 + i) % entries;
            if (f[i].bits == 8) data[palette + t] = (GLubyte)k;
            else data[palette + t / 2] = (GLubyte)(t % 2 ? (data[palette + t / 2] & 0xf0) | k : k << 4);
        }
        int size = palette + (f[i].bits == 8 ? 8 : 4);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, f[i].format, 4, 2, 0, size, data);
        glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        GLfloat x0 = -1.0f + 0.2f * (GLfloat)i, y0 = 0.92f;
        const GLfloat q[] = {x0, y0, x0 + 0.18f, y0, x0, 1.0f, x0 + 0.18f, 1.0f};
        glVertexPointer(2, GL_FLOAT, 0, q);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    check_gl(GL_NO_ERROR, "the ten paletted formats");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_PALETTE8_RGB8_OES, 1, data);
    check_gl(GL_INVALID_OPERATION, "glCompressedTexSubImage2D of a paletted image");
}

static void draw(void)
{
    glViewport(0, 0, W, H);
    glClearColorx(FX(0.1), FX(0.2), FX(0.3), FX(1.0));
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthRangef(0.0f, 1.0f);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrthox(FX(-1), FX(1), FX(-1), FX(1), FX(-2), FX(2));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* 1. A smooth triangle from a fixed-point vertex array with ubyte colours. */
    static const GLfixed tri[] = {FX(-0.9), FX(0.1), FX(-0.1), FX(0.1), FX(-0.5), FX(0.9)};
    static const GLubyte tri_col[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FIXED, 0, tri);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, tri_col);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);

    /* 2. A lit quad (float and fixed lighting calls), rotated and scaled
     * with the fixed forms. */
    glPushMatrix();
    glTranslatex(FX(0.5), FX(0.5), 0);
    glRotatex(FX(30), 0, 0, FX(1));
    glScalef(0.35f, 0.35f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfixed diffuse[] = {FX(0.9), FX(0.7), FX(0.2), FX(1)};
    const GLfloat pos[] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightxv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, FX(10));
    glNormal3x(0, 0, FX(1));
    static const GLshort quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glVertexPointer(2, GL_SHORT, 0, quad);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_LIGHTING);
    glPopMatrix();

    /* 3. The paletted texture on a quad with byte texture coordinates,
     * modulated by a colour; fog (fixed-point parameters) over it. */
    paletted_texture();
    glEnable(GL_TEXTURE_2D);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4x(FX(1), FX(0.75), FX(1), FX(1));
    static const GLfloat tquad[] = {-0.9f, -0.9f, -0.1f, -0.9f, -0.9f, -0.1f, -0.1f, -0.1f};
    static const GLbyte tc[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glVertexPointer(2, GL_FLOAT, 0, tquad);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_BYTE, 0, tc);
    glEnable(GL_FOG);
    glFogx(GL_FOG_MODE, GL_LINEAR);
    glFogx(GL_FOG_START, FX(-1));
    glFogx(GL_FOG_END, FX(3));
    const GLfixed fog_color[] = {FX(1), FX(1), FX(1), FX(1)};
    glFogxv(GL_FOG_COLOR, fog_color);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_FOG);
    /* The same texture minified onto 12 and 6 pixels (8 repeats): its
     * 2x2 and 1x1 levels. */
    static const GLbyte tc8[] = {0, 0, 8, 0, 0, 8, 8, 8};
    static const GLfloat small[] = {0.05f, 0.55f, 0.30f, 0.55f, 0.05f, 0.80f, 0.30f, 0.80f,
                                    0.35f, 0.85f, 0.475f, 0.85f, 0.35f, 0.975f, 0.475f, 0.975f};
    glTexCoordPointer(2, GL_BYTE, 0, tc8);
    glVertexPointer(2, GL_FLOAT, 0, small);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glVertexPointer(2, GL_FLOAT, 0, small + 8);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);

    /* 4. A quad cut by a user clip plane (float form). */
    const GLfloat plane[] = {1, -1, 0, -1.0f}; /* keeps x - y >= 1 */
    glClipPlanef(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glColor4f(0.2f, 0.9f, 0.9f, 1);
    static const GLfloat cquad[] = {0.1f, -0.9f, 0.9f, -0.9f, 0.1f, -0.1f, 0.9f, -0.1f};
    glVertexPointer(2, GL_FLOAT, 0, cquad);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_CLIP_PLANE0);

    /* 5. Points sized by a fixed-point point size array. */
    static const GLfloat pts[] = {-0.8f, 0.0f, -0.6f, -0.02f, -0.4f, -0.05f};
    static const GLfixed sizes[] = {FX(2), FX(4), FX(6)};
    glColor4ub(255, 255, 0, 255);
    glVertexPointer(2, GL_FLOAT, 0, pts);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glPointSizePointerOES(GL_FIXED, 0, sizes);
    glDrawArrays(GL_POINTS, 0, 3);
    glDisableClientState(GL_POINT_SIZE_ARRAY_OES);
    glDisable(GL_DEPTH_TEST);
    paletted_formats();
    glDisableClientState(GL_VERTEX_ARRAY);
    check_gl(GL_NO_ERROR, "drawing");
}

static void state_checks(void)
{
    const char *version = (const char *)glGetString(GL_VERSION);
    check(version && strncmp(version, "OpenGL ES-CM 1.1", 16) == 0, "GL_VERSION names OpenGL ES-CM 1.1");
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_OES_compressed_paletted_texture") && strstr(ext, "GL_OES_point_size_array"),
          "ES 1.1's extensions are listed");
    GLint fmt = 0, type = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &fmt);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &type);
    check(fmt != 0 && type != 0, "GL_IMPLEMENTATION_COLOR_READ_FORMAT/TYPE_OES");
    glLineWidthx(FX(2.5));
    GLfixed lw = 0;
    glGetFixedv(GL_LINE_WIDTH, &lw);
    check(lw == FX(2.5), "glGetFixedv(GL_LINE_WIDTH) after glLineWidthx");
    glLineWidth(1);
    /* ES 1.1 §3.7.1: internalformat must match format. */
    GLubyte texel[4] = {0};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    check_gl(GL_INVALID_OPERATION, "glTexImage2D with internalformat != format");
    check_gl(GL_NO_ERROR, "state checks");
}

static int write_ppm(const char *path, const GLubyte *rgba)
{
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        for (int x = 0; x < W; x++) fwrite(rgba + 4 * (y * W + x), 1, 3, f);
    return fclose(f) == 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s surfaceless|x11 OUT.ppm\n", argv[0]);
        return 2;
    }
    EGLDisplay d = open_display(argv[1]);
    EGLint major, minor;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
        printf("FAIL: no EGL display on %s\n", argv[1]);
        return 1;
    }
    /* The attributes of Debian's xscreensaver hacks: no
     * EGL_RENDERABLE_TYPE, so the default EGL_OPENGL_ES_BIT. */
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                              EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 16, EGL_NONE};
    EGLConfig c;
    EGLint n = 0;
    if (!eglChooseConfig(d, attribs, &c, 1, &n) || n < 1) {
        printf("FAIL: no config with the default EGL_RENDERABLE_TYPE\n");
        return 1;
    }
    check(strstr(eglQueryString(d, EGL_CLIENT_APIS), "OpenGL_ES") != NULL, "EGL_CLIENT_APIS has OpenGL_ES");
    check(eglQueryAPI() == EGL_OPENGL_ES_API, "the initial API is OpenGL ES (EGL 1.5 §3.7)");
    check(eglBindAPI(EGL_OPENGL_ES_API), "eglBindAPI(EGL_OPENGL_ES_API)");
    const EGLint es1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, c, EGL_NO_CONTEXT, es1);
    if (ctx == EGL_NO_CONTEXT) {
        printf("FAIL: no OpenGL ES 1 context (0x%x)\n", eglGetError());
        return 1;
    }
    context_errors(d, c, ctx);
    EGLint v = 0;
    eglQueryContext(d, ctx, EGL_CONTEXT_CLIENT_TYPE, &v);
    check(v == EGL_OPENGL_ES_API, "EGL_CONTEXT_CLIENT_TYPE");
    eglQueryContext(d, ctx, EGL_CONTEXT_CLIENT_VERSION, &v);
    check(v == 1, "EGL_CONTEXT_CLIENT_VERSION");
    const EGLint pb[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, c, pb);
    if (s == EGL_NO_SURFACE || !eglMakeCurrent(d, s, s, ctx)) {
        printf("FAIL: no current pbuffer (0x%x)\n", eglGetError());
        return 1;
    }
    printf("renderer: %s | %s\n", (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION));
    state_checks();
    draw();
    static GLubyte rgba[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    check_gl(GL_NO_ERROR, "glReadPixels");
    check(write_ppm(argv[2], rgba), "writing the frame");
    /* What any ES 1.1 implementation draws: the clear colour at the
     * bottom centre, the lit quad's centre not clear. */
    const GLubyte *corner = rgba + 4 * (2 * W + W / 2);
    check(abs(corner[0] - 26) <= 1 && abs(corner[1] - 51) <= 1 && abs(corner[2] - 77) <= 1, "clear colour");
    const GLubyte *centre = rgba + 4 * ((3 * H / 4) * W + 3 * W / 4);
    check(centre[0] > 100 && centre[2] < 100, "the lit quad");
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(d, s);
    eglDestroyContext(d, ctx);
    eglTerminate(d);
    printf("%s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
