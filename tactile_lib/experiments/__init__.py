"""Seeded repetitions of an experiment, in parallel, as a tidy table — and the claims registry.

Repetitions
-----------
:func:`run_repetitions` calls ``fn(rng=<Generator>, repetition=<int>, **kwargs)`` ``n`` times.
Each repetition gets its own child generator spawned from ``rng`` (``numpy`` ``Generator.spawn``),
so the results depend only on the seed, never on ``n_jobs`` or on the order in which workers
finish. ``fn`` returns a mapping (one row) or a sequence of mappings (several rows, e.g. one per
step of a learning curve); the rows are gathered into a :class:`pandas.DataFrame` with a
``repetition`` column first. Parallelism goes through joblib, so a joblib backend (a Dask cluster,
say) can be swapped in with ``joblib.parallel_config``.

Claims
------
Every notebook registers what it measured against what the paper reports with
:func:`register_claim`; ``tactile-workbook run`` prints them as a scoreboard. Claims persist to the
JSON file named by ``TACTILE_CLAIMS_FILE`` when that is set (the runner sets one per notebook), and
always to this process's in-memory registry (:func:`claims_table`).

Scenarios
---------
Experiments that put a simulated world and an algorithm together live in submodules here, the
top of the dependency chain (``runtime`` ← ``sim`` ← ``features`` ← algorithms ← ``experiments``):
``tactile_lib.experiments.pretouch`` is chapter 02's pybullet workspace explored by
:mod:`tactile_lib.pretouch`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from ..runtime import spawn_rngs
from .claims import (
    VERDICTS,
    Claim,
    claims_table,
    clear_claims,
    format_scoreboard,
    judge_gain,
    judge_level,
    load_claims,
    register_claim,
    registered_claims,
    scoreboard_markdown,
    write_scoreboard,
)

__all__ = [
    "run_repetitions",
    "Claim",
    "register_claim",
    "registered_claims",
    "clear_claims",
    "claims_table",
    "load_claims",
    "format_scoreboard",
    "VERDICTS",
    "judge_gain",
    "judge_level",
    "scoreboard_markdown",
    "write_scoreboard",
]


def _rows_of(result: Any, repetition: int) -> list[dict]:
    if isinstance(result, Mapping):
        rows = [dict(result)]
    elif isinstance(result, Sequence) and not isinstance(result, (str, bytes)) and all(
        isinstance(r, Mapping) for r in result
    ):
        rows = [dict(r) for r in result]
    else:
        raise TypeError(
            "the repetition function must return a mapping or a sequence of mappings; "
            f"repetition {repetition} returned {type(result).__name__}"
        )
    for row in rows:
        if "repetition" in row:
            raise ValueError("the repetition function must not return a 'repetition' key")
        row["repetition"] = repetition
    return rows


def _call(fn: Callable, rng: np.random.Generator, repetition: int, kwargs: dict) -> list[dict]:
    return _rows_of(fn(rng=rng, repetition=repetition, **kwargs), repetition)


def run_repetitions(
    fn: Callable[..., Mapping | Sequence[Mapping]],
    n_repetitions: int,
    *,
    rng=None,
    n_jobs: int = 1,
    progress: bool = True,
    desc: str | None = None,
    **kwargs,
):
    """Run ``fn`` for ``n_repetitions`` independent seeds and return a tidy DataFrame.

    Parameters
    ----------
    fn : callable
        Called as ``fn(rng=Generator, repetition=int, **kwargs)``; returns a mapping (one row) or
        a sequence of mappings (several rows). It must be picklable for ``n_jobs != 1``
        (a module-level function).
    n_repetitions : int
        Number of repetitions, at least 1.
    rng : None, int or numpy Generator
        Parent seed; repetition ``i`` uses the ``i``-th spawned child generator.
    n_jobs : int
        joblib workers (``-1``: all cores). Results are identical for every value.
    progress : bool
        Show a tqdm progress bar (notebook widget or terminal, whichever fits).
    desc : str, optional
        Progress bar label.

    Returns
    -------
    pandas.DataFrame
        One row per returned mapping, ``repetition`` first, rows ordered by repetition.
    """
    import pandas as pd

    if not callable(fn):
        raise TypeError(f"fn must be callable; received {type(fn).__name__}")
    if isinstance(n_repetitions, bool) or not isinstance(n_repetitions, (int, np.integer)) or n_repetitions < 1:
        raise ValueError(f"n_repetitions must be a positive integer; received {n_repetitions!r}")
    if isinstance(n_jobs, bool) or not isinstance(n_jobs, (int, np.integer)) or n_jobs == 0 or n_jobs < -1:
        raise ValueError(f"n_jobs must be a positive integer or -1; received {n_jobs!r}")
    rngs = spawn_rngs(rng, int(n_repetitions))
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=int(n_repetitions), desc=desc or getattr(fn, "__name__", "repetitions"))
    try:
        if n_jobs == 1:
            chunks = []
            for i, g in enumerate(rngs):
                chunks.append(_call(fn, g, i, kwargs))
                if bar is not None:
                    bar.update(1)
        else:
            from joblib import Parallel, delayed

            parallel = Parallel(n_jobs=int(n_jobs), return_as="generator")
            chunks = []
            for rows in parallel(delayed(_call)(fn, g, i, kwargs) for i, g in enumerate(rngs)):
                chunks.append(rows)
                if bar is not None:
                    bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    rows = [row for chunk in chunks for row in chunk]
    frame = pd.DataFrame(rows)
    cols = ["repetition"] + [c for c in frame.columns if c != "repetition"]
    return frame[cols].reset_index(drop=True)


