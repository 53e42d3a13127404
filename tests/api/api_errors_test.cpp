// The error paths of the API layer's other entry points (issue 2: "every
// error code path"; spec 2.5 and each command's section): each erroneous
// call raises its error and changes nothing else in the context.
#include "api_test.h"

class ApiErrorTest : public ApiTest {};

TEST_F(ApiErrorTest, EnableDisableUnknownCap)
{
    glEnable(GL_DEPTH_TEST);  // some non-initial state to keep
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    for (GLenum cap : {(GLenum)0, (GLenum)0x1234, (GLenum)GL_LIGHT0 + SGL_MAX_LIGHTS,
                       (GLenum)GL_CLIP_PLANE0 + SGL_MAX_CLIP_PLANES, (GLenum)GL_FLOAT,
                       (GLenum)GL_VERTEX_ARRAY /* client state, not a cap */}) {
        SCOPED_TRACE(cap);
        EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glEnable(cap));
        EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glDisable(cap));
    }
}

TEST_F(ApiErrorTest, IsEnabledUnknownCap)
{
    GLboolean r = GL_TRUE;
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, r = glIsEnabled(0x1234));
    EXPECT_EQ(r, GL_FALSE);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, r = glIsEnabled(GL_LIGHT0 + SGL_MAX_LIGHTS));
    EXPECT_EQ(r, GL_FALSE);
    // Client arrays are queried with glIsEnabled (spec 6.1.1).
    ctx->arrays.normal.enabled = true;
    EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(ApiErrorTest, EnableCommandsInsideBeginEnd)
{
    EXPECT_INSIDE_BEGIN_END_REJECTED(glEnable(GL_LIGHTING));
    EXPECT_INSIDE_BEGIN_END_REJECTED(glDisable(GL_DITHER));
    GLboolean r = GL_TRUE;
    EXPECT_INSIDE_BEGIN_END_REJECTED(r = glIsEnabled(GL_DITHER));
    EXPECT_EQ(r, GL_FALSE);
}
