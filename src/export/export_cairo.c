/* SOFTGL_EXPORT's writer: a page of ordered primitives (export/export.h)
 * through cairo, which is loaded with dlopen at the first page only: the
 * libraries do not link it, and a process without SOFTGL_EXPORT never
 * loads it. The few functions used are declared here (cairo's ABI, stable
 * since 1.12 for the mesh patterns), so building needs no cairo headers.
 *
 * SVG has no Gouraud shading: a smooth polygon is cut into flat triangles
 * until the colour over each differs from its flat colour by at most the
 * page's tolerance in every channel (the colour, interpolated with
 * perspective as the rasterizer does, is monotonic along any line, so it
 * stays between a triangle's vertex colours). PDF and PostScript get a
 * cairo mesh pattern (a Gouraud triangle per fan triangle). */
#include "export/export.h"

#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;
typedef struct _cairo_pattern cairo_pattern_t;

#define CAIRO_FORMAT_ARGB32 0
#define CAIRO_FILTER_NEAREST 3
#define CAIRO_LINE_CAP_BUTT 0
#define CAIRO_LINE_JOIN_BEVEL 2
#define CAIRO_SVG_UNIT_PX 3 /* cairo_svg_unit_t (cairo 1.16) */

static struct cairo_api {
    bool loaded;
    const char *error;
    cairo_surface_t *(*svg_surface_create)(const char *, double, double);
    void (*svg_surface_set_document_unit)(cairo_surface_t *, int);
    cairo_surface_t *(*pdf_surface_create)(const char *, double, double);
    cairo_surface_t *(*ps_surface_create)(const char *, double, double);
    void (*ps_surface_set_eps)(cairo_surface_t *, int);
    int (*surface_status)(cairo_surface_t *);
    void (*surface_finish)(cairo_surface_t *);
    void (*surface_destroy)(cairo_surface_t *);
    cairo_t *(*create)(cairo_surface_t *);
    void (*destroy)(cairo_t *);
    int (*status)(cairo_t *);
    const char *(*status_to_string)(int);
    void (*set_source_rgba)(cairo_t *, double, double, double, double);
    void (*set_source)(cairo_t *, cairo_pattern_t *);
    void (*move_to)(cairo_t *, double, double);
    void (*line_to)(cairo_t *, double, double);
    void (*close_path)(cairo_t *);
    void (*rectangle)(cairo_t *, double, double, double, double);
    void (*arc)(cairo_t *, double, double, double, double, double);
    void (*fill)(cairo_t *);
    void (*fill_preserve)(cairo_t *);
    void (*stroke)(cairo_t *);
    void (*paint)(cairo_t *);
    void (*set_line_width)(cairo_t *, double);
    void (*set_line_cap)(cairo_t *, int);
    void (*set_line_join)(cairo_t *, int);
    void (*set_dash)(cairo_t *, const double *, int, double);
    cairo_pattern_t *(*pattern_create_mesh)(void);
    cairo_pattern_t *(*pattern_create_linear)(double, double, double, double);
    void (*pattern_add_color_stop_rgba)(cairo_pattern_t *, double, double, double, double, double);
    void (*mesh_begin_patch)(cairo_pattern_t *);
    void (*mesh_end_patch)(cairo_pattern_t *);
    void (*mesh_move_to)(cairo_pattern_t *, double, double);
    void (*mesh_line_to)(cairo_pattern_t *, double, double);
    void (*mesh_set_corner_color_rgba)(cairo_pattern_t *, unsigned, double, double, double, double);
    void (*pattern_destroy)(cairo_pattern_t *);
    cairo_surface_t *(*image_surface_create)(int, int, int);
    unsigned char *(*image_surface_get_data)(cairo_surface_t *);
    int (*image_surface_get_stride)(cairo_surface_t *);
    void (*surface_flush)(cairo_surface_t *);
    void (*surface_mark_dirty)(cairo_surface_t *);
    void (*set_source_surface)(cairo_t *, cairo_surface_t *, double, double);
    cairo_pattern_t *(*get_source)(cairo_t *);
    void (*pattern_set_filter)(cairo_pattern_t *, int);
} cr_api;

static pthread_once_t cr_once = PTHREAD_ONCE_INIT;

