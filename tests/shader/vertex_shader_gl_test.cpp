// Vertex shaders through the GL API (GL 2.1 spec 2.15): glShaderSource,
// glCompileShader, glLinkProgram, glUseProgram, then drawing and
// glReadPixels. A shader that does what fixed function does gives its
// image (exactly for ftransform and the colour, within 1 for per-vertex
// lighting); attributes bound by location, user varyings through
// clipping, two-sided colours, gl_PointSize and glRasterPos.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "offscreen.h"
#include "vertex_scene.h"

namespace {

constexpr int W = 64, H = 64;

GLuint compile(GLenum stage, const char *src)
{
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    char log[4096] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return s;
}

// A linked program of a vertex shader and, when fs is not null, a
// fragment shader; 0 (with the log as a failure) when linking fails.
GLuint program(const char *vs, const char *fs = nullptr, const char *attrib1 = nullptr)
{
    GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, vs));
    if (fs) glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs));
    if (attrib1) glBindAttribLocation(p, 1, attrib1);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    char log[4096] = "";
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return ok ? p : 0;
}

struct VertexShader : ::testing::Test {
    Offscreen canvas{W, H};
    void SetUp() override { ASSERT_TRUE(canvas.ok()); }
    void TearDown() override { glUseProgram(0); }
    std::vector<uint8_t> read()
    {
        std::vector<uint8_t> out(size_t(W) * H * 4);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
        return out;
    }
    void clear() { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
    static int lit(const std::vector<uint8_t> &img)
    {
        int n = 0;
        for (size_t i = 0; i < img.size(); i += 4) n += img[i] || img[i + 1] || img[i + 2];
        return n;
    }
    // The largest difference of any channel between two images.
    static int max_diff(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b)
    {
        int d = 0;
        for (size_t i = 0; i < a.size(); i++) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
        return d;
    }
};

TEST_F(VertexShader, FtransformAndGlColorGiveTheFixedFunctionImage)
{
    draw_scene();
    std::vector<uint8_t> fixed = read();
    ASSERT_GT(lit(fixed), W * H / 16);
    GLuint p = program("void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }");
    ASSERT_NE(p, 0u);
    glUseProgram(p);
    clear();
    draw_scene();
    std::vector<uint8_t> shaded = read();
    EXPECT_EQ(max_diff(fixed, shaded), 0);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    // the matrices are uniforms read at each draw: a changed model-view
    // moves the shaded image as it moves the fixed-function one
    glUseProgram(0);
    clear();
    glTranslatef(0.2f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex3f(-0.5f, -0.5f, 0); glVertex3f(0.5f, -0.5f, 0); glVertex3f(0, 0.5f, 0);
    glEnd();
    fixed = read();
    glUseProgram(p);
    clear();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex3f(-0.5f, -0.5f, 0); glVertex3f(0.5f, -0.5f, 0); glVertex3f(0, 0.5f, 0);
    glEnd();
    EXPECT_EQ(max_diff(fixed, read()), 0);
    glDeleteProgram(p);
}

// Per-vertex lighting as fixed function does it (GL 2.1 spec 2.14.1) for
// a directional and a positional, attenuated light, a non-local viewer,
// from the built-in state uniforms.
const char *lighting_vs = R"(
vec4 light(int i, vec3 n, vec3 eye)
{
    vec3 vp;
    float att = 1.0;
    if (gl_LightSource[i].position.w == 0.0) {
        vp = normalize(gl_LightSource[i].position.xyz);
    } else {
        vec3 d = gl_LightSource[i].position.xyz - eye;
        float dist = length(d);
        vp = d / dist;
        att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * dist +
                     gl_LightSource[i].quadraticAttenuation * dist * dist);
    }
    float ndotl = dot(n, vp);
    vec4 c = gl_FrontLightProduct[i].ambient + max(ndotl, 0.0) * gl_FrontLightProduct[i].diffuse;
    if (ndotl > 0.0) {
        vec3 h = normalize(vp + vec3(0.0, 0.0, 1.0));
        c += pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) * gl_FrontLightProduct[i].specular;
    }
    return att * c;
}
void main()
{
    gl_Position = ftransform();
    vec3 eye = (gl_ModelViewMatrix * gl_Vertex).xyz;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec4 c = gl_FrontLightModelProduct.sceneColor + light(0, n, eye) + light(1, n, eye);
    gl_FrontColor = vec4(c.rgb, gl_FrontMaterial.diffuse.a);
}
)";

