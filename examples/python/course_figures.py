# %% [markdown]
# # The course's figures from Python
#
# A notebook-style script (cells marked `# %%`: open it in Jupyter with
# jupytext, VS Code or Spyder, or run it whole):
#
#     pip install .            # from the repository: the softgl package
#     pip install PyOpenGL     # for the Part I cells
#     python examples/python/course_figures.py out/python
#
# Every picture is computed by softgl's C library: Part I through PyOpenGL
# in a `softgl.Context` (softgl's own OSMesa, no system Mesa), Part II with
# `softgl.course`. In a notebook, a `Context` shows itself as its frame.

# %%
import os
import sys

import numpy as np

import softgl  # before OpenGL: PyOpenGL then draws with softgl
from softgl import course

OUT = sys.argv[1] if len(sys.argv) > 1 else "out/python"
os.makedirs(OUT, exist_ok=True)


def magnify(img, k=12, grid=(200, 200, 200, 255)):
    """A course image (indexed [y, x], row 0 at the bottom) enlarged k times
    with a pixel grid, for looking at single pixels."""
    big = np.kron(img, np.ones((k, k, 1), np.uint8))
    big[::k, :] = grid
    big[:, ::k] = grid
    return big


def plot(pixels, shape, colour=(0, 0, 0, 255), img=None):
    """Pixels (N, 2) of (x, y) set in a white image (or img)."""
    if img is None:
        img = np.full(shape + (4,), 255, np.uint8)
    inside = (pixels[:, 0] >= 0) & (pixels[:, 0] < shape[1]) & (pixels[:, 1] >= 0) & (pixels[:, 1] < shape[0])
    img[pixels[inside, 1], pixels[inside, 0]] = colour
    return img


def save(name, img):
    course.save_png(os.path.join(OUT, name), img)
    print("wrote", os.path.join(OUT, name))


# %% [markdown]
# ## Part I: a lit, depth-tested scene through PyOpenGL

# %%
try:
    from OpenGL import GL, GLU
except ImportError:
    GL = None
    print("PyOpenGL is not installed: the Part I cells are skipped (pip install PyOpenGL)")


def lit_scene(ctx, angle):
    GL.glViewport(0, 0, ctx.width, ctx.height)
    GL.glClearColor(0.95, 0.95, 0.97, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, ctx.width / ctx.height, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    # the light's position is transformed by the modelview matrix of the
    # moment (spec 2.14.1): set here, it is fixed in eye coordinates
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    GLU.gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0)
    GL.glRotatef(angle, 0, 1, 0)
    quad = GLU.gluNewQuadric()
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.2, 0.2, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)
    GL.glPushMatrix()
    GL.glTranslatef(-0.9, 0, 0)
    GLU.gluSphere(quad, 0.8, 32, 16)
    GL.glPopMatrix()
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2, 0.4, 0.9, 1))
    GL.glPushMatrix()
    GL.glTranslatef(0.9, -0.8, 0)
    GL.glRotatef(-90, 1, 0, 0)
    GLU.gluCylinder(quad, 0.6, 0.0, 1.6, 32, 4)
    GL.glPopMatrix()
    GLU.gluDeleteQuadric(quad)
    ctx.check_errors("in lit_scene")


if GL is not None:
    ctx = softgl.Context(320, 240)
    lit_scene(ctx, 30.0)
    ctx.save_png(os.path.join(OUT, "part1_lit_scene.png"))
    print("wrote", os.path.join(OUT, "part1_lit_scene.png"), "on", GL.glGetString(GL.GL_RENDERER).decode())
    ctx  # in a notebook: the frame

# %% [markdown]
# ## Lines: DDA and Bresenham
#
# Bresenham's decision variable d_i (the notes' table), then both lines
# drawn: black where they agree, red where DDA's tie rule differs.

# %%
pix, steps = course.line_bresenham(1, 1, 18, 8, trace=True)
print(" i   x   y   d_i")
for i, s in enumerate(steps):
    print("%2d  %2d  %2d  %4d" % (i, s["x"], s["y"], s["d"]))

shape = (24, 40)
img = np.full(shape + (4,), 255, np.uint8)
for (x0, y0, x1, y1) in ((1, 1, 18, 8), (1, 22, 19, 15), (20, 2, 24, 21), (38, 12, 22, 1)):
    b = course.line_bresenham(x0, y0, x1, y1)
    d = course.line_dda(x0, y0, x1, y1)
    plot(b, shape, (0, 0, 0, 255), img)
    differ = d[(d != b).any(axis=1)]
    plot(differ, shape, (220, 30, 30, 255), img)
save("lines_bresenham_dda.png", magnify(img))

# %% [markdown]
# ## The midpoint circle, square and non-square pixels

# %%
shape = (31, 64)
img = plot(course.circle_midpoint(15, 15, 13), shape)
plot(course.circle_midpoint(47, 15, 13, aspect=(3, 2)), shape, (30, 30, 200, 255), img)
_, t = course.circle_midpoint(0, 0, 13, trace=True)
print("first octant, 4 f(A):", list(zip(t["x"].tolist(), t["y"].tolist(), t["f"].tolist()))[:5], "...")
save("circle_midpoint.png", magnify(img, 8))

