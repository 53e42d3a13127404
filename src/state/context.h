/* The GL context: every piece of state the API layer touches, as plain
 * structs with no logic (DESIGN.md, state/). Stages read it; only api/ and
 * the context's own initialisation write it. Grouped the way the GL 2.1
 * specification's state tables (chapter 6.2) group it. */
#ifndef SGL_CONTEXT_H
#define SGL_CONTEXT_H

#include "common.h"
#include "math/mat4.h"
#include "geom/light_state.h"
#include "fb/framebuffer.h"
#include "fragment/fragment_batch.h"

#define SGL_MAX_MODELVIEW_STACK 32
#define SGL_MAX_PROJECTION_STACK 32
#define SGL_MAX_TEXTURE_STACK 10
#define SGL_MAX_TEXTURE_UNITS 4
#define SGL_MAX_CLIP_PLANES 6
/* GL_MAX_VERTEX_ATTRIBS (GL 2.0 table 6.37: at least 16). */
#define SGL_MAX_VERTEX_ATTRIBS 16
#define SGL_MAX_VIEWPORT 16384
#define SGL_MAX_ATTRIB_STACK 16
/* Vertices kept by the primitive assembler (fan/polygon/loop need the first). */
#define SGL_ASSEMBLY_SLOTS 4

/* ---- per-vertex data after the geometry stage's vertex processing ---- */
typedef struct sgl_vertex {
    float obj[4];              /* object coordinates as submitted */
    float eye[4];              /* eye coordinates (valid when needed: lighting, fog, clip planes) */
    float clip[4];             /* clip coordinates */
    float win[4];              /* window x, y, z and 1/w_clip (after divide + viewport) */
    float color[2][4];         /* primary colour, front [0] and back [1] (back = front unless two-sided) */
    float spec[2][4];          /* secondary (separate specular) colour, front and back */
    float tex[SGL_MAX_TEXTURE_UNITS][4];
    float fog;                 /* fog coordinate (eye distance or glFogCoord) */
    float point_size;
    unsigned clipmask;         /* bit i set: outside clip plane i (frustum 0..5, user 6..11) */
    bool edge;                 /* edge flag (spec 2.6.2) */
    /* A vertex shader's user varyings (glsl/program.h: SGL_VARY_USER0 + k
     * is vary[k]); the first ctx->program.executable->user_varying_floats
     * are valid, and clipping interpolates those (geom/clip.c). The
     * built-in varyings live in the fields above: gl_Position in clip,
     * gl_ClipVertex in eye, gl_Front/BackColor in color[0]/[1], the
     * secondary colours in spec[], gl_TexCoord in tex, gl_FogFragCoord in
     * fog, gl_PointSize in point_size. */
    float vary[64];            /* SGL_GLSL_MAX_VARYING_FLOATS */
} sgl_vertex;

/* ---- current vertex attributes (spec 2.7) ---- */
typedef struct sgl_current {
    float color[4];
    float secondary[4];
    float normal[3];
    float tex[SGL_MAX_TEXTURE_UNITS][4];
    float fogcoord;
    float index;
    bool edge;
    float point_size;          /* from the ES point size array, read only while it is enabled */
    /* GL_CURRENT_VERTEX_ATTRIB of the generic attributes (GL 2.0 spec 2.7),
     * initially (0, 0, 0, 1). [0] is unused: generic attribute 0 is the
     * vertex itself and has no current value. Nothing of fixed function
     * reads them (GL 2.0 has no aliasing but attribute 0's); the vertex
     * shader will (docs/ARCHITECTURE.md, "Generic vertex attributes"). */
    float attrib[SGL_MAX_VERTEX_ATTRIBS][4];
} sgl_current;

typedef struct sgl_matrix_stack {
    sgl_mat4 m[SGL_MAX_MODELVIEW_STACK];
    int depth;                 /* index of the top (0 = only the current matrix) */
    int max_depth;             /* stack depth limit (GL_MAX_*_STACK_DEPTH) */
} sgl_matrix_stack;

