// Rectangle textures (ARB_texture_rectangle; GL 3.1's TEXTURE_RECTANGLE)
// on an OSMesa context of the internal library: the target's state and
// errors (level 0 only, no border, no mipmap filters, clamping wraps only,
// CLAMP_TO_EDGE / LINEAR initially), its proxy, the enable's priority
// (cube > rectangle > 3D > 2D > 1D), and sampling with unnormalized
// coordinates by fixed function and by sampler2DRect / texture2DRect[Proj]
// and shadow2DRect in a fragment shader.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "offscreen.h"

#ifndef GL_TEXTURE_RECTANGLE_ARB // the ARB_texture_rectangle registry values
#define GL_TEXTURE_RECTANGLE_ARB 0x84F5
#define GL_TEXTURE_BINDING_RECTANGLE_ARB 0x84F6
#define GL_PROXY_TEXTURE_RECTANGLE_ARB 0x84F7
#define GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB 0x84F8
#endif

namespace {

constexpr int W = 8, H = 4;   // the canvas
constexpr int TW = 5, TH = 3; // the texture: NPOT, texel (i, j) = (40 i, 80 j, 200, 255)

struct Rect : ::testing::Test {
    Offscreen canvas{W, H};
    GLuint tex = 0;
    void SetUp() override
    {
        ASSERT_TRUE(canvas.ok());
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_RECTANGLE_ARB, tex);
        std::vector<uint8_t> px(4 * TW * TH);
        for (int j = 0; j < TH; j++)
            for (int i = 0; i < TW; i++) {
                uint8_t *p = &px[4 * (j * TW + i)];
                p[0] = uint8_t(40 * i), p[1] = uint8_t(80 * j), p[2] = 200, p[3] = 255;
            }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        ASSERT_EQ(glGetError(), GL_NO_ERROR);
    }
    // A quad over the canvas's pixel (x, 0) with texture coordinate (s, t).
    void point(int x, float s, float t, float q = 1.0f)
    {
        glBegin(GL_QUADS);
        glTexCoord4f(s * q, t * q, 0, q);
        glVertex2i(x, 0); glVertex2i(x + 1, 0); glVertex2i(x + 1, 1); glVertex2i(x, 1);
        glEnd();
    }
    const uint8_t *px(int x)
    {
        glFinish();
        return canvas.at(x, 0);
    }
};

TEST_F(Rect, StateAndInitialValues)
{
    GLint v = -1;
    glGetIntegerv(GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB, &v);
    GLint max2d = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max2d);
    EXPECT_EQ(v, max2d);
    glGetIntegerv(GL_TEXTURE_BINDING_RECTANGLE_ARB, &v);
    EXPECT_EQ(GLuint(v), tex);
    EXPECT_TRUE(strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_texture_rectangle") != nullptr);
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, t2);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, &v);
    EXPECT_EQ(v, GL_CLAMP_TO_EDGE);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, &v);
    EXPECT_EQ(v, GL_CLAMP_TO_EDGE);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_EQ(v, GL_LINEAR);
    // A 2D texture keeps its own initial values.
    glBindTexture(GL_TEXTURE_2D, t2 + 1);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
    EXPECT_EQ(v, GL_REPEAT);
    // The enable, as glIsEnabled and glGet report it.
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
    GLboolean b = GL_FALSE;
    glGetBooleanv(GL_TEXTURE_RECTANGLE_ARB, &b);
    EXPECT_TRUE(b);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    // An object first bound to the rectangle target is not a 2D texture.
    glBindTexture(GL_TEXTURE_2D, tex);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(Rect, Errors)
{
    uint8_t texel[4 * 16] = {};
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glCopyTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA, 0, 0, 2, 2, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 1, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texel);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    const GLenum bad_min[] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                              GL_LINEAR_MIPMAP_LINEAR};
    for (GLenum f : bad_min) {
        glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GLint(f));
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << f;
    }
    for (GLenum pname : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T})
        for (GLenum w : {GL_REPEAT, GL_MIRRORED_REPEAT}) {
            glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, pname, GLint(w));
            EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << pname << " " << w;
        }
    for (GLenum w : {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER}) {
        glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GLint(w));
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << w;
    }
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_BASE_LEVEL, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_EQ(v, GL_NEAREST);
    glGenerateMipmapEXT(GL_TEXTURE_RECTANGLE_ARB);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(Rect, NpotImageProxyAndQueries)
{
    GLint v = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, TW);
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_HEIGHT, &v);
    EXPECT_EQ(v, TH);
    uint8_t back[4 * TW * TH];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(back[4 * (2 * TW + 3) + 0], 120);
    EXPECT_EQ(back[4 * (2 * TW + 3) + 1], 160);
    uint8_t one[4] = {1, 2, 3, 4};
    glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 4, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(memcmp(&back[4 * (2 * TW + 4)], one, 4), 0);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 300, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 300);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 1 << 20, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Rect, FixedFunctionUnnormalizedCoordinatesAndPriority)
{
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    point(0, 0.5f, 0.5f);   // texel (0, 0)
    point(1, 3.5f, 2.5f);   // texel (3, 2)
    point(2, 4.9f, 1.2f);   // texel (4, 1)
    point(3, 9.0f, -3.0f);  // clamped to the edge: texel (4, 0)
    point(4, 1.5f, 1.5f, 4.0f); // projective: s/q, t/q = texel (1, 1)
    const int want[5][2] = {{0, 0}, {120, 160}, {160, 80}, {160, 0}, {40, 80}};
    for (int x = 0; x < 5; x++) {
        EXPECT_EQ(px(x)[0], want[x][0]) << x;
        EXPECT_EQ(px(x)[1], want[x][1]) << x;
        EXPECT_EQ(px(x)[2], 200) << x;
    }
    // Rectangle wins over 2D (and 3D): a red 2D texture does not show.
    uint8_t red[4] = {255, 0, 0, 255};
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    point(5, 3.5f, 2.5f);
    EXPECT_EQ(px(5)[0], 120);
    glDisable(GL_TEXTURE_RECTANGLE_ARB);
    point(6, 3.5f, 2.5f);
    EXPECT_EQ(px(6)[0], 255);
    EXPECT_EQ(px(6)[2], 0);
}

