/* A small pool of rasterizer threads (DESIGN.md, "The seam for speed").
 * Every participant (the calling thread and each worker) runs the job's
 * function; raster/bins.c's divides a scene's tiles among them through a
 * counter, each tile run whole by one thread, so output is identical for
 * any number of threads. */
#ifndef SGL_WORKERS_H
#define SGL_WORKERS_H

#include "common.h"

typedef void (*sgl_band_fn)(void *job, int band, int band_count);

/* Number of participants a job will be split into (1 = no workers: the
 * machine has one core, or SOFTGL_THREADS=1). */
SGL_HIDDEN int sgl_workers_count(void);
/* Run fn(job, i, n) for i = 0 .. n-1 on n participants and wait. */
SGL_HIDDEN void sgl_workers_run(sgl_band_fn fn, void *job);
/* The same in two halves, for a caller that does other work meanwhile:
 * start has the worker threads (participants 1 .. n-1) run fn and returns
 * at once (after any other thread's job has finished); wait returns when
 * they are done. The caller may itself call fn(job, 0, n) in between. Only
 * with sgl_workers_count() > 1; one started job at a time per caller. */
SGL_HIDDEN void sgl_workers_start(sgl_band_fn fn, void *job);
SGL_HIDDEN void sgl_workers_wait(void);

#endif