typedef struct sgl_transform_state {
    GLenum matrix_mode;
    sgl_matrix_stack modelview;
    sgl_matrix_stack projection;
    sgl_matrix_stack texture[SGL_MAX_TEXTURE_UNITS];
    int viewport[4];           /* x, y, w, h */
    double depth_range[2];     /* near, far (clamped to [0,1]) */
    bool normalize;
    bool rescale_normal;
    /* user clip planes, in eye coordinates (spec 2.12) */
    bool clip_plane_enabled[SGL_MAX_CLIP_PLANES];
    double clip_plane[SGL_MAX_CLIP_PLANES][4];
} sgl_transform_state;

/* ---- client-side vertex arrays (spec 2.8) ---- */
typedef struct sgl_array {
    bool enabled;
    GLint size;
    GLenum type;
    GLsizei stride;            /* as specified (0 = tightly packed) */
    const void *pointer;       /* an offset into *buffer when buffer is not NULL */
    struct sgl_buffer *buffer; /* GL_*_ARRAY_BUFFER_BINDING (spec 2.9.1); holds a reference */
    bool normalized;           /* generic arrays: GL_VERTEX_ATTRIB_ARRAY_NORMALIZED (GL 2.0 2.8) */
} sgl_array;

typedef struct sgl_array_state {
    sgl_array vertex, normal, color, secondary, fogcoord, index, edgeflag;
    sgl_array texcoord[SGL_MAX_TEXTURE_UNITS];
    /* Generic vertex attribute arrays (GL 2.0 spec 2.8, glVertexAttribPointer);
     * an enabled attrib[0] supplies the vertex in place of the vertex array. */
    sgl_array attrib[SGL_MAX_VERTEX_ATTRIBS];
    /* OpenGL ES 1.1's point size array (GL_POINT_SIZE_ARRAY_OES,
     * glPointSizePointerOES; api/gles1.h): an enabled one gives each
     * vertex its size in place of GL_POINT_SIZE (current.point_size). */
    sgl_array point_size;
    int client_active_texture; /* 0-based */
    /* GL_ARRAY_BUFFER_BINDING, GL_ELEMENT_ARRAY_BUFFER_BINDING (spec 2.9,
     * table 6.8: vertex-array client state); each holds a reference
     * (api/buffer.h). NULL is buffer object zero. */
    struct sgl_buffer *array_buffer, *element_buffer;
} sgl_array_state;

/* ---- rasterization state (spec 3.3–3.5) ---- */
typedef struct sgl_raster_state {
    float point_size;
    bool point_smooth;
    /* Point parameters (GL 1.4, spec 3.3): the derived size is clamped to
     * [point_size_min, point_size_max]; below point_fade_threshold (with
     * multisampling) alpha fades instead; point_atten is a, b, c of
     * 1/sqrt(a + b d + c d^2). GL_POINT_BIT state (table 6.12). */
    float point_size_min, point_size_max, point_fade_threshold;
    float point_atten[3];
    /* Point sprites (GL 2.0 spec 3.3.1, ARB_point_sprite): GL_POINT_SPRITE,
     * GL_POINT_SPRITE_COORD_ORIGIN (GL_UPPER_LEFT or GL_LOWER_LEFT) and
     * each unit's GL_COORD_REPLACE; all GL_POINT_BIT state (table 6.12),
     * the enable GL_ENABLE_BIT state too. */
    bool point_sprite;
    GLenum point_sprite_origin;
    bool point_coord_replace[SGL_MAX_TEXTURE_UNITS];
    float line_width;
    bool line_smooth;
    bool line_stipple;
    GLint line_stipple_factor;
    GLushort line_stipple_pattern;
    bool cull_face;
    GLenum cull_face_mode;
    GLenum front_face;
    GLenum polygon_mode[2];    /* front, back */
    bool polygon_smooth;
    bool polygon_stipple;
    GLubyte polygon_stipple_pattern[128];
    bool offset_fill, offset_line, offset_point;
    float offset_factor, offset_units;
    GLenum shade_model;
} sgl_raster_state;