static void load_cairo(void)
{
    void *h = dlopen("libcairo.so.2", RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        cr_api.error = "cannot load libcairo.so.2 (Debian: libcairo2)";
        return;
    }
    struct {
        void **slot;
        const char *name;
    } syms[] = {
#define SYM(field, name) {(void **)&cr_api.field, name}
        SYM(svg_surface_create, "cairo_svg_surface_create"),
        SYM(pdf_surface_create, "cairo_pdf_surface_create"),
        SYM(ps_surface_create, "cairo_ps_surface_create"),
        SYM(ps_surface_set_eps, "cairo_ps_surface_set_eps"),
        SYM(surface_status, "cairo_surface_status"),
        SYM(surface_finish, "cairo_surface_finish"),
        SYM(surface_destroy, "cairo_surface_destroy"),
        SYM(create, "cairo_create"),
        SYM(destroy, "cairo_destroy"),
        SYM(status, "cairo_status"),
        SYM(status_to_string, "cairo_status_to_string"),
        SYM(set_source_rgba, "cairo_set_source_rgba"),
        SYM(set_source, "cairo_set_source"),
        SYM(move_to, "cairo_move_to"),
        SYM(line_to, "cairo_line_to"),
        SYM(close_path, "cairo_close_path"),
        SYM(rectangle, "cairo_rectangle"),
        SYM(arc, "cairo_arc"),
        SYM(fill, "cairo_fill"),
        SYM(fill_preserve, "cairo_fill_preserve"),
        SYM(stroke, "cairo_stroke"),
        SYM(paint, "cairo_paint"),
        SYM(set_line_width, "cairo_set_line_width"),
        SYM(set_line_cap, "cairo_set_line_cap"),
        SYM(set_line_join, "cairo_set_line_join"),
        SYM(set_dash, "cairo_set_dash"),
        SYM(pattern_create_mesh, "cairo_pattern_create_mesh"),
        SYM(pattern_create_linear, "cairo_pattern_create_linear"),
        SYM(pattern_add_color_stop_rgba, "cairo_pattern_add_color_stop_rgba"),
        SYM(mesh_begin_patch, "cairo_mesh_pattern_begin_patch"),
        SYM(mesh_end_patch, "cairo_mesh_pattern_end_patch"),
        SYM(mesh_move_to, "cairo_mesh_pattern_move_to"),
        SYM(mesh_line_to, "cairo_mesh_pattern_line_to"),
        SYM(mesh_set_corner_color_rgba, "cairo_mesh_pattern_set_corner_color_rgba"),
        SYM(pattern_destroy, "cairo_pattern_destroy"),
        SYM(image_surface_create, "cairo_image_surface_create"),
        SYM(image_surface_get_data, "cairo_image_surface_get_data"),
        SYM(image_surface_get_stride, "cairo_image_surface_get_stride"),
        SYM(surface_flush, "cairo_surface_flush"),
        SYM(surface_mark_dirty, "cairo_surface_mark_dirty"),
        SYM(set_source_surface, "cairo_set_source_surface"),
        SYM(get_source, "cairo_get_source"),
        SYM(pattern_set_filter, "cairo_pattern_set_filter"),
#undef SYM
    };
    for (size_t i = 0; i < sizeof syms / sizeof syms[0]; i++) {
        *syms[i].slot = dlsym(h, syms[i].name);
        if (!*syms[i].slot) {
            cr_api.error = "libcairo.so.2 lacks a function softgl needs (cairo 1.12 or later)";
            return;
        }
    }
    /* optional (1.16): without it cairo's SVG unit is the point */
    cr_api.svg_surface_set_document_unit = (void (*)(cairo_surface_t *, int))dlsym(h, "cairo_svg_surface_set_document_unit");
    cr_api.loaded = true;
}

enum { FORMAT_SVG, FORMAT_PDF, FORMAT_PS, FORMAT_EPS };

static int format_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot) return -1;
    static const char *const ext[] = {".svg", ".pdf", ".ps", ".eps"};
    for (int i = 0; i < 4; i++)
        if (strcasecmp(dot, ext[i]) == 0) return i;
    return -1;
}

typedef struct writer {
    cairo_t *cr;
    const sgl_export_page *page;
    bool mesh; /* Gouraud shading available (PDF, PS) */
    sgl_export_stats *st;
} writer;

