"""softgl.render_many: a 2-worker dask LocalCluster rendering 64 frames
equals a sequential run; the local process pool too; failures (an exception,
a GL error, a crashed worker) are reported per job and lose nothing else."""
import os
import sys

import numpy as np
import pytest

import softgl

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenes  # noqa: E402

SIZE = (64, 48)


def sequential(render, jobs):
    out = []
    with softgl.Context(*SIZE) as ctx:
        for j in jobs:
            r = render(ctx, j)
            out.append(ctx.read() if r is None else r)
    return out


@pytest.fixture(scope="module")
def reference():
    return sequential(scenes.frame, range(64))


def test_local_pool_equals_sequential(reference):
    got = softgl.render_many(scenes.frame, range(64), processes=2, size=SIZE, progress=False)
    assert len(got) == 64
    for i, (a, b) in enumerate(zip(got, reference)):
        np.testing.assert_array_equal(a, b, err_msg="frame %d" % i)
    assert not all(np.array_equal(reference[0], r) for r in reference[1:])  # frames do differ


def test_local_pool_reports_each_failure_with_its_job():
    jobs = list(range(10))
    with pytest.raises(softgl.RenderManyError) as e:
        softgl.render_many(scenes.frame_or_fail, jobs, processes=2, size=SIZE, progress=False)
    err = e.value
    assert [f.index for f in err.failures] == [3, 5, 7]
    assert "ValueError: job three refuses" in err.failures[0].error
    assert "GL_INVALID_ENUM" in err.failures[1].error
    assert "crashed" in err.failures[2].error and "status 3" in err.failures[2].error
    ref = sequential(scenes.frame, [j for j in jobs if j not in (3, 5, 7)])
    got = [r for i, r in enumerate(err.results) if i not in (3, 5, 7)]
    for a, b in zip(got, ref):
        np.testing.assert_array_equal(a, b)
    assert all(err.results[i] is None for i in (3, 5, 7))
    # errors="return": the JobErrors in place
    res = softgl.render_many(scenes.frame_or_fail, [3, 4], processes=1, size=SIZE, progress=False,
                             errors="return")
    assert isinstance(res[0], softgl.JobError) and res[0].job == 3 and res[0].index == 0
    assert isinstance(res[1], np.ndarray)


def test_pyopengl_gl_error_is_named():
    res = softgl.render_many(scenes.pyopengl_error, [0], processes=1, size=SIZE, progress=False, errors="return")
    assert "GL_INVALID_ENUM" in res[0].error


def test_render_many_arguments():
    with pytest.raises(ValueError, match="processes=0"):
        softgl.render_many(scenes.frame, [1], processes=0)
    with pytest.raises(TypeError, match="callable"):
        softgl.render_many(42, [1])
    with pytest.raises(ValueError, match="width must be an int"):
        softgl.render_many(scenes.frame, [1], size=(0, 4))
    with pytest.raises(TypeError, match="unexpected keyword"):
        softgl.render_many(scenes.frame, [1], context={"depth": 8})
    assert softgl.render_many(scenes.frame, [], processes=1) == []


def test_dask_local_cluster_two_workers_64_frames(reference):
    dask = pytest.importorskip("dask")
    distributed = pytest.importorskip("dask.distributed")
    # allowed-failures 1: a job that kills its worker is given up after one
    # retry (Dask's default retries it 3 times); a job that merely was on the
    # dying worker is retried too, so it would have to be there twice to be
    # lost. worker-saturation 1.0: a worker holds only the task it runs, which
    # makes that very unlikely.
    config = {"distributed.scheduler.allowed-failures": 1, "distributed.scheduler.worker-saturation": 1.0}
    with dask.config.set(config), distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        got = softgl.render_many(scenes.frame, range(64), client=client, size=SIZE, progress=False)
        assert len(got) == 64
        for i, (a, b) in enumerate(zip(got, reference)):
            np.testing.assert_array_equal(a, b, err_msg="frame %d" % i)
        # per-job failures on the cluster: an exception, a GL error and a
        # worker crash, the other results kept
        jobs = [2, 3, 5, 7, 8, 9]
        res = softgl.render_many(scenes.frame_or_fail, jobs, client=client, size=SIZE, progress=False,
                                 errors="return")
        assert "job three refuses" in res[1].error and res[1].job == 3
        assert "GL_INVALID_ENUM" in res[2].error
        assert "worker process crashed" in res[3].error and res[3].job == 7
        for k in (0, 4, 5):
            np.testing.assert_array_equal(res[k], reference[jobs[k]])
