"""The chapter-07 grasp dataset's file layout, and the authors' HDF5 layout (file formats only).

The generator lives in :mod:`tactile_lib.experiments.grasp_datasets`; features of procedures in
:mod:`tactile_lib.recognition.procedures`.

Committed file ``datasets/kirby_uskin.{npz,json}`` (arrays; n = number of procedures)
    ``object_names`` (10,) str; ``object``, ``pose``, ``grasp`` (n,) int (pose and grasp 0-based);
    ``n_frames`` (n,) int; ``dropped``, ``valid`` (n,) bool (``valid``: long enough for features);
    ``X_dynamic``, ``X_short``, ``X_static`` (n, d) float features (rows of invalid procedures are 0);
    ``names_dynamic``, ``names_short``, ``names_static`` (d,) str column names;
    ``short_start``, ``static_frame`` (n,) int: the random 2 s window's first frame and the random
    frame; ``raw_index`` (k,) rows with raw data; ``raw_readings`` (k, T_max, 18, 3) int16 in mN
    (zero-padded), ``raw_n_frames`` (k,); ``raw_palm_poses``, ``raw_object_poses`` (k, T_max // 6, 7)
    float32 world poses (m, xyzw) at 30 Hz; ``rate`` () float, Hz.

Interop with the authors' public recordings (github.com/ARQ-CRISP/tactile_object_recognition)
    HDF5 groups ``<object>/Pose<k>/Exp<m>/`` (k, m from 1) holding ``tactile_data_raw/x``, ``/y``,
    ``/z`` each of shape (18, T) and ``tactile_timestamps`` (T,) in seconds.
    :func:`read_hdf5` returns :class:`RecordedProcedure` objects (missing poses are simply absent;
    empty procedures come back with T = 0 unless ``skip_empty``); :func:`write_hdf5` writes them, and
    :func:`tactile_lib.experiments.grasp_datasets.export_simulated_hdf5` simulates the dataset straight into that layout.
"""


from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["DATASET_NAME", "RecordedProcedure", "drop_invalid_frames", "write_hdf5", "read_hdf5"]

DATASET_NAME = "kirby_uskin"


@dataclass
class RecordedProcedure:
    """One procedure from any source (simulator or HDF5).

    Attributes
    ----------
    object_name : str
    pose, grasp : int
        0-based (HDF5 ``Pose1``/``Exp1`` are 0).
    readings : ndarray of shape (T, 18, 3)
    timestamps : ndarray of shape (T,)
        Seconds.
    """

    object_name: str
    pose: int
    grasp: int
    readings: np.ndarray
    timestamps: np.ndarray

    @property
    def rate(self) -> float:
        """Sample rate from the median timestamp step, Hz (180 if fewer than two frames)."""
        if self.timestamps.shape[0] < 2:
            return 180.0
        d = np.median(np.diff(self.timestamps))
        return float(1.0 / d) if d > 0 else 180.0


def drop_invalid_frames(readings, timestamps=None):
    """Remove frames holding NaN/inf; returns ``readings`` (and ``timestamps`` if given) without them."""
    x = np.asarray(readings, dtype=float)
    if x.ndim != 3 or x.shape[1:] != (18, 3):
        raise ValueError(f"readings must have shape (T, 18, 3); received {x.shape}")
    ok = np.all(np.isfinite(x), axis=(1, 2))
    if timestamps is None:
        return x[ok]
    t = np.asarray(timestamps, dtype=float)
    if t.shape != (x.shape[0],):
        raise ValueError(f"timestamps must have shape ({x.shape[0]},); received {t.shape}")
    return x[ok], t[ok]


