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

extern "C" {
#include "api/shader_object.h"
#include "glsl/program.h"
}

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

namespace {

// Linking through the API (GL 2.1 spec 2.15.2, 2.15.3) and the uniform
// and attribute commands on a linked program.
class LinkedPrograms : public ShaderObjects {
protected:
    static GLuint shader(GLenum type, const char *src)
    {
        GLuint s = glCreateShader(type);
        glShaderSource(s, 1, &src, nullptr);
        glCompileShader(s);
        EXPECT_EQ(shader_param(s, GL_COMPILE_STATUS), GL_TRUE) << src;
        return s;
    }
    static GLuint program(const char *vs, const char *fs)
    {
        GLuint p = glCreateProgram();
        if (vs) glAttachShader(p, shader(GL_VERTEX_SHADER, vs));
        if (fs) glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs));
        glLinkProgram(p);
        return p;
    }
    static std::string log_of(GLuint p)
    {
        char buf[1024] = "";
        glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
        return buf;
    }
    sgl_context *ctx() { return sgl_current_context(); }
};

const char *kPassVs = "void main() { gl_Position = gl_Vertex; }\n";
const char *kUniformVs = "#version 120\n"
                         "struct S { float f; vec2 g[2]; };\n"
                         "uniform S s;\n"
                         "uniform vec4 a[3];\n"
                         "uniform mat2x3 m;\n"
                         "uniform bool flag;\n"
                         "uniform ivec2 iv;\n"
                         "attribute vec4 pos;\n"
                         "attribute mat2 am;\n"
                         "void main() {\n"
                         "  gl_Position = pos + a[2] * s.f + vec4(s.g[1], m[1].xy) + vec4(am[1], float(iv.y), 0.0);\n"
                         "  if (flag) gl_Position = -gl_Position;\n"
                         "}\n";
const char *kUniformFs = "#version 120\nuniform sampler2D tex;\nuniform float k = 0.25;\n"
                         "void main() { gl_FragColor = texture2D(tex, vec2(k)); }\n";

TEST_F(LinkedPrograms, LinkStatusLogAndActiveCounts)
{
    GLuint p = program(kUniformVs, kUniformFs);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    EXPECT_ERR(GL_NO_ERROR);
    // s.f, s.g[0], a[0], m, flag, iv, tex, k
    EXPECT_EQ(program_param(p, GL_ACTIVE_UNIFORMS), 8);
    EXPECT_EQ(program_param(p, GL_ACTIVE_UNIFORM_MAX_LENGTH), (GLint)sizeof "s.g[0]");
    EXPECT_EQ(program_param(p, GL_ACTIVE_ATTRIBUTES), 2);
    EXPECT_EQ(program_param(p, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH), (GLint)sizeof "pos");

    bool found_a = false;
    for (GLint i = 0; i < program_param(p, GL_ACTIVE_UNIFORMS); i++) {
        char name[32];
        GLsizei len = -1;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(p, i, sizeof name, &len, &size, &type, name);
        EXPECT_EQ(len, (GLsizei)strlen(name));
        if (!strcmp(name, "a[0]")) {
            found_a = true;
            EXPECT_EQ(size, 3);
            EXPECT_EQ(type, (GLenum)GL_FLOAT_VEC4);
        }
        if (!strcmp(name, "m")) {
            EXPECT_EQ(type, (GLenum)GL_FLOAT_MAT2x3);
        }
    }
    EXPECT_TRUE(found_a);
    char small[3];
    GLsizei len = -1;
    glGetActiveAttrib(p, 0, sizeof small, &len, nullptr, nullptr, small);
    EXPECT_EQ(len, 2); // truncated to bufSize - 1
    EXPECT_EQ(strlen(small), 2u);
    glGetActiveUniform(p, 8, 0, nullptr, nullptr, nullptr, nullptr);
    EXPECT_ERR(GL_INVALID_VALUE);

    // a link error: log with "error:", status false
    GLuint bad = program(kPassVs, "varying vec4 nowhere;\nvoid main() { gl_FragColor = nowhere; }\n");
    EXPECT_EQ(program_param(bad, GL_LINK_STATUS), GL_FALSE);
    EXPECT_NE(log_of(bad).find("error: fragment shader varying nowhere not written by vertex shader"),
              std::string::npos)
        << log_of(bad);
    EXPECT_EQ(program_param(bad, GL_ACTIVE_UNIFORMS), 0);
}

