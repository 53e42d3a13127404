/* GL 1.4 fragment features against Mesa (issue 11): blend equations
 * (EXT_blend_minmax, EXT_blend_subtract, EXT_blend_equation_separate),
 * separate blend factors (EXT_blend_func_separate), the constant blend
 * colour (EXT_blend_color), the wrapping stencil operations
 * (EXT_stencil_wrap) and point parameters (ARB_point_parameters). */
#define GL_GLEXT_PROTOTYPES 1
#include "scene.h"
#include <GL/glext.h>

/* A destination worth blending onto: a smooth-shaded quad whose colour and
 * alpha vary over the window. */
static void blend_background(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.3f, 0.2f);
    glVertex2i(0, 0);
    glColor4f(0.1f, 0.8f, 0.5f, 0.9f);
    glVertex2i(e->w, 0);
    glColor4f(0.3f, 0.4f, 1.0f, 0.6f);
    glVertex2i(e->w, e->h);
    glColor4f(0.6f, 0.6f, 0.0f, 1.0f);
    glVertex2i(0, e->h);
    glEnd();
    glEnable(GL_BLEND);
}

/* Random translucent rectangles in a w x h cell at (x, y). */
static void blend_rects(sgl_env *e, int x, int y, int w, int h)
{
    for (int i = 0; i < 6; i++) {
        GLubyte c[4];
        sgl_rand_color_ub(e, c);
        c[3] = (GLubyte)(40 + 35 * i);
        glColor4ubv(c);
        int x0 = x + (int)sgl_grid(e, 0, (float)w / 2), y0 = y + (int)sgl_grid(e, 0, (float)h / 2);
        glRecti(x0, y0, x0 + w / 2, y0 + h / 2);
    }
}

/* Five columns of equations for rgb, five rows for alpha; factors that
 * make each equation show (a subtract of ONE, ONE would clamp to 0 too
 * often to see much). */
void scene_blend_equations(sgl_env *e)
{
    static const GLenum eq[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    blend_background(e);
    int cw = e->w / 5, ch = e->h / 5;
    for (int r = 0; r < 5; r++)
        for (int c = 0; c < 5; c++) {
            glBlendEquationSeparate(eq[c], eq[r]);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            blend_rects(e, c * cw, r * ch, cw, ch);
        }
    /* glBlendEquation sets both; GL_MIN/GL_MAX ignore the factors. */
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ZERO, GL_ZERO);
    blend_rects(e, 0, 0, e->w / 3, e->h / 3);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendFunc(GL_ONE, GL_ONE);
    blend_rects(e, e->w / 2, e->h / 2, e->w / 3, e->h / 3);
    sgl_check_error(e, "blend_equations_error");
    GLint v[2];
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &v[0]);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &v[1]);
    sgl_info(e, "blend_equation_rgb", v[0]);
    sgl_info(e, "blend_equation_alpha", v[1]);
}

/* Every source factor against every destination factor of the GL 1.4
 * list, the alpha factors chosen separately (rotated through the list). */
void scene_blend_func_separate(sgl_env *e)
{
    static const GLenum f[15] = {
        GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
        GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
        GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA,
        GL_SRC_ALPHA_SATURATE};
    blend_background(e);
    glBlendColor(0.25f, 0.5f, 0.75f, 0.4f);
    int n = 15, cw = e->w / n, ch = e->h / 14;
    for (int s = 0; s < n; s++)
        for (int d = 0; d < 14; d++) { /* SRC_ALPHA_SATURATE is a source factor only */
            glBlendFuncSeparate(f[s], f[d], f[(s + 3) % n], f[(d + 5) % 14]);
            GLubyte c[4];
            sgl_rand_color_ub(e, c);
            c[3] = (GLubyte)(30 + 15 * d);
            glColor4ubv(c);
            glRecti(s * cw + 1, d * ch + 1, s * cw + cw - 1, d * ch + ch - 1);
        }
    sgl_check_error(e, "blend_func_separate_error");
}

/* The constant colour with the four CONSTANT factors, changed between
 * draws and compiled into a display list. */
void scene_blend_constant_color(sgl_env *e)
{
    blend_background(e);
    static const GLenum cf[4] = {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA,
                                 GL_ONE_MINUS_CONSTANT_ALPHA};
    int cw = e->w / 4, ch = e->h / 4;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            glBlendColor(0.2f * (float)r + 0.1f, 1.0f - 0.25f * (float)c, 0.5f, 0.3f * (float)c);
            glBlendFunc(cf[r], cf[c]);
            blend_rects(e, c * cw, r * ch, cw, ch);
        }
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBlendColor(1.5f, 0.7f, -0.5f, 0.5f); /* clamped to [0, 1] */
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE, GL_ONE_MINUS_CONSTANT_ALPHA, GL_ZERO);
    glEndList();
    glBlendColor(0, 0, 0, 0);
    glCallList(l);
    blend_rects(e, e->w / 4, e->h / 4, e->w / 2, e->h / 2);
    glDeleteLists(l, 1);
    GLfloat bc[4];
    glGetFloatv(GL_BLEND_COLOR, bc);
    sgl_blob(e, "blend_color", SGL_ELEM_F32, 4, 1, 1, 1e-6, bc, sizeof(bc));
    sgl_check_error(e, "blend_constant_color_error");
}

/* INCR_WRAP / DECR_WRAP around 0 and 255 against the saturating INCR /
 * DECR, with separate front/back operations; the stencil values are then
 * shown as colours and read back as a blob. */
