#!/usr/bin/env python3
"""libGLESv1_CM.so.1's exports are the OpenGL ES 1.1 library ABI.

    gles1_exports_test.py NM LIST BUILD_LIB_DIR [SYSTEM_LIBGLESV1_CM]

  1. LIST (src/api/gles1_exports.txt, generated from gl.xml) names exactly
     what the system's libGLESv1_CM.so.1 (glvnd's, the Khronos ABI) exports,
     when that library is given;
  2. softgl's libGLESv1_CM.so.1 is a filter on libsoftgl.so.0 and exports
     exactly the names of LIST that libsoftgl.so.0 defines, nothing else;
  3. every name of LIST is defined by libsoftgl.so.0, except those in
     PENDING (each with the work that brings it), which must then be
     missing: a pending name that arrived must be taken off the list."""
import subprocess
import sys

PENDING = {}


def exports(nm, lib):
    out = subprocess.run([nm, "-D", "--defined-only", lib], capture_output=True, text=True, check=True).stdout
    return {f[2] for f in (l.split() for l in out.splitlines()) if len(f) == 3 and f[1] in "TW"}


def main():
    nm, listfile, libdir = sys.argv[1:4]
    names = {l.strip() for l in open(listfile) if l.strip() and not l.startswith("#")}
    bad = []
    if len(sys.argv) > 4:
        system = {n for n in exports(nm, sys.argv[4]) if n.startswith("gl")}
        if system != names:
            bad.append("the list differs from %s: only in the list %s, only there %s"
                       % (sys.argv[4], sorted(names - system), sorted(system - names)))
    soft = exports(nm, libdir + "/libsoftgl.so.0")
    ours = exports(nm, libdir + "/libGLESv1_CM.so.1")
    if ours != names & soft:
        bad.append("libGLESv1_CM.so.1 exports %s beyond / lacks %s"
                   % (sorted(ours - (names & soft)), sorted((names & soft) - ours)))
    missing = names - soft
    for n in sorted(missing - set(PENDING)):
        bad.append("libsoftgl.so.0 does not define %s" % n)
    for n in sorted(set(PENDING) - missing):
        bad.append("%s is defined now: take it off PENDING" % n)
    for n in sorted(missing & set(PENDING)):
        print("pending: %s (%s)" % (n, PENDING[n]))
    readelf = subprocess.run(["readelf", "-d", libdir + "/libGLESv1_CM.so.1"], capture_output=True, text=True).stdout
    if "[libsoftgl.so.0]" not in readelf or "[libGLESv1_CM.so.1]" not in readelf:
        bad.append("libGLESv1_CM.so.1 is not a filter on libsoftgl.so.0 with SONAME libGLESv1_CM.so.1")
    for b in bad:
        print("FAIL:", b)
    print("libGLESv1_CM.so.1: %d of the %d OpenGL ES 1.1 entry points" % (len(ours), len(names)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
