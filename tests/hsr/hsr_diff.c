/* hsr_compare (hsr_diff.h). */
#include "hsr_diff.h"

#include <string.h>

hsr_diff hsr_compare(const uint8_t *zb_rgba, const uint32_t *zb_depth, const uint8_t *m_rgba, const uint32_t *m_depth,
                     size_t n, uint32_t near, uint8_t *differs)
{
    hsr_diff d = {0, 0, 0, 0, 0};
    for (size_t i = 0; i < n; i++) {
        int off = memcmp(&zb_rgba[4 * i], &m_rgba[4 * i], 3) != 0;
        if (differs) differs[i] = (uint8_t)off;
        if (!off) continue;
        d.colour++;
        uint32_t a = zb_depth[i], b = m_depth[i], du = a > b ? a - b : b - a;
        if (du == 0) d.equal++;
        else if (du <= near) d.near++;
        else d.wrong++;
        if (du > d.worst) d.worst = du;
    }
    return d;
}
