// Fragment programs in the pipeline (GL 2.1 spec 3.11; raster/shade*.c,
// fragment/fragment_program.c, texture/shader_sample.c) with hand-built IR
// (glsl/ir.h's builder) in a hand-made linked program set as
// ctx->program.executable: triangles in 8x8 blocks cover exactly what fixed
// function covers, inputs are fixed function's interpolation bit for bit,
// gl_FragCoord, discard, derivatives, texture lookups, gl_FragDepth,
// gl_FragData, and lines, points, sprites, bitmaps and pixel rectangles run
// the program too; the per-fragment operations after it are fixed
// function's.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

// geom/'s inline code is C11 (_Static_assert is static_assert in C++)
#define _Static_assert static_assert
extern "C" {
#include "fragment/fragment_program.h"
#include "geom/vertex_program.h"
#include "glsl/ir.h"
#include "glsl/program.h"
#include "state/context.h"
}

#include "offscreen.h"

namespace {

constexpr int W = 64, H = 64;

// A linked program with a fragment stage (and optionally a vertex stage);
// sampler i's unit is uniform word 32 + i.
struct HandProgram {
    sgl_glsl_program p{};
    std::vector<uint32_t> block = std::vector<uint32_t>(64, 0);
    sgl_glsl_sampler samplers[2] = {{32, SGL_GLSL_SAMPLER_2D, SGL_GLSL_STAGE_FRAGMENT},
                                    {33, SGL_GLSL_SAMPLER_2D, SGL_GLSL_STAGE_FRAGMENT}};
    explicit HandProgram(sgl_ir_program *fs, sgl_ir_program *vs = nullptr, int varyings = 0)
    {
        p.refcount = 1;
        p.ir[SGL_GLSL_STAGE_FRAGMENT] = fs;
        p.ir[SGL_GLSL_STAGE_VERTEX] = vs;
        p.block = block.data();
        p.block_words = (uint32_t)block.size();
        p.samplers = samplers;
        p.sampler_count = 2;
        p.user_varying_floats = varyings;
        p.fragment_data_written = 1u << 31;
    }
    ~HandProgram()
    {
        // The stages' executions hold a reference to the program, which
        // does not keep a hand-made one alive: they go first.
        if (sgl_context *c = sgl_current_context()) {
            if (c->program.executable == &p) c->program.executable = nullptr;
            sgl_fs_free(c);
            sgl_vertex_program_free(c);
        }
        sgl_ir_program_free(p.ir[SGL_GLSL_STAGE_FRAGMENT]);
        sgl_ir_program_free(p.ir[SGL_GLSL_STAGE_VERTEX]);
    }
};

sgl_ir_program *finish(sgl_ir_builder *b)
{
    const char *err = nullptr;
    sgl_ir_program *p = sgl_ir_finish(b, &err);
    EXPECT_NE(p, nullptr) << (err ? err : "");
    return p;
}

sgl_ir_reg in(sgl_ir_builder *b, uint32_t slot) { return sgl_ir_input(b, SGL_IR_FLOAT, slot); }
sgl_ir_reg k(sgl_ir_builder *b, float v) { return sgl_ir_const_f(b, v); }
void out(sgl_ir_builder *b, uint32_t slot, sgl_ir_reg v) { sgl_ir_mov(b, sgl_ir_output(b, SGL_IR_FLOAT, slot), v); }
void out4(sgl_ir_builder *b, uint32_t slot, const sgl_ir_reg v[4])
{
    for (uint32_t c = 0; c < 4; c++) out(b, slot + c, v[c]);
}

// gl_FragColor = the four input slots from `slot` (gl_Color, a varying ...).
sgl_ir_program *copy_input(uint32_t slot, uint32_t out_slot = SGL_FS_OUT_COLOR)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    for (uint32_t c = 0; c < 4; c++) out(b, out_slot + c, in(b, slot + c));
    return finish(b);
}

sgl_ir_program *constant_color(float r, float g, float bl, float a)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    const sgl_ir_reg v[4] = {k(b, r), k(b, g), k(b, bl), k(b, a)};
    out4(b, SGL_FS_OUT_COLOR, v);
    return finish(b);
}

