// GL lines against the course's Bresenham algorithm (Part II, "Drawing a
// line") in all eight octants: for end points on pixel centres, GL's
// diamond-exit rule produces exactly Bresenham's pixels from P0 up to but
// not including Pp (the last pixel is omitted so strips share none).
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <utility>

#include "offscreen.h"

namespace {

using Pixel = std::pair<int, int>;

// The course's algorithm for 0 < m <= 1, carried to every octant by
// swapping and mirroring the axes (d >= 0 steps the minor coordinate).
std::set<Pixel> bresenham(int x0, int y0, int x1, int y1)
{
    std::set<Pixel> out;
    int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
    int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
    bool steep = dy > dx;
    int du = steep ? dy : dx, dv = steep ? dx : dy;
    int d = 2 * dv - du, u = 0, v = 0;
    for (int i = 0; i < du; i++) {  // P0 .. P(p-1): the last pixel is GL's omitted one
        out.insert(steep ? Pixel{x0 + v * sx, y0 + u * sy} : Pixel{x0 + u * sx, y0 + v * sy});
        if (d >= 0) {
            v++;
            d += 2 * dv - 2 * du;
        } else {
            d += 2 * dv;
        }
        u++;
    }
    return out;
}

std::set<Pixel> gl_line(int x0, int y0, int x1, int y1)
{
    Offscreen o(64, 64);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(x0 + 0.5f, y0 + 0.5f);
    glVertex2f(x1 + 0.5f, y1 + 0.5f);
    glEnd();
    glFinish();
    std::set<Pixel> out;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            if (o.at(x, y)[0]) out.insert({x, y});
    return out;
}

TEST(Lines, BresenhamInAllEightOctants)
{
    // Major lengths are odd so no crossing falls exactly between two pixels
    // (where the spec leaves the choice open).
    const int c = 32;
    const int ends[][2] = {{21, 8}, {8, 21}, {-8, 21}, {-21, 8}, {-21, -8}, {-8, -21}, {8, -21}, {21, -8},
                           {25, 3}, {3, 25}, {-25, 17}, {-17, -25}, {19, 19}, {-19, 0}, {0, 23}};
    for (auto &e : ends) {
        SCOPED_TRACE(::testing::Message() << "to (" << e[0] << "," << e[1] << ")");
        EXPECT_EQ(gl_line(c, c, c + e[0], c + e[1]), bresenham(c, c, c + e[0], c + e[1]));
    }
}

TEST(Lines, StripSegmentsShareNoPixel)
{
    Offscreen o(64, 64);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(1, 1, 1, 1);
    glBegin(GL_LINE_STRIP);
    const float pts[][2] = {{5.5f, 5.5f}, {40.5f, 20.5f}, {12.5f, 50.5f}, {60.5f, 60.5f}, {30.5f, 2.5f}};
    for (auto &p : pts) glVertex2f(p[0], p[1]);
    glEnd();
    glFinish();
    int twice = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) twice += o.at(x, y)[0] > 1;
    // The only pixels hit twice are real crossings of non-adjacent segments.
    EXPECT_LE(twice, 2);
}

TEST(Lines, StippleAndWidth)
{
    Offscreen o(64, 64);
    glColor3f(1, 1, 1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x00ff);  // 16 on, 16 off with factor 2
    glBegin(GL_LINES);
    glVertex2f(0.5f, 10.5f);
    glVertex2f(63.5f, 10.5f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glLineWidth(3);
    glBegin(GL_LINES);
    glVertex2f(0.5f, 40.5f);
    glVertex2f(63.5f, 40.5f);
    glEnd();
    glFinish();
    for (int x = 0; x < 63; x++) EXPECT_EQ(o.at(x, 10)[0] != 0, (x / 16) % 2 == 0) << x;
    for (int x = 0; x < 63; x++)
        for (int y = 38; y <= 42; y++) EXPECT_EQ(o.at(x, y)[0] != 0, y >= 39 && y <= 41) << x << "," << y;
}

}  // namespace
