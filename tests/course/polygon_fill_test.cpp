// Scan-line polygon fill (notes, "Filling polygons"): the fill convention
// (a)-(d), even-odd on concave and self-intersecting polygons, meshes that
// tile a rectangle cover every pixel once, and the same pixels as softgl's
// GL rasterizer for glBegin(GL_POLYGON) on OSMesa.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <softgl/course.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

static const softgl_rgba8 ON = {255, 255, 255, 255};

static std::vector<int> coverage(int W, int H, const std::vector<std::vector<softgl_vec2>> &polys)
{
    std::vector<int> count((size_t)W * H, 0);
    softgl_image img;
    EXPECT_EQ(softgl_image_init(&img, W, H), 0);
    for (auto &p : polys) {
        softgl_image_clear(&img, {0, 0, 0, 0});
        long n = softgl_polygon_fill_scanline(&img, p.data(), (int)p.size(), ON);
        long lit = 0;
        for (int i = 0; i < W * H; i++)
            if (img.pixels[4 * i]) {
                count[i]++;
                lit++;
            }
        EXPECT_EQ(n, lit);
    }
    softgl_image_free(&img);
    return count;
}

// Centres exactly on the boundary: a square whose edges pass through pixel
// centres keeps its left and bottom edges' centres and loses the right and
// top ones (convention (b), (c), (d)).
TEST(PolygonFill, ConventionOnCentres)
{
    auto c = coverage(6, 6, {{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}, {0.5, 2.5}}});
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 6; x++) EXPECT_EQ(c[y * 6 + x], (x <= 1 && y <= 1) ? 1 : 0) << x << "," << y;
    // a diamond with vertices on centres: rows of 0, 2, 4, 6, 4, 2, 0 pixels.
    // The left vertex is included and the right one not (left edges in,
    // right edges out); the top vertex is y_max of both its edges: out. The
    // bottom vertex is y_min of both edges, but there the span from its left
    // edge to its right edge is empty, so it is out as well, as in GL.
    c = coverage(7, 7, {{{3.5, 0.5}, {6.5, 3.5}, {3.5, 6.5}, {0.5, 3.5}}});
    EXPECT_EQ(c[0 * 7 + 3], 0);
    EXPECT_EQ(c[6 * 7 + 3], 0);
    EXPECT_EQ(c[3 * 7 + 0], 1);
    EXPECT_EQ(c[3 * 7 + 6], 0);
    const int rows[7] = {0, 2, 4, 6, 4, 2, 0};
    for (int y = 0; y < 7; y++) {
        int n = 0;
        for (int x = 0; x < 7; x++) n += c[y * 7 + x];
        EXPECT_EQ(n, rows[y]) << "row " << y;
    }
}

// Non-integer intersections are rounded inwards (question (a)).
TEST(PolygonFill, RoundsInwardsAndHandlesConcaveAndSelfIntersecting)
{
    auto c = coverage(8, 3, {{{1.2, 0.0}, {5.9, 0.0}, {5.9, 1.0}, {1.2, 1.0}}});
    for (int x = 0; x < 8; x++) EXPECT_EQ(c[x], (x >= 1 && x <= 5) ? 1 : 0) << x; // centres 1.5..5.5
    // a U shape: the notch is empty
    c = coverage(9, 6, {{{0, 0}, {9, 0}, {9, 6}, {6, 6}, {6, 2}, {3, 2}, {3, 6}, {0, 6}}});
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 9; x++) EXPECT_EQ(c[y * 9 + x], (y < 2 || x < 3 || x >= 6) ? 1 : 0);
    // a pentagram: even-odd leaves the inner pentagon empty
    std::vector<softgl_vec2> star;
    for (int k = 0; k < 5; k++) {
        double a = M_PI / 2 + k * 4 * M_PI / 5;
        star.push_back({20 + 18 * std::cos(a), 20 + 18 * std::sin(a)});
    }
    c = coverage(40, 40, {star});
    EXPECT_EQ(c[20 * 40 + 20], 0);
    EXPECT_EQ(c[33 * 40 + 20], 1); // in the top point
}

