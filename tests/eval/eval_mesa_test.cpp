/* softgl's evaluators, feedback and selection against Mesa's llvmpipe:
 * eval_probe (a plain system-header OSMesa client without rpath) runs
 * once with LD_LIBRARY_PATH unset (Mesa) and once with it pointing at
 * softgl's build/lib, in separate processes; the outputs are compared
 * scene by scene (eval_probe.c describes the format and the canonical form
 * of fed-back primitives). */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

struct Run {
    std::map<std::string, std::vector<std::string>> scenes;
    std::vector<std::string> order;
    std::string lib;
    bool ok = false;
};

Run run(const std::string &env)
{
    Run r;
    // ctest runs the tests of this file as parallel processes: one file each
    static int runs = 0;
    std::string err = std::string(EVAL_OUT_DIR) + "/probe_stderr." + std::to_string(getpid()) + "." +
                      std::to_string(runs++) + ".txt";
    FILE *p = popen((env + " " EVAL_PROBE " 2>" + err).c_str(), "r");
    if (!p) return r;
    std::string cur, line;
    char buf[1 << 16];
    while (std::fgets(buf, sizeof buf, p)) {
        line += buf;
        if (line.empty() || line.back() != '\n') continue;
        line.pop_back();
        if (line.rfind("S ", 0) == 0) {
            cur = line.substr(2);
            r.order.push_back(cur);
        } else {
            r.scenes[cur].push_back(line);
        }
        line.clear();
    }
    r.ok = pclose(p) == 0;
    FILE *e = std::fopen(err.c_str(), "r");
    if (e) {
        if (std::fgets(buf, sizeof buf, e)) r.lib = buf;
        std::fclose(e);
    }
    std::remove(err.c_str());
    return r;
}

const Run &mesa()
{
    static Run r = run("env -u LD_LIBRARY_PATH -u LD_PRELOAD");
    return r;
}
const Run &ours()
{
    static Run r = run("env -u LD_PRELOAD LD_LIBRARY_PATH=" EVAL_LIB_DIR);
    return r;
}

std::vector<std::string> words(const std::string &s)
{
    std::istringstream in(s);
    std::vector<std::string> w;
    std::string x;
    while (in >> x) w.push_back(x);
    return w;
}

TEST(EvalVsMesa, RightLibraries)
{
    ASSERT_TRUE(mesa().ok) << "Mesa probe failed";
    ASSERT_TRUE(ours().ok) << "softgl probe failed";
    // The probe names the implementation's library file (tests/ref/sgl_maps.c
    // decides by file name, not by the folders, which may contain "softgl").
    char *ours_lib = realpath(EVAL_LIB_DIR "/libsoftgl.so", nullptr);
    ASSERT_NE(ours_lib, nullptr);
    EXPECT_EQ(mesa().lib, "osmesa: " EVAL_MESA_OSMESA " (1 implementation)\n");
    EXPECT_EQ(ours().lib, std::string("osmesa: ") + ours_lib + " (1 implementation)\n");
    free(ours_lib);
    EXPECT_EQ(mesa().order, ours().order);
    EXPECT_GE(mesa().order.size(), 20u);
}

/* Every fed-back primitive: same kind, same count, values within 1e-3
 * (window coordinates in pixels, colours and texture coordinates). */
TEST(EvalVsMesa, FeedbackStreams)
{
    ASSERT_TRUE(mesa().ok && ours().ok);
    size_t prims = 0;
    double worst = 0;
    for (const std::string &name : mesa().order) {
        if (name == "select" || name == "pixels_select" || name.rfind("render_", 0) == 0) continue;
        const auto &a = mesa().scenes.at(name);
        const auto &b = ours().scenes.at(name);
        ASSERT_EQ(a.size(), b.size()) << name;
        for (size_t i = 0; i < a.size(); i++) {
            auto x = words(a[i]), y = words(b[i]);
            ASSERT_EQ(x.size(), y.size()) << name << ": " << a[i] << " | " << b[i];
            if (x[0] != "P") {
                EXPECT_EQ(a[i], b[i]) << name; /* R and E lines */
                continue;
            }
            ASSERT_EQ(x[1], y[1]) << name << " kind";
            prims++;
            for (size_t k = 3; k < x.size(); k++) {
                double d = std::fabs(std::atof(x[k].c_str()) - std::atof(y[k].c_str()));
                worst = std::fmax(worst, d);
                EXPECT_LE(d, 1e-3) << name << " value " << k << ": " << a[i] << " | " << b[i];
            }
        }
    }
    std::printf("%zu primitives compared, max |diff| %.3g\n", prims, worst);
    EXPECT_GE(prims, 200u);
}

