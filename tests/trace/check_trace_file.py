#!/usr/bin/env python3
"""Checks a SOFTGL_TRACE file a client wrote: it is complete JSON, holds
exactly the frame asked for, with at least MIN_PRIMS primitives, their
draws, and a PNG image of the frame that is not one flat colour.

usage: check_trace_file.py TRACE.json FRAME MIN_PRIMS
"""
import base64
import json
import sys
import zlib


def main():
    path, frame, min_prims = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    with open(path, encoding="utf-8") as f:
        t = json.load(f)
    frames = t["frames"]
    assert [f["frame"] for f in frames] == [frame], [f["frame"] for f in frames]
    f = frames[0]
    prims = f["primitives"]
    assert len(prims) >= min_prims, len(prims)
    assert all(0 <= p["draw"] < len(f["draws"]) for p in prims)
    assert any(p["result"] == "rasterized" for p in prims)
    png = base64.b64decode(f["image"].split(",", 1)[1])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    # The IDAT data (one chunk per trace_png.c), inflated: not one flat colour.
    pos, idat = 8, b""
    while pos < len(png):
        n = int.from_bytes(png[pos:pos + 4], "big")
        if png[pos + 4:pos + 8] == b"IDAT":
            idat += png[pos + 8:pos + 8 + n]
        pos += 12 + n
    raw = zlib.decompress(idat)
    assert len(raw) == f["height"] * (f["width"] * 4 + 1)
    assert len(set(raw[1:f["width"] * 4 * f["height"]:4])) > 2, "a flat image"
    print("ok: frame %d, %d draws, %d primitives, %dx%d image" % (frame, len(f["draws"]), len(prims), f["width"],
                                                                 f["height"]))


if __name__ == "__main__":
    main()
