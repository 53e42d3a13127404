/* Shader and program objects: creation, sources, attachment, deferred
 * deletion, glUseProgram and the object queries (GL 2.1 spec 2.15.1,
 * 2.15.2, 6.1.14; GL_ARB_shader_objects for the handle-based names). The
 * compiler and linker behind glCompileShader/glLinkProgram are in
 * api/shader_compile.c; uniforms and attribute locations in
 * api/gl_uniform.c.
 *
 * Errors for names (spec 2.15.1/2.15.2 and the ARB_shader_objects error
 * list, as Mesa gives them): a name that is neither a shader nor a program
 * is GL_INVALID_VALUE; the name of the other kind of object is
 * GL_INVALID_OPERATION. */
#include "api/gles2.h"
#include "api/shader_object.h"
#include "api/dlist_wrap.h"
#include "api/get_table.h"
#include "api/impl_limits.h"
#include "glsl/program.h"
#include "state/shared.h"

#include <stdlib.h>
#include <string.h>

/* ---- the name space (callers hold shared->lock) ---- */

static sgl_glsl_object_kind *find_object(sgl_context *ctx, GLuint name)
{
    return name ? sgl_name_map_find(&ctx->shared->shader_objects, name) : NULL;
}

static void shader_free(sgl_shader_object *s)
{
    free(s->source);
    free(s->info_log);
    sgl_shader_compiled_free(s->compiled);
    free(s);
}

/* Deletes the shader when nothing keeps it: flagged and attached nowhere. */
static void shader_collect(sgl_shared *sh, sgl_shader_object *s)
{
    if (!s->delete_pending || s->attach_count > 0) return;
    sgl_name_map_remove(&sh->shader_objects, s->name);
    shader_free(s);
}

/* The program's own memory; the shaders it holds are detached first. */
static void program_free(sgl_shared *sh, sgl_program_object *p)
{
    for (int i = 0; i < p->shader_count; i++) {
        p->shaders[i]->attach_count--;
        if (sh) shader_collect(sh, p->shaders[i]);
    }
    free(p->shaders);
    for (int i = 0; i < p->binding_count; i++) free(p->bindings[i].name);
    free(p->bindings);
    free(p->info_log);
    sgl_program_linked_free(p->linked);
    free(p);
}

static void program_collect(sgl_shared *sh, sgl_program_object *p)
{
    if (!p->delete_pending || p->use_count > 0) return;
    sgl_name_map_remove(&sh->shader_objects, p->name);
    program_free(sh, p);
}

void sgl_shader_objects_free_all(sgl_name_map *map)
{
    /* Programs first: freeing one updates its shaders' attach counts. */
    for (size_t i = 0; i < map->count; i++) {
        sgl_glsl_object_kind *o = map->e[i].obj;
        if (*o == SGL_GLSL_OBJECT_PROGRAM) {
            program_free(NULL, (sgl_program_object *)o);
            map->e[i].obj = NULL;
        }
    }
    for (size_t i = 0; i < map->count; i++)
        if (map->e[i].obj) shader_free(map->e[i].obj);
    free(map->e);
    memset(map, 0, sizeof *map);
}

/* The object named `name`, lock held: NULL with GL_INVALID_VALUE when
 * there is none, and, unless `kind` is SGL_GLSL_OBJECT_ANY, NULL with
 * GL_INVALID_OPERATION when it is the other kind of object. */
static sgl_glsl_object_kind *find_checked(sgl_context *ctx, GLuint name, sgl_glsl_object_kind kind)
{
    sgl_glsl_object_kind *o = find_object(ctx, name);
    if (!o) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "not the name of a shader or program object");
        return NULL;
    }
    if (kind != SGL_GLSL_OBJECT_ANY && *o != kind) {
        sgl_error_why(ctx, GL_INVALID_OPERATION,
                      kind == SGL_GLSL_OBJECT_SHADER ? "the name of a program object, not a shader"
                                                     : "the name of a shader object, not a program");
        return NULL;
    }
    return o;
}

/* Looks up a shader by name, raising the spec's error when the name is not
 * one. Takes the lock; the caller unlocks (sgl_shader_objects_unlock)
 * whatever the result. */
static sgl_shader_object *lookup_shader(sgl_context *ctx, GLuint name)
{
    pthread_mutex_lock(&ctx->shared->lock);
    return (sgl_shader_object *)find_checked(ctx, name, SGL_GLSL_OBJECT_SHADER);
}

sgl_program_object *sgl_program_lookup(sgl_context *ctx, GLuint name)
{
    pthread_mutex_lock(&ctx->shared->lock);
    return (sgl_program_object *)find_checked(ctx, name, SGL_GLSL_OBJECT_PROGRAM);
}

