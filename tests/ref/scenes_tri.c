/* Filled-triangle and depth scenes.
 *
 * Window-coordinate scenes use glOrtho(0,W,0,H,-1,1) with a power-of-two
 * viewport and vertices on the 1/256 subpixel grid, so every transform is
 * exact and the only thing compared is the rasterizer: coverage must equal
 * Mesa's pixel for pixel (issue 2). */
#include "scene.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a random triangle of extent <= maxext around a random centre, vertices on
 * the subpixel grid and inside the window */
static void grid_tri(sgl_env *e, float maxext, float v[3][2])
{
    float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
    for (int i = 0; i < 3; i++) {
        float x = cx + sgl_grid(e, -maxext, maxext);
        float y = cy + sgl_grid(e, -maxext, maxext);
        v[i][0] = x < 0 ? 0 : x > (float)e->w ? (float)e->w : x;
        v[i][1] = y < 0 ? 0 : y > (float)e->h ? (float)e->h : y;
    }
}

static void flat_tris(sgl_env *e, int n, float maxext, int ongrid)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        float v[3][2];
        GLubyte c[4];
        grid_tri(e, maxext, v);
        if (!ongrid)
            for (int k = 0; k < 3; k++) {
                v[k][0] += sgl_rng_f(&e->rng) / 256.0f;
                v[k][1] += sgl_rng_f(&e->rng) / 256.0f;
            }
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        for (int k = 0; k < 3; k++)
            glVertex2f(v[k][0], v[k][1]);
    }
    glEnd();
}

void scene_flat_tris_2000(sgl_env *e) { flat_tris(e, 2000, 48, 1); }
void scene_flat_tris_sparse(sgl_env *e) { flat_tris(e, 2000, 4, 1); }
void scene_flat_tris_offgrid(sgl_env *e) { flat_tris(e, 2000, 48, 0); }

/* A mesh of random triangles tiling the window (a jittered grid split into
 * triangles with both diagonals). With additive-free colouring each pixel's
 * colour says which triangle owned it; shared edges must be resolved like
 * Mesa's: no pixel twice, none missed. */
void scene_flat_tris_mesh_tiling(sgl_env *e)
{
    enum { N = 16 };
    float px[N + 1][N + 1], py[N + 1][N + 1];
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    float step = (float)e->w / N;
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            float jx = (i > 0 && i < N) ? sgl_grid(e, -step / 3, step / 3) : 0;
            float jy = (j > 0 && j < N) ? sgl_grid(e, -step / 3, step / 3) : 0;
            px[j][i] = step * (float)i + jx;
            py[j][i] = step * (float)j + jy;
        }
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int flip = (int)sgl_rng_u(&e->rng, 2);
            int a[2] = { j, i }, b[2] = { j, i + 1 }, c[2] = { j + 1, i + 1 }, d[2] = { j + 1, i };
            int *t[2][3];
            if (flip) {
                int *t0[3] = { a, b, c }, *t1[3] = { a, c, d };
                memcpy(t[0], t0, sizeof t0);
                memcpy(t[1], t1, sizeof t1);
            } else {
                int *t0[3] = { a, b, d }, *t1[3] = { b, c, d };
                memcpy(t[0], t0, sizeof t0);
                memcpy(t[1], t1, sizeof t1);
            }
            for (int k = 0; k < 2; k++) {
                GLubyte col[4];
                sgl_rand_color_ub(e, col);
                glColor4ubv(col);
                for (int v = 0; v < 3; v++)
                    glVertex2f(px[t[k][v][0]][t[k][v][1]], py[t[k][v][0]][t[k][v][1]]);
            }
        }
    glEnd();
}

/* general modelview: rotate/scale/translate, then a perspective frustum */
static void persp_tris(sgl_env *e, int smooth)
{
    sgl_perspective(e, 50, 1, 20);
    glTranslatef(0.25f, -0.1f, -6);
    glRotatef(23, 0.3f, 1, 0.2f);
    glScalef(1.1f, 0.9f, 1.3f);
    sgl_clear_black();
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 2000; i++) {
        float c[3] = { sgl_rng_range(&e->rng, -2, 2), sgl_rng_range(&e->rng, -2, 2), sgl_rng_range(&e->rng, -2, 2) };
        GLubyte col[4];
        sgl_rand_color_ub(e, col);
        glColor4ubv(col);
        for (int k = 0; k < 3; k++) {
            if (smooth) {
                sgl_rand_color_ub(e, col);
                glColor4ubv(col);
            }
            glVertex3f(c[0] + sgl_rng_range(&e->rng, -0.4f, 0.4f), c[1] + sgl_rng_range(&e->rng, -0.4f, 0.4f),
                       c[2] + sgl_rng_range(&e->rng, -0.4f, 0.4f));
        }
    }
    glEnd();
}

