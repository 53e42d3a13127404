// EGL configs and eglChooseConfig's matching (EGL 1.5 table 3.4) and
// sorting (§3.4.1.2), without a display: the functions under test take
// plain arrays (src/winsys/egl/egl_config.c).
#include <gtest/gtest.h>

#include <vector>

extern "C" {
#include "winsys/egl/egl_internal.h"
}

namespace {

struct Configs {
    sgl_egl_config c[32];
    int n = 0;
    explicit Configs(bool x11 = false)
    {
        static sgl_glx_config g[128];
        int ng = 0;
        if (x11) {
            // An Xvfb-like screen: a depth-24 and a depth-32 TrueColor visual.
            int bits24[4] = {8, 8, 8, 0}, bits32[4] = {8, 8, 8, 8};
            ng += sgl_glx_configs_for_visual(g + ng, 128 - ng, 0x21, TrueColor, 24, 0, SGL_FMT_BGRA8, 32, bits24);
            ng += sgl_glx_configs_for_visual(g + ng, 128 - ng, 0x40, TrueColor, 32, 0, SGL_FMT_BGRA8, 32, bits32);
        }
        n = sgl_egl_configs_build(c, 32, x11 ? g : nullptr, ng);
    }
    std::vector<const sgl_egl_config *> choose(std::vector<EGLint> attribs, EGLint expect = EGL_SUCCESS)
    {
        attribs.push_back(EGL_NONE);
        const sgl_egl_config *out[32];
        int k = -1;
        EXPECT_EQ(sgl_egl_choose(c, n, attribs.data(), -1, out, 32, &k), expect);
        if (expect != EGL_SUCCESS) return {};
        return std::vector<const sgl_egl_config *>(out, out + k);
    }
};

EGLint attr(const sgl_egl_config *c, EGLint a)
{
    EGLint v = -12345;
    EXPECT_TRUE(sgl_egl_config_attrib(c, a, &v)) << std::hex << a;
    return v;
}

TEST(EglConfigs, HeadlessConfigsArePbufferOnly)
{
    Configs cs;
    // 12 single-sample configs, then the same 12 with 4 samples.
    ASSERT_EQ(cs.n, 24);
    for (int i = 0; i < cs.n; i++) {
        EXPECT_EQ(attr(&cs.c[i], EGL_CONFIG_ID), i + 1);
        EXPECT_EQ(attr(&cs.c[i], EGL_SAMPLE_BUFFERS), i < 12 ? 0 : 1);
        EXPECT_EQ(attr(&cs.c[i], EGL_SAMPLES), i < 12 ? 0 : 4);
        EXPECT_EQ(attr(&cs.c[i], EGL_SURFACE_TYPE), EGL_PBUFFER_BIT);
        EXPECT_EQ(attr(&cs.c[i], EGL_RENDERABLE_TYPE), EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT);
        EXPECT_EQ(attr(&cs.c[i], EGL_CONFORMANT), EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT);
        EXPECT_EQ(attr(&cs.c[i], EGL_NATIVE_VISUAL_ID), 0);
        EXPECT_EQ(attr(&cs.c[i], EGL_NATIVE_VISUAL_TYPE), EGL_NONE);
        EXPECT_EQ(attr(&cs.c[i], EGL_BUFFER_SIZE), attr(&cs.c[i], EGL_RED_SIZE) + attr(&cs.c[i], EGL_GREEN_SIZE) +
                                                      attr(&cs.c[i], EGL_BLUE_SIZE) + attr(&cs.c[i], EGL_ALPHA_SIZE));
    }
    EGLint v;
    EXPECT_FALSE(sgl_egl_config_attrib(&cs.c[0], EGL_MATCH_NATIVE_PIXMAP, &v)); // choose-only
    EXPECT_FALSE(sgl_egl_config_attrib(&cs.c[0], 0x1234, &v));
}

TEST(EglConfigs, X11ConfigsHaveVisualsForWindowLayouts)
{
    Configs cs(true);
    int windows = 0;
    for (int i = 0; i < cs.n; i++) {
        const sgl_egl_config *c = &cs.c[i];
        if (attr(c, EGL_SURFACE_TYPE) & EGL_WINDOW_BIT) {
            windows++;
            EXPECT_EQ(attr(c, EGL_NATIVE_VISUAL_ID), c->alpha ? 0x40 : 0x21);
            EXPECT_EQ(attr(c, EGL_NATIVE_VISUAL_TYPE), TrueColor);
            EXPECT_TRUE(c->glx_double.double_buffer);
            EXPECT_FALSE(c->glx_single.double_buffer);
            EXPECT_EQ(c->glx_double.depth_bits, c->depth);
            EXPECT_EQ(c->glx_double.stencil_bits, c->stencil);
        } else {
            // No 565 visual on this screen: those stay pbuffer-only.
            EXPECT_EQ(attr(c, EGL_RED_SIZE), 5);
            EXPECT_EQ(attr(c, EGL_NATIVE_VISUAL_ID), 0);
        }
    }
    EXPECT_EQ(windows, 16); // 8 layouts with visuals, each without and with samples
}

TEST(EglChoose, DefaultRenderableTypeIsOpenGLESWhichEveryConfigHas)
{
    Configs cs;
    // Table 3.4: EGL_RENDERABLE_TYPE defaults to EGL_OPENGL_ES_BIT (every
    // config has OpenGL ES 1.1), and EGL_SURFACE_TYPE to EGL_WINDOW_BIT
    // (none headless).
    EXPECT_TRUE(cs.choose({}).empty());
    EXPECT_EQ(cs.choose({EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).size(), 24u);
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT}).empty()); // no windows headless
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).size(), 24u);
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).size(),
              24u);
    // OpenGL ES 2.0 on every config; no OpenGL ES 3, no OpenVG.
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).size(), 24u);
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT_KHR, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).empty());
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENVG_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT}).empty());
}

