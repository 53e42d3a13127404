// gluErrorString, gluGetString, gluCheckExtension (GLU 1.3 §2, §8).
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

static std::string err(GLenum e)
{
    const GLubyte *s = gluErrorString(e);
    return s ? std::string((const char *)s) : std::string("(null)");
}

TEST(GluStrings, EveryGlErrorHasAString)
{
    const GLenum gl[] = { GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION,
                          GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY, 0x8031, 0x0506 };
    std::set<std::string> seen;
    for (GLenum e : gl) {
        ASSERT_NE(gluErrorString(e), nullptr) << e;
        EXPECT_FALSE(err(e).empty());
        seen.insert(err(e));
    }
    EXPECT_EQ(seen.size(), sizeof gl / sizeof gl[0]) << "GL error strings must be distinct";
    EXPECT_EQ(err(GL_NO_ERROR), "no error");
    EXPECT_EQ(err(GL_OUT_OF_MEMORY), "out of memory");
}

TEST(GluStrings, EveryGluErrorHasAString)
{
    for (GLenum e = GLU_INVALID_ENUM; e <= GLU_INVALID_OPERATION; e++)
        EXPECT_NE(gluErrorString(e), nullptr) << e;
    for (GLenum e = GLU_TESS_ERROR1; e <= GLU_TESS_ERROR8; e++)
        EXPECT_NE(gluErrorString(e), nullptr) << e;
    for (GLenum e = GLU_NURBS_ERROR1; e <= GLU_NURBS_ERROR37; e++)
        EXPECT_NE(gluErrorString(e), nullptr) << e;
    EXPECT_NE(err(GLU_TESS_NEED_COMBINE_CALLBACK).find("combine"), std::string::npos);
    EXPECT_EQ(err(GLU_INVALID_VALUE), err(GL_INVALID_VALUE));
}

TEST(GluStrings, UnknownErrorIsNull)
{
    EXPECT_EQ(gluErrorString(12345), nullptr);
    EXPECT_EQ(gluErrorString(GLU_INVALID_OPERATION + 1), nullptr);
    EXPECT_EQ(gluErrorString(GLU_NURBS_ERROR37 + 1), nullptr);
    EXPECT_EQ(gluErrorString(GLU_TESS_ERROR1 - 1), nullptr);
}

TEST(GluStrings, GetString)
{
    ASSERT_NE(gluGetString(GLU_VERSION), nullptr);
    EXPECT_STREQ((const char *)gluGetString(GLU_VERSION), "1.3");
    ASSERT_NE(gluGetString(GLU_EXTENSIONS), nullptr);
    // Both registered GLU extensions (NURBS tessellator mode, object-space
    // sampling) are implemented.
    const GLubyte *ext = gluGetString(GLU_EXTENSIONS);
    EXPECT_TRUE(gluCheckExtension((const GLubyte *)"GLU_EXT_nurbs_tessellator", ext));
    EXPECT_TRUE(gluCheckExtension((const GLubyte *)"GLU_EXT_object_space_tess", ext));
    EXPECT_EQ(gluGetString(GL_VERSION), nullptr);
    EXPECT_EQ(gluGetString(0), nullptr);
}

TEST(GluStrings, CheckExtensionMatchesWholeWords)
{
    const GLubyte *list = (const GLubyte *)"GL_ARB_multitexture  GL_EXT_abgr GL_EXT_texture3D";
    auto has = [&](const char *n) { return gluCheckExtension((const GLubyte *)n, list); };
    EXPECT_EQ(has("GL_EXT_abgr"), GL_TRUE);
    EXPECT_EQ(has("GL_ARB_multitexture"), GL_TRUE);
    EXPECT_EQ(has("GL_EXT_texture3D"), GL_TRUE);
    EXPECT_EQ(has("GL_EXT_texture"), GL_FALSE);   // prefix of a longer name
    EXPECT_EQ(has("GL_EXT_ab"), GL_FALSE);
    EXPECT_EQ(has("texture3D"), GL_FALSE);        // suffix
    EXPECT_EQ(has(""), GL_FALSE);
    EXPECT_EQ(has("GL_EXT_abgr GL_EXT_texture3D"), GL_FALSE);
    EXPECT_EQ(gluCheckExtension(nullptr, list), GL_FALSE);
    EXPECT_EQ(gluCheckExtension((const GLubyte *)"x", nullptr), GL_FALSE);
    EXPECT_EQ(gluCheckExtension((const GLubyte *)"x", (const GLubyte *)""), GL_FALSE);
    EXPECT_EQ(gluCheckExtension((const GLubyte *)"x", (const GLubyte *)"x"), GL_TRUE);
}
