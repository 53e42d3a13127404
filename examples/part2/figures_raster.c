/* Figures for lines, circles, flood fill and polygon fill (notes Part II,
 * "Raster graphics algorithms"). Small canvases magnified with a pixel
 * grid, so individual pixel decisions can be seen. */
#include "part2.h"

#include <math.h>
#include <stdio.h>

static const softgl_rgba8 WHITE = {255, 255, 255, 255};

/* A thin ideal line through magnified canvas coordinates (pixel centres at
 * (i + 1/2) * scale), drawn with Bresenham in the magnified image. */
static void ideal_line(softgl_image *big, int sx, int sy, double x0, double y0, double x1, double y1,
                       softgl_rgba8 c)
{
    softgl_line_bresenham(big, (int)lround(x0 * sx), (int)lround(y0 * sy), (int)lround(x1 * sx),
                          (int)lround(y1 * sy), c);
}

/* ---- lines: the eight octants, Bresenham | DDA | where they differ ---- */
int part2_lines(const char *dir)
{
    const int N = 33, C = 16, S = 10;
    /* End points (+-14, +-5) and (+-5, +-14): one line per octant, each with
     * an exact tie at its 7th step (y = 5*7/14 = 2.5), where the two
     * algorithms may disagree. */
    const int ends[8][2] = {{14, 5}, {5, 14}, {-5, 14}, {-14, 5}, {-14, -5}, {-5, -14}, {5, -14}, {14, -5}};
    softgl_image bres, dda, diff;
    if (softgl_image_init(&bres, N, N) || softgl_image_init(&dda, N, N) || softgl_image_init(&diff, N, N))
        return -1;
    softgl_image_clear(&bres, WHITE);
    softgl_image_clear(&dda, WHITE);
    softgl_image_clear(&diff, WHITE);
    int differ = 0;
    for (int k = 0; k < 8; k++) {
        int xy1[64], xy2[64];
        int n1 = softgl_line_bresenham_pixels(C, C, C + ends[k][0], C + ends[k][1], xy1, 32);
        int n2 = softgl_line_dda_pixels(C, C, C + ends[k][0], C + ends[k][1], xy2, 32);
        softgl_line_bresenham(&bres, C, C, C + ends[k][0], C + ends[k][1], RGBA(200, 30, 30));
        softgl_line_dda(&dda, C, C, C + ends[k][0], C + ends[k][1], RGBA(30, 60, 200));
        for (int i = 0; i < n1 && i < n2; i++) {
            bool same = xy1[2 * i] == xy2[2 * i] && xy1[2 * i + 1] == xy2[2 * i + 1];
            if (same) {
                softgl_image_set(&diff, xy1[2 * i], xy1[2 * i + 1], RGBA(40, 40, 40));
            } else {
                differ++;
                softgl_image_set(&diff, xy1[2 * i], xy1[2 * i + 1], RGBA(200, 30, 30));
                softgl_image_set(&diff, xy2[2 * i], xy2[2 * i + 1], RGBA(30, 60, 200));
            }
        }
    }
    softgl_image out, big;
    if (softgl_image_init(&out, 3 * N * S + 40, N * S + 20)) return -1;
    softgl_image_clear(&out, RGBA(240, 240, 240));
    const softgl_image *panels[3] = {&bres, &dda, &diff};
    for (int p = 0; p < 3; p++) {
        if (part2_magnify(panels[p], S, S, 1, &big)) return -1;
        for (int k = 0; k < 8; k++)
            ideal_line(&big, S, S, C + 0.5, C + 0.5, C + 0.5 + ends[k][0], C + 0.5 + ends[k][1], RGBA(0, 160, 0));
        part2_blit(&out, &big, 10 + p * (N * S + 10), 10);
        softgl_image_free(&big);
    }
    printf("lines: Bresenham and DDA differ at %d of 8 x 15 pixels (exact ties, minor coordinate decreasing)\n",
           differ);
    int rc = part2_save(&out, dir, "lines_bresenham_dda.png");
    softgl_image_free(&out);
    softgl_image_free(&bres);
    softgl_image_free(&dda);
    softgl_image_free(&diff);
    return rc;
}

