// OpenGL ES 1.1 contexts (docs/GLES1.md) as an ES program sees them:
// linked against the system's libEGL.so.1 and libGLESv1_CM.so.1, Khronos
// headers only, run with softgl's build/lib first on LD_LIBRARY_PATH and no
// X server. The ES commands' conversions (fixed point, enums passed as
// they are), the state only ES has, the errors ES names for arrays and
// texture images, paletted textures' errors and texels, and what a desktop
// context refuses of it.
#include <gtest/gtest.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GLES/gl.h>
#include <GLES/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

#define FX(f) ((GLfixed)((f) * 65536.0))

struct Gles1 : ::testing::Test {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    EGLContext ctx = EGL_NO_CONTEXT;
    EGLSurface surf = EGL_NO_SURFACE;
    void SetUp() override
    {
        dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
        const EGLint a[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
        EGLint n = 0;
        ASSERT_TRUE(eglChooseConfig(dpy, a, &config, 1, &n));
        ASSERT_EQ(n, 1);
        ASSERT_TRUE(eglBindAPI(EGL_OPENGL_ES_API));
        ctx = make_context(EGL_OPENGL_ES_API);
        ASSERT_NE(ctx, EGL_NO_CONTEXT);
        const EGLint pb[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
        surf = eglCreatePbufferSurface(dpy, config, pb);
        ASSERT_TRUE(eglMakeCurrent(dpy, surf, surf, ctx));
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    void TearDown() override
    {
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglTerminate(dpy);
        eglBindAPI(EGL_OPENGL_ES_API);
    }
    EGLContext make_context(EGLenum api)
    {
        eglBindAPI(api);
        const EGLint es1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
        return eglCreateContext(dpy, config, EGL_NO_CONTEXT, api == EGL_OPENGL_ES_API ? es1 : nullptr);
    }
};

void expect_gl(GLenum e) { EXPECT_EQ(glGetError(), e) << std::hex << "0x" << e; }

TEST_F(Gles1, StringsAndExtensions)
{
    EXPECT_STREQ((const char *)glGetString(GL_VERSION), "OpenGL ES-CM 1.1 softgl 0.1");
    EXPECT_STREQ((const char *)glGetString(GL_VENDOR), "softgl");
    std::string ext = (const char *)glGetString(GL_EXTENSIONS);
    for (const char *e : {"GL_OES_fixed_point", "GL_OES_single_precision", "GL_OES_read_format",
                          "GL_OES_compressed_paletted_texture", "GL_OES_point_size_array", "GL_OES_point_sprite",
                          "GL_OES_matrix_get", "GL_OES_query_matrix", "GL_OES_byte_coordinates"})
        EXPECT_NE(ext.find(std::string(e) + " "), std::string::npos) << e;
    // Not an ES 1.1 string (no shading language).
    EXPECT_EQ(glGetString(0x8B8C), nullptr);
    expect_gl(GL_INVALID_ENUM);
    // The OES names of core commands are found by eglGetProcAddress.
    for (const char *f : {"glOrthofOES", "glAlphaFuncxOES", "glGetFixedvOES", "glQueryMatrixxOES",
                          "glPointSizePointerOES", "glOrthox", "glClearDepthf"})
        EXPECT_NE((void *)eglGetProcAddress(f), nullptr) << f;
}

TEST_F(Gles1, FixedPointCommandsConvertToTheFloatState)
{
    glLineWidthx(FX(3.5));
    GLfloat f = 0;
    glGetFloatv(GL_LINE_WIDTH, &f);
    EXPECT_EQ(f, 3.5f);
    GLfixed x = 0;
    glGetFixedv(GL_LINE_WIDTH, &x);
    EXPECT_EQ(x, FX(3.5));
    glClearColorx(FX(0.25), FX(0.5), FX(0.75), FX(1));
    GLfixed cc[4];
    glGetFixedv(GL_COLOR_CLEAR_VALUE, cc);
    EXPECT_EQ(cc[0], FX(0.25));
    EXPECT_EQ(cc[2], FX(0.75));
    // Booleans and integers: 1.0 and the value in S15.16.
    glEnable(GL_DEPTH_TEST);
    glGetFixedv(GL_DEPTH_TEST, &x);
    EXPECT_EQ(x, FX(1));
    glGetFixedv(GL_MATRIX_MODE, &x);
    EXPECT_EQ(x, (GLfixed)GL_MODELVIEW * 65536);
    // Matrices.
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatex(FX(1.5), FX(-2), 0);
    glScalex(FX(2), FX(2), FX(2));
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    EXPECT_EQ(m[0], 2.0f);
    EXPECT_EQ(m[12], 1.5f);
    EXPECT_EQ(m[13], -2.0f);
    // OES_matrix_get: the floats' bits.
    GLint bits[16];
    glGetIntegerv(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, bits);
    EXPECT_EQ(0, std::memcmp(bits, m, sizeof(m)));
    // OES_query_matrix: mantissa * 2^exponent.
    GLfixed mant[16];
    GLint expo[16];
    // An extension command: not in the ES 1.1 library ABI, found by name.
    auto query = (PFNGLQUERYMATRIXXOESPROC)eglGetProcAddress("glQueryMatrixxOES");
    ASSERT_NE((void *)query, nullptr);
    EXPECT_EQ(query(mant, expo), 0u);
    EXPECT_EQ(std::ldexp(mant[12] / 65536.0, expo[12]), 1.5);
    EXPECT_EQ(std::ldexp(mant[13] / 65536.0, expo[13]), -2.0);
    // Lights and materials, both ways.
    const GLfixed diffuse[] = {FX(0.5), FX(0.25), FX(1), FX(1)};
    glLightxv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    GLfloat fd[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fd);
    EXPECT_EQ(fd[1], 0.25f);
    GLfixed xd[4];
    glGetLightxv(GL_LIGHT0, GL_DIFFUSE, xd);
    EXPECT_EQ(xd[0], FX(0.5));
    glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, FX(20));
    glGetMaterialxv(GL_FRONT, GL_SHININESS, &x);
    EXPECT_EQ(x, FX(20));
    // Clip planes, float and fixed (stored in eye coordinates: through
    // the identity here).
    glLoadIdentity();
    const GLfloat plane[] = {1, 0.5f, 0, -0.25f};
    glClipPlanef(GL_CLIP_PLANE0, plane);
    GLfixed px[4];
    glGetClipPlanex(GL_CLIP_PLANE0, px);
    EXPECT_EQ(px[1], FX(0.5));
    EXPECT_EQ(px[3], FX(-0.25));
    glDepthRangef(0.25f, 0.75f);
    GLfixed dr[2];
    glGetFixedv(GL_DEPTH_RANGE, dr);
    EXPECT_EQ(dr[0], FX(0.25));
    expect_gl(GL_NO_ERROR);
}

TEST_F(Gles1, EnumParametersAreNotConverted)
{
    // ES 1.1: an enum passed to an x command is the enum, not 16.16.
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    GLint mode = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    EXPECT_EQ(mode, GL_DECAL);
    GLfixed xm = 0;
    glGetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &xm);
    EXPECT_EQ(xm, GL_DECAL);
    glTexEnvx(GL_TEXTURE_ENV, GL_RGB_SCALE, FX(2)); // a number
    GLfloat scale = 0;
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &scale);
    EXPECT_EQ(scale, 2.0f);
    glTexEnvx(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, FX(1.5)); // a number too
    GLfloat bias = 0;
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, &bias);
    EXPECT_EQ(bias, 1.5f);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    GLfixed mf = 0;
    glGetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &mf);
    EXPECT_EQ(mf, GL_LINEAR);
    glFogx(GL_FOG_MODE, GL_EXP2);
    GLint fm = 0;
    glGetIntegerv(GL_FOG_MODE, &fm);
    EXPECT_EQ(fm, GL_EXP2);
    glFogx(GL_FOG_DENSITY, FX(0.5));
    GLfloat density = 0;
    glGetFloatv(GL_FOG_DENSITY, &density);
    EXPECT_EQ(density, 0.5f);
    expect_gl(GL_NO_ERROR);
}

