// Cube map textures (GL 1.3, ARB_texture_cube_map; GL 2.1 spec 3.8.6,
// 3.8.10) and depth textures with shadow comparison (GL 1.4,
// ARB_depth_texture / ARB_shadow / EXT_shadow_funcs; 3.8.1, 3.8.14): state,
// errors, proxies, completeness, and sampling through the hidden
// sgl_texture_shade on a hand-made fragment batch.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
extern "C" {
#include "state/context.h"
#include "texture/texture.h"
}

namespace {
const GLenum kFaces[6] = {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
                          GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                          GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};

class TexCD : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;
    void SetUp() override
    {
        ctx = sgl_context_create();
        sgl_set_current_context(ctx);
    }
    void TearDown() override { sgl_context_destroy(ctx); }
    GLenum err() { return glGetError(); }
    // Shade one white fragment at (s, t, r, 1) with zero derivatives; false
    // if the unit is not active (disabled or incomplete texture).
    bool shade(float s, float t, float r, float out[4])
    {
        sgl_frag_batch *b = &ctx->frag_batch;
        b->n = 1;
        for (int k = 0; k < 4; k++) b->color[0][k] = 1.0f;
        b->tex[0][0][0] = s;
        b->tex[0][0][1] = t;
        b->tex[0][0][2] = r;
        b->tex[0][0][3] = 1;
        for (int k = 0; k < 8; k++) b->tex_deriv[0][0][k] = 0;
        unsigned units = sgl_texture_active_units(ctx);
        if (units != 1u) return false;
        sgl_texture_shade(ctx, b, units);
        for (int k = 0; k < 4; k++) out[k] = b->color[0][k];
        return true;
    }
    // A cube map whose face f is n x n of colour face_colour(f), texel (0,0)
    // of each face marked with blue 255.
    GLuint cube(int n, int skip_face = -1, int odd_face = -1)
    {
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_CUBE_MAP, t);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        std::vector<unsigned char> px(4 * 64 * 64);
        for (int f = 0; f < 6; f++) {
            if (f == skip_face) continue;
            int m = f == odd_face ? n / 2 : n;
            for (int i = 0; i < m * m; i++) {
                px[4 * i] = (unsigned char)(40 * f);
                px[4 * i + 1] = (unsigned char)(i * 8);
                px[4 * i + 2] = i == 0 ? 255 : 0;
                px[4 * i + 3] = 255;
            }
            glTexImage2D(kFaces[f], 0, GL_RGBA, m, m, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        }
        return t;
    }
    GLuint depth2d(int w, int h, const float *z, GLint internal = GL_DEPTH_COMPONENT24)
    {
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glEnable(GL_TEXTURE_2D);
        return t;
    }
};
} // namespace

// ---------------------------------------------------------------- cube maps

TEST_F(TexCD, CubeState)
{
    GLint v = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v);
    EXPECT_EQ(v, SGL_MAX_CUBE_TEXTURE_SIZE);
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_CUBE_MAP));
    glEnable(GL_TEXTURE_CUBE_MAP);
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_CUBE_MAP));
    glActiveTexture(GL_TEXTURE1);
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_CUBE_MAP)); // per unit
    glActiveTexture(GL_TEXTURE0);
    GLuint t[2];
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
    EXPECT_EQ(v, (GLint)t[0]);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &v);
    EXPECT_EQ(v, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &v);
    EXPECT_EQ(v, GL_CLAMP_TO_EDGE);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    // An object is a cube map from its first binding on (3.8.12).
    glBindTexture(GL_TEXTURE_2D, t[0]);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[1]);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    // Deleting a bound cube map reverts the binding to 0.
    glDeleteTextures(1, &t[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
    EXPECT_EQ(v, 0);
}

TEST_F(TexCD, CubeErrors)
{
    unsigned char px[4 * 16] = {0};
    // GL_TEXTURE_CUBE_MAP itself is not an image target (3.8.1).
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexImage1D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexImage3D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    // Faces are square (3.8.6).
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, 0, 0, 4, 2, 0);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    // Depth textures are 1D/2D only (3.8.1).
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    // Parameters go to GL_TEXTURE_CUBE_MAP, level queries to a face.
    glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    // A face without an image cannot be updated.
    glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    // No change on error: the faces still have no image.
    for (GLenum f : kFaces) {
        glGetTexLevelParameteriv(f, 0, GL_TEXTURE_WIDTH, &v);
        EXPECT_EQ(v, 0);
    }
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexCD, CubeProxy)
{
    GLint v = -1;
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 64);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    EXPECT_EQ(v, GL_RGBA);
    // The proxy is not the bound cube map.
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 0);
    const int too_big = SGL_MAX_CUBE_TEXTURE_SIZE * 2;
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, too_big, too_big, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR); // a proxy reports, it does not fail (3.8.11)
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 0);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, too_big, too_big, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
}