void sgl_shader_objects_unlock(sgl_context *ctx) { pthread_mutex_unlock(&ctx->shared->lock); }

/* Stores a new object under the lowest free name; 0 when out of memory. */
static GLuint insert_object(sgl_context *ctx, sgl_glsl_object_kind *o, GLuint *name_field)
{
    sgl_name_map *m = &ctx->shared->shader_objects;
    GLuint name = sgl_name_map_free_run(m, 1);
    if (!name || sgl_name_map_set(m, name, o) == (void *)-1) return 0;
    *name_field = name;
    return name;
}

/* ---- creation and deletion ---- */

SGL_EXPORT GLuint GLAPIENTRY glCreateShader(GLenum type)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    if (type != GL_VERTEX_SHADER && type != GL_FRAGMENT_SHADER) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not GL_VERTEX_SHADER or GL_FRAGMENT_SHADER");
        return 0;
    }
    sgl_shader_object *s = calloc(1, sizeof *s);
    if (!s) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the shader object");
        return 0;
    }
    s->kind = SGL_GLSL_OBJECT_SHADER;
    s->type = type;
    pthread_mutex_lock(&ctx->shared->lock);
    GLuint name = insert_object(ctx, &s->kind, &s->name);
    sgl_shader_objects_unlock(ctx);
    if (!name) {
        free(s);
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the shader name");
    }
    return name;
}

SGL_EXPORT GLuint GLAPIENTRY glCreateProgram(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    sgl_program_object *p = calloc(1, sizeof *p);
    if (!p) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the program object");
        return 0;
    }
    p->kind = SGL_GLSL_OBJECT_PROGRAM;
    pthread_mutex_lock(&ctx->shared->lock);
    GLuint name = insert_object(ctx, &p->kind, &p->name);
    sgl_shader_objects_unlock(ctx);
    if (!name) {
        free(p);
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the program name");
    }
    return name;
}

/* ARB_shader_objects: handles are the same names (GLhandleARB is an
 * unsigned int on this platform); the registry's aliases
 * (glCreateShaderObjectARB = glCreateShader ...) are exported as the core
 * functions (cmake/gen_alias_defsyms.cmake). */

static void delete_shader_locked(sgl_context *ctx, sgl_shader_object *s)
{
    s->delete_pending = true;
    shader_collect(ctx->shared, s);
}

static void delete_program_locked(sgl_context *ctx, sgl_program_object *p)
{
    p->delete_pending = true;
    program_collect(ctx->shared, p);
}

SGL_EXPORT void GLAPIENTRY glDeleteShader(GLuint shader)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (shader == 0) return; /* spec 2.15.1: 0 is silently ignored */
    sgl_shader_object *s = lookup_shader(ctx, shader);
    if (s) delete_shader_locked(ctx, s);
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glDeleteProgram(GLuint program)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (program == 0) return;
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p) delete_program_locked(ctx, p);
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glDeleteObjectARB(GLhandleARB obj)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (obj == 0) return;
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_glsl_object_kind *o = find_checked(ctx, obj, SGL_GLSL_OBJECT_ANY);
    if (o && *o == SGL_GLSL_OBJECT_SHADER)
        delete_shader_locked(ctx, (sgl_shader_object *)o);
    else if (o)
        delete_program_locked(ctx, (sgl_program_object *)o);
    sgl_shader_objects_unlock(ctx);
}

static GLboolean is_kind(GLuint name, sgl_glsl_object_kind kind)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_glsl_object_kind *o = find_object(ctx, name);
    GLboolean r = o && *o == kind;
    sgl_shader_objects_unlock(ctx);
    return r;
}

SGL_EXPORT GLboolean GLAPIENTRY glIsShader(GLuint shader) { return is_kind(shader, SGL_GLSL_OBJECT_SHADER); }
SGL_EXPORT GLboolean GLAPIENTRY glIsProgram(GLuint program) { return is_kind(program, SGL_GLSL_OBJECT_PROGRAM); }

/* ---- sources and compilation ---- */