static double px(const writer *w, double x) { return x - w->page->x; }
static double py(const writer *w, double y) { return w->page->height - (y - w->page->y); }

static void rgba(const writer *w, const float *c) { cr_api.set_source_rgba(w->cr, c[0], c[1], c[2], c[3]); }

/* Fill the current path, and stroke it half a pixel wide with the same
 * source: viewers antialias each shape on its own, so two shapes that share
 * an edge would let the background show through it (a seam) otherwise.
 * The joins are bevelled: a thin piece's mitre would stick out. */
static void fill_sealed(const writer *w)
{
    cr_api.fill_preserve(w->cr);
    cr_api.set_line_width(w->cr, 0.5);
    cr_api.stroke(w->cr);
}

static void flat_triangle(const writer *w, const sgl_export_vertex *a, const sgl_export_vertex *b,
                          const sgl_export_vertex *c, const float *colour)
{
    rgba(w, colour);
    cr_api.move_to(w->cr, px(w, a->x), py(w, a->y));
    cr_api.line_to(w->cr, px(w, b->x), py(w, b->y));
    cr_api.line_to(w->cr, px(w, c->x), py(w, c->y));
    cr_api.close_path(w->cr);
    fill_sealed(w);
    w->st->pieces++;
}

/* The colour between vertices, weighted by 1/w (perspective-correct). */
static sgl_export_vertex mix(const sgl_export_vertex *a, const sgl_export_vertex *b)
{
    sgl_export_vertex m;
    m.x = 0.5 * (a->x + b->x);
    m.y = 0.5 * (a->y + b->y);
    m.z = 0.5 * (a->z + b->z);
    m.q = 0.5 * (a->q + b->q);
    for (int k = 0; k < 4; k++) m.rgba[k] = (float)((a->q * a->rgba[k] + b->q * b->rgba[k]) / (a->q + b->q));
    return m;
}

/* Under two pixels across (the longest edge): the frame samples such a
 * piece about twice at most, and a page of tiny smooth triangles (a dense
 * mesh) would otherwise be cut into hundreds of thousands of paths. The
 * tolerance holds for larger pieces only. */
static bool sub_pixel(const sgl_export_vertex *a, const sgl_export_vertex *b, const sgl_export_vertex *c)
{
    double e = fmax(hypot(a->x - b->x, a->y - b->y), fmax(hypot(b->x - c->x, b->y - c->y), hypot(c->x - a->x, c->y - a->y)));
    return e < 2.0;
}

/* The edge to halve (0: ab, 1: bc, 2: ca): the longest of those whose
 * error d is over the limit, so pieces stay well shaped and end under a
 * pixel (sub_pixel) rather than as long slivers. */
static int edge_to_split(const sgl_export_vertex *a, const sgl_export_vertex *b, const sgl_export_vertex *c,
                         const double d[3], double limit)
{
    const double len[3] = {hypot(a->x - b->x, a->y - b->y), hypot(b->x - c->x, b->y - c->y),
                           hypot(c->x - a->x, c->y - a->y)};
    int best = -1;
    for (int i = 0; i < 3; i++)
        if (d[i] > limit && (best < 0 || len[i] > len[best])) best = i;
    if (best < 0) best = d[0] >= d[1] && d[0] >= d[2] ? 0 : d[1] >= d[2] ? 1 : 2;
    return best;
}

static double colour_distance(const sgl_export_vertex *a, const sgl_export_vertex *b)
{
    double d = 0.0;
    for (int k = 0; k < 4; k++) d = fmax(d, fabs((double)a->rgba[k] - b->rgba[k]));
    return d;
}

/* SVG: a smooth triangle as flat ones. A triangle whose vertex colours
 * differ by at most 1.5 tolerance in every channel is filled with its
 * centroid's colour: the colour is (nearly) affine over it, so no point is
 * farther than 2/3 of that spread, the tolerance, from the centroid's.
 * Otherwise it is halved (edge_to_split; 24 halvings at most on a path),
 * unless it is under two pixels across. */
