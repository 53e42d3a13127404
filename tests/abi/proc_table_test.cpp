// The weak references of src/api/proc_table.c on a real link.
//
// The table refers to every entry point through a weak, protected-visibility
// declaration (see the comment in proc_table.c). What that must give, and
// what is checked here on two shared libraries linked like libsoftgl:
//  - an entry is the function's address when the library defines it ...
//  - ... and that function is still exported (dlsym finds it): a *hidden*
//    reference would have made the definition hidden too;
//  - an entry is NULL when the library does not define the function, even
//    though the process has other definitions of that name -- the test
//    program exports glBegin and glVertex3f, and the system libGL.so.1 is
//    loaded RTLD_GLOBAL before the library;
//  - extension names fall back to the core function;
//  - the names are sorted, so the binary search finds each of them.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

extern "C" {
// Application functions with GL names, visible to the dynamic linker
// (the executable is linked with ENABLE_EXPORTS).
__attribute__((visibility("default"), used)) void glBegin(void) {}
__attribute__((visibility("default"), used)) void glVertex3f(void) {}
}

namespace {

const char *const kNames[] = {
#include "proc_names.inc"
};

struct Lib {
    void *handle = nullptr;
    void *(*lookup)(const char *) = nullptr;
    explicit Lib(const char *path)
    {
        handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (handle)
            lookup = reinterpret_cast<void *(*)(const char *)>(
                dlsym(handle, "softgl_test_proc_lookup"));
    }
    ~Lib()
    {
        if (handle)
            dlclose(handle);
    }
};

// Another GL implementation in the process, loaded globally first, as a
// program linked with both would have it. Absent on some machines: then the
// test still covers the executable's own glBegin.
void *LoadSystemGL()
{
    static void *gl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
    return gl;
}

TEST(ProcTable, NamesAreStrictlySorted)
{
    const size_t n = sizeof kNames / sizeof kNames[0];
    ASSERT_GT(n, 700u);
    for (size_t i = 1; i < n; i++)
        EXPECT_LT(std::strcmp(kNames[i - 1], kNames[i]), 0)
            << kNames[i - 1] << " / " << kNames[i];
}

TEST(ProcTable, EveryDefinedFunctionIsFoundAndStaysExported)
{
    LoadSystemGL();
    Lib lib(SGL_PROCTAB_ALL);
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    ASSERT_NE(lib.lookup, nullptr);
    for (const char *name : kNames) {
        void *exported = dlsym(lib.handle, name);
        ASSERT_NE(exported, nullptr) << name << " is not exported";
        EXPECT_EQ(lib.lookup(name), exported) << name;
    }
}

TEST(ProcTable, UndefinedFunctionsAreNullEvenIfTheProcessHasThem)
{
    void *sysgl = LoadSystemGL();
    if (sysgl) {
        ASSERT_NE(dlsym(sysgl, "glVertex3f"), nullptr);
    }
    ASSERT_NE(dlsym(RTLD_DEFAULT, "glBegin"), nullptr)
        << "the test program should export its own glBegin";

    Lib lib(SGL_PROCTAB_FEW);
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    ASSERT_NE(lib.lookup, nullptr);

    EXPECT_EQ(lib.lookup("glBegin"), nullptr);
    EXPECT_EQ(lib.lookup("glVertex3f"), nullptr);
    EXPECT_EQ(lib.lookup("glXGetProcAddress"), nullptr);
    EXPECT_EQ(lib.lookup("OSMesaCreateContext"), nullptr);
    size_t non_null = 0;
    for (const char *name : kNames)
        non_null += lib.lookup(name) != nullptr;
    // glClear, glActiveTexture, and glActiveTextureARB through the fallback.
    EXPECT_EQ(non_null, 3u);
}

TEST(ProcTable, DefinedFunctionIsTheLibrarysOwnAndCallable)
{
    Lib lib(SGL_PROCTAB_FEW);
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    void *clear = lib.lookup("glClear");
    ASSERT_NE(clear, nullptr);
    EXPECT_EQ(clear, dlsym(lib.handle, "glClear"));
    Dl_info info{};
    ASSERT_NE(dladdr(clear, &info), 0);
    EXPECT_NE(std::string(info.dli_fname).find("abi_proctab_few"), std::string::npos)
        << info.dli_fname;

    auto calls = reinterpret_cast<int (*)(void)>(dlsym(lib.handle, "softgl_test_clear_calls"));
    ASSERT_NE(calls, nullptr);
    int before = calls();
    reinterpret_cast<void (*)(void)>(clear)();
    EXPECT_EQ(calls(), before + 1);
}

TEST(ProcTable, ExtensionNameFallsBackToCoreFunction)
{
    Lib lib(SGL_PROCTAB_FEW);
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    void *core = dlsym(lib.handle, "glActiveTexture");
    ASSERT_NE(core, nullptr);
    EXPECT_EQ(lib.lookup("glActiveTexture"), core);
    EXPECT_EQ(lib.lookup("glActiveTextureARB"), core);
    // No core function defined behind this one: stays NULL.
    EXPECT_EQ(lib.lookup("glClientActiveTextureARB"), nullptr);
}

TEST(ProcTable, UnknownNamesAreNull)
{
    Lib lib(SGL_PROCTAB_ALL);
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    EXPECT_EQ(lib.lookup(nullptr), nullptr);
    EXPECT_EQ(lib.lookup(""), nullptr);
    EXPECT_EQ(lib.lookup("gl"), nullptr);
    EXPECT_EQ(lib.lookup("glClea"), nullptr);
    EXPECT_EQ(lib.lookup("glClearr"), nullptr);
    EXPECT_EQ(lib.lookup("glclear"), nullptr);
    EXPECT_EQ(lib.lookup("glBindProgramARB"), nullptr);  // ARB_vertex_program: not an extension of ours
    EXPECT_EQ(lib.lookup("glBindVertexArray"), nullptr);  // GL 3.0
    EXPECT_EQ(lib.lookup("sgl_proc_lookup"), nullptr);
    // First and last entries, the edges of the binary search.
    const size_t n = sizeof kNames / sizeof kNames[0];
    EXPECT_NE(lib.lookup(kNames[0]), nullptr);
    EXPECT_NE(lib.lookup(kNames[n - 1]), nullptr);
}

}  // namespace
