#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

constexpr int N = 32;

struct Pixels : ::testing::Test {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buf = std::vector<unsigned char>(N * N * 4);
    void SetUp() override
    {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        ASSERT_TRUE(ctx);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, N, N));
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, N, 0, N, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    }
    void TearDown() override { OSMesaDestroyContext(ctx); }
    const unsigned char *px(int x, int y) const { return &buf[(size_t(y) * N + size_t(x)) * 4]; }
    static std::vector<GLfloat> get(GLenum pname, int n)
    {
        std::vector<GLfloat> v(16);
        glGetFloatv(pname, v.data());
        v.resize(size_t(n));
        return v;
    }
    static bool valid()
    {
        GLboolean b = GL_FALSE;
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
        return b == GL_TRUE;
    }
};

// ---- raster position (2.13) ----

TEST_F(Pixels, RasterPosIsTransformedLikeAVertex)
{
    EXPECT_TRUE(valid()); // initial state
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 4), (std::vector<GLfloat>{0, 0, 0, 1}));
    glTranslatef(3, 4, 0);
    glRasterPos3f(10, 20, 0.5f);
    EXPECT_TRUE(valid());
    // ortho z: -0.5 * -1 ... window z = (0.5 * -1 + 1) / 2 = 0.25
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 4), (std::vector<GLfloat>{13, 24, 0.25f, 1}));
    glRasterPos2i(40, 5); // outside the view volume
    EXPECT_FALSE(valid());
    glRasterPos2i(1, 1);
    EXPECT_TRUE(valid());
    // a user clip plane culls it too
    GLdouble plane[4] = {-1, 0, 0, 5}; // keeps x <= 5 (eye, after the translate)
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    // (the plane is transformed by the inverse of the modelview at
    // glClipPlane time: in eye coordinates it keeps x <= 8)
    glRasterPos2i(6, 1); // eye x = 9
    EXPECT_FALSE(valid());
    glRasterPos2i(4, 1); // eye x = 7
    EXPECT_TRUE(valid());
}

TEST_F(Pixels, RasterColourIsLitAndTextureCoordsTransformed)
{
    glColor3f(0.2f, 0.4f, 0.6f);
    glRasterPos2i(1, 1);
    auto c = get(GL_CURRENT_RASTER_COLOR, 4);
    EXPECT_FLOAT_EQ(c[1], 0.4f);
    glColor3f(1, 1, 1); // latched: a later colour does not change it
    EXPECT_FLOAT_EQ(get(GL_CURRENT_RASTER_COLOR, 4)[1], 0.4f);

    GLfloat diffuse[4] = {1, 0, 0, 1}, ambient[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    GLfloat model_ambient[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0); // white, from +z; normal (0,0,1): N.L = 1
    glNormal3f(0, 0, 1);
    glRasterPos2i(2, 2);
    c = get(GL_CURRENT_RASTER_COLOR, 4);
    EXPECT_FLOAT_EQ(c[0], 1.0f);
    EXPECT_FLOAT_EQ(c[1], 0.0f);
    glDisable(GL_LIGHTING);

    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0, 0);
    glMatrixMode(GL_MODELVIEW);
    glTexCoord2f(0.25f, 0.75f);
    glRasterPos2i(2, 2);
    auto t = get(GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    EXPECT_EQ(t, (std::vector<GLfloat>{0.75f, 0.75f, 0, 1}));
}

TEST_F(Pixels, RasterDistance)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0, 0, -5);
    EXPECT_TRUE(valid());
    EXPECT_FLOAT_EQ(get(GL_CURRENT_RASTER_DISTANCE, 1)[0], 5.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogCoordf(2.5f);
    glRasterPos3f(0, 0, -5);
    EXPECT_FLOAT_EQ(get(GL_CURRENT_RASTER_DISTANCE, 1)[0], 2.5f);
}

TEST_F(Pixels, WindowPos)
{
    glDepthRange(0.2, 0.6);
    glColor3f(0.5f, 0.25f, 1);
    glEnable(GL_LIGHTING); // not applied by glWindowPos
    glRasterPos2i(100, 100);
    EXPECT_FALSE(valid());
    glWindowPos3f(7.5f, 40.0f, 0.5f); // outside the window is fine
    EXPECT_TRUE(valid());
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 4), (std::vector<GLfloat>{7.5f, 40, 0.4f, 1}));
    EXPECT_EQ(get(GL_CURRENT_RASTER_COLOR, 4), (std::vector<GLfloat>{0.5f, 0.25f, 1, 1}));
    glWindowPos2iARB(3, 4);
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 2), (std::vector<GLfloat>{3, 4}));
}

