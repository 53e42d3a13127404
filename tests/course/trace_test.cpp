// Step traces of the course algorithms (the notes' tables, the *_trace
// functions of softgl/course.h): each trace walks the same pixels as the
// untraced function, and its decision variables are the values the notes'
// formulas give at those pixels, computed here from the definitions.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

// Worked by hand in lines_test.cpp for (0,0)-(5,2): d = -1, 3, -3, 1, -5,
// and after the last step -5 + 2dy = -1.
TEST(Trace, BresenhamDecisionVariablesHandComputed)
{
    softgl_bresenham_step s[8];
    ASSERT_EQ(softgl_line_bresenham_trace(0, 0, 5, 2, s, 8), 6);
    const int want[6][3] = {{0, 0, -1}, {1, 0, 3}, {2, 1, -3}, {3, 1, 1}, {4, 2, -5}, {5, 2, -1}};
    for (int i = 0; i < 6; i++) {
        EXPECT_EQ(s[i].x, want[i][0]) << i;
        EXPECT_EQ(s[i].y, want[i][1]) << i;
        EXPECT_EQ(s[i].d, want[i][2]) << i;
    }
}

// In every octant: the pixels are the pixel list's, and d_i >= 0 exactly
// when the minor coordinate steps between P_i and P_{i+1}.
TEST(Trace, BresenhamAndDdaTracesFollowTheirPixels)
{
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> c(-40, 40);
    for (int t = 0; t < 300; t++) {
        int x0 = c(rng), y0 = c(rng), x1 = c(rng), y1 = c(rng);
        int xy[2 * 200];
        softgl_bresenham_step b[200];
        softgl_dda_step d[200];
        int n = softgl_line_bresenham_pixels(x0, y0, x1, y1, xy, 200);
        ASSERT_EQ(softgl_line_bresenham_trace(x0, y0, x1, y1, b, 200), n);
        bool xmajor = std::abs(x1 - x0) >= std::abs(y1 - y0);
        for (int i = 0; i < n; i++) {
            EXPECT_EQ(b[i].x, xy[2 * i]);
            EXPECT_EQ(b[i].y, xy[2 * i + 1]);
            if (i + 1 < n) {
                bool minor_step = xmajor ? xy[2 * i + 3] != xy[2 * i + 1] : xy[2 * i + 2] != xy[2 * i];
                EXPECT_EQ(b[i].d >= 0, minor_step) << x0 << "," << y0 << " " << x1 << "," << y1 << " i=" << i;
            }
        }
        n = softgl_line_dda_pixels(x0, y0, x1, y1, xy, 200);
        ASSERT_EQ(softgl_line_dda_trace(x0, y0, x1, y1, d, 200), n);
        for (int i = 0; i < n; i++) {
            EXPECT_EQ(d[i].x, xy[2 * i]);
            EXPECT_EQ(d[i].y, xy[2 * i + 1]);
            // exact is the line's minor coordinate at the major one, and
            // the pixel is its Round().
            double major = xmajor ? d[i].x : d[i].y;
            double m0 = xmajor ? x0 : y0, n0 = xmajor ? y0 : x0;
            double dmaj = xmajor ? x1 - x0 : y1 - y0, dmin = xmajor ? y1 - y0 : x1 - x0;
            double want = dmaj == 0 ? n0 : n0 + dmin * (major - m0) / dmaj;
            EXPECT_NEAR(d[i].exact, want, 1e-12);
            EXPECT_EQ(std::floor(d[i].exact + 0.5), xmajor ? d[i].y : d[i].x);
        }
    }
    // counting without storing
    EXPECT_EQ(softgl_line_dda_trace(0, 0, 9, 3, nullptr, 0), 10);
}

// f is 4 f(A) (region 1) or 4 f(B) (region 2) of the notes at each pixel,
// and the trace's pixels are the arc's (its octant when p == q).
TEST(Trace, CircleDecisionVariablesAreFourTimesFAtTheMidpoints)
{
    const int cases[][3] = {{8, 1, 1}, {20, 1, 1}, {8, 3, 2}, {12, 2, 3}, {5, 5, 1}, {1, 1, 1}, {0, 1, 1}};
    for (auto &cs : cases) {
        int R = cs[0], p = cs[1], q = cs[2];
        int64_t P2 = (int64_t)p * p, Q2 = (int64_t)q * q;
        softgl_circle_step s[512];
        int xy[2 * 512];
        int n = softgl_circle_midpoint_trace(R, p, q, s, 512);
        int na = softgl_circle_midpoint_arc(R, p, q, xy, 512);
        ASSERT_GT(n, 0);
        ASSERT_LE(n, na);
        if (p != q) {
            EXPECT_EQ(n, na);
        }
        for (int i = 0; i < n; i++) {
            int64_t x = s[i].x, y = s[i].y;
            EXPECT_EQ(x, xy[2 * i]);
            EXPECT_EQ(y, xy[2 * i + 1]);
            int64_t fa = 4 * P2 * (x + 1) * (x + 1) + Q2 * (2 * y - 1) * (2 * y - 1) - 4 * Q2 * R * R;
            int64_t fb = P2 * (2 * x + 1) * (2 * x + 1) + 4 * Q2 * (y - 1) * (y - 1) - 4 * Q2 * R * R;
            ASSERT_TRUE(s[i].region == 1 || s[i].region == 2);
            EXPECT_EQ(s[i].f, s[i].region == 1 ? fa : fb) << "R=" << R << " p/q=" << p << "/" << q << " i=" << i;
        }
        if (p == q) {
            EXPECT_TRUE(s[n - 1].x <= s[n - 1].y + 1);
        }
    }
    EXPECT_EQ(softgl_circle_midpoint_trace(-1, 1, 1, nullptr, 0), -1);
}

