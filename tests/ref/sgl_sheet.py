#!/usr/bin/env python3
"""Contact sheet of sgl_scene results, for a human look at the scenes.

    sgl_sheet.py OUT.png [--cols N] [--size PX] FILE.sgl...

Reads the "color" image of each .sgl result file written by sgl_scene (raw
mode) and tiles them, nearest-neighbour scaled to PX x PX, into one PNG.
Only the standard library is used (zlib + struct), no imaging package.
"""
import struct
import sys
import zlib

MAGIC = b"SGLSCN01"
HDR = struct.Struct("<48sIIIII4xdQ")  # sgl_blob_hdr in sgl_ref.h (C padding before the double)


def read_sgl(path):
    """Return (lib, {name: (hdr_tuple, bytes)})."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != MAGIC:
        raise ValueError(f"{path}: not an sgl_scene result")
    (n,) = struct.unpack_from("<I", data, 8)
    lib = data[12:12 + 512].split(b"\0")[0].decode()
    off = 12 + 512
    blobs = {}
    for _ in range(n):
        h = HDR.unpack_from(data, off)
        off += HDR.size
        name = h[0].split(b"\0")[0].decode()
        nbytes = h[7]
        blobs[name] = (h, data[off:off + nbytes])
        off += nbytes
    return lib, blobs


def write_png(path, w, h, rgba_rows):
    raw = b"".join(b"\0" + row for row in rgba_rows)

    def chunk(t, d):
        c = struct.pack(">I", len(d)) + t + d
        return c + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def main(argv):
    cols, size, files, out = 8, 128, [], None
    i = 1
    while i < len(argv):
        if argv[i] == "--cols":
            cols = int(argv[i + 1]); i += 2
        elif argv[i] == "--size":
            size = int(argv[i + 1]); i += 2
        elif out is None:
            out = argv[i]; i += 1
        else:
            files.append(argv[i]); i += 1
    if not out or not files:
        print(__doc__)
        return 2
    tiles = []
    for p in files:
        try:
            _, blobs = read_sgl(p)
        except (OSError, ValueError) as e:
            print(e, file=sys.stderr)
            continue
        if "color" not in blobs:
            tiles.append(None)
            continue
        h, d = blobs["color"]
        tiles.append((h[2], h[3], d))
    rows = (len(tiles) + cols - 1) // cols
    W, H = cols * (size + 2), rows * (size + 2)
    canvas = [bytearray(b"\x40\x40\x40\xff" * W) for _ in range(H)]
    for t, tile in enumerate(tiles):
        if tile is None:
            continue
        w, h, d = tile
        ox, oy = (t % cols) * (size + 2) + 1, (t // cols) * (size + 2) + 1
        for y in range(size):
            sy = h - 1 - (y * h // size)  # sgl images are bottom-up
            row = canvas[oy + y]
            for x in range(size):
                sx = x * w // size
                o = (sy * w + sx) * 4
                row[(ox + x) * 4:(ox + x) * 4 + 4] = d[o:o + 3] + b"\xff"
    write_png(out, W, H, [bytes(r) for r in canvas])
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
