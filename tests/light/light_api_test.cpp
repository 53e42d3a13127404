/* glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries
 * (GL 2.1 spec 2.14.2-2.14.3, 6.1.8): transformation at specification time,
 * integer conversions, and errors that change nothing. */
#include <climits>

#include "light_fixture.h"

extern "C" {
#include "math/mat4.h"
}

namespace {

/* Snapshot of the whole lighting state: an erroneous call must not change
 * a single byte of it. */
struct Snapshot {
    sgl_lighting_state l;
    explicit Snapshot(const sgl_context *c) { std::memcpy(&l, &c->lighting, sizeof(l)); }
    bool same(const sgl_context *c) const { return std::memcmp(&l, &c->lighting, sizeof(l)) == 0; }
};

TEST_F(LightTest, DefaultsQueried)
{
    float v[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    EXPECT_RGBA(v, 1, 1, 1, 1);
    glGetLightfv(GL_LIGHT1, GL_SPECULAR, v);
    EXPECT_RGBA(v, 0, 0, 0, 1);
    glGetLightfv(GL_LIGHT7, GL_POSITION, v);
    EXPECT_RGBA(v, 0, 0, 1, 0);
    glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, v);
    EXPECT_FLOAT_EQ(v[2], -1);
    glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, v);
    EXPECT_FLOAT_EQ(v[0], 180);
    glGetLightfv(GL_LIGHT3, GL_CONSTANT_ATTENUATION, v);
    EXPECT_FLOAT_EQ(v[0], 1);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
    EXPECT_RGBA(v, 0.2f, 0.2f, 0.2f, 1);
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, v);
    EXPECT_FLOAT_EQ(v[0], 0);
    EXPECT_FLOAT_EQ(v[1], 1);
    EXPECT_FLOAT_EQ(v[2], 1);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(LightTest, PositionAndSpotDirectionUseTheModelviewAtCallTime)
{
    sgl_mat4 r, t;
    sgl_mat4_rotation(&r, 90, 0, 1, 0);
    sgl_mat4_translation(&t, 1, 2, 3);
    sgl_mat4_mul(&c->transform.modelview.m[0], &t, &r);
    const float dir_light[4] = {0, 0, 1, 0};
    const float point[4] = {0, 0, 1, 1};
    const float spot[3] = {0, 0, -1};
    float v[4];
    glLightfv(GL_LIGHT0, GL_POSITION, dir_light);
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    EXPECT_RGBA(v, 1, 0, 0, 0); /* direction: rotated, not translated */
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    EXPECT_RGBA(v, 2, 2, 3, 1); /* point: rotated then translated */
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    EXPECT_NEAR(v[0], -1, 1e-6);
    EXPECT_NEAR(v[1], 0, 1e-6);
    EXPECT_NEAR(v[2], 0, 1e-6);
    /* changing the matrix afterwards does not move the light */
    sgl_mat4_identity(&c->transform.modelview.m[0]);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    EXPECT_RGBA(v, 2, 2, 3, 1);
}

TEST_F(LightTest, IntegerForms)
{
    const GLint col[4] = {INT_MAX, 0, INT_MIN, INT_MAX / 2};
    glLightiv(GL_LIGHT2, GL_DIFFUSE, col);
    float v[4];
    glGetLightfv(GL_LIGHT2, GL_DIFFUSE, v);
    EXPECT_NEAR(v[0], 1.0f, 1e-6);
    EXPECT_NEAR(v[1], 0.0f, 1e-6);
    EXPECT_NEAR(v[2], -1.0f, 1e-6);
    EXPECT_NEAR(v[3], 0.5f, 1e-6);
    /* positions and scalars convert directly */
    const GLint pos[4] = {3, 4, 5, 1};
    glLightiv(GL_LIGHT2, GL_POSITION, pos);
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    EXPECT_RGBA(v, 3, 4, 5, 1);
    glLighti(GL_LIGHT2, GL_SPOT_EXPONENT, 10);
    glGetLightfv(GL_LIGHT2, GL_SPOT_EXPONENT, v);
    EXPECT_FLOAT_EQ(v[0], 10);
    /* integer queries: colours map back, the rest rounds to nearest */
    GLint iv[4];
    glGetLightiv(GL_LIGHT2, GL_DIFFUSE, iv);
    EXPECT_EQ(iv[0], INT_MAX);
    EXPECT_EQ(iv[2], INT_MIN);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 44.6f);
    glGetLightiv(GL_LIGHT2, GL_SPOT_CUTOFF, iv);
    EXPECT_EQ(iv[0], 45);
    glGetLightiv(GL_LIGHT2, GL_POSITION, iv);
    EXPECT_EQ(iv[1], 4);
    const GLint mat[4] = {INT_MAX, INT_MAX, 0, INT_MAX};
    glMaterialiv(GL_FRONT, GL_EMISSION, mat);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    EXPECT_NEAR(v[0], 1.0f, 1e-6);
    EXPECT_NEAR(v[2], 0.0f, 1e-6);
    glMateriali(GL_FRONT, GL_SHININESS, 77);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
    EXPECT_EQ(iv[0], 77);
    const GLint amb[4] = {0, INT_MAX, 0, INT_MAX};
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, amb);
    EXPECT_NEAR(c->lighting.model_ambient[1], 1.0f, 1e-6);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(LightTest, LightModel)
{
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
    EXPECT_TRUE(c->lighting.two_side);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    EXPECT_TRUE(c->lighting.local_viewer);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    EXPECT_EQ(c->lighting.color_control, (GLenum)GL_SEPARATE_SPECULAR_COLOR);
    const float amb[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    EXPECT_RGBA(c->lighting.model_ambient, 0.1f, 0.2f, 0.3f, 0.4f);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);

    Snapshot s(c);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_LINEAR);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    glLightModeli(GL_SHININESS, 1);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    EXPECT_TRUE(s.same(c));
}

