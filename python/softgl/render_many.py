"""softgl.render_many: many frames or scenes, each rendered in a worker
process that owns a softgl.Context, locally or on a Dask cluster."""
import os
import traceback
from multiprocessing.connection import wait

from .context import GL_ERROR_NAMES, Context


class JobError(Exception):
    """One job that failed: .index and .job say which, .error what (the
    exception's type and message, or how the worker process died), .traceback
    the worker's traceback when there is one."""

    def __init__(self, index, job, error, tb=""):
        self.index, self.job, self.error, self.traceback = index, job, error, tb
        super().__init__("job %d (%r) failed: %s" % (index, job, error))


class RenderManyError(Exception):
    """Raised by render_many(errors="raise") when some job failed, after all
    others have finished: .results has every result in job order (None for
    a failed job), .failures the JobErrors."""

    def __init__(self, results, failures):
        self.results, self.failures = results, failures
        lines = "; ".join(str(f) for f in failures[:5])
        more = " (and %d more)" % (len(failures) - 5) if len(failures) > 5 else ""
        super().__init__("%d of %d jobs failed: %s%s" % (len(failures), len(results), lines, more))


# ---- what runs in a worker ---------------------------------------------------
def _run_one(render, job, size, options):
    """render(ctx, job) in a new context of its own (a GL context is cheap:
    about 1 ms at 256 x 256), so no job sees GL state another job left and
    a result does not depend on which worker ran what before; its result,
    or ctx.read() when it returns None. A GL error left by render raises
    GLError."""
    ctx = Context(size[0], size[1], **options)
    try:
        result = render(ctx, job)
        ctx.check_errors("after render(ctx, job)")
        return ctx.read() if result is None else result
    finally:
        ctx.close()


def _describe(e):
    """The exception as one line; a GL error (softgl.GLError, or PyOpenGL's
    GLError, which carries the code as .err) is named by its GL name."""
    text = "%s: %s" % (type(e).__name__, e)
    code = getattr(e, "err", None)
    if isinstance(code, int) and code in GL_ERROR_NAMES:
        text = "%s (%s)" % (GL_ERROR_NAMES[code], " ".join(text.split()))
    return text


def _dumps(obj):
    import cloudpickle  # pickles lambdas and __main__'s functions by value

    return cloudpickle.dumps(obj)


def _dask_task(render, index, job, size, options):
    try:
        return (index, True, _run_one(render, job, size, options), "")
    except Exception as e:
        return (index, False, _describe(e), traceback.format_exc())


# ---- the two schedulers -----------------------------------------------------
def _progress_bar(total, enabled):
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, desc="softgl.render_many", unit="job")


def _run_local(render, jobs, size, options, processes, on_done):
    """`processes` worker processes (softgl._worker: fresh interpreters, no
    forked GL or thread state, the parent's script not run again), fed one
    job at a time, so a crash loses only the job the dead worker had; it is
    replaced by a new worker."""
    from . import _worker

    render_bytes = _dumps(render)
    pending = list(enumerate(jobs))[::-1]
    workers = {}  # connection -> [Popen, (index, job) or None]

    def start():
        proc, conn = _worker.start(render_bytes, size, options)
        workers[conn] = [proc, None]
        return conn

    def feed(conn):
        if pending:
            item = pending.pop()
            workers[conn][1] = item
            try:
                conn.send(item)
            except OSError:  # died before it got it: its EOF is read below
                pass
        else:
            workers[conn][1] = None

    for _ in range(min(processes, len(jobs))):
        feed(start())
    try:
        while any(w[1] is not None for w in workers.values()):
            busy = [c for c, w in workers.items() if w[1] is not None]
            for c in wait(busy):
                proc, item = workers[c]
                try:
                    index, ok, value, tb = c.recv()
                except (EOFError, OSError):  # the worker died on this job
                    code = proc.wait()
                    why = ("killed by signal %d" % -code) if code < 0 else "exited with status %d" % code
                    on_done(item[0], item[1], False, "worker process crashed (%s) while rendering this job" % why,
                            "")
                    del workers[c]
                    c.close()
                    if pending:
                        feed(start())
                    continue
                on_done(index, jobs[index], ok, value, tb)
                feed(c)
    finally:
        for c in workers:
            try:
                c.send(None)
            except OSError:
                pass
        for c, (proc, _) in workers.items():
            try:
                proc.wait(timeout=10)
            except Exception:
                proc.kill()
                proc.wait()
            c.close()


