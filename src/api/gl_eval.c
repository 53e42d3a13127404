/* Evaluators (GL 2.1 spec 5.1): glMap1/2, glGetMap, glEvalCoord1/2,
 * glMapGrid1/2, glEvalMesh1/2, glEvalPoint1/2. An evaluation feeds the
 * same immediate-mode path as glColor/glNormal/glTexCoord/glVertex
 * (api/vertex_attrib.h), so evaluated vertices are lit, clipped, fed back
 * and rasterized like any other. */
#include "api/dlist_wrap.h"
#include "api/eval.h"
#include "api/vertex_attrib.h"
#include "geom/eval.h"
#include "geom/geom.h"
#include "geom/light.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { M_COLOR4, M_INDEX, M_NORMAL, M_TEX1, M_TEX2, M_TEX3, M_TEX4, M_VERTEX3, M_VERTEX4 };

/* Table 6.26: the initial control point of each map. */
static const float initial_point[SGL_EVAL_MAP_COUNT][4] = {
    {1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
    {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1},
};

static void init_map(struct sgl_eval_map *m, int index)
{
    free(m->points);
    m->points = NULL;
    m->uorder = m->vorder = 1;
    m->u1 = m->v1 = 0.0f;
    m->u2 = m->v2 = 1.0f;
    memcpy(m->initial, initial_point[index], sizeof(m->initial));
}

void sgl_eval_context_init(sgl_context *ctx)
{
    struct sgl_eval_state *e = &ctx->eval;
    for (int i = 0; i < SGL_EVAL_MAP_COUNT; i++) {
        e->map1[i].points = e->map2[i].points = NULL;
        init_map(&e->map1[i], i);
        init_map(&e->map2[i], i);
        e->map1_enabled[i] = e->map2_enabled[i] = false;
    }
    e->auto_normal = false;
    e->grid1_un = 1;
    e->grid1_u1 = 0.0f;
    e->grid1_u2 = 1.0f;
    e->grid2_un = e->grid2_vn = 1;
    e->grid2_u1 = e->grid2_v1 = 0.0f;
    e->grid2_u2 = e->grid2_v2 = 1.0f;

    ctx->render_mode = GL_RENDER;
    ctx->feedback.type = GL_2D;
    ctx->feedback.buffer = NULL;
    ctx->feedback.size = ctx->feedback.count = 0;
    ctx->select.buffer = NULL;
    ctx->select.size = ctx->select.count = 0;
    ctx->select.hits = 0;
    ctx->select.depth = 0;
    ctx->select.hit = false;
    ctx->select.zmin = 1.0f;
    ctx->select.zmax = 0.0f;
}

void sgl_eval_context_free(sgl_context *ctx)
{
    for (int i = 0; i < SGL_EVAL_MAP_COUNT; i++) {
        free(ctx->eval.map1[i].points);
        free(ctx->eval.map2[i].points);
        ctx->eval.map1[i].points = ctx->eval.map2[i].points = NULL;
    }
}

bool *sgl_eval_enable_flag(sgl_context *ctx, GLenum cap)
{
    int i;
    if ((i = sgl_eval_map1_index(cap)) >= 0) return &ctx->eval.map1_enabled[i];
    if ((i = sgl_eval_map2_index(cap)) >= 0) return &ctx->eval.map2_enabled[i];
    if (cap == GL_AUTO_NORMAL) return &ctx->eval.auto_normal;
    return NULL;
}

void sgl_eval_attrib_save(sgl_context *ctx, int depth)
{
    const struct sgl_eval_state *e = &ctx->eval;
    struct sgl_eval_attrib *a = &ctx->eval_attrib[depth];
    memcpy(a->map1_enabled, e->map1_enabled, sizeof(a->map1_enabled));
    memcpy(a->map2_enabled, e->map2_enabled, sizeof(a->map2_enabled));
    a->auto_normal = e->auto_normal;
    a->grid1_un = e->grid1_un;
    a->grid1_u1 = e->grid1_u1;
    a->grid1_u2 = e->grid1_u2;
    a->grid2_un = e->grid2_un;
    a->grid2_vn = e->grid2_vn;
    a->grid2_u1 = e->grid2_u1;
    a->grid2_u2 = e->grid2_u2;
    a->grid2_v1 = e->grid2_v1;
    a->grid2_v2 = e->grid2_v2;
}

void sgl_eval_attrib_restore(sgl_context *ctx, int depth, GLbitfield mask)
{
    struct sgl_eval_state *e = &ctx->eval;
    const struct sgl_eval_attrib *a = &ctx->eval_attrib[depth];
    /* Table 6.26: the map enables and AUTO_NORMAL are in both groups, the
     * grids in the eval group only; the maps themselves in neither. */
    if (mask & (GL_EVAL_BIT | GL_ENABLE_BIT)) {
        memcpy(e->map1_enabled, a->map1_enabled, sizeof(e->map1_enabled));
        memcpy(e->map2_enabled, a->map2_enabled, sizeof(e->map2_enabled));
        e->auto_normal = a->auto_normal;
    }
    if (mask & GL_EVAL_BIT) {
        e->grid1_un = a->grid1_un;
        e->grid1_u1 = a->grid1_u1;
        e->grid1_u2 = a->grid1_u2;
        e->grid2_un = a->grid2_un;
        e->grid2_vn = a->grid2_vn;
        e->grid2_u1 = a->grid2_u1;
        e->grid2_u2 = a->grid2_u2;
        e->grid2_v1 = a->grid2_v1;
        e->grid2_v2 = a->grid2_v2;
    }
}

static const float *map_points(const struct sgl_eval_map *m) { return m->points ? m->points : m->initial; }

/* ---- glMap1, glMap2 ---- */

/* Spec 5.1 errors, checked in the order Mesa checks them (so the first
 * recorded error agrees when a call has several; tests/eval measures it):
 * u1 == u2, order outside [1, MAX_EVAL_ORDER], not a map target at all,
 * the stride smaller than k (k of the target's kind whatever its
 * dimension), a target of the other dimension. A NULL pointer is
 * INVALID_VALUE too, as in Mesa. Like Mesa, the maps can only be loaded
 * while the active texture unit is unit 0 (the evaluators feed unit 0;
 * GL 1.2.1's ARB_multitexture appendix): INVALID_OPERATION otherwise. */
static int any_map_index(GLenum target)
{
    int i = sgl_eval_map1_index(target);
    return i >= 0 ? i : sgl_eval_map2_index(target);
}

static void map1(GLenum target, float u1, float u2, GLint stride, GLint order, const float *pf,
                 const double *pd)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (u1 == u2 || order < 1 || order > SGL_MAX_EVAL_ORDER || (!pf && !pd)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "u1 == u2, or order is not in [1, GL_MAX_EVAL_ORDER]");
        return;
    }
    int any = any_map_index(target);
    if (any < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a map target");
        return;
    }
    int k = sgl_eval_map_components(any);
    if (stride < k) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "stride is less than the number of components of the map");
        return;
    }
    int idx = sgl_eval_map1_index(target);
    if (idx < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a one-dimensional map");
        return;
    }
    if (ctx->active_texture != 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the active texture unit is not GL_TEXTURE0");
        return;
    }
    float *pts = malloc((size_t)order * (size_t)k * sizeof(float));
    if (!pts) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the control points");
        return;
    }
    for (int i = 0; i < order; i++)
        for (int c = 0; c < k; c++)
            pts[i * k + c] = pf ? pf[(size_t)i * stride + c] : (float)pd[(size_t)i * stride + c];
    struct sgl_eval_map *m = &ctx->eval.map1[idx];
    free(m->points);
    m->points = pts;
    m->uorder = order;
    m->vorder = 1;
    m->u1 = u1;
    m->u2 = u2;
}

