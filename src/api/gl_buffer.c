/* Buffer objects (GL 2.1 spec 2.9; GL 1.5 and GL_ARB_vertex_buffer_object):
 * names, binding, data stores, mapping and the parameter queries. None of
 * these commands is compiled into a display list (spec 5.4), so they are
 * plain exported functions. Drawing from buffers is api/gl_array.c.
 *
 * Targets are GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER and GL 2.1's
 * GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER (ARB_pixel_buffer_object),
 * whose bindings live in the pixel-store state and which the pixel
 * commands honour through api/pixel_buffer.h. */
#include "api/buffer.h"

#include <stdlib.h>
#include <string.h>

/* ---- references and bindings ---- */

void sgl_buffer_set(sgl_context *ctx, sgl_buffer **slot, sgl_buffer *b)
{
    if (*slot == b) return;
    sgl_buffer_ref(ctx->shared, b);
    sgl_buffer_unref(ctx->shared, *slot);
    *slot = b;
}

static void for_each_slot(sgl_array_state *as, void (*fn)(void *arg, sgl_buffer **slot), void *arg)
{
    sgl_array *arrays[] = {&as->vertex, &as->normal, &as->color, &as->secondary,
                           &as->fogcoord, &as->index, &as->edgeflag, &as->point_size};
    for (size_t i = 0; i < SGL_ARRAY_SIZE(arrays); i++) fn(arg, &arrays[i]->buffer);
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) fn(arg, &as->texcoord[u].buffer);
    for (int i = 0; i < SGL_MAX_VERTEX_ATTRIBS; i++) fn(arg, &as->attrib[i].buffer);
    fn(arg, &as->array_buffer);
    fn(arg, &as->element_buffer);
}

/* The pixel-store bindings of the current state and of the client
 * attribute stack frames (ARB_pixel_buffer_object issue 7). */
static void for_each_pixel_slot(sgl_context *ctx, void (*fn)(void *arg, sgl_buffer **slot), void *arg)
{
    fn(arg, &ctx->pack.buffer);
    fn(arg, &ctx->unpack.buffer);
}

static void ref_slot(void *arg, sgl_buffer **slot) { sgl_buffer_ref(arg, *slot); }
static void unref_slot(void *arg, sgl_buffer **slot) { sgl_buffer_unref(arg, *slot); }

void sgl_buffer_ref_arrays(sgl_context *ctx, const sgl_array_state *as)
{
    for_each_slot((sgl_array_state *)as, ref_slot, ctx->shared);
}

void sgl_buffer_unref_arrays(sgl_context *ctx, const sgl_array_state *as)
{
    for_each_slot((sgl_array_state *)as, unref_slot, ctx->shared);
}

static void clear_slot(void *arg, sgl_buffer **slot)
{
    (void)arg;
    *slot = NULL;
}

void sgl_buffer_ref_pixel_store(sgl_context *ctx, const sgl_pixel_store *ps)
{
    sgl_buffer_ref(ctx->shared, ps->buffer);
}

void sgl_buffer_unref_pixel_store(sgl_context *ctx, const sgl_pixel_store *ps)
{
    sgl_buffer_unref(ctx->shared, ps->buffer);
}

void sgl_buffer_release_context(sgl_context *ctx)
{
    sgl_buffer_unref_arrays(ctx, &ctx->arrays);
    for_each_slot(&ctx->arrays, clear_slot, NULL);
    for_each_pixel_slot(ctx, unref_slot, ctx->shared);
    for_each_pixel_slot(ctx, clear_slot, NULL);
    for (int i = 0; i < ctx->client_attrib_depth; i++) {
        struct sgl_client_attrib_frame *f = &ctx->client_attrib_stack[i];
        sgl_buffer_unref_arrays(ctx, &f->arrays);
        for_each_slot(&f->arrays, clear_slot, NULL);
        sgl_buffer_unref_pixel_store(ctx, &f->pack);
        sgl_buffer_unref_pixel_store(ctx, &f->unpack);
        f->pack.buffer = f->unpack.buffer = NULL;
    }
}

/* The binding point of a target (GL 2.1 spec 2.9: ARRAY_BUFFER,
 * ELEMENT_ARRAY_BUFFER, PIXEL_PACK_BUFFER or PIXEL_UNPACK_BUFFER); NULL for
 * any other target. */
#define BAD_TARGET "target is not GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER or GL_PIXEL_UNPACK_BUFFER"

