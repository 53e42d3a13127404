/*
 * softgl GLU — projection and camera helpers (GLU 1.3 specification §4.1,
 * "Matrix Manipulation"; §4.2 "Coordinate Projection").
 * Everything is expressed through glMultMatrixd / glOrtho / glTranslated /
 * glScaled, so the result lands on whatever matrix is current.
 */
#include "glu_internal.h"

#include <math.h>
#include <string.h>

static const double GLU_PI = 3.14159265358979323846;

/* out = a * b, column-major. */
void glu_mul4(const double a[16], const double b[16], double out[16])
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    memcpy(out, r, sizeof r);
}

/* Gauss-Jordan elimination with partial pivoting.  Returns 0 when a pivot is
 * exactly zero, i.e. the matrix is singular (gluUnProject must then return
 * GL_FALSE, GLU 1.3 §4.2). */
int glu_invert4(const double m[16], double out[16])
{
    double a[4][8];
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = (r == c) ? 1.0 : 0.0;
        }
    }
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        if (!(fabs(a[piv][col]) > 0.0))   /* also catches NaN */
            return 0;
        if (piv != col)
            for (int c = 0; c < 8; c++) {
                double t = a[col][c]; a[col][c] = a[piv][c]; a[piv][c] = t;
            }
        double inv = 1.0 / a[col][col];
        for (int c = 0; c < 8; c++)
            a[col][c] *= inv;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0.0)
                continue;
            double f = a[r][col];
            for (int c = 0; c < 8; c++)
                a[r][c] -= f * a[col][c];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out[c * 4 + r] = a[r][c + 4];
    return 1;
}

/* GLU 1.3 §4.1: gluOrtho2D is glOrtho with near = -1, far = 1. */
GLUAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right,
                                  GLdouble bottom, GLdouble top)
{
    glOrtho(left, right, bottom, top, -1.0, 1.0);
}

/* GLU 1.3 §4.1: f = cotangent(fovy/2), matrix
 *   f/aspect 0 0 0 / 0 f 0 0 / 0 0 (zF+zN)/(zN-zF) 2 zF zN/(zN-zF) / 0 0 -1 0.
 * A zero depth range, aspect or field of view would divide by zero; the
 * call then leaves the matrix alone, as other GLU implementations do. */
GLUAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect,
                                      GLdouble zNear, GLdouble zFar)
{
    double half = fovy * 0.5 * GLU_PI / 180.0;
    double depth = zNear - zFar;
    double s = sin(half);
    if (depth == 0.0 || s == 0.0 || aspect == 0.0)
        return;
    double f = cos(half) / s;
    double m[16] = {0};
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zFar + zNear) / depth;
    m[11] = -1.0;
    m[14] = 2.0 * zFar * zNear / depth;
    glMultMatrixd(m);
}

static void normalize3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l == 0.0)
        return;
    v[0] /= l; v[1] /= l; v[2] /= l;
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* GLU 1.3 §4.1: f = normalized (center - eye), s = f x up, u = s x f, then
 * M has rows s, u, -f and the eye is translated to the origin.  s is
 * normalized before u is formed so a non-perpendicular up still yields an
 * orthonormal basis (the spec's intent). */
GLUAPI void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ,
                                 GLdouble centerX, GLdouble centerY, GLdouble centerZ,
                                 GLdouble upX, GLdouble upY, GLdouble upZ)
{
    double f[3] = { centerX - eyeX, centerY - eyeY, centerZ - eyeZ };
    double up[3] = { upX, upY, upZ };
    double s[3], u[3];
    normalize3(f);
    cross3(f, up, s);
    normalize3(s);
    cross3(s, f, u);
    double m[16] = {
        s[0], u[0], -f[0], 0.0,
        s[1], u[1], -f[1], 0.0,
        s[2], u[2], -f[2], 0.0,
        0.0,  0.0,  0.0,   1.0,
    };
    glMultMatrixd(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
}

/* GLU 1.3 §4.1: map the delX x delY pick region centred on (x, y) to the
 * whole clip volume.  Non-positive sizes leave the matrix unchanged. */
GLUAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX,
                                     GLdouble delY, GLint *viewport)
{
    if (!viewport || delX <= 0.0 || delY <= 0.0)
        return;
    glTranslated((viewport[2] - 2.0 * (x - viewport[0])) / delX,
                 (viewport[3] - 2.0 * (y - viewport[1])) / delY, 0.0);
    glScaled(viewport[2] / delX, viewport[3] / delY, 1.0);
}

