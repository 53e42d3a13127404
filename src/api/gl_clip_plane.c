/* glClipPlane, glGetClipPlane (GL 2.1 spec 2.12, 6.1.x). The clipping
 * itself is the geometry stage's: a vertex is inside plane p when
 * (p1 p2 p3 p4) . (x_e y_e z_e w_e) >= 0. */
#include <math.h>
#include "api/dlist_wrap.h"

#include "state/context.h"

/* Inverse of a column-major 4x4 matrix in double precision, by Gauss-Jordan
 * elimination with partial pivoting (row r, column c at [c*4 + r]); false
 * if singular. Double precision keeps a plane exact for the usual rigid
 * model-view matrices. */
static bool invert4d(double out[16], const float in[16])
{
    double a[4][8]; /* [row][col]: the matrix, then the identity */
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = in[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[piv][c])) piv = r;
        if (a[piv][c] == 0.0) return false;
        if (piv != c)
            for (int k = 0; k < 8; k++) {
                double t = a[c][k];
                a[c][k] = a[piv][k];
                a[piv][k] = t;
            }
        double s = 1.0 / a[c][c];
        for (int k = 0; k < 8; k++) a[c][k] *= s;
        for (int r = 0; r < 4; r++) {
            if (r == c || a[r][c] == 0.0) continue;
            double f = a[r][c];
            for (int k = 0; k < 8; k++) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) out[c * 4 + r] = a[r][c + 4];
    return true;
}

SGL_API(glClipPlane)(GLenum plane, const GLdouble *equation)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + SGL_MAX_CLIP_PLANES) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "plane is not GL_CLIP_PLANEi for a plane softgl has");
        return;
    }
    if (!equation) return;
    /* Spec 2.12: (p1' p2' p3' p4') = (p1 p2 p3 p4) M^-1 with M the model-view
     * matrix when glClipPlane is called: a row vector times the inverse,
     * i.e. out_j = sum_i p_i * inv(i, j), inv(i, j) = inv[j*4 + i]. A
     * singular model-view leaves the inverse undefined; we then keep the
     * plane untransformed. */
    const sgl_mat4 *mv = &ctx->transform.modelview.m[ctx->transform.modelview.depth];
    double inv[16];
    double *dst = ctx->transform.clip_plane[plane - GL_CLIP_PLANE0];
    double p[4] = {equation[0], equation[1], equation[2], equation[3]};
    if (!invert4d(inv, mv->m)) {
        for (int j = 0; j < 4; j++) dst[j] = p[j];
    } else {
        for (int j = 0; j < 4; j++)
            dst[j] = p[0] * inv[j * 4 + 0] + p[1] * inv[j * 4 + 1] + p[2] * inv[j * 4 + 2] + p[3] * inv[j * 4 + 3];
    }
    sgl_invalidate(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble *equation)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + SGL_MAX_CLIP_PLANES) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "plane is not GL_CLIP_PLANEi for a plane softgl has");
        return;
    }
    if (!equation) return;
    const double *src = ctx->transform.clip_plane[plane - GL_CLIP_PLANE0];
    for (int j = 0; j < 4; j++) equation[j] = src[j];
}
