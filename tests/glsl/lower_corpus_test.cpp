// Every piglit shader that the front end compiles (and that passes the
// single-shader link checks and has a main) lowered through
// lower_harness.h's test linker: lowering must return a program or fail
// with an "error: ..." log, never crash (the sanitizer build runs this
// under ASan/UBSan too). Then line-level mutants of a sample of them
// (a line duplicated, dropped or swapped with the next: statements moved
// past returns, breaks and declarations, which still compile more often
// than not), the ones that compile lowered and run the same way. Skipped,
// saying why, when piglit is not installed (tests/glsl/piglit_corpus.h).
#include "lower_harness.h"
#include "piglit_corpus.h"

#include <cstdio>
#include <map>

namespace {

// Compiles and lowers one shader and runs it on a block: 1 lowered, 0
// rejected by lowering with an error, -1 not compiled (or no main).
int lower_one(const std::string &text, sgl_glsl_stage stage, std::string *log)
{
    lower_harness::Stage s(stage);
    const char *str = text.c_str();
    sgl_glsl_log clog = {};
    sgl_glsl_shader *c = sgl_glsl_compile(stage, &str, nullptr, 1, nullptr, &clog);
    bool ok = c && c->compiled && sgl_glsl_link_check_single(c, &clog);
    sgl_glsl_log_free(&clog);
    if (!c) return -1;
    s.shaders.push_back(c);
    if (!ok) return -1;
    const sgl_glsl_function *main_fn = nullptr;
    for (int i = 0; i < c->unit->function_count; i++)
        if (!std::strcmp(c->unit->functions[i]->name, "main") && c->unit->functions[i]->defined)
            main_fn = c->unit->functions[i];
    if (!main_fn) return -1;
    if (!s.lower(main_fn)) {
        *log = s.log;
        return 0;
    }
    lower_harness::Exec x(s);
    x.run();
    return 1;
}

std::vector<std::string> lines_of(const std::string &t)
{
    std::vector<std::string> out;
    size_t at = 0;
    while (at < t.size()) {
        size_t nl = t.find('\n', at);
        if (nl == std::string::npos) nl = t.size();
        out.push_back(t.substr(at, nl - at));
        at = nl + 1;
    }
    return out;
}

std::string mutate_lines(const std::string &text, uint64_t &seed)
{
    std::vector<std::string> l = lines_of(text);
    if (l.size() < 3) return text;
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    size_t i = (size_t)(seed >> 33) % (l.size() - 1);
    switch ((seed >> 20) % 3) {
    case 0: l.insert(l.begin() + (long)i, l[i]); break;
    case 1: l.erase(l.begin() + (long)i); break;
    default: std::swap(l[i], l[i + 1]); break;
    }
    std::string out;
    for (const std::string &x : l) out += x + "\n";
    return out;
}

TEST(LowerCorpus, EveryCompiledPiglitShaderLowers)
{
    std::string root = piglit_corpus::dir();
    if (root.empty()) GTEST_SKIP() << "piglit is not installed (set SOFTGL_PIGLIT_DIR)";
    int compiled = 0, lowered = 0;
    std::map<std::string, int> reasons;
    std::map<std::string, std::string> example;
    for (const piglit_corpus::Shader &sh : piglit_corpus::shaders(root)) {
        if (sh.path.find(".geom") != std::string::npos) continue;
        std::string log;
        int r = lower_one(sh.text, sh.stage, &log);
        if (r < 0) continue;
        compiled++;
        if (r > 0) {
            lowered++;
            continue;
        }
        EXPECT_EQ(log.rfind("error: ", 0), 0u) << sh.path << ": " << log;
        std::string why = log.substr(0, log.find('\n'));
        if (reasons[why]++ == 0) example[why] = sh.path;
    }
    std::printf("lowered %d of %d compiled piglit shaders\n", lowered, compiled);
    for (const auto &r : reasons) std::printf("  %5d  %s  (e.g. %s)\n", r.second, r.first.c_str(), example[r.first].c_str());
    EXPECT_GT(compiled, 0);
    // what does not lower is what the IR cannot express (inline explosions)
    EXPECT_GE(lowered * 100, compiled * 99);
}

TEST(LowerCorpus, MutatedPiglitShadersLowerOrFailCleanly)
{
    std::string root = piglit_corpus::dir();
    if (root.empty()) GTEST_SKIP() << "piglit is not installed (set SOFTGL_PIGLIT_DIR)";
    std::vector<piglit_corpus::Shader> all = piglit_corpus::shaders(root);
    int tried = 0, lowered = 0, rejected = 0;
    uint64_t seed = 12345;
    for (size_t k = 0; k < all.size(); k += 7) {
        const piglit_corpus::Shader &sh = all[k];
        if (sh.path.find(".geom") != std::string::npos) continue;
        for (int m = 0; m < 6; m++) {
            std::string mutant = mutate_lines(sh.text, seed), log;
            int r = lower_one(mutant, sh.stage, &log);
            if (r < 0) continue;
            tried++;
            if (r > 0) lowered++;
            else {
                rejected++;
                EXPECT_EQ(log.rfind("error: ", 0), 0u) << sh.path << " mutant " << m << ": " << log;
            }
        }
    }
    std::printf("mutants: %d compiled, %d lowered, %d rejected by lowering\n", tried, lowered, rejected);
    EXPECT_GT(tried, 0);
}

} // namespace
