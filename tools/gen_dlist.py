#!/usr/bin/env python3
"""Generate the display-list machinery of softgl from the Khronos registry.

GL 2.1 spec 5.4: while a display list is being compiled, most GL commands
are recorded (GL_COMPILE) or recorded and executed (GL_COMPILE_AND_EXECUTE);
a fixed set is executed immediately and never recorded. Every command of the
registry is one of

  compiled   recorded as an opcode and its arguments; pointed-to data of a
             size the registry states (len="3", len="count*4",
             COMPSIZE(pname), images by their unpack state) is copied
  expanded   the vertex-array draw commands: recorded as the immediate-mode
             commands they are equivalent to (spec 2.8), with the arrays
             dereferenced at compile time (hand-written sgl_rec_* functions
             in src/api/gl_array.c)
  immediate  executed, never recorded (the spec's list in 5.4)

This script writes two files:

  src/api/dlist_wrap.h    for every command NAME a macro SGL_WRAP_NAME that
                          defines the exported entry point NAME (record when
                          compiling, then call the implementation unless the
                          mode is GL_COMPILE) followed by the start of the
                          implementation's definition. Entry points are
                          written as

                              SGL_API(glFoo)(GLfloat x) { ...the command... }

                          so the exported wrapper exists exactly for the
                          functions that are implemented, is compiled in the
                          same file as the implementation (and so is checked
                          against the system headers by tests/abi), and the
                          implementation itself is the hidden sgl_impl_glFoo.
                          Also: the prototypes of every sgl_impl_* and sgl_rec_*.
  src/api/dlist_record.c  opcodes, the recording functions sgl_rec_* and the
                          replay switch (calling the implementations through
                          weak hidden references: an opcode can only have been
                          recorded by a wrapper, i.e. for an implemented
                          command).

Usage:
    tools/gen_dlist.py [--gl-xml PATH/gl.xml] [--outdir src/api]
(default registry: third_party/khronos/, see tools/gen_headers.py)
"""

import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_headers as gh  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

# GL 2.1 spec 5.4, "Certain commands, when called while compiling a display
# list, are not compiled into the display list but are executed immediately",
# plus glNewList/glEndList themselves. Every glGet*, glIs*, glGen*, glDelete*
# and glAre* is immediate too (rule in classify()).
IMMEDIATE = {
    "glNewList", "glEndList", "glFeedbackBuffer", "glSelectBuffer", "glRenderMode",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glSecondaryColorPointer",
    "glIndexPointer", "glEdgeFlagPointer", "glFogCoordPointer", "glTexCoordPointer",
    "glVertexAttribPointer", "glInterleavedArrays", "glEnableClientState",
    "glDisableClientState", "glEnableVertexAttribArray", "glDisableVertexAttribArray",
    "glClientActiveTexture", "glPushClientAttrib", "glPopClientAttrib", "glReadPixels",
    "glPixelStoref", "glPixelStorei", "glBindBuffer", "glBufferData", "glBufferSubData",
    "glMapBuffer", "glUnmapBuffer", "glFlush", "glFinish",
    "glCreateProgram", "glCreateShader", "glAttachShader", "glDetachShader",
    "glBindAttribLocation", "glCompileShader", "glShaderSource", "glLinkProgram",
    "glValidateProgram", "glBeginQuery", "glEndQuery",
}
# GL 3.0 spec 5.4 ("Framebuffer and renderbuffer objects"), the same for
# EXT_framebuffer_object's and ARB_framebuffer_object's commands; Gen*,
# Delete*, Get* and Is* are covered by the prefixes. glBlitFramebuffer is
# not in the list: it is compiled.
for _n in ("glBindFramebuffer", "glCheckFramebufferStatus", "glBindRenderbuffer",
           "glRenderbufferStorage", "glRenderbufferStorageMultisample",
           "glFramebufferTexture1D", "glFramebufferTexture2D", "glFramebufferTexture3D",
           "glFramebufferTextureLayer", "glFramebufferRenderbuffer", "glGenerateMipmap"):
    IMMEDIATE.update((_n, _n + "EXT"))
IMMEDIATE_PREFIXES = ("glGet", "glIs", "glGen", "glDelete", "glAre")

