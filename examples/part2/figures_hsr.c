/* Figures for hidden-surface removal (notes, "Hidden surface removal"):
 * one scene with a cube (back faces removed first), three sticks that
 * overlap cyclically (no order of whole faces is right: depth sort must
 * split) and two triangles that pierce each other, drawn by depth sort,
 * the scan-line algorithm and the z-buffer; plus the pixels where the three
 * images differ (there are none unless two faces have exactly equal depth
 * at a pixel centre). */
#include "part2.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define W 360
#define H 260

typedef struct scene {
    softgl_vec3 v[64];
    int nv;
    softgl_polygon3 f[16];
    int nf;
} scene;

static softgl_vec3 *verts(scene *s, int n)
{
    softgl_vec3 *p = &s->v[s->nv];
    s->nv += n;
    return p;
}

static void face(scene *s, const softgl_vec3 *v, int n, softgl_rgba8 c)
{
    s->f[s->nf++] = (softgl_polygon3){v, n, c};
}

/* Stick i of the cyclic triple runs from corner i to corner i+1 of a
 * triangle, high (near) at its start and low at its end, so near corner
 * i+1 stick i+1 (starting high) lies over stick i (ending low): 1 over 0,
 * 2 over 1, 0 over 2. Each stick is a planar rectangle. */
static void sticks(scene *s, double cx, double cy, double r)
{
    const softgl_rgba8 col[3] = {RGBA(220, 60, 60), RGBA(60, 170, 60), RGBA(60, 90, 220)};
    double corner[3][2];
    for (int i = 0; i < 3; i++) {
        double a = M_PI / 2 + 2 * M_PI * i / 3;
        corner[i][0] = cx + r * cos(a);
        corner[i][1] = cy + r * sin(a);
    }
    for (int i = 0; i < 3; i++) {
        double *p = corner[i], *q = corner[(i + 1) % 3];
        double dx = q[0] - p[0], dy = q[1] - p[1], len = sqrt(dx * dx + dy * dy);
        dx /= len, dy /= len;
        double nx = -dy * 11, ny = dx * 11, ext = 22;
        double ax = p[0] - dx * ext, ay = p[1] - dy * ext, bx = q[0] + dx * ext, by = q[1] + dy * ext;
        softgl_vec3 *v = verts(s, 4);
        v[0] = (softgl_vec3){ax - nx, ay - ny, 40};
        v[1] = (softgl_vec3){bx - nx, by - ny, 0};
        v[2] = (softgl_vec3){bx + nx, by + ny, 0};
        v[3] = (softgl_vec3){ax + nx, ay + ny, 40};
        face(s, v, 4, col[i]);
    }
}

static void piercing_triangles(scene *s, double cx, double cy)
{
    softgl_vec3 *a = verts(s, 3), *b = verts(s, 3);
    a[0] = (softgl_vec3){cx - 45, cy - 30, 10};
    a[1] = (softgl_vec3){cx + 50, cy - 12, 60};
    a[2] = (softgl_vec3){cx - 30, cy + 35, 10};
    b[0] = (softgl_vec3){cx + 40, cy - 35, 15};
    b[1] = (softgl_vec3){cx + 30, cy + 38, 15};
    b[2] = (softgl_vec3){cx - 52, cy + 8, 55};
    face(s, a, 3, RGBA(230, 170, 40));
    face(s, b, 3, RGBA(150, 80, 200));
}

/* A cube rotated about x and y, every face counter-clockwise seen from
 * outside; back-face removal keeps the three faces turned to the viewer. */
