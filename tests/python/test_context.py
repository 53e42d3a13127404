"""softgl.Context and PyOpenGL on it: the same scene through PyOpenGL and
from C (python_c_triangle) gives the same bytes; importing softgl first is
all it takes for PyOpenGL to use softgl's libraries (checked in
/proc/self/maps, with a control that shows the check can fail); GL errors
raise with the GL error's name."""
import os
import struct
import subprocess
import sys
import textwrap
import zlib

import numpy as np
import pytest

import softgl  # before OpenGL
from OpenGL import GL

HERE = os.path.dirname(os.path.abspath(__file__))
W, H = 96, 72  # c_triangle.c's size


def draw_scene():
    """c_triangle.c's scene, call for call."""
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex3f(-0.9, -0.8, 0.5)
    GL.glColor3f(0.0, 1.0, 0.0)
    GL.glVertex3f(0.8, -0.6, 0.5)
    GL.glColor3f(0.0, 0.0, 1.0)
    GL.glVertex3f(0.1, 0.9, 0.5)
    GL.glColor3f(1.0, 1.0, 0.0)
    GL.glVertex3f(-0.5, 0.6, -0.2)
    GL.glVertex3f(0.7, 0.4, 0.9)
    GL.glVertex3f(-0.2, -0.9, 0.0)
    GL.glEnd()


def c_image(tmp_path):
    out = tmp_path / "c.rgba"
    subprocess.run([os.environ["SOFTGL_C_TRIANGLE"], str(out)], check=True)
    return np.frombuffer(out.read_bytes(), np.uint8).reshape(H, W, 4)[::-1]  # OSMesa: bottom row first


def test_pyopengl_scene_equals_the_c_librarys_image(tmp_path):
    assert softgl.pyopengl_uses_softgl()
    with softgl.Context(W, H) as ctx:
        draw_scene()
        ours = ctx.read()
    ref = c_image(tmp_path)
    assert ours.shape == (H, W, 4) and ours.dtype == np.uint8
    assert len(np.unique(ours.reshape(-1, 4), axis=0)) > 100  # smooth shading really drawn
    np.testing.assert_array_equal(ours, ref)


def test_read_depth_and_orientation():
    with softgl.Context(8, 6) as ctx:
        GL.glClearDepth(1.0)
        GL.glClearColor(0, 0, 0, 1)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glColor3f(1, 1, 1)
        GL.glRectf(-1, 0, 1, 1)  # the top half, at z = 0 (depth 0.5)
        img, depth = ctx.read(), ctx.read_depth()
    assert depth.shape == (6, 8) and depth.dtype == np.float32
    np.testing.assert_allclose(depth[:3], 0.5, atol=1e-6)  # top row first
    np.testing.assert_array_equal(depth[3:], 1.0)
    assert (img[:3, :, :3] == 255).all() and (img[3:, :, :3] == 0).all()


def test_gl_errors_raise_with_their_name():
    ctx = softgl.Context(4, 4)
    softgl._lib.softgl.glEnable(0x1234)  # straight to the C library: no PyOpenGL checking
    with pytest.raises(softgl.GLError, match="GL_INVALID_ENUM"):
        ctx.check_errors()
    ctx.check_errors()  # cleared
    ctx.close()


def test_context_manager_nests_and_alpha_false():
    a = softgl.Context(4, 4)
    with a:
        GL.glClearColor(1, 0, 0, 1)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        with softgl.Context(2, 3, alpha=False, depth_bits=0, stencil_bits=0) as b:
            GL.glClearColor(0, 1, 0, 1)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            assert b.read().shape == (3, 2, 3)
            assert GL.glGetIntegerv(GL.GL_ALPHA_BITS) == 0
            with pytest.raises(RuntimeError, match="no depth buffer"):
                b.read_depth()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)  # a is current again
    assert (a.read()[..., :3] == [255, 0, 0]).all()


