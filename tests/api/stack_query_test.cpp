// Matrix stacks through the entry points (spec 2.11.2: depths, overflow,
// underflow) and state set by real commands read back through glGet.
#include "api_test.h"

#include <cmath>

class StackQueryTest : public ApiTest {
protected:
    GLint geti(GLenum pname)
    {
        GLint v = -12345;
        glGetIntegerv(pname, &v);
        return v;
    }
    // Fill a stack of mode to its maximum depth, check the next push
    // overflows without changing anything, then pop it back and underflow.
    void exercise_stack(GLenum mode, GLenum depth_pname, GLenum max_pname, GLint want_max)
    {
        glMatrixMode(mode);
        GLint max = geti(max_pname);
        ASSERT_EQ(max, want_max);
        ASSERT_EQ(geti(depth_pname), 1);
        for (int i = 1; i < max; i++) {
            glTranslatef((float)i, 0, 0);
            glPushMatrix();
        }
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
        EXPECT_EQ(geti(depth_pname), max);
        EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_OVERFLOW, glPushMatrix());
        EXPECT_EQ(geti(depth_pname), max);
        // The pushed copy equals the matrix below it: x translation 1+...+(max-1).
        GLfloat m[16];
        glGetFloatv(mode == GL_MODELVIEW ? GL_MODELVIEW_MATRIX
                    : mode == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_TEXTURE_MATRIX, m);
        EXPECT_FLOAT_EQ(m[12], (float)(max - 1) * (float)max / 2.0f);
        for (int i = 1; i < max; i++) glPopMatrix();
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
        EXPECT_EQ(geti(depth_pname), 1);
        EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopMatrix());
        EXPECT_EQ(geti(depth_pname), 1);
        glLoadIdentity();
    }
};

TEST_F(StackQueryTest, ModelviewStackIs32Deep)
{
    exercise_stack(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, 32);
}

TEST_F(StackQueryTest, ProjectionStackIs32Deep)
{
    exercise_stack(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, 32);
}

