/* Recording GL layer for the GLU tests (see record.h). */
#include "record.h"

#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))

rec_event *rec_events;
size_t rec_nevents;
static size_t rec_cap;
double rec_matrix[16];
rec_teximage *rec_tex;
size_t rec_ntex;
GLint rec_max_texture_size = 1024;
GLint rec_proxy_limit;
int rec_begin_depth_error;
static int in_begin;
static GLint unpack_row_length, unpack_skip_rows, unpack_skip_pixels, unpack_alignment = 4;
static GLint unpack_swap, unpack_lsb, unpack_image_height, unpack_skip_images;
static GLint pack_state[8];
static GLint proxy_w, proxy_h, proxy_d;

static void identity(double m[16])
{
    memset(m, 0, 16 * sizeof(double));
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

void rec_reset(void)
{
    free(rec_events);
    rec_events = NULL;
    rec_nevents = rec_cap = 0;
    for (size_t i = 0; i < rec_ntex; i++)
        free(rec_tex[i].pixels);
    free(rec_tex);
    rec_tex = NULL;
    rec_ntex = 0;
    identity(rec_matrix);
    in_begin = 0;
    rec_begin_depth_error = 0;
    unpack_row_length = unpack_skip_rows = unpack_skip_pixels = 0;
    unpack_alignment = 4;
    unpack_swap = unpack_lsb = unpack_image_height = unpack_skip_images = 0;
    memset(pack_state, 0, sizeof pack_state);
    rec_proxy_limit = 0;
    rec_max_texture_size = 1024;
}

static void push(int kind, GLenum prim, float a, float b, float c, float d)
{
    if (rec_nevents == rec_cap) {
        rec_cap = rec_cap ? rec_cap * 2 : 1024;
        rec_events = realloc(rec_events, rec_cap * sizeof *rec_events);
        if (!rec_events)
            abort();
    }
    rec_event *e = &rec_events[rec_nevents++];
    e->kind = kind;
    e->prim = prim;
    e->v[0] = a; e->v[1] = b; e->v[2] = c; e->v[3] = d;
}

EXPORT void glBegin(GLenum mode)
{
    if (in_begin)
        rec_begin_depth_error = 1;
    in_begin = 1;
    push(REC_BEGIN, mode, 0, 0, 0, 0);
}
EXPORT void glEnd(void)
{
    if (!in_begin)
        rec_begin_depth_error = 1;
    in_begin = 0;
    push(REC_END, 0, 0, 0, 0, 0);
}
EXPORT void glVertex2f(GLfloat x, GLfloat y) { push(REC_VERTEX, 0, x, y, 0, 1); }
EXPORT void glVertex2d(GLdouble x, GLdouble y) { push(REC_VERTEX, 0, (float)x, (float)y, 0, 1); }
EXPORT void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { push(REC_VERTEX, 0, x, y, z, 1); }
EXPORT void glVertex3d(GLdouble x, GLdouble y, GLdouble z) { push(REC_VERTEX, 0, (float)x, (float)y, (float)z, 1); }
EXPORT void glVertex3fv(const GLfloat *v) { push(REC_VERTEX, 0, v[0], v[1], v[2], 1); }
EXPORT void glVertex3dv(const GLdouble *v) { push(REC_VERTEX, 0, (float)v[0], (float)v[1], (float)v[2], 1); }
EXPORT void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { push(REC_NORMAL, 0, x, y, z, 0); }
EXPORT void glNormal3d(GLdouble x, GLdouble y, GLdouble z) { push(REC_NORMAL, 0, (float)x, (float)y, (float)z, 0); }
EXPORT void glNormal3fv(const GLfloat *v) { push(REC_NORMAL, 0, v[0], v[1], v[2], 0); }
EXPORT void glNormal3dv(const GLdouble *v) { push(REC_NORMAL, 0, (float)v[0], (float)v[1], (float)v[2], 0); }
EXPORT void glTexCoord2f(GLfloat s, GLfloat t) { push(REC_TEXCOORD, 0, s, t, 0, 1); }
EXPORT void glTexCoord2d(GLdouble s, GLdouble t) { push(REC_TEXCOORD, 0, (float)s, (float)t, 0, 1); }
EXPORT void glTexCoord2fv(const GLfloat *v) { push(REC_TEXCOORD, 0, v[0], v[1], 0, 1); }

/* ---- matrices: compose into rec_matrix in double ---- */
static void mult(const double b[16])
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += rec_matrix[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    memcpy(rec_matrix, r, sizeof r);
}
EXPORT void glLoadIdentity(void) { identity(rec_matrix); }
EXPORT void glMatrixMode(GLenum mode) { (void)mode; }
EXPORT void glMultMatrixd(const GLdouble *m) { mult(m); }
EXPORT void glMultMatrixf(const GLfloat *m)
{
    double d[16];
    for (int i = 0; i < 16; i++)
        d[i] = m[i];
    mult(d);
}
EXPORT void glLoadMatrixd(const GLdouble *m) { memcpy(rec_matrix, m, sizeof rec_matrix); }
EXPORT void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    double m[16];
    identity(m);
    m[12] = x; m[13] = y; m[14] = z;
    mult(m);
}
EXPORT void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { glTranslated(x, y, z); }
EXPORT void glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    double m[16];
    identity(m);
    m[0] = x; m[5] = y; m[10] = z;
    mult(m);
}
EXPORT void glScalef(GLfloat x, GLfloat y, GLfloat z) { glScaled(x, y, z); }
/* GL 2.1 §2.11.2 eq. for glOrtho. */
EXPORT void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    double m[16] = {0};
    m[0] = 2 / (r - l);
    m[5] = 2 / (t - b);
    m[10] = -2 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
    m[15] = 1;
    mult(m);
}

