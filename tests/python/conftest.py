"""pytest set-up for tests/python: the softgl package from the source tree
(python/) on the build tree's libraries, as ctest runs it
(tests/python/CMakeLists.txt sets these variables); run by hand, the
defaults are the repository's python/ and build/."""
import os
import sys

ROOT = os.environ.get("SOFTGL_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
os.environ.setdefault("SOFTGL_LIBDIR", os.path.join(ROOT, "build", "lib"))
os.environ.setdefault("SOFTGL_C_TRIANGLE", os.path.join(ROOT, "build", "bin", "python_c_triangle"))
os.environ.setdefault("SOFTGL_PY_WORK", os.path.join(ROOT, "build", "tests", "python", "work"))
if os.path.join(ROOT, "python") not in sys.path:
    sys.path.insert(0, os.path.join(ROOT, "python"))
