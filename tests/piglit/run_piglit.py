#!/usr/bin/env python3
"""Run piglit tests on softgl and check them against a checked-in list.

    run_piglit.py --libdir LIB --groups FILE --expected FILE --out DIR [--record]
                  [--mesa] [--jobs N] [--timeout S] [--platform P]

piglit (Debian package `piglit`) is the conformance suite Mesa is tested
with. This runs the tests of its quick_gl profile (--profile: another, e.g.
quick_shader for the .shader_test files) whose names start with
one of the prefixes in --groups (one per line, '#' comments; "-NAME" leaves a
test out), one test per
process, on the GLX platform under a private Xvfb started with -noreset:

  * softgl (default): LD_LIBRARY_PATH=LIB and an Xvfb WITHOUT the GLX
    extension, so only softgl's client-side GLX can make a context;
  * --mesa: the system's Mesa (llvmpipe), Xvfb with GLX, for comparison.

--platform (PIGLIT_PLATFORM) is glx by default; x11_egl runs the tests on
EGL's X11 platform under that Xvfb, surfaceless_egl on EGL's surfaceless
platform with no X server at all (DISPLAY unset).

Each result (pass, fail, skip, crash, timeout, warn) is compared with the
--expected file ("result<TAB>test name" per line). Any difference fails,
an improvement too: the list changes only together with the change that
explains it (say why in the commit). --record rewrites the list from this
run instead (for that commit). Exit status: 0 all as expected, 1 otherwise,
77 piglit is not installed (a stated prerequisite: tests/piglit/DEPENDENCIES).
"""
import argparse
import bz2
import gzip
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time



def piglit_profile(name):
    """The profile's test list (quick_gl.xml.gz ...), found where piglit is installed."""
    exe = shutil.which("piglit")
    if not exe:
        return None
    for root in ("/usr/lib/x86_64-linux-gnu/piglit", "/usr/lib/piglit", "/usr/local/lib/piglit"):
        p = os.path.join(root, "tests", name + ".xml.gz")
        if os.path.exists(p):
            return p
    out = subprocess.run(["dpkg", "-L", "piglit"], capture_output=True, text=True).stdout
    for line in out.splitlines():
        if line.endswith("/tests/" + name + ".xml.gz"):
            return line
    return None


def read_lines(path):
    with open(path) as f:
        return [l.split("#", 1)[0].rstrip("\n") for l in f if l.split("#", 1)[0].strip()]


def select_tests(profile, lines):
    """Names starting with one of the prefixes; a line "-NAME" leaves out
    that one test (say why in the groups file)."""
    prefixes = [l for l in lines if not l.startswith("-")]
    excluded = {l[1:].strip() for l in lines if l.startswith("-")}
    with gzip.open(profile, "rt") as f:
        # XML attribute values: "&gt;" etc. are the characters themselves.
        names = [html.unescape(n) for n in re.findall(r'<Test [^>]*name="([^"]*)"', f.read())]
    return [n for n in names if any(n.startswith(p) for p in prefixes) and n not in excluded]


def start_xvfb(with_glx):
    """A private Xvfb; it picks a free display itself (-displayfd), so two
    runs starting at once cannot end up on one screen."""
    rfd, wfd = os.pipe()
    args = ["Xvfb", "-displayfd", str(wfd), "-screen", "0", "1024x768x24", "-nolisten", "tcp", "-noreset",
            "+extension" if with_glx else "-extension", "GLX"]
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, pass_fds=(wfd,))
    os.close(wfd)
    with os.fdopen(rfd) as r:
        number = r.readline().strip()
    if not number.isdigit():
        proc.kill()
        raise RuntimeError("Xvfb did not start")
    return proc, f":{number}"