TEST_F(TexCD, CubeCompleteness)
{
    float c[4];
    glEnable(GL_TEXTURE_CUBE_MAP);
    cube(4, /*skip_face=*/3);
    EXPECT_FALSE(shade(1, 0, 0, c)) << "five faces are not cube complete";
    cube(4, -1, /*odd_face=*/5);
    EXPECT_FALSE(shade(1, 0, 0, c)) << "faces of different sizes";
    GLuint t = cube(4);
    EXPECT_TRUE(shade(1, 0, 0, c));
    // Different internal formats of the faces: not cube complete.
    unsigned char px[4 * 16] = {0};
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_FALSE(shade(1, 0, 0, c));
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_TRUE(shade(1, 0, 0, c));
    // Mipmapping needs every face's levels (cube mipmap complete).
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    EXPECT_FALSE(shade(1, 0, 0, c));
    for (int f = 0; f < 6; f++) {
        glTexImage2D(kFaces[f], 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        if (f < 5) glTexImage2D(kFaces[f], 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    }
    EXPECT_FALSE(shade(1, 0, 0, c)) << "-Z lacks level 2";
    glTexImage2D(kFaces[5], 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_TRUE(shade(1, 0, 0, c));
    // GL_GENERATE_MIPMAP fills each face's levels from its base image.
    GLuint g;
    glGenTextures(1, &g);
    glBindTexture(GL_TEXTURE_CUBE_MAP, g);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    for (int f = 0; f < 6; f++) {
        EXPECT_FALSE(shade(1, 0, 0, c));
        for (int i = 0; i < 16; i++) {
            px[4 * i] = (unsigned char)(40 * f);
            px[4 * i + 1] = px[4 * i + 2] = 0;
            px[4 * i + 3] = 255;
        }
        glTexImage2D(kFaces[f], 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    }
    EXPECT_TRUE(shade(1, 0, 0, c));
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 2, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 1);
    unsigned char back[4];
    glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 2, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(back[0], 160); // face 4's colour, not another face's
    (void)t;
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexCD, CubeFaceSelection)
{
    cube(2);
    glEnable(GL_TEXTURE_CUBE_MAP);
    float c[4];
    // Major axis -> face (red = 40 * face).
    const float dirs[6][3] = {{1, 0.2f, -0.3f}, {-1, 0.3f, 0.2f}, {0.2f, 1, -0.3f},
                              {0.3f, -1, 0.2f}, {-0.2f, 0.3f, 1}, {0.3f, 0.2f, -1}};
    for (int f = 0; f < 6; f++) {
        ASSERT_TRUE(shade(dirs[f][0], dirs[f][1], dirs[f][2], c));
        EXPECT_NEAR(c[0], 40.0f * f / 255.0f, 1e-4) << "face " << f;
    }
    // (s, t) from table 3.19: texel (i, j) of a 2x2 face has green 8*(2j+i),
    // texel (0, 0) blue. +X: sc = -rz, tc = -ry.
    ASSERT_TRUE(shade(1, 0.5f, 0.5f, c)); // s = t = 0.25
    EXPECT_NEAR(c[0], 0.0f, 1e-4);
    EXPECT_NEAR(c[2], 1.0f, 1e-4);
    ASSERT_TRUE(shade(1, 0.5f, -0.5f, c)); // s = 0.75, t = 0.25: texel (1, 0)
    EXPECT_NEAR(c[1], 8 / 255.0f, 1e-4);
    ASSERT_TRUE(shade(1, -0.5f, 0.5f, c)); // s = 0.25, t = 0.75: texel (0, 1)
    EXPECT_NEAR(c[1], 16 / 255.0f, 1e-4);
    // -X: sc = +rz, tc = -ry.
    ASSERT_TRUE(shade(-1, -0.5f, 0.5f, c)); // s = 0.75, t = 0.75: texel (1, 1)
    EXPECT_NEAR(c[0], 40 / 255.0f, 1e-4);
    EXPECT_NEAR(c[1], 24 / 255.0f, 1e-4);
    // +Y: sc = +rx, tc = +rz.
    ASSERT_TRUE(shade(0.5f, 1, -0.5f, c)); // s = 0.75, t = 0.25
    EXPECT_NEAR(c[1], 8 / 255.0f, 1e-4);
    // -Y: sc = +rx, tc = -rz.
    ASSERT_TRUE(shade(-0.5f, -1, -0.5f, c)); // s = 0.25, t = 0.75
    EXPECT_NEAR(c[1], 16 / 255.0f, 1e-4);
    // +Z: sc = +rx, tc = -ry.
    ASSERT_TRUE(shade(0.5f, -0.5f, 1, c)); // s = t = 0.75
    EXPECT_NEAR(c[1], 24 / 255.0f, 1e-4);
    // -Z: sc = -rx, tc = -ry.
    ASSERT_TRUE(shade(0.5f, 0.5f, -1, c)); // s = t = 0.25
    EXPECT_NEAR(c[2], 1.0f, 1e-4);
    // The direction's length does not matter.
    ASSERT_TRUE(shade(5, -2.5f, 2.5f, c));
    EXPECT_NEAR(c[1], 16 / 255.0f, 1e-4);
}

TEST_F(TexCD, CubeTargetPrecedence)
{
    float c[4];
    // A complete 2D texture of a different colour.
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    const unsigned char white[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_3D);
    glEnable(GL_TEXTURE_CUBE_MAP);
    // 3.8.15: the cube map wins; it is incomplete, so the unit is off
    // (it does not fall back to the 2D texture).
    EXPECT_FALSE(shade(1, 0, 0, c));
    cube(2);
    ASSERT_TRUE(shade(-1, 0, 0, c));
    EXPECT_NEAR(c[0], 40 / 255.0f, 1e-4);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_3D);
    ASSERT_TRUE(shade(0, 0, 0, c));
    EXPECT_NEAR(c[0], 1.0f, 1e-4);
}

TEST_F(TexCD, CubeImageRoundTrip)
{
    cube(4);
    unsigned char back[4 * 16];
    for (int f = 0; f < 6; f++) {
        glGetTexImage(kFaces[f], 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        EXPECT_EQ(back[0], 40 * f);
        EXPECT_EQ(back[4 * 5 + 1], 40);
        GLint v;
        glGetTexLevelParameteriv(kFaces[f], 0, GL_TEXTURE_HEIGHT, &v);
        EXPECT_EQ(v, 4);
    }
    const unsigned char red[4] = {255, 0, 0, 255};
    glTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(back[4 * 15], 255);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(back[4 * 15], 80);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexCD, ReflectionAndNormalMapTexgen)
{
    // 2.11.4: reflection map r = u - 2 n (n . u), u the unit eye vector.
    for (GLenum c : {GL_S, GL_T, GL_R}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    EXPECT_TRUE(sgl_texgen_needs_normal(ctx, 0));
    const float obj[4] = {0, 0, 0, 1};
    const float eye[4] = {0, 0, -2, 1};
    const float n[3] = {0, 0.6f, 0.8f};
    float tc[4] = {9, 9, 9, 1};
    sgl_texgen_vertex(ctx, 0, obj, eye, n, tc);
    // u = (0,0,-1), n.u = -0.8: r = (0, 0.96, -1 + 1.28)
    EXPECT_NEAR(tc[0], 0.0f, 1e-6);
    EXPECT_NEAR(tc[1], 0.96f, 1e-6);
    EXPECT_NEAR(tc[2], 0.28f, 1e-6);
    EXPECT_EQ(tc[3], 1.0f);
    for (GLenum c : {GL_S, GL_T, GL_R}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    sgl_texgen_vertex(ctx, 0, obj, eye, n, tc);
    EXPECT_EQ(tc[0], 0.0f);
    EXPECT_EQ(tc[1], 0.6f);
    EXPECT_EQ(tc[2], 0.8f);
    GLint v;
    glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &v);
    EXPECT_EQ(v, GL_NORMAL_MAP);
}

// ----------------------------------------------------------- depth textures

TEST_F(TexCD, DepthState)
{
    GLint v = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
    EXPECT_EQ(v, GL_LUMINANCE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v);
    EXPECT_EQ(v, GL_NONE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &v);
    EXPECT_EQ(v, GL_LEQUAL);
    const float z[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    depth2d(2, 2, z, GL_DEPTH_COMPONENT16);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    EXPECT_EQ(v, 16);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    EXPECT_EQ(v, GL_DEPTH_COMPONENT16);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v);
    EXPECT_EQ(v, 0);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE, &v);
    EXPECT_EQ(v, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_DEPTH_COMPONENT32, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    EXPECT_EQ(v, 32);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    EXPECT_EQ(v, 24);
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    EXPECT_EQ(v, 0);
    for (GLenum m : {GL_INTENSITY, GL_ALPHA, GL_LUMINANCE}) {
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)m);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
        EXPECT_EQ(v, (GLint)m);
    }
    for (GLenum f = GL_NEVER; f <= GL_ALWAYS; f++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)f);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &v);
        EXPECT_EQ(v, (GLint)f);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v);
    EXPECT_EQ(v, GL_COMPARE_R_TO_TEXTURE);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexCD, DepthErrors)
{
    const float z[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_FLOAT, z);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION); // depth internal format, colour data
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION); // and the reverse
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_DEPTH_COMPONENT, GL_BITMAP, z);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 0); // nothing changed
    depth2d(2, 2, z);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    unsigned char rgba[16];
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_R_TO_TEXTURE);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &v);
    EXPECT_EQ(v, GL_LEQUAL);
    // A colour texture does not take depth data, nor give it.
    GLuint c;
    glGenTextures(1, &c);
    glBindTexture(GL_TEXTURE_2D, c);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    float back[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    // Copying into a depth texture needs a depth buffer (this context has
    // no framebuffer at all).
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
}