// ---- glBitmap (3.7) ----

TEST_F(Pixels, BitmapDrawsAndAdvances)
{
    const GLubyte bits[2] = {0xa0, 0x40}; // row 0: x=0,2; row 1: x=1
    glColor3f(1, 0, 0);
    glRasterPos2f(5.7f, 6.2f);
    glBitmap(3, 2, 0.5f, 0, 2.5f, 1, bits); // lower left = floor(5.2), floor(6.2)
    EXPECT_EQ(px(5, 6)[0], 255);
    EXPECT_EQ(px(6, 6)[0], 0);
    EXPECT_EQ(px(7, 6)[0], 255);
    EXPECT_EQ(px(6, 7)[0], 255);
    EXPECT_EQ(px(5, 7)[0], 0);
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 2), (std::vector<GLfloat>{8.2f, 7.2f}));
    glBitmap(-1, 1, 0, 0, 0, 0, bits);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    // NULL bitmap: only the move
    glBitmap(0, 0, 0, 0, 1, 0, nullptr);
    EXPECT_FLOAT_EQ(get(GL_CURRENT_RASTER_POSITION, 1)[0], 9.2f);
}

// A whole-pixel raster position that the transform's float rounding puts
// just below the pixel (glOrtho(0, 400): x = 242 -> 241.999985) draws at
// that pixel, as Mesa does (piglit gl-1.0-scissor-bitmap).
TEST_F(Pixels, BitmapAtAWholePixelLandsOnItDespiteRounding)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 400, 0, 400, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glViewport(-221, 0, 400, 400); // pixel 242 of the 400-wide mapping is x = 21 here
    glRasterPos2f(242, 0);
    ASSERT_LT(get(GL_CURRENT_RASTER_POSITION, 1)[0], 21.0f) << "the rounding this test is about";
    const GLubyte bits[1] = {0x80};
    glColor3f(0, 1, 0);
    glBitmap(1, 1, 0, 0, 0, 0, bits);
    EXPECT_EQ(px(21, 0)[1], 255);
    EXPECT_EQ(px(20, 0)[1], 0);
}

TEST_F(Pixels, BitmapWithInvalidRasterPositionIsIgnored)
{
    const GLubyte bits[1] = {0xff};
    glRasterPos2i(100, 100);
    ASSERT_FALSE(valid());
    glBitmap(8, 1, 0, 0, -95, -95, bits);
    EXPECT_FALSE(valid()); // not moved back into the window
    for (int i = 0; i < N * N * 4; i++) ASSERT_EQ(buf[size_t(i)], 0);
}

TEST_F(Pixels, BitmapUnpackModes)
{
    // 16 bits per row stored with row length 24, skip 4 pixels and 1 row,
    // least significant bit first.
    GLubyte bits[3 * 3] = {0};
    bits[3 + 0] = 0x10; // row 1 (after the skipped row), bit 4 LSB-first = pixel 0 after the skip
    bits[6 + 1] = 0x01; // row 2, byte 1 bit 0 = pixel 8 - 4 = 4
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glColor3f(0, 1, 0);
    glRasterPos2i(10, 10);
    glBitmap(8, 2, 0, 0, 0, 0, bits);
    EXPECT_EQ(px(10, 10)[1], 255);
    EXPECT_EQ(px(14, 11)[1], 255);
    int lit = 0;
    for (int i = 0; i < N * N; i++) lit += buf[size_t(i) * 4 + 1] != 0;
    EXPECT_EQ(lit, 2);
}

// ---- glDrawPixels (3.6.4) ----

TEST_F(Pixels, DrawPixelsErrors)
{
    GLubyte d[16] = {0};
    glDrawPixels(1, 1, GL_RGBA + 100, GL_UNSIGNED_BYTE, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawPixels(1, 1, GL_RGBA, GL_RGBA, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glDrawPixels(1, 1, GL_RGB, GL_BITMAP, d);  // spec 3.6.4 and Mesa: INVALID_ENUM
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, d);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    OSMesaContext plain = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    std::vector<unsigned char> b2(N * N * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(plain, b2.data(), GL_UNSIGNED_BYTE, N, N));
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, N, N));
    OSMesaDestroyContext(plain);
}

