// piglit's GLSL 1.10/1.20 execution tests whose fragment colour depends on
// uniforms only (no varyings, no gl_FragCoord, no textures: loops,
// functions, structs, arrays, operators, constructors computed from
// constants and uniforms), read in place from an installed piglit: the
// fragment shader lowered through lower_harness.h, run on one lane with the
// [test] section's uniforms, and each "probe all" colour (as the
// framebuffer clamps it) within piglit's usual 1%. What the filter leaves
// out is the pipeline's to test (tests/shader). Skipped without piglit.
#include "lower_harness.h"
#include "piglit_corpus.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace {

// The fragment shader, the uniform settings and draws in order, and the
// probe of the whole window after each draw; false for what the one-lane
// run cannot reproduce.
struct ExecTest {
    std::vector<std::string> fs; // one shader object per [fragment shader] section
    std::string require;
    struct Step {
        bool draw;
        std::string type, name;
        std::vector<std::string> values;
        std::array<float, 4> probe;
        int channels;
    };
    std::vector<Step> steps;
};

std::vector<std::string> words(std::string s)
{
    for (char &c : s)
        if (c == '(' || c == ')' || c == ',') c = ' ';
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string t; in >> t;) w.push_back(t);
    return w;
}

bool parse(const std::string &text, ExecTest &t)
{
    std::istringstream in(text);
    std::string line, section;
    bool drawn = false;
    while (std::getline(in, line)) {
        std::string s = piglit_corpus::trim(line);
        if (!s.empty() && s[0] == '[') {
            section = s;
            if (s == "[fragment shader]") t.fs.emplace_back();
            if (s != "[require]" && s != "[vertex shader]" && s != "[fragment shader]" && s != "[test]" &&
                s != "[vertex shader passthrough]")
                return false;
            continue;
        }
        if (section == "[fragment shader]") t.fs.back() += line + "\n";
        else if (section == "[require]") t.require += s + "\n";
        if (section != "[test]" || s.empty() || s[0] == '#') continue;
        std::vector<std::string> w = words(s);
        if (w[0] == "uniform" && w.size() >= 4 && w[2].find_first_of("[.") == std::string::npos)
            t.steps.push_back({false, w[1], w[2], std::vector<std::string>(w.begin() + 3, w.end()), {}, 0});
        else if (w.size() == 6 && w[0] == "draw" && w[1] == "rect" && w[2] == "-1" && w[3] == "-1" && w[4] == "2" &&
                 w[5] == "2")
            drawn = true; // the whole window: one colour
        else if (w[0] == "probe" && w.size() >= 6 && w[1] == "all" && (w[2] == "rgba" || w[2] == "rgb") && drawn) {
            ExecTest::Step st{true, "", "", {}, {0, 0, 0, 1}, w[2] == "rgba" ? 4 : 3};
            if (w.size() != 3u + st.channels) return false;
            for (int c = 0; c < st.channels; c++) st.probe[c] = std::stof(w[3 + c]);
            t.steps.push_back(st);
        } else if (w[0] != "clear" && w[0] != "ortho" && !(w[0] == "clear" && w.size() > 1))
            return false; // anything else (probes of single pixels, textures, state) is not ours
    }
    return true;
}

// The fragment colour depends on nothing that varies over the rectangle or
// comes from GL state (gl_* but gl_FragColor), and no uniform has an
// initializer (the linker's to apply).
bool uniform_only(const std::vector<std::string> &shaders)
{
    bool writes = false;
    for (const std::string &fs : shaders) {
        for (const char *w : {"varying", "texture", "shadow", "dFd", "fwidth", "#extension", "discard", "in vec",
                              "in float"})
            if (fs.find(w) != std::string::npos) return false;
        for (size_t at = fs.find("gl_"); at != std::string::npos; at = fs.find("gl_", at + 1))
            if (fs.compare(at, 12, "gl_FragColor") != 0) return false;
        for (size_t at = fs.find("uniform"); at != std::string::npos; at = fs.find("uniform", at + 1))
            if (fs.find('=', at) < fs.find(';', at)) return false;
        writes = writes || fs.find("gl_FragColor") != std::string::npos;
    }
    return writes;
}

TEST(LowerPiglitExec, UniformOnlyFragmentTestsProbeTheirColours)
{
    namespace fs = std::filesystem;
    std::string root = piglit_corpus::dir();
    if (root.empty()) GTEST_SKIP() << "piglit is not installed (set SOFTGL_PIGLIT_DIR)";
    int files = 0, probes = 0;
    for (const char *dir : {"tests/spec/glsl-1.10/execution", "tests/spec/glsl-1.20/execution"}) {
        if (!fs::is_directory(fs::path(root) / dir)) continue;
        std::vector<fs::path> paths;
        for (const auto &e : fs::recursive_directory_iterator(fs::path(root) / dir))
            if (e.path().extension() == ".shader_test") paths.push_back(e.path());
        std::sort(paths.begin(), paths.end());
        for (const fs::path &path : paths) {
            ExecTest t;
            if (!parse(piglit_corpus::read(path), t) || !uniform_only(t.fs)) continue;
            bool has_probe = false;
            for (const auto &st : t.steps) has_probe = has_probe || st.draw;
            if (!has_probe) continue;
            SCOPED_TRACE(path.string());
            std::vector<std::string> src = t.fs;
            for (std::string &f : src)
                if (t.require.find("GLSL >= 1.20") != std::string::npos && f.find("#version") == std::string::npos)
                    f = "#version 120\n" + f;
            lower_harness::Stage s(SGL_GLSL_STAGE_FRAGMENT);
            if (!s.build(src)) {
                ADD_FAILURE() << s.log;
                continue;
            }
            files++;
            if (std::getenv("SOFTGL_LOWER_LIST")) std::printf("%s\n", path.c_str());
            lower_harness::Single one(s);
            for (const ExecTest::Step &st : t.steps) {
                if (!st.draw) {
                    if (!s.bound.count(st.name)) continue; // not read
                    uint32_t base = s.binding(st.name).base;
                    bool is_float = st.type == "float" || st.type.find("vec") == 0 || st.type.find("mat") == 0;
                    for (size_t i = 0; i < st.values.size() && base + i < one.block.size(); i++)
                        one.block[base + i] = is_float ? lower_harness::fbits(std::stof(st.values[i]))
                                                       : (uint32_t)(st.type[0] == 'b' ? std::stoi(st.values[i]) != 0
                                                                                      : std::stoi(st.values[i]));
                    continue;
                }
                std::fill(one.regs.begin(), one.regs.end(), 0u);
                ASSERT_TRUE(one.run());
                for (int c = 0; c < st.channels; c++) {
                    float got = std::fmin(std::fmax(one.out(SGL_FS_OUT_COLOR + c), 0.0f), 1.0f);
                    EXPECT_NEAR(got, st.probe[c], 0.01) << "channel " << c;
                }
                probes++;
            }
        }
    }
    std::printf("piglit execution tests: %d files, %d probes\n", files, probes);
    EXPECT_GT(files, 50);
}

} // namespace
