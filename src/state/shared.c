/* Shared objects: reference counting and the sorted name maps. */
#include "state/shared.h"
#include "api/shader_object.h"
#include "texture/texture.h"

#include <stdlib.h>
#include <string.h>

sgl_shared *sgl_shared_create(void)
{
    sgl_shared *s = calloc(1, sizeof(*s));
    if (!s) return NULL;
    s->refcount = 1;
    s->texture_next_name = 1;
    pthread_mutex_init(&s->lock, NULL);
    return s;
}

void sgl_shared_ref(sgl_shared *s)
{
    pthread_mutex_lock(&s->lock);
    s->refcount++;
    pthread_mutex_unlock(&s->lock);
}

void sgl_shared_unref(sgl_shared *s)
{
    if (!s) return;
    pthread_mutex_lock(&s->lock);
    int left = --s->refcount;
    pthread_mutex_unlock(&s->lock);
    if (left > 0) return;
    for (size_t i = 0; i < s->lists.count; i++) sgl_dlist_free(s->lists.e[i].obj);
    free(s->lists.e);
    /* Every context has released its bindings by now (api/buffer.h,
     * sgl_buffer_release_context), so only the map's references remain. */
    for (size_t i = 0; i < s->buffers.count; i++) {
        sgl_buffer *b = s->buffers.e[i].obj;
        free(b->data);
        free(b);
    }
    free(s->buffers.e);
    sgl_shader_objects_free_all(&s->shader_objects);
    /* Bindings in contexts hold their own references. */
    for (size_t i = 0; i < s->textures.count; i++) sgl_tex_unref(s->textures.e[i].obj);
    free(s->textures.e);
    pthread_mutex_destroy(&s->lock);
    free(s);
}

void sgl_buffer_ref(sgl_shared *s, sgl_buffer *b)
{
    if (!b) return;
    pthread_mutex_lock(&s->lock);
    b->refcount++;
    pthread_mutex_unlock(&s->lock);
}

void sgl_buffer_unref(sgl_shared *s, sgl_buffer *b)
{
    if (!b) return;
    pthread_mutex_lock(&s->lock);
    int left = --b->refcount;
    pthread_mutex_unlock(&s->lock);
    if (left > 0) return;
    free(b->data);
    free(b);
}

/* Index of the first entry with e[i].name >= name. */
static size_t lower_bound(const sgl_name_map *m, GLuint name)
{
    size_t lo = 0, hi = m->count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (m->e[mid].name < name)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

void *sgl_name_map_find(const sgl_name_map *m, GLuint name)
{
    size_t i = lower_bound(m, name);
    return i < m->count && m->e[i].name == name ? m->e[i].obj : NULL;
}

void *sgl_name_map_set(sgl_name_map *m, GLuint name, void *obj)
{
    size_t i = lower_bound(m, name);
    if (i < m->count && m->e[i].name == name) {
        void *old = m->e[i].obj;
        m->e[i].obj = obj;
        return old;
    }
    if (m->count == m->cap) {
        size_t cap = m->cap ? m->cap * 2 : 64;
        struct sgl_name_entry *e = realloc(m->e, cap * sizeof(*e));
        if (!e) return (void *)-1;
        m->e = e;
        m->cap = cap;
    }
    memmove(&m->e[i + 1], &m->e[i], (m->count - i) * sizeof(m->e[0]));
    m->e[i].name = name;
    m->e[i].obj = obj;
    m->count++;
    return NULL;
}

void *sgl_name_map_remove(sgl_name_map *m, GLuint name)
{
    size_t i = lower_bound(m, name);
    if (i >= m->count || m->e[i].name != name) return NULL;
    void *old = m->e[i].obj;
    memmove(&m->e[i], &m->e[i + 1], (m->count - i - 1) * sizeof(m->e[0]));
    m->count--;
    return old;
}

GLuint sgl_name_map_free_run(const sgl_name_map *m, GLuint range)
{
    if (range == 0) return 0;
    uint64_t start = 1;
    for (size_t i = 0; i < m->count; i++) {
        if (m->e[i].name < start) continue;
        if ((uint64_t)m->e[i].name - start >= range) break;
        start = (uint64_t)m->e[i].name + 1;
    }
    return start + range - 1 <= 0xffffffffu ? (GLuint)start : 0;
}
