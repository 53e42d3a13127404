// The scene both EGL test programs draw and probe.
#pragma once
#include <GL/gl.h>

// A green triangle over the lower-left half of a red clear.
inline void draw_scene()
{
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(-1, 1);
    glEnd();
}
