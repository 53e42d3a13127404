/*
 * softgl GLU — gluScaleImage and gluBuild{1,2,3}DMipmaps / gluBuild{1,2,3}DMipmapLevels
 * (GLU 1.3 specification §3.1 "Image Scaling" and §3.2 "Automatic Mipmapping").
 *
 * Every image is first unpacked, honouring the caller's GL_UNPACK_* pixel-store
 * modes (read back with glGetIntegerv, as GLU only has the public GL API), into
 * an array of doubles: one value per component in the units of the pixel type
 * (the raw integer for integer types, the field value for packed types, the
 * float itself for GL_FLOAT).  Filtering happens in that domain, and results
 * are rounded once when packed again, so a 2x2 box average of unsigned bytes is
 * the correctly rounded mean (sum + 2) / 4.
 *
 * Filters (§3.1 leaves the filter to the implementation; softgl's choice):
 *  - halving a mipmap level: the mean of the 2 (1D), 2x2 (2D) or 2x2x2 (3D)
 *    block; along an axis that is already 1 the block is 1 wide (§3.2: "each
 *    texel in the halved mipmap level is an average of the corresponding four
 *    texels in the larger mipmap level", two texels once one side is 1);
 *  - rescaling (gluScaleImage, non-power-of-two input): separable box filter;
 *    each output texel covers the source interval [x*s, (x+1)*s) (s = in/out),
 *    widened to one source texel about its centre when magnifying, and averages
 *    the source texels weighted by their overlap with it.
 *
 * The levels are uploaded in the caller's format and type, tightly packed: the
 * unpack state is set to alignment 1 / no row length / no skips / no swap for
 * the glTexImage calls and restored afterwards.
 */
#include "glu_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- formats and types (GL 2.1 §3.6.4, tables 3.5, 3.6, 3.8) ---------------------- */

static int format_components(GLenum format)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT:
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
        return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
    }
}

/* A pixel type: element size in bytes, signedness, and for packed types the
 * bit fields of one element (GL 2.1 table 3.8 / figures 3.2-3.4). */
typedef struct {
    int size;          /* bytes per element */
    int is_signed, is_float;
    int nfields;       /* 0: one element per component; else packed fields */
    int shift[4], bits[4];
} pixel_type;

static int set_packed(pixel_type *t, int size, int nfields, const int *sb)
{
    t->size = size;
    t->nfields = nfields;
    for (int i = 0; i < nfields; i++) {
        t->shift[i] = sb[2 * i];
        t->bits[i] = sb[2 * i + 1];
    }
    return 1;
}

static int get_type(GLenum type, pixel_type *t)
{
    memset(t, 0, sizeof *t);
    /* (shift, bits) of each field, first component first */
    static const int f332[] = { 5, 3, 2, 3, 0, 2 }, f233r[] = { 0, 3, 3, 3, 6, 2 };
    static const int f565[] = { 11, 5, 5, 6, 0, 5 }, f565r[] = { 0, 5, 5, 6, 11, 5 };
    static const int f4444[] = { 12, 4, 8, 4, 4, 4, 0, 4 }, f4444r[] = { 0, 4, 4, 4, 8, 4, 12, 4 };
    static const int f5551[] = { 11, 5, 6, 5, 1, 5, 0, 1 }, f1555r[] = { 0, 5, 5, 5, 10, 5, 15, 1 };
    static const int f8888[] = { 24, 8, 16, 8, 8, 8, 0, 8 }, f8888r[] = { 0, 8, 8, 8, 16, 8, 24, 8 };
    static const int f1010102[] = { 22, 10, 12, 10, 2, 10, 0, 2 };
    static const int f2101010r[] = { 0, 10, 10, 10, 20, 10, 30, 2 };
    switch (type) {
    case GL_UNSIGNED_BYTE: t->size = 1; return 1;
    case GL_BYTE: t->size = 1; t->is_signed = 1; return 1;
    case GL_UNSIGNED_SHORT: t->size = 2; return 1;
    case GL_SHORT: t->size = 2; t->is_signed = 1; return 1;
    case GL_UNSIGNED_INT: t->size = 4; return 1;
    case GL_INT: t->size = 4; t->is_signed = 1; return 1;
    case GL_FLOAT: t->size = 4; t->is_float = 1; return 1;
    case GL_UNSIGNED_BYTE_3_3_2: return set_packed(t, 1, 3, f332);
    case GL_UNSIGNED_BYTE_2_3_3_REV: return set_packed(t, 1, 3, f233r);
    case GL_UNSIGNED_SHORT_5_6_5: return set_packed(t, 2, 3, f565);
    case GL_UNSIGNED_SHORT_5_6_5_REV: return set_packed(t, 2, 3, f565r);
    case GL_UNSIGNED_SHORT_4_4_4_4: return set_packed(t, 2, 4, f4444);
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: return set_packed(t, 2, 4, f4444r);
    case GL_UNSIGNED_SHORT_5_5_5_1: return set_packed(t, 2, 4, f5551);
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return set_packed(t, 2, 4, f1555r);
    case GL_UNSIGNED_INT_8_8_8_8: return set_packed(t, 4, 4, f8888);
    case GL_UNSIGNED_INT_8_8_8_8_REV: return set_packed(t, 4, 4, f8888r);
    case GL_UNSIGNED_INT_10_10_10_2: return set_packed(t, 4, 4, f1010102);
    case GL_UNSIGNED_INT_2_10_10_10_REV: return set_packed(t, 4, 4, f2101010r);
    default: return 0;
    }
}

