/* Texture state for glGet (GL 2.1 tables 6.16-6.20, 6.36): answered by
 * api/gl_texture_param.c, asked by api/get_table.c for pnames it does not
 * know itself. */
#ifndef SGL_API_TEXTURE_GET_H
#define SGL_API_TEXTURE_GET_H

#include "api/get_table.h"

SGL_HIDDEN bool sgl_texture_get_lookup(sgl_context *ctx, GLenum pname, sgl_get_values *out);

#endif