@pytest.mark.parametrize("kwargs,exc,text", [
    (dict(width=0, height=4), ValueError, "width=0"),
    (dict(width=4.0, height=4), TypeError, "width must be an int"),
    (dict(width=4, height=4, depth_bits=40), ValueError, "depth_bits=40"),
])
def test_context_arguments(kwargs, exc, text):
    with pytest.raises(exc, match=text):
        softgl.Context(**kwargs)


def png_pixels(data):
    """A minimal PNG reader for the file softgl writes (8-bit, filter 0)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype = ihdr[:4]
    c = {6: 4, 2: 3}[ctype]
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(h, 1 + w * c)
    assert (raw[:, 0] == 0).all()
    return raw[:, 1:].reshape(h, w, c)


def test_save_png_and_repr_png(tmp_path):
    with softgl.Context(W, H) as ctx:
        draw_scene()
        ctx.save_png(tmp_path / "f.png")
        np.testing.assert_array_equal(png_pixels((tmp_path / "f.png").read_bytes()), ctx.read())
        np.testing.assert_array_equal(png_pixels(ctx._repr_png_()), ctx.read())


# ---- no system Mesa in the process --------------------------------------------------
MAPS_CHECK = textwrap.dedent("""
    import os, sys
    {first}
    from OpenGL import GL, osmesa
    import softgl
    ctx = softgl.Context(16, 16)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    from OpenGL import GLU
    GLU.gluErrorString(GL.GL_INVALID_ENUM)
    osmesa.OSMesaGetCurrentContext()
    libdir = os.path.realpath(softgl.LIBDIR)
    mapped = set(l.split()[-1] for l in open("/proc/self/maps") if "/" in l)
    gl_like = ("libGL", "libOSMesa", "libGLX", "libglapi", "libOpenGL", "libEGL", "libGLU", "_dri", "libgallium",
               "libLLVM", "libdrm", "libglvnd", "mesa")
    foreign = sorted(p for p in mapped if any(k in os.path.basename(p) for k in gl_like)
                     and os.path.dirname(os.path.realpath(p)) != libdir)
    ours = os.path.join(libdir, "libsoftgl.so.0") in {{os.path.realpath(p) for p in mapped}} or \\
        any(os.path.dirname(os.path.realpath(p)) == libdir and "libsoftgl" in p for p in mapped)
    print("foreign:", foreign)
    print("softgl mapped:", ours, "pyopengl uses softgl:", softgl.pyopengl_uses_softgl())
    sys.exit(0 if (not foreign and ours and softgl.pyopengl_uses_softgl()) else 1)
""")


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "LD_LIBRARY_PATH", "LD_PRELOAD")}
    # this softgl (the source tree's, as imported here), SOFTGL_LIBDIR kept
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(softgl.__file__)))
    env["PYTHONPATH"] = os.pathsep.join([package_parent] + [p for p in [env.get("PYTHONPATH")] if p])
    env.update(extra)
    return env


def run_maps_check(first, env, python=sys.executable, cwd=None):
    return subprocess.run([python, "-c", MAPS_CHECK.format(first=first)], env=env, cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_importing_softgl_first_maps_no_system_mesa():
    r = run_maps_check("import softgl", clean_env())
    assert r.returncode == 0, r.stdout + r.stderr
    assert "foreign: []" in r.stdout


def system_osmesa():
    try:
        out = subprocess.run(["ldconfig", "-p"], capture_output=True, text=True).stdout
    except OSError:
        return False
    return "libOSMesa.so " in out or "libOSMesa.so.8 " in out


@pytest.mark.skipif(not system_osmesa(), reason="no system libOSMesa: the control has nothing to find")
def test_control_pyopengl_first_does_map_system_mesa():
    # OpenGL imported before softgl picks its platform without softgl: the
    # same check must then see Mesa's libOSMesa (so the check above can fail).
    r = run_maps_check("", clean_env(PYOPENGL_PLATFORM="osmesa"))
    assert r.returncode == 1, r.stdout + r.stderr
    assert "libOSMesa" in r.stdout and "pyopengl uses softgl: False" in r.stdout
    assert "RuntimeWarning: softgl was imported after PyOpenGL chose its platform" in r.stderr
