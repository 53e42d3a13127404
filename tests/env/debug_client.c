/* An OSMesa client that raises GL errors on purpose, for debug_test.cpp.
 * Before each erroneous call it prints "expect <command> <error>" on
 * stdout; with SOFTGL_DEBUG=1 softgl must print, on stderr, one line per
 * error naming that command and that error. argv[1] picks a scenario. */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXPECT(cmd, err, call)                      \
    do {                                            \
        printf("expect %s %s\n", cmd, #err);        \
        fflush(stdout);                             \
        call;                                       \
        if (glGetError() != err) {                  \
            printf("wrong error from %s\n", cmd);   \
            status = 1;                             \
        }                                           \
    } while (0)

int main(int argc, char **argv)
{
    const char *scenario = argc > 1 ? argv[1] : "begin";
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) {
        printf("no context\n");
        return 2;
    }
    int status = 0;
    if (strcmp(scenario, "begin") == 0) {
        EXPECT("glBegin", GL_INVALID_ENUM, glBegin(GL_POLYGON + 7));
    } else if (strcmp(scenario, "none") == 0) {
        /* Correct calls only: nothing may be printed even when debugging. */
        glBegin(GL_TRIANGLES);
        glVertex2f(0, 0);
        glEnd();
        if (glGetError() != GL_NO_ERROR) status = 1;
    } else if (strcmp(scenario, "two") == 0) {
        /* Two errors before glGetError: both printed, only the first kept. */
        printf("expect glLineWidth GL_INVALID_VALUE\n");
        printf("expect glHint GL_INVALID_ENUM\n");
        fflush(stdout);
        glLineWidth(-1.0f);
        glHint(0, GL_NICEST);
        if (glGetError() != GL_INVALID_VALUE) status = 1;
    } else if (strcmp(scenario, "helpers") == 0) {
        /* Errors raised in helper functions several calls below the entry
         * point, some of which the entry point reaches by a tail call: the
         * command printed is still the entry point. */
        static const GLfloat pts[4 * 4 * 3];
        GLint iv = 0;
        GLfloat fv[4] = {0};
        EXPECT("glTexImage2D", GL_INVALID_ENUM, glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
        EXPECT("glTexImage1D", GL_INVALID_VALUE, glTexImage1D(GL_TEXTURE_1D, -1, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
        EXPECT("glTexSubImage2D", GL_INVALID_OPERATION, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf));
        EXPECT("glCopyTexImage2D", GL_INVALID_VALUE, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 3, 4, 7));
        EXPECT("glTexEnvf", GL_INVALID_ENUM, glTexEnvf(GL_TEXTURE_ENV, GL_FOG, 0));
        EXPECT("glTexEnvi", GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_FOG));
        EXPECT("glGetTexEnvfv", GL_INVALID_ENUM, glGetTexEnvfv(GL_FOG, GL_TEXTURE_ENV_MODE, fv));
        EXPECT("glTexGeni", GL_INVALID_ENUM, glTexGeni(GL_FOG, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
        EXPECT("glTexParameteri", GL_INVALID_ENUM, glTexParameteri(GL_FOG, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
        EXPECT("glGetTexLevelParameteriv", GL_INVALID_VALUE, glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &iv));
        EXPECT("glMap2f", GL_INVALID_ENUM, glMap2f(GL_FOG, 0, 1, 3, 4, 0, 1, 12, 4, pts));
        EXPECT("glMap1f", GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, pts));
        EXPECT("glMapGrid1f", GL_INVALID_VALUE, glMapGrid1f(0, 0, 1));
        EXPECT("glLightf", GL_INVALID_ENUM, glLightf(GL_LIGHT0, GL_FOG, 1));
        EXPECT("glLightfv", GL_INVALID_ENUM, glLightfv(GL_FOG, GL_AMBIENT, fv));
        EXPECT("glLightModeli", GL_INVALID_ENUM, glLightModeli(GL_FOG, 0));
        EXPECT("glMaterialf", GL_INVALID_VALUE, glMaterialf(GL_FRONT, GL_SHININESS, 500));
        EXPECT("glFogf", GL_INVALID_ENUM, glFogf(GL_FOG_MODE, GL_FOG));
        EXPECT("glPixelStorei", GL_INVALID_VALUE, glPixelStorei(GL_UNPACK_ALIGNMENT, 3));
        EXPECT("glPixelTransferf", GL_INVALID_ENUM, glPixelTransferf(GL_FOG, 1));
        EXPECT("glPixelMapfv", GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, fv));
        EXPECT("glEnable", GL_INVALID_ENUM, glEnable(GL_FOG_MODE));
        EXPECT("glEnableClientState", GL_INVALID_ENUM, glEnableClientState(GL_FOG));
        EXPECT("glVertexPointer", GL_INVALID_VALUE, glVertexPointer(5, GL_FLOAT, 0, pts));
        EXPECT("glDrawArrays", GL_INVALID_ENUM, glDrawArrays(GL_POLYGON + 7, 0, 3));
        EXPECT("glDrawArrays", GL_INVALID_VALUE, glDrawArrays(GL_TRIANGLES, 0, -1));
        EXPECT("glGetIntegerv", GL_INVALID_ENUM, glGetIntegerv(GL_TEXTURE_ENV_MODE, &iv));
        EXPECT("glPopMatrix", GL_STACK_UNDERFLOW, glPopMatrix());
        EXPECT("glPopAttrib", GL_STACK_UNDERFLOW, glPopAttrib());
        EXPECT("glEndList", GL_INVALID_OPERATION, glEndList());
        EXPECT("glReadPixels", GL_INVALID_VALUE, glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf));
        EXPECT("glDrawPixels", GL_INVALID_ENUM, glDrawPixels(1, 1, GL_FOG, GL_UNSIGNED_BYTE, buf));
        EXPECT("glAccum", GL_INVALID_OPERATION, glAccum(GL_ACCUM, 1));
        EXPECT("glRenderMode", GL_INVALID_ENUM, glRenderMode(GL_FOG));
        EXPECT("glClipPlane", GL_INVALID_ENUM, glClipPlane(GL_FOG, (const GLdouble *)pts));
        EXPECT("glMatrixMode", GL_INVALID_ENUM, glMatrixMode(GL_FOG));
        EXPECT("glDrawBuffer", GL_INVALID_ENUM, glDrawBuffer(GL_FOG));
        EXPECT("glBlendFunc", GL_INVALID_ENUM, glBlendFunc(GL_FOG, GL_ONE));
        EXPECT("glClear", GL_INVALID_VALUE, glClear(0x80000000u));
        /* Inside glBegin/glEnd: the common prologue's error. */
        printf("expect glMatrixMode GL_INVALID_OPERATION\n");
        fflush(stdout);
        glBegin(GL_TRIANGLES);
        glMatrixMode(GL_MODELVIEW);
        glEnd();
        if (glGetError() != GL_INVALID_OPERATION) {
            printf("wrong error from glMatrixMode inside glBegin\n");
            status = 1;
        }
    } else {
        printf("unknown scenario %s\n", scenario);
        status = 2;
    }
    OSMesaDestroyContext(ctx);
    return status;
}
