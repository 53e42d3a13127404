// Feedback (GL 2.1 spec 5.3) and selection (5.2) through the gl* entry
// points: buffers, tokens, counts, overflow, hit records, name stack,
// errors. Identity matrices, viewport (0,0,2,2): window = object + 1.
#include "eval_fixture.h"

#include <algorithm>
#include <cmath>

namespace {

using Feedback = EvalTest;
using Select = EvalTest;

TEST_F(Feedback, InitialState)
{
    GLint v;
    glGetIntegerv(GL_RENDER_MODE, &v);
    EXPECT_EQ(v, GL_RENDER);
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    EXPECT_EQ(v, GL_2D);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    EXPECT_EQ(v, 64);
    void *p = &v;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    EXPECT_EQ(p, nullptr);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    EXPECT_EQ(p, nullptr);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Feedback, BufferStateAndErrors)
{
    glFeedbackBuffer(7, GL_3D_COLOR, fb.data());
    GLint v;
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 7);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    EXPECT_EQ(v, GL_3D_COLOR);
    void *p = nullptr;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    EXPECT_EQ(p, fb.data());
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glFeedbackBuffer(-1, GL_2D, fb.data()));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glFeedbackBuffer(4, GL_2D, nullptr));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glFeedbackBuffer(4, GL_RGBA, fb.data()));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_ENUM, glRenderMode(GL_POINT));
    glBegin(GL_POINTS);
    EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    ASSERT_EQ(glRenderMode(GL_FEEDBACK), 0);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glFeedbackBuffer(4, GL_2D, fb.data()));
    glGetIntegerv(GL_RENDER_MODE, &v);
    EXPECT_EQ(v, GL_FEEDBACK);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0);
    // a buffer of size 0 counts as none (as in Mesa); selection without one
    glFeedbackBuffer(0, GL_2D, nullptr);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glRenderMode(GL_FEEDBACK));
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glRenderMode(GL_SELECT));
}

TEST_F(Feedback, VertexLayoutOfEachType)
{
    const GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    const int size[] = {2, 3, 7, 11, 12};
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glTexCoord4f(3, 4, 5, 2);
    for (int t = 0; t < 5; t++) {
        feedback(types[t]);
        glBegin(GL_POINTS);
        glVertex4f(0.5f, -0.5f, 0.5f, 2.0f); // NDC (0.25, -0.25, 0.25)
        glEnd();
        ASSERT_EQ(end_feedback(), 1 + size[t]);
        EXPECT_EQ(fb[0], (GLfloat)GL_POINT_TOKEN);
        EXPECT_FLOAT_EQ(fb[1], 1.25f);
        EXPECT_FLOAT_EQ(fb[2], 0.75f);
        if (size[t] >= 3) {
            EXPECT_FLOAT_EQ(fb[3], 0.625f);
        }
        int c = 4;
        if (types[t] == GL_4D_COLOR_TEXTURE) {
            EXPECT_FLOAT_EQ(fb[c++], 2.0f); // clip w
        }
        if (size[t] >= 7) {
            EXPECT_FLOAT_EQ(fb[c], 0.25f);
            EXPECT_FLOAT_EQ(fb[c + 3], 1.0f);
        }
        if (size[t] >= 11) {
            // texture coordinates as they are, not divided by q
            EXPECT_FLOAT_EQ(fb[c + 4], 3.0f);
            EXPECT_FLOAT_EQ(fb[c + 7], 2.0f);
        }
        EXPECT_EQ(fb[1 + size[t]], -12345.0f) << "wrote past the vertex";
    }
}

