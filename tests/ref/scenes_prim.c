/* The ten primitive types, point/line state, culling, polygon modes,
 * clipping and per-fragment operations (scissor, colour mask, clears). */
#include "scene.h"
#include <stdlib.h>
#include <string.h>

static void rand_vertex_color(sgl_env *e)
{
    GLubyte c[4];
    sgl_rand_color_ub(e, c);
    glColor4ubv(c);
}

/* ---- points ---- */

/* sizes 1..8 at pixel centres and at integer (pixel-corner) positions */
void scene_points_sizes(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    int n = 0;
    for (int size = 1; size <= 8; size++) {
        glPointSize((float)size);
        glBegin(GL_POINTS);
        for (int i = 0; i < 40; i++, n++) {
            rand_vertex_color(e);
            float x = (float)(8 + (n % 16) * 15), y = (float)(8 + (n / 16) * 12);
            if (i & 1) {
                x += 0.5f;
                y += 0.5f;
            }
            glVertex2f(x, y);
        }
        glEnd();
    }
}

void scene_points_subpixel(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    for (int size = 1; size <= 6; size++) {
        glPointSize((float)size + (size > 3 ? 0.5f : 0.0f));
        glBegin(GL_POINTS);
        for (int i = 0; i < 150; i++) {
            rand_vertex_color(e);
            glVertex2f(sgl_grid(e, 4, (float)e->w - 4), sgl_grid(e, 4, (float)e->h - 4));
        }
        glEnd();
    }
}

/* ---- lines ---- */

static void random_lines(sgl_env *e, GLenum mode, int nverts, float maxlen)
{
    glBegin(mode);
    float x = sgl_grid(e, 0, (float)e->w), y = sgl_grid(e, 0, (float)e->h);
    for (int i = 0; i < nverts; i++) {
        rand_vertex_color(e);
        if (mode == GL_LINES && (i & 1) == 0) {
            x = sgl_grid(e, 0, (float)e->w);
            y = sgl_grid(e, 0, (float)e->h);
        } else {
            x += sgl_grid(e, -maxlen, maxlen);
            y += sgl_grid(e, -maxlen, maxlen);
            x = x < 0 ? 0 : x > (float)e->w ? (float)e->w : x;
            y = y < 0 ? 0 : y > (float)e->h ? (float)e->h : y;
        }
        glVertex2f(x, y);
    }
    glEnd();
}

static void lines_setup(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
}

void scene_lines(sgl_env *e)
{
    lines_setup(e);
    random_lines(e, GL_LINES, 600, 60);
}

/* horizontal, vertical and 45-degree lines on pixel centres: no ambiguity */
void scene_lines_axis(sgl_env *e)
{
    lines_setup(e);
    glBegin(GL_LINES);
    for (int i = 0; i < 200; i++) {
        rand_vertex_color(e);
        float x = (float)sgl_rng_u(&e->rng, (uint32_t)e->w - 40) + 20.5f;
        float y = (float)sgl_rng_u(&e->rng, (uint32_t)e->h - 40) + 20.5f;
        float len = (float)(1 + sgl_rng_u(&e->rng, 19));
        int dir = (int)sgl_rng_u(&e->rng, 8);
        static const float dx[8] = { 1, 0, -1, 0, 1, 1, -1, -1 }, dy[8] = { 0, 1, 0, -1, 1, -1, 1, -1 };
        glVertex2f(x, y);
        glVertex2f(x + dx[dir] * len, y + dy[dir] * len);
    }
    glEnd();
}

void scene_line_strip(sgl_env *e)
{
    lines_setup(e);
    for (int i = 0; i < 20; i++)
        random_lines(e, GL_LINE_STRIP, 30, 30);
}

void scene_line_loop(sgl_env *e)
{
    lines_setup(e);
    for (int i = 0; i < 20; i++)
        random_lines(e, GL_LINE_LOOP, 2 + i, 40);
}

void scene_lines_wide(sgl_env *e)
{
    lines_setup(e);
    static const float widths[] = { 2, 3, 4, 5, 7.5f };
    for (int i = 0; i < 5; i++) {
        glLineWidth(widths[i]);
        random_lines(e, GL_LINES, 60, 60);
        random_lines(e, GL_LINE_STRIP, 10, 40);
    }
}

