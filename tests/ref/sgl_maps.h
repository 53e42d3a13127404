/* Which OSMesa implementation is this process really running? */
#ifndef SGL_MAPS_H
#define SGL_MAPS_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
/* Scans /proc/self/maps for a mapped file whose name starts with
 * "libOSMesa" or "libsoftgl" and copies its path (the kernel reports the
 * resolved file, so a libOSMesa.so.8 -> libsoftgl.so symlink shows up as
 * .../libsoftgl.so). Returns the number of distinct such files (0: none,
 * >1: two implementations mapped at once, which the tests treat as an
 * error); out receives the first. */
int sgl_mapped_osmesa(char *out, size_t n);
#ifdef __cplusplus
}
#endif
#endif
