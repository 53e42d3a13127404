// gluScaleImage / gluBuild*Mipmaps on the recording GL layer (record.c): the
// uploaded levels against an independent box-filter computation, the pixel
// store modes, sizes (nearest power of two, GL_MAX_TEXTURE_SIZE, proxies) and
// the error returns of GLU 1.3 §3.1-3.2; and, via glu_probe in separate
// processes, against the system's GLU.
#include "probe_util.h"
#include "record.h"

#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

std::vector<uint8_t> pattern(size_t n, unsigned seed = 7)
{
    std::vector<uint8_t> v(n);
    for (auto &b : v) {
        seed = seed * 1103515245u + 12345u;
        b = (uint8_t)(seed >> 16);
    }
    return v;
}

// Component values of a tightly packed level (one per component, in the
// type's own units), decoded without any GLU code.
struct TypeInfo {
    GLenum type;
    int size;            // bytes per element
    bool is_signed, is_float;
    std::vector<std::pair<int, int>> fields;   // packed: (shift, bits)
};

TypeInfo info(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: return {type, 1, false, false, {}};
    case GL_BYTE: return {type, 1, true, false, {}};
    case GL_UNSIGNED_SHORT: return {type, 2, false, false, {}};
    case GL_SHORT: return {type, 2, true, false, {}};
    case GL_UNSIGNED_INT: return {type, 4, false, false, {}};
    case GL_INT: return {type, 4, true, false, {}};
    case GL_FLOAT: return {type, 4, false, true, {}};
    case GL_UNSIGNED_BYTE_3_3_2: return {type, 1, false, false, {{5, 3}, {2, 3}, {0, 2}}};
    case GL_UNSIGNED_SHORT_5_6_5: return {type, 2, false, false, {{11, 5}, {5, 6}, {0, 5}}};
    case GL_UNSIGNED_SHORT_4_4_4_4: return {type, 2, false, false, {{12, 4}, {8, 4}, {4, 4}, {0, 4}}};
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return {type, 2, false, false, {{0, 5}, {5, 5}, {10, 5}, {15, 1}}};
    case GL_UNSIGNED_INT_8_8_8_8: return {type, 4, false, false, {{24, 8}, {16, 8}, {8, 8}, {0, 8}}};
    case GL_UNSIGNED_INT_8_8_8_8_REV: return {type, 4, false, false, {{0, 8}, {8, 8}, {16, 8}, {24, 8}}};
    case GL_UNSIGNED_INT_2_10_10_10_REV: return {type, 4, false, false, {{0, 10}, {10, 10}, {20, 10}, {30, 2}}};
    default: ADD_FAILURE() << "type " << type; return {type, 1, false, false, {}};
    }
}

std::vector<double> decode(const uint8_t *p, size_t bytes, const TypeInfo &t)
{
    std::vector<double> out;
    for (size_t i = 0; i + t.size <= bytes; i += t.size) {
        uint32_t u = 0;
        int32_t s = 0;
        float f = 0;
        if (t.size == 1) { u = p[i]; s = (int8_t)p[i]; }
        if (t.size == 2) { uint16_t x; memcpy(&x, p + i, 2); u = x; s = (int16_t)x; }
        if (t.size == 4) { memcpy(&u, p + i, 4); memcpy(&s, p + i, 4); memcpy(&f, p + i, 4); }
        if (!t.fields.empty()) {
            for (auto [sh, b] : t.fields)
                out.push_back((double)((u >> sh) & ((1u << b) - 1)));
        } else if (t.is_float) {
            out.push_back(f);
        } else {
            out.push_back(t.is_signed ? (double)s : (double)u);
        }
    }
    return out;
}

// The expected next level: each texel the mean of its 2 / 2x2 / 2x2x2 block
// (§3.2), rounded to the nearest integer (halves away from zero).
std::vector<double> box_halve(const std::vector<double> &v, int w, int h, int d, int n, bool is_float)
{
    int fx = w > 1 ? 2 : 1, fy = h > 1 ? 2 : 1, fz = d > 1 ? 2 : 1;
    int W = w / fx, H = h / fy, D = d / fz;
    std::vector<double> out;
    for (int z = 0; z < D; z++)
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < n; c++) {
                    double s = 0;
                    for (int k = 0; k < fz; k++)
                        for (int j = 0; j < fy; j++)
                            for (int i = 0; i < fx; i++)
                                s += v[((((size_t)z * fz + k) * h + y * fy + j) * w + x * fx + i) * n + c];
                    double m = s / (fx * fy * fz);
                    out.push_back(is_float ? (double)(float)m : std::copysign(std::floor(std::fabs(m) + 0.5), m));
                }
    return out;
}

