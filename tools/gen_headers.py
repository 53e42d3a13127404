#!/usr/bin/env python3
"""Generate softgl's public GL headers from the Khronos API registry.

softgl ships its own include/GL/gl.h, glext.h and glx.h. Their content --
enum names and values, command names and prototypes -- are facts of the
OpenGL and GLX specifications, which Khronos publishes in machine-readable
form as gl.xml and glx.xml (the OpenGL API Registry). This script reads those
two files and writes the headers; nothing is copied from any other header.

Usage:
    tools/gen_headers.py [--gl-xml PATH/gl.xml] [--glx-xml PATH/glx.xml]
                         [--outdir include/GL]
    tools/gen_headers.py --abi-check OUT.c [--abi-coverage OUT2.c]
                         [--headers-dir include/GL]

The registry files are vendored in third_party/khronos/ (origin, license
and sha256 in its README.md) and are the default for --gl-xml / --glx-xml.
tools/regen.sh runs all three generators.

The second form does not need the registry: it reads the headers in
include/GL (ours) and writes the C files of the ABI check in tests/abi (see
write_abi_check and write_function_list below for what they prove). The
tests/abi build runs it, so the check always follows the current headers.

Only the Python 3 standard library is used (xml.etree).
"""

import argparse
import hashlib
import os
import re
import sys
import xml.etree.ElementTree as ET

# The vendored registry (third_party/khronos/README.md): the default input.
REGISTRY_DIR = os.path.normpath(os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "third_party", "khronos"))
DEFAULT_GL_XML = os.path.join(REGISTRY_DIR, "gl.xml")
DEFAULT_GLX_XML = os.path.join(REGISTRY_DIR, "glx.xml")

# ---------------------------------------------------------------------------
# What goes into the headers. Keep these lists the single place to edit.
# ---------------------------------------------------------------------------

# GL compatibility profile, 1.0 up to and including 2.1 -> gl.h
GL_FEATURES = [
    "GL_VERSION_1_0", "GL_VERSION_1_1", "GL_VERSION_1_2", "GL_VERSION_1_3",
    "GL_VERSION_1_4", "GL_VERSION_1_5", "GL_VERSION_2_0", "GL_VERSION_2_1",
]
# Versions whose commands also get PFNGL...PROC typedefs in gl.h (the
# conventional headers have no pointer typedefs for 1.0 and 1.1).
GL_PFN_FEATURES = GL_FEATURES[2:]

# Extensions advertised by softgl -> glext.h (and the proc table).
GL_EXTENSIONS = [
    "GL_ARB_depth_texture",
    "GL_ARB_draw_buffers",
    "GL_ARB_fragment_shader",
    "GL_ARB_framebuffer_object",
    "GL_ARB_imaging",
    "GL_ARB_multisample",
    "GL_ARB_multitexture",
    "GL_ARB_occlusion_query",
    "GL_ARB_pixel_buffer_object",
    "GL_ARB_point_parameters",
    "GL_ARB_point_sprite",
    "GL_ARB_shader_objects",
    "GL_ARB_shading_language_100",
    "GL_ARB_shadow",
    "GL_ARB_texture_compression",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_non_power_of_two",
    "GL_ARB_transpose_matrix",
    "GL_ARB_vertex_buffer_object",
    "GL_ARB_vertex_shader",
    "GL_ARB_window_pos",
    "GL_ATI_draw_buffers",
    "GL_ATI_separate_stencil",
    "GL_EXT_abgr",
    "GL_EXT_bgra",
    "GL_EXT_blend_color",
    "GL_EXT_blend_equation_separate",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_copy_texture",
    "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord",
    "GL_EXT_framebuffer_blit",
    "GL_EXT_framebuffer_multisample",
    "GL_EXT_framebuffer_object",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_packed_depth_stencil",
    "GL_EXT_packed_pixels",
    "GL_EXT_pixel_buffer_object",
    "GL_EXT_point_parameters",
    "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_EXT_shadow_funcs",
    "GL_EXT_stencil_two_side",
    "GL_EXT_stencil_wrap",
    "GL_EXT_subtexture",
    "GL_EXT_texture3D",
    "GL_EXT_texture_compression_s3tc",
    "GL_EXT_texture_cube_map",
    "GL_EXT_texture_object",
    "GL_EXT_texture_sRGB",
]

