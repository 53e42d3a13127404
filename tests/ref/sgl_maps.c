#include "sgl_maps.h"
#include <stdio.h>
#include <string.h>

int sgl_mapped_osmesa(char *out, size_t n)
{
    FILE *f = fopen("/proc/self/maps", "r");
    char line[4096], seen[4][1024];
    int count = 0;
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
        if (strncmp(base, "libOSMesa", 9) != 0 && strncmp(base, "libsoftgl", 9) != 0)
            continue;
        int dup = 0;
        for (int i = 0; i < count && i < 4; i++)
            if (strcmp(seen[i], path) == 0)
                dup = 1;
        if (dup)
            continue;
        if (count < 4)
            snprintf(seen[count], sizeof seen[count], "%s", path);
        if (count == 0 && n)
            snprintf(out, n, "%s", path);
        count++;
    }
    fclose(f);
    return count;
}
