// Config derivation and selection (GLX 1.4 §3.3.3 table 3.4, §3.4) and the
// glDrawBuffer/glReadBuffer rules, without an X display: the functions
// under test take plain arrays / a bare context.
#include <gtest/gtest.h>

extern "C" {
#include "winsys/glx/glx_internal.h"
#include "api/draw_buffer.h"
#include "state/context.h"
}

namespace {

struct Configs {
    sgl_glx_config c[128];
    int n = 0;
    Configs()
    {
        int bits24[4] = {8, 8, 8, 0}, bits32[4] = {8, 8, 8, 8}, bits16[4] = {5, 6, 5, 0};
        n += sgl_glx_configs_for_visual(c + n, 128 - n, 0x21, TrueColor, 24, 0, SGL_FMT_BGRA8, 32, bits24);
        n += sgl_glx_configs_for_visual(c + n, 128 - n, 0x22, DirectColor, 24, 0, SGL_FMT_BGRA8, 32, bits24);
        n += sgl_glx_configs_for_visual(c + n, 128 - n, 0x40, TrueColor, 32, 0, SGL_FMT_BGRA8, 32, bits32);
        n += sgl_glx_configs_for_visual(c + n, 128 - n, 0x50, TrueColor, 16, 0, SGL_FMT_RGB565, 16, bits16);
        for (int i = 0; i < n; i++) c[i].id = i + 1;
    }
    const sgl_glx_config *choose(std::initializer_list<int> attribs, bool fb, int *count = nullptr)
    {
        std::vector<int> a(attribs);
        a.push_back(None);
        const sgl_glx_config *out[128];
        int k = -1;
        EXPECT_TRUE(sgl_glx_choose(c, n, a.data(), fb, out, &k));
        if (count) *count = k;
        return k > 0 ? out[0] : nullptr;
    }
};

TEST(GlxVisualFormat, TrueColorLayouts)
{
    sgl_pixel_format f;
    int bits[4];
    ASSERT_TRUE(sgl_glx_visual_format(TrueColor, 24, 32, 0xff0000, 0xff00, 0xff, true, &f, bits));
    EXPECT_EQ(f, SGL_FMT_BGRA8);
    EXPECT_EQ(bits[3], 0);
    ASSERT_TRUE(sgl_glx_visual_format(TrueColor, 32, 32, 0xff0000, 0xff00, 0xff, true, &f, bits));
    EXPECT_EQ(bits[3], 8);
    ASSERT_TRUE(sgl_glx_visual_format(TrueColor, 24, 32, 0xff, 0xff00, 0xff0000, true, &f, bits));
    EXPECT_EQ(f, SGL_FMT_RGBA8);
    ASSERT_TRUE(sgl_glx_visual_format(TrueColor, 16, 16, 0xf800, 0x7e0, 0x1f, true, &f, bits));
    EXPECT_EQ(f, SGL_FMT_RGB565);
    EXPECT_EQ(bits[0], 5);
    EXPECT_EQ(bits[1], 6);
    EXPECT_EQ(bits[2], 5);
    ASSERT_TRUE(sgl_glx_visual_format(DirectColor, 24, 24, 0xff0000, 0xff00, 0xff, true, &f, bits));
    EXPECT_EQ(f, SGL_FMT_BGR8);
    // Not renderable: colour-index classes and 15-bit 555.
    EXPECT_FALSE(sgl_glx_visual_format(PseudoColor, 8, 8, 0, 0, 0, true, &f, bits));
    EXPECT_FALSE(sgl_glx_visual_format(TrueColor, 15, 16, 0x7c00, 0x3e0, 0x1f, true, &f, bits));
}

TEST(GlxChoose, ChooseVisualDefaultsToSingleBuffered)
{
    Configs cs;
    const sgl_glx_config *c = cs.choose({GLX_RGBA}, false);
    ASSERT_NE(c, nullptr);
    EXPECT_FALSE(c->double_buffer);
    // Asked-for zero sizes prefer none (GLX 1.2 rules): no depth, no accum,
    // and the smallest colour buffer: the 565 visual.
    EXPECT_EQ(c->depth_bits, 0);
    EXPECT_EQ(c->accum_bits, 0);
    EXPECT_EQ(c->red_bits, 5);
}

TEST(GlxChoose, ChooseVisualLikeGlxgears)
{
    Configs cs;
    const sgl_glx_config *c =
        cs.choose({GLX_RGBA, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1},
                  false);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->double_buffer);
    EXPECT_EQ(c->depth_bits, 32);   // largest depth of at least 1
    EXPECT_EQ(c->red_bits, 8);      // largest red of at least 1
    EXPECT_EQ(c->visual_class, TrueColor);
    EXPECT_EQ(c->caveat, GLX_NONE);
    EXPECT_EQ(c->stencil_bits, 0);  // smallest stencil
}

