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


def test_numeric_grader():
    g = E.numeric_grader(0.5, 0.01, "hint")
    assert g(0.505) == (True, "") and g("0.5") == (True, "")
    assert g(0.6) == (False, "hint")
    assert g([1, 2])[0] is False and g(float("nan")) == (False, "give a single finite number.")
    with pytest.raises(ValueError):
        E.numeric_grader(float("inf"), 0.1, "")


def test_every_chapter_grader_module_registers_and_rejects_none_as_attempt():
    import importlib
    import pkgutil

    import tactile_lib.graders as graders

    for mod in pkgutil.iter_modules(graders.__path__):
        importlib.import_module(f"tactile_lib.graders.{mod.name}")
        chapter = mod.name.removeprefix("ch")
        ids = [ex.id for ex in E.exercises() if ex.id.startswith(chapter + ".")]
        assert ids, f"{mod.name} registers no exercise"
        assert all("not attempted" in E.check(i, None) for i in ids)