// A jittered grid of W x H cells, each cut into two triangles or kept as a
// quadrilateral (often concave), tiling [0, 4W] x [0, 4H]: every pixel is
// covered exactly once.
TEST(PolygonFill, MeshTilingCoversEveryPixelOnce)
{
    std::mt19937 rng(11);
    for (int trial = 0; trial < 20; trial++) {
        const int GW = 8, GH = 6, S = 4;
        std::vector<softgl_vec2> g((GW + 1) * (GH + 1));
        for (int j = 0; j <= GH; j++)
            for (int i = 0; i <= GW; i++) {
                double jx = (i > 0 && i < GW) ? ((rng() % 2001) / 1000.0 - 1.0) * 1.9 : 0;
                double jy = (j > 0 && j < GH) ? ((rng() % 2001) / 1000.0 - 1.0) * 1.9 : 0;
                if (trial % 3 == 0) { // vertices on pixel centres and pixel corners
                    jx = std::fmin(std::fmax(std::round(jx * 2) / 2, -1.0), 1.0) + 0.5 * (i > 0 && i < GW);
                    jy = std::fmin(std::fmax(std::round(jy * 2) / 2, -1.0), 1.0) + 0.5 * (j > 0 && j < GH);
                }
                g[j * (GW + 1) + i] = {i * S + jx, j * S + jy};
            }
        std::vector<std::vector<softgl_vec2>> polys;
        for (int j = 0; j < GH; j++)
            for (int i = 0; i < GW; i++) {
                softgl_vec2 a = g[j * (GW + 1) + i], b = g[j * (GW + 1) + i + 1], c = g[(j + 1) * (GW + 1) + i + 1],
                            d = g[(j + 1) * (GW + 1) + i];
                // a jittered cell may be concave: cut it along the diagonal
                // that lies inside it (both halves keep the cell's orientation)
                auto area = [](softgl_vec2 p, softgl_vec2 q, softgl_vec2 r) {
                    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
                };
                bool ac_ok = area(a, b, c) > 0 && area(a, c, d) > 0;
                bool bd_ok = area(a, b, d) > 0 && area(b, c, d) > 0;
                int pick = (int)(rng() % 3);
                if (pick == 0 && !ac_ok) pick = 1;
                if (pick == 1 && !bd_ok) pick = ac_ok ? 0 : 2;
                switch (pick) {
                case 0: polys.push_back({a, b, c}), polys.push_back({a, c, d}); break;
                case 1: polys.push_back({a, b, d}), polys.push_back({b, c, d}); break;
                default: polys.push_back({a, b, c, d}); break; // possibly concave
                }
            }
        auto cov = coverage(GW * S + 2, GH * S + 2, polys);
        for (int y = 0; y < GH * S + 2; y++)
            for (int x = 0; x < GW * S + 2; x++)
                ASSERT_EQ(cov[y * (GW * S + 2) + x], (x < GW * S && y < GH * S) ? 1 : 0)
                    << "trial " << trial << " pixel " << x << "," << y;
    }
}

// softgl's GL rasterizer (src/raster/triangle.c) implements the same
// convention on the same 1/256 grid: for convex polygons, glBegin(GL_POLYGON)
// must light exactly the pixels softgl_polygon_fill_scanline fills.
TEST(PolygonFill, SamePixelsAsSoftglGLPolygon)
{
    const int N = 64;
    std::vector<unsigned char> buf((size_t)N * N * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, N, N));
    glViewport(0, 0, N, N);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, N, 0, N, -1, 1); // window coordinates = object coordinates (exact: N is a power of two)
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    std::mt19937 rng(5);
    softgl_image img;
    ASSERT_EQ(softgl_image_init(&img, N, N), 0);
    int compared = 0;
    for (int trial = 0; trial < 300; trial++) {
        // convex hull of random points on the 1/256 grid (some on pixel centres)
        int k = 3 + (int)(rng() % 8);
        std::vector<softgl_vec2> pts;
        for (int i = 0; i < k; i++) {
            double x = (rng() % (N * 256)) / 256.0, y = (rng() % (N * 256)) / 256.0;
            if (trial % 4 == 0) x = std::floor(x) + 0.5, y = std::floor(y) + 0.5;
            pts.push_back({x, y});
        }
        std::sort(pts.begin(), pts.end(), [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
        std::vector<softgl_vec2> hull;
        auto cross = [](softgl_vec2 o, softgl_vec2 a, softgl_vec2 b) {
            return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
        };
        for (int pass = 0; pass < 2; pass++) {
            size_t base = hull.size();
            for (auto &p : pts) {
                while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
                hull.push_back(p);
            }
            hull.pop_back();
            std::reverse(pts.begin(), pts.end());
        }
        if (hull.size() < 3) continue;
        if (trial % 2) std::reverse(hull.begin(), hull.end()); // both orientations
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1, 1, 1);
        glBegin(GL_POLYGON);
        for (auto &p : hull) glVertex2d(p.x, p.y);
        glEnd();
        glFinish();
        softgl_image_clear(&img, {0, 0, 0, 0});
        softgl_polygon_fill_scanline(&img, hull.data(), (int)hull.size(), ON);
        for (int i = 0; i < N * N; i++)
            ASSERT_EQ(buf[4 * i] != 0, img.pixels[4 * i] != 0)
                << "trial " << trial << " pixel " << i % N << "," << i / N << " (row 0 at the bottom in both)";
        compared++;
    }
    EXPECT_GT(compared, 250);
    ASSERT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    softgl_image_free(&img);
    OSMesaDestroyContext(ctx);
}

TEST(PolygonFill, RejectsHugeCoordinatesAndClips)
{
    softgl_image img;
    ASSERT_EQ(softgl_image_init(&img, 10, 10), 0);
    softgl_vec2 huge[] = {{0, 0}, {1e9, 0}, {0, 5}};
    EXPECT_EQ(softgl_polygon_fill_scanline(&img, huge, 3, ON), -1);
    softgl_vec2 big[] = {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}};
    EXPECT_EQ(softgl_polygon_fill_scanline(&img, big, 4, ON), 100);
    softgl_image_free(&img);
}
