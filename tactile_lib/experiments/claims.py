"""The claims registry: what a paper reports beside what this run measured, with a three-state verdict.

Verdicts (DESIGN.md, Notebooks)
-------------------------------
``holds``
    the right direction and at least half the paper's stated size, or inside the paper's band;
``direction only``
    the right sign but much smaller than the paper's size;
``does not hold``
    the wrong sign, outside the band, or a gain whose 95 % interval over repetitions includes zero;
``qualitative``
    the paper gives no number; ``holds`` then records whether the stated direction was observed.

:func:`judge_gain` and :func:`judge_level` turn a measurement into a verdict so that every chapter
decides the same way. A finding that the simulation contains by construction (an object designed
to make it so) is not a claim and must not be registered.

Persistence
-----------
Claims always go to this process's registry (:func:`registered_claims`). When
``TACTILE_CLAIMS_FILE`` is set (the runner sets one per notebook) they are also merged into that
JSON file under an exclusive file lock (``<file>.lock``), so two processes writing one file keep
every claim.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..runtime import atomic_write

__all__ = [
    "VERDICTS",
    "Claim",
    "judge_gain",
    "judge_level",
    "register_claim",
    "registered_claims",
    "clear_claims",
    "load_claims",
    "claims_table",
    "format_scoreboard",
    "scoreboard_markdown",
    "write_scoreboard",
]

#: The verdicts a claim can have, in scoreboard order.
VERDICTS = ("holds", "direction only", "does not hold", "qualitative")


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
    verdict : str
        One of :data:`VERDICTS`.
    criterion : str
        How the verdict was decided (e.g. ``"gain ≥ ½ × 30 %, 95 % CI excludes 0"``).
    source : str
        The notebook (or script) that registered it.
    interval : str
        The 95 % interval of a gain over repetitions (``""`` when not applicable).
    holds : bool
        For qualitative claims, whether the stated direction was observed; otherwise
        ``verdict == "holds"``.
    note : str
        Anything the reader must know (e.g. ``"synthetic stand-in data"``).
    """

    paper: str
    claim: str
    paper_value: str
    measured: str
    verdict: str
    criterion: str = ""
    source: str = ""
    interval: str = ""
    holds: bool = False
    note: str = ""


