/* Matrix arithmetic for the transformation stage (GL 2.1 spec 2.11; course
 * notes Part I, "Order of transformations in OpenGL"). */
#include "math/mat4.h"

#include <math.h>
#include <string.h>

void sgl_mat4_identity(sgl_mat4 *out)
{
    memset(out, 0, sizeof(*out));
    out->m[0] = out->m[5] = out->m[10] = out->m[15] = 1.0f;
}

void sgl_mat4_mul(sgl_mat4 *out, const sgl_mat4 *a, const sgl_mat4 *b)
{
    sgl_mat4 r;
    for (int c = 0; c < 4; c++) {
        for (int row = 0; row < 4; row++) {
            r.m[c * 4 + row] = a->m[0 * 4 + row] * b->m[c * 4 + 0] +
                               a->m[1 * 4 + row] * b->m[c * 4 + 1] +
                               a->m[2 * 4 + row] * b->m[c * 4 + 2] +
                               a->m[3 * 4 + row] * b->m[c * 4 + 3];
        }
    }
    *out = r;
}

void sgl_mat4_transpose(sgl_mat4 *out, const sgl_mat4 *a)
{
    sgl_mat4 r;
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++)
            r.m[c * 4 + row] = a->m[row * 4 + c];
    *out = r;
}

bool sgl_mat4_invert(sgl_mat4 *out, const sgl_mat4 *a)
{
    /* Gauss-Jordan elimination with partial pivoting, in double. */
    double w[4][8];
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            w[r][c] = a->m[c * 4 + r];
            w[r][c + 4] = (r == c) ? 1.0 : 0.0;
        }
    }
    for (int col = 0; col < 4; col++) {
        int pivot = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(w[r][col]) > fabs(w[pivot][col])) pivot = r;
        if (!(fabs(w[pivot][col]) > 0.0)) {
            sgl_mat4_identity(out);
            return false;
        }
        if (pivot != col) {
            for (int c = 0; c < 8; c++) {
                double t = w[col][c];
                w[col][c] = w[pivot][c];
                w[pivot][c] = t;
            }
        }
        double inv = 1.0 / w[col][col];
        for (int c = 0; c < 8; c++) w[col][c] *= inv;
        for (int r = 0; r < 4; r++) {
            if (r == col) continue;
            double f = w[r][col];
            if (f == 0.0) continue;
            for (int c = 0; c < 8; c++) w[r][c] -= f * w[col][c];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) out->m[c * 4 + r] = (float)w[r][c + 4];
    return true;
}

void sgl_mat4_translation(sgl_mat4 *out, float x, float y, float z)
{
    sgl_mat4_identity(out);
    out->m[12] = x;
    out->m[13] = y;
    out->m[14] = z;
}

void sgl_mat4_scaling(sgl_mat4 *out, float x, float y, float z)
{
    sgl_mat4_identity(out);
    out->m[0] = x;
    out->m[5] = y;
    out->m[10] = z;
}

void sgl_mat4_rotation(sgl_mat4 *out, float angle_deg, float x, float y, float z)
{
    sgl_mat4_identity(out);
    double len = sqrt((double)x * x + (double)y * y + (double)z * z);
    if (!(len > 0.0) || !isfinite(len)) return;
    double ux = x / len, uy = y / len, uz = z / len;
    double rad = angle_deg * (M_PI / 180.0);
    double c = cos(rad), s = sin(rad), t = 1.0 - c;
    /* R = uu^T + cos(a)(I - uu^T) + sin(a) S  (spec 2.11.2) */
    out->m[0] = (float)(t * ux * ux + c);
    out->m[1] = (float)(t * ux * uy + s * uz);
    out->m[2] = (float)(t * ux * uz - s * uy);
    out->m[4] = (float)(t * ux * uy - s * uz);
    out->m[5] = (float)(t * uy * uy + c);
    out->m[6] = (float)(t * uy * uz + s * ux);
    out->m[8] = (float)(t * ux * uz + s * uy);
    out->m[9] = (float)(t * uy * uz - s * ux);
    out->m[10] = (float)(t * uz * uz + c);
}

void sgl_mat4_frustum(sgl_mat4 *out, double l, double r, double b, double t, double n, double f)
{
    /* Spec 2.11.1, glFrustum. */
    memset(out, 0, sizeof(*out));
    out->m[0] = (float)(2.0 * n / (r - l));
    out->m[5] = (float)(2.0 * n / (t - b));
    out->m[8] = (float)((r + l) / (r - l));
    out->m[9] = (float)((t + b) / (t - b));
    out->m[10] = (float)(-(f + n) / (f - n));
    out->m[11] = -1.0f;
    out->m[14] = (float)(-2.0 * f * n / (f - n));
}

void sgl_mat4_ortho(sgl_mat4 *out, double l, double r, double b, double t, double n, double f)
{
    /* Spec 2.11.1, glOrtho. */
    sgl_mat4_identity(out);
    out->m[0] = (float)(2.0 / (r - l));
    out->m[5] = (float)(2.0 / (t - b));
    out->m[10] = (float)(-2.0 / (f - n));
    out->m[12] = (float)(-(r + l) / (r - l));
    out->m[13] = (float)(-(t + b) / (t - b));
    out->m[14] = (float)(-(f + n) / (f - n));
}

void sgl_mat4_transform(float out[4], const sgl_mat4 *m, const float v[4])
{
    float r[4];
    for (int row = 0; row < 4; row++)
        r[row] = m->m[row] * v[0] + m->m[4 + row] * v[1] + m->m[8 + row] * v[2] + m->m[12 + row] * v[3];
    out[0] = r[0];
    out[1] = r[1];
    out[2] = r[2];
    out[3] = r[3];
}
