/* OSMesa buffer formats, OSMesa queries and glReadPixels.
 *
 * The format scenes draw only exactly-defined content (clears, glRect and
 * window-grid triangles with 8-bit colours), so the buffer must equal
 * Mesa's in every format; a format Mesa refuses (OSMESA_BGR in Mesa 22,
 * RGB_565 with GL_UNSIGNED_BYTE) is compared through OSMesaMakeCurrent's
 * result, which sgl_scene records before calling the scene. */
#include "scene.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void exact_content(sgl_env *e)
{
    sgl_window_ortho(e);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const float w = (float)e->w, h = (float)e->h;
    for (int i = 0; i < 120; i++) {
        GLubyte c[4];
        sgl_rand_color_ub(e, c);
        c[3] = (GLubyte)sgl_rng_u(&e->rng, 256);
        glColor4ubv(c);
        float z = -1.0f + (float)(2 * sgl_rng_u(&e->rng, 8) + 1) / 8.0f;
        float cx = sgl_grid(e, 0, w), cy = sgl_grid(e, 0, h);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++) {
            float x = cx + sgl_grid(e, -20, 20), y = cy + sgl_grid(e, -20, 20);
            glVertex3f(x < 0 ? 0 : x > w ? w : x, y < 0 ? 0 : y > h ? h : y, z);
        }
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    /* float colours: the float -> fixed conversion of each format */
    static const float fc[6][4] = { { 0.3f, 0.7f, 0.1f, 1 }, { 1, 1, 1, 0 }, { 0.5f, 0.5f, 0.5f, 0.5f },
                                    { 0.03f, 0.97f, 0.49f, 0.51f }, { 1.5f, -0.5f, 0.25f, 2 }, { 0.1f, 0.2f, 0.9f, 0.33f } };
    for (int i = 0; i < 6; i++) {
        glColor4fv(fc[i]);
        glRectf(4.0f + 20.0f * (float)i, 4, 20.0f + 20.0f * (float)i, 20);
    }
    /* an asymmetric marker, so a flipped or shifted buffer cannot pass */
    glColor3ub(255, 0, 0);
    glRecti(0, 0, 3, 1);
    glColor3ub(0, 255, 0);
    glRecti(e->w - 1, e->h - 5, e->w, e->h);
}

static void add_readback_rgba(sgl_env *e)
{
    GLubyte *px = malloc((size_t)e->w * (size_t)e->h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, e->w, e->h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sgl_image(e, "readpixels_rgba", e->w, e->h, px);
    free(px);
}

void scene_fmt_content(sgl_env *e)
{
    exact_content(e);
    add_readback_rgba(e);
    if (e->type == GL_FLOAT) {
        glFinish(); /* the application buffer holds the image only after a flush */
        /* the raw floats too: within half an 8-bit step */
        sgl_blob(e, "raw_float_buffer", SGL_ELEM_F32, e->w * 4, e->h, 1, 0.5 / 255.0, e->buf,
                 (size_t)e->w * (size_t)e->h * 16);
    }
}

void scene_fmt_smooth(sgl_env *e)
{
    sgl_window_ortho(e);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 300; i++) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        for (int k = 0; k < 3; k++) {
            GLubyte c[4];
            sgl_rand_color_ub(e, c);
            glColor4ubv(c);
            float x = cx + sgl_grid(e, -25, 25), y = cy + sgl_grid(e, -25, 25);
            glVertex2f(x < 0 ? 0 : x > (float)e->w ? (float)e->w : x, y < 0 ? 0 : y > (float)e->h ? (float)e->h : y);
        }
    }
    glEnd();
}

/* OSMESA_Y_UP = 0: row 0 of the buffer is the top of the image */
void scene_fmt_y_down(sgl_env *e)
{
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    e->y_up = 0;
    exact_content(e);
    add_readback_rgba(e);
}

/* OSMESA_ROW_LENGTH wider than the image: the padding must stay untouched */
void scene_fmt_row_length(sgl_env *e)
{
    const int rl = e->w + 37;
    OSMesaPixelStore(OSMESA_ROW_LENGTH, rl);
    e->row_length = rl;
    exact_content(e);
    glFinish();
    add_readback_rgba(e);
    const size_t pad = (size_t)(rl - e->w) * 4;
    unsigned char *p = malloc(pad * (size_t)e->h);
    for (int y = 0; y < e->h; y++)
        memcpy(p + (size_t)y * pad, (unsigned char *)e->buf + ((size_t)y * (size_t)rl + (size_t)e->w) * 4, pad);
    sgl_blob(e, "row_padding", SGL_ELEM_U8, (int)pad, e->h, 1, 0, p, pad * (size_t)e->h);
    free(p);
}

