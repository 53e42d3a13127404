/* Vertex arrays (GL 2.1 spec 2.8): pointers, client state, glArrayElement,
 * glDrawArrays/Elements/RangeElements, glMultiDraw*, glInterleavedArrays.
 * An array element is transferred exactly as the corresponding immediate-
 * mode calls would be (spec 2.8), through the same vertex_attrib functions.
 *
 * Arrays and indices in buffer objects (spec 2.9.1, 2.9.2): the pointer of
 * an array recorded while a buffer was bound to GL_ARRAY_BUFFER is an
 * offset into that buffer, and so is the indices argument while one is
 * bound to GL_ELEMENT_ARRAY_BUFFER. Nothing past the end of a store is ever
 * read; what happens instead is what Mesa 22.3 llvmpipe does (measured,
 * tests/api/buffer_test.cpp and the vbo_* scenes of tests/ref):
 *  - an array element that does not lie wholly in its buffer reads as zero
 *    (the components the array has are 0, the others keep their defaults,
 *    so a 2-component vertex is (0,0,0,1)); the draw goes on, no error;
 *  - indices past the end of the element buffer read as 0; an offset at
 *    or past its end, or not a multiple of the index size, skips the
 *    draw; no error either way;
 *  - an enabled array, or the element buffer, that is mapped makes the draw
 *    GL_INVALID_OPERATION (spec 2.9.1: sourcing data from a mapped buffer
 *    is detected by "most" commands; softgl detects it in every draw).
 *    Here softgl differs from Mesa 22.3 llvmpipe on purpose: Mesa lets the
 *    draw read the mapped store, without an error. */
#include "api/vertex_attrib.h"
#include "api/enable.h"
#include "api/dlist.h"
#include "api/dlist_wrap.h"
#include "api/buffer.h"
#include "api/framebuffer_object.h"
#include "api/gles1.h"
#include "api/shader_object.h"
#include "geom/geom.h"
#include "geom/vertex_program.h"

#include <stdlib.h>
#include <string.h>

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_FIXED: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

/* The address of element i of an array, elem_bytes long; NULL (read as
 * zeros) when the array is in a buffer and the element does not lie wholly
 * in its store. */
static const uint8_t *element_address(const sgl_array *a, GLint i, size_t elem_bytes)
{
    size_t stride = a->stride ? (size_t)a->stride : elem_bytes;
    /* A client array at NULL is left behind by deleting the buffer an
     * array was in (its binding reverts to zero, spec 2.9, and the offset
     * becomes a client pointer): read zeros, as Mesa draws nothing there. */
    if (!a->buffer) return a->pointer ? (const uint8_t *)a->pointer + (size_t)i * stride : NULL;
    uint64_t size = (uint64_t)a->buffer->size, off = (uintptr_t)a->pointer;
    if (i < 0 || off > size) return NULL;
    uint64_t at = off + (uint64_t)i * stride; /* < 2^63: i, stride < 2^31 */
    if (at > size || elem_bytes > size - at) return NULL;
    return a->buffer->data + at;
}

/* Read one component at p as float; normalised when asked (colours,
 * normals: spec table 2.9), plain conversion otherwise. */
static float fetch(GLenum type, const uint8_t *p, bool normalized)
{
    switch (type) {
    case GL_BYTE: { int8_t v; memcpy(&v, p, 1); return normalized ? (2.0f * v + 1.0f) / 255.0f : (float)v; }
    case GL_UNSIGNED_BYTE: return normalized ? *p / 255.0f : (float)*p;
    case GL_SHORT: { int16_t v; memcpy(&v, p, 2); return normalized ? (2.0f * v + 1.0f) / 65535.0f : (float)v; }
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, p, 2); return normalized ? v / 65535.0f : (float)v; }
    case GL_INT: { int32_t v; memcpy(&v, p, 4); return normalized ? (float)((2.0 * v + 1.0) / 4294967295.0) : (float)v; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, p, 4); return normalized ? (float)(v / 4294967295.0) : (float)v; }
    case GL_FLOAT: { float v; memcpy(&v, p, 4); return v; }
    case GL_DOUBLE: { double v; memcpy(&v, p, 8); return (float)v; }
    /* ES 1.1 §2.8: S15.16, never normalised (only an ES context makes such arrays). */
    case GL_FIXED: { int32_t v; memcpy(&v, p, 4); return sgl_fixed_to_float(v); }
    default: return 0.0f;
    }
}

static void fetch_vec(const sgl_array *a, GLint i, bool normalized, float out[4], const float defaults[4])
{
    size_t tb = (size_t)type_bytes(a->type);
    const uint8_t *p = element_address(a, i, tb * (size_t)a->size);
    for (int k = 0; k < 4; k++)
        out[k] = k >= a->size ? defaults[k] : p ? fetch(a->type, p + (size_t)k * tb, normalized) : 0.0f;
}

