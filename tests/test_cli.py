import re
from pathlib import Path

import pytest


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


def test_every_discovered_benchmark_module_defines_benchmarks():
    import importlib

    from tactile_lib.bench import benchmark_modules

    modules = benchmark_modules()
    assert {"01 skin", "02 pretouch", "03 active", "07 grasp"} <= set(modules)
    for chapter, module in modules.items():
        assert callable(importlib.import_module(module).benchmarks), chapter


def test_run_benchmarks_rejects_unknown_chapters():
    from tactile_lib import bench

    with pytest.raises(ValueError, match="no benchmarks match .*nosuch.*valid chapters: 01 skin"):
        bench.run_benchmarks(["nosuch"])
