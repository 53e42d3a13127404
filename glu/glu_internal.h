/* softgl GLU — private declarations shared by the library's source files. */
#ifndef SOFTGL_GLU_INTERNAL_H
#define SOFTGL_GLU_INTERNAL_H

#include <GL/glu.h>

#define GLU_HIDDEN __attribute__((visibility("hidden")))

/* 4x4 matrices are column-major, as glLoadMatrixd expects (GL 2.1 §2.11.2). */
GLU_HIDDEN int glu_invert4(const double m[16], double out[16]);
GLU_HIDDEN void glu_mul4(const double a[16], const double b[16], double out[16]);

#endif
