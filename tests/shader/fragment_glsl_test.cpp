// Fragment shaders through the GL API (GL 2.1 spec 2.15, 3.11): GLSL
// source compiled, linked (glsl/link.c), lowered (glsl/lower*.c) and run
// by the fragment stage, with fixed-function vertex processing. A shader
// that does what fixed function does gives fixed function's image byte for
// byte; a long shader with loops, functions and built-ins gives what its
// arithmetic says.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "offscreen.h"

namespace {

constexpr int W = 64, H = 64;

GLuint compile(GLenum type, const char *src)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    char log[2048] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return s;
}

// A program of a fragment shader (and a vertex shader when vs is given).
GLuint program(const char *fs, const char *vs = nullptr)
{
    GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs));
    if (vs) glAttachShader(p, compile(GL_VERTEX_SHADER, vs));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    char log[2048] = "";
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return p;
}

struct FragmentGlsl : ::testing::Test {
    Offscreen canvas{W, H};
    void SetUp() override { ASSERT_TRUE(canvas.ok()); }
    void TearDown() override { glUseProgram(0); }
    std::vector<uint8_t> read()
    {
        std::vector<uint8_t> px(size_t(W) * H * 4);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        return px;
    }
    void clear() { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
    void both(GLuint prog, const std::function<void()> &draw, std::vector<uint8_t> &fixed,
              std::vector<uint8_t> &shaded)
    {
        clear();
        draw();
        fixed = read();
        clear();
        glUseProgram(prog);
        draw();
        glUseProgram(0);
        shaded = read();
    }
    static int lit(const std::vector<uint8_t> &img)
    {
        int n = 0;
        for (size_t i = 0; i < img.size(); i += 4) n += img[i] || img[i + 1] || img[i + 2];
        return n;
    }
};

void smooth_scene()
{
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex2f(3.3f, 2.7f);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(40.1f, 9.9f);
    glColor4f(0, 0, 1, 0.25f); glVertex2f(20.5f, 37.25f);
    glColor4f(1, 1, 0, 1); glVertex2f(40.1f, 9.9f);
    glColor4f(0, 1, 1, 1); glVertex2f(70.0f, 50.0f);
    glColor4f(1, 0, 1, 1); glVertex2f(20.5f, 37.25f);
    glEnd();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(60, 1, 0.2f, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glTexCoord2f(-0.5f, -0.5f); glVertex3f(-1.5f, -1.5f, 0);
    glColor3f(0, 1, 0); glTexCoord2f(1.5f, -0.5f); glVertex3f(1.5f, -1.5f, 0);
    glColor3f(0, 0, 1); glTexCoord2f(1.5f, 1.5f); glVertex3f(1.5f, 1.5f, 0);
    glColor3f(1, 1, 1); glTexCoord2f(-0.5f, 1.5f); glVertex3f(-1.5f, 1.5f, 0);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

TEST_F(FragmentGlsl, ColorPassThroughIsTheFixedFunctionImage)
{
    GLuint p = program("void main() { gl_FragColor = gl_Color; }");
    std::vector<uint8_t> fixed, shaded;
    both(p, smooth_scene, fixed, shaded);
    EXPECT_GT(lit(fixed), 1000);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    // lit, two-sided
    auto lit_scene = [] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        smooth_scene();
        glDisable(GL_LIGHTING);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    };
    both(p, lit_scene, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(FragmentGlsl, Texture2DIsReplaceTexturing)
{
    std::vector<uint8_t> t(16 * 16 * 4);
    for (int i = 0; i < 16 * 16; i++) {
        t[size_t(i) * 4 + 0] = uint8_t(i);
        t[size_t(i) * 4 + 1] = uint8_t(255 - i);
        t[size_t(i) * 4 + 2] = uint8_t((i * 37) & 255);
        t[size_t(i) * 4 + 3] = 255;
    }
    GLuint tex;
    glGenTextures(1, &tex);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint p = program("uniform sampler2D s;\n"
                       "void main() { gl_FragColor = texture2D(s, gl_TexCoord[1].st); }");
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "s"), 1);
    glUseProgram(0);
    auto draw = [] {
        // fixed function: unit 1 enabled, its coordinates from glMultiTexCoord
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glLoadIdentity();
        glTranslatef(0, 0, -2.5f);
        glRotatef(50, 1, 0.3f, 0);
        glBegin(GL_QUADS);
        glMultiTexCoord2f(GL_TEXTURE1, -0.5f, -0.5f); glVertex3f(-1.5f, -1.5f, 0);
        glMultiTexCoord2f(GL_TEXTURE1, 1.5f, -0.5f); glVertex3f(1.5f, -1.5f, 0);
        glMultiTexCoord2f(GL_TEXTURE1, 1.5f, 1.5f); glVertex3f(1.5f, 1.5f, 0);
        glMultiTexCoord2f(GL_TEXTURE1, -0.5f, 1.5f); glVertex3f(-1.5f, 1.5f, 0);
        glEnd();
        glPopMatrix();
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    };
    std::vector<uint8_t> fixed, shaded;
    clear();
    glEnable(GL_TEXTURE_2D);
    draw();
    glDisable(GL_TEXTURE_2D);
    fixed = read();
    clear();
    glUseProgram(p);
    draw();
    glUseProgram(0);
    shaded = read();
    EXPECT_GT(lit(fixed), 1000);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    glActiveTexture(GL_TEXTURE0);
    glDeleteTextures(1, &tex);
}

// Loops, a function, vector and matrix arithmetic, built-ins, discard and
// a varying from a vertex shader: the colour each pixel must have follows
// from the arithmetic.
TEST_F(FragmentGlsl, ManyInstructionShader)
{
    const char *vs = "varying vec2 pos;\n"
                     "void main() {\n"
                     "    pos = gl_Vertex.xy;\n"
                     "    gl_Position = ftransform();\n"
                     "}\n";
    const char *fs = "varying vec2 pos;\n"
                     "uniform float gain;\n"
                     "uniform vec3 tint[2];\n"
                     "float ramp(float x, int steps) {\n"
                     "    float acc = 0.0;\n"
                     "    for (int i = 0; i < steps; i++) {\n"
                     "        if (float(i) >= x) break;\n"
                     "        acc += 1.0;\n"
                     "    }\n"
                     "    return acc;\n"
                     "}\n"
                     "void main() {\n"
                     "    if (pos.x > 60.0) discard;\n"
                     "    float n = ramp(floor(pos.x), 64);\n"                    // = floor(x) for x < 64
                     "    float s = sin(pos.y * 0.37), c = cos(pos.y * 0.37);\n"
                     "    mat2 rot = mat2(c, s, -s, c);\n"
                     "    vec2 v = rot * vec2(3.0, 4.0);\n"                     // length 5
                     "    float one = (s * s + c * c);\n"
                     "    vec3 t = mix(tint[0], tint[1], step(32.0, pos.y));\n"
                     "    gl_FragColor = vec4(n / 64.0 * gain, length(v) / 5.0 * one * 0.5, t.b, 1.0);\n"
                     "}\n";
    GLuint p = program(fs, vs);
    glUseProgram(p);
    glUniform1f(glGetUniformLocation(p, "gain"), 1.0f);
    const float tint[6] = {0, 0, 0.25f, 0, 0, 0.75f};
    glUniform3fv(glGetUniformLocation(p, "tint"), 2, tint);
    glRectf(0, 0, W, H);
    glUseProgram(0);
    std::vector<uint8_t> img = read();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *px = &img[(size_t(y) * W + x) * 4];
            if (float(x) + 0.5f > 60.0f) {
                ASSERT_EQ(px[3], 0) << x << "," << y;
                continue;
            }
            ASSERT_EQ(px[0], (uint8_t)std::nearbyint(float(x) / 64.0f * 255.0f)) << x << "," << y;
            ASSERT_NEAR(px[1], 128, 1) << x << "," << y;
            ASSERT_EQ(px[2], y >= 32 ? 191 : 64) << x << "," << y;
        }
}

TEST_F(FragmentGlsl, FragCoordDiscardAndFragDepth)
{
    GLuint p = program("void main() {\n"
                       "    if (mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0) > 0.5) discard;\n"
                       "    gl_FragColor = vec4(gl_FragCoord.xy / 64.0, gl_FragCoord.z, 1.0);\n"
                       "    gl_FragDepth = 0.125;\n"
                       "}\n");
    glEnable(GL_DEPTH_TEST);
    glUseProgram(p);
    glRectf(0, 0, W, H);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
    std::vector<uint8_t> img = read();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *px = &img[(size_t(y) * W + x) * 4];
            if ((x + y) % 2) {
                ASSERT_EQ(px[3], 0);
                continue;
            }
            ASSERT_EQ(px[0], (uint8_t)std::nearbyint((float(x) + 0.5f) / 64.0f * 255.0f));
            ASSERT_EQ(px[1], (uint8_t)std::nearbyint((float(y) + 0.5f) / 64.0f * 255.0f));
            ASSERT_EQ(px[2], 128); // window z of z = 0
        }
    float z[2] = {0, 0};
    glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_NEAR(z[0], 0.125f, 1e-6);
    EXPECT_NEAR(z[1], 1.0f, 1e-6); // discarded: the cleared depth
}

} // namespace
