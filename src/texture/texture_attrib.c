/* GL_TEXTURE_BIT's save and restore (texture/texture_attrib.h). */
#include "texture/texture_attrib.h"
#include "texture/texture.h"

#include <stdlib.h>

/* Table 6.20's texture object state in the texture group (the images
 * are not attribute state). */
typedef struct sgl_tex_params {
    GLenum min_filter, mag_filter;
    GLenum wrap_s, wrap_t, wrap_r;
    float border_color[4];
    float min_lod, max_lod, lod_bias;
    int base_level, max_level;
    float priority;
    bool generate_mipmap;
    GLenum depth_mode, compare_mode, compare_func;
} sgl_tex_params;

struct sgl_tex_attrib {
    sgl_tex_unit unit[SGL_MAX_TEX_UNITS];   /* bound[] hold a reference each */
    sgl_tex_params params[SGL_MAX_TEX_UNITS][SGL_TEX_TARGETS];
};

static void get_params(const sgl_tex_object *o, sgl_tex_params *p)
{
    p->min_filter = o->min_filter;
    p->mag_filter = o->mag_filter;
    p->wrap_s = o->wrap_s;
    p->wrap_t = o->wrap_t;
    p->wrap_r = o->wrap_r;
    memcpy(p->border_color, o->border_color, sizeof p->border_color);
    p->min_lod = o->min_lod;
    p->max_lod = o->max_lod;
    p->lod_bias = o->lod_bias;
    p->base_level = o->base_level;
    p->max_level = o->max_level;
    p->priority = o->priority;
    p->generate_mipmap = o->generate_mipmap;
    p->depth_mode = o->depth_mode;
    p->compare_mode = o->compare_mode;
    p->compare_func = o->compare_func;
}

static void set_params(sgl_tex_object *o, const sgl_tex_params *p)
{
    o->min_filter = p->min_filter;
    o->mag_filter = p->mag_filter;
    o->wrap_s = p->wrap_s;
    o->wrap_t = p->wrap_t;
    o->wrap_r = p->wrap_r;
    memcpy(o->border_color, p->border_color, sizeof o->border_color);
    o->min_lod = p->min_lod;
    o->max_lod = p->max_lod;
    o->lod_bias = p->lod_bias;
    o->base_level = p->base_level;
    o->max_level = p->max_level;
    o->priority = p->priority;
    o->generate_mipmap = p->generate_mipmap;
    o->depth_mode = p->depth_mode;
    o->compare_mode = p->compare_mode;
    o->compare_func = p->compare_func;
    o->dirty = true; /* completeness and the border texel follow the parameters */
}

sgl_tex_attrib *sgl_tex_attrib_save(const sgl_texture_state *ts)
{
    sgl_tex_attrib *a = malloc(sizeof *a);
    if (!a) return NULL;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
        a->unit[u] = ts->unit[u];
        for (int t = 0; t < SGL_TEX_TARGETS; t++) {
            sgl_tex_object *o = a->unit[u].bound[t];
            sgl_tex_ref(o);
            get_params(o, &a->params[u][t]);
        }
    }
    return a;
}

void sgl_tex_attrib_restore(sgl_texture_state *ts, sgl_tex_attrib *a)
{
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++) {
        sgl_tex_unit *tu = &ts->unit[u];
        sgl_tex_object *now[SGL_TEX_TARGETS];
        memcpy(now, tu->bound, sizeof now);
        *tu = a->unit[u];
        for (int t = 0; t < SGL_TEX_TARGETS; t++) {
            sgl_tex_object *o = a->unit[u].bound[t];
            if (o->deleted) {
                /* The name went away while pushed: the target's default. */
                sgl_tex_unref(o);
                o = ts->default_obj[t];
                sgl_tex_ref(o);
            } else {
                set_params(o, &a->params[u][t]);
            }
            /* The saved reference becomes the binding's. */
            tu->bound[t] = o;
            sgl_tex_unref(now[t]);
        }
    }
    free(a);
}

void sgl_tex_attrib_free(sgl_tex_attrib *a)
{
    if (!a) return;
    for (int u = 0; u < SGL_MAX_TEX_UNITS; u++)
        for (int t = 0; t < SGL_TEX_TARGETS; t++) sgl_tex_unref(a->unit[u].bound[t]);
    free(a);
}
