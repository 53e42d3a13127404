// GLSL built-in functions (GLSL 1.20 §8, glsl/lower_builtin*.c) through the
// whole GL path: glShaderSource/glCompileShader/glLinkProgram/glUseProgram,
// the vertex and fragment pipelines and the texture callback
// (texture/shader_sample.c), compared with fixed function drawing the
// same thing: ftransform() gives fixed function's positions bit for bit
// (so depth and coverage are identical and GL_EQUAL depth passes
// everywhere), texture2D/texture2DProj read what fixed-function
// GL_REPLACE texturing reads, dFdx/dFdy of gl_FragCoord are one pixel.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "offscreen.h"

namespace {

constexpr int W = 64, H = 64;

GLuint shader(GLenum type, const std::string &src)
{
    GLuint s = glCreateShader(type);
    const char *p = src.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    char log[2048] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log << "\n" << src;
    return s;
}

GLuint program(const std::string &vs, const std::string &fs)
{
    GLuint p = glCreateProgram();
    if (!vs.empty()) glAttachShader(p, shader(GL_VERTEX_SHADER, vs));
    if (!fs.empty()) glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    char log[2048] = "";
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return p;
}

struct Frame {
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
};

Frame read_frame()
{
    Frame f{std::vector<uint8_t>(size_t(W) * H * 4), std::vector<uint32_t>(size_t(W) * H)};
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, f.color.data());
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f.depth.data());
    return f;
}

struct BuiltinPipeline : ::testing::Test {
    Offscreen canvas{W, H};
    void SetUp() override
    {
        ASSERT_TRUE(canvas.ok());
        glEnable(GL_DEPTH_TEST);
    }
    void TearDown() override { glUseProgram(0); }
    void clear() { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
};

// Smooth-shaded triangles in perspective, some through the near plane (so
// they are clipped), some with w != 1, in immediate mode and an array.
void perspective_scene()
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.13f, -0.21f, -3.0f);
    glRotatef(23.0f, 0.3f, 1.0f, 0.2f);
    glScalef(1.1f, 0.9f, 1.3f);
    Rng r(5);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 24; t++)
        for (int v = 0; v < 3; v++) {
            glColor3f(r.next(), r.next(), r.next());
            float w = v == 2 && t % 3 == 0 ? 0.5f + r.next() : 1.0f;
            glVertex4f((r.next() * 4 - 2) * w, (r.next() * 4 - 2) * w, (r.next() * 5 - 2.5f) * w, w);
        }
    glEnd();
    std::vector<float> xyz;
    for (int i = 0; i < 3 * 24; i++) xyz.push_back(r.next() * 3 - 1.5f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    glColor3f(0.2f, 0.7f, 0.4f);
    glDrawArrays(GL_TRIANGLES, 0, 24);
    glDisableClientState(GL_VERTEX_ARRAY);
}

// (the colour swizzled, so the picture shows that the program ran)
const char *ftransform_vs = "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color.brga; }\n";
const char *color_fs = "void main() { gl_FragColor = gl_Color; }\n";

