/* Display lists (GL 2.1 spec 5.4): the storage of recorded commands and
 * the helpers the generated recorders (dlist_record.c, tools/gen_dlist.py)
 * use. A list is an array of 8-byte words; each command is one node:
 *
 *   w[0]        header: opcode, length of the node in words
 *   w[1..n]     the n parameters in order; a pointer parameter holds the
 *               word offset (from w[0]) of its copied data, 0 for NULL
 *   w[n+1..]    the copied data of the pointer parameters
 */
#ifndef SGL_DLIST_H
#define SGL_DLIST_H

#include "state/context.h"

typedef union sgl_dlist_word {
    uint32_t u;
    int32_t i;
    float f;
    double d;
    int64_t l;
    struct {
        uint16_t op;
        uint16_t pad;
        uint32_t n;
    } h;
} sgl_dlist_word;

#define SGL_DLIST_WORDS(bytes) (((bytes) + sizeof(sgl_dlist_word) - 1) / sizeof(sgl_dlist_word))

typedef struct sgl_display_list {
    sgl_dlist_word *words;
    size_t len;               /* words in use */
} sgl_display_list;

/* A new node of `words` words at the end of the list being compiled, its
 * header filled in; NULL (and GL_OUT_OF_MEMORY) if it cannot grow. */
SGL_HIDDEN sgl_dlist_word *sgl_dlist_append(sgl_context *ctx, unsigned op, size_t words);
/* count * elem_size, 0 for a negative count (the command's own check
 * raises the error when the list is executed). */
SGL_HIDDEN size_t sgl_dlist_bytes(long long count, size_t elem_size);

/* Sizes the registry writes as COMPSIZE(): */
SGL_HIDDEN int sgl_dlist_pname_count(GLenum pname);             /* values of a vector parameter */
SGL_HIDDEN size_t sgl_dlist_list_names_bytes(GLsizei n, GLenum type); /* glCallLists */
SGL_HIDDEN int sgl_dlist_map1_count(GLenum target, GLint stride, GLint order);
SGL_HIDDEN int sgl_dlist_map2_count(GLenum target, GLint ustride, GLint uorder, GLint vstride, GLint vorder);

/* Images are stored tightly packed (alignment 1, no row length, no skips,
 * bytes in host order, bitmaps most significant bit first) ... */
SGL_HIDDEN size_t sgl_dlist_image_bytes(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type);
SGL_HIDDEN void sgl_dlist_image_copy(sgl_context *ctx, void *dst, const void *src, GLsizei w, GLsizei h,
                                     GLsizei d, GLenum format, GLenum type);
/* With a pixel unpack buffer bound, a pointer is an offset into it and the
 * data are read from it at compile time (spec 5.4): the address of the
 * image (or of `bytes` bytes, offset a multiple of `align`) to copy, or
 * false after GL_INVALID_OPERATION when the buffer does not allow the
 * access (the command is then not compiled). Without a buffer, *out = ptr. */
SGL_HIDDEN bool sgl_dlist_unpack_image(sgl_context *ctx, const void *ptr, GLsizei w, GLsizei h, GLsizei d,
                                       GLenum format, GLenum type, const void **out);
SGL_HIDDEN bool sgl_dlist_unpack_data(sgl_context *ctx, const void *ptr, size_t bytes, size_t align,
                                      const void **out);
/* ... and replayed with that default unpack state and no unpack buffer. */
SGL_HIDDEN void sgl_dlist_unpack_default(sgl_context *ctx, sgl_pixel_store *saved);
SGL_HIDDEN void sgl_dlist_unpack_restore(sgl_context *ctx, const sgl_pixel_store *saved);

/* Generated: run one recorded command through its implementation. */
SGL_HIDDEN void sgl_dlist_replay_node(struct sgl_context *ctx, const sgl_dlist_word *w);
/* The header's pad bits: SGL_DLIST_FLAG_DRAW marks the glBegin of a
 * primitive recorded for a draw command (sgl_dlist_mark_draw, right after
 * recording it): the replay skips the primitive up to its glEnd when it
 * meets it inside glBegin/glEnd. */
#define SGL_DLIST_FLAG_DRAW 1u
SGL_HIDDEN void sgl_dlist_mark_draw(sgl_context *ctx);
/* Generated: whether a node is a glBegin or a glEnd. */
typedef enum sgl_dlist_node_kind {
    SGL_DLIST_NODE_OTHER,
    SGL_DLIST_NODE_BEGIN,
    SGL_DLIST_NODE_END,
} sgl_dlist_node_kind;
SGL_HIDDEN sgl_dlist_node_kind sgl_dlist_node_kind_of(const sgl_dlist_word *w);

/* Execute list `name` (glCallList), honouring GL_MAX_LIST_NESTING. */
SGL_HIDDEN void sgl_dlist_call(sgl_context *ctx, GLuint name);
SGL_HIDDEN void sgl_dlist_free(void *list);

#endif
