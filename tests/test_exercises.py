import pytest

from tactile_lib import exercises as E


def _grader(ans):
    return (abs(float(ans) - 2.0) < 1e-9, "hint: think of 1 + 1")


def test_check_and_grade():
    E.register_exercise("t.1", "1 + 1?", _grader, points=2)
    assert "not attempted" in E.check("t.1", None)
    assert "correct" in E.check("t.1", 2) and "not yet" not in E.check("t.1", 2)
    assert "not yet" in E.check("t.1", 3)
    assert "could not grade" in E.check("t.1", "abc")
    scored, total = E.grade({"t.1": 2})
    assert scored == 2 and total >= 2
    assert E.grade({"t.1": 5})[0] == 0


def test_bad_registration_and_unknown():
    with pytest.raises(KeyError, match="no exercise"):
        E.check("nope", 1)
    with pytest.raises(TypeError):
        E.register_exercise("x", "q", 3)
    with pytest.raises(ValueError):
        E.register_exercise("", "q", _grader)
    with pytest.raises(ValueError):
        E.register_exercise("x", "q", _grader, points=-1)