/* Where the attributes of array elements go: into the current state and
 * the primitive being assembled (drawing), or into the display list being
 * compiled, as the immediate-mode commands they are equivalent to (spec
 * 5.4: vertex-array commands are compiled by dereferencing the arrays). */
typedef struct element_sink {
    void (*begin)(sgl_context *ctx, GLenum mode);
    void (*end)(sgl_context *ctx);
    void (*edge)(sgl_context *ctx, bool flag);
    void (*texcoord)(sgl_context *ctx, int unit, const float v[4]);
    void (*color)(sgl_context *ctx, const float v[4]);
    void (*secondary)(sgl_context *ctx, const float v[4]);
    void (*normal)(sgl_context *ctx, const float v[4]);
    void (*fogcoord)(sgl_context *ctx, float f);
    void (*index)(sgl_context *ctx, float c);
    void (*vertex)(sgl_context *ctx, const float v[4]);
    void (*attrib)(sgl_context *ctx, GLuint index, const float v[4]); /* generic; 0 is a vertex */
    void (*point_size)(sgl_context *ctx, float size); /* ES point size array; NULL: not recorded */
} element_sink;

static void draw_edge(sgl_context *ctx, bool flag) { ctx->current.edge = flag; }
static void draw_texcoord(sgl_context *ctx, int u, const float v[4]) { sgl_attrib_texcoord(ctx, u, v[0], v[1], v[2], v[3]); }
static void draw_color(sgl_context *ctx, const float v[4]) { sgl_attrib_color(ctx, v[0], v[1], v[2], v[3]); }
static void draw_secondary(sgl_context *ctx, const float v[4]) { sgl_attrib_secondary(ctx, v[0], v[1], v[2]); }
static void draw_normal(sgl_context *ctx, const float v[4]) { sgl_attrib_normal(ctx, v[0], v[1], v[2]); }
static void draw_fogcoord(sgl_context *ctx, float f) { ctx->current.fogcoord = f; }
static void draw_index(sgl_context *ctx, float c) { ctx->current.index = c; }
static void draw_vertex(sgl_context *ctx, const float v[4]) { sgl_attrib_vertex(ctx, v[0], v[1], v[2], v[3]); }
static void draw_attrib(sgl_context *ctx, GLuint i, const float v[4]) { sgl_attrib_generic(ctx, i, v[0], v[1], v[2], v[3]); }
static void draw_point_size(sgl_context *ctx, float size) { ctx->current.point_size = size; }

static const element_sink draw_sink = {
    sgl_geom_begin, sgl_geom_end, draw_edge, draw_texcoord, draw_color, draw_secondary,
    draw_normal, draw_fogcoord, draw_index, draw_vertex, draw_attrib, draw_point_size,
};

static void rec_begin(sgl_context *ctx, GLenum mode)
{
    sgl_rec_glBegin(ctx, mode);
    sgl_dlist_mark_draw(ctx);
}
static void rec_end(sgl_context *ctx) { sgl_rec_glEnd(ctx); }
static void rec_edge(sgl_context *ctx, bool flag) { sgl_rec_glEdgeFlag(ctx, flag ? GL_TRUE : GL_FALSE); }
static void rec_texcoord(sgl_context *ctx, int u, const float v[4])
{
    sgl_rec_glMultiTexCoord4f(ctx, GL_TEXTURE0 + (GLenum)u, v[0], v[1], v[2], v[3]);
}
static void rec_color(sgl_context *ctx, const float v[4]) { sgl_rec_glColor4f(ctx, v[0], v[1], v[2], v[3]); }
static void rec_secondary(sgl_context *ctx, const float v[4]) { sgl_rec_glSecondaryColor3f(ctx, v[0], v[1], v[2]); }
static void rec_normal(sgl_context *ctx, const float v[4]) { sgl_rec_glNormal3f(ctx, v[0], v[1], v[2]); }
static void rec_fogcoord(sgl_context *ctx, float f) { sgl_rec_glFogCoordf(ctx, f); }
static void rec_index(sgl_context *ctx, float c) { sgl_rec_glIndexf(ctx, c); }
static void rec_vertex(sgl_context *ctx, const float v[4]) { sgl_rec_glVertex4f(ctx, v[0], v[1], v[2], v[3]); }
static void rec_attrib(sgl_context *ctx, GLuint i, const float v[4]) { sgl_rec_glVertexAttrib4f(ctx, i, v[0], v[1], v[2], v[3]); }

static const element_sink record_sink = {
    rec_begin, rec_end, rec_edge, rec_texcoord, rec_color, rec_secondary,
    rec_normal, rec_fogcoord, rec_index, rec_vertex, rec_attrib,
    /* Only ES contexts have point size arrays, and no display lists. */
    NULL,
};

