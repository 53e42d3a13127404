/* Buffer-object scenes (GL 1.5 spec 2.9, GL_ARB_vertex_buffer_object):
 * the vertex_arrays scene's triangles drawn from buffers -- separate and
 * interleaved arrays, element buffers of every index type at offsets,
 * glMultiDraw*, glInterleavedArrays with an offset, data written with
 * glBufferSubData and through glMapBuffer, a display list compiled from a
 * buffer -- and the reads past the end of a buffer, which llvmpipe answers
 * with zeros (vertices) and index 0 (indices): see src/api/gl_array.c.
 * Entry points come from OSMesaGetProcAddress, as a GL 1.x client gets
 * them (Mesa 22 reports 4.5; softgl reports 1.2 with the extension). */
#define GL_GLEXT_PROTOTYPES 1
#include "scene.h"
#include <GL/glext.h>
#include <stddef.h>
#include <string.h>

typedef void (GLAPIENTRY *gen_fn)(GLsizei, GLuint *);
typedef void (GLAPIENTRY *bind_fn)(GLenum, GLuint);
typedef void (GLAPIENTRY *data_fn)(GLenum, GLsizeiptr, const void *, GLenum);
typedef void (GLAPIENTRY *subdata_fn)(GLenum, GLintptr, GLsizeiptr, const void *);
typedef void *(GLAPIENTRY *map_fn)(GLenum, GLenum);
typedef GLboolean (GLAPIENTRY *unmap_fn)(GLenum);
typedef void (GLAPIENTRY *param_fn)(GLenum, GLenum, GLint *);

static struct {
    gen_fn gen;
    bind_fn bind;
    data_fn data;
    subdata_fn subdata;
    map_fn map;
    unmap_fn unmap;
    param_fn param;
} vbo;

/* The GL 1.5 names (the ARB ones are not in softgl's GetProcAddress table
 * until the generated table lists GL_ARB_vertex_buffer_object). (Through void (*)(void), the generic function pointer type, so that the
 * conversion to a prototype with a return value is not a warning.) */
#define PROC(type, name) ((type)(void (*)(void))OSMesaGetProcAddress(name))
static int load(sgl_env *e)
{
    vbo.gen = PROC(gen_fn, "glGenBuffers");
    vbo.bind = PROC(bind_fn, "glBindBuffer");
    vbo.data = PROC(data_fn, "glBufferData");
    vbo.subdata = PROC(subdata_fn, "glBufferSubData");
    vbo.map = PROC(map_fn, "glMapBuffer");
    vbo.unmap = PROC(unmap_fn, "glUnmapBuffer");
    vbo.param = PROC(param_fn, "glGetBufferParameteriv");
    int ok = vbo.gen && vbo.bind && vbo.data && vbo.subdata && vbo.map && vbo.unmap && vbo.param;
    sgl_info(e, "vbo_entry_points", ok);
    return ok;
}

static GLuint make(GLenum target, const void *data, GLsizeiptr size, GLenum usage)
{
    GLuint b = 0;
    vbo.gen(1, &b);
    vbo.bind(target, b);
    vbo.data(target, size, data, usage);
    return b;
}

enum { NV = 300 };

/* Random triangles on the subpixel grid, like scene_vertex_arrays. */
static void random_tris(sgl_env *e, float pos[][3], GLubyte col[][4], int n, float maxext)
{
    for (int i = 0; i < n; i += 3) {
        float cx = sgl_grid(e, 0, (float)e->w), cy = sgl_grid(e, 0, (float)e->h);
        for (int k = 0; k < 3; k++) {
            float x = cx + sgl_grid(e, -maxext, maxext), y = cy + sgl_grid(e, -maxext, maxext);
            pos[i + k][0] = x < 0 ? 0 : x > (float)e->w ? (float)e->w : x;
            pos[i + k][1] = y < 0 ? 0 : y > (float)e->h ? (float)e->h : y;
            pos[i + k][2] = 0;
            sgl_rand_color_ub(e, col[i + k]);
        }
    }
}

