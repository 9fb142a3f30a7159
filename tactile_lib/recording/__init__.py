"""rerun recordings: one ``.rrd`` per run, with the workbook's entity paths and timelines.

Conventions (DESIGN.md, Recordings)
-----------------------------------
* one recording per notebook run, ``recordings/<notebook-stem>.rrd``
  (``TACTILE_RECORDINGS`` overrides the folder), with a recording id derived from the stem, so
  replays of the same notebook stack up in the viewer as the same recording;
* entity paths ``world/...``, ``skin/cell_<k>/<modality>``, ``grid/...``, ``learning/...``,
  ``points/visual``, ``points/tactile``;
* timelines ``step`` (a sequence: move, query or action index) and ``sim_time`` (seconds);
* each chapter's module here (:mod:`.start` for 00, :mod:`.skin` 01, :mod:`.pretouch` 02,
  :mod:`.active` 03–04, :mod:`.grasp` 07, ...) holds its ``blueprint()`` and ``log_*`` functions;
  a notebook passes its layout explicitly: ``start_recording(stem, blueprint=module.blueprint())``.
  Nothing registers at import time;
* ``TACTILE_RERUN=off`` turns every call into a no-op. Nothing here ever spawns a viewer: open a
  file with ``rerun recordings/<stem>.rrd``.

The library only writes files. Arrays in, entities out — every helper accepts plain numpy arrays.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import numpy as np

from ..runtime import recordings_dir, rerun_enabled

__all__ = [
    "APPLICATION_ID",
    "Recording",
    "start_recording",
    "recording_id_for",
    "probability_colors",
    "read_entity_paths",
]

APPLICATION_ID = "tactile_workbook"
_NAMESPACE = uuid.UUID("6f6e0f3c-3a55-4b7a-9b8e-7461637469c1")


def recording_id_for(stem: str) -> str:
    """Deterministic recording id for a notebook stem (a UUID5 string)."""
    return str(uuid.uuid5(_NAMESPACE, stem))


def probability_colors(p: np.ndarray) -> np.ndarray:
    """Map probabilities in [0, 1] to RGBA uint8 colours (blue = free, red = occupied, alpha ∝ p)."""
    p = np.clip(np.asarray(p, dtype=float), 0.0, 1.0)
    rgba = np.empty(p.shape + (4,), dtype=np.uint8)
    rgba[..., 0] = (255 * p).astype(np.uint8)
    rgba[..., 1] = (60 * (1 - p)).astype(np.uint8)
    rgba[..., 2] = (255 * (1 - p)).astype(np.uint8)
    rgba[..., 3] = (40 + 215 * p).astype(np.uint8)
    return rgba


def _as_points(name: str, x, dim: int = 3) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim == 1 and a.shape[0] == dim:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != dim:
        raise ValueError(f"{name} must have shape (n, {dim}); received shape {np.shape(x)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite; it contains NaN or inf")
    return a


class Recording:
    """A rerun recording written to one ``.rrd`` file (or a no-op when disabled).

    Use :func:`start_recording` to create one. Time is set explicitly with :meth:`set_step` /
    :meth:`set_sim_time`; the logging helpers also take ``step=`` / ``sim_time=`` keywords.
    """

    def __init__(self, stem: str, path: Path | None, stream) -> None:
        self.stem = stem
        self.path = path
        self._rec = stream

    # ------------------------------------------------------------------ state
    @property
    def enabled(self) -> bool:
        """True when this recording writes a file."""
        return self._rec is not None

    @property
    def stream(self):
        """The underlying ``rerun.RecordingStream`` (``None`` when disabled), for raw ``rr`` calls."""
        return self._rec

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> Path | None:
        """Flush and close the file; returns its path (``None`` when disabled)."""
        if self._rec is not None:
            self._rec.flush()
            self._rec.disconnect()
            self._rec = None
        return self.path

    def set_step(self, step: int) -> None:
        """Set the ``step`` sequence timeline."""
        if self._rec is not None:
            self._rec.set_time("step", sequence=int(step))

    def set_sim_time(self, seconds: float) -> None:
        """Set the ``sim_time`` timeline (seconds)."""
        if self._rec is not None:
            self._rec.set_time("sim_time", duration=float(seconds))

    def _time(self, step, sim_time) -> None:
        if step is not None:
            self.set_step(step)
        if sim_time is not None:
            self.set_sim_time(sim_time)

    def log(self, entity_path: str, archetype, *, static: bool = False, step=None, sim_time=None) -> None:
        """Log any rerun archetype at ``entity_path``."""
        if self._rec is None:
            return
        self._time(step, sim_time)
        self._rec.log(entity_path, archetype, static=static)

    # ------------------------------------------------------------------ helpers
    def log_scalar(self, entity_path: str, value: float, *, step=None, sim_time=None) -> None:
        """One scalar sample of a time series."""
        if self._rec is None:
            return
        import rerun as rr

        v = float(value)
        if not np.isfinite(v):
            raise ValueError(f"value for {entity_path} must be finite; received {value}")
        self.log(entity_path, rr.Scalars(v), step=step, sim_time=sim_time)

    def log_series(self, entity_path: str, times, values, *, timeline: str = "sim_time") -> None:
        """A whole time series in one call (columnar; fast for sensor streams).

        Parameters
        ----------
        times : array of shape (n,)
            Seconds for ``timeline="sim_time"``, integers for ``timeline="step"``.
        values : array of shape (n,) or (n, k)
            ``k`` series logged side by side under one entity.
        """
        if timeline not in ("sim_time", "step"):
            raise ValueError(f"timeline must be 'sim_time' or 'step'; received {timeline!r}")
        t = np.asarray(times, dtype=float)
        v = np.asarray(values, dtype=float)
        if t.ndim != 1 or v.ndim not in (1, 2) or v.shape[0] != t.shape[0]:
            raise ValueError(
                f"times must have shape (n,) and values (n,) or (n, k); received {t.shape} and {v.shape}"
            )
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise ValueError(f"series for {entity_path} must be finite")
        if self._rec is None:
            return
        import rerun as rr

        index = (
            rr.TimeColumn("sim_time", duration=t)
            if timeline == "sim_time"
            else rr.TimeColumn("step", sequence=t.astype(np.int64))
        )
        cols = rr.Scalars.columns(scalars=v if v.ndim == 1 else v)
        if v.ndim == 2:
            cols = rr.Scalars.columns(scalars=v).partition([v.shape[1]] * v.shape[0])
        self._rec.send_columns(entity_path, indexes=[index], columns=cols)

    def log_points(self, entity_path: str, positions, *, colors=None, radii=None, labels=None,
                   step=None, sim_time=None, static: bool = False) -> None:
        """3D points, shape (n, 3) in metres."""
        pts = _as_points("positions", positions)
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.Points3D(pts, colors=colors, radii=radii, labels=labels),
                 step=step, sim_time=sim_time, static=static)

    def log_boxes(self, entity_path: str, centers, half_sizes, *, quaternions_xyzw=None, colors=None,
                  labels=None, step=None, sim_time=None, static: bool = False) -> None:
        """Axis-aligned or rotated boxes: centres and half sizes of shape (n, 3) in metres."""
        c = _as_points("centers", centers)
        h = _as_points("half_sizes", half_sizes)
        if c.shape != h.shape:
            raise ValueError(f"centers and half_sizes must match; received {c.shape} and {h.shape}")
        if np.any(h < 0):
            raise ValueError("half_sizes must be non-negative")
        if self._rec is None:
            return
        import rerun as rr

        q = None
        if quaternions_xyzw is not None:
            qa = np.asarray(quaternions_xyzw, dtype=float).reshape(-1, 4)
            q = [rr.Quaternion(xyzw=row) for row in qa]
        self.log(entity_path, rr.Boxes3D(centers=c, half_sizes=h, quaternions=q, colors=colors,
                                         labels=labels), step=step, sim_time=sim_time, static=static)

    def log_trajectory(self, entity_path: str, positions, *, color=None, step=None, sim_time=None) -> None:
        """A path through space as one line strip, shape (n, 3) in metres."""
        pts = _as_points("positions", positions)
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.LineStrips3D([pts], colors=None if color is None else [color]),
                 step=step, sim_time=sim_time)

    def log_pose(self, entity_path: str, translation, quaternion_xyzw=(0.0, 0.0, 0.0, 1.0), *,
                 step=None, sim_time=None) -> None:
        """A rigid transform (position in metres, orientation as an xyzw quaternion)."""
        t = _as_points("translation", translation)[0]
        q = np.asarray(quaternion_xyzw, dtype=float)
        if q.shape != (4,) or not np.all(np.isfinite(q)) or np.linalg.norm(q) == 0:
            raise ValueError(f"quaternion_xyzw must be a finite non-zero 4-vector; received {quaternion_xyzw}")
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.Transform3D(translation=t, quaternion=rr.Quaternion(xyzw=q / np.linalg.norm(q))),
                 step=step, sim_time=sim_time)

    def log_arrows(self, entity_path: str, origins, vectors, *, colors=None, step=None, sim_time=None) -> None:
        """Arrows (forces, shear vectors): origins and vectors of shape (n, 3)."""
        o = _as_points("origins", origins)
        v = _as_points("vectors", vectors)
        if o.shape != v.shape:
            raise ValueError(f"origins and vectors must match; received {o.shape} and {v.shape}")
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.Arrows3D(origins=o, vectors=v, colors=colors), step=step, sim_time=sim_time)

    def log_grid(self, entity_path: str, probabilities, origin, cell_size, *, min_probability: float = 0.0,
                 step=None, sim_time=None) -> None:
        """An occupancy probability grid as points at cell centres, coloured by probability.

        Parameters
        ----------
        probabilities : array of shape (nx, ny, nz) in [0, 1]
        origin : (3,) corner of cell (0, 0, 0) in metres
        cell_size : float or (3,) edge lengths in metres
        min_probability : cells below it are not drawn (keeps recordings small)
        """
        p = np.asarray(probabilities, dtype=float)
        if p.ndim != 3:
            raise ValueError(f"probabilities must have shape (nx, ny, nz); received {p.shape}")
        if not np.all(np.isfinite(p)) or p.min(initial=0) < 0 or p.max(initial=0) > 1:
            raise ValueError("probabilities must be finite and within [0, 1]")
        o = _as_points("origin", origin)[0]
        cs = np.broadcast_to(np.asarray(cell_size, dtype=float), (3,))
        if np.any(cs <= 0):
            raise ValueError(f"cell_size must be positive; received {cell_size}")
        if self._rec is None:
            return
        idx = np.argwhere(p >= min_probability)
        centres = o + (idx + 0.5) * cs
        vals = p[tuple(idx.T)]
        import rerun as rr

        self.log(entity_path, rr.Points3D(centres, colors=probability_colors(vals), radii=float(cs.min()) * 0.3),
                 step=step, sim_time=sim_time)

    def log_bars(self, entity_path: str, values, *, step=None, sim_time=None) -> None:
        """A bar chart (e.g. a posterior over objects)."""
        v = np.asarray(values, dtype=float).ravel()
        if not np.all(np.isfinite(v)):
            raise ValueError("bar values must be finite")
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.BarChart(v), step=step, sim_time=sim_time)

    def log_text(self, entity_path: str, text: str, *, step=None, sim_time=None) -> None:
        """A text log line (phase labels, chosen actions)."""
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.TextLog(str(text)), step=step, sim_time=sim_time)

    def log_heatmap(self, entity_path: str, matrix, *, step=None, sim_time=None) -> None:
        """A 2D array (competence map, similarity matrix) as a tensor."""
        m = np.asarray(matrix, dtype=float)
        if m.ndim != 2 or not np.all(np.isfinite(m)):
            raise ValueError(f"matrix must be a finite 2D array; received shape {m.shape}")
        if self._rec is None:
            return
        import rerun as rr

        self.log(entity_path, rr.Tensor(m), step=step, sim_time=sim_time)


def start_recording(stem: str, *, blueprint=None, folder: str | Path | None = None) -> Recording:
    """Start the recording of one run, written to ``<folder>/<stem>.rrd``.

    Parameters
    ----------
    stem : str
        The notebook stem, e.g. ``"02_pretouch_exploration"``.
    blueprint : rerun.blueprint.Blueprint, optional
        Layout stored with the file (the chapter module's ``blueprint()``); none by default.
    folder : path, optional
        Defaults to :func:`tactile_lib.runtime.recordings_dir`.

    Returns
    -------
    Recording
        A no-op recording (``enabled`` False, ``path`` None) when ``TACTILE_RERUN=off``.
    """
    if not isinstance(stem, str) or not stem or "/" in stem or "\\" in stem:
        raise ValueError(f"stem must be a non-empty file stem without slashes; received {stem!r}")
    if not rerun_enabled():
        return Recording(stem, None, None)
    import rerun as rr

    folder = Path(folder) if folder is not None else recordings_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{stem}.rrd"
    stream = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id_for(stem), send_properties=False)
    stream.save(path, default_blueprint=blueprint)
    return Recording(stem, path, stream)


def read_entity_paths(path: str | Path) -> set[str]:
    """Entity paths stored in a ``.rrd`` file (reads it back with ``rerun.chunk.RrdReader``)."""
    from rerun.chunk import RrdReader

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no recording at {path}")
    store = RrdReader(str(path)).store()
    return {str(p) for p in store.schema().entity_paths()}

from .review import show, summary  # noqa: E402,F401  (review: inline viewer and the table of a recording)