static void array_element(sgl_context *ctx, const element_sink *sink, GLint i)
{
    const sgl_array_state *as = &ctx->arrays;
    static const float d0001[4] = {0, 0, 0, 1};
    float v[4];
    if (as->edgeflag.enabled) {
        const uint8_t *p = element_address(&as->edgeflag, i, 1);
        sink->edge(ctx, p && *p != 0);
    }
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        if (!as->texcoord[u].enabled) continue;
        fetch_vec(&as->texcoord[u], i, false, v, d0001);
        sink->texcoord(ctx, u, v);
    }
    if (as->color.enabled) {
        fetch_vec(&as->color, i, true, v, d0001);
        if (as->color.size == 3) v[3] = 1.0f;
        sink->color(ctx, v);
    }
    if (as->secondary.enabled) {
        fetch_vec(&as->secondary, i, true, v, d0001);
        sink->secondary(ctx, v);
    }
    if (as->normal.enabled) {
        fetch_vec(&as->normal, i, true, v, d0001);
        sink->normal(ctx, v);
    }
    if (as->fogcoord.enabled) {
        fetch_vec(&as->fogcoord, i, false, v, d0001);
        sink->fogcoord(ctx, v[0]);
    }
    if (as->index.enabled) {
        fetch_vec(&as->index, i, false, v, d0001);
        sink->index(ctx, v[0]);
    }
    if (as->point_size.enabled && sink->point_size) {
        fetch_vec(&as->point_size, i, false, v, d0001);
        sink->point_size(ctx, v[0]);
    }
    /* GL 2.0 spec 2.8: the generic attributes 1.. next, then the vertex:
     * generic array 0 if enabled (it is a glVertexAttrib(0, ...), which is
     * a glVertex), else the vertex array. */
    for (GLuint j = 1; j < SGL_MAX_VERTEX_ATTRIBS; j++) {
        if (!as->attrib[j].enabled) continue;
        fetch_vec(&as->attrib[j], i, as->attrib[j].normalized, v, d0001);
        sink->attrib(ctx, j, v);
    }
    if (as->attrib[0].enabled) {
        fetch_vec(&as->attrib[0], i, as->attrib[0].normalized, v, d0001);
        sink->attrib(ctx, 0, v);
    } else if (as->vertex.enabled) {
        fetch_vec(&as->vertex, i, false, v, d0001);
        sink->vertex(ctx, v);
    } else if (sgl_vertex_program_in_use(ctx)) {
        sink->vertex(ctx, ctx->current.attrib[0]); /* the last glVertexAttrib(0, ...) */
    }
}

/* Whether array elements make vertices: the vertex array or generic
 * array 0 is enabled (GL 2.0 spec 2.8), or a vertex program runs -- it
 * reads its position from any attribute, and its vertices are drawn
 * whether or not an array feeds attribute 0 (as Mesa draws them; piglit
 * pos-array). */
static bool provokes_vertices(const sgl_context *ctx)
{
    const sgl_array_state *as = &ctx->arrays;
    return as->vertex.enabled || as->attrib[0].enabled || sgl_vertex_program_in_use(ctx);
}

void sgl_vertex_fetch_soa(const sgl_context *ctx, unsigned mask, const GLint *elements, int n, float *out)
{
    const sgl_array_state *as = &ctx->arrays;
    static const float d0001[4] = {0, 0, 0, 1};
    for (unsigned a = 0; a < SGL_MAX_VERTEX_ATTRIBS; a++) {
        if (!(mask & (1u << a))) continue;
        float *dst = out + (size_t)a * 4 * (size_t)n;
        const sgl_array *arr = as->attrib[a].enabled ? &as->attrib[a]
                               : a == 0 && as->vertex.enabled ? &as->vertex : NULL;
        if (!arr) {
            const float *c = ctx->current.attrib[a];
            for (int k = 0; k < n; k++)
                for (int ch = 0; ch < 4; ch++) dst[(size_t)ch * (size_t)n + (size_t)k] = c[ch];
            continue;
        }
        for (int k = 0; k < n; k++) {
            float v[4];
            fetch_vec(arr, elements[k], arr->normalized, v, d0001);
            for (int ch = 0; ch < 4; ch++) dst[(size_t)ch * (size_t)n + (size_t)k] = v[ch];
        }
    }
}

/* ---- pointers ---- */

/* The array also records the buffer bound to GL_ARRAY_BUFFER now (spec
 * 2.9.1: GL_*_ARRAY_BUFFER_BINDING), which makes ptr an offset into it. */
static void set_pointer(sgl_context *ctx, sgl_array *a, GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->pointer = ptr;
    sgl_buffer_set(ctx, &a->buffer, ctx->arrays.array_buffer);
}

