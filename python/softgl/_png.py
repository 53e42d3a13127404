"""PNG encoding (RGB or RGBA, 8 bits) with zlib: no imaging dependency."""
import struct
import zlib

import numpy as np


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def encode(image):
    """PNG bytes of a (height, width, 3|4) uint8 array, top row first."""
    a = np.ascontiguousarray(image)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4):
        raise ValueError("PNG needs a (height, width, 3 or 4) uint8 array, got %s %s" % (a.dtype, a.shape))
    h, w, c = a.shape
    # Filter type 0 (None) on every row (PNG spec 9.2).
    raw = np.concatenate([np.zeros((h, 1), np.uint8), a.reshape(h, w * c)], axis=1).tobytes()
    header = struct.pack(">IIBBBBB", w, h, 8, 6 if c == 4 else 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(raw, 6)) +
            _chunk(b"IEND", b""))


def save(path, image):
    with open(path, "wb") as f:
        f.write(encode(image))
