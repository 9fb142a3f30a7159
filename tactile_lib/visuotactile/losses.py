"""Discrepancy losses for unsupervised visuo-tactile adaptation (murali-xavtnet §II-C, Eq. 5–8).

* :class:`MKMMDLoss` — squared multi-kernel maximum mean discrepancy (Eq. 5–6; Gretton et al.
  2012, Long et al. "DAN", ICML 2015) between a source and a target batch of features;
* :class:`CORALLoss` — Deep CORAL (Eq. 7; Sun & Saenko, ECCV-W 2016):
  ``||C_s - C_t||_F^2 / (4 d^2)`` with unbiased covariances;
* :class:`VTLoss` — Eq. 8: ``alpha CE(source) + beta MMD^2(fc1) + beta MMD^2(fc2) + lambda CORAL(fc1)
  + lambda CORAL(fc2)``, alpha = beta = lambda = 10 (§III-A), with switches for the ablations of
  Table II (MMD only, CORAL only, one layer only).

Kernel bandwidths of MK-MMD (the paper does not state them; DAN's choice, the usual one): ``b = 5``
Gaussian kernels ``k_u(x, y) = exp(-||x - y||^2 / s_u)`` with ``s_u = s_0 * 2^u``, ``u = -2 ... 2``,
and ``s_0`` the mean squared pairwise distance of the pooled source + target batch (computed
without gradient), equal weights ``beta_u = 1 / b`` (Eq. 6). Fixed bandwidths can be given
instead. The estimator is the biased V-statistic, so MMD² >= 0 and it is exactly 0 for two
identical samples.
"""

from __future__ import annotations

import torch
from torch import nn

__all__ = ["CORALLoss", "MKMMDLoss", "VTLoss"]


def _check_pair(source, target, name="features"):
    if not (isinstance(source, torch.Tensor) and isinstance(target, torch.Tensor)):
        raise TypeError(f"{name}: source and target must be torch tensors; received "
                        f"{type(source).__name__}, {type(target).__name__}")
    if source.ndim != 2 or target.ndim != 2 or source.shape[1] != target.shape[1]:
        raise ValueError(f"{name}: source and target must be 2-D with the same feature dimension; received "
                         f"{tuple(source.shape)} and {tuple(target.shape)}")
    if source.shape[0] < 2 or target.shape[0] < 2:
        raise ValueError(f"{name}: need at least 2 samples per domain; received {source.shape[0]} and "
                         f"{target.shape[0]}")
    if not (torch.isfinite(source).all() and torch.isfinite(target).all()):
        raise ValueError(f"{name}: source and target must be finite")


