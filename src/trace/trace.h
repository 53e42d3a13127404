/* The pipeline inspector's recorder (SOFTGL_TRACE, docs/INSPECTOR.md).
 *
 * For the frames SOFTGL_TRACE_FRAMES lists, every primitive is recorded
 * through every stage of geom/ (object, eye, clip, normalised device and
 * window coordinates, lighting terms, clipping, facing and culling) with
 * the matrices of its draw, and, with SOFTGL_TRACE_PIXEL, the fate of every
 * fragment at that pixel in fragment/; the frame's image is added at its
 * end and the whole written as JSON for tools/softgl-inspect.
 *
 * Off, the cost is one predictable branch where a stage starts: the hooks
 * are SGL_TRACE(call), which runs the call only while sgl_trace_active is
 * set, that is while a listed frame is drawn. Frames are counted per
 * process: frame k ends at the k+1-th glFinish or SwapBuffers (glX, egl). */
#ifndef SGL_TRACE_H
#define SGL_TRACE_H

#include "state/context.h"
#include "fragment/fragment_batch.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Non-NULL exactly while a traced frame is drawn. */
struct sgl_trace;
SGL_HIDDEN extern struct sgl_trace *sgl_trace_active;
/* True when SOFTGL_TRACE names a file: matrix compositions are followed. */
SGL_HIDDEN extern bool sgl_trace_enabled;
/* The traced pixel while a traced frame with SOFTGL_TRACE_PIXEL is drawn
 * (binning off, fragment/ takes its general path), else false. */
SGL_HIDDEN extern bool sgl_trace_pixel_active;

#define SGL_TRACE(call)                                     \
    do {                                                    \
        if (__builtin_expect(sgl_trace_active != NULL, 0)) call; \
    } while (0)

/* Read SOFTGL_TRACE, SOFTGL_TRACE_FRAMES and SOFTGL_TRACE_PIXEL once (at
 * the first context); nothing happens without SOFTGL_TRACE. */
SGL_HIDDEN void sgl_trace_init_from_env(void);
/* The same from values (tests): path NULL turns tracing off; frames as in
 * SOFTGL_TRACE_FRAMES ("0", "3,10-12"); pixel NULL or "x,y". Returns false
 * (and traces nothing) when a value does not parse. Frame counting starts
 * again at 0. */
SGL_HIDDEN bool sgl_trace_configure(const char *path, const char *frames, const char *pixel);
/* Parse a frame list into a bitset of frames 0..max-1 (true when it all
 * parses). */
SGL_HIDDEN bool sgl_trace_parse_frames(const char *s, unsigned char *bits, int max);

/* Frame boundaries: glFinish, glXSwapBuffers, eglSwapBuffers, called
 * with the context current (its draw buffer is the frame's image). */
SGL_HIDDEN void sgl_trace_frame_end(sgl_context *ctx);
/* Write and close the file now (tests; also at exit). */
SGL_HIDDEN void sgl_trace_finish(void);

/* geom/ hooks (SGL_TRACE). */
SGL_HIDDEN void sgl_trace_draw(sgl_context *ctx, GLenum mode);
SGL_HIDDEN void sgl_trace_vertex(sgl_context *ctx, const sgl_vertex *v);
SGL_HIDDEN void sgl_trace_point(sgl_context *ctx, const sgl_vertex *v);
SGL_HIDDEN void sgl_trace_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b);
/* The line as it is drawn: clipped, in window coordinates. */
SGL_HIDDEN void sgl_trace_line_drawn(const sgl_vertex *a, const sgl_vertex *b);
/* A triangle as assembled; then what clipping left (in window
 * coordinates, planes = the clip planes it was clipped against); then the
 * signed area (twice, on the sub-pixel grid), facing and the cull decision. */
SGL_HIDDEN void sgl_trace_triangle(sgl_context *ctx, const sgl_vertex *const v[3]);
SGL_HIDDEN void sgl_trace_clipped(unsigned planes, const sgl_vertex *verts, int n);
SGL_HIDDEN void sgl_trace_facing(int64_t area2, bool front, bool culled);

/* fragment/ hook: index of the traced pixel's fragment in b (-1 none),
 * checked once per batch; then its fate. */
/* Best outcome first: a multisampled fragment reports its best sample's. */
typedef enum sgl_frag_fate {
    SGL_FRAG_WRITTEN,
    SGL_FRAG_MASKED, /* passed, no colour channel written */
    SGL_FRAG_STIPPLE,
    SGL_FRAG_COVERAGE,
    SGL_FRAG_ALPHA,
    SGL_FRAG_STENCIL,
    SGL_FRAG_DEPTH,
} sgl_frag_fate;
SGL_HIDDEN int sgl_trace_pixel_index(const sgl_frag_batch *b, int n);
SGL_HIDDEN void sgl_trace_fragment(sgl_context *ctx, const sgl_frag_batch *b, int i, sgl_frag_fate fate);

/* api/gl_matrix.c hooks (while sgl_trace_enabled): the factor a load or
 * multiply is about to apply to the current stack level, and a push. */
SGL_HIDDEN void sgl_trace_matrix_op(const sgl_matrix_stack *s, const sgl_mat4 *m, bool load);
SGL_HIDDEN void sgl_trace_matrix_push(const sgl_matrix_stack *s);
/* The composition of s's current matrix as text ("I·T(2,1,-7)·R(30,0,1,0)"),
 * "?" when unknown (set before tracing started, or by a command not
 * followed). */
SGL_HIDDEN const char *sgl_trace_matrix_composition(const sgl_matrix_stack *s);
/* Name one factor: I, T(x,y,z), S(x,y,z), R(angle,x,y,z), else M. */
SGL_HIDDEN void sgl_trace_matrix_name(const sgl_mat4 *m, char *out, size_t size);

/* The frame's image as a PNG (run-length deflate, trace_png.c) in memory:
 * rgba rows top-down. Returns malloc'ed bytes and their count in *size. */
SGL_HIDDEN unsigned char *sgl_trace_png_encode(const unsigned char *rgba, int width, int height, size_t *size);

#ifdef __cplusplus
}
#endif

#endif
