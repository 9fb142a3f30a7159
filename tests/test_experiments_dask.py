"""run_repetitions on other joblib backends: a Dask cluster gives exactly the n_jobs=1 numbers.

Needs the optional ``dask[distributed]`` (``pip install 'tactile-workbook[dask]'``; pinned in
environment.lock, so CI runs it); skipped, saying so, where it is not installed.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from tactile_lib.active.synthetic import make_property_blobs
from tactile_lib.experiments import DASK_SCHEDULER_ENV, run_repetitions

try:
    import distributed
except ImportError:
    distributed = None
needs_dask = pytest.mark.skipif(
    distributed is None, reason="dask[distributed] is not installed (the 'dask' extra; environment.lock pins it)")


def nearest_centroid_study(rng, repetition, n_objects=4):
    """A seeded study: draw Gaussian-blob features, fit class means on half the trials, score the rest."""
    feats = make_property_blobs(n_objects=n_objects, n_trials=10, rng=rng)
    rows = []
    for prop, X in feats.items():
        train, test = X[:, :5], X[:, 5:]
        means = train.mean(axis=1)                                      # (n_objects, n_features)
        d = ((test[:, :, None, :] - means[None, None]) ** 2).sum(-1)    # (n_objects, 5, n_objects)
        acc = float((d.argmin(-1) == np.arange(n_objects)[:, None]).mean())
        rows.append({"property": prop, "accuracy": acc, "noise": float(rng.standard_normal())})
    return rows


def _where(rng, repetition):
    return {"pid": os.getpid()}


def test_other_joblib_backends_and_contexts_give_the_serial_results():
    from joblib import parallel_config

    serial = run_repetitions(nearest_centroid_study, 4, rng=5, n_jobs=1, progress=False)
    threads = run_repetitions(nearest_centroid_study, 4, rng=5, backend="threading", n_jobs=2, progress=False)
    with parallel_config(backend="threading", n_jobs=2):
        in_context = run_repetitions(nearest_centroid_study, 4, rng=5, progress=False)
    assert threads.equals(serial) and in_context.equals(serial)
    with pytest.raises(TypeError, match="backend must be"):
        run_repetitions(nearest_centroid_study, 2, rng=0, backend=3, progress=False)


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as c:
        yield c


@needs_dask
def test_dask_cluster_gives_the_serial_results(cluster):
    serial = run_repetitions(nearest_centroid_study, 6, rng=2026, n_jobs=1, progress=False)
    on_dask = run_repetitions(nearest_centroid_study, 6, rng=2026, backend="dask",
                              scheduler=cluster.scheduler_address, progress=False)
    assert on_dask.equals(serial)
    pids = run_repetitions(_where, 4, rng=0, backend="dask", scheduler=cluster.scheduler_address, progress=False)
    assert os.getpid() not in set(pids.pid)                              # it really ran on the workers


@needs_dask
def test_parallel_config_context_and_environment_variable(cluster, monkeypatch):
    from joblib import parallel_config

    serial = run_repetitions(nearest_centroid_study, 4, rng=7, n_jobs=1, progress=False)
    with distributed.Client(cluster) as client, parallel_config(backend="dask"):
        in_context = run_repetitions(nearest_centroid_study, 4, rng=7, progress=False)
        pids = run_repetitions(_where, 2, rng=0, progress=False)
        with_client = run_repetitions(nearest_centroid_study, 4, rng=7, backend="dask", scheduler=client,
                                      progress=False)
    assert in_context.equals(serial) and with_client.equals(serial)
    assert os.getpid() not in set(pids.pid)
    monkeypatch.setenv(DASK_SCHEDULER_ENV, cluster.scheduler_address)
    from_env = run_repetitions(nearest_centroid_study, 4, rng=7, n_jobs=1, progress=False)
    assert from_env.equals(serial)


@needs_dask
def test_dask_argument_errors(monkeypatch):
    monkeypatch.delenv(DASK_SCHEDULER_ENV, raising=False)
    with pytest.raises(ValueError, match="scheduler=ADDRESS"):
        run_repetitions(nearest_centroid_study, 2, rng=0, backend="dask", progress=False)
    with pytest.raises(ValueError, match="only used with backend='dask'"):
        run_repetitions(nearest_centroid_study, 2, rng=0, scheduler="tcp://x:1", progress=False)
    with pytest.raises(TypeError, match="scheduler must be"):
        run_repetitions(nearest_centroid_study, 2, rng=0, backend="dask", scheduler=3, progress=False)