# OpenGL ES 1.1 common profile (api/gles1.h): the registry's gles1 feature
# (ES 1.0 and 1.1 in one) and the extensions an ES context advertises whose
# commands are ES 1.1 core commands under OES names (their aliases in the
# proc table) or, for GL_OES_point_size_array and GL_OES_query_matrix, new
# ones. No header is generated for them: the ES sources compile against
# Khronos' GLES/gl.h and GLES/glext.h (Debian's libgles-dev).
GLES1_FEATURES = ["GL_VERSION_ES_CM_1_0"]
GLES1_PROFILE = "common"
GLES1_EXTENSIONS = [
    "GL_OES_fixed_point",
    "GL_OES_single_precision",
    "GL_OES_point_size_array",
    "GL_OES_query_matrix",
]
# What libGLESv1_CM.so.1 exports (src/api/gles1_exports.txt): the ES 1.1
# commands, as the Khronos ES 1.1 library ABI has them, with
# glPointSizePointerOES (ES 1.1 core under its OES name).
GLES1_LIBRARY_EXTENSIONS = ["GL_OES_point_size_array"]

# OpenGL ES 2.0 (api/gles2.h): the registry's gles2 feature 2.0, whose
# commands are libGLESv2.so.2's exports (src/api/gles2_exports.txt) and,
# those desktop GL 2.1 lacks (glShaderBinary ...), entries of the proc
# table. The ES sources compile against Khronos' GLES2/gl2.h.
GLES2_FEATURES = ["GL_ES_VERSION_2_0"]
GLES2_PROFILE = "common"

GLX_FEATURES = [
    "GLX_VERSION_1_0", "GLX_VERSION_1_1", "GLX_VERSION_1_2",
    "GLX_VERSION_1_3", "GLX_VERSION_1_4",
]
GLX_PFN_FEATURES = ["GLX_VERSION_1_2", "GLX_VERSION_1_3", "GLX_VERSION_1_4"]
GLX_EXTENSIONS = [
    "GLX_ARB_create_context",
    "GLX_ARB_create_context_profile",
    "GLX_ARB_get_proc_address",
    "GLX_EXT_swap_control",
    "GLX_MESA_swap_control",
    "GLX_SGI_swap_control",
]
# Declared without GLX_GLXEXT_PROTOTYPES: glXGetProcAddressARB is the entry
# point every program uses to find the others, so it is always declared.
GLX_ALWAYS_PROTOTYPED = {"GLX_ARB_get_proc_address"}

# The GLX types of the registry that glx.h defines (the event structures are
# left out on purpose: nothing in softgl delivers GLX events).
GLX_TYPES = [
    "GLXFBConfigID", "GLXFBConfig", "GLXContextID", "GLXContext",
    "GLXPixmap", "GLXDrawable", "GLXWindow", "GLXPbuffer", "__GLXextFuncPtr",
]

# The GL scalar types and the C type each one is on the platforms softgl
# builds for. The registry spells several through <KHR/khrplatform.h>
# (khronos_int8_t and friends); these are the types that header selects on
# GCC/Clang targets, written out so gl.h stands alone.
GL_C_TYPES = [
    ("GLenum", "unsigned int"),
    ("GLboolean", "unsigned char"),
    ("GLbitfield", "unsigned int"),
    ("GLvoid", "void"),
    ("GLbyte", "signed char"),
    ("GLshort", "short"),
    ("GLint", "int"),
    ("GLubyte", "unsigned char"),
    ("GLushort", "unsigned short"),
    ("GLuint", "unsigned int"),
    ("GLsizei", "int"),
    ("GLfloat", "float"),
    ("GLclampf", "float"),
    ("GLdouble", "double"),
    ("GLclampd", "double"),
    ("GLchar", "char"),
    # GL_ARB_shader_objects' names (GL_ARB_vertex_shader uses them); a
    # handle is an unsigned int everywhere but Apple's headers.
    ("GLcharARB", "char"),
    ("GLhandleARB", "unsigned int"),
    # GLintptr / GLsizeiptr: pointer-sized signed integers (GL 1.5).
    ("GLintptr", None),
    ("GLsizeiptr", None),
    # GL_ARB_vertex_buffer_object's names for the same two types.
    ("GLintptrARB", None),
    ("GLsizeiptrARB", None),
]
# Types an extension introduces, written inside its glext.h block as the
# registry's <type> elements give them (GLhandleARB is a pointer on Apple).
GL_EXTENSION_TYPEDEFS = {
    "GL_ARB_shader_objects": (
        "typedef char GLcharARB;\n"
        "#ifdef __APPLE__\n"
        "typedef void *GLhandleARB;\n"
        "#else\n"
        "typedef unsigned int GLhandleARB;\n"
        "#endif\n"),
}
GL_EXTENSION_TYPES = {"GLcharARB", "GLhandleARB"}