uint8_t unorm8(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return (uint8_t)std::nearbyint(v * 255.0f);
}

struct FragmentProgram : ::testing::Test {
    Offscreen canvas{W, H};
    sgl_context *ctx = sgl_current_context();

    void SetUp() override { ASSERT_TRUE(canvas.ok()); }
    void TearDown() override { use(nullptr); }
    void use(HandProgram *hp)
    {
        // The stages' executions hold a reference to the program in use,
        // which does not keep a hand-made program alive: drop them, so that
        // none outlives its program and a new program at the same address
        // is not taken for the old one.
        sgl_fs_free(ctx);
        sgl_vertex_program_free(ctx);
        ctx->program.executable = hp ? &hp->p : nullptr;
    }
    int diff_count(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, int *first = nullptr)
    {
        int n = 0;
        for (size_t i = 0; i < a.size(); i += 4)
            if (std::memcmp(&a[i], &b[i], 4)) {
                if (!n && first) *first = int(i / 4);
                n++;
            }
        return n;
    }
    std::vector<uint8_t> read()
    {
        std::vector<uint8_t> px(size_t(W) * H * 4);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        return px;
    }
    void clear() { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
    static const uint8_t *px(const std::vector<uint8_t> &img, int x, int y) { return &img[(size_t(y) * W + x) * 4]; }
    // The image drawn by `draw` with fixed function and with the program.
    void both(HandProgram &hp, const std::function<void()> &draw, std::vector<uint8_t> &fixed,
              std::vector<uint8_t> &shaded)
    {
        clear();
        draw();
        fixed = read();
        clear();
        use(&hp);
        draw();
        shaded = read();
        use(nullptr);
    }
};

// Smooth triangles of every orientation and size, with shared edges, partly
// outside the window; some sub-pixel thin.
void draw_triangles()
{
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex2f(3.3f, 2.7f);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(40.1f, 9.9f);
    glColor4f(0, 0, 1, 0.25f); glVertex2f(20.5f, 37.25f);
    glColor4f(1, 1, 0, 1); glVertex2f(40.1f, 9.9f);
    glColor4f(0, 1, 1, 1); glVertex2f(70.0f, 50.0f);
    glColor4f(1, 0, 1, 1); glVertex2f(20.5f, 37.25f);
    glColor4f(0.3f, 0.6f, 0.9f, 1); glVertex2f(-5.0f, 60.0f);
    glColor4f(0.9f, 0.6f, 0.3f, 1); glVertex2f(10.0f, 40.0f);
    glColor4f(0.5f, 0.5f, 0.5f, 1); glVertex2f(30.0f, 63.5f);
    glColor4f(1, 1, 1, 1); glVertex2f(50.0f, 2.0f);
    glColor4f(1, 0.5f, 0, 1); glVertex2f(63.0f, 2.6f);
    glColor4f(0, 0.5f, 1, 1); glVertex2f(50.3f, 30.0f);
    glEnd();
}

TEST_F(FragmentProgram, ConstantColourCoversWhatFixedFunctionCovers)
{
    HandProgram hp(constant_color(0.25f, 0.5f, 0.75f, 1.0f));
    std::vector<uint8_t> fixed, shaded;
    both(hp, draw_triangles, fixed, shaded);
    int covered = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *f = px(fixed, x, y), *s = px(shaded, x, y);
            const bool in_fixed = f[0] || f[1] || f[2];
            covered += in_fixed;
            ASSERT_EQ(in_fixed, s[0] || s[1] || s[2]) << x << "," << y;
            if (in_fixed) {
                EXPECT_EQ(s[0], unorm8(0.25f));
                EXPECT_EQ(s[1], unorm8(0.5f));
                EXPECT_EQ(s[2], unorm8(0.75f));
                EXPECT_EQ(s[3], 255);
            }
        }
    EXPECT_GT(covered, 1000);
}

