/* Small helpers shared by the scenes. */
#include "scene.h"
#include <math.h>

void sgl_window_ortho(sgl_env *e)
{
    glViewport(0, 0, e->w, e->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, e->w, 0, e->h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void sgl_perspective(sgl_env *e, float fovy_deg, float znear, float zfar)
{
    glViewport(0, 0, e->w, e->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* gluPerspective's frustum, computed here so GLU is not needed */
    double top = znear * tan(fovy_deg * 3.14159265358979323846 / 360.0);
    double right = top * (double)e->w / (double)e->h;
    glFrustum(-right, right, -top, top, znear, zfar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void sgl_clear_black(void)
{
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

float sgl_grid(sgl_env *e, float lo, float hi)
{
    uint32_t steps = (uint32_t)((hi - lo) * 256.0f);
    return lo + (float)sgl_rng_u(&e->rng, steps + 1) / 256.0f;
}

void sgl_rand_color_ub(sgl_env *e, GLubyte c[4])
{
    uint64_t v = sgl_rng_next(&e->rng);
    c[0] = (GLubyte)(v & 0xff);
    c[1] = (GLubyte)((v >> 8) & 0xff);
    c[2] = (GLubyte)((v >> 16) & 0xff) | 1; /* never all-zero */
    c[3] = 255;
}
