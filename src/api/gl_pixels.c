/* Pixel rectangles and bitmaps (GL 2.1 spec 3.6, 3.7, 4.3.3): glBitmap,
 * glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer, glPixelMap.
 * Groups are unpacked with api/pixel_format.c, converted by the pixel
 * transfer operations (3.6.5: scale and bias, index shift/offset, maps),
 * and turned into fragments at the current raster position — zoomed
 * (3.6.5 "Final conversion") — that go through the normal per-fragment
 * operations (fragment/). Stencil indices are written to the stencil
 * buffer directly, through the stencil writemask (4.3.1). */
#include "export/export.h"
#include "api/dlist_wrap.h"
#include "raster/bins.h"
#include "raster/raster.h"
#include "raster/shade.h"
#include "api/framebuffer_object.h"
#include "api/pixel_buffer.h"
#include "api/pixel_format.h"
#include "fragment/fragment.h"
#include "fb/sample_store.h"
#include "geom/feedback.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAP_I_TO_I, MAP_S_TO_S, MAP_I_TO_R, MAP_I_TO_G, MAP_I_TO_B, MAP_I_TO_A, MAP_R_TO_R, MAP_G_TO_G,
       MAP_B_TO_B, MAP_A_TO_A };

/* ---- state ---- */

SGL_API(glPixelZoom)(GLfloat xfactor, GLfloat yfactor)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->pixel.zoom_x = xfactor;
    ctx->pixel.zoom_y = yfactor;
}

static void pixel_transfer(GLenum pname, float v)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    switch (pname) {
    case GL_MAP_COLOR: ctx->pixel.map_color = v != 0.0f; break;
    case GL_MAP_STENCIL: ctx->pixel.map_stencil = v != 0.0f; break;
    case GL_INDEX_SHIFT: ctx->pixel.index_shift = (GLint)lroundf(v); break;
    case GL_INDEX_OFFSET: ctx->pixel.index_offset = (GLint)lroundf(v); break;
    case GL_RED_SCALE: ctx->pixel.scale[0] = v; break;
    case GL_GREEN_SCALE: ctx->pixel.scale[1] = v; break;
    case GL_BLUE_SCALE: ctx->pixel.scale[2] = v; break;
    case GL_ALPHA_SCALE: ctx->pixel.scale[3] = v; break;
    case GL_RED_BIAS: ctx->pixel.bias[0] = v; break;
    case GL_GREEN_BIAS: ctx->pixel.bias[1] = v; break;
    case GL_BLUE_BIAS: ctx->pixel.bias[2] = v; break;
    case GL_ALPHA_BIAS: ctx->pixel.bias[3] = v; break;
    case GL_DEPTH_SCALE: ctx->pixel.depth_scale = v; break;
    case GL_DEPTH_BIAS: ctx->pixel.depth_bias = v; break;
    default: sgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a pixel transfer parameter"); break;
    }
}

SGL_API(glPixelTransferf)(GLenum pname, GLfloat param) { pixel_transfer(pname, param); }
SGL_API(glPixelTransferi)(GLenum pname, GLint param) { pixel_transfer(pname, (float)param); }

