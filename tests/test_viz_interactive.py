"""tactile_lib.viz.interactive: one static setting under CI; sliders that re-run the case otherwise."""

import pytest
from matplotlib.figure import Figure

from tactile_lib.viz.interactive import Slider, explore, interactive_enabled


def _case(calls):
    def draw(d_max=0.05, n=3):
        calls.append((d_max, n))
        fig = Figure(figsize=(2, 2))
        fig.subplots().plot([0, d_max], [0, n])
        return fig

    return draw


def test_static_renders_the_default_setting_once(monkeypatch):
    monkeypatch.setenv("CI", "true")
    assert not interactive_enabled()
    calls = []
    fig = explore(_case(calls), d_max=Slider(0.01, 0.1, 0.05, step=0.01), n=Slider(1, 10, 3))
    assert isinstance(fig, Figure) and calls == [(0.05, 3)]


def test_off_switch_and_no_kernel(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    monkeypatch.setenv("TACTILE_INTERACTIVE", "off")
    assert not interactive_enabled()
    monkeypatch.setenv("TACTILE_INTERACTIVE", "on")
    assert not interactive_enabled()                       # pytest is no Jupyter kernel


def test_widget_form_redraws_on_slider_change():
    pytest.importorskip("ipywidgets")
    calls = []
    box = explore(_case(calls), static=False, d_max=Slider(0.01, 0.1, 0.05, step=0.01), n=Slider(1, 10, 3))
    sliders = box.children[0].children
    assert [type(s).__name__ for s in sliders] == ["FloatSlider", "IntSlider"]
    assert calls == [(0.05, 3)]
    sliders[1].value = 7
    assert calls[-1] == (0.05, 7)


def test_validation():
    with pytest.raises(ValueError, match="low < high"):
        Slider(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="lie in"):
        Slider(0.0, 1.0, 2.0)
    with pytest.raises(ValueError, match="step"):
        Slider(0.0, 1.0, 0.5, step=2.0)
    with pytest.raises(ValueError, match="finite"):
        Slider(0.0, float("nan"), 0.5)
    with pytest.raises(ValueError, match="at least one"):
        explore(_case([]))
    with pytest.raises(TypeError, match="Slider"):
        explore(_case([]), n=3)
    with pytest.raises(TypeError, match="Figure"):
        explore(lambda n: None, static=True, n=Slider(1, 3, 2))
