import re
from pathlib import Path


from tactile_lib import cli
from tactile_lib.bench import BenchResult, format_bench

ROOT = Path(__file__).resolve().parents[1]


def test_unknown_notebook_lists_valid(capsys):
    assert cli.main(["run", "42_nope"]) == 2
    assert "valid names: 00_start_here" in capsys.readouterr().err


def test_unknown_scale_lists_valid(capsys):
    assert cli.main(["run", "--scale", "huge"]) == 2
    assert "default" in capsys.readouterr().err


def test_unknown_dataset(capsys):
    assert cli.main(["datasets", "nope"]) == 2
    assert "kaboli_ral" in capsys.readouterr().err


def test_check_passes_on_committed_notebooks(capsys):
    assert cli.main(["check"]) == 0


def test_bench_table_formats_ratios():
    rows = [("x", BenchResult("fast thing", 2.0, "ms", 5.0, False, "issue target")),
            ("x", BenchResult("slow thing", 10.0, "× real time", 20.0, True, "issue target")), ("y", "no benchmarks yet")]
    text = format_bench(rows)
    assert "2.50×  meets" in text and "0.50×  MISSES" in text and "no benchmarks yet" in text


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci/run").read_text()
    readme = (ROOT / "README.md").read_text()
    match = re.search(r"^TEST_COMMAND='(.+)'$", ci, flags=re.M)
    assert match, ".ci/run must define TEST_COMMAND='...'"
    assert match.group(1) in readme


def test_every_registered_benchmark_module_exists():
    import importlib

    from tactile_lib.bench import BENCHMARK_MODULES

    for chapter, module in BENCHMARK_MODULES.items():
        assert callable(importlib.import_module(module).benchmarks), chapter


def test_run_benchmarks_reports_missing_modules(monkeypatch):
    from tactile_lib import bench

    monkeypatch.setattr(bench, "BENCHMARK_MODULES", {"99 nothing": "tactile_lib.no_such_bench"})
    assert bench.run_benchmarks() == [("99 nothing", "no benchmarks yet (tactile_lib.no_such_bench)")]