void scene_lines_stipple(sgl_env *e)
{
    lines_setup(e);
    glEnable(GL_LINE_STIPPLE);
    static const GLushort pats[] = { 0x00FF, 0xAAAA, 0x0F0F, 0x1C47, 0x8001 };
    for (int i = 0; i < 5; i++) {
        glLineStipple(1 + i, pats[i]);
        random_lines(e, GL_LINES, 40, 80);
        random_lines(e, GL_LINE_STRIP, 12, 50); /* stipple continues along a strip */
        random_lines(e, GL_LINE_LOOP, 6, 50);
    }
    glLineWidth(3);
    glLineStipple(2, 0x3333);
    random_lines(e, GL_LINE_STRIP, 10, 60);
}

void scene_lines_smooth_color(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_SMOOTH);
    random_lines(e, GL_LINES, 300, 80);
}

/* ---- filled primitive types, smooth shaded ---- */

static void filled_setup(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_SMOOTH);
}

static void grid_vertex(sgl_env *e, float cx, float cy, float ext)
{
    float x = cx + sgl_grid(e, -ext, ext), y = cy + sgl_grid(e, -ext, ext);
    x = x < 0 ? 0 : x > (float)e->w ? (float)e->w : x;
    y = y < 0 ? 0 : y > (float)e->h ? (float)e->h : y;
    glVertex2f(x, y);
}

void scene_triangles(sgl_env *e)
{
    filled_setup(e);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 300; i++) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        for (int k = 0; k < 3; k++) {
            rand_vertex_color(e);
            grid_vertex(e, cx, cy, 30);
        }
    }
    glEnd();
}

/* a strip zig-zagging across the window: alternate winding on purpose */
void scene_triangle_strip(sgl_env *e)
{
    filled_setup(e);
    for (int s = 0; s < 8; s++) {
        float y0 = 16.0f + 30.0f * (float)s;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < 24; i++) {
            rand_vertex_color(e);
            glVertex2f((float)i * 11.0f + sgl_grid(e, 0, 4), y0 + ((i & 1) ? 20.0f : 0.0f) + sgl_grid(e, -3, 3));
        }
        glEnd();
    }
}

void scene_triangle_fan(sgl_env *e)
{
    filled_setup(e);
    for (int f = 0; f < 6; f++) {
        float cx = sgl_grid(e, 40, (float)e->w - 40), cy = sgl_grid(e, 40, (float)e->h - 40);
        glBegin(GL_TRIANGLE_FAN);
        rand_vertex_color(e);
        glVertex2f(cx, cy);
        for (int i = 0; i <= 12; i++) {
            static const float ca[13] = { 1, .866f, .5f, 0, -.5f, -.866f, -1, -.866f, -.5f, 0, .5f, .866f, 1 };
            static const float sa[13] = { 0, .5f, .866f, 1, .866f, .5f, 0, -.5f, -.866f, -1, -.866f, -.5f, 0 };
            float r = sgl_grid(e, 15, 40);
            rand_vertex_color(e);
            glVertex2f(cx + r * ca[i], cy + r * sa[i]);
        }
        glEnd();
    }
}

void scene_quads(sgl_env *e)
{
    filled_setup(e);
    glBegin(GL_QUADS);
    for (int i = 0; i < 150; i++) {
        float cx = sgl_grid(e, 20, (float)e->w - 20), cy = sgl_grid(e, 20, (float)e->h - 20);
        float r = sgl_grid(e, 4, 20);
        /* convex: jittered square */
        float ox[4] = { -1, 1, 1, -1 }, oy[4] = { -1, -1, 1, 1 };
        for (int k = 0; k < 4; k++) {
            rand_vertex_color(e);
            glVertex2f(cx + r * ox[k] + sgl_grid(e, -r / 3, r / 3), cy + r * oy[k] + sgl_grid(e, -r / 3, r / 3));
        }
    }
    glEnd();
}

void scene_quad_strip(sgl_env *e)
{
    filled_setup(e);
    for (int s = 0; s < 7; s++) {
        float y0 = 10.0f + 34.0f * (float)s;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i < 13; i++) {
            float x = (float)i * 20.0f + sgl_grid(e, 0, 6);
            rand_vertex_color(e);
            glVertex2f(x, y0);
            rand_vertex_color(e);
            glVertex2f(x + sgl_grid(e, -3, 3), y0 + 24.0f);
        }
        glEnd();
    }
}