static void pixel_map(GLenum map, GLsizei mapsize, const void *values, int kind)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "map is not a pixel map");
        return;
    }
    int m = (int)(map - GL_PIXEL_MAP_I_TO_I);
    /* Spec 3.6.3: 1 .. MAX_PIXEL_MAP_TABLE entries, a power of two for the
     * maps indexed by colour or stencil indices. */
    bool index_map = m <= MAP_I_TO_A;
    if (mapsize < 1 || mapsize > SGL_MAX_PIXEL_MAP || (index_map && (mapsize & (mapsize - 1)))) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "mapsize is not in [1, GL_MAX_PIXEL_MAP_TABLE] or, for a map indexed by colour or stencil index, not a power of two");
        return;
    }
    /* 3.6.3: mapsize values from the unpack buffer when one is bound
     * (pixel-store modes do not apply). */
    static const size_t datum[3] = {sizeof(GLfloat), sizeof(GLuint), sizeof(GLushort)};
    if (!sgl_pbo_unpack(ctx, values, (size_t)mapsize * datum[kind], datum[kind], &values)) return;
    if (!values) return;
    for (GLsizei i = 0; i < mapsize; i++) {
        float v;
        if (kind == 0) {
            v = ((const GLfloat *)values)[i];
        } else if (kind == 1) {
            GLuint u = ((const GLuint *)values)[i];
            /* unsigned integers: indices as they are, colours normalised (table 2.9) */
            v = m <= MAP_S_TO_S ? (float)u : (float)(u / 4294967295.0);
        } else {
            GLushort u = ((const GLushort *)values)[i];
            v = m <= MAP_S_TO_S ? (float)u : u / 65535.0f;
        }
        /* colour maps hold values clamped to [0,1] */
        ctx->pixel.map[m][i] = m <= MAP_S_TO_S ? v : sgl_clampf(v, 0.0f, 1.0f);
    }
    ctx->pixel.map_size[m] = (int)mapsize;
}

SGL_API(glPixelMapfv)(GLenum map, GLsizei mapsize, const GLfloat *values) { pixel_map(map, mapsize, values, 0); }
SGL_API(glPixelMapuiv)(GLenum map, GLsizei mapsize, const GLuint *values) { pixel_map(map, mapsize, values, 1); }
SGL_API(glPixelMapusv)(GLenum map, GLsizei mapsize, const GLushort *values) { pixel_map(map, mapsize, values, 2); }

/* ---- pixel transfer (3.6.5) ---- */

static float map_lookup(const sgl_context *ctx, int m, float c)
{
    int size = ctx->pixel.map_size[m];
    int i = (int)lrintf(c * (float)(size - 1));
    return ctx->pixel.map[m][SGL_CLAMP(i, 0, size - 1)];
}

static void transfer_rgba(const sgl_context *ctx, float c[4])
{
    for (int k = 0; k < 4; k++) {
        c[k] = c[k] * ctx->pixel.scale[k] + ctx->pixel.bias[k];
        /* Spec 3.6.5 "RGBA to RGBA lookup" clamps before the lookup; the
         * final conversion clamps anyway (fixed-point buffers). */
        c[k] = sgl_clampf(c[k], 0.0f, 1.0f);
        if (ctx->pixel.map_color) c[k] = map_lookup(ctx, MAP_R_TO_R + k, c[k]);
    }
}

static uint32_t shift_index(const sgl_context *ctx, uint32_t idx)
{
    int s = ctx->pixel.index_shift;
    int64_t v = (int64_t)idx;
    v = s >= 0 ? v << (s > 31 ? 31 : s) : v >> (-s > 31 ? 31 : -s);
    return (uint32_t)(v + ctx->pixel.index_offset);
}

/* Colour indices in RGBA mode: shift and offset, then the I_TO_x maps
 * (spec 3.6.5 "Color index lookup"). */
static void index_to_rgba(const sgl_context *ctx, uint32_t idx, float c[4])
{
    idx = shift_index(ctx, idx);
    for (int k = 0; k < 4; k++) {
        int size = ctx->pixel.map_size[MAP_I_TO_R + k];
        c[k] = ctx->pixel.map[MAP_I_TO_R + k][idx & (uint32_t)(size - 1)];
    }
}

static uint32_t transfer_stencil(const sgl_context *ctx, uint32_t idx)
{
    idx = shift_index(ctx, idx);
    if (ctx->pixel.map_stencil) {
        int size = ctx->pixel.map_size[MAP_S_TO_S];
        idx = (uint32_t)ctx->pixel.map[MAP_S_TO_S][idx & (uint32_t)(size - 1)];
    }
    return idx;
}

/* ---- fragments of a pixel rectangle ---- */

/* The window rows/columns a zoomed group covers (3.6.5 "Final
 * conversion"): the fragments whose centres lie in [a, b) (or [b, a) for
 * a negative factor). */
static void zoom_span(float origin, float zoom, int n, int *lo, int *hi)
{
    float a = origin + zoom * (float)n, b = origin + zoom * (float)(n + 1);
    float mn = a < b ? a : b, mx = a < b ? b : a;
    *lo = (int)ceilf(mn - 0.5f);
    *hi = (int)ceilf(mx - 0.5f);
}