TEST_F(Feedback, OverflowCountsButDoesNotWrite)
{
    glFeedbackBuffer(5, GL_2D, fb.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glEnd();
    EXPECT_EQ(glRenderMode(GL_RENDER), -1);
    EXPECT_EQ(fb[4], (GLfloat)0.5f + 0 * 1 + 1.0f); // x of the 2nd point (5th value) is written
    EXPECT_EQ(fb[5], -12345.0f);
    // exactly full is not an overflow
    glFeedbackBuffer(6, GL_2D, fb.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glEnd();
    EXPECT_EQ(glRenderMode(GL_RENDER), 6);
}

TEST_F(Feedback, PassThrough)
{
    glPassThrough(3.0f); // ignored in render mode
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    feedback(GL_2D);
    glPassThrough(7.5f);
    glBegin(GL_POINTS);
    glPassThrough(1.0f);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    ASSERT_EQ(end_feedback(), 2);
    EXPECT_EQ(fb[0], (GLfloat)GL_PASS_THROUGH_TOKEN);
    EXPECT_EQ(fb[1], 7.5f);
}

TEST_F(Feedback, LineTokensFollowTheStippleReset)
{
    feedback(GL_2D);
    glBegin(GL_LINES); // each independent segment resets the stipple
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    glBegin(GL_LINE_LOOP); // the first segment of a strip or loop
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    ASSERT_EQ(end_feedback(), 5 * 5);
    const GLenum want[] = {GL_LINE_RESET_TOKEN, GL_LINE_RESET_TOKEN, GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_LINE_TOKEN};
    for (int i = 0; i < 5; i++) EXPECT_EQ(fb[i * 5], (GLfloat)want[i]) << i;
    // the loop closes back to its first vertex
    EXPECT_FLOAT_EQ(fb[4 * 5 + 3], 1.0f);
    EXPECT_FLOAT_EQ(fb[4 * 5 + 4], 1.0f);
}

TEST_F(Feedback, PolygonsAreClippedCulledAndInTheirMode)
{
    feedback(GL_2D);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(2, 0);   // beyond x = 1: clipped to a quadrilateral
    glVertex2f(0, 0.5f);
    glEnd();
    ASSERT_EQ(end_feedback(), 2 + 4 * 2);
    EXPECT_EQ(fb[0], (GLfloat)GL_POLYGON_TOKEN);
    EXPECT_EQ(fb[1], 4.0f);
    bool on_edge = false;
    for (int i = 0; i < 4; i++) {
        EXPECT_LE(fb[2 + 2 * i], 2.0f);
        on_edge |= fb[2 + 2 * i] == 2.0f && std::fabs(fb[3 + 2 * i] - 1.25f) < 1e-6f;
    }
    EXPECT_TRUE(on_edge) << "no vertex at the clip edge (x = 1, y = 0.25)";

    glEnable(GL_CULL_FACE);
    feedback(GL_2D);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(0, 0.5f); // clockwise: culled
    glVertex2f(0.5f, 0);
    glEnd();
    EXPECT_EQ(end_feedback(), 0);
    glDisable(GL_CULL_FACE);

    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    feedback(GL_2D);
    glBegin(GL_QUADS); // front: 4 boundary edges, not the split diagonal
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(0, 0.5f);
    glEnd();
    ASSERT_EQ(end_feedback(), 4 * 5);
    for (int i = 0; i < 4; i++) EXPECT_EQ(fb[i * 5], (GLfloat)GL_LINE_RESET_TOKEN);
    feedback(GL_2D);
    glEdgeFlag(GL_FALSE);
    glBegin(GL_TRIANGLES); // back: the vertices with edge flag set
    glVertex2f(0, 0);
    glEdgeFlag(GL_TRUE);
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, 0);
    glEnd();
    ASSERT_EQ(end_feedback(), 2 * 3);
    EXPECT_EQ(fb[0], (GLfloat)GL_POINT_TOKEN);
    EXPECT_FLOAT_EQ(fb[2], 1.5f);
}

TEST_F(Feedback, TwoSidedColours)
{
    GLfloat zero[4] = {0, 0, 0, 1}, front[4] = {1, 0, 0, 1}, back[4] = {0, 0, 1, 1};
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_FRONT, GL_EMISSION, front);
    glMaterialfv(GL_BACK, GL_EMISSION, back);
    feedback(GL_3D_COLOR);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(0, 0.5f); // back facing
    glVertex2f(0.5f, 0);
    glEnd();
    ASSERT_EQ(end_feedback(), 2 + 3 * 7);
    EXPECT_EQ(fb[2 + 3], 0.0f);
    EXPECT_EQ(fb[2 + 5], 1.0f);
}

