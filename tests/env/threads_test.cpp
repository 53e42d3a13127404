// SOFTGL_THREADS through the real thread pool (src/raster/workers.c). The
// pool starts once per process, so each case runs in a forked child that
// sets the variable first and reports the pool's size as its exit status;
// its stderr goes to a pipe the parent reads.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

extern "C" {
#include "raster/workers.h"
}

namespace {

struct Child {
    int count = -1;
    std::string err;
};

Child PoolSizeWith(const char *value)
{
    int fds[2];
    Child c;
    if (pipe(fds) != 0) return c;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fds[1], 2);
        close(fds[0]);
        if (value) setenv("SOFTGL_THREADS", value, 1);
        else unsetenv("SOFTGL_THREADS");
        _exit(sgl_workers_count());
    }
    close(fds[1]);
    char buf[512];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) c.err.append(buf, (size_t)n);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) c.count = WEXITSTATUS(status);
    return c;
}

}  // namespace

TEST(SoftglThreads, GoodValuesAreUsed)
{
    Child one = PoolSizeWith("1"), three = PoolSizeWith("3"), nine = PoolSizeWith("9");
    EXPECT_EQ(one.count, 1);
    EXPECT_EQ(three.count, 3);
    EXPECT_EQ(nine.count, 9);
    EXPECT_EQ(one.err + three.err + nine.err, "");
}

TEST(SoftglThreads, AutoAndZeroAreTheDefault)
{
    Child def = PoolSizeWith(nullptr);
    ASSERT_GE(def.count, 1);
    ASSERT_LE(def.count, 9);
    for (const char *v : {"auto", "0", ""}) {
        Child c = PoolSizeWith(v);
        EXPECT_EQ(c.count, def.count) << v;
        EXPECT_EQ(c.err, "") << v;
    }
}

TEST(SoftglThreads, BadValuesWarnOnceAndUseTheDefault)
{
    int def = PoolSizeWith(nullptr).count;
    for (const char *v : {"abc", "4x", "10", "-1"}) {
        Child c = PoolSizeWith(v);
        EXPECT_EQ(c.count, def) << v;
        EXPECT_EQ(c.err, std::string("softgl: SOFTGL_THREADS=\"") + v + "\" is not an integer in [0, 9] or \"auto\"; using " +
                             std::to_string(def) + "\n");
    }
}
