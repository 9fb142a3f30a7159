"""Runtime switches shared by every chapter: the scale, project paths and random generators.

``SCALE`` is read once from the ``TACTILE_SCALE`` environment variable:

* ``default`` (also when unset): what students and nbval run; each notebook finishes in about
  three minutes on a 2-core laptop.
* ``paper``: the papers' repetition counts; regenerates ``figures/``.

Any other value raises :class:`ValueError` at import time, naming the valid scales.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

__all__ = [
    "SCALES",
    "SCALE",
    "resolve_scale",
    "by_scale",
    "check_rng",
    "spawn_rngs",
    "PROJECT_ROOT",
    "NOTEBOOKS_DIR",
    "DATASETS_DIR",
    "FIGURES_DIR",
    "recordings_dir",
    "rerun_enabled",
    "atomic_write",
]

SCALES: tuple[str, ...] = ("default", "paper")


def resolve_scale(value: str | None) -> str:
    """Return a valid scale name for ``value`` (``None`` or ``""`` mean ``"default"``).

    Raises
    ------
    ValueError
        If ``value`` is not one of :data:`SCALES`.
    """
    if value is None or value.strip() == "":
        return "default"
    name = value.strip().lower()
    if name not in SCALES:
        raise ValueError(
            f"TACTILE_SCALE must be one of {', '.join(SCALES)}; received {value!r}"
        )
    return name


SCALE: str = resolve_scale(os.environ.get("TACTILE_SCALE"))


def by_scale(default, paper, *, scale: str | None = None):
    """Pick ``default`` or ``paper`` according to ``scale`` (the current :data:`SCALE` if None)."""
    return paper if resolve_scale(scale or SCALE) == "paper" else default


def check_rng(rng=None) -> np.random.Generator:
    """Normalise ``rng`` to a :class:`numpy.random.Generator`.

    Parameters
    ----------
    rng : None, int, numpy.random.SeedSequence or numpy.random.Generator
        ``None`` gives a freshly seeded generator (non-reproducible), an int or SeedSequence a
        generator seeded with it, and a Generator is returned unchanged (shared state).

    Raises
    ------
    TypeError
        For any other type (floats, bools, the legacy ``RandomState``).
    ValueError
        For negative integer seeds.
    """
    if isinstance(rng, np.random.Generator):
        return rng
    if rng is None:
        return np.random.default_rng()
    if isinstance(rng, np.random.SeedSequence):
        return np.random.default_rng(rng)
    if isinstance(rng, (bool, np.bool_)):
        raise TypeError("rng must be None, an int seed or a numpy Generator; received a bool")
    if isinstance(rng, (int, np.integer)):
        if rng < 0:
            raise ValueError(f"rng seed must be a non-negative integer; received {rng}")
        return np.random.default_rng(int(rng))
    raise TypeError(
        "rng must be None, an int seed, a numpy SeedSequence or a numpy Generator; "
        f"received {type(rng).__name__}"
    )


def spawn_rngs(rng, n: int) -> list[np.random.Generator]:
    """Return ``n`` independent generators derived from ``rng`` (deterministic for a seed)."""
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 0:
        raise ValueError(f"n must be a non-negative integer; received {n!r}")
    return list(check_rng(rng).spawn(int(n)))


def _find_root() -> Path:
    env = os.environ.get("TACTILE_ROOT")
    if env:
        return Path(env).resolve()
    here = Path(__file__).resolve().parent.parent
    return here


PROJECT_ROOT: Path = _find_root()
NOTEBOOKS_DIR: Path = PROJECT_ROOT / "notebooks"
DATASETS_DIR: Path = PROJECT_ROOT / "datasets"
FIGURES_DIR: Path = PROJECT_ROOT / "figures"


def recordings_dir() -> Path:
    """Folder for .rrd files: ``TACTILE_RECORDINGS`` if set (tests use a temporary folder),
    else ``recordings/`` in the project. Created on demand."""
    env = os.environ.get("TACTILE_RECORDINGS")
    path = Path(env) if env else PROJECT_ROOT / "recordings"
    path.mkdir(parents=True, exist_ok=True)
    return path


def rerun_enabled() -> bool:
    """False when ``TACTILE_RERUN=off`` (also ``0``, ``false``, ``no``)."""
    return os.environ.get("TACTILE_RERUN", "on").strip().lower() not in {"off", "0", "false", "no"}


def atomic_write(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically: a temporary file in the same folder, fsync, rename.

    A reader never sees a half-written file, and an interrupted write leaves the old file intact.
    The file gets mode 0644 (``mkstemp`` alone would make it 0600).
    """
    path = Path(path)
    if not isinstance(data, (bytes, bytearray)):
        raise TypeError(f"data must be bytes; received {type(data).__name__}")
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