std::vector<GLuint> sel(4096, 0xdeadbeefu);

TEST_F(Select, HitRecords)
{
    std::fill(sel.begin(), sel.end(), 0xdeadbeefu);
    glSelectBuffer((GLsizei)sel.size(), sel.data());
    void *p = nullptr;
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    EXPECT_EQ(p, sel.data());
    ASSERT_EQ(glRenderMode(GL_SELECT), 0);
    glInitNames();
    glPushName(5);
    glBegin(GL_TRIANGLES); // window z 0.25, 0.5, 1.0
    glVertex3f(0, 0, -0.5f);
    glVertex3f(0.5f, 0, 0);
    glVertex3f(0, 0.5f, 1);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -1); // z = 0
    glEnd();
    glLoadName(6); // writes the record of name 5
    glBegin(GL_POINTS);
    glVertex3f(3, 0, 0); // outside: no hit
    glEnd();
    glPushName(7); // nothing hit under 6: no record
    glBegin(GL_LINES);
    glVertex3f(0, 0, 0.5f); // window z 0.75
    glVertex3f(0.5f, 0.5f, 0.5f);
    glEnd();
    GLint depth;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 2);
    EXPECT_EQ(glRenderMode(GL_RENDER), 2);
    const GLuint want[] = {1, 0, 0xffffffffu, 5, 2, 3221225472u, 3221225472u, 6, 7};
    for (size_t i = 0; i < sizeof(want) / sizeof(want[0]); i++) EXPECT_EQ(sel[i], want[i]) << i;
    EXPECT_EQ(sel[9], 0xdeadbeefu);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Select, NameStackErrors)
{
    std::fill(sel.begin(), sel.end(), 0xdeadbeefu);
    // outside selection mode the name stack commands are ignored
    glPushName(1);
    glLoadName(2);
    glPopName();
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    GLint depth = -1;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);

    glSelectBuffer((GLsizei)sel.size(), sel.data());
    glRenderMode(GL_SELECT);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glLoadName(3));
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_UNDERFLOW, glPopName());
    for (int i = 0; i < 64; i++) glPushName(i);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_GL_ERROR_NO_CHANGE(GL_STACK_OVERFLOW, glPushName(64));
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 64);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_OPERATION, glSelectBuffer(4, sel.data()));
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glInitNames();
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0);
    EXPECT_GL_ERROR_NO_CHANGE(GL_INVALID_VALUE, glSelectBuffer(-1, sel.data()));
}

TEST_F(Select, Overflow)
{
    std::fill(sel.begin(), sel.end(), 0xdeadbeefu);
    glSelectBuffer(5, sel.data());
    glRenderMode(GL_SELECT);
    glPushName(1);
    glPushName(2);
    glPushName(3);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    EXPECT_EQ(glRenderMode(GL_RENDER), -1); // 6 values for a buffer of 5
    EXPECT_EQ(sel[4], 2u);
    EXPECT_EQ(sel[5], 0xdeadbeefu);
}

TEST_F(Select, EvaluatedPrimitivesHit)
{
    std::fill(sel.begin(), sel.end(), 0xdeadbeefu);
    GLfloat pts[2][3] = {{-0.5f, -0.5f, -1}, {0.5f, 0.5f, 0}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &pts[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glSelectBuffer((GLsizei)sel.size(), sel.data());
    glRenderMode(GL_SELECT);
    glPushName(42);
    glMapGrid1f(4, 0, 1);
    glEvalMesh1(GL_LINE, 0, 4);
    EXPECT_EQ(glRenderMode(GL_RENDER), 1);
    EXPECT_EQ(sel[0], 1u);
    EXPECT_EQ(sel[1], 0u);
    EXPECT_EQ(sel[2], 2147483648u);
    EXPECT_EQ(sel[3], 42u);
}

} // namespace
