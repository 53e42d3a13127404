#!/usr/bin/env python3
"""Generate src/api/proc_table.c: name -> address of every softgl entry point.

glXGetProcAddress and OSMesaGetProcAddress must answer for every GL, GLX and
OSMesa function softgl provides, and only for those. This script lists every
command of GL 1.0-2.1 and of the extensions in tools/gen_headers.py (from the
Khronos registry), the GLX commands of glx.h (same source), and the OSMesa
functions declared in include/GL/osmesa.h, and writes a sorted table of them
with a binary-search lookup, sgl_proc_lookup().

Usage:
    tools/gen_proc_table.py [--gl-xml PATH/gl.xml] [--glx-xml PATH/glx.xml]
                            [--out src/api/proc_table.c]
(default registry: third_party/khronos/, see tools/gen_headers.py)

How an entry can be NULL while softgl is being written: see the comment the
script writes at the top of the table (TRICK_COMMENT).
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_headers as gh  # noqa: E402  (shares the lists and the parser)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

# softgl's own entry points (include/softgl/softgl.h), which no registry
# lists: glXGetProcAddress and eglGetProcAddress find them too.
SOFTGL_FUNCTIONS = ["softglHiddenSurface"]

# Aliases the registry does not record (glx.xml has no <alias> elements).
EXTRA_ALIASES = {
    "glXGetProcAddressARB": "glXGetProcAddress",
}

TRICK_COMMENT = """\
/*
 * Each entry points at a function through a *weak* reference, so an entry
 * is NULL until the function is defined somewhere in libsoftgl and becomes
 * its address as soon as it is: nobody has to keep a list of what is
 * implemented yet.
 *
 * The references are declared with visibility "protected", not "hidden" and
 * not default, for these reasons (ELF gABI, "Symbol Visibility"):
 *  - A weak reference with a non-default visibility must be satisfied inside
 *    the shared object being linked, or the link editor resolves it to 0.
 *    It can never bind to a function of another library (a system libGL
 *    loaded into the same process, or the application's own glFoo).
 *    A default-visibility weak reference would stay undefined in libsoftgl
 *    and the dynamic linker would fill it from any such library at run time.
 *  - The link editor gives a symbol the most constraining visibility among
 *    all its definitions and references. A hidden reference would make the
 *    defined glFoo hidden too, i.e. drop it from libsoftgl's exports.
 *    Protected keeps it exported; what it adds is that references from
 *    inside libsoftgl to glFoo bind to libsoftgl's own definition, which is
 *    what a GetProcAddress table should return anyway.
 * tests/abi/proc_table_test checks all three properties on a real link.
 *
 * The declared type void(void) is only a placeholder: this file includes no
 * GL header, so no other declaration of these names is in sight, and the
 * address is handed back as an untyped pointer for the caller to cast.
 */"""


def osmesa_functions():
    """OSMesa function names, in the order include/GL/osmesa.h declares them."""
    names = []
    with open(os.path.join(ROOT, "include", "GL", "osmesa.h")) as f:
        for line in f:
            m = gh._FUNC_RE.match(line)
            if m:
                names.append(m.group(1))
    if not names:
        raise SystemExit("no functions found in include/GL/osmesa.h")
    return names


def gles1_commands(gles):
    """The OpenGL ES 1.1 commands and, for the OES extensions of an ES
    context, {OES name: ES 1.1 command it is} (the OES names of core
    commands have no <alias> in the registry: the name without OES)."""
    core = []
    for fname in gh.GLES1_FEATURES:
        core += gles.requirements(gles.feature(fname), gh.GLES1_PROFILE)[1]
    extra, aliases = [], {}
    for xname in gh.GLES1_EXTENSIONS:
        for c in gles.requirements(gles.extension(xname), gh.GLES1_PROFILE)[1]:
            if c.endswith("OES") and c[:-3] in core:
                aliases[c] = c[:-3]
            elif c not in core:
                extra.append(c)
    return core, extra, aliases


def gles1_exports(gles):
    """Sorted names libGLESv1_CM.so.1 exports."""
    core, _, _ = gles1_commands(gles)
    names = set(core)
    for xname in gh.GLES1_LIBRARY_EXTENSIONS:
        names |= set(gles.requirements(gles.extension(xname), gh.GLES1_PROFILE)[1])
    return sorted(names)


def gles2_commands(gles2):
    """The OpenGL ES 2.0 commands (sorted): libGLESv2.so.2's exports."""
    names = set()
    for fname in gh.GLES2_FEATURES:
        names |= set(gles2.requirements(gles2.feature(fname), gh.GLES2_PROFILE)[1])
    return sorted(names)