/* GLU 1.3 §3.1/§3.2 errors: GLU_INVALID_ENUM for an unknown format or type,
 * GLU_INVALID_OPERATION for a packed type whose component count does not
 * match the format (3-field types need GL_RGB, 4-field ones GL_RGBA/GL_BGRA;
 * GL 2.1 §3.6.4).  GL_BITMAP is a legal GL type but not supported here. */
static GLint check_format_type(GLenum format, GLenum type, pixel_type *t)
{
    if (!format_components(format) || !get_type(type, t))
        return GLU_INVALID_ENUM;
    if (t->nfields == 3 && format != GL_RGB)
        return GLU_INVALID_OPERATION;
    if (t->nfields == 4 && format != GL_RGBA && format != GL_BGRA)
        return GLU_INVALID_OPERATION;
    return 0;
}

/* ---- images of doubles ------------------------------------------------------------ */

typedef struct {
    int w, h, d, n;    /* size and components per texel */
    double *v;         /* v[((z * h + y) * w + x) * n + c] */
} image;

static int image_alloc(image *im, int w, int h, int d, int n)
{
    im->w = w; im->h = h; im->d = d; im->n = n;
    im->v = malloc((size_t)w * h * d * n * sizeof(double));
    return im->v != NULL;
}

/* Pixel-store modes as GL 2.1 §3.6.1 / §4.3.2 use them. */
typedef struct {
    GLint row_length, skip_rows, skip_pixels, alignment, swap_bytes, image_height, skip_images;
} pixel_store;

static void read_store(int pack, pixel_store *ps)
{
    memset(ps, 0, sizeof *ps);
    if (pack) {
        glGetIntegerv(GL_PACK_ROW_LENGTH, &ps->row_length);
        glGetIntegerv(GL_PACK_SKIP_ROWS, &ps->skip_rows);
        glGetIntegerv(GL_PACK_SKIP_PIXELS, &ps->skip_pixels);
        glGetIntegerv(GL_PACK_ALIGNMENT, &ps->alignment);
        glGetIntegerv(GL_PACK_SWAP_BYTES, &ps->swap_bytes);
    } else {
        glGetIntegerv(GL_UNPACK_ROW_LENGTH, &ps->row_length);
        glGetIntegerv(GL_UNPACK_SKIP_ROWS, &ps->skip_rows);
        glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &ps->skip_pixels);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &ps->alignment);
        glGetIntegerv(GL_UNPACK_SWAP_BYTES, &ps->swap_bytes);
    }
    if (ps->alignment != 1 && ps->alignment != 2 && ps->alignment != 4 && ps->alignment != 8)
        ps->alignment = 4;
    if (ps->row_length < 0) ps->row_length = 0;
    if (ps->skip_rows < 0) ps->skip_rows = 0;
    if (ps->skip_pixels < 0) ps->skip_pixels = 0;
}