/* ---- circles: aspect 1, aspect 3/2 in device pixels, and as displayed ---- */
static void ideal_ellipse(softgl_image *big, int sx, int sy, double cx, double cy, double R, int p, int q)
{
    /* X = a x, Y = y: the curve in pixel coordinates, x = (qR/p) cos t */
    for (int i = 0; i < 2000; i++) {
        double t = 2 * M_PI * i / 2000;
        double x = cx + 0.5 + (double)q * R / p * cos(t), y = cy + 0.5 + R * sin(t);
        softgl_image_set(big, (int)lround(x * sx), (int)lround(y * sy), RGBA(0, 160, 0));
    }
}

int part2_circles(const char *dir)
{
    const int N = 33, C = 16, R = 14, S = 10;
    softgl_image a1, a32;
    if (softgl_image_init(&a1, N, N) || softgl_image_init(&a32, N, N)) return -1;
    softgl_image_clear(&a1, WHITE);
    softgl_image_clear(&a32, WHITE);
    softgl_circle_midpoint(&a1, C, C, R, 1, 1, RGBA(200, 30, 30));
    softgl_circle_midpoint(&a32, C, C, R, 3, 2, RGBA(30, 60, 200));
    softgl_image out, big;
    /* third panel: the 3/2 pixels shown 3 wide and 2 tall, as on the device */
    if (softgl_image_init(&out, 2 * N * S + N * 15 + 40, N * S + 20)) return -1;
    softgl_image_clear(&out, RGBA(240, 240, 240));
    if (part2_magnify(&a1, S, S, 1, &big)) return -1;
    ideal_ellipse(&big, S, S, C, C, R, 1, 1);
    part2_blit(&out, &big, 10, 10);
    softgl_image_free(&big);
    if (part2_magnify(&a32, S, S, 1, &big)) return -1;
    ideal_ellipse(&big, S, S, C, C, R, 3, 2);
    part2_blit(&out, &big, 20 + N * S, 10);
    softgl_image_free(&big);
    if (part2_magnify(&a32, 15, 10, 1, &big)) return -1;
    ideal_ellipse(&big, 15, 10, C, C, R, 3, 2);
    part2_blit(&out, &big, 30 + 2 * N * S, 10);
    softgl_image_free(&big);
    int rc = part2_save(&out, dir, "circle_midpoint.png");
    softgl_image_free(&out);
    softgl_image_free(&a1);
    softgl_image_free(&a32);
    return rc;
}

/* ---- flood fill: the same 8-connected boundaries, 4- vs 8-fill ---- */
int part2_flood_fill(const char *dir)
{
    const int W = 48, H = 32, S = 10;
    const softgl_rgba8 black = RGBA(0, 0, 0), gray = RGBA(150, 150, 150);
    softgl_image f4, f8;
    if (softgl_image_init(&f4, W, H) || softgl_image_init(&f8, W, H)) return -1;
    softgl_image *imgs[2] = {&f4, &f8};
    long counts[2];
    for (int k = 0; k < 2; k++) {
        softgl_image *im = imgs[k];
        softgl_image_clear(im, WHITE);
        /* a midpoint circle and a diamond of diagonal lines: both boundaries
         * are 8-connected, not 4-connected */
        softgl_circle_midpoint(im, 13, 16, 11, 1, 1, black);
        softgl_line_bresenham(im, 36, 4, 46, 14, black);
        softgl_line_bresenham(im, 46, 14, 36, 24, black);
        softgl_line_bresenham(im, 36, 24, 26, 14, black);
        softgl_line_bresenham(im, 26, 14, 36, 4, black);
        long a = k == 0 ? softgl_flood_fill4(im, 13, 16, black, gray) : softgl_flood_fill8(im, 13, 16, black, gray);
        /* (in the 8-connected panel the first fill has already leaked into
         * the diamond, so its seed finds it filled: b = 0) */
        long b = k == 0 ? softgl_flood_fill4(im, 36, 14, black, gray) : softgl_flood_fill8(im, 36, 14, black, gray);
        counts[k] = a + b;
    }
    printf("flood fill: 4-connected filled %ld pixels, 8-connected %ld (leaks through diagonal gaps)\n", counts[0],
           counts[1]);
    softgl_image out, big;
    if (softgl_image_init(&out, 2 * W * S + 30, H * S + 20)) return -1;
    softgl_image_clear(&out, RGBA(240, 240, 240));
    for (int k = 0; k < 2; k++) {
        if (part2_magnify(imgs[k], S, S, 1, &big)) return -1;
        part2_blit(&out, &big, 10 + k * (W * S + 10), 10);
        softgl_image_free(&big);
    }
    int rc = part2_save(&out, dir, "flood_fill_4_vs_8.png");
    softgl_image_free(&out);
    softgl_image_free(&f4);
    softgl_image_free(&f8);
    return rc;
}

