// SOFTGL_DEBUG=1 (src/common/gl_debug.c): debug_client raises GL errors on
// purpose and announces each on stdout ("expect glFoo GL_BAR"); softgl must
// print one stderr line per raised error naming that command and error.
// The client runs as a child process so that its environment, and so
// softgl's, is exactly what each test sets.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char **environ;

namespace {

struct ClientRun {
    int status = -1;
    std::vector<std::string> out, err;
};

std::vector<std::string> ReadLines(const std::string &path)
{
    std::ifstream f(path);
    std::vector<std::string> v;
    for (std::string l; std::getline(f, l);) v.push_back(l);
    return v;
}

// Runs `client scenario` with SOFTGL_DEBUG removed from the environment and
// then set to `debug` unless it is null.
ClientRun RunClient(const char *client, const char *scenario, const char *debug)
{
    std::vector<std::string> env;
    for (char **e = environ; *e; e++)
        if (strncmp(*e, "SOFTGL_DEBUG=", 13) != 0) env.push_back(*e);
    if (debug) env.push_back(std::string("SOFTGL_DEBUG=") + debug);
    std::vector<char *> envp;
    for (std::string &s : env) envp.push_back(&s[0]);
    envp.push_back(nullptr);

    char dir[] = "/tmp/sgl_debug_test.XXXXXX";
    ClientRun r;
    if (!mkdtemp(dir)) return r;
    std::string out = std::string(dir) + "/out", err = std::string(dir) + "/err";
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    char *argv[] = {const_cast<char *>(client), const_cast<char *>(scenario), nullptr};
    pid_t pid;
    if (posix_spawn(&pid, client, &fa, nullptr, argv, envp.data()) == 0) waitpid(pid, &r.status, 0);
    posix_spawn_file_actions_destroy(&fa);
    r.out = ReadLines(out);
    r.err = ReadLines(err);
    unlink(out.c_str());
    unlink(err.c_str());
    rmdir(dir);
    return r;
}

std::string Joined(const std::vector<std::string> &v)
{
    std::string s;
    for (const std::string &l : v) s += l + "\n";
    return s;
}

// Every "expect CMD ERR" line of stdout has its stderr line, in order:
// "softgl: ERR in CMD: ... (first error kept: ...)".
void ExpectLinesMatch(const ClientRun &r)
{
    ASSERT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0) << "client failed:\n" << Joined(r.out);
    std::vector<std::string> want;
    for (const std::string &l : r.out) {
        char cmd[64], err[64];
        ASSERT_EQ(sscanf(l.c_str(), "expect %63s %63s", cmd, err), 2) << l;
        want.push_back(std::string("softgl: ") + err + " in " + cmd + ": ");
    }
    ASSERT_FALSE(want.empty());
    ASSERT_EQ(r.err.size(), want.size()) << Joined(r.err);
    for (size_t i = 0; i < want.size(); i++) {
        EXPECT_EQ(r.err[i].compare(0, want[i].size(), want[i]), 0) << "want " << want[i] << "\n got " << r.err[i];
        EXPECT_NE(r.err[i].find(" (first error kept: "), std::string::npos) << r.err[i];
        EXPECT_EQ(r.err[i].back(), ')') << r.err[i];
    }
}

}  // namespace

TEST(SoftglDebug, NamesTheCommandAndTheError)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "begin", "1");
    ExpectLinesMatch(r);
    ASSERT_EQ(r.err.size(), 1u);
    EXPECT_EQ(r.err[0], "softgl: GL_INVALID_ENUM in glBegin: mode is not a primitive type (first error kept: yes)");
}

TEST(SoftglDebug, NothingIsPrintedWhenUnsetOrOff)
{
    for (const char *v : {(const char *)nullptr, "0", "", "off"}) {
        ClientRun r = RunClient(SGL_DEBUG_CLIENT, "helpers", v);
        EXPECT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0) << Joined(r.out);
        EXPECT_GT(r.out.size(), 20u);  // the errors were raised
        EXPECT_EQ(Joined(r.err), "") << "SOFTGL_DEBUG=" << (v ? v : "(unset)");
    }
}

TEST(SoftglDebug, NothingIsPrintedWithoutErrors)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "none", "1");
    EXPECT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0);
    EXPECT_EQ(Joined(r.err), "");
}

TEST(SoftglDebug, EveryErrorIsPrintedAndSaysWhetherItWasKept)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "two", "1");
    ExpectLinesMatch(r);
    ASSERT_EQ(r.err.size(), 2u);
    EXPECT_NE(r.err[0].find("(first error kept: yes)"), std::string::npos) << r.err[0];
    EXPECT_NE(r.err[1].find("(first error kept: no, GL_INVALID_VALUE is pending)"), std::string::npos) << r.err[1];
}

// Errors raised in helpers several calls below the entry point (and
// behind tail calls): the line still names the entry point the client
// called, found on the stack of the shared library.
TEST(SoftglDebug, NamesTheEntryPointNotTheHelper)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "helpers", "1");
    ExpectLinesMatch(r);
}

TEST(SoftglDebug, SaysWhyWhereTheSourceDoes)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "helpers", "1");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(),
              "softgl: GL_INVALID_OPERATION in glMatrixMode: not allowed between glBegin and glEnd (spec 2.6.3) "
              "(first error kept: yes)");
}

TEST(SoftglDebug, ABadValueIsOneWarningAndDebuggingStaysOff)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT, "begin", "maybe");
    ASSERT_EQ(r.err.size(), 1u) << Joined(r.err);
    EXPECT_EQ(r.err[0], "softgl: SOFTGL_DEBUG=\"maybe\" is not a boolean (1/0, true/false, yes/no, on/off); using 0");
}

// The static archive has no dynamic symbols to find on the stack: the
// command comes from the name of the C function that raised the error
// (sgl_impl_glBegin is glBegin's body).
TEST(SoftglDebug, StaticBuildNamesTheCommandFromTheRaisingFunction)
{
    ClientRun r = RunClient(SGL_DEBUG_CLIENT_STATIC, "begin", "1");
    ExpectLinesMatch(r);
    ClientRun none = RunClient(SGL_DEBUG_CLIENT_STATIC, "begin", nullptr);
    EXPECT_EQ(Joined(none.err), "");
}
