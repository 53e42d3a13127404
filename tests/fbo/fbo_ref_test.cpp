// fbo_probe's scenes (rendering into framebuffer objects, reading and
// blitting from them) and state, softgl vs Mesa llvmpipe in separate
// processes. Tolerances are the measured ones, said per scene below.
#include "probe_output.h"

namespace {
const int W = 96, H = 96;

sgl_probe::Output run(bool softgl)
{
    return sgl_probe::run(FBO_PROBE, std::string(FBO_OUT_DIR) + (softgl ? "/fbo_sgl.bin" : "/fbo_mesa.bin"),
                          softgl ? SOFTGL_LIB_DIR : nullptr, W, H);
}
} // namespace

TEST(FboVsMesa, ScenesAndState)
{
    sgl_probe::Output mesa = run(false), sgl = run(true);
    sgl_probe::expect_implementations(sgl, mesa, SOFTGL_LIB_DIR, FBO_MESA_OSMESA);
    ASSERT_GT(mesa.scenes.size(), 20u);
    ASSERT_EQ(mesa.scenes.size(), sgl.scenes.size());
    for (size_t i = 0; i < mesa.scenes.size(); i++) {
        const std::string &name = mesa.scenes[i].first;
        ASSERT_EQ(name, sgl.scenes[i].first);
        // generate_mipmap_level2 samples a level two box-filter steps
        // below the rendered one: texture/'s mipmap generation rounds each
        // step, llvmpipe differently (measured: at most 2/255).
        int tol = name == "generate_mipmap_level2" ? 2 : 1;
        double f = sgl_probe::fraction_within(mesa.scenes[i].second, sgl.scenes[i].second, tol);
        EXPECT_GE(f, 0.999) << name << ": " << f;
    }
    ASSERT_FALSE(mesa.state.empty());
    for (const auto &kv : mesa.state) EXPECT_EQ(kv.second, sgl.state[kv.first]) << kv.first;
}