static void read_store_3d(pixel_store *ps)
{
    glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &ps->image_height);
    glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &ps->skip_images);
    if (ps->image_height < 0) ps->image_height = 0;
    if (ps->skip_images < 0) ps->skip_images = 0;
}

/* Addressing of GL 2.1 §3.6.4 (eq. 3.13): groups of n elements of size s,
 * rows of l groups padded to the alignment a when s < a. */
typedef struct {
    size_t group, row, slice, start;   /* bytes */
} layout;

static layout get_layout(const pixel_store *ps, const pixel_type *t, int ncomp, int w, int h)
{
    layout L;
    size_t s = (size_t)t->size, n = t->nfields ? 1 : (size_t)ncomp;
    size_t l = ps->row_length > 0 ? (size_t)ps->row_length : (size_t)w;
    size_t a = (size_t)ps->alignment;
    L.group = s * n;
    L.row = s >= a ? s * n * l : a * ((s * n * l + a - 1) / a);
    size_t ih = ps->image_height > 0 ? (size_t)ps->image_height : (size_t)h;
    L.slice = L.row * ih;
    L.start = (size_t)ps->skip_pixels * L.group + (size_t)ps->skip_rows * L.row +
              (size_t)ps->skip_images * L.slice;
    return L;
}

static void swap_element(unsigned char *b, int size)
{
    for (int i = 0; i < size / 2; i++) {
        unsigned char c = b[i];
        b[i] = b[size - 1 - i];
        b[size - 1 - i] = c;
    }
}

static double read_element(const unsigned char *p, const pixel_type *t, int swap)
{
    unsigned char b[4];
    memcpy(b, p, (size_t)t->size);
    if (swap)
        swap_element(b, t->size);
    switch (t->size) {
    case 1: return t->is_signed ? (double)(int8_t)b[0] : (double)b[0];
    case 2: {
        uint16_t u; memcpy(&u, b, 2);
        return t->is_signed ? (double)(int16_t)u : (double)u;
    }
    default: {
        if (t->is_float) { float f; memcpy(&f, b, 4); return f; }
        uint32_t u; memcpy(&u, b, 4);
        return t->is_signed ? (double)(int32_t)u : (double)u;
    }
    }
}

static uint32_t read_packed(const unsigned char *p, const pixel_type *t, int swap)
{
    return (uint32_t)read_element(p, t, swap);
}

static void unpack_image(const void *data, const pixel_type *t, int ncomp, const layout *L,
                         int swap, image *im)
{
    const unsigned char *base = (const unsigned char *)data + L->start;
    double *out = im->v;
    for (int z = 0; z < im->d; z++)
        for (int y = 0; y < im->h; y++) {
            const unsigned char *p = base + (size_t)z * L->slice + (size_t)y * L->row;
            for (int x = 0; x < im->w; x++, p += L->group) {
                if (t->nfields) {
                    uint32_t e = read_packed(p, t, swap);
                    for (int c = 0; c < t->nfields; c++)
                        *out++ = (double)((e >> t->shift[c]) & ((1u << t->bits[c]) - 1u));
                } else {
                    for (int c = 0; c < ncomp; c++)
                        *out++ = read_element(p + (size_t)c * t->size, t, swap);
                }
            }
        }
}

/* Round to the nearest representable value of the type; ties away from zero. */
static double round_clamp(double v, double lo, double hi)
{
    v = v < 0 ? -floor(-v + 0.5) : floor(v + 0.5);
    return v < lo ? lo : v > hi ? hi : v;
}

static void write_element(unsigned char *p, const pixel_type *t, int swap, double v)
{
    unsigned char b[4];
    switch (t->size) {
    case 1:
        if (t->is_signed) { int8_t x = (int8_t)round_clamp(v, -128, 127); memcpy(b, &x, 1); }
        else { uint8_t x = (uint8_t)round_clamp(v, 0, 255); memcpy(b, &x, 1); }
        break;
    case 2:
        if (t->is_signed) { int16_t x = (int16_t)round_clamp(v, -32768, 32767); memcpy(b, &x, 2); }
        else { uint16_t x = (uint16_t)round_clamp(v, 0, 65535); memcpy(b, &x, 2); }
        break;
    default:
        if (t->is_float) { float x = (float)v; memcpy(b, &x, 4); }
        else if (t->is_signed) { int32_t x = (int32_t)round_clamp(v, -2147483648.0, 2147483647.0); memcpy(b, &x, 4); }
        else { uint32_t x = (uint32_t)round_clamp(v, 0, 4294967295.0); memcpy(b, &x, 4); }
        break;
    }
    if (swap)
        swap_element(b, t->size);
    memcpy(p, b, (size_t)t->size);
}

