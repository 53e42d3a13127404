// Primitive assembly (GL 2.1 spec 2.6.1): each mode is the triangles or
// lines the spec says, incomplete primitives are dropped, strips keep one
// orientation, and flat shading takes the provoking vertex's colour.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "offscreen.h"

namespace {

struct V { float x, y; };

std::vector<uint8_t> draw(GLenum mode, const std::vector<V> &vs, bool flat = false)
{
    Offscreen o(64, 64);
    if (flat) glShadeModel(GL_FLAT);
    glBegin(mode);
    for (size_t i = 0; i < vs.size(); i++) {
        glColor3ub(GLubyte(40 + 20 * i), GLubyte(200 - 10 * i), GLubyte(7 * i));
        glVertex2f(vs[i].x, vs[i].y);
    }
    glEnd();
    glFinish();
    return o.px;
}

// The same primitives as independent triangles, flat with the given colours.
std::vector<uint8_t> draw_triangles(const std::vector<std::array<int, 4>> &tris, const std::vector<V> &vs)
{
    Offscreen o(64, 64);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (auto &t : tris) {
        int pv = t[3];
        glColor3ub(GLubyte(40 + 20 * pv), GLubyte(200 - 10 * pv), GLubyte(7 * pv));
        for (int k = 0; k < 3; k++) glVertex2f(vs[t[k]].x, vs[t[k]].y);
    }
    glEnd();
    glFinish();
    return o.px;
}

// Every comparison above is softgl against softgl, so two blank images would
// agree: each drawn image is also checked against what it must contain.
uint32_t rgb_at(const std::vector<uint8_t> &px, int x, int y)
{
    const uint8_t *p = &px[(size_t(y) * 64 + x) * 4];
    return uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2];
}

int covered(const std::vector<uint8_t> &px)
{
    int n = 0;
    for (size_t i = 0; i < px.size(); i += 4) n += px[i] || px[i + 1] || px[i + 2];
    return n;
}

uint32_t colour_of(int v) { return uint32_t(40 + 20 * v) << 16 | uint32_t(200 - 10 * v) << 8 | uint32_t(7 * v); }

// The triangles (vertex indices + provoking vertex) were drawn flat: the
// covered pixel count is their total area to within a pixel row along each
// edge (GL 2.1 3.5.1: a pixel is in when its centre is), and the pixel at
// each triangle's centroid has its provoking vertex's colour.
void expect_triangles_drawn(const std::vector<uint8_t> &px, const std::vector<std::array<int, 4>> &tris,
                            const std::vector<V> &vs)
{
    double area = 0, perimeter = 0;
    for (auto &t : tris) {
        const V &a = vs[t[0]], &b = vs[t[1]], &c = vs[t[2]];
        area += std::fabs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2;
        perimeter += std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - b.x, c.y - b.y) + std::hypot(a.x - c.x, a.y - c.y);
        int cx = int(std::floor((a.x + b.x + c.x) / 3)), cy = int(std::floor((a.y + b.y + c.y) / 3));
        EXPECT_EQ(rgb_at(px, cx, cy), colour_of(t[3])) << "centroid pixel (" << cx << "," << cy << ") of triangle "
                                                        << t[0] << "," << t[1] << "," << t[2];
    }
    const int n = covered(px);
    EXPECT_GE(n, area - perimeter / 2) << "area " << area;
    EXPECT_LE(n, area + perimeter / 2) << "area " << area;
}

const std::vector<V> kStrip = {{5.3f, 5.1f}, {9.7f, 40.2f}, {20.1f, 8.3f}, {27.9f, 44.6f}, {38.2f, 6.1f},
                               {47.3f, 50.2f}, {58.8f, 9.9f}};

TEST(Assembly, TriangleStripIsItsTrianglesWithLastVertexProvoking)
{
    std::vector<std::array<int, 4>> tris;
    for (int i = 0; i + 2 < 7; i++) tris.push_back({i, i + 1, i + 2, i + 2});
    auto img = draw(GL_TRIANGLE_STRIP, kStrip, true);
    expect_triangles_drawn(img, tris, kStrip);
    EXPECT_EQ(img, draw_triangles(tris, kStrip));
}

