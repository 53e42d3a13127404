// Textured scenes of tex_probe, softgl vs Mesa llvmpipe (separate
// processes). Tolerances are the measured ones (docs in the report /
// comments below): every non-mipmapped scene matches within +-1 per
// channel on all pixels; mipmapped scenes differ where llvmpipe picks a
// different level (it computes one LOD per 2x2 quad with an approximate
// log2) and, for *_MIPMAP_LINEAR, in the blend fraction between levels.
// Cube maps (reflection/normal-map texgen on a ball, explicit directions)
// and depth textures (depth modes, ARB_shadow compare functions with
// NEAREST and LINEAR, a shadow map copied from the depth buffer) match
// exactly; the mipmapped cube maps (mip_cube_*) differ like the 2D ones.
// S3TC blocks (glCompressedTexImage2D) decode exactly as llvmpipe samples
// them (s3tc_*_nearest); LINEAR on them is within 2/255.
#include "probe_output.h"

namespace {
const int W = 96, H = 96;

sgl_probe::Output run(bool softgl)
{
    return sgl_probe::run(TEX_PROBE, std::string(TEX_OUT_DIR) + (softgl ? "/tex_sgl.bin" : "/tex_mesa.bin"),
                          softgl ? SOFTGL_LIB_DIR : nullptr, W, H);
}
using sgl_probe::fraction_within;
} // namespace

TEST(TextureVsMesa, ScenesAndState)
{
    sgl_probe::Output mesa = run(false), sgl = run(true);
    sgl_probe::expect_implementations(sgl, mesa, SOFTGL_LIB_DIR, TEX_MESA_OSMESA);
    ASSERT_GT(mesa.scenes.size(), 85u);
    ASSERT_EQ(mesa.scenes.size(), sgl.scenes.size());
    for (size_t i = 0; i < mesa.scenes.size(); i++) {
        const std::string &name = mesa.scenes[i].first;
        ASSERT_EQ(name, sgl.scenes[i].first);
        double f1 = fraction_within(mesa.scenes[i].second, sgl.scenes[i].second, 1);
        bool mip = name.rfind("mip_", 0) == 0 || name == "generate_mipmap";
        bool mip_linear = name.find("_nml_") != std::string::npos || name.find("_lml_") != std::string::npos;
        if (name.rfind("s3tc_", 0) == 0 && name.find("_linear") != std::string::npos) {
            // Measured: max 2/255 on 0.4% of the pixels. The blocks are random,
            // so neighbouring texels differ a lot and llvmpipe's 8-bit
            // filter weights round LINEAR differently from softgl's floats;
            // the NEAREST scenes (the decoding itself) match exactly.
            EXPECT_GE(fraction_within(mesa.scenes[i].second, sgl.scenes[i].second, 2), 0.9999) << name;
        } else if (!mip) {
            EXPECT_GE(f1, 0.999) << name;
        } else if (!mip_linear) {
            // Measured bound, an open item (docs/TESTING.md, "Mipmapped
            // textures with measured differences"): 98.05% within +-1.
            // llvmpipe computes one lambda per 2x2 quad with an approximate
            // log2 (GL 2.1 3.8.8 lets rho be approximated), softgl an exact
            // one per pixel, so along level transitions they pick different
            // levels of tex_probe's distinctly coloured mipmap.
            EXPECT_GE(f1, 0.975) << name;
        } else {
            // Measured bound, an open item (same section): max 35/255, 54%
            // within +-1. The same lambda difference changes the blend
            // fraction between the two levels (3.8.8), whose flat colours
            // differ strongly, so a small difference in lambda is up to 35/255.
            EXPECT_GE(fraction_within(mesa.scenes[i].second, sgl.scenes[i].second, 40), 0.999) << name;
        }
    }
    ASSERT_FALSE(mesa.state.empty());
    for (const auto &kv : mesa.state) EXPECT_EQ(kv.second, sgl.state[kv.first]) << kv.first;
}