/* Rounds every value to what the type can store, so that each level is
 * computed from the larger level as it was uploaded (§3.2). */
static void quantize(image *im, const pixel_type *t)
{
    size_t count = (size_t)im->w * im->h * im->d * im->n;
    for (size_t i = 0; i < count; i++) {
        double v = im->v[i];
        if (t->is_float) {
            im->v[i] = (float)v;
            continue;
        }
        int c = (int)(i % (size_t)im->n);
        double lo = 0, hi;
        if (t->nfields) {
            hi = ldexp(1.0, t->bits[c]) - 1.0;
        } else if (t->is_signed) {
            hi = ldexp(1.0, 8 * t->size - 1) - 1.0;
            lo = -hi - 1.0;
        } else {
            hi = ldexp(1.0, 8 * t->size) - 1.0;
        }
        im->v[i] = round_clamp(v, lo, hi);
    }
}

static void pack_image(const image *im, const pixel_type *t, const layout *L, int swap, void *data)
{
    unsigned char *base = (unsigned char *)data + L->start;
    const double *in = im->v;
    for (int z = 0; z < im->d; z++)
        for (int y = 0; y < im->h; y++) {
            unsigned char *p = base + (size_t)z * L->slice + (size_t)y * L->row;
            for (int x = 0; x < im->w; x++, p += L->group) {
                if (t->nfields) {
                    uint32_t e = 0;
                    for (int c = 0; c < t->nfields; c++) {
                        uint32_t m = (1u << t->bits[c]) - 1u;
                        e |= ((uint32_t)round_clamp(*in++, 0, m) & m) << t->shift[c];
                    }
                    pixel_type whole = *t;
                    whole.nfields = 0;
                    write_element(p, &whole, swap, (double)e);
                } else {
                    for (int c = 0; c < im->n; c++)
                        write_element(p + (size_t)c * t->size, t, swap, *in++);
                }
            }
        }
}

/* ---- filters -------------------------------------------------------------------- */

/* Halve along every axis longer than 1: the mean of each 2 / 2x2 / 2x2x2 block. */
static int halve(const image *src, image *dst)
{
    int fx = src->w > 1 ? 2 : 1, fy = src->h > 1 ? 2 : 1, fz = src->d > 1 ? 2 : 1;
    if (!image_alloc(dst, src->w / fx, src->h / fy, src->d / fz, src->n))
        return 0;
    int n = src->n;
    double inv = 1.0 / (fx * fy * fz);
    for (int z = 0; z < dst->d; z++)
        for (int y = 0; y < dst->h; y++)
            for (int x = 0; x < dst->w; x++)
                for (int c = 0; c < n; c++) {
                    double s = 0;
                    for (int k = 0; k < fz; k++)
                        for (int j = 0; j < fy; j++)
                            for (int i = 0; i < fx; i++)
                                s += src->v[((((size_t)z * fz + k) * src->h + (size_t)y * fy + j) *
                                             src->w + (size_t)x * fx + i) * n + c];
                    dst->v[(((size_t)z * dst->h + y) * dst->w + x) * n + c] = s * inv;
                }
    return 1;
}

