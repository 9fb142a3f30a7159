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

import json
import math
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..runtime import atomic_write, spawn_rngs

__all__ = [
    "run_repetitions",
    "Claim",
    "register_claim",
    "registered_claims",
    "clear_claims",
    "claims_table",
    "load_claims",
    "format_scoreboard",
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


# --------------------------------------------------------------------------- claims registry


@dataclass(frozen=True)
class Claim:
    """One registered claim: what a paper reports and what this run measured.

    Attributes
    ----------
    paper : str
        Short key of the paper (``kaboli-ral``, ``kirby-uskin`` ...).
    claim : str
        The statement, in words.
    paper_value : str
        What the paper reports (free text, e.g. ``"≈30 % lower"``).
    measured : str
        What this run measured, formatted for the scoreboard.
    holds : bool
        Whether the measured value satisfies ``criterion``.
    criterion : str
        How ``holds`` was decided (e.g. ``"active < uniform"``).
    source : str
        The notebook (or script) that registered it.
    """

    paper: str
    claim: str
    paper_value: str
    measured: str
    holds: bool
    criterion: str = ""
    source: str = ""


_REGISTRY: dict[tuple[str, str], Claim] = {}


def _fmt(value: Any) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(float(value)):
            raise ValueError(f"a measured value must be finite; received {value}")
        return f"{float(value):.3g}"
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_fmt(v) for v in np.asarray(value).ravel().tolist()) + "]"
    raise TypeError(f"cannot format a claim value of type {type(value).__name__}")


def register_claim(
    paper: str,
    claim: str,
    paper_value: Any,
    measured: Any,
    holds: bool,
    *,
    criterion: str = "",
    source: str = "",
) -> Claim:
    """Register a claim measured in this run (re-registering the same paper+claim replaces it).

    ``measured`` must be what this run computed — a number, a string or an array — never a
    copy of the paper's value. Returns the :class:`Claim`.
    """
    for name, val in (("paper", paper), ("claim", claim)):
        if not isinstance(val, str) or not val.strip():
            raise ValueError(f"{name} must be a non-empty string; received {val!r}")
    if not isinstance(holds, (bool, np.bool_)):
        raise TypeError(f"holds must be a bool; received {type(holds).__name__}")
    source = source or os.environ.get("TACTILE_NOTEBOOK", "")
    c = Claim(paper, claim, _fmt(paper_value), _fmt(measured), bool(holds), criterion, source)
    _REGISTRY[(paper, claim)] = c
    target = os.environ.get("TACTILE_CLAIMS_FILE")
    if target:
        path = Path(target)
        existing = load_claims(path) if path.exists() else []
        kept = [e for e in existing if (e.paper, e.claim) != (paper, claim)] + [c]
        atomic_write(path, json.dumps([asdict(e) for e in kept], indent=1, ensure_ascii=False).encode("utf-8"))
    return c


def registered_claims() -> list[Claim]:
    """Claims registered in this process, in registration order."""
    return list(_REGISTRY.values())


def clear_claims() -> None:
    """Forget the claims registered in this process (the JSON file is left alone)."""
    _REGISTRY.clear()


def load_claims(path: str | Path) -> list[Claim]:
    """Read claims written by :func:`register_claim` to a JSON file."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(f"no claims file at {path}") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"claims file {path} is not valid JSON: {exc}") from None
    return [Claim(**d) for d in data]


def claims_table(claims: Sequence[Claim] | None = None):
    """The claims as a DataFrame (this process's registry by default)."""
    import pandas as pd

    claims = registered_claims() if claims is None else list(claims)
    return pd.DataFrame([asdict(c) for c in claims], columns=list(Claim.__dataclass_fields__))


def format_scoreboard(claims: Sequence[Claim]) -> str:
    """A fixed-width text table: paper, claim, paper value, measured, holds."""
    header = ("paper", "claim", "paper value", "measured", "holds")
    rows = [(c.paper, c.claim, c.paper_value, c.measured, "holds" if c.holds else "DOES NOT HOLD") for c in claims]
    if not rows:
        return "No claims registered."
    widths = [min(60, max(len(h), *(len(r[i]) for r in rows))) for i, h in enumerate(header)]

    def line(cells):
        out = []
        for cell, w in zip(cells, widths):
            cell = cell if len(cell) <= w else cell[: w - 1] + "…"
            out.append(cell.ljust(w))
        return "  ".join(out).rstrip()

    sep = "  ".join("-" * w for w in widths)
    n_hold = sum(c.holds for c in claims)
    body = [line(header), sep] + [line(r) for r in rows]
    body.append(sep)
    body.append(f"{n_hold} of {len(rows)} claims hold in this run.")
    return "\n".join(body)
