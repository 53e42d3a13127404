// Lines (notes, "Drawing a line"): Bresenham in all eight octants against
// hand-computed pixel lists and the "closest pixel" definition; DDA equal
// to Bresenham except at exact ties.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <cstdlib>
#include <utility>
#include <vector>

using Pixels = std::vector<std::pair<int, int>>;

static Pixels bres(int x0, int y0, int x1, int y1)
{
    int xy[2 * 512];
    int n = softgl_line_bresenham_pixels(x0, y0, x1, y1, xy, 512);
    Pixels p;
    for (int i = 0; i < n && i < 512; i++) p.push_back({xy[2 * i], xy[2 * i + 1]});
    return p;
}

static Pixels dda(int x0, int y0, int x1, int y1)
{
    int xy[2 * 512];
    int n = softgl_line_dda_pixels(x0, y0, x1, y1, xy, 512);
    Pixels p;
    for (int i = 0; i < n && i < 512; i++) p.push_back({xy[2 * i], xy[2 * i + 1]});
    return p;
}

// Worked by hand with the notes' recurrence for (0,0)-(5,2): dx = 5, dy = 2,
// d0 = 2dy - dx = -1 -> S (1,0), d = -1 + 4 = 3 -> T (2,1),
// d = 3 + 4 - 10 = -3 -> S (3,1), d = 1 -> T (4,2), d = -5 -> S (5,2).
// The other octants are its mirror images.
TEST(Bresenham, HandComputedEightOctants)
{
    const Pixels first = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
    for (int oct = 0; oct < 8; oct++) {
        bool swap = oct & 1, nx = oct & 2, ny = oct & 4;
        Pixels want;
        for (auto [x, y] : first) {
            int u = swap ? y : x, v = swap ? x : y;
            want.push_back({nx ? -u : u, ny ? -v : v});
        }
        auto end = want.back();
        EXPECT_EQ(bres(0, 0, end.first, end.second), want) << "octant " << oct;
    }
}

// A tie (the line passes exactly halfway between two pixels): (0,0)-(4,1)
// has y = 1/2 at x = 2. d0 = -2 -> (1,0); d = 0 -> T (the notes' d >= 0),
// (2,1); d = -6 -> (3,1); d = -4 -> (4,1). Drawn backwards, the tie goes
// towards the new end point: (4,1) (3,1) (2,0) (1,0) (0,0). DDA rounds the
// tie up (floor(v + 1/2)) both ways.
TEST(Bresenham, TiesGoTowardsTheEndPoint)
{
    EXPECT_EQ(bres(0, 0, 4, 1), (Pixels{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}}));
    EXPECT_EQ(bres(4, 1, 0, 0), (Pixels{{4, 1}, {3, 1}, {2, 0}, {1, 0}, {0, 0}}));
    EXPECT_EQ(dda(0, 0, 4, 1), (Pixels{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}}));
    EXPECT_EQ(dda(4, 1, 0, 0), (Pixels{{4, 1}, {3, 1}, {2, 1}, {1, 0}, {0, 0}}));
}

