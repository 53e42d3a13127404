/* sgl_fuzz_api: a seeded random sequence of valid and invalid GL 1.x calls,
 * logging one line per call with what glGetError() returned, plus periodic
 * snapshots of queryable state. Run on softgl and on Mesa, the logs must be
 * identical (same errors, and "an erroneous call changes nothing else").
 *
 *   sgl_fuzz_api <seed> <ncalls> <logfile>
 *
 * Like sgl_scene, it is linked by soname with no rpath: LD_LIBRARY_PATH
 * chooses the implementation, and the mapped library is logged first.
 * The calls are chosen so that a correct implementation cannot crash
 * (pointers always reference big enough buffers); under ASan/UBSan any
 * memory error inside the library therefore is a library bug. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sgl_maps.h"
#include "sgl_ref.h"

static FILE *logf_;
static sgl_rng rng;
static int in_begin;  /* what a correct GL believes: between glBegin/glEnd */
static int quiet;     /* inside begin/end, glGetError itself is an error: only
                         check after some calls there */
static long callno;

static const char *err_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "NO_ERROR";
    case GL_INVALID_ENUM: return "INVALID_ENUM";
    case GL_INVALID_VALUE: return "INVALID_VALUE";
    case GL_INVALID_OPERATION: return "INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    default: return "UNKNOWN_ERROR";
    }
}

static uint32_t R(uint32_t n) { return sgl_rng_u(&rng, n); }
static float RF(float lo, float hi) { return sgl_rng_range(&rng, lo, hi); }

/* log the call text, then (unless quiet) drain one glGetError */
#define LOGCALL(...)                                                      \
    do {                                                                  \
        fprintf(logf_, "%05ld ", callno++);                               \
        fprintf(logf_, __VA_ARGS__);                                      \
        if (!quiet)                                                       \
            fprintf(logf_, " -> %s\n", err_name(glGetError()));           \
        else                                                              \
            fprintf(logf_, "\n");                                         \
    } while (0)

/* ---- enum pools: mostly valid, some invalid ---- */
static GLenum caps[] = {
    GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT7,
    GL_NORMALIZE, GL_COLOR_MATERIAL, GL_FOG, GL_CLIP_PLANE0, GL_CLIP_PLANE5, GL_LINE_STIPPLE,
    GL_POLYGON_OFFSET_FILL, GL_DITHER, GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST,
    /* invalid */
    GL_LIGHT0 + 8, 0 /* patched: GL_CLIP_PLANE0 + GL_MAX_CLIP_PLANES */, GL_TRIANGLES, 0x1234, GL_FRONT, 0,
};
#define CAP_CLIP_MAX_SLOT 19
/* GL_MAX_CLIP_PLANES is implementation-dependent (>= 6; Mesa has 8): the
 * first invalid plane is computed at run time and logged by name, so
 * implementations with a different legal maximum still produce equal logs */
static GLenum clip_plane_max;

static const char *enum_str(GLenum e)
{
    static char buf[8][24];
    static int k;
    k = (k + 1) & 7;
    if (e == clip_plane_max)
        return "CLIP_PLANE_MAX";
    snprintf(buf[k], sizeof buf[k], "0x%04x", e);
    return buf[k];
}
static const GLenum prims[] = { GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                                GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON,
                                /* invalid (10..14 are GL 3.2 adjacency/patch
                                 * modes, which Mesa's compat context accepts) */
                                0x000F, 0x1D00, GL_FRONT };
static const GLenum matrix_modes[] = { GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_MODELVIEW,
                                       /* invalid */ 0x1800 /* GL_COLOR without ARB_imaging */, GL_LINES, 0x1703 };
static const GLenum depth_funcs[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL,
                                      GL_GEQUAL, GL_ALWAYS, /* invalid */ GL_NEVER - 1, GL_ALWAYS + 1 };