TEST_F(LightTest, MaterialFaces)
{
    const float red[4] = {1, 0, 0, 1};
    const float green[4] = {0, 1, 0, 1};
    float v[4];
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_BACK, GL_DIFFUSE, green);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    EXPECT_RGBA(v, 1, 0, 0, 1);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_RGBA(v, 1, 0, 0, 1);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
    EXPECT_RGBA(v, 1, 0, 0, 1);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    EXPECT_RGBA(v, 0, 1, 0, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 128.0f);
    glGetMaterialfv(GL_BACK, GL_SHININESS, v);
    EXPECT_FLOAT_EQ(v[0], 128);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    EXPECT_FLOAT_EQ(v[0], 0);
    const float idx[3] = {1, 5, 9};
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, idx);
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, v);
    EXPECT_FLOAT_EQ(v[1], 5);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(LightTest, BeginEndRules)
{
    /* glMaterial is allowed between glBegin and glEnd (2.6.3); glLight and
     * glLightModel are not */
    c->assembly.inside = true;
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
    EXPECT_FLOAT_EQ(c->lighting.material[0].shininess, 12.0f);
    Snapshot s(c);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_OPERATION);
    c->error = GL_NO_ERROR;
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_OPERATION);
    c->error = GL_NO_ERROR;
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_OPERATION);
    EXPECT_TRUE(s.same(c));
    c->assembly.inside = false;
}

/* Each invalid call raises its error and changes nothing. */
struct BadCall {
    const char *what;
    void (*call)();
    GLenum error;
};

const float kVec4[4] = {0.5f, 0.5f, 0.5f, 0.5f};

const BadCall kBadCalls[] = {
    {"negative spot exponent", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f); }, GL_INVALID_VALUE},
    {"spot exponent 129", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f); }, GL_INVALID_VALUE},
    {"spot exponent -1 (int)", [] { glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, -1); }, GL_INVALID_VALUE},
    {"cutoff 120", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120.0f); }, GL_INVALID_VALUE},
    {"cutoff -1", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0f); }, GL_INVALID_VALUE},
    {"cutoff 90.5", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f); }, GL_INVALID_VALUE},
    {"cutoff 120 (fv)", [] { const float v = 120; glLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, &v); }, GL_INVALID_VALUE},
    {"negative constant attenuation", [] { glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5f); }, GL_INVALID_VALUE},
    {"negative linear attenuation", [] { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.5f); }, GL_INVALID_VALUE},
    {"negative quadratic attenuation", [] { glLighti(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -2); }, GL_INVALID_VALUE},
    {"shininess 200", [] { glMaterialf(GL_FRONT, GL_SHININESS, 200.0f); }, GL_INVALID_VALUE},
    {"shininess -1", [] { glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, -1); }, GL_INVALID_VALUE},
    {"shininess 200 (fv)", [] { const float v = 200; glMaterialfv(GL_BACK, GL_SHININESS, &v); }, GL_INVALID_VALUE},
    {"GL_LIGHT8", [] { glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, kVec4); }, GL_INVALID_ENUM},
    {"GL_LIGHT8 scalar", [] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f); }, GL_INVALID_ENUM},
    {"light GL_TEXTURE_2D", [] { glLighti(GL_TEXTURE_2D, GL_SPOT_EXPONENT, 1); }, GL_INVALID_ENUM},
    {"bad light pname", [] { glLightfv(GL_LIGHT0, GL_SHININESS, kVec4); }, GL_INVALID_ENUM},
    {"bad light pname (iv)", [] { const GLint v[4] = {1, 1, 1, 1}; glLightiv(GL_LIGHT0, GL_EMISSION, v); }, GL_INVALID_ENUM},
    {"bad material pname", [] { glMaterialfv(GL_FRONT, GL_POSITION, kVec4); }, GL_INVALID_ENUM},
    {"bad material face", [] { glMaterialfv(GL_LEFT, GL_DIFFUSE, kVec4); }, GL_INVALID_ENUM},
    {"bad colour material face", [] { glColorMaterial(GL_LEFT, GL_DIFFUSE); }, GL_INVALID_ENUM},
    {"bad colour material mode", [] { glColorMaterial(GL_FRONT, GL_SHININESS); }, GL_INVALID_ENUM},
};

