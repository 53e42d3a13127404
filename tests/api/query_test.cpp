// Occlusion queries (GL 2.1 spec 4.1.7, 6.1.12; GL_ARB_occlusion_query) on
// an OSMesa context: state, every error, and exact sample counts (the fill
// convention makes a glRecti of w x h window pixels exactly w*h fragments).
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "offscreen.h"

namespace {

class Query : public ::testing::Test {
protected:
    Offscreen canvas{64, 64};
    void SetUp() override
    {
        ASSERT_TRUE(canvas.ok());
        ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    }

    GLuint count(void (*draw)())
    {
        GLuint q = 0;
        glGenQueries(1, &q);
        glBeginQuery(GL_SAMPLES_PASSED, q);
        draw();
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint available = 0, result = 12345;
        glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &available);
        glGetQueryObjectuiv(q, GL_QUERY_RESULT, &result);
        EXPECT_EQ(available, (GLuint)GL_TRUE);
        glDeleteQueries(1, &q);
        return result;
    }
};

TEST_F(Query, CountsFragmentsThatPassTheDepthTest)
{
    EXPECT_EQ(count([] { glRecti(10, 10, 20, 20); }), 100u);
    // Depth test: a nearer rectangle first, then one behind it over half.
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.5f), glVertex3f(10, 0, 0.5f), glVertex3f(10, 20, 0.5f), glVertex3f(0, 20, 0.5f);
    glEnd();
    EXPECT_EQ(count([] {
                  glBegin(GL_QUADS); /* 20 x 20 at z = 0.8 (behind): the left half fails */
                  glVertex3f(0, 0, -0.8f), glVertex3f(20, 0, -0.8f), glVertex3f(20, 20, -0.8f), glVertex3f(0, 20, -0.8f);
                  glEnd();
              }),
              200u);
    // Fragments count with colour writes off, and the fast path's state.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    EXPECT_EQ(count([] { glRecti(30, 30, 35, 40); }), 50u);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // glClear draws no fragments; points and lines do.
    EXPECT_EQ(count([] { glClear(GL_COLOR_BUFFER_BIT); }), 0u);
    EXPECT_EQ(count([] {
                  glBegin(GL_POINTS);
                  glVertex2f(5.5f, 5.5f), glVertex2f(7.5f, 5.5f), glVertex2f(9.5f, 5.5f);
                  glEnd();
              }),
              3u);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Query, ObjectsAndState)
{
    GLuint q[2];
    glGenQueries(2, q);
    EXPECT_NE(q[0], 0u);
    EXPECT_NE(q[0], q[1]);
    EXPECT_FALSE(glIsQuery(q[0])); // a name, not yet a query object
    GLint bits = 0, cur = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    EXPECT_GE(bits, 32); // GL 2.1 table 6.39 asks for at least 32 bits
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    EXPECT_TRUE(glIsQuery(q[0]));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    EXPECT_EQ(cur, (GLint)q[0]);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    EXPECT_EQ(cur, 0);
    // An ungenerated name becomes a query object at glBeginQuery (GL 2.1).
    glBeginQuery(GL_SAMPLES_PASSED, 777);
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_TRUE(glIsQuery(777));
    glDeleteQueries(2, q);
    EXPECT_FALSE(glIsQuery(q[0]));
    // Deleting the active query ends it.
    glBeginQuery(GL_SAMPLES_PASSED, 778);
    GLuint del = 778;
    glDeleteQueries(1, &del);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    EXPECT_EQ(cur, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

TEST_F(Query, Errors)
{
    GLuint q = 0;
    glGenQueries(-1, &q);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glDeleteQueries(-1, &q);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_VALUE);
    glGenQueries(1, &q);
    glBeginQuery(GL_TEXTURE_2D, q);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    EXPECT_FALSE(glIsQuery(q)); // nothing changed
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // none active
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glBeginQuery(GL_SAMPLES_PASSED, q + 1);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // one already active
    GLuint r = 99;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &r);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // active
    EXPECT_EQ(r, 99u);
    glEndQuery(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_TEXTURE_2D, &r);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glGetQueryObjectuiv(4242, GL_QUERY_RESULT, &r);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // not a query object
    GLint v;
    glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION); // inside glBegin/glEnd
    GLint cur = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    EXPECT_EQ(cur, 0);
}

} // namespace