/* ---- per-fragment operations (spec 4.1) ---- */
enum { SGL_STENCIL_FRONT = 0, SGL_STENCIL_BACK = 1, SGL_STENCIL_BACK_EXT = 2, SGL_STENCIL_SETS = 3 };
typedef struct sgl_fragment_state {
    bool scissor_test;
    int scissor[4];
    bool alpha_test;
    GLenum alpha_func;
    float alpha_ref;
    bool stencil_test;
    /* Three sets of stencil state, indexed by SGL_STENCIL_*: the front set
     * and the back set of GL 2.0 (spec 4.1.5, glStencil*Separate), and the
     * back set of EXT_stencil_two_side, which glStencilFunc/Op/Mask write
     * while GL_ACTIVE_STENCIL_FACE_EXT is GL_BACK and back-facing polygons
     * use while GL_STENCIL_TEST_TWO_SIDE_EXT is enabled. Keeping the two
     * back sets apart lets both APIs be used as their specifications say
     * (and is what llvmpipe answers to queries). */
    GLenum stencil_func[SGL_STENCIL_SETS];
    GLint stencil_ref[SGL_STENCIL_SETS];
    GLuint stencil_value_mask[SGL_STENCIL_SETS];
    GLuint stencil_writemask[SGL_STENCIL_SETS];
    GLenum stencil_fail[SGL_STENCIL_SETS], stencil_zfail[SGL_STENCIL_SETS], stencil_zpass[SGL_STENCIL_SETS];
    bool stencil_two_side;      /* GL_STENCIL_TEST_TWO_SIDE_EXT */
    GLenum active_stencil_face; /* GL_ACTIVE_STENCIL_FACE_EXT: GL_FRONT or GL_BACK */
    bool depth_test;
    GLenum depth_func;
    bool depth_mask;
    bool blend;
    GLenum blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha;
    GLenum blend_eq_rgb, blend_eq_alpha;
    float blend_color[4];
    bool dither;
    bool color_logic_op;
    GLenum logic_op;
    bool color_mask[4];
    float clear_color[4];
    double clear_depth;
    GLint clear_stencil;
    float clear_accum[4];
    GLenum draw_buffer;         /* GL_DRAW_BUFFER, which is GL_DRAW_BUFFER0 */
    /* GL_DRAW_BUFFER1 .. 7 (GL 2.0 spec 4.2.1): the rest of glDrawBuffers'
     * list, GL_NONE beyond it and after glDrawBuffer. */
    GLenum draw_buffers_more[SGL_FB_MAX_DRAW_BUFFERS - 1];
    GLenum read_buffer;
    /* Multisample (GL 2.1 spec 3.2.1, 4.1.3; table 6.17, GL_MULTISAMPLE_BIT):
     * GL_MULTISAMPLE (initially enabled), the three coverage enables and
     * glSampleCoverage's value (clamped to [0,1]) and invert flag. They act
     * only on a framebuffer with a multisample buffer (fb/sample_store.h). */
    bool multisample;
    bool sample_alpha_to_coverage, sample_alpha_to_one, sample_coverage;
    float sample_coverage_value;
    bool sample_coverage_invert;
} sgl_fragment_state;

/* ---- pixel storage modes (spec 3.6.1, 4.3.2) ---- */
typedef struct sgl_pixel_store {
    GLint alignment;
    GLint row_length;
    GLint skip_pixels;
    GLint skip_rows;
    GLint image_height;
    GLint skip_images;
    bool swap_bytes;
    bool lsb_first;
    /* GL_PIXEL_{PACK,UNPACK}_BUFFER_BINDING (GL 2.1 3.6.1, 4.3.5): while
     * not NULL, pixel commands' pointers are offsets into it
     * (api/pixel_buffer.h). Pushed and popped with the pixel-store client
     * state (ARB_pixel_buffer_object issue 7); holds a reference. */
    struct sgl_buffer *buffer;
} sgl_pixel_store;

