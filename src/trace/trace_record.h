/* The inspector's records: one small struct per recorded draw, primitive
 * and fragment of a traced frame (trace.c fills them, trace_json.c writes
 * them). */
#ifndef SGL_TRACE_RECORD_H
#define SGL_TRACE_RECORD_H

#include "geom/clip.h"
#include "geom/light.h"
#include "trace/trace.h"

#include <stdio.h>

/* The matrices and transform state a draw (glBegin, glDrawArrays, ...) saw. */
typedef struct sgl_trace_draw_rec {
    GLenum mode;
    sgl_mat4 modelview, projection, texture0;
    int depth[3]; /* stack depths: modelview, projection, texture unit 0 */
    char composition[3][256];
    int viewport[4];
    double depth_range[2];
    bool scissor_test;
    int scissor[4];
    bool lighting, cull, program;
    GLenum cull_mode, front_face;
    int lights; /* bit i: GL_LIGHTi enabled */
} sgl_trace_draw_rec;

/* One vertex through the stages. */
typedef struct sgl_trace_vertex_rec {
    float obj[4], eye[4], clip[4], ndc[3], win[4];
    float color[4];
    unsigned clipmask;
    int lit; /* index in the frame's lit[], -1: unlit */
} sgl_trace_vertex_rec;

/* The lighting terms of one lit vertex. */
typedef struct sgl_trace_lit {
    float obj[4], clip[4];
    float normal[3];
    sgl_light_term term[SGL_MAX_LIGHTS];
} sgl_trace_lit;

typedef struct sgl_trace_prim {
    int draw;
    int kind; /* 1 point, 2 line, 3 triangle */
    sgl_trace_vertex_rec v[3];
    unsigned planes; /* clipped against (bits as clipmask) */
    int nclipped;    /* vertices after clipping; 0: none recorded */
    int clipped;     /* the first of them in the frame's clipv[] */
    bool have_area, front, culled;
    bool feedback; /* drawn in GL_FEEDBACK or GL_SELECT mode */
    int64_t area2;
    const char *result;
} sgl_trace_prim;

typedef struct sgl_trace_frag {
    int prim;
    float z;
    float color[4];
    bool front;
    sgl_frag_fate fate;
} sgl_trace_frag;

typedef struct sgl_trace {
    int frame;
    sgl_trace_draw_rec *draws;
    int ndraws, cap_draws;
    sgl_trace_prim *prims;
    int nprims, cap_prims;
    bool truncated;
    float (*clipv)[3][4]; /* clipped vertices: clip, ndc (xyz), win */
    int nclipv, cap_clipv;
    sgl_trace_lit *lit;
    int nlit, cap_lit;
    sgl_trace_frag *frags;
    int nfrags, cap_frags;
    bool pixel;
    int px, py;
} sgl_trace;

/* The frame's image, width x height RGBA rows top-down (may be NULL), and
 * the traced pixel's final colour/depth. */
typedef struct sgl_trace_image {
    int width, height;
    unsigned char *rgba;
    bool pixel_inside;
    float pixel_color[4];
    double pixel_depth; /* -1: no depth buffer */
} sgl_trace_image;

/* trace_json.c: one frame as a JSON object (after the first, a comma). */
SGL_HIDDEN void sgl_trace_json_frame(FILE *f, const sgl_trace *t, const sgl_trace_image *img, bool first);

#endif
