// The scene the vertex-stage tests draw with fixed function and with a
// vertex program that should give the same image: smooth-shaded
// primitives, some crossing the near plane (clipped) and the guard band,
// in immediate mode, glDrawArrays of more than one block of 64 vertices,
// and glDrawElements.
#pragma once
#include <GL/gl.h>

#include <cmath>
#include <vector>

inline void draw_scene()
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.1f, -0.2f, -3.0f);
    glRotatef(20.0f, 0.3f, 1.0f, 0.2f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1, -1, 0);
    glColor3f(0, 1, 0); glVertex3f(1, -1, 0.5f);
    glColor3f(0, 0, 1); glVertex3f(0, 1, -0.5f);
    // through the near plane
    glColor4f(1, 1, 0, 0.5f); glVertex3f(-0.5f, 0.5f, 2.8f);
    glColor3f(0, 1, 1); glVertex3f(0.8f, 0.2f, -1);
    glColor3f(1, 0, 1); glVertex3f(-0.9f, -0.6f, -1);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.4f, 0.6f); glVertex3f(-2, -2, -2);
    glColor3f(0.9f, 0.1f, 0.3f); glVertex3f(-1, -2, -2);
    glColor3f(0.5f, 0.5f, 0.1f); glVertex3f(-1, -1, -2);
    glColor3f(0.1f, 0.8f, 0.8f); glVertex3f(-2, -1, -2);
    glEnd();
    // more than one block of 64 vertices in one draw: a fan strip of 150
    std::vector<float> pos, col;
    for (int i = 0; i < 150; i++) {
        float a = float(i) * 0.05f, r = 0.3f + 0.004f * float(i);
        pos.insert(pos.end(), {r * std::cos(a) + 0.6f, r * std::sin(a) + 0.4f, 0.3f});
        col.insert(col.end(), {float(i % 7) / 6.0f, float(i % 5) / 4.0f, float(i % 3) / 2.0f, 1.0f});
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos.data());
    glColorPointer(4, GL_FLOAT, 0, col.data());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 150);
    std::vector<GLushort> idx;
    for (int i = 0; i + 2 < 100; i += 1) idx.insert(idx.end(), {GLushort(i), GLushort(i + 2), GLushort(i + 1)});
    glTranslatef(-0.8f, 0.0f, 0.2f);
    glDrawElements(GL_TRIANGLES, (GLsizei)idx.size(), GL_UNSIGNED_SHORT, idx.data());
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

