"""Features of whole grasp procedures in kirby-uskin's three conditions (§IV-A): dynamic (the whole
procedure), short dynamic (a random 2 s window) and static (a random frame).

Arrays in: a procedure is its readings ``(T, 18, 3)`` and its sample rate; :func:`features_table`
takes any objects with ``object_name``, ``pose``, ``grasp``, ``readings`` and ``rate`` (the
simulator's procedures, or :class:`tactile_lib.datasets.uskin.RecordedProcedure` read from HDF5).
"""

from __future__ import annotations

import numpy as np

from ..features.grasp import GraspFeatureConfig, grasp_feature_specs, grasp_features
from ..runtime import check_rng

__all__ = ["SHORT_WINDOW_S", "procedure_features", "features_table"]

#: Length of the short-dynamic window, s (kirby-uskin §IV-A).
SHORT_WINDOW_S = 2.0


def procedure_features(readings, rate: float = 180.0, *, rng=None, config: GraspFeatureConfig | None = None) -> dict:
    """Features of one procedure in the three conditions (kirby-uskin §IV-A).

    ``short`` uses a random 2 s window (the whole procedure if it is shorter), ``static`` a random
    frame, both drawn from ``rng``. A procedure shorter than one feature window (0.5 s) is not
    valid: its features are zeros and ``valid`` is False.

    Returns
    -------
    dict with ``dynamic``, ``short``, ``static`` (feature vectors), ``valid`` (bool),
    ``short_start``, ``static_frame`` (int frame indices).
    """
    cfg = config or GraspFeatureConfig()
    g = check_rng(rng)
    x = np.asarray(readings, dtype=float)
    if x.ndim != 3 or x.shape[1:] != (18, 3):
        raise ValueError(f"readings must have shape (T, 18, 3); received {x.shape}")
    T = x.shape[0]
    n_short = int(round(SHORT_WINDOW_S * rate))
    start = int(g.integers(0, max(1, T - n_short + 1)))
    frame = int(g.integers(0, max(1, T)))
    dims = {c: len(grasp_feature_specs(c)) for c in ("dynamic", "short", "static")}
    if T < max(1, int(round(cfg.window * rate))):
        return {"dynamic": np.zeros(dims["dynamic"]), "short": np.zeros(dims["short"]),
                "static": np.zeros(dims["static"]), "valid": False, "short_start": start, "static_frame": frame}
    return {
        "dynamic": grasp_features(x, rate, condition="dynamic", config=cfg),
        "short": grasp_features(x[start:start + n_short], rate, condition="short", config=cfg),
        "static": grasp_features(x[frame:frame + 1], rate, condition="static", config=cfg),
        "valid": True, "short_start": start, "static_frame": frame,
    }


def features_table(procedures, *, rng=None, config: GraspFeatureConfig | None = None,
                   object_names: list[str] | None = None) -> dict[str, np.ndarray]:
    """Features of a list of :class:`RecordedProcedure` (e.g. from :func:`read_hdf5`) as arrays in
    the committed dataset's layout (``object``, ``pose``, ``grasp``, ``n_frames``, ``valid``,
    ``X_dynamic``, ``X_short``, ``X_static``, ``object_names``, ``short_start``, ``static_frame``)."""
    procs = list(procedures)
    if not procs:
        raise ValueError("procedures must hold at least one procedure; received none")
    g = check_rng(rng)
    names = list(object_names) if object_names is not None else sorted({p.object_name for p in procs})
    rows = [procedure_features(p.readings, p.rate, rng=g, config=config) for p in procs]
    return {
        "object_names": np.asarray(names),
        "object": np.asarray([names.index(p.object_name) for p in procs], dtype=np.int64),
        "pose": np.asarray([p.pose for p in procs], dtype=np.int64),
        "grasp": np.asarray([p.grasp for p in procs], dtype=np.int64),
        "n_frames": np.asarray([p.readings.shape[0] for p in procs], dtype=np.int64),
        "valid": np.asarray([r["valid"] for r in rows]),
        "X_dynamic": np.stack([r["dynamic"] for r in rows]),
        "X_short": np.stack([r["short"] for r in rows]),
        "X_static": np.stack([r["static"] for r in rows]),
        "short_start": np.asarray([r["short_start"] for r in rows], dtype=np.int64),
        "static_frame": np.asarray([r["static_frame"] for r in rows], dtype=np.int64),
    }
