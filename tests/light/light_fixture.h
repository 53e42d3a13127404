/* Shared fixture: a current context (no framebuffer needed for state calls)
 * and a helper to light one vertex. */
#ifndef SGL_LIGHT_FIXTURE_H
#define SGL_LIGHT_FIXTURE_H

#include <gtest/gtest.h>
#include <cmath>
#include <cstring>

extern "C" {
#include "geom/light.h"
#include "state/context.h"
}

class LightTest : public ::testing::Test {
protected:
    sgl_context *c = nullptr;
    void SetUp() override
    {
        c = sgl_context_create();
        ASSERT_NE(c, nullptr);
        sgl_set_current_context(c);
    }
    void TearDown() override
    {
        sgl_set_current_context(nullptr);
        sgl_context_destroy(c);
    }
    /* Light a vertex at eye position (x,y,z,1) with eye normal n. */
    sgl_vertex lit(float x, float y, float z, float nx, float ny, float nz,
                   const float *color = nullptr)
    {
        sgl_vertex v;
        std::memset(&v, 0xff, sizeof(v)); /* garbage: every output must be written */
        const float eye[4] = {x, y, z, 1.0f};
        const float n[3] = {nx, ny, nz};
        sgl_light_vertex(c, eye, n, color ? color : c->current.color, &v);
        return v;
    }
    void no_model_ambient()
    {
        const float zero[4] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    }
};

#define EXPECT_RGBA(v, r, g, b, a)                  \
    do {                                            \
        EXPECT_NEAR((v)[0], (r), 1e-5f) << "red";   \
        EXPECT_NEAR((v)[1], (g), 1e-5f) << "green"; \
        EXPECT_NEAR((v)[2], (b), 1e-5f) << "blue";  \
        EXPECT_NEAR((v)[3], (a), 1e-5f) << "alpha"; \
    } while (0)

#endif