def write_hdf5(path, procedures) -> Path:
    """Write procedures in the authors' layout ``<object>/Pose<k>/Exp<m>/`` (k = pose + 1,
    m = grasp + 1) with ``tactile_data_raw/{x,y,z}`` (18, T) and ``tactile_timestamps`` (T,).

    ``procedures``: :class:`RecordedProcedure` or simulator ``GraspProcedure`` objects (anything with
    ``object_name``, ``pose``, ``grasp``, ``readings`` and ``timestamps``)."""
    import h5py

    path = Path(path)
    procs = list(procedures)
    tmp = path.with_name(path.name + ".tmp")
    with h5py.File(tmp, "w") as fh:
        for p in procs:
            x = np.asarray(p.readings, dtype=float).reshape(-1, 18, 3)
            t = np.asarray(p.timestamps, dtype=float).reshape(-1)
            if t.shape[0] != x.shape[0]:
                raise ValueError(f"{p.object_name} pose {p.pose} grasp {p.grasp}: timestamps {t.shape} do not "
                                 f"match readings {x.shape}")
            grp = fh.require_group(f"{p.object_name}/Pose{int(p.pose) + 1}/Exp{int(p.grasp) + 1}")
            raw = grp.require_group("tactile_data_raw")
            for k, c in enumerate("xyz"):
                raw.create_dataset(c, data=x[:, :, k].T)
            grp.create_dataset("tactile_timestamps", data=t)
    tmp.replace(path)
    return path


def _index(name: str, prefix: str) -> int | None:
    if not name.startswith(prefix):
        return None
    try:
        return int(name[len(prefix):]) - 1
    except ValueError:
        return None


def read_hdf5(path, *, skip_empty: bool = False, drop_nan_frames: bool = True) -> list[RecordedProcedure]:
    """Read recordings in the authors' layout (see the module docstring).

    Objects, poses and experiments are read in natural order; a missing pose is simply absent. An
    experiment without ``tactile_data_raw`` or with T = 0 is returned with empty readings (shape
    (0, 18, 3)) unless ``skip_empty``. Frames with NaN are dropped when ``drop_nan_frames``.

    Raises
    ------
    FileNotFoundError
        No file at ``path``.
    ValueError
        A dataset of the wrong shape (the group is named).
    """
    import h5py

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no HDF5 file at {path}")
    out: list[RecordedProcedure] = []
    with h5py.File(path, "r") as fh:
        for obj in sorted(fh.keys()):
            poses = [(k, _index(k, "Pose")) for k in fh[obj].keys()]
            for pkey, pi in sorted((kv for kv in poses if kv[1] is not None), key=lambda kv: kv[1]):
                exps = [(k, _index(k, "Exp")) for k in fh[obj][pkey].keys()]
                for ekey, ei in sorted((kv for kv in exps if kv[1] is not None), key=lambda kv: kv[1]):
                    grp = fh[obj][pkey][ekey]
                    where = f"{obj}/{pkey}/{ekey}"
                    if "tactile_data_raw" in grp and all(c in grp["tactile_data_raw"] for c in "xyz"):
                        comps = [np.asarray(grp["tactile_data_raw"][c], dtype=float) for c in "xyz"]
                        for c, a in zip("xyz", comps):
                            if a.ndim != 2 or a.shape[0] != 18:
                                raise ValueError(f"{where}/tactile_data_raw/{c} must have shape (18, T); "
                                                 f"received {a.shape}")
                        if len({a.shape[1] for a in comps}) != 1:
                            raise ValueError(f"{where}: x, y, z have different lengths {[a.shape for a in comps]}")
                        x = np.stack(comps, axis=2).transpose(1, 0, 2)            # (T, 18, 3)
                    else:
                        x = np.zeros((0, 18, 3))
                    if "tactile_timestamps" in grp:
                        t = np.asarray(grp["tactile_timestamps"], dtype=float).reshape(-1)
                    else:
                        t = np.arange(x.shape[0]) / 180.0
                    if t.shape[0] != x.shape[0]:
                        raise ValueError(f"{where}: {t.shape[0]} timestamps for {x.shape[0]} frames")
                    if drop_nan_frames and x.shape[0]:
                        ok = np.all(np.isfinite(x), axis=(1, 2))
                        x, t = x[ok], t[ok]
                    if x.shape[0] == 0 and skip_empty:
                        continue
                    out.append(RecordedProcedure(obj, pi, ei, x, t - (t[0] if t.size else 0.0)))
    return out
