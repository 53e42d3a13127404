/* Evaluator, feedback and selection state of a context (GL 2.1 spec
 * 5.1-5.3; the fields are in state/context.h's marked block). */
#ifndef SGL_API_EVAL_H
#define SGL_API_EVAL_H

#include "state/context.h"

/* Table 6.26/6.31 initial values: every map of order 1 on [0,1] with its
 * initial control point, all maps and GL_AUTO_NORMAL disabled, grids of one
 * segment on [0,1], GL_RENDER mode, empty name stack. */
SGL_HIDDEN void sgl_eval_context_init(sgl_context *ctx);
SGL_HIDDEN void sgl_eval_context_free(sgl_context *ctx);

/* The enable flag of GL_MAP1_*, GL_MAP2_* and GL_AUTO_NORMAL, NULL for
 * other caps (for api/gl_enable.c). */
SGL_HIDDEN bool *sgl_eval_enable_flag(sgl_context *ctx, GLenum cap);

/* glPushAttrib/glPopAttrib (spec 6.1.14): save the evaluator state of
 * frame `depth`; restore it for a frame pushed with `mask` (GL_EVAL_BIT:
 * enables, AUTO_NORMAL and grids; GL_ENABLE_BIT: the enables). */
SGL_HIDDEN void sgl_eval_attrib_save(sgl_context *ctx, int depth);
SGL_HIDDEN void sgl_eval_attrib_restore(sgl_context *ctx, int depth, GLbitfield mask);

#endif