/* ---- the primitive being assembled between glBegin and glEnd ---- */
typedef struct sgl_assembly {
    bool inside;               /* between glBegin and glEnd */
    GLenum mode;
    unsigned count;            /* vertices received since glBegin */
    sgl_vertex v[SGL_ASSEMBLY_SLOTS];
    /* line stipple counter, reset at glBegin for strips (spec 3.4.2) */
    unsigned stipple_counter;
    /* Quads and quad strips are held until glEnd (geom/assemble.c says why). */
    sgl_vertex *held;
    unsigned held_cap;
    bool held_clipped;         /* some held vertex lies outside the clip volume */
    const sgl_vertex *last;    /* the vertex just processed (valid until the next one) */
} sgl_assembly;

typedef struct sgl_hints {
    GLenum perspective_correction, point_smooth, line_smooth, polygon_smooth, fog;
    GLenum generate_mipmap;
    GLenum texture_compression; /* GL_TEXTURE_COMPRESSION_HINT (GL 1.3) */
    GLenum fragment_shader_derivative; /* GL_FRAGMENT_SHADER_DERIVATIVE_HINT (GL 2.0) */
} sgl_hints;

/* The client API a context implements (EGL 1.5 §3.7: fixed at creation by
 * the window system). All run the one pipeline; an OpenGL ES 1.1 common
 * profile context differs in its strings, its queries and the errors ES
 * names for desktop-only enums (api/gles1.h, docs/GLES1.md), an OpenGL ES
 * 2.0 one in its strings, queries and shading language (api/gles2.h,
 * docs/GLES2.md). */
typedef enum sgl_client_api {
    SGL_API_OPENGL = 0,        /* desktop OpenGL, GL_VERSION api/version.h's */
    SGL_API_GLES1,             /* OpenGL ES-CM 1.1 */
    SGL_API_GLES2,             /* OpenGL ES 2.0 (api/gles2.h) */
} sgl_client_api;

