/* Display lists (GL 2.1 spec 5.4): glNewList/glEndList, glCallList(s),
 * glGenLists/glDeleteLists/glIsList, glListBase, and the storage the
 * generated recorders (dlist_record.c) append to. Lists live in the
 * context's sgl_shared, so contexts that share objects share them. */
#include "api/dlist.h"
#include "api/dlist_wrap.h"
#include "api/pixel_buffer.h"
#include "api/pixel_format.h"
#include "state/shared.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define SGL_MAX_LIST_NESTING 64

void sgl_dlist_free(void *list)
{
    sgl_display_list *l = list;
    if (!l) return;
    free(l->words);
    free(l);
}

/* ---- storage used by the recorders ---- */

static void dlist_out_of_memory(sgl_context *ctx, const char *why)
{
    sgl_display_list *l = ctx->dlist.building;
    free(l->words);
    l->words = NULL;
    l->len = 0;
    ctx->dlist.cap = 0;
    ctx->dlist.out_of_memory = true;
    sgl_error_why(ctx, GL_OUT_OF_MEMORY, why);
}

sgl_dlist_word *sgl_dlist_append(sgl_context *ctx, unsigned op, size_t words)
{
    sgl_display_list *l = ctx->dlist.building;
    /* Once the list could not grow it records nothing more until glEndList:
     * the error is raised once (spec 2.5: the command that ran out of memory
     * is the one in error), and no later command retries an allocation that
     * is bound to fail -- each retry of a large realloc under an
     * address-space limit costs as much as the first, so a long list took
     * minutes to finish failing. What was compiled is dropped and its
     * memory returned at once: a truncated list (a glBegin without its
     * glEnd, say) would do arbitrary things when called, and the
     * application needs the memory back. glEndList stores an empty list. */
    if (!l || ctx->dlist.out_of_memory) return NULL;
    if (words > 0xffffffffu || l->len + words > SIZE_MAX / sizeof(sgl_dlist_word) / 2) {
        dlist_out_of_memory(ctx, "display list node too large");
        return NULL;
    }
    if (l->len + words > ctx->dlist.cap) {
        size_t cap = ctx->dlist.cap ? ctx->dlist.cap : 256;
        while (cap < l->len + words) cap *= 2;
        sgl_dlist_word *w = realloc(l->words, cap * sizeof(*w));
        if (!w) {
            dlist_out_of_memory(ctx, "no memory to grow the display list; what it holds is dropped");
            return NULL;
        }
        l->words = w;
        ctx->dlist.cap = cap;
    }
    sgl_dlist_word *w = &l->words[l->len];
    memset(w, 0, words * sizeof(*w));
    w[0].h.op = (uint16_t)op;
    w[0].h.n = (uint32_t)words;
    ctx->dlist.last_node = l->len;
    l->len += words;
    return w;
}

void sgl_dlist_mark_draw(sgl_context *ctx)
{
    sgl_display_list *l = ctx->dlist.building;
    if (!l || ctx->dlist.out_of_memory || ctx->dlist.last_node >= l->len) return;
    l->words[ctx->dlist.last_node].h.pad |= SGL_DLIST_FLAG_DRAW;
}

size_t sgl_dlist_bytes(long long count, size_t elem_size)
{
    return count > 0 ? (size_t)count * elem_size : 0;
}

int sgl_dlist_pname_count(GLenum pname)
{
    switch (pname) {
    /* colours, positions, planes: four values */
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR:
    case GL_TEXTURE_ENV_COLOR: case GL_TEXTURE_BORDER_COLOR: case GL_OBJECT_PLANE: case GL_EYE_PLANE:
    case GL_COLOR_TABLE_SCALE: case GL_COLOR_TABLE_BIAS: case GL_CONVOLUTION_BORDER_COLOR:
    case GL_CONVOLUTION_FILTER_SCALE: case GL_CONVOLUTION_FILTER_BIAS:
        return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: case GL_POINT_DISTANCE_ATTENUATION:
        return 3;
    default:
        return 1;
    }
}

static int list_name_size(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
    }
}

size_t sgl_dlist_list_names_bytes(GLsizei n, GLenum type)
{
    return n > 0 ? (size_t)n * (size_t)list_name_size(type) : 0;
}

/* Evaluator maps: values per control point of a target (spec 5.1). */
static int map_components(GLenum target)
{
    switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
    }
}

int sgl_dlist_map1_count(GLenum target, GLint stride, GLint order)
{
    int k = map_components(target);
    if (k == 0 || order < 1 || stride < k) return 0;
    return (order - 1) * stride + k;
}

