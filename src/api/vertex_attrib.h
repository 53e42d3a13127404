/* Setting the current vertex attributes: shared by the immediate-mode
 * entry points (gl_vertex.c) and vertex arrays (gl_array.c), so both paths
 * run the same code (spec 2.8: an array element is equivalent to the
 * corresponding immediate-mode calls). */
#ifndef SGL_VERTEX_ATTRIB_H
#define SGL_VERTEX_ATTRIB_H

#include "state/context.h"

SGL_HIDDEN void sgl_attrib_vertex(sgl_context *ctx, float x, float y, float z, float w);
SGL_HIDDEN void sgl_attrib_color(sgl_context *ctx, float r, float g, float b, float a);
SGL_HIDDEN void sgl_attrib_secondary(sgl_context *ctx, float r, float g, float b);
SGL_HIDDEN void sgl_attrib_normal(sgl_context *ctx, float x, float y, float z);
SGL_HIDDEN void sgl_attrib_texcoord(sgl_context *ctx, int unit, float s, float t, float r, float q);
/* GL_TEXTUREi -> i, or -1 when out of range. */
SGL_HIDDEN int sgl_texture_unit_index(GLenum unit);

#endif