typedef struct sgl_context {
    GLenum error;              /* first error since the last glGetError (GL_NO_ERROR if none) */
    sgl_client_api api;        /* set once, right after sgl_context_create */

    sgl_current current;
    sgl_transform_state transform;
    sgl_array_state arrays;
    sgl_raster_state raster;
    sgl_fragment_state fragment;
    sgl_lighting_state lighting;
    sgl_fog_state fog;
    sgl_pixel_store pack, unpack;
    sgl_hints hints;
    sgl_assembly assembly;
    sgl_frag_batch frag_batch;  /* scratch: fragments on their way from raster/ to fragment/ */
    struct sgl_bins *bins;      /* deferred primitives (raster/bins.h); NULL until first used */
    struct sgl_smooth_polygon *smooth_polygon; /* raster/smooth_polygon.c; NULL until first used */
    struct sgl_fs_state *fs;    /* fragment/fragment_program.c: the fragment program's execution; NULL until used */
    /* Hidden-surface method (GL_SOFTGL_hidden_surface, raster/hsr.h):
     * GL_ZBUFFER_SOFTGL, GL_DEPTH_SORT_SOFTGL or GL_SCANLINE_SOFTGL; the
     * batch of the other two (NULL until used); hsr_filtering while one of
     * them draws a batch through the rasterizer. */
    GLenum hsr_method;
    struct sgl_hsr *hsr;
    bool hsr_filtering;
    struct sgl_export *export_rec; /* SOFTGL_EXPORT's recorder (export/export.h); NULL when unset */
    int active_texture;        /* 0-based, glActiveTexture */
    bool texture_enabled[SGL_MAX_TEXTURE_UNITS][5];   /* 1D, 2D, 3D, cube map, rectangle enables (glEnable) */
    /* ==== BEGIN texture state — owned by texture/ (texture/texture_state.h) ====
     * Texture objects, per-unit bindings, environment and texgen (spec 3.8,
     * 2.11.4); created with the context, never NULL in a live context. */
    struct sgl_texture_state *tex;
    /* ==== END texture state ==== */

    /* Frozen per-vertex/per-primitive derived state, recomputed when dirty. */
    bool derived_dirty;
    sgl_mat4 mvp;              /* projection * modelview */
    sgl_mat4 normal_matrix;    /* inverse transpose of the modelview's upper 3x3 (in a 4x4) */
    bool need_eye;             /* lighting, fog or clip planes need eye coordinates */

    bool viewport_initialised; /* set at the first framebuffer binding */
    sgl_framebuffer *draw_fb;  /* bound by the window system (OSMesa/GLX); NULL if none */
    sgl_framebuffer *read_fb;
    /* Framebuffer objects and renderbuffers (api/framebuffer_object.h):
     * while one is bound, draw_fb/read_fb point at its view and the window
     * system's framebuffers wait in *fbo. */
    struct sgl_fbo_state *fbo;
    /* Occlusion queries (GL 1.5 spec 4.1.7, api/gl_query.c): the query
     * objects of this context and the one active GL_SAMPLES_PASSED query,
     * whose counter fragment/ increments for each fragment that passes the
     * depth test (or reaches it, when the test is off). */
    struct {
        struct sgl_name_map *objects;  /* GLuint -> struct sgl_query * */
        struct sgl_query *active;      /* NULL when no query is active */
    } query;

    /* The program object in use (glUseProgram, GL 2.1 spec 2.15.2;
     * api/shader_object.h); NULL: fixed function. */
    struct {
        struct sgl_program_object *current;
        /* The executable in use (glsl/program.h), one reference held:
         * set by glUseProgram and by a successful relink of the current
         * program; a failed relink keeps it (spec 2.15.2). NULL: fixed
         * function. The pipeline reads only this. */
        struct sgl_glsl_program *executable;
        /* GL_VERTEX_PROGRAM_POINT_SIZE (GL 2.0 spec 3.3: gl_PointSize is
         * the point size) and GL_VERTEX_PROGRAM_TWO_SIDE (2.15.3: back
         * faces take gl_BackColor), both GL_ENABLE_BIT state. */
        bool vertex_point_size, vertex_two_side;
        /* Frozen at sgl_geom_begin (geom/vertex_program.h): the vertices
         * of this glBegin/glEnd or draw run the executable's vertex IR;
         * the user varying floats they carry (0 without a vertex program);
         * the texture units whose coordinates a fragment program reads
         * (bit u: gl_TexCoord[u]), computed by fixed function then. */
        bool vertex_running;
        int vertex_varyings;
        unsigned fragment_tex_units;
        /* The vertex stage's execution (geom/vertex_program.c); NULL
         * until a vertex program first runs. */
        struct sgl_vertex_program *vertex;
    } program;

    void *winsys;              /* the window system's object that owns this context */
    /* Called by glFlush/glFinish after rendering is complete, so the window
     * system can present a single-buffered window; may be NULL. */
    void (*winsys_flush)(struct sgl_context *ctx);

    /* ==== BEGIN display lists and shared objects — owned by api/gl_dlist.c ====
     * GL 2.1 spec 5.4. The objects contexts can share (display lists, later
     * texture objects) live in *shared (state/shared.h), one per share
     * group; the rest is this context's compilation/execution state. */
    struct sgl_shared *shared;
    struct {
        bool compiling;                       /* between glNewList and glEndList */
        bool execute;                         /* GL_COMPILE_AND_EXECUTE */
        GLenum mode;                          /* GL_LIST_MODE (0 when not compiling) */
        GLuint index;                         /* GL_LIST_INDEX */
        struct sgl_display_list *building;    /* the list being compiled */
        size_t cap;                           /* its allocated words */
        bool out_of_memory;                   /* it could not grow: it stops growing */
        size_t last_node;                     /* word offset of the node appended last */
        GLuint base;                          /* GL_LIST_BASE */
        int nesting;                          /* glCallList depth (GL_MAX_LIST_NESTING) */
    } dlist;
    /* ==== END display lists ==== */

    /* ==== BEGIN evaluators, feedback and selection — owned by api/gl_eval.c,
     * api/gl_feedback.c and geom/feedback.c ====
     * GL 2.1 spec 5.1 (evaluators: maps, grids, enables), 5.2 (selection:
     * name stack, hit records) and 5.3 (feedback buffer). Initialised by
     * sgl_eval_context_init (api/eval.h), freed by sgl_eval_context_free. */
#define SGL_MAX_EVAL_ORDER 30          /* GL_MAX_EVAL_ORDER, as Mesa */
#define SGL_EVAL_MAP_COUNT 9           /* targets per dimension, in enum order from GL_MAP1_COLOR_4 */
#define SGL_MAX_NAME_STACK 64          /* GL_MAX_NAME_STACK_DEPTH, as Mesa */
    GLenum render_mode;                /* GL_RENDER, GL_FEEDBACK or GL_SELECT */
    struct sgl_eval_state {
        struct sgl_eval_map {
            int uorder, vorder;        /* vorder is 1 for the one-dimensional maps */
            float u1, u2, v1, v2;
            float *points;             /* uorder*vorder*k floats, u-major; NULL: `initial` */
            float initial[4];          /* the one control point of the initial map (table 6.26) */
        } map1[SGL_EVAL_MAP_COUNT], map2[SGL_EVAL_MAP_COUNT];
        bool map1_enabled[SGL_EVAL_MAP_COUNT], map2_enabled[SGL_EVAL_MAP_COUNT];
        bool auto_normal;
        GLint grid1_un;                /* glMapGrid1 */
        float grid1_u1, grid1_u2;
        GLint grid2_un, grid2_vn;      /* glMapGrid2 */
        float grid2_u1, grid2_u2, grid2_v1, grid2_v2;
    } eval;
    struct {
        GLenum type;                   /* GL_2D ... GL_4D_COLOR_TEXTURE */
        GLfloat *buffer;
        GLsizei size;                  /* GL_FEEDBACK_BUFFER_SIZE */
        GLsizei count;                 /* values produced so far (may exceed size: overflow) */
    } feedback;
    struct {
        GLuint *buffer;
        GLsizei size;                  /* GL_SELECTION_BUFFER_SIZE */
        GLsizei count;                 /* values produced so far (may exceed size: overflow) */
        GLuint hits;
        GLuint names[SGL_MAX_NAME_STACK];
        int depth;                     /* GL_NAME_STACK_DEPTH */
        bool hit;                      /* a primitive hit since the last hit record */
        float zmin, zmax;              /* window z range of the hits, in [0,1] */
    } select;
    /* The evaluator part of each glPushAttrib frame (GL_EVAL_BIT, and the
     * map/AUTO_NORMAL enables of GL_ENABLE_BIT; table 6.26), index =
     * attrib_depth at the push; saved/restored by api/gl_eval.c. */
    struct sgl_eval_attrib {
        bool map1_enabled[SGL_EVAL_MAP_COUNT], map2_enabled[SGL_EVAL_MAP_COUNT];
        bool auto_normal;
        GLint grid1_un, grid2_un, grid2_vn;
        float grid1_u1, grid1_u2, grid2_u1, grid2_u2, grid2_v1, grid2_v2;
    } eval_attrib[SGL_MAX_ATTRIB_STACK];
    /* ==== END evaluators, feedback and selection ==== */

    /* ==== BEGIN raster position and pixel rectangles — owned by api/gl_raster_pos.c, api/gl_pixels.c ====
     * GL 2.1 spec 2.13 (current raster position, table 6.9), 3.6.3 (pixel
     * transfer, tables 6.17/6.18), 3.6.5 (zoom). */
#define SGL_MAX_PIXEL_MAP 256
    struct sgl_rasterpos {
        float win[4];              /* GL_CURRENT_RASTER_POSITION: window x, y, z, clip w */
        bool valid;                /* GL_CURRENT_RASTER_POSITION_VALID */
        float color[4];            /* GL_CURRENT_RASTER_COLOR */
        float secondary[4];        /* GL_CURRENT_RASTER_SECONDARY_COLOR */
        float tex[SGL_MAX_TEXTURE_UNITS][4]; /* GL_CURRENT_RASTER_TEXTURE_COORDS */
        float distance;            /* GL_CURRENT_RASTER_DISTANCE */
        float index;               /* GL_CURRENT_RASTER_INDEX */
    } rasterpos;
    struct sgl_pixel_transfer {
        float zoom_x, zoom_y;              /* glPixelZoom */
        float scale[4], bias[4];           /* GL_RED_SCALE ... GL_ALPHA_BIAS */
        float depth_scale, depth_bias;
        GLint index_shift, index_offset;
        bool map_color, map_stencil;
        /* glPixelMap tables, in the order of GL_PIXEL_MAP_I_TO_I .. _A_TO_A */
        int map_size[10];
        float map[10][SGL_MAX_PIXEL_MAP];
    } pixel;
    /* ==== END raster position and pixel rectangles ==== */

    /* ==== BEGIN attribute stacks — owned by api/gl_attrib.c ====
     * glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib
     * (GL 2.1 spec 6.1.14). A frame keeps whole copies of the state structs;
     * glPopAttrib restores only the groups named by the frame's mask. */
#define SGL_MAX_CLIENT_ATTRIB_STACK 16
#define SGL_ATTRIB_MAX_ENABLES 64
    struct sgl_attrib_frame {
        GLbitfield mask;
        sgl_current current;
        sgl_raster_state raster;
        sgl_fragment_state fragment;
        sgl_lighting_state lighting;
        sgl_fog_state fog;
        sgl_hints hints;
        GLenum matrix_mode;
        int viewport[4];
        double depth_range[2];
        bool normalize, rescale_normal;
        bool clip_plane_enabled[SGL_MAX_CLIP_PLANES];
        double clip_plane[SGL_MAX_CLIP_PLANES][4];
        int active_texture;
        bool texture_enabled[SGL_MAX_TEXTURE_UNITS][5];
        bool texgen_enabled[SGL_MAX_TEXTURE_UNITS][4]; /* GL_TEXTURE_GEN_S..Q per unit */
        bool enables[SGL_ATTRIB_MAX_ENABLES]; /* GL_ENABLE_BIT, in gl_attrib.c's cap order */
        struct sgl_rasterpos rasterpos;          /* GL_CURRENT_BIT */
        struct sgl_pixel_transfer pixel;         /* GL_PIXEL_MODE_BIT */
        GLuint list_base;                        /* GL_LIST_BIT */
        struct sgl_tex_attrib *texture;          /* GL_TEXTURE_BIT: bindings, env, texgen, object
                                                    parameters (texture/texture_attrib.h) */
    } attrib_stack[SGL_MAX_ATTRIB_STACK];
    int attrib_depth;              /* frames in use */
    struct sgl_client_attrib_frame {
        GLbitfield mask;
        sgl_pixel_store pack, unpack;
        sgl_array_state arrays;
    } client_attrib_stack[SGL_MAX_CLIENT_ATTRIB_STACK];
    int client_attrib_depth;
    /* ==== END attribute stacks ==== */
} sgl_context;

