// The pipeline inspector's recorder (src/trace/, SOFTGL_TRACE): the frame
// list and matrix names, and what a traced frame records -- stage values,
// compositions, clipping, culling and a pixel's fragment history -- read
// back from the JSON it writes, on an OSMesa context of the static library.
#include <gtest/gtest.h>

#include "offscreen.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

extern "C" {
#include "trace/trace.h"
}

namespace {

std::string read_all(const std::string &path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string temp_path(const char *name) { return std::string(::testing::TempDir()) + "softgl_trace_" + name + ".json"; }

// The text of one JSON object member, from `key` to the end of its value (a
// crude reader good enough for the recorder's own fixed layout).
bool contains(const std::string &s, const std::string &what) { return s.find(what) != std::string::npos; }

int count(const std::string &s, const std::string &what)
{
    int n = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) n++;
    return n;
}

struct TraceFile {
    std::string path;
    explicit TraceFile(const char *name, const char *frames = "0", const char *pixel = nullptr)
        : path(temp_path(name))
    {
        std::remove(path.c_str());
        EXPECT_TRUE(sgl_trace_configure(path.c_str(), frames, pixel));
    }
    std::string finish()
    {
        sgl_trace_finish();
        return read_all(path);
    }
    ~TraceFile()
    {
        sgl_trace_configure(nullptr, nullptr, nullptr);
        std::remove(path.c_str());
    }
};

void course_triangle_transform(float angle)
{
    // The course's "OpenGL transformations" example: T(2,1,-7) R(angle, y) S(1,-2,1).
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(2.0f, 1.0f, -7.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glScalef(1.0f, -2.0f, 1.0f);
}

} // namespace

TEST(TraceFrames, ParsesLists)
{
    unsigned char bits[4];
    ASSERT_TRUE(sgl_trace_parse_frames("3,10-12", bits, 32));
    for (int k = 0; k < 32; k++) EXPECT_EQ((bits[k / 8] >> (k % 8)) & 1, k == 3 || (k >= 10 && k <= 12)) << k;
    ASSERT_TRUE(sgl_trace_parse_frames("0", bits, 32));
    EXPECT_EQ(bits[0], 1);
    for (const char *bad : {"", "a", "3,", "5-2", "1,,2", "-1", "40", "2-", "1 2"})
        EXPECT_FALSE(sgl_trace_parse_frames(bad, bits, 32)) << bad;
}

TEST(TraceFrames, BadValuesTraceNothing)
{
    EXPECT_FALSE(sgl_trace_configure("/tmp/never.json", "x", nullptr));
    EXPECT_FALSE(sgl_trace_enabled);
    EXPECT_EQ(sgl_trace_active, nullptr);
    EXPECT_FALSE(sgl_trace_configure("/tmp/never.json", "1", "12"));
    EXPECT_FALSE(sgl_trace_enabled);
    sgl_trace_configure(nullptr, nullptr, nullptr);
}

TEST(TraceMatrix, NamesFactors)
{
    char name[128];
    sgl_mat4 m;
    sgl_mat4_identity(&m);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "I");
    sgl_mat4_translation(&m, 2, 1, -7);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "T(2,1,-7)");
    sgl_mat4_scaling(&m, 1, -2, 1);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "S(1,-2,1)");
    sgl_mat4_rotation(&m, 30, 0, 1, 0);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "R(30,0,1,0)");
    // The axis is given with its largest component positive.
    sgl_mat4_rotation(&m, 150, 0, 0, -1);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "R(210,0,0,1)");
    sgl_mat4_rotation(&m, 330, 0, 1, 0);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "R(330,0,1,0)");
    // A half turn is also a scale by -1 on two axes; the scale is named.
    sgl_mat4_rotation(&m, 180, 1, 0, 0);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "S(1,-1,-1)");
    sgl_mat4_frustum(&m, -1, 1, -1, 1, 1, 10);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "P");
    sgl_mat4_ortho(&m, 0, 4, 0, 4, -1, 1);
    sgl_trace_matrix_name(&m, name, sizeof name);
    EXPECT_STREQ(name, "M");
}

TEST(Trace, OffRecordsNothing)
{
    sgl_trace_configure(nullptr, nullptr, nullptr);
    Offscreen c(16, 16);
    ASSERT_TRUE(c.ok());
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 1);
    glVertex2f(10, 1);
    glVertex2f(1, 10);
    glEnd();
    EXPECT_EQ(sgl_trace_active, nullptr);
    EXPECT_FALSE(sgl_trace_enabled);
    glFinish();
    EXPECT_GT(c.count_nonzero(), 0);
}

