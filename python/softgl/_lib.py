"""Loading of softgl's libraries, by absolute path, before anything else can.

The wheel carries libsoftgl.so.0 (the pipeline, the OSMesa front end and the
course API), the drop-in filters libOSMesa.so.8 and libGL.so.1 (ELF DT_FILTER
on libsoftgl.so.0, RUNPATH $ORIGIN) and libGLU.so.1 in softgl/_libs. They are
opened here with RTLD_GLOBAL, so that a later dlopen() of the same SONAME
(libOSMesa.so.8, libGL.so.1, libGLU.so.1) by anybody in the process is given
these objects: glibc matches a name against the SONAMEs of the objects
already loaded before it searches the disk.

That alone does not make PyOpenGL use softgl: its osmesa platform asks for
"libOSMesa.so" first (then libOSMesa.so.9, .8, ...), and an unversioned name
is no loaded object's SONAME, so Mesa's libOSMesa.so (a -dev package's
symlink) would be found on disk. So :func:`install_pyopengl_platform` points
PyOpenGL's registered "osmesa" platform plugin at softgl._pyopengl, whose
libraries are these very handles, and sets PYOPENGL_PLATFORM=osmesa when
the user has not chosen a platform.

A build tree works as well as the wheel: SOFTGL_LIBDIR=/path/to/build/lib
(used by the tests) is searched instead of the package folder.
"""
import ctypes
import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))

#: The folder the libraries are loaded from.
LIBDIR = os.environ.get("SOFTGL_LIBDIR") or os.path.join(_HERE, "_libs")


def path(soname):
    """Absolute path of one of the bundled libraries."""
    return os.path.join(LIBDIR, soname)


def _open(soname):
    path = os.path.join(LIBDIR, soname)
    if not os.path.exists(path):
        raise ImportError(
            "softgl: %s is missing (looked in %s); reinstall the softgl package "
            "(pip install softgl) or set SOFTGL_LIBDIR to a build's lib folder" % (soname, LIBDIR))
    return ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)


#: libsoftgl.so.0 itself: the course API (softgl_*) and GL/OSMesa.
softgl = _open("libsoftgl.so.0")
#: The drop-in names, loaded so that their SONAMEs are taken in this process.
osmesa = _open("libOSMesa.so.8")
gl = _open("libGL.so.1")
try:
    glu = _open("libGLU.so.1")
except ImportError:  # a build without glu/: GLU is optional for PyOpenGL
    glu = None

# ---- the OSMesa and GL entry points the Context uses (from libsoftgl) ------
_c_p = ctypes.c_void_p
softgl.OSMesaCreateContextExt.restype = _c_p
softgl.OSMesaCreateContextExt.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_int, _c_p]
softgl.OSMesaDestroyContext.argtypes = [_c_p]
softgl.OSMesaDestroyContext.restype = None
softgl.OSMesaMakeCurrent.argtypes = [_c_p, _c_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
softgl.OSMesaMakeCurrent.restype = ctypes.c_ubyte
softgl.OSMesaGetCurrentContext.restype = _c_p
softgl.OSMesaGetCurrentContext.argtypes = []
softgl.glGetError.restype = ctypes.c_uint
softgl.glGetError.argtypes = []
softgl.glFinish.restype = None
softgl.glFinish.argtypes = []
softgl.glReadPixels.restype = None
softgl.glReadPixels.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                                ctypes.c_uint, _c_p]
softgl.glPixelStorei.restype = None
softgl.glPixelStorei.argtypes = [ctypes.c_uint, ctypes.c_int]
softgl.glGetString.restype = ctypes.c_char_p
softgl.glGetString.argtypes = [ctypes.c_uint]


def install_pyopengl_platform():
    """Make PyOpenGL's osmesa platform run on these libraries.

    Must run before OpenGL.platform is imported (it chooses the platform when
    it is first imported). Returns False if PyOpenGL is not installed or had
    already chosen its platform (then :func:`pyopengl_uses_softgl` tells
    whether it is softgl's anyway)."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    if "OpenGL.platform" in sys.modules:
        return False
    try:
        from OpenGL import plugins
    except ImportError:
        return False
    for plugin in plugins.PlatformPlugin.registry:
        if plugin.name == "osmesa":
            plugin.import_path = "softgl._pyopengl.SoftGLPlatform"
            return True
    plugins.PlatformPlugin("osmesa", "softgl._pyopengl.SoftGLPlatform")
    return True


def pyopengl_uses_softgl():
    """True if PyOpenGL has chosen its platform and that platform's GL
    library is softgl's. Loads nothing: a platform whose library is not
    loaded yet is judged by its class."""
    platform = sys.modules.get("OpenGL.platform")
    current = getattr(platform, "PLATFORM", None) if platform is not None else None
    if current is None:
        return False
    if type(current).__module__ == "softgl._pyopengl":
        return True
    lib = current.__dict__.get("GL")  # lazy_property caches the loaded library here
    return lib is not None and os.path.dirname(os.path.realpath(lib._name)) == os.path.realpath(LIBDIR)