GL_PTRSIZED_TYPEDEFS = """\
/* GLintptr and GLsizeiptr are pointer-sized signed integers. 'long' has that
 * size on every LP64 and ILP32 target; where a pointer is wider than long
 * (Win64, LLP64) a wider type is needed. These are the choices of the
 * Khronos platform header, so the types are identical to the system's. */
#if defined(_WIN64)
typedef signed long long int GLintptr;
typedef signed long long int GLsizeiptr;
#elif defined(__SIZEOF_POINTER__) && defined(__SIZEOF_LONG__) && \\
    __SIZEOF_POINTER__ > __SIZEOF_LONG__
#include <stdint.h>
typedef intptr_t GLintptr;
typedef signed long int GLsizeiptr;
#else
typedef signed long int GLintptr;
typedef signed long int GLsizeiptr;
#endif
typedef GLintptr GLintptrARB;
typedef GLsizeiptr GLsizeiptrARB;
"""

# Types glx.h may use without defining (they come from Xlib or gl.h).
GLX_EXTERNAL_TYPES = {
    "Bool", "Colormap", "Display", "Font", "Pixmap", "Screen", "Status",
    "Window", "XID", "XVisualInfo",
}

# ---------------------------------------------------------------------------
# Registry reading
# ---------------------------------------------------------------------------


def _squash(text):
    """Collapse runs of whitespace; keep '*' tight against what follows."""
    text = re.sub(r"\s+", " ", text).strip()
    return text


class Command:
    def __init__(self, name, ret, params, ptypes, alias):
        self.name = name
        self.ret = ret            # return type as C text, e.g. "const GLubyte *"
        self.params = params      # list of "TYPE name" C texts
        self.ptypes = ptypes      # set of registry type names used
        self.alias = alias        # registry alias (core name) or None

    def param_list(self):
        return ", ".join(self.params) if self.params else "void"

    def ret_spaced(self):
        """Return type followed by the right separator before a name."""
        return self.ret if self.ret.endswith("*") else self.ret + " "


class Registry:
    """The parts of gl.xml / glx.xml the headers need."""

    def __init__(self, path, api):
        self.path = path
        self.api = api
        with open(path, "rb") as f:
            data = f.read()
        self.sha256 = hashlib.sha256(data).hexdigest()
        root = ET.fromstring(data)
        self.types = {}
        self.enums = {}
        self.commands = {}
        self.features = {}
        self.extensions = {}

        for t in root.iter("type"):
            name = t.get("name")
            if name is None:
                n = t.find("name")
                name = n.text if n is not None else None
            if name and t.get("api") in (None, api):
                self.types.setdefault(name, t)

        for e in root.iter("enum"):
            if e.get("value") is None:
                continue  # <enum name=...> inside <require>
            if e.get("api") not in (None, api):
                continue
            value = e.get("value") + {"u": "u", "ull": "ull"}.get(
                e.get("type"), "")
            self.enums.setdefault(e.get("name"), value)

        cmds = root.find("commands")
        for c in cmds.findall("command"):
            if c.get("api") not in (None, api):
                continue
            proto = c.find("proto")
            name = proto.find("name").text
            full = _squash("".join(proto.itertext()))
            ret = _squash(full[: full.rfind(name)])
            ptypes = {p.text for p in proto.iter("ptype")}
            params = []
            for p in c.findall("param"):
                if p.get("api") not in (None, api):
                    continue
                params.append(_squash("".join(p.itertext())))
                ptypes |= {pt.text for pt in p.iter("ptype")}
            alias = c.find("alias")
            self.commands[name] = Command(
                name, ret, params, ptypes,
                alias.get("name") if alias is not None else None)

        for f in root.iter("feature"):
            if f.get("api") == api:
                self.features[f.get("name")] = f
        for x in root.iter("extension"):
            self.extensions[x.get("name")] = x

    def requirements(self, element, profile="compatibility"):
        """(enums, commands, types) an element requires, in registry order.

        A <require> may be limited to an API or a profile; softgl is the
        compatibility profile of desktop GL, so only those apply. <remove>
        only occurs for the core profile (GL 3.2), which is not ours.
        """
        enums, commands, types = [], [], []
        for req in element.findall("require"):
            if req.get("api") not in (None, self.api):
                continue
            if req.get("profile") not in (None, profile):
                continue
            for child in req:
                name = child.get("name")
                if child.tag == "enum":
                    enums.append(name)
                elif child.tag == "command":
                    commands.append(name)
                elif child.tag == "type":
                    types.append(name)
        for rem in element.findall("remove"):
            if rem.get("profile") in (None, profile):
                raise SystemExit("unexpected <remove> in " + element.get("name"))
        return enums, commands, types

    def feature(self, name):
        try:
            return self.features[name]
        except KeyError:
            raise SystemExit("%s: no feature %s" % (self.path, name))

    def extension(self, name):
        try:
            return self.extensions[name]
        except KeyError:
            raise SystemExit("%s: no extension %s" % (self.path, name))


