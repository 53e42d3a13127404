/* softgl — the name -> entry point table behind glXGetProcAddress and
 * OSMesaGetProcAddress (generated into proc_table.c by
 * tools/gen_proc_table.py). */
#ifndef SGL_PROC_TABLE_H
#define SGL_PROC_TABLE_H

/* Address of the GL, GLX or OSMesa function called name, or NULL if the name
 * is not one of softgl's entry points or softgl does not define that
 * function (yet). An extension name whose function is a core one (e.g.
 * glActiveTextureARB) gives the core function when softgl defines only
 * that. Never returns a function of another library. Thread-safe: the
 * table is constant. */
__attribute__((visibility("hidden"))) void *sgl_proc_lookup(const char *name);

#endif
