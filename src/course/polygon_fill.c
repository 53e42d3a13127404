/* softgl_polygon_fill_scanline: the notes' "Filling polygons" (the span
 * generator and how it answers questions (a)-(d) are in scan.c). */
#include "course/course_internal.h"

typedef struct fill_ctx {
    softgl_image *img;
    softgl_rgba8 colour;
} fill_ctx;

static void fill_span(void *user, int y, int x0, int x1)
{
    fill_ctx *f = user;
    for (int x = x0; x < x1; x++) sgl_course_pixel_put(f->img, x, y, f->colour);
}

SGL_EXPORT long softgl_polygon_fill_scanline(softgl_image *img, const softgl_vec2 *v, int n, softgl_rgba8 colour)
{
    fill_ctx f = {img, colour};
    return sgl_course_scan_polygon(v, n, img->width, img->height, fill_span, &f);
}

SGL_EXPORT long softgl_polygon_fill_scanline_trace(softgl_image *img, const softgl_vec2 *v, int n, softgl_rgba8 colour,
                                                   softgl_scan_row_fn trace, void *user)
{
    fill_ctx f = {img, colour};
    return sgl_course_scan_polygon_rows(v, n, img->width, img->height, fill_span, &f, trace, user);
}
