// Colour models (notes, "Color in Computer Graphics"): known values and
// round trips for RGB <-> CMY <-> HSV and chromaticity coordinates.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <random>

TEST(Colour, HsvOfPureColours)
{
    struct {
        softgl_rgb rgb;
        double h, s, v;
    } cases[] = {
        {{1, 0, 0}, 0, 1, 1},     {{1, 1, 0}, 60, 1, 1},  {{0, 1, 0}, 120, 1, 1},  {{0, 1, 1}, 180, 1, 1},
        {{0, 0, 1}, 240, 1, 1},   {{1, 0, 1}, 300, 1, 1}, {{1, 1, 1}, 0, 0, 1},    {{0, 0, 0}, 0, 0, 0},
        {{0.5, 0.5, 0.5}, 0, 0, 0.5}, {{0.5, 0, 0}, 0, 1, 0.5}, {{1, 0.5, 0.5}, 0, 0.5, 1}, {{1, 0.5, 0}, 30, 1, 1},
    };
    for (auto &c : cases) {
        softgl_hsv h = softgl_rgb_to_hsv(c.rgb);
        EXPECT_NEAR(h.h, c.h, 1e-12) << c.rgb.r << "," << c.rgb.g << "," << c.rgb.b;
        EXPECT_NEAR(h.s, c.s, 1e-12);
        EXPECT_NEAR(h.v, c.v, 1e-12);
        softgl_rgb back = softgl_hsv_to_rgb({c.h, c.s, c.v});
        EXPECT_NEAR(back.r, c.rgb.r, 1e-12);
        EXPECT_NEAR(back.g, c.rgb.g, 1e-12);
        EXPECT_NEAR(back.b, c.rgb.b, 1e-12);
    }
    // hue is periodic
    softgl_rgb a = softgl_hsv_to_rgb({360 + 240, 1, 1}), b = softgl_hsv_to_rgb({-120, 1, 1});
    EXPECT_NEAR(a.b, 1, 1e-12);
    EXPECT_NEAR(a.r, 0, 1e-12);
    EXPECT_NEAR(b.b, 1, 1e-12);
}

TEST(Colour, RoundTrips)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 10000; i++) {
        softgl_rgb c = {u(rng), u(rng), u(rng)};
        softgl_hsv h = softgl_rgb_to_hsv(c);
        EXPECT_GE(h.h, 0);
        EXPECT_LT(h.h, 360);
        softgl_rgb back = softgl_hsv_to_rgb(h);
        EXPECT_NEAR(back.r, c.r, 1e-12);
        EXPECT_NEAR(back.g, c.g, 1e-12);
        EXPECT_NEAR(back.b, c.b, 1e-12);
        softgl_cmy m = softgl_rgb_to_cmy(c);
        EXPECT_DOUBLE_EQ(m.c + c.r, 1.0); // complement in the unit cube
        EXPECT_DOUBLE_EQ(m.m + c.g, 1.0);
        EXPECT_DOUBLE_EQ(m.y + c.b, 1.0);
        softgl_rgb r2 = softgl_cmy_to_rgb(m);
        EXPECT_NEAR(r2.r, c.r, 1e-15);
        EXPECT_NEAR(r2.g, c.g, 1e-15);
        EXPECT_NEAR(r2.b, c.b, 1e-15);
        softgl_hsv hh = {u(rng) * 360, 0.01 + 0.99 * u(rng), 0.01 + 0.99 * u(rng)};
        softgl_hsv h2 = softgl_rgb_to_hsv(softgl_hsv_to_rgb(hh));
        EXPECT_NEAR(h2.h, hh.h, 1e-9);
        EXPECT_NEAR(h2.s, hh.s, 1e-12);
        EXPECT_NEAR(h2.v, hh.v, 1e-12);
    }
}

