#!/usr/bin/env python3
"""End to end: the course's transformed-triangle figure (examples/course.c,
frame 2: T(2,1,-7) R(alpha, y) S(1,-2,1) for alpha = 30, 90, ..., 330)
traced with SOFTGL_TRACE, its stage values checked against the matrices the
trace reports, written as a page by softgl-inspect and loaded in headless
Chromium: the DOM must hold the primitive table and the matrix values, and
the screenshot must show the frame (not a blank page).

usage: inspector_page_test.py SOFTGL_COURSE SOFTGL_INSPECT OUT_DIR
"""
import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

FRAME = 2  # the course's third glFinish: figure 03_transformed_triangle


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def mat_vec(m, v):
    # Column-major: element (r, c) is m[c*4 + r].
    return [sum(m[c * 4 + r] * v[c] for c in range(4)) for r in range(4)]


def close(a, b, tol=1e-4):
    return all(abs(x - y) <= tol * (1 + abs(y)) for x, y in zip(a, b))


def run_course(course, out, trace, pixel=None):
    env = dict(os.environ, SOFTGL_TRACE=trace, SOFTGL_TRACE_FRAMES=str(FRAME))
    env.pop("SOFTGL_TRACE_PIXEL", None)
    if pixel:
        env["SOFTGL_TRACE_PIXEL"] = "%d,%d" % pixel
    subprocess.run([course, out], env=env, check=True, stdout=subprocess.DEVNULL, timeout=120)
    with open(trace, encoding="utf-8") as f:
        return json.load(f)


def check_trace(t):
    frames = t["frames"]
    if len(frames) != 1 or frames[0]["frame"] != FRAME:
        fail("expected frame %d only, got %s" % (FRAME, [f["frame"] for f in frames]))
    f = frames[0]
    if (f["width"], f["height"]) != (960, 480):
        fail("frame size %dx%d" % (f["width"], f["height"]))
    if not f["image"].startswith("data:image/png;base64,"):
        fail("no PNG image")
    draws, prims = f["draws"], f["primitives"]
    if len(draws) != 6 or len(prims) != 6:
        fail("%d draws, %d primitives (6 each expected)" % (len(draws), len(prims)))
    for i, (d, p) in enumerate(zip(draws, prims)):
        alpha = 30 + 60 * i
        mv = d["matrices"]["modelview"]
        want = "I\u00b7T(2,1,-7)\u00b7R(%d,0,1,0)\u00b7S(1,-2,1)" % alpha
        if mv["composition"] != want:
            fail("draw %d composition %r, expected %r" % (i, mv["composition"], want))
        if mv["depth"] != 1 or d["matrices"]["projection"]["composition"] != "I\u00b7P":
            fail("draw %d: stack depth %d, projection %r" % (i, mv["depth"], d["matrices"]["projection"]["composition"]))
        if p["draw"] != i or p["kind"] != "triangle" or p["result"] != "rasterized":
            fail("primitive %d: %s" % (i, p))
        proj = d["matrices"]["projection"]["m"]
        vx, vy, vw, vh = d["viewport"]
        n, fr = d["depth_range"]
        for v in p["vertices"]:
            eye = mat_vec(mv["m"], v["obj"])
            clip = mat_vec(proj, eye)
            if not close(v["eye"], eye) or not close(v["clip"], clip):
                fail("primitive %d: eye %s clip %s, expected %s %s" % (i, v["eye"], v["clip"], eye, clip))
            ndc = [c / clip[3] for c in clip[:3]]
            win = [vx + vw / 2 * (ndc[0] + 1), vy + vh / 2 * (ndc[1] + 1), (fr - n) / 2 * ndc[2] + (n + fr) / 2]
            if not close(v["ndc"], ndc) or not close(v["win"], win):
                fail("primitive %d: ndc %s win %s, expected %s %s" % (i, v["ndc"], v["win"], ndc, win))
        # The shoelace area of the window triangle against the snapped one.
        w = [v["win"] for v in p["vertices"]]
        area = ((w[1][0] - w[0][0]) * (w[2][1] - w[0][1]) - (w[2][0] - w[0][0]) * (w[1][1] - w[0][1])) / 2
        if abs(area - p["signed_area"]) > 0.01 * abs(area) + 0.5:
            fail("primitive %d: signed area %s, shoelace %s" % (i, p["signed_area"], area))
        if p["facing"] != ("front" if area > 0 else "back"):
            fail("primitive %d: facing %s with area %s" % (i, p["facing"], area))
    return f


def png_pixels(path=None, data=None):
    """(width, height, bytes per pixel, rows) of an 8-bit RGB/RGBA PNG."""
    if data is None:
        with open(path, "rb") as fh:
            data = fh.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("%s is not a PNG" % path)
    pos, idat, hdr = 8, b"", None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype = hdr[0], hdr[1], hdr[2], hdr[3]
    if depth != 8 or ctype not in (2, 6):
        fail("unexpected PNG format (depth %d, colour type %d)" % (depth, ctype))
    bpp = 4 if ctype == 6 else 3
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if ft == 1:
                line[x] = (line[x] + a) & 255
            elif ft == 2:
                line[x] = (line[x] + b) & 255
            elif ft == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    fail("chromium not found (tests/trace/DEPENDENCIES)")


