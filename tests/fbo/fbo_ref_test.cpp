// fbo_probe's scenes (rendering into framebuffer objects, reading and
// blitting from them) and state, softgl vs Mesa llvmpipe in separate
// processes. Tolerances are the measured ones, said per scene below.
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
    std::string out = std::string(FBO_OUT_DIR) + (softgl ? "/fbo_sgl.bin" : "/fbo_mesa.bin");
    std::string cmd = softgl ? std::string("env LD_LIBRARY_PATH=") + SOFTGL_LIB_DIR + " "
                             : std::string("env -u LD_LIBRARY_PATH ");
    cmd += std::string(FBO_PROBE) + " " + out;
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

TEST(FboVsMesa, ScenesAndState)
{
    Output mesa = run(false), sgl = run(true);
    // Each side really ran the implementation it is named after.
    char *softgl_lib = realpath(SOFTGL_LIB_DIR "/libsoftgl.so", nullptr);
    ASSERT_NE(softgl_lib, nullptr);
    EXPECT_EQ(sgl.lib, std::string("1 ") + softgl_lib);
    EXPECT_EQ(mesa.lib, "1 " FBO_MESA_OSMESA);
    free(softgl_lib);
    ASSERT_GT(mesa.scenes.size(), 20u);
    ASSERT_EQ(mesa.scenes.size(), sgl.scenes.size());
    for (size_t i = 0; i < mesa.scenes.size(); i++) {
        const std::string &name = mesa.scenes[i].first;
        ASSERT_EQ(name, sgl.scenes[i].first);
        // generate_mipmap_level2 samples a level two box-filter steps
        // below the rendered one: texture/'s mipmap generation rounds each
        // step, llvmpipe differently (measured: at most 2/255).
        int tol = name == "generate_mipmap_level2" ? 2 : 1;
        double f = fraction_within(mesa.scenes[i].second, sgl.scenes[i].second, tol);
        EXPECT_GE(f, 0.999) << name << ": " << f;
    }
    ASSERT_FALSE(mesa.state.empty());
    for (const auto &kv : mesa.state) EXPECT_EQ(kv.second, sgl.state[kv.first]) << kv.first;
}