TEST(EglChoose, SortsSmallestSufficientFirst)
{
    Configs cs;
    // No colour asked for: §3.4.1.2 rule 3 counts nothing, rule 4 puts the
    // smallest buffer first (565), then fewer samples (rules 5, 6), then
    // smaller depth, then stencil.
    auto all = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT});
    ASSERT_EQ(all.size(), 24u);
    EXPECT_EQ(all[0]->red, 5);
    EXPECT_EQ(all[0]->depth, 0);
    EXPECT_EQ(all[0]->samples, 0);
    EXPECT_EQ(all[1]->depth, 16);
    EXPECT_EQ(all[3]->stencil, 8);
    EXPECT_EQ(all[4]->red, 5);
    EXPECT_EQ(all[4]->samples, 4);
    EXPECT_EQ(all[4]->depth, 0);
    EXPECT_EQ(all[8]->alpha, 0);
    EXPECT_EQ(all[8]->red, 8);
    EXPECT_EQ(all[8]->samples, 0);
    EXPECT_EQ(all[23]->alpha, 8);
    EXPECT_EQ(all[23]->stencil, 8);
    EXPECT_EQ(all[23]->samples, 4);
    for (size_t i = 1; i < all.size(); i++) {
        int bi = all[i]->red + all[i]->green + all[i]->blue + all[i]->alpha;
        int bp = all[i - 1]->red + all[i - 1]->green + all[i - 1]->blue + all[i - 1]->alpha;
        EXPECT_GE(bi, bp);
    }
}

TEST(EglChoose, MoreRequestedColourBitsFirst)
{
    Configs cs;
    // Asking for alpha counts alpha: 8888 configs beat nothing else, and
    // among configs with the same requested sum the smaller buffer wins.
    auto a = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_ALPHA_SIZE, 1});
    ASSERT_EQ(a.size(), 8u);
    for (auto *c : a) EXPECT_EQ(c->alpha, 8);
    auto r = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 1});
    ASSERT_EQ(r.size(), 24u);
    // Red counted: 8-bit red (8888 configs, 24-bit buffer first) before 5-bit.
    EXPECT_EQ(r[0]->red, 8);
    EXPECT_EQ(r[0]->alpha, 0);
    EXPECT_EQ(r[8]->alpha, 8);
    EXPECT_EQ(r[16]->red, 5);
    EXPECT_EQ(r[23]->red, 5);
    // EGL_DONT_CARE is not counted.
    auto d = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, EGL_DONT_CARE});
    EXPECT_EQ(d[0]->red, 5);
}