TEST(Colour, CmyOfPrimariesAreTheSecondaries)
{
    softgl_cmy red = softgl_rgb_to_cmy({1, 0, 0});
    EXPECT_EQ(red.c, 0);
    EXPECT_EQ(red.m, 1);
    EXPECT_EQ(red.y, 1); // red is printed with magenta and yellow
    softgl_cmy white = softgl_rgb_to_cmy({1, 1, 1});
    EXPECT_EQ(white.c + white.m + white.y, 0); // no ink
    softgl_rgb k = softgl_cmy_to_rgb({1, 1, 1});
    EXPECT_EQ(k.r + k.g + k.b, 0); // all inks: black
}

TEST(Colour, Chromaticity)
{
    double x, y, z;
    EXPECT_EQ(softgl_chromaticity({1, 1, 1}, &x, &y, &z), 0); // equal-energy white E
    EXPECT_DOUBLE_EQ(x, 1.0 / 3);
    EXPECT_DOUBLE_EQ(y, 1.0 / 3);
    EXPECT_NEAR(z, 1.0 / 3, 1e-15);
    // D65 white, X = 0.95047, Y = 1, Z = 1.08883: (0.3127, 0.3290)
    EXPECT_EQ(softgl_chromaticity({0.95047, 1.0, 1.08883}, &x, &y, &z), 0);
    EXPECT_NEAR(x, 0.3127, 1e-4);
    EXPECT_NEAR(y, 0.3290, 1e-4);
    EXPECT_NEAR(x + y + z, 1.0, 1e-15);
    EXPECT_EQ(softgl_chromaticity({0, 0, 0}, &x, &y, &z), -1);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.01, 2);
    for (int i = 0; i < 1000; i++) {
        softgl_xyz c = {u(rng), u(rng), u(rng)};
        softgl_xyY p = softgl_xyz_to_xyY(c);
        softgl_xyz b = softgl_xyY_to_xyz(p);
        EXPECT_NEAR(b.X, c.X, 1e-12);
        EXPECT_NEAR(b.Y, c.Y, 1e-15);
        EXPECT_NEAR(b.Z, c.Z, 1e-12);
        // scaling the amounts keeps the chromaticity (only Y changes)
        softgl_xyY q = softgl_xyz_to_xyY({3 * c.X, 3 * c.Y, 3 * c.Z});
        EXPECT_NEAR(q.x, p.x, 1e-15);
        EXPECT_NEAR(q.y, p.y, 1e-15);
    }
}

// The array form gives what the scalar functions give, triple by triple.
TEST(Colour, ArrayConversionEqualsTheScalarFunctions)
{
    const double in[] = {0.1, 0.5, 0.9, 1.0, 0.0, 0.25, 0.3, 0.3, 0.3};
    double out[9];
    ASSERT_EQ(softgl_colour_convert(SOFTGL_RGB_TO_HSV, in, out, 3), 0);
    for (int i = 0; i < 3; i++) {
        softgl_hsv h = softgl_rgb_to_hsv({in[3 * i], in[3 * i + 1], in[3 * i + 2]});
        EXPECT_EQ(out[3 * i], h.h);
        EXPECT_EQ(out[3 * i + 1], h.s);
        EXPECT_EQ(out[3 * i + 2], h.v);
    }
    ASSERT_EQ(softgl_colour_convert(SOFTGL_HSV_TO_RGB, out, out, 3), 0); // in place
    for (int i = 0; i < 9; i++) EXPECT_NEAR(out[i], in[i], 1e-12);
    ASSERT_EQ(softgl_colour_convert(SOFTGL_XYZ_TO_XYY, in, out, 1), 0);
    EXPECT_DOUBLE_EQ(out[0], 0.1 / 1.5);
    EXPECT_DOUBLE_EQ(out[1], 0.5 / 1.5);
    EXPECT_DOUBLE_EQ(out[2], 0.5);
    EXPECT_EQ(softgl_colour_convert(static_cast<softgl_colour_op>(99), in, out, 1), -1);
}