def _check_finite(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real number; received {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite; received {value!r}")
    return v


def judge_gain(measured: float, paper: float, *, interval: Sequence[float] | None = None) -> str:
    """Verdict for a gain in the paper's direction (positive = the paper's direction).

    Parameters
    ----------
    measured : float
        This run's gain, signed so that a positive value is the direction the paper reports
        (e.g. ``acc_active - acc_random``, or ``entropy_random - entropy_active``).
    paper : float
        The paper's stated size of that gain, > 0, in the same unit.
    interval : (low, high), optional
        95 % interval of ``measured`` over repetitions. When given, the gain counts only if the
        interval excludes zero.

    Returns
    -------
    str
        ``"holds"`` when ``measured >= paper / 2`` (and the interval excludes zero),
        ``"direction only"`` when ``0 < measured < paper / 2`` (interval excluding zero),
        ``"does not hold"`` otherwise.
    """
    m = _check_finite("measured", measured)
    p = _check_finite("paper", paper)
    if p <= 0:
        raise ValueError(f"paper must be the positive size of the paper's gain; received {paper!r}")
    if interval is not None:
        lo, hi = (_check_finite("interval", v) for v in interval)
        if lo > hi:
            raise ValueError(f"interval must be (low, high) with low <= high; received {tuple(interval)!r}")
        if lo <= 0.0:
            return "does not hold"
    if m <= 0.0:
        return "does not hold"
    return "holds" if m >= 0.5 * p else "direction only"


def judge_level(measured: float, band: Sequence[float], *, paper_direction: float | None = None) -> str:
    """Verdict for a level the paper reports as a band (e.g. accuracy 60–68 %).

    Parameters
    ----------
    measured : float
        This run's value.
    band : (low, high)
        The paper's band; ``measured`` inside it (inclusive) ``holds``.
    paper_direction : float, optional
        A reference level (e.g. the baseline's value) the claim is measured against: a value
        outside the band but above it on the paper's side is ``"direction only"``. Without it,
        outside the band is ``"does not hold"``.
    """
    m = _check_finite("measured", measured)
    if len(band) != 2:
        raise ValueError(f"band must be (low, high); received {band!r}")
    lo, hi = (_check_finite("band", v) for v in band)
    if lo > hi:
        raise ValueError(f"band must be (low, high) with low <= high; received {tuple(band)!r}")
    if lo <= m <= hi:
        return "holds"
    if paper_direction is not None and m > _check_finite("paper_direction", paper_direction):
        return "direction only"
    return "does not hold"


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


@contextmanager
def _locked(path: Path):
    import fcntl

    lock = path.with_name(path.name + ".lock")
    with open(lock, "a+") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def register_claim(
    paper: str,
    claim: str,
    paper_value: Any,
    measured: Any,
    holds: bool | None = None,
    *,
    verdict: str | None = None,
    criterion: str = "",
    source: str = "",
    interval: Sequence[float] | None = None,
    note: str = "",
) -> Claim:
    """Register a claim measured in this run (re-registering the same paper+claim replaces it).

    Parameters
    ----------
    paper, claim : str
        The paper's short key and the statement.
    paper_value : str or number
        What the paper reports.
    measured : number, str or array
        What this run computed — never a copy of the paper's value.
    holds : bool, optional
        Whether the claim holds, for claims without a number in the paper (the verdict is then
        ``"qualitative"``) — or, for the older two-state registrations, ``True`` → ``"holds"``
        and ``False`` → ``"does not hold"`` when ``verdict`` is not given.
    verdict : str, optional
        One of :data:`VERDICTS`, usually from :func:`judge_gain` / :func:`judge_level`.
    interval : (low, high), optional
        The 95 % interval of a gain over repetitions, shown on the scoreboard.
    note : str
        Shown beside the claim (e.g. that the data are a synthetic stand-in).

    Returns
    -------
    Claim
    """
    for name, val in (("paper", paper), ("claim", claim)):
        if not isinstance(val, str) or not val.strip():
            raise ValueError(f"{name} must be a non-empty string; received {val!r}")
    if holds is not None and not isinstance(holds, (bool, np.bool_)):
        raise TypeError(f"holds must be a bool; received {type(holds).__name__}")
    if verdict is None:
        if holds is None:
            raise ValueError("give a verdict (one of VERDICTS) or holds=True/False")
        verdict = "holds" if holds else "does not hold"
    if verdict not in VERDICTS:
        raise ValueError(f"verdict must be one of {VERDICTS}; received {verdict!r}")
    if verdict == "qualitative":
        if holds is None:
            raise ValueError("a qualitative claim needs holds=True/False (was the direction observed?)")
        ok = bool(holds)
    else:
        ok = verdict == "holds"
    ivl = ""
    if interval is not None:
        lo, hi = (_check_finite("interval", v) for v in interval)
        ivl = f"[{lo:.3g}, {hi:.3g}]"
    source = source or os.environ.get("TACTILE_NOTEBOOK", "")
    c = Claim(paper, claim, _fmt(paper_value), _fmt(measured), verdict, criterion, source, ivl, ok, note)
    _REGISTRY[(paper, claim)] = c
    target = os.environ.get("TACTILE_CLAIMS_FILE")
    if target:
        path = Path(target)
        path.parent.mkdir(parents=True, exist_ok=True)
        with _locked(path):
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
    """Read claims written by :func:`register_claim` to a JSON file.

    Raises
    ------
    FileNotFoundError
        No file at ``path``.
    ValueError
        The file is not a JSON list of claims.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(f"no claims file at {path}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"claims file {path} is not valid JSON: {exc}") from None
    if not isinstance(data, list) or not all(isinstance(d, dict) for d in data):
        raise ValueError(f"claims file {path} must hold a JSON list of claim objects")
    fields = set(Claim.__dataclass_fields__)
    out = []
    for d in data:
        if "verdict" not in d and "holds" in d:          # files written before the three verdicts
            d = {**d, "verdict": "holds" if d["holds"] else "does not hold"}
        try:
            out.append(Claim(**{k: v for k, v in d.items() if k in fields}))
        except TypeError as exc:
            raise ValueError(f"claims file {path} holds an entry that is not a claim: {exc}") from None
    return out


def claims_table(claims: Sequence[Claim] | None = None):
    """The claims as a DataFrame (this process's registry by default)."""
    import pandas as pd

    claims = registered_claims() if claims is None else list(claims)
    return pd.DataFrame([asdict(c) for c in claims], columns=list(Claim.__dataclass_fields__))


def _verdict_text(c: Claim) -> str:
    if c.verdict == "qualitative":
        return "holds (qualitative)" if c.holds else "DOES NOT HOLD (qualitative)"
    return {"holds": "holds", "direction only": "direction only", "does not hold": "DOES NOT HOLD"}[c.verdict]


def format_scoreboard(claims: Sequence[Claim]) -> str:
    """A fixed-width text table: paper, claim, paper value, measured (95 % interval), verdict."""
    header = ("paper", "claim", "paper value", "measured", "verdict")
    rows = []
    for c in claims:
        measured = c.measured + (f" {c.interval}" if c.interval else "")
        verdict = _verdict_text(c) + (f" [{c.note}]" if c.note else "")
        rows.append((c.paper, c.claim, c.paper_value, measured, verdict))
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
    body = [line(header), sep] + [line(r) for r in rows]
    body.append(sep)
    counts = {v: sum(c.verdict == v for c in claims) for v in VERDICTS}
    n_qual_hold = sum(c.verdict == "qualitative" and c.holds for c in claims)
    body.append(
        f"{counts['holds']} hold, {counts['direction only']} direction only, {counts['does not hold']} do not hold, "
        f"{counts['qualitative']} qualitative ({n_qual_hold} observed) — of {len(rows)} claims in this run."
    )
    return "\n".join(body)


def scoreboard_markdown(claims: Sequence[Claim], *, scale: str, title: str = "Scoreboard") -> str:
    """The claims as a Markdown table (paper, claim, paper value, measured, 95 % interval, verdict).

    Parameters
    ----------
    claims : sequence of Claim
    scale : str
        The scale the run used (``"default"`` or ``"paper"``), stated in the heading.
    title : str
        The heading.
    """
    if not isinstance(scale, str) or not scale:
        raise ValueError(f"scale must be a non-empty string; received {scale!r}")

    def cell(text: str) -> str:
        return str(text).replace("|", "\\|").replace("\n", " ")

    lines = [f"# {title}", "",
             f"Written by `tactile-workbook run` at scale `{scale}`: every claim the notebooks registered, "
             "the paper's value and what this run measured. Verdicts: holds (direction and at least half "
             "the paper's size, or inside its band), direction only, does not hold; qualitative where the "
             "paper gives no number.", "",
             "| paper | claim | paper value | measured | 95 % interval | verdict | notebook |",
             "|---|---|---|---|---|---|---|"]
    for c in claims:
        lines.append("| " + " | ".join(cell(x) for x in (c.paper, c.claim, c.paper_value, c.measured,
                                                            c.interval or "—", _verdict_text(c) + (f" ({c.note})" if c.note else ""),
                                                            c.source or "—")) + " |")
    counts = {v: sum(c.verdict == v for c in claims) for v in VERDICTS}
    lines += ["", f"{len(claims)} claims: {counts['holds']} hold, {counts['direction only']} direction only, "
                  f"{counts['does not hold']} do not hold, {counts['qualitative']} qualitative."]
    return "\n".join(lines) + "\n"


def write_scoreboard(path: str | Path, claims: Sequence[Claim], *, scale: str) -> Path:
    """Write :func:`scoreboard_markdown` to ``path`` atomically; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write(path, scoreboard_markdown(claims, scale=scale).encode("utf-8"))
