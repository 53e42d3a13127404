/*
 * softgl GLU — quadrics (GLU 1.3 specification §6): spheres, cylinders and
 * cones, disks and partial disks as GL primitives.
 *
 * Conventions (so lit and textured quadrics look as they do with other GLUs):
 *  - angles around z are measured from +y towards +x, i.e. a point at angle a
 *    is (r sin a, r cos a); slice angles are computed in single precision and
 *    the closing slice reuses the first one exactly, so strips close without
 *    cracks;
 *  - GLU_FILL draws one GL_QUAD_STRIP per stack/loop (spheres without texture
 *    use GL_TRIANGLE_FANs at the poles); texture s runs 1 -> 0 with the angle,
 *    t from 0 at z = 0 (or the south pole) to 1;
 *  - GLU_FLAT normals are emitted just before the vertex that completes a
 *    facet (the provoking vertex for flat shading, GL 2.1 §2.14.7), and point
 *    at the facet's centre angle;
 *  - GLU_INSIDE flips every normal and reverses the winding of every facet.
 */
#include "glu_internal.h"

#include <math.h>
#include <stdlib.h>

#define QUAD_CACHE 240          /* more slices than this add nothing visible */
static const double Q_PI = 3.14159265358979323846;

struct GLUquadric {
    GLenum draw_style;
    GLenum normals;
    GLenum orientation;
    GLboolean texture;
    void (GLAPIENTRY *error)(GLenum);
};

GLUAPI GLUquadric *GLAPIENTRY gluNewQuadric(void)
{
    GLUquadric *q = malloc(sizeof *q);
    if (!q)
        return NULL;
    q->draw_style = GLU_FILL;
    q->normals = GLU_SMOOTH;
    q->orientation = GLU_OUTSIDE;
    q->texture = GL_FALSE;
    q->error = NULL;
    return q;
}

GLUAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric *q)
{
    free(q);
}

static void q_error(GLUquadric *q, GLenum e)
{
    if (q && q->error)
        q->error(e);
}

GLUAPI void GLAPIENTRY gluQuadricCallback(GLUquadric *q, GLenum which, _GLUfuncptr fn)
{
    if (!q)
        return;
    if (which == GLU_ERROR)
        q->error = (void (GLAPIENTRY *)(GLenum))fn;
    else
        q_error(q, GLU_INVALID_ENUM);
}

GLUAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *q, GLenum draw)
{
    if (!q)
        return;
    if (draw == GLU_FILL || draw == GLU_LINE || draw == GLU_SILHOUETTE || draw == GLU_POINT)
        q->draw_style = draw;
    else
        q_error(q, GLU_INVALID_ENUM);
}

GLUAPI void GLAPIENTRY gluQuadricNormals(GLUquadric *q, GLenum normal)
{
    if (!q)
        return;
    if (normal == GLU_SMOOTH || normal == GLU_FLAT || normal == GLU_NONE)
        q->normals = normal;
    else
        q_error(q, GLU_INVALID_ENUM);
}

GLUAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric *q, GLenum orientation)
{
    if (!q)
        return;
    if (orientation == GLU_OUTSIDE || orientation == GLU_INSIDE)
        q->orientation = orientation;
    else
        q_error(q, GLU_INVALID_ENUM);
}

GLUAPI void GLAPIENTRY gluQuadricTexture(GLUquadric *q, GLboolean texture)
{
    if (q)
        q->texture = texture ? GL_TRUE : GL_FALSE;
}

/* sin/cos of n+1 angles a_i = a0 + i * step (single precision, as GL stores
 * them); the last entry copies the first when the circle is closed. */
static void angle_table(int n, double a0, double sweep, int closed, float *s, float *c)
{
    for (int i = 0; i <= n; i++) {
        float a = (float)(a0 + sweep * i / n);
        s[i] = (float)sin(a);
        c[i] = (float)cos(a);
    }
    if (closed) {
        s[n] = s[0];
        c[n] = c[0];
    }
}

/* ---------------------------------------------------------------- cylinder */

