#!/usr/bin/env python3
"""Run Debian's xscreensaver GL hacks on softgl and on Mesa and grab a frame
of each (issue 12's check: they start and render wherever Mesa's do).

    tools/xscreensaver_frames.py DISPLAY LIBDIR OUTDIR HACK...

Each hack (from /usr/libexec/xscreensaver/) runs for 4 s on DISPLAY (an X
server, e.g. `Xvfb :87 -noreset`), once with LIBDIR (softgl's build/lib)
first on LD_LIBRARY_PATH and once without (Mesa); its own window is grabbed
with xwd (the root window does not show depth-32 windows' colours) and
written as OUTDIR/HACK-softgl.png and -mesa.png. Prints per run whether a
Mesa library was mapped and how many pixels are not black. The hacks draw
random scenes: compare "renders" and look at the images, not pixels.
Needs xwd, xwininfo (x11-apps, x11-utils) and Pillow."""
import os
import struct
import subprocess
import sys
import time

from PIL import Image


def xwd_to_image(data):
    """A 24/32-bit ZPixmap XWD dump (xwd -id) as an RGB image."""
    h = struct.unpack(">25I", data[:100])
    header, width, height, bytes_per_line, ncolors = h[0], h[4], h[5], h[12], h[19]
    pixels = data[header + ncolors * 12:header + ncolors * 12 + bytes_per_line * height]
    return Image.frombuffer("RGBX", (width, height), pixels, "raw", "BGRX", bytes_per_line, 1).convert("RGB")


def grab(display, hack, env):
    p = subprocess.Popen(["/usr/libexec/xscreensaver/" + hack], env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    try:
        time.sleep(4)
        maps = open("/proc/%d/maps" % p.pid).read()
        mesa = any(k in maps for k in ("mesa", "swrast", "llvmpipe"))
        tree = subprocess.run(["xwininfo", "-root", "-children"], env=env, capture_output=True, text=True).stdout
        wid = next((l.split()[0] for l in tree.splitlines() if '"%s"' % hack in l), None)
        if not wid:
            return None, mesa
        dump = subprocess.run(["xwd", "-id", wid, "-silent"], env=env, capture_output=True).stdout
        return xwd_to_image(dump), mesa
    finally:
        p.kill()
        p.wait()


def main():
    display, libdir, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    base = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    base["DISPLAY"] = display
    for hack in sys.argv[4:]:
        for name, env in (("softgl", dict(base, LD_LIBRARY_PATH=libdir)), ("mesa", base)):
            img, mesa = grab(display, hack, env)
            if img is None:
                print("%-16s %-6s no window" % (hack, name))
                continue
            img.save(os.path.join(out, "%s-%s.png" % (hack, name)))
            lit = sum(1 for p in img.convert("L").getdata() if p > 8)
            print("%-16s %-6s mesa-mapped=%-5s non-black=%d of %d" % (hack, name, mesa, lit, img.width * img.height))


if __name__ == "__main__":
    main()
