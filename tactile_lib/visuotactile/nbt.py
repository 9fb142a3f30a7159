"""Next best touch: an occupancy grid over the object's bounding box, taxel rays traversed through it,
and the touch that maximises the expected information gain (murali-xavtnet §II-D, Eq. 9–12, Fig. 2(c)).

The pieces, each usable on its own (arrays in, arrays out; no simulator):

* :class:`BoxGrid` — the bounding box ``[lo, hi]`` (m, from the camera's cloud in the paper)
  discretised into ``nx × ny × nz`` cells;
* :func:`traverse_rays` — Amanatides & Woo's 3-D DDA ("A fast voxel traversal algorithm for ray
  tracing", Eurographics 1987), run in lock-step over many rays at once: every ray advances one cell
  per numpy step, so the Python loop runs at most ``nx + ny + nz`` times whatever the number of rays;
* :class:`TouchOccupancyGrid` — Bernoulli cells in log-odds (Eq. 10, p_h = 0.7, p_m = 0.4, the
  values the paper takes from OctoMap [43]; OctoMap's clamping bounds 0.1192 / 0.971), the grid
  entropy (Eq. 9, bits) and the update with one real touch;
* :func:`sample_touch_candidates` — Monte-Carlo touch poses on every face of the box except the
  bottom (the object rests on the table), each a straight guarded approach along the inward face
  normal; :func:`taxel_rays` — one ray per taxel over ``d_ray``;
* :func:`expected_information_gain` — Eq. 11 for every candidate at once from the *predicted*
  measurement (the paper's ray-traversal approximation, below); :func:`select_next_best_touch` —
  the argmax, Eq. 12;
* :class:`NextBestTouchPlanner`, :class:`RandomTouchPlanner`, :class:`UniformTouchPlanner` — the
  active strategy and the paper's two baselines (§III-B: random candidate; a fixed 4 cm × 3 cm grid
  of touches over the faces, explored sequentially from the edge closest to the robot base).

Predicted measurement
---------------------
The exact expected entropy over all possible outcomes is intractable, so the paper predicts one
measurement ẑ per action by ray traversal (§II-D). Here the prediction mirrors the guarded motion:

1. each taxel ray is traversed through the current grid; its predicted contact is the first cell
   that the grid calls occupied (log-odds > 0, OctoMap's occupancy test) — at that cell's entry
   distance ``t_hit``; a ray through no occupied cell predicts no contact;
2. the rigid sensor stops at ``d_stop = min(d_ray, min_k t_hit,k)``;
3. taxel ``k`` is predicted in contact when ``t_hit,k ≤ d_stop + contact_tolerance``: its cell is a
   *hit*, the cells before it *misses*; any other taxel's cells up to ``d_stop`` are misses (the
   sensor swept through them).

As in OctoMap's point-cloud insertion, one touch updates a cell once: a cell that one ray hits and
another misses counts as a hit. Every predicted update moves a cell towards certainty (misses only
on cells with p ≤ 0.5, hits only on cells with p > 0.5), so the expected gain is ≥ 0, and exactly 0
for a candidate whose rays cross only cells already at the clamping bounds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..runtime import check_rng, check_vector

__all__ = [
    "FACE_NAMES",
    "BoxGrid",
    "NextBestTouchPlanner",
    "OccupancyConfig",
    "RandomTouchPlanner",
    "RayCells",
    "TaxelLayout",
    "TouchCandidates",
    "TouchOccupancyGrid",
    "TouchPlan",
    "UniformTouchPlanner",
    "cell_entropy",
    "expected_information_gain",
    "expected_information_gain_naive",
    "logit",
    "sample_touch_candidates",
    "select_next_best_touch",
    "taxel_rays",
    "traverse_rays",
    "traverse_rays_naive",
    "uniform_touch_candidates",
]

#: Faces of the bounding box by id: outward normals +x, −x, +y, −y, +z. The bottom (−z) is never touched.
FACE_NAMES = ("+x", "-x", "+y", "-y", "+z")
_FACE_NORMALS = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, -1.0, 0], [0, 0, 1.0]])
# in-plane axes (u, v) of the sensor on each face: side faces u horizontal, v = +z; top face u = y, v = x
# (columns along u, rows along v: the layout of tactile_lib.sim.touch.taxel_grid with roll 0, up to sign)
_FACE_U = np.array([[0, 1.0, 0], [0, -1.0, 0], [-1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]])
_FACE_V = np.array([[0, 0, 1.0], [0, 0, 1.0], [0, 0, 1.0], [0, 0, 1.0], [1.0, 0, 0]])


# ---------------------------------------------------------------------------------------------- config
def logit(p) -> np.ndarray:
    """log(p / (1 − p)), elementwise."""
    p = np.asarray(p, dtype=float)
    return np.log(p) - np.log1p(-p)


@dataclass(frozen=True)
class OccupancyConfig:
    """The sensor model of the occupancy grid (murali-xavtnet Eq. 10).

    Attributes
    ----------
    p_hit : float
        Probability of a hit, 0.7 (murali-xavtnet §II-D, "as in [43]", OctoMap's default).
    p_miss : float
        Probability of a miss, 0.4 (same source).
    prior : float
        Occupancy probability of an unobserved cell, 0.5 (no knowledge).
    clamp_min, clamp_max : float
        Clamping bounds of the cell probabilities, OctoMap's defaults 0.1192 and 0.971 (Hornung et
        al., "OctoMap", Autonomous Robots 2013, §III-C): a cell at a bound is *stable* and further
        agreeing measurements do not change it.
    occupied_above : float
        A cell counts as occupied for the predicted measurement when p > this (OctoMap: 0.5).
    """

    p_hit: float = 0.7
    p_miss: float = 0.4
    prior: float = 0.5
    clamp_min: float = 0.1192
    clamp_max: float = 0.971
    occupied_above: float = 0.5

    def __post_init__(self) -> None:
        for name in ("p_hit", "p_miss", "prior", "clamp_min", "clamp_max", "occupied_above"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not np.isfinite(v) or not 0.0 < v < 1.0:
                raise ValueError(f"{name} must be a probability in (0, 1); received {v!r}")
        if not self.p_hit > 0.5 > self.p_miss:
            raise ValueError(f"need p_hit > 0.5 > p_miss; received p_hit={self.p_hit}, p_miss={self.p_miss}")
        if not self.clamp_min <= self.prior <= self.clamp_max:
            raise ValueError(
                f"need clamp_min <= prior <= clamp_max; received {self.clamp_min}, {self.prior}, {self.clamp_max}")

    @property
    def l_hit(self) -> float:
        """log-odds increment of a hit, log(p_h / (1 − p_h)) (Eq. 10)."""
        return float(logit(self.p_hit))

    @property
    def l_miss(self) -> float:
        """log-odds increment of a miss, log(p_m / (1 − p_m)) (Eq. 10), negative."""
        return float(logit(self.p_miss))


@dataclass(frozen=True)
class TaxelLayout:
    """A planar taxel array: ``rows × cols`` taxels ``pitch`` apart (m), centred on the touch point.

    Defaults: 6 × 5 = 30 rays, the paper's taxel count (24 on the outer finger + 6 on the finger
    tip of the XELA-covered gripper, murali-xavtnet §III-A) laid out as one flat array; pitch 4.7 mm,
    the XELA uSkin taxel pitch (XELA Robotics uSkin datasheet) — the same array as
    ``tactile_lib.sim.touch.TaxelArrayConfig``. Rows run along the face's v axis (vertical on side
    faces), columns along u.
    """

    rows: int = 6
    cols: int = 5
    pitch: float = 0.0047

    def __post_init__(self) -> None:
        for name in ("rows", "cols"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"{name} must be a positive integer; received {v!r}")
        if not isinstance(self.pitch, (int, float)) or not np.isfinite(self.pitch) or self.pitch <= 0:
            raise ValueError(f"pitch must be a positive length in m; received {self.pitch!r}")

    @property
    def n_taxels(self) -> int:
        return int(self.rows * self.cols)

    def offsets(self) -> np.ndarray:
        """In-plane taxel positions (u, v) relative to the array centre, shape (rows·cols, 2), m."""
        u = (np.arange(self.cols) - (self.cols - 1) / 2.0) * self.pitch
        v = (np.arange(self.rows) - (self.rows - 1) / 2.0) * self.pitch
        vv, uu = np.meshgrid(v, u, indexing="ij")
        return np.stack([uu.ravel(), vv.ravel()], axis=1)


# ---------------------------------------------------------------------------------------------- grid
@dataclass(frozen=True)
class BoxGrid:
    """An axis-aligned box ``[lo, hi]`` (m) cut into ``shape = (nx, ny, nz)`` equal cells.

    Cell ``(i, j, k)`` spans ``lo + (i, j, k) · cell_size`` to ``lo + (i + 1, j + 1, k + 1) · cell_size``;
    flat indices are C order, ``(i · ny + j) · nz + k``. Build one from a resolution with
    :meth:`from_resolution`.

    Raises
    ------
    ValueError
        A degenerate box (``hi <= lo`` on any axis), non-finite corners or a shape that is not three
        positive integers.
    """

    lo: tuple
    hi: tuple
    shape: tuple

    def __post_init__(self) -> None:
        lo, hi = check_vector("lo", self.lo), check_vector("hi", self.hi)
        if np.any(hi - lo <= 0):
            raise ValueError(f"the bounding box is degenerate: need hi > lo on every axis; received lo={lo.tolist()}, "
                             f"hi={hi.tolist()}")
        shape = tuple(self.shape) if np.ndim(self.shape) == 1 else None
        if shape is None or len(shape) != 3 or any(isinstance(n, bool) or not isinstance(n, (int, np.integer))
                                                    or n < 1 for n in shape):
            raise ValueError(f"shape must be three positive integers; received {self.shape!r}")
        object.__setattr__(self, "lo", tuple(float(v) for v in lo))
        object.__setattr__(self, "hi", tuple(float(v) for v in hi))
        object.__setattr__(self, "shape", tuple(int(n) for n in shape))

    @classmethod
    def from_resolution(cls, lo, hi, resolution: float) -> BoxGrid:
        """The box cut into cells of about ``resolution`` m (at least one per axis; the box is kept exactly)."""
        lo, hi = check_vector("lo", lo), check_vector("hi", hi)
        if not isinstance(resolution, (int, float, np.floating)) or not np.isfinite(resolution) or resolution <= 0:
            raise ValueError(f"resolution must be a positive length in m; received {resolution!r}")
        if np.any(hi - lo <= 0):
            raise ValueError(f"the bounding box is degenerate: need hi > lo on every axis; received lo={lo.tolist()}, "
                             f"hi={hi.tolist()}")
        shape = tuple(int(max(1, np.ceil((h - l) / resolution - 1e-9))) for l, h in zip(lo, hi))
        return cls(tuple(lo), tuple(hi), shape)

    @property
    def lo_array(self) -> np.ndarray:
        return np.asarray(self.lo)

    @property
    def hi_array(self) -> np.ndarray:
        return np.asarray(self.hi)

    @property
    def cell_size(self) -> np.ndarray:
        """Edge lengths of one cell, shape (3,), m."""
        return (self.hi_array - self.lo_array) / np.asarray(self.shape)

    @property
    def n_cells(self) -> int:
        return int(np.prod(self.shape))

    def cell_centres(self) -> np.ndarray:
        """Centres of every cell, shape (nx, ny, nz, 3), m."""
        idx = np.stack(np.meshgrid(*[np.arange(n) for n in self.shape], indexing="ij"), axis=-1)
        return self.lo_array + (idx + 0.5) * self.cell_size

    def flat_index(self, ijk) -> np.ndarray:
        """Flat (C-order) indices of integer cell indices ``ijk`` of shape (n, 3)."""
        ijk = np.asarray(ijk)
        return np.ravel_multi_index(tuple(ijk.T), self.shape)

    def cells_of_points(self, points) -> np.ndarray:
        """Flat index of the cell holding each point (n, 3), m; −1 for points outside the box."""
        p = np.asarray(points, dtype=float).reshape(-1, 3)
        rel = (p - self.lo_array) / self.cell_size
        idx = np.floor(rel).astype(np.int64)
        n = np.asarray(self.shape)
        inside = np.all((idx >= 0) & (idx < n), axis=1)
        out = np.full(p.shape[0], -1, dtype=np.int64)
        if inside.any():
            out[inside] = np.ravel_multi_index(tuple(idx[inside].T), self.shape)
        return out


@dataclass(frozen=True)
class RayCells:
    """The cells each ray visits, in order, as dense arrays (one row per ray).

    Attributes
    ----------
    cells : ndarray of shape (n_rays, n_steps), int64
        Flat cell index of the ``s``-th cell along ray ``r``; −1 past the ray's last cell.
    t_enter, t_exit : ndarray of shape (n_rays, n_steps)
        Distances from the ray's origin (m) where it enters / leaves that cell, within
        ``[0, length]``; ``inf`` where ``cells`` is −1.
    """

    cells: np.ndarray
    t_enter: np.ndarray
    t_exit: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        return self.cells >= 0

    def cells_of(self, ray: int) -> np.ndarray:
        """The cells visited by one ray, in order."""
        row = self.cells[ray]
        return row[row >= 0]


def _check_rays(origins, directions, lengths):
    o = np.asarray(origins, dtype=float)
    if o.ndim != 2 or o.shape[1] != 3:
        raise ValueError(f"origins must have shape (n_rays, 3), m; received shape {o.shape}")
    d = np.asarray(directions, dtype=float)
    if d.shape == (3,):
        d = np.broadcast_to(d, o.shape)
    if d.shape != o.shape:
        raise ValueError(f"directions must have shape (3,) or {o.shape}; received shape {d.shape}")
    if not np.all(np.isfinite(o)):
        raise ValueError("origins must be finite; received NaN or inf")
    if not np.all(np.isfinite(d)):
        raise ValueError("directions must be finite; received NaN or inf")
    norm = np.linalg.norm(d, axis=1)
    if np.any(norm < 1e-12):
        raise ValueError(f"directions must be non-zero vectors; {int(np.sum(norm < 1e-12))} ray(s) have zero length")
    d = d / norm[:, None]
    L = np.asarray(lengths, dtype=float)
    L = np.broadcast_to(L, (o.shape[0],)) if L.ndim == 0 else L
    if L.shape != (o.shape[0],):
        raise ValueError(f"lengths must be a scalar or have shape ({o.shape[0]},), m; received shape {L.shape}")
    if not np.all(np.isfinite(L)):
        raise ValueError("lengths must be finite; received NaN or inf")
    if np.any(L <= 0):
        raise ValueError(f"rays must have positive length; received lengths down to {L.min():.4g} m")
    return o, d, L.astype(float)


def traverse_rays(grid: BoxGrid, origins, directions, lengths) -> RayCells:
    """The cells of ``grid`` crossed by each ray segment, by 3-D DDA (Amanatides & Woo 1987), vectorised.

    Parameters
    ----------
    grid : BoxGrid
    origins : ndarray of shape (n_rays, 3)
        Ray start points, m (inside or outside the box).
    directions : ndarray of shape (n_rays, 3) or (3,)
        Ray directions (normalised here; zero vectors are rejected).
    lengths : float or ndarray of shape (n_rays,)
        Segment lengths, m, > 0 (``d_ray`` of murali-xavtnet §II-D).

    Returns
    -------
    RayCells
        Visited cells in the order the ray crosses them. A cell counts when the segment runs through
        it for a positive length; a ray that misses the box has an empty row.

    Notes
    -----
    Each ray is clipped to the box (slab test), starts in the cell of its entry point and then steps
    across the cell wall it reaches first (``argmin`` of ``tMax``, advanced by ``tDelta`` on that axis),
    as in Amanatides & Woo. All rays take their ``s``-th step in the same numpy operation.
    """
    if not isinstance(grid, BoxGrid):
        raise TypeError(f"grid must be a BoxGrid; received {type(grid).__name__}")
    o, d, L = _check_rays(origins, directions, lengths)
    n = o.shape[0]
    lo, hi, cs = grid.lo_array, grid.hi_array, grid.cell_size
    dims = np.asarray(grid.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(d != 0, 1.0 / d, np.inf)
        ta = (lo - o) * inv
        tb = (hi - o) * inv
    # axes with d = 0: inside the slab -> (-inf, inf), outside -> empty
    par = d == 0
    inside_slab = (o >= lo) & (o <= hi)
    tmin_ax = np.where(par, np.where(inside_slab, -np.inf, np.inf), np.minimum(ta, tb))
    tmax_ax = np.where(par, np.where(inside_slab, np.inf, -np.inf), np.maximum(ta, tb))
    t0 = np.maximum(tmin_ax.max(axis=1), 0.0)
    t1 = np.minimum(tmax_ax.min(axis=1), L)
    active = t1 > t0
    max_steps = int(dims.sum())
    rows = np.flatnonzero(active)
    if rows.size == 0:
        empty = np.empty((n, 0))
        return RayCells(np.empty((n, 0), dtype=np.int64), empty, empty.copy())
    o, d, inv, t0, t1 = o[rows], d[rows], inv[rows], t0[rows], t1[rows]
    # entry cell: the cell holding the point a little after entry (robust on walls and edges)
    p = o + (t0 + 1e-9 * (t1 - t0))[:, None] * d
    idx = np.clip(np.floor((p - lo) / cs).astype(np.int64), 0, dims - 1)
    step = np.sign(d).astype(np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        nxt = lo + (idx + (step > 0)) * cs
        t_max = np.where(step != 0, (nxt - o) * inv, np.inf)
        t_delta = np.where(step != 0, cs * np.abs(inv), np.inf)
    # structure of arrays: one 1-D array per axis, so every step is a few elementwise operations
    ix, iy, iz = (idx[:, a].copy() for a in range(3))
    sx, sy, sz = (step[:, a] for a in range(3))
    tmx, tmy, tmz = (t_max[:, a].copy() for a in range(3))
    dtx, dty, dtz = (t_delta[:, a] for a in range(3))
    nx, ny, nz = (int(v) for v in dims)
    flat = (ix * ny + iy) * nz + iz
    inc_x, inc_y, inc_z = sx * (ny * nz), sy * nz, sz
    t_cur = t0.copy()
    live = np.ones(rows.size, dtype=bool)
    col_c, col_in, col_out = [], [], []
    for _ in range(max_steps):
        if not live.any():
            break
        x_first = (tmx <= tmy) & (tmx <= tmz)
        y_first = ~x_first & (tmy <= tmz)
        z_first = ~(x_first | y_first)
        t_next = np.minimum(np.minimum(np.minimum(tmx, tmy), tmz), t1)
        col_c.append(np.where(live, flat, -1))
        col_in.append(np.where(live, t_cur, np.inf))
        col_out.append(np.where(live, t_next, np.inf))
        # step across the wall reached first (Amanatides & Woo: the axis of the smallest tMax)
        flat += np.where(x_first, inc_x, np.where(y_first, inc_y, inc_z))
        ix += sx * x_first
        iy += sy * y_first
        iz += sz * z_first
        tmx = np.where(x_first, tmx + dtx, tmx)
        tmy = np.where(y_first, tmy + dty, tmy)
        tmz = np.where(z_first, tmz + dtz, tmz)
        t_cur = t_next
        live &= (t_next < t1) & (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny) & (iz >= 0) & (iz < nz)
    cells, t_in, t_out = (np.stack(col, axis=1) for col in (col_c, col_in, col_out))
    if rows.size != n:
        full = (np.full((n, cells.shape[1]), -1, dtype=np.int64), np.full((n, cells.shape[1]), np.inf),
                np.full((n, cells.shape[1]), np.inf))
        full[0][rows], full[1][rows], full[2][rows] = cells, t_in, t_out
        cells, t_in, t_out = full
    # drop zero-length visits (a ray grazing a cell edge to within rounding)
    valid = cells >= 0
    with np.errstate(invalid="ignore"):
        zero = valid & (t_out - t_in <= 1e-12 * max(1.0, float(L.max())))
    if zero.any():
        cells, t_in, t_out = _compact_rows(cells, t_in, t_out, valid & ~zero)
    return RayCells(cells, t_in, t_out)


def _compact_rows(cells, t_in, t_out, keep):
    """Move the kept entries of each row to its front (stable), padding with −1 / inf."""
    order = np.argsort(~keep, axis=1, kind="stable")
    cells = np.take_along_axis(np.where(keep, cells, -1), order, axis=1)
    t_in = np.take_along_axis(np.where(keep, t_in, np.inf), order, axis=1)
    t_out = np.take_along_axis(np.where(keep, t_out, np.inf), order, axis=1)
    w = int(keep.sum(axis=1).max(initial=0))
    return cells[:, :w], t_in[:, :w], t_out[:, :w]


def traverse_rays_naive(grid: BoxGrid, origin, direction, length: float) -> list[tuple[int, float, float]]:
    """One ray, cell by cell in a Python loop (the reference for tests and the benchmark).

    Returns
    -------
    list of (flat cell index, t_enter, t_exit)
    """
    o, d, L = _check_rays(np.asarray(origin, dtype=float)[None], np.asarray(direction, dtype=float)[None], length)
    o, d, L = o[0], d[0], float(L[0])
    lo, hi, cs = grid.lo_array, grid.hi_array, grid.cell_size
    dims = grid.shape
    t0, t1 = 0.0, L
    for a in range(3):
        if d[a] == 0:
            if not lo[a] <= o[a] <= hi[a]:
                return []
            continue
        ta, tb = (lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]
        t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
    if not t1 > t0:
        return []
    tm = t0 + 1e-9 * (t1 - t0)
    p = o + tm * d
    idx = [min(max(int(np.floor((p[a] - lo[a]) / cs[a])), 0), dims[a] - 1) for a in range(3)]
    step = [int(np.sign(d[a])) for a in range(3)]
    t_max = [((lo[a] + (idx[a] + (step[a] > 0)) * cs[a]) - o[a]) / d[a] if step[a] else np.inf for a in range(3)]
    t_delta = [cs[a] / abs(d[a]) if step[a] else np.inf for a in range(3)]
    out = []
    t = t0
    while True:
        a = int(np.argmin(t_max))
        t_next = min(t_max[a], t1)
        if t_next - t > 1e-12 * max(1.0, L):
            out.append(((idx[0] * dims[1] + idx[1]) * dims[2] + idx[2], t, t_next))
        if t_next >= t1:
            break
        idx[a] += step[a]
        t_max[a] += t_delta[a]
        t = t_next
        if not 0 <= idx[a] < dims[a]:
            break
    return out


# ---------------------------------------------------------------------------------------------- entropy
def cell_entropy(p) -> np.ndarray:
    """Shannon entropy of Bernoulli cells in bits, −p log₂ p − (1 − p) log₂(1 − p) (Eq. 9 per cell)."""
    p = np.asarray(p, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = -(p * np.log2(p) + (1 - p) * np.log2(1 - p))
    return np.where((p <= 0) | (p >= 1), 0.0, h)


def _entropy_of_logodds(l) -> np.ndarray:
    return cell_entropy(1.0 / (1.0 + np.exp(-np.asarray(l, dtype=float))))


class TouchOccupancyGrid:
    """Occupancy grid over an object's bounding box in log-odds (murali-xavtnet §II-D, Eq. 9–10).

    Parameters
    ----------
    grid : BoxGrid
        The box and its cells.
    config : OccupancyConfig, optional
        p_h, p_m, prior and clamping bounds (paper / OctoMap defaults).

    Attributes
    ----------
    log_odds : ndarray of shape (nx, ny, nz)
        ``l(c) = log p(c) / (1 − p(c))`` of every cell, clamped to the config's bounds.
    n_touches : int
        Number of touches integrated.
    """

    def __init__(self, grid: BoxGrid, config: OccupancyConfig | None = None) -> None:
        if not isinstance(grid, BoxGrid):
            raise TypeError(f"grid must be a BoxGrid; received {type(grid).__name__}")
        config = OccupancyConfig() if config is None else config
        if not isinstance(config, OccupancyConfig):
            raise TypeError(f"config must be an OccupancyConfig; received {type(config).__name__}")
        self.grid = grid
        self.config = config
        self._l_min = float(logit(config.clamp_min))
        self._l_max = float(logit(config.clamp_max))
        self._l_occ = float(logit(config.occupied_above))
        self.reset()

    def reset(self) -> None:
        """Every cell back to the prior."""
        self.log_odds = np.full(self.grid.shape, float(logit(self.config.prior)))
        self.n_touches = 0

    def copy(self) -> TouchOccupancyGrid:
        g = TouchOccupancyGrid(self.grid, self.config)
        g.log_odds = self.log_odds.copy()
        g.n_touches = self.n_touches
        return g

    # -------------------------------------------------------------- views
    @property
    def probabilities(self) -> np.ndarray:
        """Occupancy probabilities p(c) of every cell, shape (nx, ny, nz)."""
        return 1.0 / (1.0 + np.exp(-self.log_odds))

    def cell_entropies(self) -> np.ndarray:
        """Entropy of every cell in bits, shape (nx, ny, nz)."""
        return _entropy_of_logodds(self.log_odds)

    def entropy(self) -> float:
        """Grid entropy H(OG) = Σ_c H(c) in bits (murali-xavtnet Eq. 9, cells independent)."""
        return float(self.cell_entropies().sum())

    def occupied(self) -> np.ndarray:
        """Cells the grid calls occupied (p > ``occupied_above``), bool of shape (nx, ny, nz)."""
        return self.log_odds > self._l_occ

    def clamp(self, l) -> np.ndarray:
        """Log-odds clamped to the stable bounds."""
        return np.clip(l, self._l_min, self._l_max)

    def entropy_drops(self) -> tuple[np.ndarray, np.ndarray]:
        """Per-cell entropy decrease (bits) of one hit and of one miss, flat arrays of shape (n_cells,).

        ``H(l) − H(clamp(l + l_hit))`` and ``H(l) − H(clamp(l + l_miss))`` (Eq. 10 then Eq. 11 per cell).
        """
        l = self.log_odds.ravel()
        h = _entropy_of_logodds(l)
        return (h - _entropy_of_logodds(self.clamp(l + self.config.l_hit)),
                h - _entropy_of_logodds(self.clamp(l + self.config.l_miss)))

    # -------------------------------------------------------------- updates
    def update_cells(self, hit_cells, miss_cells) -> None:
        """One measurement: each listed cell once, a hit where it is in both lists (Eq. 10).

        Parameters
        ----------
        hit_cells, miss_cells : array of int
            Flat cell indices (duplicates are counted once).
        """
        hits = np.unique(np.asarray(hit_cells, dtype=np.int64).ravel())
        misses = np.unique(np.asarray(miss_cells, dtype=np.int64).ravel())
        for name, c in (("hit_cells", hits), ("miss_cells", misses)):
            if c.size and (c.min() < 0 or c.max() >= self.grid.n_cells):
                raise ValueError(f"{name} must be flat indices in [0, {self.grid.n_cells}); received {c.min()}..{c.max()}")
        misses = np.setdiff1d(misses, hits, assume_unique=True)
        l = self.log_odds.reshape(-1)
        l[hits] = self.clamp(l[hits] + self.config.l_hit)
        l[misses] = self.clamp(l[misses] + self.config.l_miss)

    def touch_updates(self, origins, direction, distances, hit) -> tuple[np.ndarray, np.ndarray]:
        """The cells a real touch marks hit and miss (flat indices), without changing the grid.

        Parameters
        ----------
        origins : ndarray of shape (k, 3)
            Taxel positions at the start of the approach, m.
        direction : ndarray of shape (3,) or (k, 3)
            Approach direction (normalised here).
        distances : ndarray of shape (k,)
            How far each taxel travelled, m (≥ 0): to its contact for a taxel in contact, to where
            the guarded motion stopped otherwise.
        hit : ndarray of shape (k,), bool
            Whether the taxel made contact.

        Returns
        -------
        hit_cells, miss_cells : ndarray of int
            The cell holding each contact point (nudged 1 µm into the object so a contact on a cell
            wall falls on the object side), and every cell the taxels swept through before it.
        """
        o = np.asarray(origins, dtype=float)
        if o.ndim != 2 or o.shape[1] != 3:
            raise ValueError(f"origins must have shape (k, 3), m; received shape {o.shape}")
        dist = np.asarray(distances, dtype=float)
        h = np.asarray(hit)
        if dist.shape != (o.shape[0],) or h.shape != (o.shape[0],):
            raise ValueError(f"distances and hit must have shape ({o.shape[0]},); received {dist.shape} and {h.shape}")
        if h.dtype != bool:
            raise TypeError(f"hit must be a boolean array; received dtype {h.dtype}")
        if not np.all(np.isfinite(dist)) or np.any(dist < 0):
            raise ValueError("distances must be finite and non-negative (m); received NaN, inf or a negative value")
        d = np.asarray(direction, dtype=float)
        d = np.broadcast_to(d, o.shape) if d.shape == (3,) else d
        if d.shape != o.shape or not np.all(np.isfinite(d)):
            raise ValueError(f"direction must be a finite (3,) or ({o.shape[0]}, 3) array; received shape {d.shape}")
        nrm = np.linalg.norm(d, axis=1)
        if np.any(nrm < 1e-12):
            raise ValueError("direction must be a non-zero vector")
        d = d / nrm[:, None]
        nudge = 1e-6
        hit_pts = o[h] + (dist[h] + nudge)[:, None] * d[h]
        hit_cells = self.grid.cells_of_points(hit_pts)
        hit_cells = hit_cells[hit_cells >= 0]
        moved = dist > 0
        misses = np.empty(0, dtype=np.int64)
        if moved.any():
            rc = traverse_rays(self.grid, o[moved], d[moved], dist[moved])
            keep = rc.valid & (rc.t_enter < dist[moved][:, None] - 1e-12)
            misses = rc.cells[keep]
        return hit_cells, np.setdiff1d(misses, hit_cells)

    def integrate_touch(self, origins, direction, distances, hit) -> float:
        """Update the grid with one real touch (see :meth:`touch_updates`); returns the entropy drop (bits)."""
        before = self.entropy()
        self.update_cells(*self.touch_updates(origins, direction, distances, hit))
        self.n_touches += 1
        return before - self.entropy()


# ---------------------------------------------------------------------------------------------- candidates
@dataclass(frozen=True)
class TouchCandidates:
    """Touch poses on the faces of a bounding box.

    Attributes
    ----------
    centres : ndarray of shape (n, 3)
        Touch points on the box faces, m.
    faces : ndarray of shape (n,), int
        Face ids, indices into :data:`FACE_NAMES` (never the bottom).
    normals : ndarray of shape (n, 3)
        Outward face normals; the sensor approaches along ``−normal``.
    u, v : ndarray of shape (n, 3)
        In-plane axes of the taxel array on that face.
    """

    centres: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    u: np.ndarray
    v: np.ndarray

    def __len__(self) -> int:
        return int(self.centres.shape[0])

    def subset(self, index) -> TouchCandidates:
        index = np.atleast_1d(np.asarray(index))
        return TouchCandidates(self.centres[index], self.faces[index], self.normals[index], self.u[index], self.v[index])

    @property
    def directions(self) -> np.ndarray:
        """Approach directions (inward), shape (n, 3)."""
        return -self.normals


def _candidates(centres, faces) -> TouchCandidates:
    faces = np.asarray(faces, dtype=np.int64)
    return TouchCandidates(np.asarray(centres, dtype=float), faces, _FACE_NORMALS[faces], _FACE_U[faces],
                           _FACE_V[faces])


def _face_geometry(lo, hi):
    """Per face: the fixed coordinate axis and value, and the two in-plane axes' index."""
    ext = hi - lo
    axes = [(0, hi[0]), (0, lo[0]), (1, hi[1]), (1, lo[1]), (2, hi[2])]
    areas = np.array([ext[1] * ext[2], ext[1] * ext[2], ext[0] * ext[2], ext[0] * ext[2], ext[0] * ext[1]])
    return axes, areas