// Checks every recorded level against box_halve of the one before, starting
// from level0 (the values expected at the first level).
void expect_chain(const std::vector<double> &level0, int w, int h, int d, int n, const TypeInfo &t,
                  int first_level = 0)
{
    std::vector<double> want = level0;
    int expected_levels = 1;
    for (int m = std::max(w, std::max(h, d)); m > 1; m /= 2)
        expected_levels++;
    ASSERT_EQ(rec_ntex, (size_t)expected_levels);
    for (size_t l = 0; l < rec_ntex; l++) {
        const rec_teximage &r = rec_tex[l];
        EXPECT_EQ(r.level, first_level + (int)l);
        EXPECT_EQ(r.w, w);
        EXPECT_EQ(r.h, h);
        EXPECT_EQ(r.d, d);
        EXPECT_EQ(r.type, t.type);
        std::vector<double> got = decode(r.pixels, r.size, t);
        ASSERT_EQ(got.size(), want.size()) << "level " << l;
        for (size_t i = 0; i < got.size(); i++)
            ASSERT_EQ(got[i], want[i]) << "level " << l << " value " << i;
        want = box_halve(want, w, h, d, n, t.is_float);
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        d = std::max(1, d / 2);
    }
}

const GLenum kPlainTypes[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                               GL_UNSIGNED_INT, GL_INT, GL_FLOAT };

}  // namespace

TEST(GluMipmap, Build2DLevelsAreBoxFilteredForEveryType)
{
    for (GLenum type : kPlainTypes)
        for (GLenum format : { GL_RGBA, GL_RGB, GL_LUMINANCE_ALPHA, GL_ALPHA }) {
            TypeInfo t = info(type);
            int n = format == GL_RGBA ? 4 : format == GL_RGB ? 3 : format == GL_LUMINANCE_ALPHA ? 2 : 1;
            const int w = 16, h = 4;
            std::vector<uint8_t> img = pattern((size_t)w * h * n * t.size, type + format);
            if (type == GL_FLOAT)
                for (size_t i = 0; i < img.size() / 4; i++) {
                    float f = (float)((i * 37) % 101) / 100.0f;
                    memcpy(&img[4 * i], &f, 4);
                }
            rec_reset();
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, w, h, format, type, img.data()), 0);
            SCOPED_TRACE("type " + std::to_string(type) + " format " + std::to_string(format));
            expect_chain(decode(img.data(), img.size(), t), w, h, 1, n, t);
        }
}

TEST(GluMipmap, PackedTypesAverageEachField)
{
    for (GLenum type : { GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4,
                         GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8_REV,
                         GL_UNSIGNED_INT_2_10_10_10_REV }) {
        TypeInfo t = info(type);
        GLenum format = t.fields.size() == 3 ? GL_RGB : GL_RGBA;
        std::vector<uint8_t> img = pattern((size_t)8 * 8 * t.size, type);
        rec_reset();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 8, 8, format, type, img.data()), 0);
        SCOPED_TRACE("type " + std::to_string(type));
        expect_chain(decode(img.data(), img.size(), t), 8, 8, 1, (int)t.fields.size(), t);
    }
}

TEST(GluMipmap, Build1DAnd3DLevels)
{
    TypeInfo t = info(GL_UNSIGNED_BYTE);
    std::vector<uint8_t> img = pattern(32 * 3);
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 32, GL_RGB, GL_UNSIGNED_BYTE, img.data()), 0);
    expect_chain(decode(img.data(), img.size(), t), 32, 1, 1, 3, t);
    EXPECT_EQ(rec_tex[0].target, (GLenum)GL_TEXTURE_1D);

    std::vector<uint8_t> vol = pattern(8 * 4 * 2 * 2, 3);
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    ASSERT_EQ(gluBuild3DMipmaps(GL_TEXTURE_3D, GL_LUMINANCE_ALPHA, 8, 4, 2, GL_LUMINANCE_ALPHA,
                                GL_UNSIGNED_BYTE, vol.data()), 0);
    expect_chain(decode(vol.data(), vol.size(), t), 8, 4, 2, 2, t);
    EXPECT_EQ(rec_tex[0].target, (GLenum)GL_TEXTURE_3D);
}

