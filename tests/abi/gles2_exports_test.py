#!/usr/bin/env python3
"""libGLESv2.so.2's exports are the OpenGL ES 2.0 commands.

    gles2_exports_test.py NM LIST BUILD_LIB_DIR [SYSTEM_LIBGLESV2]

  1. LIST (src/api/gles2_exports.txt, generated from gl.xml's ES 2.0
     feature) is part of what the system's libGLESv2.so.2 (glvnd's, which
     also has ES 3.x) exports, when that library is given;
  2. every name of LIST is defined by libsoftgl.so.0;
  3. softgl's libGLESv2.so.2 exports exactly LIST."""
import subprocess
import sys


def exports(nm, lib):
    out = subprocess.run([nm, "-D", "--defined-only", lib], capture_output=True, text=True, check=True).stdout
    return {f[2] for f in (l.split() for l in out.splitlines()) if len(f) == 3 and f[1] in "TW"}


def main():
    nm, listfile, libdir = sys.argv[1:4]
    names = {l.strip() for l in open(listfile) if l.strip() and not l.startswith("#")}
    bad = []
    if len(sys.argv) > 4:
        system = exports(nm, sys.argv[4])
        if names - system:
            bad.append("not exported by %s: %s" % (sys.argv[4], sorted(names - system)))
    soft = exports(nm, libdir + "/libsoftgl.so.0")
    if names - soft:
        bad.append("not defined by libsoftgl.so.0: %s" % sorted(names - soft))
    ours = exports(nm, libdir + "/libGLESv2.so.2")
    if ours != names:
        bad.append("libGLESv2.so.2 exports %s beyond / lacks %s" % (sorted(ours - names), sorted(names - ours)))
    for b in bad:
        print("FAIL: " + b)
    print("%d ES 2.0 commands, libGLESv2.so.2 exports %d" % (len(names), len(ours)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
