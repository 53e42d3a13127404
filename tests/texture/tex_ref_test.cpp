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
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {
const int W = 96, H = 96;

struct Output {
    std::vector<std::pair<std::string, std::vector<unsigned char>>> scenes;
    std::map<std::string, std::string> state;
    std::string lib; // "<count> <path>" of the implementation mapped (tests/ref/sgl_maps.c)
};

Output run(bool softgl)
{
    std::string out = std::string(TEX_OUT_DIR) + (softgl ? "/tex_sgl.bin" : "/tex_mesa.bin");
    std::string cmd = softgl ? std::string("env LD_LIBRARY_PATH=") + SOFTGL_LIB_DIR + " "
                             : std::string("env -u LD_LIBRARY_PATH ");
    cmd += std::string(TEX_PROBE) + " " + out;
    Output o;
    if (std::system(cmd.c_str()) != 0) return o;
    FILE *f = std::fopen(out.c_str(), "rb");
    if (!f) return o;
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
        line[std::strcspn(line, "\n")] = 0;
        if (!std::strncmp(line, "scene ", 6)) {
            std::vector<unsigned char> px(W * H * 4);
            if (std::fread(px.data(), 1, px.size(), f) != px.size()) break;
            o.scenes.emplace_back(line + 6, px);
        } else if (!std::strncmp(line, "lib ", 4)) {
            o.lib = line + 4;
        } else if (!std::strncmp(line, "state ", 6)) {
            char k[128], v[64];
            if (std::sscanf(line + 6, "%127s %63s", k, v) == 2) o.state[k] = v;
        }
    }
    std::fclose(f);
    return o;
}

double fraction_within(const std::vector<unsigned char> &a, const std::vector<unsigned char> &b, int tol)
{
    int ok = 0;
    for (int p = 0; p < W * H; p++) {
        int d = 0;
        for (int c = 0; c < 4; c++) d = std::max(d, std::abs(a[4 * p + c] - b[4 * p + c]));
        ok += d <= tol;
    }
    return (double)ok / (W * H);
}
} // namespace

TEST(TextureVsMesa, ScenesAndState)
{
    Output mesa = run(false), sgl = run(true);
    // Each side really ran the implementation it is named after.
    char *softgl_lib = realpath(SOFTGL_LIB_DIR "/libsoftgl.so", nullptr);
    ASSERT_NE(softgl_lib, nullptr);
    EXPECT_EQ(sgl.lib, std::string("1 ") + softgl_lib);
    EXPECT_EQ(mesa.lib, "1 " TEX_MESA_OSMESA);
    free(softgl_lib);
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