def load_results(outdir):
    for name in ("results.json.bz2", "results.json.gz", "results.json"):
        p = os.path.join(outdir, name)
        if os.path.exists(p):
            opener = bz2.open if p.endswith("bz2") else gzip.open if p.endswith("gz") else open
            with opener(p, "rt") as f:
                return {k: v["result"] for k, v in json.load(f)["tests"].items()}
    raise RuntimeError(f"no results in {outdir}")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--libdir")
    ap.add_argument("--groups", required=True)
    ap.add_argument("--expected", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--record", action="store_true")
    ap.add_argument("--mesa", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=60)
    ap.add_argument("--profile", default="quick_gl", help="piglit profile: quick_gl, or quick_shader (the .shader_test files)")
    ap.add_argument("--platform", default="glx", choices=["glx", "x11_egl", "surfaceless_egl"])
    args = ap.parse_args(argv)

    profile = piglit_profile(args.profile)
    if not profile or not shutil.which("Xvfb"):
        print("SKIP: piglit or Xvfb is not installed (tools/setup-deps.sh test installs them)")
        return 77
    tests = select_tests(profile, read_lines(args.groups))
    if not tests:
        print(f"FAIL: no piglit test matches the groups in {args.groups}")
        return 1
    os.makedirs(args.out, exist_ok=True)
    listfile = os.path.join(args.out, "test-list.txt")
    with open(listfile, "w") as f:
        f.write("\n".join(tests) + "\n")

    env = dict(os.environ)
    env["PIGLIT_PLATFORM"] = args.platform
    for v in ("__GLX_VENDOR_LIBRARY_NAME", "__EGL_VENDOR_LIBRARY_FILENAMES", "EGL_PLATFORM"):
        env.pop(v, None)
    if args.mesa:
        env.pop("LD_LIBRARY_PATH", None)
    else:
        env["LD_LIBRARY_PATH"] = os.path.realpath(args.libdir)
    headless = args.platform == "surfaceless_egl"
    xvfb, display = (None, None) if headless else start_xvfb(with_glx=args.mesa)
    if headless:
        env.pop("DISPLAY", None)
    else:
        env["DISPLAY"] = display
    results_dir = os.path.join(args.out, "results")
    start = time.time()
    try:
        p = subprocess.run(["piglit", "run", args.profile, "-p", args.platform, "-o", "-l", "quiet",
                            "-j", str(args.jobs), "--timeout", str(args.timeout),
                            "--test-list", listfile, results_dir],
                           env=env, capture_output=True, text=True)
    finally:
        if xvfb:
            xvfb.kill()
            xvfb.wait()
    if p.returncode != 0:
        print(p.stdout[-4000:] + p.stderr[-4000:])
        print(f"FAIL: piglit run exited with {p.returncode}")
        return 1
    got = load_results(results_dir)
    counts = {}
    for r in got.values():
        counts[r] = counts.get(r, 0) + 1
    side = ("Mesa" if args.mesa else "softgl") + f" ({args.platform})"
    print(f"{len(got)} piglit tests on {side} in {time.time() - start:.0f} s: "
          + ", ".join(f"{n} {r}" for r, n in sorted(counts.items())))

    if args.record:
        with open(args.expected, "w") as f:
            f.write("# piglit results expected on softgl (tests/piglit/run_piglit.py --record);\n"
                    "# change a line only with the change that explains it.\n")
            for name in sorted(got):
                f.write(f"{got[name]}\t{name}\n")
        print(f"recorded {args.expected}")
        return 0

    expected = {}
    for line in read_lines(args.expected):
        result, name = line.split("\t", 1)
        expected[name] = result
    diffs = []
    for name in sorted(set(expected) | set(got)):
        e, g = expected.get(name, "(not listed)"), got.get(name, "(not run)")
        if e != g:
            diffs.append(f"  {name}: expected {e}, got {g}")
    if diffs:
        print(f"FAIL: {len(diffs)} piglit results differ from {args.expected}:")
        print("\n".join(diffs))
        print("A regression is a bug; an improvement updates the list in the same commit "
              "(run_piglit.py --record), saying why.")
        return 1
    print("all results as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
