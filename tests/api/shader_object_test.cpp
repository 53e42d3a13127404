// Shader and program objects (GL 2.1 spec 2.15.1, 2.15.2, 6.1.14;
// GL_ARB_shader_objects): one shared name space, deferred deletion of
// attached shaders and of programs in use, sources and logs returned as
// the queries define them, and the errors for names of the wrong kind.
// Compilation itself is tested with the compiler (tests/glsl).
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstring>
#include <string>

#include "offscreen.h"

namespace {

class ShaderObjects : public ::testing::Test {
protected:
    Offscreen canvas{16, 16};
    void SetUp() override
    {
        ASSERT_TRUE(canvas.ok());
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }
    static GLint shader_param(GLuint s, GLenum pname)
    {
        GLint v = -7;
        glGetShaderiv(s, pname, &v);
        return v;
    }
    static GLint program_param(GLuint p, GLenum pname)
    {
        GLint v = -7;
        glGetProgramiv(p, pname, &v);
        return v;
    }
};

#define EXPECT_ERR(e) EXPECT_EQ(glGetError(), (GLenum)(e))

TEST_F(ShaderObjects, CreateGivesDistinctNamesInOneNameSpace)
{
    GLuint vs = glCreateShader(GL_VERTEX_SHADER);
    GLuint fs = glCreateShader(GL_FRAGMENT_SHADER);
    GLuint p = glCreateProgram();
    EXPECT_ERR(GL_NO_ERROR);
    EXPECT_NE(vs, 0u);
    EXPECT_NE(fs, vs);
    EXPECT_NE(p, vs);
    EXPECT_NE(p, fs);
    EXPECT_TRUE(glIsShader(vs));
    EXPECT_FALSE(glIsProgram(vs));
    EXPECT_TRUE(glIsProgram(p));
    EXPECT_FALSE(glIsShader(p));
    EXPECT_FALSE(glIsShader(0));
    EXPECT_EQ(shader_param(vs, GL_SHADER_TYPE), GL_VERTEX_SHADER);
    EXPECT_EQ(shader_param(fs, GL_SHADER_TYPE), GL_FRAGMENT_SHADER);
    EXPECT_EQ(shader_param(vs, GL_DELETE_STATUS), GL_FALSE);
    EXPECT_EQ(shader_param(vs, GL_COMPILE_STATUS), GL_FALSE);
    EXPECT_EQ(shader_param(vs, GL_SHADER_SOURCE_LENGTH), 0); // no source yet
    EXPECT_EQ(shader_param(vs, GL_INFO_LOG_LENGTH), 0);
    EXPECT_EQ(program_param(p, GL_ATTACHED_SHADERS), 0);
    EXPECT_EQ(program_param(p, GL_LINK_STATUS), GL_FALSE);
    EXPECT_EQ(program_param(p, GL_ACTIVE_UNIFORMS), 0);
    EXPECT_ERR(GL_NO_ERROR);

    EXPECT_EQ(glCreateShader(GL_TEXTURE_2D), 0u);
    EXPECT_ERR(GL_INVALID_ENUM);
}

TEST_F(ShaderObjects, SourceIsTheConcatenationOfTheStrings)
{
    GLuint s = glCreateShader(GL_FRAGMENT_SHADER);
    const char *parts[] = {"void main()", " { gl_FragColor = vec4(1.0); }XXXX", "\n"};
    const GLint lengths[] = {-1, 30, -1}; // -1: NUL-terminated
    glShaderSource(s, 3, parts, lengths);
    EXPECT_ERR(GL_NO_ERROR);
    const std::string want = "void main() { gl_FragColor = vec4(1.0); }\n";
    EXPECT_EQ(shader_param(s, GL_SHADER_SOURCE_LENGTH), (GLint)want.size() + 1);
    char buf[128];
    GLsizei len = -1;
    glGetShaderSource(s, sizeof buf, &len, buf);
    EXPECT_EQ(std::string(buf), want);
    EXPECT_EQ(len, (GLsizei)want.size());
    // A short buffer gets bufSize - 1 characters and the NUL.
    glGetShaderSource(s, 5, &len, buf);
    EXPECT_STREQ(buf, "void");
    EXPECT_EQ(len, 4);
    // A new source replaces the old one.
    const char *other = "x";
    glShaderSource(s, 1, &other, nullptr);
    EXPECT_EQ(shader_param(s, GL_SHADER_SOURCE_LENGTH), 2);
    EXPECT_ERR(GL_NO_ERROR);

    glShaderSource(s, -1, parts, nullptr);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetShaderSource(s, -1, &len, buf);
    EXPECT_ERR(GL_INVALID_VALUE);
    EXPECT_EQ(shader_param(s, GL_SHADER_SOURCE_LENGTH), 2); // nothing changed
}

TEST_F(ShaderObjects, NamesOfTheWrongKindOrNoObject)
{
    GLuint s = glCreateShader(GL_VERTEX_SHADER);
    GLuint p = glCreateProgram();
    const GLuint unused = 4000;
    const char *src = "void main() {}";

    glShaderSource(p, 1, &src, nullptr);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glShaderSource(unused, 1, &src, nullptr);
    EXPECT_ERR(GL_INVALID_VALUE);
    glCompileShader(p);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glLinkProgram(s);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glLinkProgram(unused);
    EXPECT_ERR(GL_INVALID_VALUE);
    glAttachShader(s, s);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glAttachShader(p, p);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glAttachShader(p, unused);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDeleteShader(p);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDeleteProgram(s);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDeleteShader(0); // 0 is silently ignored
    glDeleteProgram(0);
    EXPECT_ERR(GL_NO_ERROR);
    GLint v = 99;
    glGetShaderiv(s, GL_LINK_STATUS, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetProgramiv(p, GL_COMPILE_STATUS, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    EXPECT_EQ(v, 99); // untouched on error
    glGetProgramiv(s, GL_LINK_STATUS, &v);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUseProgram(s);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUseProgram(unused);
    EXPECT_ERR(GL_INVALID_VALUE);
}

TEST_F(ShaderObjects, AttachDetachAndTheAttachedList)
{
    GLuint p = glCreateProgram();
    GLuint a = glCreateShader(GL_VERTEX_SHADER);
    GLuint b = glCreateShader(GL_FRAGMENT_SHADER);
    glAttachShader(p, a);
    glAttachShader(p, b);
    EXPECT_ERR(GL_NO_ERROR);
    glAttachShader(p, a);
    EXPECT_ERR(GL_INVALID_OPERATION); // already attached
    EXPECT_EQ(program_param(p, GL_ATTACHED_SHADERS), 2);
    GLuint got[4] = {0, 0, 0, 0};
    GLsizei n = -1;
    glGetAttachedShaders(p, 4, &n, got);
    EXPECT_EQ(n, 2);
    EXPECT_EQ(got[0], a);
    EXPECT_EQ(got[1], b);
    glGetAttachedShaders(p, 1, &n, got);
    EXPECT_EQ(n, 1);
    glGetAttachedShaders(p, -1, &n, got);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDetachShader(p, a);
    EXPECT_ERR(GL_NO_ERROR);
    glDetachShader(p, a);
    EXPECT_ERR(GL_INVALID_OPERATION); // not attached any more
    EXPECT_EQ(program_param(p, GL_ATTACHED_SHADERS), 1);
}

// Spec 2.15.1: "If a shader object is deleted while it is attached to a
// program object, it will be flagged for deletion, and deletion will not
// occur until DetachShader is called to detach it from all program objects".
TEST_F(ShaderObjects, AttachedShaderIsOnlyFlaggedUntilDetached)
{
    GLuint p1 = glCreateProgram(), p2 = glCreateProgram();
    GLuint s = glCreateShader(GL_VERTEX_SHADER);
    glAttachShader(p1, s);
    glAttachShader(p2, s);
    glDeleteShader(s);
    EXPECT_ERR(GL_NO_ERROR);
    EXPECT_TRUE(glIsShader(s));
    EXPECT_EQ(shader_param(s, GL_DELETE_STATUS), GL_TRUE);
    glDetachShader(p1, s);
    EXPECT_TRUE(glIsShader(s)); // still attached to p2
    glDetachShader(p2, s);
    EXPECT_FALSE(glIsShader(s));
    EXPECT_EQ(program_param(p2, GL_ATTACHED_SHADERS), 0);

    // Deleting a program detaches its shaders, which then go if flagged.
    GLuint t = glCreateShader(GL_FRAGMENT_SHADER);
    glAttachShader(p1, t);
    glDeleteShader(t);
    EXPECT_TRUE(glIsShader(t));
    glDeleteProgram(p1);
    EXPECT_FALSE(glIsProgram(p1));
    EXPECT_FALSE(glIsShader(t));
    EXPECT_ERR(GL_NO_ERROR);
    // An unattached shader goes at once.
    GLuint u = glCreateShader(GL_FRAGMENT_SHADER);
    glDeleteShader(u);
    EXPECT_FALSE(glIsShader(u));
    glGetShaderiv(u, GL_DELETE_STATUS, nullptr);
    EXPECT_ERR(GL_INVALID_VALUE);
}

TEST_F(ShaderObjects, FailedCompileAndLinkHaveLogsAndCannotBeUsed)
{
    GLuint s = glCreateShader(GL_VERTEX_SHADER);
    const char *src = "void main() { gl_Position = ftransform(); }";
    glShaderSource(s, 1, &src, nullptr);
    GLuint p = glCreateProgram();
    glAttachShader(p, s);
    glLinkProgram(p);
    EXPECT_ERR(GL_NO_ERROR);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_FALSE); // the shader was never compiled
    // Spec 2.15.2: UseProgram of a program that did not link is an error,
    // and the current program stays.
    glUseProgram(p);
    EXPECT_ERR(GL_INVALID_OPERATION);
    GLint cur = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &cur);
    EXPECT_EQ(cur, 0);
    GLint len = program_param(p, GL_INFO_LOG_LENGTH);
    ASSERT_GT(len, 1);
    std::string log(len, '\0');
    GLsizei got = 0;
    glGetProgramInfoLog(p, len, &got, &log[0]);
    EXPECT_EQ(got, len - 1);
    EXPECT_EQ(std::strlen(log.c_str()), (size_t)len - 1);
    glValidateProgram(p);
    EXPECT_EQ(program_param(p, GL_VALIDATE_STATUS), GL_FALSE);
    glGetProgramInfoLog(p, -1, &got, &log[0]);
    EXPECT_ERR(GL_INVALID_VALUE);
}

TEST_F(ShaderObjects, ArbHandlesAreTheSameObjects)
{
    // glCreateShaderObjectARB, glAttachObjectARB ... are the core functions
    // under the registry's alias names in libsoftgl.so (tests/abi checks
    // the aliases); this static test binary calls the core names.
    GLhandleARB s = glCreateShader(GL_FRAGMENT_SHADER_ARB);
    GLhandleARB p = glCreateProgram();
    EXPECT_TRUE(glIsShader(s));
    EXPECT_TRUE(glIsProgram(p));
    GLint v = 0;
    glGetObjectParameterivARB(s, GL_OBJECT_TYPE_ARB, &v);
    EXPECT_EQ(v, GL_SHADER_OBJECT_ARB);
    glGetObjectParameterivARB(s, GL_OBJECT_SUBTYPE_ARB, &v);
    EXPECT_EQ(v, GL_FRAGMENT_SHADER_ARB);
    glGetObjectParameterivARB(p, GL_OBJECT_TYPE_ARB, &v);
    EXPECT_EQ(v, GL_PROGRAM_OBJECT_ARB);
    GLfloat f = 0;
    glGetObjectParameterfvARB(p, GL_OBJECT_ATTACHED_OBJECTS_ARB, &f);
    EXPECT_EQ(f, 0.0f);
    glAttachShader(p, s);
    GLhandleARB got[2] = {0, 0};
    GLsizei n = 0;
    glGetAttachedObjectsARB(p, 2, &n, got);
    EXPECT_EQ(n, 1);
    EXPECT_EQ(got[0], s);
    EXPECT_EQ(glGetHandleARB(GL_PROGRAM_OBJECT_ARB), 0u);
    glGetHandleARB(GL_TEXTURE_2D);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDeleteObjectARB(s); // attached: flagged
    EXPECT_TRUE(glIsShader(s));
    glDeleteObjectARB(p);
    EXPECT_FALSE(glIsProgram(p));
    EXPECT_FALSE(glIsShader(s));
    glDeleteObjectARB(12345);
    EXPECT_ERR(GL_INVALID_VALUE);
}

TEST_F(ShaderObjects, SharedBetweenContextsOfAShareGroup)
{
    GLuint s = glCreateShader(GL_VERTEX_SHADER);
    OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, canvas.ctx);
    OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(other && alone);
    std::vector<unsigned char> buf(16 * 16 * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(other, buf.data(), GL_UNSIGNED_BYTE, 16, 16));
    EXPECT_TRUE(glIsShader(s));
    ASSERT_TRUE(OSMesaMakeCurrent(alone, buf.data(), GL_UNSIGNED_BYTE, 16, 16));
    EXPECT_FALSE(glIsShader(s));
    OSMesaDestroyContext(alone);
    OSMesaDestroyContext(other);
    ASSERT_TRUE(OSMesaMakeCurrent(canvas.ctx, canvas.px.data(), GL_UNSIGNED_BYTE, 16, 16));
    EXPECT_TRUE(glIsShader(s)); // the group lives on with its last context
}

} // namespace

