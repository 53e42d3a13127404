/* Figures for the colour models (notes, "Color in Computer Graphics"):
 * the HSV hexcone seen from above at two values, RGB primaries beside their
 * CMY complements, and the CIE xy chromaticity diagram. */
#include "part2.h"

#include <math.h>
#include <stdio.h>

static uint8_t to8(double v) { return (uint8_t)lround(fmin(fmax(v, 0.0), 1.0) * 255.0); }

static void hsv_disc(softgl_image *im, int cx, int cy, int radius, double value)
{
    for (int y = cy - radius; y <= cy + radius; y++)
        for (int x = cx - radius; x <= cx + radius; x++) {
            double dx = x + 0.5 - cx, dy = y + 0.5 - cy, r = sqrt(dx * dx + dy * dy);
            if (r > radius) continue;
            /* H is the angle around the V axis, 0 = red on the +x axis,
             * counter-clockwise to 120 = green and 240 = blue; S the distance
             * from the axis. */
            double h = atan2(dy, dx) * 180.0 / M_PI;
            if (h < 0) h += 360.0;
            softgl_rgb c = softgl_hsv_to_rgb((softgl_hsv){h, r / radius, value});
            softgl_image_set(im, x, y, RGBA(to8(c.r), to8(c.g), to8(c.b)));
        }
}

static void swatch(softgl_image *im, int x0, int y0, int size, softgl_rgb c)
{
    for (int y = y0; y < y0 + size; y++)
        for (int x = x0; x < x0 + size; x++) softgl_image_set(im, x, y, RGBA(to8(c.r), to8(c.g), to8(c.b)));
}

int part2_colour(const char *dir)
{
    softgl_image im;
    if (softgl_image_init(&im, 560, 340)) return -1;
    softgl_image_clear(&im, RGBA(255, 255, 255));
    hsv_disc(&im, 140, 200, 120, 1.0);
    hsv_disc(&im, 410, 200, 120, 0.6);
    /* bottom row: the six pure hues at H = 0, 60, ..., 300 (top) and their
     * complements (1,1,1) - (r,g,b), i.e. the colour whose RGB is the
     * original's CMY (bottom) */
    for (int k = 0; k < 6; k++) {
        softgl_rgb c = softgl_hsv_to_rgb((softgl_hsv){60.0 * k, 1.0, 1.0});
        softgl_cmy m = softgl_rgb_to_cmy(c);
        swatch(&im, 40 + 80 * k, 50, 30, c);
        swatch(&im, 40 + 80 * k, 12, 30, (softgl_rgb){m.c, m.m, m.y});
    }
    int rc = part2_save(&im, dir, "colour_hsv_cmy.png");
    softgl_image_free(&im);
    return rc;
}

/* CIE 1931 colour-matching functions by the multi-lobe Gaussian fit of
 * Wyman, Sloan and Shirley, "Simple Analytic Approximations to the CIE XYZ
 * Color Matching Functions", JCGT 2(2), 2013 (accurate to about 1% of the
 * peak, plenty for drawing the spectral locus). At the ends of the
 * spectrum the functions are tiny and the fit's RATIOS drift (at 700 nm it
 * gives x = 0.57 instead of 0.735), so the locus is drawn over 420-645 nm
 * only, where the fit's chromaticities are within about 0.005 of the CIE
 * table; the true locus barely moves beyond those ends. */
static double g(double l, double mu, double s1, double s2)
{
    double t = (l - mu) / (l < mu ? s1 : s2);
    return exp(-0.5 * t * t);
}

static softgl_xyz cmf(double l)
{
    softgl_xyz c;
    c.X = 1.056 * g(l, 599.8, 37.9, 31.0) + 0.362 * g(l, 442.0, 16.0, 26.7) - 0.065 * g(l, 501.1, 20.4, 26.2);
    c.Y = 0.821 * g(l, 568.8, 46.9, 40.5) + 0.286 * g(l, 530.9, 16.3, 31.1);
    c.Z = 1.217 * g(l, 437.0, 11.8, 36.0) + 0.681 * g(l, 459.0, 26.0, 13.8);
    return c;
}