# ---------------------------------------------------------------------------
# Writing
# ---------------------------------------------------------------------------

LICENSE_NOTE = """\
 * The names, values and prototypes below are facts of the specification,
 * taken from the Khronos OpenGL API Registry (the XML files gl.xml and
 * glx.xml, https://github.com/KhronosGroup/OpenGL-Registry)."""


def banner(title, sources, extra=""):
    lines = ["/*", " * %s -- part of softgl." % title, " *",
             " * GENERATED FILE, do not edit: produced from the Khronos registry",
             " * by tools/gen_headers.py. Change the script and run it again:",
             " *   tools/gen_headers.py --gl-xml gl.xml --glx-xml glx.xml",
             " *", LICENSE_NOTE, " *"]
    for reg in sources:
        lines.append(" * %s sha256 %s" % (os.path.basename(reg.path), reg.sha256))
    if extra:
        lines.append(" *")
        lines.extend(" * " + l if l else " *" for l in extra.splitlines())
    lines.append(" */")
    return "\n".join(lines) + "\n"


def pfn_name(cmd_name):
    return "PFN" + cmd_name.upper() + "PROC"


def enum_line(reg, name):
    try:
        value = reg.enums[name]
    except KeyError:
        raise SystemExit("%s: enum %s has no value" % (reg.path, name))
    return "#define %s %s" % (name, value)


def gl_prototype(cmd):
    return "GLAPI %sAPIENTRY %s (%s);" % (cmd.ret_spaced(), cmd.name,
                                        cmd.param_list())


def gl_pfn(cmd):
    return "typedef %s(APIENTRYP %s) (%s);" % (cmd.ret_spaced(),
                                              pfn_name(cmd.name),
                                              cmd.param_list())


def glx_prototype(cmd):
    return "GLAPI %s%s (%s);" % (cmd.ret_spaced(), cmd.name, cmd.param_list())


def glx_pfn(cmd):
    return "typedef %s(*%s) (%s);" % (cmd.ret_spaced(), pfn_name(cmd.name),
                                     cmd.param_list())


def check_types(cmd, known):
    missing = cmd.ptypes - known
    if missing:
        raise SystemExit("%s uses types without a definition: %s"
                         % (cmd.name, ", ".join(sorted(missing))))


def gl_commands_and_enums(gl):
    """Per feature: (name, new enums, new commands), duplicates removed."""
    seen_e, seen_c, out = set(), set(), []
    for fname in GL_FEATURES:
        enums, cmds, _ = gl.requirements(gl.feature(fname))
        enums = [e for e in enums if not (e in seen_e or seen_e.add(e))]
        cmds = [c for c in cmds if not (c in seen_c or seen_c.add(c))]
        out.append((fname, enums, cmds))
    return out


def gl_extension_blocks(gl, core_enums, core_cmds):
    """Per extension: (name, enums, commands) minus what gl.h already has."""
    out = []
    for xname in GL_EXTENSIONS:
        enums, cmds, _ = gl.requirements(gl.extension(xname))
        enums = [e for e in enums if e not in core_enums]
        cmds = [c for c in cmds if c not in core_cmds]
        out.append((xname, enums, cmds))
    return out


