// Evaluator state, errors and evaluations through the gl* entry points
// (GL 2.1 spec 5.1, table 6.26). Evaluated vertices are observed in
// feedback mode: with identity matrices and viewport (0,0,2,2), window
// x = x + 1, y = y + 1, z = (z + 1) / 2.
#include "eval_fixture.h"

#include <cmath>

namespace {

const GLenum kMap1[] = {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
                        GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
                        GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4};
const int kK[] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
const float kInitial[9][4] = {{1, 1, 1, 1}, {1}, {0, 0, 1}, {0}, {0, 0}, {0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0}, {0, 0, 0, 1}};

double bern(int n, int i, double t)
{
    double c = 1;
    for (int k = 1; k <= i; k++) c = c * (n - i + k) / k;
    return c * std::pow(t, i) * std::pow(1 - t, n - i);
}

using EvalApi = EvalTest;

TEST_F(EvalApi, InitialMaps)
{
    for (int i = 0; i < 9; i++)
        for (GLenum base : {GL_MAP1_COLOR_4, GL_MAP2_COLOR_4}) {
            GLenum t = base + i;
            bool two = base == GL_MAP2_COLOR_4;
            GLint order[2] = {-1, -1};
            glGetMapiv(t, GL_ORDER, order);
            EXPECT_EQ(order[0], 1);
            EXPECT_EQ(order[1], two ? 1 : -1); // one value for MAP1
            GLfloat dom[4] = {-1, -1, -1, -1};
            glGetMapfv(t, GL_DOMAIN, dom);
            EXPECT_EQ(dom[0], 0.0f);
            EXPECT_EQ(dom[1], 1.0f);
            EXPECT_EQ(dom[2], two ? 0.0f : -1.0f);
            GLdouble c[4];
            glGetMapdv(t, GL_COEFF, c);
            for (int k = 0; k < kK[i]; k++) EXPECT_EQ(c[k], kInitial[i][k]) << std::hex << t;
            EXPECT_FALSE(glIsEnabled(t));
        }
    EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(EvalApi, InitialGridsAndLimits)
{
    GLint i1 = 0, i2[2] = {0, 0}, mo = 0;
    GLfloat d1[2], d2[4];
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &i1);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, i2);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, d1);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, d2);
    glGetIntegerv(GL_MAX_EVAL_ORDER, &mo);
    EXPECT_EQ(i1, 1);
    EXPECT_EQ(i2[0], 1);
    EXPECT_EQ(i2[1], 1);
    EXPECT_EQ(d1[0], 0.0f);
    EXPECT_EQ(d1[1], 1.0f);
    EXPECT_EQ(d2[0], 0.0f);
    EXPECT_EQ(d2[1], 1.0f);
    EXPECT_EQ(d2[2], 0.0f);
    EXPECT_EQ(d2[3], 1.0f);
    EXPECT_EQ(mo, 30); // Mesa's MAX_EVAL_ORDER
}

TEST_F(EvalApi, EnablesAreStateVariables)
{
    for (GLenum t : kMap1) {
        glEnable(t);
        EXPECT_TRUE(glIsEnabled(t));
        glEnable(t + 0x20);
        GLboolean b = GL_FALSE;
        glGetBooleanv(t + 0x20, &b);
        EXPECT_TRUE(b);
        glDisable(t);
        EXPECT_FALSE(glIsEnabled(t));
    }
    glEnable(GL_AUTO_NORMAL);
    EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(EvalApi, Map1StoresPointsWithStride)
{
    // stride 5 > k = 3: the extra values are skipped
    GLfloat pts[3 * 5] = {1, 2, 3, 99, 99, 4, 5, 6, 99, 99, 7, 8, 9.5f, 99, 99};
    glMap1f(GL_MAP1_VERTEX_3, -2.0f, 3.0f, 5, 3, pts);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLfloat c[9], dom[2];
    GLint order;
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, c);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, dom);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    const float want[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9.5f};
    for (int i = 0; i < 9; i++) EXPECT_EQ(c[i], want[i]);
    EXPECT_EQ(dom[0], -2.0f);
    EXPECT_EQ(dom[1], 3.0f);
    EXPECT_EQ(order, 3);
    GLint ci[9];
    glGetMapiv(GL_MAP1_VERTEX_3, GL_COEFF, ci); // rounded (spec 6.1.2)
    EXPECT_EQ(ci[8], 10);
    EXPECT_EQ(ci[0], 1);
}

