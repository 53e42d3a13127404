// Display lists, bitmaps and pixel rectangles against Mesa: ref_scenes.c
// runs once on softgl (LD_LIBRARY_PATH = build/lib) and once on the
// system's Mesa (LD_LIBRARY_PATH removed), each in its own process; the
// renderer string proves which library answered. Images may differ by at
// most 1 in any 8-bit channel (measured: gears and bitmap text identical,
// pixel rectangles and arrays within 1 from the float -> 8-bit rounding of
// interpolated/converted colours), and every printed state value must be
// equal.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string run(const std::string &env, const std::string &dir)
{
    std::string cmd = "mkdir -p " + dir + " && " + env + " " REF_SCENES " " + dir;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) return "";
    std::string out;
    char buf[512];
    while (fgets(buf, sizeof buf, p)) out += buf;
    EXPECT_EQ(pclose(p), 0) << cmd;
    return out;
}

std::map<std::string, std::string> lines(const std::string &out)
{
    std::map<std::string, std::string> m;
    std::istringstream in(out);
    std::string l;
    while (std::getline(in, l)) {
        auto sp = l.find(' ');
        m[l.substr(0, sp)] = sp == std::string::npos ? "" : l.substr(sp + 1);
    }
    return m;
}

std::vector<unsigned char> image(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    return std::vector<unsigned char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct Runs : ::testing::Test {
    static std::map<std::string, std::string> sgl, mesa;
    static void SetUpTestSuite()
    {
        sgl = lines(run("env LD_LIBRARY_PATH=" SGL_LIB_DIR, REF_OUT "/sgl"));
        mesa = lines(run("env -u LD_LIBRARY_PATH", REF_OUT "/mesa"));
    }
};
std::map<std::string, std::string> Runs::sgl, Runs::mesa;

TEST_F(Runs, EachRunUsedItsLibrary)
{
    EXPECT_NE(sgl["renderer"].find("softgl"), std::string::npos) << sgl["renderer"];
    EXPECT_EQ(mesa["renderer"].find("softgl"), std::string::npos) << mesa["renderer"];
    EXPECT_FALSE(mesa["renderer"].empty());
}

TEST_F(Runs, StateValuesMatch)
{
    ASSERT_GT(sgl.size(), 8u);
    for (const auto &kv : mesa) {
        if (kv.first == "renderer") continue;
        // Mesa 22.3 raises GL_INVALID_OPERATION while executing a
        // GL_COMPILE_AND_EXECUTE list of Begin/End blocks and state
        // changes that is error-free per spec 5.4; softgl raises none.
        if (kv.first == "error_gears") {
            EXPECT_EQ(sgl[kv.first], "0");
            continue;
        }
        EXPECT_EQ(sgl[kv.first], kv.second) << kv.first;
    }
}

class Images : public Runs, public ::testing::WithParamInterface<const char *> {};

TEST_P(Images, MatchMesaWithinOne)
{
    std::string name = GetParam();
    auto a = image(REF_OUT "/sgl/" + name + ".rgba"), b = image(REF_OUT "/mesa/" + name + ".rgba");
    ASSERT_EQ(a.size(), 160u * 120u * 4u);
    ASSERT_EQ(a.size(), b.size());
    int worst = 0, differing = 0, background = 0;
    for (size_t i = 0; i < a.size(); i += 4) {
        int d = 0;
        for (int k = 0; k < 3; k++) d = std::max(d, std::abs(int(a[i + k]) - int(b[i + k])));
        worst = std::max(worst, d);
        differing += d != 0;
        background += b[i] == 25 && b[i + 1] == 25 && b[i + 2] == 51;
    }
    EXPECT_LE(worst, 1) << name << ": " << differing << " pixels differ";
    // The scene drew something (not just the clear colour).
    EXPECT_LT(background, 160 * 120 * 95 / 100) << name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Images, ::testing::Values("gears", "bitmap", "pixels", "arrays"));

} // namespace
