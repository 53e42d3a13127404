/* Feedback (GL 2.1 spec 5.3) and selection hits (5.2). Primitives arrive
 * here from geom/primitive.c exactly where they would be rasterized, so
 * what is fed back is what would be drawn: clipped, culled, with the
 * polygon mode of the face applied.
 *
 * Feedback vertex layout (spec table 5.2): x, y [, z [, w]] in window
 * coordinates (w is the clip w), then the RGBA colour and the texture
 * coordinates of unit 0 (s, t, r, q, not divided by q) for the COLOR /
 * TEXTURE types. A polygon is reported as GL_POLYGON_TOKEN and its vertex
 * count; softgl's polygons reach this point as triangles of the primitive
 * assembly, clipped, so each is one polygon (as in llvmpipe's feedback). */
#include "geom/feedback.h"

static void put(sgl_context *ctx, float value)
{
    /* Values past the end are counted, not written: glRenderMode then
     * reports the overflow as -1 (spec 5.3). */
    if (ctx->feedback.count < ctx->feedback.size) ctx->feedback.buffer[ctx->feedback.count] = value;
    ctx->feedback.count++;
}

static void put_vertex(sgl_context *ctx, const sgl_vertex *v, int color_index, float z_offset)
{
    GLenum type = ctx->feedback.type;
    put(ctx, v->win[0]);
    put(ctx, v->win[1]);
    if (type == GL_2D) return;
    put(ctx, v->win[2] + z_offset);
    if (type == GL_4D_COLOR_TEXTURE) put(ctx, v->win[3] != 0.0f ? 1.0f / v->win[3] : v->clip[3]);
    if (type == GL_3D) return;
    /* Flat shading does not change the fed-back colours: every vertex
     * reports its own (as llvmpipe's feedback does). */
    for (int k = 0; k < 4; k++) put(ctx, v->color[color_index][k]);
    if (type == GL_3D_COLOR) return;
    for (int k = 0; k < 4; k++) put(ctx, v->tex[0][k]);
}

/* Spec 5.2: a hit records the window z range of the primitive's vertices. */
static void hit(sgl_context *ctx, float z)
{
    ctx->select.hit = true;
    if (z < ctx->select.zmin) ctx->select.zmin = z;
    if (z > ctx->select.zmax) ctx->select.zmax = z;
}

static void put_select(sgl_context *ctx, GLuint value)
{
    if (ctx->select.count < ctx->select.size) ctx->select.buffer[ctx->select.count] = value;
    ctx->select.count++;
}

/* z in [0,1] to the hit record's unsigned integer: z * 2^32, which is what
 * llvmpipe writes for z < 1, saturated at 2^32 - 1 (spec 5.2: "scaled to
 * [0, 2^32 - 1]"; llvmpipe wraps z = 1 around to 0). */
static GLuint scale_z(float z)
{
    double s = (double)z * 4294967296.0;
    if (!(s > 0.0)) return 0;
    if (s >= 4294967295.0) return 0xffffffffu;
    return (GLuint)s;
}

void sgl_select_flush_hit(sgl_context *ctx)
{
    if (!ctx->select.hit) return;
    /* Spec 5.2: the number of names, min z, max z, the names bottom first. */
    put_select(ctx, (GLuint)ctx->select.depth);
    put_select(ctx, scale_z(ctx->select.zmin));
    put_select(ctx, scale_z(ctx->select.zmax));
    for (int i = 0; i < ctx->select.depth; i++) put_select(ctx, ctx->select.names[i]);
    ctx->select.hits++;
    ctx->select.hit = false;
    ctx->select.zmin = 1.0f;
    ctx->select.zmax = 0.0f;
}

void sgl_feedback_point(sgl_context *ctx, const sgl_vertex *v)
{
    if (ctx->render_mode == GL_SELECT) {
        hit(ctx, v->win[2]);
        return;
    }
    put(ctx, (float)GL_POINT_TOKEN);
    put_vertex(ctx, v, 0, 0.0f);
}

void sgl_feedback_line(sgl_context *ctx, const sgl_vertex *a, const sgl_vertex *b, bool reset)
{
    if (ctx->render_mode == GL_SELECT) {
        hit(ctx, a->win[2]);
        hit(ctx, b->win[2]);
        return;
    }
    put(ctx, (float)(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    put_vertex(ctx, a, 0, 0.0f);
    put_vertex(ctx, b, 0, 0.0f);
}

void sgl_feedback_polygon(sgl_context *ctx, const sgl_vertex *const *v, int n, int color_index, GLenum mode,
                          float z_offset)
{
    if (ctx->render_mode == GL_SELECT) {
        for (int i = 0; i < n; i++) hit(ctx, v[i]->win[2] + z_offset);
        return;
    }
    if (mode == GL_FILL) {
        put(ctx, (float)GL_POLYGON_TOKEN);
        put(ctx, (float)n);
        for (int i = 0; i < n; i++) put_vertex(ctx, v[i], color_index, z_offset);
    } else if (mode == GL_LINE) {
        /* Boundary edges only (edge flags, spec 3.5.4); the renderer starts
         * the stipple pattern afresh on each edge, so each is a reset. */
        for (int i = 0; i < n; i++) {
            if (!v[i]->edge) continue;
            put(ctx, (float)GL_LINE_RESET_TOKEN);
            put_vertex(ctx, v[i], color_index, z_offset);
            put_vertex(ctx, v[(i + 1) % n], color_index, z_offset);
        }
    } else {
        for (int i = 0; i < n; i++) {
            if (!v[i]->edge) continue;
            put(ctx, (float)GL_POINT_TOKEN);
            put_vertex(ctx, v[i], color_index, z_offset);
        }
    }
}

void sgl_feedback_pixels(sgl_context *ctx, GLenum token)
{
    const struct sgl_rasterpos *r = &ctx->rasterpos;
    if (ctx->render_mode != GL_FEEDBACK || !r->valid) return;
    put(ctx, (float)token);
    GLenum type = ctx->feedback.type;
    /* the raster position's vertex: its win[3] is the clip w already */
    int n = type == GL_2D ? 2 : type == GL_4D_COLOR_TEXTURE ? 4 : 3;
    for (int i = 0; i < n; i++) put(ctx, r->win[i]);
    if (type == GL_2D || type == GL_3D) return;
    for (int k = 0; k < 4; k++) put(ctx, r->color[k]);
    if (type == GL_3D_COLOR) return;
    for (int k = 0; k < 4; k++) put(ctx, r->tex[0][k]);
}

void sgl_select_raster_pos(sgl_context *ctx)
{
    if (ctx->render_mode == GL_SELECT && ctx->rasterpos.valid) hit(ctx, ctx->rasterpos.win[2]);
}
