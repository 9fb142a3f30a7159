"""Studies on the synthetic workspace: the merge limitation of the clustering (kaboli-ral §III-B2).

Two objects closer than about one cell leave no free cell between them: 26-connected labelling
joins them into one cluster, k-means is then initialised with one object, and the count is
wrong. :func:`merge_study` measures at which gap counting fails, separately along x (cells
4.07 cm long) and y (2.67 cm).
"""

from __future__ import annotations

import numpy as np

from ..runtime import check_rng
from .clustering import Box, localise_objects, score_localisation
from .config import PretouchConfig
from .planner import explore
from .synthetic import SyntheticWorkspace

__all__ = ["merge_study", "merge_workspace_config"]


def merge_workspace_config(base: PretouchConfig | None = None, n_columns=(12, 14)) -> PretouchConfig:
    """A small workspace with ``base``'s cell size (paper: 4.07 × 2.67 × 1 cm), ``n_columns`` columns."""
    base = base if base is not None else PretouchConfig()
    cs = base.cell_size
    nx, ny = int(n_columns[0]), int(n_columns[1])
    return PretouchConfig(workspace_size=(nx * cs[0], ny * cs[1], base.workspace_size[2]),
                          grid_shape=(nx, ny, base.grid_shape[2]), beyond_table=base.beyond_table)


def merge_study(gaps_m, *, axes=("x", "y"), n_trials: int = 6, size=(0.12, 0.08, 0.06), passes: int = 2,
                config: PretouchConfig | None = None, rng=None) -> list[dict]:
    """Count two identical boxes placed ``gap`` apart after a complete sweep of the workspace.

    Parameters
    ----------
    gaps_m : sequence of float
        Clear gaps between the two footprints, m (>= 0).
    axes : sequence of {"x", "y"}
        Direction along which the boxes are separated.
    n_trials : int
        Trials per gap and axis, each with a random sub-cell offset of the pair.
    size : (3,) floats
        Box length, width, height, m (yaw 0).
    passes : int
        Full sweeps of the small workspace (each column read ``passes`` times).
    config : PretouchConfig, optional
        Its cell size and likelihood are used (see :func:`merge_workspace_config`).
    rng : None, int or Generator

    Returns
    -------
    list of dict
        ``axis``, ``gap_m``, ``trial``, ``n_detected``, ``count_correct``, ``resolved`` (two
        detections, each object's centroid found within ``match_tolerance``: a merged cluster plus
        a stray fragment has the right count but is not resolved).
    """
    gaps = np.asarray(gaps_m, dtype=float).ravel()
    if gaps.size == 0 or not np.all(np.isfinite(gaps)) or np.any(gaps < 0):
        raise ValueError("gaps_m must be a non-empty sequence of finite gaps >= 0 (m)")
    if any(a not in ("x", "y") for a in axes):
        raise ValueError(f"axes must contain only 'x' and 'y'; received {axes!r}")
    if isinstance(n_trials, bool) or not isinstance(n_trials, (int, np.integer)) or n_trials < 1:
        raise ValueError(f"n_trials must be a positive integer; received {n_trials!r}")
    cfg = merge_workspace_config(config)
    g = check_rng(rng)
    L, W, _ = cfg.workspace_size
    n_moves = passes * cfg.grid_shape[0] * cfg.grid_shape[1] - 1
    rows = []
    for axis in axes:
        k = 0 if axis == "x" else 1
        for gap in gaps:
            for trial in range(n_trials):
                off = g.uniform(-0.5, 0.5, 2) * cfg.cell_size[:2]
                c = np.array([L / 2, W / 2]) + off
                shift = np.zeros(2)
                shift[k] = (size[k] + gap) / 2
                boxes = [Box((*(c - shift), size[2] / 2), tuple(size)), Box((*(c + shift), size[2] / 2), tuple(size))]
                ws = SyntheticWorkspace(boxes, cfg, rng=g)
                res = explore(ws, "uniform", cfg, max_moves=n_moves)
                det = localise_objects(res.probabilities, cfg)
                sc = score_localisation(det, boxes, cfg)
                rows.append({"axis": axis, "gap_m": float(gap), "trial": trial, "n_detected": sc["n_detected"],
                             "count_correct": sc["count_correct"], "resolved": sc["all_found"]})
    return rows