/* Box-resample one axis (0 = x, 1 = y, 2 = z) of src to length m. */
static int scale_axis(const image *src, int axis, int m, image *dst)
{
    int len = axis == 0 ? src->w : axis == 1 ? src->h : src->d;
    if (!image_alloc(dst, axis == 0 ? m : src->w, axis == 1 ? m : src->h,
                     axis == 2 ? m : src->d, src->n))
        return 0;
    if (len == m) {
        memcpy(dst->v, src->v, (size_t)src->w * src->h * src->d * src->n * sizeof(double));
        return 1;
    }
    /* Strides in doubles of the scaled axis and of the rest. */
    size_t n = (size_t)src->n;
    size_t sstride = axis == 0 ? n : axis == 1 ? n * src->w : n * src->w * src->h;
    size_t dstride = axis == 0 ? n : axis == 1 ? n * dst->w : n * dst->w * dst->h;
    size_t inner = axis == 0 ? n : sstride;             /* contiguous block below the axis */
    size_t outer = (size_t)src->w * src->h * src->d * n / ((size_t)len * inner);
    double sc = (double)len / m, half = (sc > 1 ? sc : 1) / 2;
    for (int x = 0; x < m; x++) {
        double c = (x + 0.5) * sc, a = c - half, b = c + half;
        if (a < 0) a = 0;
        if (b > len) b = len;
        int i0 = (int)floor(a), i1 = (int)ceil(b);
        if (i1 > len) i1 = len;
        for (size_t o = 0; o < outer; o++)
            for (size_t q = 0; q < inner; q++) {
                double s = 0, wsum = 0;
                for (int i = i0; i < i1; i++) {
                    double lo = i > a ? i : a, hi = i + 1 < b ? i + 1 : b;
                    if (hi <= lo)
                        continue;
                    s += (hi - lo) * src->v[o * inner * len + (size_t)i * sstride + q];
                    wsum += hi - lo;
                }
                dst->v[o * inner * m + (size_t)x * dstride + q] = wsum > 0 ? s / wsum : 0;
            }
    }
    return 1;
}

static int scale_image(const image *src, int w, int h, int d, image *dst)
{
    image a, b;
    if (!scale_axis(src, 0, w, &a))
        return 0;
    int ok = scale_axis(&a, 1, h, &b);
    free(a.v);
    if (!ok)
        return 0;
    ok = scale_axis(&b, 2, d, dst);
    free(b.v);
    return ok;
}

/* Normalised value of component c of type t (GL 2.1 table 2.9 for integers:
 * unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1)), and back. */
static int component_bits(const pixel_type *t, int c)
{
    return t->nfields ? t->bits[c] : 8 * t->size;
}

static void convert_range(image *im, const pixel_type *from, const pixel_type *to)
{
    size_t count = (size_t)im->w * im->h * im->d;
    for (size_t i = 0; i < count; i++)
        for (int c = 0; c < im->n; c++) {
            double *v = &im->v[i * im->n + c], f = *v;
            if (!from->is_float) {
                double m = ldexp(1.0, component_bits(from, c)) - 1.0;
                f = from->is_signed ? (2.0 * f + 1.0) / m : f / m;
            }
            if (!to->is_float) {
                double m = ldexp(1.0, component_bits(to, c)) - 1.0;
                if (to->is_signed) {
                    f = f < -1 ? -1 : f > 1 ? 1 : f;
                    f = (m * f - 1.0) / 2.0;
                } else {
                    f = f < 0 ? 0 : f > 1 ? 1 : f;
                    f *= m;
                }
            }
            *v = f;
        }
}

/* ---- gluScaleImage (§3.1) ----------------------------------------------------------- */

GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn,
                               const void *dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut,
                               GLvoid *dataOut)
{
    pixel_type tin, tout;
    GLint err;
    if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0)
        return GLU_INVALID_VALUE;
    if ((err = check_format_type(format, typeIn, &tin)) != 0 ||
        (err = check_format_type(format, typeOut, &tout)) != 0)
        return err;
    if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0)
        return 0;
    int n = format_components(format);
    pixel_store up, pk;
    read_store(0, &up);
    read_store(1, &pk);
    image src, dst;
    if (!image_alloc(&src, wIn, hIn, 1, n))
        return GLU_OUT_OF_MEMORY;
    layout Lin = get_layout(&up, &tin, n, wIn, hIn);
    unpack_image(dataIn, &tin, n, &Lin, up.swap_bytes, &src);
    int ok = scale_image(&src, wOut, hOut, 1, &dst);
    free(src.v);
    if (!ok)
        return GLU_OUT_OF_MEMORY;
    /* Converting between types maps the value ranges onto each other (a full
     * unsigned byte is a full unsigned short); same-type scaling stays exact. */
    if (typeIn != typeOut)
        convert_range(&dst, &tin, &tout);
    layout Lout = get_layout(&pk, &tout, n, wOut, hOut);
    pack_image(&dst, &tout, &Lout, pk.swap_bytes, dataOut);
    free(dst.v);
    return 0;
}