TEST(Trace, TransformedTriangleStages)
{
    TraceFile tf("stages", "1");
    Offscreen c(64, 64);
    ASSERT_TRUE(c.ok());
    glFinish(); // frame 0: not listed
    EXPECT_NE(sgl_trace_active, nullptr); // frame 1 is being drawn
    course_triangle_transform(30.0f);
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glVertex3f(0, 1, 0);
    glVertex3f(1, 0, 0);
    glEnd();
    glFinish(); // frame 1 ends: written, and the last listed
    EXPECT_EQ(sgl_trace_active, nullptr);
    std::string j = read_all(tf.path);
    ASSERT_TRUE(contains(j, "\"softgl_trace\": 1")) << j.substr(0, 200);
    EXPECT_TRUE(contains(j, "\"frame\": 1,"));
    EXPECT_FALSE(contains(j, "\"frame\": 0,"));
    EXPECT_EQ(count(j, "\"kind\": \"triangle\""), 1);
    EXPECT_TRUE(contains(j, "\"composition\": \"I\u00b7T(2,1,-7)\u00b7R(30,0,1,0)\u00b7S(1,-2,1)\"")) << j;
    EXPECT_TRUE(contains(j, "\"composition\": \"I\u00b7P\""));
    EXPECT_TRUE(contains(j, "\"depth\": 1"));
    // v1 = (0,1,0): S gives (0,-2,0), R leaves it, T gives (2,-1,-7) in eye
    // space (shown though the vertex stage skips eye coordinates without
    // lighting), clip is P*MV*obj = (2, -1, 7*101/99 - 200/99, 7).
    EXPECT_TRUE(contains(j, "\"obj\": [0, 1, 0, 1], \"eye\": [2, -1, -7, 1]")) << j;
    EXPECT_TRUE(contains(j, "\"clip\": [2, -1, ")) << j;
    EXPECT_TRUE(contains(j, "\"image\": \"data:image/png;base64,iVBORw0KGgo"));
    EXPECT_TRUE(contains(j, "\"result\": \"rasterized\""));
    EXPECT_TRUE(contains(j, "\"facing\": \"front\"") || contains(j, "\"facing\": \"back\""));
    std::string closed = tf.finish();
    EXPECT_EQ(closed.substr(closed.size() - 4), "\n]}\n");
}

TEST(Trace, CompositionFollowsTheStack)
{
    TraceFile tf("stack");
    Offscreen c(16, 16);
    ASSERT_TRUE(c.ok());
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glPushMatrix();
    glScalef(2, 2, 2);
    glBegin(GL_POINTS);
    glVertex2f(1, 1);
    glEnd();
    glPopMatrix();
    glBegin(GL_POINTS);
    glVertex2f(1, 1);
    glEnd();
    // A stack never given a factor while tracing: its initial identity.
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0, 0);
    glBegin(GL_POINTS);
    glVertex2f(1, 1);
    glEnd();
    glFinish();
    std::string j = tf.finish();
    EXPECT_TRUE(contains(j, "\"modelview\": {\"m\": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1], \"depth\": 2, "
                            "\"composition\": \"I\u00b7T(1,2,3)\u00b7S(2,2,2)\"}")) << j;
    EXPECT_TRUE(contains(j, "\"depth\": 1, \"composition\": \"I\u00b7T(1,2,3)\"}"));
    EXPECT_TRUE(contains(j, "\"texture0\": {\"m\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], \"depth\": 1, "
                            "\"composition\": \"I\"}"));
    // Its first factor is applied to the identity: I·T.
    EXPECT_TRUE(contains(j, "\"composition\": \"I\u00b7T(0.5,0,0)\"")) << j;
}

