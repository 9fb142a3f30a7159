"""Plots for chapter 02 (active pre-touch): entropy curves, exploration maps, the merge study.

Every helper returns a matplotlib Figure and never calls ``plt.show()``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["plot_entropy_curves", "plot_exploration", "plot_explorations", "plot_merge_study",
           "pretouch_blueprint", "log_exploration",
           "STRATEGY_COLOURS"]

STRATEGY_COLOURS = {"active": "tab:red", "uniform": "tab:blue", "random": "tab:green"}


def _figure(figsize):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def plot_entropy_curves(frame, *, ax=None):
    """Normalised grid entropy vs moves, mean ± one standard deviation over repetitions (Fig. 6e analogue).

    Parameters
    ----------
    frame : pandas.DataFrame
        Columns ``strategy``, ``move``, ``entropy`` (and ``repetition``), as returned by
        :func:`tactile_lib.experiments.pretouch.pretouch_repetition` through ``run_repetitions``.
    """
    for col in ("strategy", "move", "entropy"):
        if col not in frame.columns:
            raise ValueError(f"frame must have a {col!r} column; it has {list(frame.columns)}")
    fig = _figure((6.4, 4.0)) if ax is None else ax.figure
    ax = ax if ax is not None else fig.add_subplot()
    for s, grp in frame.groupby("strategy", sort=False):
        st = grp.groupby("move")["entropy"].agg(["mean", "std"]).fillna(0.0)
        c = STRATEGY_COLOURS.get(s)
        ax.plot(st.index, st["mean"], color=c, label=s)
        ax.fill_between(st.index, st["mean"] - st["std"], st["mean"] + st["std"], color=c, alpha=0.2)
    ax.set_xlabel("end-effector moves")
    ax.set_ylabel("normalised grid entropy (bits per cell)")
    ax.set_title("Workspace uncertainty during exploration (mean ± 1 s.d.)")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def _draw_box(ax, box, **kw):
    from matplotlib.patches import Polygon

    from ..pretouch.clustering import box_corners_xy

    ax.add_patch(Polygon(box_corners_xy(box), closed=True, fill=False, **kw))


def plot_exploration(probabilities, trajectory, detected, truth, config, *, ax=None, title: str = ""):
    """Top view after exploring (Fig. 6b–d analogue): max-over-height occupancy, the end effector's
    path, detected boxes (red) and ground truth (green dashed).

    Parameters
    ----------
    probabilities : ndarray of shape config.grid_shape
    trajectory : ndarray of shape (n, 2 or 3), m
    detected, truth : lists of :class:`tactile_lib.pretouch.Box`
    config : PretouchConfig
    """
    p = np.asarray(probabilities, dtype=float)
    if p.shape != tuple(config.grid_shape):
        raise ValueError(f"probabilities must have shape {tuple(config.grid_shape)}; received {p.shape}")
    fig = _figure((6.4, 4.2)) if ax is None else ax.figure
    ax = ax if ax is not None else fig.add_subplot()
    o = config.origin_array
    L, W, _ = config.workspace_size
    im = ax.imshow(p.max(axis=2).T, origin="lower", extent=(o[0], o[0] + L, o[1], o[1] + W), cmap="Greys",
                   vmin=0, vmax=1, aspect="equal")
    t = np.asarray(trajectory, dtype=float)
    ax.plot(t[:, 0], t[:, 1], "-", color="tab:orange", lw=0.8, alpha=0.8, label="end effector")
    ax.plot(t[0, 0], t[0, 1], "o", color="tab:orange", ms=5)
    for k, b in enumerate(truth):
        _draw_box(ax, b, edgecolor="tab:green", ls="--", lw=1.2, label="ground truth" if k == 0 else None)
    for k, b in enumerate(detected):
        _draw_box(ax, b, edgecolor="tab:red", lw=1.5, label="detected" if k == 0 else None)
        ax.plot(b.centre[0], b.centre[1], "+", color="tab:red")
    ax.set_xlim(o[0], o[0] + L)
    ax.set_ylim(o[1], o[1] + W)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    fig.colorbar(im, ax=ax, shrink=0.8, label="max occupancy probability over z")
    return fig


def plot_explorations(panels, config):
    """Several :func:`plot_exploration` panels side by side.

    Parameters
    ----------
    panels : list of dict
        Each with ``probabilities``, ``trajectory``, ``detected``, ``truth`` and ``title``.
    """
    fig = _figure((5.2 * len(panels), 3.8))
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, pan in zip(axes, panels):
        plot_exploration(pan["probabilities"], pan["trajectory"], pan["detected"], pan["truth"], config, ax=ax,
                         title=pan.get("title", ""))
    axes[0].legend(loc="upper right", fontsize=7)
    return fig


def plot_merge_study(frame, cell_size=None, column: str = "resolved"):
    """Fraction of trials resolving both objects (or ``column``) vs the gap between two boxes, per axis.

    Parameters
    ----------
    frame : pandas.DataFrame
        Columns ``axis``, ``gap_m`` and ``column`` (:func:`tactile_lib.pretouch.studies.merge_study`).
    cell_size : (3,) array, optional
        Draws the cell length along x and y for reference, m.
    """
    for col in ("axis", "gap_m", column):
        if col not in frame.columns:
            raise ValueError(f"frame must have a {col!r} column; it has {list(frame.columns)}")
    fig = _figure((6.0, 3.8))
    ax = fig.add_subplot()
    for k, (axis, grp) in enumerate(frame.groupby("axis")):
        st = grp.groupby("gap_m")[column].mean()
        line, = ax.plot(st.index * 100, st.values, "o-", label=f"separated along {axis}")
        if cell_size is not None:
            ax.axvline(cell_size[0 if axis == "x" else 1] * 100, color=line.get_color(), ls=":",
                       label=f"cell length along {axis}")
    ax.set_xlabel("gap between the two objects (cm)")
    ax.set_ylabel(f"fraction of trials: {column.replace('_', ' ')}")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("Merge limitation of 26-connected clustering")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


# --------------------------------------------------------------------------- rerun

def pretouch_blueprint():
    """The rerun layout of chapter 02: 3-D workspace (objects, end effector, grid, boxes) beside
    the entropy curves and the active run's proximity readings."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="/", contents=["world/**", "grid/active/occupancy", "grid/*/detected"],
                              name="workspace"),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="grid", contents="grid/*/entropy", name="normalised entropy"),
                rrb.TimeSeriesView(origin="skin", name="proximity readings (active)"),
            ),
            column_shares=[3, 2],
        ),
        collapse_panels=True,
    )


