/* softgl's per-vertex lighting against Mesa's on random states: both
 * feedback_probe builds run as separate processes (Mesa with
 * LD_LIBRARY_PATH unset) and their lit colours are compared. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

std::vector<float> run(const std::string &cmd)
{
    std::vector<float> v;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) return v;
    float x;
    while (std::fscanf(p, "%f", &x) == 1) v.push_back(x);
    if (pclose(p) != 0) v.clear();
    return v;
}

TEST(LightFeedback, MatchesMesaPerVertex)
{
    const int kSeeds = 100;
    long vertices = 0, differ8 = 0;
    double worst = 0;
    for (int seed = 1; seed <= kSeeds; seed++) {
        std::string s = std::to_string(seed);
        std::vector<float> mesa = run("env -u LD_LIBRARY_PATH -u LD_PRELOAD " LIGHT_FB_MESA " " + s);
        std::vector<float> ours = run(LIGHT_FB_SGL " " + s);
        ASSERT_EQ(mesa.size(), 400u * 4) << "Mesa probe failed, seed " << seed;
        ASSERT_EQ(ours.size(), mesa.size()) << "softgl probe failed, seed " << seed;
        for (size_t i = 0; i < mesa.size(); i += 4) {
            bool d8 = false;
            for (int k = 0; k < 4; k++) {
                double d = std::fabs(mesa[i + k] - ours[i + k]);
                if (d > worst) worst = d;
                EXPECT_LT(d, 1e-4) << "seed " << seed << " vertex " << i / 4 << " channel " << k;
                d8 |= std::lround(mesa[i + k] * 255) != std::lround(ours[i + k] * 255);
            }
            differ8 += d8;
            vertices++;
        }
    }
    std::printf("%ld vertices, max |diff| %.3g, %ld differ after 8-bit rounding\n", vertices, worst, differ8);
    EXPECT_LE(differ8, vertices / 1000);
}

} // namespace