TEST(GlxChoose, ColorIndexAndStereoMatchNothing)
{
    Configs cs;
    int n = -1;
    EXPECT_EQ(cs.choose({GLX_DOUBLEBUFFER}, false, &n), nullptr);   // no GLX_RGBA: colour index
    EXPECT_EQ(n, 0);
    EXPECT_EQ(cs.choose({GLX_RGBA, GLX_STEREO}, false, &n), nullptr);
    EXPECT_EQ(cs.choose({GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT}, true, &n), nullptr);
    EXPECT_EQ(cs.choose({GLX_STENCIL_SIZE, 16}, true, &n), nullptr);
}

TEST(GlxChoose, DirectColorOnRequest)
{
    Configs cs;
    const sgl_glx_config *c = cs.choose({GLX_RGBA, GLX_X_VISUAL_TYPE, GLX_DIRECT_COLOR, GLX_DOUBLEBUFFER}, false);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->visual_class, DirectColor);
    c = cs.choose({GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8}, false);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->visual_class, TrueColor);  // TrueColor sorts first
}

TEST(GlxChoose, FBConfigSortOrder)
{
    Configs cs;
    int n = 0;
    // Table 3.4 defaults: double buffering "don't care", everything else
    // minimum 0; sorted: caveat, colour sum, buffer size (smaller), single
    // before double, depth larger, stencil smaller.
    const sgl_glx_config *c = cs.choose({GLX_RED_SIZE, 1}, true, &n);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(n, cs.n);
    EXPECT_EQ(c->caveat, GLX_NONE);
    EXPECT_EQ(c->red_bits, 8);
    EXPECT_EQ(c->alpha_bits, 0);  // buffer size 24 before 32
    EXPECT_FALSE(c->double_buffer);
    EXPECT_EQ(c->depth_bits, 32);
    c = cs.choose({GLX_DOUBLEBUFFER, True, GLX_ALPHA_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8}, true, &n);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->depth, 32);
    EXPECT_TRUE(c->double_buffer);
    EXPECT_EQ(c->depth_bits, 24);
    EXPECT_EQ(c->stencil_bits, 8);
    // Accumulation buffers come only as GLX_SLOW_CONFIG and only on request.
    c = cs.choose({GLX_ACCUM_RED_SIZE, 1}, true, &n);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->accum_bits, 16);
    EXPECT_EQ(c->caveat, GLX_SLOW_CONFIG);
    c = cs.choose({GLX_FBCONFIG_ID, 7}, true, &n);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(n, 1);
    EXPECT_EQ(c->id, 7);
}

TEST(GlxChoose, UnknownAttributeIsAnError)
{
    Configs cs;
    int attribs[] = {0x7777, 1, None};
    const sgl_glx_config *out[128];
    int n;
    EXPECT_FALSE(sgl_glx_choose(cs.c, cs.n, attribs, true, out, &n));
}

