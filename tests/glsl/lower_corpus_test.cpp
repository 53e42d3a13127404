// Every piglit shader that the front end compiles (and that passes the
// single-shader link checks and has a main) lowered through
// lower_harness.h's test linker: lowering must return a program or fail
// with an "error: ..." log, never crash (the sanitizer build runs this
// under ASan/UBSan too). Skipped, saying why, when piglit is not
// installed (tests/glsl/piglit_corpus.h).
#include "lower_harness.h"
#include "piglit_corpus.h"

#include <cstdio>
#include <map>

namespace {

TEST(LowerCorpus, EveryCompiledPiglitShaderLowers)
{
    std::string root = piglit_corpus::dir();
    if (root.empty()) GTEST_SKIP() << "piglit is not installed (set SOFTGL_PIGLIT_DIR)";
    int compiled = 0, lowered = 0;
    std::map<std::string, int> reasons;
    std::map<std::string, std::string> example;
    for (const piglit_corpus::Shader &sh : piglit_corpus::shaders(root)) {
        if (sh.path.find(".geom") != std::string::npos) continue;
        lower_harness::Stage s(sh.stage);
        const char *str = sh.text.c_str();
        sgl_glsl_log log = {};
        sgl_glsl_shader *c = sgl_glsl_compile(sh.stage, &str, nullptr, 1, nullptr, &log);
        bool ok = c && c->compiled && sgl_glsl_link_check_single(c, &log);
        sgl_glsl_log_free(&log);
        if (!c) continue;
        s.shaders.push_back(c);
        if (!ok) continue;
        const sgl_glsl_function *main_fn = nullptr;
        for (int i = 0; i < c->unit->function_count; i++)
            if (!std::strcmp(c->unit->functions[i]->name, "main") && c->unit->functions[i]->defined)
                main_fn = c->unit->functions[i];
        if (!main_fn) continue;
        compiled++;
        if (s.lower(main_fn)) {
            lowered++;
            // and the program runs on a block
            lower_harness::Exec x(s);
            x.run();
            continue;
        }
        EXPECT_EQ(s.log.rfind("error: ", 0), 0u) << sh.path << ": " << s.log;
        std::string why = s.log.substr(0, s.log.find('\n'));
        if (reasons[why]++ == 0) example[why] = sh.path;
    }
    std::printf("lowered %d of %d compiled piglit shaders\n", lowered, compiled);
    for (const auto &r : reasons) std::printf("  %5d  %s  (e.g. %s)\n", r.second, r.first.c_str(), example[r.first].c_str());
    EXPECT_GT(compiled, 0);
    // what does not lower is what the IR cannot express (inline explosions)
    EXPECT_GE(lowered * 100, compiled * 99);
}

} // namespace
