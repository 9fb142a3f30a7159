"""BioTac texture descriptors of kaboli-btl §III (Eq. 1–5, Table I) on plain arrays.

The BioTac gives a dynamic-pressure (vibration) signal ``P_AC`` sampled at 2 kHz and ``K = 19``
impedance-electrode signals ``E_1..E_K`` sampled at 50 Hz. kaboli-btl's descriptor of one sliding
trial is::

    [Mobility(P_AC), Mobility(E_K)_{K=1..19}, Complexity(P_AC), Complexity(E_K)_{K=1..19},
     Pcorr(P_AC, E_K)_{K=1..19}, Scorr(P_AC, E_K)_{K=1..19}]                 -> 78 values

with Mobility/Complexity the Hjorth parameters (Eq. 2–3), ``Pcorr`` the linear (Pearson, Eq. 4)
and ``Scorr`` the rank (Spearman, Eq. 5) correlation; all of them come from
:mod:`tactile_lib.features.hjorth`, which documents the exact definitions, how the papers'
typographical slips are read, and the degenerate cases (a constant signal → mobility, complexity
and correlations 0, never NaN). The paper says "80 data points per trial", but the terms it lists
add up to 78 = 2 × 20 + 2 × 19; the 78 listed terms are implemented. ``include_activity=True``
prepends Activity (Eq. 1) of ``P_AC`` and of every electrode (+20 → 98 values), as the paper's
descriptor family also names Activity.

Different sampling rates. Hjorth parameters are computed on each signal at its own rate. The
correlations need the two signals on one time base: the electrodes (slow, smooth) are linearly
interpolated onto the ``P_AC`` sample instants ``t = n / pac_rate`` that fall within the electrode
record ``[0, (n_e - 1) / electrode_rate]`` (sample 0 of both streams is taken to be simultaneous).
This choice is ours (the paper does not say); nothing of ``P_AC`` is thrown away except samples
after the last electrode sample.

Mobility unit: per sample of each signal by default (the papers' ``d/dn``); with
``per_second=True`` both mobilities are in rad/s, comparable across the two rates.
"""

from __future__ import annotations

import numbers

import numpy as np

from .hjorth import (
    _check_rate,
    _complexity_core,
    _is_flat,
    _mobility_core,
    _pearson,
    _scale,
    _var,
    as_signal_array,
)
from scipy.stats import rankdata

__all__ = [
    "BIOTAC_N_ELECTRODES",
    "BIOTAC_PAC_RATE",
    "BIOTAC_ELECTRODE_RATE",
    "biotac_feature_names",
    "biotac_descriptor",
    "biotac_descriptors",
]

#: Number of impedance electrodes of the BioTac (kaboli-btl §II).
BIOTAC_N_ELECTRODES: int = 19
#: Sampling rate of P_AC, Hz (kaboli-btl §II).
BIOTAC_PAC_RATE: float = 2000.0
#: Sampling rate of the electrodes, Hz (kaboli-btl §II).
BIOTAC_ELECTRODE_RATE: float = 50.0

_MIN_STEPS = 4


def biotac_feature_names(n_electrodes: int = BIOTAC_N_ELECTRODES, *,
                         include_activity: bool = False) -> tuple[str, ...]:
    """Names of the descriptor entries, in order (e.g. ``"M_PAC"``, ``"M_E1"``, ..., ``"Scorr_E19"``).

    Returns
    -------
    tuple of str of length ``4 n_electrodes + 2`` (``+ n_electrodes + 1`` with activity)
    """
    if isinstance(n_electrodes, bool) or not isinstance(n_electrodes, numbers.Integral) \
            or n_electrodes < 1:
        raise ValueError(f"n_electrodes must be a positive int; received {n_electrodes!r}")
    es = [f"E{k}" for k in range(1, n_electrodes + 1)]
    groups = (["A"] if include_activity else []) + ["M", "C"]
    names = [f"{g}_{s}" for g in groups for s in ["PAC", *es]]
    names += [f"{c}_{e}" for c in ("Pcorr", "Scorr") for e in es]
    return tuple(names)