# Spec 5.4: these are executed immediately, not compiled, when called with
# a proxy target (C condition over the parameters).
PROXY = {
    "glTexImage1D": "target == GL_PROXY_TEXTURE_1D",
    "glTexImage2D": "target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP",
    "glTexImage3D": "target == GL_PROXY_TEXTURE_3D",
    "glCompressedTexImage1D": "target == GL_PROXY_TEXTURE_1D",
    "glCompressedTexImage2D": "target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP",
    "glCompressedTexImage3D": "target == GL_PROXY_TEXTURE_3D",
    "glHistogram": "target == GL_PROXY_HISTOGRAM",
    "glColorTable": "target == GL_PROXY_COLOR_TABLE || target == GL_PROXY_POST_CONVOLUTION_COLOR_TABLE"
                    " || target == GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE",
}

# Vertex-array draw commands: dereferenced at compile time (spec 5.4).
EXPANDED = {
    "glArrayElement", "glDrawArrays", "glDrawElements", "glDrawRangeElements",
    "glMultiDrawArrays", "glMultiDrawElements",
}

# Pointer parameters holding an image read with the unpack state (spec
# 3.6): the recorder stores it tightly packed (sgl_dlist_image_bytes /
# sgl_dlist_image_copy, src/api/gl_dlist.c) and the replay runs the command
# with the default unpack state (sgl_dlist_unpack_default/restore), so the
# list does not depend on the pixel-store state at execution time, while
# pixel transfer still applies when it is executed (spec 5.4).
# name -> {param: (width, height, depth, format, type) as C expressions}
IMAGES = {
    "glBitmap": {"bitmap": ("width", "height", "1", "GL_COLOR_INDEX", "GL_BITMAP")},
    "glDrawPixels": {"pixels": ("width", "height", "1", "format", "type")},
    "glPolygonStipple": {"mask": ("32", "32", "1", "GL_COLOR_INDEX", "GL_BITMAP")},
    "glTexImage1D": {"pixels": ("width", "1", "1", "format", "type")},
    "glTexImage2D": {"pixels": ("width", "height", "1", "format", "type")},
    "glTexImage3D": {"pixels": ("width", "height", "depth", "format", "type")},
    "glTexSubImage1D": {"pixels": ("width", "1", "1", "format", "type")},
    "glTexSubImage2D": {"pixels": ("width", "height", "1", "format", "type")},
    "glTexSubImage3D": {"pixels": ("width", "height", "depth", "format", "type")},
    "glColorTable": {"table": ("width", "1", "1", "format", "type")},
    "glColorSubTable": {"data": ("count", "1", "1", "format", "type")},
    "glConvolutionFilter1D": {"image": ("width", "1", "1", "format", "type")},
    "glConvolutionFilter2D": {"image": ("width", "height", "1", "format", "type")},
    "glSeparableFilter2D": {"row": ("width", "1", "1", "format", "type"),
                            "column": ("height", "1", "1", "format", "type")},
}

# Commands whose pointer is an offset into the pixel unpack buffer while one
# is bound (ARB_pixel_buffer_object issue 16; the IMAGES above and these
# counted ones). Spec 5.4: they read the buffer at compile time, so the
# recorder first asks sgl_dlist_unpack_image / sgl_dlist_unpack_data
# (gl_dlist.c) for the address of the data (an access the buffer does not
# allow raises GL_INVALID_OPERATION and records nothing), and the replay
# runs with no unpack buffer bound (sgl_dlist_unpack_default), reading the
# copy in the list. name -> {param: alignment of the offset (the datum size)}
UNPACK_COUNTED = {
    "glPixelMapfv": {"values": "sizeof(GLfloat)"},
    "glPixelMapuiv": {"values": "sizeof(GLuint)"},
    "glPixelMapusv": {"values": "sizeof(GLushort)"},
    "glCompressedTexImage1D": {"data": "1"},
    "glCompressedTexImage2D": {"data": "1"},
    "glCompressedTexImage3D": {"data": "1"},
    "glCompressedTexSubImage1D": {"data": "1"},
    "glCompressedTexSubImage2D": {"data": "1"},
    "glCompressedTexSubImage3D": {"data": "1"},
}

# Other COMPSIZE() lengths: a hand-written count of elements (gl_dlist.c).
COMPSIZE_FUNCS = {
    "COMPSIZE(pname)": "sgl_dlist_pname_count(pname)",
    "COMPSIZE(n,type)": "sgl_dlist_list_names_bytes(n, type)",
    "COMPSIZE(target,stride,order)": "sgl_dlist_map1_count(target, stride, order)",
    "COMPSIZE(target,ustride,uorder,vstride,vorder)":
        "sgl_dlist_map2_count(target, ustride, uorder, vstride, vorder)",
}
# COMPSIZE(n,type) above is a byte count, the others element counts.
COMPSIZE_IN_BYTES = {"COMPSIZE(n,type)"}

