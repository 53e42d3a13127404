// Compressed textures (GL 1.3 ARB_texture_compression, GL 2.1 spec 3.8.3,
// 6.1.3-6.1.4; EXT_texture_compression_s3tc): generic formats stored
// uncompressed, S3TC block decoding, the compressed-image commands and
// queries, their errors, and compression of uncompressed data given for an
// S3TC format.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
extern "C" {
#include "state/context.h"
#include "texture/texture.h"
}

namespace {
class TexComp : public ::testing::Test {
protected:
    sgl_context *ctx = nullptr;
    void SetUp() override
    {
        ctx = sgl_context_create();
        sgl_set_current_context(ctx);
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    void TearDown() override { sgl_context_destroy(ctx); }
    GLenum err() { return glGetError(); }
    GLint level_param(GLenum pname, GLint level = 0, GLenum target = GL_TEXTURE_2D)
    {
        GLint v = -12345;
        glGetTexLevelParameteriv(target, level, pname, &v);
        return v;
    }
    // The decoded RGBA8 texels of level 0 (w x h).
    std::vector<unsigned char> texels(int w, int h)
    {
        std::vector<unsigned char> px((size_t)w * h * 4);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        return px;
    }
};

// A DXT1 colour block: endpoints c0, c1 (5:6:5) and 16 2-bit indices.
void color_block(uint16_t c0, uint16_t c1, const int idx[16], unsigned char *b)
{
    b[0] = (unsigned char)c0;
    b[1] = (unsigned char)(c0 >> 8);
    b[2] = (unsigned char)c1;
    b[3] = (unsigned char)(c1 >> 8);
    uint32_t bits = 0;
    for (int i = 0; i < 16; i++) bits |= (uint32_t)idx[i] << (2 * i);
    for (int k = 0; k < 4; k++) b[4 + k] = (unsigned char)(bits >> (8 * k));
}

const int kIdx[16] = {0, 1, 2, 3, 0, 1, 2, 3, 3, 2, 1, 0, 0, 0, 0, 0};
const uint16_t kRed = 0xF800, kBlue = 0x001F;
} // namespace

TEST_F(TexComp, GenericRgbAndRgbaBecomeS3tc)
{
    // As llvmpipe: 2D (and cube face) images without a border of the two
    // generic colour formats are stored as DXT1 / DXT5 (3.8.1 allows either).
    std::vector<unsigned char> px(10 * 10 * 4, 200); // room for the 10x10 bordered image below
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED), GL_TRUE);
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT), GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE), 32);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT), GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
    std::vector<unsigned char> blocks(64);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, blocks.data());
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    // With a border, or 1D/3D: uncompressed.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED), GL_FALSE);
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA); // the base format it is stored in
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED, 0, GL_TEXTURE_1D), GL_FALSE);
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT, 0, GL_TEXTURE_1D), GL_RGB);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexComp, GenericFormatsAreStoredUncompressed)
{
    static const GLenum generic[] = {GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
                                     GL_COMPRESSED_INTENSITY};
    static const GLenum base[] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY};
    int k = 0;
    const unsigned char px[16] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
    for (GLenum f : generic) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)f, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        EXPECT_EQ(err(), (GLenum)GL_NO_ERROR) << std::hex << f;
        EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED), GL_FALSE);
        // 3.8.1: reported as the (uncompressed) format it is stored in.
        EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT), (GLint)base[k++]);
        level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION) << "not a compressed image";
        unsigned char blocks[64];
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, blocks);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
        // 3.8.3: generic formats are not accepted by glCompressedTexImage.
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 4, 4, 0, 8, blocks);
        EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    }
    // The texels are kept (table 3.21 expansion of the base format).
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_LUMINANCE_ALPHA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    auto t = texels(2, 2);
    EXPECT_EQ(t[4], 50);
    EXPECT_EQ(t[7], 80);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_LUMINANCE, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexComp, FormatListAndHint)
{
    // DXT1 RGBA is not "general-purpose" (1-bit alpha): not listed, as in Mesa.
    GLint n = -1;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    ASSERT_EQ(n, 3);
    GLint f[4] = {0, 0, 0, -1};
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, f);
    EXPECT_EQ(f[0], GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
    EXPECT_EQ(f[1], GL_COMPRESSED_RGBA_S3TC_DXT3_EXT);
    EXPECT_EQ(f[2], GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
    EXPECT_EQ(f[3], -1);
    GLint h = -1;
    glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &h);
    EXPECT_EQ(h, GL_DONT_CARE);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &h);
    EXPECT_EQ(h, GL_NICEST);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexComp, Dxt1FourAndThreeColourBlocks)
{
    unsigned char b[8];
    color_block(kRed, kBlue, kIdx, b);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    ASSERT_EQ(err(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED), GL_TRUE);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE), 8);
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT), GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
    auto t = texels(4, 4);
    // c0 > c1: four colours, the 1/3 and 2/3 points truncated.
    const unsigned char want[4][4] = {{255, 0, 0, 255}, {0, 0, 255, 255}, {170, 0, 85, 255}, {85, 0, 170, 255}};
    for (int i = 0; i < 16; i++)
        for (int k = 0; k < 4; k++) EXPECT_EQ(t[4 * i + k], want[kIdx[i]][k]) << i << "," << k;
    // c0 <= c1: three colours and black; RGBA DXT1 makes index 3 transparent.
    color_block(kBlue, kRed, kIdx, b);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    t = texels(4, 4);
    EXPECT_EQ(t[4 * 2 + 0], 127); // (255 + 0) / 2 truncated
    EXPECT_EQ(t[4 * 2 + 2], 127);
    EXPECT_EQ(t[4 * 3 + 0], 0);
    EXPECT_EQ(t[4 * 3 + 3], 255); // opaque black for the RGB format
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    t = texels(4, 4);
    EXPECT_EQ(t[4 * 3 + 3], 0);
    EXPECT_EQ(t[4 * 2 + 3], 255);
    // The blocks come back as given.
    unsigned char back[8];
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
    EXPECT_EQ(std::memcmp(back, b, 8), 0);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}