namespace {

// glCompileShader runs the GLSL front end: status and log are its (the
// front end's own rules are tested in tests/glsl).
TEST_F(ShaderObjects, CompileStatusAndLogComeFromTheCompiler)
{
    GLuint good = glCreateShader(GL_FRAGMENT_SHADER);
    const char *ok = "void main() { gl_FragColor = vec4(1.0, 0.5, 0.0, 1.0); }\n";
    glShaderSource(good, 1, &ok, nullptr);
    glCompileShader(good);
    EXPECT_EQ(shader_param(good, GL_COMPILE_STATUS), GL_TRUE);

    GLuint bad = glCreateShader(GL_VERTEX_SHADER);
    const char *ko = "void main()\n{\n  gl_Position = undeclared_thing;\n}\n";
    glShaderSource(bad, 1, &ko, nullptr);
    glCompileShader(bad);
    EXPECT_ERR(GL_NO_ERROR);
    EXPECT_EQ(shader_param(bad, GL_COMPILE_STATUS), GL_FALSE);
    GLint len = shader_param(bad, GL_INFO_LOG_LENGTH);
    ASSERT_GT(len, 1);
    std::string log(len, '\0');
    glGetShaderInfoLog(bad, len, nullptr, &log[0]);
    // Line 3, with a column, in the SOURCE:LINE(COLUMN) form.
    EXPECT_NE(log.find("0:3("), std::string::npos) << log;
    EXPECT_NE(log.find("error"), std::string::npos) << log;

    // Recompiling a fixed source clears the old log and status.
    glShaderSource(bad, 1, &ok, nullptr);
    glCompileShader(bad);
    EXPECT_EQ(shader_param(bad, GL_COMPILE_STATUS), GL_FALSE); // a fragment shader's source in a vertex shader
    const char *vs = "void main() { gl_Position = ftransform(); }\n";
    glShaderSource(bad, 1, &vs, nullptr);
    glCompileShader(bad);
    EXPECT_EQ(shader_param(bad, GL_COMPILE_STATUS), GL_TRUE);
}

} // namespace

