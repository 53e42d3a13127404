// Running glu_probe (a separate process) and comparing its outputs.
#ifndef GLU_TEST_PROBE_UTIL_H
#define GLU_TEST_PROBE_UTIL_H

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

// The system's Mesa libGLU (SYSTEM_LIBGLU) is the reference the comparison
// tests run against. It is a stated prerequisite of the test suite
// (tools/setup-deps.sh test installs libglu1-mesa), so its absence is a
// broken setup and fails the test rather than hiding it as a skip.
inline bool system_glu_present()
{
    FILE *f = fopen(SYSTEM_LIBGLU, "rb");
    if (f)
        fclose(f);
    return f != nullptr;
}
#define REQUIRE_SYSTEM_GLU()                                                             \
    ASSERT_TRUE(system_glu_present())                                                    \
        << "the reference " SYSTEM_LIBGLU " is missing: it is a prerequisite of these " \
           "tests (tools/setup-deps.sh test installs libglu1-mesa)"

// Runs glu_probe on the given library; returns stdout (empty on failure, and
// *ok is set false).
inline std::string run_probe(const std::string &lib, const std::string &args, bool *ok = nullptr)
{
    std::string cmd = std::string(GLU_PROBE) + " " + lib + " " + args;
    FILE *p = popen(cmd.c_str(), "r");
    std::string out;
    if (!p) {
        if (ok) *ok = false;
        return out;
    }
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0)
        out.append(buf, n);
    int rc = pclose(p);
    if (ok) *ok = rc == 0;
    return out;
}

inline std::vector<std::string> split_lines(const std::string &s)
{
    std::vector<std::string> v;
    std::istringstream in(s);
    std::string l;
    while (std::getline(in, l))
        v.push_back(l);
    return v;
}

inline std::vector<std::string> split_words(const std::string &s)
{
    std::vector<std::string> v;
    std::istringstream in(s);
    std::string w;
    while (in >> w)
        v.push_back(w);
    return v;
}

#endif
