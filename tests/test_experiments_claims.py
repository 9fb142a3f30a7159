"""The claims registry: three verdicts, persistence under concurrent writers, bad input."""

import json
import subprocess
import sys

import numpy as np
import pytest

from tactile_lib import experiments as ex
from tactile_lib.experiments import claims as cl


def test_register_claim_persists_and_replaces(tmp_path, monkeypatch):
    f = tmp_path / "claims.json"
    monkeypatch.setenv("TACTILE_CLAIMS_FILE", str(f))
    ex.clear_claims()
    ex.register_claim("kaboli-ral", "entropy lower", "≈30 %", 0.25, True, criterion="active < uniform")
    ex.register_claim("kaboli-ral", "entropy lower", "≈30 %", 0.5, False)
    ex.register_claim("kirby-uskin", "RF best", "72 %", np.float64(0.61234), verdict="direction only",
                      interval=(0.01, 0.2))
    claims = ex.load_claims(f)
    assert [(c.claim, c.measured, c.verdict) for c in claims] == [
        ("entropy lower", "0.5", "does not hold"), ("RF best", "0.612", "direction only")]
    assert [c.holds for c in claims] == [False, False]
    assert claims[1].interval == "[0.01, 0.2]"
    assert len(ex.registered_claims()) == 2
    assert list(ex.claims_table()["paper"]) == ["kaboli-ral", "kirby-uskin"]
    board = ex.format_scoreboard(claims)
    assert "DOES NOT HOLD" in board and "direction only" in board and "[0.01, 0.2]" in board
    assert "0 hold, 1 direction only, 1 do not hold" in board
    assert json.loads(f.read_text())[0]["paper"] == "kaboli-ral"


@pytest.mark.parametrize("measured,paper,interval,verdict", [
    (0.30, 0.30, None, "holds"),
    (0.15, 0.30, None, "holds"),            # exactly half the paper's size
    (0.149, 0.30, None, "direction only"),
    (0.0, 0.30, None, "does not hold"),
    (-0.1, 0.30, None, "does not hold"),
    (0.40, 0.30, (0.1, 0.7), "holds"),
    (0.40, 0.30, (-0.05, 0.8), "does not hold"),   # interval includes zero: no gain
    (0.05, 0.30, (0.01, 0.09), "direction only"),
])
def test_judge_gain(measured, paper, interval, verdict):
    assert ex.judge_gain(measured, paper, interval=interval) == verdict


def test_judge_level():
    assert ex.judge_level(0.64, (0.60, 0.68)) == "holds"
    assert ex.judge_level(0.55, (0.60, 0.68)) == "does not hold"
    assert ex.judge_level(0.55, (0.60, 0.68), paper_direction=0.5) == "direction only"
    assert ex.judge_level(0.45, (0.60, 0.68), paper_direction=0.5) == "does not hold"


@pytest.mark.parametrize("call,exc,match", [
    (lambda: ex.judge_gain(float("nan"), 0.3), ValueError, "measured must be finite"),
    (lambda: ex.judge_gain(0.1, 0.0), ValueError, "positive size"),
    (lambda: ex.judge_gain(0.1, 0.3, interval=(0.2, 0.1)), ValueError, "low <= high"),
    (lambda: ex.judge_gain("a", 0.3), TypeError, "real number"),
    (lambda: ex.judge_level(0.5, (0.7, 0.6)), ValueError, "low <= high"),
    (lambda: ex.judge_level(0.5, (0.7,)), ValueError, "band"),
])
def test_judges_reject_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_register_claim_bad_input(monkeypatch):
    monkeypatch.delenv("TACTILE_CLAIMS_FILE", raising=False)
    with pytest.raises(ValueError, match="paper"):
        ex.register_claim("", "c", 1, 1, True)
    with pytest.raises(TypeError, match="holds"):
        ex.register_claim("p", "c", 1, 1, "yes")
    with pytest.raises(ValueError, match="finite"):
        ex.register_claim("p", "c", 1, float("nan"), True)
    with pytest.raises(ValueError, match="verdict must be one of"):
        ex.register_claim("p", "c", 1, 1, verdict="maybe")
    with pytest.raises(ValueError, match="give a verdict"):
        ex.register_claim("p", "c", 1, 1)
    with pytest.raises(ValueError, match="qualitative claim needs holds"):
        ex.register_claim("p", "c", 1, 1, verdict="qualitative")


def test_qualitative_claims_show_whether_observed(monkeypatch):
    monkeypatch.delenv("TACTILE_CLAIMS_FILE", raising=False)
    c = ex.register_claim("p", "q", "no number", "seen", True, verdict="qualitative")
    assert c.verdict == "qualitative" and c.holds
    assert "holds (qualitative)" in ex.format_scoreboard([c])


def test_load_claims_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        ex.load_claims(tmp_path / "none.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ValueError, match="not valid JSON"):
        ex.load_claims(tmp_path / "bad.json")
    (tmp_path / "list.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match="JSON list of claim objects"):
        ex.load_claims(tmp_path / "list.json")
    (tmp_path / "utf.json").write_bytes(b"\xff\xfe[")
    with pytest.raises(ValueError, match="not valid JSON"):
        ex.load_claims(tmp_path / "utf.json")


def test_two_processes_writing_one_claims_file_keep_every_claim(tmp_path):
    f = tmp_path / "claims.json"
    code = ("import sys\nfrom tactile_lib.experiments import register_claim\n"
            "for i in range(40):\n    register_claim('p', f'{sys.argv[1]}-{i}', 1, i, True)\n")
    env = {"TACTILE_CLAIMS_FILE": str(f), "PATH": "", "PYTHONPATH": ":".join(sys.path)}
    procs = [subprocess.Popen([sys.executable, "-c", code, tag], env=env) for tag in ("a", "b")]
    assert [p.wait(timeout=120) for p in procs] == [0, 0]
    assert len(ex.load_claims(f)) == 80


def test_empty_scoreboard():
    assert ex.format_scoreboard([]) == "No claims registered."


def test_verdicts_are_the_designs_three_plus_qualitative():
    assert cl.VERDICTS == ("holds", "direction only", "does not hold", "qualitative")


def test_scoreboard_markdown_lists_every_claim_with_its_verdict(tmp_path, monkeypatch):
    monkeypatch.delenv("TACTILE_CLAIMS_FILE", raising=False)
    a = ex.register_claim("kaboli-ral", "a | b", "≈30 %", 0.12, verdict="direction only", interval=(0.02, 0.2))
    b = ex.register_claim("kirby-uskin", "RF best", "72 %", 0.9, True)
    md = ex.scoreboard_markdown([a, b], scale="default")
    rows = [line for line in md.splitlines() if line.startswith("| kaboli") or line.startswith("| kirby")]
    assert len(rows) == 2 and "a \\| b" in rows[0] and "direction only" in rows[0] and "[0.02, 0.2]" in rows[0]
    assert "scale `default`" in md and "2 claims: 1 hold, 1 direction only" in md
    path = ex.write_scoreboard(tmp_path / "figs" / "scoreboard.md", [a, b], scale="paper")
    assert path.read_text(encoding="utf-8") == ex.scoreboard_markdown([a, b], scale="paper")
    with pytest.raises(ValueError, match="scale"):
        ex.scoreboard_markdown([a], scale="")