static void xform4(const double m[16], const double in[4], double out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * in[0] + m[4 + r] * in[1] + m[8 + r] * in[2] + m[12 + r] * in[3];
}

/* GLU 1.3 §4.2: clip = P M (obj, 1); window = viewport transform of clip/w. */
GLUAPI GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                   const GLdouble *model, const GLdouble *proj,
                                   const GLint *view,
                                   GLdouble *winX, GLdouble *winY, GLdouble *winZ)
{
    double obj[4] = { objX, objY, objZ, 1.0 }, eye[4], clip[4];
    if (!model || !proj || !view || !winX || !winY || !winZ)
        return GL_FALSE;
    xform4(model, obj, eye);
    xform4(proj, eye, clip);
    if (clip[3] == 0.0)
        return GL_FALSE;
    double nx = clip[0] / clip[3], ny = clip[1] / clip[3], nz = clip[2] / clip[3];
    *winX = view[0] + view[2] * (nx + 1.0) * 0.5;
    *winY = view[1] + view[3] * (ny + 1.0) * 0.5;
    *winZ = (nz + 1.0) * 0.5;
    return GL_TRUE;
}

/* Shared core of gluUnProject/gluUnProject4: obj = inverse(P M) * in. */
static int unproject(const double in[4], const double *model, const double *proj,
                     double out[4])
{
    double pm[16], inv[16];
    glu_mul4(proj, model, pm);
    if (!glu_invert4(pm, inv))
        return 0;
    xform4(inv, in, out);
    return 1;
}

/* GLU 1.3 §4.2: inverse of gluProject; GL_FALSE when P M is singular or the
 * point maps to infinity (w = 0). */
GLUAPI GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                     const GLdouble *model, const GLdouble *proj,
                                     const GLint *view,
                                     GLdouble *objX, GLdouble *objY, GLdouble *objZ)
{
    if (!model || !proj || !view || !objX || !objY || !objZ)
        return GL_FALSE;
    if (view[2] == 0 || view[3] == 0)
        return GL_FALSE;
    double in[4] = {
        2.0 * (winX - view[0]) / view[2] - 1.0,
        2.0 * (winY - view[1]) / view[3] - 1.0,
        2.0 * winZ - 1.0,
        1.0,
    }, out[4];
    if (!unproject(in, model, proj, out) || out[3] == 0.0)
        return GL_FALSE;
    *objX = out[0] / out[3];
    *objY = out[1] / out[3];
    *objZ = out[2] / out[3];
    return GL_TRUE;
}

/* GLU 1.3 §4.2: like gluUnProject with an explicit clip w and depth range;
 * the homogeneous result is returned undivided. */
GLUAPI GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ,
                                      GLdouble clipW, const GLdouble *model,
                                      const GLdouble *proj, const GLint *view,
                                      GLdouble nearVal, GLdouble farVal,
                                      GLdouble *objX, GLdouble *objY,
                                      GLdouble *objZ, GLdouble *objW)
{
    if (!model || !proj || !view || !objX || !objY || !objZ || !objW)
        return GL_FALSE;
    if (view[2] == 0 || view[3] == 0 || farVal == nearVal)
        return GL_FALSE;
    double in[4] = {
        2.0 * (winX - view[0]) / view[2] - 1.0,
        2.0 * (winY - view[1]) / view[3] - 1.0,
        2.0 * (winZ - nearVal) / (farVal - nearVal) - 1.0,
        clipW,
    }, out[4];
    if (!unproject(in, model, proj, out) || out[3] == 0.0)
        return GL_FALSE;
    *objX = out[0];
    *objY = out[1];
    *objZ = out[2];
    *objW = out[3];
    return GL_TRUE;
}
