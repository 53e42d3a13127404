// Texture API errors and state (GL 2.1 spec 3.8, tables 6.16-6.20) on a
// context with no framebuffer, and sampling/environment results through
// the hidden sgl_texture_shade on a hand-made fragment batch.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
extern "C" {
#include "state/context.h"
#include "texture/texture.h"
}

namespace {
class Tex : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;
    void SetUp() override
    {
        ctx = sgl_context_create();
        sgl_set_current_context(ctx);
    }
    void TearDown() override { sgl_context_destroy(ctx); }
    GLenum err() { return glGetError(); }
    GLuint tex2d(int n, const unsigned char *px)
    {
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        return t;
    }
    // Shade one fragment of colour c at texcoord (s,t) with zero derivatives.
    void shade(float s, float t, const float c[4], float out[4])
    {
        sgl_frag_batch *b = &ctx->frag_batch;
        b->n = 1;
        for (int k = 0; k < 4; k++) b->color[0][k] = c[k];
        b->tex[0][0][0] = s;
        b->tex[0][0][1] = t;
        b->tex[0][0][2] = 0;
        b->tex[0][0][3] = 1;
        for (int k = 0; k < 8; k++) b->tex_deriv[0][0][k] = 0;
        unsigned units = sgl_texture_active_units(ctx);
        ASSERT_EQ(units, 1u);
        sgl_texture_shade(ctx, b, units);
        for (int k = 0; k < 4; k++) out[k] = b->color[0][k];
    }
};

const unsigned char quad_px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 0};
} // namespace

TEST_F(Tex, InitialState)
{
    GLint v = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_EQ(v, GL_NEAREST_MIPMAP_LINEAR);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v);
    EXPECT_EQ(v, GL_LINEAR);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v);
    EXPECT_EQ(v, GL_REPEAT);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    EXPECT_EQ(v, GL_MODULATE);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND2_RGB, &v);
    EXPECT_EQ(v, GL_SRC_ALPHA);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v);
    EXPECT_EQ(v, GL_EYE_LINEAR);
    GLfloat p[4];
    glGetTexGenfv(GL_T, GL_OBJECT_PLANE, p);
    EXPECT_EQ(p[1], 1.0f);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    EXPECT_EQ(v, 1);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &v);
    EXPECT_GE(v, 64);
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_S));
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(Tex, ObjectsAndBindings)
{
    GLuint t[2];
    glGenTextures(2, t);
    EXPECT_NE(t[0], t[1]);
    EXPECT_FALSE(glIsTexture(t[0])); // a name only, until bound
    glBindTexture(GL_TEXTURE_2D, t[0]);
    EXPECT_TRUE(glIsTexture(t[0]));
    glBindTexture(GL_TEXTURE_1D, t[0]);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glActiveTexture(GL_TEXTURE1);
    GLint v;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0); // per unit
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, (GLint)t[0]);
    glDeleteTextures(1, &t[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0); // reverts to the default texture
    EXPECT_FALSE(glIsTexture(t[0]));
    glGenTextures(-1, t);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glBindTexture(GL_TEXTURE_CUBE_MAP + 100, 1);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    GLboolean res[1];
    GLuint bogus = 999;
    EXPECT_FALSE(glAreTexturesResident(1, &bogus, res));
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
}

TEST_F(Tex, ImageErrors)
{
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 6, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR); // any size (ARB_texture_non_power_of_two, GL 2.0 3.8.1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE); // less than 2 * border
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, quad_px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION); // no image yet
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, quad_px);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, quad_px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    glBindTexture(GL_TEXTURE_2D, 0);
    glEnd();
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
}

TEST_F(Tex, UnpackModesAndGetTexImage)
{
    // A 2x2 image inside a 4-wide, 3-row client array with skips.
    unsigned char src[3][4][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++)
            for (int k = 0; k < 3; k++) src[r][c][k] = (unsigned char)(r * 40 + c * 10 + k);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    unsigned char back[2 * 2 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    EXPECT_EQ(back[0], src[1][2][0]);
    EXPECT_EQ(back[4 + 2], src[1][3][2]);
    EXPECT_EQ(back[8 + 1], src[2][2][1]);
    EXPECT_EQ(back[3], 255); // RGB: alpha 1
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v);
    EXPECT_EQ(v, 0);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(Tex, CompletenessAndGenerateMipmap)
{
    tex2d(2, quad_px);
    glEnable(GL_TEXTURE_2D);
    // Default min filter needs mipmaps: incomplete, unit inactive.
    EXPECT_EQ(sgl_texture_active_units(ctx), 0u);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, quad_px);
    EXPECT_EQ(sgl_texture_active_units(ctx), 1u);
    unsigned char l1[4];
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
    // Box filter of the four texels: R (255+0+0+255)/4, A (3*255+0)/4.
    EXPECT_EQ(l1[0], 128);
    EXPECT_EQ(l1[3], 191);
}