def _align_indices(n_pac: int, n_e: int, pac_rate: float, electrode_rate: float):
    """Interpolation of the electrode grid onto P_AC instants: (n_keep, i0, i1, w)."""
    t_pac = np.arange(n_pac) / pac_rate
    t_end = (n_e - 1) / electrode_rate
    n_keep = int(np.count_nonzero(t_pac <= t_end * (1 + 1e-12)))
    pos = np.minimum(t_pac[:n_keep] * electrode_rate, n_e - 1)   # fractional electrode index
    i0 = np.minimum(np.floor(pos).astype(np.intp), n_e - 2)
    w = pos - i0
    return n_keep, i0, i0 + 1, w


def _descriptor_core(pac, elec, include_activity, per_second, pac_rate, electrode_rate):
    """pac (B, n_pac), elec (B, n_e, K) -> (B, n_features)."""
    n_pac, n_e = pac.shape[1], elec.shape[1]
    rate_p = pac_rate if per_second else 1.0
    rate_e = electrode_rate if per_second else 1.0
    e_t = np.moveaxis(elec, 1, -1)                                  # (B, K, n_e)
    scale_p, scale_e = _scale(pac, 1), _scale(e_t, 2)
    m_p, _ = _mobility_core(pac, 1, scale_p)
    m_e, _ = _mobility_core(e_t, 2, scale_e)
    c_p = _complexity_core(pac, 1)
    c_e = _complexity_core(e_t, 2)

    n_keep, i0, i1, w = _align_indices(n_pac, n_e, pac_rate, electrode_rate)
    if n_keep < 3:
        raise ValueError(
            f"pac and electrodes overlap in only {n_keep} P_AC sample(s) at pac_rate={pac_rate} Hz "
            f"and electrode_rate={electrode_rate} Hz; at least 3 are needed for the correlations"
        )
    p = pac[:, None, :n_keep]                                       # (B, 1, n_keep)
    e_i = e_t[..., i0] * (1.0 - w) + e_t[..., i1] * w               # (B, K, n_keep)
    p_b = np.broadcast_to(p, e_i.shape)
    sp = np.broadcast_to(_scale(p, 2), e_i.shape[:2])
    se = _scale(e_i, 2)
    pcorr = _pearson(p_b, e_i, 2, sp, se)
    flat = _is_flat(_var(p_b, 2), sp) | _is_flat(_var(e_i, 2), se)
    r_p = np.broadcast_to(rankdata(p, axis=2), e_i.shape)
    r_e = rankdata(e_i, axis=2)
    scorr = np.where(flat, 0.0, _pearson(r_p, r_e, 2, _scale(r_p, 2), _scale(r_e, 2)))

    parts = []
    if include_activity:
        parts += [np.maximum(_var(pac, 1), 0.0)[:, None], np.maximum(_var(e_t, 2), 0.0)]
    parts += [(m_p * rate_p)[:, None], m_e * rate_e, c_p[:, None], c_e, pcorr, scorr]
    return np.concatenate(parts, axis=1)


def _check_common(include_activity, per_second, pac_rate, electrode_rate):
    for name, flag in (("include_activity", include_activity), ("per_second", per_second)):
        if not isinstance(flag, (bool, np.bool_)):
            raise TypeError(f"{name} must be a bool; received {type(flag).__name__}")
    for name, rate in (("pac_rate", pac_rate), ("electrode_rate", electrode_rate)):
        if rate is None:
            raise TypeError(f"{name} must be a positive number (Hz); received None")
        try:
            _check_rate(rate)
        except (TypeError, ValueError) as exc:
            raise type(exc)(str(exc).replace("sample_rate", name)) from None
    return float(pac_rate), float(electrode_rate)


