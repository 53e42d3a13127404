/* The traced frame's image as a PNG in memory (PNG 1.2; zlib RFC 1950,
 * deflate RFC 1951): 8-bit RGBA, filter 0, one deflate block with the fixed
 * Huffman codes whose only matches are runs at distance 4 (a pixel equal to
 * the one before it), enough for the flat backgrounds of most frames, with
 * no compressor to depend on; tools/softgl-inspect deflates it for real. */
#include "trace/trace.h"

#include <stdlib.h>
#include <string.h>

typedef struct out_buf {
    unsigned char *p;
    size_t n;
    uint64_t bits; /* pending bits of the deflate stream, LSB first */
    int nbits;
} out_buf;
static uint32_t crc_table[256];

static void crc_init(void)
{
    for (uint32_t i = 0; i < 256; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        crc_table[i] = c;
    }
}

static uint32_t crc(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++) c = crc_table[(c ^ p[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

static void put32(out_buf *o, uint32_t v)
{
    o->p[o->n++] = (unsigned char)(v >> 24);
    o->p[o->n++] = (unsigned char)(v >> 16);
    o->p[o->n++] = (unsigned char)(v >> 8);
    o->p[o->n++] = (unsigned char)v;
}

/* A chunk: length, type and data already at o->p + start + 8, then CRC. */
static void end_chunk(out_buf *o, size_t start)
{
    size_t len = o->n - start - 8;
    unsigned char *q = o->p + start;
    q[0] = (unsigned char)(len >> 24), q[1] = (unsigned char)(len >> 16);
    q[2] = (unsigned char)(len >> 8), q[3] = (unsigned char)len;
    put32(o, crc(q + 4, len + 4));
}

static void begin_chunk(out_buf *o, const char *type, size_t *start)
{
    *start = o->n;
    o->n += 4;
    memcpy(o->p + o->n, type, 4);
    o->n += 4;
}

/* Deflate bits (RFC 1951 3.1.1): data elements LSB first, Huffman codes
 * MSB first. */
static void put_bits(out_buf *o, uint32_t v, int n)
{
    o->bits |= (uint64_t)v << o->nbits;
    o->nbits += n;
    while (o->nbits >= 8) {
        o->p[o->n++] = (unsigned char)o->bits;
        o->bits >>= 8;
        o->nbits -= 8;
    }
}

static void put_code(out_buf *o, uint32_t code, int len)
{
    uint32_t r = 0;
    for (int i = 0; i < len; i++) r |= ((code >> i) & 1u) << (len - 1 - i);
    put_bits(o, r, len);
}

/* A literal/length symbol in the fixed code (3.2.6). */
static void put_symbol(out_buf *o, int v)
{
    if (v < 144)
        put_code(o, 0x30u + (uint32_t)v, 8);
    else if (v < 256)
        put_code(o, 0x190u + (uint32_t)(v - 144), 9);
    else if (v < 280)
        put_code(o, (uint32_t)(v - 256), 7);
    else
        put_code(o, 0xc0u + (uint32_t)(v - 280), 8);
}

/* A match of len (3..258) bytes at distance 4 (3.2.5: distance code 3). */
static void put_match(out_buf *o, int len)
{
    static const int base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static const int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    int c = 28;
    while (base[c] > len) c--;
    put_symbol(o, 257 + c);
    if (extra[c]) put_bits(o, (uint32_t)(len - base[c]), extra[c]);
    put_code(o, 3, 5);
}

static void deflate_runs(out_buf *o, const unsigned char *raw, size_t n)
{
    put_bits(o, 1, 1); /* BFINAL */
    put_bits(o, 1, 2); /* BTYPE 01: fixed Huffman codes */
    size_t i = 0;
    while (i < n) {
        size_t len = 0;
        if (i >= 4)
            while (len < 258 && i + len < n && raw[i + len] == raw[i + len - 4]) len++;
        if (len >= 3) {
            put_match(o, (int)len);
            i += len;
        } else {
            put_symbol(o, raw[i++]);
        }
    }
    put_symbol(o, 256);
    if (o->nbits) put_bits(o, 0, 8 - o->nbits);
}

unsigned char *sgl_trace_png_encode(const unsigned char *rgba, int width, int height, size_t *size)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!crc_table[1]) crc_init();
    size_t row = (size_t)width * 4 + 1, raw_size = row * (size_t)height;
    unsigned char *raw = malloc(raw_size ? raw_size : 1);
    /* At most 9 bits a byte, plus the headers. */
    size_t cap = 8 + 25 + 12 + 2 + raw_size + raw_size / 8 + 16 + 4 + 12;
    out_buf o = {malloc(cap), 0, 0, 0};
    if (!o.p || !raw) {
        free(o.p);
        free(raw);
        return NULL;
    }
    for (int y = 0; y < height; y++) {
        raw[(size_t)y * row] = 0; /* filter type None */
        memcpy(raw + (size_t)y * row + 1, rgba + (size_t)y * (size_t)width * 4, (size_t)width * 4);
    }
    memcpy(o.p, signature, 8);
    o.n = 8;
    size_t start;
    begin_chunk(&o, "IHDR", &start);
    put32(&o, (uint32_t)width);
    put32(&o, (uint32_t)height);
    o.p[o.n++] = 8; /* bit depth */
    o.p[o.n++] = 6; /* RGBA */
    o.p[o.n++] = 0, o.p[o.n++] = 0, o.p[o.n++] = 0;
    end_chunk(&o, start);

    begin_chunk(&o, "IDAT", &start);
    o.p[o.n++] = 0x78, o.p[o.n++] = 0x01; /* zlib: deflate, 32K window, check bits */
    deflate_runs(&o, raw, raw_size);
    uint32_t s1 = 1, s2 = 0; /* Adler-32 */
    for (size_t i = 0; i < raw_size; i++) {
        s1 = (s1 + raw[i]) % 65521u;
        s2 = (s2 + s1) % 65521u;
    }
    free(raw);
    put32(&o, s2 << 16 | s1);
    end_chunk(&o, start);
    begin_chunk(&o, "IEND", &start);
    end_chunk(&o, start);
    *size = o.n;
    return o.p;
}
