/* The current raster position (GL 2.1 spec 2.13): glRasterPos transforms
 * its coordinates exactly like a vertex (modelview, projection, lighting,
 * texture matrices), clip-tests the point against the view volume and the
 * user clip planes, and maps it to window coordinates; glWindowPos (GL 1.4)
 * sets window coordinates directly. glBitmap, glDrawPixels and
 * glCopyPixels draw at it (api/gl_pixels.c). */
#include "api/dlist_wrap.h"
#include "api/raster_pos.h"
#include "api/shader_object.h"
#include "geom/feedback.h"
#include "geom/geom.h"
#include "geom/vertex_program.h"

#include <math.h>
#include <string.h>

void sgl_raster_pos_init(sgl_context *ctx)
{
    /* Table 6.9 / 6.17 initial values. */
    float *w = ctx->rasterpos.win;
    w[0] = w[1] = w[2] = 0.0f;
    w[3] = 1.0f;
    ctx->rasterpos.valid = true;
    for (int i = 0; i < 4; i++) {
        ctx->rasterpos.color[i] = 1.0f;
        ctx->rasterpos.secondary[i] = i == 3 ? 1.0f : 0.0f;
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) ctx->rasterpos.tex[u][i] = i == 3 ? 1.0f : 0.0f;
        ctx->pixel.scale[i] = 1.0f;
        ctx->pixel.bias[i] = 0.0f;
    }
    ctx->rasterpos.distance = 0.0f;
    ctx->rasterpos.index = 1.0f;
    ctx->pixel.zoom_x = ctx->pixel.zoom_y = 1.0f;
    ctx->pixel.depth_scale = 1.0f;
    ctx->pixel.depth_bias = 0.0f;
    for (int m = 0; m < 10; m++) {
        ctx->pixel.map_size[m] = 1;
        ctx->pixel.map[m][0] = 0.0f;
    }
}

/* The raster position from its processed vertex v (fixed function's, or
 * a vertex program's outputs: GL 2.0 spec 2.13, gl_Position, the front
 * colours, gl_TexCoord and gl_FogFragCoord as the distance): clip-tested
 * against the view volume and the user clip planes, then in window
 * coordinates. */
static void raster_pos_from(sgl_context *ctx, sgl_vertex *v, float distance)
{
    if (sgl_geom_clipmask(ctx, v) != 0) {
        ctx->rasterpos.valid = false;
        return;
    }
    sgl_geom_to_window(ctx, v);
    ctx->rasterpos.valid = true;
    ctx->rasterpos.win[0] = v->win[0];
    ctx->rasterpos.win[1] = v->win[1];
    ctx->rasterpos.win[2] = sgl_clampf(v->win[2], 0.0f, 1.0f);
    ctx->rasterpos.win[3] = v->clip[3];
    memcpy(ctx->rasterpos.color, v->color[0], sizeof(v->color[0]));
    memcpy(ctx->rasterpos.secondary, v->spec[0], sizeof(v->spec[0]));
    memcpy(ctx->rasterpos.tex, v->tex, sizeof(v->tex));
    ctx->rasterpos.index = ctx->current.index;
    ctx->rasterpos.distance = distance;
    sgl_select_raster_pos(ctx); /* a hit in selection mode (spec 5.2) */
}

static void raster_pos(float x, float y, float z, float w)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!sgl_program_check_draw(ctx)) return; /* spec 2.15.4: as glBegin */
    sgl_update_derived(ctx);
    const float obj[4] = {x, y, z, w};
    sgl_vertex v;
    if (sgl_vertex_program_run_one(ctx, obj, &v)) {
        raster_pos_from(ctx, &v, v.fog);
        return;
    }
    /* Eye coordinates for the user clip planes and the distance, whatever
     * the vertex path needs for itself. */
    bool need_eye = ctx->need_eye;
    ctx->need_eye = true;
    /* Every unit: GL_CURRENT_RASTER_TEXTURE_COORDS are state (spec 2.13). */
    sgl_geom_process_vertex_units(ctx, obj, &v, (1u << SGL_MAX_TEXTURE_UNITS) - 1);
    ctx->need_eye = need_eye;
    /* Spec 2.13: the distance from the origin of eye coordinates, or the
     * fog coordinate when that is the fog source. */
    float distance = ctx->fog.coord_src == GL_FOG_COORD
                         ? ctx->current.fogcoord
                         : sqrtf(v.eye[0] * v.eye[0] + v.eye[1] * v.eye[1] + v.eye[2] * v.eye[2]);
    raster_pos_from(ctx, &v, distance);
}