static bool check_pointer(sgl_context *ctx, bool size_ok, bool type_ok, GLsizei stride)
{
    if (!type_ok) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not accepted for this array");
        return false;
    }
    if (!size_ok || stride < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "size is not accepted for this array, or stride is negative");
        return false;
    }
    return true;
}

/* An ES context takes the types and sizes of ES 1.1 table 2.4 instead of
 * the desktop ones (the caller's tok, sok). */
static bool es_pointer(const sgl_context *ctx, GLenum array, GLint size, GLenum type, bool *tok, bool *sok)
{
    if (!sgl_is_gles1(ctx)) return false;
    *tok = sgl_gles1_array_type_ok(array, size, type, sok);
    return true;
}

SGL_EXPORT void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
    bool sok = size >= 2 && size <= 4;
    es_pointer(ctx, GL_VERTEX_ARRAY, size, type, &tok, &sok);
    if (!check_pointer(ctx, sok, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.vertex, size, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
    bool sok = true;
    es_pointer(ctx, GL_NORMAL_ARRAY, 3, type, &tok, &sok);
    if (!check_pointer(ctx, sok, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.normal, 3, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type_bytes(type) != 0 && type != GL_FIXED;
    bool sok = size == 3 || size == 4;
    es_pointer(ctx, GL_COLOR_ARRAY, size, type, &tok, &sok);
    if (!check_pointer(ctx, sok, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.color, size, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type_bytes(type) != 0 && type != GL_FIXED;
    if (!check_pointer(ctx, size == 3, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.secondary, size, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
    bool sok = size >= 1 && size <= 4;
    es_pointer(ctx, GL_TEXTURE_COORD_ARRAY, size, type, &tok, &sok);
    if (!check_pointer(ctx, sok, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.texcoord[ctx->arrays.client_active_texture], size, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!check_pointer(ctx, true, type == GL_FLOAT || type == GL_DOUBLE, stride)) return;
    set_pointer(ctx, &ctx->arrays.fogcoord, 1, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
               type == GL_DOUBLE;
    if (!check_pointer(ctx, true, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.index, 1, type, stride, ptr);
}

/* ES 1.1 §2.8 (OES_point_size_array): only an ES context has the array. */
SGL_EXPORT void GLAPIENTRY glPointSizePointerOES(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool tok = false, sok = true;
    if (!es_pointer(ctx, SGL_GL_POINT_SIZE_ARRAY_OES, 1, type, &tok, &sok)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "point size arrays are OpenGL ES 1.1 state");
        return;
    }
    if (!check_pointer(ctx, sok, tok, stride)) return;
    set_pointer(ctx, &ctx->arrays.point_size, 1, type, stride, ptr);
}

SGL_EXPORT void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!check_pointer(ctx, true, true, stride)) return;
    set_pointer(ctx, &ctx->arrays.edgeflag, 1, GL_BOOL, stride, ptr);
}

/* ---- client state ---- */

static sgl_array *client_array(sgl_context *ctx, GLenum cap)
{
    sgl_array_state *a = &ctx->arrays;
    switch (cap) {
    case GL_VERTEX_ARRAY: return &a->vertex;
    case GL_NORMAL_ARRAY: return &a->normal;
    case GL_COLOR_ARRAY: return &a->color;
    case GL_SECONDARY_COLOR_ARRAY: return &a->secondary;
    case GL_FOG_COORD_ARRAY: return &a->fogcoord;
    case GL_INDEX_ARRAY: return &a->index;
    case GL_EDGE_FLAG_ARRAY: return &a->edgeflag;
    case GL_TEXTURE_COORD_ARRAY: return &a->texcoord[a->client_active_texture];
    case SGL_GL_POINT_SIZE_ARRAY_OES: return sgl_is_gles1(ctx) ? &a->point_size : NULL;
    default: return NULL;
    }
}

bool *sgl_client_array_flag(sgl_context *ctx, GLenum cap)
{
    sgl_array *a = client_array(ctx, cap);
    return a ? &a->enabled : NULL;
}

static void client_state(GLenum cap, bool on)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_array *a = client_array(ctx, cap);
    if (!a) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "array is not a client array");
        return;
    }
    a->enabled = on;
}

SGL_EXPORT void GLAPIENTRY glEnableClientState(GLenum cap) { client_state(cap, true); }
SGL_EXPORT void GLAPIENTRY glDisableClientState(GLenum cap) { client_state(cap, false); }

SGL_EXPORT void GLAPIENTRY glClientActiveTexture(GLenum texture)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int unit = sgl_texture_unit_index(texture);
    if (unit < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "texture is not GL_TEXTURE0 + a unit softgl has");
        return;
    }
    ctx->arrays.client_active_texture = unit;
}

SGL_API(glActiveTexture)(GLenum texture)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int unit = sgl_texture_unit_index(texture);
    if (unit < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "texture is not GL_TEXTURE0 + a unit softgl has");
        return;
    }
    ctx->active_texture = unit;
}