TEST_F(EvalApi, Map2StoresPointsUMajor)
{
    // 2 (u) x 3 (v) points of TEXTURE_COORD_2, v-major in memory (vstride 2,
    // ustride 6); GetMap returns them u-major.
    GLdouble pts[12];
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 2; i++) {
            pts[i * 2 + j * 4 + 0] = 10 * i + j;
            pts[i * 2 + j * 4 + 1] = -(10 * i + j);
        }
    glMap2d(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 5, 7, 4, 3, pts);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLfloat c[12], dom[4];
    GLint order[2];
    glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, c);
    glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, dom);
    glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER, order);
    EXPECT_EQ(order[0], 2);
    EXPECT_EQ(order[1], 3);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++) {
            EXPECT_EQ(c[(i * 3 + j) * 2], 10 * i + j);
            EXPECT_EQ(c[(i * 3 + j) * 2 + 1], -(10 * i + j));
        }
    EXPECT_EQ(dom[2], 5.0f);
    EXPECT_EQ(dom[3], 7.0f);
}

TEST_F(EvalApi, MapErrorsChangeNothing)
{
    GLfloat p[30 * 4 * 31] = {0};
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, nullptr));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glMap1f(GL_VERTEX_ARRAY, 0, 1, 3, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p));
    // stride is checked against k before the dimension (Mesa's order)
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1f(GL_MAP2_VERTEX_3, 0, 1, 1, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap1d(GL_MAP1_COLOR_4, 0, 1, 3, 2, (GLdouble *)p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 2, 2, 6, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 31, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 0, 0, 1, 6, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
    // texture unit 1 active: INVALID_OPERATION, as Mesa
    glActiveTexture(GL_TEXTURE1);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, p));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
    glActiveTexture(GL_TEXTURE0);
    // between glBegin and glEnd
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    GLint order;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 1);
    // order 30 is fine
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 30, p);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(EvalApi, GetMapAndGridErrors)
{
    GLfloat v[4];
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glGetMapfv(GL_TEXTURE_2D, GL_ORDER, v));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, v));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMapGrid1f(0, 0, 1));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glMapGrid2f(1, 0, 1, -1, 0, 1));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glEvalMesh1(GL_FILL, 0, 1));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1));
    glMapGrid1d(3, 2.0, 2.0); // u1 == u2 is allowed for grids
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    glMapGrid2d(4, 0.5, 1.5, 6, -1, 1);
    GLint seg[2];
    GLdouble dom[4];
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
    glGetDoublev(GL_MAP2_GRID_DOMAIN, dom);
    EXPECT_EQ(seg[0], 4);
    EXPECT_EQ(seg[1], 6);
    EXPECT_EQ(dom[0], 0.5);
    EXPECT_EQ(dom[3], 1.0);
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 1);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glMapGrid1f(2, 0, 1);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glBegin(GL_POINTS); // EvalCoord and EvalPoint are allowed inside
    glEvalCoord1f(0.5f);
    glEvalPoint2(1, 1);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

const GLfloat kCubic[4][3] = {{-0.8f, -0.5f, 0.2f}, {-0.2f, 0.9f, -0.4f}, {0.4f, -0.7f, 0.6f}, {0.9f, 0.3f, 0}};

void expect_cubic(const GLfloat *fbv, double t)
{
    for (int c = 0; c < 3; c++) {
        double p = 0;
        for (int i = 0; i < 4; i++) p += bern(3, i, t) * kCubic[i][c];
        double win = c < 2 ? p + 1 : (p + 1) / 2;
        EXPECT_NEAR(fbv[c], win, 1e-6) << "t " << t << " component " << c;
    }
}

TEST_F(EvalApi, EvalCoord1IsTheBernsteinSum)
{
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, 6.0f, 3, 4, &kCubic[0][0]); // domain [2, 6]
    glEnable(GL_MAP1_VERTEX_3);
    feedback(GL_3D);
    glBegin(GL_POINTS);
    const double us[] = {2, 3, 4.5, 5.2, 6};
    for (double u : us) glEvalCoord1d(u);
    glEnd();
    ASSERT_EQ(end_feedback(), 5 * 4);
    for (int i = 0; i < 5; i++) {
        EXPECT_EQ(fb[i * 4], (GLfloat)GL_POINT_TOKEN);
        expect_cubic(&fb[i * 4 + 1], (us[i] - 2) / 4);
    }
}

TEST_F(EvalApi, NoVertexMapNoVertex)
{
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 1, kInitial[0]);
    glEnable(GL_MAP1_COLOR_4);
    feedback(GL_3D);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glMapGrid1f(4, 0, 1);
    glEvalMesh1(GL_POINT, 0, 4);
    EXPECT_EQ(end_feedback(), 0);
}

