#ifndef SGL_API_ENABLE_H
#define SGL_API_ENABLE_H
#include "state/context.h"
/* The boolean state variable behind an enable cap (glEnable/glIsEnabled,
 * spec 2.x "Enable"/table 6.x), or NULL for an unknown cap. Client-state
 * arrays are not caps (glEnableClientState). */
SGL_HIDDEN bool *sgl_enable_flag(sgl_context *ctx, GLenum cap);
/* The enable flag of a client-side array (glEnableClientState's caps;
 * GL_TEXTURE_COORD_ARRAY of the client active unit), or NULL. */
SGL_HIDDEN bool *sgl_client_array_flag(sgl_context *ctx, GLenum cap);
#endif
