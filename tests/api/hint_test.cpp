// glHint (spec 5.6, table 6.29).
#include "api_test.h"

class HintTest : public ApiTest {};

namespace {
const GLenum kTargets[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
                           GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT,
                           GL_GENERATE_MIPMAP_HINT};
const GLenum kModes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
}  // namespace

TEST_F(HintTest, EveryTargetTakesEveryModeAndOnlyItsOwnSlotChanges)
{
    for (GLenum t : kTargets) {
        for (GLenum m : kModes) {
            glHint(t, m);
            ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
            for (GLenum other : kTargets) {
                GLint v = 0;
                glGetIntegerv(other, &v);
                if (other == t) EXPECT_EQ((GLenum)v, m);
                else EXPECT_EQ((GLenum)v, (GLenum)GL_DONT_CARE) << std::hex << other;
            }
        }
        glHint(t, GL_DONT_CARE);
    }
}

TEST_F(HintTest, BadTargetOrModeIsInvalidEnumAndChangesNothing)
{
    glHint(GL_FOG_HINT, GL_NICEST);  // a non-initial value to preserve
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    for (GLenum t : kTargets) {
        EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(t, 0));
        EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(t, GL_FOG_HINT));
        EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(t, GL_TRUE));
    }
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(0, GL_NICEST));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(GL_FOG, GL_NICEST));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(GL_NICEST, GL_NICEST));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glHint(0x1234, 0x1234));
    EXPECT_INSIDE_BEGIN_END_REJECTED(glHint(GL_FOG_HINT, GL_FASTEST));
    GLint v;
    glGetIntegerv(GL_FOG_HINT, &v);
    EXPECT_EQ(v, GL_NICEST);
}