struct Runs {
    std::vector<int> y, x0, x1;
    std::vector<long> pending;
};

static void on_run(void *u, int y, int x0, int x1, long pending)
{
    Runs *r = static_cast<Runs *>(u);
    r->y.push_back(y), r->x0.push_back(x0), r->x1.push_back(x1), r->pending.push_back(pending);
}

TEST(Trace, FloodFillRunsCoverExactlyTheFilledPixels)
{
    const softgl_rgba8 black = {0, 0, 0, 255}, white = {255, 255, 255, 255}, gray = {128, 128, 128, 255};
    std::mt19937 rng(5);
    for (int conn : {4, 8}) {
        softgl_image a, b;
        ASSERT_EQ(softgl_image_init(&a, 40, 30), 0);
        ASSERT_EQ(softgl_image_init(&b, 40, 30), 0);
        for (int y = 0; y < 30; y++)
            for (int x = 0; x < 40; x++) {
                softgl_rgba8 c = rng() % 3 == 0 ? black : white;
                softgl_image_set(&a, x, y, c), softgl_image_set(&b, x, y, c);
            }
        softgl_image_set(&a, 20, 15, white), softgl_image_set(&b, 20, 15, white);
        Runs r;
        long n = softgl_flood_fill_trace(&a, 20, 15, black, gray, conn, on_run, &r);
        long m = conn == 4 ? softgl_flood_fill4(&b, 20, 15, black, gray) : softgl_flood_fill8(&b, 20, 15, black, gray);
        EXPECT_EQ(n, m);
        EXPECT_EQ(std::memcmp(a.pixels, b.pixels, 40 * 30 * 4), 0);
        long sum = 0;
        std::vector<int> hit(40 * 30, 0);
        for (size_t i = 0; i < r.y.size(); i++) {
            sum += r.x1[i] - r.x0[i];
            for (int x = r.x0[i]; x < r.x1[i]; x++) hit[r.y[i] * 40 + x]++;
        }
        EXPECT_EQ(sum, n);
        for (int i = 0; i < 40 * 30; i++) {
            softgl_rgba8 c = softgl_image_get(&a, i % 40, i / 40);
            EXPECT_EQ(hit[i], std::memcmp(&c, &gray, 4) == 0 ? 1 : 0) << i;
        }
        // seeds left when the last run is filled are stale (their pixel was
        // filled through another run) and are popped and skipped
        for (long k : r.pending) EXPECT_GE(k, 0);
        softgl_image_free(&a);
        softgl_image_free(&b);
    }
    softgl_image c;
    ASSERT_EQ(softgl_image_init(&c, 4, 4), 0);
    EXPECT_EQ(softgl_flood_fill_trace(&c, 1, 1, black, gray, 6, nullptr, nullptr), -1);
    softgl_image_free(&c);
}

struct ScanRows {
    std::vector<int> y;
    std::vector<std::vector<double>> exact;
    std::vector<std::vector<int64_t>> col;
};

static void on_row(void *u, int y, int n, const double *exact, const int64_t *col)
{
    ScanRows *r = static_cast<ScanRows *>(u);
    r->y.push_back(y);
    r->exact.emplace_back(exact, exact + n);
    r->col.emplace_back(col, col + n);
}

TEST(Trace, ScanlineRowsGiveTheCrossingsAndTheSpans)
{
    // A concave polygon (the notes' "Filling polygons" kind of figure).
    const softgl_vec2 v[] = {{2.3, 1.7}, {17.6, 3.2}, {12.1, 9.4}, {18.2, 15.8}, {3.4, 13.1}, {7.7, 8.2}};
    const softgl_rgba8 red = {255, 0, 0, 255};
    softgl_image a, b;
    ASSERT_EQ(softgl_image_init(&a, 20, 18), 0);
    ASSERT_EQ(softgl_image_init(&b, 20, 18), 0);
    ScanRows r;
    long n = softgl_polygon_fill_scanline_trace(&a, v, 6, red, on_row, &r);
    EXPECT_EQ(n, softgl_polygon_fill_scanline(&b, v, 6, red));
    EXPECT_EQ(std::memcmp(a.pixels, b.pixels, 20 * 18 * 4), 0);
    ASSERT_FALSE(r.y.empty());
    std::vector<int> hit(20 * 18, 0);
    for (size_t i = 0; i < r.y.size(); i++) {
        if (i) {
            EXPECT_EQ(r.y[i], r.y[i - 1] + 1);
        }
        ASSERT_EQ(r.col[i].size() % 2, 0u);
        for (size_t k = 0; k < r.col[i].size(); k++) {
            // the first column whose centre is at or right of the crossing
            EXPECT_EQ(r.col[i][k], (int64_t)std::ceil(r.exact[i][k] - 0.5));
            if (k) {
                EXPECT_LE(r.exact[i][k - 1], r.exact[i][k]);
            }
        }
        for (size_t k = 0; k + 1 < r.col[i].size(); k += 2)
            for (int64_t x = r.col[i][k]; x < r.col[i][k + 1]; x++) hit[r.y[i] * 20 + (int)x]++;
    }
    long sum = 0;
    for (int i = 0; i < 20 * 18; i++) {
        softgl_rgba8 c = softgl_image_get(&a, i % 20, i / 20);
        EXPECT_EQ(hit[i], c.a ? 1 : 0) << i;
        sum += hit[i];
    }
    EXPECT_EQ(sum, n);
    softgl_image_free(&a);
    softgl_image_free(&b);
}