TEST(GluMipmap, UnpackModesAreHonouredAndRestored)
{
    // RGB unsigned bytes: an 8x4 sub-image of a 13-pixel-wide buffer, skipping
    // 2 rows and 3 pixels, rows (39 bytes) padded to 8-byte alignment.
    const int w = 8, h = 4, rl = 13, sr = 2, sp = 3, a = 8;
    size_t stride = ((size_t)rl * 3 + a - 1) / a * a;
    std::vector<uint8_t> buf = pattern(stride * (h + sr) + 64, 11), tight;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w * 3; x++)
            tight.push_back(buf[(size_t)(y + sr) * stride + sp * 3 + x]);
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, a);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rl);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, sr);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, sp);
    // The recorder applies the unpack state of each glTexImage call, so a
    // GLU that left the caller's state in effect would record other bytes.
    ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB8, w, h, GL_RGB, GL_UNSIGNED_BYTE, buf.data()), 0);
    TypeInfo t = info(GL_UNSIGNED_BYTE);
    expect_chain(decode(tight.data(), tight.size(), t), w, h, 1, 3, t);
    GLint v;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v); EXPECT_EQ(v, a);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v); EXPECT_EQ(v, rl);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v); EXPECT_EQ(v, sr);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v); EXPECT_EQ(v, sp);

    // GL_UNPACK_SWAP_BYTES on unsigned shorts, default alignment 4.
    std::vector<uint8_t> sh = pattern(4 * 4 * 2, 5), swapped = sh;
    for (size_t i = 0; i < swapped.size(); i += 2)
        std::swap(swapped[i], swapped[i + 1]);
    rec_reset();
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE16, 4, 4, GL_LUMINANCE, GL_UNSIGNED_SHORT,
                                swapped.data()), 0);
    TypeInfo tu = info(GL_UNSIGNED_SHORT);
    expect_chain(decode(sh.data(), sh.size(), tu), 4, 4, 1, 1, tu);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v);
    EXPECT_EQ(v, 1);
}

TEST(GluMipmap, NonPowerOfTwoIsScaledToTheNearestPower)
{
    struct { int w, h, max, W, H; } cases[] = {
        { 6, 5, 1024, 8, 4 },     // 6 is halfway between 4 and 8: scales up (§3.2)
        { 7, 3, 1024, 8, 4 },
        { 5, 1, 1024, 4, 1 },
        { 40, 3, 16, 16, 4 },     // never beyond GL_MAX_TEXTURE_SIZE
        { 1, 100, 1024, 1, 128 },
    };
    for (auto c : cases) {
        // A constant image must stay exactly constant through any box filter.
        std::vector<uint8_t> img((size_t)c.w * c.h * 4);
        for (size_t i = 0; i < img.size(); i++)
            img[i] = (uint8_t)(10 + 40 * (i % 4));
        rec_reset();
        rec_max_texture_size = c.max;
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, c.w, c.h, GL_RGBA, GL_UNSIGNED_BYTE,
                                    img.data()), 0);
        ASSERT_GE(rec_ntex, 1u);
        EXPECT_EQ(rec_tex[0].w, c.W) << c.w << "x" << c.h;
        EXPECT_EQ(rec_tex[0].h, c.H) << c.w << "x" << c.h;
        std::vector<double> lvl0;
        for (int i = 0; i < c.W * c.H; i++)
            for (int k = 0; k < 4; k++)
                lvl0.push_back(10 + 40 * k);
        expect_chain(lvl0, c.W, c.H, 1, 4, info(GL_UNSIGNED_BYTE));
    }
    // 12 is exactly 1.5 * 8: scales up to 16.
    std::vector<uint8_t> ramp = { 0, 10, 20, 30, 40, 50, 60, 71, 80, 90, 100, 110 };
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, 12, GL_LUMINANCE, GL_UNSIGNED_BYTE, ramp.data()), 0);
    EXPECT_EQ(rec_tex[0].w, 16);
}