TEST_F(Tex, NearestLinearWrapAndEnv)
{
    tex2d(2, quad_px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    const float white[4] = {1, 1, 1, 1}, half[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    float o[4];
    shade(0.25f, 0.25f, white, o); // texel (0,0): red
    EXPECT_FLOAT_EQ(o[0], 1.0f);
    EXPECT_FLOAT_EQ(o[1], 0.0f);
    shade(1.25f, 0.75f, white, o); // REPEAT -> texel (0,1): blue
    EXPECT_FLOAT_EQ(o[2], 1.0f);
    shade(0.25f, 0.25f, half, o); // MODULATE
    EXPECT_FLOAT_EQ(o[0], 0.5f);
    EXPECT_FLOAT_EQ(o[3], 0.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    shade(0.5f, 0.25f, white, o); // halfway between red and green
    EXPECT_NEAR(o[0], 0.5f, 1e-6);
    EXPECT_NEAR(o[1], 0.5f, 1e-6);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    const float bc[4] = {0, 0, 1, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    shade(-0.2f, 0.25f, white, o); // border colour
    EXPECT_FLOAT_EQ(o[2], 1.0f);
    EXPECT_FLOAT_EQ(o[0], 0.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    // DECAL with texel (1,1) white alpha 0: the fragment colour stays.
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    shade(0.75f, 0.75f, half, o);
    EXPECT_FLOAT_EQ(o[0], 0.5f);
    // COMBINE DOT3_RGB of texel red (1,0,0) with itself: 4*(0.25+0.25+0.25) = 3 -> 1.
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    shade(0.25f, 0.25f, half, o);
    EXPECT_FLOAT_EQ(o[1], 1.0f);
    // SUBTRACT texture - primary.
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    shade(0.25f, 0.25f, half, o);
    EXPECT_FLOAT_EQ(o[0], 0.5f);
    EXPECT_FLOAT_EQ(o[1], 0.0f);
}

TEST_F(Tex, TexgenObjectLinearAndSphere)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    const float plane[4] = {2, 0, 0, 0.5f};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_S));
    const float obj[4] = {1, 2, 3, 1}, eye[4] = {0, 0, -1, 1}, n[3] = {0, 0, 1};
    float tc[4] = {9, 9, 9, 1};
    sgl_texgen_vertex(ctx, 0, obj, eye, n, tc);
    EXPECT_FLOAT_EQ(tc[0], 2.5f);
    EXPECT_FLOAT_EQ(tc[1], 9.0f); // T not generated
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    // Looking straight at a surface facing the viewer: r = (0,0,1), m = 4, s = 0.5.
    sgl_texgen_vertex(ctx, 0, obj, eye, n, tc);
    EXPECT_FLOAT_EQ(tc[0], 0.5f);
    // Eye planes are transformed by the inverse model-view when specified.
    glTranslatef(0, 0, 5);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    const float ep[4] = {0, 0, 1, 0};
    glTexGenfv(GL_T, GL_EYE_PLANE, ep);
    GLfloat got[4];
    glGetTexGenfv(GL_T, GL_EYE_PLANE, got);
    EXPECT_FLOAT_EQ(got[2], 1.0f);
    EXPECT_FLOAT_EQ(got[3], -5.0f);
}

// ---- non-power-of-two textures (GL 2.0 spec 3.8.1, ARB_texture_non_power_of_two) ----

TEST_F(Tex, NpotEveryTargetAndProxy)
{
    std::string ext = reinterpret_cast<const char *>(glGetString(GL_EXTENSIONS));
    EXPECT_NE((" " + ext + " ").find(" GL_ARB_texture_non_power_of_two "), std::string::npos);
    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 5, 3, 9, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[2]);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); // 1 x 3 inside the border
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    GLint w = -1;
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 33, 17, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 33);
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &w);
    EXPECT_EQ(w, 9);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(Tex, NpotMipmapLevelsAreFloorHalves)
{
    // 7x3 -> 3x1 -> 1x1: complete only with every level of floor(size/2).
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    std::vector<unsigned char> px(7 * 3 * 4, 200);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 7, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 3, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glEnable(GL_TEXTURE_2D);
    EXPECT_EQ(sgl_texture_active_units(ctx), 0u); // level 2 missing
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(sgl_texture_active_units(ctx), 0u); // ceil, not floor: still incomplete
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(sgl_texture_active_units(ctx), 1u);
    // GL_GENERATE_MIPMAP builds the same chain.
    GLuint g;
    glGenTextures(1, &g);
    glBindTexture(GL_TEXTURE_2D, g);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 7, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    GLint w = -1, h = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT, &h);
    EXPECT_EQ(w, 3);
    EXPECT_EQ(h, 1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 1);
    EXPECT_EQ(sgl_texture_active_units(ctx), 1u);
}