void scene_osmesa_queries(sgl_env *e)
{
    static const struct { GLint pname; const char *name; } q[] = {
        { OSMESA_WIDTH, "OSMESA_WIDTH" }, { OSMESA_HEIGHT, "OSMESA_HEIGHT" },
        { OSMESA_FORMAT, "OSMESA_FORMAT" }, { OSMESA_TYPE, "OSMESA_TYPE" },
        { OSMESA_ROW_LENGTH, "OSMESA_ROW_LENGTH" }, { OSMESA_Y_UP, "OSMESA_Y_UP" },
    };
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLint v = -12345;
        OSMesaGetIntegerv(q[i].pname, &v);
        sgl_info(e, q[i].name, v);
    }
    GLint w = 0, h = 0, fmt = 0;
    void *cb = NULL;
    GLboolean ok = OSMesaGetColorBuffer(OSMesaGetCurrentContext(), &w, &h, &fmt, &cb);
    sgl_info(e, "GetColorBuffer_ok", ok);
    sgl_info(e, "GetColorBuffer_w", w);
    sgl_info(e, "GetColorBuffer_h", h);
    sgl_info(e, "GetColorBuffer_format", fmt);
    sgl_info(e, "GetColorBuffer_is_app_buffer", cb == e->buf);
    GLint dw = 0, dh = 0, dbpv = 0;
    void *db = NULL;
    ok = OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &dw, &dh, &dbpv, &db);
    sgl_info(e, "GetDepthBuffer_ok", ok);
    sgl_info(e, "GetDepthBuffer_w", dw);
    sgl_info(e, "GetDepthBuffer_h", dh);
    sgl_info(e, "GetDepthBuffer_nonnull", db != NULL);
    sgl_info(e, "current_context_nonnull", OSMesaGetCurrentContext() != NULL);
    sgl_info(e, "GetProcAddress_glBegin", OSMesaGetProcAddress("glBegin") != NULL);
    sgl_info(e, "GetProcAddress_glDrawRangeElements", OSMesaGetProcAddress("glDrawRangeElements") != NULL);
    /* not compared: OSMesaGetProcAddress of an unknown name. Mesa 22 returns a
     * non-NULL stub, issue 2 asks softgl for NULL. */
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp); /* initial viewport = the buffer size */
    sgl_blob(e, "initial_viewport", SGL_ELEM_I32, 4, 1, 1, 0, vp, sizeof vp);
    GLint bits[6];
    glGetIntegerv(GL_RED_BITS, &bits[0]);
    glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_BLUE_BITS, &bits[2]);
    glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
    glGetIntegerv(GL_DEPTH_BITS, &bits[4]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[5]);
    sgl_blob(e, "rgbads_bits", SGL_ELEM_I32, 6, 1, 1, 0, bits, sizeof bits);
    /* OSMESA_Y_UP changes are reported back */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    sgl_info(e, "Y_UP_after_set_0", v);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    exact_content(e);
}

/* ---- glReadPixels ---- */

typedef struct { GLenum format, type; int elem; const char *name; } rp_fmt;
typedef struct { int align, row_length, skip_pixels, skip_rows; } rp_pack;

enum { RP_BUF = 96 * 1024 };

static void readback_set(sgl_env *e, const rp_fmt *f, int nf, const char *prefix)
{
    static const rp_pack packs[] = { { 4, 0, 0, 0 }, { 1, 0, 0, 0 }, { 2, 0, 0, 0 }, { 8, 0, 0, 0 },
                                     { 1, 101, 3, 2 }, { 8, 99, 1, 5 } };
    static const int rects[2][4] = { { 0, 0, 128, 128 }, { 5, 7, 37, 23 } };
    unsigned char *buf = malloc(RP_BUF);
    for (int i = 0; i < nf; i++)
        for (unsigned p = 0; p < sizeof packs / sizeof packs[0]; p++)
            for (int r = 0; r < 2; r++) {
                if (r == 0 && p != 0)
                    continue; /* full frame once, the rest on the odd sub-rectangle */
                memset(buf, 0xCD, RP_BUF);
                glPixelStorei(GL_PACK_ALIGNMENT, packs[p].align);
                glPixelStorei(GL_PACK_ROW_LENGTH, packs[p].row_length);
                glPixelStorei(GL_PACK_SKIP_PIXELS, packs[p].skip_pixels);
                glPixelStorei(GL_PACK_SKIP_ROWS, packs[p].skip_rows);
                const int *rc = rects[r];
                int wbytes = rc[2] * 16;
                if (r == 0 && wbytes * rc[3] > RP_BUF) {
                    /* the full frame in float RGBA does not fit: read half */
                    glReadPixels(rc[0], rc[1], rc[2], RP_BUF / wbytes - 1, f[i].format, f[i].type, buf);
                } else {
                    glReadPixels(rc[0], rc[1], rc[2], rc[3], f[i].format, f[i].type, buf);
                }
                char name[48];
                snprintf(name, sizeof name, "%s%s_p%u_r%d_err", prefix, f[i].name, p, r);
                sgl_check_error(e, name);
                snprintf(name, sizeof name, "%s%s_p%u_r%d", prefix, f[i].name, p, r);
                int esz = f[i].elem == SGL_ELEM_F32 ? 4 : f[i].elem == SGL_ELEM_U16 ? 2 : f[i].elem == SGL_ELEM_U32 ? 4 : 1;
                double tol = f[i].elem == SGL_ELEM_F32 ? 1e-6 : 0;
                sgl_blob(e, name, f[i].elem, RP_BUF / esz, 1, 1, tol, buf, RP_BUF);
            }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    free(buf);
}

