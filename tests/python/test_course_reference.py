"""softgl.course against independent implementations: scikit-image's
draw.line (Bresenham), draw.circle_perimeter (Bresenham's midpoint circle),
draw.polygon, segmentation.flood_fill, and colorsys / skimage.color.

Where the algorithm is the same the results are identical. Where the
course's tie-breaking or fill convention differs, the difference is stated
and bounded:
  - DDA vs Bresenham (skimage): they differ only at exact ties (the line
    passes exactly halfway between two pixels), by one pixel in the minor
    coordinate; DDA's Round(v) = floor(v + 1/2) goes to the larger one.
  - scan-line fill vs draw.polygon: skimage samples pixel (r, c) at the
    point (c, r), the course at the centre (x + 1/2, y + 1/2), so the course
    polygon v is compared with skimage's polygon v - 1/2. A pixel whose
    sample lies exactly on an edge is inside in skimage always, in the
    course only on a left or bottom edge: the course mask is a subset of
    skimage's and every pixel in which they differ lies exactly on the
    polygon's boundary.
"""
import colorsys

import numpy as np
import pytest
from skimage import color as skcolor
from skimage import draw, segmentation

from softgl import course

RNG_SEED = 20261221


def sk_line(x0, y0, x1, y1):
    rr, cc = draw.line(y0, x0, y1, x1)
    return np.stack([cc, rr], axis=1)


def test_bresenham_identical_to_skimage_line_including_order():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(1500):
        x0, y0, x1, y1 = (int(v) for v in rng.integers(-40, 40, 4))
        np.testing.assert_array_equal(course.line_bresenham(x0, y0, x1, y1), sk_line(x0, y0, x1, y1),
                                      err_msg="line (%d,%d)-(%d,%d)" % (x0, y0, x1, y1))


def test_dda_differs_from_bresenham_only_at_exact_ties():
    rng = np.random.default_rng(RNG_SEED + 1)
    differing_lines = 0
    for _ in range(1500):
        x0, y0, x1, y1 = (int(v) for v in rng.integers(-40, 40, 4))
        dda, steps = course.line_dda(x0, y0, x1, y1, trace=True)
        ref = sk_line(x0, y0, x1, y1)
        assert dda.shape == ref.shape
        diff = np.nonzero((dda != ref).any(axis=1))[0]
        if len(diff) == 0:
            continue
        differing_lines += 1
        xmajor = abs(x1 - x0) >= abs(y1 - y0)
        minor = 1 if xmajor else 0
        for i in diff:
            assert dda[i, 1 - minor] == ref[i, 1 - minor]  # same major coordinate
            assert abs(dda[i, minor] - ref[i, minor]) == 1
            assert steps["exact"][i] % 1.0 == 0.5  # an exact tie
            assert dda[i, minor] == np.floor(steps["exact"][i] + 0.5)  # DDA took the larger one
    assert differing_lines > 0  # the sample does contain ties


def test_circle_identical_to_skimage_circle_perimeter():
    for r in range(0, 120):
        ours = {tuple(p) for p in course.circle_midpoint(3, -2, r).tolist()}
        rr, cc = draw.circle_perimeter(-2, 3, r, method="bresenham")
        assert ours == set(zip(cc.tolist(), rr.tolist())), "radius %d" % r
        assert len(ours) == len(course.circle_midpoint(3, -2, r))  # each pixel once


def test_circle_equals_the_c_drawing_and_runs_counter_clockwise():
    for r, aspect in ((10, 1.0), (9, (3, 2)), (7, 0.5)):
        pix = course.circle_midpoint(20, 15, r, aspect)
        img = course.circle_image((31, 41), 20, 15, r, aspect)
        drawn = {(x, y) for y, x in np.argwhere((img[:, :, :3] == 0).all(axis=2)).tolist()}
        assert {tuple(p) for p in pix.tolist()} == drawn
        ang = np.unwrap(np.arctan2(pix[:, 1] - 15, pix[:, 0] - 20))
        assert (np.diff(ang) >= -1e-12).all()


def polygon_masks(v, shape):
    ours = course.scanline_fill(v, shape)
    rr, cc = draw.polygon(v[:, 1] - 0.5, v[:, 0] - 0.5, shape=shape)
    ref = np.zeros(shape, bool)
    ref[rr, cc] = True
    return ours, ref


def on_boundary(px, py, v):
    for a, b in zip(v, np.roll(v, -1, axis=0)):
        cross = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])
        if abs(cross) < 1e-9 and min(a[0], b[0]) <= px <= max(a[0], b[0]) and \
                min(a[1], b[1]) <= py <= max(a[1], b[1]):
            return True
    return False


def test_scanline_fill_identical_to_skimage_polygon_off_the_edges():
    # Vertices on the 1/256 grid (no snapping) and never through a centre.
    rng = np.random.default_rng(RNG_SEED + 2)
    for _ in range(300):
        n = int(rng.integers(3, 9))
        v = np.stack([rng.integers(0, 50 * 256, n), rng.integers(0, 40 * 256, n)], axis=1) / 256.0
        ours, ref = polygon_masks(v, (40, 50))
        np.testing.assert_array_equal(ours, ref, err_msg=str(v.tolist()))


