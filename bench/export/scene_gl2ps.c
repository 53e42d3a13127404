/* The scene of tests/export/export_scene_glut.c exported by gl2ps (the
 * anchor of docs/EXPORT.md): the program must be changed for it -- each
 * page is the scene drawn again inside gl2psBeginPage/gl2psEndPage, in
 * feedback mode, and line widths, point sizes and stipple are told to
 * gl2ps besides GL (the macros below) -- where softgl's SOFTGL_EXPORT runs
 * the program as it is.
 *
 *   scene_gl2ps OUT.svg OUT.pdf OUT.eps      (needs libgl2ps-dev; any GL) */
#include <gl2ps.h>
#include <string.h>

#define glLineWidth(w) (glLineWidth(w), gl2psLineWidth(w))
#define glPointSize(s) (glPointSize(s), gl2psPointSize(s))
#define glLineStipple(f, p) (glLineStipple(f, p), gl2psEnable(GL2PS_LINE_STIPPLE))
#define glDisable(c) (glDisable(c), (void)((c) == GL_LINE_STIPPLE && gl2psDisable(GL2PS_LINE_STIPPLE)))

#define EXPORT_SCENE_DRAW_ONLY
#include "../../tests/export/export_scene_glut.c"

static char **outputs;
static int noutputs;

static int format_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (dot && strcmp(dot, ".svg") == 0) return GL2PS_SVG;
    if (dot && strcmp(dot, ".pdf") == 0) return GL2PS_PDF;
    return GL2PS_EPS;
}

static void display(void)
{
    GLint viewport[4] = {0, 0, W, H};
    for (int i = 0; i < noutputs; i++) {
        FILE *f = fopen(outputs[i], "wb");
        if (!f) exit(2);
        GLint state = GL2PS_OVERFLOW, size = 0;
        glClearColor(0.1f, 0.1f, 0.3f, 1.0f); /* gl2ps reads the background at gl2psBeginPage */
        while (state == GL2PS_OVERFLOW) {
            size += 1024 * 1024;
            gl2psBeginPage("export scene", "scene_gl2ps", viewport, format_of(outputs[i]), GL2PS_BSP_SORT,
                           GL2PS_DRAW_BACKGROUND | GL2PS_USE_CURRENT_VIEWPORT | GL2PS_OCCLUSION_CULL |
                               GL2PS_BEST_ROOT | GL2PS_SILENT,
                           GL_RGBA, 0, NULL, 0, 0, 0, size, f, outputs[i]);
            draw_scene();
            state = gl2psEndPage();
        }
        fclose(f);
    }
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    outputs = argv + 1;
    noutputs = argc - 1;
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(W, H);
    glutCreateWindow("export scene (gl2ps)");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