void scene_vbo_arrays(sgl_env *e)
{
    static float pos[NV][3];
    static GLubyte col[NV][4];
    sgl_window_ortho(e);
    sgl_clear_black();
    if (!load(e)) return;
    random_tris(e, pos, col, NV, 40);
    /* positions with a stride that skips z, colours in a second buffer
     * behind 16 bytes of padding */
    GLuint pb = make(GL_ARRAY_BUFFER, pos, sizeof pos, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 3 * sizeof(float), (const void *)0);
    GLuint cb = make(GL_ARRAY_BUFFER, NULL, 16 + sizeof col, GL_DYNAMIC_DRAW);
    vbo.subdata(GL_ARRAY_BUFFER, 16, sizeof col, col);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const void *)16);
    vbo.bind(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 60);
    GLint firsts[2] = {60, 75};
    GLsizei counts[2] = {15, 15};
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);

    /* one element buffer: 8-bit, 16-bit and 32-bit indices at offsets */
    struct {
        GLubyte u8[32];
        GLushort u16[60];
        GLuint u32[60];
    } idx;
    for (int i = 0; i < 30; i++) idx.u8[i] = (GLubyte)(90 + i);
    for (int i = 0; i < 60; i++) idx.u16[i] = (GLushort)(120 + i);
    for (int i = 0; i < 60; i++) idx.u32[i] = (GLuint)(180 + i);
    GLuint eb = make(GL_ELEMENT_ARRAY_BUFFER, &idx, sizeof idx, GL_STATIC_DRAW);
    glDrawElements(GL_TRIANGLES, 30, GL_UNSIGNED_BYTE, (const void *)offsetof(__typeof__(idx), u8));
    glDrawRangeElements(GL_TRIANGLES, 120, 179, 60, GL_UNSIGNED_SHORT,
                        (const void *)offsetof(__typeof__(idx), u16));
    const GLvoid *offs[2] = {(const void *)offsetof(__typeof__(idx), u32),
                             (const void *)(offsetof(__typeof__(idx), u32) + 30 * sizeof(GLuint))};
    GLsizei ecounts[2] = {30, 30};
    glMultiDrawElements(GL_TRIANGLES, ecounts, GL_UNSIGNED_INT, offs, 2);

    /* the last 60 vertices: glArrayElement from the buffers */
    glBegin(GL_TRIANGLES);
    for (int i = 240; i < NV; i++) glArrayElement(i);
    glEnd();
    sgl_check_error(e, "vbo_arrays_error");

    GLint v = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    sgl_info(e, "vertex_binding_is_pb", v == (GLint)pb);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &v);
    sgl_info(e, "color_binding_is_cb", v == (GLint)cb);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    sgl_info(e, "element_binding_is_eb", v == (GLint)eb);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    sgl_info(e, "array_binding", v);
    vbo.param(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    sgl_info(e, "element_size", v);
    vbo.param(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    sgl_info(e, "element_usage", v);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

void scene_vbo_interleaved(sgl_env *e)
{
    static float pos[NV][3];
    static GLubyte col[NV][4];
    static struct { GLubyte c[4]; float p[3]; } inter[NV];
    static struct { float c[3]; float p[3]; } inter_f[NV];
    sgl_window_ortho(e);
    sgl_clear_black();
    if (!load(e)) return;
    random_tris(e, pos, col, NV, 30);
    for (int i = 0; i < NV; i++) {
        memcpy(inter[i].c, col[i], 4);
        memcpy(inter[i].p, pos[i], sizeof pos[0]);
        for (int k = 0; k < 3; k++) inter_f[i].c[k] = col[i][k] / 255.0f;
        memcpy(inter_f[i].p, pos[i], sizeof pos[0]);
    }
    /* glInterleavedArrays at an offset into a buffer */
    GLuint b = make(GL_ARRAY_BUFFER, NULL, 64 + sizeof inter, GL_STREAM_DRAW);
    vbo.subdata(GL_ARRAY_BUFFER, 64, sizeof inter, inter);
    glInterleavedArrays(GL_C4UB_V3F, 0, (const void *)64);
    glDrawArrays(GL_TRIANGLES, 0, 90);

    /* written through a mapping, drawn with explicit strides */
    GLuint fb = make(GL_ARRAY_BUFFER, NULL, sizeof inter_f, GL_DYNAMIC_DRAW);
    void *m = vbo.map(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (m) memcpy(m, inter_f, sizeof inter_f);
    sgl_info(e, "unmap_ok", vbo.unmap(GL_ARRAY_BUFFER));
    glColorPointer(3, GL_FLOAT, sizeof inter_f[0], (const void *)offsetof(__typeof__(inter_f[0]), c));
    glVertexPointer(3, GL_FLOAT, sizeof inter_f[0], (const void *)offsetof(__typeof__(inter_f[0]), p));
    glDrawArrays(GL_TRIANGLES, 90, 90);

    /* a display list compiled from the buffer, which is then overwritten:
     * the list keeps what it read (spec 5.4) */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 180, 60);
    glEndList();
    static float zeros[NV * 6];
    vbo.subdata(GL_ARRAY_BUFFER, 0, sizeof zeros, zeros);
    glCallList(list);
    /* the same through COMPILE_AND_EXECUTE with the old data back */
    vbo.subdata(GL_ARRAY_BUFFER, 0, sizeof inter_f, inter_f);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glDrawArrays(GL_TRIANGLES, 240, 30);
    glEndList();
    glTranslatef(3.0f, 0.0f, 0.0f);
    glCallList(list);
    glLoadIdentity();
    (void)b;
    (void)fb;
    sgl_check_error(e, "vbo_interleaved_error");
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

void scene_vbo_out_of_range(sgl_env *e)
{
    static float pos[NV][3];
    static GLubyte col[NV][4];
    sgl_window_ortho(e);
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!load(e)) return;
    random_tris(e, pos, col, NV, 40);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    /* colours for only the first 100 vertices: the rest read as zero */
    GLuint cb = make(GL_ARRAY_BUFFER, col, 100 * 4, GL_STATIC_DRAW);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const void *)0);
    vbo.bind(GL_ARRAY_BUFFER, 0);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glDrawArrays(GL_TRIANGLES, 60, 90);
    /* three colour components: alpha keeps 1 past the end */
    vbo.bind(GL_ARRAY_BUFFER, cb);
    glColorPointer(3, GL_UNSIGNED_BYTE, 4, (const void *)0);
    vbo.bind(GL_ARRAY_BUFFER, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawArrays(GL_TRIANGLES, 150, 30);
    glDisable(GL_BLEND);
    /* an element buffer with fewer indices than asked: the missing ones
     * read as index 0 (the first vertex) */
    GLushort idx[30];
    for (int i = 0; i < 30; i++) idx[i] = (GLushort)(180 + i);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    make(GL_ELEMENT_ARRAY_BUFFER, idx, sizeof idx, GL_STATIC_DRAW);
    glDrawElements(GL_TRIANGLES, 45, GL_UNSIGNED_SHORT, (const void *)0);
    glPointSize(5.0f); /* index 0 shows as a point at vertex 0 */
    glDrawElements(GL_POINTS, 40, GL_UNSIGNED_SHORT, (const void *)(20 * sizeof(GLushort)));
    glPointSize(1.0f);
    /* an offset past the end: nothing */
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (const void *)200);
    vbo.bind(GL_ELEMENT_ARRAY_BUFFER, 0);
    /* positions past the end of their buffer: (0,0,0,1) */
    GLuint pb = make(GL_ARRAY_BUFFER, pos[210], 30 * sizeof pos[0], GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    vbo.bind(GL_ARRAY_BUFFER, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col[210]);
    glDrawArrays(GL_TRIANGLES, 0, 45);
    sgl_check_error(e, "vbo_out_of_range_error");
    /* Not compared: drawing from a mapped buffer. softgl raises
     * GL_INVALID_OPERATION (spec 2.9.1); Mesa 22.3 on llvmpipe lets the draw
     * read the mapped store, without an error. */
    (void)pb;
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
