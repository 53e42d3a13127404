/* Evaluators (GL 2.1 spec 5.1): Bezier curves and surfaces in the
 * Bernstein basis, evaluated by de Casteljau's construction (repeated
 * linear interpolation, course notes Part II "Bezier curves"), with the
 * partial derivatives GL_AUTO_NORMAL needs. */
#ifndef SGL_GEOM_EVAL_H
#define SGL_GEOM_EVAL_H

#include "state/context.h"

/* Values per control point of a GL_MAP1_* / GL_MAP2_* target; 0 if the
 * enum is not a map target of that dimension. */
SGL_HIDDEN int sgl_eval_map1_index(GLenum target);  /* 0..8 or -1 */
SGL_HIDDEN int sgl_eval_map2_index(GLenum target);  /* 0..8 or -1 */
SGL_HIDDEN int sgl_eval_map_components(int index);  /* k of map index 0..8 */

/* p(t) = sum_i B_i^n(t) P_i for the `order` (= n + 1) control points of k
 * components, point i at cp + i * stride; t is the normalised parameter
 * (u - u1) / (u2 - u1). If deriv is not NULL it receives dp/dt. */
SGL_HIDDEN void sgl_eval_bezier(const float *cp, int order, int k, int stride, float t, float *out,
                                float *deriv);

/* The tensor-product surface of uorder x vorder points (u-major, k
 * components each, tightly packed) at normalised (s, t); du/dv, when not
 * NULL, receive the partial derivatives with respect to s and t. */
SGL_HIDDEN void sgl_eval_bezier_surface(const float *cp, int uorder, int vorder, int k, float s, float t,
                                        float *out, float *du, float *dv);

#endif