static void map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2,
                 GLint vstride, GLint vorder, const float *pf, const double *pd)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (u1 == u2 || v1 == v2 || uorder < 1 || uorder > SGL_MAX_EVAL_ORDER || vorder < 1 ||
        vorder > SGL_MAX_EVAL_ORDER || (!pf && !pd)) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "u1 == u2, v1 == v2, or an order is not in [1, GL_MAX_EVAL_ORDER]");
        return;
    }
    int any = any_map_index(target);
    if (any < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a map target");
        return;
    }
    int k = sgl_eval_map_components(any);
    if (ustride < k || vstride < k) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "a stride is less than the number of components of the map");
        return;
    }
    int idx = sgl_eval_map2_index(target);
    if (idx < 0) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a two-dimensional map");
        return;
    }
    if (ctx->active_texture != 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the active texture unit is not GL_TEXTURE0");
        return;
    }
    float *pts = malloc((size_t)uorder * (size_t)vorder * (size_t)k * sizeof(float));
    if (!pts) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the control points");
        return;
    }
    /* Stored u-major and tight: point (i, j) at (i * vorder + j) * k, the
     * order glGetMap(GL_COEFF) returns them in. */
    for (int i = 0; i < uorder; i++)
        for (int j = 0; j < vorder; j++)
            for (int c = 0; c < k; c++) {
                size_t src = (size_t)i * ustride + (size_t)j * vstride + c;
                pts[((size_t)i * vorder + j) * k + c] = pf ? pf[src] : (float)pd[src];
            }
    struct sgl_eval_map *m = &ctx->eval.map2[idx];
    free(m->points);
    m->points = pts;
    m->uorder = uorder;
    m->vorder = vorder;
    m->u1 = u1;
    m->u2 = u2;
    m->v1 = v1;
    m->v2 = v2;
}