TEST_F(FragmentProgram, ColourInputIsFixedFunctionsInterpolationBitForBit)
{
    HandProgram hp(copy_input(SGL_FS_IN_COLOR));
    std::vector<uint8_t> fixed, shaded;
    both(hp, draw_triangles, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    // Flat shading: the provoking vertex's colour.
    glShadeModel(GL_FLAT);
    both(hp, draw_triangles, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    glShadeModel(GL_SMOOTH);
    // Perspective: a frustum with quads at an angle, two-sided back colours.
    auto persp = [] {
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glLoadIdentity();
        glTranslatef(0, 0, -3);
        glRotatef(60, 1, 0.2f, 0);
        glBegin(GL_QUADS);
        glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.5f, 0);
        glColor3f(0, 1, 0); glVertex3f(1.5f, -1.5f, 0);
        glColor3f(0, 0, 1); glVertex3f(1.5f, 1.5f, 0);
        glColor3f(1, 1, 1); glVertex3f(-1.5f, 1.5f, 0);
        glEnd();
        glPopMatrix();
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    };
    both(hp, persp, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
}

TEST_F(FragmentProgram, FragCoordIsThePixelCentre)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    out(b, SGL_FS_OUT_COLOR + 0, sgl_ir_op2(b, SGL_IR_FMUL, in(b, SGL_FS_IN_FRAG_COORD + 0), k(b, 1.0f / 64)));
    out(b, SGL_FS_OUT_COLOR + 1, sgl_ir_op2(b, SGL_IR_FMUL, in(b, SGL_FS_IN_FRAG_COORD + 1), k(b, 1.0f / 64)));
    out(b, SGL_FS_OUT_COLOR + 2, in(b, SGL_FS_IN_FRAG_COORD + 2));
    out(b, SGL_FS_OUT_COLOR + 3, in(b, SGL_FS_IN_FRAG_COORD + 3));
    HandProgram hp(finish(b));
    use(&hp);
    glBegin(GL_QUADS); // window z 0.25 (ortho -1..1: z = -0.5 -> 0.25), w = 1
    glVertex3f(0, 0, 0.5f);
    glVertex3f(W, 0, 0.5f);
    glVertex3f(W, H, 0.5f);
    glVertex3f(0, H, 0.5f);
    glEnd();
    std::vector<uint8_t> img = read();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = px(img, x, y);
            ASSERT_EQ(p[0], unorm8((float(x) + 0.5f) / 64)) << x << "," << y;
            ASSERT_EQ(p[1], unorm8((float(y) + 0.5f) / 64)) << x << "," << y;
            ASSERT_EQ(p[2], unorm8(0.25f));
            ASSERT_EQ(p[3], 255);
        }
}

TEST_F(FragmentProgram, DiscardDropsFragmentsBeforeTheDepthBuffer)
{
    // discard where floor(x) + floor(y) is odd: a checkerboard
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    sgl_ir_reg s = sgl_ir_op2(b, SGL_IR_FADD, sgl_ir_op1(b, SGL_IR_FFLOOR, in(b, SGL_FS_IN_FRAG_COORD)),
                              sgl_ir_op1(b, SGL_IR_FFLOOR, in(b, SGL_FS_IN_FRAG_COORD + 1)));
    sgl_ir_reg odd = sgl_ir_op2(b, SGL_IR_FGT, sgl_ir_op2(b, SGL_IR_FMOD, s, k(b, 2.0f)), k(b, 0.5f));
    sgl_ir_if(b, odd);
    sgl_ir_discard(b, SGL_IR_NOREG);
    sgl_ir_endif(b);
    const sgl_ir_reg v[4] = {k(b, 1), k(b, 1), k(b, 1), k(b, 1)};
    out4(b, SGL_FS_OUT_COLOR, v);
    HandProgram hp(finish(b));
    glEnable(GL_DEPTH_TEST);
    use(&hp);
    glRectf(0, 0, W, H); // z = 0 -> window 0.5
    use(nullptr);
    // A red rectangle behind (z 0.75): only where the program discarded
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, -0.5f);
    glVertex3f(W, 0, -0.5f);
    glVertex3f(W, H, -0.5f);
    glVertex3f(0, H, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    std::vector<uint8_t> img = read();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = px(img, x, y);
            const bool kept = (x + y) % 2 == 0;
            ASSERT_EQ(p[0], 255) << x << "," << y;
            ASSERT_EQ(p[1], kept ? 255 : 0) << x << "," << y;
        }
}

