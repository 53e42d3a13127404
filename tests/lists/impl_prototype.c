/* Compiled, never linked (tests/lists/CMakeLists.txt): an implementation
 * written with SGL_API must have the registry's prototype, which
 * dlist_wrap.h declares for sgl_impl_glVertex3f. Built against the system
 * GL headers like tests/abi's abi.api_sources; with SGL_WRONG_PROTOTYPE
 * the third parameter is a double and the build must fail with the
 * compiler's "conflicting types for sgl_impl_glVertex3f" (checked by
 * expect_build_error.cmake: any other error fails the test). */
#include "api/dlist_wrap.h"

#ifdef SGL_WRONG_PROTOTYPE
#define THIRD GLdouble
#else
#define THIRD GLfloat
#endif

SGL_API(glVertex3f)(GLfloat x, GLfloat y, THIRD z)
{
    (void)x;
    (void)y;
    (void)z;
}