GLUAPI void GLAPIENTRY gluCylinder(GLUquadric *q, GLdouble base, GLdouble top,
                                   GLdouble height, GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) {
        q_error(q, GLU_INVALID_VALUE);
        return;
    }
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    float sn[QUAD_CACHE + 1], cs[QUAD_CACHE + 1];   /* vertex directions */
    float nsn[QUAD_CACHE + 1], ncs[QUAD_CACHE + 1]; /* normal xy components */
    const int inside = q->orientation == GLU_INSIDE;
    const int tex = q->texture;
    const double dr = base - top;
    /* The side normal tilts towards +z by the cone's slope (single precision,
     * as the normal is stored by GL). */
    const float fdr = (float)dr, fh = (float)height;
    const float len = sqrtf(fdr * fdr + fh * fh);
    if (len == 0.0f) {
        q_error(q, GLU_INVALID_VALUE);
        return;
    }
    float nz = fdr / len;
    float xy = fh / len;
    /* GLU_INSIDE reverses the radial part only; the z part keeps its sign.
     * That is how the reference GLU (Debian's libGLU, observed through the
     * recording layer) lights the inside of a cone, and the images must be
     * the same (issue 4); for a cylinder (base == top) nz is 0 anyway. */
    if (inside)
        xy = -xy;
    angle_table(slices, 0.0, 2.0 * Q_PI, 1, sn, cs);
    if (q->normals == GLU_FLAT) {
        for (int i = 0; i <= slices; i++) {
            float a = (float)(2.0 * Q_PI * (i - 0.5) / slices);
            nsn[i] = (float)(xy * sin(a));
            ncs[i] = (float)(xy * cos(a));
        }
    } else {
        /* the product in double, rounded once (as the reference does) */
        for (int i = 0; i <= slices; i++) {
            float a = (float)(2.0 * Q_PI * i / slices);
            nsn[i] = (float)(xy * sin(a));
            ncs[i] = (float)(xy * cos(a));
        }
    }
    nsn[slices] = nsn[0];
    ncs[slices] = ncs[0];
    const int normals = q->normals != GLU_NONE;

    switch (q->draw_style) {
    case GLU_FILL:
        for (int j = 0; j < stacks; j++) {
            float z0 = (float)(j * height / stacks), z1 = (float)((j + 1) * height / stacks);
            float r0 = (float)(base - dr * ((double)j / stacks));
            float r1 = (float)(base - dr * ((double)(j + 1) / stacks));
            float t0 = (float)j / stacks, t1 = (float)(j + 1) / stacks;
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                float s = 1.0f - (float)i / slices;
                if (normals)
                    glNormal3f(nsn[i], ncs[i], nz);
                if (!inside) {
                    if (tex) glTexCoord2f(s, t0);
                    glVertex3f(r0 * sn[i], r0 * cs[i], z0);
                    if (tex) glTexCoord2f(s, t1);
                    glVertex3f(r1 * sn[i], r1 * cs[i], z1);
                } else {
                    if (tex) glTexCoord2f(s, t1);
                    glVertex3f(r1 * sn[i], r1 * cs[i], z1);
                    if (tex) glTexCoord2f(s, t0);
                    glVertex3f(r0 * sn[i], r0 * cs[i], z0);
                }
            }
            glEnd();
        }
        break;
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < slices; i++) {
            if (normals)
                glNormal3f(nsn[i], ncs[i], nz);
            for (int j = 0; j <= stacks; j++) {
                float z = (float)(j * height / stacks);
                float r = (float)(base - dr * ((double)j / stacks));
                if (tex) glTexCoord2f(1.0f - (float)i / slices, (float)j / stacks);
                glVertex3f(r * sn[i], r * cs[i], z);
            }
        }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        /* Rings: every stack boundary for GLU_LINE, only the two rims for
         * GLU_SILHOUETTE; then one line along z per slice. */
        for (int j = 0; j <= stacks; j++) {
            if (q->draw_style == GLU_SILHOUETTE && j != 0 && j != stacks)
                continue;
            float z = (float)(j * height / stacks);
            float r = (float)(base - dr * ((double)j / stacks));
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (normals) glNormal3f(nsn[i], ncs[i], nz);
                if (tex) glTexCoord2f(1.0f - (float)i / slices, (float)j / stacks);
                glVertex3f(r * sn[i], r * cs[i], z);
            }
            glEnd();
        }
        /* One normal per line, set before glBegin: the slice's radial
         * direction in smooth and flat mode alike, with no z part (observed
         * reference behaviour, kept for identical images). */
        for (int i = 0; i < slices; i++) {
            if (normals)
                glNormal3f((float)(xy * sn[i]), (float)(xy * cs[i]), 0.0f);
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                float z = (float)(j * height / stacks);
                float r = (float)(base - dr * ((double)j / stacks));
                if (tex) glTexCoord2f(1.0f - (float)i / slices, (float)j / stacks);
                glVertex3f(r * sn[i], r * cs[i], z);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
}

/* ------------------------------------------------------------------ sphere */