TEST(GluMipmap, ProxyTextureFailureHalvesTheSize)
{
    std::vector<uint8_t> img(256 * 128 * 4, 77);
    rec_reset();
    rec_proxy_limit = 64;        // GL_MAX_TEXTURE_SIZE says 1024, the proxy disagrees
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 256, 128, GL_RGBA, GL_UNSIGNED_BYTE, img.data()), 0);
    ASSERT_GE(rec_ntex, 1u);
    EXPECT_EQ(rec_tex[0].w, 64);
    EXPECT_EQ(rec_tex[0].h, 32);
    EXPECT_EQ(rec_ntex, 7u);
    EXPECT_EQ(rec_tex[0].pixels[0], 77);
}

TEST(GluMipmap, BuildLevelsUploadsBaseToMax)
{
    std::vector<uint8_t> img = pattern(16 * 16);
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // data is level 2 (16x16); build levels 3..5 only.
    ASSERT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_LUMINANCE, 16, 16, GL_LUMINANCE,
                                     GL_UNSIGNED_BYTE, 2, 3, 5, img.data()), 0);
    ASSERT_EQ(rec_ntex, 3u);
    TypeInfo t = info(GL_UNSIGNED_BYTE);
    std::vector<double> l3 = box_halve(decode(img.data(), img.size(), t), 16, 16, 1, 1, false);
    std::vector<double> l4 = box_halve(l3, 8, 8, 1, 1, false);
    std::vector<double> l5 = box_halve(l4, 4, 4, 1, 1, false);
    const std::vector<double> *want[3] = { &l3, &l4, &l5 };
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(rec_tex[i].level, 3 + i);
        EXPECT_EQ(rec_tex[i].w, 8 >> i);
        EXPECT_EQ(decode(rec_tex[i].pixels, rec_tex[i].size, t), *want[i]) << "level " << 3 + i;
    }
    rec_reset();
    ASSERT_EQ(gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_LUMINANCE, 16, GL_LUMINANCE,
                                     GL_UNSIGNED_BYTE, 0, 0, 4, img.data()), 0);
    EXPECT_EQ(rec_ntex, 5u);
    rec_reset();
    ASSERT_EQ(gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_LUMINANCE, 4, 4, 4, GL_LUMINANCE,
                                     GL_UNSIGNED_BYTE, 0, 1, 1, img.data()), 0);
    ASSERT_EQ(rec_ntex, 1u);
    EXPECT_EQ(rec_tex[0].w, 2);
    EXPECT_EQ(rec_tex[0].d, 2);
}

TEST(GluMipmap, ErrorsAreReportedAndNothingIsUploaded)
{
    uint8_t px[64 * 4] = {};
    rec_reset();
    struct { GLint got, want; const char *what; } cases[] = {
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE, "width 0" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE, "height < 0" },
        { gluBuild1DMipmaps(GL_TEXTURE_1D, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE, "1D width 0" },
        { gluBuild3DMipmaps(GL_TEXTURE_3D, 4, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE, "depth 0" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, 0x1234, GL_UNSIGNED_BYTE, px), GLU_INVALID_ENUM, "format" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, 0x1234, px), GLU_INVALID_ENUM, "type" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px), GLU_INVALID_OPERATION, "565 RGBA" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px), GLU_INVALID_OPERATION, "4444 RGB" },
        { gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE_3_3_2, px), GLU_INVALID_OPERATION, "332 L" },
        { gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 0, 2, px), GLU_INVALID_VALUE, "level > base" },
        { gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, -1, -1, 1, px), GLU_INVALID_VALUE, "base < 0" },
        { gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 2, 1, px), GLU_INVALID_VALUE, "max < base" },
        { gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 4, px), GLU_INVALID_VALUE, "max beyond 1x1" },
        { gluScaleImage(GL_RGBA, -1, 2, GL_UNSIGNED_BYTE, px, 2, 2, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE, "scale w < 0" },
        { gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, px, 2, 2, 0x1234, px), GLU_INVALID_ENUM, "scale type" },
        { gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, px, 2, 2, GL_UNSIGNED_INT_8_8_8_8, px), GLU_INVALID_OPERATION, "scale packed" },
    };
    for (auto &c : cases)
        EXPECT_EQ(c.got, c.want) << c.what;
    // Max exactly at 1x1 is accepted.
    EXPECT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 3, px), 0);
    EXPECT_EQ(rec_ntex, 3u);   // only the valid call uploaded anything
}