TEST_F(EvalApi, EvaluatedAttributesLeaveCurrentValuesAlone)
{
    const GLfloat col[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 0.5f}};
    const GLfloat tex[2][3] = {{0, 1, 2}, {4, 5, 6}};
    const GLfloat tex1[2] = {7, 9};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &kCubic[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &col[0][0]);
    glMap1f(GL_MAP1_TEXTURE_COORD_3, 0, 1, 3, 2, &tex[0][0]);
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, tex1);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glEnable(GL_MAP1_TEXTURE_COORD_3); // the larger texture map wins
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glTexCoord4f(-1, -2, -3, -4);
    feedback(GL_3D_COLOR_TEXTURE);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.25f);
    glEnd();
    ASSERT_EQ(end_feedback(), 12);
    expect_cubic(&fb[1], 0.25);
    const float want_c[4] = {0.75f, 0, 0.25f, 0.875f}, want_t[4] = {1, 2, 3, 1};
    for (int k = 0; k < 4; k++) {
        EXPECT_NEAR(fb[4 + k], want_c[k], 1e-6);
        EXPECT_NEAR(fb[8 + k], want_t[k], 1e-6);
    }
    GLfloat c[4], t[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    EXPECT_EQ(c[0], 0.1f);
    EXPECT_EQ(c[3], 0.4f);
    EXPECT_EQ(t[0], -1.0f);
    EXPECT_EQ(t[3], -4.0f);
    // Only TEXTURE_COORD_1: (s, 0, 0, 1)
    glDisable(GL_MAP1_TEXTURE_COORD_3);
    feedback(GL_3D_COLOR_TEXTURE);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    ASSERT_EQ(end_feedback(), 12);
    EXPECT_NEAR(fb[8], 8.0f, 1e-6);
    EXPECT_EQ(fb[9], 0.0f);
    EXPECT_EQ(fb[10], 0.0f);
    EXPECT_EQ(fb[11], 1.0f);
}

TEST_F(EvalApi, Vertex4WinsAndCarriesW)
{
    const GLfloat v4[2][4] = {{0, 0, 0, 1}, {1, 1, 0, 3}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &kCubic[0][0]);
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, &v4[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_VERTEX_4);
    feedback(GL_4D_COLOR_TEXTURE);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f); // (0.5, 0.5, 0, 2): NDC (0.25, 0.25, 0)
    glEnd();
    ASSERT_EQ(end_feedback(), 13);
    EXPECT_NEAR(fb[1], 1.25f, 1e-6);
    EXPECT_NEAR(fb[2], 1.25f, 1e-6);
    EXPECT_NEAR(fb[3], 0.5f, 1e-6);
    EXPECT_NEAR(fb[4], 2.0f, 1e-6);
}

TEST_F(EvalApi, MeshesAreTheirCommandSequences)
{
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &kCubic[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(10, 0.2f, 0.7f);
    feedback(GL_3D);
    glEvalMesh1(GL_POINT, 3, 8);
    ASSERT_EQ(end_feedback(), 6 * 4);
    for (int i = 3; i <= 8; i++) expect_cubic(&fb[(i - 3) * 4 + 1], 0.2 + i * 0.05);
    feedback(GL_3D);
    glEvalMesh1(GL_LINE, 0, 10);
    ASSERT_EQ(end_feedback(), 10 * 7); // one strip of 10 segments
    EXPECT_EQ(fb[0], (GLfloat)GL_LINE_RESET_TOKEN);
    EXPECT_EQ(fb[7], (GLfloat)GL_LINE_TOKEN);
    expect_cubic(&fb[67], 0.7);
    feedback(GL_3D);
    glBegin(GL_POINTS);
    glEvalPoint1(4);
    glEnd();
    ASSERT_EQ(end_feedback(), 4);
    expect_cubic(&fb[1], 0.4);

    GLfloat plane[2][2][3] = {{{-1, -1, 0}, {-1, 1, 0}}, {{1, -1, 0}, {1, 1, 0}}};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(4, 0, 1, 3, 0, 1);
    feedback(GL_2D);
    glEvalMesh2(GL_FILL, 1, 4, 0, 3);
    EXPECT_EQ(end_feedback(), 3 * 3 * 2 * (2 + 3 * 2)); // 18 triangles
    feedback(GL_2D);
    glEvalMesh2(GL_LINE, 0, 4, 0, 3);
    EXPECT_EQ(end_feedback(), (4 * 4 + 5 * 3) * 5); // 4 rows of 4, 5 columns of 3 segments
    feedback(GL_2D);
    glEvalMesh2(GL_POINT, 0, 2, 1, 2);
    ASSERT_EQ(end_feedback(), 6 * 3);
    // v outer, u inner: (u0,v1) (u1,v1) (u2,v1) (u0,v2) ...; window x = 2u, y = 2v
    EXPECT_NEAR(fb[1], 0.0f, 1e-6);
    EXPECT_NEAR(fb[2], 2.0f / 3, 1e-6);
    EXPECT_NEAR(fb[4], 0.5f, 1e-6);
    EXPECT_NEAR(fb[11], 4.0f / 3, 1e-6);
    feedback(GL_2D);
    glBegin(GL_POINTS);
    glEvalPoint2(3, 2);
    glEnd();
    ASSERT_EQ(end_feedback(), 3);
    EXPECT_NEAR(fb[1], 1.5f, 1e-6);
    EXPECT_NEAR(fb[2], 4.0f / 3, 1e-6);
}

// Lit with one directional light along l and diffuse 1, nothing else: the
// fed-back red channel is max(0, n . l).
void unit_light(const float l[3])
{
    GLfloat pos[4] = {l[0], l[1], l[2], 0}, one[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, one);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, one);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
}