TEST_F(Pixels, DrawPixelsRoundTripsThroughReadPixels)
{
    // 3x2 RGBA with row length 4 and skip 1 pixel, alignment 1.
    GLubyte img[2][4][4];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 4; k++) img[j][i][k] = GLubyte(j * 100 + i * 30 + k * 7);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glRasterPos2i(2, 3);
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 4; k++) EXPECT_EQ(px(2 + i, 3 + j)[k], img[j][i + 1][k]) << i << "," << j;
    EXPECT_EQ(px(5, 3)[3], 0); // nothing beyond the width
}

TEST_F(Pixels, DrawPixelsFormatsAndTypes)
{
    const GLushort rgb565 = (31 << 11) | (0 << 5) | 16; // R=1, G=0, B=16/31
    glRasterPos2i(0, 0);
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &rgb565);
    EXPECT_EQ(px(0, 0)[0], 255);
    EXPECT_EQ(px(0, 0)[2], 132); // 16/31 * 255 = 131.6
    const GLubyte bgr[3] = {10, 20, 30};
    glRasterPos2i(1, 0);
    glDrawPixels(1, 1, GL_BGR, GL_UNSIGNED_BYTE, bgr);
    EXPECT_EQ(px(1, 0)[0], 30);
    EXPECT_EQ(px(1, 0)[2], 10);
    const GLubyte la[2] = {200, 100};
    glRasterPos2i(2, 0);
    glDrawPixels(1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    EXPECT_EQ(px(2, 0)[0], 200);
    EXPECT_EQ(px(2, 0)[1], 200);
    EXPECT_EQ(px(2, 0)[3], 100);
    const GLushort swapped = 0x00ff; // 0xff00 after GL_UNPACK_SWAP_BYTES
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glRasterPos2i(3, 0);
    glDrawPixels(1, 1, GL_GREEN, GL_UNSIGNED_SHORT, &swapped);
    EXPECT_EQ(px(3, 0)[1], 254); // 0xff00 / 65535 * 255 = 254.0
    EXPECT_EQ(px(3, 0)[3], 255); // missing alpha is 1
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    const GLfloat f[4] = {0.5f, 2.0f, -1.0f, 1};
    glRasterPos2i(4, 0);
    glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, f);
    EXPECT_EQ(px(4, 0)[0], 128);
    EXPECT_EQ(px(4, 0)[1], 255); // clamped
    EXPECT_EQ(px(4, 0)[2], 0);
}

TEST_F(Pixels, ZoomAndTransfer)
{
    const GLubyte img[2][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}};
    glPixelZoom(2, 3);
    EXPECT_EQ(get(GL_ZOOM_X, 1)[0], 2.0f);
    glRasterPos2i(4, 4);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    for (int y = 4; y < 7; y++) {
        EXPECT_EQ(px(4, y)[0], 255);
        EXPECT_EQ(px(5, y)[0], 255);
        EXPECT_EQ(px(6, y)[1], 255);
        EXPECT_EQ(px(7, y)[1], 255);
    }
    EXPECT_EQ(px(4, 7)[0], 0);
    EXPECT_EQ(px(8, 4)[1], 0);
    glPixelZoom(-1, 1); // mirrored: the first group lands left of the raster position
    glRasterPos2i(20, 20);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    EXPECT_EQ(px(19, 20)[0], 255);
    EXPECT_EQ(px(18, 20)[1], 255);
    EXPECT_EQ(px(20, 20)[0], 0);
    glPixelZoom(1, 1);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    EXPECT_EQ(get(GL_RED_SCALE, 1)[0], 0.5f);
    glRasterPos2i(0, 30);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img[0]);
    EXPECT_EQ(px(0, 30)[0], 128);
    EXPECT_EQ(px(0, 30)[1], 64);
    glPixelTransferf(GL_FOG_DENSITY, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(Pixels, ColorMaps)
{
    GLfloat r_to_r[2] = {1.0f, 0.0f}; // inverts red
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, r_to_r);
    GLint size = 0;
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
    EXPECT_EQ(size, 2);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    const GLubyte c[4] = {255, 0, 0, 255};
    glRasterPos2i(1, 1);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    EXPECT_EQ(px(1, 1)[0], 0);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, r_to_r); // index maps: a power of two
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    GLfloat back[2] = {-1, -1};
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
    EXPECT_EQ(back[0], 1.0f);
    EXPECT_EQ(back[1], 0.0f);
    GLushort us[2] = {0, 0};
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
    EXPECT_EQ(us[0], 65535);
    GLuint s_to_s[2] = {3, 9};
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, s_to_s);
    GLuint ui[2] = {0, 0};
    glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, ui);
    EXPECT_EQ(ui[1], 9u);
}