/* ---- state queries and pixel storage ---- */
EXPORT void glPixelStorei(GLenum p, GLint v)
{
    switch (p) {
    case GL_UNPACK_ROW_LENGTH: unpack_row_length = v; break;
    case GL_UNPACK_SKIP_ROWS: unpack_skip_rows = v; break;
    case GL_UNPACK_SKIP_PIXELS: unpack_skip_pixels = v; break;
    case GL_UNPACK_ALIGNMENT: unpack_alignment = v; break;
    case GL_UNPACK_SWAP_BYTES: unpack_swap = v; break;
    case GL_UNPACK_LSB_FIRST: unpack_lsb = v; break;
    case 0x806E /* GL_UNPACK_IMAGE_HEIGHT */: unpack_image_height = v; break;
    case 0x806D /* GL_UNPACK_SKIP_IMAGES */: unpack_skip_images = v; break;
    case GL_PACK_ROW_LENGTH: pack_state[0] = v; break;
    case GL_PACK_SKIP_ROWS: pack_state[1] = v; break;
    case GL_PACK_SKIP_PIXELS: pack_state[2] = v; break;
    case GL_PACK_ALIGNMENT: pack_state[3] = v; break;
    case GL_PACK_SWAP_BYTES: pack_state[4] = v; break;
    case GL_PACK_LSB_FIRST: pack_state[5] = v; break;
    default: break;
    }
}
EXPORT void glPixelStoref(GLenum p, GLfloat v) { glPixelStorei(p, (GLint)v); }
EXPORT void glGetIntegerv(GLenum p, GLint *v)
{
    switch (p) {
    case GL_MAX_TEXTURE_SIZE: *v = rec_max_texture_size; break;
    case 0x8073 /* GL_MAX_3D_TEXTURE_SIZE */: *v = 256; break;
    case GL_UNPACK_ROW_LENGTH: *v = unpack_row_length; break;
    case GL_UNPACK_SKIP_ROWS: *v = unpack_skip_rows; break;
    case GL_UNPACK_SKIP_PIXELS: *v = unpack_skip_pixels; break;
    case GL_UNPACK_ALIGNMENT: *v = unpack_alignment; break;
    case GL_UNPACK_SWAP_BYTES: *v = unpack_swap; break;
    case GL_UNPACK_LSB_FIRST: *v = unpack_lsb; break;
    case 0x806E: *v = unpack_image_height; break;
    case 0x806D: *v = unpack_skip_images; break;
    case GL_PACK_ROW_LENGTH: *v = pack_state[0]; break;
    case GL_PACK_SKIP_ROWS: *v = pack_state[1]; break;
    case GL_PACK_SKIP_PIXELS: *v = pack_state[2]; break;
    case GL_PACK_ALIGNMENT: *v = pack_state[3] ? pack_state[3] : 4; break;
    case GL_PACK_SWAP_BYTES: *v = pack_state[4]; break;
    case GL_PACK_LSB_FIRST: *v = pack_state[5]; break;
    default: *v = 0; break;
    }
}
EXPORT void glGetBooleanv(GLenum p, GLboolean *v)
{
    GLint i;
    glGetIntegerv(p, &i);
    *v = i != 0;
}
EXPORT GLenum glGetError(void) { return GL_NO_ERROR; }
EXPORT const GLubyte *glGetString(GLenum name)
{
    switch (name) {
    case GL_VERSION: return (const GLubyte *)"2.1 record";
    case GL_EXTENSIONS: return (const GLubyte *)"";
    case GL_VENDOR: return (const GLubyte *)"softgl tests";
    case GL_RENDERER: return (const GLubyte *)"record";
    default: return NULL;
    }
}

