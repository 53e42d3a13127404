/* A linked program's variables as the GL 2.1 commands see them (spec
 * 2.15.3 "Shader Variables", 6.1.14): uniform and attribute locations by
 * name, glUniform* into the uniform block with the spec's type rules,
 * glGetUniform* back out, and the active variable lists. The tables are
 * the linker's (glsl/program.h); api/gl_uniform.c does the argument and
 * program checks around these. */
#include "api/impl_limits.h"
#include "api/shader_object.h"
#include "glsl/program.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the shape of a uniform's GL type ---- */

typedef struct uniform_shape {
    GLenum base; /* GL_FLOAT, GL_INT, GL_BOOL, or GL_SAMPLER_2D for every sampler */
    int cols, rows;
} uniform_shape;

static uniform_shape shape_of(GLenum t)
{
    switch (t) {
    case GL_FLOAT: return (uniform_shape){GL_FLOAT, 1, 1};
    case GL_FLOAT_VEC2: return (uniform_shape){GL_FLOAT, 1, 2};
    case GL_FLOAT_VEC3: return (uniform_shape){GL_FLOAT, 1, 3};
    case GL_FLOAT_VEC4: return (uniform_shape){GL_FLOAT, 1, 4};
    case GL_INT: return (uniform_shape){GL_INT, 1, 1};
    case GL_INT_VEC2: return (uniform_shape){GL_INT, 1, 2};
    case GL_INT_VEC3: return (uniform_shape){GL_INT, 1, 3};
    case GL_INT_VEC4: return (uniform_shape){GL_INT, 1, 4};
    case GL_BOOL: return (uniform_shape){GL_BOOL, 1, 1};
    case GL_BOOL_VEC2: return (uniform_shape){GL_BOOL, 1, 2};
    case GL_BOOL_VEC3: return (uniform_shape){GL_BOOL, 1, 3};
    case GL_BOOL_VEC4: return (uniform_shape){GL_BOOL, 1, 4};
    case GL_FLOAT_MAT2: return (uniform_shape){GL_FLOAT, 2, 2};
    case GL_FLOAT_MAT3: return (uniform_shape){GL_FLOAT, 3, 3};
    case GL_FLOAT_MAT4: return (uniform_shape){GL_FLOAT, 4, 4};
    case GL_FLOAT_MAT2x3: return (uniform_shape){GL_FLOAT, 2, 3};
    case GL_FLOAT_MAT2x4: return (uniform_shape){GL_FLOAT, 2, 4};
    case GL_FLOAT_MAT3x2: return (uniform_shape){GL_FLOAT, 3, 2};
    case GL_FLOAT_MAT3x4: return (uniform_shape){GL_FLOAT, 3, 4};
    case GL_FLOAT_MAT4x2: return (uniform_shape){GL_FLOAT, 4, 2};
    case GL_FLOAT_MAT4x3: return (uniform_shape){GL_FLOAT, 4, 3};
    default: return (uniform_shape){GL_SAMPLER_2D, 1, 1};
    }
}

/* ---- locations ---- */

/* "name[N]": the length of name and N; -1 when there is no well-formed
 * trailing index. */
static long trailing_index(const char *name, size_t *base_len)
{
    size_t n = strlen(name);
    *base_len = n;
    if (n < 3 || name[n - 1] != ']')
        return -1;
    const char *open = strrchr(name, '[');
    if (!open || open + 1 == name + n - 1)
        return -1;
    long v = 0;
    for (const char *c = open + 1; c < name + n - 1; c++) {
        if (*c < '0' || *c > '9' || v > INT_MAX / 10)
            return -1;
        v = v * 10 + (*c - '0');
    }
    *base_len = (size_t)(open - name);
    return v;
}

/* Spec 2.15.3: "a" or "a[0]" is an array's first element, "a[i]" its
 * element i; struct members by their full names ("s.f", "l[1].c").
 * Names starting with "gl_" have no location. */
