/* Boundary flood fill (notes, "Flood fill algorithm"), 4- and 8-connected.
 *
 * The notes' FloodFill(x, y) colours a pixel that is neither black (the
 * boundary) nor gray (the fill) and recurses into its four neighbours; the
 * 8-connected version recurses into all eight. We fill exactly the same
 * set of pixels, but:
 *
 *  - without recursion: the recursion depth of FloodFill can reach the
 *    number of pixels of the area (a 2000 x 2000 region is 4 million nested
 *    calls, hundreds of megabytes of C stack against the usual 8 MB), so it
 *    overflows the stack and crashes on large areas. The notes already
 *    point at this ("its realization causes problems, mainly because of the
 *    recurrence, which consumes a lot of memory"). Pending work is kept on
 *    an explicit stack in heap memory, which grows as needed and reports
 *    failure (-1) instead of crashing;
 *  - span by span: a popped seed is extended left and right to the whole
 *    run of fillable pixels of its row, the run is filled, and the rows
 *    above and below are scanned once under it, pushing one seed per run of
 *    fillable pixels. This also removes the notes' other complaint, that
 *    "the color of a pixel is often checked few times". For 8-connectivity
 *    the rows above and below are scanned one pixel further on each side,
 *    since a diagonal neighbour of the run's end pixel is adjacent to it.
 *
 * Set equality with the recursive definition: a pixel is filled iff it is
 * fillable and joined to the seed by a chain of fillable 4- (8-) neighbours;
 * a run is horizontally 4-connected, and every fillable pixel adjacent to a
 * filled run lies in a run that gets a seed. */
#include "course/course_internal.h"

#include <stdlib.h>
#include <string.h>

typedef struct seed {
    int x, y;
} seed;

static bool same(const uint8_t *p, softgl_rgba8 c) { return memcmp(p, &c, 4) == 0; }

/* trace (may be NULL) is told every run as it is filled, with the number of
 * seeds then waiting on the stack. */
static long flood(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill, int reach,
                  softgl_flood_span_fn trace, void *user)
{
    const int W = img->width, H = img->height;
#define PIX(px, py) (img->pixels + 4 * ((size_t)(py) * (size_t)W + (size_t)(px)))
#define FILLABLE(px, py) (!same(PIX(px, py), boundary) && !same(PIX(px, py), fill))
    if (x < 0 || y < 0 || x >= W || y >= H || !FILLABLE(x, y)) return 0;
    size_t cap = 256, top = 0;
    seed *stack = malloc(cap * sizeof *stack);
    if (!stack) return -1;
    stack[top++] = (seed){x, y};
    long filled = 0;
    while (top > 0) {
        seed s = stack[--top];
        if (!FILLABLE(s.x, s.y)) continue; /* filled meanwhile via another run */
        int l = s.x, r = s.x;
        while (l > 0 && FILLABLE(l - 1, s.y)) l--;
        while (r < W - 1 && FILLABLE(r + 1, s.y)) r++;
        for (int i = l; i <= r; i++) memcpy(PIX(i, s.y), &fill, 4);
        filled += r - l + 1;
        for (int dy = -1; dy <= 1; dy += 2) {
            int ny = s.y + dy;
            if (ny < 0 || ny >= H) continue;
            int a = l - reach < 0 ? 0 : l - reach, b = r + reach > W - 1 ? W - 1 : r + reach;
            for (int i = a; i <= b; i++) {
                if (!FILLABLE(i, ny)) continue;
                if (top == cap) {
                    seed *grown = cap <= SIZE_MAX / 2 / sizeof *stack ? realloc(stack, 2 * cap * sizeof *stack) : NULL;
                    if (!grown) {
                        free(stack);
                        return -1;
                    }
                    stack = grown;
                    cap *= 2;
                }
                stack[top++] = (seed){i, ny};
                while (i + 1 <= b && FILLABLE(i + 1, ny)) i++; /* one seed per run */
            }
        }
        if (trace) trace(user, s.y, l, r + 1, (long)top);
    }
    free(stack);
    return filled;
#undef FILLABLE
#undef PIX
}

SGL_EXPORT long softgl_flood_fill4(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill)
{
    return flood(img, x, y, boundary, fill, 0, NULL, NULL);
}

SGL_EXPORT long softgl_flood_fill8(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill)
{
    return flood(img, x, y, boundary, fill, 1, NULL, NULL);
}

SGL_EXPORT long softgl_flood_fill_trace(softgl_image *img, int x, int y, softgl_rgba8 boundary, softgl_rgba8 fill,
                                        int connectivity, softgl_flood_span_fn trace, void *user)
{
    if (connectivity != 4 && connectivity != 8) return -1;
    return flood(img, x, y, boundary, fill, connectivity == 8 ? 1 : 0, trace, user);
}