def main():
    course, inspect, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    trace = os.path.join(out, "transformed_triangle.json")
    t = check_trace(run_course(course, out, trace))
    # Trace again with the pixel at the first triangle's centroid.
    w = [v["win"] for v in t["primitives"][0]["vertices"]]
    pixel = (int(sum(p[0] for p in w) / 3), int(sum(p[1] for p in w) / 3))
    f = check_trace(run_course(course, out, trace, pixel))
    # The trace's image is the figure the course wrote, byte for byte (with
    # the traced pixel's frame drawn unbinned).
    traced = png_pixels(data=base64.b64decode(f["image"][len("data:image/png;base64,"):]))
    written = png_pixels(os.path.join(out, "03_transformed_triangle.png"))
    if traced[:3] != written[:3] or traced[3] != written[3]:
        fail("the trace's image differs from out/03_transformed_triangle.png")
    hist = f["pixel"]
    if (hist["x"], hist["y"]) != pixel or not hist["fragments"]:
        fail("pixel history %s" % hist)
    if hist["fragments"][-1]["fate"] != "written" or hist["fragments"][-1]["primitive"] != 0:
        fail("the centroid's fragment: %s" % hist["fragments"])
    if not close(hist["final_color"], [0, 1, 0, 1]):
        fail("final colour %s (the green triangle expected)" % hist["final_color"])

    # Not a trace, or not JSON: an error, and no page.
    bad = os.path.join(out, "not_a_trace.json")
    for text in ('{"frames": []}', '{"softgl_trace": 1, "frames": [', "nonsense",
                 '{"softgl_trace": 1, "frames": [{"frame": 0}]}'):
        with open(bad, "w") as fh:
            fh.write(text)
        bad_page = os.path.join(out, "bad.html")
        if os.path.exists(bad_page):
            os.remove(bad_page)
        r = subprocess.run([sys.executable, inspect, bad, "-o", bad_page], capture_output=True, text=True)
        if r.returncode != 1 or os.path.exists(bad_page) or "softgl-inspect:" not in r.stderr:
            fail("softgl-inspect on %r: exit %d, %r" % (text, r.returncode, r.stderr))

    page = os.path.join(out, "report.html")
    subprocess.run([sys.executable, inspect, trace, "-o", page], check=True, timeout=60)
    html = open(page, encoding="utf-8").read()
    if "http://" in html or "https://" in html or "src=\"//" in html:
        fail("the page refers to the network")

    browser = chromium()
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1400,1100",
             "--user-data-dir=" + os.path.join(out, "chromium-profile")]
    url = "file://" + os.path.abspath(page)
    dom = subprocess.run([browser] + flags + ["--dump-dom", url], check=True, capture_output=True, text=True,
                         timeout=180).stdout
    for needle in ('id="primitives-%d"' % FRAME, "I\u00b7T(2,1,-7)\u00b7R(30,0,1,0)\u00b7S(1,-2,1)",
                   "R(330,0,1,0)", 'id="pixel-history"', "GL_MODELVIEW", "0.86603", "rasterized"):
        if needle not in dom:
            fail("the rendered DOM lacks %r" % needle)
    # The script ran: the first primitive's detail is shown and its row selected.
    if 'class="detail shown" id="f%d-p0"' % FRAME not in dom or 'class="prim-row selected"' not in dom:
        fail("the page's script did not select the first primitive")
    shown = dom[dom.index('id="f%d-p0"' % FRAME):]
    shown = shown[:shown.find('<div class="detail"', 1)]
    if "stack depth 1" not in shown or "I·P" not in shown:
        fail("the selected primitive's detail lacks its draw's matrix stacks")
    if dom.count('class="prim-row') < 6:
        fail("fewer than 6 primitive rows in the DOM")

    shot = os.path.join(out, "report.png")
    if os.path.exists(shot):
        os.remove(shot)
    subprocess.run([browser] + flags + ["--screenshot=" + shot, url], check=True, capture_output=True, timeout=180)
    width, height, bpp, rows = png_pixels(shot)
    colours = set()
    green = 0
    for row in rows[::2]:
        for x in range(0, width * bpp, bpp * 2):
            px = tuple(row[x:x + 3])
            colours.add(px)
            green += px[1] > 200 and px[0] < 60 and px[2] < 60
    if len(colours) < 8:
        fail("the screenshot is blank (%d colours)" % len(colours))
    if green < 50:
        fail("the screenshot does not show the frame's green triangles (%d green samples)" % green)
    print("ok: %d primitives, pixel %s, page %d bytes, screenshot %dx%d with %d colours, %d green samples"
          % (len(f["primitives"]), pixel, len(html), width, height, len(colours), green))


if __name__ == "__main__":
    main()
