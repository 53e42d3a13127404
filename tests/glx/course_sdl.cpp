// The course's SDL program (course notes, "Initial settings"), verbatim
// except for the typo `SDL_INIT EVERYTHING` -> SDL_INIT_EVERYTHING, with
// display() drawing the course's red triangle (notes, "Colors") after the
// clear. Built against sdl12-compat (SDL 1.2 API on SDL2).
#include<SDL/SDL.h>
#include<GL/gl.h>
#include<GL/glu.h>

void init()
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45,640.0/480.0,1.0,500.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
}

void display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0,0.0,0.0);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0,0.0,-5.0);
    glVertex3f(0.0,1.0,-5.0);
    glVertex3f(1.0,0.0,-5.0);
    glEnd();
}

int main(int argc, char* args[])
{
    SDL_Init(SDL_INIT_EVERYTHING);
    SDL_SetVideoMode(640,480,32,SDL_SWSURFACE|SDL_OPENGL);
    bool loop=true;
    SDL_Event myevent;
    init();
    while (loop==true)
    {
        while (SDL_PollEvent(&myevent))
        {
            switch(myevent.type)
            {
                case SDL_QUIT: loop=false; break;
            }
        }
        display();
        SDL_GL_SwapBuffers();
    }
    SDL_Quit();
    return 0;
}