SGL_API(glMap1f)(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{
    map1(target, u1, u2, stride, order, points, NULL);
}

SGL_API(glMap1d)(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points)
{
    map1(target, (float)u1, (float)u2, stride, order, NULL, points);
}

SGL_API(glMap2f)(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                 GLint vstride, GLint vorder, const GLfloat *points)
{
    map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, NULL);
}

SGL_API(glMap2d)(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                 GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{
    map2(target, (float)u1, (float)u2, ustride, uorder, (float)v1, (float)v2, vstride, vorder, NULL, points);
}

/* ---- glGetMap (spec 6.1.9) ---- */

/* The values of query for target as floats; returns their count, or -1
 * after raising GL_INVALID_ENUM. */
static int get_map(sgl_context *ctx, GLenum target, GLenum query, const float **src, float tmp[4])
{
    int idx = sgl_eval_map1_index(target);
    const struct sgl_eval_map *m;
    bool two = false;
    if (idx >= 0) {
        m = &ctx->eval.map1[idx];
    } else if ((idx = sgl_eval_map2_index(target)) >= 0) {
        m = &ctx->eval.map2[idx];
        two = true;
    } else {
        sgl_error_why(ctx, GL_INVALID_ENUM, "target is not a map target");
        return -1;
    }
    switch (query) {
    case GL_COEFF:
        *src = map_points(m);
        return m->uorder * m->vorder * sgl_eval_map_components(idx);
    case GL_ORDER:
        tmp[0] = (float)m->uorder;
        tmp[1] = (float)m->vorder;
        *src = tmp;
        return two ? 2 : 1;
    case GL_DOMAIN:
        tmp[0] = m->u1;
        tmp[1] = m->u2;
        tmp[2] = m->v1;
        tmp[3] = m->v2;
        *src = tmp;
        return two ? 4 : 2;
    default:
        sgl_error_why(ctx, GL_INVALID_ENUM, "query is not GL_COEFF, GL_ORDER or GL_DOMAIN");
        return -1;
    }
}

SGL_API(glGetMapfv)(GLenum target, GLenum query, GLfloat *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const float *src;
    float tmp[4];
    int n = get_map(ctx, target, query, &src, tmp);
    for (int i = 0; i < n; i++) v[i] = src[i];
}

SGL_API(glGetMapdv)(GLenum target, GLenum query, GLdouble *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const float *src;
    float tmp[4];
    int n = get_map(ctx, target, query, &src, tmp);
    for (int i = 0; i < n; i++) v[i] = src[i];
}

SGL_API(glGetMapiv)(GLenum target, GLenum query, GLint *v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const float *src;
    float tmp[4];
    int n = get_map(ctx, target, query, &src, tmp);
    /* Spec 6.1.2: floating-point values are rounded to the nearest
     * integer (saturated, so huge control points stay defined). */
    for (int i = 0; i < n; i++) {
        float x = src[i];
        v[i] = x >= 2147483647.0f ? 2147483647 : x <= -2147483648.0f ? (GLint)-2147483647 - 1 : x == x ? (GLint)lroundf(x) : 0;
    }
}

/* ---- evaluation ---- */

/* Spec 5.1: "the GL uses evaluated values instead of current values for
 * those evaluations that are enabled ... the current values are not
 * affected": the evaluated attributes are set, the vertex is issued, and
 * the current values are put back. */
struct saved_current {
    sgl_current cur;
    bool color;
};

static void begin_eval(sgl_context *ctx, struct saved_current *s)
{
    s->cur = ctx->current;
    s->color = false;
}

static void end_eval(sgl_context *ctx, const struct saved_current *s)
{
    ctx->current = s->cur;
    /* an evaluated colour went through colour-material tracking: the
     * material follows the restored current colour again (spec 2.14.3) */
    if (s->color && ctx->lighting.color_material) sgl_lighting_track_color(ctx, ctx->current.color);
}

/* Apply one evaluated map value of map index idx (not the vertex). */
static void apply_attrib(sgl_context *ctx, int idx, const float *v, struct saved_current *s)
{
    switch (idx) {
    case M_COLOR4:
        sgl_attrib_color(ctx, v[0], v[1], v[2], v[3]);
        s->color = true;
        break;
    case M_INDEX: ctx->current.index = v[0]; break;
    case M_NORMAL: sgl_attrib_normal(ctx, v[0], v[1], v[2]); break;
    /* Texture unit 0 only (the evaluators predate multitexture). */
    case M_TEX1: sgl_attrib_texcoord(ctx, 0, v[0], 0.0f, 0.0f, 1.0f); break;
    case M_TEX2: sgl_attrib_texcoord(ctx, 0, v[0], v[1], 0.0f, 1.0f); break;
    case M_TEX3: sgl_attrib_texcoord(ctx, 0, v[0], v[1], v[2], 1.0f); break;
    case M_TEX4: sgl_attrib_texcoord(ctx, 0, v[0], v[1], v[2], v[3]); break;
    }
}

/* Which maps an evaluation uses: colour, index, normal, the texture map
 * with the most coordinates, the vertex map with the most (spec 5.1: "if
 * more than one ... is enabled, only the one with the highest dimension is
 * evaluated"). Returns the vertex map or -1 when no vertex map is enabled,
 * in which case nothing is generated. */
static int active_maps(const bool *enabled, int *list, int *n)
{
    *n = 0;
    if (enabled[M_COLOR4]) list[(*n)++] = M_COLOR4;
    if (enabled[M_INDEX]) list[(*n)++] = M_INDEX;
    if (enabled[M_NORMAL]) list[(*n)++] = M_NORMAL;
    for (int t = M_TEX4; t >= M_TEX1; t--)
        if (enabled[t]) {
            list[(*n)++] = t;
            break;
        }
    if (enabled[M_VERTEX4]) return M_VERTEX4;
    if (enabled[M_VERTEX3]) return M_VERTEX3;
    return -1;
}

static void eval_coord1(sgl_context *ctx, float u)
{
    struct sgl_eval_state *e = &ctx->eval;
    int list[SGL_EVAL_MAP_COUNT], n;
    int vm = active_maps(e->map1_enabled, list, &n);
    if (vm < 0) return;
    struct saved_current s;
    begin_eval(ctx, &s);
    float v[4];
    for (int i = 0; i < n; i++) {
        const struct sgl_eval_map *m = &e->map1[list[i]];
        float t = (u - m->u1) / (m->u2 - m->u1);
        sgl_eval_bezier(map_points(m), m->uorder, sgl_eval_map_components(list[i]),
                        sgl_eval_map_components(list[i]), t, v, NULL);
        apply_attrib(ctx, list[i], v, &s);
    }
    const struct sgl_eval_map *m = &e->map1[vm];
    int k = sgl_eval_map_components(vm);
    float t = (u - m->u1) / (m->u2 - m->u1);
    sgl_eval_bezier(map_points(m), m->uorder, k, k, t, v, NULL);
    sgl_attrib_vertex(ctx, v[0], v[1], v[2], k == 4 ? v[3] : 1.0f);
    end_eval(ctx, &s);
}

static void eval_coord2(sgl_context *ctx, float u, float w)
{
    struct sgl_eval_state *e = &ctx->eval;
    int list[SGL_EVAL_MAP_COUNT], n;
    int vm = active_maps(e->map2_enabled, list, &n);
    if (vm < 0) return;
    struct saved_current s;
    begin_eval(ctx, &s);
    float v[4];
    for (int i = 0; i < n; i++) {
        const struct sgl_eval_map *m = &e->map2[list[i]];
        int k = sgl_eval_map_components(list[i]);
        float a = (u - m->u1) / (m->u2 - m->u1), b = (w - m->v1) / (m->v2 - m->v1);
        sgl_eval_bezier_surface(map_points(m), m->uorder, m->vorder, k, a, b, v, NULL, NULL);
        apply_attrib(ctx, list[i], v, &s);
    }
    const struct sgl_eval_map *m = &e->map2[vm];
    int k = sgl_eval_map_components(vm);
    float a = (u - m->u1) / (m->u2 - m->u1), b = (w - m->v1) / (m->v2 - m->v1);
    if (e->auto_normal) {
        /* Spec 5.1: n = dp/du x dp/dv, normalized; for VERTEX_4 the
         * derivatives are those of (x/w, y/w, z/w), here scaled by w^2
         * (the quotient rule's numerators), which the normalization removes.
         * The derivatives are taken in the normalised parameters, as Mesa
         * does: a reversed domain does not flip the normal. */
        float du[4], dv[4];
        sgl_eval_bezier_surface(map_points(m), m->uorder, m->vorder, k, a, b, v, du, dv);
        if (k == 4) {
            for (int c = 0; c < 3; c++) {
                du[c] = du[c] * v[3] - du[3] * v[c];
                dv[c] = dv[c] * v[3] - dv[3] * v[c];
            }
        }
        float nx = du[1] * dv[2] - du[2] * dv[1];
        float ny = du[2] * dv[0] - du[0] * dv[2];
        float nz = du[0] * dv[1] - du[1] * dv[0];
        float len2 = nx * nx + ny * ny + nz * nz;
        if (len2 > 0.0f) {
            float inv = 1.0f / sqrtf(len2);
            nx *= inv;
            ny *= inv;
            nz *= inv;
        }
        sgl_attrib_normal(ctx, nx, ny, nz);
    } else {
        sgl_eval_bezier_surface(map_points(m), m->uorder, m->vorder, k, a, b, v, NULL, NULL);
    }
    sgl_attrib_vertex(ctx, v[0], v[1], v[2], k == 4 ? v[3] : 1.0f);
    end_eval(ctx, &s);
}

/* glEvalCoord is one of the commands allowed between glBegin and glEnd
 * (spec 2.6.3); outside them it issues a vertex nowhere, like glVertex. */
SGL_API(glEvalCoord1f)(GLfloat u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord1(ctx, u);
}
SGL_API(glEvalCoord1d)(GLdouble u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord1(ctx, (float)u);
}
SGL_API(glEvalCoord1fv)(const GLfloat *u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord1(ctx, u[0]);
}
SGL_API(glEvalCoord1dv)(const GLdouble *u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord1(ctx, (float)u[0]);
}
SGL_API(glEvalCoord2f)(GLfloat u, GLfloat v)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord2(ctx, u, v);
}
SGL_API(glEvalCoord2d)(GLdouble u, GLdouble v)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord2(ctx, (float)u, (float)v);
}
SGL_API(glEvalCoord2fv)(const GLfloat *u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord2(ctx, u[0], u[1]);
}
SGL_API(glEvalCoord2dv)(const GLdouble *u)
{
    SGL_GET_CONTEXT(ctx);
    eval_coord2(ctx, (float)u[0], (float)u[1]);
}

