"""The Part II algorithms of the course (include/softgl/course.h) on numpy.

Thin ctypes bindings of libsoftgl's softgl_* functions: every algorithm runs
in C, the same code as softgl's C API, examples and tests.

Coordinates are the course's: (x, y) with y growing upwards. Arrays are
indexed [y, x] with row 0 the bottom row y = 0 (as the course's
softgl_image), so mask[y, x] is pixel (x, y): show them with
matplotlib's origin="lower", or flip with np.flipud (save_png does) for the
usual top-row-first picture. Area algorithms sample pixel (x, y) at its
centre (x + 1/2, y + 1/2), like GL.

With trace=True a function returns (result, trace), the trace being the
course's table of the algorithm's steps (see each function).
"""
import ctypes
import fractions
import math
import numbers

import numpy as np

from . import _lib, _png

_L = _lib.softgl
_dbl_p = ctypes.POINTER(ctypes.c_double)


class _RGBA8(ctypes.Structure):
    _fields_ = [("r", ctypes.c_uint8), ("g", ctypes.c_uint8), ("b", ctypes.c_uint8), ("a", ctypes.c_uint8)]


class _Image(ctypes.Structure):
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("pixels", ctypes.c_void_p)]


class _Vec3(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double), ("z", ctypes.c_double)]


class _Polygon3(ctypes.Structure):
    _fields_ = [("v", ctypes.c_void_p), ("n", ctypes.c_int), ("colour", _RGBA8)]


class _DepthSortStats(ctypes.Structure):
    _fields_ = [("swaps", ctypes.c_int), ("splits", ctypes.c_int), ("drawn", ctypes.c_int),
                ("unresolved", ctypes.c_int)]


# numpy layouts of the trace structs (align=True: C's member alignment).
DDA_STEP = np.dtype([("x", np.int32), ("y", np.int32), ("exact", np.float64)], align=True)
BRESENHAM_STEP = np.dtype([("x", np.int32), ("y", np.int32), ("d", np.int64)], align=True)
CIRCLE_STEP = np.dtype([("x", np.int32), ("y", np.int32), ("region", np.int32), ("f", np.int64)], align=True)
FLOOD_RUN = np.dtype([("y", np.int32), ("x0", np.int32), ("x1", np.int32), ("pending", np.int64)])
HSR_PIECE = np.dtype([("y", np.int32), ("x0", np.int32), ("x1", np.int32), ("faces_in", np.int32),
                      ("face", np.int32)])

_FLOOD_SPAN_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_long)
_SCAN_ROW_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, _dbl_p,
                                ctypes.POINTER(ctypes.c_int64))
_HSR_SPAN_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                ctypes.c_int)


def _proto(name, restype, *argtypes):
    f = getattr(_L, name)
    f.restype, f.argtypes = restype, list(argtypes)
    return f