TEST_F(TexComp, Dxt3AndDxt5Alpha)
{
    unsigned char b[16];
    // DXT3: explicit 4-bit alphas (texel i = 15 - i), widened by replication;
    // its colour block is read in four-colour mode even with c0 <= c1.
    for (int i = 0; i < 8; i++) b[i] = (unsigned char)((15 - 2 * i) | (14 - 2 * i) << 4);
    color_block(kBlue, kRed, kIdx, b + 8);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 4, 4, 0, 16, b);
    ASSERT_EQ(err(), (GLenum)GL_NO_ERROR);
    auto t = texels(4, 4);
    for (int i = 0; i < 16; i++) EXPECT_EQ(t[4 * i + 3], (15 - i) * 17) << i;
    EXPECT_EQ(t[4 * 2 + 0], 85);  // (2 * 0 + 255) / 3: index 2 of the four-colour ramp
    EXPECT_EQ(t[4 * 3 + 3], 12 * 17);
    EXPECT_EQ(t[4 * 3 + 0], 170); // not black: no three-colour mode
    // DXT5, a0 > a1: eight values; codes 0..7 on texels 0..7.
    b[0] = 255;
    b[1] = 0;
    uint64_t bits = 0;
    for (int i = 0; i < 16; i++) bits |= (uint64_t)(i & 7) << (3 * i);
    for (int k = 0; k < 6; k++) b[2 + k] = (unsigned char)(bits >> (8 * k));
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 0, 16, b);
    t = texels(4, 4);
    const int ramp8[8] = {255, 0, 218, 182, 145, 109, 72, 36};
    for (int i = 0; i < 8; i++) EXPECT_EQ(t[4 * i + 3], ramp8[i]) << i;
    // a0 <= a1: six values plus 0 and 255.
    b[0] = 0;
    b[1] = 255;
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 0, 16, b);
    t = texels(4, 4);
    const int ramp6[8] = {0, 255, 51, 102, 153, 204, 0, 255};
    for (int i = 0; i < 8; i++) EXPECT_EQ(t[4 * i + 3], ramp6[i]) << i;
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE), 16);
}

TEST_F(TexComp, CompressedErrorsChangeNothing)
{
    unsigned char b[32] = {0};
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 7, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE); // imageSize is not 8
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION); // S3TC: no border
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    EXPECT_EQ(level_param(GL_TEXTURE_WIDTH), 0);
    glTexImage2D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    // Sub-images: the same format, whole blocks, the right size.
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, b);
    ASSERT_EQ(err(), (GLenum)GL_NO_ERROR);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE); // outside the image
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    unsigned char px[4 * 16] = {0};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    glGetCompressedTexImage(GL_TEXTURE_2D, 1, b); // no level 1
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION);
    glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_ENUM);
    glGetCompressedTexImage(GL_TEXTURE_2D, -1, b);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE);
}

TEST_F(TexComp, ProxyAndCubeFaces)
{
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 64, 64, 0, 16 * 16 * 16,
                           nullptr);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(level_param(GL_TEXTURE_WIDTH, 0, GL_PROXY_TEXTURE_2D), 64);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED, 0, GL_PROXY_TEXTURE_2D), GL_TRUE);
    level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE, 0, GL_PROXY_TEXTURE_2D);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_OPERATION); // 6.1.3: not for proxies
    GLuint c;
    glGenTextures(1, &c);
    glBindTexture(GL_TEXTURE_CUBE_MAP, c);
    unsigned char b[8];
    color_block(kRed, kBlue, kIdx, b);
    for (GLenum f = GL_TEXTURE_CUBE_MAP_POSITIVE_X; f <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; f++)
        glCompressedTexImage2D(f, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, b);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED, 0, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y), GL_TRUE);
    unsigned char back[8] = {0};
    glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, back);
    EXPECT_EQ(std::memcmp(back, b, 8), 0);
    glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 4, 0, 16, nullptr);
    EXPECT_EQ(err(), (GLenum)GL_INVALID_VALUE); // faces are square
}