/* ---- automatic mipmapping (§3.2) -------------------------------------------------- */

static int floor_log2(int v)
{
    int l = 0;
    while (v > 1) {
        v >>= 1;
        l++;
    }
    return l;
}

/* §3.2: a size that is not a power of two is scaled to the nearest power of
 * two; exactly between two powers it scales up; never beyond max. */
static int nearest_power(int v, int max)
{
    int lo = 1;
    while (lo <= v / 2)
        lo *= 2;
    int p = 2 * v >= 3 * lo ? 2 * lo : lo;
    int m = 1;
    while (m <= max / 2)
        m *= 2;
    return p > m ? m : p;
}

static GLenum proxy_target(int dims, GLenum target)
{
    if (dims == 1)
        return GL_PROXY_TEXTURE_1D;
    if (dims == 3)
        return GL_PROXY_TEXTURE_3D;
    if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
        return GL_PROXY_TEXTURE_CUBE_MAP;
    return GL_PROXY_TEXTURE_2D;
}

static void tex_image(int dims, GLenum target, GLint level, GLint ifmt, int w, int h, int d,
                      GLenum format, GLenum type, const void *pixels)
{
    if (dims == 1)
        glTexImage1D(target, level, ifmt, w, 0, format, type, pixels);
    else if (dims == 2)
        glTexImage2D(target, level, ifmt, w, h, 0, format, type, pixels);
    else
        glTexImage3D(target, level, ifmt, w, h, d, 0, format, type, pixels);
}

/* §3.2: "If the GL version is 1.1 or greater, proxy textures are used to
 * determine if the implementation can fit the requested texture.  If not,
 * the width is continually halved until it fits" — all sides are halved. */
static void fit_proxy(int dims, GLenum target, GLint ifmt, GLenum format, GLenum type,
                      int *w, int *h, int *d)
{
    GLenum proxy = proxy_target(dims, target);
    for (;;) {
        GLint got = 0;
        tex_image(dims, proxy, 0, ifmt, *w, *h, *d, format, type, NULL);
        glGetTexLevelParameteriv(proxy, 0, GL_TEXTURE_WIDTH, &got);
        if (got != 0 || (*w == 1 && *h == 1 && *d == 1))
            return;
        if (*w > 1) *w /= 2;
        if (*h > 1) *h /= 2;
        if (*d > 1) *d /= 2;
    }
}

static const GLenum unpack_names[8] = {
    GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT,
    GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
};

/* Uploads levels userLevel..max of src (the image at userLevel), those from
 * base on, tightly packed in format/type with the unpack state cleared for
 * the calls and restored afterwards. */
static GLint upload_levels(int dims, GLenum target, GLint ifmt, GLenum format, GLenum type,
                           const pixel_type *t, image *src, GLint userLevel, GLint base, GLint max)
{
    int nsave = dims == 3 ? 8 : 6;
    GLint saved[8];
    for (int i = 0; i < nsave; i++)
        glGetIntegerv(unpack_names[i], &saved[i]);
    static const GLint tight[8] = { 0, 0, 0, 1, 0, 0, 0, 0 };
    for (int i = 0; i < nsave; i++)
        glPixelStorei(unpack_names[i], tight[i]);

    pixel_store ps;
    memset(&ps, 0, sizeof ps);
    ps.alignment = 1;
    size_t bytes = (size_t)src->w * src->h * src->d * (t->nfields ? 1 : (size_t)src->n) * t->size;
    unsigned char *buf = malloc(bytes ? bytes : 1);
    GLint err = buf ? 0 : GLU_OUT_OF_MEMORY;
    image cur = *src, next;
    int owned = 0;
    for (GLint level = userLevel; !err && level <= max; level++) {
        quantize(&cur, t);
        if (level >= base) {
            layout L = get_layout(&ps, t, cur.n, cur.w, cur.h);
            pack_image(&cur, t, &L, 0, buf);
            tex_image(dims, target, level, ifmt, cur.w, cur.h, cur.d, format, type, buf);
        }
        if (level == max)
            break;
        if (!halve(&cur, &next)) {
            err = GLU_OUT_OF_MEMORY;
            break;
        }
        if (owned)
            free(cur.v);
        cur = next;
        owned = 1;
    }
    if (owned)
        free(cur.v);
    free(buf);
    for (int i = 0; i < nsave; i++)
        glPixelStorei(unpack_names[i], saved[i]);
    return err;
}