static sgl_buffer **target_slot(sgl_context *ctx, GLenum target)
{
    switch (target) {
    case GL_ARRAY_BUFFER: return &ctx->arrays.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx->arrays.element_buffer;
    case GL_PIXEL_PACK_BUFFER: return &ctx->pack.buffer;
    case GL_PIXEL_UNPACK_BUFFER: return &ctx->unpack.buffer;
    default: return NULL;
    }
}

/* The buffer bound to target, raising GL_INVALID_ENUM for a bad target and
 * GL_INVALID_OPERATION when buffer object zero is bound (spec 2.9: the
 * commands that address a buffer through its target need a buffer). */
static sgl_buffer *bound_buffer(sgl_context *ctx, GLenum target)
{
    sgl_buffer **slot = target_slot(ctx, target);
    if (!slot) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return NULL;
    }
    if (!*slot) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "buffer object zero is bound to target");
        return NULL;
    }
    return *slot;
}

static sgl_buffer *new_buffer(GLuint name)
{
    sgl_buffer *b = calloc(1, sizeof(*b));
    if (!b) return NULL;
    /* Table 2.6: the state of a new buffer object. */
    b->name = name;
    b->refcount = 1; /* the name map's */
    b->usage = GL_STATIC_DRAW;
    b->access = GL_READ_WRITE;
    return b;
}

/* ---- names ---- */

SGL_EXPORT void GLAPIENTRY glGenBuffers(GLsizei n, GLuint *buffers)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    sgl_shared *s = ctx->shared;
    pthread_mutex_lock(&s->lock);
    GLsizei made = 0;
    /* The names are reserved by an object that is not yet "created": only
     * glBindBuffer makes it a buffer object (spec 2.9; glIsBuffer). */
    GLuint first = n > 0 ? sgl_name_map_free_run(&s->buffers, (GLuint)n) : 0;
    bool oom = n > 0 && first == 0;
    for (; !oom && made < n; made++) {
        GLuint name = first + (GLuint)made;
        sgl_buffer *b = new_buffer(name);
        if (!b || sgl_name_map_set(&s->buffers, name, b) == (void *)-1) {
            free(b);
            oom = true;
            break;
        }
        buffers[made] = name;
    }
    if (oom) /* nothing half-done: give back the names of this call */
        for (GLsizei i = 0; i < made; i++) free(sgl_name_map_remove(&s->buffers, buffers[i]));
    pthread_mutex_unlock(&s->lock);
    if (oom) sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the buffer names");
}

/* Spec 2.9: deleting a buffer object bound in the current context resets
 * those bindings to zero -- the target bindings and the vertex arrays' --
 * as if BindBuffer(target, 0) had been called. A mapped buffer is
 * unmapped first. Bindings in other contexts and in pushed client
 * attribute frames keep the (now nameless) object alive. */
static void unbind_everywhere(void *arg, sgl_buffer **slot)
{
    sgl_context *ctx = ((void **)arg)[0];
    sgl_buffer *b = ((void **)arg)[1];
    if (*slot == b) sgl_buffer_set(ctx, slot, NULL);
}

SGL_EXPORT void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint *buffers)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    sgl_shared *s = ctx->shared;
    for (GLsizei i = 0; i < n; i++) {
        if (buffers[i] == 0) continue; /* silently ignored (spec 2.9) */
        pthread_mutex_lock(&s->lock);
        sgl_buffer *b = sgl_name_map_remove(&s->buffers, buffers[i]);
        pthread_mutex_unlock(&s->lock);
        if (!b) continue; /* unused names are ignored too */
        b->mapped = false;
        void *arg[2] = {ctx, b};
        for_each_slot(&ctx->arrays, unbind_everywhere, arg);
        for_each_pixel_slot(ctx, unbind_everywhere, arg);
        sgl_buffer_unref(s, b); /* the name map's reference */
    }
}

SGL_EXPORT GLboolean GLAPIENTRY glIsBuffer(GLuint buffer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    if (buffer == 0) return GL_FALSE;
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_buffer *b = sgl_name_map_find(&ctx->shared->buffers, buffer);
    bool is = b && b->created;
    pthread_mutex_unlock(&ctx->shared->lock);
    return is ? GL_TRUE : GL_FALSE;
}