size_t rec_pixel_size(GLenum format, GLenum type)
{
    size_t comps;
    switch (format) {
    case GL_RGBA: case GL_BGRA: comps = 4; break;
    case GL_RGB: case GL_BGR: comps = 3; break;
    case GL_LUMINANCE_ALPHA: comps = 2; break;
    case GL_LUMINANCE: case GL_ALPHA: case GL_RED: case GL_GREEN: case GL_BLUE:
    case GL_INTENSITY: case GL_DEPTH_COMPONENT: case GL_COLOR_INDEX: comps = 1; break;
    default: return 0;
    }
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return comps;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return comps * 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return comps * 4;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 0;
    }
}

size_t rec_element_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT:
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 1;
    }
}

static void store_image(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h,
                        GLsizei d, GLint border, GLenum format, GLenum type,
                        const void *pixels)
{
    if (target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D ||
        target == 0x8070 /* GL_PROXY_TEXTURE_3D */) {
        GLint lim = rec_proxy_limit > 0 ? rec_proxy_limit : rec_max_texture_size;
        int ok = w <= lim && h <= lim && d <= lim;
        proxy_w = ok ? w : 0;
        proxy_h = ok ? h : 0;
        proxy_d = ok ? d : 0;
        return;
    }
    rec_tex = realloc(rec_tex, (rec_ntex + 1) * sizeof *rec_tex);
    if (!rec_tex)
        abort();
    rec_teximage *t = &rec_tex[rec_ntex++];
    t->target = target; t->level = level; t->internalformat = ifmt; t->border = border;
    t->w = w; t->h = h; t->d = d; t->format = format; t->type = type;
    size_t bpp = rec_pixel_size(format, type);
    size_t row = (size_t)w * bpp;
    t->size = row * (size_t)h * (size_t)d;
    t->pixels = malloc(t->size ? t->size : 1);
    if (!t->pixels)
        abort();
    if (!pixels || !bpp) {
        memset(t->pixels, 0, t->size);
        return;
    }
    size_t rl = unpack_row_length > 0 ? (size_t)unpack_row_length : (size_t)w;
    size_t stride = rl * bpp;
    size_t a = (size_t)unpack_alignment;
    if (bpp < a)
        stride = (stride + a - 1) / a * a;
    size_t ih = unpack_image_height > 0 ? (size_t)unpack_image_height : (size_t)h;
    const unsigned char *src = pixels;
    for (GLsizei z = 0; z < d; z++)
        for (GLsizei y = 0; y < h; y++)
            memcpy(t->pixels + ((size_t)z * h + y) * row,
                   src + ((size_t)z + unpack_skip_images) * ih * stride +
                   ((size_t)y + unpack_skip_rows) * stride + (size_t)unpack_skip_pixels * bpp,
                   row);
    /* GL_UNPACK_SWAP_BYTES swaps each element (GL 2.1 §3.6.4): the whole
     * word for packed types, each component otherwise. */
    size_t es = rec_element_size(type);
    if (unpack_swap && es > 1)
        for (size_t i = 0; i + es <= t->size; i += es)
            for (size_t k = 0; k < es / 2; k++) {
                unsigned char c = t->pixels[i + k];
                t->pixels[i + k] = t->pixels[i + es - 1 - k];
                t->pixels[i + es - 1 - k] = c;
            }
}