void scene_polygon(sgl_env *e)
{
    filled_setup(e);
    for (int p = 0; p < 30; p++) {
        float cx = sgl_grid(e, 30, (float)e->w - 30), cy = sgl_grid(e, 30, (float)e->h - 30);
        int n = 3 + p % 9;
        glBegin(GL_POLYGON);
        for (int i = 0; i < n; i++) {
            /* regular polygon on a grid-snapped radius: convex */
            static const float pi = 3.14159265f;
            float a = 2 * pi * (float)i / (float)n;
            float r = 25.0f;
            rand_vertex_color(e);
            glVertex2f(cx + (float)(int)(r * __builtin_cosf(a) * 256) / 256, cy + (float)(int)(r * __builtin_sinf(a) * 256) / 256);
        }
        glEnd();
    }
}

/* flat shading takes each primitive's provoking vertex colour (GL 2.1
 * section 2.14.7, table 2.12): the last vertex of each line, triangle and
 * quad (strips and fans included), the first vertex of a GL_POLYGON */
void scene_flat_provoking(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    static const GLenum modes[] = { GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                                    GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON };
    for (int m = 0; m < 9; m++) {
        float ox = (float)(m % 3) * 85.0f, oy = (float)(m / 3) * 85.0f;
        glBegin(modes[m]);
        static const float px[8] = { 10, 70, 20, 75, 15, 60, 40, 72 }, py[8] = { 10, 12, 30, 34, 50, 55, 72, 76 };
        static const float pg[6][2] = { { 10, 10 }, { 70, 10 }, { 78, 50 }, { 40, 78 }, { 5, 50 }, { 5, 20 } };
        for (int i = 0; i < (modes[m] == GL_POLYGON ? 6 : 8); i++) {
            rand_vertex_color(e);
            if (modes[m] == GL_POLYGON)
                glVertex2f(ox + pg[i][0], oy + pg[i][1]);
            else if (modes[m] == GL_TRIANGLE_FAN)
                glVertex2f(ox + 40 + (i ? 35 * __builtin_cosf((float)i * 0.8f) : 0), oy + 40 + (i ? 35 * __builtin_sinf((float)i * 0.8f) : 0));
            else
                glVertex2f(ox + px[i], oy + py[i]);
        }
        glEnd();
    }
}

/* the spec's rules for incomplete primitives: leftover vertices ignored */
void scene_incomplete_prims(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    static const struct { GLenum mode; int n; } cases[] = {
        { GL_LINES, 5 }, { GL_LINE_STRIP, 1 }, { GL_LINE_LOOP, 1 }, { GL_TRIANGLES, 8 },
        { GL_TRIANGLE_STRIP, 2 }, { GL_TRIANGLE_FAN, 2 }, { GL_QUADS, 7 }, { GL_QUAD_STRIP, 5 },
        { GL_POLYGON, 2 }, { GL_QUAD_STRIP, 3 }, { GL_TRIANGLES, 2 }, { GL_POINTS, 0 },
    };
    for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        float ox = (float)(c % 4) * 64.0f, oy = (float)(c / 4) * 64.0f;
        glBegin(cases[c].mode);
        for (int i = 0; i < cases[c].n; i++) {
            rand_vertex_color(e);
            glVertex2f(ox + 4 + (float)((i * 37) % 56), oy + 4 + (float)((i * 23) % 56));
        }
        glEnd();
    }
}

/* ---- culling ---- */

static void cull_scene(sgl_env *e, GLenum face, GLenum front)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    glCullFace(face);
    glFrontFace(front);
    /* random triangles of both windings, plus quads and a polygon */
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 600; i++) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        rand_vertex_color(e);
        for (int k = 0; k < 3; k++)
            grid_vertex(e, cx, cy, 24);
    }
    glEnd();
    glBegin(GL_QUADS);
    for (int i = 0; i < 40; i++) {
        float cx = sgl_grid(e, 20, (float)e->w - 20), cy = sgl_grid(e, 20, (float)e->h - 20);
        int cw = (int)sgl_rng_u(&e->rng, 2);
        rand_vertex_color(e);
        float ox[4] = { -10, 10, 10, -10 }, oy[4] = { -10, -10, 10, 10 };
        for (int k = 0; k < 4; k++) {
            int j = cw ? 3 - k : k;
            glVertex2f(cx + ox[j], cy + oy[j]);
        }
    }
    glEnd();
}