def write_gl_h(gl, path):
    known = {t for t, _ in GL_C_TYPES}
    o = [banner("GL/gl.h: OpenGL 1.0 - 2.1, compatibility profile", [gl],
                "Every enum and command of the versions 1.0 to 2.1 is here,\n"
                "prototyped without GL_GLEXT_PROTOTYPES. Extensions are in\n"
                "GL/glext.h, which this header includes at its end (as the\n"
                "conventional gl.h does) unless GL_GLEXT_LEGACY is defined.")]
    o.append("""\
/* The include guard is the conventional gl.h guard on purpose: once this
 * header is in, a later #include <GL/gl.h> that resolves to another copy is
 * a no-op instead of a clash of redefinitions. */
#ifndef __gl_h_
#define __gl_h_

/* GLAPI marks a GL entry point. softgl is built with hidden visibility by
 * default, so the public entry points must say "default" explicitly. */
#ifndef GLAPI
#  if defined(__GNUC__) || defined(__clang__)
#    define GLAPI extern __attribute__((visibility("default")))
#  else
#    define GLAPI extern
#  endif
#endif

/* Calling convention of GL entry points and of pointers to them: empty on
 * every platform softgl targets (it is __stdcall only on 32-bit Windows). */
#ifndef APIENTRY
#  define APIENTRY
#endif
#ifndef APIENTRYP
#  define APIENTRYP APIENTRY *
#endif
#ifndef GLAPIENTRY
#  define GLAPIENTRY APIENTRY
#endif
#ifndef GLAPIENTRYP
#  define GLAPIENTRYP GLAPIENTRY *
#endif

/* Scalar types (OpenGL 2.1 specification, table 2.2). */
""")
    for t, c in GL_C_TYPES:
        if c is not None:
            o.append("typedef %s %s;\n" % (c, t))
    o.append(GL_PTRSIZED_TYPEDEFS)
    o.append('\n#ifdef __cplusplus\nextern "C" {\n#endif\n')

    for fname, enums, cmds in gl_commands_and_enums(gl):
        o.append("\n/* ---- %s ---- */\n" % fname)
        o.append("#ifndef %s\n#define %s 1\n" % (fname, fname))
        for e in enums:
            o.append(enum_line(gl, e) + "\n")
        objs = [gl.commands[c] for c in cmds]
        for cmd in objs:
            check_types(cmd, known)
        if fname in GL_PFN_FEATURES:
            for cmd in objs:
                o.append(gl_pfn(cmd) + "\n")
        for cmd in objs:
            o.append(gl_prototype(cmd) + "\n")
        o.append("#endif /* %s */\n" % fname)

    o.append("""
#ifdef __cplusplus
}
#endif

#ifndef GL_GLEXT_LEGACY
#include "glext.h"
#endif

#endif /* __gl_h_ */
""")
    emit(path, "".join(o))


def write_glext_h(gl, path):
    known = {t for t, _ in GL_C_TYPES} | GL_EXTENSION_TYPES
    core = gl_commands_and_enums(gl)
    core_enums = {e for _, es, _ in core for e in es}
    core_cmds = {c for _, _, cs in core for c in cs}
    o = [banner("GL/glext.h: the OpenGL extensions softgl provides", [gl],
                "Prototypes are declared only when GL_GLEXT_PROTOTYPES is\n"
                "defined; otherwise use the PFN...PROC pointer types with\n"
                "glXGetProcAddress / OSMesaGetProcAddress. Enums and commands\n"
                "an extension shares with GL 1.0-2.1 are in GL/gl.h.")]
    o.append("""\
/* Same guard as the conventional glext.h, for the reason given in gl.h. */
#ifndef __gl_glext_h_
#define __gl_glext_h_

/* The GL types and calling-convention macros. */
#include "gl.h"

#ifdef __cplusplus
extern "C" {
#endif
""")
    for xname, enums, cmds in gl_extension_blocks(gl, core_enums, core_cmds):
        o.append("\n/* ---- %s ---- */\n" % xname)
        o.append("#ifndef %s\n#define %s 1\n" % (xname, xname))
        o.append(GL_EXTENSION_TYPEDEFS.get(xname, ""))
        for e in enums:
            o.append(enum_line(gl, e) + "\n")
        objs = [gl.commands[c] for c in cmds]
        for cmd in objs:
            check_types(cmd, known)
            o.append(gl_pfn(cmd) + "\n")
        if objs:
            o.append("#ifdef GL_GLEXT_PROTOTYPES\n")
            for cmd in objs:
                o.append(gl_prototype(cmd) + "\n")
            o.append("#endif\n")
        o.append("#endif /* %s */\n" % xname)
    o.append("""
#ifdef __cplusplus
}
#endif

#endif /* __gl_glext_h_ */
""")
    emit(path, "".join(o))


def glx_type_text(glx, name):
    t = glx.types[name]
    parts = [t.text or ""]
    for child in t:
        if child.tag == "name":
            parts.append(child.text)
        elif child.tag == "apientry":
            pass  # GLX entry points have no calling-convention macro
        parts.append(child.tail or "")
    return re.sub(r"\(\s+\*", "(*", "".join(parts))