TEST(Bresenham, DegenerateAndAxisLines)
{
    EXPECT_EQ(bres(3, 4, 3, 4), (Pixels{{3, 4}}));
    EXPECT_EQ(bres(0, 0, 3, 0), (Pixels{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
    EXPECT_EQ(bres(0, 0, 0, -3), (Pixels{{0, 0}, {0, -1}, {0, -2}, {0, -3}}));
    EXPECT_EQ(bres(0, 0, -3, 3), (Pixels{{0, 0}, {-1, 1}, {-2, 2}, {-3, 3}}));
}

// Twice the signed distance, along the minor axis and in units of 1/|major|,
// between pixel k of the line and the true line: |e| <= major means "within
// 1/2", |e| == major is an exact tie. Exact integers.
struct Check {
    bool ok = true;
    int ties = 0;
};

static long minor_error(int x0, int y0, int x1, int y1, int k, std::pair<int, int> px, int *major_step_ok)
{
    int dx = x1 - x0, dy = y1 - y0, ax = std::abs(dx), ay = std::abs(dy);
    if (ax >= ay) {
        *major_step_ok = px.first == x0 + (dx >= 0 ? k : -k);
        return 2L * (px.second - y0) * ax - 2L * dy * k; // compare with ax
    }
    *major_step_ok = px.second == y0 + (dy >= 0 ? k : -k);
    return 2L * (px.first - x0) * ay - 2L * dx * k;
}

TEST(Bresenham, ClosestPixelInEveryColumnAllDirections)
{
    int lines = 0, ties = 0;
    for (int x0 : {0, 3, -7})
        for (int y0 : {0, -2, 5})
            for (int x1 = -13; x1 <= 13; x1++)
                for (int y1 = -13; y1 <= 13; y1++) {
                    Pixels p = bres(x0, y0, x1, y1);
                    int dx = x1 - x0, dy = y1 - y0, major = std::max(std::abs(dx), std::abs(dy));
                    ASSERT_EQ((int)p.size(), major + 1);
                    ASSERT_EQ(p.front(), std::make_pair(x0, y0));
                    ASSERT_EQ(p.back(), std::make_pair(x1, y1));
                    for (int k = 0; k <= major; k++) {
                        int step_ok;
                        long e = minor_error(x0, y0, x1, y1, k, p[k], &step_ok);
                        ASSERT_TRUE(step_ok);
                        ASSERT_LE(std::labs(e), major) << "line " << x0 << "," << y0 << " - " << x1 << "," << y1;
                        if (major && std::labs(e) == major) {
                            ties++;
                            // the tie is broken towards P1 on the minor axis
                            int minor_dir = std::abs(dx) >= std::abs(dy) ? dy : dx;
                            EXPECT_EQ(e > 0, minor_dir > 0);
                        }
                    }
                    lines++;
                }
    EXPECT_GT(ties, 100); // the sweep really exercised ties
    EXPECT_EQ(lines, 9 * 27 * 27);
}

TEST(DDA, EqualsBresenhamExceptAtExactTies)
{
    int differ = 0, ties_same = 0;
    for (int x1 = -20; x1 <= 20; x1++)
        for (int y1 = -20; y1 <= 20; y1++) {
            Pixels a = bres(1, 2, x1, y1), b = dda(1, 2, x1, y1);
            ASSERT_EQ(a.size(), b.size());
            int dx = x1 - 1, dy = y1 - 2, major = std::max(std::abs(dx), std::abs(dy));
            for (size_t k = 0; k < a.size(); k++) {
                int ok;
                long eb = minor_error(1, 2, x1, y1, (int)k, b[k], &ok);
                ASSERT_TRUE(ok);
                ASSERT_LE(std::labs(eb), major); // DDA is a closest pixel too
                bool tie = major && std::labs(eb) == major;
                if (!tie) {
                    ASSERT_EQ(a[k], b[k]) << "non-tie pixel differs on 1,2 - " << x1 << "," << y1;
                    continue;
                }
                // DDA: Round = floor(v + 1/2) takes the larger minor coordinate
                EXPECT_GT(eb, 0);
                int minor_dir = std::abs(dx) >= std::abs(dy) ? dy : dx;
                if (minor_dir > 0) {
                    EXPECT_EQ(a[k], b[k]);
                    ties_same++;
                } else {
                    EXPECT_NE(a[k], b[k]);
                    differ++;
                }
            }
        }
    EXPECT_GT(differ, 50);
    EXPECT_GT(ties_same, 50);
}

TEST(Lines, ImageFormsDrawTheListedPixelsAndClip)
{
    softgl_image img;
    ASSERT_EQ(softgl_image_init(&img, 16, 16), 0);
    softgl_rgba8 red = {255, 0, 0, 255};
    EXPECT_EQ(softgl_line_bresenham(&img, -5, -3, 20, 9, red), 26);
    Pixels p = bres(-5, -3, 20, 9);
    int inside = 0, lit = 0;
    for (auto [x, y] : p)
        if (x >= 0 && y >= 0 && x < 16 && y < 16) {
            inside++;
            EXPECT_EQ(softgl_image_get(&img, x, y).r, 255);
        }
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) lit += softgl_image_get(&img, x, y).r == 255;
    EXPECT_EQ(lit, inside);
    softgl_image_free(&img);
}