void lit_scene()
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float dir[4] = {0.3f, 0.5f, 1.0f, 0.0f}, pos[4] = {-1.0f, 1.0f, -1.0f, 1.0f};
    const float warm[4] = {0.8f, 0.6f, 0.3f, 1}, amb[4] = {0.1f, 0.1f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    const float diffuse[4] = {0.6f, 0.5f, 0.9f, 1}, spec[4] = {0.7f, 0.7f, 0.7f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glTranslatef(0, 0, -2);
    glRotatef(30, 1, 0.5f, 0);
    // a sphere as triangle strips, normals = positions
    const int stacks = 12, slices = 16;
    for (int i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; j++) {
            for (int k = 1; k >= 0; k--) {
                float t = float(M_PI) * float(i + k) / stacks, ph = 2.0f * float(M_PI) * float(j) / slices;
                float x = std::sin(t) * std::cos(ph), y = std::cos(t), z = std::sin(t) * std::sin(ph);
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

TEST_F(VertexShader, PerVertexLightingFromTheStateUniforms)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    lit_scene();
    std::vector<uint8_t> fixed = read();
    ASSERT_GT(lit(fixed), W * H / 8);
    GLuint p = program(lighting_vs);
    ASSERT_NE(p, 0u);
    glUseProgram(p);
    clear();
    lit_scene();
    std::vector<uint8_t> shaded = read();
    EXPECT_LE(max_diff(fixed, shaded), 1);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glDeleteProgram(p);
}

TEST_F(VertexShader, BoundAttributesFromArraysAndCurrentValues)
{
    GLuint p = program("attribute vec4 tint; void main() { gl_Position = ftransform(); gl_FrontColor = tint; }",
                       nullptr, "tint");
    ASSERT_NE(p, 0u);
    EXPECT_EQ(glGetAttribLocation(p, "tint"), 1);
    glUseProgram(p);
    glVertexAttrib4f(1, 1.0f, 0.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2); glVertex2f(20, 2); glVertex2f(2, 20);
    glEnd();
    const float pos[] = {40, 40, 60, 40, 40, 60};
    const float tint[] = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, tint);
    glEnableVertexAttribArray(1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(1);
    glDisableClientState(GL_VERTEX_ARRAY);
    std::vector<uint8_t> img = read();
    const uint8_t *a = &img[(4 * W + 4) * 4], *b = &img[(42 * W + 42) * 4];
    EXPECT_EQ(a[0], 255);
    EXPECT_EQ(a[1], 0);
    EXPECT_EQ(a[2], 255);
    EXPECT_EQ(b[0], 0);
    EXPECT_EQ(b[1], 255);
    glDeleteProgram(p);
}

// An attribute bound to location 0 with no array takes the last
// glVertexAttrib(0, ...) value while the position comes from generic
// array 1 (as Mesa draws it; piglit gl-2.0-vertex-const-attr).
TEST_F(VertexShader, ConstantAttributeZeroWithThePositionFromAnotherArray)
{
    GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, "attribute vec2 pos; attribute vec4 tint;\n"
                                                "void main() { gl_Position = gl_ModelViewProjectionMatrix *\n"
                                                "  vec4(pos, 0.0, 1.0); gl_FrontColor = tint; }"));
    glBindAttribLocation(p, 0, "tint");
    glBindAttribLocation(p, 1, "pos");
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    ASSERT_TRUE(ok);
    glUseProgram(p);
    const float pos[] = {2, 2, 30, 2, 2, 30};
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, pos);
    glEnableVertexAttribArray(1);
    glVertexAttrib3f(0, 0.0f, 1.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<uint8_t> img = read();
    const uint8_t *a = &img[(4 * W + 4) * 4];
    EXPECT_EQ(a[0], 0);
    EXPECT_EQ(a[1], 255);
    EXPECT_EQ(a[2], 255);
    glVertexAttrib2f(0, 1.0f, 0.0f); // z = 0, w = 1 (2.7)
    glDrawArrays(GL_TRIANGLES, 0, 3);
    img = read();
    a = &img[(4 * W + 4) * 4];
    EXPECT_EQ(a[0], 255);
    EXPECT_EQ(a[1], 0);
    EXPECT_EQ(a[2], 0);
    glDisableVertexAttribArray(1);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glDeleteProgram(p);
}

TEST_F(VertexShader, UserVaryingsSurviveClipping)
{
    // v = window x / 64 at each vertex; in an orthographic view the
    // varying is linear across the triangle, and the part the far plane
    // cuts off (eye z below -1, above y = 64 / 3) leaves new vertices
    // whose v must still be x / 64.
    GLuint p = program("varying float v; void main() { gl_Position = ftransform(); v = gl_Vertex.x / 64.0; }",
                       "varying float v; void main() { gl_FragColor = vec4(v, 0.0, 0.0, 1.0); }");
    ASSERT_NE(p, 0u);
    glUseProgram(p);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glVertex3f(64, 0, 0);
    glVertex3f(0, 64, -3); // beyond eye z = -1, the far plane of glOrtho(.., -1, 1)
    glEnd();
    std::vector<uint8_t> img = read();
    int checked = 0;
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 64; x++) {
            const uint8_t *px = &img[(y * W + x) * 4];
            if (!px[3]) continue;
            EXPECT_NEAR(px[0], (x + 0.5f) / 64.0f * 255.0f, 1.01f) << x << "," << y;
            checked++;
        }
    EXPECT_GT(checked, 200);
    // the clipped top: nothing above y = 64/3 (where z crosses -1)
    EXPECT_EQ(img[(40 * W + 2) * 4 + 3], 0);
    glDeleteProgram(p);
}