TEST(GlxConfigAttrib, ReportsBuffers)
{
    Configs cs;
    const sgl_glx_config *c = cs.choose({GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8,
                                         GLX_X_VISUAL_TYPE, GLX_TRUE_COLOR, GLX_ALPHA_SIZE, 0},
                                        true);
    ASSERT_NE(c, nullptr);
    int v;
    ASSERT_TRUE(sgl_glx_config_attrib(c, GLX_BUFFER_SIZE, &v));
    // No colour size asked for: the smallest buffer sorts first (table 3.4
    // priority 3), the 565 visual's 16 bits.
    EXPECT_EQ(v, 16);
    EXPECT_EQ(c->format, SGL_FMT_RGB565);
    ASSERT_TRUE(sgl_glx_config_attrib(c, GLX_DRAWABLE_TYPE, &v));
    EXPECT_EQ(v, GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT);
    ASSERT_TRUE(sgl_glx_config_attrib(c, GLX_RENDER_TYPE, &v));
    EXPECT_EQ(v, GLX_RGBA_BIT);
    ASSERT_TRUE(sgl_glx_config_attrib(c, GLX_VISUAL_ID, &v));
    EXPECT_EQ(v, (int)c->visualid);
    EXPECT_FALSE(sgl_glx_config_attrib(c, 0x7777, &v));
}

// ---- glDrawBuffer / glReadBuffer (GL 2.1 §4.2.1, §4.3.2) ----

struct BufferFixture : ::testing::Test {
    sgl_context *ctx = nullptr;
    sgl_framebuffer fb{};
    uint32_t front[4], back[4];
    void bind(bool db)
    {
        ctx = sgl_context_create();
        ASSERT_NE(ctx, nullptr);
        fb.width = fb.height = 2;
        sgl_colorbuf_init(&fb.color[0], front, 2, 2, 8, SGL_FMT_BGRA8, false);
        if (db) sgl_colorbuf_init(&fb.color[1], back, 2, 2, 8, SGL_FMT_BGRA8, false);
        fb.double_buffered = db;
        sgl_set_current_context(ctx);
        sgl_context_bind_framebuffer(ctx, &fb, &fb);
        sgl_apply_draw_read_buffers(ctx);
    }
    void TearDown() override
    {
        sgl_set_current_context(nullptr);
        sgl_context_destroy(ctx);
    }
};

TEST_F(BufferFixture, DoubleBufferedDefaultsToBack)
{
    bind(true);
    EXPECT_EQ(ctx->fragment.draw_buffer, (GLenum)GL_BACK);
    EXPECT_EQ(fb.draw_index, SGL_FB_BACK);
    EXPECT_EQ(fb.read_index, SGL_FB_BACK);
    glDrawBuffer(GL_FRONT);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(fb.draw_index, SGL_FB_FRONT);
    EXPECT_FALSE(fb.draw_both);
    glDrawBuffer(GL_FRONT_AND_BACK);
    EXPECT_TRUE(fb.draw_both);
    glDrawBuffer(GL_LEFT);
    EXPECT_TRUE(fb.draw_both);
    glDrawBuffer(GL_BACK_LEFT);
    EXPECT_FALSE(fb.draw_both);
    EXPECT_EQ(fb.draw_index, SGL_FB_BACK);
    glReadBuffer(GL_FRONT);
    EXPECT_EQ(fb.read_index, SGL_FB_FRONT);
    EXPECT_EQ(ctx->fragment.read_buffer, (GLenum)GL_FRONT);
}

TEST_F(BufferFixture, SingleBufferedRejectsBack)
{
    bind(false);
    EXPECT_EQ(ctx->fragment.draw_buffer, (GLenum)GL_FRONT);
    glDrawBuffer(GL_BACK);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(ctx->fragment.draw_buffer, (GLenum)GL_FRONT);
    glReadBuffer(GL_BACK_LEFT);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glDrawBuffer(GL_FRONT_AND_BACK);  // reaches the front: allowed
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_FALSE(fb.draw_both);
    glDrawBuffer(GL_NONE);
    EXPECT_EQ(glGetError(), (GLenum)GL_NO_ERROR);
    EXPECT_EQ(ctx->fragment.draw_buffer, (GLenum)GL_NONE);
}

TEST_F(BufferFixture, Errors)
{
    bind(true);
    glDrawBuffer(GL_RGBA);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glDrawBuffer(GL_FRONT_RIGHT);   // a buffer name, but no stereo buffers
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glDrawBuffer(GL_AUX0);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    glReadBuffer(GL_FRONT_AND_BACK);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glReadBuffer(GL_NONE);
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    EXPECT_EQ(glGetError(), (GLenum)GL_INVALID_OPERATION);
    EXPECT_EQ(ctx->fragment.draw_buffer, (GLenum)GL_BACK);
}

}  // namespace
