"""softgl: offscreen OpenGL 2.1 in software, and the course's raster algorithms.

Import softgl before OpenGL: it loads its bundled libraries by absolute path
and makes PyOpenGL's osmesa platform use them (PYOPENGL_PLATFORM=osmesa is
set when no platform was chosen), so nothing of the system's Mesa is loaded.
"""
from . import _lib

if not _lib.install_pyopengl_platform() and not _lib.pyopengl_uses_softgl() and "OpenGL.platform" in __import__(
        "sys").modules:
    import warnings

    warnings.warn("softgl was imported after PyOpenGL chose its platform: PyOpenGL does not draw with softgl's "
                  "libraries in this process (import softgl before OpenGL)", RuntimeWarning, stacklevel=2)

from .context import Context, GLError, GL_ERROR_NAMES  # noqa: E402
from .render_many import render_many, JobError, RenderManyError  # noqa: E402
from . import course  # noqa: E402

try:
    from importlib.metadata import version as _version
    __version__ = _version("softgl")
except Exception:  # run from the source tree (SOFTGL_LIBDIR), not installed
    __version__ = "unknown"
LIBDIR = _lib.LIBDIR
pyopengl_uses_softgl = _lib.pyopengl_uses_softgl

__all__ = ["Context", "GLError", "GL_ERROR_NAMES", "render_many", "JobError", "RenderManyError", "course", "LIBDIR",
           "pyopengl_uses_softgl"]
