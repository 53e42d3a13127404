/* The lighting equation of GL 2.1 spec 2.14.1 on hand-computed cases.
 * Defaults used throughout (table 6.11/6.12): material ambient 0.2,
 * diffuse 0.8, specular 0, emission 0, shininess 0; LIGHT0 diffuse and
 * specular white, ambient black, position (0,0,1,0); model ambient 0.2. */
#include "light_fixture.h"

namespace {

const float kCos20 = std::cos(20.0f * 3.14159265f / 180.0f);

TEST_F(LightTest, DirectionalHeadOn)
{
    glEnable(GL_LIGHT0);
    /* 0.2*0.2 (scene ambient) + (n.VP = 1) * 0.8 * 1 */
    sgl_vertex v = lit(0, 0, -5, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.84f, 0.84f, 0.84f, 1.0f);
    /* single colour: the secondary colour is (0,0,0,1) (2.14.1) */
    EXPECT_RGBA(v.spec[0], 0, 0, 0, 1);
    /* one-sided: the back slot repeats the front */
    EXPECT_RGBA(v.color[1], 0.84f, 0.84f, 0.84f, 1.0f);
}

TEST_F(LightTest, DirectionalAtAnAngle)
{
    glEnable(GL_LIGHT0);
    /* normal 60 degrees from the light: n.VP = 0.5 */
    sgl_vertex v = lit(3, 1, -5, std::sin(1.0471976f), 0, 0.5f);
    EXPECT_RGBA(v.color[0], 0.44f, 0.44f, 0.44f, 1.0f);
    /* direction not normalised by the user: (1,0,1) -> 45 degrees */
    const float pos[4] = {1, 0, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    v = lit(0, 0, -5, 0, 0, 1);
    float e = 0.04f + 0.8f * std::sqrt(0.5f);
    EXPECT_RGBA(v.color[0], e, e, e, 1.0f);
    /* light behind the surface: ambient only, and no specular even with
     * shininess 0 (f_i = 0 when n.VP = 0) */
    const float behind[4] = {0, 0, -1, 0};
    const float white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, behind);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    v = lit(0, 0, -5, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.04f, 0.04f, 0.04f, 1.0f);
}

TEST_F(LightTest, SeveralLightsAdd)
{
    no_model_ambient();
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const float red[4] = {1, 0, 0, 1};
    const float amb[4] = {0.5f, 0.5f, 0.5f, 1};
    const float pos[4] = {0, 0, 1, 0};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    /* LIGHT0: 0.8 white; LIGHT1: 0.8 red + 0.2*0.5 ambient; clamped */
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 1.0f, 0.9f, 0.9f, 1.0f);
}

TEST_F(LightTest, PositionalAttenuationTerms)
{
    no_model_ambient();
    glEnable(GL_LIGHT0);
    const float pos[4] = {0, 0, 2, 1};
    const float amb[4] = {0.5f, 0.5f, 0.5f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    /* vertex at the origin facing the light, d = 2; unattenuated
     * c = 0.2*0.5 + 0.8 = 0.9 */
    sgl_vertex v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.9f, 0.9f, 0.9f, 1);

    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.0f); /* att = 1/2 */
    v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.45f, 0.45f, 0.45f, 1);

    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f); /* att = 1/d = 1/2 */
    v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.45f, 0.45f, 0.45f, 1);

    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f); /* att = 1/d^2 = 1/4 */
    v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.225f, 0.225f, 0.225f, 1);

    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f); /* att = 1/(1+2+4) */
    v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.9f / 7, 0.9f / 7, 0.9f / 7, 1);

    /* a directional light is never attenuated */
    const float dir[4] = {0, 0, 2, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    v = lit(0, 0, 0, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.9f, 0.9f, 0.9f, 1);
}

TEST_F(LightTest, PositionalDirectionPerVertex)
{
    no_model_ambient();
    glEnable(GL_LIGHT0);
    const float pos[4] = {0, 0, 0, 1}; /* at the eye */
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    /* vertex at (3,0,-4): VP = (-3,0,4)/5; normal +z -> n.VP = 0.8 */
    sgl_vertex v = lit(3, 0, -4, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.64f, 0.64f, 0.64f, 1);
    /* a homogeneous position (0,0,0,2) is the same point */
    const float pos2[4] = {0, 0, 0, 2};
    glLightfv(GL_LIGHT0, GL_POSITION, pos2);
    v = lit(3, 0, -4, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.64f, 0.64f, 0.64f, 1);
}