def write_glx_h(gl, glx, path):
    known = {t for t, _ in GL_C_TYPES} | GLX_EXTERNAL_TYPES | set(GLX_TYPES)
    known |= {"int32_t", "int64_t"}
    o = [banner("GL/glx.h: GLX 1.0 - 1.4 and the GLX extensions softgl provides",
                [glx],
                "Extension prototypes other than glXGetProcAddressARB are\n"
                "declared only when GLX_GLXEXT_PROTOTYPES is defined.")]
    o.append("""\
/* Same guard as the conventional glx.h, for the reason given in gl.h. */
#ifndef GLX_H
#define GLX_H

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include "gl.h"

#ifdef __cplusplus
extern "C" {
#endif

/* GLX object handles (GLX 1.4 specification, chapter 3). The struct tags
 * of the opaque pointers are the conventional ones, so these typedefs are
 * the same types as everybody else's. */
""")
    for t in GLX_TYPES:
        o.append(glx_type_text(glx, t) + "\n")

    seen_e, seen_c = set(), set()

    def block(name, element, pfn, guard_protos):
        enums, cmds, _ = glx.requirements(element)
        enums = [e for e in enums if not (e in seen_e or seen_e.add(e))]
        cmds = [c for c in cmds if not (c in seen_c or seen_c.add(c))]
        o.append("\n/* ---- %s ---- */\n" % name)
        o.append("#ifndef %s\n#define %s 1\n" % (name, name))
        for e in enums:
            o.append(enum_line(glx, e) + "\n")
        objs = [glx.commands[c] for c in cmds]
        for cmd in objs:
            check_types(cmd, known)
        if pfn:
            for cmd in objs:
                o.append(glx_pfn(cmd) + "\n")
        if objs:
            if guard_protos:
                o.append("#ifdef GLX_GLXEXT_PROTOTYPES\n")
            for cmd in objs:
                o.append(glx_prototype(cmd) + "\n")
            if guard_protos:
                o.append("#endif\n")
        o.append("#endif /* %s */\n" % name)

    for fname in GLX_FEATURES:
        block(fname, glx.feature(fname), fname in GLX_PFN_FEATURES, False)
    for xname in GLX_EXTENSIONS:
        block(xname, glx.extension(xname), True,
              xname not in GLX_ALWAYS_PROTOTYPED)
    o.append("""
#ifdef __cplusplus
}
#endif

#endif /* GLX_H */
""")
    emit(path, "".join(o))


def emit(path, text):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="\n") as f:
        f.write(text)
    print("wrote", path)


# ---------------------------------------------------------------------------
# ABI check generation (reads our headers, not the registry)
# ---------------------------------------------------------------------------

OUR_HEADERS = ["gl.h", "glext.h", "glx.h", "osmesa.h"]

_DEFINE_RE = re.compile(r"^\s*#\s*define\s+([A-Za-z_]\w*)(\(?)\s*(.*?)\s*$")
_FUNC_RE = re.compile(r"^GLAPI\b[^(]*?\b((?:gl|glX|OSMesa)\w*)\s*\(")
_INT_RE = re.compile(r"^\(?\s*-?(?:0[xX][0-9a-fA-F]+|\d+)[uUlL]*\s*\)?$")
_PTR_TYPEDEF_RE = re.compile(r"^typedef\b.*?\(\s*(?:APIENTRYP|GLAPIENTRYP|\*)\s*(\w+)\s*\)")
_TYPEDEF_RE = re.compile(r"^typedef\b.*?(\w+)\s*;\s*$")


def scan_typedefs(headers_dir):
    """Every type name our headers define with a one-line typedef."""
    names = []
    for h in OUR_HEADERS:
        with open(os.path.join(headers_dir, h)) as f:
            for line in f:
                m = _PTR_TYPEDEF_RE.match(line) or _TYPEDEF_RE.match(line)
                if m and m.group(1) not in names:
                    names.append(m.group(1))
    return names


def scan_headers(headers_dir):
    """Macros and function names our headers define, in header order.

    Returns (macros, values, functions): every macro name; the subset whose
    value is an integer constant (a literal or the name of such a macro);
    every function declared with GLAPI at the start of a line.
    """
    macros, values, functions = [], [], []
    ints = set()
    for h in OUR_HEADERS:
        with open(os.path.join(headers_dir, h)) as f:
            for line in f:
                m = _DEFINE_RE.match(line)
                if m:
                    name, paren, body = m.groups()
                    if name not in macros:
                        macros.append(name)
                    body = re.sub(r"/\*.*?\*/", "", body).strip()
                    if not paren and (_INT_RE.match(body) or body in ints):
                        ints.add(name)
                        if name not in values:
                            values.append(name)
                    continue
                m = _FUNC_RE.match(line)
                if m and m.group(1) not in functions:
                    functions.append(m.group(1))
    return macros, values, functions