int sgl_dlist_map2_count(GLenum target, GLint ustride, GLint uorder, GLint vstride, GLint vorder)
{
    int k = map_components(target);
    if (k == 0 || uorder < 1 || vorder < 1 || ustride < k || vstride < k) return 0;
    /* the farthest value read is at (uorder-1)*ustride + (vorder-1)*vstride */
    return (uorder - 1) * ustride + (vorder - 1) * vstride + k;
}

size_t sgl_dlist_image_bytes(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type)
{
    return sgl_pixel_tight_bytes(w, h, d, format, type);
}

void sgl_dlist_image_copy(sgl_context *ctx, void *dst, const void *src, GLsizei w, GLsizei h, GLsizei d,
                          GLenum format, GLenum type)
{
    sgl_pixel_copy_tight(&ctx->unpack, dst, src, w, h, d, format, type);
}

bool sgl_dlist_unpack_image(sgl_context *ctx, const void *ptr, GLsizei w, GLsizei h, GLsizei d, GLenum format,
                            GLenum type, const void **out)
{
    sgl_pixel_layout l;
    if (!ctx->unpack.buffer) {
        *out = ptr;
        return true;
    }
    if (w <= 0 || h <= 0 || d <= 0 || sgl_pixel_layout_init(format, type, &l) != GL_NO_ERROR) {
        /* Nothing is read; the command's own errors come when it runs. */
        *out = NULL;
        return true;
    }
    return sgl_pbo_unpack_image(ctx, ptr, &l, w, h, d, out);
}

bool sgl_dlist_unpack_data(sgl_context *ctx, const void *ptr, size_t bytes, size_t align, const void **out)
{
    return sgl_pbo_unpack(ctx, ptr, bytes, align, out);
}

void sgl_dlist_unpack_default(sgl_context *ctx, sgl_pixel_store *saved)
{
    /* The saved state keeps the unpack buffer's reference: the memset
     * unbinds it without dropping it, the restore puts it back. */
    *saved = ctx->unpack;
    memset(&ctx->unpack, 0, sizeof(ctx->unpack));
    ctx->unpack.alignment = 1;
}

void sgl_dlist_unpack_restore(sgl_context *ctx, const sgl_pixel_store *saved)
{
    ctx->unpack = *saved;
}

/* ---- execution ---- */

static sgl_display_list *lookup(sgl_context *ctx, GLuint name)
{
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_display_list *l = sgl_name_map_find(&ctx->shared->lists, name);
    pthread_mutex_unlock(&ctx->shared->lock);
    return l;
}

void sgl_dlist_call(sgl_context *ctx, GLuint name)
{
    /* Spec 5.4: a glCallList beyond the nesting limit is ignored. */
    if (ctx->dlist.nesting >= SGL_MAX_LIST_NESTING) return;
    sgl_display_list *l = lookup(ctx, name);
    if (!l) return;
    ctx->dlist.nesting++;
    for (size_t i = 0; i < l->len; i += l->words[i].h.n) {
        const sgl_dlist_word *w = &l->words[i];
        if (ctx->assembly.inside && (w[0].h.pad & SGL_DLIST_FLAG_DRAW)) {
            /* A compiled glDrawArrays/glDrawElements/glArrayElement... (a
             * primitive recorded in their place) met inside glBegin/glEnd:
             * the command is an error (spec 2.8) and its vertices must not
             * join the open primitive, so it is skipped up to its glEnd,
             * as Mesa does. A glBegin the list holds itself just raises its
             * error (spec 2.6.3). */
            sgl_error_why(ctx, GL_INVALID_OPERATION, SGL_WHY_INSIDE_BEGIN_END);
            while (i + w[0].h.n < l->len && sgl_dlist_node_kind_of(w) != SGL_DLIST_NODE_END) {
                i += w[0].h.n;
                w = &l->words[i];
            }
            continue;
        }
        sgl_dlist_replay_node(ctx, w);
    }
    ctx->dlist.nesting--;
}

SGL_API(glCallList)(GLuint list)
{
    SGL_GET_CONTEXT(ctx);
    sgl_dlist_call(ctx, list);
}