def collect(gl, glx, gles, gles2):
    """{name: alias-or-None} for every entry point of the table."""
    entries = {}
    for fname in gh.GL_FEATURES:
        for c in gl.requirements(gl.feature(fname))[1]:
            entries[c] = None
    core = set(entries)
    for xname in gh.GL_EXTENSIONS:
        for c in gl.requirements(gl.extension(xname))[1]:
            if c in core:
                continue  # same entry point as the core one
            alias = gl.commands[c].alias
            entries[c] = alias if alias in core else None
    for fname in gh.GLX_FEATURES:
        for c in glx.requirements(glx.feature(fname))[1]:
            entries[c] = None
    for xname in gh.GLX_EXTENSIONS:
        for c in glx.requirements(glx.extension(xname))[1]:
            entries.setdefault(c, None)
    core, extra, aliases = gles1_commands(gles)
    for c in core + extra:
        entries.setdefault(c, None)
    for name, alias in aliases.items():
        if name not in entries or entries[name] is None:
            entries[name] = alias
    for c in gles2_commands(gles2):
        entries.setdefault(c, None)
    for name, alias in EXTRA_ALIASES.items():
        if name in entries and alias in entries:
            entries[name] = alias
    for name in osmesa_functions():
        entries[name] = None
    for name in SOFTGL_FUNCTIONS:
        entries[name] = None
    return entries


def write_table(entries, sources, out):
    # Python sorts str by code point; for these ASCII names that is exactly
    # strcmp() order, which the binary search below relies on.
    names = sorted(entries)
    o = ["/*",
         " * proc_table.c -- part of softgl.",
         " *",
         " * GENERATED FILE, do not edit: produced by tools/gen_proc_table.py",
         " * from the Khronos registry (gl.xml, glx.xml; the command names are",
         " * facts of the specification) and from include/GL/osmesa.h.",
         " *"]
    for reg in sources:
        o.append(" * %s sha256 %s" % (os.path.basename(reg.path), reg.sha256))
    o += [" */",
          "#include <stddef.h>",
          "#include <string.h>",
          "",
          '#include "proc_table.h"',
          "",
          TRICK_COMMENT,
          '#define SGL_WEAK_REF __attribute__((weak, visibility("protected")))',
          ""]
    for n in names:
        o.append("extern void %s(void) SGL_WEAK_REF;" % n)
    o += ["",
          "struct sgl_proc {",
          "    const char *name;",
          "    void (*fn)(void);",
          "    /* Extension name of a core function (glActiveTextureARB ->",
          "     * glActiveTexture): used when softgl defines only the core one. */",
          "    void (*core)(void);",
          "};",
          "",
          "/* Sorted by strcmp() for the binary search. */",
          "static const struct sgl_proc sgl_procs[] = {"]
    for n in names:
        o.append('    {"%s", %s, %s},' % (n, n, entries[n] or "NULL"))
    o += ["};",
          "",
          "void *sgl_proc_lookup(const char *name)",
          "{",
          "    if (name == NULL)",
          "        return NULL;",
          "    size_t lo = 0, hi = sizeof sgl_procs / sizeof sgl_procs[0];",
          "    while (lo < hi) {",
          "        size_t mid = lo + (hi - lo) / 2;",
          "        int c = strcmp(name, sgl_procs[mid].name);",
          "        if (c == 0) {",
          "            void (*fn)(void) = sgl_procs[mid].fn ? sgl_procs[mid].fn",
          "                                                 : sgl_procs[mid].core;",
          "            /* POSIX (dlsym) guarantees function and object pointers",
          "             * convert to each other; GetProcAddress relies on it. */",
          "            return (void *)fn;",
          "        }",
          "        if (c < 0)",
          "            hi = mid;",
          "        else",
          "            lo = mid + 1;",
          "    }",
          "    return NULL;",
          "}"]
    gh.emit(out, "\n".join(o) + "\n")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", default=gh.DEFAULT_GL_XML)
    ap.add_argument("--glx-xml", default=gh.DEFAULT_GLX_XML)
    ap.add_argument("--out", default=os.path.join(ROOT, "src", "api", "proc_table.c"))
    ap.add_argument("--gles2-exports", default=None,
                    help="also write the names libGLESv2.so.2 exports (default: "
                         "gles2_exports.txt beside --out)")
    ap.add_argument("--gles1-exports", default=None,
                    help="also write the names libGLESv1_CM.so.1 exports (default: "
                         "gles1_exports.txt beside --out)")
    args = ap.parse_args(argv)
    gl = gh.Registry(args.gl_xml, "gl")
    glx = gh.Registry(args.glx_xml, "glx")
    gles = gh.Registry(args.gl_xml, "gles1")
    gles2 = gh.Registry(args.gl_xml, "gles2")
    entries = collect(gl, glx, gles, gles2)
    write_table(entries, [gl, glx], args.out)
    exports = args.gles1_exports or os.path.join(os.path.dirname(args.out), "gles1_exports.txt")
    gh.emit(exports, "# GENERATED FILE, do not edit: tools/gen_proc_table.py from gl.xml's\n"
                     "# gles1 feature (common profile) and GL_OES_point_size_array: the\n"
                     "# exports of libGLESv1_CM.so.1 (cmake/gen_filter_stubs.cmake NAMES_FILE).\n" +
            "".join(n + "\n" for n in gles1_exports(gles)))
    exports2 = args.gles2_exports or os.path.join(os.path.dirname(args.out), "gles2_exports.txt")
    gh.emit(exports2, "# GENERATED FILE, do not edit: tools/gen_proc_table.py from gl.xml's\n"
                      "# gles2 feature GL_ES_VERSION_2_0: the exports of libGLESv2.so.2\n"
                      "# (cmake/gen_filter_stubs.cmake NAMES_FILE).\n" +
            "".join(n + "\n" for n in gles2_commands(gles2)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