TEST_F(LinkedPrograms, UniformLocationsByName)
{
    GLuint p = program(kUniformVs, kUniformFs);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    GLint a = glGetUniformLocation(p, "a");
    EXPECT_GE(a, 0);
    EXPECT_EQ(glGetUniformLocation(p, "a[0]"), a);
    EXPECT_EQ(glGetUniformLocation(p, "a[2]"), a + 2);
    EXPECT_EQ(glGetUniformLocation(p, "a[3]"), -1);
    EXPECT_EQ(glGetUniformLocation(p, "a[x]"), -1);
    EXPECT_GE(glGetUniformLocation(p, "s.f"), 0);
    EXPECT_EQ(glGetUniformLocation(p, "s.g[1]"), glGetUniformLocation(p, "s.g") + 1);
    EXPECT_EQ(glGetUniformLocation(p, "s"), -1);
    EXPECT_EQ(glGetUniformLocation(p, "m[0]"), -1);
    EXPECT_EQ(glGetUniformLocation(p, "gl_ModelViewMatrix"), -1);
    EXPECT_EQ(glGetUniformLocation(p, "nothing"), -1);
    EXPECT_ERR(GL_NO_ERROR);
    EXPECT_EQ(glGetAttribLocation(p, "pos"), 0) << "the lowest free location: gl_Vertex is not read";
    EXPECT_EQ(glGetAttribLocation(p, "gl_Vertex"), -1);
    EXPECT_EQ(glGetAttribLocation(p, "nothing"), -1);
}

