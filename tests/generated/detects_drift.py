#!/usr/bin/env python3
"""Show that check_generated.py fails on drift, one kind at a time.

    detects_drift.py --root SRC --work DIR [--python PY]

Copies include/ and src/ of SRC to DIR/tree, checks the unchanged copy
(must pass: the copy itself is faithful), then breaks the copy one way at a
time and requires check_generated.py --tree DIR/tree to fail and to name
the damage in its output:

  enum        a value in include/GL/gl.h changed by hand
  proc_entry  an entry removed from src/api/proc_table.c
  dlist       a line of src/api/dlist_record.c changed
  stray       a file under src/ that says GENERATED FILE but that no
              generator writes
  registry    third_party/khronos/gl.xml replaced (here: a comment
              appended) without regenerating: the recorded sha256 differs

Python standard library only.
"""

import argparse
import hashlib
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def replace_once(path, old, new):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if text.count(old) != 1:
        raise SystemExit("mutation anchor %r found %d times in %s"
                         % (old, text.count(old), path))
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text.replace(old, new))


def mutate_enum(tree, root):
    replace_once(os.path.join(tree, "include/GL/gl.h"),
                 "#define GL_TRIANGLES 0x0004\n", "#define GL_TRIANGLES 0x0005\n")
    return "+#define GL_TRIANGLES 0x0004"


def mutate_proc_entry(tree, root):
    replace_once(os.path.join(tree, "src/api/proc_table.c"),
                 '    {"glClear", glClear, NULL},\n', "")
    return '+    {"glClear", glClear, NULL},'


def mutate_dlist(tree, root):
    line = ("void sgl_rec_glVertex3f(struct sgl_context *ctx, "
            "GLfloat x, GLfloat y, GLfloat z)")
    replace_once(os.path.join(tree, "src/api/dlist_record.c"),
                 line + "\n", line.replace("GLfloat z", "GLdouble z") + "\n")
    return "+" + line


def mutate_stray(tree, root):
    with open(os.path.join(tree, "src/api/stray_generated.c"), "w") as f:
        f.write("/*\n * GENERATED FILE, do not edit.\n */\n")
    return "src/api/stray_generated.c says"


def mutate_registry(tree, root):
    # The generators, the registry and osmesa.h (an input of proc_table.c)
    # of a second source root, whose gl.xml is no longer the checked-in one.
    for top in ("tools", "third_party"):
        shutil.copytree(os.path.join(root, top), os.path.join(tree, top))
    xml = os.path.join(tree, "third_party/khronos/gl.xml")
    with open(xml, "ab") as f:
        f.write(b"<!-- a newer registry -->\n")
    with open(xml, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    return "+ * gl.xml sha256 " + sha


MUTATIONS = [("enum", mutate_enum), ("proc_entry", mutate_proc_entry),
             ("dlist", mutate_dlist), ("stray", mutate_stray),
             ("registry", mutate_registry)]


def fresh_tree(root, work):
    tree = os.path.join(work, "tree")
    shutil.rmtree(tree, ignore_errors=True)
    # Only what check_generated.py compares and scans.
    for top in ("include", "src"):
        shutil.copytree(os.path.join(root, top), os.path.join(tree, top))
    return tree


def check(root, work, tree, python):
    r = subprocess.run([python, os.path.join(HERE, "check_generated.py"),
                        "--root", root, "--out", os.path.join(work, "regen"),
                        "--tree", tree, "--python", python],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    return r.returncode, r.stdout


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--python", default=sys.executable)
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root)
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)

    failures = 0
    rc, out = check(root, work, fresh_tree(root, work), args.python)
    if rc != 0:
        sys.stdout.write(out)
        print("FAIL: the unchanged copy of the tree does not pass")
        return 1
    print("ok   unchanged copy passes")

    for name, mutate in MUTATIONS:
        tree = fresh_tree(root, work)
        expect = mutate(tree, root)
        # A mutation that brings its own tools/ regenerates from there.
        gen_root = tree if os.path.isdir(os.path.join(tree, "tools")) else root
        rc, out = check(gen_root, work, tree, args.python)
        if rc == 0:
            print("FAIL: %s: drift not detected" % name)
            failures += 1
        elif expect not in out:
            sys.stdout.write(out)
            print("FAIL: %s: failed, but the output does not show %r" % (name, expect))
            failures += 1
        else:
            print("ok   %s: detected (%s)" % (name, expect))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