static const GLenum faces[] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, /* invalid */ GL_LEFT, GL_CCW, 0 };
static const GLenum poly_modes[] = { GL_POINT, GL_LINE, GL_FILL, /* invalid */ GL_POINTS, GL_FILL + 1 };
static const GLenum get_pnames[] = {
    GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH,
    GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_LIGHTS, GL_VIEWPORT, GL_DEPTH_FUNC,
    GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_SHADE_MODEL, GL_POLYGON_MODE, GL_SCISSOR_BOX, GL_COLOR_WRITEMASK,
    GL_DEPTH_WRITEMASK, GL_DEPTH_RANGE, GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE, GL_STENCIL_CLEAR_VALUE,
    GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_POINT_SIZE, GL_LINE_WIDTH, GL_LINE_STIPPLE_PATTERN,
    GL_LINE_STIPPLE_REPEAT, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_FOG_MODE, GL_FOG_DENSITY,
    GL_FOG_START, GL_FOG_END, GL_FOG_COLOR, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_LOCAL_VIEWER, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER,
    GL_DEPTH_TEST, GL_CULL_FACE, GL_LIGHTING, GL_EDGE_FLAG, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX,
    /* invalid */ 0x1234, GL_TRIANGLES, GL_LIGHT0 + 8,
};

#define NELEM(arr) ((uint32_t)(sizeof arr / sizeof arr[0]))
#define PICK(arr) (arr[R(NELEM(arr))])
/* The spec leaves open which error a call with two different faults
 * raises, so every generated call has at most one kind of fault:
 * PICK_VALID takes from the leading `nvalid` entries only. */
#define PICK_VALID(arr, nvalid) (arr[R(nvalid)])

/* How a state value is logged, so that the comparer (refcmp.cpp,
 * lines_agree) knows what may differ between implementations:
 *   e:0x1d00  an enum (GL_SHADE_MODEL, GL_FRONT_FACE...)   exact
 *   i:5       an integer (stack depths, viewport...)         exact
 *   b:1       a boolean (write masks, enables...)            exact
 *   f:0.5     a float (matrices, colours, sizes...)          within a tolerance
 * The kind is that of the state variable (GL 2.1 tables 6.5-6.36), not of
 * the query: glGetFloatv of an enum or integer state must return that
 * integer converted exactly (GL 2.1 6.1.2), so it is logged and compared as
 * the integer; a non-integral value there is logged with a '?' and fails.
 * glGetIntegerv of float state rounds, or for colours, normals and depth
 * values maps [-1,1] linearly to the integer range (6.1.2): still a float
 * quantity, compared with the float tolerance. */
enum vkind { VK_FLOAT, VK_INT, VK_ENUM, VK_BOOL };

static enum vkind kind_of(GLenum pname)
{
    switch (pname) {
    case GL_MATRIX_MODE: case GL_DEPTH_FUNC: case GL_CULL_FACE_MODE: case GL_FRONT_FACE:
    case GL_SHADE_MODEL: case GL_POLYGON_MODE: case GL_FOG_MODE: case GL_COLOR_MATERIAL_FACE:
    case GL_COLOR_MATERIAL_PARAMETER:
        return VK_ENUM;
    case GL_COLOR_WRITEMASK: case GL_DEPTH_WRITEMASK: case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_DEPTH_TEST: case GL_CULL_FACE: case GL_LIGHTING:
    case GL_EDGE_FLAG:
        return VK_BOOL;
    case GL_DEPTH_RANGE: case GL_COLOR_CLEAR_VALUE: case GL_DEPTH_CLEAR_VALUE: case GL_CURRENT_COLOR:
    case GL_CURRENT_NORMAL: case GL_POINT_SIZE: case GL_LINE_WIDTH: case GL_FOG_DENSITY:
    case GL_FOG_START: case GL_FOG_END: case GL_FOG_COLOR: case GL_LIGHT_MODEL_AMBIENT:
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX:
        return VK_FLOAT;
    default:
        /* stack depths, limits, viewport, scissor box, stencil clear value,
         * stipple, pack parameters; and the invalid pnames, whose -777
         * sentinel must come back untouched */
        return VK_INT;
    }
}

static const char vk_tag[] = { 'f', 'i', 'e', 'b' };

