"""Synthetic stand-in features with known answers: Gaussian blobs per object and property.

Used by the tests (fast, known separability) and as a fallback when the chapter-01 dataset is
missing. Object ``c``'s trials for property ``k`` are ``mu_ck + noise`` with ``mu_ck ~
N(0, separation_k^2 I)`` and unit Gaussian noise, so ``separation`` sets how hard a property is.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..runtime import check_rng

__all__ = ["DEFAULT_BLOB_PROPERTIES", "make_property_blobs", "KABOLI_RAL_NAMES", "make_kaboli_ral_standin"]

#: property -> (n_features, separation): stiffness hardest, texture and thermal easier, as in
#: kaboli-ral Fig. 7a–c.
DEFAULT_BLOB_PROPERTIES: dict[str, tuple[int, float]] = {
    "stiffness": (2, 0.7),
    "texture": (12, 0.7),
    "thermal": (10, 0.8),
}


def make_property_blobs(n_objects: int = 9, n_trials: int = 20,
                        properties: Mapping[str, tuple[int, float]] | None = None, rng=None) -> dict[str, np.ndarray]:
    """Features dict ``{property: ndarray (n_objects, n_trials, n_features)}`` of Gaussian blobs.

    Parameters
    ----------
    n_objects, n_trials : int, at least 1
    properties : dict property -> (n_features, separation), separation >= 0 (standard deviation
        of the object means in noise units); default :data:`DEFAULT_BLOB_PROPERTIES`.
    rng : None, int or Generator
    """
    rng = check_rng(rng)
    for name, v in (("n_objects", n_objects), ("n_trials", n_trials)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
            raise ValueError(f"{name} must be a positive integer; received {v!r}")
    props = dict(DEFAULT_BLOB_PROPERTIES if properties is None else properties)
    out = {}
    for k, (d, sep) in props.items():
        if int(d) < 1 or not np.isfinite(sep) or sep < 0:
            raise ValueError(f"properties[{k!r}] must be (n_features >= 1, separation >= 0); received {(d, sep)}")
        mu = rng.normal(0.0, sep, size=(n_objects, 1, int(d)))
        out[k] = mu + rng.normal(size=(n_objects, n_trials, int(d)))
    return out


#: the nine kaboli-ral objects (§VII-A, Fig. 5), in the simulator catalogue's order.
KABOLI_RAL_NAMES: tuple[str, ...] = ("sponge", "soft_sponge", "toy_block", "toolbox", "tableware_detergent",
                                     "glass_triangle", "metal_heart", "cardboard_box", "plastic_cross")

# latent 2-D means per property (noise units), shaped after Fig. 5 / §VII-C: three objects of
# distinct stiffness and six rigid ones that press alike; toolbox and detergent share a smooth
# texture; thermal conductivity graded by material.
_STANDIN_MEANS = {
    "stiffness": [(-3.0, 0), (-4.5, 0), (-1.5, 0), (1.0, 0), (1.1, 0.1), (1.2, -0.1), (1.3, 0), (0.8, 0.1), (1.0, 0.2)],
    "texture": [(2.5, 1.5), (2.5, -1.5), (-2.5, 1.5), (0.0, 0.0), (0.4, 0.0), (-2.5, -1.5), (0.0, 3.0), (0.0, -3.0), (-4.0, 0.0)],
    "thermal": [(-2.0, 1.0), (-2.0, -1.0), (-0.5, 1.5), (1.0, -1.5), (0.0, 0.0), (2.5, 0.5), (4.0, 0.0), (-1.0, -2.5), (0.5, 2.5)],
}
_STANDIN_DIMS = {"stiffness": 2, "texture": 12, "thermal": 20}
_STANDIN_NOISE = {"stiffness": 0.6, "texture": 1.1, "thermal": 1.0}


def make_kaboli_ral_standin(n_trials: int = 20, rng=None) -> tuple[dict[str, np.ndarray], tuple[str, ...]]:
    """Synthetic stand-in for the chapter-01 ``kaboli_ral`` dataset (used only when it is missing).

    Each object's latent 2-D mean per property (shaped after kaboli-ral Fig. 5: three objects of
    distinct stiffness, six rigid ones alike; toolbox and detergent with the same smooth texture)
    is embedded in ``d`` dimensions by a random orthonormal map, plus isotropic Gaussian noise.

    Returns
    -------
    features : dict property -> ndarray (9, n_trials, d) with d = 2, 12, 20 (raw thermal, to be
        reduced to 10-D by PCA); names : the nine object names.
    """
    rng = check_rng(rng)
    if isinstance(n_trials, bool) or not isinstance(n_trials, (int, np.integer)) or n_trials < 1:
        raise ValueError(f"n_trials must be a positive integer; received {n_trials!r}")
    out = {}
    for k, means in _STANDIN_MEANS.items():
        d = _STANDIN_DIMS[k]
        Q, _ = np.linalg.qr(rng.normal(size=(d, 2)))
        mu = np.asarray(means, float) @ Q.T
        out[k] = mu[:, None, :] + _STANDIN_NOISE[k] * rng.normal(size=(len(means), n_trials, d))
    return out, KABOLI_RAL_NAMES
