// Hidden-surface removal (notes, "Hidden surface removal"): back-face
// removal; depth sort, the scan-line algorithm and the z-buffer give the
// same image on random non-intersecting scenes (some with cyclic
// overlaps), and depth sort splits a cyclic triple correctly.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

struct Scene {
    std::vector<std::vector<softgl_vec3>> verts;
    std::vector<softgl_rgba8> colours;
    std::vector<softgl_polygon3> polys() const
    {
        std::vector<softgl_polygon3> p;
        for (size_t i = 0; i < verts.size(); i++) p.push_back({verts[i].data(), (int)verts[i].size(), colours[i]});
        return p;
    }
};

static const softgl_rgba8 BG = {255, 255, 255, 255};

struct Images {
    softgl_image ds, sl, zb;
    softgl_depth_sort_stats st;
    Images(const Scene &s, int W, int H)
    {
        auto p = s.polys();
        for (softgl_image *im : {&ds, &sl, &zb}) {
            EXPECT_EQ(softgl_image_init(im, W, H), 0);
            softgl_image_clear(im, BG);
        }
        EXPECT_EQ(softgl_hsr_depth_sort(&ds, p.data(), (int)p.size(), &st), 0);
        EXPECT_EQ(softgl_hsr_scanline(&sl, p.data(), (int)p.size()), 0);
        EXPECT_EQ(softgl_hsr_zbuffer(&zb, p.data(), (int)p.size()), 0);
    }
    ~Images()
    {
        softgl_image_free(&ds);
        softgl_image_free(&sl);
        softgl_image_free(&zb);
    }
    static int differ(const softgl_image &a, const softgl_image &b)
    {
        int n = 0;
        for (int i = 0; i < a.width * a.height; i++) n += std::memcmp(a.pixels + 4 * i, b.pixels + 4 * i, 4) != 0;
        return n;
    }
};

static double plane_side(const std::vector<softgl_vec3> &plane_of, const softgl_vec3 &p)
{
    const softgl_vec3 &a = plane_of[0], &b = plane_of[1], &c = plane_of[2];
    double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    return nx * (p.x - a.x) + ny * (p.y - a.y) + nz * (p.z - a.z);
}

// true if one triangle lies wholly (strictly) on one side of the other's
// plane: then they cannot intersect.
static bool separated(const std::vector<softgl_vec3> &a, const std::vector<softgl_vec3> &b)
{
    for (int pass = 0; pass < 2; pass++) {
        const auto &p = pass ? b : a, &q = pass ? a : b;
        bool pos = true, neg = true;
        for (auto &v : q) {
            double s = plane_side(p, v);
            pos &= s > 1e-6;
            neg &= s < -1e-6;
        }
        if (pos || neg) return true;
    }
    return false;
}

// The classic cyclic triple: stick i lies over stick i-1 near their crossing;
// no order of the three whole faces is right.
static Scene cyclic_sticks()
{
    Scene s;
    const softgl_rgba8 col[3] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
    double corner[3][2];
    for (int i = 0; i < 3; i++) {
        double a = M_PI / 2 + 2 * M_PI * i / 3;
        corner[i][0] = 60 + 40 * std::cos(a);
        corner[i][1] = 55 + 40 * std::sin(a);
    }
    for (int i = 0; i < 3; i++) {
        double *p = corner[i], *q = corner[(i + 1) % 3];
        double dx = q[0] - p[0], dy = q[1] - p[1], len = std::sqrt(dx * dx + dy * dy);
        dx /= len, dy /= len;
        double nx = -dy * 6, ny = dx * 6, ext = 12;
        double ax = p[0] - dx * ext, ay = p[1] - dy * ext, bx = q[0] + dx * ext, by = q[1] + dy * ext;
        s.verts.push_back({{ax - nx, ay - ny, 30}, {bx - nx, by - ny, 0}, {bx + nx, by + ny, 0}, {ax + nx, ay + ny, 30}});
        s.colours.push_back(col[i]);
    }
    return s;
}