class SpotTest : public LightTest {
protected:
    void SetUp() override
    {
        LightTest::SetUp();
        no_model_ambient();
        glEnable(GL_LIGHT0);
        const float pos[4] = {0, 0, 0, 1};
        const float dir[3] = {0, 0, -1};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    }
};

TEST_F(SpotTest, InsideTheCone)
{
    /* on the axis: spot = 1^2, n.VP = 1 */
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.8f, 0.8f, 0.8f, 1);
    /* 20 degrees off the axis: spot = cos^2(20), and with the normal +z,
     * n.VP = cos(20) as well */
    float x = std::tan(20.0f * 3.14159265f / 180.0f);
    v = lit(x, 0, -1, 0, 0, 1);
    float e = 0.8f * kCos20 * kCos20 * kCos20;
    EXPECT_RGBA(v.color[0], e, e, e, 1);
}

TEST_F(SpotTest, SpotUsesLightToVertexNotTheNormal)
{
    /* The course notes summarise e_spot as <N,L>^e; the spec uses the
     * light->vertex direction against the spot direction. Turning the normal
     * changes the diffuse term only. At 20 degrees off axis with the normal
     * pointing straight at the light (n.VP = 1): c = 0.8 * cos^2(20). */
    float x = std::tan(20.0f * 3.14159265f / 180.0f);
    float len = std::sqrt(x * x + 1);
    sgl_vertex v = lit(x, 0, -1, -x / len, 0, 1 / len);
    float e = 0.8f * kCos20 * kCos20;
    EXPECT_RGBA(v.color[0], e, e, e, 1);
}

TEST_F(SpotTest, OutsideTheCone)
{
    /* 40 degrees > 30: spot = 0, and the spot also removes the light's
     * ambient term */
    const float amb[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    float x = std::tan(40.0f * 3.14159265f / 180.0f);
    sgl_vertex v = lit(x, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0, 0, 0, 1);
    /* behind the light */
    v = lit(0, 0, 1, 0, 0, -1);
    EXPECT_RGBA(v.color[0], 0, 0, 0, 1);
}

TEST_F(SpotTest, OnTheCutoff)
{
    /* cutoff 90: a vertex exactly 90 degrees from the spot axis is on the
     * cone (P_pliV . s = 0 = cos 90) and inside, spot = 0^e */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    sgl_vertex v = lit(1, 0, 0, -1, 0, 0);
    EXPECT_RGBA(v.color[0], 0.8f, 0.8f, 0.8f, 1);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f); /* 0^2 = 0 */
    v = lit(1, 0, 0, -1, 0, 0);
    EXPECT_RGBA(v.color[0], 0, 0, 0, 1);
    /* cutoff 0: only the axis itself is on the cone */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0.0f);
    v = lit(0, 0, -2, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.8f, 0.8f, 0.8f, 1);
    v = lit(0.01f, 0, -2, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0, 0, 0, 1);
    /* cutoff 180 = no spot at all, whatever the exponent */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    v = lit(0, 0, 1, 0, 0, -1);
    EXPECT_RGBA(v.color[0], 0.8f, 0.8f, 0.8f, 1);
}

class SpecularTest : public LightTest {
protected:
    void SetUp() override
    {
        LightTest::SetUp();
        no_model_ambient();
        glEnable(GL_LIGHT0);
        const float black[4] = {0, 0, 0, 1};
        const float white[4] = {1, 1, 1, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    }
};

TEST_F(SpecularTest, InfiniteViewer)
{
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    /* light straight along +z: h = (0,0,1), n.h = 1 */
    sgl_vertex v = lit(1, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 1, 1, 1, 1);
    /* light at 45 degrees: h = normalise((s,0,s) + (0,0,1)), n.h = cos 22.5 */
    const float pos[4] = {1, 0, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    v = lit(1, 0, -1, 0, 0, 1);
    float e = std::pow(std::cos(22.5f * 3.14159265f / 180.0f), 10.0f);
    EXPECT_RGBA(v.color[0], e, e, e, 1);
}

TEST_F(SpecularTest, LocalViewer)
{
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    /* light along +z, vertex at (1,0,-1): VP_e = (-1,0,1)/sqrt2, so h is
     * half way between +z and VP_e: n.h = cos 22.5 */
    sgl_vertex v = lit(1, 0, -1, 0, 0, 1);
    float e = std::pow(std::cos(22.5f * 3.14159265f / 180.0f), 4.0f);
    EXPECT_RGBA(v.color[0], e, e, e, 1);
    /* the same vertex with the infinite viewer: n.h = 1 */
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    v = lit(1, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 1, 1, 1, 1);
}

TEST_F(SpecularTest, SeparateSpecularColor)
{
    const float diff[4] = {0.5f, 0.25f, 0, 1};
    const float spec[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 1.0f);
    /* single colour: everything in the primary colour */
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 1.0f, 0.75f, 0.5f, 1);
    EXPECT_RGBA(v.spec[0], 0, 0, 0, 1);
    /* separate: specular in the secondary colour, alpha 1 */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.5f, 0.25f, 0, 1);
    EXPECT_RGBA(v.spec[0], 0.5f, 0.5f, 0.5f, 1);
    /* no specular where the light does not reach the surface */
    v = lit(0, 0, -1, 0, 0, -1);
    EXPECT_RGBA(v.spec[0], 0, 0, 0, 1);
}

