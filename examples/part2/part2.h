/* softgl_course_part2: shared helpers of the figure programs. */
#ifndef SOFTGL_PART2_H
#define SOFTGL_PART2_H

#include <softgl/course.h>

#include <stdbool.h>

#define RGBA(r, g, b) ((softgl_rgba8){(uint8_t)(r), (uint8_t)(g), (uint8_t)(b), 255})

/* Writes img to dir/name as PNG (row 0 at the bottom, as the image is);
 * prints the path; returns 0 or -1. */
int part2_save(const softgl_image *img, const char *dir, const char *name);
/* A magnified copy: every pixel becomes an sx x sy block with a thin grid
 * line (grid colour) on its left and bottom side when grid is set. */
int part2_magnify(const softgl_image *src, int sx, int sy, int grid, softgl_image *dst);
/* Copies src into dst with its lower-left corner at (x, y). */
void part2_blit(softgl_image *dst, const softgl_image *src, int x, int y);

int part2_lines(const char *dir);
int part2_circles(const char *dir);
int part2_flood_fill(const char *dir);
int part2_polygon_fill(const char *dir);
int part2_colour(const char *dir);
int part2_cie(const char *dir);
int part2_hsr(const char *dir);

#endif
