// The course's fill convention (Part II, "Filling polygons"): pixels on a
// shared edge belong to exactly one polygon, so a mesh that tiles a
// rectangle covers each pixel centre exactly once.
#include <gtest/gtest.h>

#include "offscreen.h"

namespace {

// Additive blending of 1/255 per fragment counts how often each pixel is hit.
void count_hits_setup()
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(1, 1, 1, 1);
}

TEST(FillConvention, RandomMeshTilesRectangleExactlyOnce)
{
    const int W = 128, H = 96, N = 24;
    Offscreen o(W, H);
    count_hits_setup();
    // A grid whose interior points are jittered to non-integer positions,
    // each cell split along a random diagonal: shared edges everywhere.
    Rng r(7);
    float gx[N + 1][N + 1], gy[N + 1][N + 1];
    const float x0 = 10.25f, y0 = 7.75f, cw = (W - 20.0f) / N, ch = (H - 15.0f) / N;
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            bool inner = i > 0 && i < N && j > 0 && j < N;
            gx[j][i] = x0 + i * cw + (inner ? (r.next() - 0.5f) * cw * 0.6f : 0.0f);
            gy[j][i] = y0 + j * ch + (inner ? (r.next() - 0.5f) * ch * 0.6f : 0.0f);
        }
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            bool diag = r.next() < 0.5f;
            float ax = gx[j][i], ay = gy[j][i], bx = gx[j][i + 1], by = gy[j][i + 1];
            float cx = gx[j + 1][i + 1], cy = gy[j + 1][i + 1], dx = gx[j + 1][i], dy = gy[j + 1][i];
            // mixed orientations: half the triangles clockwise
            if (diag) {
                glVertex2f(ax, ay); glVertex2f(bx, by); glVertex2f(cx, cy);
                glVertex2f(ax, ay); glVertex2f(dx, dy); glVertex2f(cx, cy);
            } else {
                glVertex2f(ax, ay); glVertex2f(bx, by); glVertex2f(dx, dy);
                glVertex2f(bx, by); glVertex2f(cx, cy); glVertex2f(dx, dy);
            }
        }
    glEnd();
    glFinish();
    // Inside the rectangle's interior every centre is hit exactly once;
    // outside, never.
    const float x1 = x0 + N * cw, y1 = y0 + N * ch;
    int wrong = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float cxp = x + 0.5f, cyp = y + 0.5f;
            // the outer boundary follows the convention too: left/bottom in, right/top out
            int expect = (cxp >= x0 && cxp < x1 && cyp >= y0 && cyp < y1) ? 1 : 0;
            wrong += o.at(x, y)[0] != expect;
        }
    EXPECT_EQ(wrong, 0);
}

TEST(FillConvention, SquareOnPixelCentresKeepsLeftAndBottomEdges)
{
    // Corners exactly on pixel centres: x = 10.5 .. 20.5, y = 10.5 .. 20.5.
    Offscreen o(32, 32);
    count_hits_setup();
    glBegin(GL_QUADS);
    glVertex2f(10.5f, 10.5f); glVertex2f(20.5f, 10.5f); glVertex2f(20.5f, 20.5f); glVertex2f(10.5f, 20.5f);
    glEnd();
    glFinish();
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            int expect = (x >= 10 && x < 20 && y >= 10 && y < 20) ? 1 : 0;
            ASSERT_EQ(o.at(x, y)[0], expect) << x << "," << y;
        }
}

TEST(FillConvention, FanAroundSharedVertexHitsCentreOnce)
{
    // Eight triangles meeting at a pixel centre: that centre is filled once.
    Offscreen o(32, 32);
    count_hits_setup();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(16.5f, 16.5f);
    for (int i = 0; i <= 8; i++) {
        float a = 6.2831853f * i / 8;
        glVertex2f(16.5f + 10 * __builtin_cosf(a), 16.5f + 10 * __builtin_sinf(a));
    }
    glEnd();
    glFinish();
    EXPECT_EQ(o.at(16, 16)[0], 1);
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) ASSERT_LE(o.at(x, y)[0], 1) << x << "," << y;
}

}  // namespace