TEST_F(BuiltinPipeline, FtransformIsFixedFunctionsPositionBitForBit)
{
    clear();
    perspective_scene();
    Frame fixed = read_frame();
    GLint fixed_raster[4];
    glRasterPos4f(0.3f, -0.7f, 0.25f, 1.5f);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION, fixed_raster);
    GLfloat fixed_rasterf[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, fixed_rasterf);

    GLuint p = program(ftransform_vs, color_fs);
    glUseProgram(p);
    clear();
    perspective_scene();
    Frame shaded = read_frame();
    GLfloat shaded_rasterf[4];
    glRasterPos4f(0.3f, -0.7f, 0.25f, 1.5f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, shaded_rasterf);

    int covered = 0, depth_diff = 0, color_diff = 0, swizzled = 0;
    for (size_t i = 0; i < fixed.depth.size(); i++) {
        covered += fixed.depth[i] != 0xffffffffu;
        depth_diff += fixed.depth[i] != shaded.depth[i];
        const uint8_t *fc = &fixed.color[4 * i], *sc = &shaded.color[4 * i];
        color_diff += !(sc[0] == fc[2] && sc[1] == fc[0] && sc[2] == fc[1] && sc[3] == fc[3]);
        swizzled += fc[0] != fc[2];
    }
    EXPECT_GT(covered, W * H / 4);
    EXPECT_EQ(depth_diff, 0);
    EXPECT_EQ(color_diff, 0);
    EXPECT_GT(swizzled, covered / 2);
    for (int c = 0; c < 4; c++) EXPECT_EQ(std::memcmp(&fixed_rasterf[c], &shaded_rasterf[c], 4), 0) << c;

    // the invariance piglit checks: a second pass with GL_EQUAL passes
    // wherever the first pass wrote, with either order of the two paths
    glUseProgram(0);
    clear();
    perspective_scene();
    glDepthFunc(GL_EQUAL);
    glUseProgram(program(ftransform_vs, "void main() { gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }\n"));
    perspective_scene();
    glDepthFunc(GL_LESS);
    Frame equal = read_frame();
    int not_replaced = 0;
    for (size_t i = 0; i < equal.depth.size(); i++)
        if (equal.depth[i] != 0xffffffffu)
            not_replaced += !(equal.color[4 * i] == 255 && equal.color[4 * i + 1] == 0 && equal.color[4 * i + 2] == 255);
    EXPECT_EQ(not_replaced, 0);
}

