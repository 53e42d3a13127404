// Running out of memory (GL 2.1 spec 2.5: GL_OUT_OF_MEMORY, "the state of
// the GL is undefined" only for the command in error -- softgl keeps what
// was drawn and stored before it). Each case runs in a forked child under
// a 512 MB address-space limit (setrlimit(RLIMIT_AS)), so allocations fail
// for real; the child reports through its exit status and stderr.
// Not built with the sanitizers: ASan needs far more address space.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "offscreen.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

const rlim_t kLimit = 512ull << 20;

// Runs body() in a child limited to kLimit bytes of address space; the
// child's failures are printed by the child and turn into a non-zero exit.
template <class F> void under_limit(F body)
{
    fflush(nullptr);
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        struct rlimit rl = {kLimit, kLimit};
        if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(90);
        _exit(body());
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "child died with signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "see the child's messages above";
}

#define CHILD_CHECK(cond)                                                   \
    do {                                                                    \
        if (!(cond)) {                                                      \
            fprintf(stderr, "%s:%d: child check failed: %s\n", __FILE__, __LINE__, #cond); \
            return 1;                                                       \
        }                                                                   \
    } while (0)

// A display list far larger than the limit: GL_OUT_OF_MEMORY once, then the
// list stops growing (no later command retries the failed allocation: the
// 40 million vertices finish in seconds), what it held is dropped, glEndList
// stores an empty list, and the context keeps working with its memory back.
TEST(OutOfMemory, DisplayListStopsGrowing)
{
    under_limit([] {
        Offscreen t(64, 64);
        CHILD_CHECK(t.ok());
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glNewList(1, GL_COMPILE);
        // A red quad first: it must not be drawn by the failed list.
        glColor3f(1, 0, 0);
        glRecti(0, 0, 64, 64); /* the whole canvas (window coordinates) */
        glBegin(GL_POINTS);
        int errors = 0, first_error_at = -1;
        const int n = 40 * 1000 * 1000; // 40 million vertices: > 512 MB of nodes
        for (int i = 0; i < n; i++) {
            glVertex3f((float)i, 0.f, 0.f);
            if ((i & 0xffff) == 0) {
                GLenum e = glGetError();
                if (e == GL_OUT_OF_MEMORY) {
                    if (first_error_at < 0) first_error_at = i;
                    errors++;
                } else {
                    CHILD_CHECK(e == GL_NO_ERROR);
                }
            }
        }
        glEnd();
        glEndList();
        CHILD_CHECK(first_error_at > 0);
        CHILD_CHECK(errors == 1);          // raised once, not by every later vertex
        CHILD_CHECK(glGetError() == GL_NO_ERROR);
        CHILD_CHECK(glIsList(1));
        // The failed list is empty: calling it changes nothing.
        glCallList(1);
        glFinish();
        CHILD_CHECK(glGetError() == GL_NO_ERROR);
        CHILD_CHECK(t.at(32, 32)[0] == 0);
        // The memory is back: a 256 MB allocation succeeds.
        void *big = malloc(256u << 20);
        CHILD_CHECK(big != nullptr);
        free(big);
        // The context is still usable: a new small list compiles and runs.
        glNewList(2, GL_COMPILE);
        glClearColor(0, 0, 1, 1);
        glEndList();
        glCallList(2);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHILD_CHECK(glGetError() == GL_NO_ERROR);
        CHILD_CHECK(t.at(32, 32)[0] == 0 && t.at(32, 32)[2] == 255);
        return 0;
    });
}

// A texture image that does not fit in what is left: GL_OUT_OF_MEMORY, and
// the level specified before keeps its image.
TEST(OutOfMemory, TextureImageKeepsThePreviousOne)
{
    under_limit([] {
        Offscreen t(64, 64);
        CHILD_CHECK(t.ok());
        GLuint tex = 0;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        unsigned char texel[4 * 4 * 4];
        for (int i = 0; i < 64; i++) texel[i] = (unsigned char)(i * 3);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        CHILD_CHECK(glGetError() == GL_NO_ERROR);
        // Fill the address space with ballast but 16 MB, then ask for the
        // largest 2D image (GL_MAX_TEXTURE_SIZE squared, at least 64 MB).
        GLint max = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
        CHILD_CHECK(max >= 4096);
        std::vector<void *> ballast;
        for (void *p; (p = malloc(16u << 20)) != nullptr;) ballast.push_back(p);
        CHILD_CHECK(!ballast.empty());
        free(ballast.back());
        ballast.pop_back();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, max, max, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        GLenum e = glGetError();
        for (void *p : ballast) free(p);
        CHILD_CHECK(e == GL_OUT_OF_MEMORY);
        GLint w = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
        CHILD_CHECK(w == 4);
        unsigned char back[4 * 4 * 4] = {0};
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        CHILD_CHECK(memcmp(back, texel, sizeof texel) == 0);
        CHILD_CHECK(glGetError() == GL_NO_ERROR);
        return 0;
    });
}

// A framebuffer too large for its depth/stencil storage: OSMesaMakeCurrent
// fails, and the context goes on drawing into the buffer it had.
TEST(OutOfMemory, OsmesaResizeFailsAndKeepsTheOldBuffer)
{
    under_limit([] {
        Offscreen t(64, 64);
        CHILD_CHECK(t.ok());
        glClearColor(0, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHILD_CHECK(t.at(5, 5)[1] == 255);
        // 16384 x 16384: the depth+stencil buffer alone is 1 GiB. The colour
        // buffer is the application's; one row is enough to hand over,
        // since softgl must fail before it writes anything.
        static unsigned char one_row[16384 * 4];
        GLboolean ok = OSMesaMakeCurrent(t.ctx, one_row, GL_UNSIGNED_BYTE, 16384, 16384);
        CHILD_CHECK(!ok);
        // Still current with its old 64 x 64 buffer, which keeps its pixels.
        CHILD_CHECK(OSMesaGetCurrentContext() == t.ctx);
        CHILD_CHECK(t.at(5, 5)[1] == 255);
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHILD_CHECK(t.at(5, 5)[0] == 255);
        return 0;
    });
}

} // namespace
