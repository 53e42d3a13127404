// The accumulation buffer (spec 4.2.4) and the polygon stipple (3.5.6).
#include <gtest/gtest.h>

#include <vector>

#include "offscreen.h"

namespace {

TEST(Accum, LoadAccumMultAddReturn)
{
    std::vector<uint8_t> px(16 * 16 * 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(c, px.data(), GL_UNSIGNED_BYTE, 16, 16));
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.5f);
    glClearColor(0.6f, 0.0f, 0.2f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_ACCUM, 0.5f);  // the average of the two clears
    glAccum(GL_RETURN, 1.0f);
    glFinish();
    // (0.2+0.6)/2 = 0.4 -> 102, (0.4+0)/2 = 0.2 -> 51, 0.4 -> 102, 0.6 -> 153
    EXPECT_NEAR(px[0], 102, 1);
    EXPECT_NEAR(px[1], 51, 1);
    EXPECT_NEAR(px[2], 102, 1);
    EXPECT_NEAR(px[3], 153, 1);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_ADD, 0.1f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 16);  // only the left half is returned
    glAccum(GL_RETURN, 1.0f);
    glFinish();
    EXPECT_NEAR(px[0], 77, 1);            // 0.4*0.5+0.1 = 0.3
    EXPECT_NEAR(px[(8) * 4], 102, 1);     // right half untouched
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glAccum(GL_ACCUM + 100, 1.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    OSMesaDestroyContext(c);

    // Without an accumulation buffer: GL_INVALID_OPERATION, nothing drawn.
    Offscreen o(8, 8);
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
}

TEST(PolygonStipple, PatternRepeatsEvery32PixelsAndSparesLines)
{
    Offscreen o(64, 64);
    GLubyte pat[128];
    for (int i = 0; i < 128; i++) pat[i] = (i / 4) % 2 ? 0xaa : 0x0f;  // rows alternate
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    glRectf(0, 0, 64, 64);
    glFinish();
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            uint8_t byte = (y % 2) ? 0xaa : 0x0f;
            bool on = (byte >> (7 - x % 8)) & 1;
            ASSERT_EQ(o.at(x, y)[0] != 0, on) << x << "," << y;
        }
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);  // lines are not stippled by the polygon stipple
    glVertex2f(0, 10.5f);
    glVertex2f(64, 10.5f);
    glEnd();
    glFinish();
    EXPECT_EQ(o.count_nonzero(), 64);
    GLubyte back[128];
    glGetPolygonStipple(back);
    for (int i = 0; i < 128; i++) ASSERT_EQ(back[i], pat[i]) << i;
}

}  // namespace