GLint sgl_program_uniform_location(const sgl_program_object *p, const char *name)
{
    const sgl_glsl_program *x = p->linked;
    if (!x || !strncmp(name, "gl_", 3))
        return -1;
    size_t base_len;
    long index = trailing_index(name, &base_len);
    for (int i = 0; i < x->uniform_count; i++) {
        const sgl_glsl_uniform *u = &x->uniforms[i];
        if (u->builtin)
            continue;
        size_t len = strlen(u->name);
        bool array = len > 3 && !strcmp(u->name + len - 3, "[0]");
        if (!array) {
            if (!strcmp(u->name, name))
                return u->location;
            continue;
        }
        len -= 3; /* the array's name without "[0]" */
        if (index < 0 && strlen(name) == len && !strncmp(u->name, name, len))
            return u->location;
        if (index >= 0 && base_len == len && !strncmp(u->name, name, len) && index < u->size)
            return u->location + (GLint)index;
    }
    return -1;
}

GLint sgl_program_attrib_location(const sgl_program_object *p, const char *name)
{
    const sgl_glsl_program *x = p->linked;
    if (!x || !strncmp(name, "gl_", 3))
        return -1; /* conventional attributes have no generic location */
    for (int i = 0; i < x->attribute_count; i++)
        if (!strcmp(x->attributes[i].name, name))
            return x->attributes[i].location;
    return -1;
}

/* ---- glUniform* (spec 2.15.3 "Loading Uniform Variables") ---- */

/* Whether command (components, base_type) may load a uniform of shape s:
 * the same size; floats for float and bool uniforms, ints for int and
 * bool ones and for samplers (glUniform1i only); matrices only with the
 * glUniformMatrix of their shape. */
static bool command_fits(uniform_shape s, int components, GLenum base_type)
{
    if (base_type == GL_FLOAT_MAT2)
        return s.base == GL_FLOAT && s.cols > 1 && components == s.cols * 10 + s.rows;
    if (s.cols > 1 || components != s.rows)
        return false;
    if (base_type == GL_FLOAT)
        return s.base == GL_FLOAT || s.base == GL_BOOL;
    return s.base == GL_INT || s.base == GL_BOOL || s.base == GL_SAMPLER_2D;
}

static uint32_t word_from(const void *values, size_t k, GLenum base_type, GLenum to)
{
    uint32_t w;
    if (base_type == GL_INT) {
        GLint v = ((const GLint *)values)[k];
        if (to == GL_BOOL)
            return v != 0;
        memcpy(&w, &v, sizeof w);
    } else {
        GLfloat v = ((const GLfloat *)values)[k];
        if (to == GL_BOOL)
            return v != 0.0f;
        memcpy(&w, &v, sizeof w);
    }
    return w;
}

GLenum sgl_program_set_uniform(sgl_glsl_program *x, GLint location, GLsizei count, int components,
                               GLenum base_type, const void *values, bool transpose)
{
    if (!x || location < 0 || location >= x->location_count)
        return GL_INVALID_OPERATION;
    const sgl_glsl_uniform *u = &x->uniforms[x->locations[location].uniform];
    int element = x->locations[location].element;
    uniform_shape s = shape_of(u->gl_type);
    if (!command_fits(s, components, base_type))
        return GL_INVALID_OPERATION;
    if (count > 1 && u->size == 1)
        return GL_INVALID_OPERATION; /* "count is greater than one and the uniform is not an array" */
    GLsizei n = count < u->size - element ? count : u->size - element; /* past the end: ignored */
    int words = s.cols * s.rows;
    if (s.base == GL_SAMPLER_2D) {
        /* a sampler names a texture image unit (GL 3.0's INVALID_VALUE, as Mesa) */
        for (GLsizei i = 0; i < n; i++) {
            GLint unit = ((const GLint *)values)[i];
            if (unit < 0 || unit >= SGL_MAX_COMBINED_TEXTURE_IMAGE_UNITS)
                return GL_INVALID_VALUE;
        }
    }
    if (!values && n > 0)
        return GL_NO_ERROR;
    for (GLsizei i = 0; i < n; i++) {
        uint32_t *dst = x->block + u->offset + (uint32_t)(element + i) * u->elem_words;
        for (int c = 0; c < s.cols; c++) {
            for (int r = 0; r < s.rows; r++) {
                /* column-major in the block; transpose: the caller's rows */
                size_t src = (size_t)i * (size_t)words + (size_t)(transpose ? r * s.cols + c : c * s.rows + r);
                dst[c * s.rows + r] = word_from(values, src, base_type, s.base);
            }
        }
    }
    x->block_generation++;
    return GL_NO_ERROR;
}

