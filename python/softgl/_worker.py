"""A render_many worker process: `python -c "...; softgl._worker.main(FD)"`.

Started by softgl.render_many's local pool as a fresh interpreter that does
not import the parent's __main__ (so a script's top level is not run again
in every worker, as multiprocessing's spawn would), talking over a socket
pair: first (sys.path, pickled render, size, context options), then one
(index, job) per message until None; each answer (index, ok, value, tb)."""
import os
import pickle
import socket
import sys
import traceback
from multiprocessing.connection import Connection


def main(fd):
    conn = Connection(fd)
    sys_path, render_bytes, size, options = conn.recv()
    for p in reversed(sys_path):
        if p not in sys.path:
            sys.path.insert(0, p)
    from .render_many import _describe, _run_one
    try:
        render, load_error = pickle.loads(render_bytes), None
    except BaseException as e:  # reported for every job
        render, load_error = None, ("cannot load render in the worker: %s" % _describe(e),
                                    traceback.format_exc())
    while True:
        try:
            msg = conn.recv()
        except EOFError:  # the parent is gone
            return
        if msg is None:
            return
        index, job = msg
        if load_error:
            reply = (index, False) + load_error
        else:
            try:
                reply = (index, True, _run_one(render, job, size, options), "")
            except BaseException as e:  # reported for this job; the worker goes on
                reply = (index, False, _describe(e), traceback.format_exc())
        try:
            conn.send(reply)
        except Exception as e:  # an unpicklable result
            conn.send((index, False, "the result cannot be sent back: %s" % _describe(e),
                       traceback.format_exc()))


def start(render_bytes, size, options):
    """Starts a worker; returns (subprocess.Popen, Connection)."""
    import subprocess
    parent, child = socket.socketpair()
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    code = "import sys; sys.path.insert(0, %r); from softgl import _worker; _worker.main(%d)" % (
        package_parent, child.fileno())
    proc = subprocess.Popen([sys.executable, "-c", code], pass_fds=[child.fileno()])
    child.close()
    conn = Connection(parent.detach())
    conn.send((list(sys.path), render_bytes, tuple(size), options))
    return proc, conn