TEST(HSR, ThreeMethodsAgreeOnRandomNonIntersectingScenes)
{
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> u(0, 1);
    const int W = 96, H = 80;
    int scenes = 0, with_splits = 0, with_swaps = 0;
    for (int trial = 0; trial < 300; trial++) {
        Scene s;
        if (trial % 4 == 0) { // a cyclic triple at a random place and size
            Scene c = cyclic_sticks();
            double ox = u(rng) * 40 - 30, oy = u(rng) * 30 - 25, sc = 0.4 + 0.5 * u(rng), dz = u(rng) * 60;
            for (auto &f : c.verts)
                for (auto &v : f) v = {ox + sc * v.x, oy + sc * v.y, dz + v.z};
            s = c;
        }
        int want = (int)s.verts.size() + 2 + trial % 12;
        for (int tries = 0; (int)s.verts.size() < want && tries < 400; tries++) {
            // a random triangle, tilted in depth
            double cx = u(rng) * W, cy = u(rng) * H, r = 8 + u(rng) * 30, z0 = u(rng) * 100;
            std::vector<softgl_vec3> t;
            double a0 = u(rng) * 2 * M_PI;
            double gx = (u(rng) - 0.5) * 2, gy = (u(rng) - 0.5) * 2; // depth gradient
            for (int k = 0; k < 3; k++) {
                double a = a0 + k * 2 * M_PI / 3 + (u(rng) - 0.5);
                double x = cx + r * std::cos(a), y = cy + r * std::sin(a);
                t.push_back({x, y, z0 + gx * (x - cx) + gy * (y - cy)});
            }
            bool ok = true;
            for (auto &o : s.verts) ok &= separated(t, o);
            if (!ok) continue;
            s.verts.push_back(t);
            s.colours.push_back({(uint8_t)(rng() % 256), (uint8_t)(rng() % 256), (uint8_t)(rng() % 256), 255});
        }
        Images im(s, W, H);
        EXPECT_EQ(im.st.unresolved, 0) << "trial " << trial;
        EXPECT_EQ(Images::differ(im.ds, im.zb), 0) << "depth sort vs z-buffer, trial " << trial;
        EXPECT_EQ(Images::differ(im.sl, im.zb), 0) << "scan-line vs z-buffer, trial " << trial;
        scenes++;
        with_splits += im.st.splits > 0;
        with_swaps += im.st.swaps > 0;
    }
    EXPECT_EQ(scenes, 300);
    EXPECT_GT(with_swaps, 20);  // the reordering path ran
    EXPECT_GE(with_splits, 60); // the cyclic scenes were split
}

TEST(HSR, DepthSortSplitsACyclicTriple)
{
    Scene s = cyclic_sticks();
    Images im(s, 120, 110);
    EXPECT_GE(im.st.splits, 1);
    EXPECT_EQ(im.st.unresolved, 0);
    EXPECT_EQ(im.st.drawn, 3 + im.st.splits); // every split adds one piece
    EXPECT_EQ(Images::differ(im.ds, im.zb), 0);
    EXPECT_EQ(Images::differ(im.sl, im.zb), 0);
    // at each corner the stick starting there (high end) is on top of the
    // stick ending there (low end): the cycle really is drawn
    for (int i = 0; i < 3; i++) {
        double a = M_PI / 2 + 2 * M_PI * i / 3;
        int x = (int)(60 + 40 * std::cos(a)), y = (int)(55 + 40 * std::sin(a));
        softgl_rgba8 c = softgl_image_get(&im.ds, x, y);
        const softgl_rgba8 &top = s.colours[i];
        EXPECT_EQ(std::memcmp(&c, &top, 4), 0) << "corner " << i;
    }
    // and every stick is visible somewhere
    for (int i = 0; i < 3; i++) {
        int n = 0;
        for (int k = 0; k < im.ds.width * im.ds.height; k++) n += std::memcmp(im.ds.pixels + 4 * k, &s.colours[i], 4) == 0;
        EXPECT_GT(n, 200);
    }
    // the same faces in any list order give the same image
    Scene r = s;
    std::swap(r.verts[0], r.verts[2]);
    std::swap(r.colours[0], r.colours[2]);
    Images im2(r, 120, 110);
    EXPECT_EQ(Images::differ(im2.ds, im.zb), 0);
}