SGL_EXPORT void GLAPIENTRY glShaderSource(GLuint shader, GLsizei count, const GLchar *const *string,
                                          const GLint *length)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_shader_object *s = lookup_shader(ctx, shader);
    if (!s) goto out;
    if (count < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "count is negative");
        goto out;
    }
    /* Spec 2.15.1: the strings are concatenated; a NULL length array or a
     * negative length means NUL-terminated. */
    size_t total = 0;
    for (GLsizei i = 0; i < count; i++) {
        if (!string || !string[i]) {
            sgl_error_why(ctx, GL_INVALID_VALUE, "a source string is NULL");
            goto out;
        }
        total += length && length[i] >= 0 ? (size_t)length[i] : strlen(string[i]);
    }
    char *src = malloc(total + 1);
    if (!src) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the shader source");
        goto out;
    }
    size_t at = 0;
    for (GLsizei i = 0; i < count; i++) {
        size_t n = length && length[i] >= 0 ? (size_t)length[i] : strlen(string[i]);
        memcpy(src + at, string[i], n);
        at += n;
    }
    src[at] = '\0';
    free(s->source);
    s->source = src;
    s->source_length = total;
out:
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glCompileShader(GLuint shader)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_shader_object *s = lookup_shader(ctx, shader);
    /* Compiling under the share group's lock keeps another thread from
     * replacing the source meanwhile; compilation touches no other object. */
    if (s) sgl_shader_compile(s, sgl_is_gles2(ctx));
    sgl_shader_objects_unlock(ctx);
}

/* Copies text (may be NULL: empty) into buf of buf_size as the Get*InfoLog
 * and GetShaderSource queries do (spec 6.1.14): at most buf_size - 1
 * characters and a NUL, *length = the characters written without the NUL. */
static void copy_string_out(const char *text, GLsizei buf_size, GLsizei *length, GLchar *buf)
{
    size_t n = text ? strlen(text) : 0;
    if (buf_size <= 0 || !buf) {
        if (length) *length = 0;
        return;
    }
    if (n > (size_t)buf_size - 1) n = (size_t)buf_size - 1;
    if (n) memcpy(buf, text, n);
    buf[n] = '\0';
    if (length) *length = (GLsizei)n;
}

typedef enum string_owner { OWNER_SHADER, OWNER_PROGRAM, OWNER_EITHER } string_owner;

/* The string queries: glGetShaderSource (source = true) and the info logs
 * of a shader, a program, or (ARB_shader_objects) either. */
static void get_object_string(GLuint name, string_owner owner, bool source, GLsizei buf_size, GLsizei *length,
                              GLchar *out)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (buf_size < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "the buffer size is negative");
        return;
    }
    bool found = false;
    const char *text = NULL;
    if (owner == OWNER_SHADER) {
        sgl_shader_object *s = lookup_shader(ctx, name);
        found = s != NULL;
        if (s) text = source ? s->source : s->info_log;
    } else if (owner == OWNER_PROGRAM) {
        sgl_program_object *p = sgl_program_lookup(ctx, name);
        found = p != NULL;
        if (p) text = p->info_log;
    } else {
        pthread_mutex_lock(&ctx->shared->lock);
        sgl_glsl_object_kind *o = find_checked(ctx, name, SGL_GLSL_OBJECT_ANY);
        found = o != NULL;
        if (o)
            text = *o == SGL_GLSL_OBJECT_SHADER ? ((sgl_shader_object *)o)->info_log
                                                : ((sgl_program_object *)o)->info_log;
    }
    if (found) copy_string_out(text, buf_size, length, out);
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *source)
{
    get_object_string(shader, OWNER_SHADER, true, bufSize, length, source);
}

SGL_EXPORT void GLAPIENTRY glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *infoLog)
{
    get_object_string(shader, OWNER_SHADER, false, bufSize, length, infoLog);
}

SGL_EXPORT void GLAPIENTRY glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei *length, GLchar *infoLog)
{
    get_object_string(program, OWNER_PROGRAM, false, bufSize, length, infoLog);
}

SGL_EXPORT void GLAPIENTRY glGetInfoLogARB(GLhandleARB obj, GLsizei maxLength, GLsizei *length, GLcharARB *infoLog)
{
    get_object_string(obj, OWNER_EITHER, false, maxLength, length, infoLog);
}

/* ---- attachment ---- */

static int attached_index(const sgl_program_object *p, const sgl_shader_object *s)
{
    for (int i = 0; i < p->shader_count; i++)
        if (p->shaders[i] == s) return i;
    return -1;
}

/* Looks up a program and a shader for glAttachShader/glDetachShader. The
 * program is checked first, as Mesa does. Leaves the lock held. */
static bool lookup_pair(sgl_context *ctx, GLuint program, GLuint shader, sgl_program_object **pp,
                        sgl_shader_object **ps)
{
    *pp = sgl_program_lookup(ctx, program);
    if (!*pp) return false;
    *ps = (sgl_shader_object *)find_checked(ctx, shader, SGL_GLSL_OBJECT_SHADER);
    return *ps != NULL;
}