TEST(Assembly, TriangleFanAndPolygonProvokingVertices)
{
    const std::vector<V> fan = {{32.2f, 32.1f}, {60.1f, 30.3f}, {50.2f, 55.7f}, {20.3f, 60.1f}, {4.4f, 30.2f},
                                {20.6f, 3.3f}};
    std::vector<std::array<int, 4>> tris, poly;
    for (int i = 1; i + 1 < 6; i++) {
        tris.push_back({0, i, i + 1, i + 1});  // fan: vertex i+2 (1-based)
        poly.push_back({0, i, i + 1, 0});      // polygon: the first vertex
    }
    auto img = draw(GL_TRIANGLE_FAN, fan, true);
    expect_triangles_drawn(img, tris, fan);
    EXPECT_EQ(img, draw_triangles(tris, fan));
    img = draw(GL_POLYGON, fan, true);
    expect_triangles_drawn(img, poly, fan);
    EXPECT_EQ(img, draw_triangles(poly, fan));
}

TEST(Assembly, QuadsAndQuadStripProvokeWithTheirLastVertex)
{
    const std::vector<V> q = {{4.1f, 4.2f}, {30.3f, 6.1f}, {28.2f, 30.4f}, {6.3f, 28.1f},
                              {34.1f, 34.2f}, {60.3f, 36.1f}, {58.2f, 60.4f}, {36.3f, 58.1f}};
    const std::vector<std::array<int, 4>> quads = {{0, 1, 2, 3}, {0, 2, 3, 3}, {4, 5, 6, 7}, {4, 6, 7, 7}};
    auto img = draw(GL_QUADS, q, true);
    expect_triangles_drawn(img, quads, q);
    EXPECT_EQ(img, draw_triangles(quads, q));
    // quad strip: quad i is (2i, 2i+1, 2i+3, 2i+2), provoking 2i+3
    const std::vector<std::array<int, 4>> qstrip = {{0, 1, 3, 3}, {0, 3, 2, 3}, {2, 3, 5, 5}, {2, 5, 4, 5}};
    img = draw(GL_QUAD_STRIP, kStrip, true);
    expect_triangles_drawn(img, qstrip, kStrip);
    EXPECT_EQ(img, draw_triangles(qstrip, kStrip));
}

TEST(Assembly, IncompletePrimitivesAreDropped)
{
    // The complete primitive is drawn: its area (or the line's length in
    // its major direction, GL 2.1 3.4.1) in pixels, to within an edge row.
    std::vector<V> four = {{4.1f, 4.2f}, {40.3f, 6.1f}, {20.2f, 40.4f}, {50.3f, 50.1f}};
    auto tri = draw(GL_TRIANGLES, four);
    EXPECT_NEAR(covered(tri), 640, 50);  // area |(36.2)(36.2) - (16.1)(1.9)| / 2 = 639.9
    EXPECT_EQ(tri, draw(GL_TRIANGLES, {four[0], four[1], four[2]}));
    std::vector<V> seven = {{4.1f, 4.2f}, {30.3f, 6.1f}, {28.2f, 30.4f}, {6.3f, 28.1f},
                            {34.1f, 34.2f}, {60.3f, 36.1f}, {58.2f, 60.4f}};
    auto quad = draw(GL_QUADS, seven);
    EXPECT_NEAR(covered(quad), 580, 50);  // the first quad's (shoelace) area: 579.5
    EXPECT_EQ(quad, draw(GL_QUADS, {seven[0], seven[1], seven[2], seven[3]}));
    std::vector<V> three = {{4.1f, 4.2f}, {40.3f, 6.1f}, {20.2f, 40.4f}};
    auto line = draw(GL_LINES, three);
    EXPECT_NEAR(covered(line), 36, 1);  // x-major, 40.3 - 4.1 = 36.2 columns
    EXPECT_EQ(line, draw(GL_LINES, {three[0], three[1]}));
    Offscreen o(64, 64);
    glBegin(GL_TRIANGLE_STRIP);  // two vertices: nothing
    glVertex2f(3, 3);
    glVertex2f(40, 40);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(3, 3);
    glVertex2f(40, 40);
    glEnd();
    glFinish();
    EXPECT_EQ(o.count_nonzero(), 0);
}

