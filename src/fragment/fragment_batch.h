/* A batch of fragments from raster/ to fragment/ (a small struct between
 * two stages, DESIGN.md). */
#ifndef SGL_FRAGMENT_BATCH_H
#define SGL_FRAGMENT_BATCH_H

#include "common.h"

#include <string.h>

#define SGL_FRAG_TEX_UNITS 4 /* = SGL_MAX_TEXTURE_UNITS */

#define SGL_FRAG_MAX 64

typedef struct sgl_frag_batch {
    int n;
    int x[SGL_FRAG_MAX], y[SGL_FRAG_MAX];
    float z[SGL_FRAG_MAX];           /* window z in [0,1] */
    float color[SGL_FRAG_MAX][4];    /* primary colour */
    float spec[SGL_FRAG_MAX][4];     /* secondary colour (used when colour sum is on) */
    float fog[SGL_FRAG_MAX];         /* fog coordinate (used when fog is on) */
    /* Texture coordinates (s, t, r, q) of the active units, and their
     * screen-space derivatives (ds/dx dt/dx dr/dx dq/dx ds/dy dt/dy dr/dy
     * dq/dy) for the level-of-detail computation (spec 3.8.8). */
    float tex[SGL_FRAG_TEX_UNITS][SGL_FRAG_MAX][4];
    float tex_deriv[SGL_FRAG_TEX_UNITS][SGL_FRAG_MAX][8];
    /* Coverage of an antialiased primitive's fragments (GL 2.1 spec 3.3.1,
     * 3.4.2, 3.5.3), in (0, 1]; read only when `antialiased` is set. */
    float coverage[SGL_FRAG_MAX];
    /* Multisample rasterization (GL 2.1 spec 3.2.1, fb/sample_store.h):
     * bit s of sample_mask[i] is set when fragment i covers sample s, and
     * (dzdx, dzdy) is the window z plane's slope, so each sample is given
     * the depth at its own position. Read only when `multisample` is set;
     * otherwise a fragment covers every sample with its one z. */
    uint8_t sample_mask[SGL_FRAG_MAX];
    float dzdx, dzdy;
    bool multisample;
    bool front_facing;
    bool polygon;                    /* from a polygon: the polygon stipple applies */
    bool antialiased;                /* coverage[] multiplies alpha (spec 3.12) */
    /* Coloured by a fragment program (GL 2.1 §3.11): color[] is final, no
     * texturing, colour sum or fog (fragment/fragment_program.h). */
    bool shaded;
    /* A shaded batch's gl_FragData for the framebuffer's further draw
     * buffers: more_color[k][i] is fragment i's colour for fb->more_draw[k].
     * NULL: color[] goes to every draw buffer. */
    const float (*more_color)[SGL_FRAG_MAX][4];
} sgl_frag_batch;

/* Fragment i of the batch becomes fragment m (compacting a batch in
 * place: polygon stipple, raster/hsr.c's filter). */
static inline void sgl_frag_batch_move(sgl_frag_batch *b, int m, int i)
{
    b->x[m] = b->x[i];
    b->y[m] = b->y[i];
    b->z[m] = b->z[i];
    memcpy(b->color[m], b->color[i], sizeof(b->color[m]));
    memcpy(b->spec[m], b->spec[i], sizeof(b->spec[m]));
    b->fog[m] = b->fog[i];
    b->coverage[m] = b->coverage[i];
    b->sample_mask[m] = b->sample_mask[i];
    for (int u = 0; u < SGL_FRAG_TEX_UNITS; u++) {
        memcpy(b->tex[u][m], b->tex[u][i], sizeof(b->tex[u][m]));
        memcpy(b->tex_deriv[u][m], b->tex_deriv[u][i], sizeof(b->tex_deriv[u][m]));
    }
}

#endif
