import numpy as np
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
        chapter = mod.name.removeprefix("ch").split("_")[0]          # ch03.py and ch03_course.py
        ids = [ex.id for ex in E.exercises() if ex.id.startswith(chapter + ".")]
        assert ids, f"{mod.name} registers no exercise"
        assert all("not attempted" in E.check(i, None) for i in ids)


# ------------------------------------------------------------ reference solutions and kinds
def test_numeric_grader_carries_its_expected_value_as_the_solution():
    g = E.numeric_grader(0.25, 1e-3, "hint")
    assert g.expected == 0.25 and g.tol == 1e-3
    ex = E.register_exercise("t.2", "q", g)
    assert ex.kind == "answer" and ex.solution == 0.25
    assert E.register_exercise("t.3", "q", _grader, solution=2.0).solution == 2.0
    assert E.register_exercise("t.4", "q", _grader).solution is None


def test_attach_solution_checks_it_against_the_grader():
    E.register_exercise("t.5", "q", _grader)
    assert E.attach_solution("t.5", 2).solution == 2
    with pytest.raises(ValueError, match="fails"):
        E.attach_solution("t.5", 3)
    with pytest.raises(ValueError):
        E.attach_solution("t.5", None)


def _square_reference(x):
    """Square x elementwise."""
    x = np.asarray(x, dtype=float)
    return x * x


def test_code_exercise_grades_functions_on_public_and_hidden_cases():
    ex = E.register_code_exercise("t.c1", "Write square(x).", _square_reference,
                                  cases=((2.0,), ([1.0, 3.0],)), hidden_cases=((np.arange(4.0),),))
    assert ex.kind == "code" and ex.name == "square" and ex.points == 2
    assert "correct" in E.check("t.c1", lambda x: np.asarray(x, float) ** 2)
    wrong_public = E.check("t.c1", lambda x: np.asarray(x, float) * 3)
    assert "not yet" in wrong_public and "expected" in wrong_public and "square(2.0)" in wrong_public

    def right_on_public_only(x):
        x = np.asarray(x, float)
        return x * x if x.size < 3 else x

    hidden = E.check("t.c1", right_on_public_only)
    assert "hidden test case" in hidden and "arange" not in hidden and "[0." not in hidden
    assert "raised ZeroDivisionError" in E.check("t.c1", lambda x: 1 / 0)
    assert "function" in E.check("t.c1", 4.0)                         # a value, not a function
    assert "not yet" in E.check("t.c1", lambda x: np.full(5, 4.0))     # wrong shape
    assert E.grade({"t.c1": lambda x: np.square(x)})[0] >= 2
    head, body = E.reference_source(ex)
    assert head.startswith("def square(x):") and '"""Square x elementwise."""' in head
    assert body.strip().startswith("x = np.asarray") and "return x * x" in body


def test_code_exercise_validation():
    with pytest.raises(ValueError, match="at least one test case"):
        E.register_code_exercise("t.c2", "q", _square_reference, cases=())
    with pytest.raises(TypeError, match="tuple"):
        E.register_code_exercise("t.c2", "q", _square_reference, cases=([1.0],))
    with pytest.raises(TypeError, match="function"):
        E.register_code_exercise("t.c2", "q", 3, cases=((1.0,),))
    with pytest.raises(ValueError, match="identifier"):
        E.register_code_exercise("t.c2", "q", _square_reference, cases=((1.0,),), name="not valid")
    with pytest.raises(ValueError, match="not 'code'"):
        E.reference_source(E.register_exercise("t.6", "q", _grader))


def test_open_question_is_acknowledged_but_not_auto_scored():
    ex = E.register_open_question("t.q1", "Why?", model_answer="Because.", points=3)
    assert ex.kind == "open" and ex.solution == "Because."
    assert "not attempted" in E.check("t.q1", None)
    assert "recorded" in E.check("t.q1", "My reasoning") and "graded by hand" in E.check("t.q1", "x")
    assert "not yet" in E.check("t.q1", "   ")
    before = E.grade({})
    assert E.grade({"t.q1": "anything"}) == before                    # counted in neither number
    with pytest.raises(ValueError, match="open question"):
        E.assert_correct("t.q1", "text")
    with pytest.raises(ValueError, match="model_answer"):
        E.register_open_question("t.q2", "Why?", model_answer=" ")