/* XYZ to linear sRGB (IEC 61966-2-1 matrix, D65 white), then its transfer
 * curve; only for display, the course module itself stops at xyY. */
static double srgb_encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055; }

int part2_cie(const char *dir)
{
    const int W = 400, H = 450;
    const double S = 500.0; /* pixels per chromaticity unit: x in [0, 0.8], y in [0, 0.9] */
    softgl_image im, mask;
    if (softgl_image_init(&im, W, H) || softgl_image_init(&mask, W, H)) return -1;
    softgl_image_clear(&im, RGBA(40, 40, 40));
    softgl_image_clear(&mask, RGBA(0, 0, 0));
    /* the spectral locus 420..645 nm, closed by the line of purples */
    softgl_vec2 locus[321];
    int n = 0;
    for (int l = 420; l <= 645; l++) {
        softgl_xyY c = softgl_xyz_to_xyY(cmf(l));
        locus[n++] = (softgl_vec2){c.x * S, c.y * S};
    }
    /* which pixel centres are real colours: the course's own polygon fill */
    softgl_polygon_fill_scanline(&mask, locus, n, RGBA(255, 255, 255));
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            if (softgl_image_get(&mask, x, y).r == 0) continue;
            softgl_xyz c = softgl_xyY_to_xyz((softgl_xyY){(x + 0.5) / S, (y + 0.5) / S, 1.0});
            double r = 3.2406 * c.X - 1.5372 * c.Y - 0.4986 * c.Z;
            double gg = -0.9689 * c.X + 1.8758 * c.Y + 0.0415 * c.Z;
            double b = 0.0557 * c.X - 0.2040 * c.Y + 1.0570 * c.Z;
            /* outside the sRGB triangle some channel is negative: clip it,
             * then scale to the brightest displayable colour of that hue */
            r = fmax(r, 0), gg = fmax(gg, 0), b = fmax(b, 0);
            double m = fmax(r, fmax(gg, b));
            softgl_image_set(&im, x, y,
                             RGBA(to8(srgb_encode(r / m)), to8(srgb_encode(gg / m)), to8(srgb_encode(b / m))));
        }
    /* axes with ticks every 0.1 */
    softgl_rgba8 axis = RGBA(200, 200, 200);
    softgl_line_bresenham(&im, 0, 0, W - 1, 0, axis);
    softgl_line_bresenham(&im, 0, 0, 0, H - 1, axis);
    for (int k = 1; k <= 8; k++) {
        softgl_line_bresenham(&im, (int)(k * 0.1 * S), 0, (int)(k * 0.1 * S), 6, axis);
        softgl_line_bresenham(&im, 0, (int)(k * 0.1 * S), 6, (int)(k * 0.1 * S), axis);
    }
    /* the locus outline, the sRGB primaries' triangle (any mix of three
     * primaries lies in their triangle, notes) and the D65 white point */
    for (int i = 0; i < n; i++) {
        softgl_vec2 a = locus[i], b = locus[(i + 1) % n];
        softgl_line_bresenham(&im, (int)a.x, (int)a.y, (int)b.x, (int)b.y, RGBA(255, 255, 255));
    }
    const double prim[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
    for (int i = 0; i < 3; i++)
        softgl_line_bresenham(&im, (int)(prim[i][0] * S), (int)(prim[i][1] * S), (int)(prim[(i + 1) % 3][0] * S),
                              (int)(prim[(i + 1) % 3][1] * S), RGBA(0, 0, 0));
    softgl_circle_midpoint(&im, (int)(0.3127 * S), (int)(0.3290 * S), 3, 1, 1, RGBA(0, 0, 0));
    int rc = part2_save(&im, dir, "cie_xy_chromaticity.png");
    softgl_image_free(&im);
    softgl_image_free(&mask);
    return rc;
}