TEST(Assembly, StripTrianglesKeepTheFirstTrianglesOrientation)
{
    // With back faces culled, a counter-clockwise strip loses no triangle.
    Offscreen o(64, 64);
    glEnable(GL_CULL_FACE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(4, 40); glVertex2f(4, 4); glVertex2f(20, 40); glVertex2f(20, 4); glVertex2f(36, 40); glVertex2f(36, 4);
    glEnd();
    glFinish();
    int lit = o.count_nonzero();
    Offscreen ref(64, 64);
    glColor3f(1, 1, 1);
    glRectf(4, 4, 36, 40);
    glFinish();
    EXPECT_EQ(lit, 32 * 36);  // the rectangle's pixel centres: x 4..35, y 4..39
    EXPECT_EQ(o.px, ref.px);
}

TEST(Assembly, LineLoopClosesAndStripSharesNoPixel)
{
    std::vector<V> pts = {{10.5f, 10.5f}, {50.5f, 10.5f}, {50.5f, 50.5f}, {10.5f, 50.5f}};
    auto loop = draw(GL_LINE_LOOP, pts);
    auto strip = draw(GL_LINE_STRIP, {pts[0], pts[1], pts[2], pts[3], pts[0]});
    // Four 40-pixel sides (GL 2.1 3.4.1: one pixel per column or row of the
    // major direction), the corners shared: 156 to 160 pixels.
    EXPECT_GE(covered(loop), 156);
    EXPECT_LE(covered(loop), 160);
    EXPECT_EQ(covered(strip), covered(loop));
    // Same pixels (colours differ only at the closing segment's colour source).
    int diff = 0;
    for (size_t i = 0; i < loop.size(); i += 4) diff += (loop[i + 1] != 0) != (strip[i + 1] != 0);
    EXPECT_EQ(diff, 0);
}

}  // namespace

// glDrawElements reuses the processed vertex of an index met again in the
// same draw (gl_array.c's post-transform cache): the image must be the one
// glArrayElement draws, vertex by vertex, with lighting and colour-material
// tracking (which a skipped colour could change), for a small draw (the
// stack cache) and a large one (the heap cache), in every mode that shares
// vertices.
namespace {
std::vector<uint8_t> draw_grid(bool elements, GLenum mode, int cols, int rows)
{
    Offscreen o(200, 160);
    std::vector<float> pos, col;
    for (int j = 0; j <= rows; j++)
        for (int i = 0; i <= cols; i++) {
            pos.insert(pos.end(), {200.0f * i / cols, 160.0f * j / rows, 0.3f * std::sin(0.7f * i + 0.3f * j)});
            col.insert(col.end(), {float(i % 7) / 7, float(j % 5) / 5, float((i + j) % 3) / 3});
        }
    std::vector<GLuint> idx;
    for (int j = 0; j < rows; j++)
        for (int i = 0; i < cols; i++) {
            GLuint a = GLuint(j * (cols + 1) + i), b = a + 1, c = a + GLuint(cols) + 1, d = c + 1;
            if (mode == GL_TRIANGLES) idx.insert(idx.end(), {a, b, c, b, d, c});
            else idx.insert(idx.end(), {a, b, d, c}); // GL_QUADS
        }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos.data());
    glColorPointer(3, GL_FLOAT, 0, col.data());
    if (elements) {
        glDrawElements(mode, GLsizei(idx.size()), GL_UNSIGNED_INT, idx.data());
    } else {
        glBegin(mode);
        for (GLuint k : idx) glArrayElement(GLint(k));
        glEnd();
    }
    glFinish();
    return o.px;
}
} // namespace

TEST(Assembly, DrawElementsVertexCacheChangesNothing)
{
    for (GLenum mode : {GLenum(GL_TRIANGLES), GLenum(GL_QUADS)}) {
        for (int cols : {3, 80}) { // 54 and 14400+ indices: the small and the large cache
            SCOPED_TRACE(cols);
            const int rows = cols == 3 ? 3 : 30;
            auto a = draw_grid(true, mode, cols, rows), b = draw_grid(false, mode, cols, rows);
            int lit = 0;
            for (size_t i = 0; i < a.size(); i += 4) lit += a[i] || a[i + 1] || a[i + 2];
            EXPECT_GT(lit, 1000);
            EXPECT_TRUE(a == b);
        }
    }
}