static void cube(scene *s, double cx, double cy, double half, unsigned char *visible, scene *all)
{
    static const int quad[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    const softgl_rgba8 col[6] = {RGBA(250, 120, 120), RGBA(120, 250, 120), RGBA(120, 120, 250),
                                 RGBA(250, 250, 120), RGBA(120, 250, 250), RGBA(250, 120, 250)};
    softgl_vec3 c[8];
    double ax = 0.5, ay = 0.6;
    for (int i = 0; i < 8; i++) {
        double x = (i & 1) ^ ((i >> 1) & 1) ? half : -half, y = (i & 2) ? half : -half, z = (i & 4) ? half : -half;
        double y1 = y * cos(ax) - z * sin(ax), z1 = y * sin(ax) + z * cos(ax);
        double x2 = x * cos(ay) + z1 * sin(ay), z2 = -x * sin(ay) + z1 * cos(ay);
        c[i] = (softgl_vec3){cx + x2, cy + y1, 50 + z2};
    }
    for (int k = 0; k < 6; k++) {
        softgl_vec3 *v = verts(all, 4);
        for (int j = 0; j < 4; j++) v[j] = c[quad[k][j]];
        face(all, v, 4, col[k]);
    }
    /* the notes' test on every face: N = k x l, v = (0, 0, 1) (orthographic) */
    softgl_hsr_backface(&all->f[all->nf - 6], 6, 0, 0, 1, 0, visible);
    for (int k = 0; k < 6; k++)
        if (visible[k]) face(s, all->f[all->nf - 6 + k].v, 4, col[k]);
}

int part2_hsr(const char *dir)
{
    static scene s, all;
    memset(&s, 0, sizeof s);
    memset(&all, 0, sizeof all);
    unsigned char visible[6];
    cube(&s, 290, 190, 35, visible, &all);
    sticks(&s, 105, 125, 75);
    piercing_triangles(&s, 285, 70);

    const softgl_rgba8 bg = RGBA(255, 255, 255);
    softgl_image ds, sl, zb, diff, cull;
    if (softgl_image_init(&ds, W, H) || softgl_image_init(&sl, W, H) || softgl_image_init(&zb, W, H) ||
        softgl_image_init(&diff, W, H) || softgl_image_init(&cull, W, H))
        return -1;
    softgl_image_clear(&ds, bg);
    softgl_image_clear(&sl, bg);
    softgl_image_clear(&zb, bg);
    softgl_depth_sort_stats st;
    if (softgl_hsr_depth_sort(&ds, s.f, s.nf, &st) || softgl_hsr_scanline(&sl, s.f, s.nf) ||
        softgl_hsr_zbuffer(&zb, s.f, s.nf))
        return -1;
    printf("hsr: %d faces (%d cube faces culled); depth sort: %d swaps, %d splits, %d pieces, %d unresolved\n",
           s.nf, 6 - (visible[0] + visible[1] + visible[2] + visible[3] + visible[4] + visible[5]), st.swaps,
           st.splits, st.drawn, st.unresolved);
    int d_ds = 0, d_sl = 0;
    softgl_image_clear(&diff, bg);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            softgl_rgba8 a = softgl_image_get(&ds, x, y), b = softgl_image_get(&sl, x, y),
                         c = softgl_image_get(&zb, x, y);
            bool e1 = memcmp(&a, &c, 4) != 0, e2 = memcmp(&b, &c, 4) != 0;
            d_ds += e1;
            d_sl += e2;
            softgl_rgba8 g = {(uint8_t)(c.r / 4 + 180), (uint8_t)(c.g / 4 + 180), (uint8_t)(c.b / 4 + 180), 255};
            softgl_image_set(&diff, x, y, e1 || e2 ? RGBA(255, 0, 0) : g);
        }
    printf("hsr: pixels differing from the z-buffer: depth sort %d, scan-line %d\n", d_ds, d_sl);
    /* without back-face removal, painting the cube's faces in list order
     * shows hidden faces through: the reason for the test */
    softgl_image_clear(&cull, bg);
    for (int k = 0; k < 6; k++) {
        const softgl_polygon3 *f = &all.f[k];
        softgl_vec2 p[4];
        for (int j = 0; j < 4; j++) p[j] = (softgl_vec2){f->v[j].x - 180, f->v[j].y - 60};
        softgl_polygon_fill_scanline(&cull, p, 4, f->colour);
    }
    for (int k = 0; k < 6; k++) {
        if (!visible[k]) continue;
        const softgl_polygon3 *f = &all.f[k];
        softgl_vec2 p[4];
        for (int j = 0; j < 4; j++) p[j] = (softgl_vec2){f->v[j].x - 60, f->v[j].y - 60};
        softgl_polygon_fill_scanline(&cull, p, 4, f->colour);
    }
    int rc = 0;
    rc |= part2_save(&ds, dir, "hsr_depth_sort.png");
    rc |= part2_save(&sl, dir, "hsr_scanline.png");
    rc |= part2_save(&zb, dir, "hsr_zbuffer.png");
    rc |= part2_save(&diff, dir, "hsr_differences.png");
    rc |= part2_save(&cull, dir, "hsr_backface.png");
    softgl_image_free(&ds);
    softgl_image_free(&sl);
    softgl_image_free(&zb);
    softgl_image_free(&diff);
    softgl_image_free(&cull);
    return rc;
}
