// Shared fixture for tests/api: a fresh context with every state variable
// at the spec's initial value, current on this thread, and helpers that
// snapshot the whole context to prove an erroneous call changed nothing
// (spec 2.5: "the command generating the error is ignored").
#ifndef SGL_TESTS_API_TEST_H
#define SGL_TESTS_API_TEST_H

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

extern "C" {
#include "api/enable.h"
#include "state/context.h"
}

class ApiTest : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;

    void SetUp() override
    {
        ctx = sgl_context_create();
        ASSERT_NE(ctx, nullptr);
        sgl_set_current_context(ctx);
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    void TearDown() override
    {
        sgl_set_current_context(nullptr);
        sgl_context_destroy(ctx);
    }

    // Every byte of the context.
    std::vector<unsigned char> snapshot() const
    {
        const unsigned char *p = reinterpret_cast<const unsigned char *>(ctx);
        return std::vector<unsigned char>(p, p + sizeof(sgl_context));
    }
    // True when the context equals the snapshot in everything but the
    // error flag (which the erroneous call is supposed to set).
    bool unchanged_since(const std::vector<unsigned char> &before) const
    {
        std::vector<unsigned char> now = snapshot();
        sgl_context *n = reinterpret_cast<sgl_context *>(now.data());
        n->error = reinterpret_cast<const sgl_context *>(before.data())->error;
        return std::memcmp(now.data(), before.data(), now.size()) == 0;
    }
    // The state a glBegin leaves behind, without needing glBegin: commands
    // not allowed inside Begin/End must raise GL_INVALID_OPERATION.
    void enter_begin() { ctx->assembly.inside = true; ctx->assembly.mode = GL_TRIANGLES; }
    void leave_begin() { ctx->assembly.inside = false; }
};

// Run `call`; expect it to raise `code` and leave every other byte of the
// context as it was.
#define EXPECT_GL_ERROR_NO_CHANGE(code, call)                                  \
    do {                                                                       \
        std::vector<unsigned char> before_ = snapshot();                       \
        call;                                                                  \
        EXPECT_TRUE(unchanged_since(before_)) << #call " changed state";       \
        EXPECT_EQ(glGetError(), (GLenum)(code)) << #call;                      \
    } while (0)

// The same between glBegin and glEnd: GL_INVALID_OPERATION, nothing else.
#define EXPECT_INSIDE_BEGIN_END_REJECTED(call)                                 \
    do {                                                                       \
        enter_begin();                                                         \
        std::vector<unsigned char> before_ = snapshot();                       \
        call;                                                                  \
        EXPECT_TRUE(unchanged_since(before_)) << #call " changed state";       \
        leave_begin();                                                         \
        EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION) << #call;        \
    } while (0)

#endif