/* Hit records: the same count, names and z range. */
TEST(EvalVsMesa, SelectionHits)
{
    ASSERT_TRUE(mesa().ok && ours().ok);
    for (const char *scene : {"select", "pixels_select"}) {
    const auto &a = mesa().scenes.at(scene);
    const auto &b = ours().scenes.at(scene);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GE(a.size(), 4u);
    for (size_t i = 0; i < a.size(); i++) {
        auto x = words(a[i]), y = words(b[i]);
        ASSERT_EQ(x.size(), y.size()) << a[i] << " | " << b[i];
        for (size_t k = 0; k < x.size(); k++) {
            if (x[0] == "H" && (k == 2 || k == 3)) {
                /* z * 2^32 from float window z: a few units of float noise */
                double d = std::fabs(std::atof(x[k].c_str()) - std::atof(y[k].c_str()));
                EXPECT_LE(d, 4294967296.0 * 1e-6) << a[i] << " | " << b[i];
            } else {
                EXPECT_EQ(x[k], y[k]) << a[i] << " | " << b[i];
            }
        }
    }
    }
}

/* Rendered evaluator surfaces and curves: the same pixels covered, colours
 * within one 8-bit step, filled patches identical. */
TEST(EvalVsMesa, RenderedSurfaces)
{
    ASSERT_TRUE(mesa().ok && ours().ok);
    int images = 0;
    for (const std::string &name : mesa().order) {
        if (name.rfind("render_", 0) != 0) continue;
        auto x = words(mesa().scenes.at(name).at(0)), y = words(ours().scenes.at(name).at(0));
        ASSERT_EQ(x.size(), 4u);
        ASSERT_EQ(x[3].size(), y[3].size()) << name;
        const std::string &pa = x[3], &pb = y[3];
        long covered = 0, coverage_diff = 0, color_diff = 0, off_by_more = 0;
        for (size_t i = 0; i < pa.size(); i += 8) {
            bool ca = pa.compare(i, 8, "00000000") != 0, cb = pb.compare(i, 8, "00000000") != 0;
            covered += ca;
            coverage_diff += ca != cb;
            if (pa.compare(i, 8, pb, i, 8) == 0) continue;
            color_diff++;
            for (int k = 0; k < 4; k++) {
                int va = std::stoi(pa.substr(i + 2 * k, 2), nullptr, 16);
                int vb = std::stoi(pb.substr(i + 2 * k, 2), nullptr, 16);
                if (std::abs(va - vb) > 1) off_by_more++;
            }
        }
        std::printf("%s: %ld pixels covered, %ld coverage differences, %ld colour differences (%ld > 1 step)\n",
                    name.c_str(), covered, coverage_diff, color_diff, off_by_more);
        EXPECT_GT(covered, 100) << name;
        EXPECT_EQ(coverage_diff, 0) << name;
        EXPECT_EQ(off_by_more, 0) << name;
        // Filled surfaces are pixel-exact. Lines and wide points differ
        // from llvmpipe by one colour step on some pixels whether evaluated
        // or given with glColor/glVertex (a rasterizer matter, measured
        // outside the evaluators), so only coverage and the step bound
        // hold there.
        if (name == "render_patch_color" || name == "render_patch_lit" || name == "render_glu_nurbs") {
            EXPECT_EQ(color_diff, 0) << name;
        }
        images++;
    }
    EXPECT_EQ(images, 5);
}

} // namespace
