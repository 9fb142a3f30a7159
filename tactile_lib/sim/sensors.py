"""Sensor models of the multimodal skin cell (kaboli-ral §II, Table I).

Pure numpy functions: geometry and contact forces come from pybullet (``sim.skin``); these
functions turn them into readings, with every random draw taken from the caller's ``rng``.
"""

from __future__ import annotations

import numpy as np

from .. import skin_spec
from ..runtime import check_rng

__all__ = ["proximity_mean_std", "proximity_reading"]


def _finite_array(name: str, value, *, ndim_min: int = 0) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a numeric array; received {type(value).__name__}") from None
    if arr.ndim < ndim_min:
        raise ValueError(f"{name} must have at least {ndim_min} dimension(s); received shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; received {int(np.sum(~np.isfinite(arr)))} non-finite value(s)")
    return arr


# --------------------------------------------------------------------------- proximity

_PROX_D = skin_spec.PROXIMITY_DISTANCES_M[::-1].copy()    # increasing: 0 … 0.05 m
_PROX_MU = skin_spec.PROXIMITY_MEAN[::-1].copy()
_PROX_SD = skin_spec.PROXIMITY_STD[::-1].copy()


def proximity_mean_std(distance_m) -> tuple[np.ndarray, np.ndarray]:
    """Mean and standard deviation of the normalised proximity reading at ``distance_m``.

    Linear interpolation of kaboli-ral §VII-B1's calibration (μ, σ at d = 0, 0.2, 0.5, 0.8, 1,
    1.5, 2, 3, 4, 5 cm, :mod:`tactile_lib.skin_spec`). Beyond 5 cm (and for "no hit", ``inf`` is
    *not* accepted — pass a large distance) the reading stays at the 5-cm values, μ = 0.008,
    σ = 0.003: the sensor's no-detection floor.

    Parameters
    ----------
    distance_m : array_like
        Distances from the cell to the nearest surface along its normal, m, ≥ 0.

    Returns
    -------
    mean, std : ndarray, same shape as ``distance_m``
    """
    d = _finite_array("distance_m", distance_m)
    if np.any(d < 0):
        raise ValueError(f"distance_m must be >= 0 m; received minimum {float(d.min())}")
    return np.interp(d, _PROX_D, _PROX_MU), np.interp(d, _PROX_D, _PROX_SD)


def proximity_reading(distance_m, rng=None) -> np.ndarray:
    """Noisy normalised proximity readings, in [0, 1].

    ``z ~ N(μ(d), σ(d))`` with μ, σ from :func:`proximity_mean_std` (kaboli-ral §VII-B1's
    Gaussian likelihood p(z | d) read as the sensor model), clipped to [0, 1].

    Physics and assumptions: an infrared reflective sensor (VCNL-type) whose reading falls off
    steeply with distance; the calibration is for the paper's objects, so reflectivity
    differences between materials are neglected. Beyond 5 cm (the table's last entry; Table I
    quotes 1–200 mm for the raw range, but the calibration stops at 5 cm) the reading is the
    no-detection floor (μ = 0.008, σ = 0.003). Distances must be finite: for a ray that hits
    nothing pass any value ≥ 0.05 m.

    Parameters
    ----------
    distance_m : array_like of any shape
        Distances, m, finite and ≥ 0.
    rng : None, int or numpy Generator
        Source of the noise.

    Returns
    -------
    ndarray of the same shape, float64 in [0, 1]
    """
    mu, sd = proximity_mean_std(distance_m)
    g = check_rng(rng)
    z = mu + sd * g.standard_normal(mu.shape)
    return np.clip(z, 0.0, 1.0)
