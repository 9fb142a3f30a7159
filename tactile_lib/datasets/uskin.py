"""The chapter-07 grasp dataset: simulated procedures, their features, and the authors' HDF5 layout.

Generation
    :func:`generate_uskin_dataset` runs the 750 procedures of kirby-uskin §III-C (10 objects x 5
    poses x 15 grasps) through :func:`tactile_lib.experiments.run_repetitions` (parallel, seeded,
    with a progress bar), and keeps for each procedure its features in the three conditions
    (:func:`procedure_features`) and, for a few procedures the notebook replays, the raw readings.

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
    :func:`export_simulated_hdf5` simulates the dataset straight into that layout.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..features.grasp import GraspFeatureConfig, grasp_feature_specs, grasp_features
from ..runtime import check_rng
from . import save_dataset

__all__ = ["RecordedProcedure", "procedure_features", "features_table", "generate_uskin_dataset",
           "read_hdf5", "write_hdf5", "export_simulated_hdf5", "drop_invalid_frames", "main", "DATASET_NAME", "RAW_KEEP",
           "N_POSES", "N_GRASPS"]

DATASET_NAME = "kirby_uskin"
N_POSES = 5
N_GRASPS = 15
SHORT_WINDOW_S = 2.0
#: (object, pose, grasp) of the procedures whose raw readings the committed dataset keeps.
RAW_KEEP = (("tennis_ball", 0, 0), ("brush", 0, 0), ("teddy_bear", 0, 0), ("spool_solder", 0, 0))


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


def procedure_features(readings, rate: float = 180.0, *, rng=None, config: GraspFeatureConfig | None = None) -> dict:
    """Features of one procedure in the three conditions (kirby-uskin §IV-A).

    ``short`` uses a random 2 s window (the whole procedure if it is shorter), ``static`` a random
    frame, both drawn from ``rng``. A procedure shorter than one feature window (0.5 s) is not
    valid: its features are zeros and ``valid`` is False.

    Returns
    -------
    dict with ``dynamic``, ``short``, ``static`` (feature vectors), ``valid`` (bool),
    ``short_start``, ``static_frame`` (int frame indices).
    """
    cfg = config or GraspFeatureConfig()
    g = check_rng(rng)
    x = np.asarray(readings, dtype=float)
    if x.ndim != 3 or x.shape[1:] != (18, 3):
        raise ValueError(f"readings must have shape (T, 18, 3); received {x.shape}")
    T = x.shape[0]
    n_short = int(round(SHORT_WINDOW_S * rate))
    start = int(g.integers(0, max(1, T - n_short + 1)))
    frame = int(g.integers(0, max(1, T)))
    dims = {c: len(grasp_feature_specs(c)) for c in ("dynamic", "short", "static")}
    if T < max(1, int(round(cfg.window * rate))):
        return {"dynamic": np.zeros(dims["dynamic"]), "short": np.zeros(dims["short"]),
                "static": np.zeros(dims["static"]), "valid": False, "short_start": start, "static_frame": frame}
    return {
        "dynamic": grasp_features(x, rate, condition="dynamic", config=cfg),
        "short": grasp_features(x[start:start + n_short], rate, condition="short", config=cfg),
        "static": grasp_features(x[frame:frame + 1], rate, condition="static", config=cfg),
        "valid": True, "short_start": start, "static_frame": frame,
    }


def features_table(procedures, *, rng=None, config: GraspFeatureConfig | None = None,
                   object_names: list[str] | None = None) -> dict[str, np.ndarray]:
    """Features of a list of :class:`RecordedProcedure` (e.g. from :func:`read_hdf5`) as arrays in
    the committed dataset's layout (``object``, ``pose``, ``grasp``, ``n_frames``, ``valid``,
    ``X_dynamic``, ``X_short``, ``X_static``, ``object_names``, ``short_start``, ``static_frame``)."""
    procs = list(procedures)
    if not procs:
        raise ValueError("procedures must hold at least one procedure; received none")
    g = check_rng(rng)
    names = list(object_names) if object_names is not None else sorted({p.object_name for p in procs})
    rows = [procedure_features(p.readings, p.rate, rng=g, config=config) for p in procs]
    return {
        "object_names": np.asarray(names),
        "object": np.asarray([names.index(p.object_name) for p in procs], dtype=np.int64),
        "pose": np.asarray([p.pose for p in procs], dtype=np.int64),
        "grasp": np.asarray([p.grasp for p in procs], dtype=np.int64),
        "n_frames": np.asarray([p.readings.shape[0] for p in procs], dtype=np.int64),
        "valid": np.asarray([r["valid"] for r in rows]),
        "X_dynamic": np.stack([r["dynamic"] for r in rows]),
        "X_short": np.stack([r["short"] for r in rows]),
        "X_static": np.stack([r["static"] for r in rows]),
        "short_start": np.asarray([r["short_start"] for r in rows], dtype=np.int64),
        "static_frame": np.asarray([r["static_frame"] for r in rows], dtype=np.int64),
    }


# ------------------------------------------------------------------------------------- generation

def _one_procedure(rng, repetition: int, objects: tuple, n_poses: int, n_grasps: int, keep: tuple) -> dict:
    from ..sim.gripper import run_procedure

    per_obj = n_poses * n_grasps
    oi, rest = divmod(int(repetition), per_obj)
    pose, grasp = divmod(rest, n_grasps)
    name = objects[oi]
    g_sim, g_feat = rng.spawn(2)
    pr = run_procedure(name, pose, grasp, rng=g_sim)
    feats = procedure_features(pr.readings, pr.rate, rng=g_feat)
    row = {"object": oi, "pose": pose, "grasp": grasp, "n_frames": pr.readings.shape[0],
           "dropped": pr.dropped, **{k: feats[k] for k in ("dynamic", "short", "static", "valid",
                                                          "short_start", "static_frame")}}
    if keep == "all":
        row["raw"] = np.clip(np.rint(pr.readings * 1000), -32767, 32767).astype(np.int16)
    elif (name, pose, grasp) in keep:
        row["raw"] = np.clip(np.rint(pr.readings * 1000), -32767, 32767).astype(np.int16)
        row["palm"] = pr.palm_poses[::6].astype(np.float32)
        row["obj"] = pr.object_poses[::6].astype(np.float32)
    return row


def generate_uskin_dataset(*, seed: int = 7, n_grasps: int = N_GRASPS, n_poses: int = N_POSES,
                           objects: tuple | None = None, n_jobs: int = 2, progress: bool = True,
                           keep: tuple = RAW_KEEP, save: bool = True, folder=None) -> dict:
    """Simulate the dataset (10 objects x ``n_poses`` x ``n_grasps``) and optionally save it as
    ``datasets/kirby_uskin``. Returns the arrays (the layout in the module docstring) plus
    ``generation_seconds``."""
    from ..experiments import run_repetitions
    from ..sim.grasp_objects import OBJECT_NAMES

    objs = tuple(objects or OBJECT_NAMES)
    n = len(objs) * n_poses * n_grasps
    t0 = time.perf_counter()
    df = run_repetitions(_one_procedure, n, rng=seed, n_jobs=n_jobs, progress=progress,
                         desc="uSkin procedures", objects=objs, n_poses=n_poses, n_grasps=n_grasps, keep=keep)
    seconds = time.perf_counter() - t0
    arrays: dict[str, np.ndarray] = {
        "object_names": np.asarray(objs),
        "object": df["object"].to_numpy(np.int64), "pose": df["pose"].to_numpy(np.int64),
        "grasp": df["grasp"].to_numpy(np.int64), "n_frames": df["n_frames"].to_numpy(np.int64),
        "dropped": df["dropped"].to_numpy(bool), "valid": df["valid"].to_numpy(bool),
        "short_start": df["short_start"].to_numpy(np.int64), "static_frame": df["static_frame"].to_numpy(np.int64),
        "rate": np.asarray(180.0),
    }
    for c in ("dynamic", "short", "static"):
        arrays[f"X_{c}"] = np.stack(df[c].to_list()).astype(np.float64)
        arrays[f"names_{c}"] = np.asarray([s.name for s in grasp_feature_specs(c)])
    if "raw" in df:
        has = df["raw"].apply(lambda v: isinstance(v, np.ndarray)).to_numpy()
        idx = np.flatnonzero(has)
        raws = [df["raw"].iloc[i] for i in idx]
        tmax = max(r.shape[0] for r in raws)
        rr = np.zeros((len(idx), tmax, 18, 3), dtype=np.int16)
        pp = np.zeros((len(idx), (tmax + 5) // 6, 7), dtype=np.float32)
        op = np.zeros_like(pp)
        for j, i in enumerate(idx):
            rr[j, : raws[j].shape[0]] = raws[j]
            a, b = df["palm"].iloc[i], df["obj"].iloc[i]
            pp[j, : a.shape[0]] = a
            op[j, : b.shape[0]] = b
        arrays.update(raw_index=idx.astype(np.int64), raw_readings=rr,
                      raw_n_frames=np.asarray([r.shape[0] for r in raws], dtype=np.int64),
                      raw_palm_poses=pp, raw_object_poses=op)
    if save:
        save_dataset(DATASET_NAME, arrays, seed=seed, folder=folder,
                     params={"n_poses": n_poses, "n_grasps": n_grasps, "objects": list(objs), "rate_hz": 180.0,
                             "short_window_s": SHORT_WINDOW_S, "raw_keep": [list(k) for k in keep]},
                     description=__doc__.split("Interop")[0].strip())
    arrays["generation_seconds"] = np.asarray(seconds)
    return arrays


def export_simulated_hdf5(path, *, seed: int = 7, n_grasps: int = N_GRASPS, n_poses: int = N_POSES,
                          objects: tuple | None = None, n_jobs: int = 2, progress: bool = True) -> Path:
    """Simulate the procedures (same seeds as :func:`generate_uskin_dataset`) and write their raw
    readings in the authors' HDF5 layout (readings quantised to 1 mN, as in the committed dataset).
    A full export (750 procedures) holds about 270 MB of readings."""
    from ..experiments import run_repetitions
    from ..sim.grasp_objects import OBJECT_NAMES

    objs = tuple(objects or OBJECT_NAMES)
    n = len(objs) * n_poses * n_grasps
    df = run_repetitions(_one_procedure, n, rng=seed, n_jobs=n_jobs, progress=progress, desc="uSkin export",
                         objects=objs, n_poses=n_poses, n_grasps=n_grasps, keep="all")
    procs = [RecordedProcedure(objs[int(r.object)], int(r.pose), int(r.grasp), r.raw.astype(float) / 1000.0,
                               np.arange(r.raw.shape[0]) / 180.0) for r in df.itertuples()]
    return write_hdf5(path, procs)


def main() -> None:
    """Regenerate ``datasets/kirby_uskin`` (``tactile-workbook datasets kirby_uskin``)."""
    a = generate_uskin_dataset(progress=True)
    print(f"kirby_uskin: {a['object'].shape[0]} procedures, {int(a['valid'].sum())} valid, "
          f"generated in {float(a['generation_seconds']):.0f} s")


# ----------------------------------------------------------------------------------------- HDF5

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