TEST(HSR, InterpenetratingFacesAreSplitAlongTheirIntersection)
{
    Scene s;
    s.verts.push_back({{5, 5, 0}, {70, 10, 50}, {10, 60, 0}});
    s.verts.push_back({{65, 5, 10}, {60, 60, 10}, {2, 30, 40}});
    s.colours = {{255, 0, 0, 255}, {0, 0, 255, 255}};
    Images im(s, 80, 70);
    EXPECT_GE(im.st.splits, 1);
    EXPECT_EQ(Images::differ(im.ds, im.zb), 0);
    EXPECT_EQ(Images::differ(im.sl, im.zb), 0);
    // both faces win somewhere inside their overlap
    int red = 0, blue = 0;
    for (int k = 0; k < im.zb.width * im.zb.height; k++) {
        red += im.zb.pixels[4 * k] == 255 && im.zb.pixels[4 * k + 2] == 0;
        blue += im.zb.pixels[4 * k + 2] == 255 && im.zb.pixels[4 * k] == 0;
    }
    EXPECT_GT(red, 300);
    EXPECT_GT(blue, 300);
}

TEST(HSR, BackfaceRemoval)
{
    // a unit cube, faces counter-clockwise from outside
    const softgl_vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int quad[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    softgl_vec3 v[6][4];
    softgl_polygon3 f[6];
    for (int k = 0; k < 6; k++) {
        for (int j = 0; j < 4; j++) v[k][j] = c[quad[k][j]];
        f[k] = {v[k], 4, {0, 0, 0, 255}};
    }
    unsigned char vis[6];
    // orthographic along -z (viewer at +z infinity): only the z = 1 face;
    // the four side faces are edge-on, <N, v> = 0: invisible (notes: <= 0)
    EXPECT_EQ(softgl_hsr_backface(f, 6, 0, 0, 1, 0, vis), 1);
    EXPECT_EQ(vis[1], 1);
    // a viewer direction between +x, +y and +z sees three faces
    EXPECT_EQ(softgl_hsr_backface(f, 6, 1, 1, 1, 0, vis), 3);
    EXPECT_TRUE(vis[1] && vis[3] && vis[4]);
    // a viewer POINT in front of the z = 1 face but off to the side at x = 5
    // also sees the x = 1 face (perspective), not the x = 0 face
    EXPECT_EQ(softgl_hsr_backface(f, 6, 5, 0.5, 4, 1, vis), 2);
    EXPECT_TRUE(vis[1] && vis[4] && !vis[5]);
    // homogeneous: the same point with w = 2
    EXPECT_EQ(softgl_hsr_backface(f, 6, 10, 1, 8, 2, vis), 2);
    // viewer inside the cube: every face turns its back
    EXPECT_EQ(softgl_hsr_backface(f, 6, 0.5, 0.5, 0.5, 1, vis), 0);
}

TEST(HSR, EdgeOnAndEmptyInput)
{
    softgl_image img;
    ASSERT_EQ(softgl_image_init(&img, 10, 10), 0);
    softgl_image_clear(&img, BG);
    // a face parallel to the view direction covers no pixel in any method
    softgl_vec3 v[] = {{1, 1, 0}, {8, 1, 0}, {8, 1, 5}, {1, 1, 5}};
    softgl_polygon3 f = {v, 4, {0, 0, 0, 255}};
    softgl_depth_sort_stats st;
    EXPECT_EQ(softgl_hsr_depth_sort(&img, &f, 1, &st), 0);
    EXPECT_EQ(softgl_hsr_scanline(&img, &f, 1), 0);
    EXPECT_EQ(softgl_hsr_zbuffer(&img, &f, 1), 0);
    EXPECT_EQ(softgl_hsr_depth_sort(&img, nullptr, 0, &st), 0);
    EXPECT_EQ(softgl_hsr_scanline(&img, nullptr, 0), 0);
    EXPECT_EQ(softgl_hsr_zbuffer(&img, nullptr, 0), 0);
    for (int i = 0; i < 100; i++) EXPECT_EQ(img.pixels[4 * i], 255);
    softgl_image_free(&img);
}