typedef struct frag_sink {
    sgl_context *ctx;
    sgl_frag_batch *b;
    sgl_rect bounds;
    unsigned tex_units;
    /* GL 2.0 §3.11: with a fragment program the fragments are its */
    sgl_fs_state *fs;
    sgl_fs_point fs_inputs;
    sgl_fs_scatter fs_queue;
} frag_sink;

static void sink_init(frag_sink *s, sgl_context *ctx)
{
    s->ctx = ctx;
    /* Pixel rectangles are neither polygon-stippled nor antialiased. */
    s->b = sgl_raster_batch_start(ctx, true, false, false);
    s->bounds = sgl_fragment_bounds(ctx);
    s->tex_units = sgl_fragment_needs(ctx).tex_units;
    s->fs = sgl_fs_begin(ctx);
    if (ctx->export_rec) sgl_export_image_begin(ctx); /* SOFTGL_EXPORT: the rectangle as an image */
    if (s->fs) {
        sgl_fs_raster_pos_setup(s->fs, ctx, &s->fs_inputs);
        sgl_fs_scatter_begin(&s->fs_queue, ctx, s->fs, sgl_fs_point_eval, &s->fs_inputs, true, false);
    }
}

static void sink_emit(frag_sink *s, int x, int y, float z, const float color[4])
{
    if (x < s->bounds.x0 || x >= s->bounds.x1 || y < s->bounds.y0 || y >= s->bounds.y1) return;
    if (s->ctx->export_rec) sgl_export_image_pixel(s->ctx, x, y, color);
    if (s->fs) {
        sgl_fs_raster_pos_color(&s->fs_inputs, color);
        sgl_fs_scatter_add(&s->fs_queue, x, y, z, 1.0f);
        return;
    }
    sgl_frag_batch *b = s->b;
    const sgl_context *ctx = s->ctx;
    int i = b->n;
    b->x[i] = x;
    b->y[i] = y;
    b->z[i] = z;
    memcpy(b->color[i], color, sizeof(b->color[i]));
    memcpy(b->spec[i], ctx->rasterpos.secondary, sizeof(b->spec[i]));
    b->fog[i] = ctx->rasterpos.distance;
    for (int u = 0; u < SGL_FRAG_TEX_UNITS; u++) {
        if (!(s->tex_units & (1u << u))) continue;
        /* s, t, r divided by q as the rasterizer's attributes are */
        const float *t = ctx->rasterpos.tex[u];
        float q = t[3] != 0.0f ? t[3] : 1.0f;
        b->tex[u][i][0] = t[0] / q;
        b->tex[u][i][1] = t[1] / q;
        b->tex[u][i][2] = t[2] / q;
        b->tex[u][i][3] = 1.0f;
        memset(b->tex_deriv[u][i], 0, sizeof(b->tex_deriv[u][i]));
    }
    if (++b->n == SGL_FRAG_MAX) sgl_fragment_flush(s->ctx, b);
}

static void sink_done(frag_sink *s)
{
    if (s->fs) sgl_fs_scatter_end(&s->fs_queue);
    if (s->b->n) sgl_fragment_flush(s->ctx, s->b);
    if (s->ctx->export_rec) sgl_export_image_end(s->ctx);
}

/* One source row j of w groups: colours (NULL for depth rows), depths
 * (NULL: the raster position's z), drawn at the raster position with zoom. */
static void emit_row(frag_sink *s, int j, int w, const float (*rgba)[4], const float *depth)
{
    const sgl_context *ctx = s->ctx;
    int y0, y1;
    zoom_span(ctx->rasterpos.win[1], ctx->pixel.zoom_y, j, &y0, &y1);
    if (y0 >= y1) return;
    for (int i = 0; i < w; i++) {
        int x0, x1;
        zoom_span(ctx->rasterpos.win[0], ctx->pixel.zoom_x, i, &x0, &x1);
        float z = depth ? sgl_clampf(depth[i], 0.0f, 1.0f) : ctx->rasterpos.win[2];
        const float *c = rgba ? rgba[i] : ctx->rasterpos.color;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) sink_emit(s, x, y, z, c);
    }
}