/* ---- generic attribute arrays (GL 2.0 spec 2.8) ---- */

SGL_EXPORT void GLAPIENTRY glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized,
                                                 GLsizei stride, const GLvoid *ptr)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (index >= SGL_MAX_VERTEX_ATTRIBS) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
        return;
    }
    bool type_ok = type == GL_BYTE || type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_UNSIGNED_SHORT ||
                   type == GL_INT || type == GL_UNSIGNED_INT || type == GL_FLOAT || type == GL_DOUBLE;
    if (!check_pointer(ctx, size >= 1 && size <= 4, type_ok, stride)) return;
    sgl_array *a = &ctx->arrays.attrib[index];
    set_pointer(ctx, a, size, type, stride, ptr);
    a->normalized = normalized != GL_FALSE;
}

static void attrib_array(GLuint index, bool on)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (index >= SGL_MAX_VERTEX_ATTRIBS) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
        return;
    }
    ctx->arrays.attrib[index].enabled = on;
}

SGL_EXPORT void GLAPIENTRY glEnableVertexAttribArray(GLuint index) { attrib_array(index, true); }
SGL_EXPORT void GLAPIENTRY glDisableVertexAttribArray(GLuint index) { attrib_array(index, false); }

/* ---- drawing ---- */

/* Spec 2.9: sourcing vertex data (or indices, when `elements`) from a
 * mapped buffer is GL_INVALID_OPERATION. Only enabled arrays source data. */
static bool sources_mapped(const sgl_context *ctx, bool elements)
{
    const sgl_array_state *as = &ctx->arrays;
    const sgl_array *arrays[] = {&as->vertex, &as->normal, &as->color, &as->secondary,
                                 &as->fogcoord, &as->index, &as->edgeflag};
    for (size_t i = 0; i < SGL_ARRAY_SIZE(arrays); i++)
        if (arrays[i]->enabled && arrays[i]->buffer && arrays[i]->buffer->mapped) return true;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        if (as->texcoord[u].enabled && as->texcoord[u].buffer && as->texcoord[u].buffer->mapped) return true;
    for (int i = 0; i < SGL_MAX_VERTEX_ATTRIBS; i++)
        if (as->attrib[i].enabled && as->attrib[i].buffer && as->attrib[i].buffer->mapped) return true;
    return elements && as->element_buffer && as->element_buffer->mapped;
}

#define SGL_WHY_MAPPED "an enabled array or the element array buffer is mapped (spec 2.9)"

SGL_API(glArrayElement)(GLint i)
{
    SGL_GET_CONTEXT(ctx);
    if (i < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "i is negative");
        return;
    }
    if (sources_mapped(ctx, false)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_MAPPED);
        return;
    }
    array_element(ctx, &draw_sink, i);
}

static bool check_draw(sgl_context *ctx, GLenum mode, GLsizei count, bool elements)
{
    if (ctx->assembly.inside) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "not allowed between glBegin and glEnd (spec 2.6.3)");
        return false;
    }
    if (mode > GL_POLYGON) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not a primitive type");
        return false;
    }
    if (count < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "count is negative");
        return false;
    }
    if (!sgl_fbo_check_draw(ctx)) return false; /* EXT_framebuffer_object 4.4.4.4 */
    if (!sgl_program_check_draw(ctx)) return false;
    if (sources_mapped(ctx, elements)) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_MAPPED);
        return false;
    }
    return true;
}

/* After glDrawArrays/glDrawElements the current values of the attributes
 * whose arrays are enabled are indeterminate (spec 2.8); Mesa leaves them
 * as they were before the draw (and so does the material that
 * GL_COLOR_MATERIAL would have made track the colours), and programs
 * (piglit's draw-vertices) rely on it, so the draw commands put them back.
 * glArrayElement does change them, as the immediate-mode calls it stands
 * for do. A display list replays the attribute commands it recorded, so a
 * compiled draw does change them when the list is called (Mesa's does not:
 * an open difference, it needs a list opcode). */
typedef struct saved_current {
    sgl_current current;
    sgl_material material[2];
} saved_current;

static void save_current(const sgl_context *ctx, saved_current *s)
{
    s->current = ctx->current;
    memcpy(s->material, ctx->lighting.material, sizeof s->material);
}

static void restore_current(sgl_context *ctx, const saved_current *s)
{
    ctx->current = s->current;
    memcpy(ctx->lighting.material, s->material, sizeof s->material);
}

