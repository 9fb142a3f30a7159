"""Dataset files: ``<name>.<sha8>.npz`` + ``<name>.json`` manifest, written atomically and verified on load.

The npz is written with fixed zip timestamps and a sorted member order, so the same arrays give
the same bytes: regenerating a dataset with the same seed reproduces it bit for bit. The
manifest records the seed, the generator's parameters, the package versions, the arrays' shapes
and dtypes, the data file's name (``file``), size and sha256; :func:`load_dataset` follows the
manifest and refuses a file whose checksum, size, array list, shapes or dtypes do not match.

Writing a pair is atomic for readers: the arrays go to a new file named after their checksum
(``<name>.<first 8 hex digits of the sha256>.npz``), then the manifest that references it replaces
the old one in one rename, then the previous data file is removed. A reader sees the old pair or
the new pair; a writer killed in between leaves the old pair intact and an unreferenced data file
that the next :func:`save_dataset` of that name removes. Files written before this scheme
(``<name>.npz``, referenced by their manifest) load unchanged.

Every failure to read a dataset — a missing, unreadable or corrupt file, a manifest that is not a
JSON object, a data file that does not match its manifest — is a :class:`DatasetError` naming the
file, what is wrong and how to regenerate it (``tactile-workbook datasets NAME``).

This package holds file formats only: this module the npz + manifest format of the committed
datasets, submodules the public formats (``tactile_lib.datasets.uskin``: the ARQ-CRISP HDF5 layout).
The generators, which need the simulator, are scenarios in :mod:`tactile_lib.experiments`.
"""

from __future__ import annotations

import hashlib
import io
import json
import re
import zipfile
import zlib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .. import runtime as _runtime
from ..runtime import DATASETS_DIR, atomic_write as _atomic_write