def biotac_descriptor(pac, electrodes, *, include_activity: bool = False,
                      per_second: bool = False, pac_rate: float = BIOTAC_PAC_RATE,
                      electrode_rate: float = BIOTAC_ELECTRODE_RATE) -> np.ndarray:
    """kaboli-btl descriptor of one sliding trial (Table I; Eq. 1–5).

    Parameters
    ----------
    pac : array_like of shape (n_pac,)
        Dynamic pressure ``P_AC`` over the trial (any unit; raw BioTac counts are fine),
        sampled at ``pac_rate``; ``n_pac >= 4``.
    electrodes : array_like of shape (n_e, n_electrodes)
        Electrode impedances (any unit), sampled at ``electrode_rate``; ``n_e >= 4``;
        ``n_electrodes = 19`` for a BioTac (any number ``>= 1`` is accepted).
    include_activity : bool, default False
        Prepend Activity of ``P_AC`` and of every electrode.
    per_second : bool, default False
        Mobilities in rad/s instead of rad/sample.
    pac_rate, electrode_rate : float, default 2000 and 50
        Sampling rates in Hz (kaboli-btl §II); used to align the streams for the correlations
        (and for ``per_second``).

    Returns
    -------
    ndarray of shape (4 n_electrodes + 2,) — (78,) for a BioTac; (98,) with activity
        In the order of :func:`biotac_feature_names`. Every value is finite; correlations are
        in [-1, 1].

    Raises
    ------
    TypeError
        Non-numeric arrays, non-bool flags, non-numeric rates.
    ValueError
        Wrong shapes (``pac`` not 1-D, ``electrodes`` not 2-D), fewer than 4 samples, NaN/inf,
        non-positive rates, or streams overlapping in fewer than 3 P_AC samples.
    """
    pr, er = _check_common(include_activity, per_second, pac_rate, electrode_rate)
    p, _ = as_signal_array(pac, "pac", axis=0, min_samples=_MIN_STEPS, ndim=1)
    e, _ = as_signal_array(electrodes, "electrodes", axis=0, min_samples=_MIN_STEPS, ndim=2)
    if e.shape[1] < 1:
        raise ValueError(f"electrodes must have shape (n_e, n_electrodes) with at least one "
                         f"electrode; received shape {e.shape}")
    return _descriptor_core(p[None], e[None], include_activity, per_second, pr, er)[0]


def biotac_descriptors(pac, electrodes, *, include_activity: bool = False,
                       per_second: bool = False, pac_rate: float = BIOTAC_PAC_RATE,
                       electrode_rate: float = BIOTAC_ELECTRODE_RATE) -> np.ndarray:
    """Descriptors of a batch of trials of equal length (vectorised).

    Parameters
    ----------
    pac : array_like of shape (n_trials, n_pac)
    electrodes : array_like of shape (n_trials, n_e, n_electrodes)
    include_activity, per_second, pac_rate, electrode_rate
        As for :func:`biotac_descriptor`.

    Returns
    -------
    ndarray of shape (n_trials, n_features)
        Row ``i`` equals ``biotac_descriptor(pac[i], electrodes[i], ...)``.
    """
    pr, er = _check_common(include_activity, per_second, pac_rate, electrode_rate)
    p, _ = as_signal_array(pac, "pac", axis=1, min_samples=_MIN_STEPS, ndim=2)
    e, _ = as_signal_array(electrodes, "electrodes", axis=1, min_samples=_MIN_STEPS, ndim=3)
    if e.shape[0] != p.shape[0]:
        raise ValueError(f"pac and electrodes must hold the same number of trials; received pac "
                         f"shape {p.shape} and electrodes shape {e.shape}")
    if e.shape[2] < 1:
        raise ValueError(f"electrodes must have shape (n_trials, n_e, n_electrodes) with at least "
                         f"one electrode; received shape {e.shape}")
    chunk = 16  # bounds the memory of the (chunk, n_electrodes, n_pac) interpolated block
    rows = [_descriptor_core(p[i:i + chunk], e[i:i + chunk], include_activity, per_second, pr, er)
            for i in range(0, p.shape[0], chunk)]
    if not rows:
        n = len(biotac_feature_names(e.shape[2], include_activity=include_activity))
        return np.zeros((0, n))
    return np.concatenate(rows, axis=0)
