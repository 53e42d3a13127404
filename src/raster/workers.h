/* A small pool of rasterizer threads (DESIGN.md, "The seam for speed").
 * A job is split into bands by the caller's function, every participant
 * (the calling thread and each worker) handles its own bands, and the call
 * returns when all are done. Work is divided by pixel rows only, so each
 * pixel is computed by the same code whatever the thread count: output is
 * identical for any number of threads. */
#ifndef SGL_WORKERS_H
#define SGL_WORKERS_H

#include "common.h"

typedef void (*sgl_band_fn)(void *job, int band, int band_count);

/* Number of participants a job will be split into (1 = no workers: the
 * machine has one core, or SOFTGL_THREADS=1). */
SGL_HIDDEN int sgl_workers_count(void);
/* Run fn(job, i, n) for i = 0 .. n-1 on n participants and wait. */
SGL_HIDDEN void sgl_workers_run(sgl_band_fn fn, void *job);

#endif
