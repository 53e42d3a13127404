// A fresh context (no framebuffer) current on this thread, with a viewport
// so feedback has window coordinates, and feedback helpers.
#ifndef SGL_TESTS_EVAL_FIXTURE_H
#define SGL_TESTS_EVAL_FIXTURE_H

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

extern "C" {
#include "api/dlist_wrap.h"
#include "state/context.h"
}

class EvalTest : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;
    std::vector<GLfloat> fb = std::vector<GLfloat>(1 << 16, -12345.0f);

    void SetUp() override
    {
        ctx = sgl_context_create();
        ASSERT_NE(ctx, nullptr);
        sgl_set_current_context(ctx);
        // Window = object + 1 in x and y, z mapped to [0,1]: easy to check.
        glViewport(0, 0, 2, 2);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    void TearDown() override
    {
        sgl_set_current_context(nullptr);
        sgl_context_destroy(ctx);
    }
    void feedback(GLenum type)
    {
        glFeedbackBuffer((GLsizei)fb.size(), type, fb.data());
        ASSERT_EQ(glRenderMode(GL_FEEDBACK), 0);
    }
    GLint end_feedback() { return glRenderMode(GL_RENDER); }
    std::vector<unsigned char> snapshot() const
    {
        const unsigned char *p = reinterpret_cast<const unsigned char *>(ctx);
        return std::vector<unsigned char>(p, p + sizeof(sgl_context));
    }
    bool unchanged_since(const std::vector<unsigned char> &before) const
    {
        std::vector<unsigned char> now = snapshot();
        reinterpret_cast<sgl_context *>(now.data())->error = reinterpret_cast<const sgl_context *>(before.data())->error;
        return std::memcmp(now.data(), before.data(), now.size()) == 0;
    }
};

#define EXPECT_GL_ERROR_NO_CHANGE(code, call)                                       \
    do {                                                                            \
        std::vector<unsigned char> before_ = snapshot();                            \
        call;                                                                       \
        EXPECT_EQ(glGetError(), (GLenum)(code)) << #call;                           \
        EXPECT_TRUE(unchanged_since(before_)) << #call " changed the state";        \
    } while (0)

#endif