TEST_F(Pixels, DepthAndStencilRectangles)
{
    const GLfloat z[2] = {0.25f, 0.75f};
    glRasterPos2i(3, 3);
    // depth values are written only with the depth test enabled (4.1.6)
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    glDisable(GL_DEPTH_TEST);
    GLfloat back[2];
    glReadPixels(3, 3, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    EXPECT_NEAR(back[0], 0.25f, 1e-6);
    EXPECT_NEAR(back[1], 0.75f, 1e-6);
    EXPECT_EQ(px(3, 3)[0], 255); // colour from the raster position (white)

    const GLubyte s[3] = {1, 2, 0xff};
    glStencilMask(0x0f);
    glRasterPos2i(10, 10);
    glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    GLubyte sb[3];
    glReadPixels(10, 10, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sb);
    EXPECT_EQ(sb[0], 1);
    EXPECT_EQ(sb[1], 2);
    EXPECT_EQ(sb[2], 0x0f); // through the writemask
    EXPECT_EQ(px(10, 10)[0], 0); // stencil draws write no colour
    glRasterPos2i(10, 11);
    glCopyPixels(10, 10, 3, 1, GL_STENCIL);
    glReadPixels(10, 11, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sb);
    EXPECT_EQ(sb[1], 2);
}

TEST_F(Pixels, CopyPixelsOverlapping)
{
    // a 4-pixel ramp copied one pixel to the right onto itself
    GLubyte ramp[4][4];
    for (int i = 0; i < 4; i++) ramp[i][0] = ramp[i][1] = ramp[i][2] = ramp[i][3] = GLubyte(50 * (i + 1));
    glRasterPos2i(8, 8);
    glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    glRasterPos2i(9, 8);
    glCopyPixels(8, 8, 4, 1, GL_COLOR);
    EXPECT_EQ(px(8, 8)[0], 50);
    for (int i = 0; i < 4; i++) EXPECT_EQ(px(9 + i, 8)[0], 50 * (i + 1)) << i;
    // zoomed copy
    glPixelZoom(2, 2);
    glRasterPos2i(0, 20);
    glCopyPixels(8, 8, 2, 1, GL_COLOR);
    EXPECT_EQ(px(0, 20)[0], 50);
    EXPECT_EQ(px(1, 21)[0], 50);
    EXPECT_EQ(px(2, 20)[0], 50); // source pixel 9 is now 50 too (the copy above)
}

TEST_F(Pixels, FragmentsGoThroughTheFragmentStage)
{
    const GLubyte c[4] = {255, 255, 255, 255};
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 5, 32);
    glPixelZoom(4, 1);
    glRasterPos2i(2, 2);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    EXPECT_EQ(px(4, 2)[0], 255);
    EXPECT_EQ(px(5, 2)[0], 0); // scissored
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glRasterPos3f(12, 12, 0.9f); // window z 0.05: passes against the cleared 1.0
    glPixelZoom(1, 1);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    EXPECT_EQ(px(12, 12)[0], 255);
    glRasterPos3f(13, 12, 0.9f);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    EXPECT_EQ(px(13, 12)[0], 0); // colour mask
    EXPECT_EQ(px(13, 12)[1], 255);
}

TEST_F(Pixels, AttribStacksSaveRasterPixelAndListState)
{
    glRasterPos2i(3, 4);
    glPixelZoom(2, 2);
    glListBase(7);
    glPushAttrib(GL_CURRENT_BIT | GL_PIXEL_MODE_BIT | GL_LIST_BIT);
    glRasterPos2i(9, 9);
    glPixelZoom(1, 1);
    glPixelTransferf(GL_RED_BIAS, 0.5f);
    glListBase(0);
    glPopAttrib();
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 2), (std::vector<GLfloat>{3, 4}));
    EXPECT_EQ(get(GL_ZOOM_X, 1)[0], 2.0f);
    EXPECT_EQ(get(GL_RED_BIAS, 1)[0], 0.0f);
    GLint base = 0;
    glGetIntegerv(GL_LIST_BASE, &base);
    EXPECT_EQ(base, 7);
    glPushAttrib(GL_PIXEL_MODE_BIT); // only that group comes back
    glRasterPos2i(5, 5);
    glPopAttrib();
    EXPECT_EQ(get(GL_CURRENT_RASTER_POSITION, 1)[0], 5.0f);
}

} // namespace