TEST_F(Gles1, ReadFormatAndCompressedFormats)
{
    GLint f = 0, t = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &f);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &t);
    EXPECT_EQ(f, GL_RGBA);
    EXPECT_EQ(t, GL_UNSIGNED_BYTE);
    GLint n = 0;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    ASSERT_EQ(n, 12);
    std::vector<GLint> formats(n);
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats.data());
    for (GLenum p = GL_PALETTE4_RGB8_OES; p <= GL_PALETTE8_RGB5_A1_OES; p++)
        EXPECT_NE(std::find(formats.begin(), formats.end(), (GLint)p), formats.end()) << p;
    expect_gl(GL_NO_ERROR);
}

TEST_F(Gles1, ArrayTypesOfTable2_4)
{
    static const GLfloat v[8] = {};
    glVertexPointer(2, GL_FIXED, 0, v);
    glVertexPointer(3, GL_BYTE, 0, v);
    glNormalPointer(GL_FIXED, 0, v);
    glColorPointer(4, GL_FIXED, 0, v);
    glTexCoordPointer(2, GL_BYTE, 0, v);
    glPointSizePointerOES(GL_FIXED, 0, v);
    expect_gl(GL_NO_ERROR);
    glVertexPointer(2, 0x1404 /* GL_INT: desktop only */, 0, v);
    expect_gl(GL_INVALID_ENUM);
    glColorPointer(4, GL_UNSIGNED_SHORT, 0, v);
    expect_gl(GL_INVALID_ENUM);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, v); // ES colours have 4 components
    expect_gl(GL_INVALID_VALUE);
    glTexCoordPointer(1, GL_FLOAT, 0, v);
    expect_gl(GL_INVALID_VALUE);
    glPointSizePointerOES(GL_SHORT, 0, v);
    expect_gl(GL_INVALID_ENUM);
    glPointSizePointerOES(GL_FLOAT, -4, v);
    expect_gl(GL_INVALID_VALUE);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    EXPECT_TRUE(glIsEnabled(GL_POINT_SIZE_ARRAY_OES));
    GLint type = 0;
    glGetIntegerv(GL_POINT_SIZE_ARRAY_TYPE_OES, &type);
    EXPECT_EQ(type, GL_FIXED);
    void *p = nullptr;
    glGetPointerv(GL_POINT_SIZE_ARRAY_POINTER_OES, &p);
    EXPECT_EQ(p, (const void *)v);
    expect_gl(GL_NO_ERROR);
}