static void print_float(float x)
{
    if (fabsf(x) < 5e-4f)
        x = 0; /* no "-0" vs "0" or 1e-9 vs -3e-8 noise */
    fprintf(logf_, "f:%.7g", x);
}

/* an exact kind read through glGetFloatv */
static void print_exact_f(enum vkind k, float x)
{
    if (x != floorf(x) || fabsf(x) > 2147483520.0f) {
        fprintf(logf_, "%c?%.9g", vk_tag[k], x); /* not an integer: never agrees */
        return;
    }
    long v = (long)x;
    if (k == VK_ENUM && v >= 0)
        fprintf(logf_, "e:0x%04lx", v);
    else
        fprintf(logf_, "%c:%ld", vk_tag[k], v);
}

static void print_exact_i(enum vkind k, GLint v)
{
    if (k == VK_ENUM && v >= 0)
        fprintf(logf_, "e:0x%04x", (unsigned)v);
    else
        fprintf(logf_, "%c:%d", vk_tag[k], v);
}

static int n_values(GLenum pname)
{
    switch (pname) {
    case GL_VIEWPORT: case GL_SCISSOR_BOX: case GL_COLOR_WRITEMASK: case GL_COLOR_CLEAR_VALUE:
    case GL_CURRENT_COLOR: case GL_FOG_COLOR: case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_CURRENT_NORMAL: return 3;
    case GL_POLYGON_MODE: case GL_DEPTH_RANGE: return 2;
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX: return 16;
    default: return 1;
    }
}

static void do_get(GLenum pname, int as_float)
{
    GLfloat f[16];
    GLint iv[16];
    for (int i = 0; i < 16; i++) {
        f[i] = -777.0f;
        iv[i] = -777;
    }
    int n = n_values(pname);
    /* matrices through glGetIntegerv: Mesa returns values that are neither
     * rounded nor mapped, so only their float form is compared */
    if (pname == GL_MODELVIEW_MATRIX || pname == GL_PROJECTION_MATRIX)
        as_float = 1;
    if (as_float)
        glGetFloatv(pname, f);
    else
        glGetIntegerv(pname, iv);
    GLenum err = quiet ? GL_NO_ERROR : glGetError();
    enum vkind k = kind_of(pname);
    /* an invalid pname leaves the -777 sentinels: exact either way */
    if (err != GL_NO_ERROR)
        k = VK_INT;
    fprintf(logf_, "%05ld glGet%sv(0x%04x) = ", callno++, as_float ? "Float" : "Integer", pname);
    for (int i = 0; i < n; i++) {
        if (i)
            fputc(',', logf_);
        if (k == VK_FLOAT)
            print_float(as_float ? f[i] : (float)iv[i]);
        else if (as_float)
            print_exact_f(k, f[i]);
        else
            print_exact_i(k, iv[i]);
    }
    if (!quiet)
        fprintf(logf_, " -> %s\n", err_name(err));
    else
        fprintf(logf_, "\n");
}

static void snapshot(void)
{
    static const GLenum s[] = { GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH,
                                GL_TEXTURE_STACK_DEPTH, GL_VIEWPORT, GL_DEPTH_FUNC, GL_CULL_FACE_MODE,
                                GL_FRONT_FACE, GL_SHADE_MODEL, GL_POLYGON_MODE, GL_SCISSOR_BOX,
                                GL_CURRENT_COLOR, GL_POINT_SIZE, GL_LINE_WIDTH, GL_MODELVIEW_MATRIX,
                                GL_PROJECTION_MATRIX, GL_DEPTH_RANGE };
    fprintf(logf_, "----- snapshot\n");
    for (unsigned i = 0; i < sizeof s / sizeof s[0]; i++)
        do_get(s[i], 1);
    for (unsigned i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        GLboolean b = glIsEnabled(caps[i]);
        fprintf(logf_, "%05ld glIsEnabled(%s) = %d -> %s\n", callno++, enum_str(caps[i]), b, err_name(glGetError()));
    }
}

static float vbuf[1024 * 4];
static GLubyte cbuf[1024 * 4];