def test_scanline_fill_differs_from_skimage_only_on_right_and_top_edges():
    # Vertices at pixel centres: many centres lie exactly on edges.
    rng = np.random.default_rng(RNG_SEED + 3)
    total = 0
    for _ in range(200):
        n = int(rng.integers(3, 7))
        v = rng.integers(0, 30, (n, 2)) + 0.5
        ours, ref = polygon_masks(v, (30, 30))
        assert not (ours & ~ref).any(), "the course filled a pixel skimage did not: %s" % v.tolist()
        for y, x in np.argwhere(ref & ~ours):
            assert on_boundary(x + 0.5, y + 0.5, v), (x, y, v.tolist())
            total += 1
    # the convention at work: a square's right column and top row are out
    sq = np.array([[2.5, 2.5], [6.5, 2.5], [6.5, 5.5], [2.5, 5.5]])
    ours, ref = polygon_masks(sq, (10, 10))
    assert ours.sum() == 4 * 3 and ref.sum() == 5 * 4
    assert total > 0


@pytest.mark.parametrize("connectivity,sk_conn", [(4, 1), (8, 2)])
def test_flood_fill_identical_to_skimage(connectivity, sk_conn):
    rng = np.random.default_rng(RNG_SEED + connectivity)
    for _ in range(60):
        img = rng.integers(0, 3, (37, 45)).astype(np.int16)
        x, y = int(rng.integers(0, 45)), int(rng.integers(0, 37))
        ours = course.flood_fill(img, (x, y), 9, connectivity)
        ref = segmentation.flood_fill(img, (y, x), 9, connectivity=sk_conn)
        np.testing.assert_array_equal(ours, ref)
    before = img.copy()
    course.flood_fill(img, (0, 0), 7, connectivity)
    np.testing.assert_array_equal(img, before)  # input untouched


def test_flood_fill_large_region_has_no_recursion_limit():
    img = np.zeros((1500, 1500), np.uint8)
    img[750, 1:] = 1  # a long wall: the region winds around it
    out = course.flood_fill(img, (0, 0), 5)
    assert (out == 5).sum() == 1500 * 1500 - 1499


def test_boundary_fill_is_the_notes_floodfill():
    # black boundary, white inside, grey fill: the notes' FloodFill
    img = np.full((20, 20, 3), 255, np.uint8)
    img[5, 5:15] = img[14, 5:15] = img[5:15, 5] = img[5:15, 14] = 0
    img[8, 8] = (10, 200, 10)  # a differently coloured pixel inside is filled too
    out = course.flood_fill(img, (10, 10), (128, 128, 128), boundary=(0, 0, 0))
    inside = np.zeros((20, 20), bool)
    inside[6:14, 6:14] = True
    np.testing.assert_array_equal((out == 128).all(axis=2), inside)
    np.testing.assert_array_equal(out[~inside], img[~inside])


def test_hsv_equals_colorsys_and_skimage():
    rng = np.random.default_rng(RNG_SEED + 4)
    rgb = np.concatenate([rng.random((2000, 3)), np.eye(3), [[0.5, 0.5, 0.5], [0, 0, 0], [1, 1, 1]],
                          rng.integers(0, 4, (200, 3)) / 3.0])
    hsv = course.rgb_to_hsv(rgb)
    ref = np.array([colorsys.rgb_to_hsv(*c) for c in rgb])
    ref[:, 0] *= 360.0
    np.testing.assert_allclose(hsv, ref, rtol=0, atol=1e-9)
    sk = skcolor.rgb2hsv(rgb.reshape(1, -1, 3)).reshape(-1, 3)
    sk[:, 0] *= 360.0
    np.testing.assert_allclose(hsv, sk, rtol=0, atol=1e-9)
    assert (hsv[:, 0] >= 0).all() and (hsv[:, 0] < 360).all()
    back = course.hsv_to_rgb(hsv)
    np.testing.assert_allclose(back, rgb, atol=1e-12)
    ref_back = np.array([colorsys.hsv_to_rgb(h / 360.0, s, v) for h, s, v in hsv])
    np.testing.assert_allclose(back, ref_back, atol=1e-12)
    sk_back = skcolor.hsv2rgb((hsv / [360.0, 1, 1]).reshape(1, -1, 3)).reshape(-1, 3)
    np.testing.assert_allclose(back, sk_back, atol=1e-12)


def test_cmy_and_chromaticity():
    rng = np.random.default_rng(RNG_SEED + 5)
    rgb = rng.random((7, 5, 3))
    np.testing.assert_array_equal(course.rgb_to_cmy(rgb), 1.0 - rgb)
    np.testing.assert_allclose(course.cmy_to_rgb(course.rgb_to_cmy(rgb)), rgb, atol=1e-15)
    # chromaticity of skimage's own XYZ of sRGB colours: x = X / (X+Y+Z)
    xyz = skcolor.rgb2xyz(rgb)
    xy = course.xyz_to_xy(xyz)
    np.testing.assert_allclose(xy, xyz[..., :2] / xyz.sum(axis=-1, keepdims=True), atol=1e-15)
    # sRGB's white D65 has the known chromaticity (0.3127, 0.3290)
    np.testing.assert_allclose(course.xyz_to_xy(skcolor.rgb2xyz(np.ones((1, 1, 3))))[0, 0],
                               [0.3127, 0.3290], atol=2e-4)
    np.testing.assert_allclose(course.xyY_to_xyz(course.xyz_to_xyY(xyz)), xyz, atol=1e-12)
    np.testing.assert_array_equal(course.xyz_to_xy([0.0, 0.0, 0.0]), [0.0, 0.0])  # black: none