TEST_F(VertexShader, TwoSidedColoursAndPointSize)
{
    GLuint p = program("void main() { gl_Position = ftransform(); gl_FrontColor = vec4(1.0, 0.0, 0.0, 1.0);"
                       " gl_BackColor = vec4(0.0, 0.0, 1.0, 1.0); gl_PointSize = 4.0; }");
    ASSERT_NE(p, 0u);
    glUseProgram(p);
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    glBegin(GL_TRIANGLES); // clockwise: back-facing
    glVertex2f(2, 2); glVertex2f(2, 30); glVertex2f(30, 2);
    glEnd();
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
    glBegin(GL_POINTS);
    glVertex2f(50, 50);
    glEnd();
    std::vector<uint8_t> img = read();
    EXPECT_EQ(img[(5 * W + 5) * 4 + 2], 255);
    EXPECT_EQ(img[(5 * W + 5) * 4 + 0], 0);
    int red = 0;
    for (size_t i = 0; i < img.size(); i += 4) red += img[i] == 255;
    EXPECT_EQ(red, 16); // the 4x4 point
    glDeleteProgram(p);
}

TEST_F(VertexShader, RasterPositionThroughTheShader)
{
    GLuint p = program("void main() { gl_Position = ftransform() + vec4(0.5, 0.0, 0.0, 0.0);"
                       " gl_FrontColor = vec4(0.0, 1.0, 0.5, 1.0); gl_TexCoord[0] = gl_Vertex * 2.0; }");
    ASSERT_NE(p, 0u);
    glUseProgram(p);
    glRasterPos2f(10, 20);
    float v[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    EXPECT_FLOAT_EQ(v[0], 10.0f + 0.5f * W / 2);
    EXPECT_FLOAT_EQ(v[1], 20.0f);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    EXPECT_FLOAT_EQ(v[1], 1.0f);
    EXPECT_FLOAT_EQ(v[2], 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    EXPECT_FLOAT_EQ(v[0], 20.0f);
    EXPECT_FLOAT_EQ(v[1], 40.0f);
    glDeleteProgram(p);
}

} // namespace
