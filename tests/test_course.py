"""tactile_lib.course: the nbgrader course built from the chapters and their graders.

The build itself needs only nbformat and runs everywhere. The nbgrader checks need nbgrader (in
environment.lock, dev extra) and are skipped, saying so, where it is not installed:

* every chapter: ``nbgrader generate_assignment`` succeeds (nbgrader's API in this process, one
  start-up for all chapters) and the release holds no reference answer (no solution region, no
  hidden test, none of the reference answers' source lines);
* chapter 00 (the fast one): ``nbgrader autograde`` gives full marks on the autograded cells to
  the release with the reference answers filled in and zero to the untouched release, without an
  error;
* every chapter's autograde is opt-in (it runs every chapter's experiments, minutes):
  ``TACTILE_COURSE_ALL=1 python -m pytest tests/test_course.py``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

from tactile_lib import course, exercises as E
from tactile_lib.runtime import NOTEBOOKS_DIR

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = [nb.stem for nb in course.chapter_notebooks()]

try:
    import nbgrader  # noqa: F401

    HAVE_NBGRADER = True
except ImportError:
    HAVE_NBGRADER = False
needs_nbgrader = pytest.mark.skipif(
    not HAVE_NBGRADER, reason="nbgrader is not installed (it is in environment.lock's dev extra; CI has it)")


def _nbgrader(course_dir: Path, *args: str, timeout: int = 900) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    # nbgrader runs `alembic` from PATH; the kernel it starts imports tactile_lib from this tree
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env["TACTILE_RERUN"] = "off"
    env.setdefault("TACTILE_SCALE", "default")
    return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course_dir, env=env,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    directory = tmp_path_factory.mktemp("course")
    return course.build_course(directory)


# -------------------------------------------------------------------------------- the build
def test_build_writes_config_and_one_assignment_per_chapter_with_exercises(built):
    root = built.directory
    config = (root / "nbgrader_config.py").read_text()
    assert "c.CourseDirectory.course_id = 'tactile_workbook'" in config and "c.Execute.timeout" in config
    assert set(built.assignments) == set(CHAPTERS), built.skipped
    for stem, ids in built.assignments.items():
        assert (root / "source" / stem / f"{stem}.ipynb").exists()
        assert len(ids) >= 3 and built.points[stem][0] > 0


@pytest.mark.parametrize("stem", CHAPTERS)
def test_every_chapter_has_numeric_code_and_open_exercises_with_references(built, stem):
    chapter = stem[:2]
    assert any(m.endswith(f"ch{chapter}_course") for m in course.grader_modules(chapter)), \
        f"no tactile_lib/graders/ch{chapter}_course.py (a code exercise and an open question; see ch00_course.py)"
    kinds = {E._get(i).kind for i in built.assignments[stem]}
    assert {"answer", "code", "open"} <= kinds, f"{stem} lacks an exercise kind: {kinds}"
    missing = {k: v for k, v in built.skipped.items() if k.startswith(chapter + ".")}
    assert not missing, f"{stem}: exercises without a reference answer: {missing}"
    assert built.points[stem][1] > 0


def _cells(path):
    return nbformat.read(str(path), as_version=4).cells


def test_course_notebook_keeps_the_chapter_and_replaces_the_check_cell(built):
    stem = CHAPTERS[0]
    original = _cells(NOTEBOOKS_DIR / f"{stem}.ipynb")
    cells = _cells(built.directory / "source" / stem / f"{stem}.ipynb")
    kept = [c.source for c in original if not (c.cell_type == "code" and "check(" in c.source)]
    assert [c.source for c in cells[: len(kept)]] == kept          # narrative and library calls unchanged
    graded = [c for c in cells if "nbgrader" in c.metadata]
    ids = [c.metadata.nbgrader["grade_id"] for c in graded]
    assert len(ids) == len(set(ids))
    tests = [c for c in graded if c.metadata.nbgrader["grade"] and c.cell_type == "code"]
    assert sum(c.metadata.nbgrader["points"] for c in tests) == built.points[stem][0]
    solutions = [c for c in graded if c.metadata.nbgrader["solution"] and c.cell_type == "code"]
    assert all("### BEGIN SOLUTION" in c.source and "### END SOLUTION" in c.source for c in solutions)
    manual = [c for c in graded if c.cell_type == "markdown" and c.metadata.nbgrader["grade"]]
    assert manual and all(c.metadata.nbgrader["solution"] for c in manual)


def test_reference_solutions_pass_their_own_tests_in_process(built):
    """Executing each solution cell and then its test cell in a namespace raises nothing."""
    for stem in built.assignments:
        cells = _cells(built.directory / "source" / stem / f"{stem}.ipynb")
        ns: dict = {}
        for c in cells:
            meta = c.metadata.get("nbgrader")
            if c.cell_type == "code" and meta and (meta["solution"] or meta["grade"]):
                exec(compile(c.source, f"<{meta['grade_id']}>", "exec"), ns)


def test_hidden_case_literals_reproduce_the_reference():
    for chapter in sorted({s[:2] for s in CHAPTERS}):
        for ex in course.load_exercises(chapter):
            if ex.kind != "code":
                continue
            for args in ex.cases + ex.hidden_cases:
                again = eval(f"({', '.join(course._literal(a) for a in args)},)", {"np": np})
                np.testing.assert_array_equal(np.asarray(ex.solution(*again)), np.asarray(ex.solution(*args)))


def test_chapter_selection_and_errors(tmp_path):
    b = course.build_course(tmp_path / "c", chapters=["0"])
    assert list(b.assignments) == [CHAPTERS[0]]
    with pytest.raises(ValueError, match="no notebook matches"):
        course.build_course(tmp_path / "d", chapters=["99"])
    with pytest.raises(ValueError, match="timeout"):
        course.build_course(tmp_path / "e", timeout=0)
    (tmp_path / "file").write_text("x")
    with pytest.raises(ValueError, match="not a folder"):
        course.build_course(tmp_path / "file")


def test_a_chapter_without_graders_is_skipped_with_its_reason(tmp_path):
    nbs = tmp_path / "notebooks"
    nbs.mkdir()
    shutil.copy(NOTEBOOKS_DIR / f"{CHAPTERS[0]}.ipynb", nbs)
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# 98 · nothing graded")])
    nbformat.write(nb, str(nbs / "98_ungraded.ipynb"))
    b = course.build_course(tmp_path / "c", notebooks_dir=nbs)
    assert list(b.assignments) == [CHAPTERS[0]]
    assert "98_ungraded" in b.skipped and "no graded exercises" in b.skipped["98_ungraded"]


def test_cli_course_build(tmp_path, capsys):
    from tactile_lib.cli import main

    assert main(["course", "build", str(tmp_path / "c"), CHAPTERS[0]]) == 0
    out = capsys.readouterr().out
    assert CHAPTERS[0] in out and "nbgrader generate_assignment" in out
    assert main(["course", "build", str(tmp_path / "d"), "99"]) == 2


# ---------------------------------------------------------------------------------- nbgrader
def _solution_lines(source_nb: Path) -> list[str]:
    """Every non-trivial line inside a solution region or a hidden-test region of the source."""
    out = []
    for c in _cells(source_nb):
        meta = c.metadata.get("nbgrader", {})
        inside = False
        for line in c.source.splitlines():
            s = line.strip()
            if s in ("### BEGIN SOLUTION", "### BEGIN HIDDEN TESTS"):
                inside = True
            elif s in ("### END SOLUTION", "### END HIDDEN TESTS"):
                inside = False
            elif inside and len(s) > 12 and not s.startswith("#"):
                out.append(s)
        if c.cell_type == "markdown" and meta.get("solution"):
            out.append(c.source.strip()[:80])            # the model answer of an open question
    return out


def _generate_all(root: Path, names, monkeypatch) -> dict:
    """``nbgrader generate_assignment NAME`` for every name, in this process (nbgrader's own API, the
    code the command runs, with the course's nbgrader_config.py): one start-up instead of one per chapter."""
    from nbgrader.apps import NbGraderAPI
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config.loader import PyFileConfigLoader

    monkeypatch.setenv("PATH", str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))
    config = PyFileConfigLoader("nbgrader_config.py", path=str(root)).load_config()
    api = NbGraderAPI(coursedir=CourseDirectory(root=str(root), config=config), config=config)
    return {name: api.generate_assignment(name, force=True) for name in names}


