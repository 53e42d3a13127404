// Midpoint circle (notes, "Drawing a circle") with pixel aspect a = p/q:
// every pixel within 1/2 of the true curve (an ellipse in pixel
// coordinates when p != q), 8-connected, symmetric.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

using Pixels = std::vector<std::pair<int, int>>;

static Pixels arc(int R, int p, int q)
{
    int n = softgl_circle_midpoint_arc(R, p, q, nullptr, 0);
    std::vector<int> xy(2 * (size_t)n + 2);
    int m = softgl_circle_midpoint_arc(R, p, q, xy.data(), n);
    EXPECT_EQ(m, n);
    Pixels out;
    for (int i = 0; i < n; i++) out.push_back({xy[2 * i], xy[2 * i + 1]});
    return out;
}

// By hand with the corrected recurrence, R = 5, a = 1: fa0 = 4 - 20 + 1 =
// -15 -> T (1,5), fa = -15 + 12 = -3 -> T (2,5), fa = -3 + 20 = 17 -> S
// (3,4), fa = 17 + 28 - 32 = 13 -> S (4,3) leaves the octant x <= y. The
// mirror image completes the quadrant.
TEST(Circle, HandComputedRadius5)
{
    EXPECT_EQ(arc(5, 1, 1), (Pixels{{0, 5}, {1, 5}, {2, 5}, {3, 4}, {4, 3}, {5, 2}, {5, 1}, {5, 0}}));
    EXPECT_EQ(arc(0, 1, 1), (Pixels{{0, 0}}));
}

struct Aspect {
    int p, q;
};

class CircleAspect : public ::testing::TestWithParam<Aspect> {};

TEST_P(CircleAspect, WithinHalfPixelConnectedFromTopToAxis)
{
    const int p = GetParam().p, q = GetParam().q;
    const double a = (double)p / q;
    for (int R = 1; R <= 250; R++) {
        Pixels px = arc(R, p, q);
        ASSERT_FALSE(px.empty());
        EXPECT_EQ(px.front(), std::make_pair(0, R));
        EXPECT_EQ(px.back().second, 0);
        // the x-axis crossing is at x = qR/p: the last pixel is the nearest one
        EXPECT_LE(std::fabs(px.back().first - R / a), 0.5 + 1e-9) << "R " << R;
        std::set<std::pair<int, int>> seen;
        for (size_t i = 0; i < px.size(); i++) {
            auto [x, y] = px[i];
            EXPECT_TRUE(seen.insert(px[i]).second) << "repeated pixel";
            // distance to the curve along a pixel row or column: the curve's
            // y at this x (p^2 x^2 + q^2 y^2 = q^2 R^2) or its x at this y
            double yc = R * R - (a * x) * (a * x), xc = R * R - (double)y * y;
            double dy = yc >= 0 ? std::fabs(y - std::sqrt(yc)) : 1e9;
            double dx = xc >= 0 ? std::fabs(x - std::sqrt(xc) / a) : 1e9;
            EXPECT_LE(std::min(dx, dy), 0.5 + 1e-9) << "R " << R << " pixel " << x << "," << y;
            if (i > 0) { // 8-connected, monotone: x never decreases, y never increases
                int sx = x - px[i - 1].first, sy = px[i - 1].second - y;
                EXPECT_TRUE(sx >= 0 && sx <= 1 && sy >= 0 && sy <= 1 && sx + sy >= 1)
                    << "R " << R << " step to " << x << "," << y;
            }
        }
    }
}

TEST_P(CircleAspect, DrawnImageIsSymmetric)
{
    const int p = GetParam().p, q = GetParam().q;
    const int N = 121, C = 60;
    for (int R : {1, 7, 20, 40}) {
        softgl_image img;
        ASSERT_EQ(softgl_image_init(&img, N, N), 0);
        softgl_circle_midpoint(&img, C, C, R, p, q, {255, 255, 255, 255});
        int lit = 0;
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++) {
                bool on = softgl_image_get(&img, x, y).r != 0;
                lit += on;
                EXPECT_EQ(on, softgl_image_get(&img, 2 * C - x, y).r != 0);
                EXPECT_EQ(on, softgl_image_get(&img, x, 2 * C - y).r != 0);
                if (p == q) { EXPECT_EQ(on, softgl_image_get(&img, y, x).r != 0); } // eight-way
            }
        // the image is exactly the quadrant arc reflected four ways
        std::set<std::pair<int, int>> want;
        for (auto [x, y] : arc(R, p, q))
            for (int sx : {-1, 1})
                for (int sy : {-1, 1})
                    if (std::abs(sx * x) <= C && std::abs(sy * y) <= C) want.insert({C + sx * x, C + sy * y});
        EXPECT_EQ(lit, (int)want.size()) << "R " << R;
        softgl_image_free(&img);
    }
}

INSTANTIATE_TEST_SUITE_P(Aspects, CircleAspect,
                         ::testing::Values(Aspect{1, 1}, Aspect{3, 2}, Aspect{2, 3}, Aspect{1, 2}, Aspect{4, 3},
                                           Aspect{5, 1}, Aspect{7, 9}),
                         [](const ::testing::TestParamInfo<Aspect> &i) {
                             return "p" + std::to_string(i.param.p) + "q" + std::to_string(i.param.q);
                         });

TEST(Circle, RejectsBadArguments)
{
    EXPECT_EQ(softgl_circle_midpoint_arc(-1, 1, 1, nullptr, 0), -1);
    EXPECT_EQ(softgl_circle_midpoint_arc(5, 0, 1, nullptr, 0), -1);
    EXPECT_EQ(softgl_circle_midpoint_arc(5, 1, -2, nullptr, 0), -1);
}
