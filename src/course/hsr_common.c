/* Helpers shared by the hidden-surface methods: face planes (the notes'
 * face list LF keeps "coefficients of the plane A x + B y + C z + D = 0
 * containing the face") and the projection onto the image plane. */
#include "course/course_internal.h"

#include <math.h>
#include <stdlib.h>

sgl_course_plane sgl_course_face_plane(const softgl_vec3 *v, int n)
{
    /* Newell's method: the normal is the vector area of the polygon, exact
     * for planar faces and robust when three vertices are nearly collinear.
     * It is normalised, so plane values are signed distances. */
    double a = 0, b = 0, c = 0, cx = 0, cy = 0, cz = 0;
    for (int i = 0; i < n; i++) {
        const softgl_vec3 *p = &v[i], *q = &v[(i + 1) % n];
        a += (p->y - q->y) * (p->z + q->z);
        b += (p->z - q->z) * (p->x + q->x);
        c += (p->x - q->x) * (p->y + q->y);
        cx += p->x;
        cy += p->y;
        cz += p->z;
    }
    double len = sqrt(a * a + b * b + c * c);
    sgl_course_plane pl = {0, 0, 0, 0};
    if (n < 3 || !(len > 0)) return pl;
    if (c < 0) len = -len; /* positive side towards the viewer (z = +inf) */
    pl.a = a / len;
    pl.b = b / len;
    pl.c = c / len;
    pl.d = -(pl.a * cx + pl.b * cy + pl.c * cz) / n;
    return pl;
}

bool sgl_course_face_drawable(const sgl_course_plane *p, const softgl_vec3 *v, int n)
{
    (void)v;
    /* |C| is the cosine between the face normal and the view direction. */
    return n >= 3 && p->c > 1e-9;
}

softgl_vec2 *sgl_course_face_project(const softgl_vec3 *v, int n)
{
    softgl_vec2 *out = malloc((size_t)(n > 0 ? n : 1) * sizeof *out);
    if (!out) return NULL;
    for (int i = 0; i < n; i++) out[i] = (softgl_vec2){v[i].x, v[i].y};
    return out;
}
