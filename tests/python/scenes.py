"""A parameterised frame for the render_many tests (importable by the
worker processes): a triangle rotating with the job number, drawn with
PyOpenGL in the worker's softgl.Context."""
import os

import softgl  # noqa: F401  (before OpenGL, in the workers too)
from OpenGL import GL


def frame(ctx, job):
    GL.glViewport(0, 0, ctx.width, ctx.height)
    GL.glClearColor(0.0, 0.0, 0.1 + 0.01 * (job % 50), 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRotatef(5.625 * job, 0, 0, 1)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0)
    GL.glVertex2f(-0.7, -0.5)
    GL.glColor3f(0, 1, 0)
    GL.glVertex2f(0.7, -0.5)
    GL.glColor3f(0, 0, 1)
    GL.glVertex2f(0.0, 0.8)
    GL.glEnd()
    return None  # render_many returns ctx.read()


def frame_or_fail(ctx, job):
    """Job 3 raises, job 5 leaves a GL error, job 7 kills its worker."""
    if job == 3:
        raise ValueError("job three refuses")
    if job == 5:
        softgl._lib.softgl.glEnable(0x1234)  # straight to C: no PyOpenGL check
        return None
    if job == 7:
        os._exit(3)
    return frame(ctx, job)


def pyopengl_error(ctx, job):
    GL.glEnable(0x1234)  # PyOpenGL raises its GLError
