/* A linked GLSL program (OpenGL 2.1 §2.15.2-2.15.4, §3.11; GLSL 1.20 §7):
 * what glLinkProgram makes of the attached shaders, and the one thing the
 * pipeline reads to run them. Three parts of softgl meet here:
 *
 *   glsl/link.c       (the linker) checks the interface, lays out the
 *                     uniform block, the attribute locations and the
 *                     varyings, asks glsl/lower.c for each stage's IR and
 *                     fills sgl_glsl_program;
 *   glsl/lower*.c     (lowering) turns the typed tree of one stage into an
 *                     sgl_ir_program, asking the linker where each global
 *                     variable lives (sgl_glsl_binding);
 *   geom/, raster/, fragment/  run the IR: vertex programs over blocks of
 *                     vertices, fragment programs over 8x8 blocks.
 *
 * Slots. Every value crossing a stage boundary is one 32-bit component in
 * a numbered slot (IR input/output slots, glsl/ir.h). The numbering below
 * is fixed, so the pipeline needs no table to find gl_Position or
 * gl_FragColor; user attributes and varyings are placed by the linker.
 *
 * Uniform block. One array of 32-bit words per program (floats and ints as
 * their bits, bools 0/1, a sampler the texture unit it names as an int).
 * Every uniform -- user and built-in state -- occupies
 * sgl_glsl_type_components(type) consecutive words from its offset: struct
 * members in declaration order, array elements one after another, matrices
 * column by column, no padding. glUniform* writes `block`; the pipeline
 * copies it into the executions (sgl_ir_exec_set_uniforms) when
 * `block_generation` changed, after writing the built-in state uniforms
 * (`state`) from the context. */
#ifndef SGL_GLSL_PROGRAM_H
#define SGL_GLSL_PROGRAM_H

#include <stdbool.h>
#include <stdint.h>

#include "common.h"
#include "glsl/glsl.h"
#include "glsl/ir.h"

#define SGL_GLSL_MAX_ATTRIBS 16        /* GL_MAX_VERTEX_ATTRIBS (api/impl_limits.h) */
#define SGL_GLSL_MAX_TEXCOORDS 4       /* gl_MaxTextureCoords = SGL_MAX_TEXTURE_UNITS */
#define SGL_GLSL_MAX_VARYING_FLOATS 64 /* GL_MAX_VARYING_FLOATS: user varyings */
#define SGL_GLSL_MAX_DRAW_BUFFERS 8    /* gl_MaxDrawBuffers */

/* ---- Vertex program inputs (IR input slots of the vertex stage) ----
 * Generic attribute i component c is slot 4 i + c; gl_Vertex is generic
 * attribute 0 (GL 2.0 §2.7: they alias). A matN attribute at location L
 * takes locations L .. L+N-1, column k in slots 4 (L + k) + 0..N-1. The
 * conventional attributes the fixed-function pipeline also reads follow. */
enum {
    SGL_VS_IN_GENERIC0 = 0,                                      /* 4 i + c, i < 16 */
    SGL_VS_IN_NORMAL = 4 * SGL_GLSL_MAX_ATTRIBS,                 /* gl_Normal: 3 */
    SGL_VS_IN_COLOR = SGL_VS_IN_NORMAL + 3,                      /* gl_Color: 4 */
    SGL_VS_IN_SECONDARY_COLOR = SGL_VS_IN_COLOR + 4,             /* gl_SecondaryColor: 4 */
    SGL_VS_IN_FOG_COORD = SGL_VS_IN_SECONDARY_COLOR + 4,         /* gl_FogCoord: 1 */
    SGL_VS_IN_MULTI_TEXCOORD0 = SGL_VS_IN_FOG_COORD + 1,         /* gl_MultiTexCoordN: 4 N + c */
    SGL_VS_IN_COUNT = SGL_VS_IN_MULTI_TEXCOORD0 + 4 * SGL_GLSL_MAX_TEXCOORDS,
};

/* ---- Varyings: vertex program outputs (IR output slots of the vertex
 * stage), which clipping and rasterization carry to the fragments ---- */
enum {
    SGL_VARY_POSITION = 0,                                       /* gl_Position: 4 */
    SGL_VARY_POINT_SIZE = 4,                                     /* gl_PointSize: 1 */
    SGL_VARY_CLIP_VERTEX = 5,                                    /* gl_ClipVertex: 4 */
    SGL_VARY_FRONT_COLOR = 9,                                    /* gl_FrontColor: 4 */
    SGL_VARY_BACK_COLOR = 13,                                    /* gl_BackColor: 4 */
    SGL_VARY_FRONT_SECONDARY = 17,                               /* gl_FrontSecondaryColor: 4 */
    SGL_VARY_BACK_SECONDARY = 21,                                /* gl_BackSecondaryColor: 4 */
    SGL_VARY_TEXCOORD0 = 25,                                     /* gl_TexCoord[i]: 4 i + c */
    SGL_VARY_FOG = SGL_VARY_TEXCOORD0 + 4 * SGL_GLSL_MAX_TEXCOORDS, /* gl_FogFragCoord: 1 */
    SGL_VARY_USER0 = SGL_VARY_FOG + 1,                           /* user varyings, as the linker packs them */
    SGL_VARY_COUNT = SGL_VARY_USER0 + SGL_GLSL_MAX_VARYING_FLOATS,
};