/* A draw that provokes no vertex draws nothing, but compiled into a list
 * it still records an empty glBegin/glEnd: executed inside glBegin/glEnd
 * the command is an error (spec 2.8), which the replay raises for the
 * recorded glBegin (api/gl_dlist.c). */
static bool draws_nothing(sgl_context *ctx, const element_sink *sink, GLenum mode, GLsizei count)
{
    if (count != 0 && provokes_vertices(ctx)) return false;
    if (sink == &record_sink) {
        sink->begin(ctx, mode);
        sink->end(ctx);
    }
    return true;
}

static void draw_arrays(sgl_context *ctx, const element_sink *sink, GLenum mode, GLint first, GLsizei count)
{
    if (draws_nothing(ctx, sink, mode, count)) return;
    saved_current saved;
    if (sink == &draw_sink) save_current(ctx, &saved);
    sink->begin(ctx, mode);
    for (GLsizei i = 0; i < count; i++) array_element(ctx, sink, first + i);
    sink->end(ctx);
    if (sink == &draw_sink) restore_current(ctx, &saved);
}

SGL_API(glDrawArrays)(GLenum mode, GLint first, GLsizei count)
{
    SGL_GET_CONTEXT(ctx);
    if (!check_draw(ctx, mode, count, false)) return;
    if (first < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "first is negative");
        return;
    }
    draw_arrays(ctx, &draw_sink, mode, first, count);
}

static bool index_type_ok(GLenum type)
{
    return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

static GLint index_at(GLenum type, const void *indices, GLsizei i)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: return ((const GLubyte *)indices)[i];
    case GL_UNSIGNED_SHORT: return ((const GLushort *)indices)[i];
    default: return (GLint)(((const GLuint *)indices)[i] & 0x7fffffff);
    }
}

/* The index data of an element draw: client memory, or with a buffer
 * bound to GL_ELEMENT_ARRAY_BUFFER, at offset `indices` in it. *avail is
 * how many indices can be read; the rest read as index 0, and an offset
 * past the end of the buffer or not a multiple of the index size skips the
 * draw (NULL), as Mesa llvmpipe does (see the top of this file). */
static const void *index_data(const sgl_context *ctx, GLsizei count, GLenum type, const void *indices,
                              GLsizei *avail)
{
    const sgl_buffer *b = ctx->arrays.element_buffer;
    *avail = count;
    if (!b) return indices;
    uint64_t size = (uint64_t)b->size, off = (uintptr_t)indices;
    uint64_t tsize = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    if (off >= size || off % tsize) return NULL;
    uint64_t n = (size - off) / tsize;
    if (n < (uint64_t)count) *avail = (GLsizei)n;
    return b->data + off;
}

/* A post-transform vertex cache (issue 14): an index met again within a
 * draw reuses its processed vertex, since nothing the vertex stage reads
 * can change during one draw. Direct-mapped by the index's low bits: 32
 * entries on the stack for small draws, 1024 on the heap for large ones
 * (a grid mesh reuses vertices a row apart). The current attributes a hit
 * would have set are restored after the draw anyway (save_current);
 * colour-material tracking sees every missed vertex's colour before it is
 * processed, as without the cache. */
typedef struct cached_vertex {
    GLint index;
    bool valid;
    sgl_vertex v;
} cached_vertex;

#define SMALL_VERTEX_CACHE 32
#define LARGE_VERTEX_CACHE 1024

static void draw_elements_cached(sgl_context *ctx, GLsizei count, GLenum type, const void *indices, GLsizei avail)
{
    cached_vertex small[SMALL_VERTEX_CACHE];
    cached_vertex *cache = small;
    unsigned size = SMALL_VERTEX_CACHE;
    if (count > 4 * LARGE_VERTEX_CACHE) {
        cached_vertex *big = malloc(LARGE_VERTEX_CACHE * sizeof *big);
        if (big) {
            cache = big;
            size = LARGE_VERTEX_CACHE;
        }
    }
    for (unsigned k = 0; k < size; k++) cache[k].valid = false;
    for (GLsizei i = 0; i < count; i++) {
        GLint idx = i < avail ? index_at(type, indices, i) : 0;
        cached_vertex *c = &cache[(unsigned)idx & (size - 1)];
        if (c->valid && c->index == idx) {
            sgl_geom_vertex_processed(ctx, &c->v);
            continue;
        }
        ctx->assembly.last = NULL;
        array_element(ctx, &draw_sink, idx);
        c->valid = ctx->assembly.last != NULL;
        if (c->valid) {
            c->index = idx;
            sgl_vertex_copy(ctx, &c->v, ctx->assembly.last);
        }
    }
    if (cache != small) free(cache);
}