static void subdivide(const writer *w, const sgl_export_vertex *a, const sgl_export_vertex *b,
                      const sgl_export_vertex *c, int depth)
{
    double dab = colour_distance(a, b), dbc = colour_distance(b, c), dca = colour_distance(c, a);
    double spread = fmax(dab, fmax(dbc, dca));
    if (spread <= 1.5 * w->page->tolerance || depth >= 24 || sub_pixel(a, b, c)) {
        double s = a->q + b->q + c->q;
        float colour[4];
        for (int k = 0; k < 4; k++)
            colour[k] = (float)((a->q * a->rgba[k] + b->q * b->rgba[k] + c->q * c->rgba[k]) / s);
        flat_triangle(w, a, b, c, colour);
        return;
    }
    const double d[3] = {dab, dbc, dca};
    int edge = edge_to_split(a, b, c, d, 1.5 * w->page->tolerance);
    if (edge == 0) {
        sgl_export_vertex m = mix(a, b);
        subdivide(w, a, &m, c, depth + 1);
        subdivide(w, &m, b, c, depth + 1);
    } else if (edge == 1) {
        sgl_export_vertex m = mix(b, c);
        subdivide(w, a, b, &m, depth + 1);
        subdivide(w, a, &m, c, depth + 1);
    } else {
        sgl_export_vertex m = mix(c, a);
        subdivide(w, a, b, &m, depth + 1);
        subdivide(w, &m, b, c, depth + 1);
    }
}

/* How far the perspective-correct colour at the middle of edge ab is from
 * the plain average a Gouraud patch shows there. */
static double perspective_error(const sgl_export_vertex *a, const sgl_export_vertex *b)
{
    sgl_export_vertex m = mix(a, b);
    double d = 0.0;
    for (int k = 0; k < 4; k++) d = fmax(d, fabs(m.rgba[k] - 0.5 * ((double)a->rgba[k] + b->rgba[k])));
    return d;
}

/* PDF, PS: a smooth triangle as Gouraud patches of the mesh. Cairo (and
 * the formats) interpolate a patch's colours linearly on the page; the
 * rasterizer interpolates them with perspective (3.5.1), so a triangle is
 * halved (edge_to_split) until the two differ by at most the tolerance at
 * every edge's middle, or it is under two pixels (12 halvings at most). */
static void mesh_subdivide(const writer *w, cairo_pattern_t *mesh, const sgl_export_vertex *a,
                           const sgl_export_vertex *b, const sgl_export_vertex *c, int depth)
{
    double eab = perspective_error(a, b), ebc = perspective_error(b, c), eca = perspective_error(c, a);
    if (fmax(eab, fmax(ebc, eca)) <= w->page->tolerance || depth >= 12 || sub_pixel(a, b, c)) {
        const sgl_export_vertex *t[3] = {a, b, c};
        cr_api.mesh_begin_patch(mesh);
        cr_api.mesh_move_to(mesh, px(w, a->x), py(w, a->y));
        cr_api.mesh_line_to(mesh, px(w, b->x), py(w, b->y));
        cr_api.mesh_line_to(mesh, px(w, c->x), py(w, c->y));
        for (unsigned k = 0; k < 3; k++)
            cr_api.mesh_set_corner_color_rgba(mesh, k, t[k]->rgba[0], t[k]->rgba[1], t[k]->rgba[2], t[k]->rgba[3]);
        cr_api.mesh_end_patch(mesh);
        w->st->pieces++;
        return;
    }
    const double d[3] = {eab, ebc, eca};
    int edge = edge_to_split(a, b, c, d, w->page->tolerance);
    if (edge == 0) {
        sgl_export_vertex m = mix(a, b);
        mesh_subdivide(w, mesh, a, &m, c, depth + 1);
        mesh_subdivide(w, mesh, &m, b, c, depth + 1);
    } else if (edge == 1) {
        sgl_export_vertex m = mix(b, c);
        mesh_subdivide(w, mesh, a, b, &m, depth + 1);
        mesh_subdivide(w, mesh, a, &m, c, depth + 1);
    } else {
        sgl_export_vertex m = mix(c, a);
        mesh_subdivide(w, mesh, a, b, &m, depth + 1);
        mesh_subdivide(w, mesh, &m, b, c, depth + 1);
    }
}

static void polygon_path(const writer *w, const sgl_export_vertex *v, int n)
{
    cr_api.move_to(w->cr, px(w, v[0].x), py(w, v[0].y));
    for (int i = 1; i < n; i++) cr_api.line_to(w->cr, px(w, v[i].x), py(w, v[i].y));
    cr_api.close_path(w->cr);
}

