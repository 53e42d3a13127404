/* Fog (GL 2.1 spec 3.10, glFog/glFogCoord) and user clip planes (2.12,
 * glClipPlane/glGetClipPlane). */
#include <climits>

#include "light_fixture.h"

extern "C" {
#include "math/mat4.h"
/* EXT_fog_coord alias exported by softgl (not every gl.h declares it). */
void glFogCoorddvEXT(const GLdouble *coord);
}

namespace {

using FogTest = LightTest;

TEST_F(FogTest, Defaults)
{
    EXPECT_EQ(c->fog.mode, (GLenum)GL_EXP);
    EXPECT_FLOAT_EQ(c->fog.density, 1);
    EXPECT_FLOAT_EQ(c->fog.end, 1);
    EXPECT_EQ(c->fog.coord_src, (GLenum)GL_FRAGMENT_DEPTH);
}

TEST_F(FogTest, VertexCoordinate)
{
    const float eye[4] = {3, 4, -5, 1};
    /* GL_FRAGMENT_DEPTH: |z_e| (the eye distance approximation of 3.10) */
    EXPECT_FLOAT_EQ(sgl_fog_vertex_coord(c, eye, 7.0f), 5.0f);
    const float behind[4] = {0, 0, 2, 1};
    EXPECT_FLOAT_EQ(sgl_fog_vertex_coord(c, behind, 7.0f), 2.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    EXPECT_FLOAT_EQ(sgl_fog_vertex_coord(c, eye, 7.0f), 7.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    EXPECT_FLOAT_EQ(sgl_fog_vertex_coord(c, eye, 7.0f), 5.0f);
}

TEST_F(FogTest, Factors)
{
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 10.0f);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 6.0f), 0.5f, 1e-6);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 0.0f), 1.0f, 1e-6);  /* clamped */
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 20.0f), 0.0f, 1e-6); /* clamped */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.5f);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 2.0f), std::exp(-1.0f), 1e-6);
    glFogi(GL_FOG_MODE, GL_EXP2);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 2.0f), std::exp(-1.0f), 1e-6);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 4.0f), std::exp(-4.0f), 1e-6);
    /* density 0: no fog */
    glFogf(GL_FOG_DENSITY, 0.0f);
    EXPECT_NEAR(sgl_fog_factor(&c->fog, 4.0f), 1.0f, 1e-6);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(FogTest, Blend)
{
    const float fogc[4] = {0, 0, 1, 1};
    glFogfv(GL_FOG_COLOR, fogc);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 4.0f);
    float rgba[4] = {1, 0, 0, 0.3f};
    sgl_fog_blend(&c->fog, 3.0f, rgba); /* f = 0.25 */
    EXPECT_RGBA(rgba, 0.25f, 0, 0.75f, 0.3f); /* alpha untouched */
}

TEST_F(FogTest, ColourClampedAndIntegerForms)
{
    const float fogc[4] = {2, -1, 0.5f, 1};
    glFogfv(GL_FOG_COLOR, fogc);
    EXPECT_RGBA(c->fog.color, 1, 0, 0.5f, 1);
    const GLint ic[4] = {INT_MAX, 0, INT_MAX / 2, INT_MAX};
    glFogiv(GL_FOG_COLOR, ic);
    EXPECT_NEAR(c->fog.color[0], 1, 1e-6);
    EXPECT_NEAR(c->fog.color[1], 0, 1e-6);
    EXPECT_NEAR(c->fog.color[2], 0.5f, 1e-6);
    const GLint mode = GL_EXP2;
    glFogiv(GL_FOG_MODE, &mode);
    EXPECT_EQ(c->fog.mode, (GLenum)GL_EXP2);
    const float start = 3.5f;
    glFogfv(GL_FOG_START, &start);
    EXPECT_FLOAT_EQ(c->fog.start, 3.5f);
    glFogf(GL_FOG_COLOR, 0.5f); /* scalar form: (0.5, 0, 0, 0), as in Mesa */
    EXPECT_RGBA(c->fog.color, 0.5f, 0, 0, 0);
    glFogf(GL_FOG_INDEX, 4.0f);
    EXPECT_FLOAT_EQ(c->fog.index, 4.0f);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(FogTest, ErrorsChangeNothing)
{
    sgl_fog_state before = c->fog;
    glFogf(GL_FOG_DENSITY, -1.0f);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_VALUE);
    c->error = GL_NO_ERROR;
    glFogi(GL_FOG_MODE, GL_SPECULAR);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    glFogi(GL_FOG_COORD_SRC, GL_LINEAR);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    glFogf(GL_SHININESS, 1.0f);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    c->assembly.inside = true;
    glFogf(GL_FOG_START, 5.0f);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_OPERATION);
    c->assembly.inside = false;
    EXPECT_EQ(std::memcmp(&before, &c->fog, sizeof(before)), 0);
}