TEST(GluScaleImage, BoxFilterTypesAndPackModes)
{
    // 4x2 -> 2x1: each output the mean of a 2x2 block.
    const uint8_t in[8] = { 0, 10, 100, 200, 20, 31, 50, 61 };
    uint8_t out[2] = {};
    rec_reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 2, GL_UNSIGNED_BYTE, in, 2, 1, GL_UNSIGNED_BYTE, out), 0);
    EXPECT_EQ(out[0], 15);    // (0 + 10 + 20 + 31) / 4 = 15.25
    EXPECT_EQ(out[1], 103);   // (100 + 200 + 50 + 61) / 4 = 102.75
    // Same size, different type: the value ranges map onto each other.
    uint16_t wide[8];
    ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 2, GL_UNSIGNED_BYTE, in, 4, 2, GL_UNSIGNED_SHORT, wide), 0);
    for (int i = 0; i < 8; i++)
        EXPECT_EQ(wide[i], in[i] * 257) << i;
    float fl[8];
    ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 2, GL_UNSIGNED_BYTE, in, 4, 2, GL_FLOAT, fl), 0);
    for (int i = 0; i < 8; i++)
        EXPECT_NEAR(fl[i], in[i] / 255.0, 1e-7) << i;
    // Magnifying a constant image keeps it constant; output honours the pack modes.
    const uint8_t rgb[2 * 2 * 3] = { 9, 8, 7, 9, 8, 7, 9, 8, 7, 9, 8, 7 };
    std::vector<uint8_t> big(64 * 8, 0xEE);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    ASSERT_EQ(gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, rgb, 5, 3, GL_UNSIGNED_BYTE, big.data()), 0);
    const size_t stride = 24;   // 7 * 3 = 21 bytes padded to 4
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 7; x++)
            for (int c = 0; c < 3; c++) {
                uint8_t v = big[(size_t)y * stride + x * 3 + c];
                bool inside = y >= 1 && y < 4 && x >= 2 && x < 7;
                EXPECT_EQ(v, inside ? rgb[c] : 0xEE) << x << "," << y << "," << c;
            }
    EXPECT_EQ(big[stride - 1], 0xEE);   // row padding untouched
    // Zero-sized output is a no-op success.
    EXPECT_EQ(gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, rgb, 0, 3, GL_UNSIGNED_BYTE, big.data()), 0);
}

// ---- against the system GLU (each in its own glu_probe process) --------------------

namespace {

struct Level {
    int level;
    std::string size;
    std::vector<double> v;   // normalised to [0, 1] / [-1, 1]
};

std::vector<Level> parse_levels(const std::string &out, int *result)
{
    std::vector<Level> L;
    *result = -12345;
    for (const std::string &line : split_lines(out)) {
        auto words = split_words(line);
        if (words.size() >= 2 && words[0] == "result")
            *result = std::stoi(words[1]);
        if (words.size() < 11 || words[0] != "level")
            continue;
        Level l;
        l.level = std::stoi(words[1]);
        l.size = words[2];
        GLenum type = (GLenum)std::stoul(words[6]);
        std::vector<uint8_t> bytes;
        for (size_t i = 11; i < words.size(); i++)
            bytes.push_back((uint8_t)std::stoi(words[i]));
        TypeInfo t = info(type);
        std::vector<double> raw = decode(bytes.data(), bytes.size(), t);
        for (size_t i = 0; i < raw.size(); i++) {
            int bits = t.fields.empty() ? 8 * t.size : t.fields[i % t.fields.size()].second;
            double m = std::ldexp(1.0, bits) - 1;
            l.v.push_back(t.is_float ? raw[i] : t.is_signed ? (2 * raw[i] + 1) / m : raw[i] / m);
        }
        L.push_back(l);
    }
    return L;
}

}  // namespace