def sample_touch_candidates(lo, hi, n: int, *, rng=None, margin: float = 0.0) -> TouchCandidates:
    """Monte-Carlo touch points on every face of the box except the bottom (murali-xavtnet §II-D).

    Faces are drawn with probability proportional to their area and points uniformly on the face, so
    the points are uniform over the five faces.

    Parameters
    ----------
    lo, hi : array of shape (3,)
        Box corners, m; ``hi > lo``.
    n : int
        Number of candidates ``N_nbt`` (≥ 1).
    rng : seed or Generator
    margin : float
        Keep touch points this far (m) from the face edges (clipped to half the face).

    Returns
    -------
    TouchCandidates
    """
    lo, hi = check_vector("lo", lo), check_vector("hi", hi)
    if np.any(hi - lo <= 0):
        raise ValueError(f"the bounding box is degenerate: need hi > lo on every axis; received lo={lo.tolist()}, "
                         f"hi={hi.tolist()}")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer; received {n!r}")
    if not np.isfinite(margin) or margin < 0:
        raise ValueError(f"margin must be a non-negative length in m; received {margin!r}")
    g = check_rng(rng)
    axes, areas = _face_geometry(lo, hi)
    faces = g.choice(5, size=int(n), p=areas / areas.sum())
    m = np.minimum(margin, 0.5 * (hi - lo))
    pts = g.uniform(lo + m, hi - m, size=(int(n), 3))
    for f, (a, val) in enumerate(axes):
        pts[faces == f, a] = val
    return _candidates(pts, faces)


