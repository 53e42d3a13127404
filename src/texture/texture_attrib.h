/* The texture attribute group (GL 2.1 spec 6.1.14 and tables 6.16-6.22:
 * GL_TEXTURE_BIT): per unit the bindings of every target, the texture
 * environment and texture coordinate generation, and the parameters of
 * the bound texture objects. glPushAttrib keeps a reference to each bound
 * object, so a pop rebinds the same object (the default object of its
 * target if the name was deleted meanwhile) and puts its parameters back.
 * The active unit and the enables are the attribute stack's own state
 * (api/gl_attrib.c). */
#ifndef SGL_TEXTURE_ATTRIB_H
#define SGL_TEXTURE_ATTRIB_H

#include "texture/texture_state.h"

typedef struct sgl_tex_attrib sgl_tex_attrib;

/* A copy of the group, holding references; NULL when out of memory. */
SGL_HIDDEN sgl_tex_attrib *sgl_tex_attrib_save(const sgl_texture_state *ts);
/* Puts the group back into ts and frees the copy. */
SGL_HIDDEN void sgl_tex_attrib_restore(sgl_texture_state *ts, sgl_tex_attrib *a);
/* Frees a copy without restoring it (context destruction). */
SGL_HIDDEN void sgl_tex_attrib_free(sgl_tex_attrib *a);

#endif