/* ---- grids ---- */

static void map_grid1(GLint un, float u1, float u2)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (un < 1) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "un is less than 1");
        return;
    }
    ctx->eval.grid1_un = un;
    ctx->eval.grid1_u1 = u1;
    ctx->eval.grid1_u2 = u2;
}

static void map_grid2(GLint un, float u1, float u2, GLint vn, float v1, float v2)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (un < 1 || vn < 1) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "un or vn is less than 1");
        return;
    }
    struct sgl_eval_state *e = &ctx->eval;
    e->grid2_un = un;
    e->grid2_u1 = u1;
    e->grid2_u2 = u2;
    e->grid2_vn = vn;
    e->grid2_v1 = v1;
    e->grid2_v2 = v2;
}

SGL_API(glMapGrid1f)(GLint un, GLfloat u1, GLfloat u2) { map_grid1(un, u1, u2); }
SGL_API(glMapGrid1d)(GLint un, GLdouble u1, GLdouble u2) { map_grid1(un, (float)u1, (float)u2); }
SGL_API(glMapGrid2f)(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    map_grid2(un, u1, u2, vn, v1, v2);
}
SGL_API(glMapGrid2d)(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2)
{
    map_grid2(un, (float)u1, (float)u2, vn, (float)v1, (float)v2);
}

