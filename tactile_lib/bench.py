"""The benchmark command's registry: ``tactile-workbook bench`` runs every chapter's benchmarks and
prints a ratio table (measured against a naive reference or a paper's figure / target).

A chapter adds benchmarks by giving a module in :data:`BENCHMARK_MODULES` a function
``benchmarks(quick: bool) -> list[BenchResult]``. Modules that do not exist yet are listed as
missing, not an error. Timings are never asserted in tests: this command is where speed targets
are checked.
"""

from __future__ import annotations

import importlib
import time
from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["BenchResult", "BENCHMARK_MODULES", "timeit", "run_benchmarks", "format_bench"]

#: chapter -> module that defines ``benchmarks(quick)``.
BENCHMARK_MODULES: dict[str, str] = {
    "01 skin simulation": "tactile_lib.sim.bench",
    "02 pre-touch": "tactile_lib.pretouch.bench",
    "03-04 active learning": "tactile_lib.active.bench",
    "07 grasp recognition": "tactile_lib.recognition.bench",
}


@dataclass(frozen=True)
class BenchResult:
    """One benchmark figure.

    Attributes
    ----------
    name : str
        What was measured.
    value : float
        The measurement, in ``unit``.
    unit : str
        e.g. ``"ms"``, ``"s"``, ``"× real time"``.
    target : float
        The target or reference figure in the same unit.
    higher_is_better : bool
        Whether larger ``value`` is better (speed-ups, real-time factors) or smaller (latencies).
    reference : str
        Where the target comes from (an issue's target, a paper's figure, a naive implementation).
    """

    name: str
    value: float
    unit: str
    target: float
    higher_is_better: bool
    reference: str

    @property
    def ratio(self) -> float:
        """How many times better than the target (>= 1 meets it)."""
        if self.higher_is_better:
            return self.value / self.target if self.target else float("inf")
        return self.target / self.value if self.value else float("inf")

    @property
    def meets(self) -> bool:
        return self.ratio >= 1.0


def timeit(fn: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls, over ``repeat`` tries, in seconds per call."""
    best = float("inf")
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        for _ in range(max(1, number)):
            fn()
        best = min(best, (time.perf_counter() - t0) / max(1, number))
    return best


def run_benchmarks(chapters: list[str] | None = None, *, quick: bool = False) -> list[tuple[str, BenchResult | str]]:
    """Run the registered benchmarks; returns (chapter, result-or-message) pairs."""
    out: list[tuple[str, BenchResult | str]] = []
    for chapter, module in BENCHMARK_MODULES.items():
        if chapters and not any(c in chapter for c in chapters):
            continue
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name and module.startswith(exc.name):
                out.append((chapter, f"no benchmarks yet ({module})"))
                continue
            raise
        for res in mod.benchmarks(quick):
            out.append((chapter, res))
    return out


def format_bench(rows: list[tuple[str, BenchResult | str]]) -> str:
    lines = [f"{'chapter':<22} {'benchmark':<52} {'measured':>14} {'target':>14}  {'ratio':>7}  verdict",
             "-" * 125]
    for chapter, r in rows:
        if isinstance(r, str):
            lines.append(f"{chapter:<22} {r}")
            continue
        tgt = ("≥ " if r.higher_is_better else "≤ ") + f"{r.target:.4g} {r.unit}"
        lines.append(
            f"{chapter:<22} {r.name[:52]:<52} {r.value:>9.4g} {r.unit:<4} {tgt:>14}  {r.ratio:>6.2f}×  "
            f"{'meets' if r.meets else 'MISSES'} ({r.reference})"
        )
    return "\n".join(lines)
