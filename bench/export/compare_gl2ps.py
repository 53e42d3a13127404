#!/usr/bin/env python3
"""softgl's SOFTGL_EXPORT against gl2ps on one scene (docs/EXPORT.md).

Builds tests/export/export_scene_glut.c as it is (softgl exports it through
SOFTGL_EXPORT) and bench/export/scene_gl2ps.c (the same scene changed for
gl2ps, run on the system's Mesa), under a private Xvfb; rasterizes every page
(rsvg-convert, pdftoppm) at the frame's size and counts the pixels that
differ from the raster frame by more than 8 and 32 of 255. Writes
bench/results/export_gl2ps.csv and the pictures docs/export_*.png, prints a
Markdown table.

    bench/export/compare_gl2ps.py BUILD_DIR        (needs libgl2ps-dev, freeglut3-dev,
                                                   librsvg2-bin, poppler-utils, python3-pil, xvfb)
"""
import csv
import os
import re
import subprocess
import sys
import tempfile

from PIL import Image, ImageChops

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "export"))
from compare_frame import rasterize  # noqa: E402


def differing(frame, page, tol):
    d = ImageChops.difference(frame, page)
    bands = [b.tobytes() for b in d.split()]
    return sum(1 for p in zip(*bands) if max(p) > tol)


def primitives(path, debug_line):
    if path.endswith(".svg"):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        return len(re.findall(r"<(path|polygon|polyline|circle|rect|line|image)\b", text))
    return None


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build"))
    lib = os.path.join(build, "lib")
    tmp = tempfile.mkdtemp(prefix="export_gl2ps.")
    scene = os.path.join(tmp, "scene")
    g2 = os.path.join(tmp, "scene_gl2ps")
    subprocess.run(["cc", "-O1", "-o", scene, os.path.join(ROOT, "tests/export/export_scene_glut.c"),
                    "-lglut", "-lGL"], check=True)
    subprocess.run(["cc", "-O1", "-o", g2, os.path.join(ROOT, "bench/export/scene_gl2ps.c"),
                    "-lgl2ps", "-lglut", "-lGL", "-lm"], check=True)
    r, w = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "640x480x24", "-nolisten", "tcp",
                             "+extension", "GLX"], pass_fds=(w,), stderr=subprocess.DEVNULL)
    os.close(w)
    disp = b""
    while not disp.endswith(b"\n"):
        chunk = os.read(r, 16)
        if not chunk:
            sys.exit("Xvfb did not start")
        disp += chunk
    env = dict(os.environ, DISPLAY=":" + disp.decode().strip())
    soft_env = dict(env, LD_LIBRARY_PATH=lib, SOFTGL_DEBUG="1")
    rows = []
    try:
        frame_path = os.path.join(tmp, "frame.ppm")
        subprocess.run([scene, os.path.join(tmp, "mesa.ppm")], env=env, check=True)
        runs = []
        for tol in ("4", "16"):
            for ext in ("svg", "pdf", "eps"):
                if tol == "16" and ext != "svg":
                    continue
                out = os.path.join(tmp, "softgl_t%s.%s" % (tol, ext))
                p = subprocess.run([scene, frame_path], env=dict(soft_env, SOFTGL_EXPORT=out,
                                                                 SOFTGL_EXPORT_TOLERANCE=tol),
                                   check=True, capture_output=True, text=True)
                line = [ln for ln in p.stderr.splitlines() if "softgl: export" in ln][0]
                runs.append(("softgl SOFTGL_EXPORT (tolerance %s/255)" % tol, out, line.split(": ", 2)[2]))
        outs = [os.path.join(tmp, "gl2ps." + e) for e in ("svg", "pdf", "eps")]
        subprocess.run([g2] + outs, env=env, check=True)
        for o in outs:
            runs.append(("gl2ps 1.4.2 (BSP sort, occlusion culling)", o, ""))
        frame = Image.open(frame_path).convert("RGB")
        mesa = Image.open(os.path.join(tmp, "mesa.ppm")).convert("RGB")
        same = differing(frame, mesa, 1)
        print("raster frames, softgl vs Mesa: %d pixels differ by more than 1" % same)
        pngs = {}
        for who, path, counts in runs:
            ext = path.rsplit(".", 1)[1]
            row = {"exporter": who, "format": ext.upper(), "bytes": os.path.getsize(path),
                   "primitives": primitives(path, counts), "softgl_counts": counts}
            if ext in ("svg", "pdf"):
                png = path + ".png"
                page = rasterize(path, frame.size[0], frame.size[1], png)
                pngs[(who, ext)] = page
                row["diff_gt8"] = differing(frame, page, 8)
                row["diff_gt32"] = differing(frame, page, 32)
            rows.append(row)
        # a detail at 4x: what a vector page keeps that the frame cannot
        zoom = []
        for path in (os.path.join(tmp, "softgl_t4.svg"), os.path.join(tmp, "gl2ps.svg")):
            png = path + ".x4.png"
            subprocess.run(["rsvg-convert", "-w", "1280", "-h", "960", "-b", "black", "-o", png, path], check=True)
            zoom.append(Image.open(png).convert("RGB").crop((400, 160, 720, 400)))
        detail = frame.crop((100, 40, 180, 100)).resize((320, 240), Image.NEAREST)
        strip = Image.new("RGB", (3 * 320 + 16, 240), (255, 255, 255))
        for i, im in enumerate([detail] + zoom):
            strip.paste(im, (i * 328, 0))
        strip.save(os.path.join(ROOT, "docs", "export_zoom.png"))
    finally:
        xvfb.terminate()
        xvfb.wait()
    res = os.path.join(ROOT, "bench", "results", "export_gl2ps.csv")
    with open(res, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=["exporter", "format", "bytes", "primitives", "diff_gt8", "diff_gt32",
                                           "softgl_counts"])
        wr.writeheader()
        for row in rows:
            wr.writerow(row)
    print("| exporter | format | bytes | SVG elements | pixels > 8 | pixels > 32 |")
    print("| --- | --- | ---: | ---: | ---: | ---: |")
    for row in rows:
        print("| %s | %s | %d | %s | %s | %s |" % (row["exporter"], row["format"], row["bytes"],
                                                   row["primitives"] if row["primitives"] is not None else "",
                                                   row.get("diff_gt8", ""), row.get("diff_gt32", "")))
    # pictures: the raster frame, softgl's SVG and PDF, gl2ps's SVG, each rasterized
    soft = [k for k in pngs if k[0].startswith("softgl") and "4/255" in k[0]]
    gl2 = [k for k in pngs if k[0].startswith("gl2ps")]
    panel = [frame] + [pngs[k] for k in soft if k[1] == "svg"] + [pngs[k] for k in soft if k[1] == "pdf"] + \
            [pngs[k] for k in gl2 if k[1] == "svg"]
    w, h = frame.size
    sheet = Image.new("RGB", (2 * w + 8, 2 * h + 8), (255, 255, 255))
    for i, im in enumerate(panel[:4]):
        sheet.paste(im, ((i % 2) * (w + 8), (i // 2) * (h + 8)))
    sheet.save(os.path.join(ROOT, "docs", "export_compare.png"))
    print("wrote", res, "and docs/export_compare.png (frame | softgl SVG / softgl PDF | gl2ps SVG)")


if __name__ == "__main__":
    main()