class MKMMDLoss(nn.Module):
    """Squared MK-MMD between two samples (Eq. 5–6), biased estimator.

    Parameters
    ----------
    kernel_mul : float
        Ratio between consecutive bandwidths (2).
    n_kernels : int
        Number of Gaussian kernels b (5).
    bandwidths : sequence of float, optional
        Fixed squared bandwidths ``s_u``; overrides the data-driven choice.

    ``forward(source (n_s, d), target (n_t, d)) -> scalar tensor``.
    """

    def __init__(self, kernel_mul: float = 2.0, n_kernels: int = 5, bandwidths=None):
        super().__init__()
        if n_kernels < 1 or kernel_mul <= 0:
            raise ValueError(f"need n_kernels >= 1 and kernel_mul > 0; received {n_kernels}, {kernel_mul}")
        if bandwidths is not None and (len(bandwidths) < 1 or min(bandwidths) <= 0):
            raise ValueError(f"bandwidths must be positive; received {bandwidths!r}")
        self.kernel_mul = float(kernel_mul)
        self.n_kernels = int(n_kernels)
        self.bandwidths = None if bandwidths is None else tuple(float(b) for b in bandwidths)

    def squared_bandwidths(self, source, target) -> torch.Tensor:
        """The ``s_u`` used for this pair, shape (b,)."""
        if self.bandwidths is not None:
            return torch.tensor(self.bandwidths, dtype=source.dtype)
        with torch.no_grad():
            z = torch.cat([source, target])
            n = z.shape[0]
            d2 = torch.cdist(z, z) ** 2
            s0 = d2.sum() / (n * n - n)
            s0 = torch.clamp(s0, min=1e-12)
        u = torch.arange(self.n_kernels, dtype=source.dtype) - (self.n_kernels // 2)
        return s0 * self.kernel_mul ** u

    def forward(self, source: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        _check_pair(source, target, "MKMMDLoss")
        s = self.squared_bandwidths(source, target)
        z = torch.cat([source, target])
        d2 = (z[:, None, :] - z[None, :, :]).pow(2).sum(-1)
        K = torch.exp(-d2[None] / s[:, None, None]).mean(0)
        ns = source.shape[0]
        kss = K[:ns, :ns].mean()
        ktt = K[ns:, ns:].mean()
        kst = K[:ns, ns:].mean()
        return torch.clamp(kss + ktt - 2 * kst, min=0.0)


class CORALLoss(nn.Module):
    """Deep CORAL, Eq. 7: ``||C_s - C_t||_F^2 / (4 d^2)``.

    ``C`` are unbiased covariance matrices (divisor n - 1); the loss ignores the means, so it is
    invariant to shifting either domain. ``forward(source (n_s, d), target (n_t, d)) -> scalar``.
    """

    def forward(self, source: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        _check_pair(source, target, "CORALLoss")
        d = source.shape[1]

        def cov(x):
            xc = x - x.mean(0, keepdim=True)
            return xc.T @ xc / (x.shape[0] - 1)

        return ((cov(source) - cov(target)) ** 2).sum() / (4 * d * d)


class VTLoss(nn.Module):
    """VTLoss, Eq. 8, and its Table II ablations.

    Parameters
    ----------
    alpha, beta, lam : float
        Weights of cross-entropy, MK-MMD and CORAL (paper 10, 10, 10).
    layers : tuple of str
        Adapted layers, a subset of ``("fc1", "fc2")`` (paper: both; Table II ablates each).
    use_mmd, use_coral : bool
        Switch the MK-MMD / CORAL terms (Table II's "MMD" and "CORAL" rows keep one of them).
    mmd : MKMMDLoss, optional

    ``forward(logits_s, y_s, feats_s, feats_t)`` with ``feats_*`` dicts ``{"fc1": (n, d1),
    "fc2": (n, d2)}``; returns ``(total, parts)``, parts a dict of floats per term.
    """

    def __init__(self, alpha: float = 10.0, beta: float = 10.0, lam: float = 10.0, *,
                 layers=("fc1", "fc2"), use_mmd: bool = True, use_coral: bool = True, mmd: MKMMDLoss | None = None):
        super().__init__()
        if min(alpha, beta, lam) < 0:
            raise ValueError(f"alpha, beta, lam must be >= 0; received {alpha}, {beta}, {lam}")
        layers = tuple(layers)
        if not layers or any(ly not in ("fc1", "fc2") for ly in layers):
            raise ValueError(f"layers must be a non-empty subset of ('fc1', 'fc2'); received {layers!r}")
        self.alpha, self.beta, self.lam = float(alpha), float(beta), float(lam)
        self.layers = layers
        self.use_mmd, self.use_coral = bool(use_mmd), bool(use_coral)
        self.mmd = mmd or MKMMDLoss()
        self.coral = CORALLoss()

    def forward(self, logits_s, y_s, feats_s: dict, feats_t: dict):
        ce = nn.functional.cross_entropy(logits_s, y_s)
        total = self.alpha * ce
        parts = {"ce": float(ce.detach())}
        for ly in self.layers:
            if self.use_mmd:
                m = self.mmd(feats_s[ly], feats_t[ly])
                total = total + self.beta * m
                parts[f"mmd_{ly}"] = float(m.detach())
            if self.use_coral:
                c = self.coral(feats_s[ly], feats_t[ly])
                total = total + self.lam * c
                parts[f"coral_{ly}"] = float(c.detach())
        return total, parts
