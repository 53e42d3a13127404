// Every OSMesa colour format holds the same picture (issue 2: "every OSMesa
// format"). Mesa 22.3 cannot be the reference for the 3-byte formats (its
// llvmpipe writes OSMESA_RGB at wrong offsets and refuses OSMESA_BGR), so
// softgl's RGB and BGR buffers are checked against its own RGBA buffer.
#include <gtest/gtest.h>

#include <vector>

#include "offscreen.h"

namespace {

void scene()
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 48, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    Rng r(5);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 60; i++) {
        glColor3f(r.next(), r.next(), r.next());
        glVertex2f(r.next() * 64, r.next() * 48);
    }
    glEnd();
    glFinish();
}

std::vector<uint8_t> render(GLenum format, int bpp)
{
    std::vector<uint8_t> px(64 * 48 * bpp);
    OSMesaContext c = OSMesaCreateContextExt(format, 24, 8, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(c, px.data(), GL_UNSIGNED_BYTE, 64, 48));
    scene();
    OSMesaDestroyContext(c);
    return px;
}

TEST(Formats, ThreeByteFormatsMatchRgba)
{
    auto rgba = render(OSMESA_RGBA, 4), rgb = render(OSMESA_RGB, 3), bgr = render(OSMESA_BGR, 3);
    auto bgra = render(OSMESA_BGRA, 4), argb = render(OSMESA_ARGB, 4);
    int wrong = 0;
    for (int i = 0; i < 64 * 48; i++)
        for (int k = 0; k < 3; k++) {
            uint8_t v = rgba[i * 4 + k];
            wrong += rgb[i * 3 + k] != v;
            wrong += bgr[i * 3 + 2 - k] != v;
            wrong += bgra[i * 4 + 2 - k] != v;
            wrong += argb[i * 4 + 1 + k] != v;
        }
    EXPECT_EQ(wrong, 0);
    // and the picture is not trivial
    int distinct = 0;
    for (int i = 1; i < 64 * 48; i++) distinct += rgba[i * 4] != rgba[(i - 1) * 4];
    EXPECT_GT(distinct, 100);
}

}  // namespace
