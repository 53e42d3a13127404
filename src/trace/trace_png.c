/* The traced frame's image as a PNG in memory (PNG 1.2 / RFC 1950-1951):
 * 8-bit RGBA, filter 0, zlib stream of stored (uncompressed) deflate
 * blocks, so the library needs no compressor; tools/softgl-inspect may
 * recompress it. */
#include "trace/trace.h"

#include <stdlib.h>
#include <string.h>

typedef struct out_buf {
    unsigned char *p;
    size_t n;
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

unsigned char *sgl_trace_png_encode(const unsigned char *rgba, int width, int height, size_t *size)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!crc_table[1]) crc_init();
    size_t row = (size_t)width * 4 + 1, raw = row * (size_t)height;
    size_t blocks = raw / 65535 + 1;
    size_t cap = 8 + 25 + 12 + 2 + raw + blocks * 5 + 4 + 12;
    out_buf o = {malloc(cap), 0};
    if (!o.p) return NULL;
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
    uint32_t s1 = 1, s2 = 0;               /* Adler-32 */
    size_t left = raw, pos = 0;
    size_t block_left = 0;
    while (left) {
        if (!block_left) {
            block_left = left < 65535 ? left : 65535;
            o.p[o.n++] = left == block_left ? 1 : 0; /* BFINAL, BTYPE 00 */
            o.p[o.n++] = (unsigned char)block_left, o.p[o.n++] = (unsigned char)(block_left >> 8);
            o.p[o.n++] = (unsigned char)~block_left, o.p[o.n++] = (unsigned char)(~block_left >> 8);
        }
        size_t y = pos / row, x = pos % row;
        unsigned char b = x == 0 ? 0 : rgba[y * (size_t)width * 4 + x - 1];
        o.p[o.n++] = b;
        s1 = (s1 + b) % 65521u;
        s2 = (s2 + s1) % 65521u;
        pos++, left--, block_left--;
    }
    put32(&o, s2 << 16 | s1);
    end_chunk(&o, start);
    begin_chunk(&o, "IEND", &start);
    end_chunk(&o, start);
    *size = o.n;
    return o.p;
}