/* ---- polygon fill: a concave polygon and a mesh sharing edges ---- */
int part2_polygon_fill(const char *dir)
{
    const int W = 44, H = 30, S = 12;
    softgl_image im;
    if (softgl_image_init(&im, W, H)) return -1;
    softgl_image_clear(&im, WHITE);
    /* concave: an arrow-head with a notch, non-integer vertices, and a
     * horizontal bottom edge and top edge */
    const softgl_vec2 concave[] = {{2.0, 3.0}, {19.0, 3.0}, {19.0, 26.0}, {11.3, 12.6}, {3.7, 26.0}, {8.4, 12.0}};
    softgl_polygon_fill_scanline(&im, concave, 6, RGBA(230, 120, 40));
    /* a mesh of five polygons tiling [22, 42] x [2, 27] */
    const softgl_vec2 m0[] = {{22, 2}, {31.3, 2}, {28.6, 11.2}, {22, 9.5}};
    const softgl_vec2 m1[] = {{31.3, 2}, {42, 2}, {42, 14.7}, {28.6, 11.2}};
    const softgl_vec2 m2[] = {{22, 9.5}, {28.6, 11.2}, {33.5, 20.5}, {22, 27}};
    const softgl_vec2 m3[] = {{28.6, 11.2}, {42, 14.7}, {33.5, 20.5}};
    const softgl_vec2 m4[] = {{33.5, 20.5}, {42, 14.7}, {42, 27}, {22, 27}};
    const softgl_vec2 *mesh[5] = {m0, m1, m2, m3, m4};
    const int mn[5] = {4, 4, 4, 3, 4};
    const softgl_rgba8 mc[5] = {RGBA(90, 160, 220), RGBA(120, 200, 120), RGBA(220, 200, 90), RGBA(200, 110, 200),
                                RGBA(120, 220, 220)};
    long sum = 0;
    for (int k = 0; k < 5; k++) sum += softgl_polygon_fill_scanline(&im, mesh[k], mn[k], mc[k]);
    printf("polygon fill: the 5-polygon mesh wrote %ld pixels for a 20 x 25 rectangle (%d)\n", sum, 20 * 25);
    softgl_image big;
    if (part2_magnify(&im, S, S, 1, &big)) return -1;
    /* the exact edges over the pixels (sample points are the pixel centres) */
    for (int i = 0; i < 6; i++)
        ideal_line(&big, S, S, concave[i].x, concave[i].y, concave[(i + 1) % 6].x, concave[(i + 1) % 6].y,
                   RGBA(0, 0, 0));
    for (int k = 0; k < 5; k++)
        for (int i = 0; i < mn[k]; i++)
            ideal_line(&big, S, S, mesh[k][i].x, mesh[k][i].y, mesh[k][(i + 1) % mn[k]].x,
                       mesh[k][(i + 1) % mn[k]].y, RGBA(0, 0, 0));
    for (int y = 0; y < H; y++) /* pixel centres */
        for (int x = 0; x < W; x++) softgl_image_set(&big, x * S + S / 2, y * S + S / 2, RGBA(60, 60, 60));
    int rc = part2_save(&big, dir, "polygon_fill_scanline.png");
    softgl_image_free(&big);
    softgl_image_free(&im);
    return rc;
}