TEST_F(FragmentProgram, DerivativesAreQuadDifferencesIncludingHelpers)
{
    // r = dFdx(gl_FragCoord.x) / 4, g = dFdy(gl_FragCoord.y) / 2,
    // b = dFdx(gl_Color.r) * 16 on a ramp of 1/64 per pixel
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    out(b, SGL_FS_OUT_COLOR + 0, sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_op1(b, SGL_IR_DDX, in(b, SGL_FS_IN_FRAG_COORD)), k(b, 0.25f)));
    out(b, SGL_FS_OUT_COLOR + 1,
        sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_op1(b, SGL_IR_DDY, in(b, SGL_FS_IN_FRAG_COORD + 1)), k(b, 0.5f)));
    out(b, SGL_FS_OUT_COLOR + 2, sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_op1(b, SGL_IR_DDX, in(b, SGL_FS_IN_COLOR)), k(b, 16.0f)));
    out(b, SGL_FS_OUT_COLOR + 3, k(b, 1.0f));
    HandProgram hp(finish(b));
    use(&hp);
    // a thin sliver: most of its quads have helper lanes
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 0); glVertex2f(0, 10);
    glColor3f(1, 0, 0); glVertex2f(64, 10);
    glColor3f(0.5f, 0, 0); glVertex2f(32, 50);
    glColor3f(0, 0, 0); glVertex2f(0, 0);
    glColor3f(1, 0, 0); glVertex2f(64, 0);
    glColor3f(1, 0, 0); glVertex2f(64, 1.5f);
    glEnd();
    std::vector<uint8_t> img = read();
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = px(img, x, y);
            if (!p[3]) continue;
            n++;
            ASSERT_EQ(p[0], unorm8(0.25f)) << x << "," << y;
            ASSERT_EQ(p[1], unorm8(0.5f)) << x << "," << y;
            ASSERT_NEAR(p[2], 64, 1) << x << "," << y;
        }
    EXPECT_GT(n, 500);
}

// gl_Color of a program alone is fixed function's, through the per-fragment
// operations: alpha test, blending and the colour mask as fixed function.
TEST_F(FragmentProgram, PerFragmentOperationsAreFixedFunctions)
{
    HandProgram hp(copy_input(SGL_FS_IN_COLOR));
    auto draw = [] {
        glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
        glClear(GL_COLOR_BUFFER_BIT);
        glClearColor(0, 0, 0, 0);
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.4f);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
        draw_triangles();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_ALPHA_TEST);
    };
    std::vector<uint8_t> fixed, shaded;
    both(hp, draw, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
}

// A checker texture, 16x16, two colours per texel parity.
GLuint checker_texture(GLenum filter)
{
    std::vector<uint8_t> t(16 * 16 * 4);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            uint8_t *p = &t[size_t(y * 16 + x) * 4];
            p[0] = uint8_t(x * 16);
            p[1] = uint8_t(y * 16);
            p[2] = (x + y) % 2 ? 255 : 0;
            p[3] = uint8_t(128 + x * 8);
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    return tex;
}

// texture2D(s, gl_TexCoord[0].st)
sgl_ir_program *texture_lookup(uint32_t sampler)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    const sgl_ir_reg coord[3] = {in(b, SGL_FS_IN_TEXCOORD0), in(b, SGL_FS_IN_TEXCOORD0 + 1), SGL_IR_NOREG};
    sgl_ir_reg r[4];
    sgl_ir_tex(b, sampler, SGL_IR_TEX_2D, SGL_IR_LOD_IMPLICIT, coord, SGL_IR_NOREG, SGL_IR_NOREG, r);
    out4(b, SGL_FS_OUT_COLOR, r);
    return finish(b);
}