TEST_F(Tex, NpotWrapModes)
{
    // A 3x1 texture of red, green, blue.
    const unsigned char rgb3[12] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgb3);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    const float white[4] = {1, 1, 1, 1};
    float out[4];
    struct Case {
        GLenum wrap;
        float s;
        int texel;
    } cases[] = {
        {GL_REPEAT, 1.0f + 0.5f / 3, 0},        {GL_REPEAT, -0.5f / 3, 2},         {GL_REPEAT, 2.0f + 2.5f / 3, 2},
        {GL_MIRRORED_REPEAT, 1.0f + 0.5f / 3, 2}, {GL_MIRRORED_REPEAT, -0.5f / 3, 0}, {GL_CLAMP_TO_EDGE, 1.7f, 2},
        {GL_CLAMP_TO_EDGE, -3.0f, 0},
    };
    for (const Case &c : cases) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)c.wrap);
        shade(c.s, 0.5f, white, out);
        for (int k = 0; k < 3; k++)
            EXPECT_FLOAT_EQ(out[k], rgb3[4 * c.texel + k] / 255.0f) << c.wrap << " s=" << c.s;
    }
    // LINEAR REPEAT across the seam of a width that is not a power of two:
    // halfway between the last texel and the first.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    shade(1.0f, 0.5f, white, out);
    EXPECT_NEAR(out[0], 0.5f, 1e-5);
    EXPECT_NEAR(out[1], 0.0f, 1e-5);
    EXPECT_NEAR(out[2], 0.5f, 1e-5);
}

// Spec 3.8.12 / GLX 1.4 3.3.7: texture objects belong to the share group;
// the default objects (name 0) and the bindings stay per context.
TEST_F(Tex, ObjectsAreSharedWithTheShareGroup)
{
    GLuint t = tex2d(2, quad_px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    sgl_context *other = sgl_context_create();
    sgl_context *alone = sgl_context_create();
    ASSERT_TRUE(other && alone);
    sgl_context_share(other, ctx);

    sgl_set_current_context(alone);
    EXPECT_FALSE(glIsTexture(t));

    sgl_set_current_context(other);
    EXPECT_TRUE(glIsTexture(t));
    GLint v = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ(v, 0) << "bindings are per context";
    glBindTexture(GL_TEXTURE_2D, t);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_EQ(v, GL_NEAREST) << "the same object";
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 2);
    GLuint u;
    glGenTextures(1, &u);
    EXPECT_NE(u, t) << "one name space";
    glBindTexture(GL_TEXTURE_1D, u); // a texture from its first binding on
    glBindTexture(GL_TEXTURE_2D, t);
    // Deleting in the current context frees the name for the group but
    // leaves the other context's binding in place (it keeps the object).
    sgl_set_current_context(ctx);
    glDeleteTextures(1, &t);
    EXPECT_FALSE(glIsTexture(t));
    sgl_set_current_context(other);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    EXPECT_EQ((GLuint)v, t);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    EXPECT_EQ(v, 2) << "the object lives while bound";
    EXPECT_TRUE(glIsTexture(u));
    sgl_set_current_context(ctx);
    EXPECT_TRUE(glIsTexture(u));
    sgl_context_destroy(other);
    sgl_context_destroy(alone);
    sgl_set_current_context(ctx);
    EXPECT_TRUE(glIsTexture(u)) << "names outlive the context that made them";
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}