def uniform_touch_candidates(lo, hi, *, tile=(0.04, 0.03), robot_base=(-1.0, 0.0, 0.0)) -> TouchCandidates:
    """The paper's uniform strategy: the faces cut into 4 cm × 3 cm tiles, touched at the tile centres
    one after the other from the edge closest to the robot base (murali-xavtnet §III-B).

    Parameters
    ----------
    lo, hi : array of shape (3,)
        Box corners, m.
    tile : (float, float)
        Tile size along the face's u and v axes, m (4 cm × 3 cm, the size of the sensor array).
    robot_base : array of shape (3,)
        Where the robot stands, m. Faces are visited nearest first (by face centre), and on each
        face the tiles in rows (along u) starting from the tile nearest the base, row by row away
        from it.

    Returns
    -------
    TouchCandidates
        In visiting order; bottom face excluded.
    """
    lo, hi = check_vector("lo", lo), check_vector("hi", hi)
    if np.any(hi - lo <= 0):
        raise ValueError(f"the bounding box is degenerate: need hi > lo on every axis; received lo={lo.tolist()}, "
                         f"hi={hi.tolist()}")
    tile = np.asarray(tile, dtype=float)
    if tile.shape != (2,) or not np.all(np.isfinite(tile)) or np.any(tile <= 0):
        raise ValueError(f"tile must be two positive lengths (m); received {tile.tolist()}")
    base = check_vector("robot_base", robot_base)
    axes, _ = _face_geometry(lo, hi)
    centre = 0.5 * (lo + hi)
    face_centres = []
    for f, (a, val) in enumerate(axes):
        c = centre.copy()
        c[a] = val
        face_centres.append(c)
    order = np.argsort([np.linalg.norm(c - base) for c in face_centres], kind="stable")
    pts, faces = [], []
    for f in order:
        a, val = axes[f]
        u, v = _FACE_U[f], _FACE_V[f]
        au, av = int(np.argmax(np.abs(u))), int(np.argmax(np.abs(v)))
        nu = max(1, int(np.ceil((hi[au] - lo[au]) / tile[0] - 1e-9)))
        nv = max(1, int(np.ceil((hi[av] - lo[av]) / tile[1] - 1e-9)))
        cu = lo[au] + (np.arange(nu) + 0.5) * (hi[au] - lo[au]) / nu
        cv = lo[av] + (np.arange(nv) + 0.5) * (hi[av] - lo[av]) / nv
        # start from the tile nearest the base; rows along u, moving away from the base along v
        cu = cu if abs(cu[0] - base[au]) <= abs(cu[-1] - base[au]) else cu[::-1]
        cv = cv if abs(cv[0] - base[av]) <= abs(cv[-1] - base[av]) else cv[::-1]
        for row, y in enumerate(cv):
            for x in (cu if row % 2 == 0 else cu[::-1]):      # boustrophedon: no jump back along a row
                p = centre.copy()
                p[a], p[au], p[av] = val, x, y
                pts.append(p)
                faces.append(f)
    return _candidates(np.array(pts), np.array(faces))