__all__ = [
    "DatasetError",
    "Dataset",
    "save_dataset",
    "load_dataset",
    "dataset_paths",
    "versioned_file_name",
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


def _check_name(name) -> str:
    if not isinstance(name, str) or not name or any(c in name for c in "/\\.") or name != name.strip():
        raise ValueError(f"name must be a plain file stem (no dots or slashes); received {name!r}")
    return name


def _folder(folder) -> Path:
    return Path(folder) if folder is not None else DATASETS_DIR


def dataset_paths(name: str, folder: str | Path | None = None) -> tuple[Path, Path]:
    """``(data file, manifest)`` paths of dataset ``name`` in ``folder`` (default ``datasets/``).

    The data file is the one the manifest references (its ``file`` key) when the manifest exists
    and names one, else ``<name>.npz``.
    """
    _check_name(name)
    folder = _folder(folder)
    man = folder / f"{name}.json"
    data = folder / f"{name}.npz"
    try:
        m = json.loads(man.read_text(encoding="utf-8"))
        f = m.get("file") if isinstance(m, dict) else None
        if isinstance(f, str) and _valid_file_name(name, f):
            data = folder / f
    except (OSError, ValueError):
        pass
    return data, man


_VERSIONED = r"\.[0-9a-f]{8}\.npz"


def _valid_file_name(name: str, file: str) -> bool:
    return file == f"{name}.npz" or re.fullmatch(re.escape(name) + _VERSIONED, file) is not None


def versioned_file_name(name: str, sha256: str) -> str:
    """``<name>.<sha8>.npz``: the data file name :func:`save_dataset` writes for a checksum."""
    return f"{_check_name(name)}.{sha256[:8]}.npz"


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
    _check_name(name)
    folder = _folder(folder)
    man_path = folder / f"{name}.json"
    old_data, _ = dataset_paths(name, folder)
    data = _npz_bytes(arrays)
    digest = hashlib.sha256(data).hexdigest()
    npz_path = folder / versioned_file_name(name, digest)
    manifest = {
        "name": name,
        "description": description,
        "seed": seed,
        "params": dict(params or {}),
        "versions": package_versions(),
        "arrays": {k: {"shape": list(np.shape(v)), "dtype": str(np.asarray(v).dtype)} for k, v in sorted(arrays.items())},
        "file": npz_path.name,
        "sha256": digest,
        "bytes": len(data),
    }
    text = json.dumps(manifest, indent=1, sort_keys=True, default=_json_default) + "\n"
    # 1. the arrays under a new name (the old manifest still references the old file) ...
    _atomic_write(npz_path, data)
    # 2. ... then the manifest that references them, in one rename ...
    _atomic_write(man_path, text.encode("utf-8"))
    # 3. ... then the previous data file and any left unreferenced by a killed writer.
    for p in [old_data, *folder.glob(f"{name}.*.npz")]:
        if p.name != npz_path.name and _valid_file_name(name, p.name):
            p.unlink(missing_ok=True)
    return npz_path


def _json_default(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    raise TypeError(f"cannot write {type(obj).__name__} to a manifest")


def _hint(name: str, folder) -> str:
    hint = f"regenerate it with `tactile-workbook datasets {name}` (or restore it with git: `git checkout -- datasets/`)"
    if folder is None and not _runtime.WORKBOOK_FOUND:
        hint = ("no workbook folder was found (the package is installed outside a checkout): set TACTILE_HOME "
                f"to the workbook checkout, or run from inside it; then {hint}")
    return hint


def _read_manifest(name: str, man_path: Path, hint: str) -> dict:
    where = f"dataset {name!r}: manifest {man_path}"
    if not man_path.exists():
        raise DatasetError(f"{where} is missing; {hint}")
    if not man_path.is_file():
        raise DatasetError(f"{where} is not a file; {hint}")
    try:
        raw = man_path.read_bytes()
    except OSError as exc:
        raise DatasetError(f"{where} cannot be read ({exc.strerror or exc}); {hint}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DatasetError(f"{where} is not UTF-8 text ({exc.reason} at byte {exc.start}); {hint}") from None
    try:
        manifest = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DatasetError(f"{where} is not valid JSON ({exc}); {hint}") from None
    if not isinstance(manifest, dict):
        raise DatasetError(f"{where} must hold a JSON object; it holds a {type(manifest).__name__}; {hint}")
    problems = []
    if not isinstance(manifest.get("file"), str) or not _valid_file_name(name, manifest["file"]):
        problems.append(f"'file' must name {name}.npz or {name}.<sha8>.npz (received {manifest.get('file')!r})")
    sha = manifest.get("sha256")
    if not isinstance(sha, str) or re.fullmatch(r"[0-9a-f]{64}", sha) is None:
        problems.append(f"'sha256' must be 64 hex digits (received {sha!r})")
    arrays = manifest.get("arrays")
    if not isinstance(arrays, dict) or not arrays:
        problems.append("'arrays' must map array names to {shape, dtype}")
    else:
        for k, v in arrays.items():
            if (not isinstance(v, dict) or not isinstance(v.get("shape"), list)
                    or not all(isinstance(d, int) and not isinstance(d, bool) and d >= 0 for d in v["shape"])
                    or not isinstance(v.get("dtype"), str)):
                problems.append(f"'arrays'[{k!r}] must be {{'shape': [int, ...], 'dtype': str}} (received {v!r})")
                break
    if "bytes" in manifest and (not isinstance(manifest["bytes"], int) or isinstance(manifest["bytes"], bool)):
        problems.append(f"'bytes' must be an integer (received {manifest['bytes']!r})")
    if problems:
        raise DatasetError(f"{where} is malformed: {'; '.join(problems)}; {hint}")
    return manifest


def load_dataset(name: str, *, folder: str | Path | None = None, verify: bool = True) -> Dataset:
    """Load dataset ``name``: read its manifest, then the data file it references, and check the
    file against it.

    Parameters
    ----------
    name : str
        The dataset's file stem (``kaboli_ral``).
    folder : path, optional
        Defaults to the workbook's ``datasets/``.
    verify : bool
        Check the sha256 of the data file (size, array names, shapes and dtypes are always checked).

    Raises
    ------
    DatasetError
        When the manifest or the data file is missing, not a file, unreadable or corrupt, the
        manifest is not a JSON object of the expected form, or the data file does not match it
        (size, checksum, array names, shapes, dtypes). The message names the file, what is wrong
        and how to regenerate it.
    """
    _check_name(name)
    hint = _hint(name, folder)
    folder_p = _folder(folder)
    man_path = folder_p / f"{name}.json"
    manifest = _read_manifest(name, man_path, hint)
    npz_path = folder_p / manifest["file"]
    where = f"dataset {name!r}: data file {npz_path}"
    if not npz_path.exists():
        raise DatasetError(f"{where} (named by {man_path.name}) is missing; {hint}")
    if not npz_path.is_file():
        raise DatasetError(f"{where} is not a file; {hint}")
    try:
        size = npz_path.stat().st_size
        if "bytes" in manifest and size != manifest["bytes"]:
            raise DatasetError(f"{where} has {size} bytes where the manifest says {manifest['bytes']} "
                               f"(truncated or replaced); {hint}")
        if verify:
            digest = sha256_of(npz_path)
            if digest != manifest["sha256"]:
                raise DatasetError(
                    f"dataset {name!r}: checksum mismatch for {npz_path} (manifest {manifest['sha256']}, "
                    f"file {digest}); the file is corrupt or was changed; {hint}")
        with np.load(npz_path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except DatasetError:
        raise
    except (OSError, EOFError, ValueError, KeyError, zipfile.BadZipFile, zlib.error, NotImplementedError) as exc:
        raise DatasetError(f"{where} cannot be read as an npz archive ({type(exc).__name__}: {exc}); {hint}") from None
    expected = manifest["arrays"]
    if set(expected) != set(arrays):
        missing, extra = sorted(set(expected) - set(arrays)), sorted(set(arrays) - set(expected))
        raise DatasetError(f"{where}: arrays do not match the manifest (missing {missing}, unexpected {extra}); {hint}")
    wrong = [f"{k}: {list(a.shape)} {a.dtype} (manifest {expected[k]['shape']} {expected[k]['dtype']})"
             for k, a in sorted(arrays.items())
             if list(a.shape) != expected[k]["shape"] or str(a.dtype) != expected[k]["dtype"]]
    if wrong:
        raise DatasetError(f"{where}: shapes or dtypes do not match the manifest ({'; '.join(wrong)}); {hint}")
    return Dataset(name, arrays, manifest)
