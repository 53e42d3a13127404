#!/usr/bin/env python3
"""Regenerate softgl's generated sources and diff them against the tree.

    check_generated.py --root SRC --out DIR [--tree TREE] [--python PY]

Runs SRC/tools/regen.sh DIR (a fresh directory: DIR is removed first), then
compares every file it wrote, DIR/<rel>, with TREE/<rel> (TREE defaults to
SRC, i.e. the checked-in files). Fails, printing a unified diff, when

  - a regenerated file differs from the checked-in one (someone edited a
    generated file by hand, changed a generator without running it, or
    replaced third_party/khronos/*.xml without regenerating: every
    generated file records the registry's sha256, so that line differs);
  - a regenerated file has no checked-in counterpart;
  - a checked-in file under include/ or src/ says "GENERATED FILE" but no
    generator wrote it (it could drift unnoticed);
  - fewer files than expected were written (the check compared nothing).

--tree lets tests/generated/CMakeLists.txt run this against a copy of the
tree with a generated file broken on purpose, to show the check fails.

Python standard library only.
"""

import argparse
import difflib
import os
import shutil
import subprocess
import sys

# gl.h, glext.h, glx.h, proc_table.c, dlist_wrap.h, dlist_record.c
MIN_FILES = 6
MARKER = "GENERATED FILE"


def files_under(top):
    out = []
    for d, _, names in os.walk(top):
        for n in names:
            out.append(os.path.relpath(os.path.join(d, n), top))
    return sorted(out)


def marked_generated(path):
    """True when the file's header comment declares it generated."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            head = f.read(2000)
    except OSError:
        return False
    return MARKER in head


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", required=True, help="source tree (tools/, third_party/)")
    ap.add_argument("--out", required=True, help="scratch directory to regenerate into")
    ap.add_argument("--tree", help="tree holding the checked-in files (default: --root)")
    ap.add_argument("--python", default=sys.executable)
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root)
    tree = os.path.abspath(args.tree or args.root)
    out = os.path.abspath(args.out)

    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    env = dict(os.environ, PYTHON=args.python)
    r = subprocess.run(["sh", os.path.join(root, "tools", "regen.sh"), out],
                       env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        print("FAIL: tools/regen.sh exited with %d" % r.returncode)
        return 1

    produced = files_under(out)
    problems = 0
    for rel in produced:
        new_path = os.path.join(out, rel)
        old_path = os.path.join(tree, rel)
        if not os.path.exists(old_path):
            print("FAIL: %s is generated but not checked in" % rel)
            problems += 1
            continue
        with open(old_path, "rb") as f:
            old = f.read()
        with open(new_path, "rb") as f:
            new = f.read()
        if old == new:
            print("ok   %s" % rel)
            continue
        problems += 1
        print("FAIL: %s differs from what the generators write now" % rel)
        diff = difflib.unified_diff(
            old.decode("utf-8", "replace").splitlines(True),
            new.decode("utf-8", "replace").splitlines(True),
            fromfile="a/%s (checked in)" % rel,
            tofile="b/%s (regenerated)" % rel)
        for line in diff:
            sys.stdout.write(line if line.endswith("\n") else line + "\n\\ No newline at end of file\n")

    # A checked-in file that claims to be generated must be one we regenerate.
    for top in ("include", "src"):
        for rel in files_under(os.path.join(tree, top)):
            rel = os.path.join(top, rel)
            if rel not in produced and marked_generated(os.path.join(tree, rel)):
                print("FAIL: %s says %r but no generator in tools/regen.sh writes it"
                      % (rel, MARKER))
                problems += 1

    if len(produced) < MIN_FILES:
        print("FAIL: only %d files regenerated, expected at least %d"
              % (len(produced), MIN_FILES))
        problems += 1

    if problems:
        print("%d problem(s). If the change is intended, run tools/regen.sh and "
              "commit the regenerated files." % problems)
        return 1
    print("all %d generated files match tools/regen.sh" % len(produced))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