TEST_F(LinkedPrograms, UniformRoundTripsAndTypeErrors)
{
    GLuint p = program(kUniformVs, kUniformFs);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    glUseProgram(p);
    EXPECT_ERR(GL_NO_ERROR);
    sgl_glsl_program *x = ctx()->program.executable;
    ASSERT_NE(x, nullptr);
    uint64_t gen = x->block_generation;

    GLint a = glGetUniformLocation(p, "a");
    const GLfloat v[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    glUniform4fv(a + 1, 5, v); // count past the end: only a[1], a[2]
    EXPECT_ERR(GL_NO_ERROR);
    EXPECT_GT(x->block_generation, gen);
    GLfloat got[8] = {0};
    glGetUniformfv(p, a + 2, got);
    EXPECT_EQ(got[0], 5.0f);
    EXPECT_EQ(got[3], 8.0f);

    // the 1.20 initializer, then a new value
    GLint k = glGetUniformLocation(p, "k");
    glGetUniformfv(p, k, got);
    EXPECT_EQ(got[0], 0.25f);
    glUniform1f(k, 3.7f);
    GLint gi = 0;
    glGetUniformiv(p, k, &gi);
    EXPECT_EQ(gi, 4); // rounded

    // non-square matrix, transposed input
    GLint m = glGetUniformLocation(p, "m");
    const GLfloat rows[6] = {1, 2, 3, 4, 5, 6}; // 3 rows of 2 columns
    glUniformMatrix2x3fv(m, 1, GL_TRUE, rows);
    EXPECT_ERR(GL_NO_ERROR);
    glGetUniformfv(p, m, got);
    const GLfloat cols[6] = {1, 3, 5, 2, 4, 6};
    for (int i = 0; i < 6; i++) EXPECT_EQ(got[i], cols[i]) << i;
    glUniformMatrix3x2fv(m, 1, GL_FALSE, rows);
    EXPECT_ERR(GL_INVALID_OPERATION); // the other shape
    glUniform3fv(m, 2, rows);
    EXPECT_ERR(GL_INVALID_OPERATION);

    // bools from floats and ints; read back as 0/1
    GLint flag = glGetUniformLocation(p, "flag");
    glUniform1f(flag, 0.5f);
    EXPECT_ERR(GL_NO_ERROR);
    glGetUniformiv(p, flag, &gi);
    EXPECT_EQ(gi, 1);
    glUniform1i(flag, 0);
    glGetUniformfv(p, flag, got);
    EXPECT_EQ(got[0], 0.0f);

    // ints: only the int commands of the right size; count > 1 for a non-array
    GLint iv = glGetUniformLocation(p, "iv");
    glUniform2i(iv, -3, 9);
    GLint ints[2] = {0, 0};
    glGetUniformiv(p, iv, ints);
    EXPECT_EQ(ints[0], -3);
    EXPECT_EQ(ints[1], 9);
    glUniform2f(iv, 1, 2);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUniform3i(iv, 1, 2, 3);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUniform2iv(iv, 2, ints);
    EXPECT_ERR(GL_INVALID_OPERATION);

    // samplers: glUniform1i only, a texture image unit
    GLint tex = glGetUniformLocation(p, "tex");
    glUniform1i(tex, 2);
    EXPECT_ERR(GL_NO_ERROR);
    glGetUniformiv(p, tex, &gi);
    EXPECT_EQ(gi, 2);
    glUniform1f(tex, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUniform1i(tex, 99);
    EXPECT_ERR(GL_INVALID_VALUE);
    glUniform1i(tex, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetUniformiv(p, tex, &gi);
    EXPECT_EQ(gi, 2); // unchanged by the errors

    // locations: -1 is ignored, others that no uniform has are errors
    glUniform1f(-1, 1.0f);
    EXPECT_ERR(GL_NO_ERROR);
    glUniform1f(1000, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUniform1f(-2, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glGetUniformfv(p, 1000, got);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUseProgram(0);
    EXPECT_EQ(ctx()->program.executable, nullptr);
    glUniform1f(k, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION); // no program in use
}

// Spec 2.15.2: a successful relink of the program in use installs the new
// executable; a failed one keeps the old one running (and its uniforms
// loadable), though the program's own state says "not linked".
TEST_F(LinkedPrograms, RelinkSemantics)
{
    GLuint vs = shader(GL_VERTEX_SHADER, "uniform vec4 u;\nvoid main() { gl_Position = gl_Vertex + u; }\n");
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glLinkProgram(p);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    glUseProgram(p);
    sgl_glsl_program *first = ctx()->program.executable;
    ASSERT_NE(first, nullptr);
    GLint u = glGetUniformLocation(p, "u");

    // relink with a new shader: installed at once
    glDetachShader(p, vs);
    GLuint vs2 = shader(GL_VERTEX_SHADER, "uniform vec4 w;\nuniform vec4 u;\nvoid main() { gl_Position = u + w; }\n");
    glAttachShader(p, vs2);
    glLinkProgram(p);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    sgl_glsl_program *second = ctx()->program.executable;
    EXPECT_NE(second, nullptr);
    EXPECT_EQ(second, ctx()->program.current->linked);
    EXPECT_EQ(program_param(p, GL_ACTIVE_UNIFORMS), 2);

    // a failed relink: the executable stays
    GLuint broken = shader(GL_VERTEX_SHADER, "void f();\nvoid main() { f(); }\n");
    glAttachShader(p, broken);
    glLinkProgram(p);
    EXPECT_EQ(program_param(p, GL_LINK_STATUS), GL_FALSE);
    EXPECT_EQ(ctx()->program.executable, second);
    u = 0;
    for (; u < second->location_count; u++)
        if (!strcmp(second->uniforms[second->locations[u].uniform].name, "u")) break;
    ASSERT_LT(u, second->location_count);
    glUniform4f(u, 1, 2, 3, 4);
    EXPECT_ERR(GL_NO_ERROR); // loads into the executable in use
    float w;
    memcpy(&w, &second->block[second->uniforms[second->locations[u].uniform].offset + 3], 4);
    EXPECT_EQ(w, 4.0f);
    EXPECT_EQ(glGetUniformLocation(p, "u"), -1);
    EXPECT_ERR(GL_INVALID_OPERATION); // not linked
    glUseProgram(p);
    EXPECT_ERR(GL_INVALID_OPERATION);

    // deleting the program in use is deferred; the executable lives on
    glDetachShader(p, broken);
    glLinkProgram(p);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE);
    glDeleteProgram(p);
    EXPECT_TRUE(glIsProgram(p));
    EXPECT_NE(ctx()->program.executable, nullptr);
    glUseProgram(0);
    EXPECT_FALSE(glIsProgram(p));
    EXPECT_EQ(ctx()->program.executable, nullptr);
}

// GL 2.0 §2.15.4: samplers of different types on one texture image unit
// fail validation.
TEST_F(LinkedPrograms, ValidateChecksSamplerUnits)
{
    GLuint p = program(nullptr, "uniform sampler2D a;\nuniform sampler3D b;\n"
                                "void main() { gl_FragColor = texture2D(a, vec2(0.0)) + texture3D(b, vec3(0.0)); }\n");
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    glValidateProgram(p);
    EXPECT_EQ(program_param(p, GL_VALIDATE_STATUS), GL_FALSE); // both on unit 0
    EXPECT_NE(log_of(p).find("texture unit 0"), std::string::npos) << log_of(p);
    glUseProgram(p);
    // and glBegin and the draws are GL_INVALID_OPERATION, validated or not
    glBegin(GL_POINTS);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDrawArrays(GL_POINTS, 0, 0);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glRasterPos2f(0.0f, 0.0f);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glUniform1i(glGetUniformLocation(p, "b"), 1);
    glValidateProgram(p);
    EXPECT_EQ(program_param(p, GL_VALIDATE_STATUS), GL_TRUE);
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    glDrawArrays(GL_POINTS, 0, 0);
    EXPECT_ERR(GL_NO_ERROR);
}

// glBindAttribLocation takes effect at the next link (spec 2.15.3).
TEST_F(LinkedPrograms, AttributeBindingsApplyAtLink)
{
    GLuint p = glCreateProgram();
    glAttachShader(p, shader(GL_VERTEX_SHADER, "attribute vec4 a;\nattribute vec4 b;\n"
                                               "void main() { gl_Position = a + b; }\n"));
    glBindAttribLocation(p, 7, "b");
    glLinkProgram(p);
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    EXPECT_EQ(glGetAttribLocation(p, "b"), 7);
    EXPECT_EQ(glGetAttribLocation(p, "a"), 0); // the lowest free one
    glBindAttribLocation(p, 3, "a");
    EXPECT_EQ(glGetAttribLocation(p, "a"), 0); // not before the relink
    glLinkProgram(p);
    EXPECT_EQ(glGetAttribLocation(p, "a"), 3);
    EXPECT_ERR(GL_NO_ERROR);
}

} // namespace

namespace {

// GL 2.0 table 6.37: the limits the linker enforces are the ones glGet
// reports; the derivative hint is state (table 6.29).
TEST_F(ShaderObjects, ShaderLimitsAndDerivativeHint)
{
    GLint v = 0;
    glGetIntegerv(GL_MAX_VARYING_FLOATS, &v);
    EXPECT_EQ(v, 64);
    glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &v);
    EXPECT_EQ(v, 4096);
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &v);
    EXPECT_EQ(v, 4096);
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &v);
    EXPECT_EQ(v, 4);
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &v);
    EXPECT_EQ(v, 4);
    glGetIntegerv(GL_MAX_TEXTURE_COORDS, &v);
    EXPECT_EQ(v, 4);
    glGetIntegerv(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, &v);
    EXPECT_EQ(v, GL_DONT_CARE);
    glHint(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GL_NICEST);
    glGetIntegerv(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, &v);
    EXPECT_EQ(v, GL_NICEST);
    EXPECT_ERR(GL_NO_ERROR);
}

} // namespace

// A uniform with a GLSL 1.20 initializer stays active when the shader does
// not read it (as Mesa keeps it): it has a location, the initial value,
// and glUniform sets it. One without an initializer that is not read has
// no location (GL 2.1 §2.15.3).
TEST_F(LinkedPrograms, UnreadUniformWithAnInitializerIsActive)
{
    GLuint p = program("void main() { gl_Position = gl_Vertex; }\n",
                       "#version 120\nuniform float kept = 2.5;\nuniform float dropped;\n"
                       "void main() { gl_FragColor = vec4(1.0); }\n");
    ASSERT_EQ(program_param(p, GL_LINK_STATUS), GL_TRUE) << log_of(p);
    GLint loc = glGetUniformLocation(p, "kept");
    ASSERT_GE(loc, 0);
    EXPECT_EQ(glGetUniformLocation(p, "dropped"), -1);
    GLfloat v = 0;
    glGetUniformfv(p, loc, &v);
    EXPECT_EQ(v, 2.5f);
    glUseProgram(p);
    glUniform1f(loc, -1.0f);
    glGetUniformfv(p, loc, &v);
    EXPECT_EQ(v, -1.0f);
    EXPECT_ERR(GL_NO_ERROR);
}