def taxel_rays(candidates: TouchCandidates, layout: TaxelLayout | None = None, *, standoff: float = 0.02):
    """One ray per taxel for every candidate: the sensor starts ``standoff`` outside the face and moves inward.

    Parameters
    ----------
    candidates : TouchCandidates
    layout : TaxelLayout, optional
    standoff : float
        Start of the guarded approach, m outside the face (> 0).

    Returns
    -------
    origins : ndarray of shape (n, k, 3)
        Taxel positions at the start of the approach, m.
    directions : ndarray of shape (n, 3)
        Approach directions (unit, inward).
    """
    if not isinstance(candidates, TouchCandidates):
        raise TypeError(f"candidates must be TouchCandidates; received {type(candidates).__name__}")
    layout = TaxelLayout() if layout is None else layout
    if not np.isfinite(standoff) or standoff <= 0:
        raise ValueError(f"standoff must be a positive length in m; received {standoff!r}")
    c = np.asarray(candidates.centres, dtype=float)
    if c.ndim != 2 or c.shape[1] != 3 or not np.all(np.isfinite(c)):
        raise ValueError(f"candidate centres must be a finite (n, 3) array; received shape {c.shape}"
                         + ("" if np.all(np.isfinite(c)) else " with NaN or inf"))
    off = layout.offsets()
    start = c + standoff * candidates.normals
    origins = (start[:, None, :] + off[None, :, 0:1] * candidates.u[:, None, :]
               + off[None, :, 1:2] * candidates.v[:, None, :])
    return origins, candidates.directions.copy()