static void draw_elements(sgl_context *ctx, const element_sink *sink, GLenum mode, GLsizei count, GLenum type,
                          const void *indices)
{
    if (draws_nothing(ctx, sink, mode, count)) return;
    GLsizei avail;
    indices = index_data(ctx, count, type, indices, &avail);
    if (!indices) return;
    saved_current saved;
    if (sink == &draw_sink) save_current(ctx, &saved);
    sink->begin(ctx, mode);
    /* A vertex program's vertices are processed in blocks, after their
     * element is fetched: no cache of processed vertices. */
    if (sink == &draw_sink && !ctx->program.vertex_running) {
        draw_elements_cached(ctx, count, type, indices, avail);
    } else {
        for (GLsizei i = 0; i < count; i++) array_element(ctx, sink, i < avail ? index_at(type, indices, i) : 0);
    }
    sink->end(ctx);
    if (sink == &draw_sink) restore_current(ctx, &saved);
}

SGL_API(glDrawElements)(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    SGL_GET_CONTEXT(ctx);
    if (!check_draw(ctx, mode, count, true)) return;
    if (!index_type_ok(type)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT");
        return;
    }
    draw_elements(ctx, &draw_sink, mode, count, type, indices);
}

SGL_API(glDrawRangeElements)(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                               const GLvoid *indices)
{
    SGL_GET_CONTEXT(ctx);
    if (!check_draw(ctx, mode, count, true)) return;
    if (end < start) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "end is less than start");
        return;
    }
    if (!index_type_ok(type)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT");
        return;
    }
    /* Indices outside [start, end] are allowed to be drawn (spec 2.8: the
     * range is a hint), so this is glDrawElements. */
    draw_elements(ctx, &draw_sink, mode, count, type, indices);
}

SGL_API(glMultiDrawArrays)(GLenum mode, const GLint *first, const GLsizei *count,
                                             GLsizei primcount)
{
    SGL_GET_CONTEXT(ctx);
    if (!check_draw(ctx, mode, primcount, false)) return;
    for (GLsizei i = 0; i < primcount; i++)
        if (count[i] < 0 || first[i] < 0) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "a count or first is negative");
            return;
        }
    for (GLsizei i = 0; i < primcount; i++) draw_arrays(ctx, &draw_sink, mode, first[i], count[i]);
}

SGL_API(glMultiDrawElements)(GLenum mode, const GLsizei *count, GLenum type,
                                               const GLvoid *const *indices, GLsizei primcount)
{
    SGL_GET_CONTEXT(ctx);
    if (!check_draw(ctx, mode, primcount, true)) return;
    if (!index_type_ok(type)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT");
        return;
    }
    for (GLsizei i = 0; i < primcount; i++)
        if (count[i] < 0) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "a count is negative");
            return;
        }
    for (GLsizei i = 0; i < primcount; i++) draw_elements(ctx, &draw_sink, mode, count[i], type, indices[i]);
}

SGL_API(glMultiDrawArraysEXT)(GLenum mode, const GLint *first, const GLsizei *count,
                                                GLsizei primcount)
{
    sgl_impl_glMultiDrawArrays(mode, first, count, primcount);
}

SGL_API(glMultiDrawElementsEXT)(GLenum mode, const GLsizei *count, GLenum type,
                                                  const GLvoid *const *indices, GLsizei primcount)
{
    sgl_impl_glMultiDrawElements(mode, count, type, indices, primcount);
}

/* ---- compiling the draw commands into a display list (spec 5.4) ----
 * The arguments are checked here only when the list is not also executed
 * (GL_COMPILE); with GL_COMPILE_AND_EXECUTE the command itself raises the
 * error. An erroneous command records nothing. */

static bool rec_ok(sgl_context *ctx, bool enum_ok, bool value_ok)
{
    if (enum_ok && value_ok) return true;
    if (!ctx->dlist.execute) sgl_error_why(ctx, enum_ok ? GL_INVALID_VALUE : GL_INVALID_ENUM, "a parameter is not accepted (raised while compiling the display list)");
    return false;
}

/* Compiling dereferences the arrays (and element buffer) now, so a mapped
 * source is the same error as when drawing; nothing is recorded. */
static bool rec_unmapped(sgl_context *ctx, bool elements)
{
    if (!sources_mapped(ctx, elements)) return true;
    if (!ctx->dlist.execute) sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_MAPPED);
    return false;
}

void sgl_rec_glArrayElement(sgl_context *ctx, GLint i)
{
    if (rec_ok(ctx, true, i >= 0) && rec_unmapped(ctx, false)) array_element(ctx, &record_sink, i);
}

void sgl_rec_glDrawArrays(sgl_context *ctx, GLenum mode, GLint first, GLsizei count)
{
    if (rec_ok(ctx, mode <= GL_POLYGON, count >= 0 && first >= 0) && rec_unmapped(ctx, false))
        draw_arrays(ctx, &record_sink, mode, first, count);
}