static void draw_polygon(const writer *w, const sgl_export_op *op)
{
    const sgl_export_vertex *v = w->page->verts + op->first;
    w->st->polygons++;
    if (!op->smooth) {
        rgba(w, v[0].rgba);
        polygon_path(w, v, op->n);
        fill_sealed(w);
        return;
    }
    w->st->shaded++;
    if (!w->mesh) {
        for (int i = 1; i + 1 < op->n; i++) subdivide(w, &v[0], &v[i], &v[i + 1], 0);
        return;
    }
    cairo_pattern_t *mesh = cr_api.pattern_create_mesh();
    for (int i = 1; i + 1 < op->n; i++) mesh_subdivide(w, mesh, &v[0], &v[i], &v[i + 1], 0);
    cr_api.set_source(w->cr, mesh);
    polygon_path(w, v, op->n);
    fill_sealed(w);
    cr_api.pattern_destroy(mesh);
}

/* Line stipple (spec 3.4.2): bit b of the pattern, each repeated factor
 * times, starting at bit 0; as cairo's on/off dash lengths. */
static int stipple_dashes(GLushort pattern, int factor, double *dash)
{
    int n = 0;
    bool on = true;
    double run = 0.0;
    for (int b = 0; b < 16; b++) {
        bool bit = (pattern >> b) & 1;
        if (bit != on) {
            dash[n++] = run; /* the first "on" run may be empty */
            on = bit;
            run = 0.0;
        }
        run += factor;
    }
    dash[n++] = run;
    if (n % 2) dash[n++] = 0.0; /* the pattern ends "on": an empty gap keeps the period */
    return n;
}

static void draw_line(const writer *w, const sgl_export_op *op)
{
    const sgl_export_vertex *v = w->page->verts + op->first;
    w->st->lines++;
    /* a smooth segment: its colours as a linear gradient along it */
    cairo_pattern_t *gradient = NULL;
    if (memcmp(v[0].rgba, v[1].rgba, sizeof v[0].rgba) != 0) {
        gradient = cr_api.pattern_create_linear(px(w, v[0].x), py(w, v[0].y), px(w, v[1].x), py(w, v[1].y));
        for (int i = 0; i < 2; i++)
            cr_api.pattern_add_color_stop_rgba(gradient, i, v[i].rgba[0], v[i].rgba[1], v[i].rgba[2], v[i].rgba[3]);
        cr_api.set_source(w->cr, gradient);
    } else {
        rgba(w, v[0].rgba);
    }
    cr_api.set_line_width(w->cr, op->width);
    cr_api.set_line_cap(w->cr, CAIRO_LINE_CAP_BUTT);
    double dash[18];
    if (op->stipple != 0xffff) {
        if (op->stipple == 0) { /* no fragment */
            if (gradient) cr_api.pattern_destroy(gradient);
            return;
        }
        cr_api.set_dash(w->cr, dash, stipple_dashes(op->stipple, op->stipple_factor, dash), 0.0);
    }
    cr_api.move_to(w->cr, px(w, v[0].x), py(w, v[0].y));
    cr_api.line_to(w->cr, px(w, v[1].x), py(w, v[1].y));
    cr_api.stroke(w->cr);
    if (op->stipple != 0xffff) cr_api.set_dash(w->cr, NULL, 0, 0.0);
    if (gradient) cr_api.pattern_destroy(gradient);
}

static void draw_point(const writer *w, const sgl_export_op *op)
{
    const sgl_export_vertex *v = w->page->verts + op->first;
    w->st->points++;
    rgba(w, v[0].rgba);
    double r = 0.5 * op->width;
    if (op->smooth) cr_api.arc(w->cr, px(w, v->x), py(w, v->y), r, 0.0, 2.0 * M_PI);
    else cr_api.rectangle(w->cr, px(w, v->x) - r, py(w, v->y) - r, op->width, op->width);
    cr_api.fill(w->cr);
}

/* A pixel rectangle: an embedded image (SVG: a PNG in the file), painted
 * pixel for pixel (nearest filter). cairo's pixels are premultiplied
 * native-endian ARGB words, rows top down. */