# ---------------------------------------------------------------------------------------------- information gain
def _check_candidate_rays(origins, directions, ray_length):
    o = np.asarray(origins, dtype=float)
    if o.ndim != 3 or o.shape[2] != 3 or o.shape[0] < 1 or o.shape[1] < 1:
        raise ValueError(f"origins must have shape (n_candidates, n_taxels, 3), m; received shape {o.shape}")
    if not np.all(np.isfinite(o)):
        raise ValueError("origins must be finite; a candidate pose contains NaN or inf")
    c = o.shape[0]
    d = np.asarray(directions, dtype=float)
    if d.shape == (c, 3):
        d = np.broadcast_to(d[:, None, :], o.shape)
    if d.shape != o.shape:
        raise ValueError(f"directions must have shape ({c}, 3) or {o.shape}; received shape {d.shape}")
    L = np.asarray(ray_length, dtype=float)
    L = np.broadcast_to(L, (c,)) if L.ndim == 0 else L
    if L.shape != (c,):
        raise ValueError(f"ray_length must be a scalar or have shape ({c},), m; received shape {L.shape}")
    return o, d, L


def _predicted_updates(grid: TouchOccupancyGrid, origins, directions, ray_length, contact_tolerance):
    """Dense predicted measurement: cells (c, k·S), and whether each entry is a hit / a miss."""
    o, d, L = _check_candidate_rays(origins, directions, ray_length)
    c, k = o.shape[:2]
    rc = traverse_rays(grid.grid, o.reshape(-1, 3), d.reshape(-1, 3), np.repeat(L, k))
    cells, t_in = rc.cells, rc.t_enter
    S = cells.shape[1]
    valid = cells >= 0
    occ_flat = grid.occupied().ravel()
    occ = valid & occ_flat[np.where(valid, cells, 0)]
    has = occ.any(axis=1) if S else np.zeros(c * k, bool)
    first = occ.argmax(axis=1) if S else np.zeros(c * k, np.int64)
    t_hit = np.where(has, t_in[np.arange(c * k), first] if S else np.inf, np.inf)
    d_stop = np.minimum(t_hit.reshape(c, k).min(axis=1), L)            # (c,) the rigid sensor stops
    d_stop_ray = np.repeat(d_stop, k)
    in_contact = has & (t_hit <= d_stop_ray + contact_tolerance)
    s_idx = np.arange(S)[None, :]
    is_hit = in_contact[:, None] & (s_idx == first[:, None])
    before = np.where(in_contact[:, None], s_idx < first[:, None], t_in < d_stop_ray[:, None])
    is_miss = valid & before & ~is_hit
    return cells, is_hit, is_miss, (c, k, S), d_stop, in_contact.reshape(c, k)


