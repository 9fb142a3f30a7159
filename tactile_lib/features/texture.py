"""Texture descriptor of kaboli-ral Table II (also kaboli-attl §3.2.2, Table 2) from the skin's
three-axis accelerometers while sliding.

For each skin cell ``n_c`` and accelerometer axis ``x, y, z`` the Hjorth Activity ``A``,
Mobility ``M`` and Complexity ``C`` of the vibration signal are computed (see
:mod:`tactile_lib.features.hjorth` for the exact definitions and the reading of the papers'
typos), together with the linear correlations ``L`` between the axes. Each quantity is averaged
over the ``N_c`` cells::

    A_total = [mean_c A(a_c^x), mean_c A(a_c^y), mean_c A(a_c^z)]
    M_total = [mean_c M(a_c^x), ...]                 C_total = [mean_c C(a_c^x), ...]
    L_total = [mean_c L(a_c^x, a_c^y), mean_c L(a_c^x, a_c^z), mean_c L(a_c^y, a_c^z)]
    TD      = [A_total; M_total; C_total; L_total]    -> 12 values

The order of the 12 values is :data:`TEXTURE_FEATURE_NAMES`. A cell whose signal is constant
(e.g. not touching, or a saturated axis) contributes ``M = C = L = 0`` and ``A ≈ 0`` to the means
(the documented degenerate values of :mod:`~tactile_lib.features.hjorth`); it is not dropped, so
the descriptor always has the paper's 12 entries.
"""

from __future__ import annotations

import numpy as np

from .hjorth import (
    _complexity_core,
    _mobility_core,
    _pearson,
    _scale,
    _var,
    _check_rate,
    as_signal_array,
)

__all__ = ["TEXTURE_FEATURE_NAMES", "N_TEXTURE_FEATURES", "texture_descriptor",
           "texture_descriptors"]

#: Names of the 12 entries of the texture descriptor, in order.
TEXTURE_FEATURE_NAMES: tuple[str, ...] = (
    "A_x", "A_y", "A_z", "M_x", "M_y", "M_z", "C_x", "C_y", "C_z", "L_xy", "L_xz", "L_yz",
)
N_TEXTURE_FEATURES: int = len(TEXTURE_FEATURE_NAMES)

_MIN_STEPS = 4  # complexity needs a second difference with at least two samples


def _descriptor_core(acc: np.ndarray, rate: float) -> np.ndarray:
    """acc: float array (..., n_steps, n_cells, 3) -> (..., 12)."""
    t_ax = acc.ndim - 3
    scale = _scale(acc, t_ax)                               # (..., n_cells, 3)
    a = np.maximum(_var(acc, t_ax), 0.0)
    m, _ = _mobility_core(acc, t_ax, scale)
    c = _complexity_core(acc, t_ax)
    x, y, z = acc[..., 0], acc[..., 1], acc[..., 2]         # (..., n_steps, n_cells)
    sx, sy, sz = scale[..., 0], scale[..., 1], scale[..., 2]
    l_xy = _pearson(x, y, t_ax, sx, sy)
    l_xz = _pearson(x, z, t_ax, sx, sz)
    l_yz = _pearson(y, z, t_ax, sy, sz)
    l = np.stack([l_xy, l_xz, l_yz], axis=-1)               # (..., n_cells, 3)
    per_cell = np.concatenate([a, m * rate, c, l], axis=-1)  # (..., n_cells, 12)
    return per_cell.mean(axis=-2)


def texture_descriptor(acc, *, sample_rate: float | None = None) -> np.ndarray:
    """Texture descriptor ``TD`` (12 values) of one sliding trial (kaboli-ral Table II).

    Parameters
    ----------
    acc : array_like of shape (n_steps, n_cells, 3)
        Accelerometer readings over time for each cell and axis (x, y, z), in any unit ``u``
        (the simulator uses m/s²; gravity and other constant offsets do not affect the result).
        ``n_steps >= 4``; ``n_cells >= 1`` (7 for the kaboli-ral skin).
    sample_rate : float, optional
        Sampling rate in Hz. ``None`` (default, as in the papers) gives the mobilities in
        rad/sample; a rate gives rad/s. Activity, complexity and correlations do not depend on it.

    Returns
    -------
    ndarray of shape (12,)
        ``[A_x, A_y, A_z, M_x, M_y, M_z, C_x, C_y, C_z, L_xy, L_xz, L_yz]`` (see
        :data:`TEXTURE_FEATURE_NAMES`): A in ``u²``, M in rad/sample (or rad/s), C and L
        dimensionless (L in [-1, 1]). Every value is finite.

    Raises
    ------
    TypeError
        If ``acc`` is not a real numeric array, or ``sample_rate`` is not a number.
    ValueError
        If ``acc`` is not 3-D with 3 axes last, has fewer than 4 steps or no cells, contains NaN
        or inf, or ``sample_rate`` is not positive.
    """
    rate = _check_rate(sample_rate)
    arr, _ = as_signal_array(acc, "acc", axis=0, min_samples=_MIN_STEPS, ndim=3)
    _check_cells_axes(arr, "acc", "(n_steps, n_cells, 3)")
    return _descriptor_core(arr, rate)


def texture_descriptors(acc, *, sample_rate: float | None = None) -> np.ndarray:
    """Texture descriptors of a batch of sliding trials of equal length (vectorised).

    Parameters
    ----------
    acc : array_like of shape (n_trials, n_steps, n_cells, 3)
        As for :func:`texture_descriptor`, stacked over trials.
    sample_rate : float, optional
        As for :func:`texture_descriptor`.

    Returns
    -------
    ndarray of shape (n_trials, 12)
        Row ``i`` equals ``texture_descriptor(acc[i], sample_rate=sample_rate)``.
    """
    rate = _check_rate(sample_rate)
    arr, _ = as_signal_array(acc, "acc", axis=1, min_samples=_MIN_STEPS, ndim=4)
    _check_cells_axes(arr, "acc", "(n_trials, n_steps, n_cells, 3)")
    return _descriptor_core(arr, rate)


def _check_cells_axes(arr: np.ndarray, name: str, expected: str) -> None:
    if arr.shape[-1] != 3 or arr.shape[-2] < 1:
        raise ValueError(
            f"{name} must have shape {expected} with at least one cell and exactly 3 "
            f"accelerometer axes last; received shape {arr.shape}"
        )
