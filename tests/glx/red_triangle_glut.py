"""The course's red triangle through PyOpenGL + GLUT (freeglut): the same
scene as red_triangle_glut.c, in a 640x480 window at (0,0)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import gluPerspective
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex3f(0.0, 0.0, -5.0)
    glVertex3f(0.0, 1.0, -5.0)
    glVertex3f(1.0, 0.0, -5.0)
    glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, 640.0 / 480.0, 1.0, 500.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE)
glutInitWindowPosition(0, 0)
glutInitWindowSize(640, 480)
glutCreateWindow(b"red triangle")
glClearColor(0.0, 0.0, 0.0, 1.0)
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
