/* The course module's image: RGBA8, row 0 at the bottom (include/softgl/course.h). */
#include "course/course_internal.h"

#include <stdlib.h>
#include <string.h>

SGL_EXPORT int softgl_image_init(softgl_image *img, int width, int height)
{
    img->width = img->height = 0;
    img->pixels = NULL;
    if (width <= 0 || height <= 0 || (size_t)width > SIZE_MAX / 4 / (size_t)height) return -1;
    img->pixels = calloc((size_t)width * (size_t)height, 4);
    if (!img->pixels) return -1;
    img->width = width;
    img->height = height;
    return 0;
}

SGL_EXPORT void softgl_image_free(softgl_image *img)
{
    free(img->pixels);
    img->pixels = NULL;
    img->width = img->height = 0;
}

SGL_EXPORT void softgl_image_clear(softgl_image *img, softgl_rgba8 colour)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    for (size_t i = 0; i < n; i++) memcpy(img->pixels + 4 * i, &colour, 4);
}

SGL_EXPORT void softgl_image_set(softgl_image *img, int x, int y, softgl_rgba8 colour)
{
    if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
    sgl_course_pixel_put(img, x, y, colour);
}

SGL_EXPORT softgl_rgba8 softgl_image_get(const softgl_image *img, int x, int y)
{
    softgl_rgba8 c = {0, 0, 0, 0};
    if (x < 0 || y < 0 || x >= img->width || y >= img->height) return c;
    const uint8_t *p = img->pixels + 4 * ((size_t)y * (size_t)img->width + (size_t)x);
    c.r = p[0];
    c.g = p[1];
    c.b = p[2];
    c.a = p[3];
    return c;
}