void scene_cull_back_ccw(sgl_env *e) { cull_scene(e, GL_BACK, GL_CCW); }
void scene_cull_back_cw(sgl_env *e) { cull_scene(e, GL_BACK, GL_CW); }
void scene_cull_front_ccw(sgl_env *e) { cull_scene(e, GL_FRONT, GL_CCW); }
void scene_cull_front_cw(sgl_env *e) { cull_scene(e, GL_FRONT, GL_CW); }
/* FRONT_AND_BACK culls every polygon; points and lines still draw */
void scene_cull_front_and_back(sgl_env *e)
{
    cull_scene(e, GL_FRONT_AND_BACK, GL_CCW);
    glBegin(GL_POINTS);
    for (int i = 0; i < 50; i++) {
        rand_vertex_color(e);
        glVertex2f((float)(i * 5) + 2.5f, 128.5f);
    }
    glEnd();
}

/* ---- polygon modes ---- */

static void mode_tris(sgl_env *e, int n)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        rand_vertex_color(e);
        for (int k = 0; k < 3; k++)
            grid_vertex(e, cx, cy, 30);
    }
    glEnd();
}

void scene_polymode_line(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    mode_tris(e, 200);
    glBegin(GL_QUADS);
    for (int i = 0; i < 20; i++) {
        float x = sgl_grid(e, 10, 200), y = sgl_grid(e, 10, 200);
        rand_vertex_color(e);
        glVertex2f(x, y);
        glVertex2f(x + 30, y + 3);
        glVertex2f(x + 33, y + 30);
        glVertex2f(x - 2, y + 27);
    }
    glEnd();
}

void scene_polymode_point(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    mode_tris(e, 300);
}

/* front faces as lines, back faces as points, some edges flagged off */
void scene_polymode_mixed_edgeflag(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(2);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 200; i++) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        rand_vertex_color(e);
        for (int k = 0; k < 3; k++) {
            glEdgeFlag(sgl_rng_u(&e->rng, 3) != 0);
            grid_vertex(e, cx, cy, 30);
        }
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBegin(GL_POLYGON); /* edge flags on a filled polygon change nothing */
    glEdgeFlag(GL_FALSE);
    rand_vertex_color(e);
    glVertex2f(100, 100);
    glVertex2f(140, 100);
    glVertex2f(150, 140);
    glEdgeFlag(GL_TRUE);
    glVertex2f(110, 150);
    glEnd();
}

/* ---- clipping ---- */

/* big smooth triangles crossing z = -near in a perspective view */
void scene_clip_near_plane(sgl_env *e)
{
    sgl_perspective(e, 60, 1, 30);
    sgl_clear_black();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glRotatef(15, 1, 0, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 40; i++) {
        for (int k = 0; k < 3; k++) {
            rand_vertex_color(e);
            /* z in [-6, 2]: many vertices in front of the near plane or behind the eye */
            glVertex3f(sgl_rng_range(&e->rng, -3, 3), sgl_rng_range(&e->rng, -3, 3), sgl_rng_range(&e->rng, -6, 0.5f));
        }
    }
    glEnd();
    glBegin(GL_QUADS); /* a floor running from behind the eye to far away */
    rand_vertex_color(e);
    glVertex3f(-4, -1.5f, 5);
    rand_vertex_color(e);
    glVertex3f(4, -1.5f, 5);
    rand_vertex_color(e);
    glVertex3f(4, -1.5f, -40);
    rand_vertex_color(e);
    glVertex3f(-4, -1.5f, -40);
    glEnd();
}

/* vertices with w < 0 and w = 0 after projection: the clipper must not
 * draw the "external" part */
void scene_clip_behind_eye(sgl_env *e)
{
    sgl_perspective(e, 70, 0.5f, 50);
    sgl_clear_black();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 30; i++) {
        rand_vertex_color(e);
        glVertex3f(sgl_rng_range(&e->rng, -2, 2), sgl_rng_range(&e->rng, -2, 2), -5);
        rand_vertex_color(e);
        glVertex3f(sgl_rng_range(&e->rng, -2, 2), sgl_rng_range(&e->rng, -2, 2), 5);
        rand_vertex_color(e);
        glVertex3f(sgl_rng_range(&e->rng, -2, 2), sgl_rng_range(&e->rng, -2, 2), i % 5 == 0 ? 0.0f : -3.0f);
    }
    glEnd();
    /* homogeneous vertices with negative w */
    glBegin(GL_TRIANGLES);
    rand_vertex_color(e);
    glVertex4f(1, 1, -4, 1);
    rand_vertex_color(e);
    glVertex4f(-1, 1, 4, -1);
    rand_vertex_color(e);
    glVertex4f(0, -1, -2, 1);
    glEnd();
}