namespace {

// Spec 2.15.3: uniform loads need a current program; location queries need
// a linked one; attribute bindings are checked and kept for the next link.
TEST_F(ShaderObjects, UniformAndAttributeCommandsCheckTheirProgram)
{
    glUniform1f(0, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION); // no current program
    glUniform4f(-1, 1, 2, 3, 4);
    EXPECT_ERR(GL_INVALID_OPERATION); // even for location -1
    const GLfloat m[4] = {1, 0, 0, 1};
    glUniformMatrix2fv(0, -1, GL_FALSE, m);
    EXPECT_ERR(GL_INVALID_VALUE);
    GLuint p = glCreateProgram();
    EXPECT_EQ(glGetUniformLocation(p, "u"), -1);
    EXPECT_ERR(GL_INVALID_OPERATION); // not linked
    EXPECT_EQ(glGetAttribLocation(p, "a"), -1);
    EXPECT_ERR(GL_INVALID_OPERATION);
    EXPECT_EQ(glGetUniformLocation(4321, "u"), -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    GLfloat f[4];
    glGetUniformfv(p, 0, f);
    EXPECT_ERR(GL_INVALID_OPERATION);
    GLint size;
    GLenum type;
    char name[8];
    glGetActiveUniform(p, 0, sizeof name, nullptr, &size, &type, name);
    EXPECT_ERR(GL_INVALID_VALUE); // no active uniform 0
    glGetActiveAttrib(p, 0, -1, nullptr, &size, &type, name);
    EXPECT_ERR(GL_INVALID_VALUE);

    glBindAttribLocation(p, 3, "position");
    EXPECT_ERR(GL_NO_ERROR);
    glBindAttribLocation(p, 16, "position");
    EXPECT_ERR(GL_INVALID_VALUE); // GL_MAX_VERTEX_ATTRIBS is 16
    glBindAttribLocation(p, 1, "gl_Vertex");
    EXPECT_ERR(GL_INVALID_OPERATION);
    GLuint s = glCreateShader(GL_VERTEX_SHADER);
    glBindAttribLocation(s, 1, "x");
    EXPECT_ERR(GL_INVALID_OPERATION);
}

} // namespace
