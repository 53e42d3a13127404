/* An OpenGL ES 2.0 client as ES 2.0 programs are written: linked against
 * libEGL.so.1 and libGLESv2.so.2 only, Khronos headers, an ES 2.0 context
 * (EGL_OPENGL_ES2_BIT config, EGL_CONTEXT_CLIENT_VERSION 2) on a pbuffer
 * of the surfaceless platform (argument "surfaceless") or of an X display
 * ("x11"). It draws one frame with GLSL ES 1.00 shaders (precision
 * statements and qualifiers, a varying colour, a uniform, a texture, a
 * vertex buffer, gl_FragCoord) and writes it as a PPM (argument 2), so
 * that tests/egl/gles1_compare.py can compare the frame on softgl and on
 * Mesa. It also checks what does not depend on the implementation's
 * pixels: the ES strings, the ES 2.0-only queries and commands, and that
 * GLSL ES rejects what it does not have (a desktop #version, a 3D
 * sampler, gl_FragDepth). Prints "renderer: ..." and exits non-zero on any
 * failed check. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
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

/* Compiles one shader; expect_ok says whether it must compile. */
static GLuint shader(GLenum type, const char *src, int expect_ok, const char *what)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok != !expect_ok) {
        char log[1024] = "";
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        printf("FAIL: %s: compile status %d, expected %d: %s\n", what, ok, expect_ok, log);
        failures++;
    }
    return s;
}

static GLuint program(const char *vs, const char *fs)
{
    GLuint p = glCreateProgram();
    glAttachShader(p, shader(GL_VERTEX_SHADER, vs, 1, "vertex shader"));
    glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs, 1, "fragment shader"));
    glBindAttribLocation(p, 0, "pos");
    glBindAttribLocation(p, 1, "colour");
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = "";
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        printf("FAIL: link: %s\n", log);
        failures++;
    }
    return p;
}

static const char vs_colour[] =
    "#version 100\n"
    "attribute highp vec2 pos;\n"
    "attribute lowp vec4 colour;\n"
    "varying lowp vec4 v_colour;\n"
    "uniform mediump float scale;\n"
    "void main() {\n"
    "    v_colour = colour;\n"
    "    gl_Position = vec4(pos * scale, 0.0, 1.0);\n"
    "}\n";

static const char fs_colour[] =
    "precision mediump float;\n"
    "varying lowp vec4 v_colour;\n"
    "void main() {\n"
    "#ifdef GL_ES\n"
    "    gl_FragColor = v_colour;\n"
    "#endif\n"
    "}\n";

static const char vs_tex[] =
    "attribute vec2 pos;\n"
    "varying mediump vec2 tc;\n"
    "void main() {\n"
    "    tc = pos * 0.5 + 0.5;\n"
    "    gl_Position = vec4(pos * 0.4 + vec2(0.5, -0.5), 0.0, 1.0);\n"
    "}\n";

static const char fs_tex[] =
    "#version 100\n"
    "precision highp float;\n"
    "uniform lowp sampler2D tex;\n"
    "varying mediump vec2 tc;\n"
    "void main() {\n"
    "    precision lowp int;\n"
    "    vec4 t = texture2D(tex, tc);\n"
    "    float stripe = mod(floor(gl_FragCoord.x / 4.0), 2.0);\n"
    "    gl_FragData[0] = vec4(t.rgb * (0.5 + 0.5 * stripe), 1.0);\n"
    "}\n";

static void draw(void)
{
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* 1. A smooth triangle from a vertex buffer, scaled by a uniform. */
    GLuint p = program(vs_colour, fs_colour);
    glUseProgram(p);
    glUniform1f(glGetUniformLocation(p, "scale"), 0.9f);
    static const GLfloat tri[] = {-1.0f, 0.0f, 0.0f, 0.0f, -0.5f, 1.0f};
    static const GLubyte col[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    GLuint buf;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, col);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(1);
    check_gl(GL_NO_ERROR, "the shaded triangle");

    /* 2. A 4x4 texture, nearest, on a quad, striped by gl_FragCoord. */
    static const GLubyte texels[4 * 4 * 4] = {
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
        0, 255, 255, 255, 255, 0, 255, 255, 255, 255, 255, 255, 128, 128, 128, 255,
        255, 128, 0, 255, 0, 128, 255, 255, 128, 0, 255, 255, 0, 0, 0, 255,
        64, 192, 64, 255, 192, 64, 64, 255, 64, 64, 192, 255, 255, 255, 128, 255,
    };
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint q = program(vs_tex, fs_tex);
    glUseProgram(q);
    glUniform1i(glGetUniformLocation(q, "tex"), 0);
    static const GLfloat quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    check_gl(GL_NO_ERROR, "the textured quad");
    glUseProgram(0);
}

