/* sgl_scene: render one named scene through the OSMesa API and write the
 * pixels.
 *
 *   sgl_scene <scene> <width> <height> <out-file> [raw|png]
 *   sgl_scene --list
 *
 * The program is linked against libOSMesa.so.8 by soname only, with no
 * rpath/runpath, so the dynamic loader alone decides which implementation
 * runs: LD_LIBRARY_PATH=<softgl build>/lib selects softgl, an unset
 * LD_LIBRARY_PATH selects the system Mesa. The library actually mapped is
 * read back from /proc/self/maps, printed to stderr and stored in the result
 * file so the comparison runner can assert it. */
#define _GNU_SOURCE
#include "scene.h"
#include "sgl_maps.h"
#include "sgl_png.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *name;
    sgl_scene_fn fn;
    int w, h;
    GLenum format, type;
    int depth, stencil;
} scene_entry;

static const scene_entry scenes[] = {
#define SCENE(name, fn, w, h, fmt, type, depth, stencil, tol) \
    { #name, fn, w, h, fmt, type, depth, stencil },
#include "scenes.def"
#undef SCENE
};
static const int nscenes = (int)(sizeof scenes / sizeof scenes[0]);

/* ---- result blobs ---- */
typedef struct {
    sgl_blob_hdr hdr;
    void *data;
} blob;
static blob *blobs;
static int nblobs, capblobs;

void sgl_blob(sgl_env *e, const char *name, int elem, int w, int h, int comps,
              double tol, const void *data, size_t nbytes)
{
    (void)e;
    if (nblobs == capblobs) {
        capblobs = capblobs ? capblobs * 2 : 16;
        blobs = realloc(blobs, (size_t)capblobs * sizeof *blobs);
        if (!blobs)
            abort();
    }
    blob *b = &blobs[nblobs++];
    memset(&b->hdr, 0, sizeof b->hdr);
    snprintf(b->hdr.name, sizeof b->hdr.name, "%s", name);
    b->hdr.elem = (uint32_t)elem;
    b->hdr.w = (uint32_t)w;
    b->hdr.h = (uint32_t)h;
    b->hdr.comps = (uint32_t)comps;
    b->hdr.image = 0;
    b->hdr.tol = tol;
    b->hdr.nbytes = nbytes;
    b->data = malloc(nbytes ? nbytes : 1);
    if (!b->data)
        abort();
    memcpy(b->data, data, nbytes);
}

void sgl_image(sgl_env *e, const char *name, int w, int h, const unsigned char *rgba)
{
    sgl_blob(e, name, SGL_ELEM_U8, w, h, 4, 0.0, rgba, (size_t)w * (size_t)h * 4);
    blobs[nblobs - 1].hdr.image = 1;
}

void sgl_info(sgl_env *e, const char *name, int value)
{
    int32_t v = value;
    sgl_blob(e, name, SGL_ELEM_I32, 1, 1, 1, 0.0, &v, sizeof v);
}

void sgl_check_error(sgl_env *e, const char *name)
{
    sgl_info(e, name, (int)glGetError());
}

/* ---- the application buffer ---- */
static int bytes_per_pixel(GLenum format, GLenum type)
{
    int comps = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    switch (type) {
    case GL_UNSIGNED_SHORT_5_6_5: return 2;
    case GL_UNSIGNED_SHORT: return comps * 2;
    case GL_FLOAT: return comps * 4;
    default: return comps;
    }
}

static unsigned char to_u8(float f)
{
    if (!(f > 0.0f))
        return 0;
    if (f >= 1.0f)
        return 255;
    return (unsigned char)lrintf(f * 255.0f);
}

/* Convert the OSMesa buffer into RGBA8, row 0 = bottom. The conversion is the
 * harness's own and identical on both sides; channel order mistakes in an
 * implementation's format handling therefore show up as colour differences. */
static void buffer_to_rgba8(const sgl_env *e, unsigned char *out)
{
    const int bpp = bytes_per_pixel(e->format, e->type);
    const int rowpix = e->row_length > 0 ? e->row_length : e->w;
    for (int y = 0; y < e->h; y++) {
        int srow = e->y_up ? y : e->h - 1 - y;
        const unsigned char *src = (const unsigned char *)e->buf + (size_t)srow * (size_t)rowpix * (size_t)bpp;
        unsigned char *dst = out + (size_t)y * (size_t)e->w * 4;
        for (int x = 0; x < e->w; x++, src += bpp, dst += 4) {
            unsigned char c[4] = { 0, 0, 0, 255 };
            if (e->type == GL_UNSIGNED_SHORT_5_6_5) {
                uint16_t v;
                memcpy(&v, src, 2);
                unsigned r = v >> 11, g = (v >> 5) & 63, b = v & 31;
                c[0] = (unsigned char)((r << 3) | (r >> 2));
                c[1] = (unsigned char)((g << 2) | (g >> 4));
                c[2] = (unsigned char)((b << 3) | (b >> 2));
            } else if (e->type == GL_FLOAT) {
                float f[4] = { 0, 0, 0, 1 };
                memcpy(f, src, (size_t)bpp);
                for (int i = 0; i < 4; i++)
                    c[i] = to_u8(f[i]);
            } else if (e->type == GL_UNSIGNED_SHORT) {
                uint16_t s[4] = { 0, 0, 0, 65535 };
                memcpy(s, src, (size_t)bpp);
                for (int i = 0; i < 4; i++)
                    c[i] = (unsigned char)((s[i] + 128u) / 257u);
            } else {
                switch (e->format) {
                case OSMESA_RGBA: c[0] = src[0]; c[1] = src[1]; c[2] = src[2]; c[3] = src[3]; break;
                case OSMESA_BGRA: c[0] = src[2]; c[1] = src[1]; c[2] = src[0]; c[3] = src[3]; break;
                case OSMESA_ARGB: c[0] = src[1]; c[1] = src[2]; c[2] = src[3]; c[3] = src[0]; break;
                case OSMESA_RGB: c[0] = src[0]; c[1] = src[1]; c[2] = src[2]; break;
                case OSMESA_BGR: c[0] = src[2]; c[1] = src[1]; c[2] = src[0]; break;
                default: break;
                }
            }
            memcpy(dst, c, 4);
        }
    }
}

static uint64_t fnv1a(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

static int write_raw(const char *path, const char *lib)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    uint32_t n = (uint32_t)nblobs;
    char libbuf[SGL_LIB_PATH_MAX];
    memset(libbuf, 0, sizeof libbuf);
    snprintf(libbuf, sizeof libbuf, "%s", lib);
    fwrite(SGL_FILE_MAGIC, 1, 8, f);
    fwrite(&n, sizeof n, 1, f);
    fwrite(libbuf, 1, sizeof libbuf, f);
    for (int i = 0; i < nblobs; i++) {
        fwrite(&blobs[i].hdr, sizeof blobs[i].hdr, 1, f);
        fwrite(blobs[i].data, 1, (size_t)blobs[i].hdr.nbytes, f);
    }
    return fclose(f) == 0 ? 0 : -1;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: sgl_scene <scene> <width> <height> <out-file> [raw|png]\n"
            "       sgl_scene --list    (name width height per line)\n"
            "width/height 0 = the scene's default size\n");
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--list") == 0) {
        for (int i = 0; i < nscenes; i++)
            printf("%s %d %d\n", scenes[i].name, scenes[i].w, scenes[i].h);
        return 0;
    }
    if (argc < 5 || argc > 6) {
        usage();
        return 2;
    }
    const scene_entry *sc = NULL;
    for (int i = 0; i < nscenes; i++)
        if (strcmp(scenes[i].name, argv[1]) == 0)
            sc = &scenes[i];
    if (!sc) {
        fprintf(stderr, "sgl_scene: unknown scene '%s' (try --list)\n", argv[1]);
        return 2;
    }
    const int png = argc == 6 && strcmp(argv[5], "png") == 0;
    if (argc == 6 && !png && strcmp(argv[5], "raw") != 0) {
        usage();
        return 2;
    }

    sgl_env e;
    memset(&e, 0, sizeof e);
    e.w = atoi(argv[2]) > 0 ? atoi(argv[2]) : sc->w;
    e.h = atoi(argv[3]) > 0 ? atoi(argv[3]) : sc->h;
    e.format = sc->format;
    e.type = sc->type;
    e.y_up = 1;
    e.rng.s = fnv1a(sc->name);

    char lib[SGL_LIB_PATH_MAX];
    int nlibs = sgl_mapped_osmesa(lib, sizeof lib);
    fprintf(stderr, "sgl_scene: libOSMesa mapped: %s (%d implementation%s)\n",
            nlibs ? lib : "(none)", nlibs, nlibs == 1 ? "" : "s");

    /* Generous buffer: scenes may raise OSMESA_ROW_LENGTH up to 2*width. */
    const int bpp = bytes_per_pixel(e.format, e.type);
    const size_t bufsize = (size_t)e.w * 2 * (size_t)e.h * (size_t)bpp;
    e.buf = malloc(bufsize);
    if (!e.buf)
        return 3;
    memset(e.buf, 0x5A, bufsize);

    OSMesaContext ctx = OSMesaCreateContextExt(e.format, sc->depth, sc->stencil, 0, NULL);
    sgl_info(&e, "create_context_ok", ctx != NULL);
    if (ctx) {
        e.made_current = OSMesaMakeCurrent(ctx, e.buf, e.type, e.w, e.h) ? 1 : 0;
        if (!e.made_current && e.format == OSMESA_BGR && e.type == GL_UNSIGNED_BYTE) {
            /* Mesa 22 refuses OSMESA_BGR, which issue 2 asks softgl for: the
             * reference image then comes from OSMESA_RGB, converted by
             * buffer_to_rgba8 like every format, so BGR output is compared
             * against the same picture. */
            fprintf(stderr, "sgl_scene: OSMESA_BGR refused, reference rendered as OSMESA_RGB\n");
            OSMesaDestroyContext(ctx);
            e.format = OSMESA_RGB;
            ctx = OSMesaCreateContextExt(e.format, sc->depth, sc->stencil, 0, NULL);
            e.made_current = ctx && OSMesaMakeCurrent(ctx, e.buf, e.type, e.w, e.h) ? 1 : 0;
        }
        sgl_info(&e, "make_current_ok", e.made_current);
    }
    if (ctx && e.made_current) {
        GLint bits;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        /* Implementations may give more depth bits than asked; Mesa gives 24
         * for a 32-bit request, softgl 32. Compared: at least the request
         * (up to 24 bits), and none when none was asked for. */
        fprintf(stderr, "sgl_scene: %d depth bits for %d requested\n", bits, sc->depth);
        sgl_info(&e, "depth_bits_enough",
                 sc->depth == 0 ? bits == 0 : bits >= (sc->depth < 24 ? sc->depth : 24));
        glGetIntegerv(GL_STENCIL_BITS, &bits);
        sgl_info(&e, "stencil_bits", bits);
        sgl_check_error(&e, "error_after_make_current");

        sc->fn(&e);
        glFinish();
        sgl_check_error(&e, "error_at_end");

        unsigned char *rgba = malloc((size_t)e.w * (size_t)e.h * 4);
        if (!rgba)
            return 3;
        buffer_to_rgba8(&e, rgba);
        sgl_image(&e, "color", e.w, e.h, rgba);
        if (png && sgl_png_write_rgba_bottom_up(argv[4], e.w, e.h, rgba) != 0) {
            fprintf(stderr, "sgl_scene: cannot write %s\n", argv[4]);
            return 3;
        }
        free(rgba);
    } else if (png) {
        fprintf(stderr, "sgl_scene: context creation or make-current failed, no image\n");
        return 4;
    }
    if (!png && write_raw(argv[4], lib) != 0) {
        fprintf(stderr, "sgl_scene: cannot write %s\n", argv[4]);
        return 3;
    }
    if (ctx)
        OSMesaDestroyContext(ctx);
    free(e.buf);
    return 0;
}
