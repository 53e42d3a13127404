"""The wheel: `python -m build --wheel` from the repository, installed with
pip in a fresh venv (no system site-packages), used from outside the source
tree with no environment variables: softgl, PyOpenGL on it and the course
API work, and no library of the system's Mesa is mapped."""
import glob
import os
import shutil
import subprocess
import sys
import textwrap
import zipfile

import pytest

from test_context import MAPS_CHECK

ROOT = os.environ.get("SOFTGL_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WORK = os.environ["SOFTGL_PY_WORK"]
DIST = os.path.join(WORK, "dist")
VENV = os.path.join(WORK, "venv")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert r.returncode == 0, "%s\n%s\n%s" % (" ".join(cmd), r.stdout[-4000:], r.stderr[-4000:])
    return r


def bare_env():
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "SOFTGL_LIBDIR", "PYOPENGL_PLATFORM", "LD_LIBRARY_PATH", "LD_PRELOAD",
                        "VIRTUAL_ENV", "PYTHONHOME")}
    return env


@pytest.fixture(scope="module")
def wheel():
    shutil.rmtree(DIST, ignore_errors=True)
    # --no-isolation: the build requirements (scikit-build-core) come from
    # this Python (tools/setup-deps.sh); build-dir keeps the CMake tree, so
    # a second run only relinks.
    run([sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", DIST,
         "-C", "build-dir=" + os.path.join(WORK, "wheel-build"), ROOT], env=bare_env())
    wheels = glob.glob(os.path.join(DIST, "softgl-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.fixture(scope="module")
def venv_python(wheel):
    shutil.rmtree(VENV, ignore_errors=True)
    run([sys.executable, "-m", "venv", VENV], env=bare_env())
    py = os.path.join(VENV, "bin", "python")
    run([py, "-m", "pip", "install", "-q", "--disable-pip-version-check", wheel, "PyOpenGL"], env=bare_env())
    return py


def test_wheel_bundles_the_libraries(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for lib in ("libsoftgl.so.0", "libOSMesa.so.8", "libGL.so.1", "libGLU.so.1"):
        assert "softgl/_libs/" + lib in names
    assert "softgl/__init__.py" in names and "softgl/course.py" in names


def test_fresh_venv_maps_no_system_mesa(venv_python, tmp_path):
    r = subprocess.run([venv_python, "-c", MAPS_CHECK.format(first="import softgl")], env=bare_env(),
                       cwd=str(tmp_path), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "foreign: []" in r.stdout
    assert os.path.join(VENV, "lib") in run([venv_python, "-c", "import softgl; print(softgl.LIBDIR)"],
                                            env=bare_env(), cwd=str(tmp_path)).stdout


def test_fresh_venv_course_and_render_many(venv_python, tmp_path):
    script = textwrap.dedent("""
        import numpy as np, softgl
        from softgl import course
        assert course.line_bresenham(0, 0, 5, 2).tolist() == [[0,0],[1,0],[2,1],[3,1],[4,2],[5,2]]
        from OpenGL import GL
        def render(ctx, job):
            GL.glClearColor(job / 4.0, 0, 0, 1)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        # no __main__ guard: the workers do not run this script again
        out = softgl.render_many(render, range(4), processes=2, size=(8, 8), progress=False)
        print([int(o[0, 0, 0]) for o in out])
    """)
    (tmp_path / "s.py").write_text(script)
    r = run([venv_python, str(tmp_path / "s.py")], env=bare_env(), cwd=str(tmp_path))
    assert r.stdout.strip() == "[0, 64, 128, 191]"
