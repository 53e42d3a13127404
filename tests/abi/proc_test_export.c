/* sgl_proc_lookup is hidden inside the library (as in libsoftgl); the test
 * libraries export this wrapper so the test program can call it. */
#include "proc_table.h"

__attribute__((visibility("default"))) void *softgl_test_proc_lookup(const char *name)
{
    return sgl_proc_lookup(name);
}