void textured_quads()
{
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0, 0, -2.5f);
    glRotatef(50, 1, 0.3f, 0);
    glBegin(GL_QUADS);
    glTexCoord2f(-0.5f, -0.5f); glVertex3f(-1.5f, -1.5f, 0);
    glTexCoord2f(1.5f, -0.5f); glVertex3f(1.5f, -1.5f, 0);
    glTexCoord2f(1.5f, 1.5f); glVertex3f(1.5f, 1.5f, 0);
    glTexCoord2f(-0.5f, 1.5f); glVertex3f(-1.5f, 1.5f, 0);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

TEST_F(FragmentProgram, TextureLookupIsReplaceTexturingBitForBit)
{
    for (GLenum filter : {GL_NEAREST, GL_LINEAR}) {
        GLuint tex = checker_texture(filter);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        for (GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT}) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
            HandProgram hp(texture_lookup(0));
            std::vector<uint8_t> fixed, shaded;
            auto draw = [] {
                glEnable(GL_TEXTURE_2D);
                textured_quads();
            };
            clear();
            draw();
            fixed = read();
            clear();
            glDisable(GL_TEXTURE_2D); // the program samples the unit's texture whatever the enables say
            use(&hp);
            textured_quads();
            use(nullptr);
            shaded = read();
            int first = -1;
            EXPECT_EQ(0, diff_count(fixed, shaded, &first)) << filter << " " << wrap << " first at " << first % W << ","
                                                             << first / W << ": " << int(fixed[first * 4]) << " "
                                                             << int(shaded[first * 4]) << " / " << int(fixed[first * 4 + 1])
                                                             << " " << int(shaded[first * 4 + 1]) << " / "
                                                             << int(fixed[first * 4 + 2]) << " " << int(shaded[first * 4 + 2]);
        }
        glDeleteTextures(1, &tex);
    }
}

TEST_F(FragmentProgram, TextureLevelOfDetailPerQuad)
{
    // level l of a mipmapped 32x32 texture is one grey (l * 40)
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (int l = 0, s = 32; s >= 1; l++, s /= 2) {
        std::vector<uint8_t> t(size_t(s) * s * 4, uint8_t(l * 40));
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    HandProgram hp(texture_lookup(1));
    hp.block[33] = 2; // sampler 1 reads unit 2
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    use(&hp);
    // 32 texels over 8 pixels: rho 4, level 2; over 32 pixels: level 0
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(1, 0); glVertex2f(8, 0);
    glTexCoord2f(1, 1); glVertex2f(8, 8);
    glTexCoord2f(0, 1); glVertex2f(0, 8);
    glTexCoord2f(0, 0); glVertex2f(16, 16);
    glTexCoord2f(1, 0); glVertex2f(48, 16);
    glTexCoord2f(1, 1); glVertex2f(48, 48);
    glTexCoord2f(0, 1); glVertex2f(16, 48);
    glEnd();
    // a unit without a complete texture reads (0, 0, 0, 1)
    hp.block[33] = 3;
    hp.p.block_generation++;
    glRectf(52, 52, 60, 60);
    std::vector<uint8_t> img = read();
    EXPECT_EQ(px(img, 3, 3)[0], 80);
    EXPECT_EQ(px(img, 30, 30)[0], 0);
    EXPECT_EQ(px(img, 55, 55)[0], 0);
    EXPECT_EQ(px(img, 55, 55)[3], 255);
    glDeleteTextures(1, &tex);
}

TEST_F(FragmentProgram, FragDepthReplacesTheDepth)
{
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    const sgl_ir_reg v[4] = {k(b, 0), k(b, 1), k(b, 0), k(b, 1)};
    out4(b, SGL_FS_OUT_COLOR, v);
    // depth = x / 64: left half nearer than 0.5
    out(b, SGL_FS_OUT_DEPTH, sgl_ir_op2(b, SGL_IR_FMUL, in(b, SGL_FS_IN_FRAG_COORD), k(b, 1.0f / 64)));
    HandProgram hp(finish(b));
    hp.p.fragment_writes_depth = true;
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0, 0);
    glRectf(0, 0, W, H); // window z 0.5
    use(&hp);
    glRectf(0, 0, W, H);
    use(nullptr);
    glDisable(GL_DEPTH_TEST);
    std::vector<uint8_t> img = read();
    for (int x = 0; x < W; x++) {
        const bool nearer = (float(x) + 0.5f) / 64 < 0.5f;
        EXPECT_EQ(px(img, x, 20)[1], nearer ? 255 : 0) << x;
    }
    float z = 0;
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    EXPECT_NEAR(z, 5.5f / 64, 1e-6);
}