TEST_F(LightTest, TwoSidedBackFace)
{
    glEnable(GL_LIGHT0);
    const float back_diffuse[4] = {0, 0.5f, 0, 0.75f};
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_diffuse);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* normal pointing away from the light (0,0,1): the front face gets only
     * the scene ambient; the back face, lit with -n, gets its diffuse */
    sgl_vertex v = lit(0, 0, -1, 0, 0, -1);
    EXPECT_RGBA(v.color[0], 0.04f, 0.04f, 0.04f, 1.0f);
    EXPECT_RGBA(v.color[1], 0.04f, 0.54f, 0.04f, 0.75f);
    /* and a front-facing normal the other way round */
    v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.84f, 0.84f, 0.84f, 1.0f);
    EXPECT_RGBA(v.color[1], 0.04f, 0.04f, 0.04f, 0.75f);
    /* one-sided: the back slot is the front result */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    v = lit(0, 0, -1, 0, 0, -1);
    EXPECT_RGBA(v.color[1], 0.04f, 0.04f, 0.04f, 1.0f);
}

TEST_F(LightTest, TwoSidedSeparateSpecularOnBack)
{
    no_model_ambient();
    glEnable(GL_LIGHT0);
    const float white[4] = {1, 1, 1, 1};
    const float black[4] = {0, 0, 0, 1};
    glMaterialfv(GL_BACK, GL_SPECULAR, white);
    glMaterialfv(GL_BACK, GL_DIFFUSE, black);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    sgl_vertex v = lit(0, 0, -1, 0, 0, -1);
    EXPECT_RGBA(v.spec[1], 1, 1, 1, 1);
    EXPECT_RGBA(v.spec[0], 0, 0, 0, 1);
}

TEST_F(LightTest, EmissionOnly)
{
    no_model_ambient();
    const float emission[4] = {0.3f, 0.2f, 0.1f, 0.5f};
    const float diffuse[4] = {0.8f, 0.8f, 0.8f, 0.25f};
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    /* no light enabled: c = e_cm; alpha is the diffuse alpha */
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.3f, 0.2f, 0.1f, 0.25f);
    /* with the default scene ambient: + 0.2 * 0.2 */
    const float amb[4] = {0.2f, 0.2f, 0.2f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 0.34f, 0.24f, 0.14f, 0.25f);
}

TEST_F(LightTest, ClampedToUnitRange)
{
    const float big[4] = {2, -1, 0.5f, 3};
    glMaterialfv(GL_FRONT, GL_EMISSION, big);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, big);
    no_model_ambient();
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1);
    EXPECT_RGBA(v.color[0], 1, 0, 0.5f, 1);
}

TEST_F(LightTest, ColorMaterialFromVertexColour)
{
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL); /* default: GL_FRONT_AND_BACK, AMBIENT_AND_DIFFUSE */
    const float col[4] = {0.5f, 0.25f, 0, 0.5f};
    /* ambient 0.2*0.5, diffuse 0.5 etc.; alpha from the tracked diffuse */
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1, col);
    EXPECT_RGBA(v.color[0], 0.6f, 0.3f, 0, 0.5f);
    /* tracking off: the material keeps what was tracked last — here the
     * current colour (white) copied when GL_COLOR_MATERIAL was enabled
     * (spec 2.14.3; Mesa does the same): 0.2*1 + 1*1 clamps to 1. */
    glDisable(GL_COLOR_MATERIAL);
    v = lit(0, 0, -1, 0, 0, 1, col);
    EXPECT_RGBA(v.color[0], 1.0f, 1.0f, 1.0f, 1.0f);
}

