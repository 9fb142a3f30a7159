"""Known answers, properties and bad inputs of tactile_lib.features.hjorth."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from tactile_lib.features.hjorth import (
    CONSTANT_RTOL,
    activity,
    complexity,
    hjorth_parameters,
    linear_correlation,
    mobility,
    rank_correlation,
)

N_SINE = 20_000


def sine(omega: float, n: int = N_SINE, phase: float = 0.3, amp: float = 1.0) -> np.ndarray:
    return amp * np.sin(omega * np.arange(n) + phase)


# ---------------------------------------------------------------- known answers: sine


@pytest.mark.parametrize("omega", [0.05, 0.3, 1.0, 2.0, 3.0])
def test_mobility_of_sine_is_exact_discrete_frequency(omega):
    # The implemented definition uses the first difference: M = sqrt(2(1 - cos w)) = 2 sin(w/2).
    m = mobility(sine(omega))
    exact = 2.0 * np.sin(omega / 2.0)
    assert m == pytest.approx(np.sqrt(2.0 * (1.0 - np.cos(omega))), rel=1e-3)
    assert m == pytest.approx(exact, rel=1e-3)
    if omega >= 1.0:  # the continuous-time value w is distinguishably wrong here (>= 4 %)
        assert abs(m - omega) / omega > 0.03


@pytest.mark.parametrize("omega", [0.01, 0.02, 0.05])
def test_mobility_of_slow_sine_approximates_angular_frequency_per_sample(omega):
    n = int(round(200 * 2 * np.pi / omega))  # 200 periods: end effects ~ 1/200 of a period
    m = mobility(sine(omega, n=n))
    # 2 sin(w/2) = w (1 - w^2/24 + ...): relative deviation below 1e-4 for w <= 0.05
    assert m == pytest.approx(omega, rel=2e-3)


def test_mobility_with_sample_rate_is_in_rad_per_second():
    fs = 1000.0
    f = 7.0
    s = np.sin(2 * np.pi * f * np.arange(20_000) / fs)
    assert mobility(s, sample_rate=fs) == pytest.approx(2 * fs * np.sin(np.pi * f / fs), rel=1e-3)
    assert mobility(s, sample_rate=fs) == pytest.approx(2 * np.pi * f, rel=1e-3)
    assert mobility(s, sample_rate=fs) == pytest.approx(fs * mobility(s), rel=1e-12)


@pytest.mark.parametrize("omega", [0.05, 0.5, 1.5, 2.5])
def test_complexity_of_pure_sine_is_one(omega):
    assert complexity(sine(omega)) == pytest.approx(1.0, abs=2e-3)


def test_complexity_of_white_noise_exceeds_sine():
    rng = np.random.default_rng(1)
    noise = rng.normal(size=20_000)
    # For white noise: M = sqrt(2), M(ds) = sqrt(3) -> C = sqrt(3/2) = 1.2247
    assert mobility(noise) == pytest.approx(np.sqrt(2.0), rel=0.02)
    assert complexity(noise) == pytest.approx(np.sqrt(1.5), rel=0.02)


def test_activity_is_population_variance():
    assert activity(sine(0.7, amp=3.0)) == pytest.approx(9.0 / 2.0, rel=1e-3)
    x = np.array([1.0, 2.0, 3.0, 4.0])
    assert activity(x) == pytest.approx(1.25)          # 1/N sum (x - mean)^2, ddof = 0
    assert activity(x + 100.0) == pytest.approx(1.25)  # offsets (gravity) do not count


def test_hjorth_parameters_match_individual_functions():
    rng = np.random.default_rng(2)
    x = rng.normal(size=(3, 4, 200)).cumsum(axis=-1)
    a, m, c = hjorth_parameters(x, axis=-1, sample_rate=50.0)
    np.testing.assert_allclose(a, activity(x))
    np.testing.assert_allclose(m, mobility(x, sample_rate=50.0))
    np.testing.assert_allclose(c, complexity(x))


def test_vectorised_over_leading_shapes_and_axis():
    rng = np.random.default_rng(3)
    x = rng.normal(size=(5, 60, 2))
    m = mobility(x, axis=1)
    assert m.shape == (5, 2)
    for i in range(5):
        for j in range(2):
            assert m[i, j] == pytest.approx(mobility(x[i, :, j]))
    assert complexity(x, axis=1).shape == (5, 2)
    assert activity(x, axis=-2).shape == (5, 2)
    assert isinstance(mobility(x[0, :, 0]), float)


# ---------------------------------------------------------------- known answers: correlation


def test_correlation_of_identical_and_opposite_axes():
    s = np.random.default_rng(4).normal(size=500)
    assert linear_correlation(s, s) == pytest.approx(1.0, abs=1e-12)
    assert linear_correlation(s, -2.0 * s + 5.0) == pytest.approx(-1.0, abs=1e-12)
    assert rank_correlation(s, s) == pytest.approx(1.0, abs=1e-12)
    assert rank_correlation(s, np.exp(s)) == pytest.approx(1.0, abs=1e-12)  # monotone


def test_correlation_of_independent_noise_is_near_zero():
    n = 10_000
    rng = np.random.default_rng(5)
    s, v = rng.normal(size=(2, 200, n))
    r = linear_correlation(s, v)
    # Under independence r has standard deviation ~ 1/sqrt(n): every one of 200 pairs within
    # 4.5/sqrt(n), and their spread close to 1/sqrt(n).
    assert np.all(np.abs(r) < 4.5 / np.sqrt(n))
    assert np.std(r) == pytest.approx(1.0 / np.sqrt(n), rel=0.2)
    assert abs(rank_correlation(s[0], v[0])) < 4.5 / np.sqrt(n)


def test_correlation_broadcasts():
    rng = np.random.default_rng(6)
    s = rng.normal(size=(4, 100))
    r = linear_correlation(s, s[0])
    assert r.shape == (4,)
    assert r[0] == pytest.approx(1.0)


def test_rank_correlation_matches_spearman_formula_without_ties():
    rng = np.random.default_rng(7)
    s = rng.normal(size=50)
    v = s + rng.normal(size=50)
    ranks = lambda x: np.argsort(np.argsort(x)) + 1.0  # noqa: E731
    d = ranks(s) - ranks(v)
    n = len(s)
    expected = 1.0 - 6.0 * np.sum(d ** 2) / (n * (n ** 2 - 1))
    assert rank_correlation(s, v) == pytest.approx(expected, abs=1e-12)


# ---------------------------------------------------------------- degenerate signals


@pytest.mark.parametrize("value", [0.0, 0.1, -9.81, 1e6])
def test_constant_signal_has_defined_zero_results(value):
    c = np.full(300, value)
    noise = np.random.default_rng(8).normal(size=300)
    assert activity(c) == pytest.approx(0.0, abs=(CONSTANT_RTOL * max(abs(value), 1.0)) ** 2)
    assert mobility(c) == 0.0
    assert complexity(c) == 0.0
    assert linear_correlation(c, noise) == 0.0
    assert linear_correlation(noise, c) == 0.0
    assert rank_correlation(c, noise) == 0.0
    a, m, cc = hjorth_parameters(np.stack([c, noise]))
    assert np.all(np.isfinite([a, m, cc]))
    assert m[0] == 0.0 and cc[0] == 0.0 and m[1] > 0.0


def test_ramp_has_zero_mobility_and_complexity():
    ramp = 0.1 * np.arange(1000) + 3.0
    assert mobility(ramp) == 0.0
    assert complexity(ramp) == 0.0


def test_constant_mixed_with_signals_in_a_batch():
    rng = np.random.default_rng(9)
    x = rng.normal(size=(3, 100))
    x[1] = 2.5
    m = mobility(x)
    c = complexity(x)
    assert m[1] == 0.0 and c[1] == 0.0
    assert m[0] > 0 and m[2] > 0 and c[0] > 0


# ---------------------------------------------------------------- properties (hypothesis)

# Integer-valued samples (quantised like a real ADC) avoid subnormal numbers, whose squares
# underflow and make "constant" ill-defined; their scale comes from the amplitude strategies.
finite = st.integers(-1000, 1000).map(float)
signals = arrays(np.float64, st.integers(8, 64), elements=finite)
scales = st.floats(1e-3, 1e3).flatmap(lambda a: st.sampled_from([a, -a]))


@settings(max_examples=60, deadline=None, derandomize=True)
@given(signals, scales)
def test_mobility_complexity_correlation_are_scale_invariant(s, a):
    if mobility(s) > 0 and complexity(s) > 0:
        assert mobility(a * s) == pytest.approx(mobility(s), rel=1e-7, abs=1e-9)
        assert complexity(a * s) == pytest.approx(complexity(s), rel=1e-7, abs=1e-9)
    v = np.roll(s, 1) + 0.5 * s[::-1]
    r = linear_correlation(s, v)
    r_scaled = linear_correlation(a * s, v)
    if r != 0.0:
        assert r_scaled == pytest.approx(np.sign(a) * r, rel=1e-7, abs=1e-9)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(signals, st.floats(1e-3, 1e3))
def test_activity_scales_with_square_of_amplitude(s, a):
    assert activity(a * s) == pytest.approx(a * a * activity(s), rel=1e-9, abs=1e-12)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(signals, signals)
def test_outputs_are_finite_and_in_range(s, v):
    n = min(len(s), len(v))
    s, v = s[:n], v[:n]
    a, m, c = hjorth_parameters(s)
    assert a >= 0 and m >= 0 and c >= 0
    # var(ds) <= 4 N/(N-1) var(s) (from (a - b)^2 <= 2 a^2 + 2 b^2) -> M <= 2 sqrt(N/(N-1))
    assert m <= 2.0 * np.sqrt(n / (n - 1)) + 1e-9
    for r in (linear_correlation(s, v), rank_correlation(s, v)):
        assert np.isfinite(r) and -1.0 <= r <= 1.0


@settings(max_examples=40, deadline=None, derandomize=True)
@given(signals, finite)
def test_offset_invariance(s, c):
    assert activity(s + c) == pytest.approx(activity(s), rel=1e-6, abs=1e-6)


# ---------------------------------------------------------------- bad inputs


@pytest.mark.parametrize("fn", [activity, mobility, complexity])
def test_bad_inputs_single(fn):
    with pytest.raises(ValueError, match=r"s must contain only finite.*shape \(10,\)"):
        fn(np.r_[np.ones(9), np.nan])
    with pytest.raises(ValueError, match="finite"):
        fn(np.r_[np.ones(9), np.inf])
    with pytest.raises(ValueError, match=r"at least \d samples along axis -1; received shape \(1,\)"):
        fn(np.ones(1))
    with pytest.raises(ValueError, match=r"axis 3 is out of range.*shape \(4, 5\)"):
        fn(np.ones((4, 5)), axis=3)
    with pytest.raises(ValueError, match="scalar"):
        fn(1.0)
    with pytest.raises(TypeError, match="dtype bool"):
        fn(np.ones(10, dtype=bool))
    with pytest.raises(TypeError, match="complex"):
        fn(np.ones(10, dtype=complex))
    with pytest.raises(TypeError, match="s must be an array of real numbers"):
        fn("abcdef")
    with pytest.raises(TypeError, match="axis must be an int"):
        fn(np.ones(10), axis=1.0)


def test_bad_sample_rate():
    with pytest.raises(ValueError, match="sample_rate"):
        mobility(np.arange(10.0), sample_rate=0.0)
    with pytest.raises(TypeError, match="sample_rate"):
        mobility(np.arange(10.0), sample_rate="1kHz")


@pytest.mark.parametrize("fn", [linear_correlation, rank_correlation])
def test_bad_inputs_pair(fn):
    with pytest.raises(ValueError, match=r"broadcastable.*\(10,\).*\(9,\)"):
        fn(np.ones(10), np.ones(9))
    with pytest.raises(ValueError, match="v must contain only finite"):
        fn(np.ones(10), np.r_[np.ones(9), np.nan])
    with pytest.raises(ValueError, match="at least 3 samples"):
        fn(np.ones(2), np.ones(2))
    with pytest.raises(TypeError, match="v must be an array of real numbers"):
        fn(np.ones(10), np.array(["a"] * 10))


def test_integer_input_is_accepted():
    assert mobility(np.array([0, 1, 0, -1] * 50)) == pytest.approx(
        mobility(np.array([0.0, 1.0, 0.0, -1.0] * 50)))