TEST_F(FragmentProgram, FragDataGoesToItsDrawBuffer)
{
    GLuint fbo, rb[2];
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glGenRenderbuffersEXT(2, rb);
    for (int i = 0; i < 2; i++) {
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[i]);
        glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, W, H);
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT + i, GL_RENDERBUFFER_EXT, rb[i]);
    }
    ASSERT_EQ(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), (GLenum)GL_FRAMEBUFFER_COMPLETE_EXT);
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0_EXT, GL_COLOR_ATTACHMENT1_EXT};
    glDrawBuffers(2, bufs);
    glClear(GL_COLOR_BUFFER_BIT);
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    const sgl_ir_reg d0[4] = {k(b, 1), k(b, 0), k(b, 0), k(b, 1)}, d1[4] = {k(b, 0), k(b, 0), k(b, 1), k(b, 1)};
    out4(b, SGL_FS_OUT_DATA0, d0);
    out4(b, SGL_FS_OUT_DATA0 + 4, d1);
    HandProgram hp(finish(b));
    hp.p.fragment_data_written = 3;
    use(&hp);
    glRectf(8, 8, 24, 24);
    use(nullptr);
    uint8_t p[4];
    glReadBuffer(GL_COLOR_ATTACHMENT0_EXT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[2], 0);
    glReadBuffer(GL_COLOR_ATTACHMENT1_EXT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[2], 255);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glDeleteFramebuffersEXT(1, &fbo);
    glDeleteRenderbuffersEXT(2, rb);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
}

void draw_lines_and_points()
{
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 3.1f);
    glColor3f(0, 1, 0); glVertex2f(60.2f, 20.7f);
    glColor3f(0, 0, 1); glVertex2f(10.5f, 60.5f);
    glColor3f(1, 1, 0); glVertex2f(14.1f, 22.2f);
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINE_STRIP);
    glColor3f(0, 1, 1); glVertex2f(30, 30);
    glColor3f(1, 0, 1); glVertex2f(50, 58);
    glColor3f(1, 1, 1); glVertex2f(62, 40);
    glEnd();
    glLineWidth(1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x5a5a);
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0); glVertex2f(5, 50);
    glColor3f(0, 0.5f, 1); glVertex2f(40, 44);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glPointSize(5);
    glBegin(GL_POINTS);
    glColor3f(0.5f, 1, 0.5f); glVertex2f(40.5f, 5.5f);
    glColor3f(1, 0.5f, 0.5f); glVertex2f(20, 10);
    glEnd();
    glPointSize(1);
}

TEST_F(FragmentProgram, LinesAndPointsRunTheProgram)
{
    HandProgram hp(copy_input(SGL_FS_IN_COLOR));
    std::vector<uint8_t> fixed, shaded;
    both(hp, draw_lines_and_points, fixed, shaded);
    int lit = 0;
    for (size_t i = 0; i < fixed.size(); i += 4) lit += fixed[i] || fixed[i + 1] || fixed[i + 2];
    EXPECT_GT(lit, 150);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    // antialiased: coverage multiplies the program's alpha
    auto smooth = [] {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_LINE_SMOOTH);
        glEnable(GL_POINT_SMOOTH);
        draw_lines_and_points();
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_BLEND);
    };
    both(hp, smooth, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
}