void scene_flat_tris_persp(sgl_env *e) { persp_tris(e, 0); }
void scene_smooth_tris_persp(sgl_env *e) { persp_tris(e, 1); }

void scene_smooth_tris_2000(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 2000; i++) {
        float v[3][2];
        grid_tri(e, 48, v);
        for (int k = 0; k < 3; k++) {
            GLubyte c[4];
            sgl_rand_color_ub(e, c);
            c[3] = (GLubyte)(128 + sgl_rng_u(&e->rng, 128));
            glColor4ubv(c);
            glVertex2f(v[k][0], v[k][1]);
        }
    }
    glEnd();
}

/* glRect* in each variant, exact window coordinates */
void scene_rects(sgl_env *e)
{
    sgl_window_ortho(e);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 200; i++) {
        GLubyte c[4];
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        int x0 = (int)sgl_rng_u(&e->rng, (uint32_t)e->w), y0 = (int)sgl_rng_u(&e->rng, (uint32_t)e->h);
        int x1 = x0 + (int)sgl_rng_u(&e->rng, 60) - 30, y1 = y0 + (int)sgl_rng_u(&e->rng, 60) - 30;
        switch (i % 4) {
        case 0: glRecti(x0, y0, x1, y1); break;
        case 1: glRectf((float)x0 + 0.5f, (float)y0 + 0.25f, (float)x1, (float)y1); break;
        case 2: { GLshort a[2] = { (GLshort)x0, (GLshort)y0 }, b[2] = { (GLshort)x1, (GLshort)y1 }; glRectsv(a, b); } break;
        default: glRectd(x0, y0, x1 + 0.75, y1); break;
        }
    }
}

/* the same kind of geometry through vertex arrays: DrawArrays, DrawElements
 * with ubyte/ushort/uint indices, strided and interleaved layouts */