def log_exploration(rec, result, config, *, truth=(), detected=(), grid_every: int = 10,
                    min_probability: float = 0.6, log_readings: bool = False, step_offset: int = 0) -> None:
    """Log one exploration run to a :class:`tactile_lib.recording.Recording` on the ``step`` timeline.

    Entity paths: ``world/<strategy>/end_effector`` (position per move and the path so far every
    ``grid_every`` moves), ``grid/<strategy>/occupancy`` (cells ≥ ``min_probability``, coloured by
    probability, every ``grid_every`` moves), ``grid/<strategy>/entropy`` (a series),
    ``grid/<strategy>/detected`` (final boxes), ``world/objects/truth`` (static), and with
    ``log_readings`` the 7 readings under ``skin/cell_<k>/proximity``.
    """
    from ..recording import Recording

    if not isinstance(rec, Recording):
        raise TypeError(f"rec must be a Recording; received {type(rec).__name__}")
    if isinstance(grid_every, bool) or not isinstance(grid_every, (int, np.integer)) or grid_every < 1:
        raise ValueError(f"grid_every must be a positive integer; received {grid_every!r}")
    s = result.strategy
    n = result.n_moves
    steps = np.arange(n + 1) + step_offset
    L, W, H = config.workspace_size
    o = config.origin_array
    rec.log_boxes("world/workspace", o + np.array([L, W, H]) / 2, np.array([L, W, H]) / 2,
                  colors=[(180, 180, 180, 255)], static=True)
    if truth:
        rec.log_boxes("world/objects/truth", [b.centre for b in truth], [np.asarray(b.size) / 2 for b in truth],
                      quaternions_xyzw=[b.quaternion_xyzw for b in truth], colors=[(40, 170, 60, 255)] * len(truth),
                      labels=[f"object {k}" for k in range(len(truth))], static=True)
    rec.log_series(f"grid/{s}/entropy", steps, result.entropy, timeline="step")
    if log_readings:
        for k in range(result.readings.shape[1]):
            rec.log_series(f"skin/cell_{k}/proximity", steps, result.readings[:, k], timeline="step")
    colour = {"active": (220, 40, 40, 255), "uniform": (40, 90, 220, 255), "random": (40, 160, 60, 255)}.get(
        s, (230, 140, 0, 255))
    for m in range(n + 1):
        rec.set_step(int(steps[m]))
        rec.log_points(f"world/{s}/end_effector", result.trajectory[m], colors=[colour], radii=0.012)
        if m % grid_every == 0 or m == n:
            rec.log_trajectory(f"world/{s}/path", result.trajectory[: m + 1], color=colour)
            p = result.snapshots.get(m)
            if p is not None or m == n:
                rec.log_grid(f"grid/{s}/occupancy", result.probabilities if p is None else p, config.origin,
                             config.cell_size, min_probability=min_probability)
    if detected:
        rec.log_boxes(f"grid/{s}/detected", [b.centre for b in detected], [np.asarray(b.size) / 2 for b in detected],
                      quaternions_xyzw=[b.quaternion_xyzw for b in detected], colors=[colour] * len(detected),
                      labels=[f"{s} {k}" for k in range(len(detected))], step=int(steps[-1]))