/* Unpacks the caller's w x h x d image with the current unpack modes. */
static GLint unpack_user(int dims, GLenum format, const pixel_type *t, int w, int h, int d,
                         const void *data, image *im)
{
    int n = format_components(format);
    pixel_store ps;
    read_store(0, &ps);
    if (dims == 3)
        read_store_3d(&ps);
    if (!image_alloc(im, w, h, d, n))
        return GLU_OUT_OF_MEMORY;
    layout L = get_layout(&ps, t, n, w, h);
    unpack_image(data, t, n, &L, ps.swap_bytes, im);
    return 0;
}

static GLint build_levels(int dims, GLenum target, GLint ifmt, GLsizei w, GLsizei h, GLsizei d,
                          GLenum format, GLenum type, GLint userLevel, GLint base, GLint max,
                          const void *data)
{
    pixel_type t;
    GLint err;
    if (w < 1 || h < 1 || d < 1)
        return GLU_INVALID_VALUE;
    if ((err = check_format_type(format, type, &t)) != 0)
        return err;
    /* §3.2: GLU_INVALID_VALUE if level > base, base < 0, max < base or max is
     * beyond the highest level the data can produce. */
    int m = w > h ? w : h;
    if (d > m)
        m = d;
    if (userLevel > base || base < 0 || max < base || max > userLevel + floor_log2(m))
        return GLU_INVALID_VALUE;
    image im;
    if ((err = unpack_user(dims, format, &t, w, h, d, data, &im)) != 0)
        return err;
    err = upload_levels(dims, target, ifmt, format, type, &t, &im, userLevel, base, max);
    free(im.v);
    return err;
}

static GLint build_mipmaps(int dims, GLenum target, GLint ifmt, GLsizei w, GLsizei h, GLsizei d,
                           GLenum format, GLenum type, const void *data)
{
    pixel_type t;
    GLint err;
    if (w < 1 || h < 1 || d < 1)
        return GLU_INVALID_VALUE;
    if ((err = check_format_type(format, type, &t)) != 0)
        return err;
    GLint maxsize = 0;
    glGetIntegerv(dims == 3 ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &maxsize);
    if (maxsize < 1)
        maxsize = 1;
    int W = nearest_power(w, maxsize);
    int H = dims >= 2 ? nearest_power(h, maxsize) : 1;
    int D = dims == 3 ? nearest_power(d, maxsize) : 1;
    fit_proxy(dims, target, ifmt, format, type, &W, &H, &D);
    image im, scaled;
    if ((err = unpack_user(dims, format, &t, w, h, d, data, &im)) != 0)
        return err;
    if (W != w || H != h || D != d) {
        int ok = scale_image(&im, W, H, D, &scaled);
        free(im.v);
        if (!ok)
            return GLU_OUT_OF_MEMORY;
        im = scaled;
    }
    int m = W > H ? W : H;
    if (D > m)
        m = D;
    err = upload_levels(dims, target, ifmt, format, type, &t, &im, 0, 0, floor_log2(m));
    free(im.v);
    return err;
}

GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                   GLenum format, GLenum type, const void *data)
{
    return build_mipmaps(1, target, internalFormat, width, 1, 1, format, type, data);
}

GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                   GLsizei height, GLenum format, GLenum type, const void *data)
{
    return build_mipmaps(2, target, internalFormat, width, height, 1, format, type, data);
}

GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                   GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                   const void *data)
{
    return build_mipmaps(3, target, internalFormat, width, height, depth, format, type, data);
}

GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                        GLenum format, GLenum type, GLint level, GLint base,
                                        GLint max, const void *data)
{
    return build_levels(1, target, internalFormat, width, 1, 1, format, type, level, base, max,
                        data);
}

GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                        GLsizei height, GLenum format, GLenum type, GLint level,
                                        GLint base, GLint max, const void *data)
{
    return build_levels(2, target, internalFormat, width, height, 1, format, type, level, base,
                        max, data);
}

GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                        GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                        GLint level, GLint base, GLint max, const void *data)
{
    return build_levels(3, target, internalFormat, width, height, depth, format, type, level,
                        base, max, data);
}