/* Grid point i of a grid of n segments on [a, b] (spec 5.1: u_i = i du + u1). */
static float grid(int i, float a, float b, int n) { return (float)i * ((b - a) / (float)n) + a; }

SGL_API(glEvalPoint1)(GLint i)
{
    SGL_GET_CONTEXT(ctx);
    const struct sgl_eval_state *e = &ctx->eval;
    eval_coord1(ctx, grid(i, e->grid1_u1, e->grid1_u2, e->grid1_un));
}

SGL_API(glEvalPoint2)(GLint i, GLint j)
{
    SGL_GET_CONTEXT(ctx);
    const struct sgl_eval_state *e = &ctx->eval;
    eval_coord2(ctx, grid(i, e->grid2_u1, e->grid2_u2, e->grid2_un), grid(j, e->grid2_v1, e->grid2_v2, e->grid2_vn));
}

static bool vertex_map_enabled(const bool *enabled) { return enabled[M_VERTEX3] || enabled[M_VERTEX4]; }

SGL_API(glEvalMesh1)(GLenum mode, GLint i1, GLint i2)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLenum prim;
    switch (mode) {
    case GL_POINT: prim = GL_POINTS; break;
    case GL_LINE: prim = GL_LINE_STRIP; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_POINT or GL_LINE"); return;
    }
    /* Without a vertex map no vertex is generated: no primitive at all. */
    if (!vertex_map_enabled(ctx->eval.map1_enabled)) return;
    const struct sgl_eval_state *e = &ctx->eval;
    sgl_geom_begin(ctx, prim);
    for (int i = i1; i <= i2; i++) eval_coord1(ctx, grid(i, e->grid1_u1, e->grid1_u2, e->grid1_un));
    sgl_geom_end(ctx);
}

