"""Dataset files: ``<name>.npz`` + ``<name>.json`` manifest, written atomically and verified on load.

The npz is written with fixed zip timestamps and a sorted member order, so the same arrays give
the same bytes: regenerating a dataset with the same seed reproduces it bit for bit. The
manifest records the seed, the generator's parameters, the package versions and the npz's
sha256; :func:`load_dataset` refuses a file whose checksum does not match.

This package holds file formats only: this module the npz + manifest format of the committed
datasets, submodules the public formats (``tactile_lib.datasets.uskin``: the ARQ-CRISP HDF5 layout).
The generators, which need the simulator, are scenarios in :mod:`tactile_lib.experiments`.
"""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..runtime import DATASETS_DIR, atomic_write as _atomic_write

__all__ = [
    "DatasetError",
    "Dataset",
    "save_dataset",
    "load_dataset",
    "dataset_paths",
    "package_versions",
    "sha256_of",
]


class DatasetError(ValueError):
    """A dataset file is missing, corrupt or does not match its manifest."""


@dataclass(frozen=True)
class Dataset:
    """A loaded dataset: its arrays and its manifest."""

    name: str
    arrays: dict[str, np.ndarray]
    manifest: dict[str, Any]

    def __getitem__(self, key: str) -> np.ndarray:
        try:
            return self.arrays[key]
        except KeyError:
            raise KeyError(f"dataset {self.name!r} has no array {key!r}; it has {sorted(self.arrays)}") from None

    def keys(self):
        return self.arrays.keys()


def package_versions() -> dict[str, str]:
    """Versions of the packages that shape generated data."""
    import importlib.metadata as md
    import platform

    out = {"python": platform.python_version()}
    for pkg in ("numpy", "scipy", "pybullet", "tactile-workbook"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return out


def sha256_of(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def dataset_paths(name: str, folder: str | Path | None = None) -> tuple[Path, Path]:
    """``(npz, manifest)`` paths of dataset ``name`` in ``folder`` (default ``datasets/``)."""
    if not isinstance(name, str) or not name or any(c in name for c in "/\\."):
        raise ValueError(f"name must be a plain file stem (no dots or slashes); received {name!r}")
    folder = Path(folder) if folder is not None else DATASETS_DIR
    return folder / f"{name}.npz", folder / f"{name}.json"


def _npz_bytes(arrays: Mapping[str, np.ndarray]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for key in sorted(arrays):
            arr = np.asarray(arrays[key])
            if arr.dtype == object:
                raise TypeError(f"array {key!r} has dtype object; datasets hold plain numeric/string arrays")
            member = io.BytesIO()
            np.lib.format.write_array(member, arr, allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, member.getvalue())
    return buf.getvalue()


def save_dataset(
    name: str,
    arrays: Mapping[str, np.ndarray],
    *,
    seed: int | None,
    params: Mapping[str, Any] | None = None,
    description: str = "",
    folder: str | Path | None = None,
) -> Path:
    """Write ``arrays`` as dataset ``name`` (npz + manifest), atomically. Returns the npz path.

    Parameters
    ----------
    arrays : mapping of str to ndarray
        Numeric or string arrays (no object arrays, no pickles).
    seed : int or None
        The seed the data was generated with (recorded in the manifest).
    params : mapping, optional
        JSON-serialisable generator parameters, recorded in the manifest.
    """
    if not isinstance(arrays, Mapping) or not arrays:
        raise ValueError("arrays must be a non-empty mapping of names to arrays")
    for key in arrays:
        if not isinstance(key, str) or not key.isidentifier():
            raise ValueError(f"array names must be identifiers; received {key!r}")
    npz_path, man_path = dataset_paths(name, folder)
    data = _npz_bytes(arrays)
    manifest = {
        "name": name,
        "description": description,
        "seed": seed,
        "params": dict(params or {}),
        "versions": package_versions(),
        "arrays": {k: {"shape": list(np.shape(v)), "dtype": str(np.asarray(v).dtype)} for k, v in sorted(arrays.items())},
        "file": npz_path.name,
        "sha256": hashlib.sha256(data).hexdigest(),
        "bytes": len(data),
    }
    text = json.dumps(manifest, indent=1, sort_keys=True, default=_json_default) + "\n"
    _atomic_write(npz_path, data)
    _atomic_write(man_path, text.encode("utf-8"))
    return npz_path


def _json_default(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    raise TypeError(f"cannot write {type(obj).__name__} to a manifest")


def load_dataset(name: str, *, folder: str | Path | None = None, verify: bool = True) -> Dataset:
    """Load dataset ``name``, verifying the npz's sha256 against its manifest.

    Raises
    ------
    DatasetError
        When the npz or the manifest is missing, the manifest is unreadable, or the checksum or
        the array list does not match (the message says how to regenerate).
    """
    npz_path, man_path = dataset_paths(name, folder)
    hint = "regenerate it with `tactile-workbook datasets` (or restore it with git)"
    if not man_path.exists():
        raise DatasetError(f"dataset {name!r}: manifest {man_path} is missing; {hint}")
    if not npz_path.exists():
        raise DatasetError(f"dataset {name!r}: data file {npz_path} is missing; {hint}")
    try:
        manifest = json.loads(man_path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise DatasetError(f"dataset {name!r}: manifest {man_path} is not valid JSON ({exc}); {hint}") from None
    if verify:
        digest = sha256_of(npz_path)
        if digest != manifest.get("sha256"):
            raise DatasetError(
                f"dataset {name!r}: checksum mismatch for {npz_path} (manifest {manifest.get('sha256')}, "
                f"file {digest}); the file is corrupt or was changed; {hint}"
            )
    with np.load(npz_path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    expected = set(manifest.get("arrays", {}))
    if verify and expected and expected != set(arrays):
        raise DatasetError(f"dataset {name!r}: arrays {sorted(arrays)} do not match the manifest's {sorted(expected)}")
    return Dataset(name, arrays, manifest)