TEST_F(LightTest, ColorMaterialEmissionOnFrontOnly)
{
    glEnable(GL_LIGHT0);
    /* mode first, then enable: only the front emission ever tracks */
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const float col[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    sgl_vertex v = lit(0, 0, -1, 0, 0, 1, col);
    EXPECT_RGBA(v.color[0], 0.94f, 1.0f, 1.0f, 1.0f);
    /* the back is untouched: ambient only (the light is on the front) */
    EXPECT_RGBA(v.color[1], 0.04f, 0.04f, 0.04f, 1.0f);
}

TEST_F(LightTest, TrackColorUpdatesTheMaterial)
{
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    const float col[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    sgl_lighting_track_color(c, col);
    float got[4];
    glGetMaterialfv(GL_BACK, GL_SPECULAR, got);
    EXPECT_RGBA(got, 0.1f, 0.2f, 0.3f, 0.4f);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, got);
    EXPECT_RGBA(got, 0, 0, 0, 1);
    /* glColorMaterial with tracking on takes the current colour at once */
    c->current.color[0] = 0.9f;
    glColorMaterial(GL_FRONT, GL_AMBIENT);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, got);
    EXPECT_RGBA(got, 0.9f, 1, 1, 1);
    /* tracking off: no change */
    glDisable(GL_COLOR_MATERIAL);
    sgl_lighting_track_color(c, col);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, got);
    EXPECT_RGBA(got, 0.9f, 1, 1, 1);
}

TEST_F(LightTest, DirectlyWrittenLightIsDerivedOnTheFly)
{
    /* a light written without glLight (d.valid false) is still right */
    glEnable(GL_LIGHT1);
    sgl_light *l = &c->lighting.light[1];
    l->diffuse[0] = l->diffuse[1] = l->diffuse[2] = 1;
    l->position[0] = 0;
    l->position[1] = 1;
    l->position[2] = 0;
    l->position[3] = 0;
    l->d.valid = false;
    no_model_ambient();
    sgl_vertex v = lit(0, 0, -1, 0, 1, 0);
    EXPECT_RGBA(v.color[0], 0.8f, 0.8f, 0.8f, 1);
}

/* ---- normals, spec 2.11.3 ---- */

TEST_F(LightTest, EyeNormalInverseTranspose)
{
    /* non-uniform scale (1,2,1): a normal (0,1,0) becomes (0,1/2,0) */
    sgl_mat4_scaling(&c->transform.modelview.m[0], 1, 2, 1);
    sgl_invalidate(c);
    sgl_update_derived(c);
    const float n[3] = {0, 1, 0};
    float out[3];
    sgl_eye_normal(c, n, out);
    EXPECT_NEAR(out[0], 0, 1e-6);
    EXPECT_NEAR(out[1], 0.5f, 1e-6);
    EXPECT_NEAR(out[2], 0, 1e-6);
    /* a slanted normal (1,1,0) is perpendicular to the scaled surface */
    const float n2[3] = {1, 1, 0};
    sgl_eye_normal(c, n2, out);
    EXPECT_NEAR(out[0], 1, 1e-6);
    EXPECT_NEAR(out[1], 0.5f, 1e-6);
    c->transform.normalize = true;
    sgl_eye_normal(c, n, out);
    EXPECT_NEAR(out[1], 1.0f, 1e-6);
}

TEST_F(LightTest, EyeNormalRescale)
{
    /* uniform scale 2 and a rotation: the normal shrinks by 1/2; RESCALE
     * restores unit length without a square root per vertex of the data */
    sgl_mat4 s, r;
    sgl_mat4_scaling(&s, 2, 2, 2);
    sgl_mat4_rotation(&r, 90, 0, 1, 0);
    sgl_mat4_mul(&c->transform.modelview.m[0], &r, &s);
    sgl_invalidate(c);
    sgl_update_derived(c);
    const float n[3] = {0, 0, 1};
    float out[3];
    sgl_eye_normal(c, n, out);
    EXPECT_NEAR(std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]), 0.5f, 1e-6);
    EXPECT_NEAR(out[0], 0.5f, 1e-6); /* +z rotated 90 degrees about y -> +x */
    c->transform.rescale_normal = true;
    sgl_eye_normal(c, n, out);
    EXPECT_NEAR(out[0], 1.0f, 1e-6);
    EXPECT_NEAR(out[1], 0.0f, 1e-6);
    EXPECT_NEAR(out[2], 0.0f, 1e-6);
    /* a non-unit input stays non-unit under rescale, but not under normalize */
    const float n3[3] = {0, 0, 3};
    sgl_eye_normal(c, n3, out);
    EXPECT_NEAR(out[0], 3.0f, 1e-5);
    c->transform.normalize = true;
    sgl_eye_normal(c, n3, out);
    EXPECT_NEAR(out[0], 1.0f, 1e-6);
}

} // namespace