SGL_EXPORT void GLAPIENTRY glAttachShader(GLuint program, GLuint shader)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p;
    sgl_shader_object *s;
    if (!lookup_pair(ctx, program, shader, &p, &s)) goto out;
    if (attached_index(p, s) >= 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the shader is already attached to the program");
        goto out;
    }
    /* OpenGL ES 2.0 §2.10.3: one shader object per stage ("INVALID_OPERATION
     * ... if a shader of the same type is already attached"). */
    for (int i = 0; sgl_is_gles2(ctx) && i < p->shader_count; i++)
        if (p->shaders[i]->type == s->type) {
            sgl_error_why(ctx, GL_INVALID_OPERATION, "a shader of the same type is already attached (OpenGL ES)");
            goto out;
        }
    if (p->shader_count == p->shader_cap) {
        int cap = p->shader_cap ? p->shader_cap * 2 : 4;
        sgl_shader_object **grown = realloc(p->shaders, (size_t)cap * sizeof *grown);
        if (!grown) {
            sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to attach the shader");
            goto out;
        }
        p->shaders = grown;
        p->shader_cap = cap;
    }
    p->shaders[p->shader_count++] = s;
    s->attach_count++;
out:
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glDetachShader(GLuint program, GLuint shader)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p;
    sgl_shader_object *s;
    if (!lookup_pair(ctx, program, shader, &p, &s)) goto out;
    int i = attached_index(p, s);
    if (i < 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the shader is not attached to the program");
        goto out;
    }
    memmove(p->shaders + i, p->shaders + i + 1, (size_t)(p->shader_count - i - 1) * sizeof *p->shaders);
    p->shader_count--;
    s->attach_count--;
    shader_collect(ctx->shared, s); /* a flagged shader goes with its last program */
out:
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei *count, GLuint *shaders)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (maxCount < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "maxCount is negative");
        return;
    }
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p) {
        GLsizei n = 0;
        for (; n < maxCount && n < p->shader_count; n++)
            if (shaders) shaders[n] = p->shaders[n]->name;
        if (count) *count = n;
    }
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetAttachedObjectsARB(GLhandleARB containerObj, GLsizei maxCount, GLsizei *count,
                                                   GLhandleARB *obj)
{
    glGetAttachedShaders(containerObj, maxCount, count, obj);
}

/* ---- link, validate, use ---- */

SGL_EXPORT void GLAPIENTRY glLinkProgram(GLuint program)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p) sgl_program_link(p, sgl_is_gles2(ctx));
    /* Spec 2.15.2: relinking the program in use installs the new
     * executable; a failed relink leaves the old one running. */
    if (p && p == ctx->program.current && p->link_status) sgl_program_install_executable(ctx, p);
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glValidateProgram(GLuint program)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p) sgl_program_validate(ctx, p);
    sgl_shader_objects_unlock(ctx);
}

void sgl_program_install_executable(sgl_context *ctx, const sgl_program_object *p)
{
    sgl_glsl_program *old = ctx->program.executable;
    ctx->program.executable = p ? sgl_glsl_program_ref(p->linked) : NULL;
    sgl_glsl_program_unref(old);
}

/* Makes p (may be NULL) ctx's current program, running its executable; the
 * previous program may go if it was flagged for deletion. Lock held. */
static void set_current(sgl_context *ctx, sgl_program_object *p)
{
    sgl_program_object *old = ctx->program.current;
    /* UseProgram again after a relink picks up the new executable */
    sgl_program_install_executable(ctx, p);
    if (old == p) return;
    if (p) p->use_count++;
    ctx->program.current = p;
    if (old) {
        old->use_count--;
        program_collect(ctx->shared, old);
    }
}

/* Compiled into display lists (spec 5.4 does not list it). */
SGL_API(glUseProgram)(GLuint program)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (program == 0) {
        pthread_mutex_lock(&ctx->shared->lock);
        set_current(ctx, NULL);
        sgl_shader_objects_unlock(ctx);
        return;
    }
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p && !p->link_status)
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the program is not linked successfully (spec 2.15.2)");
    else if (p)
        set_current(ctx, p);
    sgl_shader_objects_unlock(ctx);
}

void sgl_program_release_context(sgl_context *ctx)
{
    if (!ctx->program.current && !ctx->program.executable) return;
    pthread_mutex_lock(&ctx->shared->lock);
    set_current(ctx, NULL);
    pthread_mutex_unlock(&ctx->shared->lock);
}