def test_assert_correct_raises_with_feedback():
    E.register_exercise("t.7", "1 + 1?", _grader)
    E.assert_correct("t.7", 2)
    with pytest.raises(AssertionError, match="not attempted"):
        E.assert_correct("t.7", None)
    with pytest.raises(AssertionError, match="think of 1 \\+ 1"):
        E.assert_correct("t.7", 3)
    with pytest.raises(KeyError):
        E.assert_correct("t.nope", 1)


def test_chapter_exercises_orders_numbers_before_letters():
    for i in ("t9.q1", "t9.10", "t9.2", "t9.c1"):
        E.register_exercise(i, "q", _grader)
    assert [e.id for e in E.chapter_exercises("t9")] == ["t9.2", "t9.10", "t9.c1", "t9.q1"]


# the library's own functions, in the call signature of chapters 05, 06, 08 and 09's code exercises
def _attl_gamma(mean_prediction, threshold):
    from tactile_lib.transfer.attl import select_priors, transfer_gamma

    return transfer_gamma(select_priors(mean_prediction)[1], threshold)


def _lssvm_alpha_b(X, y, C):
    from tactile_lib.transfer.lssvm import lssvm_solve

    alpha, b, _ = lssvm_solve(X, y, C)
    return np.append(alpha, b)


def _coral(source, target):
    import torch

    from tactile_lib.visuotactile.losses import CORALLoss

    return CORALLoss()(torch.as_tensor(np.asarray(source, float)), torch.as_tensor(np.asarray(target, float))).item()


def _log_odds_cell(p, hits, p_hit, p_miss, clamp_min, clamp_max):
    from tactile_lib.visuotactile.nbt import BoxGrid, OccupancyConfig, TouchOccupancyGrid

    grid = TouchOccupancyGrid(BoxGrid((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (1, 1, 1)),
                              OccupancyConfig(p_hit=p_hit, p_miss=p_miss, prior=p, clamp_min=clamp_min,
                                              clamp_max=clamp_max))
    for h in hits:
        grid.update_cells([0] if h else [], [] if h else [0])
    return float(grid.probabilities.item())


def test_course_exercises_every_chapter_has_three_kinds_and_references_match_the_library():
    import importlib

    from tactile_lib.active.atod import expected_confusion
    from tactile_lib.active.gp import shannon_entropy
    from tactile_lib.features.hjorth import mobility
    from tactile_lib.pretouch.grid import normalised_entropy
    from tactile_lib.pretouch.planner import detection_probability
    from tactile_lib.recognition.protocols import mean_per_object_accuracy

    library = {"00.c1": normalised_entropy, "01.c1": mobility, "02.c1": detection_probability,
               "03.c1": lambda p: float(shannon_entropy(p).mean()), "04.c1": expected_confusion,
               "05.c1": _attl_gamma, "06.c1": _lssvm_alpha_b, "07.c1": mean_per_object_accuracy,
               "08.c1": _coral, "09.c1": _log_odds_cell}
    for chapter in ("00", "01", "02", "03", "04", "05", "06", "07", "08", "09"):
        importlib.import_module(f"tactile_lib.graders.ch{chapter}")
        importlib.import_module(f"tactile_lib.graders.ch{chapter}_course")
        exs = E.chapter_exercises(chapter)
        assert {e.kind for e in exs} == {"answer", "code", "open"} and len(exs) >= 3
        assert all(e.solution is not None for e in exs)
        assert all(e.grader(e.solution)[0] for e in exs if e.kind == "answer")
        code = E._get(f"{chapter}.c1")
        assert "correct" in E.check(code.id, library[code.id])        # the library passes the exercise
