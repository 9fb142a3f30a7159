"""Checkable exercises: each chapter registers graders; students call :func:`check`.

A grader is a function ``answer -> (correct: bool, feedback: str)``. ``check(id, None)`` says the
exercise is not attempted yet (so an untouched notebook still runs top to bottom under nbval);
a wrong answer gets the grader's feedback, never the solution. Lecturers can collect scores with
:func:`grade`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["Exercise", "register_exercise", "numeric_grader", "check", "grade", "exercises"]


@dataclass(frozen=True)
class Exercise:
    """A registered exercise: id (e.g. ``"00.1"``), points, the question, and its grader."""

    id: str
    points: int
    question: str
    grader: Callable[[object], tuple[bool, str]]


_EXERCISES: dict[str, Exercise] = {}


def register_exercise(id: str, question: str, grader: Callable[[object], tuple[bool, str]], *, points: int = 1) -> Exercise:
    """Register (or replace) exercise ``id``."""
    if not isinstance(id, str) or not id:
        raise ValueError(f"id must be a non-empty string; received {id!r}")
    if not callable(grader):
        raise TypeError("grader must be callable: answer -> (correct, feedback)")
    if not isinstance(points, int) or points < 0:
        raise ValueError(f"points must be a non-negative int; received {points!r}")
    ex = Exercise(id, points, question, grader)
    _EXERCISES[id] = ex
    return ex


def numeric_grader(expected: float, tol: float, hint: str) -> Callable[[object], tuple[bool, str]]:
    """A grader accepting one number within ``tol`` of ``expected``; otherwise it returns ``hint``.

    Non-numeric answers (a list, a string that is not a number) and NaN/inf are wrong, with a
    message saying a single finite number is wanted.
    """
    expected = float(expected)
    if not np.isfinite(expected) or not np.isfinite(tol) or tol < 0:
        raise ValueError(f"expected must be finite and tol >= 0; received {expected!r}, {tol!r}")

    def grader(answer):
        try:
            value = float(answer)
        except (TypeError, ValueError):
            return False, "give a single number."
        if not np.isfinite(value):
            return False, "give a single finite number."
        ok = abs(value - expected) <= tol
        return ok, "" if ok else hint

    return grader


def exercises() -> list[Exercise]:
    """All registered exercises, in registration order."""
    return list(_EXERCISES.values())


def check(id: str, answer) -> str:
    """Grade ``answer`` for exercise ``id`` and return a one-line verdict.

    ``None`` means not attempted: the verdict says so, and nothing fails.
    """
    try:
        ex = _EXERCISES[id]
    except KeyError:
        raise KeyError(f"no exercise {id!r}; registered: {', '.join(_EXERCISES) or '(none)'}") from None
    if answer is None:
        return f"Exercise {id}: not attempted yet ({ex.points} point{'s' if ex.points != 1 else ''})."
    try:
        ok, feedback = ex.grader(answer)
    except (TypeError, ValueError) as exc:
        ok, feedback = False, f"could not grade this answer: {exc}"
    verdict = "correct" if ok else "not yet"
    return f"Exercise {id}: {verdict}. {feedback}".strip()


def grade(answers: dict[str, object]) -> tuple[int, int]:
    """(points scored, points available) for a dict of ``{exercise id: answer}``."""
    scored = total = 0
    for ex in exercises():
        total += ex.points
        ans = answers.get(ex.id)
        if ans is not None:
            try:
                ok, _ = ex.grader(ans)
            except (TypeError, ValueError):
                ok = False
            scored += ex.points if ok else 0
    return scored, total