@needs_nbgrader
def test_generate_assignment_for_every_chapter_releases_no_answer(built, monkeypatch):
    root = built.directory
    results = _generate_all(root, list(built.assignments), monkeypatch)
    for stem, res in results.items():
        assert res["success"], f"{stem}: {res.get('error')} {res.get('log')}"
        release = root / "release" / stem / f"{stem}.ipynb"
        text = release.read_text()
        for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS"):
            assert marker not in text, f"{stem}: {marker} left in the release"
        sources = "\n".join(c.source for c in _cells(release))
        leaked = [line for line in _solution_lines(root / "source" / stem / f"{stem}.ipynb") if line in sources]
        assert not leaked, f"{stem}: reference answers in the release: {leaked[:3]}"
        assert "YOUR CODE HERE" in sources and "YOUR ANSWER HERE" in sources


def _autograde(built, stem: str) -> dict[str, tuple[float, float]]:
    """Autograde a reference submission and the untouched release of ``stem``; code scores per student."""
    from nbgrader.api import Gradebook

    root = built.directory
    if not (root / "release" / stem).exists():
        res = _nbgrader(root, "generate_assignment", stem, "--force")
        assert res.returncode == 0, res.stdout + res.stderr
    release = root / "release" / stem / f"{stem}.ipynb"
    for student in ("reference", "untouched"):
        (root / "submitted" / student / stem).mkdir(parents=True, exist_ok=True)
    nbformat.write(course.reference_submission(root / "source" / stem / f"{stem}.ipynb", release),
                   str(root / "submitted" / "reference" / stem / f"{stem}.ipynb"))
    shutil.copy(release, root / "submitted" / "untouched" / stem / f"{stem}.ipynb")
    res = _nbgrader(root, "autograde", stem, "--create", "--force")
    assert res.returncode == 0, res.stdout + res.stderr
    assert "ERROR" not in res.stdout + res.stderr, res.stdout + res.stderr
    scores = {}
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        for student in ("reference", "untouched"):
            sub = gb.find_submission(stem, student)
            scores[student] = (sub.code_score, sub.max_code_score)
    return scores


@needs_nbgrader
def test_autograde_chapter_00_full_marks_for_reference_zero_for_untouched(built):
    stem = CHAPTERS[0]
    scores = _autograde(built, stem)
    auto = built.points[stem][0]
    assert scores["reference"] == (auto, auto)
    assert scores["untouched"] == (0, auto)


@needs_nbgrader
@pytest.mark.skipif(os.environ.get("TACTILE_COURSE_ALL") != "1",
                    reason="opt-in (runs every chapter's experiments): TACTILE_COURSE_ALL=1")
@pytest.mark.parametrize("stem", CHAPTERS[1:])
def test_autograde_every_chapter(built, stem):
    scores = _autograde(built, stem)
    auto = built.points[stem][0]
    assert scores["reference"] == (auto, auto)
    assert scores["untouched"] == (0, auto)


def test_release_metadata_is_valid_json_for_nbgrader(built):
    for stem in built.assignments:
        nb = json.loads((built.directory / "source" / stem / f"{stem}.ipynb").read_text())
        nbformat.validate(nbformat.from_dict(nb))
