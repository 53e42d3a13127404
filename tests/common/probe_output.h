// The output of a probe program (tests/texture/tex_probe.c,
// tests/fbo/fbo_probe.c) run once on softgl and once on Mesa, in separate
// processes: "scene NAME\n" followed by W*H RGBA8 pixels, "state KEY VALUE"
// lines, and "lib COUNT PATH" naming the implementation it mapped
// (tests/ref/sgl_maps.c). Shared by the comparison tests that read them.
#ifndef SGL_TESTS_PROBE_OUTPUT_H
#define SGL_TESTS_PROBE_OUTPUT_H

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace sgl_probe {

struct Output {
    std::vector<std::pair<std::string, std::vector<unsigned char>>> scenes;
    std::map<std::string, std::string> state;
    std::string lib; // "<count> <path>"
};

// Runs probe with its output file out: on softgl when softgl_libdir is
// given (LD_LIBRARY_PATH), on the system's Mesa otherwise.
inline Output run(const std::string &probe, const std::string &out, const char *softgl_libdir, int w, int h)
{
    std::string cmd = softgl_libdir ? std::string("env LD_LIBRARY_PATH=") + softgl_libdir + " "
                                    : std::string("env -u LD_LIBRARY_PATH ");
    cmd += probe + " " + out;
    Output o;
    if (std::system(cmd.c_str()) != 0) return o;
    FILE *f = std::fopen(out.c_str(), "rb");
    if (!f) return o;
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
        line[std::strcspn(line, "\n")] = 0;
        if (!std::strncmp(line, "scene ", 6)) {
            std::vector<unsigned char> px((size_t)w * h * 4);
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

// Share of pixels whose largest channel difference is at most tol.
inline double fraction_within(const std::vector<unsigned char> &a, const std::vector<unsigned char> &b, int tol)
{
    size_t n = std::min(a.size(), b.size()) / 4, ok = 0;
    for (size_t p = 0; p < n; p++) {
        int d = 0;
        for (int c = 0; c < 4; c++) d = std::max(d, std::abs(a[4 * p + c] - b[4 * p + c]));
        ok += d <= tol;
    }
    return n ? (double)ok / (double)n : 0.0;
}

// Each side really ran the implementation it is named after.
inline void expect_implementations(const Output &sgl, const Output &mesa, const char *softgl_libdir,
                                   const char *mesa_osmesa)
{
    char *softgl_lib = realpath((std::string(softgl_libdir) + "/libsoftgl.so").c_str(), nullptr);
    ASSERT_NE(softgl_lib, nullptr);
    EXPECT_EQ(sgl.lib, std::string("1 ") + softgl_lib);
    EXPECT_EQ(mesa.lib, std::string("1 ") + mesa_osmesa);
    free(softgl_lib);
}

} // namespace sgl_probe

#endif