TEST_F(Gles1, PointSizeArraySizesEachPoint)
{
    glViewport(0, 0, 16, 16);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLfloat pts[] = {-0.5f, 0.0f, 0.5f, 0.0f};
    static const GLfloat sizes[] = {1.0f, 4.0f};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glVertexPointer(2, GL_FLOAT, 0, pts);
    glPointSizePointerOES(GL_FLOAT, 0, sizes);
    glColor4f(1, 1, 1, 1);
    glDrawArrays(GL_POINTS, 0, 2);
    GLubyte px[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int left = 0, right = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            if (px[4 * (y * 16 + x)] == 255) (x < 8 ? left : right)++;
    EXPECT_EQ(left, 1);
    EXPECT_EQ(right, 16);
    // Disabled, GL_POINT_SIZE (1) again.
    glDisableClientState(GL_POINT_SIZE_ARRAY_OES);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_POINTS, 0, 2);
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int lit = 0;
    for (int i = 0; i < 16 * 16; i++) lit += px[4 * i] == 255;
    EXPECT_EQ(lit, 2);
    expect_gl(GL_NO_ERROR);
}

TEST_F(Gles1, TexImage2DRulesOf3_7_1)
{
    GLubyte t[64] = {};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 2, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, t);
    expect_gl(GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8_OES, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t); // sized: not ES 1.1
    expect_gl(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_FLOAT, t);
    expect_gl(GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, t);
    expect_gl(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    expect_gl(GL_INVALID_OPERATION);
}

TEST_F(Gles1, PalettedTextureErrorsAndTexels)
{
    // PALETTE8_RGBA8, 2x1 plus its 1x1 level: 256 entries, 2 + 1 indices.
    std::vector<GLubyte> d(256 * 4 + 3, 0);
    const GLubyte red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255};
    std::memcpy(&d[4 * 7], red, 4);
    std::memcpy(&d[4 * 9], green, 4);
    d[1024] = 7;
    d[1025] = 9;
    d[1026] = 9;
    glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_PALETTE8_RGBA8_OES, 2, 1, 0, (GLsizei)d.size(), d.data());
    expect_gl(GL_INVALID_VALUE); // level > 0
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_PALETTE8_RGBA8_OES, 2, 1, 1, (GLsizei)d.size(), d.data());
    expect_gl(GL_INVALID_VALUE); // border
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_PALETTE8_RGBA8_OES, 2, 1, 0, (GLsizei)d.size() + 1, d.data());
    expect_gl(GL_INVALID_VALUE); // size
    glCompressedTexImage2D(GL_TEXTURE_2D, -2, GL_PALETTE8_RGBA8_OES, 2, 1, 0, (GLsizei)d.size() + 1, d.data());
    expect_gl(GL_INVALID_VALUE); // a 2x1 image has 2 levels, not 3
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_PALETTE8_RGBA8_OES, 2, 1, 0, (GLsizei)d.size(), d.data());
    expect_gl(GL_NO_ERROR);
    // Draw the level-0 image over the pbuffer: left red, right green.
    glViewport(0, 0, 16, 16);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    static const GLfloat q[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    static const GLfloat tc[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, q);
    glTexCoordPointer(2, GL_FLOAT, 0, tc);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    GLubyte px[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(0, std::memcmp(&px[4 * (8 * 16 + 2)], red, 4));
    EXPECT_EQ(0, std::memcmp(&px[4 * (8 * 16 + 13)], green, 4));
    // The texture is complete: both levels were given (a missing one
    // would have drawn nothing textured).
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_PALETTE8_RGBA8_OES, 1, d.data());
    expect_gl(GL_INVALID_OPERATION);
}

TEST_F(Gles1, DesktopContextHasNoPointSizeArray)
{
    EGLContext gl = make_context(EGL_OPENGL_API);
    ASSERT_NE(gl, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(dpy, surf, surf, gl));
    static const GLfloat v[4] = {};
    glPointSizePointerOES(GL_FLOAT, 0, v);
    expect_gl(GL_INVALID_OPERATION);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    expect_gl(GL_INVALID_ENUM);
    GLint f = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &f);
    expect_gl(GL_INVALID_ENUM);
    EXPECT_STRNE((const char *)glGetString(GL_VERSION), "OpenGL ES-CM 1.1 softgl 0.1");
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, gl);
}

} // namespace