/* ---- Fragment program inputs (IR input slots of the fragment stage) ----
 * gl_Color/gl_SecondaryColor are the front or back vertex colours as the
 * primitive faces (GL 2.0 §2.15.3 "Color and Texture Coordinate"); with no
 * vertex shader, fixed function's colours. Texture coordinates, fog and
 * user varyings have the varyings' numbering shifted by one base. */
enum {
    SGL_FS_IN_FRAG_COORD = 0,                                    /* gl_FragCoord: 4 (x, y, z, 1/w) */
    SGL_FS_IN_FRONT_FACING = 4,                                  /* gl_FrontFacing: bool */
    SGL_FS_IN_POINT_COORD = 5,                                   /* gl_PointCoord: 2 */
    SGL_FS_IN_COLOR = 7,                                         /* gl_Color: 4 */
    SGL_FS_IN_SECONDARY_COLOR = 11,                              /* gl_SecondaryColor: 4 */
    SGL_FS_IN_TEXCOORD0 = 15,                                    /* gl_TexCoord[i]: 4 i + c */
    SGL_FS_IN_FOG = SGL_FS_IN_TEXCOORD0 + 4 * SGL_GLSL_MAX_TEXCOORDS, /* gl_FogFragCoord */
    SGL_FS_IN_USER0 = SGL_FS_IN_FOG + 1,                         /* = varying SGL_VARY_USER0 + k */
    SGL_FS_IN_COUNT = SGL_FS_IN_USER0 + SGL_GLSL_MAX_VARYING_FLOATS,
};

/* ---- Fragment program outputs (IR output slots of the fragment stage) ----
 * gl_FragColor is written to every draw buffer; gl_FragData[i] (and a
 * 1.30-style `out` with layout(location = i)) to draw buffer i. */
enum {
    SGL_FS_OUT_COLOR = 0,                                        /* gl_FragColor: 4 */
    SGL_FS_OUT_DATA0 = 4,                                        /* gl_FragData[i]: 4 + 4 i + c */
    SGL_FS_OUT_DEPTH = SGL_FS_OUT_DATA0 + 4 * SGL_GLSL_MAX_DRAW_BUFFERS, /* gl_FragDepth */
    SGL_FS_OUT_COUNT,
};

/* ---- Where lowering finds a global variable (the linker answers) ----
 * Component k of the flattened value (glsl/types.h order) of a
 *   UNIFORM is uniform-block word  base + k;
 *   INPUT / OUTPUT is the IR slot  base + e * elem_stride + c * col_stride + r
 *     for array element e, matrix column c, row r (vectors: c = 0); the
 *     linker's strides: attributes col_stride 4, everything else packed.
 * Samplers (uniforms, or struct/array members of uniforms) have no block
 * word for lowering: a sampler value is the sampler index `sampler` (+ the
 * element for sampler arrays, which GLSL 1.20 indexes only with constants)
 * that SGL_IR_TEX's imm names; the pipeline maps it through
 * sgl_glsl_program.samplers to a texture unit. TEMP: an ordinary variable
 * of the program (consts, globals without storage qualifier). */
typedef enum sgl_glsl_binding_kind {
    SGL_GLSL_BIND_TEMP,
    SGL_GLSL_BIND_UNIFORM,
    SGL_GLSL_BIND_INPUT,
    SGL_GLSL_BIND_OUTPUT,
} sgl_glsl_binding_kind;

typedef struct sgl_glsl_binding {
    sgl_glsl_binding_kind kind;
    uint32_t base;
    uint32_t elem_stride, col_stride;  /* INPUT/OUTPUT */
    int sampler;                       /* first sampler index inside the variable, -1 none */
} sgl_glsl_binding;

typedef bool (*sgl_glsl_bind_fn)(void *user, const sgl_glsl_var *var, sgl_glsl_binding *out);
/* The same for a built-in variable the shader does not name but a built-in
 * function reads (ftransform: gl_ModelViewProjectionMatrix, gl_Vertex; the
 * linker allots them whenever a stage calls ftransform); *type is its type. */
typedef bool (*sgl_glsl_bind_name_fn)(void *user, const char *name, sgl_glsl_binding *out,
                                      const sgl_glsl_type **type);
/* A prototype's definition among the stage's shaders (several shader
 * objects of one stage link into one program: GLSL 1.20 §4.3/§6.1), NULL
 * when none (the linker has already reported that). */
typedef const sgl_glsl_function *(*sgl_glsl_resolve_fn)(void *user, const sgl_glsl_function *fn);

