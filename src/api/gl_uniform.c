/* Uniforms and vertex-attribute locations of program objects (GL 2.1 spec
 * 2.15.3 "Shader Variables": glGetUniformLocation, glUniform*,
 * glGetActiveUniform, glGetUniform*, glBindAttribLocation,
 * glGetAttribLocation, glGetActiveAttrib).
 *
 * These commands check what the spec asks of their arguments and of the
 * program (current, linked), and leave the variables themselves to the
 * linker's tables (api/program_tables.c: sgl_program_uniform_location,
 * sgl_program_set_uniform ...). glUniform* and glUseProgram are compiled
 * into display lists (spec 5.4 does not exempt them). */
#include "api/dlist_wrap.h"
#include "api/impl_limits.h"
#include "api/shader_object.h"
#include "state/shared.h"

#include <stdlib.h>
#include <string.h>

/* ---- glUniform* (spec 2.15.3 "Loading Uniform Variables") ---- */

/* The checks every glUniform* makes before the linker's table is asked:
 * a negative count is GL_INVALID_VALUE; no current program is
 * GL_INVALID_OPERATION; location -1 is silently ignored. The values go to
 * the executable in use (which a failed relink of the current program
 * keeps, spec 2.15.2). */
static void load_uniform(GLint location, GLsizei count, int components, GLenum base_type, const void *values,
                         bool transpose)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (count < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "count is negative");
        return;
    }
    sgl_program_object *p = ctx->program.current;
    if (!p) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "no program object is in use (spec 2.15.3)");
        return;
    }
    if (location == -1) return;
    pthread_mutex_lock(&ctx->shared->lock);
    GLenum err =
        sgl_program_set_uniform(ctx->program.executable, location, count, components, base_type, values, transpose);
    pthread_mutex_unlock(&ctx->shared->lock);
    if (err == GL_INVALID_VALUE)
        sgl_error_why(ctx, err, "a sampler's value is not a texture image unit");
    else if (err != GL_NO_ERROR)
        sgl_error_why(ctx, err, "no uniform of this type and size at the location");
}

#define UNIFORM_SCALARS(N, SUFFIX, CTYPE, BASE, ...)                                  \
    SGL_API(glUniform##N##SUFFIX)(GLint location, __VA_ARGS__)                       \
    {                                                                                 \
        const CTYPE v[N] = {UNIFORM_ARGS_##N};                                        \
        load_uniform(location, 1, N, BASE, v, false);                                 \
    }                                                                                 \
    SGL_API(glUniform##N##SUFFIX##v)(GLint location, GLsizei count, const CTYPE *value) \
    {                                                                                 \
        load_uniform(location, count, N, BASE, value, false);                         \
    }
#define UNIFORM_ARGS_1 v0
#define UNIFORM_ARGS_2 v0, v1
#define UNIFORM_ARGS_3 v0, v1, v2
#define UNIFORM_ARGS_4 v0, v1, v2, v3

UNIFORM_SCALARS(1, f, GLfloat, GL_FLOAT, GLfloat v0)
UNIFORM_SCALARS(2, f, GLfloat, GL_FLOAT, GLfloat v0, GLfloat v1)
UNIFORM_SCALARS(3, f, GLfloat, GL_FLOAT, GLfloat v0, GLfloat v1, GLfloat v2)
UNIFORM_SCALARS(4, f, GLfloat, GL_FLOAT, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3)
UNIFORM_SCALARS(1, i, GLint, GL_INT, GLint v0)
UNIFORM_SCALARS(2, i, GLint, GL_INT, GLint v0, GLint v1)
UNIFORM_SCALARS(3, i, GLint, GL_INT, GLint v0, GLint v1, GLint v2)
UNIFORM_SCALARS(4, i, GLint, GL_INT, GLint v0, GLint v1, GLint v2, GLint v3)

/* Matrices: components = columns * 10 + rows, so the linker knows the shape
 * (GL 2.1 adds the non-square ones). */
#define UNIFORM_MATRIX(NAME, COLS, ROWS)                                                          \
    SGL_API(NAME)(GLint location, GLsizei count, GLboolean transpose, const GLfloat *value)      \
    {                                                                                             \
        load_uniform(location, count, (COLS) * 10 + (ROWS), GL_FLOAT_MAT2, value, transpose != GL_FALSE); \
    }
UNIFORM_MATRIX(glUniformMatrix2fv, 2, 2)
UNIFORM_MATRIX(glUniformMatrix3fv, 3, 3)
UNIFORM_MATRIX(glUniformMatrix4fv, 4, 4)
UNIFORM_MATRIX(glUniformMatrix2x3fv, 2, 3)
UNIFORM_MATRIX(glUniformMatrix3x2fv, 3, 2)
UNIFORM_MATRIX(glUniformMatrix2x4fv, 2, 4)
UNIFORM_MATRIX(glUniformMatrix4x2fv, 4, 2)
UNIFORM_MATRIX(glUniformMatrix3x4fv, 3, 4)
UNIFORM_MATRIX(glUniformMatrix4x3fv, 4, 3)

/* ---- queries on a linked program ---- */

/* The program of a location/variable query: it must exist and be linked
 * (spec 2.15.3: "If program has not been successfully linked, the error
 * INVALID_OPERATION is generated"). Leaves the lock held. */
static sgl_program_object *linked_program(sgl_context *ctx, GLuint program)
{
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p && !p->link_status) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the program is not linked");
        return NULL;
    }
    return p;
}

/* glGetUniformLocation / glGetAttribLocation: -1 for no such variable. */
static GLint variable_location(GLuint program, const GLchar *name,
                               GLint (*lookup)(const sgl_program_object *, const char *))
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, -1);
    sgl_program_object *p = linked_program(ctx, program);
    GLint loc = p && name ? lookup(p, name) : -1;
    sgl_shader_objects_unlock(ctx);
    return loc;
}