def expected_information_gain(grid: TouchOccupancyGrid, origins, directions, ray_length, *,
                              contact_tolerance: float = 0.002) -> np.ndarray:
    """Expected information gain of every candidate touch, E[I] = H(p(c)) − H(p(c | a, ẑ)) (murali-xavtnet Eq. 11).

    Parameters
    ----------
    grid : TouchOccupancyGrid
        The current grid (not changed).
    origins : ndarray of shape (n_candidates, n_taxels, 3)
        Taxel ray origins, m (:func:`taxel_rays`).
    directions : ndarray of shape (n_candidates, 3) or (n_candidates, n_taxels, 3)
        Approach directions.
    ray_length : float or ndarray of shape (n_candidates,)
        ``d_ray``, m.
    contact_tolerance : float
        A taxel whose predicted contact lies within this distance (m) beyond the sensor's stop is
        predicted in contact (2 mm: the depth the skin is pressed in before a guarded motion stops,
        an assumption of this implementation).

    Returns
    -------
    ndarray of shape (n_candidates,)
        Expected entropy decrease of the grid in bits, ≥ 0 (the predicted measurement of the module
        docstring; each cell counted once per touch, a hit over a miss).
    """
    if not isinstance(grid, TouchOccupancyGrid):
        raise TypeError(f"grid must be a TouchOccupancyGrid; received {type(grid).__name__}")
    if not np.isfinite(contact_tolerance) or contact_tolerance < 0:
        raise ValueError(f"contact_tolerance must be a non-negative length in m; received {contact_tolerance!r}")
    cells, is_hit, is_miss, (c, k, S), _, _ = _predicted_updates(grid, origins, directions, ray_length,
                                                                 contact_tolerance)
    if S == 0:
        return np.zeros(c)
    dh_hit, dh_miss = grid.entropy_drops()
    n = grid.grid.n_cells
    itype = np.int32 if 2 * n + 2 < 2**31 else np.int64
    sentinel = itype(2 * n + 2)
    # key = 2·cell + (miss); sorting puts a cell's hit before its misses, so the group's first entry decides
    c2 = (2 * cells).astype(itype)
    key = np.where(is_hit, c2, np.where(is_miss, c2 + 1, sentinel)).reshape(c, k * S)
    key.sort(axis=1)
    cell_of = key >> 1
    first = np.ones_like(key, dtype=bool)
    first[:, 1:] = cell_of[:, 1:] != cell_of[:, :-1]
    first &= key != sentinel
    safe = np.where(first, cell_of, 0)
    gain = np.where(key & 1, dh_miss[safe], dh_hit[safe])
    return np.where(first, gain, 0.0).sum(axis=1)


