/* The rasterizer thread pool: started on first use, one participant per
 * online processor (at most 9), or SOFTGL_THREADS of them ("1": no worker
 * threads; "0" or "auto": the default; bench/run.sh measures both).
 * A job is published by bumping a generation counter; workers spin briefly
 * (jobs are short and frequent), then sleep on a condition variable. */
#include "raster/workers.h"
#include "common/env.h"

#include <pthread.h>
#include <stdatomic.h>
#include <sched.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_WORKERS 8
#define SPIN_ITERATIONS 20000

static pthread_once_t pool_once = PTHREAD_ONCE_INIT;
static int participants = 1;

static pthread_mutex_t pool_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t pool_wake = PTHREAD_COND_INITIALIZER;
static pthread_cond_t pool_idle = PTHREAD_COND_INITIALIZER;
static bool busy; /* a job is published and some worker has not finished it (pool_lock) */
static atomic_uint generation;
static atomic_int pending;
static sgl_band_fn job_fn;
static void *job_arg;

typedef struct worker_arg {
    int band;
} worker_arg;
static worker_arg worker_args[MAX_WORKERS];

static void *worker_main(void *p)
{
    int band = ((worker_arg *)p)->band;
    unsigned seen = 0; /* the generation before the first job: a worker that
                        * starts late still sees every job */
    for (;;) {
        unsigned g;
        int spins = 0;
        while ((g = atomic_load_explicit(&generation, memory_order_acquire)) == seen && spins < SPIN_ITERATIONS)
            spins++;
        if (g == seen) {
            pthread_mutex_lock(&pool_lock);
            while ((g = atomic_load(&generation)) == seen) pthread_cond_wait(&pool_wake, &pool_lock);
            pthread_mutex_unlock(&pool_lock);
        }
        seen = g;
        job_fn(job_arg, band, participants);
        if (atomic_fetch_sub_explicit(&pending, 1, memory_order_acq_rel) == 1) {
            /* The last worker out lets the next job be published. */
            pthread_mutex_lock(&pool_lock);
            busy = false;
            pthread_cond_broadcast(&pool_idle);
            pthread_mutex_unlock(&pool_lock);
        }
    }
    return NULL;
}

/* A forked child has no worker threads: it renders alone. */
static void after_fork_in_child(void) { participants = 1; }

static void pool_start(void)
{
    pthread_atfork(NULL, NULL, after_fork_in_child);
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    int n = cpus > 0 ? (int)cpus : 1;
    if (n > MAX_WORKERS + 1) n = MAX_WORKERS + 1;
    int asked = sgl_env_int_auto("SOFTGL_THREADS", n, 0, MAX_WORKERS + 1);
    if (asked > 0) n = asked;
    int started = 1;
    for (int i = 1; i < n; i++) {
        pthread_t t;
        pthread_attr_t attr;
        pthread_attr_init(&attr);
        pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
        worker_args[i - 1].band = i;
        if (pthread_create(&t, &attr, worker_main, &worker_args[i - 1]) == 0) started++;
        pthread_attr_destroy(&attr);
        if (started != i + 1) break;
    }
    participants = started;
}

int sgl_workers_count(void)
{
    pthread_once(&pool_once, pool_start);
    return participants;
}

void sgl_workers_start(sgl_band_fn fn, void *job)
{
    int n = sgl_workers_count();
    pthread_mutex_lock(&pool_lock);
    while (busy) pthread_cond_wait(&pool_idle, &pool_lock); /* another thread's job */
    busy = true;
    job_fn = fn;
    job_arg = job;
    atomic_store(&pending, n - 1);
    atomic_fetch_add_explicit(&generation, 1, memory_order_release);
    pthread_cond_broadcast(&pool_wake);
    pthread_mutex_unlock(&pool_lock);
}

void sgl_workers_wait(void)
{
    for (int spins = 0; atomic_load_explicit(&pending, memory_order_acquire) > 0; spins++)
        if (spins > SPIN_ITERATIONS) sched_yield(); /* a loaded machine: let the worker run */
}

void sgl_workers_run(sgl_band_fn fn, void *job)
{
    int n = sgl_workers_count();
    if (n == 1) {
        fn(job, 0, 1);
        return;
    }
    sgl_workers_start(fn, job);
    fn(job, 0, n);
    sgl_workers_wait();
}