/* ---- glGetUniform* ---- */

GLenum sgl_program_get_uniform(const sgl_program_object *p, GLint location, GLenum base_type, void *params)
{
    const sgl_glsl_program *x = p->linked;
    if (!x || location < 0 || location >= x->location_count)
        return GL_INVALID_OPERATION;
    const sgl_glsl_uniform *u = &x->uniforms[x->locations[location].uniform];
    uniform_shape s = shape_of(u->gl_type);
    const uint32_t *src = x->block + u->offset + (uint32_t)x->locations[location].element * u->elem_words;
    if (!params)
        return GL_NO_ERROR;
    for (uint32_t k = 0; k < u->elem_words; k++) {
        uint32_t w = src[k];
        float f;
        int32_t i;
        memcpy(&f, &w, sizeof f);
        memcpy(&i, &w, sizeof i);
        if (base_type == GL_FLOAT)
            ((GLfloat *)params)[k] = s.base == GL_FLOAT ? f : (GLfloat)i;
        else if (s.base == GL_FLOAT) /* float to int: rounded (spec 6.1.2) */
            ((GLint *)params)[k] = f >= (float)INT_MAX ? INT_MAX : f <= (float)INT_MIN ? INT_MIN : (GLint)lrintf(f);
        else
            ((GLint *)params)[k] = i;
    }
    return GL_NO_ERROR;
}

/* ---- active variables ---- */

static GLsizei copy_name(const char *text, GLsizei buf_size, GLchar *buf)
{
    size_t n = strlen(text);
    if (buf_size <= 0 || !buf)
        return 0;
    if (n > (size_t)buf_size - 1)
        n = (size_t)buf_size - 1;
    memcpy(buf, text, n);
    buf[n] = '\0';
    return (GLsizei)n;
}

bool sgl_program_active_variable(const sgl_program_object *p, GLenum count_pname, GLuint index, GLsizei buf_size,
                                 GLsizei *length, GLint *size, GLenum *type, GLchar *name)
{
    const sgl_glsl_program *x = p->linked;
    const char *n;
    GLint sz;
    GLenum t;
    if (!x)
        return false;
    if (count_pname == GL_ACTIVE_UNIFORMS) {
        if (index >= (GLuint)x->uniform_count)
            return false;
        n = x->uniforms[index].name, sz = x->uniforms[index].size, t = x->uniforms[index].gl_type;
    } else {
        if (index >= (GLuint)x->attribute_count)
            return false;
        n = x->attributes[index].name, sz = x->attributes[index].size, t = x->attributes[index].gl_type;
    }
    GLsizei len = copy_name(n, buf_size, name);
    if (length)
        *length = len;
    if (size)
        *size = sz;
    if (type)
        *type = t;
    return true;
}

bool sgl_program_linked_param(const sgl_program_object *p, GLenum pname, GLint *out)
{
    const sgl_glsl_program *x = p->linked;
    if (!x)
        return false;
    int longest = 0;
    switch (pname) {
    case GL_ACTIVE_UNIFORMS: *out = x->uniform_count; return true;
    case GL_ACTIVE_ATTRIBUTES: *out = x->attribute_count; return true;
    case GL_ACTIVE_UNIFORM_MAX_LENGTH:
        for (int i = 0; i < x->uniform_count; i++)
            if ((int)strlen(x->uniforms[i].name) + 1 > longest)
                longest = (int)strlen(x->uniforms[i].name) + 1;
        *out = longest; /* with the NUL; 0 when there is none */
        return true;
    case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH:
        for (int i = 0; i < x->attribute_count; i++)
            if ((int)strlen(x->attributes[i].name) + 1 > longest)
                longest = (int)strlen(x->attributes[i].name) + 1;
        *out = longest;
        return true;
    default: return false;
    }
}