def expected_information_gain_naive(grid: TouchOccupancyGrid, origins, directions, ray_length, *,
                                    contact_tolerance: float = 0.002) -> np.ndarray:
    """Same as :func:`expected_information_gain`, one candidate and one ray at a time in Python loops
    (the naive reference of the benchmark and the oracle of the tests)."""
    o, d, L = _check_candidate_rays(origins, directions, ray_length)
    occ = grid.occupied().ravel()
    l = grid.log_odds.ravel()
    cfg = grid.config
    out = np.zeros(o.shape[0])
    for ci in range(o.shape[0]):
        walks = [traverse_rays_naive(grid.grid, o[ci, r], d[ci, r], float(L[ci])) for r in range(o.shape[1])]
        t_hits = []
        for walk in walks:
            th = np.inf
            for cell, t_in, _ in walk:
                if occ[cell]:
                    th = t_in
                    break
            t_hits.append(th)
        d_stop = min(min(t_hits), float(L[ci]))
        hits, misses = set(), set()
        for walk, th in zip(walks, t_hits):
            contact = th <= d_stop + contact_tolerance
            for cell, t_in, _ in walk:
                if contact:
                    if occ[cell]:
                        hits.add(cell)
                        break
                    misses.add(cell)
                else:
                    if t_in >= d_stop:
                        break
                    misses.add(cell)
        misses -= hits
        gain = 0.0
        for cell in hits:
            gain += float(_entropy_of_logodds(l[cell]) - _entropy_of_logodds(grid.clamp(l[cell] + cfg.l_hit)))
        for cell in misses:
            gain += float(_entropy_of_logodds(l[cell]) - _entropy_of_logodds(grid.clamp(l[cell] + cfg.l_miss)))
        out[ci] = gain
    return out


