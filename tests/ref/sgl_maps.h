/* Which GL implementation is this process really running? */
#ifndef SGL_MAPS_H
#define SGL_MAPS_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
/* Scans /proc/self/maps and decides by each mapped file's *name* (never by
 * the folders above it, which may be called anything, "softgl" included):
 *  - softgl is running when a file named libsoftgl.so* is mapped (the
 *    drop-ins libOSMesa.so.8, libGL.so.1, ... are filters on it, so they
 *    are mapped too, but libsoftgl.so.0.N is where the code is);
 *  - Mesa is running when its dispatch library libglapi.so* or its
 *    libOSMesa.so.8.* / libGLX_mesa.so* is mapped.
 * Copies the path of the implementation's library into out: libsoftgl's
 * file for softgl, Mesa's libOSMesa (or libGLX_mesa, libglapi) otherwise.
 * Returns the number of implementations mapped: 0 none, 1, or 2 when both
 * are (which the tests treat as an error). */
int sgl_mapped_osmesa(char *out, size_t n);
#ifdef __cplusplus
}
#endif
#endif