/* Stencil rows go to the stencil buffer directly (4.3.1 "Writing to the
 * stencil buffer"): pixel ownership and scissor apply, and the writemask. */
static void stencil_row(sgl_context *ctx, int j, int w, const uint32_t *idx)
{
    sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb || !fb->stencil) return;
    sgl_rect r = sgl_fragment_bounds(ctx);
    int y0, y1;
    zoom_span(ctx->rasterpos.win[1], ctx->pixel.zoom_y, j, &y0, &y1);
    uint8_t mask = (uint8_t)ctx->fragment.stencil_writemask[0];
    for (int i = 0; i < w; i++) {
        int x0, x1;
        zoom_span(ctx->rasterpos.win[0], ctx->pixel.zoom_x, i, &x0, &x1);
        uint8_t v = (uint8_t)transfer_stencil(ctx, idx[i]);
        for (int y = SGL_MAX(y0, r.y0); y < SGL_MIN(y1, r.y1); y++)
            for (int x = SGL_MAX(x0, r.x0); x < SGL_MIN(x1, r.x1); x++) {
                uint8_t *p = &fb->stencil[(size_t)y * (size_t)fb->width + (size_t)x];
                *p = (uint8_t)((*p & ~mask) | (v & mask));
            }
        /* Every sample of a multisample buffer gets the value (fb/sample_store.h). */
        sgl_samples_broadcast(fb, SGL_MAX(x0, r.x0), SGL_MAX(y0, r.y0), SGL_MIN(x1, r.x1), SGL_MIN(y1, r.y1),
                              SGL_SAMPLES_STENCIL);
    }
}

/* DEPTH_STENCIL rows (EXT_packed_depth_stencil) write their depths
 * straight into the depth buffer like stencil_row does the stencil values
 * (no fragments, no colour): what llvmpipe does, measured in tests/fbo
 * (ds_draw_copy). Pixel ownership, scissor and the depth mask apply. */
static void depth_row(sgl_context *ctx, int j, int w, const float *z)
{
    sgl_framebuffer *fb = ctx->draw_fb;
    if (!fb || !fb->depth || !ctx->fragment.depth_mask) return;
    sgl_rect r = sgl_fragment_bounds(ctx);
    int y0, y1;
    zoom_span(ctx->rasterpos.win[1], ctx->pixel.zoom_y, j, &y0, &y1);
    for (int i = 0; i < w; i++) {
        int x0, x1;
        zoom_span(ctx->rasterpos.win[0], ctx->pixel.zoom_x, i, &x0, &x1);
        uint32_t v = sgl_depth_from_float(sgl_clampf(z[i], 0.0f, 1.0f), fb->depth_bits);
        for (int y = SGL_MAX(y0, r.y0); y < SGL_MIN(y1, r.y1); y++)
            for (int x = SGL_MAX(x0, r.x0); x < SGL_MIN(x1, r.x1); x++)
                fb->depth[(size_t)y * (size_t)fb->width + (size_t)x] = v;
        sgl_samples_broadcast(fb, SGL_MAX(x0, r.x0), SGL_MAX(y0, r.y0), SGL_MIN(x1, r.x1), SGL_MIN(y1, r.y1),
                              SGL_SAMPLES_DEPTH);
    }
}

/* ---- glBitmap (3.7) ---- */