static void draw_image(const writer *w, const sgl_export_op *op)
{
    const sgl_export_image *im = op->image;
    cairo_surface_t *s = cr_api.image_surface_create(CAIRO_FORMAT_ARGB32, im->w, im->h);
    if (cr_api.surface_status(s)) {
        cr_api.surface_destroy(s);
        return;
    }
    cr_api.surface_flush(s);
    unsigned char *data = cr_api.image_surface_get_data(s);
    int stride = cr_api.image_surface_get_stride(s);
    for (int j = 0; j < im->h; j++) {
        const unsigned char *src = im->rgba + 4 * (size_t)j * (size_t)im->w;
        uint32_t *dst = (uint32_t *)(data + (size_t)(im->h - 1 - j) * (size_t)stride);
        for (int i = 0; i < im->w; i++) {
            const unsigned char *p = src + 4 * i;
            unsigned a = p[3];
            dst[i] = (uint32_t)a << 24 | (uint32_t)((p[0] * a + 127) / 255) << 16 |
                     (uint32_t)((p[1] * a + 127) / 255) << 8 | (uint32_t)((p[2] * a + 127) / 255);
        }
    }
    cr_api.surface_mark_dirty(s);
    /* the image's top left corner on the page */
    cr_api.set_source_surface(w->cr, s, px(w, im->x), py(w, im->y + im->h));
    cr_api.pattern_set_filter(cr_api.get_source(w->cr), CAIRO_FILTER_NEAREST);
    cr_api.rectangle(w->cr, px(w, im->x), py(w, im->y + im->h), im->w, im->h);
    cr_api.fill(w->cr);
    cr_api.surface_destroy(s);
    w->st->images++;
}

int sgl_export_write(const char *path, const sgl_export_page *page, sgl_export_stats *st, const char **why)
{
    int format = format_of(path);
    if (format < 0) {
        *why = "the file name must end in .svg, .pdf, .ps or .eps";
        return -1;
    }
    pthread_once(&cr_once, load_cairo);
    if (!cr_api.loaded) {
        *why = cr_api.error;
        return -1;
    }
    /* written next to the file, then renamed: a reader never sees half a page */
    size_t len = strlen(path);
    char *tmp = malloc(len + 6);
    if (!tmp) {
        *why = "out of memory";
        return -1;
    }
    memcpy(tmp, path, len);
    memcpy(tmp + len, ".part", 6);
    cairo_surface_t *s;
    if (format == FORMAT_SVG) s = cr_api.svg_surface_create(tmp, page->width, page->height);
    else if (format == FORMAT_PDF) s = cr_api.pdf_surface_create(tmp, page->width, page->height);
    else s = cr_api.ps_surface_create(tmp, page->width, page->height);
    if (format == FORMAT_SVG && cr_api.svg_surface_set_document_unit)
        cr_api.svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
    if (format == FORMAT_EPS) cr_api.ps_surface_set_eps(s, 1);
    cairo_t *cr = cr_api.create(s);
    writer w = {cr, page, format != FORMAT_SVG, st};
    cr_api.set_line_join(cr, CAIRO_LINE_JOIN_BEVEL); /* a sliver's seal (fill_sealed) must not grow a miter spike */
    if (page->cleared) {
        rgba(&w, page->clear);
        cr_api.rectangle(cr, 0, 0, page->width, page->height);
        cr_api.fill(cr);
    }
    for (int i = 0; i < page->nops; i++) {
        const sgl_export_op *op = &page->ops[i];
        if (op->kind == SGL_EXPORT_POLYGON) draw_polygon(&w, op);
        else if (op->kind == SGL_EXPORT_LINE) draw_line(&w, op);
        else if (op->kind == SGL_EXPORT_IMAGE) draw_image(&w, op);
        else draw_point(&w, op);
    }
    int status = cr_api.status(cr);
    cr_api.destroy(cr);
    cr_api.surface_finish(s);
    if (!status) status = cr_api.surface_status(s);
    cr_api.surface_destroy(s);
    int rc = 0;
    if (status) {
        *why = cr_api.status_to_string(status);
        remove(tmp);
        rc = -1;
    } else if (rename(tmp, path) != 0) {
        *why = "cannot rename the finished file into place";
        remove(tmp);
        rc = -1;
    }
    free(tmp);
    return rc;
}