TEST(EglChoose, AtLeastExactAndMask)
{
    Configs cs(true);
    auto depth = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 17});
    ASSERT_FALSE(depth.empty());
    for (auto *c : depth) EXPECT_EQ(c->depth, 24);
    auto stencil = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_STENCIL_SIZE, 1});
    ASSERT_EQ(stencil.size(), 4u); // windows: XRGB and ARGB with 24/8, without and with samples
    auto win = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_WINDOW_BIT | EGL_PBUFFER_BIT});
    EXPECT_EQ(win.size(), 16u);
    auto ms = cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SAMPLE_BUFFERS, 1});
    EXPECT_EQ(ms.size(), 8u);
    for (auto *c : ms) EXPECT_EQ(c->samples, 4);
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SAMPLES, 5}).empty());
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_LEVEL, 1}).empty());
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_CONFIG_CAVEAT, EGL_SLOW_CONFIG}).empty());
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_CONFIG_CAVEAT, EGL_NONE}).size(), 16u);
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NATIVE_VISUAL_TYPE, TrueColor}).size(), 16u);
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_BIND_TO_TEXTURE_RGB, EGL_TRUE}).empty());
    // Ignored attributes (table 3.4): any value, even absurd ones, matches.
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NATIVE_VISUAL_ID, 0x7777,
                         EGL_MAX_PBUFFER_WIDTH, 1 << 30}).size(), 16u);
    // Transparent values count only with a transparent type.
    EXPECT_EQ(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_TRANSPARENT_RED_VALUE, 7}).size(), 16u);
    EXPECT_TRUE(cs.choose({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_TRANSPARENT_TYPE, EGL_TRANSPARENT_RGB}).empty());
}

TEST(EglChoose, ConfigIdOverridesEverythingElse)
{
    Configs cs;
    // "If EGL_CONFIG_ID is specified, it is the only attribute considered":
    // even the default EGL_RENDERABLE_TYPE and EGL_SURFACE_TYPE are not.
    auto c = cs.choose({EGL_CONFIG_ID, 7, EGL_RED_SIZE, 100, EGL_SURFACE_TYPE, EGL_WINDOW_BIT});
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0]->id, 7);
    EXPECT_TRUE(cs.choose({EGL_CONFIG_ID, 99}).empty());
}

TEST(EglChoose, BadAttributesAndValues)
{
    Configs cs;
    cs.choose({0x1234, 1}, EGL_BAD_ATTRIBUTE);
    cs.choose({EGL_WIDTH, 1}, EGL_BAD_ATTRIBUTE);            // a surface attribute, not a config one
    cs.choose({EGL_LEVEL, EGL_DONT_CARE}, EGL_BAD_ATTRIBUTE); // the one exception to EGL_DONT_CARE
    cs.choose({EGL_COLOR_BUFFER_TYPE, 0x1234}, EGL_BAD_ATTRIBUTE);
    cs.choose({EGL_CONFIG_CAVEAT, 0x1234}, EGL_BAD_ATTRIBUTE);
    cs.choose({EGL_NATIVE_RENDERABLE, 2}, EGL_BAD_ATTRIBUTE);
    cs.choose({EGL_RED_SIZE, -2}, EGL_BAD_ATTRIBUTE); // -1 is EGL_DONT_CARE
    cs.choose({EGL_TRANSPARENT_TYPE, EGL_WINDOW_BIT}, EGL_BAD_ATTRIBUTE);
    // EGL_DONT_CARE is fine elsewhere.
    EXPECT_EQ(cs.choose({EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE, EGL_DONT_CARE}).size(), 24u);
}

TEST(EglChoose, CountOnlyAndCapacity)
{
    Configs cs;
    std::vector<EGLint> a = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    int k = 0;
    EXPECT_EQ(sgl_egl_choose(cs.c, cs.n, a.data(), -1, nullptr, 0, &k), EGL_SUCCESS);
    EXPECT_EQ(k, 24);
    const sgl_egl_config *out[3];
    EXPECT_EQ(sgl_egl_choose(cs.c, cs.n, a.data(), -1, out, 3, &k), EGL_SUCCESS);
    EXPECT_EQ(k, 3);
    EXPECT_EQ(out[0]->red, 5);
}

TEST(EglChoose, MatchNativePixmapUsesThePixmapDepth)
{
    Configs cs(true);
    std::vector<EGLint> a = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PIXMAP_BIT,
                             EGL_MATCH_NATIVE_PIXMAP, 0x1000, EGL_NONE};
    const sgl_egl_config *out[32];
    int k = 0;
    ASSERT_EQ(sgl_egl_choose(cs.c, cs.n, a.data(), 32, out, 32, &k), EGL_SUCCESS);
    EXPECT_EQ(k, 8); // the four ARGB ancillary pairs, without and with samples
    for (int i = 0; i < k; i++) EXPECT_EQ(out[i]->alpha, 8);
    ASSERT_EQ(sgl_egl_choose(cs.c, cs.n, a.data(), 0, out, 32, &k), EGL_SUCCESS); // not a pixmap
    EXPECT_EQ(k, 0);
}

} // namespace