SGL_API(glBitmap)(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                  const GLubyte *bitmap)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    if (!sgl_fbo_check_draw(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    {
        /* 3.7: the bitmap is unpacked like a GL_COLOR_INDEX/GL_BITMAP image,
         * from the unpack buffer when one is bound. */
        sgl_pixel_layout l;
        sgl_pixel_layout_init(GL_COLOR_INDEX, GL_BITMAP, &l);
        const void *src;
        if (!sgl_pbo_unpack_image(ctx, bitmap, &l, width, height, 1, &src)) return;
        bitmap = src;
    }
    /* An invalid raster position: the bitmap is ignored, the position
     * does not move (3.7). */
    if (!ctx->rasterpos.valid) return;
    /* Feedback/selection (spec 5.2-5.3): a token instead of pixels; the
     * raster position still moves. */
    if (ctx->render_mode != GL_RENDER)
        sgl_feedback_pixels(ctx, GL_BITMAP_TOKEN);
    else if (bitmap && width > 0 && height > 0 && ctx->draw_fb) {
        sgl_pixel_layout l;
        sgl_pixel_layout_init(GL_COLOR_INDEX, GL_BITMAP, &l);
        sgl_pixel_addr a = sgl_pixel_address(&ctx->unpack, &l, width, height);
        /* Lower left corner (floor(xr - xo), floor(yr - yo)); bitmaps are
         * not zoomed. The raster position carries the transform's float
         * rounding (glOrtho(0, 400) maps x = 242 to 241.999985), so, as
         * Mesa does, a small tolerance lands a bitmap placed at a whole
         * pixel on that pixel instead of the one before it. */
        const float tolerance = 1e-4f;
        int xll = (int)floorf(ctx->rasterpos.win[0] + tolerance - xorig);
        int yll = (int)floorf(ctx->rasterpos.win[1] + tolerance - yorig);
        frag_sink s;
        sink_init(&s, ctx);
        for (int j = 0; j < height; j++) {
            const uint8_t *row = bitmap + a.skip_bytes + (size_t)j * a.row_bytes;
            for (int i = 0; i < width; i++) {
                int b = a.skip_bits + i;
                int on = ctx->unpack.lsb_first ? (row[b / 8] >> (b % 8)) & 1 : (row[b / 8] >> (7 - b % 8)) & 1;
                if (on) sink_emit(&s, xll + i, yll + j, ctx->rasterpos.win[2], ctx->rasterpos.color);
            }
        }
        sink_done(&s);
    }
    ctx->rasterpos.win[0] += xmove;
    ctx->rasterpos.win[1] += ymove;
}

/* ---- glDrawPixels (3.6.4) ---- */

SGL_API(glDrawPixels)(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *pixels)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    sgl_pixel_layout l;
    /* GL_DEPTH_STENCIL: EXT_packed_depth_stencil (api/gl_framebuffer.c). */
    GLenum err = sgl_fbo_pixel_layout(format, type, &l);
    if (err == GL_INVALID_ENUM) {
        sgl_error_why(ctx, err, "format or type is not accepted");
        return;
    }
    if (width < 0 || height < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    if (err != GL_NO_ERROR) {
        sgl_error_why(ctx, err, "type does not go with format");
        return;
    }
    if (!sgl_fbo_check_draw(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_framebuffer *fb = ctx->draw_fb;
    if (fb && ((format == GL_DEPTH_COMPONENT && !fb->depth) || (format == GL_STENCIL_INDEX && !fb->stencil) ||
               (format == GL_DEPTH_STENCIL && (!fb->depth || !fb->stencil)))) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffer has no depth or stencil buffer to draw to");
        return;
    }
    /* 3.6.4 "Unpacking": from the unpack buffer when one is bound. */
    if (!sgl_pbo_unpack_image(ctx, pixels, &l, width, height, 1, &pixels)) return;
    /* Feedback/selection (spec 5.2-5.3): a token instead of pixels. */
    if (ctx->render_mode != GL_RENDER) {
        sgl_feedback_pixels(ctx, GL_DRAW_PIXEL_TOKEN);
        return;
    }
    if (!ctx->rasterpos.valid || !fb || !pixels || width == 0 || height == 0) return;

    const sgl_pixel_store *ps = &ctx->unpack;
    sgl_pixel_addr a = sgl_pixel_address(ps, &l, width, height);
    float (*rgba)[4] = malloc(sizeof(float[4]) * (size_t)width);
    float *val = malloc(sizeof(float) * (size_t)width);
    uint32_t *idx = malloc(sizeof(uint32_t) * (size_t)width);
    if (!rgba || !val || !idx) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a row of pixels");
        goto out;
    }
    frag_sink s;
    sink_init(&s, ctx);
    bool index_format = format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
    for (int j = 0; j < height; j++) {
        const uint8_t *row = (const uint8_t *)pixels + a.skip_bytes + (size_t)j * a.row_bytes;
        if (format == GL_DEPTH_STENCIL) {
            /* Each word: depth in the upper 24 bits, stencil in the low 8;
             * both are written straight into their buffers (depth_row). */
            for (int i = 0; i < width; i++) {
                uint8_t b[4];
                memcpy(b, row + 4 * (size_t)i, 4);
                if (ps->swap_bytes) sgl_pixel_swap_bytes(b, 4);
                uint32_t v;
                memcpy(&v, b, 4);
                idx[i] = v & 0xffu;
                val[i] = (float)((double)(v >> 8) / 16777215.0) * ctx->pixel.depth_scale + ctx->pixel.depth_bias;
            }
            stencil_row(ctx, j, width, idx);
            depth_row(ctx, j, width, val);
            continue;
        }
        if (index_format || format == GL_DEPTH_COMPONENT) {
            sgl_pixel_unpack_values(&l, ps->swap_bytes, ps->lsb_first, a.skip_bits, row, width, val, idx);
            if (format == GL_STENCIL_INDEX) {
                stencil_row(ctx, j, width, idx);
                continue;
            }
            if (format == GL_DEPTH_COMPONENT) {
                for (int i = 0; i < width; i++) val[i] = val[i] * ctx->pixel.depth_scale + ctx->pixel.depth_bias;
                emit_row(&s, j, width, NULL, val);
                continue;
            }
            for (int i = 0; i < width; i++) index_to_rgba(ctx, idx[i], rgba[i]);
        } else {
            sgl_pixel_unpack_rgba(&l, ps->swap_bytes, row, width, rgba);
            for (int i = 0; i < width; i++) transfer_rgba(ctx, rgba[i]);
        }
        emit_row(&s, j, width, (const float (*)[4])rgba, NULL);
    }
    sink_done(&s);
out:
    free(rgba);
    free(val);
    free(idx);
}

/* ---- glCopyPixels (4.3.3) ---- */

SGL_API(glCopyPixels)(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    sgl_bins_flush(ctx);
    if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL && type != GL_DEPTH_STENCIL) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "type is not GL_COLOR, GL_DEPTH, GL_STENCIL or GL_DEPTH_STENCIL");
        return;
    }
    if (width < 0 || height < 0) {
        sgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative");
        return;
    }
    if (!sgl_fbo_check_draw(ctx) || !sgl_fbo_check_read_pixels(ctx)) return; /* EXT_framebuffer_object 4.4.4.4 */
    sgl_framebuffer *rfb = ctx->read_fb, *dfb = ctx->draw_fb;
    /* GL_DEPTH_STENCIL (EXT_packed_depth_stencil) copies both. */
    bool cp_depth = type == GL_DEPTH || type == GL_DEPTH_STENCIL;
    bool cp_stencil = type == GL_STENCIL || type == GL_DEPTH_STENCIL;
    if ((cp_depth && (!rfb || !rfb->depth || !dfb || !dfb->depth)) ||
        (cp_stencil && (!rfb || !rfb->stencil || !dfb || !dfb->stencil))) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the framebuffers have no depth or stencil buffer to copy");
        return;
    }
    if (type == GL_COLOR && rfb && rfb->read_index < 0) {
        sgl_error_why(ctx, GL_INVALID_OPERATION, "the read buffer is GL_NONE");
        return;
    }
    /* Feedback/selection (spec 5.2-5.3): a token instead of pixels. */
    if (ctx->render_mode != GL_RENDER) {
        sgl_feedback_pixels(ctx, GL_COPY_PIXEL_TOKEN);
        return;
    }
    if (!ctx->rasterpos.valid || !rfb || !dfb || width == 0 || height == 0) return;

    /* Read the whole source first: source and destination may overlap. */
    size_t n = (size_t)width * (size_t)height;
    float (*rgba)[4] = type == GL_COLOR ? malloc(sizeof(float[4]) * n) : NULL;
    float *val = cp_depth ? malloc(sizeof(float) * n) : NULL;
    uint32_t *idx = cp_stencil ? malloc(sizeof(uint32_t) * n) : NULL;
    if (!rgba && !val && !idx) {
        sgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a row of pixels");
        return;
    }
    double depth_max = rfb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << rfb->depth_bits) - 1);
    for (int j = 0; j < height; j++)
        for (int i = 0; i < width; i++) {
            int sx = x + i, sy = y + j;
            size_t k = (size_t)j * (size_t)width + (size_t)i;
            /* Outside the window the values are undefined: zero. */
            bool in = sx >= 0 && sy >= 0 && sx < rfb->width && sy < rfb->height;
            size_t p = in ? (size_t)sy * (size_t)rfb->width + (size_t)sx : 0;
            if (rgba) {
                if (in)
                    sgl_colorbuf_read(&rfb->color[rfb->read_index], sx, sy, rgba[k]);
                else
                    rgba[k][0] = rgba[k][1] = rgba[k][2] = rgba[k][3] = 0.0f;
                transfer_rgba(ctx, rgba[k]);
            }
            if (val) {
                val[k] = in ? (float)(rfb->depth[p] / depth_max) : 0.0f;
                val[k] = val[k] * ctx->pixel.depth_scale + ctx->pixel.depth_bias;
            }
            if (idx) idx[k] = in ? rfb->stencil[p] : 0;
        }
    frag_sink s;
    sink_init(&s, ctx);
    for (int j = 0; j < height; j++) {
        size_t k = (size_t)j * (size_t)width;
        if (idx) stencil_row(ctx, j, width, &idx[k]);
        if (rgba)
            emit_row(&s, j, width, (const float (*)[4])&rgba[k], NULL);
        else if (val && type == GL_DEPTH_STENCIL)
            depth_row(ctx, j, width, &val[k]);
        else if (val)
            emit_row(&s, j, width, NULL, &val[k]);
    }
    sink_done(&s);
    free(rgba);
    free(val);
    free(idx);
}

