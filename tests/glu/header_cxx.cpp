// Our glu.h must compile cleanly as C++ too (extern "C", class forward
// declarations of the opaque GLU types).
#include <GL/glu.h>
#include <type_traits>

static_assert(std::is_same<GLUquadricObj, GLUquadric>::value, "GLUquadricObj");
static_assert(std::is_same<GLUtriangulatorObj, GLUtesselator>::value, "GLUtriangulatorObj");
static_assert(GLU_TESS_MAX_COORD == 1.0e150, "GLU_TESS_MAX_COORD");
extern "C" GLUquadric *(*glu_cxx_ref)(void);
GLUquadric *(*glu_cxx_ref)(void) = &gluNewQuadric;