/* The calling thread's current context (NULL if none). Read on every GL
 * call, so it is in the initial-exec TLS model, as GL implementations'
 * dispatch pointers are: glibc keeps static TLS room for a few such
 * variables in libraries loaded with dlopen (PyOpenGL loads libGL so). */
#define SGL_TLS_INITIAL_EXEC __attribute__((tls_model("initial-exec")))
#ifdef __cplusplus
#define SGL_THREAD_LOCAL thread_local /* unit tests include this header */
#else
#define SGL_THREAD_LOCAL _Thread_local
#endif
SGL_HIDDEN extern SGL_THREAD_LOCAL sgl_context *sgl_current_context_tls SGL_TLS_INITIAL_EXEC;
static inline sgl_context *sgl_current_context(void) { return sgl_current_context_tls; }
SGL_HIDDEN void sgl_set_current_context(sgl_context *ctx);

/* Create a context with every state variable at its initial value
 * (spec chapter 6 state tables). NULL on out-of-memory. */
SGL_HIDDEN sgl_context *sgl_context_create(void);
SGL_HIDDEN void sgl_context_destroy(sgl_context *ctx);
/* Make ctx use share's shared objects (display lists, textures): GLX share
 * contexts, OSMesa sharelists. Call right after creation. */
SGL_HIDDEN void sgl_context_share(sgl_context *ctx, sgl_context *share);
/* Bind a framebuffer; the first binding of a context sets viewport and
 * scissor to the framebuffer's size (spec 2.11.1 and GLX/OSMesa rules). */