TEST_F(TexCD, DepthUploadAndReadBack)
{
    const float z[4] = {0.0f, 0.25f, 0.6f, 1.0f};
    depth2d(2, 2, z, GL_DEPTH_COMPONENT24);
    float back[4] = {-1, -1, -1, -1};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    for (int i = 0; i < 4; i++) EXPECT_NEAR(back[i], z[i], 2.0 / (1 << 24)) << i;
    // 16 bits keep 16 bits: 0.6 -> round(0.6 * 65535) / 65535.
    depth2d(2, 2, z, GL_DEPTH_COMPONENT16);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    EXPECT_FLOAT_EQ(back[2], 39321.0f / 65535.0f);
    GLushort us[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    EXPECT_EQ(us[0], 0);
    EXPECT_EQ(us[1], 16384);
    EXPECT_EQ(us[3], 65535);
    // Integer data is normalised (table 3.6) and sub-images replace texels.
    const GLuint half = 0x80000000u;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &half);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    EXPECT_NEAR(back[3], 0.5f, 1.0 / 65535);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexCD, DepthTextureModes)
{
    const float z[1] = {0.25f};
    depth2d(1, 1, z, GL_DEPTH_COMPONENT32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    float c[4];
    ASSERT_TRUE(shade(0.5f, 0.5f, 0, c));
    EXPECT_FLOAT_EQ(c[0], 0.25f); // LUMINANCE: (d, d, d, 1); REPLACE keeps alpha
    EXPECT_FLOAT_EQ(c[2], 0.25f);
    EXPECT_FLOAT_EQ(c[3], 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    ASSERT_TRUE(shade(0.5f, 0.5f, 0, c));
    EXPECT_FLOAT_EQ(c[1], 0.25f);
    EXPECT_FLOAT_EQ(c[3], 0.25f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    ASSERT_TRUE(shade(0.5f, 0.5f, 0, c));
    EXPECT_FLOAT_EQ(c[0], 1.0f); // REPLACE of an ALPHA texture keeps the colour
    EXPECT_FLOAT_EQ(c[3], 0.25f);
}

TEST_F(TexCD, ShadowCompareNearest)
{
    const float z[1] = {0.5f};
    depth2d(1, 1, z, GL_DEPTH_COMPONENT32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    float c[4];
    struct Case {
        GLenum func;
        float below, equal, above; // results for r = 0.4, 0.5, 0.6 against 0.5
    } cases[] = {{GL_LEQUAL, 1, 1, 0}, {GL_GEQUAL, 0, 1, 1}, {GL_LESS, 1, 0, 0},  {GL_GREATER, 0, 0, 1},
                 {GL_EQUAL, 0, 1, 0},  {GL_NOTEQUAL, 1, 0, 1}, {GL_ALWAYS, 1, 1, 1}, {GL_NEVER, 0, 0, 0}};
    for (const Case &k : cases) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)k.func);
        ASSERT_TRUE(shade(0.5f, 0.5f, 0.4f, c));
        EXPECT_EQ(c[0], k.below) << std::hex << k.func;
        ASSERT_TRUE(shade(0.5f, 0.5f, 0.5f, c));
        EXPECT_EQ(c[0], k.equal) << std::hex << k.func;
        ASSERT_TRUE(shade(0.5f, 0.5f, 0.6f, c));
        EXPECT_EQ(c[0], k.above) << std::hex << k.func;
    }
    // r is clamped to [0, 1] before the comparison (3.8.14).
    const float one[1] = {1.0f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, one);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    ASSERT_TRUE(shade(0.5f, 0.5f, 1.5f, c));
    EXPECT_EQ(c[0], 1.0f);
    // Compare off: the depth itself.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    ASSERT_TRUE(shade(0.5f, 0.5f, 1.5f, c));
    EXPECT_EQ(c[0], 1.0f);
}

TEST_F(TexCD, ShadowCompareLinearFiltersResults)
{
    // Two texels 0.2 | 0.8; r = 0.5 with LEQUAL gives 0 | 1; LINEAR weighs
    // the results (not the depths: filtering depths would give 0.5 <= 0.5
    // -> 1 at the middle, or a depth value without compare).
    const float z[2] = {0.2f, 0.8f};
    depth2d(2, 1, z, GL_DEPTH_COMPONENT32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    float c[4];
    ASSERT_TRUE(shade(0.5f, 0.5f, 0.5f, c));
    EXPECT_NEAR(c[0], 0.5f, 1e-6);
    ASSERT_TRUE(shade(0.625f, 0.5f, 0.5f, c)); // 3/4 of the way to the second texel centre
    EXPECT_NEAR(c[0], 0.75f, 1e-6);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    ASSERT_TRUE(shade(0.625f, 0.5f, 0.5f, c));
    EXPECT_NEAR(c[0], 0.25f, 1e-6);
    // Without comparison LINEAR filters the depths.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    ASSERT_TRUE(shade(0.5f, 0.5f, 0.5f, c));
    EXPECT_NEAR(c[0], 0.5f, 1e-6);
    ASSERT_TRUE(shade(0.625f, 0.5f, 0.5f, c));
    EXPECT_NEAR(c[0], 0.65f, 1e-6);
    // The border is the border colour's red as a depth (3.8.8).
    const float border[4] = {0.9f, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    ASSERT_TRUE(shade(-0.5f, 0.5f, 0.5f, c));
    EXPECT_NEAR(c[0], 0.9f, 1e-6);
}

TEST_F(TexCD, DepthMipmapGeneration)
{
    const float z[4] = {0.0f, 0.2f, 0.4f, 1.0f};
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    float back = -1;
    glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &back);
    EXPECT_NEAR(back, 0.4f, 1e-6); // the mean of the four depths
}

TEST_F(TexCD, CopyTexImageRejectsComponentCounts)
{
    // 3.8.2: glCopyTexImage's internalformat may not be 1, 2, 3 or 4 (Mesa:
    // INVALID_ENUM), also for cube map faces; nothing changes.
    for (GLint f = 1; f <= 4; f++) {
        glCopyTexImage2D(GL_TEXTURE_2D, 0, (GLenum)f, 0, 0, 4, 4, 0);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM) << f;
        glCopyTexImage1D(GL_TEXTURE_1D, 0, (GLenum)f, 0, 0, 4, 0);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM) << f;
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, (GLenum)f, 0, 0, 4, 4, 0);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM) << f;
    }
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 0);
}