SGL_EXPORT void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_buffer **slot = target_slot(ctx, target);
    if (!slot) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return;
    }
    if (buffer == 0) {
        sgl_buffer_set(ctx, slot, NULL);
        return;
    }
    sgl_shared *s = ctx->shared;
    pthread_mutex_lock(&s->lock);
    sgl_buffer *b = sgl_name_map_find(&s->buffers, buffer);
    if (!b) {
        /* Spec 2.9: binding an unused name creates the object (any name,
         * not only one from glGenBuffers, in GL 2.1). */
        b = new_buffer(buffer);
        if (!b || sgl_name_map_set(&s->buffers, buffer, b) == (void *)-1) {
            pthread_mutex_unlock(&s->lock);
            free(b);
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the buffer object");
            return;
        }
    }
    b->created = true;
    pthread_mutex_unlock(&s->lock);
    sgl_buffer_set(ctx, slot, b);
}

/* ---- data stores ---- */

static bool usage_ok(GLenum usage)
{
    switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY:
        return true;
    default:
        return false;
    }
}

SGL_EXPORT void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const GLvoid *data, GLenum usage)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!target_slot(ctx, target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return;
    }
    if (size < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "size is negative");
        return;
    }
    if (!usage_ok(usage)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "usage is not one of the nine GL_{STREAM,STATIC,DYNAMIC}_{DRAW,READ,COPY}");
        return;
    }
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return;
    /* The new store is allocated before the old one is let go, so that
     * GL_OUT_OF_MEMORY leaves the buffer as it was (spec 2.5). Its contents
     * are undefined when data is NULL; zeros keep softgl deterministic. */
    uint8_t *store = NULL;
    if (size > 0) {
        store = (uint64_t)size <= SIZE_MAX ? (data ? malloc((size_t)size) : calloc(1, (size_t)size)) : NULL;
        if (!store) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the buffer's data store");
            return;
        }
        if (data) memcpy(store, data, (size_t)size);
    }
    free(b->data);
    b->data = store;
    b->size = size;
    b->usage = usage;
    /* Table 2.7: BufferData also unmaps (the old store is gone). */
    b->access = GL_READ_WRITE;
    b->mapped = false;
}

/* The checks shared by glBufferSubData and glGetBufferSubData (spec 2.9):
 * the range must lie in the store, and the store must not be mapped. */
static sgl_buffer *subdata_buffer(sgl_context *ctx, GLenum target, GLintptr offset, GLsizeiptr size)
{
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return NULL;
    if (offset < 0 || size < 0 || offset > b->size || size > b->size - offset) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "offset or size is negative, or offset + size is past the end of the buffer");
        return NULL;
    }
    if (b->mapped) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the buffer is mapped");
        return NULL;
    }
    return b;
}

SGL_EXPORT void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid *data)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_buffer *b = subdata_buffer(ctx, target, offset, size);
    if (b && size > 0 && data) memcpy(b->data + offset, data, (size_t)size);
}

SGL_EXPORT void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid *data)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_buffer *b = subdata_buffer(ctx, target, offset, size);
    if (b && size > 0 && data) memcpy(data, b->data + offset, (size_t)size);
}

/* ---- mapping ---- */

/* What a mapped zero-size store points at: MapBuffer must not return NULL
 * on success (NULL is its failure value, spec 2.9). */
static uint8_t empty_store;

static void *map_pointer(const sgl_buffer *b)
{
    if (!b->mapped) return NULL;
    return b->data ? (void *)b->data : (void *)&empty_store;
}

SGL_EXPORT GLvoid *GLAPIENTRY glMapBuffer(GLenum target, GLenum access)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, NULL);
    if (!target_slot(ctx, target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return NULL;
    }
    if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "access is not GL_READ_ONLY, GL_WRITE_ONLY or GL_READ_WRITE");
        return NULL;
    }
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return NULL;
    if (b->mapped) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the buffer is already mapped");
        return NULL;
    }
    /* The store itself is the mapping: nothing to copy, and the access
     * value is recorded for GL_BUFFER_ACCESS only (using the pointer
     * against it is undefined, not an error, spec 2.9). */
    b->mapped = true;
    b->access = access;
    return map_pointer(b);
}

SGL_EXPORT GLboolean GLAPIENTRY glUnmapBuffer(GLenum target)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return GL_FALSE;
    if (!b->mapped) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the buffer is not mapped");
        return GL_FALSE;
    }
    b->mapped = false;
    /* The store is plain memory and cannot be corrupted behind softgl's
     * back, so the contents are always intact (spec 2.9: GL_TRUE). */
    return GL_TRUE;
}