void scene_stencil_wrap(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glClearStencil(254);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, e->w / 2, e->h);
    glClearStencil(1);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    static const GLenum ops[4] = {GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR, GL_DECR};
    int bw = e->w / 4;
    for (int k = 0; k < 4; k++) {
        glStencilOp(GL_KEEP, GL_KEEP, ops[k]);
        for (int i = 0; i < 4; i++) /* nested rectangles: 1..4 applications */
            glRecti(k * bw + 2 * i, 8 + 8 * i, k * bw + bw - 2 * i, e->h / 2 - 8 * i);
    }
    /* Two-sided: front faces INCR_WRAP, back faces DECR_WRAP. */
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    for (int i = 0; i < 3; i++) {
        glBegin(GL_TRIANGLES);
        glVertex2i(10 + 20 * i, e->h / 2 + 10);
        glVertex2i(e->w - 10, e->h / 2 + 20 + 20 * i);
        glVertex2i(30, e->h - 10);
        glVertex2i(e->w - 10 - 20 * i, e->h / 2 + 10); /* clockwise: back */
        glVertex2i(e->w - 30, e->h - 10);
        glVertex2i(10, e->h / 2 + 20 + 20 * i);
        glEnd();
    }
    /* Stencil values as colours: each value that can occur, its own colour. */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    static const int vals[] = {0, 1, 2, 3, 4, 5, 250, 251, 252, 253, 254, 255};
    for (unsigned i = 0; i < sizeof(vals) / sizeof(vals[0]); i++) {
        glStencilFunc(GL_EQUAL, vals[i], 0xff);
        glColor3ub((GLubyte)(40 + 18 * i), (GLubyte)(vals[i] > 128 ? 220 : 60), (GLubyte)(255 - 20 * i));
        glRecti(0, 0, e->w, e->h);
    }
    glDisable(GL_STENCIL_TEST);
    static GLubyte st[256 * 256];
    if (e->w <= 256 && e->h <= 256) {
        glReadPixels(0, 0, e->w, e->h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
        sgl_blob(e, "stencil", SGL_ELEM_U8, e->w, e->h, 1, 0, st, (size_t)e->w * (size_t)e->h);
    }
    sgl_check_error(e, "stencil_wrap_error");
}

/* Points in a perspective view at eye depths 1..12 with distance
 * attenuation, clamped by POINT_SIZE_MIN/MAX; the points sit on the view
 * axis column so the eye distance is (nearly) the depth. A second row
 * uses only linear attenuation, a third one a compiled list. */
void scene_point_params(sgl_env *e)
{
    sgl_clear_black();
    glViewport(0, 0, e->w, e->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(24.0f);
    const GLfloat quad[3] = {0.0f, 0.0f, 0.12f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quad);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 12; i++) {
        float z = -1.0f - (float)i;
        GLubyte c[4];
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        /* x spread so the points do not overlap; at depth -z the view is
         * -z wide, so x = -z * (fraction - 0.5) keeps it on screen */
        glVertex3f(-z * ((float)i / 12.0f - 0.45f), -z * 0.3f, z);
    }
    glEnd();
    const GLfloat lin[3] = {0.5f, 0.25f, 0.0f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, lin);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameteri(GL_POINT_SIZE_MAX, 255);
    glBegin(GL_POINTS);
    for (int i = 0; i < 12; i++) {
        float z = -1.0f - (float)i;
        GLubyte c[4];
        sgl_rand_color_ub(e, c);
        glColor4ubv(c);
        glVertex3f(-z * ((float)i / 12.0f - 0.45f), 0.0f, z);
    }
    glEnd();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 0.25f); /* (0.25, 0, 0): size * 2 */
    glPointSize(6.0f);
    glEndList();
    glCallList(l);
    glDeleteLists(l, 1);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; i++) {
        float z = -2.0f - (float)i;
        glColor3ub(200, (GLubyte)(30 * i), 90);
        glVertex3f(-z * ((float)i / 6.0f - 0.45f), -z * -0.3f, z);
    }
    glEnd();
    GLfloat v[6];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    glGetFloatv(GL_POINT_SIZE_MIN, &v[3]);
    glGetFloatv(GL_POINT_SIZE_MAX, &v[4]);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, &v[5]);
    sgl_blob(e, "point_params", SGL_ELEM_F32, 6, 1, 1, 1e-6, v, sizeof(v));
    sgl_check_error(e, "point_params_error");
}

/* Non-integer point sizes: llvmpipe rounds the size to the nearest integer
 * with halves going down (2.5 -> 2, 2.51 -> 3), from glPointSize and from
 * attenuation alike. Sizes on both sides of each half, at random
 * positions on the 1/256 grid. */
void scene_points_rounding(sgl_env *e)
{
    static const float sizes[] = {0.4f, 1.49f, 1.5f, 1.6f, 2.49f, 2.5f, 2.51f, 3.7f, 4.5f, 4.51f, 6.2f, 7.5f, 7.6f};
    sgl_window_ortho(e);
    sgl_clear_black();
    for (unsigned k = 0; k < sizeof(sizes) / sizeof(sizes[0]); k++) {
        glPointSize(sizes[k]);
        glBegin(GL_POINTS);
        for (int i = 0; i < 20; i++) {
            GLubyte c[4];
            sgl_rand_color_ub(e, c);
            glColor4ubv(c);
            glVertex2f(sgl_grid(e, 6, (float)e->w - 6), sgl_grid(e, 6, (float)e->h - 6));
        }
        glEnd();
    }
}