TEST_F(TexCD, PackedDepthStencilDataForDepthTextures)
{
    // GL_DEPTH_STENCIL / GL_UNSIGNED_INT_24_8 data: the depth in the upper
    // 24 bits is what a depth texture keeps (EXT_packed_depth_stencil's
    // texture part; a depth-only texture drops the stencil).
    const GLuint px[2] = {(0x400000u << 8) | 0x7f, (0xffffffu << 8)};
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 1, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, px);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    float z[2] = {-1, -1};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_NEAR(z[0], 0.25f, 1e-6);
    EXPECT_NEAR(z[1], 1.0f, 1e-6);
    GLuint back[2] = {0, 0};
    // GL 3.0 6.1.4: DEPTH_STENCIL data only from a depth-stencil texture.
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 1, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, px);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
    EXPECT_EQ(back[0], (0x400000u << 8) | 0x7f); // a depth-stencil texture keeps both
    EXPECT_EQ(back[1], 0xffffffu << 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    EXPECT_EQ(v, 24);
    // DEPTH_STENCIL takes only UNSIGNED_INT_24_8; a colour texture takes no
    // depth(-stencil) data; STENCIL_INDEX data does not fill a depth texture.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 1, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 2, 1, 0, GL_STENCIL_INDEX, GL_INT, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, GL_STENCIL_INDEX, GL_INT, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    EXPECT_EQ(v, GL_DEPTH24_STENCIL8); // unchanged by the failed calls
}
