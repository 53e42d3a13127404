// glGetError (spec 2.5) and glGetString (spec 6.1.11).
#include "api_test.h"

#include <cctype>
#include <set>
#include <sstream>
#include <string>

extern "C" {
#include "api/version.h"
}

class StringErrorTest : public ApiTest {};

TEST_F(StringErrorTest, GetErrorKeepsOnlyTheFirstErrorAndClearsIt)
{
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glEnable(0x1234);          // GL_INVALID_ENUM
    glHint(GL_FOG_HINT, 0x1);  // GL_INVALID_ENUM again
    glPopAttrib();             // GL_STACK_UNDERFLOW: not recorded, the first error stays
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glPopAttrib();
    EXPECT_EQ(glGetError(), (GLenum)GL_STACK_UNDERFLOW);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(StringErrorTest, GetErrorInsideBeginEndIsItselfAnError)
{
    // Not one of the commands allowed between Begin and End (2.6.3): it
    // returns 0 and records GL_INVALID_OPERATION, keeping an older error.
    enter_begin();
    EXPECT_EQ(glGetError(), (GLenum)0);
    leave_begin();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);

    glEnable(0x1234);
    enter_begin();
    EXPECT_EQ(glGetError(), (GLenum)0);
    leave_begin();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
}

TEST_F(StringErrorTest, VendorRendererVersion)
{
    EXPECT_STREQ((const char *)glGetString(GL_VENDOR), "softgl");
    EXPECT_STREQ((const char *)glGetString(GL_RENDERER), "softgl (software rasterizer)");
    const char *version = (const char *)glGetString(GL_VERSION);
    ASSERT_NE(version, nullptr);
    EXPECT_STREQ(version, SGL_GL_VERSION_STRING);
    // Spec 6.1.11: "<major>.<minor>[.<release>]" then a space and vendor text.
    int major = -1, minor = -1;
    ASSERT_EQ(std::sscanf(version, "%d.%d", &major, &minor), 2);
    EXPECT_EQ(major, SGL_GL_VERSION_MAJOR);
    EXPECT_EQ(minor, SGL_GL_VERSION_MINOR);
    EXPECT_NE(std::strchr(version, ' '), nullptr);
    // OpenGL 2.1 (api/version.h lists what that takes), nothing later.
    EXPECT_EQ(major, 2);
    EXPECT_EQ(minor, 1);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    // The pointers are stable (static strings).
    EXPECT_EQ(glGetString(GL_VERSION), glGetString(GL_VERSION));
}

TEST_F(StringErrorTest, ExtensionsAreWellFormedUniqueAndFromTheTable)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    ASSERT_NE(ext, nullptr);
    std::istringstream in(ext);
    std::set<std::string> names;
    std::string name;
    while (in >> name) {
        EXPECT_EQ(name.rfind("GL_", 0), 0u) << name;
        for (char c : name) EXPECT_TRUE(std::isalnum((unsigned char)c) || c == '_') << name;
        EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
    }
    // No empty names: only single spaces between names.
    EXPECT_EQ(std::string(ext).find("  "), std::string::npos);
    EXPECT_NE(ext[0], ' ');
    std::set<std::string> table;
#define SGL_TEST_EXT(n) table.insert(n);
    SGL_EXTENSION_LIST(SGL_TEST_EXT)
#undef SGL_TEST_EXT
    EXPECT_EQ(names, table);
    // GLSL through the ARB extensions (GL_VERSION stays below 2.0).
    EXPECT_EQ(names.count("GL_ARB_shader_objects"), 1u);
    EXPECT_EQ(names.count("GL_ARB_vertex_shader"), 1u);
    EXPECT_EQ(names.count("GL_ARB_fragment_shader"), 1u);
    EXPECT_EQ(names.count("GL_ARB_shading_language_100"), 1u);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(StringErrorTest, BadNamesAreInvalidEnum)
{
    const GLubyte *s = reinterpret_cast<const GLubyte *>("x");
    // GL_ARB_shading_language_100: "1.20" (GLSL 1.20 §1.1's version)
    s = glGetString(GL_SHADING_LANGUAGE_VERSION_ARB);
    ASSERT_NE(s, nullptr);
    EXPECT_STREQ(reinterpret_cast<const char *>(s), "1.20");
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    s = reinterpret_cast<const GLubyte *>("x");
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, s = glGetString(0));
    EXPECT_EQ(s, nullptr);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, s = glGetString(GL_MATRIX_MODE));
    EXPECT_EQ(s, nullptr);
    s = reinterpret_cast<const GLubyte *>("x");
    EXPECT_INSIDE_BEGIN_END_REJECTED(s = glGetString(GL_VENDOR));
    EXPECT_EQ(s, nullptr);
}