def write_abi_check(headers_dir, out_c):
    """Write the C file that compares our headers with the system's.

    The file is one translation unit that
      1. includes our gl.h, glext.h, glx.h and osmesa.h (all prototypes on),
      2. records every integer macro value and the type of every function
         our headers declare,
      3. #undefs every macro our headers defined (guards included), so that
      4. the system <GL/gl.h>, <GL/glext.h>, <GL/glx.h>, <GL/osmesa.h> are
         read in full into the same translation unit.
    From there the C compiler does the comparing: a function the system
    declares with another type is a "conflicting types" error, a typedef
    (GLenum, GLintptr, GLXContext, OSMESAproc, every PFN...PROC) that names a
    different type is a "redefinition with different type" error, and each
    recorded value and function type is compared by _Static_assert. main()
    also counts what was compared, so the test proves the check was not
    vacuous (the system headers really declared those names).
    """
    macros, values, functions = scan_headers(headers_dir)
    hdir = os.path.abspath(headers_dir)
    o = ["/* GENERATED by tools/gen_headers.py --abi-check from the headers in",
         " * include/GL; do not edit. See write_abi_check() there for how it",
         " * works. */",
         "#define GL_GLEXT_PROTOTYPES 1",
         "#define GLX_GLXEXT_PROTOTYPES 1",
         "#include <stdio.h>",
         "#include <string.h>",
         ""]
    for h in OUR_HEADERS:
        o.append('#include "%s/%s"' % (hdir, h))
    o.append("")
    o.append("/* 2. values and function types as our headers have them */")
    o.append("enum {")
    for v in values:
        # Every GL/GLX/OSMesa value up to GL 2.1 fits in 32 bits; the cast
        # keeps 0xFFFFFFFF-style masks in range of an enumerator.
        o.append("  sgl_abi_v_%s = (int)(%s)," % (v, v))
    o.append("  sgl_abi_v_end_ = 0\n};")
    for fn in functions:
        o.append("typedef __typeof__(&%s) sgl_abi_t_%s;" % (fn, fn))
    o.append("")
    o.append("/* 3. forget our macros */")
    for m in macros:
        o.append("#undef %s" % m)
    o.append("")
    o.append("/* 4. the system headers; conflicts with ours are errors here */")
    o.append("#include <GL/gl.h>")
    o.append("#include <GL/glext.h>")
    o.append("#include <GL/glx.h>")
    o.append("#include <GL/osmesa.h>")
    o.append("")
    o.append("static const struct { const char *name; int in_system; } "
             "sgl_abi_values[] = {")
    for v in values:
        o.append("#ifdef %s\n  {\"%s\", 1},\n#else\n  {\"%s\", 0},\n#endif"
                 % (v, v, v))
    o.append("};")
    for v in values:
        o.append("#ifdef %s\n_Static_assert((int)(%s) == sgl_abi_v_%s, "
                 "\"%s: value differs from the system header\");\n#endif"
                 % (v, v, v, v))
    for fn in functions:
        o.append("_Static_assert(__builtin_types_compatible_p("
                 "sgl_abi_t_%s, __typeof__(&%s)), \"%s: type differs\");"
                 % (fn, fn, fn))
    o.append("")
    o.append("static const char *const sgl_abi_functions[] = {")
    for fn in functions:
        o.append('  "%s",' % fn)
    o.append("};")
    o.append("static const char *const sgl_abi_allowed_ours_only[] = {")
    for v in ABI_ALLOWED_OURS_ONLY:
        o.append('  "%s",' % v)
    o.append("};")
    o.append("""
static int allowed_ours_only(const char *name)
{
    for (size_t i = 0; i < sizeof sgl_abi_allowed_ours_only /
                               sizeof sgl_abi_allowed_ours_only[0]; i++)
        if (strcmp(name, sgl_abi_allowed_ours_only[i]) == 0)
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    int verbose = argc > 1 && strcmp(argv[1], "-v") == 0;
    unsigned compared = 0, missing = 0;
    /* Every value of ours must also be in the system headers (so that it was
     * compared above), except the few names listed as ours only. */
    for (size_t i = 0; i < sizeof sgl_abi_values / sizeof sgl_abi_values[0]; i++) {
        const char *name = sgl_abi_values[i].name;
        if (sgl_abi_values[i].in_system)
            compared++;
        else if (!allowed_ours_only(name)) {
            missing++;
            printf("FAIL: %s is not defined by the system headers\\n", name);
        } else if (verbose)
            printf("only in ours (allowed): %s\\n", name);
    }
    unsigned nfunc = sizeof sgl_abi_functions / sizeof sgl_abi_functions[0];
    printf("ABI check: %u functions and %u macro values agree with the "
           "system headers\\n", nfunc, compared);
    return missing == 0 && nfunc > 0 && compared > 0 ? 0 : 1;
}
""")
    emit(out_c, "\n".join(o) + "\n")