// Power-of-two inputs: the same levels (sizes, level numbers) and values within
// the reference's rounding (it truncates some 2-texel and signed averages, and
// its gluBuild1DMipmaps uploads GL_UNSIGNED_SHORT levels), i.e. a few LSBs of
// the type.  GL_UNSIGNED_SHORT etc. with GL_UNPACK_SWAP_BYTES are not compared:
// level 0 agrees, the reference's smaller levels do not (ours are checked
// against the spec in UnpackModesAreHonouredAndRestored).  GL_INT is not compared: the reference's GL_INT levels wrap around
// (sign flips at the 1x1 level of the probe's random data).
TEST(GluMipmapReference, LevelsAgreeWithSystemGlu)
{
    REQUIRE_SYSTEM_GLU();
    struct { const char *args; double tol; } cases[] = {
        { "2 8 4 1 6408 5121", 1.01 / 255 }, { "2 16 16 1 6407 5121", 1.01 / 255 },
        { "2 4 32 1 6409 5121", 1.01 / 255 }, { "2 8 8 1 6410 5121", 1.01 / 255 },
        { "1 16 1 1 6408 5121", 2.51 / 255 }, { "1 64 1 1 6409 5121", 2.51 / 255 },
        { "3 4 4 2 6408 5121", 1.01 / 255 }, { "3 8 2 4 6409 5121", 1.01 / 255 },
        { "2 8 4 1 6408 5120", 2.01 / 127.5 }, { "2 8 4 1 6408 5123", 2.01 / 65535 },
        { "2 8 4 1 6408 5122", 2.01 / 32767.5 }, { "2 8 4 1 6407 5125", 1e-8 }, { "2 8 4 1 6408 5126", 1e-6 }, { "2 16 2 1 6409 5126", 1e-6 },
        { "2 8 8 1 6407 33635", 1.01 / 31 }, { "2 8 8 1 6408 32819", 1.01 / 15 },
        { "2 8 8 1 6408 33640", 1.01 / 3 }, { "2 8 8 1 6408 32821", 1.01 / 255 },
        { "2 8 4 1 6408 5121 4 12 1 2", 1.01 / 255 }, { "2 8 4 1 6407 5121 4 9 1 2", 1.01 / 255 },
        { "2 8 4 1 6407 5123 2 11 3 1 0", 2.01 / 65535 },
        { "2 8 8 1 6408 5121 1 0 0 0 0 1 1 3", 1.01 / 255 }, { "2 16 4 1 6409 5121 1 0 0 0 0 2 3 4", 1.01 / 255 },
        { "1 16 1 1 6409 5121 1 0 0 0 0 0 2 4", 2.51 / 255 },
    };
    for (auto &c : cases) {
        SCOPED_TRACE(c.args);
        bool ok1, ok2;
        int r1, r2;
        auto mesa = parse_levels(run_probe(SYSTEM_LIBGLU, std::string("mipmap ") + c.args, &ok1), &r1);
        auto ours = parse_levels(run_probe(OUR_LIBGLU, std::string("mipmap ") + c.args, &ok2), &r2);
        ASSERT_TRUE(ok1 && ok2);
        EXPECT_EQ(r1, 0);
        EXPECT_EQ(r2, 0);
        ASSERT_EQ(mesa.size(), ours.size());
        ASSERT_FALSE(ours.empty());
        for (size_t l = 0; l < ours.size(); l++) {
            EXPECT_EQ(mesa[l].level, ours[l].level);
            EXPECT_EQ(mesa[l].size, ours[l].size);
            ASSERT_EQ(mesa[l].v.size(), ours[l].v.size()) << "level " << l;
            double worst = 0;
            for (size_t i = 0; i < ours[l].v.size(); i++)
                worst = std::max(worst, std::fabs(mesa[l].v[i] - ours[l].v[i]));
            EXPECT_LE(worst, c.tol) << "level " << l;
        }
    }
}

// Non-power-of-two inputs: the same level sizes and results.  Values are not
// compared: the rescaling filter is the implementation's choice (§3.1), and on
// the recording layer the reference's rescaled levels are implausible (all
// zero for 13x1 GL_FLOAT, darker halves for 9x4; see docs/GLU.md).  Ours are
// checked against the spec above.
TEST(GluMipmapReference, NonPowerOfTwoSizesAgreeWithSystemGlu)
{
    REQUIRE_SYSTEM_GLU();
    const char *cases[] = { "2 9 4 1 6408 5121", "2 6 5 1 6408 5121", "2 5 7 1 6407 5121",
                            "2 3 3 1 6409 5121", "2 13 1 1 6409 5126", "2 100 60 1 6407 5121",
                            "1 12 1 1 6409 5121", "1 11 1 1 6409 5121" };
    for (const char *args : cases) {
        SCOPED_TRACE(args);
        bool ok1, ok2;
        int r1, r2;
        auto mesa = parse_levels(run_probe(SYSTEM_LIBGLU, std::string("mipmap ") + args, &ok1), &r1);
        auto ours = parse_levels(run_probe(OUR_LIBGLU, std::string("mipmap ") + args, &ok2), &r2);
        ASSERT_TRUE(ok1 && ok2);
        EXPECT_EQ(r1, r2);
        ASSERT_EQ(mesa.size(), ours.size());
        for (size_t l = 0; l < ours.size(); l++)
            EXPECT_EQ(mesa[l].size, ours[l].size) << "level " << l;
        EXPECT_FALSE(ours.empty());
    }
}

