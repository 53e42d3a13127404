/* Shader and program objects (GL 2.1 spec 2.15.1 "Shader Objects", 2.15.2
 * "Program Objects", 6.1.14 "Shader and Program Queries";
 * GL_ARB_shader_objects' handle-based names).
 *
 * Shaders and programs share one name space (spec 2.15: "the name space for
 * shader objects and program objects is shared"), which lives with the
 * other shared objects in the context's share group (state/shared.h:
 * sgl_shared.shader_objects), guarded by the group's lock. Deletion is
 * deferred as the spec says: a shader attached to a program is only flagged
 * (DELETE_STATUS) until it is detached from every program, and a program
 * current in some context is only flagged until no context uses it. */
#ifndef SGL_API_SHADER_OBJECT_H
#define SGL_API_SHADER_OBJECT_H

#include "state/context.h"

typedef enum sgl_glsl_object_kind {
    SGL_GLSL_OBJECT_ANY = 0,     /* in lookups only: either kind */
    SGL_GLSL_OBJECT_SHADER = 1,
    SGL_GLSL_OBJECT_PROGRAM = 2,
} sgl_glsl_object_kind;

typedef struct sgl_shader_object {
    sgl_glsl_object_kind kind; /* first member: the name map holds both kinds */
    GLuint name;
    GLenum type;               /* GL_VERTEX_SHADER or GL_FRAGMENT_SHADER */
    bool delete_pending;       /* GL_DELETE_STATUS */
    int attach_count;          /* programs it is attached to */
    char *source;              /* NUL-terminated concatenation; NULL before glShaderSource */
    size_t source_length;      /* without the NUL */
    bool compile_status;       /* GL_COMPILE_STATUS */
    char *info_log;            /* NULL: no log */
    void *compiled;            /* the compiler's result for the linker (api/shader_compile.c) */
} sgl_shader_object;

typedef struct sgl_attrib_binding {
    char *name;
    GLuint index;
} sgl_attrib_binding;

typedef struct sgl_program_object {
    sgl_glsl_object_kind kind; /* first member */
    GLuint name;
    bool delete_pending;       /* GL_DELETE_STATUS */
    int use_count;             /* contexts in which it is current */
    sgl_shader_object **shaders; /* attached, in attach order */
    int shader_count, shader_cap;
    sgl_attrib_binding *bindings; /* glBindAttribLocation, used at the next link */
    int binding_count, binding_cap;
    bool link_status;          /* GL_LINK_STATUS */
    bool validate_status;      /* GL_VALIDATE_STATUS */
    char *info_log;
    struct sgl_glsl_program *linked; /* the linker's result (glsl/program.h), one reference; NULL unlinked */
} sgl_program_object;

/* Looks up a program by name, raising GL_INVALID_VALUE (no object) or
 * GL_INVALID_OPERATION (a shader) when it is not one. Takes the share
 * group's lock whatever the result: call sgl_shader_objects_unlock after. */
SGL_HIDDEN sgl_program_object *sgl_program_lookup(sgl_context *ctx, GLuint name);
SGL_HIDDEN void sgl_shader_objects_unlock(sgl_context *ctx);

/* What the linker knows of a linked program's uniforms and attributes
 * (api/program_tables.c, over glsl/program.h's tables): a variable's
 * location by name (-1: none), storing values at a location of the
 * executable in use, reading them back from a linked program, and the
 * active variables by index. GL_NO_ERROR or the error to raise. */
struct sgl_glsl_program;
SGL_HIDDEN GLint sgl_program_uniform_location(const sgl_program_object *p, const char *name);
SGL_HIDDEN GLint sgl_program_attrib_location(const sgl_program_object *p, const char *name);
/* components: the vector size, or columns * 10 + rows for matrices
 * (base_type GL_FLOAT_MAT2 marks a glUniformMatrix*). */
SGL_HIDDEN GLenum sgl_program_set_uniform(struct sgl_glsl_program *exe, GLint location, GLsizei count,
                                          int components, GLenum base_type, const void *values, bool transpose);
SGL_HIDDEN GLenum sgl_program_get_uniform(const sgl_program_object *p, GLint location, GLenum base_type,
                                          void *params);
/* glGetActiveUniform (count_pname GL_ACTIVE_UNIFORMS) / glGetActiveAttrib
 * (GL_ACTIVE_ATTRIBUTES): false when index is not an active variable. */
SGL_HIDDEN bool sgl_program_active_variable(const sgl_program_object *p, GLenum count_pname, GLuint index,
                                            GLsizei buf_size, GLsizei *length, GLint *size, GLenum *type,
                                            GLchar *name);

/* The compiler and linker behind glCompileShader/glLinkProgram
 * (api/shader_compile.c): they set the status, the info log and the
 * compiled/linked forms, freeing what was there. es: the shader is an
 * OpenGL ES 2.0 context's, in GLSL ES 1.00 (api/gles2.h). */
SGL_HIDDEN void sgl_shader_compile(sgl_shader_object *shader, bool es);
SGL_HIDDEN void sgl_program_link(sgl_program_object *program, bool es);
SGL_HIDDEN void sgl_program_validate(sgl_context *ctx, sgl_program_object *program);
/* glBegin, the draws and glRasterPos: GL_INVALID_OPERATION (false) when the program in
 * use has samplers of different types on one texture unit (GL 2.0 spec
 * 2.15.4 "Validation"). */
SGL_HIDDEN bool sgl_program_check_draw(sgl_context *ctx);
SGL_HIDDEN void sgl_shader_compiled_free(void *compiled);
SGL_HIDDEN void sgl_program_linked_free(struct sgl_glsl_program *linked);

/* Active attributes/uniforms counts and name lengths of a linked program
 * (GL_ACTIVE_*): false when the linker has no answer (not linked). */
SGL_HIDDEN bool sgl_program_linked_param(const sgl_program_object *p, GLenum pname, GLint *out);

/* GL_CURRENT_PROGRAM for glGet (api/get_table.c). */
struct sgl_get_values;
SGL_HIDDEN void sgl_program_get_current(sgl_context *ctx, GLenum pname, struct sgl_get_values *out);

/* Frees every object of a share group's name space (state/shared.c, when
 * the last context of the group goes). */
SGL_HIDDEN void sgl_shader_objects_free_all(struct sgl_name_map *map);
/* Releases ctx's current program and executable (context destruction). */
SGL_HIDDEN void sgl_program_release_context(sgl_context *ctx);
/* Makes the program's linked executable (NULL: fixed function) the one ctx
 * runs, holding a reference (glUseProgram, a successful relink). */
SGL_HIDDEN void sgl_program_install_executable(sgl_context *ctx, const sgl_program_object *p);

#endif