# Scalar type -> member of sgl_dlist_word that stores it.
WORD_FIELD = {
    "GLenum": "u", "GLbitfield": "u", "GLuint": "u", "GLboolean": "u", "GLubyte": "u",
    "GLushort": "u", "GLint": "i", "GLsizei": "i", "GLbyte": "i", "GLshort": "i",
    "GLfloat": "f", "GLclampf": "f", "GLdouble": "d", "GLclampd": "d",
    "GLintptr": "l", "GLsizeiptr": "l",
}


class Param:
    def __init__(self, text, ptype, name, length):
        self.text = text          # "const GLfloat *v"
        self.name = name
        self.length = length      # registry len= or None
        self.ctype = text[: text.rfind(name)].strip()   # "const GLfloat *"
        self.pointer = "*" in self.ctype
        self.base = ptype         # registry base type ("GLfloat", or None for void)


def read_commands(path, wanted):
    root = ET.parse(path).getroot()
    out = {}
    for c in root.find("commands").findall("command"):
        if c.get("api") not in (None, "gl"):
            continue
        proto = c.find("proto")
        name = proto.find("name").text
        if name not in wanted:
            continue
        full = gh._squash("".join(proto.itertext()))
        ret = gh._squash(full[: full.rfind(name)])
        params = []
        for p in c.findall("param"):
            if p.get("api") not in (None, "gl"):
                continue
            text = gh._squash("".join(p.itertext()))
            pt = p.find("ptype")
            params.append(Param(text, pt.text if pt is not None else None,
                                p.find("name").text, p.get("len")))
        alias = c.find("alias")
        out[name] = (ret, params, alias.get("name") if alias is not None else None)
    return out


def classify(name):
    if name in IMMEDIATE or name.startswith(IMMEDIATE_PREFIXES):
        return "immediate"
    if name in EXPANDED:
        return "expanded"
    return "compiled"