void sgl_rec_glDrawElements(sgl_context *ctx, GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    if (rec_ok(ctx, mode <= GL_POLYGON && index_type_ok(type), count >= 0) && rec_unmapped(ctx, true))
        draw_elements(ctx, &record_sink, mode, count, type, indices);
}

void sgl_rec_glDrawRangeElements(sgl_context *ctx, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                 const GLvoid *indices)
{
    if (rec_ok(ctx, mode <= GL_POLYGON && index_type_ok(type), count >= 0 && end >= start) &&
        rec_unmapped(ctx, true))
        draw_elements(ctx, &record_sink, mode, count, type, indices);
}

void sgl_rec_glMultiDrawArrays(sgl_context *ctx, GLenum mode, const GLint *first, const GLsizei *count,
                               GLsizei primcount)
{
    bool ok = primcount >= 0;
    for (GLsizei i = 0; ok && i < primcount; i++) ok = count[i] >= 0 && first[i] >= 0;
    if (!rec_ok(ctx, mode <= GL_POLYGON, ok) || !rec_unmapped(ctx, false)) return;
    for (GLsizei i = 0; i < primcount; i++) draw_arrays(ctx, &record_sink, mode, first[i], count[i]);
}

void sgl_rec_glMultiDrawElements(sgl_context *ctx, GLenum mode, const GLsizei *count, GLenum type,
                                 const GLvoid *const *indices, GLsizei primcount)
{
    bool ok = primcount >= 0;
    for (GLsizei i = 0; ok && i < primcount; i++) ok = count[i] >= 0;
    if (!rec_ok(ctx, mode <= GL_POLYGON && index_type_ok(type), ok) || !rec_unmapped(ctx, true)) return;
    for (GLsizei i = 0; i < primcount; i++) draw_elements(ctx, &record_sink, mode, count[i], type, indices[i]);
}

/* ---- glInterleavedArrays (spec 2.8, table 2.5) ---- */

SGL_EXPORT void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* et, ec, en; st (texcoord size), sc (colour size), sv (vertex size),
     * tc (colour type), pc/pn/pv offsets in units of floats, s (size). */
    struct row {
        GLenum fmt;
        bool et, ec, en;
        int st, sc, sv;
        GLenum tc;
        int pc, pn, pv, s;
    };
    const int f = (int)sizeof(GLfloat);
    const int c4 = 4 * (int)sizeof(GLubyte);
    /* Offsets in bytes, computed from the table's formulas. */
    const struct row rows[] = {
        {GL_V2F, false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * f},
        {GL_V3F, false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * f},
        {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, c4, c4 + 2 * f},
        {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, c4, c4 + 3 * f},
        {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * f, 6 * f},
        {GL_N3F_V3F, false, false, true, 0, 0, 3, 0, 0, 0, 3 * f, 6 * f},
        {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f},
        {GL_T2F_V3F, true, false, false, 2, 0, 3, 0, 0, 0, 2 * f, 5 * f},
        {GL_T4F_V4F, true, false, false, 4, 0, 4, 0, 0, 0, 4 * f, 8 * f},
        {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * f, 0, c4 + 2 * f, c4 + 5 * f},
        {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f},
        {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0, 0, 2 * f, 5 * f, 8 * f},
        {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f},
        {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f},
    };
    const struct row *r = NULL;
    for (size_t i = 0; i < SGL_ARRAY_SIZE(rows); i++)
        if (rows[i].fmt == format) r = &rows[i];
    if (!r) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "format is not an interleaved array format");
        return;
    }
    if (stride < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "stride is negative");
        return;
    }
    GLsizei str = stride ? stride : r->s;
    /* With a buffer bound, pointer is an offset: add in integers. */
    uintptr_t p = (uintptr_t)pointer;
    sgl_array_state *as = &ctx->arrays;
    as->edgeflag.enabled = false;
    as->index.enabled = false;
    as->secondary.enabled = false;
    as->fogcoord.enabled = false;
    sgl_array *tc = &as->texcoord[as->client_active_texture];
    tc->enabled = r->et;
    if (r->et) set_pointer(ctx, tc, r->st, GL_FLOAT, str, (const void *)p);
    as->color.enabled = r->ec;
    if (r->ec) set_pointer(ctx, &as->color, r->sc, r->tc, str, (const void *)(p + (uintptr_t)r->pc));
    as->normal.enabled = r->en;
    if (r->en) set_pointer(ctx, &as->normal, 3, GL_FLOAT, str, (const void *)(p + (uintptr_t)r->pn));
    as->vertex.enabled = true;
    set_pointer(ctx, &as->vertex, r->sv, GL_FLOAT, str, (const void *)(p + (uintptr_t)r->pv));
}