/* ---- glGetPixelMap (6.1.3) ---- */

static int map_index(sgl_context *ctx, GLenum map)
{
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
        sgl_error_why(ctx, GL_INVALID_ENUM, "map is not a pixel map");
        return -1;
    }
    return (int)(map - GL_PIXEL_MAP_I_TO_I);
}

/* 6.1.3: into the pack buffer when one is bound (size values of the
 * command's type, ARB_pixel_buffer_object); NULL when nothing is written. */
static void *map_dest(sgl_context *ctx, int m, void *values, size_t datum)
{
    void *out;
    if (!sgl_pbo_pack(ctx, values, (size_t)ctx->pixel.map_size[m] * datum, datum, &out)) return NULL;
    return out;
}

SGL_EXPORT void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat *values)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int m = map_index(ctx, map);
    if (m < 0) return;
    values = map_dest(ctx, m, values, sizeof(*values));
    if (!values) return;
    for (int i = 0; i < ctx->pixel.map_size[m]; i++) values[i] = ctx->pixel.map[m][i];
}

SGL_EXPORT void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint *values)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int m = map_index(ctx, map);
    if (m < 0) return;
    values = map_dest(ctx, m, values, sizeof(*values));
    if (!values) return;
    for (int i = 0; i < ctx->pixel.map_size[m]; i++) {
        float v = ctx->pixel.map[m][i];
        /* indices as integers, colours scaled to the full range (table 2.9 inverse) */
        values[i] = m <= MAP_S_TO_S ? (GLuint)v : sgl_pixel_unorm(v, 32);
    }
}

SGL_EXPORT void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort *values)
{
    SGL_GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    int m = map_index(ctx, map);
    if (m < 0) return;
    values = map_dest(ctx, m, values, sizeof(*values));
    if (!values) return;
    for (int i = 0; i < ctx->pixel.map_size[m]; i++) {
        float v = ctx->pixel.map[m][i];
        values[i] = m <= MAP_S_TO_S ? (GLushort)v : (GLushort)sgl_pixel_unorm(v, 16);
    }
}
