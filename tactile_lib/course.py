"""An nbgrader course built from the workbook's chapters and their registered exercises.

``build_course(DIR)`` (``tactile-workbook course build DIR``) writes an nbgrader course
directory::

    DIR/nbgrader_config.py
    DIR/source/<stem>/<stem>.ipynb          one assignment per chapter, e.g. 03_active_touch_learning

Each chapter notebook is copied as it is — narrative, library calls, recordings — except its
workbook exercise cell (the code cell calling ``check(...)``), which is replaced by one block of
nbgrader cells per registered exercise of the chapter (:mod:`tactile_lib.exercises`):

* kind ``"answer"`` (a value computed with the library): a solution cell assigning the reference
  answer to ``answer_<NN>_<k>`` inside ``### BEGIN SOLUTION`` / ``### END SOLUTION``, then an
  autograded test cell with the exercise's points calling
  :func:`tactile_lib.exercises.assert_correct`;
* kind ``"code"`` (a function the student writes): a solution cell with the function's signature
  and docstring and the reference body inside the solution region, then an autograded test cell
  whose public cases are visible and whose hidden cases sit inside ``### BEGIN HIDDEN TESTS`` /
  ``### END HIDDEN TESTS`` (their expected values computed here from the reference);
* kind ``"open"``: a manually graded Markdown answer cell holding the model answer.

The lecturer then uses nbgrader's own commands inside ``DIR``: ``nbgrader generate_assignment
<stem>`` (the student release, without answers, in ``release/``), ``nbgrader autograde <stem>``
on ``submitted/<student>/<stem>/``, ``nbgrader generate_feedback <stem>``.

Chapters are discovered at build time: every ``notebooks/NN_*.ipynb`` whose graders
(``tactile_lib/graders/chNN.py`` and any ``chNN_*.py``, e.g. ``chNN_course.py``) register at least
one exercise becomes an assignment; others are reported as skipped, with the reason.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .exercises import Exercise, chapter_exercises, reference_source
from .runtime import NOTEBOOKS_DIR, atomic_write

__all__ = [
    "COURSE_ID",
    "CourseBuild",
    "build_course",
    "chapter_notebooks",
    "course_notebook",
    "grader_modules",
    "load_exercises",
    "reference_submission",
    "answer_variable",
    "main",
]

#: the nbgrader course id written to ``nbgrader_config.py``
COURSE_ID = "tactile_workbook"
_STEM = re.compile(r"^(\d\d)_[A-Za-z0-9_]+$")
_CHECK_CALL = re.compile(r"\bcheck\(")
_SCHEMA = 3

NBGRADER_CONFIG = '''\
# nbgrader configuration of the tactile workbook course (written by `tactile-workbook course build`).
# Run nbgrader's commands inside this folder: generate_assignment, autograde, generate_feedback.
c = get_config()  # noqa: F821

c.CourseDirectory.course_id = {course_id!r}
# The assignments are the workbook's chapter notebooks; they run their experiments when
# autograded (a few minutes each at TACTILE_SCALE=default), so give cells time.
c.Execute.timeout = {timeout}
c.ClearSolutions.code_stub = {{"python": "# YOUR CODE HERE\\nraise NotImplementedError()"}}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
'''


@dataclass(frozen=True)
class CourseBuild:
    """What :func:`build_course` wrote.

    Attributes
    ----------
    directory : Path
        The course directory.
    assignments : dict
        Assignment name (the notebook stem) -> ids of the exercises it grades.
    skipped : dict
        Notebook stem or exercise id -> why it was left out.
    points : dict
        Assignment name -> (autograded points, manually graded points).
    """

    directory: Path
    assignments: dict[str, list[str]] = field(default_factory=dict)
    skipped: dict[str, str] = field(default_factory=dict)
    points: dict[str, tuple[int, int]] = field(default_factory=dict)


# ---------------------------------------------------------------------------------- discovery
def chapter_notebooks(notebooks_dir: str | Path | None = None) -> list[Path]:
    """The chapter notebooks ``NN_name.ipynb`` in ``notebooks_dir`` (default: the workbook's), in order."""
    folder = Path(notebooks_dir) if notebooks_dir is not None else NOTEBOOKS_DIR
    if not folder.is_dir():
        raise FileNotFoundError(f"notebooks_dir {folder} is not a folder")
    return sorted(p for p in folder.glob("*.ipynb") if _STEM.match(p.stem))


def grader_modules(chapter: str) -> list[str]:
    """Module names of chapter ``chapter``'s graders: ``tactile_lib.graders.chNN`` and ``chNN_*``."""
    import tactile_lib.graders as graders

    names = [m.name for m in pkgutil.iter_modules(graders.__path__)]
    own = sorted(n for n in names if n == f"ch{chapter}" or n.startswith(f"ch{chapter}_"))
    return [f"tactile_lib.graders.{n}" for n in own]


def load_exercises(chapter: str) -> list[Exercise]:
    """Import chapter ``chapter``'s grader modules and return its registered exercises, in order."""
    for mod in grader_modules(chapter):
        importlib.import_module(mod)
    return chapter_exercises(chapter)


def answer_variable(ex: Exercise) -> str:
    """The variable an ``"answer"`` exercise's value is stored in: ``"03.1"`` -> ``answer_03_1``."""
    return "answer_" + re.sub(r"\W", "_", ex.id)


def _grade_id(ex: Exercise, part: str) -> str:
    return f"ex_{re.sub(r'[^A-Za-z0-9]', '_', ex.id)}_{part}"


# ----------------------------------------------------------------------------------- literals
def _literal(x) -> str:
    """Python source that evaluates (with ``np`` imported) to ``x``, exactly."""
    if isinstance(x, np.ndarray):
        return f"np.array({_literal(x.tolist())})"
    if isinstance(x, np.generic):
        return repr(x.item())
    if isinstance(x, (list, tuple)):
        inner = ", ".join(_literal(v) for v in x)
        return f"({inner},)" if isinstance(x, tuple) and len(x) == 1 else (
            f"({inner})" if isinstance(x, tuple) else f"[{inner}]")
    if isinstance(x, float) and not np.isfinite(x):
        return f"float({str(x)!r})"
    if x is None or isinstance(x, (bool, int, float, str)):
        return repr(x)
    raise TypeError(f"cannot write a literal for {type(x).__name__}: {x!r}")


def _call(name: str, args: tuple) -> str:
    return f"{name}({', '.join(_literal(a) for a in args)})"


# ---------------------------------------------------------------------------------- the cells
def _meta(ex: Exercise, part: str, *, grade: bool, solution: bool, locked: bool, points: int | None = None) -> dict:
    meta = {"grade": grade, "grade_id": _grade_id(ex, part), "locked": locked, "schema_version": _SCHEMA,
            "solution": solution, "task": False}
    if grade:
        meta["points"] = int(points)
    return {"nbgrader": meta}


def _points(n: int) -> str:
    return f"{n} point{'s' if n != 1 else ''}"


def _exercise_cells(ex: Exercise, imports: str) -> list:
    import nbformat

    md, code = nbformat.v4.new_markdown_cell, nbformat.v4.new_code_cell
    kind = {"answer": "autograded", "code": "autograded, a function you write", "open": "graded by hand"}[ex.kind]
    cells = [md(f"### Exercise {ex.id} ({_points(ex.points)}, {kind})\n\n{ex.question}",
                metadata=_meta(ex, "question", grade=False, solution=False, locked=True))]
    if ex.kind == "answer":
        var = answer_variable(ex)
        cells.append(code(f"# Exercise {ex.id}: store your answer in {var}\n"
                          f"### BEGIN SOLUTION\n{var} = {_literal(ex.solution)}\n### END SOLUTION",
                          metadata=_meta(ex, "answer", grade=False, solution=True, locked=False)))
        cells.append(code(f"# Exercise {ex.id}: autograder test ({_points(ex.points)})\n{imports}\n"
                          f"from tactile_lib.exercises import assert_correct\n\n"
                          f"assert_correct({ex.id!r}, {var})",
                          metadata=_meta(ex, "test", grade=True, solution=False, locked=True, points=ex.points)))
    elif ex.kind == "code":
        head, body = reference_source(ex)
        indent = re.match(r"\s*", body).group(0)
        cells.append(code(f"import numpy as np\n\n\n{head}\n{indent}### BEGIN SOLUTION\n{body}\n"
                          f"{indent}### END SOLUTION",
                          metadata=_meta(ex, "answer", grade=False, solution=True, locked=False)))
        ref = ex.solution
        tol = f"rtol={ex.rtol!r}, atol={ex.atol!r}"
        public = "\n".join(f"np.testing.assert_allclose({_call(ex.name, a)}, {_literal(_expected(ref, a))}, {tol})"
                           for a in ex.cases)
        hidden = "\n".join(f"np.testing.assert_allclose({_call(ex.name, a)}, {_literal(_expected(ref, a))}, {tol})"
                           for a in ex.hidden_cases)
        src = f"# Exercise {ex.id}: autograder test ({_points(ex.points)}); more cases are hidden\nimport numpy as np\n\n"
        src += public
        if hidden:
            src += f"\n### BEGIN HIDDEN TESTS\n{hidden}\n### END HIDDEN TESTS"
        cells.append(code(src, metadata=_meta(ex, "test", grade=True, solution=False, locked=True, points=ex.points)))
    else:  # open
        cells.append(md(str(ex.solution), metadata=_meta(ex, "answer", grade=True, solution=True, locked=False,
                                                         points=ex.points)))
    return cells


def _expected(reference, args):
    out = reference(*args)
    a = np.asarray(out, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"the reference {reference.__name__}{args!r} is not finite; choose another case")
    return a.item() if a.ndim == 0 else a


def course_notebook(notebook: str | Path, exercises: list[Exercise], *, grader_imports: list[str] | None = None):
    """The course version of a chapter notebook (an ``nbformat`` notebook).

    Code cells calling ``check(`` (the workbook's exercise cells) are replaced by the nbgrader
    cells of ``exercises``, appended at the end (the Exercises section is the notebook's last).
    """
    import nbformat

    nb = nbformat.read(str(notebook), as_version=4)
    nb.cells = [c for c in nb.cells if not (c.cell_type == "code" and _CHECK_CALL.search(c.source))]
    imports = "\n".join(f"import {m}  # registers the chapter's exercises" for m in (grader_imports or []))
    counts = {k: sum(1 for e in exercises if e.kind == k) for k in ("answer", "code", "open")}
    nb.cells.append(nbformat.v4.new_markdown_cell(
        "## Graded exercises\n\n"
        f"{counts['answer']} answer(s) you compute with the library, {counts['code']} function(s) you write and "
        f"{counts['open']} open question(s). Write your answer where it says `YOUR CODE HERE` / `YOUR ANSWER HERE`; "
        "the cell after each answer is the autograder's test (its points in the heading; code exercises are "
        "also run on hidden cases). Open questions are graded by hand. Run the whole notebook before you "
        "submit it."))
    for ex in exercises:
        nb.cells.extend(_exercise_cells(ex, imports))
    nb.metadata.setdefault("kernelspec", {"display_name": "Python 3 (ipykernel)", "language": "python",
                                          "name": "python3"})
    return nb


def reference_submission(source: str | Path, release: str | Path):
    """The student release ``release`` with the reference answers of ``source`` filled in.

    A check of a course's grading: ``nbgrader autograde`` of this notebook must give full marks on
    the autograded cells. Solution cells (matched by ``grade_id``) take the source's content without
    the solution markers; every other cell stays as released.
    """
    import nbformat

    src = nbformat.read(str(source), as_version=4)
    rel = nbformat.read(str(release), as_version=4)
    answers = {}
    for c in src.cells:
        meta = c.metadata.get("nbgrader", {})
        if meta.get("solution"):
            lines = [ln for ln in c.source.splitlines() if ln.strip() not in ("### BEGIN SOLUTION", "### END SOLUTION")]
            answers[meta["grade_id"]] = "\n".join(lines)
    for c in rel.cells:
        gid = c.metadata.get("nbgrader", {}).get("grade_id")
        if gid in answers:
            c.source = answers[gid]
    return rel


# ---------------------------------------------------------------------------------- the build
def _select(notebooks: list[Path], chapters) -> list[Path]:
    if chapters is None:
        return notebooks
    if isinstance(chapters, str):
        chapters = [chapters]
    chosen = []
    for want in chapters:
        want = str(want)
        hits = [nb for nb in notebooks if nb.stem == want or nb.stem[:2] == want.zfill(2)]
        if not hits:
            raise ValueError(f"chapters: no notebook matches {want!r}; available: "
                             f"{', '.join(nb.stem for nb in notebooks) or '(none)'}")
        chosen += [h for h in hits if h not in chosen]
    return chosen


def build_course(directory: str | Path, chapters=None, *, notebooks_dir: str | Path | None = None,
                 course_id: str = COURSE_ID, timeout: int = 1800) -> CourseBuild:
    """Write an nbgrader course directory from the workbook's chapters.

    Parameters
    ----------
    directory : path
        The course folder (created; existing ``source/<stem>`` notebooks are overwritten).
    chapters : None, str or list of str
        Chapter numbers (``"03"``, ``3``) or notebook stems; default every chapter with exercises.
    notebooks_dir : path, optional
        Where the chapter notebooks are (default: the workbook's ``notebooks/``).
    course_id : str
        nbgrader's course id.
    timeout : int
        Per-cell execution timeout of ``nbgrader autograde``, s.

    Returns
    -------
    CourseBuild
    """
    import nbformat

    if isinstance(timeout, bool) or not isinstance(timeout, int) or timeout <= 0:
        raise ValueError(f"timeout must be a positive int (s); received {timeout!r}")
    if not isinstance(course_id, str) or not re.fullmatch(r"[A-Za-z0-9_\-]+", course_id):
        raise ValueError(f"course_id must be letters, digits, '_' or '-'; received {course_id!r}")
    root = Path(directory)
    if root.exists() and not root.is_dir():
        raise ValueError(f"directory {root} exists and is not a folder")
    selected = _select(chapter_notebooks(notebooks_dir), chapters)
    build = CourseBuild(root.resolve())
    for nb_path in selected:
        chapter = nb_path.stem[:2]
        modules = grader_modules(chapter)
        exercises = load_exercises(chapter)
        usable = []
        for ex in exercises:
            if ex.solution is None:
                build.skipped[ex.id] = ("no reference answer: pass solution= to register_exercise or call "
                                        "tactile_lib.exercises.attach_solution")
            else:
                usable.append(ex)
        if not usable:
            build.skipped[nb_path.stem] = (f"no graded exercises (tactile_lib/graders/ch{chapter}*.py register "
                                           "none with a reference answer)")
            continue
        nb = course_notebook(nb_path, usable, grader_imports=modules)
        out = root / "source" / nb_path.stem / nb_path.name
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(out, nbformat.writes(nb).encode())
        build.assignments[nb_path.stem] = [ex.id for ex in usable]
        build.points[nb_path.stem] = (sum(e.points for e in usable if e.kind != "open"),
                                      sum(e.points for e in usable if e.kind == "open"))
    root.mkdir(parents=True, exist_ok=True)
    atomic_write(root / "nbgrader_config.py", NBGRADER_CONFIG.format(course_id=course_id, timeout=timeout).encode())
    return build


def main(directory: str | Path, chapters=None) -> int:
    """``tactile-workbook course build DIR [CHAPTER ...]``: build, print what was written; exit status."""
    try:
        build = build_course(directory, chapters or None)
    except (ValueError, FileNotFoundError) as exc:
        print(f"tactile-workbook course build: {exc}", file=sys.stderr)
        return 2
    for name, ids in build.assignments.items():
        auto, manual = build.points[name]
        print(f"{name}: {len(ids)} exercises ({auto} points autograded, {manual} graded by hand)")
    for what, why in build.skipped.items():
        print(f"skipped {what}: {why}")
    print(f"\nCourse in {build.directory}. Next, inside it:\n"
          f"  nbgrader generate_assignment <name>     # student release in release/<name>/\n"
          f"  nbgrader autograde <name>               # grades submitted/<student>/<name>/\n"
          f"  nbgrader generate_feedback <name>")
    return 0 if build.assignments else 1


def register_cli(subparsers) -> None:
    """Add ``course build DIR [CHAPTER ...]`` to the ``tactile-workbook`` parser."""
    p = subparsers.add_parser("course", help="(lecturers) build an nbgrader course from the chapters")
    actions = p.add_subparsers(dest="course_action", required=True)
    b = actions.add_parser("build", help="write an nbgrader course directory (nbgrader_config.py, source/)")
    b.add_argument("directory", help="the course folder to write")
    b.add_argument("chapters", nargs="*", help="chapter numbers or notebook stems (default: all with exercises)")
    b.set_defaults(func=lambda args: main(args.directory, args.chapters))