/* ---- queries ---- */

SGL_EXPORT void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!target_slot(ctx, target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return;
    }
    if (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE && pname != GL_BUFFER_ACCESS &&
        pname != GL_BUFFER_MAPPED) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a buffer object parameter");
        return;
    }
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return;
    switch (pname) {
    case GL_BUFFER_SIZE: *params = b->size > INT32_MAX ? INT32_MAX : (GLint)b->size; break;
    case GL_BUFFER_USAGE: *params = (GLint)b->usage; break;
    case GL_BUFFER_ACCESS: *params = (GLint)b->access; break;
    default: *params = b->mapped ? GL_TRUE : GL_FALSE; break;
    }
}

SGL_EXPORT void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, GLvoid **params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!target_slot(ctx, target)) {
        sgl_error_why(ctx, GL_INVALID_ENUM, BAD_TARGET);
        return;
    }
    if (pname != GL_BUFFER_MAP_POINTER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not GL_BUFFER_MAP_POINTER");
        return;
    }
    sgl_buffer *b = bound_buffer(ctx, target);
    if (!b) return;
    *params = map_pointer(b);
}

void sgl_buffer_get_binding(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    const sgl_array_state *as = &ctx->arrays;
    const sgl_buffer *b = NULL;
    switch (pname) {
    case GL_ARRAY_BUFFER_BINDING: b = as->array_buffer; break;
    case GL_PIXEL_PACK_BUFFER_BINDING: b = ctx->pack.buffer; break;
    case GL_PIXEL_UNPACK_BUFFER_BINDING: b = ctx->unpack.buffer; break;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: b = as->element_buffer; break;
    case GL_VERTEX_ARRAY_BUFFER_BINDING: b = as->vertex.buffer; break;
    case GL_NORMAL_ARRAY_BUFFER_BINDING: b = as->normal.buffer; break;
    case GL_COLOR_ARRAY_BUFFER_BINDING: b = as->color.buffer; break;
    case GL_INDEX_ARRAY_BUFFER_BINDING: b = as->index.buffer; break;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: b = as->texcoord[as->client_active_texture].buffer; break;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: b = as->edgeflag.buffer; break;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: b = as->secondary.buffer; break;
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: b = as->fogcoord.buffer; break;
    default: break;
    }
    out->v[0] = b ? b->name : 0;
}

/* ---- the GL_ARB_vertex_buffer_object names (the same commands) ---- */

SGL_EXPORT void GLAPIENTRY glGenBuffersARB(GLsizei n, GLuint *buffers) { glGenBuffers(n, buffers); }
SGL_EXPORT void GLAPIENTRY glDeleteBuffersARB(GLsizei n, const GLuint *buffers) { glDeleteBuffers(n, buffers); }
SGL_EXPORT GLboolean GLAPIENTRY glIsBufferARB(GLuint buffer) { return glIsBuffer(buffer); }
SGL_EXPORT void GLAPIENTRY glBindBufferARB(GLenum target, GLuint buffer) { glBindBuffer(target, buffer); }
SGL_EXPORT void GLAPIENTRY glBufferDataARB(GLenum target, GLsizeiptr size, const GLvoid *data, GLenum usage)
{
    glBufferData(target, size, data, usage);
}
SGL_EXPORT void GLAPIENTRY glBufferSubDataARB(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid *data)
{
    glBufferSubData(target, offset, size, data);
}
SGL_EXPORT void GLAPIENTRY glGetBufferSubDataARB(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid *data)
{
    glGetBufferSubData(target, offset, size, data);
}
SGL_EXPORT GLvoid *GLAPIENTRY glMapBufferARB(GLenum target, GLenum access) { return glMapBuffer(target, access); }
SGL_EXPORT GLboolean GLAPIENTRY glUnmapBufferARB(GLenum target) { return glUnmapBuffer(target); }
SGL_EXPORT void GLAPIENTRY glGetBufferParameterivARB(GLenum target, GLenum pname, GLint *params)
{
    glGetBufferParameteriv(target, pname, params);
}
SGL_EXPORT void GLAPIENTRY glGetBufferPointervARB(GLenum target, GLenum pname, GLvoid **params)
{
    glGetBufferPointerv(target, pname, params);
}