void scene_readpixels_color(sgl_env *e)
{
    static const rp_fmt f[] = {
        { GL_RGBA, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "rgba_ub" },
        { GL_RGB, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "rgb_ub" },
        { GL_BGRA, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "bgra_ub" },
        { GL_RGBA, GL_FLOAT, SGL_ELEM_F32, "rgba_f" },
        { GL_RGB, GL_FLOAT, SGL_ELEM_F32, "rgb_f" },
    };
    exact_content(e);
    readback_set(e, f, (int)(sizeof f / sizeof f[0]), "");
}

void scene_readpixels_color_extra(sgl_env *e)
{
    static const rp_fmt f[] = {
        { GL_BGR, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "bgr_ub" },
        { GL_RED, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "red_ub" },
        { GL_ALPHA, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "alpha_ub" },
        { GL_LUMINANCE, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "lum_ub" },
        { GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, SGL_ELEM_U8, "la_ub" },
        { GL_RGBA, GL_UNSIGNED_SHORT, SGL_ELEM_U16, "rgba_us" },
        { GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, SGL_ELEM_U8, "rgba_8888" },
        { GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, SGL_ELEM_U8, "bgra_8888rev" },
        { GL_RGB, GL_UNSIGNED_SHORT_5_6_5, SGL_ELEM_U16, "rgb_565" },
    };
    exact_content(e);
    readback_set(e, f, (int)(sizeof f / sizeof f[0]), "");
}

static void depth_content(sgl_env *e)
{
    exact_content(e);
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 60, 30, 30);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glScissor(100, 10, 20, 20);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

void scene_readpixels_depth(sgl_env *e)
{
    depth_content(e);
    const size_t n = (size_t)e->w * (size_t)e->h;
    GLfloat *df = malloc(n * 4);
    glReadPixels(0, 0, e->w, e->h, GL_DEPTH_COMPONENT, GL_FLOAT, df);
    sgl_blob(e, "depth_float", SGL_ELEM_F32, e->w, e->h, 1, 4.0 / 16777215.0, df, n * 4);
    GLuint *du = malloc(n * 4);
    glReadPixels(0, 0, e->w, e->h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, du);
    /* 4 units of a 24-bit buffer, scaled to 32 bits */
    sgl_blob(e, "depth_uint", SGL_ELEM_U32, e->w, e->h, 1, 4.0 * 257.0, du, n * 4);
    GLushort *ds = malloc(n * 2);
    glReadPixels(0, 0, e->w, e->h, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, ds);
    sgl_blob(e, "depth_ushort", SGL_ELEM_U16, e->w, e->h, 1, 1, ds, n * 2);
    GLubyte *db = malloc(n + 64);
    memset(db, 0xCD, n + 64);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(3, 5, 61, 17, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, db);
    sgl_blob(e, "depth_ubyte_subrect", SGL_ELEM_U8, (int)n + 64, 1, 1, 1, db, n + 64);
    sgl_check_error(e, "depth_readback_err");
    free(df);
    free(du);
    free(ds);
    free(db);
}

void scene_readpixels_stencil(sgl_env *e)
{
    exact_content(e);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (int i = 1; i < 12; i++) {
        glScissor(i * 9, i * 7, 40, 30);
        glClearStencil(i * 23);
        glClear(GL_STENCIL_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    const size_t n = (size_t)e->w * (size_t)e->h;
    GLubyte *sb = malloc(n);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, e->w, e->h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sb);
    sgl_blob(e, "stencil_ubyte", SGL_ELEM_U8, e->w, e->h, 1, 0, sb, n);
    GLuint *su = malloc(n * 4);
    glReadPixels(0, 0, e->w, e->h, GL_STENCIL_INDEX, GL_UNSIGNED_INT, su);
    sgl_blob(e, "stencil_uint", SGL_ELEM_U32, e->w, e->h, 1, 0, su, n * 4);
    GLfloat *sf = malloc(n * 4);
    glReadPixels(0, 0, e->w, e->h, GL_STENCIL_INDEX, GL_FLOAT, sf);
    sgl_blob(e, "stencil_float", SGL_ELEM_F32, e->w, e->h, 1, 0, sf, n * 4);
    sgl_check_error(e, "stencil_readback_err");
    free(sb);
    free(su);
    free(sf);
}