def select_next_best_touch(gains) -> int:
    """The next best touch, a* = argmax_a E[I(a)] (murali-xavtnet Eq. 12); the first of equal maxima."""
    g = np.asarray(gains, dtype=float)
    if g.ndim != 1 or g.size == 0:
        raise ValueError(f"gains must be a non-empty 1-D array; received shape {g.shape}")
    if not np.all(np.isfinite(g)):
        raise ValueError("gains must be finite; received NaN or inf")
    return int(np.argmax(g))


# ---------------------------------------------------------------------------------------------- planners
@dataclass(frozen=True)
class TouchPlan:
    """One planning step: the candidates considered, their expected gains and the chosen touch.

    Attributes
    ----------
    candidates : TouchCandidates
    gains : ndarray of shape (n,)
        Expected information gain of each candidate (bits; NaN where the strategy does not compute it).
    index : int
        The chosen candidate.
    origins : ndarray of shape (k, 3)
        The chosen touch's taxel ray origins, m.
    direction : ndarray of shape (3,)
        Its approach direction.
    ray_length : float
        d_ray of the chosen touch, m.
    """

    candidates: TouchCandidates
    gains: np.ndarray
    index: int
    origins: np.ndarray
    direction: np.ndarray
    ray_length: float

    @property
    def centre(self) -> np.ndarray:
        return self.candidates.centres[self.index]

    @property
    def face(self) -> str:
        return FACE_NAMES[int(self.candidates.faces[self.index])]

    @property
    def start(self) -> np.ndarray:
        """Sensor centre at the start of the approach, m."""
        return self.origins.mean(axis=0)


@dataclass(frozen=True)
class _PlannerBase:
    layout: TaxelLayout = field(default_factory=TaxelLayout)
    standoff: float = 0.02
    contact_tolerance: float = 0.002

    def ray_lengths(self, lo, hi, candidates: TouchCandidates) -> np.ndarray:
        """d_ray per candidate: standoff plus the box's depth along the approach, m (crosses the whole box)."""
        ext = np.asarray(hi, dtype=float) - np.asarray(lo, dtype=float)
        depth = np.abs(candidates.normals) @ ext
        return self.standoff + depth

    def _plan(self, grid, candidates, index, gains, rays=None) -> TouchPlan:
        origins, dirs = taxel_rays(candidates, self.layout, standoff=self.standoff) if rays is None else rays
        L = self.ray_lengths(grid.grid.lo, grid.grid.hi, candidates)
        return TouchPlan(candidates, gains, int(index), origins[index], dirs[index], float(L[index]))


@dataclass(frozen=True)
class NextBestTouchPlanner(_PlannerBase):
    """The active strategy: sample ``n_candidates`` touches, score each by Eq. 11, take the argmax (Eq. 12).

    Parameters
    ----------
    n_candidates : int
        Monte-Carlo candidates per step, N_nbt (200; the paper does not state its value).
    layout : TaxelLayout
    standoff : float
        Start of each approach outside the face, m.
    contact_tolerance : float
        See :func:`expected_information_gain`, m.
    """

    n_candidates: int = 200

    def plan(self, grid: TouchOccupancyGrid, *, rng=None) -> TouchPlan:
        """Candidates, their expected gains and the next best touch for the current grid."""
        g = check_rng(rng)
        cand = sample_touch_candidates(grid.grid.lo, grid.grid.hi, self.n_candidates, rng=g)
        origins, dirs = taxel_rays(cand, self.layout, standoff=self.standoff)
        gains = expected_information_gain(grid, origins, dirs, self.ray_lengths(grid.grid.lo, grid.grid.hi, cand),
                                          contact_tolerance=self.contact_tolerance)
        return self._plan(grid, cand, select_next_best_touch(gains), gains, rays=(origins, dirs))


@dataclass(frozen=True)
class RandomTouchPlanner(_PlannerBase):
    """The random baseline: the same Monte-Carlo candidates, one picked uniformly at random (§III-B)."""

    n_candidates: int = 200

    def plan(self, grid: TouchOccupancyGrid, *, rng=None) -> TouchPlan:
        g = check_rng(rng)
        cand = sample_touch_candidates(grid.grid.lo, grid.grid.hi, self.n_candidates, rng=g)
        return self._plan(grid, cand, int(g.integers(len(cand))), np.full(len(cand), np.nan))


@dataclass(frozen=True)
class UniformTouchPlanner(_PlannerBase):
    """The uniform baseline: the fixed 4 cm × 3 cm tile sequence of :func:`uniform_touch_candidates`,
    touch ``t`` taking tile ``t`` (wrapping around when the tiles run out)."""

    tile: tuple = (0.04, 0.03)
    robot_base: tuple = (-1.0, 0.0, 0.0)

    def sequence(self, lo, hi) -> TouchCandidates:
        return uniform_touch_candidates(lo, hi, tile=self.tile, robot_base=self.robot_base)

    def plan(self, grid: TouchOccupancyGrid, *, touch_index: int = 0, rng=None) -> TouchPlan:
        if isinstance(touch_index, bool) or not isinstance(touch_index, (int, np.integer)) or touch_index < 0:
            raise ValueError(f"touch_index must be a non-negative integer; received {touch_index!r}")
        cand = self.sequence(grid.grid.lo, grid.grid.hi)
        return self._plan(grid, cand, int(touch_index) % len(cand), np.full(len(cand), np.nan))
