/*
 * Test-only recording GL layer.  record.c defines the gl* entry points that
 * GLU calls; a test executable linked with -rdynamic (ENABLE_EXPORTS) exports
 * them, so libGLU — ours or, in glu_probe, the system's — binds to these
 * definitions ahead of any real GL library and the primitive stream, matrix
 * and texture uploads can be inspected deterministically without rendering.
 */
#ifndef GLU_TEST_RECORD_H
#define GLU_TEST_RECORD_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { REC_BEGIN = 1, REC_END, REC_VERTEX, REC_NORMAL, REC_TEXCOORD };

typedef struct {
    int kind;
    GLenum prim;     /* REC_BEGIN only */
    float v[4];      /* values as GL would store them (float) */
} rec_event;

typedef struct {
    GLenum target;
    GLint level, internalformat, border;
    GLsizei w, h, d;
    GLenum format, type;
    unsigned char *pixels;   /* tightly packed copy (unpack state applied) */
    size_t size;
} rec_teximage;

extern rec_event *rec_events;
extern size_t rec_nevents;
extern double rec_matrix[16];        /* column-major, all matrix calls compose here */
extern rec_teximage *rec_tex;
extern size_t rec_ntex;
extern GLint rec_max_texture_size;   /* answered for GL_MAX_TEXTURE_SIZE (reset: 1024) */
extern GLint rec_proxy_limit;        /* proxies fail above this size (0: the max size) */
extern int rec_begin_depth_error;    /* glBegin inside glBegin / glEnd without glBegin */

void rec_reset(void);
/* Bytes per pixel of a (format, type) pair, 0 when unknown. */
size_t rec_pixel_size(GLenum format, GLenum type);
/* Bytes per element (the unit GL_UNPACK_SWAP_BYTES swaps). */
size_t rec_element_size(GLenum type);
void rec_dump_events(FILE *f);
void rec_dump_matrix(FILE *f);

#ifdef __cplusplus
}
#endif
#endif
