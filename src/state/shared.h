/* Objects shared between contexts (GL 2.1 spec 5.4 for display lists,
 * 3.8.12 for texture objects; GLX 1.4 section 3.3.7 and OSMesa's sharelist
 * say which contexts share them). A context points at one sgl_shared; a
 * context created with a share context points at that context's. The
 * struct lives until its last context is destroyed (reference count). */
#ifndef SGL_SHARED_H
#define SGL_SHARED_H

#include <pthread.h>

#include "common.h"

/* A name space: GL object names -> objects, kept sorted by name so that
 * lookups are a binary search and glGenLists/glGenTextures can find the
 * lowest run of unused names. */
typedef struct sgl_name_map {
    struct sgl_name_entry {
        GLuint name;
        void *obj;
    } *e;
    size_t count, cap;
} sgl_name_map;

typedef struct sgl_shared {
    int refcount;
    pthread_mutex_t lock;     /* guards the maps (contexts may be current in several threads) */
    sgl_name_map lists;       /* display lists: struct sgl_display_list * */
    sgl_name_map buffers;     /* buffer objects (GL 2.1 spec 2.9): sgl_buffer * */
    /* shader and program objects, one name space (spec 2.15; api/shader_object.h) */
    sgl_name_map shader_objects;
    /* texture objects (spec 3.8.12): struct sgl_tex_object *, one reference
     * each held by the map; names handed out from texture_next_name on */
    sgl_name_map textures;
    GLuint texture_next_name;
} sgl_shared;

/* A buffer object (GL 2.1 spec 2.9, table 2.6). It is referenced by its
 * name-map entry (until glDeleteBuffers) and by every binding to it: the
 * context bindings, each vertex array's binding and the client attribute
 * stack frames. A deleted buffer lives on while a binding (in another
 * context, or a pushed frame) still refers to it: its name is free again
 * (glIsBuffer is false, glGenBuffers may hand it out), the bindings keep
 * the object and report its old name, as Mesa does (spec 2.9). */
typedef struct sgl_buffer {
    GLuint name;
    int refcount;             /* guarded by sgl_shared.lock */
    bool created;             /* bound once: glIsBuffer is true (a glGenBuffers name alone is not) */
    uint8_t *data;            /* the data store; NULL when size is 0 */
    GLsizeiptr size;          /* GL_BUFFER_SIZE */
    GLenum usage;             /* GL_BUFFER_USAGE */
    GLenum access;            /* GL_BUFFER_ACCESS */
    bool mapped;              /* GL_BUFFER_MAPPED */
} sgl_buffer;

/* Reference counting of buffer objects (take the shared lock). */
SGL_HIDDEN void sgl_buffer_ref(sgl_shared *s, sgl_buffer *b);
SGL_HIDDEN void sgl_buffer_unref(sgl_shared *s, sgl_buffer *b);

SGL_HIDDEN sgl_shared *sgl_shared_create(void);
SGL_HIDDEN void sgl_shared_ref(sgl_shared *s);
/* Drops a reference; the last one frees every object in it. */
SGL_HIDDEN void sgl_shared_unref(sgl_shared *s);

/* Frees a display list (api/gl_dlist.c owns their layout). */
SGL_HIDDEN void sgl_dlist_free(void *list);

/* Name maps (callers hold the shared lock). */
SGL_HIDDEN void *sgl_name_map_find(const sgl_name_map *m, GLuint name);
/* Stores obj under name; returns the object it replaces (or NULL), or
 * (void *)-1 when out of memory. */
SGL_HIDDEN void *sgl_name_map_set(sgl_name_map *m, GLuint name, void *obj);
/* Removes name; returns its object (or NULL). */
SGL_HIDDEN void *sgl_name_map_remove(sgl_name_map *m, GLuint name);
/* First name of the lowest run of `range` consecutive unused names
 * (never 0); 0 if there is none. */
SGL_HIDDEN GLuint sgl_name_map_free_run(const sgl_name_map *m, GLuint range);

#endif
