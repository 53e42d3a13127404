// gluProject / gluUnProject / gluUnProject4: pure math, no context needed
// (GLU 1.3 §4.2).
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

const GLdouble IDENT[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
const GLdouble MODEL[16] = { 0.9, 0.1, -0.2, 0, -0.1, 0.8, 0.3, 0, 0.25, -0.3, 1.1, 0, 1, -2, -8, 1 };
const GLdouble PROJ[16] = { 1.8, 0, 0, 0, 0, 2.4, 0, 0, 0.1, -0.05, -1.002, -1, 0, 0, -0.2002, 0 };

TEST(GluProject, IdentityMapsNdcToViewport)
{
    GLint vp[4] = { 10, 20, 200, 100 };
    double x, y, z;
    ASSERT_EQ(gluProject(0, 0, 0, IDENT, IDENT, vp, &x, &y, &z), GL_TRUE);
    EXPECT_DOUBLE_EQ(x, 110);
    EXPECT_DOUBLE_EQ(y, 70);
    EXPECT_DOUBLE_EQ(z, 0.5);
    ASSERT_EQ(gluProject(-1, 1, 1, IDENT, IDENT, vp, &x, &y, &z), GL_TRUE);
    EXPECT_DOUBLE_EQ(x, 10);
    EXPECT_DOUBLE_EQ(y, 120);
    EXPECT_DOUBLE_EQ(z, 1.0);
}

TEST(GluProject, RoundTrips)
{
    GLint vp[4] = { 5, 7, 320, 200 };
    for (int i = 0; i < 200; i++) {
        double p[3] = { std::sin(i * 1.3) * 3, std::cos(i * 0.7) * 2, std::sin(i * 0.31) * 4 };
        double wx, wy, wz, o[3], o4[4];
        ASSERT_EQ(gluProject(p[0], p[1], p[2], MODEL, PROJ, vp, &wx, &wy, &wz), GL_TRUE);
        ASSERT_EQ(gluUnProject(wx, wy, wz, MODEL, PROJ, vp, &o[0], &o[1], &o[2]), GL_TRUE);
        for (int k = 0; k < 3; k++)
            EXPECT_NEAR(o[k], p[k], 1e-8);
        // gluUnProject4 with clipW = 1 and the default depth range returns
        // the homogeneous object point divided by the point's clip w.
        double eye_z = MODEL[2] * p[0] + MODEL[6] * p[1] + MODEL[10] * p[2] + MODEL[14];
        double clip_w = -eye_z;   // PROJ's last row is (0 0 -1 0)
        ASSERT_EQ(gluUnProject4(wx, wy, wz, 1.0, MODEL, PROJ, vp, 0.0, 1.0,
                                &o4[0], &o4[1], &o4[2], &o4[3]), GL_TRUE);
        ASSERT_NEAR(o4[3], 1.0 / clip_w, 1e-10);
        for (int k = 0; k < 3; k++)
            EXPECT_NEAR(o4[k] / o4[3], p[k], 1e-8);
    }
}

TEST(GluProject, UnProject4HonoursDepthRange)
{
    GLint vp[4] = { 0, 0, 100, 100 };
    double o[4];
    // With identity matrices, winZ = near maps to z = -1 and far to +1.
    ASSERT_EQ(gluUnProject4(50, 50, 0.25, 1, IDENT, IDENT, vp, 0.25, 0.75, &o[0], &o[1], &o[2], &o[3]), GL_TRUE);
    EXPECT_DOUBLE_EQ(o[2], -1.0);
    ASSERT_EQ(gluUnProject4(50, 50, 0.75, 2, IDENT, IDENT, vp, 0.25, 0.75, &o[0], &o[1], &o[2], &o[3]), GL_TRUE);
    EXPECT_DOUBLE_EQ(o[2], 1.0);
    EXPECT_DOUBLE_EQ(o[3], 2.0);   // undivided
}

TEST(GluProject, FailureReturns)
{
    GLint vp[4] = { 0, 0, 100, 100 };
    const GLdouble singular[16] = { 1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    const GLdouble zero_w[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0 };
    const GLdouble zeros[16] = {};
    double x = 42, y = 42, z = 42, w = 42;
    EXPECT_EQ(gluProject(1, 2, 3, IDENT, zero_w, vp, &x, &y, &z), GL_FALSE);
    EXPECT_EQ(gluUnProject(1, 2, 0.5, singular, IDENT, vp, &x, &y, &z), GL_FALSE);
    EXPECT_EQ(gluUnProject(1, 2, 0.5, IDENT, zeros, vp, &x, &y, &z), GL_FALSE);
    EXPECT_EQ(gluUnProject4(1, 2, 0.5, 1, IDENT, singular, vp, 0, 1, &x, &y, &z, &w), GL_FALSE);
    // The outputs are untouched on failure.
    EXPECT_EQ(x, 42);
    EXPECT_EQ(w, 42);
}

} // namespace
