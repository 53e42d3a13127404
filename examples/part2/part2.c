/* softgl_course_part2 DIR: renders the algorithms of Part II of the course
 * notes ("Basics of Computer Graphics") with libsoftgl's course module, one
 * PNG per algorithm, into DIR (created if missing). docs/COURSE_ALGORITHMS.md
 * lists the figures and what each shows. */
#include "part2.h"

#include "png_out.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int part2_save(const softgl_image *img, const char *dir, const char *name)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (png_write_rgba_bottom_up(path, img->pixels, img->width, img->height) != 0) {
        fprintf(stderr, "softgl_course_part2: cannot write %s\n", path);
        return -1;
    }
    printf("%s\n", path);
    return 0;
}

int part2_magnify(const softgl_image *src, int sx, int sy, int grid, softgl_image *dst)
{
    if (softgl_image_init(dst, src->width * sx, src->height * sy) != 0) return -1;
    softgl_rgba8 line = RGBA(200, 200, 200);
    for (int y = 0; y < dst->height; y++)
        for (int x = 0; x < dst->width; x++) {
            softgl_rgba8 c = softgl_image_get(src, x / sx, y / sy);
            if (grid && (x % sx == 0 || y % sy == 0)) {
                c.r = (uint8_t)((c.r * 3 + line.r) / 4);
                c.g = (uint8_t)((c.g * 3 + line.g) / 4);
                c.b = (uint8_t)((c.b * 3 + line.b) / 4);
            }
            softgl_image_set(dst, x, y, c);
        }
    return 0;
}

void part2_blit(softgl_image *dst, const softgl_image *src, int x, int y)
{
    for (int j = 0; j < src->height; j++)
        for (int i = 0; i < src->width; i++) softgl_image_set(dst, x + i, y + j, softgl_image_get(src, i, j));
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "softgl_course_part2: cannot create %s: %s\n", dir, strerror(errno));
        return 1;
    }
    int (*figures[])(const char *) = {part2_lines, part2_circles, part2_flood_fill, part2_polygon_fill,
                                      part2_colour, part2_cie, part2_hsr};
    int rc = 0;
    for (size_t i = 0; i < sizeof figures / sizeof figures[0]; i++)
        if (figures[i](dir) != 0) rc = 1;
    return rc;
}