#define RASTER_POS_FUNCS(suffix, type)                                                                     \
    SGL_API(glRasterPos2##suffix)(type x, type y) { raster_pos((float)x, (float)y, 0.0f, 1.0f); }          \
    SGL_API(glRasterPos3##suffix)(type x, type y, type z) { raster_pos((float)x, (float)y, (float)z, 1.0f); } \
    SGL_API(glRasterPos4##suffix)(type x, type y, type z, type w)                                          \
    {                                                                                                      \
        raster_pos((float)x, (float)y, (float)z, (float)w);                                                \
    }                                                                                                      \
    SGL_API(glRasterPos2##suffix##v)(const type *v) { raster_pos((float)v[0], (float)v[1], 0.0f, 1.0f); }  \
    SGL_API(glRasterPos3##suffix##v)(const type *v)                                                        \
    {                                                                                                      \
        raster_pos((float)v[0], (float)v[1], (float)v[2], 1.0f);                                           \
    }                                                                                                      \
    SGL_API(glRasterPos4##suffix##v)(const type *v)                                                        \
    {                                                                                                      \
        raster_pos((float)v[0], (float)v[1], (float)v[2], (float)v[3]);                                    \
    }
RASTER_POS_FUNCS(s, GLshort)
RASTER_POS_FUNCS(i, GLint)
RASTER_POS_FUNCS(f, GLfloat)
RASTER_POS_FUNCS(d, GLdouble)

/* ---- glWindowPos (GL 1.4, spec 2.13): window coordinates given directly ---- */

static void window_pos(float x, float y, float z)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const double n = ctx->transform.depth_range[0], f = ctx->transform.depth_range[1];
    ctx->rasterpos.valid = true;
    ctx->rasterpos.win[0] = x;
    ctx->rasterpos.win[1] = y;
    ctx->rasterpos.win[2] = (float)(n + (double)sgl_clampf(z, 0.0f, 1.0f) * (f - n));
    ctx->rasterpos.win[3] = 1.0f;
    /* No lighting, no texture matrix: the current values as they are. */
    memcpy(ctx->rasterpos.color, ctx->current.color, sizeof(ctx->current.color));
    memcpy(ctx->rasterpos.secondary, ctx->current.secondary, sizeof(ctx->current.secondary));
    memcpy(ctx->rasterpos.tex, ctx->current.tex, sizeof(ctx->current.tex));
    ctx->rasterpos.index = ctx->current.index;
    ctx->rasterpos.distance = ctx->fog.coord_src == GL_FOG_COORD ? ctx->current.fogcoord : 0.0f;
    sgl_select_raster_pos(ctx); /* a hit in selection mode (spec 5.2) */
}

#define WINDOW_POS_FUNCS(suffix, type)                                                                     \
    SGL_API(glWindowPos2##suffix)(type x, type y) { window_pos((float)x, (float)y, 0.0f); }                \
    SGL_API(glWindowPos3##suffix)(type x, type y, type z) { window_pos((float)x, (float)y, (float)z); }    \
    SGL_API(glWindowPos2##suffix##v)(const type *v) { window_pos((float)v[0], (float)v[1], 0.0f); }        \
    SGL_API(glWindowPos3##suffix##v)(const type *v) { window_pos((float)v[0], (float)v[1], (float)v[2]); } \
    SGL_API(glWindowPos2##suffix##ARB)(type x, type y) { window_pos((float)x, (float)y, 0.0f); }           \
    SGL_API(glWindowPos3##suffix##ARB)(type x, type y, type z) { window_pos((float)x, (float)y, (float)z); } \
    SGL_API(glWindowPos2##suffix##v##ARB)(const type *v) { window_pos((float)v[0], (float)v[1], 0.0f); }   \
    SGL_API(glWindowPos3##suffix##v##ARB)(const type *v) { window_pos((float)v[0], (float)v[1], (float)v[2]); }
WINDOW_POS_FUNCS(s, GLshort)
WINDOW_POS_FUNCS(i, GLint)
WINDOW_POS_FUNCS(f, GLfloat)
WINDOW_POS_FUNCS(d, GLdouble)