TEST_F(TexComp, SubImageReplacesBlocks)
{
    std::vector<unsigned char> blocks(4 * 8, 0); // 8x8 DXT1, all black
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, blocks.data());
    unsigned char b[8];
    color_block(kRed, kBlue, kIdx, b);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, b);
    ASSERT_EQ(err(), (GLenum)GL_NO_ERROR);
    std::vector<unsigned char> back(32);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back.data());
    EXPECT_EQ(std::memcmp(back.data() + 24, b, 8), 0); // block (1, 1) is the fourth
    EXPECT_EQ(back[0], 0);
    auto t = texels(8, 8);
    EXPECT_EQ(t[4 * (4 * 8 + 4)], 255); // texel (4, 4): index 0, red
    EXPECT_EQ(t[4 * (4 * 8 + 5) + 2], 255); // texel (5, 4): blue
    EXPECT_EQ(t[4 * (3 * 8 + 4)], 0);   // outside the block: still black
}

TEST_F(TexComp, UncompressedDataIsCompressed)
{
    // Flat colours that 5:6:5 holds exactly come back exactly.
    std::vector<unsigned char> px(8 * 8 * 4);
    for (int i = 0; i < 64; i++) {
        bool left = (i % 8) < 4;
        px[4 * i + 0] = left ? 255 : 0;
        px[4 * i + 1] = 0;
        px[4 * i + 2] = left ? 0 : 255;
        px[4 * i + 3] = (i / 8) < 4 ? 255 : 0;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    ASSERT_EQ(err(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED), GL_TRUE);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE), 32);
    auto t = texels(8, 8);
    for (int i = 0; i < 64; i++) {
        bool opaque = (i / 8) < 4;
        EXPECT_EQ(t[4 * i + 3], opaque ? 255 : 0) << i;
        if (opaque) {
            EXPECT_EQ(t[4 * i + 0], px[4 * i + 0]) << i;
            EXPECT_EQ(t[4 * i + 2], px[4 * i + 2]) << i;
        }
    }
    // The blocks glGetCompressedTexImage returns decode to those texels.
    std::vector<unsigned char> blocks(32);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, blocks.data());
    unsigned char dec[16][4];
    sgl_s3tc_decode_block(GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, blocks.data() + 8, dec); // block (1, 0)
    EXPECT_EQ(dec[0][2], 255);
    EXPECT_EQ(dec[0][0], 0);
    // A DXT5 alpha gradient stays within the eight-value ramp's error.
    for (int i = 0; i < 16; i++) {
        px[4 * i] = px[4 * i + 1] = px[4 * i + 2] = 128;
        px[4 * i + 3] = (unsigned char)(i * 17);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    t = texels(4, 4);
    for (int i = 0; i < 16; i++) EXPECT_NEAR(t[4 * i + 3], i * 17, 19) << i;
    // Sub-images of whole blocks are compressed into place.
    const unsigned char green[4 * 16] = {0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                         0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                         0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255,
                                         0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, green);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
    t = texels(4, 4);
    EXPECT_EQ(t[1], 255);
    EXPECT_EQ(t[3], 255);
}

TEST_F(TexComp, GeneratedMipmapsAreCompressed)
{
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    std::vector<unsigned char> px(8 * 8 * 4, 255);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    EXPECT_EQ(level_param(GL_TEXTURE_WIDTH, 3), 1);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED, 2), GL_TRUE);
    EXPECT_EQ(level_param(GL_TEXTURE_COMPRESSED_IMAGE_SIZE, 2), 8); // a 2x2 level is one block
    EXPECT_EQ(level_param(GL_TEXTURE_INTERNAL_FORMAT, 1), GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
    // Sampling reads the decoded texels.
    glEnable(GL_TEXTURE_2D);
    sgl_frag_batch *b = &ctx->frag_batch;
    b->n = 1;
    for (int k = 0; k < 4; k++) b->color[0][k] = 1.0f;
    b->tex[0][0][0] = b->tex[0][0][1] = 0.5f;
    b->tex[0][0][2] = 0;
    b->tex[0][0][3] = 1;
    for (int k = 0; k < 8; k++) b->tex_deriv[0][0][k] = 0;
    ASSERT_EQ(sgl_texture_active_units(ctx), 1u);
    sgl_texture_shade(ctx, b, 1u);
    EXPECT_FLOAT_EQ(b->color[0][0], 1.0f);
    EXPECT_EQ(err(), (GLenum)GL_NO_ERROR);
}
