"""softgl.course's interface: traces (the course's tables), the hidden-
surface methods, and bad arguments raising ValueError/TypeError that name
the bad value."""
import numpy as np
import pytest

from softgl import course


def test_bresenham_trace_is_the_notes_table():
    pixels, t = course.line_bresenham(0, 0, 5, 2, trace=True)
    assert t["d"].tolist() == [-1, 3, -3, 1, -5, -1]  # d0 = 2dy - dx, +2dy / +2dy - 2dx
    np.testing.assert_array_equal(np.stack([t["x"], t["y"]], 1), pixels)


def test_dda_trace_holds_the_exact_ordinate():
    _, t = course.line_dda(0, 0, 5, 2, trace=True)
    np.testing.assert_allclose(t["exact"], [0, 0.4, 0.8, 1.2, 1.6, 2.0])


def test_circle_trace_is_four_times_f_at_the_midpoint():
    _, t = course.circle_midpoint(0, 0, 10, trace=True)
    x, y = t["x"].astype(np.int64), t["y"].astype(np.int64)
    assert (t["region"] == 1).all()
    np.testing.assert_array_equal(t["f"], 4 * (x + 1) ** 2 + (2 * y - 1) ** 2 - 4 * 100)
    assert t["f"][0] == 4 - 4 * 10 + 1  # fa0 = 4p^2 - 4q^2 R + q^2
    _, t = course.circle_midpoint(0, 0, 6, aspect=(3, 2), trace=True)
    assert set(t["region"].tolist()) == {1, 2}


def test_fill_traces():
    img = np.zeros((6, 8), np.uint8)
    out, runs = course.flood_fill(img, (3, 2), 1, trace=True)
    assert runs[0]["y"] == 2 and (runs["x1"] - runs["x0"]).sum() == 48
    mask, rows = course.scanline_fill([[1, 1], [7, 1], [4, 5]], (6, 8), trace=True)
    assert [r["y"] for r in rows] == [1, 2, 3, 4]
    for r in rows:
        assert np.array_equal(np.nonzero(mask[r["y"]])[0],
                              np.concatenate([np.arange(a, b) for a, b in r["spans"]]))
        np.testing.assert_array_equal(r["columns"], np.ceil(r["exact"] - 0.5))


def cube(x0, y0, z0, s, colours):
    """A closed axis-aligned cube's six faces, counter-clockwise from outside."""
    p = np.array([[x0 + dx * s, y0 + dy * s, z0 + dz * s] for dz in (0, 1) for dy in (0, 1) for dx in (0, 1)])
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return [(p[list(q)], c) for q, c in zip(quads, colours)]


def scene():
    tilt = np.array([[1, 0, 0], [0, 0.8, -0.6], [0, 0.6, 0.8]]) @ np.array(
        [[0.8, 0, 0.6], [0, 1, 0], [-0.6, 0, 0.8]])
    faces = []
    for (v, c) in cube(-6, -6, -6, 12, [(200, 0, 0), (0, 200, 0), (0, 0, 200), (200, 200, 0), (0, 200, 200),
                                        (200, 0, 200)]):
        faces.append((v @ tilt.T + [20, 20, 0], c))
    faces.append(([[2, 2, -20], [38, 4, 15], [30, 36, -5]], (90, 90, 90)))  # a triangle through the cube
    return faces


def test_the_three_hsr_methods_agree_and_backface_removes_half_a_cube():
    faces = scene()
    zb, depth = course.hsr_zbuffer(faces, (40, 40), trace=True)
    ds, stats = course.hsr_depth_sort(faces, (40, 40), trace=True)
    sl, pieces = course.hsr_scanline(faces, (40, 40), trace=True)
    np.testing.assert_array_equal(ds, zb)
    np.testing.assert_array_equal(sl, zb)
    assert stats["unresolved"] == 0 and stats["splits"] > 0  # the triangle pierces the cube
    assert (pieces["faces_in"] >= 2).any()
    assert np.isneginf(depth[0, 39]) and np.isfinite(depth[20, 20])
    img, t = course.hsr_backface(faces[:6], (40, 40), trace=True)
    assert t["visible"].sum() == 3  # a cube seen in general position shows three faces
    np.testing.assert_array_equal(t["visible"], t["dot"] > 0)
    # backface removal alone is exact for one convex object
    np.testing.assert_array_equal(img, course.hsr_zbuffer(faces[:6], (40, 40)))


@pytest.mark.parametrize("call,exc,text", [
    (lambda: course.line_dda(0, 0, 1.5, 2), TypeError, "x1 must be an int, got 1.5"),
    (lambda: course.line_bresenham("a", 0, 1, 2), TypeError, "'a'"),
    (lambda: course.circle_midpoint(0, 0, -3), ValueError, "r=-3"),
    (lambda: course.circle_midpoint(0, 0, 3, aspect=-1.0), ValueError, "aspect=-1.0"),
    (lambda: course.circle_midpoint(0, 0, 3, aspect=np.pi), ValueError, "aspect=3.14"),
    (lambda: course.flood_fill(np.zeros((4, 4)), (4, 0), 1), ValueError, "seed_xy=(4, 0)"),
    (lambda: course.flood_fill(np.zeros((4, 4)), (0, 0), 1, connectivity=6), ValueError, "connectivity=6"),
    (lambda: course.flood_fill(np.zeros((4, 4), np.uint8), (0, 0), 300), ValueError, "new_value=300"),
    (lambda: course.scanline_fill([[0, 0], [1, 1]], (4, 4)), ValueError, "shape (N >= 3, 2)"),
    (lambda: course.scanline_fill([[0, 0], [1, np.nan], [2, 0]], (4, 4)), ValueError, "polygon_xy[1]"),
    (lambda: course.scanline_fill([[0, 0], [1, 1], [2, 0]], (4, -4)), ValueError, "shape[1] (width)=-4"),
    (lambda: course.rgb_to_hsv([0.2, 1.5, 0.1]), ValueError, "g = 1.5"),
    (lambda: course.hsv_to_rgb([360.0, 0.5, 0.5]), ValueError, "h = 360.0"),
    (lambda: course.rgb_to_cmy([[0.1, 0.2]]), ValueError, "3 components"),
    (lambda: course.xyz_to_xy([0.1, -0.2, 0.3]), ValueError, "Y = -0.2"),
    (lambda: course.hsr_zbuffer([([[0, 0, 0], [1, 0, 0], [0, 1, 0]], (300, 0, 0))], (4, 4)), ValueError,
     "polygons[0] colour=(300, 0, 0)"),
    (lambda: course.hsr_scanline([42], (4, 4)), TypeError, "polygons[0]"),
])
def test_bad_arguments_name_the_bad_value(call, exc, text):
    with pytest.raises(exc) as e:
        call()
    assert text in str(e.value)


def test_save_png_is_the_right_way_up(tmp_path):
    from softgl import _png
    mask = np.zeros((4, 3), bool)
    mask[0, 0] = True  # pixel (0, 0): bottom left
    path = tmp_path / "m.png"
    course.save_png(path, mask)
    data = path.read_bytes()
    assert data.startswith(b"\x89PNG") and data == _png.encode(np.flipud(
        np.where(mask[..., None], np.uint8(0), np.uint8(255)).repeat(3, axis=2)))