SGL_HIDDEN void sgl_context_bind_framebuffer(sgl_context *ctx, sgl_framebuffer *draw, sgl_framebuffer *read);

/* Record an error: only the first error is kept until glGetError (spec
 * 2.5). sgl_error_why also says why, for SOFTGL_DEBUG=1, which prints
 * every error raised (common/gl_debug.h); plain sgl_error names the C
 * function that raised it. Both are statements.
 *
 * The empty asm after the call keeps the caller's frame: without it a
 * function whose last act is raising an error jumps to sgl_error_at (a
 * tail call), and SOFTGL_DEBUG could no longer find the entry point on the
 * stack. It is on the error path only and emits no instruction. */
SGL_HIDDEN void sgl_error_at(sgl_context *ctx, GLenum code, const char *func, const char *why);
#define sgl_error_why(ctx, code, why)                   \
    do {                                                \
        sgl_error_at((ctx), (code), __func__, (why));   \
        __asm__ volatile("");                           \
    } while (0)
#define sgl_error(ctx, code) sgl_error_why(ctx, code, NULL)

/* Mark derived state (composite matrices, normal matrix) for recomputation. */
static inline void sgl_invalidate(sgl_context *ctx) { ctx->derived_dirty = true; }
SGL_HIDDEN void sgl_update_derived(sgl_context *ctx);

/* Current matrix stack for glMatrixMode. */
SGL_HIDDEN sgl_matrix_stack *sgl_current_matrix_stack(sgl_context *ctx);

#define SGL_WHY_INSIDE_BEGIN_END "not allowed between glBegin and glEnd (spec 2.6.3)"

/* Common prologue of entry points: fetch the current context, return if
 * none; for commands not allowed between glBegin and glEnd (spec 2.6.3),
 * raise GL_INVALID_OPERATION there. */
#define SGL_GET_CONTEXT(ctx)                       \
    sgl_context *ctx = sgl_current_context();     \
    if (!ctx) return
#define SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx)     \
    SGL_GET_CONTEXT(ctx);                         \
    if (ctx->assembly.inside) {                   \
        sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_INSIDE_BEGIN_END); \
        return;                                   \
    }
#define SGL_GET_CONTEXT_RET(ctx, ret)              \
    sgl_context *ctx = sgl_current_context();     \
    if (!ctx) return ret
#define SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, ret) \
    SGL_GET_CONTEXT_RET(ctx, ret);                 \
    if (ctx->assembly.inside) {                   \
        sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_INSIDE_BEGIN_END); \
        return ret;                               \
    }

#endif
