/* Bitmap text through freeglut: glutBitmapString draws each glyph with
 * glBitmap at the raster position (freeglut's fonts are bitmaps, MSB first,
 * with its own unpack state), once directly and once from a display list
 * compiled with the same text, in a 320x120 window at (0,0). */
#include <GL/freeglut.h>

static GLuint list;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos2i(10, 80);
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"softgl glBitmap");
    glColor3f(0.0f, 1.0f, 1.0f);
    glRasterPos2i(10, 50);
    glCallList(list);
    glColor3f(1.0f, 0.5f, 1.0f);
    glRasterPos2f(10.5f, 20.25f);
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)"Display lists");
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(320, 120);
    glutCreateWindow("bitmap text");
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"compiled: 0123 ABC xyz");
    glEndList();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
