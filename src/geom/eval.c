/* Bezier evaluation for the evaluators (GL 2.1 spec 5.1, equations 5.1-5.3):
 * de Casteljau's construction, which produces the Bernstein-basis value
 * p(t) = sum_i C(n,i) t^i (1-t)^(n-i) P_i with convex combinations only, and
 * whose last two intermediate points give the derivative
 * p'(t) = n (b - a). */
#include "geom/eval.h"

#include <string.h>

/* Components per control point of the targets in enum order from
 * GL_MAP1_COLOR_4 (spec table 5.1): COLOR_4, INDEX, NORMAL,
 * TEXTURE_COORD_1..4, VERTEX_3, VERTEX_4. */
static const int components[SGL_EVAL_MAP_COUNT] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

int sgl_eval_map1_index(GLenum target)
{
    return target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4 ? (int)(target - GL_MAP1_COLOR_4) : -1;
}

int sgl_eval_map2_index(GLenum target)
{
    return target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4 ? (int)(target - GL_MAP2_COLOR_4) : -1;
}

int sgl_eval_map_components(int index) { return components[index]; }

void sgl_eval_bezier(const float *cp, int order, int k, int stride, float t, float *out, float *deriv)
{
    if (order == 1) {
        memcpy(out, cp, (size_t)k * sizeof(float));
        if (deriv) memset(deriv, 0, (size_t)k * sizeof(float));
        return;
    }
    float s = 1.0f - t;
    for (int c = 0; c < k; c++) {
        /* one column of the triangle at a time: at most 30 points */
        float p[SGL_MAX_EVAL_ORDER];
        for (int i = 0; i < order; i++) p[i] = cp[i * stride + c];
        int n = order;
        while (n > 2) {
            for (int i = 0; i + 1 < n; i++) p[i] = s * p[i] + t * p[i + 1];
            n--;
        }
        out[c] = s * p[0] + t * p[1];
        if (deriv) deriv[c] = (float)(order - 1) * (p[1] - p[0]);
    }
}

void sgl_eval_bezier_surface(const float *cp, int uorder, int vorder, int k, float s, float t, float *out,
                             float *du, float *dv)
{
    /* Spec equation 5.3 as two nested curves: each row of constant u index
     * is a curve in t; the results are the control points of a curve in s. */
    float row[SGL_MAX_EVAL_ORDER * 4] = {0}, rowd[SGL_MAX_EVAL_ORDER * 4] = {0};
    for (int i = 0; i < uorder; i++)
        sgl_eval_bezier(cp + (size_t)i * vorder * k, vorder, k, k, t, &row[i * k], dv ? &rowd[i * k] : NULL);
    sgl_eval_bezier(row, uorder, k, k, s, out, du);
    if (dv) {
        float tmp[4];
        sgl_eval_bezier(rowd, uorder, k, k, s, tmp, NULL);
        memcpy(dv, tmp, (size_t)k * sizeof(float));
    }
}