TEST_F(Rect, FixedFunctionLinear)
{
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    point(0, 2.0f, 0.5f); // halfway between texels 1 and 2: red 60
    EXPECT_NEAR(px(0)[0], 60, 1);
    EXPECT_EQ(px(0)[1], 0);
}

GLuint compile(GLenum type, const char *src)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    char log[1024] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log << src;
    return s;
}

GLuint program(const char *fs)
{
    static const char *vs = "void main() { gl_Position = ftransform(); gl_TexCoord[0] = gl_MultiTexCoord0; }\n";
    GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, vs));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    EXPECT_TRUE(ok);
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "s"), 0);
    return p;
}

TEST_F(Rect, ShaderTexture2DRectAndProj)
{
    program("#extension GL_ARB_texture_rectangle : enable\n"
            "uniform sampler2DRect s;\n"
            "void main() { gl_FragColor = texture2DRect(s, gl_TexCoord[0].xy); }\n");
    point(0, 3.5f, 2.5f);
    EXPECT_EQ(px(0)[0], 120);
    EXPECT_EQ(px(0)[1], 160);
    EXPECT_EQ(px(0)[3], 255); // not the (0, 0, 0, 1) of a missing target
    program("#extension GL_ARB_texture_rectangle : enable\n"
            "uniform sampler2DRect s;\n"
            "void main() { gl_FragColor = texture2DRectProj(s, gl_TexCoord[0]); }\n");
    point(1, 1.5f, 1.5f, 2.0f);
    EXPECT_EQ(px(1)[0], 40);
    EXPECT_EQ(px(1)[1], 80);
    program("#extension GL_ARB_texture_rectangle : enable\n"
            "uniform sampler2DRect s;\n"
            "void main() { gl_FragColor = texture2DRectProj(s, gl_TexCoord[0].xyw); }\n");
    point(2, 4.5f, 0.5f, 2.0f);
    EXPECT_EQ(px(2)[0], 160);
    EXPECT_EQ(px(2)[1], 0);
    glUseProgram(0);
}

TEST_F(Rect, ShaderShadow2DRect)
{
    // A depth rectangle texture: depth i / 4 in column i.
    float depth[TW * TH];
    for (int j = 0; j < TH; j++)
        for (int i = 0; i < TW; i++) depth[j * TW + i] = float(i) / 4.0f;
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT24, TW, TH, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    program("#extension GL_ARB_texture_rectangle : enable\n"
            "uniform sampler2DRectShadow s;\n"
            "void main() { gl_FragColor = shadow2DRect(s, vec3(gl_TexCoord[0].xy, 0.6)); }\n");
    point(0, 1.5f, 1.5f); // depth 0.25: 0.6 <= 0.25 fails
    point(1, 3.5f, 1.5f); // depth 0.75: passes
    EXPECT_EQ(px(0)[0], 0);
    EXPECT_EQ(px(1)[0], 255);
    glUseProgram(0);
}

} // namespace
