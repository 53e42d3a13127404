"""PyOpenGL's "osmesa" platform on softgl's bundled libraries.

softgl._lib re-points PyOpenGL's registered osmesa plugin here: the
platform is PyOpenGL's own OSMesaPlatform, with its GL (the OSMesa library,
which carries GL too) and GLU libraries replaced by the handles softgl
opened by absolute path. Nothing else changes, so PyOpenGL's OSMesa module
(OpenGL.osmesa) and every GL call work as on Mesa's OSMesa."""
import ctypes

from OpenGL.platform import baseplatform
from OpenGL.platform.osmesa import OSMesaPlatform

from . import _lib


class SoftGLPlatform(OSMesaPlatform):
    # Own CDLL objects (same dlopen handles as softgl._lib's): PyOpenGL sets
    # restype on the functions it takes from them, which must not change
    # the prototypes softgl.context relies on.
    @baseplatform.lazy_property
    def GL(self):
        return ctypes.CDLL(_lib.path("libOSMesa.so.8"), mode=ctypes.RTLD_GLOBAL)

    @baseplatform.lazy_property
    def GLU(self):
        if _lib.glu is None:
            return None
        return ctypes.CDLL(_lib.path("libGLU.so.1"), mode=ctypes.RTLD_GLOBAL)