SGL_EXPORT GLint GLAPIENTRY glGetUniformLocation(GLuint program, const GLchar *name)
{
    return variable_location(program, name, sgl_program_uniform_location);
}

SGL_EXPORT GLint GLAPIENTRY glGetAttribLocation(GLuint program, const GLchar *name)
{
    return variable_location(program, name, sgl_program_attrib_location);
}

static void get_uniform(GLuint program, GLint location, GLenum base_type, void *params)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_program_object *p = linked_program(ctx, program);
    if (p) {
        GLenum err = sgl_program_get_uniform(p, location, base_type, params);
        if (err != GL_NO_ERROR) sgl_error_why(ctx, err, "no active uniform at the location");
    }
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetUniformfv(GLuint program, GLint location, GLfloat *params)
{
    get_uniform(program, location, GL_FLOAT, params);
}

SGL_EXPORT void GLAPIENTRY glGetUniformiv(GLuint program, GLint location, GLint *params)
{
    get_uniform(program, location, GL_INT, params);
}

/* glGetActiveUniform/glGetActiveAttrib: index counts the active variables
 * the linker found (GL_ACTIVE_UNIFORMS / GL_ACTIVE_ATTRIBUTES); past them
 * (or for a program that is not linked) is GL_INVALID_VALUE (spec 2.15.3). */
static void get_active(GLuint program, GLuint index, GLsizei bufSize, GLenum count_pname, GLsizei *length,
                       GLint *size, GLenum *type, GLchar *name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (bufSize < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "bufSize is negative");
        return;
    }
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (p && !sgl_program_active_variable(p, count_pname, index, bufSize, length, size, type, name))
        sgl_error_why(ctx, GL_INVALID_VALUE, "index is not of an active variable");
    sgl_shader_objects_unlock(ctx);
}

SGL_EXPORT void GLAPIENTRY glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length,
                                              GLint *size, GLenum *type, GLchar *name)
{
    get_active(program, index, bufSize, GL_ACTIVE_UNIFORMS, length, size, type, name);
}

SGL_EXPORT void GLAPIENTRY glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei *length,
                                             GLint *size, GLenum *type, GLchar *name)
{
    get_active(program, index, bufSize, GL_ACTIVE_ATTRIBUTES, length, size, type, name);
}

/* ---- glBindAttribLocation (spec 2.15.3 "Vertex Attributes") ---- */

SGL_EXPORT void GLAPIENTRY glBindAttribLocation(GLuint program, GLuint index, const GLchar *name)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (index >= SGL_MAX_VERTEX_ATTRIBS) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
        return;
    }
    sgl_program_object *p = sgl_program_lookup(ctx, program);
    if (!p || !name) goto out;
    if (strncmp(name, "gl_", 3) == 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "names starting with gl_ are reserved");
        goto out;
    }
    /* The binding takes effect at the next link; a new one for the same
     * name replaces the old. */
    for (int i = 0; i < p->binding_count; i++) {
        if (strcmp(p->bindings[i].name, name) == 0) {
            p->bindings[i].index = index;
            goto out;
        }
    }
    if (p->binding_count == p->binding_cap) {
        int cap = p->binding_cap ? p->binding_cap * 2 : 4;
        sgl_attrib_binding *grown = realloc(p->bindings, (size_t)cap * sizeof *grown);
        if (!grown) goto oom;
        p->bindings = grown;
        p->binding_cap = cap;
    }
    char *copy = strdup(name);
    if (!copy) goto oom;
    p->bindings[p->binding_count].name = copy;
    p->bindings[p->binding_count].index = index;
    p->binding_count++;
    goto out;
oom:
    sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the attribute binding");
out:
    sgl_shader_objects_unlock(ctx);
}