TEST_F(FogTest, FogCoordAllowedInsideBeginEnd)
{
    c->assembly.inside = true;
    glFogCoordf(2.5f);
    EXPECT_FLOAT_EQ(c->current.fogcoord, 2.5f);
    glFogCoordd(3.5);
    EXPECT_FLOAT_EQ(c->current.fogcoord, 3.5f);
    const float f = 4.5f;
    glFogCoordfv(&f);
    EXPECT_FLOAT_EQ(c->current.fogcoord, 4.5f);
    const double d = 5.5;
    glFogCoorddvEXT(&d);
    EXPECT_FLOAT_EQ(c->current.fogcoord, 5.5f);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
    c->assembly.inside = false;
}

using ClipPlaneTest = LightTest;

TEST_F(ClipPlaneTest, TransformedByInverseModelview)
{
    /* object plane z >= 0 under a translation by (0,0,-5): in eye space the
     * plane is z_e + 5 >= 0 (spec 2.12: p_eye = p_obj M^-1) */
    sgl_mat4_translation(&c->transform.modelview.m[0], 0, 0, -5);
    const double p[4] = {0, 0, 1, 0};
    glClipPlane(GL_CLIP_PLANE2, p);
    double e[4];
    glGetClipPlane(GL_CLIP_PLANE2, e);
    EXPECT_DOUBLE_EQ(e[0], 0);
    EXPECT_DOUBLE_EQ(e[1], 0);
    EXPECT_DOUBLE_EQ(e[2], 1);
    EXPECT_DOUBLE_EQ(e[3], 5);
    /* under a rotation of 90 degrees about y, object +z is eye +x */
    sgl_mat4_rotation(&c->transform.modelview.m[0], 90, 0, 1, 0);
    const double q[4] = {0, 0, 1, -2};
    glClipPlane(GL_CLIP_PLANE5, q);
    glGetClipPlane(GL_CLIP_PLANE5, e);
    EXPECT_NEAR(e[0], 1, 1e-7);
    EXPECT_NEAR(e[1], 0, 1e-7);
    EXPECT_NEAR(e[2], 0, 1e-7);
    EXPECT_NEAR(e[3], -2, 1e-7);
    /* a point keeps its side: object (0,0,3) -> eye (3,0,0): 3 - 2 >= 0 */
    EXPECT_GT(e[0] * 3 + e[3], 0);
    EXPECT_EQ(c->error, (GLenum)GL_NO_ERROR);
}

TEST_F(ClipPlaneTest, SidePreservedUnderAGeneralModelview)
{
    sgl_mat4 r, t, s, m;
    sgl_mat4_rotation(&r, 30, 1, 2, 3);
    sgl_mat4_translation(&t, 1, -2, 4);
    sgl_mat4_scaling(&s, 2, 0.5f, 3);
    sgl_mat4_mul(&m, &r, &s);
    sgl_mat4_mul(&c->transform.modelview.m[0], &t, &m);
    const double p[4] = {0.3, -0.7, 0.2, 0.4};
    glClipPlane(GL_CLIP_PLANE0, p);
    double e[4];
    glGetClipPlane(GL_CLIP_PLANE0, e);
    /* p_obj . v_obj == p_eye . (M v_obj) for any point */
    const float pts[3][4] = {{1, 2, 3, 1}, {-4, 0.5f, 2, 1}, {0, 0, 0, 1}};
    for (const auto &v : pts) {
        float ve[4];
        sgl_mat4_transform(ve, &c->transform.modelview.m[0], v);
        double obj = p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3];
        double eye = e[0] * ve[0] + e[1] * ve[1] + e[2] * ve[2] + e[3] * ve[3];
        EXPECT_NEAR(obj, eye, 1e-5);
    }
}

TEST_F(ClipPlaneTest, Errors)
{
    const double p[4] = {1, 2, 3, 4};
    double e[4] = {9, 9, 9, 9};
    glClipPlane(GL_CLIP_PLANE0 + 6, p);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    c->error = GL_NO_ERROR;
    glGetClipPlane(GL_CLIP_PLANE0 + 6, e);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_ENUM);
    EXPECT_EQ(e[0], 9);
    c->error = GL_NO_ERROR;
    c->assembly.inside = true;
    glClipPlane(GL_CLIP_PLANE0, p);
    EXPECT_EQ(c->error, (GLenum)GL_INVALID_OPERATION);
    c->assembly.inside = false;
    for (int i = 0; i < SGL_MAX_CLIP_PLANES; i++)
        for (int k = 0; k < 4; k++) EXPECT_EQ(c->transform.clip_plane[i][k], 0.0);
}

} // namespace