void sgl_program_get_current(sgl_context *ctx, GLenum pname, sgl_get_values *out)
{
    (void)pname;
    out->v[0] = ctx->program.current ? ctx->program.current->name : 0;
}

SGL_EXPORT GLhandleARB GLAPIENTRY glGetHandleARB(GLenum pname)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    if (pname != GL_PROGRAM_OBJECT_ARB) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not GL_PROGRAM_OBJECT_ARB");
        return 0;
    }
    return ctx->program.current ? ctx->program.current->name : 0;
}

/* ---- glGetShaderiv, glGetProgramiv ---- */

static GLint log_length(const char *log) { return log && *log ? (GLint)strlen(log) + 1 : 0; }

/* Returns false for a pname that is not a shader parameter. */
static bool shader_param(const sgl_shader_object *s, GLenum pname, GLint *out)
{
    switch (pname) {
    case GL_SHADER_TYPE: *out = (GLint)s->type; return true;
    case GL_DELETE_STATUS: *out = s->delete_pending; return true;
    case GL_COMPILE_STATUS: *out = s->compile_status; return true;
    case GL_INFO_LOG_LENGTH: *out = log_length(s->info_log); return true;
    case GL_SHADER_SOURCE_LENGTH: *out = s->source ? (GLint)s->source_length + 1 : 0; return true;
    default: return false;
    }
}

static bool program_param(const sgl_program_object *p, GLenum pname, GLint *out)
{
    switch (pname) {
    case GL_DELETE_STATUS: *out = p->delete_pending; return true;
    case GL_LINK_STATUS: *out = p->link_status; return true;
    case GL_VALIDATE_STATUS: *out = p->validate_status; return true;
    case GL_INFO_LOG_LENGTH: *out = log_length(p->info_log); return true;
    case GL_ATTACHED_SHADERS: *out = p->shader_count; return true;
    case GL_ACTIVE_ATTRIBUTES:
    case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH:
    case GL_ACTIVE_UNIFORMS:
    case GL_ACTIVE_UNIFORM_MAX_LENGTH:
        if (!sgl_program_linked_param(p, pname, out)) *out = 0;
        return true;
    default: return false;
    }
}

SGL_EXPORT void GLAPIENTRY glGetShaderiv(GLuint shader, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_shader_object *s = lookup_shader(ctx, shader);
    GLint v;
    if (s && !shader_param(s, pname, &v))
        sgl_error_why(ctx, GL_INVALID_ENUM, "not a shader parameter");
    else if (s && params)
        *params = v;
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetProgramiv(GLuint program, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    GLint v;
    if (p && !program_param(p, pname, &v))
        sgl_error_why(ctx, GL_INVALID_ENUM, "not a program parameter");
    else if (p && params)
        *params = v;
    sgl_shader_objects_unlock(ctx);
}

/* ARB_shader_objects' one query for both kinds, with the ARB names of the
 * same values plus OBJECT_TYPE/SUBTYPE. */
static bool object_param(sgl_context *ctx, GLhandleARB obj, GLenum pname, GLint *out)
{
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_glsl_object_kind *o = find_checked(ctx, obj, SGL_GLSL_OBJECT_ANY);
    bool ok = false;
    if (!o) {
        /* no such object: find_checked raised the error */
    } else if (pname == GL_OBJECT_TYPE_ARB) {
        *out = *o == SGL_GLSL_OBJECT_SHADER ? GL_SHADER_OBJECT_ARB : GL_PROGRAM_OBJECT_ARB;
        ok = true;
    } else if (*o == SGL_GLSL_OBJECT_SHADER) {
        sgl_shader_object *s = (sgl_shader_object *)o;
        if (pname == GL_OBJECT_SUBTYPE_ARB) {
            *out = (GLint)s->type;
            ok = true;
        } else {
            ok = shader_param(s, pname, out);
            if (!ok) sgl_error_why(ctx, GL_INVALID_ENUM, "not a shader object parameter");
        }
    } else {
        ok = program_param((sgl_program_object *)o, pname, out);
        if (!ok) sgl_error_why(ctx, GL_INVALID_ENUM, "not a program object parameter");
    }
    sgl_shader_objects_unlock(ctx);
    return ok;
}

SGL_EXPORT void GLAPIENTRY glGetObjectParameterivARB(GLhandleARB obj, GLenum pname, GLint *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLint v;
    if (object_param(ctx, obj, pname, &v) && params) *params = v;
}

SGL_EXPORT void GLAPIENTRY glGetObjectParameterfvARB(GLhandleARB obj, GLenum pname, GLfloat *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLint v;
    if (object_param(ctx, obj, pname, &v) && params) *params = (GLfloat)v;
}
