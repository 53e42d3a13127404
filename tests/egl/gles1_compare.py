#!/usr/bin/env python3
"""Run an OpenGL ES client (gles1_client.c: ES 1.1, gles2_client.c: ES 2.0)
on softgl and on Mesa and compare the frames.

    gles1_compare.py CLIENT PLATFORM SOFTGL_LIB_DIR|VENDOR_JSON WORKDIR

PLATFORM is surfaceless or x11 (then DISPLAY must name a server, e.g.
under tests/glx/run_x.sh). The softgl run has SOFTGL_LIB_DIR first on
LD_LIBRARY_PATH (softgl's libEGL.so.1 and libGLESv1_CM.so.1 / libGLESv2.so.2), the Mesa run
has it removed; each must pass its own checks and say which renderer drew.
Given a .json file instead of a directory, the softgl run goes through
glvnd: __EGL_VENDOR_LIBRARY_FILENAMES names softgl's vendor library, and
glvnd's own libEGL.so.1 and libGLES*.so dispatch to it.
The frames (96x96) may differ by at most TOL per channel in at most MAX
pixels: both implementations rasterize with the same rules, so the
measured difference today is 0 pixels above 1."""
import os
import subprocess
import sys

TOL, MAX = 2, 0


def load_ppm(path):
    data = open(path, "rb").read()
    magic, size, depth, pixels = data.split(b"\n", 3)
    w, h = map(int, size.split())
    assert magic == b"P6" and depth == b"255" and len(pixels) == w * h * 3, path
    return w, h, pixels


def run(client, platform, out, env, want_renderer, reject_renderer):
    p = subprocess.run([client, platform, out], env=env, capture_output=True, text=True, timeout=60)
    sys.stdout.write(p.stdout + p.stderr)
    if p.returncode != 0:
        raise SystemExit("FAIL: %s exited %d" % (out, p.returncode))
    line = next((l for l in p.stdout.splitlines() if l.startswith("renderer: ")), "")
    if want_renderer not in line or (reject_renderer and reject_renderer in line):
        raise SystemExit("FAIL: %s was drawn by the wrong renderer: %r" % (out, line))


def main():
    client, platform, libdir, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    base = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    if libdir.endswith(".json"):
        soft = dict(base, __EGL_VENDOR_LIBRARY_FILENAMES=libdir)
    else:
        soft = dict(base, LD_LIBRARY_PATH=libdir)
    soft_ppm, mesa_ppm = os.path.join(work, "softgl.ppm"), os.path.join(work, "mesa.ppm")
    run(client, platform, soft_ppm, soft, "softgl", None)
    run(client, platform, mesa_ppm, base, "", "softgl")
    w, h, a = load_ppm(soft_ppm)
    w2, h2, b = load_ppm(mesa_ppm)
    assert (w, h) == (w2, h2)
    off = sum(1 for i in range(w * h) if max(abs(a[3 * i + c] - b[3 * i + c]) for c in range(3)) > TOL)
    print("%s %s: %d of %d pixels differ from Mesa by more than %d" % (os.path.basename(client), platform, off, w * h, TOL))
    if off > MAX:
        raise SystemExit("FAIL: more than %d pixels differ" % MAX)


if __name__ == "__main__":
    main()