/* calls that are legal between glBegin and glEnd */
static void call_in_begin_legal(void)
{
    switch (R(9)) {
    case 0: { float x = RF(-1, 1), y = RF(-1, 1); glVertex2f(x, y); LOGCALL("glVertex2f(%.3f,%.3f)", x, y); } break;
    case 1: { float v[3] = { RF(-1, 1), RF(-1, 1), RF(-1, 1) }; glVertex3fv(v); LOGCALL("glVertex3fv(%.3f,%.3f,%.3f)", v[0], v[1], v[2]); } break;
    case 2: { GLint v[4] = { (GLint)R(9) - 4, (GLint)R(9) - 4, 0, 1 + (GLint)R(3) }; glVertex4iv(v); LOGCALL("glVertex4iv(%d,%d,%d,%d)", v[0], v[1], v[2], v[3]); } break;
    case 3: { GLubyte r = (GLubyte)R(256), g = (GLubyte)R(256), b = (GLubyte)R(256); glColor3ub(r, g, b); LOGCALL("glColor3ub(%u,%u,%u)", r, g, b); } break;
    case 4: { float r = RF(-0.5f, 1.5f); glColor4f(r, 0.5f, 1 - r, 1); LOGCALL("glColor4f(%.3f,0.5,%.3f,1)", r, 1 - r); } break;
    case 5: { GLshort v[3] = { (GLshort)(R(65536) - 32768), (GLshort)R(100), -3 }; glColor3sv(v); LOGCALL("glColor3sv(%d,%d,%d)", v[0], v[1], v[2]); } break;
    case 6: { float n = RF(-1, 1); glNormal3f(n, 1, 0); LOGCALL("glNormal3f(%.3f,1,0)", n); } break;
    case 7: { int f = (int)R(2); glEdgeFlag((GLboolean)f); LOGCALL("glEdgeFlag(%d)", f); } break;
    default: { float t = RF(0, 1); glTexCoord2f(t, 1 - t); LOGCALL("glTexCoord2f(%.3f,%.3f)", t, 1 - t); } break;
    }
}

/* everything else: valid and invalid calls; between glBegin/glEnd these
 * must all raise INVALID_OPERATION and do nothing */
static unsigned char skip_case[64];
static int trace; /* SGL_FUZZ_TRACE=1: call kinds to stderr before each call */

