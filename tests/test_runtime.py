import numpy as np
import pytest

from tactile_lib import runtime


@pytest.mark.parametrize("value,expected", [(None, "default"), ("", "default"), ("paper", "paper"), (" Default ", "default")])
def test_resolve_scale_accepts_valid(value, expected):
    assert runtime.resolve_scale(value) == expected


@pytest.mark.parametrize("value", ["full", "fast", "papers", "1"])
def test_resolve_scale_rejects_unknown_and_lists_valid(value):
    with pytest.raises(ValueError, match="default, paper"):
        runtime.resolve_scale(value)


def test_scale_env_is_checked_at_import(monkeypatch):
    import importlib

    monkeypatch.setenv("TACTILE_SCALE", "huge")
    with pytest.raises(ValueError, match="TACTILE_SCALE"):
        importlib.reload(runtime)
    monkeypatch.setenv("TACTILE_SCALE", "paper")
    assert importlib.reload(runtime).SCALE == "paper"
    monkeypatch.setenv("TACTILE_SCALE", "default")
    assert importlib.reload(runtime).SCALE == "default"


def test_by_scale():
    assert runtime.by_scale(3, 30, scale="default") == 3
    assert runtime.by_scale(3, 30, scale="paper") == 30


def test_check_rng_same_seed_same_numbers():
    a = runtime.check_rng(7).random(5)
    b = runtime.check_rng(7).random(5)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, runtime.check_rng(8).random(5))


def test_check_rng_passes_generator_through():
    g = np.random.default_rng(1)
    assert runtime.check_rng(g) is g
    assert isinstance(runtime.check_rng(None), np.random.Generator)
    assert isinstance(runtime.check_rng(np.random.SeedSequence(3)), np.random.Generator)
    assert isinstance(runtime.check_rng(np.int64(3)), np.random.Generator)


@pytest.mark.parametrize("bad,exc", [(1.5, TypeError), ("3", TypeError), (True, TypeError),
                                     (np.random.RandomState(0), TypeError), (-1, ValueError)])
def test_check_rng_rejects_bad_input(bad, exc):
    with pytest.raises(exc, match="rng"):
        runtime.check_rng(bad)


def test_spawn_rngs_independent_and_deterministic():
    a = [g.random() for g in runtime.spawn_rngs(5, 3)]
    b = [g.random() for g in runtime.spawn_rngs(5, 3)]
    assert a == b and len(set(a)) == 3
    with pytest.raises(ValueError, match="n must be"):
        runtime.spawn_rngs(5, -1)


def test_recordings_dir_follows_env(tmp_path, monkeypatch):
    monkeypatch.setenv("TACTILE_RECORDINGS", str(tmp_path / "r"))
    assert runtime.recordings_dir() == tmp_path / "r" and (tmp_path / "r").is_dir()


@pytest.mark.parametrize("value,enabled", [("off", False), ("0", False), ("on", True), ("", True)])
def test_rerun_switch(monkeypatch, value, enabled):
    monkeypatch.setenv("TACTILE_RERUN", value)
    assert runtime.rerun_enabled() is enabled


def test_atomic_write(tmp_path):
    target = tmp_path / "sub" / "f.bin"
    assert runtime.atomic_write(target, b"abc") == target
    runtime.atomic_write(target, b"xyz")
    assert target.read_bytes() == b"xyz" and target.stat().st_mode & 0o777 == 0o644
    assert [p.name for p in target.parent.iterdir()] == ["f.bin"]
    with pytest.raises(TypeError, match="bytes"):
        runtime.atomic_write(target, "text")
