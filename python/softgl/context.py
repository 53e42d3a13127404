"""softgl.Context: an offscreen GL context on softgl's OSMesa.

The colour buffer is a numpy array owned by the Context (OSMesa renders into
the caller's memory); OSMesa's default OSMESA_Y_UP keeps GL's order, row 0 at
the bottom, and read() flips it to the top-row-first order of images."""
import ctypes
import threading

import numpy as np

from . import _lib, _png

_L = _lib.softgl

GL_RGBA = 0x1908
GL_RGB = 0x1907
GL_UNSIGNED_BYTE = 0x1401
GL_FLOAT = 0x1406
GL_DEPTH_COMPONENT = 0x1902
GL_PACK_ALIGNMENT = 0x0D05
GL_VERSION = 0x1F02

#: The GL error codes (OpenGL 2.1 spec, table 2.3) and their names.
GL_ERROR_NAMES = {
    0x0500: "GL_INVALID_ENUM",
    0x0501: "GL_INVALID_VALUE",
    0x0502: "GL_INVALID_OPERATION",
    0x0503: "GL_STACK_OVERFLOW",
    0x0504: "GL_STACK_UNDERFLOW",
    0x0505: "GL_OUT_OF_MEMORY",
    0x0506: "GL_INVALID_FRAMEBUFFER_OPERATION",
}


class GLError(RuntimeError):
    """A GL error flag raised while rendering; .names lists every flag set."""

    def __init__(self, codes, where=""):
        self.codes = list(codes)
        self.names = [GL_ERROR_NAMES.get(c, "0x%04X" % c) for c in self.codes]
        super().__init__("%s%s" % (", ".join(self.names), " " + where if where else ""))


_current = threading.local()  # the stack of Contexts made current by `with` on this thread


class Context:
    """An offscreen OpenGL 2.1 context of width x height pixels.

    It is current on the creating thread after construction, and inside a
    ``with`` block (the context that was current before is restored after
    it). PyOpenGL calls made while it is current draw into it when softgl
    was imported before OpenGL.
    """

    def __init__(self, width, height, *, depth_bits=24, stencil_bits=8, alpha=True):
        for name, v, lo, hi in (("width", width, 1, 16384), ("height", height, 1, 16384),
                                ("depth_bits", depth_bits, 0, 32), ("stencil_bits", stencil_bits, 0, 8)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError("softgl.Context: %s must be an int, got %r" % (name, v))
            if not lo <= v <= hi:
                raise ValueError("softgl.Context: %s=%r is not in [%d, %d]" % (name, v, lo, hi))
        self.width, self.height = int(width), int(height)
        self.alpha = bool(alpha)
        channels = 4 if self.alpha else 3
        self._buffer = np.zeros((self.height, self.width, channels), np.uint8)
        self._ctx = _L.OSMesaCreateContextExt(GL_RGBA if self.alpha else GL_RGB, int(depth_bits),
                                              int(stencil_bits), 0, None)
        if not self._ctx:
            raise RuntimeError("OSMesaCreateContextExt failed (depth_bits=%d, stencil_bits=%d)" %
                               (depth_bits, stencil_bits))
        self.depth_bits, self.stencil_bits = int(depth_bits), int(stencil_bits)
        self.make_current()

    # ---- currency -------------------------------------------------------
    def make_current(self):
        self._check_open()
        if not _L.OSMesaMakeCurrent(self._ctx, self._buffer.ctypes.data, GL_UNSIGNED_BYTE, self.width,
                                    self.height):
            raise RuntimeError("OSMesaMakeCurrent failed for a %dx%d context" % (self.width, self.height))

    def __enter__(self):
        stack = getattr(_current, "stack", None)
        if stack is None:
            stack = _current.stack = []
        stack.append(self)
        self.make_current()
        return self

    def __exit__(self, *exc):
        stack = _current.stack
        stack.pop()
        if stack and stack[-1]._ctx:
            stack[-1].make_current()
        return False

    def close(self):
        """Destroys the GL context (it is released first if current)."""
        if self._ctx:
            if _L.OSMesaGetCurrentContext() == self._ctx:
                _L.OSMesaMakeCurrent(None, None, 0, 0, 0)
            _L.OSMesaDestroyContext(self._ctx)
            self._ctx = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the library may be gone
            pass

    def _check_open(self):
        if not self._ctx:
            raise RuntimeError("softgl.Context is closed")

    # ---- errors ---------------------------------------------------------
    def check_errors(self, where=""):
        """Raises GLError naming every GL error flag set (and clears them)."""
        self.make_current()
        codes = []
        while len(codes) < 8:  # one flag per error kind (spec 2.5)
            c = _L.glGetError()
            if c == 0:
                break
            codes.append(c)
        if codes:
            raise GLError(codes, where)

    # ---- pixels ---------------------------------------------------------
    def read(self):
        """The colour buffer as a (height, width, 4) uint8 array (3 channels
        with alpha=False), top row first. A copy."""
        self.make_current()
        _L.glFinish()
        return self._buffer[::-1].copy()

    def read_depth(self):
        """The depth buffer as a (height, width) float32 array in [0, 1],
        top row first."""
        if self.depth_bits == 0:
            raise RuntimeError("softgl.Context has no depth buffer (depth_bits=0)")
        self.make_current()
        out = np.empty((self.height, self.width), np.float32)
        _L.glPixelStorei(GL_PACK_ALIGNMENT, 4)
        _L.glReadPixels(0, 0, self.width, self.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.ctypes.data)
        self.check_errors("in glReadPixels(GL_DEPTH_COMPONENT)")
        return out[::-1].copy()

    def save_png(self, path):
        _png.save(path, self.read())

    def _repr_png_(self):
        return _png.encode(self.read())

    @property
    def gl_version(self):
        self.make_current()
        return _L.glGetString(GL_VERSION).decode()

    def __repr__(self):
        return "<softgl.Context %dx%d%s>" % (self.width, self.height, "" if self._ctx else " closed")
