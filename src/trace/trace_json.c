/* One traced frame as JSON (docs/INSPECTOR.md lists the fields). */
#include "trace/trace_record.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.9g", v);
    else
        fputs("null", f); /* JSON has no NaN or infinity */
}

static void vec(FILE *f, const float *v, int n)
{
    fputc('[', f);
    for (int i = 0; i < n; i++) {
        if (i) fputs(", ", f);
        num(f, v[i]);
    }
    fputc(']', f);
}

/* A JSON string of ASCII/UTF-8 text without control characters. */
static void str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fputc('\\', f);
        if ((unsigned char)*s >= 0x20) fputc(*s, f);
    }
    fputc('"', f);
}

static void base64(FILE *f, const unsigned char *p, size_t n)
{
    static const char a[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (size_t i = 0; i < n; i += 3) {
        uint32_t v = (uint32_t)p[i] << 16 | (i + 1 < n ? (uint32_t)p[i + 1] << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        fputc(a[v >> 18 & 63], f);
        fputc(a[v >> 12 & 63], f);
        fputc(i + 1 < n ? a[v >> 6 & 63] : '=', f);
        fputc(i + 2 < n ? a[v & 63] : '=', f);
    }
}

static const char *mode_name(GLenum m)
{
    switch (m) {
    case GL_POINTS: return "GL_POINTS";
    case GL_LINES: return "GL_LINES";
    case GL_LINE_LOOP: return "GL_LINE_LOOP";
    case GL_LINE_STRIP: return "GL_LINE_STRIP";
    case GL_TRIANGLES: return "GL_TRIANGLES";
    case GL_TRIANGLE_STRIP: return "GL_TRIANGLE_STRIP";
    case GL_TRIANGLE_FAN: return "GL_TRIANGLE_FAN";
    case GL_QUADS: return "GL_QUADS";
    case GL_QUAD_STRIP: return "GL_QUAD_STRIP";
    case GL_POLYGON: return "GL_POLYGON";
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_CW: return "GL_CW";
    case GL_CCW: return "GL_CCW";
    default: return "?";
    }
}

/* Clip planes by bit: the six frustum planes (x >= -w first) and the user planes. */
static void planes(FILE *f, unsigned m)
{
    static const char *const frustum[6] = {"x>=-w", "x<=w", "y>=-w", "y<=w", "z>=-w", "z<=w"};
    fputc('[', f);
    bool first = true;
    for (int i = 0; i < 6 + SGL_MAX_CLIP_PLANES; i++) {
        if (!(m & (1u << i))) continue;
        if (!first) fputs(", ", f);
        first = false;
        if (i < 6)
            str(f, frustum[i]);
        else
            fprintf(f, "\"GL_CLIP_PLANE%d\"", i - 6);
    }
    fputc(']', f);
}

static void draw(FILE *f, const sgl_trace_draw_rec *d)
{
    static const char *const stacks[3] = {"modelview", "projection", "texture0"};
    const sgl_mat4 *m[3] = {&d->modelview, &d->projection, &d->texture0};
    fprintf(f, "{\"mode\": \"%s\", \"matrices\": {", mode_name(d->mode));
    for (int k = 0; k < 3; k++) {
        fprintf(f, "%s\"%s\": {\"m\": ", k ? ", " : "", stacks[k]);
        vec(f, m[k]->m, 16);
        fprintf(f, ", \"depth\": %d, \"composition\": ", d->depth[k]);
        str(f, d->composition[k]);
        fputc('}', f);
    }
    fprintf(f, "}, \"viewport\": [%d, %d, %d, %d], \"depth_range\": [", d->viewport[0], d->viewport[1],
            d->viewport[2], d->viewport[3]);
    num(f, d->depth_range[0]);
    fputs(", ", f);
    num(f, d->depth_range[1]);
    fprintf(f, "], \"scissor\": %s", d->scissor_test ? "" : "null");
    if (d->scissor_test) fprintf(f, "[%d, %d, %d, %d]", d->scissor[0], d->scissor[1], d->scissor[2], d->scissor[3]);
    fprintf(f, ", \"lighting\": %s, \"lights\": [", d->lighting ? "true" : "false");
    bool first = true;
    for (int i = 0; i < SGL_MAX_LIGHTS; i++)
        if (d->lights & (1 << i)) fprintf(f, "%s%d", first ? "" : ", ", i), first = false;
    fputs("], \"cull_face\": ", f);
    if (d->cull)
        fprintf(f, "\"%s\"", mode_name(d->cull_mode));
    else
        fputs("null", f);
    fprintf(f, ", \"front_face\": \"%s\", \"program\": %s}", mode_name(d->front_face), d->program ? "true" : "false");
}

static void lit(FILE *f, const sgl_trace_lit *l)
{
    fputs("{\"normal\": ", f);
    vec(f, l->normal, 3);
    fputs(", \"lights\": [", f);
    bool first = true;
    for (int i = 0; i < SGL_MAX_LIGHTS; i++) {
        const sgl_light_term *t = &l->term[i];
        if (!t->enabled) continue;
        fprintf(f, "%s{\"light\": %d, \"attenuation\": ", first ? "" : ", ", i);
        first = false;
        num(f, t->attenuation);
        fputs(", \"spot\": ", f);
        num(f, t->spot);
        fputs(", \"n_dot_l\": ", f);
        num(f, t->n_dot_l);
        fputs(", \"n_dot_h\": ", f);
        if (t->n_dot_h < -0.5f && t->spec_pow == 0.0f)
            fputs("null", f);
        else
            num(f, t->n_dot_h);
        fputs(", \"spec_pow\": ", f);
        num(f, t->spec_pow);
        fputs(", \"ambient\": ", f);
        vec(f, t->ambient, 3);
        fputs(", \"diffuse\": ", f);
        vec(f, t->diffuse, 3);
        fputs(", \"specular\": ", f);
        vec(f, t->specular, 3);
        fputc('}', f);
    }
    fputs("]}", f);
}

static void vertex(FILE *f, const sgl_trace *t, const sgl_trace_vertex_rec *v)
{
    fputs("{\"obj\": ", f);
    vec(f, v->obj, 4);
    fputs(", \"eye\": ", f);
    vec(f, v->eye, 4);
    fputs(", \"clip\": ", f);
    vec(f, v->clip, 4);
    fputs(", \"ndc\": ", f);
    vec(f, v->ndc, 3);
    fputs(", \"win\": ", f);
    vec(f, v->win, 3);
    fputs(", \"color\": ", f);
    vec(f, v->color, 4);
    fputs(", \"outside\": ", f);
    planes(f, v->clipmask);
    fputs(", \"lighting\": ", f);
    if (v->lit >= 0)
        lit(f, &t->lit[v->lit]);
    else
        fputs("null", f);
    fputc('}', f);
}

static void prim(FILE *f, const sgl_trace *t, const sgl_trace_prim *p, int id)
{
    static const char *const kinds[4] = {"?", "point", "line", "triangle"};
    fprintf(f, "{\"id\": %d, \"draw\": %d, \"kind\": \"%s\", \"vertices\": [", id, p->draw, kinds[p->kind]);
    for (int i = 0; i < p->kind; i++) {
        if (i) fputs(", ", f);
        vertex(f, t, &p->v[i]);
    }
    fputs("], \"clipping\": ", f);
    if (p->nclipped && p->planes) {
        fputs("{\"planes\": ", f);
        planes(f, p->planes);
        fputs(", \"vertices\": [", f);
        for (int i = 0; i < p->nclipped; i++) {
            fputs(i ? ", {\"clip\": " : "{\"clip\": ", f);
            vec(f, t->clipv[p->clipped + i][0], 4);
            fputs(", \"ndc\": ", f);
            vec(f, t->clipv[p->clipped + i][1], 3);
            fputs(", \"win\": ", f);
            vec(f, t->clipv[p->clipped + i][2], 3);
            fputc('}', f);
        }
        fputs("]}", f);
    } else {
        fputs("null", f);
    }
    if (p->have_area)
        fprintf(f, ", \"signed_area\": %.9g, \"facing\": \"%s\", \"culled\": %s", (double)p->area2 / (2.0 * 256.0 * 256.0),
                p->front ? "front" : "back", p->culled ? "true" : "false");
    fputs(", \"result\": ", f);
    str(f, p->result ? p->result : "?");
    fputc('}', f);
}

static const char *fate_name(sgl_frag_fate fate)
{
    switch (fate) {
    case SGL_FRAG_WRITTEN: return "written";
    case SGL_FRAG_STIPPLE: return "rejected: polygon stipple";
    case SGL_FRAG_COVERAGE: return "rejected: no sample covered (multisample)";
    case SGL_FRAG_ALPHA: return "rejected: alpha test";
    case SGL_FRAG_STENCIL: return "rejected: stencil test";
    case SGL_FRAG_DEPTH: return "rejected: depth test";
    case SGL_FRAG_MASKED: return "kept, colour masked off";
    }
    return "?";
}

void sgl_trace_json_frame(FILE *f, const sgl_trace *t, const sgl_trace_image *img, bool first)
{
    fprintf(f, "%s\n{\"frame\": %d, \"width\": %d, \"height\": %d, \"image\": ", first ? "" : ",", t->frame,
            img->width, img->height);
    size_t png_size = 0;
    unsigned char *png = img->rgba ? sgl_trace_png_encode(img->rgba, img->width, img->height, &png_size) : NULL;
    if (png) {
        fputs("\"data:image/png;base64,", f);
        base64(f, png, png_size);
        fputc('"', f);
        free(png);
    } else {
        fputs("null", f);
    }
    fprintf(f, ",\n \"truncated\": %s,\n \"draws\": [", t->truncated ? "true" : "false");
    for (int i = 0; i < t->ndraws; i++) {
        fputs(i ? ",\n  " : "\n  ", f);
        draw(f, &t->draws[i]);
    }
    fputs("],\n \"primitives\": [", f);
    for (int i = 0; i < t->nprims; i++) {
        fputs(i ? ",\n  " : "\n  ", f);
        prim(f, t, &t->prims[i], i);
    }
    fputs("],\n \"pixel\": ", f);
    if (!t->pixel) {
        fputs("null}", f);
        return;
    }
    fprintf(f, "{\"x\": %d, \"y\": %d, \"final_color\": ", t->px, t->py);
    if (img->pixel_inside)
        vec(f, img->pixel_color, 4);
    else
        fputs("null", f);
    fputs(", \"final_depth\": ", f);
    if (img->pixel_depth >= 0)
        num(f, img->pixel_depth);
    else
        fputs("null", f);
    fputs(", \"fragments\": [", f);
    for (int i = 0; i < t->nfrags; i++) {
        const sgl_trace_frag *g = &t->frags[i];
        fprintf(f, "%s\n  {\"primitive\": %d, \"z\": ", i ? "," : "", g->prim);
        num(f, g->z);
        fputs(", \"color\": ", f);
        vec(f, g->color, 4);
        fprintf(f, ", \"front\": %s, \"fate\": \"%s\"}", g->front ? "true" : "false", fate_name(g->fate));
    }
    fputs("]}}", f);
}
