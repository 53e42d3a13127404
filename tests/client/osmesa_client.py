#!/usr/bin/env python3
"""A real OSMesa client through PyOpenGL (PYOPENGL_PLATFORM=osmesa).

    osmesa_client.py render OUT.bin      render the scene, write the pixels,
                                         print the mapped GL libraries
    osmesa_client.py compare LIBDIR OUTDIR [MESA_LIBOSMESA]
                                         run "render" with LD_LIBRARY_PATH=LIBDIR
                                         (softgl) and with LD_LIBRARY_PATH unset
                                         (Mesa) in separate processes; check that
                                         the first really loaded LIBDIR's
                                         libsoftgl.so and the second Mesa's
                                         libOSMesa, and compare the pixels.

Exit status 77 means "skipped": PyOpenGL is not importable.
PyOpenGL loads "libOSMesa.so" first by name, which is why softgl's build/lib
must carry the unversioned name too.
"""
import os
import subprocess
import sys

W = H = 128
SKIP = 77
# Mesa's libOSMesa.so.8 as the build found it (tests/CMakeLists.txt, from
# the loader's cache); the default is where the loader would take it from.
MESA = None


def loader_path(soname):
    """The file the dynamic loader maps for soname without LD_LIBRARY_PATH."""
    out = subprocess.run(["/sbin/ldconfig", "-p"], capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.strip().split(" => ")
        if len(parts) == 2 and parts[0].split(" ")[0] == soname:
            return parts[1]
    return None


def mapped_gl_libs():
    """Files mapped into this process whose name looks like a GL library."""
    libs = []
    with open("/proc/self/maps") as f:
        for line in f:
            path = line.split()[-1] if "/" in line else ""
            base = os.path.basename(path)
            if base.startswith(("libOSMesa", "libsoftgl", "libGL.", "libOpenGL")) and path not in libs:
                libs.append(path)
    return libs


def render(out):
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    try:
        from OpenGL import GL, arrays
        from OpenGL import osmesa
    except ImportError as e:
        print(f"SKIP: PyOpenGL is not importable ({e}); pip install PyOpenGL", file=sys.stderr)
        return SKIP
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not ctx:
        print("OSMesaCreateContextExt failed", file=sys.stderr)
        return 1
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
        print("OSMesaMakeCurrent failed", file=sys.stderr)
        return 1

    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, W, 0, H, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    # the course's per-vertex-coloured triangle, exact window coordinates
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0); GL.glVertex3f(8, 8, 0.5)
    GL.glColor3f(0, 1, 0); GL.glVertex3f(120, 16, 0.5)
    GL.glColor3f(0, 0, 1); GL.glVertex3f(56, 120, 0.5)
    GL.glEnd()
    # a flat red triangle in front of it (depth tested), then a quad behind
    GL.glShadeModel(GL.GL_FLAT)
    GL.glColor3ub(220, 40, 40)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex3f(64, 20, 0.0); GL.glVertex3f(110, 100, 0.0); GL.glVertex3f(40, 90, 0.0)
    GL.glEnd()
    GL.glColor3ub(240, 240, 60)
    GL.glRectf(70, 60, 125, 125)  # z = 0: behind the red one, in front of the smooth one
    GL.glFinish()
    pixels = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    data = bytes(pixels) if not isinstance(pixels, bytes) else pixels
    with open(out, "wb") as f:
        f.write(data)
    for lib in mapped_gl_libs():
        print("mapped:", lib)
    print("GL_RENDERER:", GL.glGetString(GL.GL_RENDERER).decode(errors="replace"))
    return 0


def run_side(libdir, out):
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if libdir:
        env["LD_LIBRARY_PATH"] = libdir
    else:
        env.pop("LD_LIBRARY_PATH", None)
    env["PYOPENGL_PLATFORM"] = "osmesa"
    p = subprocess.run([sys.executable, os.path.abspath(__file__), "render", out],
                       env=env, capture_output=True, text=True, timeout=300)
    return p


def compare(libdir, outdir):
    global MESA
    MESA = MESA or loader_path("libOSMesa.so.8")
    if not MESA:
        print("FAIL: Mesa's libOSMesa.so.8 is not known to the loader (tools/setup-deps.sh test installs it)")
        return 1
    os.makedirs(outdir, exist_ok=True)
    libdir = os.path.realpath(libdir)
    a_out, b_out = os.path.join(outdir, "client_softgl.bin"), os.path.join(outdir, "client_mesa.bin")
    b = run_side(None, b_out)
    if b.returncode == SKIP:
        print(b.stderr.strip())
        return SKIP
    if b.returncode != 0:
        print("Mesa side failed:\n" + b.stdout + b.stderr)
        return 1
    a = run_side(libdir, a_out)
    if a.returncode != 0:
        print("softgl side failed:\n" + a.stdout + a.stderr)
        return 1
    print("softgl side:\n" + a.stdout + "Mesa side:\n" + b.stdout)
    ok = True
    want = os.path.realpath(os.path.join(libdir, "libsoftgl.so"))
    a_maps = [l.split(": ", 1)[1] for l in a.stdout.splitlines() if l.startswith("mapped: ")]
    b_maps = [l.split(": ", 1)[1] for l in b.stdout.splitlines() if l.startswith("mapped: ")]
    if want not in a_maps:
        print(f"FAIL: softgl side did not map {want}: {a_maps}")
        ok = False
    if any(os.path.realpath(m) == os.path.realpath(MESA) for m in a_maps):
        print(f"FAIL: softgl side also mapped Mesa's libOSMesa: {a_maps}")
        ok = False
    if os.path.realpath(MESA) not in b_maps:
        print(f"FAIL: Mesa side did not map {os.path.realpath(MESA)}: {b_maps}")
        ok = False
    pa, pb = open(a_out, "rb").read(), open(b_out, "rb").read()
    if len(pa) != W * H * 4 or len(pb) != W * H * 4:
        print(f"FAIL: glReadPixels sizes {len(pa)} / {len(pb)}, expected {W * H * 4}")
        return 1
    diffs = [max(abs(pa[i + c] - pb[i + c]) for c in range(4)) for i in range(0, len(pa), 4)]
    n = len(diffs)
    differing = sum(d > 0 for d in diffs)
    within1 = sum(d <= 1 for d in diffs)
    print(f"pixels: {differing} of {n} differ, max channel diff {max(diffs)}, "
          f"within +-1: {100.0 * within1 / n:.3f}% (need 99.9%)")
    # same tolerance as the smooth-shading reference scenes (issue 2)
    if within1 < 0.999 * n:
        ok = False
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


def main(argv):
    if len(argv) == 3 and argv[1] == "render":
        return render(argv[2])
    if len(argv) in (4, 5) and argv[1] == "compare":
        global MESA
        if len(argv) == 5:
            MESA = argv[4]
        return compare(argv[2], argv[3])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
