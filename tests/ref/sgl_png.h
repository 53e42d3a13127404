/* Minimal PNG output through libpng (shared by sgl_scene and the runner). */
#ifndef SGL_PNG_H
#define SGL_PNG_H
#ifdef __cplusplus
extern "C" {
#endif
/* rgba: w*h*4 bytes, row 0 = BOTTOM row (GL convention); the file is written
 * top row first as PNG requires. Returns 0 on success. */
int sgl_png_write_rgba_bottom_up(const char *path, int w, int h, const unsigned char *rgba);
#ifdef __cplusplus
}
#endif
#endif
