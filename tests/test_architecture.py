"""DESIGN.md's dependency direction, checked on the source: runtime <- sim <- features <-
algorithms <- experiments / recording / viz. The algorithm packages take arrays: they never import
the simulator or pybullet, so they run unchanged on a user's real recordings."""

import ast
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[1] / "tactile_lib"
ALGORITHMS = ("features", "pretouch", "active", "transfer", "recognition", "visuotactile")
# bench modules time whole scenarios and sit beside the command that runs them, above everything
EXEMPT = {"bench.py"}


def _imports(path: Path) -> set[str]:
    """Absolute names of the tactile_lib modules and third-party packages a file imports."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = ".".join(path.relative_to(LIB.parent).with_suffix("").parts[:-1])
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.add(mod)
    return out


def _files(sub: str):
    folder = LIB / sub
    return [p for p in folder.rglob("*.py") if p.name not in EXEMPT] if folder.is_dir() else []


def test_import_parser_resolves_relative_imports(tmp_path):
    names = _imports(LIB / "experiments" / "pretouch.py")
    assert "tactile_lib.sim.world" in names and "tactile_lib.pretouch" in names


@pytest.mark.parametrize("sub", [s for s in ALGORITHMS if (LIB / s).is_dir()])
def test_algorithms_never_import_the_simulator(sub):
    for path in _files(sub):
        bad = {m for m in _imports(path) if m.startswith(("tactile_lib.sim", "pybullet"))}
        assert not bad, f"{path.relative_to(LIB)} imports {sorted(bad)}"


def test_simulator_imports_no_algorithm_or_higher_layer():
    higher = tuple(f"tactile_lib.{s}" for s in ALGORITHMS + ("experiments", "recording", "viz", "datasets"))
    for path in _files("sim"):
        bad = {m for m in _imports(path) if m.startswith(higher)}
        assert not bad, f"{path.relative_to(LIB)} imports {sorted(bad)}"


def test_runtime_and_skin_spec_are_the_bottom():
    for name in ("runtime.py", "skin_spec.py"):
        mods = {m for m in _imports(LIB / name) if m.startswith("tactile_lib")}
        assert mods <= {"tactile_lib.runtime", "tactile_lib"}, (name, mods)