TEST_F(LightTest, InvalidValuesChangeNothing)
{
    glEnable(GL_COLOR_MATERIAL);
    c->error = GL_NO_ERROR;
    for (const BadCall &b : kBadCalls) {
        Snapshot s(c);
        b.call();
        EXPECT_EQ(c->error, b.error) << b.what;
        EXPECT_TRUE(s.same(c)) << b.what;
        c->error = GL_NO_ERROR;
    }
}

TEST_F(LightTest, BadQueries)
{
    float v[4] = {42, 42, 42, 42};
    GLint iv[4] = {42, 42, 42, 42};
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(v[0], 42);
    c->error = GL_NO_ERROR;
    glGetLightiv(GL_LIGHT0, GL_SHININESS, iv);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(iv[0], 42);
    c->error = GL_NO_ERROR;
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v); /* one face only */
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    glGetMaterialiv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, iv);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(iv[0], 42);
}

TEST_F(LightTest, VectorParameterThroughScalarFormIsPadded)
{
    /* Like Mesa (measured): no error, the value is (param, 0, 0, 0). */
    float v[4];
    glLightf(GL_LIGHT1, GL_DIFFUSE, 0.5f);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    EXPECT_RGBA(v, 0.5f, 0, 0, 0);
    glLightf(GL_LIGHT1, GL_POSITION, 0.5f);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    EXPECT_RGBA(v, 0.5f, 0, 0, 0);
    EXPECT_FALSE(c->lighting.light[1].d.positional);
    glLighti(GL_LIGHT1, GL_AMBIENT, INT_MAX);
    glGetLightfv(GL_LIGHT1, GL_AMBIENT, v);
    EXPECT_NEAR(v[0], 1.0f, 1e-6);
    EXPECT_NEAR(v[1], 0.0f, 1e-6);
    glMaterialf(GL_FRONT, GL_EMISSION, 0.25f);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    EXPECT_RGBA(v, 0.25f, 0, 0, 0);
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
    EXPECT_RGBA(c->lighting.model_ambient, 0.5f, 0, 0, 0);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(LightTest, DerivedStateFollowsGlLight)
{
    /* the precomputed per-light values track every glLight call */
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 60.0f);
    const sgl_light_derived &d = c->lighting.light[4].d;
    EXPECT_TRUE(d.valid);
    EXPECT_TRUE(d.spot);
    EXPECT_NEAR(d.cos_cutoff, 0.5f, 1e-6);
    const float pos[4] = {0, 0, 4, 2};
    glLightfv(GL_LIGHT4, GL_POSITION, pos);
    EXPECT_TRUE(d.positional);
    EXPECT_FLOAT_EQ(d.pos[2], 2.0f);
    glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, 0.5f);
    EXPECT_TRUE(d.attenuated);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 180.0f);
    EXPECT_FALSE(d.spot);
}

} // namespace

/* 2.14.3: while a property tracks the current colour, glMaterial does not
 * replace it (Mesa ignores the call for tracked properties; piglit
 * dlist-color-material), so it still holds the colour once tracking is
 * off; the untracked properties and faces take the call. */
TEST_F(LightTest, MaterialOfATrackedPropertyIsIgnored)
{
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(1, 0, 0, 1);
    const float blue[4] = {0, 0, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
    glDisable(GL_COLOR_MATERIAL);
    float v[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_EQ(v[0], 1.0f);
    EXPECT_EQ(v[2], 0.0f);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    EXPECT_EQ(v[2], 1.0f) << "ambient is not tracked";
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    EXPECT_EQ(v[2], 1.0f) << "the back face is not tracked";
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);  // tracking off: taken
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_EQ(v[2], 1.0f);
}
