#ifndef SOFTGL_EXAMPLES_PNG_OUT_H
#define SOFTGL_EXAMPLES_PNG_OUT_H
/* Write an RGBA8 image whose first row is the bottom one (GL order) as PNG.
 * Returns 0 on success. */
int png_write_rgba_bottom_up(const char *path, const unsigned char *rgba, int width, int height);
#endif