_c_int, _c_long, _vp = ctypes.c_int, ctypes.c_long, ctypes.c_void_p
_line_dda_pixels = _proto("softgl_line_dda_pixels", _c_int, _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_line_bres_pixels = _proto("softgl_line_bresenham_pixels", _c_int, _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_line_dda_trace = _proto("softgl_line_dda_trace", _c_int, _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_line_bres_trace = _proto("softgl_line_bresenham_trace", _c_int, _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_circle_arc = _proto("softgl_circle_midpoint_arc", _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_circle_trace = _proto("softgl_circle_midpoint_trace", _c_int, _c_int, _c_int, _c_int, _vp, _c_int)
_circle_draw = _proto("softgl_circle_midpoint", _c_int, ctypes.POINTER(_Image), _c_int, _c_int, _c_int, _c_int,
                      _c_int, _RGBA8)
_flood_trace = _proto("softgl_flood_fill_trace", _c_long, ctypes.POINTER(_Image), _c_int, _c_int, _RGBA8, _RGBA8,
                      _c_int, _FLOOD_SPAN_FN, _vp)
_fill_trace = _proto("softgl_polygon_fill_scanline_trace", _c_long, ctypes.POINTER(_Image), _vp, _c_int, _RGBA8,
                     _SCAN_ROW_FN, _vp)
_colour_convert = _proto("softgl_colour_convert", _c_int, _c_int, _vp, _vp, ctypes.c_size_t)
_backface_trace = _proto("softgl_hsr_backface_trace", _c_int, ctypes.POINTER(_Polygon3), _c_int, ctypes.c_double,
                         ctypes.c_double, ctypes.c_double, ctypes.c_double, _vp, _vp)
_depth_sort = _proto("softgl_hsr_depth_sort", _c_int, ctypes.POINTER(_Image), ctypes.POINTER(_Polygon3), _c_int,
                     ctypes.POINTER(_DepthSortStats))
_hsr_scanline_trace = _proto("softgl_hsr_scanline_trace", _c_int, ctypes.POINTER(_Image),
                             ctypes.POINTER(_Polygon3), _c_int, _HSR_SPAN_FN, _vp)
_zbuffer_depth = _proto("softgl_hsr_zbuffer_depth", _c_int, ctypes.POINTER(_Image), ctypes.POINTER(_Polygon3),
                        _c_int, _vp)

# The C side's limits (course.h): vertices below 2^20 pixels; images as big
# as the caller's memory, but a course figure is small.
COORD_LIMIT = 1048576.0
MAX_IMAGE_PIXELS = 1 << 28


# ---- argument checks ---------------------------------------------------------
def _int_arg(fn, name, v, lo=-(1 << 30), hi=1 << 30):
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise TypeError("%s: %s must be an int, got %r" % (fn, name, v))
    if not lo <= int(v) <= hi:
        raise ValueError("%s: %s=%r is out of range [%d, %d]" % (fn, name, v, lo, hi))
    return int(v)


def _shape_arg(fn, shape):
    try:
        h, w = shape
    except (TypeError, ValueError):
        raise TypeError("%s: shape must be (height, width), got %r" % (fn, shape)) from None
    h = _int_arg(fn, "shape[0] (height)", h, 1, 1 << 20)
    w = _int_arg(fn, "shape[1] (width)", w, 1, 1 << 20)
    if h * w > MAX_IMAGE_PIXELS:
        raise ValueError("%s: shape=%r has more than %d pixels" % (fn, shape, MAX_IMAGE_PIXELS))
    return h, w


def _colour_arg(fn, name, c):
    try:
        vals = [int(v) for v in c]
        ok = len(vals) in (3, 4) and all(float(v) == int(v) and 0 <= int(v) <= 255 for v in c)
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError("%s: %s=%r is not an (r, g, b) or (r, g, b, a) of ints in [0, 255]" % (fn, name, c))
    if len(vals) == 3:
        vals.append(255)
    return _RGBA8(*vals)


def _points_arg(fn, name, pts, dims):
    try:
        a = np.asarray(pts, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError("%s: %s must be an (N, %d) array of numbers, got %r" % (fn, name, dims, pts)) from None
    if a.ndim != 2 or a.shape[1] != dims or a.shape[0] < 3:
        raise ValueError("%s: %s must have shape (N >= 3, %d), got %s" % (fn, name, dims, a.shape))
    bad = ~np.isfinite(a) | (np.abs(a[:, :2]).max(axis=1, keepdims=True) >= COORD_LIMIT)
    if bad.any():
        i = int(np.argwhere(bad)[0][0])
        raise ValueError("%s: %s[%d] = %r is not finite or not below %g in magnitude" %
                         (fn, name, i, a[i].tolist(), COORD_LIMIT))
    return np.ascontiguousarray(a)


class _CImage:
    """A softgl_image over a numpy (height, width, 4) uint8 array (row 0 =
    y = 0, the course's order, so no flipping anywhere)."""

    def __init__(self, h, w, fill=(0, 0, 0, 0)):
        self.array = np.empty((h, w, 4), np.uint8)
        self.array[:] = fill
        self.c = _Image(w, h, self.array.ctypes.data)


# ---- lines ---------------------------------------------------------------------
def _line(fn, pixels_fn, trace_fn, step_dtype, x0, y0, x1, y1, trace):
    x0, y0, x1, y1 = (_int_arg(fn, n, v) for n, v in (("x0", x0), ("y0", y0), ("x1", x1), ("y1", y1)))
    n = max(abs(x1 - x0), abs(y1 - y0)) + 1
    if n > 1 << 26:
        raise ValueError("%s: a line of %d pixels is too long" % (fn, n))
    if trace:
        steps = np.zeros(n, step_dtype)
        got = trace_fn(x0, y0, x1, y1, steps.ctypes.data, n)
        assert got == n
        return np.stack([steps["x"], steps["y"]], axis=1).astype(np.int64), steps
    xy = np.zeros((n, 2), np.intc)
    got = pixels_fn(x0, y0, x1, y1, xy.ctypes.data, n)
    assert got == n
    return xy.astype(np.int64)


def line_dda(x0, y0, x1, y1, *, trace=False):
    """The DDA line from (x0, y0) to (x1, y1), both ends included: an (N, 2)
    int array of (x, y) in drawing order. trace: a structured array with
    x, y and `exact`, the unrounded minor coordinate that Round() made into
    the pixel (the notes' y_i)."""
    return _line("line_dda", _line_dda_pixels, _line_dda_trace, DDA_STEP, x0, y0, x1, y1, trace)


def line_bresenham(x0, y0, x1, y1, *, trace=False):
    """Bresenham's line, as line_dda. trace: x, y and `d`, the decision
    variable d_i held at each pixel (d_0 = 2dy - dx; d >= 0 steps the minor
    axis towards P1; for y-major lines x and y exchange roles)."""
    return _line("line_bresenham", _line_bres_pixels, _line_bres_trace, BRESENHAM_STEP, x0, y0, x1, y1, trace)


# ---- circle --------------------------------------------------------------------
def _aspect_arg(aspect):
    if isinstance(aspect, tuple):
        if len(aspect) != 2:
            raise ValueError("circle_midpoint: aspect=%r must be a number or (p, q)" % (aspect,))
        p = _int_arg("circle_midpoint", "aspect p", aspect[0], 1, 1 << 15)
        q = _int_arg("circle_midpoint", "aspect q", aspect[1], 1, 1 << 15)
        return p, q
    if isinstance(aspect, bool) or not isinstance(aspect, numbers.Real) or not math.isfinite(aspect) or aspect <= 0:
        raise ValueError("circle_midpoint: aspect=%r must be a positive number (pixel width/height)" % (aspect,))
    f = fractions.Fraction(aspect).limit_denominator(1000)
    if abs(float(f) - aspect) > 1e-9 * aspect or f.numerator > 1 << 15:
        raise ValueError("circle_midpoint: aspect=%r is not a ratio p/q of small integers; pass (p, q)" % (aspect,))
    return f.numerator, f.denominator


def circle_midpoint(xc, yc, r, aspect=1.0, *, trace=False):
    """The midpoint circle of radius r (in pixel heights) centred on pixel
    (xc, yc) on a device of pixel aspect `aspect` = width/height (a number
    or (p, q)): an (N, 2) int array of every pixel of the curve, once each,
    counter-clockwise from (xc + r_x, yc). The algorithm computes the first
    quadrant (softgl_circle_midpoint_arc, with eight-way symmetry for square
    pixels) and the other three are its mirror images, as
    softgl_circle_midpoint draws them. trace: x, y relative to the centre,
    `region` (1: T/S choice, 2: U/S) and `f`, the decision variable 4 f(A)
    or 4 f(B) held at each pixel of the walk (the first octant for square
    pixels, the whole quadrant otherwise)."""
    xc = _int_arg("circle_midpoint", "xc", xc)
    yc = _int_arg("circle_midpoint", "yc", yc)
    r = _int_arg("circle_midpoint", "r", r, 0, 1 << 20)
    p, q = _aspect_arg(aspect)
    n = _circle_arc(r, p, q, None, 0)
    if n < 0:
        raise ValueError("circle_midpoint: r=%d with aspect %d/%d is too large" % (r, p, q))
    arc = np.zeros((n, 2), np.intc)
    _circle_arc(r, p, q, arc.ctypes.data, n)
    arc = arc.astype(np.int64)
    quads = np.concatenate([arc * (sx, sy) for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))])
    quads = np.unique(quads, axis=0)
    angle = np.mod(np.arctan2(quads[:, 1] * float(q), quads[:, 0] * float(p)), 2 * np.pi)
    pixels = quads[np.lexsort((np.hypot(quads[:, 0], quads[:, 1]), angle))] + (xc, yc)
    if not trace:
        return pixels
    m = _circle_trace(r, p, q, None, 0)
    steps = np.zeros(m, CIRCLE_STEP)
    _circle_trace(r, p, q, steps.ctypes.data, m)
    return pixels, steps


def circle_image(shape, xc, yc, r, aspect=1.0, colour=(0, 0, 0, 255), background=(255, 255, 255, 255)):
    """The circle drawn into a new (height, width, 4) image by
    softgl_circle_midpoint (clipped at the edges)."""
    h, w = _shape_arg("circle_image", shape)
    p, q = _aspect_arg(aspect)
    bg = _colour_arg("circle_image", "background", background)
    img = _CImage(h, w, (bg.r, bg.g, bg.b, bg.a))
    if _circle_draw(ctypes.byref(img.c), _int_arg("circle_image", "xc", xc), _int_arg("circle_image", "yc", yc),
                    _int_arg("circle_image", "r", r, 0, 1 << 20), p, q,
                    _colour_arg("circle_image", "colour", colour)) < 0:
        raise ValueError("circle_image: r=%r with aspect %d/%d is too large" % (r, p, q))
    return img.array


# ---- flood fill ------------------------------------------------------------------
_WHITE, _BLACK, _GREY = (255, 255, 255, 255), (0, 0, 0, 255), (128, 128, 128, 255)


def flood_fill(image, seed_xy, new_value, connectivity=4, *, boundary=None, trace=False):
    """Flood fill of a 2-D array (or (H, W, C) array of pixel vectors)
    indexed [y, x], from seed_xy = (x, y): returns a new array (the input is
    untouched) where the region is set to new_value.

    The region is, by default, the pixels equal to the seed's value that are
    joined to the seed through 4- (or 8-) neighbours of that value, as
    scikit-image's flood_fill. With `boundary` given it is the course's
    boundary fill: the pixels reachable through neighbours that are neither
    `boundary` nor `new_value` (the notes' FloodFill, black = boundary,
    gray = fill).

    Either way the region is found by softgl_flood_fill_trace, the course's
    fill with an explicit heap stack of spans (no recursion, no depth limit),
    run on a two-colour image of the fillable pixels. trace: the runs
    (y, x0, x1 exclusive) in fill order, with the seeds then pending."""
    fn = "flood_fill"
    a = np.asarray(image)
    if a.ndim not in (2, 3) or a.shape[0] < 1 or a.shape[1] < 1:
        raise ValueError("%s: image must be 2-D (H, W) or (H, W, C), got shape %s" % (fn, a.shape))
    h, w = a.shape[:2]
    try:
        sx, sy = seed_xy
    except (TypeError, ValueError):
        raise TypeError("%s: seed_xy must be (x, y), got %r" % (fn, seed_xy)) from None
    sx = _int_arg(fn, "seed_xy[0] (x)", sx)
    sy = _int_arg(fn, "seed_xy[1] (y)", sy)
    if not (0 <= sx < w and 0 <= sy < h):
        raise ValueError("%s: seed_xy=%r is outside the %dx%d image" % (fn, (sx, sy), w, h))
    if connectivity not in (4, 8) or isinstance(connectivity, bool):
        raise ValueError("%s: connectivity=%r must be 4 or 8" % (fn, connectivity))
    pix_shape = a.shape[2:]
    try:
        value = np.broadcast_to(np.asarray(new_value, dtype=a.dtype), pix_shape)
        if not np.array_equal(value.astype(np.float64), np.broadcast_to(np.asarray(new_value, np.float64),
                                                                       pix_shape)):
            raise ValueError
    except (TypeError, ValueError, OverflowError):
        raise ValueError("%s: new_value=%r does not fit the image's pixels (%s of shape %s)" %
                         (fn, new_value, a.dtype, pix_shape)) from None

    def equal(v):
        e = a == v
        return e.all(axis=2) if a.ndim == 3 else e

    if boundary is None:
        fillable = equal(a[sy, sx])
    else:
        try:
            b = np.broadcast_to(np.asarray(boundary, dtype=a.dtype), pix_shape)
        except (TypeError, ValueError, OverflowError):
            raise ValueError("%s: boundary=%r does not fit the image's pixels" % (fn, boundary)) from None
        fillable = ~equal(b) & ~equal(value)
    img = _CImage(h, w, _BLACK)
    img.array[fillable] = _WHITE
    runs = []
    cb = _FLOOD_SPAN_FN(lambda _u, y, x0, x1, pending: runs.append((y, x0, x1, pending))) if trace \
        else _FLOOD_SPAN_FN()
    n = _flood_trace(ctypes.byref(img.c), sx, sy, _RGBA8(*_BLACK), _RGBA8(*_GREY), connectivity, cb, None)
    if n < 0:
        raise MemoryError("flood_fill: out of memory")
    out = a.copy()
    out[(img.array == _GREY).all(axis=2)] = value
    if trace:
        return out, np.array(runs, FLOOD_RUN)
    return out


# ---- polygon fill ------------------------------------------------------------------
def scanline_fill(polygon_xy, shape, *, trace=False):
    """The scan-line fill of a polygon (N, 2) of (x, y) vertices, even-odd
    rule, the course's convention (a pixel centre on an edge is inside only
    on a left or bottom edge; y_min vertices in, y_max out; bottom
    horizontal edges drawn, top ones not; vertices snapped to 1/256 pixel):
    a bool mask of `shape` (height, width), mask[y, x]. trace: one dict per
    scanned row, bottom up: y, `exact` (its sorted crossings' x), `columns`
    (the first pixel column at or right of each) and `spans` ([x0, x1)
    pairs before clipping)."""
    fn = "scanline_fill"
    v = _points_arg(fn, "polygon_xy", polygon_xy, 2)
    h, w = _shape_arg(fn, shape)
    img = _CImage(h, w)
    rows = []

    def on_row(_u, y, n, exact, cols):
        c = np.ctypeslib.as_array(cols, (n,)).copy() if n else np.zeros(0, np.int64)
        rows.append({"y": y, "exact": np.ctypeslib.as_array(exact, (n,)).copy() if n else np.zeros(0),
                     "columns": c, "spans": c.reshape(-1, 2)})

    cb = _SCAN_ROW_FN(on_row) if trace else _SCAN_ROW_FN()
    if _fill_trace(ctypes.byref(img.c), v.ctypes.data, len(v), _RGBA8(255, 255, 255, 255), cb, None) < 0:
        raise MemoryError("scanline_fill: out of memory")
    mask = img.array[:, :, 3] != 0
    return (mask, rows) if trace else mask


# ---- colour models -------------------------------------------------------------------
_OPS = {"rgb_to_cmy": 1, "cmy_to_rgb": 2, "rgb_to_hsv": 3, "hsv_to_rgb": 4, "xyz_to_xyY": 5, "xyY_to_xyz": 6}


def _convert(fn, values, ranges):
    try:
        a = np.array(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError("%s: expected an array of numbers (..., 3), got %r" % (fn, values)) from None
    if a.ndim < 1 or a.shape[-1] != 3:
        raise ValueError("%s: the last axis must have 3 components, got shape %s" % (fn, a.shape))
    for k, (lo, hi, hi_open, name) in enumerate(ranges):
        comp = a[..., k]
        bad = ~np.isfinite(comp) | (comp < lo) | ((comp >= hi) if hi_open else (comp > hi))
        if bad.any():
            idx = tuple(int(i) for i in np.argwhere(bad)[0])
            raise ValueError("%s: %s = %r at index %s is outside [%g, %g%s" %
                             (fn, name, float(comp[idx]), idx, lo, hi, ")" if hi_open else "]"))
    flat = np.ascontiguousarray(a.reshape(-1, 3))
    out = np.empty_like(flat)
    _colour_convert(_OPS[fn], flat.ctypes.data, out.ctypes.data, len(flat))
    return out.reshape(a.shape)


_UNIT = (0.0, 1.0, False)


def rgb_to_cmy(rgb):
    """(..., 3) RGB in [0, 1] -> CMY = 1 - RGB."""
    return _convert("rgb_to_cmy", rgb, [_UNIT + ("r",), _UNIT + ("g",), _UNIT + ("b",)])


def cmy_to_rgb(cmy):
    """(..., 3) CMY in [0, 1] -> RGB."""
    return _convert("cmy_to_rgb", cmy, [_UNIT + ("c",), _UNIT + ("m",), _UNIT + ("y",)])


def rgb_to_hsv(rgb):
    """(..., 3) RGB in [0, 1] -> HSV, hue in degrees [0, 360) (0 red, 120
    green, 240 blue; 0 for greys), s and v in [0, 1]."""
    return _convert("rgb_to_hsv", rgb, [_UNIT + ("r",), _UNIT + ("g",), _UNIT + ("b",)])


def hsv_to_rgb(hsv):
    """(..., 3) HSV (hue in degrees [0, 360), s, v in [0, 1]) -> RGB."""
    return _convert("hsv_to_rgb", hsv, [(0.0, 360.0, True, "h"), _UNIT + ("s",), _UNIT + ("v",)])


def xyz_to_xy(xyz):
    """(..., 3) CIE XYZ tristimulus values (>= 0) -> (..., 2) chromaticity
    (x, y) = (X, Y) / (X + Y + Z); black (0, 0, 0) has none and gives (0, 0),
    as softgl_chromaticity."""
    inf = (0.0, math.inf, False)
    return _convert("xyz_to_xyY", xyz, [inf + ("X",), inf + ("Y",), inf + ("Z",)])[..., :2]


def xyz_to_xyY(xyz):
    """(..., 3) XYZ -> (..., 3) xyY (chromaticity and luminance)."""
    inf = (0.0, math.inf, False)
    return _convert("xyz_to_xyY", xyz, [inf + ("X",), inf + ("Y",), inf + ("Z",)])


def xyY_to_xyz(xyY):
    """(..., 3) xyY -> XYZ (y == 0 gives black)."""
    inf = (0.0, math.inf, False)
    return _convert("xyY_to_xyz", xyY, [_UNIT + ("x",), _UNIT + ("y",), inf + ("Y",)])


# ---- hidden-surface removal --------------------------------------------------------------
class _Scene:
    """The polygons as softgl_polygon3s: [(vertices (N, 3), colour), ...] or
    dicts with "vertices" and "colour"; (x, y) in pixels, z towards the
    viewer, counter-clockwise seen from outside."""

    def __init__(self, fn, polygons):
        try:
            polygons = list(polygons)
        except TypeError:
            raise TypeError("%s: polygons must be a list of (vertices, colour), got %r" % (fn, polygons)) from None
        self.keep = []
        self.c = (_Polygon3 * max(1, len(polygons)))()
        for i, p in enumerate(polygons):
            if isinstance(p, dict):
                verts, colour = p.get("vertices"), p.get("colour", p.get("color"))
            else:
                try:
                    verts, colour = p
                except (TypeError, ValueError):
                    raise TypeError("%s: polygons[%d] must be (vertices, colour), got %r" % (fn, i, p)) from None
            v = _points_arg(fn, "polygons[%d] vertices" % i, verts, 3)
            self.keep.append(v)
            self.c[i] = _Polygon3(v.ctypes.data, len(v), _colour_arg(fn, "polygons[%d] colour" % i, colour))
        self.n = len(polygons)


def _hsr_image(fn, shape, background):
    h, w = _shape_arg(fn, shape)
    bg = _colour_arg(fn, "background", background)
    return _CImage(h, w, (bg.r, bg.g, bg.b, bg.a))


def hsr_backface(polygons, shape, viewer=(0.0, 0.0, 1.0, 0.0), *, background=(255, 255, 255, 255), trace=False):
    """Back-face removal: the faces whose normal N = k x l (first three
    vertices) makes <N, v> > 0 with the vector v to the viewer (homogeneous:
    w = 0 a direction, the default looks down -z), painted in list order
    with the scan-line fill. Enough for one convex object; an image
    (height, width, 4) indexed [y, x]. trace: {"visible": bool per face,
    "dot": <N, v> per face}."""
    fn = "hsr_backface"
    scene = _Scene(fn, polygons)
    try:
        vx, vy, vz, vw = (float(c) for c in viewer)
    except (TypeError, ValueError):
        raise ValueError("%s: viewer=%r must be (x, y, z, w)" % (fn, viewer)) from None
    img = _hsr_image(fn, shape, background)
    visible = np.zeros(max(1, scene.n), np.uint8)
    dot = np.zeros(max(1, scene.n), np.float64)
    _backface_trace(scene.c, scene.n, vx, vy, vz, vw, visible.ctypes.data, dot.ctypes.data)
    for i in range(scene.n):
        if visible[i]:
            v2 = np.ascontiguousarray(scene.keep[i][:, :2])
            if _fill_trace(ctypes.byref(img.c), v2.ctypes.data, len(v2), scene.c[i].colour, _SCAN_ROW_FN(),
                           None) < 0:
                raise MemoryError("%s: out of memory" % fn)
    if trace:
        return img.array, {"visible": visible[:scene.n].astype(bool), "dot": dot[:scene.n]}
    return img.array


def hsr_depth_sort(polygons, shape, *, background=(255, 255, 255, 255), trace=False):
    """Newell-Newell-Sancha depth sort (painter's algorithm, tests (a)-(e),
    swaps and splits): an image (height, width, 4) indexed [y, x]. trace:
    {"swaps", "splits", "drawn", "unresolved"} counts."""
    fn = "hsr_depth_sort"
    scene = _Scene(fn, polygons)
    img = _hsr_image(fn, shape, background)
    st = _DepthSortStats()
    if _depth_sort(ctypes.byref(img.c), scene.c, scene.n, ctypes.byref(st)) < 0:
        raise MemoryError("%s: out of memory" % fn)
    if trace:
        return img.array, {k: getattr(st, k) for k, _ in _DepthSortStats._fields_}
    return img.array


def hsr_scanline(polygons, shape, *, background=(255, 255, 255, 255), trace=False):
    """The scan-line hidden-surface algorithm (edge list, face list with
    in-out flags, active edge list): an image. trace: a structured array of
    the painted pieces (y, x0, x1 exclusive, faces_in: how many faces' flags
    were set there, face: the face drawn)."""
    fn = "hsr_scanline"
    scene = _Scene(fn, polygons)
    img = _hsr_image(fn, shape, background)
    pieces = []
    cb = _HSR_SPAN_FN(lambda _u, y, x0, x1, nin, f: pieces.append((y, x0, x1, nin, f))) if trace \
        else _HSR_SPAN_FN()
    if _hsr_scanline_trace(ctypes.byref(img.c), scene.c, scene.n, cb, None) < 0:
        raise MemoryError("%s: out of memory" % fn)
    return (img.array, np.array(pieces, HSR_PIECE)) if trace else img.array


def hsr_zbuffer(polygons, shape, *, background=(255, 255, 255, 255), trace=False):
    """The z-buffer (faces in list order, written if Z >= ReadZ): an image.
    trace: the depth buffer (height, width) float64, -inf where no face is."""
    fn = "hsr_zbuffer"
    scene = _Scene(fn, polygons)
    img = _hsr_image(fn, shape, background)
    depth = np.empty(img.array.shape[:2], np.float64)
    if _zbuffer_depth(ctypes.byref(img.c), scene.c, scene.n, depth.ctypes.data) < 0:
        raise MemoryError("%s: out of memory" % fn)
    return (img.array, depth) if trace else img.array


def save_png(path, image):
    """Writes a course image (indexed [y, x], row 0 at the bottom) as a PNG,
    the right way up. A bool mask is written black on white."""
    a = np.asarray(image)
    if a.dtype == bool:
        a = np.where(a[..., None], np.uint8(0), np.uint8(255)).repeat(3, axis=2)
    _png.save(path, np.flipud(a))