TEST_F(StackQueryTest, TextureStacksAre10DeepPerUnit)
{
    exercise_stack(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 10);
    // Each unit has its own stack.
    glMatrixMode(GL_TEXTURE);
    glActiveTexture(GL_TEXTURE1);
    glPushMatrix();
    glPushMatrix();
    EXPECT_EQ(geti(GL_TEXTURE_STACK_DEPTH), 3);
    glActiveTexture(GL_TEXTURE0);
    EXPECT_EQ(geti(GL_TEXTURE_STACK_DEPTH), 1);
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopMatrix());
    glActiveTexture(GL_TEXTURE1);
    glPopMatrix();
    glPopMatrix();
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(StackQueryTest, CourseExampleModelviewIsITRS)
{
    // The course's example: glTranslatef(2,1,-7), glRotatef(a,0,1,0),
    // glScalef(1,-2,1) leaves I*T*R*S on the model-view stack.
    const float a = 30.0f;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(2, 1, -7);
    glRotatef(a, 0, 1, 0);
    glScalef(1, -2, 1);
    const double r = a * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    // Row-major T*R*S.
    const double want[4][4] = {{c, 0, s, 2}, {0, -2, 0, 1}, {-s, 0, c, -7}, {0, 0, 0, 1}};
    GLdouble col[16], row[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, col);
    glGetDoublev(GL_TRANSPOSE_MODELVIEW_MATRIX, row);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            EXPECT_NEAR(col[j * 4 + i], want[i][j], 1e-6) << i << "," << j;
            EXPECT_NEAR(row[i * 4 + j], want[i][j], 1e-6) << i << "," << j;
        }
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(StackQueryTest, CommandsAreVisibleThroughGet)
{
    glViewport(1, 2, 100000, 50);  // width clamped to GL_MAX_VIEWPORT_DIMS
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[0], 1);
    EXPECT_EQ(vp[1], 2);
    EXPECT_EQ(vp[2], 16384);
    EXPECT_EQ(vp[3], 50);
    glDepthRange(-1, 2);  // clamped to [0,1]
    GLdouble dr[2];
    glGetDoublev(GL_DEPTH_RANGE, dr);
    EXPECT_EQ(dr[0], 0.0);
    EXPECT_EQ(dr[1], 1.0);
    glColor4ub(255, 0, 51, 255);
    GLfloat col[4];
    glGetFloatv(GL_CURRENT_COLOR, col);
    EXPECT_FLOAT_EQ(col[0], 1.0f);
    EXPECT_FLOAT_EQ(col[2], 0.2f);
    glNormal3f(0, 1, 0);
    GLint n[3];
    glGetIntegerv(GL_CURRENT_NORMAL, n);
    EXPECT_EQ(n[1], 2147483647);
    glEdgeFlag(GL_FALSE);
    GLboolean ef = GL_TRUE;
    glGetBooleanv(GL_EDGE_FLAG, &ef);
    EXPECT_EQ(ef, GL_FALSE);
    glLineStipple(3, 0xabcd);
    EXPECT_EQ(geti(GL_LINE_STIPPLE_REPEAT), 3);
    EXPECT_EQ(geti(GL_LINE_STIPPLE_PATTERN), 0xabcd);
    glPolygonMode(GL_BACK, GL_POINT);
    GLint pm[2];
    glGetIntegerv(GL_POLYGON_MODE, pm);
    EXPECT_EQ(pm[0], GL_FILL);
    EXPECT_EQ(pm[1], GL_POINT);
    glStencilFuncSeparate(GL_BACK, GL_GREATER, 5, 0x0f);
    EXPECT_EQ(geti(GL_STENCIL_BACK_FUNC), GL_GREATER);
    EXPECT_EQ(geti(GL_STENCIL_BACK_REF), 5);
    EXPECT_EQ(geti(GL_STENCIL_BACK_VALUE_MASK), 0x0f);
    EXPECT_EQ(geti(GL_STENCIL_FUNC), GL_ALWAYS);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    EXPECT_EQ(geti(GL_BLEND_SRC), GL_SRC_ALPHA);
    EXPECT_EQ(geti(GL_BLEND_DST_RGB), GL_ONE_MINUS_SRC_ALPHA);
    EXPECT_EQ(geti(GL_BLEND_SRC_ALPHA), GL_ONE);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    EXPECT_EQ(geti(GL_PACK_ALIGNMENT), 8);
    glClientActiveTexture(GL_TEXTURE2);
    EXPECT_EQ(geti(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE2);
    static const short v[8] = {};
    glTexCoordPointer(2, GL_SHORT, 4, v);
    EXPECT_EQ(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 2);
    EXPECT_EQ(geti(GL_TEXTURE_COORD_ARRAY_TYPE), GL_SHORT);
    EXPECT_EQ(geti(GL_TEXTURE_COORD_ARRAY_STRIDE), 4);
    void *p = nullptr;
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    EXPECT_EQ(p, (const void *)v);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    EXPECT_EQ(geti(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    EXPECT_EQ(geti(GL_FOG_MODE), GL_LINEAR);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(StackQueryTest, AttribStackAroundRealCommands)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glLineWidth(4);
    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glLineWidth(2);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
    EXPECT_EQ(geti(GL_DEPTH_FUNC), GL_LEQUAL);
    GLfloat w;
    glGetFloatv(GL_LINE_WIDTH, &w);
    EXPECT_EQ(w, 2.0f);  // the line group was not pushed

    glMatrixMode(GL_PROJECTION);
    glPushAttrib(GL_TRANSFORM_BIT);
    glMatrixMode(GL_TEXTURE);
    glPopAttrib();
    EXPECT_EQ(geti(GL_MATRIX_MODE), GL_PROJECTION);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glEnableClientState(GL_COLOR_ARRAY);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glDisableClientState(GL_COLOR_ARRAY);
    glPopClientAttrib();
    EXPECT_EQ(geti(GL_UNPACK_ALIGNMENT), 2);
    EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), GL_TRUE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}
