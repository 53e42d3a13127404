#!/usr/bin/env python3
"""Proves the header ABI check can fail: the check of tests/abi compiles our
headers and the system's into one translation unit and relies on the C
compiler to reject every difference. A check that never fails proves nothing,
so this script copies include/GL, breaks one thing at a time (a prototype, a
pointer typedef, an enum value, a scalar typedef, an OSMesa value), and
requires the generated check to stop compiling for each break -- and to
compile for the unbroken copy.

Usage: mutation_test.py CC GEN_HEADERS_PY HEADERS_DIR WORK_DIR
"""

import os
import shutil
import subprocess
import sys

# (header, text as generated, broken text). Each is an ABI difference that
# a program would hit: a wrong type, a lost const, a wrong value.
MUTATIONS = [
    ("gl.h", "glClear (GLbitfield mask)", "glClear (GLshort mask)"),
    ("gl.h",  # a lost const
     "glTexImage2D (GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels)",
     "glTexImage2D (GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, void *pixels)"),
    ("gl.h", "glGetString (GLenum name)", "glGetString (GLuint *name)"),
    ("gl.h", "#define GL_LINE_LOOP 0x0002", "#define GL_LINE_LOOP 0x0003"),
    ("gl.h", "typedef signed char GLbyte;", "typedef char GLbyte;"),
    ("gl.h", "typedef signed long int GLintptr;\ntypedef signed long int GLsizeiptr;\n#endif",
     "typedef int GLintptr;\ntypedef signed long int GLsizeiptr;\n#endif"),
    ("gl.h", "(APIENTRYP PFNGLDRAWRANGEELEMENTSPROC) (GLenum mode",
     "(APIENTRYP PFNGLDRAWRANGEELEMENTSPROC) (GLint mode"),
    ("glext.h", "#define GL_TEXTURE0_ARB 0x84C0", "#define GL_TEXTURE0_ARB 0x84C1"),
    ("glext.h", "glBlendColorEXT (GLfloat red", "glBlendColorEXT (GLdouble red"),
    ("glx.h", "glXSwapIntervalSGI (int interval)", "glXSwapIntervalSGI (unsigned interval)"),
    ("glx.h", "typedef XID GLXDrawable;", "typedef int GLXDrawable;"),
    ("glx.h", "#define GLX_RGBA 4", "#define GLX_RGBA 5"),
    # Names the system does not know cannot be compared: caught by coverage.
    ("glext.h", "(APIENTRYP PFNGLBLENDCOLOREXTPROC)", "(APIENTRYP PFNGLBLENDCOLOREXTPROCX)"),
    ("glx.h", "GLAPI int glXSwapIntervalSGI (", "GLAPI int glXSwapIntervalSGIX ("),
    ("osmesa.h", "#define OSMESA_BGRA 0x1", "#define OSMESA_BGRA 0x3"),
    ("osmesa.h", "typedef void (*OSMESAproc)();", "typedef void (*OSMESAproc)(void);"),
    ("osmesa.h", "OSMesaPostprocess(OSMesaContext osmesa, const char *filter",
     "OSMesaPostprocess(OSMesaContext osmesa, char *filter"),
]


def compiles(cc, gen, hdir, work, tag):
    """Generate both parts of the check (abi_check.c, abi_coverage.c) from
    the headers in hdir; True if both compile."""
    check_c = os.path.join(work, "check_%s.c" % tag)
    cover_c = os.path.join(work, "coverage_%s.c" % tag)
    subprocess.run([sys.executable, gen, "--abi-check", check_c,
                    "--abi-coverage", cover_c, "--headers-dir", hdir],
                   check=True, stdout=subprocess.DEVNULL)
    log = ""
    for src in (check_c, cover_c):
        r = subprocess.run([cc, "-std=c11", "-fsyntax-only", src],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
        log += r.stdout
        if r.returncode != 0:
            return False, log
    return True, log


def main():
    cc, gen, headers, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    ok, log = compiles(cc, gen, headers, work, "clean")
    if not ok:
        print("the unmodified headers do not pass the check:\n" + log)
        return 1
    failures = 0
    for i, (hname, good, bad) in enumerate(MUTATIONS):
        hdir = os.path.join(work, "mut%d" % i)
        shutil.rmtree(hdir, ignore_errors=True)
        shutil.copytree(headers, hdir)
        path = os.path.join(hdir, hname)
        with open(path) as f:
            text = f.read()
        if text.count(good) != 1:
            print("mutation %d: %r occurs %d times in %s (test out of date)"
                  % (i, good, text.count(good), hname))
            failures += 1
            continue
        with open(path, "w") as f:
            f.write(text.replace(good, bad))
        ok, log = compiles(cc, gen, hdir, work, "mut%d" % i)
        first = next((l for l in log.splitlines() if "error" in l), "")
        if ok:
            print("NOT DETECTED: %s: %r -> %r" % (hname, good, bad))
            failures += 1
        else:
            print("detected: %s: %s" % (hname, first.strip()[:160]))
    print("%d of %d mutations detected" % (len(MUTATIONS) - failures,
                                           len(MUTATIONS)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
