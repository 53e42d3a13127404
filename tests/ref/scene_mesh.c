/* Tessellated shapes with per-vertex normals, for the lighting scenes.
 * Our own code (not GLU): quad strips between latitude rings, in the
 * object's local frame, counter-clockwise seen from outside. */
#include "scene.h"
#include <math.h>

#define PI_F 3.14159265358979323846f

void sgl_draw_sphere(float radius, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        float t0 = PI_F * (float)i / (float)stacks - PI_F / 2;
        float t1 = PI_F * (float)(i + 1) / (float)stacks - PI_F / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * PI_F * (float)j / (float)slices;
            float cp = cosf(p), sp = sinf(p);
            /* upper ring first so the strip's quads are counter-clockwise from outside */
            float x1 = cosf(t1) * cp, y1 = cosf(t1) * sp, z1 = sinf(t1);
            float x0 = cosf(t0) * cp, y0 = cosf(t0) * sp, z0 = sinf(t0);
            glNormal3f(x1, y1, z1);
            glVertex3f(radius * x1, radius * y1, radius * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(radius * x0, radius * y0, radius * z0);
        }
        glEnd();
    }
}

void sgl_draw_cone(float base, float height, int slices, int stacks)
{
    /* side: apex at z = height; normal tilted by the half angle */
    float len = sqrtf(base * base + height * height);
    float nz = base / len, nr = height / len;
    for (int i = 0; i < stacks; i++) {
        float z0 = height * (float)i / (float)stacks, z1 = height * (float)(i + 1) / (float)stacks;
        float r0 = base * (1 - z0 / height), r1 = base * (1 - z1 / height);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * PI_F * (float)j / (float)slices;
            float cp = cosf(p), sp = sinf(p);
            glNormal3f(nr * cp, nr * sp, nz);
            glVertex3f(r1 * cp, r1 * sp, z1); /* upper ring first: CCW from outside */
            glVertex3f(r0 * cp, r0 * sp, z0);
        }
        glEnd();
    }
    /* base disc, facing -z */
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0, 0, -1);
    glVertex3f(0, 0, 0);
    for (int j = slices; j >= 0; j--) {
        float p = 2 * PI_F * (float)j / (float)slices;
        glVertex3f(base * cosf(p), base * sinf(p), 0);
    }
    glEnd();
}

void sgl_draw_plane(float size, int divisions)
{
    float step = 2 * size / (float)divisions;
    glNormal3f(0, 0, 1);
    for (int i = 0; i < divisions; i++) {
        float y0 = -size + step * (float)i, y1 = y0 + step;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= divisions; j++) {
            float x = -size + step * (float)j;
            glVertex3f(x, y1, 0);
            glVertex3f(x, y0, 0);
        }
        glEnd();
    }
}

void sgl_draw_torus(float r_in, float r_out, int sides, int rings)
{
    for (int i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= sides; j++) {
            for (int k = 0; k <= 1; k++) { /* ring i first: CCW from outside */
                float a = 2 * PI_F * (float)(i + k) / (float)rings;
                float b = 2 * PI_F * (float)j / (float)sides;
                float ca = cosf(a), sa = sinf(a), cb = cosf(b), sb = sinf(b);
                glNormal3f(ca * cb, sa * cb, sb);
                glVertex3f(ca * (r_out + r_in * cb), sa * (r_out + r_in * cb), r_in * sb);
            }
        }
        glEnd();
    }
}