// An 8x8 RGBA texture of distinct texels, nearest filtering, no mipmaps.
GLuint texels_texture()
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    std::vector<uint8_t> px(8 * 8 * 4);
    for (int i = 0; i < 64; i++) {
        px[4 * i] = uint8_t(i * 4), px[4 * i + 1] = uint8_t(255 - i * 3), px[4 * i + 2] = uint8_t((i * 37) & 255);
        px[4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

// A quad in window coordinates with texture coordinates (s, t, 0, q) per
// corner (q != 1: a projective lookup).
void textured_quad(const float q[4])
{
    const float xy[4][2] = {{3, 5}, {61, 2}, {58, 60}, {6, 57}}, st[4][2] = {{-0.3f, 0.1f}, {1.7f, -0.2f},
                                                                             {1.4f, 1.9f}, {0.2f, 1.2f}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glTexCoord4f(st[i][0] * q[i], st[i][1] * q[i], 0.0f, q[i]);
        glVertex2f(xy[i][0], xy[i][1]);
    }
    glEnd();
}

const char *texcoord_vs =
    "void main() { gl_Position = ftransform(); gl_TexCoord[0] = gl_MultiTexCoord0; }\n";

// texture2D and both texture2DProj forms against GL_REPLACE texturing:
// the same texel at every pixel (the fragment stage interpolates s, t, q as
// fixed function does, and both divide by q once).
TEST_F(BuiltinPipeline, TextureLookupsReadWhatFixedFunctionTexturingReads)
{
    glDisable(GL_DEPTH_TEST);
    GLuint tex = texels_texture();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    const float flat[4] = {1, 1, 1, 1}, proj[4] = {1.0f, 2.5f, 0.7f, 1.8f};
    struct {
        const char *fs;
        const float *q;
    } cases[] = {
        {"uniform sampler2D s; void main() { gl_FragColor = texture2D(s, gl_TexCoord[0].xy); }\n", flat},
        {"uniform sampler2D s; void main() { gl_FragColor = texture2DProj(s, gl_TexCoord[0]); }\n", proj},
        {"uniform sampler2D s; void main() { gl_FragColor = texture2DProj(s, gl_TexCoord[0].xyw); }\n", proj},
        {"uniform sampler2D s; void main() { gl_FragColor = texture2D(s, gl_TexCoord[0].xy / gl_TexCoord[0].w, 0.0); }\n",
         proj},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(c.fs);
        glUseProgram(0);
        glEnable(GL_TEXTURE_2D);
        clear();
        textured_quad(c.q);
        Frame fixed = read_frame();
        glDisable(GL_TEXTURE_2D); // a program's lookups do not need the enable
        GLuint p = program(texcoord_vs, c.fs);
        glUseProgram(p);
        glUniform1i(glGetUniformLocation(p, "s"), 0);
        clear();
        textured_quad(c.q);
        Frame shaded = read_frame();
        int covered = 0, differ = 0;
        for (size_t i = 0; i < size_t(W) * H; i++) {
            covered += fixed.color[4 * i + 3] != 0;
            differ += std::memcmp(&fixed.color[4 * i], &shaded.color[4 * i], 4) != 0;
        }
        EXPECT_GT(covered, W * H / 2);
        EXPECT_EQ(differ, 0) << differ << " of " << covered << " pixels differ";
    }
    glDeleteTextures(1, &tex);
}

// shadow2D / shadow2DProj: the reference is r (r/q), compared as the
// texture object's GL_TEXTURE_COMPARE_MODE/FUNC say, as fixed function
// compares texture coordinate r (GL 2.1 §3.8.14).
TEST_F(BuiltinPipeline, ShadowLookupsCompareAsFixedFunction)
{
    glDisable(GL_DEPTH_TEST);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    std::vector<float> depth(16 * 16);
    for (int i = 0; i < 256; i++) depth[i] = float((i * 53) % 256) / 255.0f;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    // r runs from 0 to 1 across the quad, so both outcomes occur
    auto quad = [](float q) {
        const float xy[4][2] = {{2, 2}, {62, 2}, {62, 62}, {2, 62}}, str[4][3] = {{0, 0, 0.0f}, {1, 0, 0.5f},
                                                                                   {1, 1, 1.0f}, {0, 1, 0.5f}};
        glBegin(GL_QUADS);
        for (int i = 0; i < 4; i++) {
            glTexCoord4f(str[i][0] * q, str[i][1] * q, str[i][2] * q, q);
            glVertex2f(xy[i][0], xy[i][1]);
        }
        glEnd();
    };
    struct {
        const char *fs;
        float q;
    } cases[] = {
        {"uniform sampler2DShadow s; void main() { gl_FragColor = shadow2D(s, gl_TexCoord[0].xyz); }\n", 1.0f},
        {"uniform sampler2DShadow s; void main() { gl_FragColor = shadow2DProj(s, gl_TexCoord[0]); }\n", 2.0f},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(c.fs);
        glUseProgram(0);
        glEnable(GL_TEXTURE_2D);
        clear();
        quad(c.q);
        Frame fixed = read_frame();
        glDisable(GL_TEXTURE_2D);
        GLuint p = program(texcoord_vs, c.fs);
        glUseProgram(p);
        glUniform1i(glGetUniformLocation(p, "s"), 0);
        clear();
        quad(c.q);
        Frame shaded = read_frame();
        int covered = 0, lit = 0, differ = 0;
        for (size_t i = 0; i < size_t(W) * H; i++) {
            covered += fixed.color[4 * i + 3] != 0;
            lit += fixed.color[4 * i] == 255;
            differ += std::memcmp(&fixed.color[4 * i], &shaded.color[4 * i], 4) != 0;
        }
        EXPECT_GT(lit, covered / 5);
        EXPECT_LT(lit, covered * 4 / 5);
        EXPECT_EQ(differ, 0) << differ << " of " << covered << " pixels differ";
    }
    glDeleteTextures(1, &tex);
}

// §8.8 in the pipeline: gl_FragCoord grows by one pixel per pixel.
TEST_F(BuiltinPipeline, DerivativesOfFragCoordAreOnePixel)
{
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program("", "void main() { gl_FragColor = vec4(dFdx(gl_FragCoord.x), dFdy(gl_FragCoord.y) - 1.0,"
                             " abs(dFdx(gl_FragCoord.y)) + abs(dFdy(gl_FragCoord.x)),"
                             " fwidth(gl_FragCoord.y)); }\n"));
    clear();
    glColor4f(0.0f, 0.0f, 1.0f, 0.5f); // what fixed function would draw
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 1);
    glVertex2f(63, 4);
    glVertex2f(20, 62);
    glEnd();
    Frame f = read_frame();
    int covered = 0, wrong = 0;
    for (size_t i = 0; i < size_t(W) * H; i++) {
        if (!f.color[4 * i + 3]) continue;
        covered++;
        wrong += !(f.color[4 * i] == 255 && f.color[4 * i + 1] == 0 && f.color[4 * i + 2] == 0 &&
                   f.color[4 * i + 3] == 255);
    }
    EXPECT_GT(covered, 1000);
    EXPECT_EQ(wrong, 0);
}

} // namespace
