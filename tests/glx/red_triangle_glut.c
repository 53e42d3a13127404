/* The course's red triangle (course notes, "Colors": glColor3f(1,0,0) and
 * the triangle (0,0,-5) (0,1,-5) (1,0,-5)) under the course's initial
 * settings (gluPerspective(45, 640/480, 1, 500), depth test), in a
 * 640x480 freeglut window. argv[1] == "single" uses a single-buffered
 * window shown by glFlush, as many classic programs are. */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <string.h>

static int single;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0, 0.0, -5.0);
    glVertex3f(0.0, 1.0, -5.0);
    glVertex3f(1.0, 0.0, -5.0);
    glEnd();
    if (single) glFlush();
    else glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 640.0 / 480.0, 1.0, 500.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    single = argc > 1 && !strcmp(argv[1], "single");
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | (single ? GLUT_SINGLE : GLUT_DOUBLE));
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(640, 480);
    glutCreateWindow("red triangle");
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