# Macros of ours the system headers do not define. The conventional gl.h
# and glx.h start their version macros at 1.1; ours also say 1.0.
ABI_ALLOWED_OURS_ONLY = ["GL_VERSION_1_0", "GLX_VERSION_1_0"]

# Pointer typedefs of ours the system headers lack, so they cannot be
# compared: the conventional gl.h defines GL_VERSION_1_3 and GL_ARB_imaging
# itself with only part of their PFN...PROC types (which makes glext.h skip
# its complete blocks), and glx.h does the same for GLX_ARB_get_proc_address.
ABI_TYPEDEFS_OURS_ONLY = re.compile(
    r"^PFNGL(CLIENTACTIVETEXTURE|MULTITEXCOORD[1-4][DFIS]V?|LOADTRANSPOSEMATRIX[FD]"
    r"|MULTTRANSPOSEMATRIX[FD])PROC$"
    r"|^PFNGL(GET)?(COPY)?(COLORTABLE|COLORSUBTABLE|CONVOLUTION|SEPARABLE"
    r"|HISTOGRAM|MINMAX|RESETHISTOGRAM|RESETMINMAX)\w*PROC$"
    r"|^PFNGLXGETPROCADDRESSARBPROC$")


def write_function_list(headers_dir, out_c):
    """Names only, for the coverage TU: compiled with the system headers
    alone, it fails if the system headers do not declare one of them.

    Typedefs are listed too: a typedef (say a PFN...PROC) is only compared
    with the system's if the system has one of the same name."""
    _, _, functions = scan_headers(headers_dir)
    typedefs = [t for t in scan_typedefs(headers_dir)
                if not ABI_TYPEDEFS_OURS_ONLY.match(t)]
    o = ["/* GENERATED by tools/gen_headers.py --abi-coverage; do not edit. */",
         "#define GL_GLEXT_PROTOTYPES 1",
         "#define GLX_GLXEXT_PROTOTYPES 1",
         "#include <GL/gl.h>",
         "#include <GL/glext.h>",
         "#include <GL/glx.h>",
         "#include <GL/osmesa.h>",
         "",
         "/* Each name must be declared by the system headers, so that the",
         " * redeclaration check in abi_check.c really compared it. */",
         "const void *const sgl_abi_coverage[] = {"]
    for fn in functions:
        o.append("  (const void *)&%s," % fn)
    o.append("};")
    o.append("")
    o.append("/* Each type name must be one the system headers define. */")
    for i, t in enumerate(typedefs):
        o.append("extern %s *sgl_abi_coverage_t%d;" % (t, i))
    emit(out_c, "\n".join(o) + "\n")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", default=DEFAULT_GL_XML)
    ap.add_argument("--glx-xml", default=DEFAULT_GLX_XML)
    ap.add_argument("--outdir", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "include", "GL"))
    ap.add_argument("--abi-check", metavar="OUT_C")
    ap.add_argument("--abi-coverage", metavar="OUT_C")
    ap.add_argument("--headers-dir", default=None)
    args = ap.parse_args(argv)

    if args.abi_check or args.abi_coverage:
        hdir = args.headers_dir or args.outdir
        if args.abi_check:
            write_abi_check(hdir, args.abi_check)
        if args.abi_coverage:
            write_function_list(hdir, args.abi_coverage)
        return 0

    if not args.gl_xml or not args.glx_xml:
        ap.error("--gl-xml and --glx-xml are required to write the headers")
    gl = Registry(args.gl_xml, "gl")
    glx = Registry(args.glx_xml, "glx")
    out = os.path.normpath(args.outdir)
    write_gl_h(gl, os.path.join(out, "gl.h"))
    write_glext_h(gl, os.path.join(out, "glext.h"))
    write_glx_h(gl, glx, os.path.join(out, "glx.h"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