typedef struct sgl_glsl_lower_request {
    sgl_glsl_stage stage;
    const sgl_glsl_shader *const *shaders;  /* the stage's compiled shaders */
    int shader_count;
    const sgl_glsl_function *main_fn;       /* the one main() */
    sgl_glsl_bind_fn bind;
    sgl_glsl_bind_name_fn bind_name;
    sgl_glsl_resolve_fn resolve;
    void *user;
} sgl_glsl_lower_request;

/* Lowering (glsl/lower.c): one stage's IR. Global initializers of every
 * shader of the stage run first (in shader order, then source order), then
 * main. NULL with an error in log (as a link error, "error: ...") when the
 * program cannot be expressed in the IR (too many registers, nesting). */
SGL_HIDDEN sgl_ir_program *sgl_glsl_lower(const sgl_glsl_lower_request *rq, sgl_glsl_log *log);

/* ---- The linked program ---- */

/* One active uniform as glGetActiveUniform lists it (GL 2.1 §2.15.3): a
 * leaf of the uniform's type (struct members separately, "s.a", "l[2].c";
 * an array of basic type as one entry named "a[0]" of `size` elements). */
typedef struct sgl_glsl_uniform {
    char *name;
    GLenum gl_type;        /* GL_FLOAT_VEC3, GL_SAMPLER_2D, ... */
    int size;              /* array elements, 1 otherwise */
    uint32_t offset;       /* word of element 0 */
    uint32_t elem_words;   /* words per element */
    GLint location;        /* element i is location + i */
    int sampler;           /* sampler index of element 0, -1 if not a sampler */
    bool builtin;          /* gl_*: not a location, not set by glUniform */
} sgl_glsl_uniform;

/* A built-in state uniform a stage reads (gl_ModelViewMatrix,
 * gl_LightSource, ...): the pipeline writes it into the block before each
 * draw (geom/shader_state.c), by name and the declared type. */
typedef struct sgl_glsl_state_uniform {
    const char *name;      /* "gl_LightSource" (static storage) */
    const sgl_glsl_type *type;
    uint32_t offset, words;
} sgl_glsl_state_uniform;

typedef struct sgl_glsl_attribute {
    char *name;
    GLenum gl_type;
    int size;              /* 1 (GLSL 1.20 attributes are not arrays) */
    GLint location;        /* generic index; -1 for the conventional gl_* ones */
} sgl_glsl_attribute;

typedef struct sgl_glsl_sampler {
    uint32_t unit_word;    /* block word holding the unit (the glUniform1i value) */
    sgl_glsl_sampler_dim dim;
    sgl_glsl_stage stage;  /* a sampler both stages declare appears once per stage */
} sgl_glsl_sampler;

typedef struct sgl_glsl_program {
    int refcount;          /* sgl_glsl_program_ref/unref: contexts keep the executable in use */
    /* per stage, NULL when the program has no shader of the stage
     * (fixed function does that stage's work, GL 2.1 §2.15.2) */
    sgl_ir_program *ir[2];
    /* uniforms */
    uint32_t *block;
    uint32_t block_words;
    uint64_t block_generation;     /* bumped by every glUniform */
    sgl_glsl_uniform *uniforms;    /* active uniforms, GetActiveUniform order */
    int uniform_count;
    struct { int uniform, element; } *locations; /* location -> entry */
    int location_count;
    sgl_glsl_state_uniform *state;
    int state_count;
    sgl_glsl_sampler *samplers;
    int sampler_count;
    /* attributes */
    sgl_glsl_attribute *attributes;
    int attribute_count;
    uint32_t generic_attribs_read; /* bit i: the vertex program reads generic attribute i */
    /* varyings */
    int user_varying_floats;       /* SGL_VARY_USER0 .. + this, = SGL_FS_IN_USER0 .. */
    bool writes_point_size, writes_clip_vertex;
    bool fragment_writes_depth;
    uint32_t fragment_data_written; /* bit i: gl_FragData[i]; bit 31: gl_FragColor */
    char *log;                      /* not owned here: the program object's info log */
} sgl_glsl_program;

/* The linker (glsl/link.c): shaders of both stages, the attribute bindings
 * of glBindAttribLocation. Returns the program (refcount 1) or NULL with
 * the errors in log (always NULL + log when linking fails). */
typedef struct sgl_glsl_attrib_binding {
    const char *name;
    unsigned index;
} sgl_glsl_attrib_binding;
SGL_HIDDEN sgl_glsl_program *sgl_glsl_link(const sgl_glsl_shader *const *shaders, int count,
                                           const sgl_glsl_attrib_binding *bindings, int binding_count,
                                           sgl_glsl_log *log);
SGL_HIDDEN sgl_glsl_program *sgl_glsl_program_ref(sgl_glsl_program *p);
SGL_HIDDEN void sgl_glsl_program_unref(sgl_glsl_program *p);

#endif