TEST_F(EvalApi, AutoNormalIsTheNormalizedCrossProduct)
{
    // z = a bump: P_ij = (x_i, y_j, h_ij), 3x3
    GLfloat p[3][3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            p[i][j][0] = -0.8f + 0.8f * i;
            p[i][j][1] = -0.8f + 0.8f * j;
            p[i][j][2] = (i == 1 && j == 1) ? 0.9f : 0.1f * (i - j);
        }
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, &p[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    const float l[3] = {0.36f, 0.48f, 0.8f};
    unit_light(l);
    feedback(GL_3D_COLOR);
    glBegin(GL_POINTS);
    const double st[][2] = {{0.3, 0.6}, {0.5, 0.5}, {0.9, 0.1}, {0, 0}};
    for (auto &s : st) glEvalCoord2d(s[0], s[1]);
    glEnd();
    ASSERT_EQ(end_feedback(), 4 * 8);
    for (int q = 0; q < 4; q++) {
        double du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                for (int c = 0; c < 3; c++) {
                    // derivatives of the Bernstein basis of degree 2
                    double bu = bern(2, i, st[q][0]), bv = bern(2, j, st[q][1]);
                    double dbu = 2 * ((i > 0 ? bern(1, i - 1, st[q][0]) : 0) - (i < 2 ? bern(1, i, st[q][0]) : 0));
                    double dbv = 2 * ((j > 0 ? bern(1, j - 1, st[q][1]) : 0) - (j < 2 ? bern(1, j, st[q][1]) : 0));
                    du[c] += dbu * bv * p[i][j][c];
                    dv[c] += bu * dbv * p[i][j][c];
                }
        double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
        double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double ndotl = (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / len;
        EXPECT_NEAR(fb[q * 8 + 4], std::fmax(0.0, ndotl), 2e-5) << "point " << q;
    }
    // Swapping the parameter axes flips the normal: unlit from this side.
    GLfloat t[3][3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int c = 0; c < 3; c++) t[i][j][c] = p[j][i][c];
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, &t[0][0][0]);
    feedback(GL_3D_COLOR);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.5f, 0.5f);
    glEnd();
    ASSERT_EQ(end_feedback(), 8);
    EXPECT_EQ(fb[4], 0.0f);
}

TEST_F(EvalApi, AttribStackSavesTheEvalGroup)
{
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid1f(5, 0.25f, 0.5f);
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP1_NORMAL);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(9, -1, 1);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_MAP2_VERTEX_3));
    EXPECT_FALSE(glIsEnabled(GL_MAP1_NORMAL));
    EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
    GLint n;
    GLfloat d[2];
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &n);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, d);
    EXPECT_EQ(n, 5);
    EXPECT_EQ(d[0], 0.25f);
    EXPECT_EQ(d[1], 0.5f);
    // GL_ENABLE_BIT: the enables, not the grid (table 6.26)
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(9, -1, 1);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &n);
    EXPECT_EQ(n, 9);
    // the maps themselves belong to no group
    GLfloat p[2] = {3, 4};
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, p);
    glPopAttrib();
    GLint order;
    glGetMapiv(GL_MAP1_INDEX, GL_ORDER, &order);
    EXPECT_EQ(order, 2);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(EvalApi, DisplayListsRecordMapsAndMeshes)
{
    GLfloat pts[4][3];
    std::memcpy(pts, kCubic, sizeof(pts));
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &pts[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(4, 0, 1);
    glEvalMesh1(GL_POINT, 0, 4);
    glEndList();
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint order;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 1); // GL_COMPILE: not executed
    pts[0][0] = 100; // the list holds a copy
    feedback(GL_3D);
    glCallList(list);
    ASSERT_EQ(end_feedback(), 5 * 4);
    for (int i = 0; i <= 4; i++) expect_cubic(&fb[i * 4 + 1], i / 4.0);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 4);
}

} // namespace
