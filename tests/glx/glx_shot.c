/* Screenshot and pixel checks for the GLX client tests.
 *
 *   glx_shot -o out.ppm [-t seconds] [-e r,g,b,tol,min]... [-a x,y,r,g,b,tol]...
 *       Grabs the root window of $DISPLAY with XGetImage (top-left origin)
 *       until every expectation holds or the time runs out, writes the last
 *       grab as PPM, exits 0 if all held. -e: at least `min` pixels within
 *       `tol` (per channel) of r,g,b. -a: the pixel at x,y is within tol.
 *   glx_shot -c a.ppm b.ppm tol max_bad
 *       Compares two PPMs: at most max_bad pixels differ by more than tol in
 *       some channel. Exit 0 when they agree.
 *
 * Polling instead of a fixed sleep: the test does not depend on how fast
 * the client (or the software renderer) is. */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct { int w, h; unsigned char *rgb; } image;
typedef struct { int r, g, b, tol, min; } count_expect;
typedef struct { int x, y, r, g, b, tol; } at_expect;

static int write_ppm(const char *path, const image *im)
{
    FILE *f = fopen(path, "wb");
    if (!f) return -1;
    fprintf(f, "P6\n%d %d\n255\n", im->w, im->h);
    fwrite(im->rgb, 3, (size_t)im->w * im->h, f);
    fclose(f);
    return 0;
}

static int read_ppm(const char *path, image *im)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    int maxv;
    if (fscanf(f, "P6 %d %d %d", &im->w, &im->h, &maxv) != 3 || maxv != 255) { fclose(f); return -1; }
    fgetc(f);
    im->rgb = malloc((size_t)im->w * im->h * 3);
    size_t n = fread(im->rgb, 3, (size_t)im->w * im->h, f);
    fclose(f);
    return n == (size_t)im->w * im->h ? 0 : -1;
}

static int chan(unsigned long pixel, unsigned long mask)
{
    if (!mask) return 0;
    int shift = __builtin_ctzl(mask);
    unsigned long v = (pixel & mask) >> shift, max = mask >> shift;
    return (int)(v * 255 / max);
}

static int grab(Display *dpy, image *im)
{
    Window root = DefaultRootWindow(dpy);
    XWindowAttributes wa;
    XGetWindowAttributes(dpy, root, &wa);
    XImage *x = XGetImage(dpy, root, 0, 0, (unsigned)wa.width, (unsigned)wa.height, AllPlanes, ZPixmap);
    if (!x) return -1;
    im->w = wa.width;
    im->h = wa.height;
    free(im->rgb);
    im->rgb = malloc((size_t)im->w * im->h * 3);
    for (int y = 0; y < im->h; y++)
        for (int xx = 0; xx < im->w; xx++) {
            unsigned long p = XGetPixel(x, xx, y);
            unsigned char *o = im->rgb + ((size_t)y * im->w + xx) * 3;
            o[0] = (unsigned char)chan(p, x->red_mask);
            o[1] = (unsigned char)chan(p, x->green_mask);
            o[2] = (unsigned char)chan(p, x->blue_mask);
        }
    XDestroyImage(x);
    return 0;
}

static int near(const unsigned char *p, int r, int g, int b, int tol)
{
    return abs(p[0] - r) <= tol && abs(p[1] - g) <= tol && abs(p[2] - b) <= tol;
}

static int compare(const char *a, const char *b, int tol, int max_bad)
{
    image x = {0}, y = {0};
    if (read_ppm(a, &x) || read_ppm(b, &y)) { fprintf(stderr, "glx_shot: cannot read images\n"); return 2; }
    if (x.w != y.w || x.h != y.h) { fprintf(stderr, "glx_shot: sizes differ\n"); return 1; }
    int bad = 0;
    for (int i = 0; i < x.w * x.h; i++)
        for (int c = 0; c < 3; c++)
            if (abs(x.rgb[i * 3 + c] - y.rgb[i * 3 + c]) > tol) { bad++; break; }
    printf("glx_shot: %d of %d pixels differ by more than %d (allowed %d)\n", bad, x.w * x.h, tol, max_bad);
    return bad <= max_bad ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc == 6 && !strcmp(argv[1], "-c")) return compare(argv[2], argv[3], atoi(argv[4]), atoi(argv[5]));
    const char *out = NULL;
    double timeout = 10;
    count_expect ce[16];
    at_expect ae[16];
    int nce = 0, nae = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "-o")) out = argv[i + 1];
        else if (!strcmp(argv[i], "-t")) timeout = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "-e") && nce < 16) {
            count_expect *e = &ce[nce++];
            sscanf(argv[i + 1], "%d,%d,%d,%d,%d", &e->r, &e->g, &e->b, &e->tol, &e->min);
        } else if (!strcmp(argv[i], "-a") && nae < 16) {
            at_expect *e = &ae[nae++];
            sscanf(argv[i + 1], "%d,%d,%d,%d,%d,%d", &e->x, &e->y, &e->r, &e->g, &e->b, &e->tol);
        }
    }
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) { fprintf(stderr, "glx_shot: no display\n"); return 2; }
    image im = {0};
    struct timespec start, now;
    clock_gettime(CLOCK_MONOTONIC, &start);
    int ok = 0;
    for (;;) {
        if (grab(dpy, &im) == 0) {
            ok = 1;
            for (int k = 0; k < nce; k++) {
                int n = 0;
                for (int i = 0; i < im.w * im.h; i++) n += near(im.rgb + i * 3, ce[k].r, ce[k].g, ce[k].b, ce[k].tol);
                if (n < ce[k].min) ok = 0;
            }
            for (int k = 0; k < nae; k++) {
                const at_expect *e = &ae[k];
                if (e->x < 0 || e->y < 0 || e->x >= im.w || e->y >= im.h ||
                    !near(im.rgb + ((size_t)e->y * im.w + e->x) * 3, e->r, e->g, e->b, e->tol))
                    ok = 0;
            }
            if (ok) break;
        }
        clock_gettime(CLOCK_MONOTONIC, &now);
        if ((double)(now.tv_sec - start.tv_sec) + (now.tv_nsec - start.tv_nsec) * 1e-9 > timeout) break;
        struct timespec ts = {0, 100000000};
        nanosleep(&ts, NULL);
    }
    if (out) write_ppm(out, &im);
    /* Report what was seen, so a failure says why. */
    for (int k = 0; k < nce; k++) {
        int n = 0;
        for (int i = 0; i < im.w * im.h; i++) n += near(im.rgb + i * 3, ce[k].r, ce[k].g, ce[k].b, ce[k].tol);
        printf("glx_shot: colour %d,%d,%d±%d: %d pixels (need %d)\n", ce[k].r, ce[k].g, ce[k].b, ce[k].tol, n,
               ce[k].min);
    }
    for (int k = 0; k < nae; k++) {
        const at_expect *e = &ae[k];
        if (e->x < im.w && e->y < im.h) {
            const unsigned char *p = im.rgb + ((size_t)e->y * im.w + e->x) * 3;
            printf("glx_shot: pixel %d,%d = %d,%d,%d (want %d,%d,%d±%d)\n", e->x, e->y, p[0], p[1], p[2], e->r,
                   e->g, e->b, e->tol);
        }
    }
    XCloseDisplay(dpy);
    return ok ? 0 : 1;
}
