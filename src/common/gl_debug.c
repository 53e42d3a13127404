/* SOFTGL_DEBUG: the error line (see gl_debug.h).
 *
 * The GL command is found on the call stack: libsoftgl.so exports only its
 * entry points (gl*, glX*, OSMesa*), so dladdr() names a frame exactly when
 * the frame is an entry point, and the innermost such frame is the command
 * the client called. Compiled-in callers are not all on the stack: an
 * entry point whose last act is a call may jump to it (a tail call) and
 * leave no frame, and everything is inlined freely. So when the stack has
 * no entry point, the command is taken from the C function that raised the
 * error: sgl_impl_glFoo is glFoo's body (api/dlist_wrap.h), glFoo is
 * itself; any other name is printed as it is. In the static archive the
 * unit tests link there are no dynamic symbols, and that fallback is all. */
#define _GNU_SOURCE
#include "common/gl_debug.h"
#include "common/env.h"

#include <dlfcn.h>
#include <execinfo.h>
#include <stdio.h>
#include <string.h>

atomic_int sgl_gl_debug_state = -1;

bool sgl_gl_debug_read_env(void)
{
    bool on = sgl_env_bool("SOFTGL_DEBUG", false);
    atomic_store_explicit(&sgl_gl_debug_state, on ? 1 : 0, memory_order_relaxed);
    return on;
}

const char *sgl_gl_error_name(GLenum code)
{
    switch (code) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case 0x0506: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case 0x8031: return "GL_TABLE_TOO_LARGE";
    default: return NULL;
    }
}

static bool is_entry_point(const char *name)
{
    /* glBegin, glXSwapBuffers: "gl" then a capital (gluFoo belongs to
     * GLU, another library); OSMesaMakeCurrent. */
    return (name[0] == 'g' && name[1] == 'l' && name[2] >= 'A' && name[2] <= 'Z') ||
           strncmp(name, "OSMesa", 6) == 0;
}

static const char *command_from_stack(void)
{
    void *frames[64];
    int n = backtrace(frames, (int)SGL_ARRAY_SIZE(frames));
    Dl_info self;
    if (!dladdr((void *)command_from_stack, &self)) return NULL;
    for (int i = 1; i < n; i++) {
        /* A return address is just past its call instruction, which may be
         * the last byte of the function (a call to a noreturn function):
         * look up the byte before it. */
        Dl_info info;
        if (!dladdr((char *)frames[i] - 1, &info)) break;
        /* Left softgl: what follows is the client (or GLU) calling us. */
        if (info.dli_fbase != self.dli_fbase) break;
        if (info.dli_sname && is_entry_point(info.dli_sname)) return info.dli_sname;
    }
    return NULL;
}

static const char *command_from_func(const char *func)
{
    return strncmp(func, "sgl_impl_", 9) == 0 ? func + 9 : func;
}

void sgl_gl_debug_report(GLenum code, GLenum kept, const char *func, const char *why)
{
    const char *cmd = command_from_stack();
    if (!cmd) cmd = command_from_func(func);
    char name[16], kept_name[16];
    const char *n = sgl_gl_error_name(code);
    if (!n) snprintf(name, sizeof(name), "0x%04X", code), n = name;
    char kept_text[64];
    if (kept == GL_NO_ERROR) {
        snprintf(kept_text, sizeof(kept_text), "yes");
    } else {
        const char *k = sgl_gl_error_name(kept);
        if (!k) snprintf(kept_name, sizeof(kept_name), "0x%04X", kept), k = kept_name;
        snprintf(kept_text, sizeof(kept_text), "no, %s is pending", k);
    }
    char raised[96] = "";
    if (!why) snprintf(raised, sizeof(raised), "raised in %s", func), why = raised;
    /* One fprintf, so the line is not interleaved with another thread's. */
    fprintf(stderr, "softgl: %s in %s: %s (first error kept: %s)\n", n, cmd, why, kept_text);
}
