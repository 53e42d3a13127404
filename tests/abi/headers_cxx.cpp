// Our public headers must compile as C++ too (applications in C++ include
// them); with prototypes on, so every declaration is seen.
#define GL_GLEXT_PROTOTYPES 1
#define GLX_GLXEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <GL/osmesa.h>

// A declaration seen by C++ must have C linkage, or the names would not
// match the library's symbols.
extern "C" void glClear(GLbitfield mask);
extern "C" OSMESAproc OSMesaGetProcAddress(const char *funcName);
static_assert(sizeof(GLintptr) == sizeof(void *), "GLintptr is pointer-sized");
static_assert(sizeof(GLsizeiptr) == sizeof(void *), "GLsizeiptr is pointer-sized");
