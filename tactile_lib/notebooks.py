"""The workbook's notebooks: discovery, the output policy, and headless execution (nbclient).

Policy (DESIGN.md, Notebooks): a committed notebook keeps no outputs and no execution counts
except in code cells whose source contains ``# NBVAL_CHECK_OUTPUT``, and never embeds an image.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass
from pathlib import Path

from .runtime import NOTEBOOKS_DIR, PROJECT_ROOT, SCALES, WORKBOOK_FOUND, resolve_scale

__all__ = [
    "CHECK_MARK",
    "EXECUTED_DIR",
    "list_notebooks",
    "resolve_notebooks",
    "policy_violations",
    "strip_outputs",
    "NotebookRun",
    "execute_notebook",
    "refresh_check_outputs",
]

CHECK_MARK = "# NBVAL_CHECK_OUTPUT"
#: Executed copies, claims files and default-scale figures (git-ignored).
EXECUTED_DIR: Path = PROJECT_ROOT / ".executed"


def list_notebooks(folder: str | Path | None = None) -> list[Path]:
    """The chapter notebooks in reading order (``NN_name.ipynb``, sorted)."""
    folder = Path(folder) if folder is not None else NOTEBOOKS_DIR
    return sorted(p for p in folder.glob("[0-9][0-9]_*.ipynb") if p.is_file())


def resolve_notebooks(names: list[str] | None, folder: str | Path | None = None) -> list[Path]:
    """Map user-given names (``02``, ``02_pretouch_exploration``, ``…ipynb`` or a path) to notebooks.

    A name with a folder part (``path/to/02_x.ipynb``) is that file, which must exist; a bare name
    is looked up among the workbook's notebooks.

    Raises
    ------
    ValueError
        For a path that does not exist, or a name that matches no notebook (or several), listing the
        valid names.
    """
    available = list_notebooks(folder)
    if not names:
        return available
    out = []
    for name in names:
        if not isinstance(name, (str, Path)) or not str(name).strip():
            raise ValueError(f"notebook names must be non-empty strings; received {name!r}")
        given = Path(name).expanduser()
        if given.parent != Path(".") or given.is_absolute():
            if not given.is_file() or given.suffix != ".ipynb":
                raise ValueError(f"{str(name)!r}: no notebook file at {given.resolve()}")
            out.append(given.resolve())
            continue
        stem = Path(name).name.removesuffix(".ipynb")
        hits = [p for p in available if p.stem == stem] or [p for p in available if p.stem.split("_", 1)[0] == stem]
        if len(hits) != 1:
            valid = ", ".join(p.stem for p in available) or "(none)"
            why = "matches several notebooks" if hits else "is not a notebook of the workbook"
            raise ValueError(f"{name!r} {why}; valid names: {valid}")
        out.append(hits[0])
    return out


def _source(cell: dict) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else str(src)


def policy_violations(notebook: dict | str | Path) -> list[str]:
    """Violations of the output policy in a notebook (a path or a parsed nbformat dict).

    Returns a list of human-readable messages; empty when the notebook complies.
    """
    if isinstance(notebook, (str, Path)):
        path = Path(notebook)
        try:
            nb = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            return [f"{path.name}: not valid notebook JSON ({exc})"]
        label = path.name
    elif isinstance(notebook, dict):
        nb, label = notebook, "notebook"
    else:
        raise TypeError(f"notebook must be a path or a dict; received {type(notebook).__name__}")
    bad = []
    for i, cell in enumerate(nb.get("cells", [])):
        if cell.get("cell_type") != "code":
            if cell.get("outputs"):
                bad.append(f"{label}: cell {i} ({cell.get('cell_type')}) has outputs")
            continue
        marked = CHECK_MARK in _source(cell)
        outs = cell.get("outputs", [])
        if outs and not marked:
            bad.append(f"{label}: cell {i} keeps outputs but is not marked {CHECK_MARK}")
        if cell.get("execution_count") is not None and not marked:
            bad.append(f"{label}: cell {i} has an execution count but is not marked {CHECK_MARK}")
        for out in outs:
            data = out.get("data", {})
            if any(k.startswith("image/") for k in data) or "text/html" in data and "<img" in "".join(data["text/html"]):
                bad.append(f"{label}: cell {i} embeds an image")
    return bad


def strip_outputs(nb: dict) -> dict:
    """Return ``nb`` with outputs and execution counts removed from unmarked cells (in place)."""
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "code" and CHECK_MARK not in _source(cell):
            cell["outputs"] = []
            cell["execution_count"] = None
    return nb


@dataclass(frozen=True)
class NotebookRun:
    """Outcome of executing one notebook."""

    notebook: Path
    executed_copy: Path
    claims_file: Path
    seconds: float
    ok: bool
    error: str = ""


def execute_notebook(path: str | Path, *, scale: str = "default", timeout: int = 900,
                     out_dir: str | Path | None = None) -> NotebookRun:
    """Execute one notebook headless with nbclient, in its own folder, at ``scale``.

    The kernel is started with an environment that sets ``TACTILE_SCALE``, ``TACTILE_NOTEBOOK``
    (the stem) and ``TACTILE_CLAIMS_FILE`` (``<out_dir>/claims/<stem>.json``, emptied first) —
    passed to the kernel explicitly; this process's ``os.environ`` is not changed. The executed
    copy is written to ``<out_dir>/<stem>.ipynb`` even when a cell fails.
    """
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no notebook at {path}")
    if not isinstance(scale, str) or scale.strip().lower() not in SCALES:
        raise ValueError(f"scale must be one of {', '.join(SCALES)}; received {scale!r}")
    out_dir = Path(out_dir) if out_dir is not None else EXECUTED_DIR
    (out_dir / "claims").mkdir(parents=True, exist_ok=True)
    claims = out_dir / "claims" / f"{path.stem}.json"
    claims.unlink(missing_ok=True)
    executed = out_dir / f"{path.stem}.ipynb"
    nb = nbformat.read(path, as_version=4)
    env = {**os.environ, "TACTILE_SCALE": resolve_scale(scale), "TACTILE_NOTEBOOK": path.stem,
           "TACTILE_CLAIMS_FILE": str(claims.resolve())}
    env.setdefault("MPLBACKEND", "Agg")
    # The studies fit many small models: one BLAS/OpenMP thread each is fastest and makes the timings
    # the same as under the test command (tests/conftest.py pins them too). An explicit setting wins.
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(var, "1")
    if WORKBOOK_FOUND and "TACTILE_HOME" not in env and "TACTILE_ROOT" not in env:
        env["TACTILE_HOME"] = str(PROJECT_ROOT)        # a notebook outside the checkout finds its data
    t0 = time.perf_counter()
    ok, error = True, ""
    try:
        client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        client.execute(env=env)
    except CellExecutionError as exc:
        ok, error = False, str(exc)
    except Exception as exc:  # a dead kernel, a timeout outside a cell: a failed run, never a pass
        ok, error = False, f"{type(exc).__name__}: {exc}"
    finally:
        nbformat.write(nb, executed)
    return NotebookRun(path, executed, claims, time.perf_counter() - t0, ok, error)


def refresh_check_outputs(path: str | Path, *, timeout: int = 900) -> NotebookRun:
    """Execute ``path`` at default scale and write it back with outputs kept only in the
    ``# NBVAL_CHECK_OUTPUT`` cells (the committed form). For authors; raises if a cell fails."""
    import nbformat

    path = Path(path)
    run = execute_notebook(path, scale="default", timeout=timeout)
    if not run.ok:
        raise RuntimeError(f"{path.name} failed; nothing written:\n{run.error}")
    nb = strip_outputs(nbformat.read(run.executed_copy, as_version=4))
    for cell in nb.cells:
        cell.get("metadata", {}).pop("execution", None)
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)
    return run
