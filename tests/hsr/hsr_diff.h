/* Where an image drawn with a hidden-surface method differs from the
 * z-buffer's, and why (tests/hsr, the course's 08_hsr figures): every
 * pixel whose colour differs, split by the depths the two runs wrote there
 * (docs/HIDDEN_SURFACE.md, "Measured"). */
#ifndef SGL_HSR_DIFF_H
#define SGL_HSR_DIFF_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hsr_diff {
    int colour; /* pixels whose RGB differs */
    int equal;  /* of those, the two depths are equal: a tie broken differently */
    int near;   /* within `near` units: surfaces meeting there, decided a rounding apart */
    int wrong;  /* further apart: a wrong order */
    uint32_t worst; /* the largest depth difference among them */
} hsr_diff;

/* Compares n pixels: RGBA8 colour and 24-bit depth (0..2^24-1) of the
 * z-buffer run and of the method's. `differs`, when not NULL, gets 1 for
 * every pixel whose colour differs and 0 elsewhere. */
hsr_diff hsr_compare(const uint8_t *zb_rgba, const uint32_t *zb_depth, const uint8_t *m_rgba, const uint32_t *m_depth,
                     size_t n, uint32_t near, uint8_t *differs);

#ifdef __cplusplus
}
#endif

#endif
