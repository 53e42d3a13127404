// GLU matrix functions read back from a real GL context (OSMesa): under ctest
// that is softgl's libOSMesa.so.8, with LD_LIBRARY_PATH unset Mesa's.
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

class GluContext : public ::testing::Test {
protected:
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buf = std::vector<unsigned char>(64 * 64 * 4);
    void SetUp() override
    {
        // The context is the thing under test as much as GLU (softgl's
        // OSMesa under ctest): failing to create one is a failure, not a
        // skip. A fatal failure in SetUp skips the test body.
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
        ASSERT_NE(ctx, nullptr) << "OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL) failed";
        ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 64, 64)) << "OSMesaMakeCurrent failed";
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
    }
    void TearDown() override
    {
        if (ctx)
            OSMesaDestroyContext(ctx);
    }
    static void get(double m[16]) { glGetDoublev(GL_PROJECTION_MATRIX, m); }
    // GL stores matrices in float: compare to float precision.
    static void expect_matrix(const double got[16], const double want[16])
    {
        for (int i = 0; i < 16; i++)
            EXPECT_NEAR(got[i], want[i], 2e-6 * std::max(1.0, std::fabs(want[i]))) << "element " << i;
    }
};

const double PI = 3.14159265358979323846;

TEST_F(GluContext, PerspectiveOfTheCourse)
{
    gluPerspective(45, 640.0 / 480.0, 1.0, 500.0);   // course notes §projection
    double m[16];
    get(m);
    double f = 1.0 / std::tan(22.5 * PI / 180.0);
    double want[16] = { f / (640.0 / 480.0), 0, 0, 0,   0, f, 0, 0,
                        0, 0, (500.0 + 1.0) / (1.0 - 500.0), -1,
                        0, 0, 2 * 500.0 * 1.0 / (1.0 - 500.0), 0 };
    expect_matrix(m, want);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(GluContext, PerspectiveMultipliesTheCurrentMatrix)
{
    glTranslated(1, 2, 3);
    gluPerspective(90, 1.0, 1.0, 3.0);
    double m[16];
    get(m);
    // T * P: P = diag(1, 1, -2, 0) with m[11] = -1, m[14] = -3.
    double want[16] = { 1, 0, 0, 0,  0, 1, 0, 0,  -1, -2, -2 - 3, -1,  0, 0, -3, 0 };
    expect_matrix(m, want);
}

TEST_F(GluContext, PerspectiveDegenerateLeavesMatrix)
{
    gluPerspective(45, 1.0, 2.0, 2.0);     // zero depth range
    gluPerspective(0, 1.0, 1.0, 10.0);     // zero field of view
    gluPerspective(45, 0.0, 1.0, 10.0);    // zero aspect
    double m[16], id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    get(m);
    expect_matrix(m, id);
}

TEST_F(GluContext, Ortho2DIsOrthoWithUnitDepth)
{
    gluOrtho2D(0, 640, 0, 480);
    double m[16];
    get(m);
    double want[16] = { 2.0 / 640, 0, 0, 0,  0, 2.0 / 480, 0, 0,  0, 0, -1, 0,  -1, -1, 0, 1 };
    expect_matrix(m, want);
}

TEST_F(GluContext, LookAtDefaultViewIsTranslation)
{
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    double m[16];
    get(m);
    double want[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1 };
    expect_matrix(m, want);
}

TEST_F(GluContext, LookAtIsOrthonormalAndMapsEyeAndCenter)
{
    const double eye[3] = { 1, 2, 3 }, ctr[3] = { -4, 5, -6 };
    gluLookAt(eye[0], eye[1], eye[2], ctr[0], ctr[1], ctr[2], 0.3, 1, 0.2);
    double m[16];
    get(m);
    // Rotation part orthonormal.
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            double d = 0;
            for (int k = 0; k < 3; k++)
                d += m[k * 4 + a] * m[k * 4 + b];
            EXPECT_NEAR(d, a == b ? 1.0 : 0.0, 1e-6);
        }
    auto apply = [&](const double p[3], double out[3]) {
        for (int r = 0; r < 3; r++)
            out[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    };
    double e[3], c[3];
    apply(eye, e);
    apply(ctr, c);
    for (int i = 0; i < 3; i++)
        EXPECT_NEAR(e[i], 0.0, 1e-5);            // eye goes to the origin
    double dist = std::sqrt(25 + 9 + 81);
    EXPECT_NEAR(c[0], 0.0, 1e-5);                // center on the -z axis
    EXPECT_NEAR(c[1], 0.0, 1e-5);
    EXPECT_NEAR(c[2], -dist, 1e-4);
}

TEST_F(GluContext, PickMatrixMapsRegionToClipVolume)
{
    GLint vp[4] = { 0, 0, 640, 480 };
    gluPickMatrix(100, 200, 10, 20, vp);
    double m[16];
    get(m);
    // The region's centre goes to NDC 0, its edges to +-1.
    double ndc_x = 2.0 * 100 / 640 - 1, ndc_y = 2.0 * 200 / 480 - 1;
    EXPECT_NEAR(m[0] * ndc_x + m[12], 0.0, 1e-5);
    EXPECT_NEAR(m[5] * ndc_y + m[13], 0.0, 1e-5);
    EXPECT_NEAR(m[0] * (ndc_x + 10.0 / 640) + m[12], 1.0, 1e-5);
    EXPECT_NEAR(m[5] * (ndc_y - 20.0 / 480) + m[13], -1.0, 1e-5);
    EXPECT_NEAR(m[0], 64.0, 1e-5);
    EXPECT_NEAR(m[5], 24.0, 1e-5);
}

TEST_F(GluContext, PickMatrixRejectsEmptyRegion)
{
    GLint vp[4] = { 0, 0, 640, 480 };
    gluPickMatrix(100, 200, 0, 20, vp);
    gluPickMatrix(100, 200, 5, -1, vp);
    double m[16], id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    get(m);
    expect_matrix(m, id);
}

TEST_F(GluContext, ProjectRoundTripWithContextMatrices)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, 4.0 / 3.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3, 4, 10, 0, 0, 0, 0, 1, 0);
    double model[16], proj[16];
    GLint vp[4] = { 0, 0, 640, 480 };
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    const double pts[][3] = { { 0, 0, 0 }, { 1, -2, 0.5 }, { -3, 1, 2 } };
    for (auto &p : pts) {
        double wx, wy, wz, ox, oy, oz;
        ASSERT_EQ(gluProject(p[0], p[1], p[2], model, proj, vp, &wx, &wy, &wz), GL_TRUE);
        EXPECT_GE(wz, 0.0);
        EXPECT_LE(wz, 1.0);
        ASSERT_EQ(gluUnProject(wx, wy, wz, model, proj, vp, &ox, &oy, &oz), GL_TRUE);
        EXPECT_NEAR(ox, p[0], 1e-6);
        EXPECT_NEAR(oy, p[1], 1e-6);
        EXPECT_NEAR(oz, p[2], 1e-6);
    }
    glMatrixMode(GL_PROJECTION);
}

} // namespace