# %% [markdown]
# ## Flood fill: 4- and 8-connected from the same seed

# %%
wall = np.zeros((20, 20), np.uint8)
for i in range(20):
    wall[i, i] = 1  # a diagonal wall: 4-connected fill stops, 8-connected leaks
wall[0, :] = wall[-1, :] = wall[:, 0] = wall[:, -1] = 1
f4 = course.flood_fill(wall, (15, 5), 2, connectivity=4)
f8 = course.flood_fill(wall, (15, 5), 2, connectivity=8)
palette = np.array([[255, 255, 255, 255], [0, 0, 0, 255], [120, 170, 240, 255]], np.uint8)
save("flood_fill_4_vs_8.png", magnify(np.concatenate([palette[f4], np.full((20, 2, 4), 255, np.uint8),
                                                      palette[f8]], axis=1)))

# %% [markdown]
# ## Scan-line polygon fill: the crossings of each row (the notes' steps 1-3)

# %%
star = np.array([[3.2, 2.1], [12.5, 8.3], [21.7, 1.6], [17.9, 11.4], [24.3, 19.2], [12.6, 15.1],
                 [2.4, 19.7], [7.3, 11.2]])
mask, rows = course.scanline_fill(star, (22, 27), trace=True)
for r in rows[8:12]:
    print("y=%2d  crossings %s -> spans %s" % (r["y"], np.round(r["exact"], 2).tolist(), r["spans"].tolist()))
img = np.where(mask[..., None], np.array([250, 160, 40, 255], np.uint8), np.uint8(255))
save("polygon_fill_scanline.png", magnify(img.astype(np.uint8)))

# %% [markdown]
# ## Colour models: the HSV hexcone's hues, and CMY as the complement

# %%
h = np.linspace(0, 360, 360, endpoint=False)
s = np.linspace(0, 1, 60)
hsv = np.stack(np.broadcast_arrays(h[None, :], s[:, None], np.ones((60, 1))), axis=-1)
rgb = course.hsv_to_rgb(hsv)
strip = np.concatenate([rgb, np.ones((4, 360, 3)), course.rgb_to_cmy(rgb)], axis=0)
save("colour_hsv_cmy.png", (strip * 255 + 0.5).astype(np.uint8))

# %% [markdown]
# ## Chromaticity: where the sRGB colours fall on the CIE (x, y) diagram

# %%
# linear sRGB -> XYZ (IEC 61966-2-1's matrix, D65 white)
M = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
rng = np.random.default_rng(1)
rgb = rng.random((40000, 3))
xy = course.xyz_to_xy(rgb @ M.T)
img = np.full((200, 200, 4), 255, np.uint8)
ij = np.clip((xy * 250).astype(int), 0, 199)
img[ij[:, 1], ij[:, 0], :3] = (rgb / rgb.max(axis=1, keepdims=True) * 255).astype(np.uint8)
save("cie_xy_chromaticity.png", img)

# %% [markdown]
# ## Hidden-surface removal: three methods, one picture

# %%
def cube(centre, size, rot, colours):
    p = np.array([[dx, dy, dz] for dz in (-1, 1) for dy in (-1, 1) for dx in (-1, 1)], float) * size / 2
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    p = p @ rot.T + centre
    return [(p[list(q)], c) for q, c in zip(quads, colours)]


a, b = np.radians(35), np.radians(25)
rot = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]]) @ \
    np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
faces = cube([60, 60, 0], 60, rot, [(200, 60, 60), (60, 200, 60), (60, 60, 200), (200, 200, 60), (60, 200, 200),
                                    (200, 60, 200)])
faces.append(([[10, 15, -60], [115, 35, 50], [70, 110, -20]], (90, 90, 90)))  # through the cube
zb = course.hsr_zbuffer(faces, (120, 120))
ds, stats = course.hsr_depth_sort(faces, (120, 120), trace=True)
sl = course.hsr_scanline(faces, (120, 120))
bf = course.hsr_backface(faces[:6], (120, 120))
print("depth sort:", stats, "| all three equal:", np.array_equal(zb, ds) and np.array_equal(zb, sl))
gap = np.full((120, 4, 4), 255, np.uint8)
save("hsr_methods.png", np.concatenate([ds, gap, sl, gap, zb, gap, bf], axis=1))

# %% [markdown]
# ## Many frames at once: render_many (local processes, or a Dask cluster)

# %%
def frame(ctx, job):
    lit_scene(ctx, 360.0 * job / 16)


if GL is not None and __name__ == "__main__":
    frames = softgl.render_many(frame, range(16), size=(160, 120), processes=2)
    sheet = np.concatenate([np.concatenate(frames[r * 4:(r + 1) * 4], axis=1) for r in range(4)], axis=0)
    softgl._png.save(os.path.join(OUT, "render_many_sheet.png"), sheet)
    print("wrote", os.path.join(OUT, "render_many_sheet.png"))
