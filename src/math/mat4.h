/* 4x4 matrices in OpenGL's column-major order: element (row r, column c)
 * is m[c*4 + r], the order glLoadMatrixf takes (GL 2.1 spec, section 2.11.2). */
#ifndef SGL_MAT4_H
#define SGL_MAT4_H

#include "common.h"

typedef struct sgl_mat4 {
    float m[16];
} sgl_mat4;

SGL_HIDDEN void sgl_mat4_identity(sgl_mat4 *out);
/* out = a * b (b applied first to a column vector). out may alias a or b. */
SGL_HIDDEN void sgl_mat4_mul(sgl_mat4 *out, const sgl_mat4 *a, const sgl_mat4 *b);
SGL_HIDDEN void sgl_mat4_transpose(sgl_mat4 *out, const sgl_mat4 *a);
/* General inverse; returns false (and leaves out as identity) if singular. */
SGL_HIDDEN bool sgl_mat4_invert(sgl_mat4 *out, const sgl_mat4 *a);
SGL_HIDDEN void sgl_mat4_translation(sgl_mat4 *out, float x, float y, float z);
SGL_HIDDEN void sgl_mat4_scaling(sgl_mat4 *out, float x, float y, float z);
/* Rotation by angle degrees about (x,y,z), normalised (spec 2.11.2, glRotate).
 * A zero axis gives the identity. */
SGL_HIDDEN void sgl_mat4_rotation(sgl_mat4 *out, float angle_deg, float x, float y, float z);
SGL_HIDDEN void sgl_mat4_frustum(sgl_mat4 *out, double l, double r, double b, double t, double n, double f);
SGL_HIDDEN void sgl_mat4_ortho(sgl_mat4 *out, double l, double r, double b, double t, double n, double f);
/* out = m * v for a column vector v (x,y,z,w). */
SGL_HIDDEN void sgl_mat4_transform(float out[4], const sgl_mat4 *m, const float v[4]);

#endif
