#!/usr/bin/env python3
"""Rasterize an exported page (SVG with rsvg-convert, PDF/PS/EPS with
pdftoppm/ps2pdf as available) at the frame's size and compare it with the
raster frame (a binary PPM): prints the count of pixels whose colour differs
by more than TOL in some channel, and exits 1 when it exceeds MAX.

    compare_frame.py FRAME.ppm PAGE.(svg|pdf) TOL MAX [--diff OUT.png] [--png OUT.png]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from PIL import Image, ImageChops


def rasterize(page, w, h, out_png):
    ext = os.path.splitext(page)[1].lower()
    if ext == ".svg":
        ET.parse(page)  # a well-formed XML document, or this raises
        subprocess.run(["rsvg-convert", "-w", str(w), "-h", str(h), "-b", "black", "-o", out_png, page], check=True)
    elif ext == ".pdf":
        base = out_png[:-4]
        # 72 dpi: one PDF point (the page is in points) is one pixel
        subprocess.run(["pdftoppm", "-r", "72", "-png", "-singlefile", page, base], check=True)
    else:
        sys.exit("compare_frame.py: cannot rasterize " + page)
    img = Image.open(out_png).convert("RGB")
    if img.size != (w, h):
        sys.exit("compare_frame.py: page rasterized at %dx%d, frame is %dx%d" % (img.size + (w, h)))
    return img


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frame")
    ap.add_argument("page")
    ap.add_argument("tol", type=int)
    ap.add_argument("max", type=int)
    ap.add_argument("--diff")
    ap.add_argument("--png")
    a = ap.parse_args()
    frame = Image.open(a.frame).convert("RGB")
    with tempfile.TemporaryDirectory() as tmp:
        png = a.png or os.path.join(tmp, "page.png")
        page = rasterize(a.page, frame.size[0], frame.size[1], png)
    diff = ImageChops.difference(frame, page)
    bands = [b.point(lambda v: 255 if v > a.tol else 0) for b in diff.split()]
    mask = ImageChops.lighter(ImageChops.lighter(bands[0], bands[1]), bands[2])
    differing = sum(1 for v in mask.tobytes() if v)
    total = frame.size[0] * frame.size[1]
    if a.diff:
        mask.save(a.diff)
    print("%s: %d of %d pixels differ by more than %d (bound %d)" % (a.page, differing, total, a.tol, a.max))
    return 0 if differing <= a.max else 1


if __name__ == "__main__":
    sys.exit(main())
