#include "sgl_maps.h"
#include <stdio.h>
#include <string.h>

static int starts(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

int sgl_mapped_osmesa(char *out, size_t n)
{
    FILE *f = fopen("/proc/self/maps", "r");
    char line[4096], softgl[1024] = "", mesa[1024] = "";
    int mesa_rank = 0; /* 3 libOSMesa, 2 libGLX_mesa, 1 libglapi: the most telling name wins */
    if (n)
        out[0] = '\0';
    if (!f)
        return 0;
    while (fgets(line, sizeof line, f)) {
        char *path = strchr(line, '/');
        if (!path)
            continue;
        path[strcspn(path, "\n")] = '\0';
        const char *base = strrchr(path, '/') + 1;
        if (starts(base, "libsoftgl.so")) {
            snprintf(softgl, sizeof softgl, "%s", path);
            continue;
        }
        int rank = starts(base, "libOSMesa.so.8.") ? 3 : starts(base, "libGLX_mesa.so") ? 2
                 : starts(base, "libglapi.so") ? 1 : 0;
        if (rank > mesa_rank) {
            mesa_rank = rank;
            snprintf(mesa, sizeof mesa, "%s", path);
        }
    }
    fclose(f);
    if (n)
        snprintf(out, n, "%s", softgl[0] ? softgl : mesa);
    return (softgl[0] != '\0') + (mesa_rank > 0);
}