GLUAPI void GLAPIENTRY gluSphere(GLUquadric *q, GLdouble radius, GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices < 2 || stacks < 1 || radius < 0.0) {
        q_error(q, GLU_INVALID_VALUE);
        return;
    }
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    if (stacks >= QUAD_CACHE)
        stacks = QUAD_CACHE - 1;
    /* Around z: sn/cs; from the north pole down: ps (sin phi), pc (cos phi).
     * Vertex radii at the poles are exactly zero so the fan/strip closes. */
    float sn[QUAD_CACHE + 1], cs[QUAD_CACHE + 1];
    float ps[QUAD_CACHE + 1], pc[QUAD_CACHE + 1];
    float vr[QUAD_CACHE + 1], vz[QUAD_CACHE + 1];
    float fsn[QUAD_CACHE + 1], fcs[QUAD_CACHE + 1], fps[QUAD_CACHE + 1], fpc[QUAD_CACHE + 1];
    const int inside = q->orientation == GLU_INSIDE;
    const int tex = q->texture;
    const float nsign = inside ? -1.0f : 1.0f;
    angle_table(slices, 0.0, 2.0 * Q_PI, 1, sn, cs);
    angle_table(stacks, 0.0, Q_PI, 0, ps, pc);
    for (int j = 0; j <= stacks; j++) {
        float a = (float)(Q_PI * j / stacks);
        vr[j] = (float)(radius * sin(a));
        vz[j] = (float)(radius * cos(a));
    }
    vr[0] = vr[stacks] = 0.0f;
    /* Facet-centre directions for GLU_FLAT: between slice i-1 and i, and
     * between stack j-1 and j. */
    for (int i = 0; i <= slices; i++) {
        float a = (float)(2.0 * Q_PI * (i - 0.5) / slices);
        fsn[i] = (float)sin(a);
        fcs[i] = (float)cos(a);
    }
    fsn[slices] = fsn[0];
    fcs[slices] = fcs[0];
    for (int j = 0; j <= stacks; j++) {
        float a = (float)(Q_PI * (j - 0.5) / stacks);
        fps[j] = (float)sin(a);
        fpc[j] = (float)cos(a);
    }
    const GLenum nmode = q->normals;

#define SMOOTH_N(i, j) \
    do { if (nmode == GLU_SMOOTH) glNormal3f(nsign * sn[i] * ps[j], nsign * cs[i] * ps[j], nsign * pc[j]); } while (0)
#define FLAT_N(i, j) \
    do { if (nmode == GLU_FLAT) glNormal3f(nsign * fsn[i] * fps[j], nsign * fcs[i] * fps[j], nsign * fpc[j]); } while (0)
#define TEX(i, j) \
    do { if (tex) glTexCoord2f(1.0f - (float)(i) / slices, 1.0f - (float)(j) / stacks); } while (0)
#define VTX(i, j) glVertex3f(vr[j] * sn[i], vr[j] * cs[i], vz[j])

    switch (q->draw_style) {
    case GLU_FILL: {
        int j0 = 0, j1 = stacks;
        if (!tex && stacks >= 2) {
            /* Pole caps as fans: north pole first, then the south pole. */
            j0 = 1;
            j1 = stacks - 1;
            glBegin(GL_TRIANGLE_FAN);
            SMOOTH_N(0, 0);
            VTX(0, 0);
            for (int k = 0; k <= slices; k++) {
                int i = inside ? k : slices - k;
                SMOOTH_N(i, 1);
                if (k > 0)
                    FLAT_N(inside ? i : i + 1, 1);
                VTX(i, 1);
            }
            glEnd();
            glBegin(GL_TRIANGLE_FAN);
            SMOOTH_N(0, stacks);
            VTX(0, stacks);
            for (int k = 0; k <= slices; k++) {
                int i = inside ? slices - k : k;
                SMOOTH_N(i, stacks - 1);
                if (k > 0)
                    FLAT_N(inside ? i + 1 : i, stacks);
                VTX(i, stacks - 1);
            }
            glEnd();
        }
        for (int j = j0; j < j1; j++) {
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                int ja = inside ? j : j + 1, jb = inside ? j + 1 : j;
                SMOOTH_N(i, ja);
                TEX(i, ja);
                VTX(i, ja);
                SMOOTH_N(i, jb);
                if (i > 0)
                    FLAT_N(i, j + 1);
                TEX(i, jb);
                VTX(i, jb);
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int j = 0; j <= stacks; j++)
            for (int i = 0; i < slices; i++) {
                if (nmode != GLU_NONE)
                    glNormal3f(nsign * sn[i] * ps[j], nsign * cs[i] * ps[j], nsign * pc[j]);
                TEX(i, j);
                VTX(i, j);
            }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        /* Parallels between the poles, then meridians pole to pole.  With
         * GLU_FLAT a parallel's normals sit half a slice back (i - 1/2) and a
         * meridian's half a stack up (j - 1/2), as the reference GLU emits
         * them (observed; the images must be the same). */
        for (int j = 1; j < stacks; j++) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (nmode == GLU_FLAT)
                    glNormal3f(nsign * fsn[i] * ps[j], nsign * fcs[i] * ps[j], nsign * pc[j]);
                else if (nmode != GLU_NONE)
                    glNormal3f(nsign * sn[i] * ps[j], nsign * cs[i] * ps[j], nsign * pc[j]);
                TEX(i, j);
                VTX(i, j);
            }
            glEnd();
        }
        for (int i = 0; i < slices; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                if (nmode == GLU_FLAT)
                    glNormal3f(nsign * sn[i] * fps[j], nsign * cs[i] * fps[j], nsign * fpc[j]);
                else if (nmode != GLU_NONE)
                    glNormal3f(nsign * sn[i] * ps[j], nsign * cs[i] * ps[j], nsign * pc[j]);
                TEX(i, j);
                VTX(i, j);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
#undef SMOOTH_N
#undef FLAT_N
#undef TEX
#undef VTX
}