def _run_dask(render, jobs, size, options, client, on_done):
    from dask.distributed import as_completed

    futures = [client.submit(_dask_task, render, i, job, size, options, pure=False) for i, job in enumerate(jobs)]
    index_of = {f.key: i for i, f in enumerate(futures)}
    for f in as_completed(futures):
        i = index_of[f.key]
        try:
            index, ok, value, tb = f.result()
        except Exception as e:  # the task never returned
            text = "%s: %s" % (type(e).__name__, e)
            if type(e).__name__ == "KilledWorker":  # its worker died (more than allowed-failures times)
                text = "worker process crashed while rendering this job (%s)" % text
            index, ok, value, tb = i, False, text, ""
        on_done(index, jobs[index], ok, value, tb)
        f.release()


def render_many(render, jobs, *, client=None, processes=None, progress=True, size=(256, 256), context=None,
                errors="raise"):
    """Calls render(ctx, job) for every job, in worker processes, ctx a new
    softgl.Context of `size` (width, height) made with the keyword
    arguments in `context` (see softgl.Context), current on the calling
    thread, for that job alone.

    render's return value is the job's result; if it returns None the result
    is ctx.read(). Results come back in job order. With `client` (a
    dask.distributed.Client) the jobs run on that cluster; without it on a
    local pool of `processes` worker processes (default: os.cpu_count()),
    fresh interpreters that do not run the calling script again (no
    `if __name__ == "__main__"` needed). render is sent with cloudpickle, so
    lambdas and functions of a notebook or script work.

    A job fails when render raises, leaves a GL error (softgl.GLError names
    it) or its worker process dies; the other jobs go on. errors="raise"
    then raises RenderManyError (with .results and .failures) at the end;
    errors="return" puts a JobError in the failed job's place instead.
    """
    jobs = list(jobs)
    if errors not in ("raise", "return"):
        raise ValueError("errors=%r: must be 'raise' or 'return'" % (errors,))
    if not callable(render):
        raise TypeError("render must be callable, got %r" % (render,))
    try:
        w, h = size
    except (TypeError, ValueError):
        raise ValueError("size=%r: must be (width, height)" % (size,)) from None
    options = dict(context or {})
    # the arguments the workers will use, checked here once (1 x 1: no
    # allocation); each raises TypeError/ValueError naming the bad value
    Context(1, 1, **options).close()
    for name, v in (("width", w), ("height", h)):
        if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 16384:
            raise ValueError("size=%r: %s must be an int in [1, 16384]" % (size, name))
    size = (w, h)
    results = [None] * len(jobs)
    failures = []
    bar = _progress_bar(len(jobs), progress)

    def on_done(index, job, ok, value, tb):
        if ok:
            results[index] = value
        else:
            err = JobError(index, job, value, tb)
            failures.append(err)
            if errors == "return":
                results[index] = err
        if bar is not None:
            bar.update(1)

    try:
        if not jobs:
            return results
        if client is not None:
            _run_dask(render, jobs, size, options, client, on_done)
        else:
            if processes is None:
                processes = os.cpu_count() or 1
            if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
                raise ValueError("processes=%r: must be a positive int" % (processes,))
            _run_local(render, jobs, size, options, processes, on_done)
    finally:
        if bar is not None:
            bar.close()
    failures.sort(key=lambda f: f.index)
    if failures and errors == "raise":
        raise RenderManyError(results, failures)
    return results