TEST_F(FragmentProgram, AntialiasedPolygonsRunTheProgram)
{
    HandProgram hp(copy_input(SGL_FS_IN_COLOR));
    auto smooth = [] {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_POLYGON_SMOOTH);
        // one piece each: the data at each pixel's centroid, as fixed function
        draw_triangles();
        glDisable(GL_POLYGON_SMOOTH);
        glDisable(GL_BLEND);
    };
    std::vector<uint8_t> fixed, shaded;
    both(hp, smooth, fixed, shaded);
    int partial = 0;
    for (size_t i = 3; i < fixed.size(); i += 4) partial += fixed[i] > 0 && fixed[i] < 200;
    EXPECT_GT(partial, 50);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    // a quad is one polygon: its diagonal shows no seam (coverage summed);
    // one colour, so the largest part's data equal the mean
    HandProgram white(constant_color(1, 1, 1, 1));
    auto quad = [] {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        glEnable(GL_POLYGON_SMOOTH);
        glBegin(GL_QUADS);
        glColor3f(1, 1, 1);
        glVertex2f(4.3f, 4.6f);
        glVertex2f(50.2f, 8.1f);
        glVertex2f(55.7f, 50.4f);
        glVertex2f(7.9f, 40.3f);
        glEnd();
        glDisable(GL_POLYGON_SMOOTH);
        glDisable(GL_BLEND);
    };
    both(white, quad, fixed, shaded);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
    EXPECT_EQ(px(shaded, 30, 25)[0], 255);
}

TEST_F(FragmentProgram, LineDerivativesFollowTheLine)
{
    // b = dFdx(gl_Color.r) * 32: the colour's change per pixel along x
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    out(b, SGL_FS_OUT_COLOR + 0, k(b, 1));
    out(b, SGL_FS_OUT_COLOR + 2, sgl_ir_op2(b, SGL_IR_FMUL, sgl_ir_op1(b, SGL_IR_DDX, in(b, SGL_FS_IN_COLOR)), k(b, 32.0f)));
    out(b, SGL_FS_OUT_COLOR + 3, k(b, 1));
    HandProgram hp(finish(b));
    use(&hp);
    glBegin(GL_LINES);
    glColor3f(0, 0, 0); glVertex2f(0, 10.5f);
    glColor3f(1, 0, 0); glVertex2f(64, 20.5f);
    glEnd();
    std::vector<uint8_t> img = read();
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 1; x < W - 1; x++)
            if (px(img, x, y)[0]) {
                n++;
                EXPECT_NEAR(px(img, x, y)[2], 128, 1) << x << "," << y;
            }
    EXPECT_GT(n, 50);
}

TEST_F(FragmentProgram, PointSpriteCoordinates)
{
    // r = gl_PointCoord.s, g = gl_PointCoord.t, b = gl_TexCoord[0].s
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    out(b, SGL_FS_OUT_COLOR + 0, in(b, SGL_FS_IN_POINT_COORD));
    out(b, SGL_FS_OUT_COLOR + 1, in(b, SGL_FS_IN_POINT_COORD + 1));
    out(b, SGL_FS_OUT_COLOR + 2, in(b, SGL_FS_IN_TEXCOORD0));
    out(b, SGL_FS_OUT_COLOR + 3, k(b, 1));
    HandProgram hp(finish(b));
    use(&hp);
    glEnable(GL_POINT_SPRITE);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    glPointSize(8);
    glBegin(GL_POINTS);
    glVertex2f(32, 32);
    glEnd();
    glDisable(GL_POINT_SPRITE);
    std::vector<uint8_t> img = read();
    for (int y = 28; y < 36; y++)
        for (int x = 28; x < 36; x++) {
            const float s = 0.5f + (float(x) + 0.5f - 32) / 8, t = 0.5f - (float(y) + 0.5f - 32) / 8;
            EXPECT_EQ(px(img, x, y)[0], unorm8(s)) << x << "," << y;
            EXPECT_EQ(px(img, x, y)[1], unorm8(t)) << x << "," << y;
            EXPECT_EQ(px(img, x, y)[2], unorm8(s)) << x << "," << y;
        }
    EXPECT_EQ(px(img, 27, 32)[3], 0);
}