/* huge and non-finite coordinates must not crash or hang; the finite
 * geometry around them must be right */
void scene_clip_huge_coords(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    rand_vertex_color(e);
    glVertex2f(-1e7f, -1e7f);
    rand_vertex_color(e);
    glVertex2f(1e7f, 10);
    rand_vertex_color(e);
    glVertex2f(128, 1e7f);
    glEnd();
    float inf = __builtin_inff(), nan = __builtin_nanf("");
    glBegin(GL_TRIANGLES);
    glVertex2f(inf, 0);
    glVertex2f(10, 10);
    glVertex2f(50, 50);
    glVertex2f(nan, nan);
    glVertex2f(100, 10);
    glVertex2f(10, 100);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(0, 0);
    glVertex2f(inf, inf);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(nan, 3);
    glEnd();
    glColor3ub(200, 100, 50);
    glRectf(20, 20, 60, 60);
}

/* ---- scissor, colour mask, clears ---- */

void scene_scissor(sgl_env *e)
{
    sgl_window_ortho(e);
    sgl_clear_black();
    glEnable(GL_SCISSOR_TEST);
    glShadeModel(GL_FLAT);
    for (int r = 0; r < 8; r++) {
        int x = (int)sgl_rng_u(&e->rng, 200), y = (int)sgl_rng_u(&e->rng, 200);
        int w = (int)sgl_rng_u(&e->rng, 120), h = (int)sgl_rng_u(&e->rng, 120);
        if (r == 7) {
            x = -20; /* partly outside the window */
            w = 400;
        }
        glScissor(x, y, w, h);
        glClearColor((float)r / 8.0f, 0.5f, 1.0f - (float)r / 8.0f, 1);
        glClear(GL_COLOR_BUFFER_BIT); /* clear is scissored too */
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 60; i++) {
            float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
            rand_vertex_color(e);
            for (int k = 0; k < 3; k++)
                grid_vertex(e, cx, cy, 40);
        }
        glEnd();
    }
    glDisable(GL_SCISSOR_TEST);
}

void scene_color_mask(sgl_env *e)
{
    sgl_window_ortho(e);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    for (int m = 0; m < 16; m++) {
        glColorMask((m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 40; i++) {
            float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
            rand_vertex_color(e);
            for (int k = 0; k < 3; k++)
                grid_vertex(e, cx, cy, 30);
        }
        glEnd();
        /* masked clears of a strip */
        glEnable(GL_SCISSOR_TEST);
        glScissor(m * 16, 0, 16, 24);
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    glColorMask(1, 1, 1, 1);
}

/* colour-only, depth-only and stencil clears, scissored; the depth state is
 * made visible by drawing with GL_LESS afterwards, stencil by reading it */
void scene_clear_buffers(sgl_env *e)
{
    sgl_window_ortho(e);
    glClearColor(0.25f, 0.5f, 0.75f, 1);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 128, 256);
    glClearDepth(0.0); /* left half: nothing passes GL_LESS any more */
    glClear(GL_DEPTH_BUFFER_BIT);
    glScissor(64, 64, 128, 128);
    glClearColor(1, 0, 0, 1);
    glClearStencil(0x5A);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glScissor(160, 10, 50, 50);
    glClearStencil(0x1FF); /* masked to 8 bits */
    glClear(GL_STENCIL_BUFFER_BIT);
    glScissor(10, 200, 40, 40);
    glClearColor(0, 1, 0, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3ub(250, 250, 10);
    glRectf(20, 20, 236, 236);
    glDisable(GL_DEPTH_TEST);
    GLubyte *st = malloc((size_t)e->w * (size_t)e->h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, e->w, e->h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    sgl_blob(e, "stencil", SGL_ELEM_U8, e->w, e->h, 1, 0, st, (size_t)e->w * (size_t)e->h);
    free(st);
}