def c_len(cmd, p):
    """C expression: number of elements (or bytes) the pointer p points at."""
    l = p.length
    if l is None:
        raise SystemExit("%s: pointer %s without a length" % (cmd, p.name))
    if l in COMPSIZE_FUNCS:
        return COMPSIZE_FUNCS[l], l in COMPSIZE_IN_BYTES
    if l.startswith("COMPSIZE"):
        raise SystemExit("%s: no rule for %s" % (cmd, l))
    # "3", "16", "n", "count*4", "mapsize": plain C over the parameters.
    if not re.fullmatch(r"[A-Za-z0-9_*+ ]+", l):
        raise SystemExit("%s: length %s is not a C expression" % (cmd, l))
    return "(%s)" % l, False


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", default=gh.DEFAULT_GL_XML)
    ap.add_argument("--outdir", default=os.path.join(ROOT, "src", "api"))
    args = ap.parse_args(argv)

    reg = gh.Registry(args.gl_xml, "gl")
    names = []
    for f in gh.GL_FEATURES:
        for c in reg.requirements(reg.feature(f))[1]:
            if c not in names:
                names.append(c)
    core = set(names)
    for x in gh.GL_EXTENSIONS:
        for c in reg.requirements(reg.extension(x))[1]:
            if c not in names:
                names.append(c)
    cmds = read_commands(args.gl_xml, set(names))
    names.sort()

    # An extension alias of a core command records the core opcode.
    def rec_target(n):
        alias = cmds[n][2]
        return alias if alias in core and alias in cmds else n

    wrap, decls, rec, ops, replay = [], [], [], [], []
    for n in names:
        ret, params, _ = cmds[n]
        # An extension's name of a core command (glMapBufferARB,
        # glFogCoordPointerEXT) is classified as the core command is.
        kind = classify(rec_target(n))
        plist = ", ".join(p.text for p in params) if params else "void"
        pnames = ", ".join(p.name for p in params)
        decls.append("SGL_IMPL_ATTR %s GLAPIENTRY sgl_impl_%s(%s);" % (ret, n, plist))
        ctxp = "struct sgl_context *ctx" + (", " + plist if params else "")
        target = rec_target(n)
        if kind != "immediate" and target == n:
            decls.append("SGL_HIDDEN void sgl_rec_%s(%s);" % (n, ctxp))
        body = []
        body.append("SGL_EXPORT %s GLAPIENTRY %s(%s) {" % (ret, n, plist))
        if kind == "immediate":
            body.append("%ssgl_impl_%s(%s); }" % ("" if ret == "void" else "return ", n, pnames))
        else:
            if ret != "void":
                raise SystemExit("%s: compiled command returns a value" % n)
            body.append("struct sgl_context *sgl_c_ = sgl_current_context();")
            cond = "sgl_c_ && sgl_c_->dlist.compiling"
            if n in PROXY or cmds[n][2] in PROXY:
                cond += " && !(%s)" % PROXY.get(n, PROXY.get(cmds[n][2]))
            body.append("if (%s) {" % cond)
            body.append("sgl_rec_%s(sgl_c_%s);" % (target, (", " + pnames) if params else ""))
            body.append("if (!sgl_c_->dlist.execute) return; }")
            body.append("sgl_impl_%s(%s); }" % (n, pnames))
        body.append("SGL_HIDDEN %s GLAPIENTRY" % ret)
        wrap.append("#define SGL_WRAP_%s \\\n    %s" % (n, " \\\n    ".join(body)))

        if kind != "compiled" or target != n:
            continue
        # ---- recorder and replay of a compiled command ----
        op = "SGL_OP_" + n[2:]
        ops.append(op)
        nscalar = len(params)
        r = ["void sgl_rec_%s(%s)" % (n, ctxp), "{"]
        sizes = []
        for k, p in enumerate(params):
            if not p.pointer:
                continue
            if n in IMAGES and p.name in IMAGES[n]:
                r.append("    { const void *sgl_s_; if (!sgl_dlist_unpack_image(ctx, %s, %s, &sgl_s_)) return; %s = sgl_s_; }"
                         % (p.name, ", ".join(IMAGES[n][p.name]), p.name))
            elif n in UNPACK_COUNTED and p.name in UNPACK_COUNTED[n]:
                expr, in_bytes = c_len(n, p)
                in_bytes = in_bytes or p.base is None
                esize = "1" if in_bytes else "sizeof(%s)" % p.base
                r.append("    { const void *sgl_s_; if (!sgl_dlist_unpack_data(ctx, %s, sgl_dlist_bytes((long long)%s, %s), %s, &sgl_s_)) return; %s = sgl_s_; }"
                         % (p.name, expr, esize, UNPACK_COUNTED[n][p.name], p.name))
        for k, p in enumerate(params):
            if not p.pointer:
                continue
            if n in IMAGES and p.name in IMAGES[n]:
                w, h, d, fmt, typ = IMAGES[n][p.name]
                r.append("    size_t sgl_b%d_ = %s ? sgl_dlist_image_bytes(%s, %s, %s, %s, %s) : 0;"
                         % (k, p.name, w, h, d, fmt, typ))
            else:
                expr, in_bytes = c_len(n, p)
                # A void pointer's length (imageSize) counts bytes.
                in_bytes = in_bytes or p.base is None
                esize = "1" if in_bytes else "sizeof(%s)" % p.base
                r.append("    size_t sgl_b%d_ = %s ? sgl_dlist_bytes((long long)%s, %s) : 0;"
                         % (k, p.name, expr, esize))
            sizes.append(k)
        total = " + ".join(["%d" % (1 + nscalar)] + ["SGL_DLIST_WORDS(sgl_b%d_)" % k for k in sizes])
        r.append("    sgl_dlist_word *sgl_w_ = sgl_dlist_append(ctx, %s, %s);" % (op, total))
        r.append("    if (!sgl_w_) return;")
        if sizes:
            r.append("    uint32_t sgl_at_ = %d;" % (1 + nscalar))
        for k, p in enumerate(params):
            if p.pointer:
                if n in IMAGES and p.name in IMAGES[n]:
                    w_, h, d, fmt, typ = IMAGES[n][p.name]
                    copy = ("sgl_dlist_image_copy(ctx, &sgl_w_[sgl_at_], %s, %s, %s, %s, %s, %s)"
                            % (p.name, w_, h, d, fmt, typ))
                else:
                    copy = "memcpy(&sgl_w_[sgl_at_], %s, sgl_b%d_)" % (p.name, k)
                r.append("    sgl_w_[%d].u = %s ? sgl_at_ : 0;" % (k + 1, p.name))
                r.append("    if (%s) { %s; sgl_at_ += SGL_DLIST_WORDS(sgl_b%d_); }" % (p.name, copy, k))
            else:
                base = p.ctype
                if base not in WORD_FIELD:
                    raise SystemExit("%s: no word field for %s" % (n, base))
                r.append("    sgl_w_[%d].%s = %s;" % (k + 1, WORD_FIELD[base], p.name))
        r.append("}")
        rec.append("\n".join(r))

        argv_ = []
        for k, p in enumerate(params):
            if p.pointer:
                argv_.append("(%s)(w[%d].u ? (const void *)&w[w[%d].u] : NULL)" % (p.ctype, k + 1, k + 1))
            else:
                argv_.append("(%s)w[%d].%s" % (p.ctype, k + 1, WORD_FIELD[p.ctype]))
        # The impls that can replay this opcode: the core one, then aliases.
        impls = [n] + [a for a in names if a != n and rec_target(a) == n]
        call = []
        for i, impl in enumerate(impls):
            call.append("%sif (sgl_impl_%s) sgl_impl_%s(%s);"
                        % ("" if i == 0 else "else ", impl, impl, ", ".join(argv_)))
        case = ["    case %s:" % op]
        if n in IMAGES or n in UNPACK_COUNTED:
            case.append("        sgl_dlist_unpack_default(ctx, &saved);")
        case += ["        " + c for c in call]
        if n in IMAGES or n in UNPACK_COUNTED:
            case.append("        sgl_dlist_unpack_restore(ctx, &saved);")
        case.append("        break;")
        replay.append("\n".join(case))

    banner = gh.banner  # same provenance note as the headers
    head = banner("dlist_wrap.h", [reg],
                  "Display-list wrappers of every entry point (GL 2.1 spec 5.4);\n"
                  "written by tools/gen_dlist.py (see there), not by gen_headers.py.")
    head = head.replace("by tools/gen_headers.py. Change the script and run it again:\n"
                        " *   tools/gen_headers.py --gl-xml gl.xml --glx-xml glx.xml",
                        "by tools/gen_dlist.py. Change the script and run it again:\n"
                        " *   tools/gen_dlist.py --gl-xml gl.xml")
    h = [head,
         "#ifndef SGL_DLIST_WRAP_H",
         "#define SGL_DLIST_WRAP_H",
         "",
         '#include "state/context.h"',
         "",
         "/* An entry point with display-list semantics is written",
         " *     SGL_API(glFoo)(params) { ... }",
         " * which defines the exported glFoo (the wrapper below) and then the",
         " * hidden implementation sgl_impl_glFoo with the given body. Code",
         " * inside softgl calls sgl_impl_glFoo, never glFoo, so nothing is",
         " * recorded twice. */",
         "#define SGL_API(name) SGL_WRAP_##name sgl_impl_##name",
         "",
         "#ifndef SGL_IMPL_ATTR",
         "#define SGL_IMPL_ATTR SGL_HIDDEN",
         "#endif",
         ""]
    h += decls
    h += [""]
    h += wrap
    h += ["", "#endif", ""]
    gh.emit(os.path.join(args.outdir, "dlist_wrap.h"), "\n".join(h))

    head = banner("dlist_record.c", [reg],
                  "Recording and replay of display-list commands (GL 2.1 spec 5.4);\n"
                  "written by tools/gen_dlist.py (see there).")
    head = head.replace("by tools/gen_headers.py. Change the script and run it again:\n"
                        " *   tools/gen_headers.py --gl-xml gl.xml --glx-xml glx.xml",
                        "by tools/gen_dlist.py. Change the script and run it again:\n"
                        " *   tools/gen_dlist.py --gl-xml gl.xml")
    c = [head,
         "#include <string.h>",
         "",
         "/* Replay calls implementations through weak references: an opcode",
         " * exists in a list only if the wrapper of an implemented command",
         " * recorded it, and unimplemented commands have no wrapper. */",
         '#define SGL_IMPL_ATTR SGL_HIDDEN __attribute__((weak))',
         '#include "api/dlist_wrap.h"',
         '#include "api/dlist.h"',
         "",
         "enum {",
         "    SGL_OP_NONE = 0,"]
    c += ["    %s," % o for o in ops]
    c += ["    SGL_OP_COUNT_", "};", ""]
    c += rec
    c += ["",
          "void sgl_dlist_replay_node(struct sgl_context *ctx, const sgl_dlist_word *w)",
          "{",
          "    sgl_pixel_store saved;",
          "    (void)saved;",
          "    switch (w[0].h.op) {"]
    c += replay
    c += ["    default:",
          "        break;",
          "    }",
          "}",
          "",
          "sgl_dlist_node_kind sgl_dlist_node_kind_of(const sgl_dlist_word *w)",
          "{",
          "    switch (w[0].h.op) {",
          "    case SGL_OP_Begin: return SGL_DLIST_NODE_BEGIN;",
          "    case SGL_OP_End: return SGL_DLIST_NODE_END;",
          "    default: return SGL_DLIST_NODE_OTHER;",
          "    }",
          "}",
          ""]
    gh.emit(os.path.join(args.outdir, "dlist_record.c"), "\n".join(c))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
