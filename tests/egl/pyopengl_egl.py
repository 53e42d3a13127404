#!/usr/bin/env python3
"""A headless PyOpenGL client on EGL (PYOPENGL_PLATFORM=egl), no X server.

    pyopengl_egl.py LIBDIR          re-run itself ("render") with DISPLAY
                                    unset and LIBDIR (softgl's build/lib)
                                    first on LD_LIBRARY_PATH, and check it
    pyopengl_egl.py render          the client: EGL_DEFAULT_DISPLAY, a
                                    pbuffer, a GL context, a frame drawn and
                                    read back as a numpy array; prints the
                                    GL libraries this process mapped

The client checks its pixels itself; the parent checks that softgl's
libsoftgl.so was mapped and no Mesa or glvnd library (libEGL_mesa,
libGLdispatch, glvnd's libEGL.so.1.x). Exit status 77: PyOpenGL or numpy
is not importable (tests/egl/DEPENDENCIES, tools/setup-deps.sh).
"""
import os
import subprocess
import sys

W, H = 64, 48
SKIP = 77


def mapped_gl_libs():
    libs = []
    with open("/proc/self/maps") as f:
        for line in f:
            path = line.split()[-1] if "/" in line else ""
            base = os.path.basename(path)
            if base.startswith(("libsoftgl", "libEGL", "libGL", "libOpenGL", "libglapi", "libgallium")) \
                    or base.endswith("_dri.so"):
                if path not in libs:
                    libs.append(path)
    return libs


def render():
    from OpenGL import EGL, GL
    import numpy

    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    assert EGL.eglInitialize(dpy, major, minor), "eglInitialize"
    print("EGL", major.value, minor.value, EGL.eglQueryString(dpy, EGL.EGL_VENDOR).decode())
    attribs = (EGL.EGLint * 13)(EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                                EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
                                EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_NONE)
    configs = (EGL.EGLConfig * 1)()
    n = EGL.EGLint()
    assert EGL.eglChooseConfig(dpy, attribs, configs, 1, n) and n.value == 1, "eglChooseConfig"
    config = configs[0]
    assert EGL.eglBindAPI(EGL.EGL_OPENGL_API), "eglBindAPI"
    pb_attribs = (EGL.EGLint * 5)(EGL.EGL_WIDTH, W, EGL.EGL_HEIGHT, H, EGL.EGL_NONE)
    surface = EGL.eglCreatePbufferSurface(dpy, config, pb_attribs)
    ctx = EGL.eglCreateContext(dpy, config, EGL.EGL_NO_CONTEXT, None)
    assert EGL.eglMakeCurrent(dpy, surface, surface, ctx), "eglMakeCurrent"
    print("GL_RENDERER", GL.glGetString(GL.GL_RENDERER).decode())

    GL.glClearColor(0.0, 0.0, 1.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 1, 0)
    GL.glVertex3f(-1, -1, 0)
    GL.glVertex3f(1, -1, 0)
    GL.glVertex3f(-1, 1, 0)
    GL.glEnd()
    pixels = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    img = numpy.frombuffer(pixels, dtype=numpy.uint8).reshape(H, W, 4)
    # Row 0 is the bottom: yellow at the lower left, blue at the upper right.
    assert tuple(img[2, 2]) == (255, 255, 0, 255), tuple(img[2, 2])
    assert tuple(img[H - 3, W - 3]) == (0, 0, 255, 255), tuple(img[H - 3, W - 3])
    yellow = int(numpy.count_nonzero(numpy.all(img == (255, 255, 0, 255), axis=2)))
    # The half-window triangle: about half the pixels, diagonal included.
    assert abs(yellow - W * H // 2) <= W + H, yellow
    print("yellow pixels", yellow, "of", W * H)
    EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
    EGL.eglDestroySurface(dpy, surface)
    EGL.eglDestroyContext(dpy, ctx)
    EGL.eglTerminate(dpy)
    for lib in mapped_gl_libs():
        print("mapped", lib)


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "render":
        render()
        return 0
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    libdir = os.path.abspath(sys.argv[1])
    for mod in ("OpenGL", "numpy"):
        try:
            __import__(mod)
        except ImportError:
            print("SKIP: Python module %s is not importable" % mod)
            return SKIP
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("EGL_PLATFORM", None)
    env.pop("__EGL_VENDOR_LIBRARY_FILENAMES", None)
    env["PYOPENGL_PLATFORM"] = "egl"
    env["LD_LIBRARY_PATH"] = libdir + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    r = subprocess.run([sys.executable, os.path.abspath(__file__), "render"], env=env,
                       capture_output=True, text=True, timeout=100)
    print(r.stdout, end="")
    print(r.stderr, end="", file=sys.stderr)
    if r.returncode != 0:
        print("FAIL: the client exited with", r.returncode)
        return 1
    mapped = [l.split(" ", 1)[1] for l in r.stdout.splitlines() if l.startswith("mapped ")]
    soft = [p for p in mapped if os.path.basename(p).startswith("libsoftgl.so")]
    foreign = [p for p in mapped if not p.startswith(libdir + "/")]
    if not soft:
        print("FAIL: libsoftgl.so was not mapped")
        return 1
    if foreign:
        print("FAIL: GL libraries from outside %s were mapped: %s" % (libdir, " ".join(foreign)))
        return 1
    print("OK: softgl's EGL and GL only (%s)" % " ".join(os.path.basename(p) for p in mapped))
    return 0


if __name__ == "__main__":
    sys.exit(main())
