"""The chapter-03/04 features: the chapter-01 ``kaboli_ral`` dataset, or a labelled synthetic stand-in.

The dataset holds ``object_names`` (n_objects,), ``X_stiffness`` (n_objects, n_trials, d_s),
``X_texture`` (n_objects, n_trials, 12) and ``X_thermal`` (n_objects, n_trials, d_t) — raw
thermal features, reduced to 10-D by :class:`tactile_lib.features.thermal.ThermalPCA` fitted on
each run's training trials only (the ``transformers`` returned here).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..datasets import DatasetError, load_dataset
from .synthetic import make_kaboli_ral_standin

__all__ = ["PropertyFeatures", "load_property_features", "PROPERTY_ACTIONS"]

#: physical property -> the exploratory action that perceives it (kaboli-ral §IV).
PROPERTY_ACTIONS: dict[str, str] = {"stiffness": "pressing", "texture": "sliding", "thermal": "static contact"}


@dataclass(frozen=True)
class PropertyFeatures:
    """Features of the nine objects and where they come from.

    Attributes
    ----------
    features : dict property -> ndarray (n_objects, n_trials, d)
    object_names : tuple of str
    source : str, ``"dataset kaboli_ral"`` or ``"synthetic stand-in"``
    transformers : dict property -> unfitted transformer (thermal → 10-D PCA)
    gp_params : dict property -> dict of GP parameters: after the PCA the thermal components are
        not standardised again (``standardize=False``), so the RBF kernel sees their variances as
        the PCA left them instead of inflating the noise-only components.
    """

    features: dict
    object_names: tuple
    source: str
    transformers: dict
    gp_params: dict


def _thermal_pca():
    try:
        from ..features.thermal import ThermalPCA
    except ImportError:                                     # pragma: no cover - features absent
        from sklearn.decomposition import PCA

        return PCA(n_components=10, svd_solver="full")
    return ThermalPCA(n_components=10)


def load_property_features(name: str = "kaboli_ral", *, allow_standin: bool = True, rng=2026) -> PropertyFeatures:
    """Load the dataset ``name``; if it is missing and ``allow_standin``, build the synthetic stand-in.

    Raises
    ------
    DatasetError
        When the dataset is missing / corrupt and ``allow_standin`` is False.
    """
    try:
        ds = load_dataset(name)
    except DatasetError:
        if not allow_standin:
            raise
        feats, names = make_kaboli_ral_standin(rng=rng)
        return PropertyFeatures(feats, tuple(names), "synthetic stand-in", {"thermal": _thermal_pca()},
                                {"thermal": {"standardize": False}})
    feats = {"stiffness": np.asarray(ds["X_stiffness"], float), "texture": np.asarray(ds["X_texture"], float),
             "thermal": np.asarray(ds["X_thermal"], float)}
    names = tuple(str(n) for n in np.asarray(ds["object_names"]).tolist())
    tr = {"thermal": _thermal_pca()} if feats["thermal"].shape[2] > 10 else {}
    gp = {"thermal": {"standardize": False}} if tr else {}
    return PropertyFeatures(feats, names, f"dataset {name}", tr, gp)
