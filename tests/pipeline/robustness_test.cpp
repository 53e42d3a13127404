// Bad geometry never crashes, hangs or writes outside the buffer (issue 2:
// "huge coordinates and NaN/Inf vertices must not crash or hang"); run
// under ASan/UBSan in the sanitizer build.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "offscreen.h"

namespace {

TEST(Robustness, NanInfHugeAndBehindTheEyeVertices)
{
    Offscreen o(48, 40);
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float vals[] = {0.5f, -3.0f, 17.25f, 1e30f, -1e30f, inf, -inf, nan, 1e-30f, 0.0f, 40.0f, 1e7f};
    const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                            GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    Rng r(99);
    for (int pass = 0; pass < 8; pass++) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (pass & 1)
            glFrustum(-1, 1, -1, 1, 0.5, 50);
        else
            glOrtho(0, 48, 0, 40, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_DEPTH_TEST);
        if (pass & 2) {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glLineWidth(7);
        } else {
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glLineWidth(1);
        }
        glPointSize(pass & 4 ? 9.0f : 1.0f);
        for (GLenum m : modes) {
            glBegin(m);
            for (int i = 0; i < 13; i++) {
                auto pick = [&] { return vals[size_t(r.next() * (sizeof vals / sizeof vals[0]))]; };
                glColor4f(pick(), pick(), r.next(), pick());
                glVertex4f(pick(), pick(), pick(), r.next() < 0.8f ? 1.0f : pick());
            }
            glEnd();
        }
    }
    glFinish();
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    // The context still draws normally afterwards.
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 48, 0, 40, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glRectf(10, 10, 20, 20);
    glFinish();
    EXPECT_EQ(o.count_nonzero(), 100);
}

}  // namespace