SGL_API(glEvalMesh2)(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_POINT, GL_LINE or GL_FILL");
        return;
    }
    if (!vertex_map_enabled(ctx->eval.map2_enabled)) return;
    const struct sgl_eval_state *e = &ctx->eval;
#define U(i) grid(i, e->grid2_u1, e->grid2_u2, e->grid2_un)
#define V(j) grid(j, e->grid2_v1, e->grid2_v2, e->grid2_vn)
    /* The equivalent command sequences of spec 5.1. */
    if (mode == GL_POINT) {
        sgl_geom_begin(ctx, GL_POINTS);
        for (int j = j1; j <= j2; j++)
            for (int i = i1; i <= i2; i++) eval_coord2(ctx, U(i), V(j));
        sgl_geom_end(ctx);
    } else if (mode == GL_LINE) {
        for (int j = j1; j <= j2; j++) {
            sgl_geom_begin(ctx, GL_LINE_STRIP);
            for (int i = i1; i <= i2; i++) eval_coord2(ctx, U(i), V(j));
            sgl_geom_end(ctx);
        }
        for (int i = i1; i <= i2; i++) {
            sgl_geom_begin(ctx, GL_LINE_STRIP);
            for (int j = j1; j <= j2; j++) eval_coord2(ctx, U(i), V(j));
            sgl_geom_end(ctx);
        }
    } else {
        /* The spec's quad strips, as triangle strips of the same vertices:
         * a quad's split diagonal is the implementation's choice, and
         * llvmpipe draws these quads split from (u_i, v_j+1) to
         * (u_i+1, v_j) (tests/eval measures it in feedback mode). */
        for (int j = j1; j < j2; j++) {
            sgl_geom_begin(ctx, GL_TRIANGLE_STRIP);
            for (int i = i1; i <= i2; i++) {
                eval_coord2(ctx, U(i), V(j));
                eval_coord2(ctx, U(i), V(j + 1));
            }
            sgl_geom_end(ctx);
        }
    }
#undef U
#undef V
}