// Error returns of both libraries agree.
TEST(GluMipmapReference, ErrorReturnsAgreeWithSystemGlu)
{
    REQUIRE_SYSTEM_GLU();
    const char *cases[] = { "2 0 4 1 6408 5121", "2 4 -1 1 6408 5121", "2 4 4 1 4660 5121",
                            "2 4 4 1 6408 4660", "2 4 4 1 6408 33635", "2 4 4 1 6407 32819",
                            "2 4 4 1 6408 5121 1 0 0 0 0 1 0 2", "2 4 4 1 6408 5121 1 0 0 0 0 0 2 1",
                            "2 4 4 1 6408 5121 1 0 0 0 0 1 1 4", "3 2 2 0 6408 5121" };
    for (const char *args : cases) {
        bool ok1, ok2;
        int r1, r2;
        auto mesa = parse_levels(run_probe(SYSTEM_LIBGLU, std::string("mipmap ") + args, &ok1), &r1);
        auto ours = parse_levels(run_probe(OUR_LIBGLU, std::string("mipmap ") + args, &ok2), &r2);
        ASSERT_TRUE(ok1 && ok2) << args;
        EXPECT_EQ(r1, r2) << args;
        EXPECT_NE(r2, 0) << args;
        EXPECT_TRUE(ours.empty()) << args;
    }
}

// The same-renderer check for mipmaps: glu_render (a separate process
// linked with softgl) draws a mipmapped quad with levels from each GLU and reads
// every level back with glGetTexImage.  Integer types with square images only
// meet 2x2 blocks, where both GLUs round the mean the same way: identical
// images and levels.  GL_FLOAT and GL_UNSIGNED_SHORT_5_6_5 levels differ in the
// last bit (the reference averages in float), so there only the calls' results
// and GL errors must agree.
TEST(GluMipmapReference, MipmappedQuadRendersIdenticallyOnSoftgl)
{
    REQUIRE_SYSTEM_GLU();
    bool ok1, ok2;
    auto run = [](const char *lib, bool *ok) {
        std::string cmd = std::string(GLU_RENDER) + " " + lib + " mipmap";
        FILE *p = popen(cmd.c_str(), "r");
        std::string out;
        char buf[4096];
        size_t n;
        while (p && (n = fread(buf, 1, sizeof buf, p)) > 0)
            out.append(buf, n);
        *ok = p && pclose(p) == 0;
        return split_lines(out);
    };
    auto mesa = run(SYSTEM_LIBGLU, &ok1), ours = run(OUR_LIBGLU, &ok2);
    ASSERT_TRUE(ok1 && ok2);
    ASSERT_EQ(mesa.size(), ours.size());
    ASSERT_GE(ours.size(), 25u);
    int identical = 0;
    for (size_t i = 0; i < ours.size(); i++) {
        auto wm = split_words(mesa[i]), wo = split_words(ours[i]);
        ASSERT_GE(wo.size(), 2u);
        ASSERT_EQ(wm[0], wo[0]);
        if (wo[0].find("/result") != std::string::npos) {
            EXPECT_NE(wo[0].find("/result0/glerror0"), std::string::npos) << wo[0];
        }
        bool exact = wo[0].find("float") == std::string::npos && wo[0].find("565") == std::string::npos;
        if (exact) {
            EXPECT_EQ(mesa[i], ours[i]);
            identical += mesa[i] == ours[i];
        }
    }
    EXPECT_GE(identical, 3 + 7 + 6 + 5);   // 3 images + their levels
}
