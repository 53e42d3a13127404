// Flood fill (notes, "Flood fill algorithm"): 4- vs 8-connected boundary
// fill, against the notes' recursive definition, and on an area far too
// big for the recursive form.
#include <gtest/gtest.h>

#include <softgl/course.h>

#include <cstring>
#include <random>
#include <vector>

static const softgl_rgba8 WHITE = {255, 255, 255, 255}, BLACK = {0, 0, 0, 255}, GRAY = {128, 128, 128, 255};

static bool eq(softgl_rgba8 a, softgl_rgba8 b) { return std::memcmp(&a, &b, 4) == 0; }

// The notes' FloodFill(x, y), with its recursion replaced by a work list
// (same set: every pixel neither black nor gray reachable through 4 or 8
// neighbours).
static long reference_fill(softgl_image *img, int x, int y, int conn)
{
    std::vector<std::pair<int, int>> work{{x, y}};
    long n = 0;
    while (!work.empty()) {
        auto [px, py] = work.back();
        work.pop_back();
        if (px < 0 || py < 0 || px >= img->width || py >= img->height) continue;
        softgl_rgba8 c = softgl_image_get(img, px, py);
        if (eq(c, BLACK) || eq(c, GRAY)) continue;
        softgl_image_set(img, px, py, GRAY);
        n++;
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++)
                if ((dx || dy) && (conn == 8 || dx == 0 || dy == 0)) work.push_back({px + dx, py + dy});
    }
    return n;
}

// A diamond of diagonal Bresenham lines: 8-connected, but with a diagonal
// gap at every step, so a 4-fill stays inside and an 8-fill leaks out.
TEST(FloodFill, FourAndEightDifferOnAnEightConnectedBoundary)
{
    softgl_image a, b;
    ASSERT_EQ(softgl_image_init(&a, 30, 30), 0);
    ASSERT_EQ(softgl_image_init(&b, 30, 30), 0);
    for (softgl_image *im : {&a, &b}) {
        softgl_image_clear(im, WHITE);
        softgl_line_bresenham(im, 15, 5, 25, 15, BLACK);
        softgl_line_bresenham(im, 25, 15, 15, 25, BLACK);
        softgl_line_bresenham(im, 15, 25, 5, 15, BLACK);
        softgl_line_bresenham(im, 5, 15, 15, 5, BLACK);
    }
    // inside: rows 6..24, |x - 15| < 10 - |y - 15|: 1 + 3 + ... + 17 twice + 19
    long inside = 0;
    for (int y = 6; y <= 24; y++) inside += 2 * (9 - std::abs(y - 15)) + 1;
    EXPECT_EQ(softgl_flood_fill4(&a, 15, 15, BLACK, GRAY), inside);
    EXPECT_TRUE(eq(softgl_image_get(&a, 0, 0), WHITE));
    EXPECT_EQ(softgl_flood_fill8(&b, 15, 15, BLACK, GRAY), 30 * 30 - 40); // everything but the 40 boundary pixels
    EXPECT_TRUE(eq(softgl_image_get(&b, 0, 0), GRAY));
    // seeds on the boundary or on filled pixels do nothing
    EXPECT_EQ(softgl_flood_fill4(&a, 15, 5, BLACK, GRAY), 0);
    EXPECT_EQ(softgl_flood_fill4(&a, 15, 15, BLACK, GRAY), 0);
    EXPECT_EQ(softgl_flood_fill8(&a, -1, 3, BLACK, GRAY), 0);
    softgl_image_free(&a);
    softgl_image_free(&b);
}

TEST(FloodFill, SameSetAsTheRecursiveDefinitionOnRandomImages)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; trial++) {
        int W = 5 + (int)(rng() % 40), H = 5 + (int)(rng() % 40);
        double density = 0.2 + 0.4 * (rng() % 100) / 100.0;
        softgl_image a, b;
        ASSERT_EQ(softgl_image_init(&a, W, H), 0);
        ASSERT_EQ(softgl_image_init(&b, W, H), 0);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double r = (rng() % 1000) / 1000.0;
                softgl_rgba8 c = r < density ? BLACK : (r < density + 0.05 ? GRAY : WHITE);
                softgl_image_set(&a, x, y, c);
                softgl_image_set(&b, x, y, c);
            }
        int conn = trial % 2 ? 8 : 4, sx = (int)(rng() % W), sy = (int)(rng() % H);
        long n = conn == 4 ? softgl_flood_fill4(&a, sx, sy, BLACK, GRAY) : softgl_flood_fill8(&a, sx, sy, BLACK, GRAY);
        EXPECT_EQ(n, reference_fill(&b, sx, sy, conn));
        EXPECT_EQ(std::memcmp(a.pixels, b.pixels, (size_t)W * H * 4), 0) << "trial " << trial;
        softgl_image_free(&a);
        softgl_image_free(&b);
    }
}

// 4 million pixels in a serpentine: the notes' recursion would nest about
// that deep (and overflow any normal C stack); the span stack does not.
TEST(FloodFill, HugeAreaWithoutRecursion)
{
    const int N = 2000;
    softgl_image img;
    ASSERT_EQ(softgl_image_init(&img, N, N), 0);
    softgl_image_clear(&img, WHITE);
    for (int y = 2; y < N; y += 4) { // walls with alternating gaps: a maze of one long corridor
        int gap = (y / 4) % 2 ? 0 : N - 1;
        for (int x = 0; x < N; x++)
            if (x != gap) softgl_image_set(&img, x, y, BLACK);
    }
    long walls = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) walls += eq(softgl_image_get(&img, x, y), BLACK);
    EXPECT_EQ(softgl_flood_fill4(&img, 0, 0, BLACK, GRAY), (long)N * N - walls);
    softgl_image_free(&img);
}