TEST_F(FragmentProgram, PixelRectanglesAndBitmapsRunTheProgram)
{
    // gl_FragColor = gl_Color.bgra
    sgl_ir_builder *b = sgl_ir_builder_create(SGL_GLSL_STAGE_FRAGMENT);
    const sgl_ir_reg v[4] = {in(b, SGL_FS_IN_COLOR + 2), in(b, SGL_FS_IN_COLOR + 1), in(b, SGL_FS_IN_COLOR),
                             in(b, SGL_FS_IN_COLOR + 3)};
    out4(b, SGL_FS_OUT_COLOR, v);
    HandProgram hp(finish(b));
    use(&hp);
    std::vector<uint8_t> pix(4 * 4 * 4);
    for (int i = 0; i < 16; i++) {
        pix[size_t(i) * 4 + 0] = uint8_t(i * 16);
        pix[size_t(i) * 4 + 1] = 7;
        pix[size_t(i) * 4 + 2] = 200;
        pix[size_t(i) * 4 + 3] = 255;
    }
    glRasterPos2i(10, 10);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pix.data());
    glColor3f(1, 0, 0); // the bitmap's colour: the raster position's
    glRasterPos2i(30, 30);
    const GLubyte bits[2] = {0xA0, 0x40};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(3, 2, 0, 0, 0, 0, bits);
    std::vector<uint8_t> img = read();
    for (int i = 0; i < 16; i++) {
        const uint8_t *p = px(img, 10 + i % 4, 10 + i / 4);
        EXPECT_EQ(p[0], 200);
        EXPECT_EQ(p[1], 7);
        EXPECT_EQ(p[2], uint8_t(i * 16));
    }
    // bitmap rows bottom-up: row 0 = 101, row 1 = 010
    EXPECT_EQ(px(img, 30, 30)[2], 255);
    EXPECT_EQ(px(img, 31, 30)[2], 0);
    EXPECT_EQ(px(img, 32, 30)[2], 255);
    EXPECT_EQ(px(img, 31, 31)[2], 255);
    EXPECT_EQ(px(img, 30, 30)[0], 0);
}

// A vertex program's user varying reaches the fragment program.
TEST_F(FragmentProgram, UserVaryingsAreInterpolated)
{
    // vertex: gl_Position = gl_Vertex (already clip coordinates), user
    // varying 0..3 = gl_Color, gl_FrontColor = 0; fragment: gl_FragColor = varying
    sgl_ir_builder *v = sgl_ir_builder_create(SGL_GLSL_STAGE_VERTEX);
    for (uint32_t c = 0; c < 4; c++) {
        sgl_ir_mov(v, sgl_ir_output(v, SGL_IR_FLOAT, SGL_VARY_POSITION + c), sgl_ir_input(v, SGL_IR_FLOAT, SGL_VS_IN_GENERIC0 + c));
        sgl_ir_mov(v, sgl_ir_output(v, SGL_IR_FLOAT, SGL_VARY_USER0 + c), sgl_ir_input(v, SGL_IR_FLOAT, SGL_VS_IN_COLOR + c));
        sgl_ir_mov(v, sgl_ir_output(v, SGL_IR_FLOAT, SGL_VARY_FRONT_COLOR + c), sgl_ir_const_f(v, 0));
    }
    HandProgram hp(copy_input(SGL_FS_IN_USER0), finish(v), 4);
    HandProgram ff(copy_input(SGL_FS_IN_COLOR));
    auto draw = [] {
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0); glVertex4f(-0.9f, -0.9f, 0, 1);
        glColor3f(0, 1, 0); glVertex4f(0.9f, -0.8f, 0, 1);
        glColor3f(0, 0, 1); glVertex4f(0.1f, 0.9f, 0, 1);
        glEnd();
    };
    // the same triangle with fixed-function vertex processing (identity
    // matrices) and gl_Color
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    use(&ff);
    draw();
    std::vector<uint8_t> fixed = read();
    clear();
    use(&hp);
    draw();
    std::vector<uint8_t> shaded = read();
    int lit = 0;
    for (size_t i = 0; i < fixed.size(); i += 4) lit += fixed[i] || fixed[i + 1] || fixed[i + 2];
    EXPECT_GT(lit, 1000);
    EXPECT_EQ(0, std::memcmp(fixed.data(), shaded.data(), fixed.size()));
}

} // namespace