static void call_general(void)
{
    uint32_t c = R(46);
    if (skip_case[c])
        return;
    if (trace)
        fprintf(stderr, "call %ld kind %u\n", callno, c);
    switch (c) {
    case 0: { GLenum m = PICK(prims); glBegin(m); LOGCALL("glBegin(0x%04x)", m);
              if (!in_begin && m <= GL_POLYGON) { in_begin = 1; } } break;
    case 1: glEnd(); LOGCALL("glEnd()"); in_begin = 0; break;
    case 2: { GLenum c = PICK(caps); glEnable(c); LOGCALL("glEnable(%s)", enum_str(c)); } break;
    case 3: { GLenum c = PICK(caps); glDisable(c); LOGCALL("glDisable(%s)", enum_str(c)); } break;
    case 4: { GLenum m = PICK(matrix_modes); glMatrixMode(m); LOGCALL("glMatrixMode(0x%04x)", m); } break;
    case 5: case 6: {
        /* keep projection/texture stacks within the spec minimum of 2 so
         * implementations with different (legal) depths still agree;
         * the modelview stack is pushed to its mandated 32 and beyond */
        GLint mode = 0, depth = 0;
        glGetIntegerv(GL_MATRIX_MODE, &mode);
        glGetIntegerv(mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                      : mode == GL_TEXTURE ? GL_TEXTURE_STACK_DEPTH : GL_MODELVIEW_STACK_DEPTH, &depth);
        glGetError();
        if (in_begin || mode == GL_MODELVIEW || depth < 2) {
            glPushMatrix();
            LOGCALL("glPushMatrix()");
        } else {
            glPopMatrix();
            LOGCALL("glPopMatrix()");
        }
    } break;
    case 7: case 8: glPopMatrix(); LOGCALL("glPopMatrix()"); break;
    case 9: glLoadIdentity(); LOGCALL("glLoadIdentity()"); break;
    case 10: { float a = RF(-180, 180), x = RF(-1, 1), y = RF(-1, 1), z = RF(-1, 1);
               if (R(8) == 0) x = y = z = 0; /* zero axis */
               glRotatef(a, x, y, z); LOGCALL("glRotatef(%.3f,%.3f,%.3f,%.3f)", a, x, y, z); } break;
    case 11: { float x = RF(-2, 2), y = RF(-2, 2), z = RF(-2, 2); glTranslatef(x, y, z); LOGCALL("glTranslatef(%.3f,%.3f,%.3f)", x, y, z); } break;
    case 12: { float s = RF(0.5f, 2); glScalef(s, 1 / s, R(10) ? 1.0f : 0.0f); LOGCALL("glScalef(%.3f,...)", s); } break;
    case 13: { double l = (double)R(3) - 1, r = R(4) ? l + 2 : l, b = -1, t = R(6) ? 1 : -1;
               glOrtho(l, r, b, t, -1, R(5) ? 1 : -1); LOGCALL("glOrtho(%g,%g,%g,%g,..)", l, r, b, t); } break;
    case 14: { double n = (double)R(4) * 0.5 - 0.5, f = R(4) ? 10 : n;
               glFrustum(-1, 1, -1, 1, n, f); LOGCALL("glFrustum(-1,1,-1,1,%g,%g)", n, f); } break;
    case 15: { GLint x = (GLint)R(20) - 5, y = (GLint)R(20) - 5; GLsizei w = (GLsizei)R(80) - 8, h = (GLsizei)R(80) - 8;
               glViewport(x, y, w, h); LOGCALL("glViewport(%d,%d,%d,%d)", x, y, w, h); } break;
    case 16: { double n = RF(-0.5f, 1.5f), f = RF(-0.5f, 1.5f); glDepthRange(n, f); LOGCALL("glDepthRange(%.3f,%.3f)", n, f); } break;
    case 17: { GLenum f = PICK(depth_funcs); glDepthFunc(f); LOGCALL("glDepthFunc(0x%04x)", f); } break;
    case 18: { GLenum f = PICK(faces); glCullFace(f); LOGCALL("glCullFace(0x%04x)", f); } break;
    case 19: { GLenum f = R(5) ? (R(2) ? GL_CW : GL_CCW) : GL_FRONT; glFrontFace(f); LOGCALL("glFrontFace(0x%04x)", f); } break;
    case 20: { GLenum f = PICK(faces), m = PICK(poly_modes); glPolygonMode(f, m); LOGCALL("glPolygonMode(0x%04x,0x%04x)", f, m); } break;
    case 21: { GLenum m = R(5) ? (R(2) ? GL_FLAT : GL_SMOOTH) : GL_FLAT - 1; glShadeModel(m); LOGCALL("glShadeModel(0x%04x)", m); } break;
    case 22: { float s = RF(-1, 6); glPointSize(s); LOGCALL("glPointSize(%.3f)", s); } break;
    case 23: { float s = RF(-1, 6); glLineWidth(s); LOGCALL("glLineWidth(%.3f)", s); } break;
    case 24: { GLint f = (GLint)R(300) - 20; GLushort p = (GLushort)R(65536); glLineStipple(f, p); LOGCALL("glLineStipple(%d,0x%04x)", f, p); } break;
    case 25: { GLint x = (GLint)R(40) - 5; GLsizei w = (GLsizei)R(60) - 5, h = (GLsizei)R(60) - 5; glScissor(x, x, w, h); LOGCALL("glScissor(%d,%d,%d,%d)", x, x, w, h); } break;
    case 26: { int m = (int)R(16); glColorMask(m & 1, (m >> 1) & 1, (m >> 2) & 1, (m >> 3) & 1); LOGCALL("glColorMask(%d)", m); } break;
    case 27: { GLbitfield b = R(6) ? (GLbitfield)(R(2) * GL_COLOR_BUFFER_BIT | R(2) * GL_DEPTH_BUFFER_BIT | R(2) * GL_STENCIL_BUFFER_BIT)
                                  : (GLbitfield)(1u << R(32));
               glClear(b); LOGCALL("glClear(0x%x)", b); } break;
    case 28: { float c = RF(-1, 2); glClearColor(c, 0.5f, 0.25f, 1); glClearDepth(c); glClearStencil((GLint)R(600)); LOGCALL("glClearColor/Depth/Stencil(%.3f)", c); } break;
    case 29: { static const GLenum pn[] = { GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_UNPACK_ALIGNMENT, 0x1234 };
               int bad = (int)R(2); GLenum p = bad ? PICK(pn) : PICK_VALID(pn, 4);
               GLint v = bad ? (GLint)R(10) - 1 : (GLint)(1u << R(4)); glPixelStorei(p, v); LOGCALL("glPixelStorei(0x%04x,%d)", p, v); } break;
    case 30: { static GLubyte px[64 * 64 * 16 + 4096];
               static const GLenum fm[] = { GL_RGBA, GL_RGB, GL_BGRA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_RED, GL_TRIANGLES, 0x1234 };
               static const GLenum ty[] = { GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT, GL_BITMAP, GL_UNSIGNED_INT, 0x1234 };
               uint32_t fault = R(4);
               GLenum f = fault == 2 ? PICK(fm) : PICK_VALID(fm, 6), t = fault == 3 ? PICK(ty) : PICK_VALID(ty, 3);
               GLsizei w = fault == 1 ? (GLsizei)R(20) - 2 : (GLsizei)R(18), h = fault == 1 ? (GLsizei)R(20) - 2 : (GLsizei)R(18);
               /* Mesa 22.3 loops forever on GL_STENCIL_INDEX with GL_BITMAP or
                * a bad type: keep stencil reads to valid types */
               if (f == GL_STENCIL_INDEX && (t == GL_BITMAP || t == 0x1234))
                   t = GL_UNSIGNED_BYTE;
               /* alignment/row length changes above can make 64 rows wider: stay small */
               glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
               glGetError();
               glReadPixels(1, 2, w, h, f, t, px); LOGCALL("glReadPixels(1,2,%d,%d,0x%04x,0x%04x)", w, h, f, t); } break;
    case 31: { int bad = (int)R(2); GLenum m = bad ? PICK(prims) : PICK_VALID(prims, 10); GLint first = (GLint)R(10);
               GLsizei n = bad ? (GLsizei)R(36) : (GLsizei)R(40) - 4; glDrawArrays(m, first, n); LOGCALL("glDrawArrays(0x%04x,%d,%d)", m, first, n); } break;
    case 32: { static const GLuint idx[64] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15 };
               static const GLenum ty[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT, GL_INT };
               uint32_t fault = R(3);
               GLenum m = fault == 0 ? PICK(prims) : PICK_VALID(prims, 10), t = fault == 1 ? PICK(ty) : PICK_VALID(ty, 3);
               GLsizei n = fault == 2 ? (GLsizei)R(16) - 3 : (GLsizei)R(13);
               glDrawElements(m, n, t, idx); LOGCALL("glDrawElements(0x%04x,%d,0x%04x)", m, n, t); } break;
    case 33: { static const GLenum ar[] = { GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_LIGHTING, 0x1234 };
               GLenum a = PICK(ar); int on = (int)R(2);
               if (on) glEnableClientState(a); else glDisableClientState(a);
               LOGCALL("gl%sClientState(0x%04x)", on ? "Enable" : "Disable", a); } break;
    case 34: { static const GLenum ty[] = { GL_FLOAT, GL_SHORT, GL_INT, GL_DOUBLE, GL_UNSIGNED_BYTE, 0x1234 };
               uint32_t fault = R(4);
               GLint sz = fault == 0 ? (GLint)R(6) : 2 + (GLint)R(3);
               GLenum t = fault == 1 ? PICK(ty) : PICK_VALID(ty, 4); GLsizei st = fault == 2 ? -4 : 0;
               glVertexPointer(sz, t, st, vbuf); LOGCALL("glVertexPointer(%d,0x%04x,%d)", sz, t, st);
               GLint csz = fault == 0 ? sz : (sz < 3 ? 3 : sz); /* colour sizes are 3 or 4 */
               glColorPointer(csz, R(3) ? GL_UNSIGNED_BYTE : t, 0, cbuf); LOGCALL("glColorPointer(%d,..)", csz); } break;
    case 35: { static const GLenum ln[] = { GL_LIGHT0, GL_LIGHT3, GL_LIGHT7, GL_LIGHT0 + 8, GL_LIGHTING };
               static const GLenum pn[] = { GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                            GL_QUADRATIC_ATTENUATION, GL_POSITION, GL_AMBIENT, 0x1234 };
               static const float vals[] = { -1, 0, 1, 45, 90, 91, 120, 128, 129, 180, 181 };
               uint32_t fault = R(3);
               GLenum l = fault == 0 ? PICK(ln) : PICK_VALID(ln, 3), p = fault == 1 ? PICK(pn) : PICK_VALID(pn, 5);
               float v = fault == 2 ? PICK(vals) : 2.0f + (float)R(40);
               glLightf(l, p, v); LOGCALL("glLightf(0x%04x,0x%04x,%g)", l, p, v); } break;
    case 36: { static const GLenum pn[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, GL_POSITION };
               uint32_t fault = R(3);
               GLenum f = fault == 0 ? PICK(faces) : PICK_VALID(faces, 3), p = fault == 1 ? PICK(pn) : PICK_VALID(pn, 7);
               float v[4] = { fault == 2 ? RF(-10, 250) : RF(0, 128), 0.5f, 0.5f, 1 };
               glMaterialfv(f, p, v); LOGCALL("glMaterialfv(0x%04x,0x%04x,%.3f)", f, p, v[0]); } break;
    case 37: { static const GLenum pn[] = { GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_COLOR_CONTROL, 0x1234 };
               static const GLint vals[] = { 0, 1, GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR, 0x1234 };
               GLenum p = PICK(pn); GLint v = PICK(vals); glLightModeli(p, v); LOGCALL("glLightModeli(0x%04x,%d)", p, v); } break;
    case 38: { GLenum f = PICK(faces); static const GLenum pm[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_SHININESS };
               GLenum m = PICK(pm); glColorMaterial(f, m); LOGCALL("glColorMaterial(0x%04x,0x%04x)", f, m); } break;
    case 39: { static const GLenum pn[] = { GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, 0x1234 };
               static const GLint vals[] = { GL_LINEAR, GL_EXP, GL_EXP2, -1, 0, 3, GL_FLAT };
               GLenum p = PICK(pn); GLint v = p == 0x1234 ? GL_LINEAR : PICK(vals); glFogi(p, v); LOGCALL("glFogi(0x%04x,%d)", p, v); } break;
    case 40: { uint32_t i = R(7); GLenum p = i < 6 ? GL_CLIP_PLANE0 + i : clip_plane_max;
               GLdouble eq[4] = { RF(-1, 1), RF(-1, 1), 1, 0.5 };
               glClipPlane(p, eq); LOGCALL("glClipPlane(%s,..)", enum_str(p)); } break;
    case 41: { static const GLenum tg[] = { GL_FOG_HINT, GL_PERSPECTIVE_CORRECTION_HINT, GL_LINE_SMOOTH_HINT, 0x1234 };
               static const GLenum md[] = { GL_FASTEST, GL_NICEST, GL_DONT_CARE, GL_FOG };
               GLenum t = PICK(tg), m = PICK(md); glHint(t, m); LOGCALL("glHint(0x%04x,0x%04x)", t, m); } break;
    case 42: { GLenum p = PICK(get_pnames); do_get(p, (int)R(2)); } break;
    case 43: { int k = (int)R(3); GLenum e = glGetError();
               fprintf(logf_, "%05ld glGetError() = %s (x%d)\n", callno++, err_name(e), k + 1);
               for (int i = 0; i < k; i++) fprintf(logf_, "%05ld glGetError() = %s\n", callno++, err_name(glGetError())); } break;
    case 44: { GLfloat m[16]; for (int i = 0; i < 16; i++) m[i] = (i % 5 == 0) ? 1.0f : RF(-0.5f, 0.5f);
               if (R(2)) { glLoadMatrixf(m); LOGCALL("glLoadMatrixf(..)"); } else { glMultMatrixf(m); LOGCALL("glMultMatrixf(..)"); } } break;
    default: { float x = RF(0, 60), y = RF(0, 60); glRectf(x, y, x + 5, y + 7); LOGCALL("glRectf(%.3f,%.3f,..)", x, y); } break;
    }
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: sgl_fuzz_api <seed> <ncalls> <logfile>\n");
        return 2;
    }
    rng.s = strtoull(argv[1], NULL, 0) * 0x2545F4914F6CDD1Dull + 1;
    long ncalls = atol(argv[2]);
    logf_ = fopen(argv[3], "w");
    if (!logf_)
        return 3;
    setvbuf(logf_, NULL, _IOLBF, 0); /* a crash still leaves the last call in the log */
    char lib[SGL_LIB_PATH_MAX];
    int nlibs = sgl_mapped_osmesa(lib, sizeof lib);
    fprintf(stderr, "sgl_fuzz_api: libOSMesa mapped: %s (%d implementation%s)\n", nlibs ? lib : "(none)", nlibs,
            nlibs == 1 ? "" : "s");
    /* the mapped library goes to stderr only: the logs of both sides must be
     * byte-identical */
    static GLubyte fb[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(logf_, "context creation failed\n");
        return 4;
    }
    for (int i = 0; i < 1024 * 4; i++) {
        vbuf[i] = (float)((i * 7919) % 64);
        cbuf[i] = (GLubyte)(i * 31);
    }
    GLint maxplanes = 6;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxplanes);
    clip_plane_max = GL_CLIP_PLANE0 + (GLenum)maxplanes;
    caps[CAP_CLIP_MAX_SLOT] = clip_plane_max;
    /* every array pointer starts out valid: enabling an array whose pointer
     * is NULL and drawing is the application's bug, not the library's */
    glVertexPointer(4, GL_FLOAT, 0, vbuf);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cbuf);
    glNormalPointer(GL_FLOAT, 0, vbuf);
    glTexCoordPointer(4, GL_FLOAT, 0, vbuf);
    glEdgeFlagPointer(0, cbuf);
    trace = getenv("SGL_FUZZ_TRACE") != NULL;
    /* SGL_FUZZ_SKIP="n,m": leave out call kinds (for narrowing down a crash) */
    for (const char *sk = getenv("SGL_FUZZ_SKIP"); sk && *sk;) {
        char *end;
        long c = strtol(sk, &end, 10);
        if (end == sk)
            break;
        if (c >= 0 && c < 64)
            skip_case[c] = 1;
        sk = *end ? end + 1 : end;
    }
    fprintf(logf_, "seed %s calls %ld\n", argv[1], ncalls);
    fprintf(logf_, "initial glGetError() = %s\n", err_name(glGetError()));
    snapshot();
    for (long i = 0; i < ncalls; i++) {
        if (in_begin && R(4) != 0) {
            quiet = R(3) != 0; /* glGetError between Begin/End is itself an error */
            call_in_begin_legal();
            quiet = 0;
        } else {
            call_general();
        }
        if (!in_begin && R(60) == 0)
            snapshot();
    }
    if (in_begin) {
        glEnd();
        LOGCALL("glEnd()");
        in_begin = 0;
    }
    snapshot();
    fprintf(logf_, "END\n");
    fclose(logf_);
    /* Not destroyed: Mesa 22.3's OSMesaDestroyContext can crash (NULL
     * dereference inside Mesa) after some of these state sequences; process
     * exit frees everything anyway. */
    (void)ctx;
    return 0;
}