TEST(Trace, ClippingAndCulling)
{
    TraceFile tf("clip");
    Offscreen c(32, 32);
    ASSERT_TRUE(c.ok());
    // A clockwise triangle (back facing) with culling of back faces.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2);
    glVertex2f(2, 20);
    glVertex2f(20, 2);
    glEnd();
    glDisable(GL_CULL_FACE);
    // One crossing the near plane (z = 1 in the ortho's -1..1 range is
    // z_ndc = -1; z = 3 is outside): clipped against z >= -w.
    glBegin(GL_TRIANGLES);
    glVertex3f(2, 2, 0);
    glVertex3f(20, 2, 0);
    glVertex3f(2, 20, 3);
    glEnd();
    // A line through the far plane (z = -3 is z_ndc = 3): clipped, drawn.
    glBegin(GL_LINES);
    glVertex3f(2, 30, 0);
    glVertex3f(30, 30, -3);
    glEnd();
    // Entirely outside x <= w: rejected.
    glBegin(GL_TRIANGLES);
    glVertex2f(40, 2);
    glVertex2f(50, 2);
    glVertex2f(40, 9);
    glEnd();
    glFinish();
    std::string j = tf.finish();
    EXPECT_EQ(count(j, "\"kind\": \"triangle\""), 3);
    EXPECT_EQ(count(j, "\"kind\": \"line\""), 1);
    // The line's far end moves to z_ndc = 1, a third of the way: x = 2 + 28/3.
    EXPECT_TRUE(contains(j, "\"clipping\": {\"planes\": [\"z<=w\"], \"vertices\": [{\"clip\": [-0.875, 0.875, 0, 1]"))
        << j;
    EXPECT_TRUE(contains(j, "\"win\": [11.33333")) << j;
    EXPECT_TRUE(contains(j, "\"facing\": \"back\", \"culled\": true, \"result\": \"culled\"")) << j;
    EXPECT_TRUE(contains(j, "\"signed_area\": -162,")) << j; // 18 x 18 / 2, clockwise
    EXPECT_TRUE(contains(j, "\"clipping\": {\"planes\": [\"z>=-w\"], \"vertices\": [")) << j;
    EXPECT_TRUE(contains(j, "\"result\": \"rejected: every vertex outside one clip plane\""));
    EXPECT_TRUE(contains(j, "\"outside\": [\"x<=w\"]"));
}

TEST(Trace, LightingTerms)
{
    TraceFile tf("light");
    Offscreen c(16, 16);
    ASSERT_TRUE(c.ok());
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0); // directional (0,0,1), diffuse and specular 1
    const float half[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, half);
    glMaterialfv(GL_FRONT, GL_SPECULAR, half);
    glMaterialf(GL_FRONT, GL_SHININESS, 2.0f);
    // n . L = 0.6 with the normal (0, 0.8, 0.6); h = (0,0,1): n . h = 0.6, ^2 = 0.36.
    glNormal3f(0.0f, 0.8f, 0.6f);
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 1);
    glVertex2f(10, 1);
    glVertex2f(1, 10);
    glEnd();
    glFinish();
    std::string j = tf.finish();
    EXPECT_EQ(count(j, "{\"light\": 0, \"attenuation\": 1, \"spot\": 1, \"n_dot_l\": 0.60000002"), 3) << j;
    EXPECT_TRUE(contains(j, "\"n_dot_h\": 0.600000024, \"spec_pow\": 0.360000014")) << j;
    EXPECT_TRUE(contains(j, "\"diffuse\": [0.300000012, 0.300000012, 0.300000012]"));
    EXPECT_TRUE(contains(j, "\"specular\": [0.180000007, 0.180000007, 0.180000007]"));
    EXPECT_TRUE(contains(j, "\"color\": [0.519999981, 0.519999981, 0.519999981, 1]")); // 0.2*0.2 ambient + 0.3 + 0.18
}

TEST(Trace, PixelHistory)
{
    TraceFile tf("pixel", "0", "8,8");
    Offscreen c(16, 16);
    ASSERT_TRUE(c.ok());
    EXPECT_TRUE(sgl_trace_pixel_active);
    glEnable(GL_DEPTH_TEST);
    // Near red square, then a far green one behind it: the second fragment
    // at (8, 8) fails the depth test; then the alpha test rejects a third.
    glColor3f(1, 0, 0);
    glRectf(0, 0, 16, 16); // z = 0
    glColor3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, -0.5f); // farther (z_ndc = 0.5)
    glVertex3f(16, 0, -0.5f);
    glVertex3f(16, 16, -0.5f);
    glVertex3f(0, 16, -0.5f);
    glEnd();
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(0, 0, 1, 0.25f);
    glRectf(4, 4, 12, 12);
    glFinish();
    std::string j = tf.finish();
    size_t p = j.find("\"pixel\": {\"x\": 8, \"y\": 8");
    ASSERT_NE(p, std::string::npos) << j;
    std::string h = j.substr(p);
    size_t w = h.find("\"fate\": \"written\""), d = h.find("\"fate\": \"rejected: depth test\""),
           a = h.find("\"fate\": \"rejected: alpha test\"");
    ASSERT_NE(w, std::string::npos) << h;
    ASSERT_NE(d, std::string::npos) << h;
    ASSERT_NE(a, std::string::npos) << h;
    EXPECT_LT(w, d);
    EXPECT_LT(d, a);
    EXPECT_EQ(count(h, "\"fate\""), 3);
    EXPECT_TRUE(contains(h, "\"final_color\": [1, 0, 0, 1]")) << h;
    // The image is the same as without tracing (the general path).
    EXPECT_EQ(c.at(8, 8)[0], 255);
    EXPECT_EQ(c.at(8, 8)[1], 0);
}