/* ES 2.0's strings, queries and commands; GLSL ES 1.00's limits. */
static void state_checks(void)
{
    const char *version = (const char *)glGetString(GL_VERSION);
    const char *glsl = (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION);
    /* ES 2.0 §6.1.5 (a later, backwards compatible version may answer:
     * Mesa's is 3.2) */
    check(version && strncmp(version, "OpenGL ES ", 10) == 0 && version[10] >= '2', "GL_VERSION is \"OpenGL ES N.M ...\"");
    check(glsl && strncmp(glsl, "OpenGL ES GLSL ES ", 18) == 0, "GL_SHADING_LANGUAGE_VERSION is \"OpenGL ES GLSL ES N.M ...\"");
    GLboolean compiler = GL_FALSE;
    glGetBooleanv(GL_SHADER_COMPILER, &compiler);
    check(compiler == GL_TRUE, "GL_SHADER_COMPILER");
    GLint v = -1;
    glGetIntegerv(GL_MAX_VERTEX_UNIFORM_VECTORS, &v);
    check(v >= 128, "GL_MAX_VERTEX_UNIFORM_VECTORS >= 128 (ES 2.0 table 6.20)");
    glGetIntegerv(GL_MAX_VARYING_VECTORS, &v);
    check(v >= 8, "GL_MAX_VARYING_VECTORS >= 8");
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &v);
    check(v >= 16, "GL_MAX_FRAGMENT_UNIFORM_VECTORS >= 16");
    glGetIntegerv(GL_NUM_SHADER_BINARY_FORMATS, &v);
    check_gl(GL_NO_ERROR, "the ES 2.0 queries");
    GLint range[2] = {0, 0}, precision = -1;
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
    check(range[0] >= 62 && range[1] >= 62 && precision >= 16, "highp float is at least ES 2.0's minimum (§4.5.2)");
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_TEXTURE_2D, range, &precision);
    check_gl(GL_INVALID_ENUM, "glGetShaderPrecisionFormat of a bad precision type");
    glReleaseShaderCompiler();
    check_gl(GL_NO_ERROR, "glReleaseShaderCompiler");
    glGetString(GL_SHADING_LANGUAGE_VERSION + 1);
    check_gl(GL_INVALID_ENUM, "glGetString of a bad name");

    /* GLSL ES 1.00 is what an ES 2.0 context compiles (§3.4, §3.7, §7). */
    shader(GL_FRAGMENT_SHADER, "#version 110\nvoid main() { gl_FragColor = vec4(1.0); }\n", 0, "#version 110 in ES");
    shader(GL_FRAGMENT_SHADER, "precision mediump float;\nuniform sampler3D s;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
           0, "sampler3D is reserved in GLSL ES 1.00");
    shader(GL_FRAGMENT_SHADER, "precision mediump float;\nvoid main() { gl_FragDepth = 0.5; }\n", 0,
           "no gl_FragDepth in GLSL ES 1.00");
    shader(GL_FRAGMENT_SHADER, "precision mediump vec4;\nvoid main() { gl_FragColor = vec4(1.0); }\n", 0,
           "a default precision of vec4 (§4.5.3)");
    shader(GL_VERTEX_SHADER,
           "uniform int n;\nvoid main() { highp float x = float(gl_MaxVertexUniformVectors + gl_MaxVaryingVectors + n);\n"
           "  gl_Position = vec4(x); gl_PointSize = 1.0; }\n",
           1, "GLSL ES 1.00's built-in constants");
    check_gl(GL_NO_ERROR, "compiling");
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
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, NULL, NULL)) {
        printf("FAIL: no EGL display on %s\n", argv[1]);
        return 1;
    }
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT,
                              EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 16, EGL_NONE};
    EGLConfig c;
    EGLint n = 0;
    if (!eglChooseConfig(d, attribs, &c, 1, &n) || n < 1) {
        printf("FAIL: no config with EGL_OPENGL_ES2_BIT\n");
        return 1;
    }
    check(eglBindAPI(EGL_OPENGL_ES_API), "eglBindAPI(EGL_OPENGL_ES_API)");
    const EGLint es2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, c, EGL_NO_CONTEXT, es2);
    if (ctx == EGL_NO_CONTEXT) {
        printf("FAIL: no OpenGL ES 2 context (0x%x)\n", eglGetError());
        return 1;
    }
    EGLint v = 0;
    eglQueryContext(d, ctx, EGL_CONTEXT_CLIENT_VERSION, &v);
    check(v == 2, "EGL_CONTEXT_CLIENT_VERSION is 2");
    const EGLint pb[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, c, pb);
    if (s == EGL_NO_SURFACE || !eglMakeCurrent(d, s, s, ctx)) {
        printf("FAIL: no current pbuffer (0x%x)\n", eglGetError());
        return 1;
    }
    printf("renderer: %s | %s | %s\n", (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION),
           (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION));
    state_checks();
    draw();
    static GLubyte rgba[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    check_gl(GL_NO_ERROR, "glReadPixels");
    check(write_ppm(argv[2], rgba), "writing the frame");
    /* What any ES 2.0 implementation draws: the clear colour in the
     * bottom-left corner, the triangle's inside not the clear colour. */
    const GLubyte *corner = rgba + 4 * (2 * W + 2);
    check(abs(corner[0] - 26) <= 1 && abs(corner[1] - 51) <= 1 && abs(corner[2] - 77) <= 1, "clear colour");
    const GLubyte *inside = rgba + 4 * ((H / 2 + 10) * W + W / 4);
    check(!(abs(inside[0] - 26) <= 1 && abs(inside[1] - 51) <= 1), "the triangle is drawn");
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(d, s);
    eglDestroyContext(d, ctx);
    eglTerminate(d);
    return failures ? 1 : 0;
}