EXPORT void glTexImage1D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLint border,
                         GLenum format, GLenum type, const void *pixels)
{
    store_image(target, level, ifmt, w, 1, 1, border, format, type, pixels);
}
EXPORT void glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h,
                         GLint border, GLenum format, GLenum type, const void *pixels)
{
    store_image(target, level, ifmt, w, h, 1, border, format, type, pixels);
}
EXPORT void glTexImage3D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h,
                         GLsizei d, GLint border, GLenum format, GLenum type, const void *pixels)
{
    store_image(target, level, ifmt, w, h, d, border, format, type, pixels);
}
EXPORT void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum p, GLint *v)
{
    (void)target; (void)level;
    switch (p) {
    case GL_TEXTURE_WIDTH: *v = proxy_w; break;
    case GL_TEXTURE_HEIGHT: *v = proxy_h; break;
    case 0x8071 /* GL_TEXTURE_DEPTH */: *v = proxy_d; break;
    default: *v = 0; break;
    }
}
EXPORT void glTexParameteri(GLenum t, GLenum p, GLint v) { (void)t; (void)p; (void)v; }

static const char *prim_name(GLenum p)
{
    switch (p) {
    case GL_POINTS: return "POINTS";
    case GL_LINES: return "LINES";
    case GL_LINE_LOOP: return "LINE_LOOP";
    case GL_LINE_STRIP: return "LINE_STRIP";
    case GL_TRIANGLES: return "TRIANGLES";
    case GL_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case GL_TRIANGLE_FAN: return "TRIANGLE_FAN";
    case GL_QUADS: return "QUADS";
    case GL_QUAD_STRIP: return "QUAD_STRIP";
    case GL_POLYGON: return "POLYGON";
    default: return "?";
    }
}

/* %a prints floats exactly so that two streams compare bit for bit. */
void rec_dump_events(FILE *f)
{
    for (size_t i = 0; i < rec_nevents; i++) {
        const rec_event *e = &rec_events[i];
        switch (e->kind) {
        case REC_BEGIN: fprintf(f, "B %s\n", prim_name(e->prim)); break;
        case REC_END: fprintf(f, "E\n"); break;
        case REC_VERTEX: fprintf(f, "V %a %a %a\n", e->v[0], e->v[1], e->v[2]); break;
        case REC_NORMAL: fprintf(f, "N %a %a %a\n", e->v[0], e->v[1], e->v[2]); break;
        case REC_TEXCOORD: fprintf(f, "T %a %a\n", e->v[0], e->v[1]); break;
        }
    }
}

void rec_dump_matrix(FILE *f)
{
    for (int i = 0; i < 16; i++)
        fprintf(f, "%.17g%c", rec_matrix[i], i == 15 ? '\n' : ' ');
}