void scene_vertex_arrays(sgl_env *e)
{
    enum { NV = 300 };
    static float pos[NV][3];
    static GLubyte col[NV][4];
    static struct { GLubyte c[4]; float p[3]; } inter[NV];
    sgl_window_ortho(e);
    sgl_clear_black();
    for (int i = 0; i < NV; i += 3) {
        float v[3][2];
        grid_tri(e, 40, v);
        for (int k = 0; k < 3; k++) {
            pos[i + k][0] = v[k][0];
            pos[i + k][1] = v[k][1];
            pos[i + k][2] = 0;
            sgl_rand_color_ub(e, col[i + k]);
            memcpy(inter[i + k].c, col[i + k], 4);
            memcpy(inter[i + k].p, pos[i + k], sizeof pos[0]);
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 3 * sizeof(float), pos); /* stride skips z */
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glDrawArrays(GL_TRIANGLES, 0, 90);
    GLubyte iu8[60];
    GLushort iu16[60];
    GLuint iu32[60];
    for (int i = 0; i < 60; i++) {
        iu8[i] = (GLubyte)(90 + i);
        iu16[i] = (GLushort)(150 + i);
        iu32[i] = (GLuint)(210 + i);
    }
    glDrawElements(GL_TRIANGLES, 60, GL_UNSIGNED_BYTE, iu8);
    glDrawElements(GL_TRIANGLES, 60, GL_UNSIGNED_SHORT, iu16);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glInterleavedArrays(GL_C4UB_V3F, 0, inter);
    glDrawElements(GL_TRIANGLES, 60, GL_UNSIGNED_INT, iu32);
    glBegin(GL_TRIANGLES);
    for (int i = 270; i < NV; i++)
        glArrayElement(i);
    glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* a non-power-of-two window: transforms are no longer exact */
void scene_npot_viewport(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 500; i++) {
        float v[3][2];
        GLubyte c[4];
        grid_tri(e, 30, v);
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        for (int k = 0; k < 3; k++)
            glVertex2f(v[k][0], v[k][1]);
    }
    glEnd();
}

/* ---- depth ----
 * Constant-depth triangles on 16 well separated levels: the outcome of every
 * comparison is then independent of how depth is interpolated, so the
 * images must be identical. Pass 1 fills with GL_LESS, pass 2 draws other
 * triangles (reusing the same levels, so equality occurs) with the function
 * under test. */
static void depth_two_pass(sgl_env *e, GLenum func)
{
    enum { N = 600 };
    static float tv[N][3][2], tz[N];
    sgl_window_ortho(e);
    glClearColor(0, 0, 0, 0);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    for (int pass = 0; pass < 2; pass++) {
        glDepthFunc(pass == 0 ? GL_LESS : func);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N; i++) {
            GLubyte c[4];
            /* pass 2 redraws the even triangles of pass 1 exactly (same
             * depth: equality) and draws new ones in between */
            if (pass == 0 || (i & 1)) {
                grid_tri(e, 40, tv[i]);
                tz[i] = -1.0f + (float)(2 * sgl_rng_u(&e->rng, 16) + 1) / 16.0f;
            }
            sgl_rand_color_ub(e, c);
            glColor4ubv(c);
            for (int k = 0; k < 3; k++)
                glVertex3f(tv[i][k][0], tv[i][k][1], -tz[i]); /* glOrtho maps eye z to -z */
        }
        glEnd();
    }
    GLfloat *depth = malloc((size_t)e->w * (size_t)e->h * sizeof *depth);
    glReadPixels(0, 0, e->w, e->h, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    /* 24-bit depth: allow 4 units of the last place (float conversion rounding) */
    sgl_blob(e, "depth_float", SGL_ELEM_F32, e->w, e->h, 1, 4.0 / 16777215.0, depth,
             (size_t)e->w * (size_t)e->h * sizeof *depth);
    free(depth);
}

void scene_depth_never(sgl_env *e) { depth_two_pass(e, GL_NEVER); }
void scene_depth_less(sgl_env *e) { depth_two_pass(e, GL_LESS); }
void scene_depth_equal(sgl_env *e) { depth_two_pass(e, GL_EQUAL); }
void scene_depth_lequal(sgl_env *e) { depth_two_pass(e, GL_LEQUAL); }
void scene_depth_greater(sgl_env *e) { depth_two_pass(e, GL_GREATER); }
void scene_depth_notequal(sgl_env *e) { depth_two_pass(e, GL_NOTEQUAL); }
void scene_depth_gequal(sgl_env *e) { depth_two_pass(e, GL_GEQUAL); }
void scene_depth_always(sgl_env *e) { depth_two_pass(e, GL_ALWAYS); }

/* glDepthMask off for some triangles, glDepthRange squeezing the levels */
void scene_depth_mask_range(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_FLAT);
    for (int i = 0; i < 800; i++) {
        if (i % 100 == 0) {
            double n = (double)sgl_rng_u(&e->rng, 4) / 8.0, f = 1.0 - (double)sgl_rng_u(&e->rng, 4) / 8.0;
            if (i % 200 == 0) {
                double t = n;
                n = f;
                f = t; /* reversed range is legal */
            }
            glDepthRange(n, f);
        }
        glDepthMask((i / 50) % 3 != 0);
        float v[3][2];
        GLubyte c[4];
        grid_tri(e, 40, v);
        float z = -1.0f + (float)(2 * sgl_rng_u(&e->rng, 8) + 1) / 8.0f;
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++)
            glVertex3f(v[k][0], v[k][1], -z);
        glEnd();
    }
    glDepthMask(GL_TRUE);
}

/* sloped, interpenetrating triangles: the intersection lines depend on depth
 * interpolation, hence a measured tolerance rather than identity */
void scene_depth_intersecting(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 400; i++) {
        float v[3][2];
        GLubyte c[4];
        grid_tri(e, 64, v);
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        for (int k = 0; k < 3; k++)
            glVertex3f(v[k][0], v[k][1], sgl_rng_range(&e->rng, -0.9f, 0.9f));
    }
    glEnd();
}