/* ------------------------------------------------------------ (partial) disk */

static void disk(GLUquadric *q, double inner, double outer, int slices, int loops,
                 double start_deg, double sweep_deg)
{
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    int full = sweep_deg >= 360.0 || sweep_deg <= -360.0;
    if (full)
        sweep_deg = 360.0;
    float sn[QUAD_CACHE + 1], cs[QUAD_CACHE + 1];
    angle_table(slices, start_deg * Q_PI / 180.0, sweep_deg * Q_PI / 180.0, full, sn, cs);
    const int inside = q->orientation == GLU_INSIDE;
    const int tex = q->texture;
    const double dr = outer - inner;
    const float tscale = (float)(1.0 / (2.0 * outer));
    /* The disk lies in z = 0 and faces +z (or -z inside): one normal. */
    if (q->normals != GLU_NONE)
        glNormal3f(0.0f, 0.0f, inside ? -1.0f : 1.0f);

#define RAD(l) ((float)(outer - dr * ((double)(l) / loops)))
#define DTEX(r, i) \
    do { if (tex) glTexCoord2f(0.5f + (r) * sn[i] * tscale, 0.5f + (r) * cs[i] * tscale); } while (0)
#define DVTX(r, i) glVertex3f((r) * sn[i], (r) * cs[i], 0.0f)

    switch (q->draw_style) {
    case GLU_FILL: {
        int strips = inner == 0.0 ? loops - 1 : loops;
        for (int l = 0; l < strips; l++) {
            float r0 = RAD(l), r1 = RAD(l + 1);
            glBegin(GL_QUAD_STRIP);
            for (int k = 0; k <= slices; k++) {
                int i = inside ? slices - k : k;
                DTEX(r0, i); DVTX(r0, i);
                DTEX(r1, i); DVTX(r1, i);
            }
            glEnd();
        }
        if (inner == 0.0) {
            /* The innermost loop closes at the centre as a fan. */
            float r = RAD(loops - 1);
            glBegin(GL_TRIANGLE_FAN);
            if (tex) glTexCoord2f(0.5f, 0.5f);
            glVertex3f(0.0f, 0.0f, 0.0f);
            for (int k = 0; k <= slices; k++) {
                int i = inside ? k : slices - k;
                DTEX(r, i);
                DVTX(r, i);
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < slices + (full ? 0 : 1); i++)
            for (int l = 0; l <= loops; l++) {
                float r = RAD(l);
                DTEX(r, i);
                DVTX(r, i);
            }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        for (int l = 0; l <= loops; l++) {
            float r = RAD(l);
            if (r == 0.0f)
                continue;
            if (q->draw_style == GLU_SILHOUETTE && l != 0 && l != loops)
                continue;
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                DTEX(r, i);
                DVTX(r, i);
            }
            glEnd();
        }
        for (int i = 0; i < slices + (full ? 0 : 1); i++) {
            if (q->draw_style == GLU_SILHOUETTE && (full || (i != 0 && i != slices)))
                continue;
            glBegin(GL_LINE_STRIP);
            for (int l = 0; l <= loops; l++) {
                float r = RAD(l);
                DTEX(r, i);
                DVTX(r, i);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
#undef RAD
#undef DTEX
#undef DVTX
}

GLUAPI void GLAPIENTRY gluPartialDisk(GLUquadric *q, GLdouble inner, GLdouble outer,
                                      GLint slices, GLint loops, GLdouble start,
                                      GLdouble sweep)
{
    if (!q)
        return;
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) {
        q_error(q, GLU_INVALID_VALUE);
        return;
    }
    if (sweep < -360.0)
        sweep = -360.0;
    if (sweep > 360.0)
        sweep = 360.0;
    if (sweep < 0) {          /* same region, swept the positive way */
        start += sweep;
        sweep = -sweep;
    }
    disk(q, inner, outer, slices, loops, start, sweep);
}

GLUAPI void GLAPIENTRY gluDisk(GLUquadric *q, GLdouble inner, GLdouble outer,
                               GLint slices, GLint loops)
{
    gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}