SGL_API(glCallLists)(GLsizei n, GLenum type, const GLvoid *lists)
{
    SGL_GET_CONTEXT(ctx);
    int size = list_name_size(type);
    if (n < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "n is negative");
        return;
    }
    if (size == 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not a list name type");
        return;
    }
    if (!lists) return;
    const uint8_t *p = lists;
    for (GLsizei i = 0; i < n; i++, p += size) {
        /* Spec 5.4, the list of types of glCallLists. */
        GLuint off;
        switch (type) {
        case GL_BYTE: off = (GLuint)(GLint)(int8_t)p[0]; break;
        case GL_UNSIGNED_BYTE: off = p[0]; break;
        case GL_SHORT: { int16_t v; memcpy(&v, p, 2); off = (GLuint)(GLint)v; break; }
        case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, p, 2); off = v; break; }
        case GL_INT: { int32_t v; memcpy(&v, p, 4); off = (GLuint)v; break; }
        case GL_UNSIGNED_INT: memcpy(&off, p, 4); break;
        case GL_FLOAT: { float v; memcpy(&v, p, 4); off = (GLuint)(GLint)v; break; }
        case GL_2_BYTES: off = ((GLuint)p[0] << 8) | p[1]; break;
        case GL_3_BYTES: off = ((GLuint)p[0] << 16) | ((GLuint)p[1] << 8) | p[2]; break;
        default: off = ((GLuint)p[0] << 24) | ((GLuint)p[1] << 16) | ((GLuint)p[2] << 8) | p[3]; break;
        }
        sgl_dlist_call(ctx, ctx->dlist.base + off);
    }
}

SGL_API(glListBase)(GLuint base)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->dlist.base = base;
}

/* ---- definition ---- */

SGL_EXPORT void GLAPIENTRY glNewList(GLuint list, GLenum mode)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (list == 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "list is 0");
        return;
    }
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_COMPILE or GL_COMPILE_AND_EXECUTE");
        return;
    }
    if (ctx->dlist.compiling) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "a display list is already being compiled");
        return;
    }
    sgl_display_list *l = calloc(1, sizeof(*l));
    if (!l) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a display list");
        return;
    }
    ctx->dlist.building = l;
    ctx->dlist.cap = 0;
    ctx->dlist.out_of_memory = false;
    ctx->dlist.compiling = true;
    ctx->dlist.execute = mode == GL_COMPILE_AND_EXECUTE;
    ctx->dlist.index = list;
    ctx->dlist.mode = mode;
}

SGL_EXPORT void GLAPIENTRY glEndList(void)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!ctx->dlist.compiling) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "glEndList without glNewList");
        return;
    }
    sgl_display_list *l = ctx->dlist.building;
    /* The new list replaces the old one only now (spec 5.4). */
    pthread_mutex_lock(&ctx->shared->lock);
    void *old = sgl_name_map_set(&ctx->shared->lists, ctx->dlist.index, l);
    pthread_mutex_unlock(&ctx->shared->lock);
    if (old == (void *)-1) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to store the display list");
        sgl_dlist_free(l);
    } else {
        sgl_dlist_free(old);
    }
    ctx->dlist.building = NULL;
    ctx->dlist.compiling = false;
    ctx->dlist.execute = false;
    ctx->dlist.index = 0;
    ctx->dlist.mode = 0;
}

SGL_EXPORT GLuint GLAPIENTRY glGenLists(GLsizei range)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, 0);
    if (range < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "range is negative");
        return 0;
    }
    if (range == 0) return 0;
    pthread_mutex_lock(&ctx->shared->lock);
    GLuint first = sgl_name_map_free_run(&ctx->shared->lists, (GLuint)range);
    /* The names become lists (empty ones), so glIsList is true for them
     * and the next glGenLists does not hand them out again. */
    for (GLsizei i = 0; first && i < range; i++) {
        sgl_display_list *l = calloc(1, sizeof(*l));
        if (!l || sgl_name_map_set(&ctx->shared->lists, first + (GLuint)i, l) == (void *)-1) {
            free(l);
            for (GLsizei k = 0; k < i; k++) sgl_dlist_free(sgl_name_map_remove(&ctx->shared->lists, first + (GLuint)k));
            first = 0;
            break;
        }
    }
    pthread_mutex_unlock(&ctx->shared->lock);
    if (!first) sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no range of free list names, or no memory");
    return first;
}

SGL_EXPORT void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (range < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "range is negative");
        return;
    }
    pthread_mutex_lock(&ctx->shared->lock);
    sgl_name_map *m = &ctx->shared->lists;
    uint64_t end = (uint64_t)list + (uint64_t)range;
    /* Walk the stored names rather than the range (a range may be huge). */
    for (size_t i = 0; i < m->count;) {
        GLuint name = m->e[i].name;
        if (name >= list && name < end)
            sgl_dlist_free(sgl_name_map_remove(m, name));
        else
            i++;
    }
    pthread_mutex_unlock(&ctx->shared->lock);
}

SGL_EXPORT GLboolean GLAPIENTRY glIsList(GLuint list)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END_RET(ctx, GL_FALSE);
    return list != 0 && lookup(ctx, list) ? GL_TRUE : GL_FALSE;
}