struct Pieces {
    std::vector<int> y, x0, x1, in, face;
};

static void on_piece(void *u, int y, int x0, int x1, int faces_in, int face)
{
    Pieces *p = static_cast<Pieces *>(u);
    p->y.push_back(y), p->x0.push_back(x0), p->x1.push_back(x1), p->in.push_back(faces_in), p->face.push_back(face);
}

TEST(Trace, HiddenSurfaceTraces)
{
    // Two overlapping quads (the far one listed first) and a back face.
    const softgl_vec3 far_q[] = {{2, 2, 1}, {14, 2, 1}, {14, 12, 1}, {2, 12, 1}};
    const softgl_vec3 near_q[] = {{8, 6, 5}, {20, 6, 3}, {20, 16, 3}, {8, 16, 5}};
    const softgl_vec3 back[] = {{0, 0, 0}, {0, 5, 0}, {5, 5, 0}};
    const softgl_polygon3 polys[] = {
        {far_q, 4, {255, 0, 0, 255}}, {near_q, 4, {0, 0, 255, 255}}, {back, 3, {0, 255, 0, 255}}};
    unsigned char vis[3];
    double dot[3];
    EXPECT_EQ(softgl_hsr_backface_trace(polys, 3, 0, 0, 1, 0, vis, dot), 2);
    EXPECT_DOUBLE_EQ(dot[0], 120.0); // N = (12,0,0) x (0,10,0) = (0,0,120)
    EXPECT_GT(dot[1], 0.0);
    EXPECT_LT(dot[2], 0.0);
    for (int i = 0; i < 3; i++) EXPECT_EQ(vis[i], dot[i] > 0);

    softgl_image z, zd, s, st;
    for (softgl_image *im : {&z, &zd, &s, &st}) ASSERT_EQ(softgl_image_init(im, 24, 20), 0);
    std::vector<double> depth(24 * 20);
    ASSERT_EQ(softgl_hsr_zbuffer(&z, polys, 2), 0);
    ASSERT_EQ(softgl_hsr_zbuffer_depth(&zd, polys, 2, depth.data()), 0);
    EXPECT_EQ(std::memcmp(z.pixels, zd.pixels, 24 * 20 * 4), 0);
    EXPECT_DOUBLE_EQ(depth[3 * 24 + 3], 1.0);              // far quad only
    EXPECT_DOUBLE_EQ(depth[7 * 24 + 9], 5.0 - 2.0 * 1.5 / 12.0); // near quad: z = 5 - (x - 8) / 6 at x = 9.5
    EXPECT_TRUE(std::isinf(depth[19 * 24 + 0]) && depth[19 * 24 + 0] < 0);

    Pieces p;
    ASSERT_EQ(softgl_hsr_scanline(&s, polys, 2), 0);
    ASSERT_EQ(softgl_hsr_scanline_trace(&st, polys, 2, on_piece, &p), 0);
    EXPECT_EQ(std::memcmp(s.pixels, st.pixels, 24 * 20 * 4), 0);
    EXPECT_EQ(std::memcmp(s.pixels, z.pixels, 24 * 20 * 4), 0);
    std::vector<int> hit(24 * 20, -1);
    bool overlap_seen = false;
    for (size_t i = 0; i < p.y.size(); i++) {
        for (int x = p.x0[i]; x < p.x1[i]; x++) hit[p.y[i] * 24 + x] = p.face[i];
        if (p.in[i] == 2) {
            overlap_seen = true;
            EXPECT_EQ(p.face[i], 1); // the near quad wins where both are in
        }
    }
    EXPECT_TRUE(overlap_seen);
    for (int i = 0; i < 24 * 20; i++) {
        softgl_rgba8 c = softgl_image_get(&s, i % 24, i / 24);
        int want = c.a == 0 ? -1 : (c.r ? 0 : 1);
        EXPECT_EQ(hit[i], want) << i;
    }
    for (softgl_image *im : {&z, &zd, &s, &st}) softgl_image_free(im);
}
