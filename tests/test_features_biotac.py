"""kaboli-btl BioTac descriptors: layout, known answers, alignment of the two rates, bad inputs."""

from __future__ import annotations

import numpy as np
import pytest

from tactile_lib.features.biotac import (
    BIOTAC_ELECTRODE_RATE,
    BIOTAC_PAC_RATE,
    biotac_descriptor,
    biotac_descriptors,
    biotac_feature_names,
)
from tactile_lib.features.hjorth import (
    activity,
    complexity,
    linear_correlation,
    mobility,
    rank_correlation,
)

T = 3.0  # s
N_PAC = int(T * BIOTAC_PAC_RATE)
N_E = int(T * BIOTAC_ELECTRODE_RATE)
T_PAC = np.arange(N_PAC) / BIOTAC_PAC_RATE
T_E = np.arange(N_E) / BIOTAC_ELECTRODE_RATE


def slow(t):
    """A smooth, non-monotone 'deformation' signal, well resolved at 50 Hz."""
    return np.sin(2 * np.pi * 0.7 * t) + 0.5 * np.cos(2 * np.pi * 1.9 * t + 0.3)


def trial(rng):
    pac = slow(T_PAC)
    e = rng.normal(size=(N_E, 19)).cumsum(axis=0)
    e[:, 0] = slow(T_E)                 # same underlying signal as P_AC
    e[:, 1] = -3.0 * slow(T_E) + 7.0    # anti-correlated, scaled, offset
    e[:, 2] = rng.normal(size=N_E)      # independent noise
    e[:, 3] = 1234.0                    # a dead / untouched electrode
    return pac, e


def test_layout_matches_names():
    names = biotac_feature_names()
    assert len(names) == 78 == 4 * 19 + 2
    assert names[0] == "M_PAC" and names[1] == "M_E1" and names[20] == "C_PAC"
    assert names[40] == "Pcorr_E1" and names[-1] == "Scorr_E19"
    with_a = biotac_feature_names(include_activity=True)
    assert len(with_a) == 98 and with_a[0] == "A_PAC" and with_a[20] == "M_PAC"
    assert len(biotac_feature_names(5)) == 22
    with pytest.raises(ValueError, match="n_electrodes"):
        biotac_feature_names(0)


def test_known_answers():
    rng = np.random.default_rng(0)
    pac, e = trial(rng)
    omega = 2 * np.pi * 150.0 / BIOTAC_PAC_RATE
    vib = np.sin(omega * np.arange(N_PAC))
    d = dict(zip(biotac_feature_names(include_activity=True),
                 biotac_descriptor(vib, e, include_activity=True)))
    assert d["M_PAC"] == pytest.approx(2 * np.sin(omega / 2), rel=2e-3)
    assert d["C_PAC"] == pytest.approx(1.0, abs=5e-3)
    assert d["A_PAC"] == pytest.approx(0.5, rel=2e-3)
    for k in range(19):
        assert d[f"M_E{k + 1}"] == pytest.approx(mobility(e[:, k]))
        assert d[f"C_E{k + 1}"] == pytest.approx(complexity(e[:, k]))
        assert d[f"A_E{k + 1}"] == pytest.approx(activity(e[:, k]))
    assert d["M_E4"] == d["C_E4"] == d["Pcorr_E4"] == d["Scorr_E4"] == 0.0

    c = dict(zip(biotac_feature_names(), biotac_descriptor(pac, e)))
    assert c["Pcorr_E1"] == pytest.approx(1.0, abs=1e-3)   # interpolation error only
    assert c["Pcorr_E2"] == pytest.approx(-1.0, abs=1e-3)
    assert c["Scorr_E1"] == pytest.approx(1.0, abs=1e-3)
    assert c["Scorr_E2"] == pytest.approx(-1.0, abs=1e-3)
    # independent: |r| within a few 1/sqrt(n_e) (the electrode has only N_E independent values)
    assert abs(c["Pcorr_E3"]) < 4.5 / np.sqrt(N_E)


def test_per_second_mobility():
    rng = np.random.default_rng(1)
    _, e = trial(rng)
    f = 150.0
    vib = np.sin(2 * np.pi * f * T_PAC)
    per_sample = biotac_descriptor(vib, e)
    per_s = biotac_descriptor(vib, e, per_second=True)
    assert per_s[0] == pytest.approx(2 * np.pi * f, rel=2e-2)
    assert per_s[0] == pytest.approx(per_sample[0] * BIOTAC_PAC_RATE)
    np.testing.assert_allclose(per_s[1:20], per_sample[1:20] * BIOTAC_ELECTRODE_RATE)
    np.testing.assert_array_equal(per_s[20:], per_sample[20:])


def test_correlations_use_electrodes_interpolated_on_overlapping_pac_samples():
    rng = np.random.default_rng(2)
    pac = rng.normal(size=N_PAC + 500)         # P_AC runs past the last electrode sample
    e = rng.normal(size=(N_E, 19)).cumsum(axis=0)
    d = biotac_descriptor(pac, e)
    t_pac = np.arange(len(pac)) / BIOTAC_PAC_RATE
    keep = t_pac <= T_E[-1]
    for k in (0, 7, 18):
        e_i = np.interp(t_pac[keep], T_E, e[:, k])
        assert d[40 + k] == pytest.approx(linear_correlation(pac[keep], e_i), abs=1e-12)
        assert d[59 + k] == pytest.approx(rank_correlation(pac[keep], e_i), abs=1e-12)


def test_batch_equals_loop_across_chunks():
    rng = np.random.default_rng(3)
    n = 20  # more than one internal chunk of 16
    pac = rng.normal(size=(n, 400))
    e = rng.normal(size=(n, 12, 19)).cumsum(axis=1)
    batch = biotac_descriptors(pac, e, include_activity=True)
    assert batch.shape == (n, 98)
    for i in (0, 15, 16, 19):
        np.testing.assert_allclose(batch[i], biotac_descriptor(pac[i], e[i], include_activity=True),
                                   rtol=1e-12, atol=1e-15)
    assert biotac_descriptors(pac[:0], e[:0]).shape == (0, 78)
    assert np.all(np.isfinite(batch)) and np.all(np.abs(batch[:, -38:]) <= 1.0)


def test_bad_inputs():
    rng = np.random.default_rng(4)
    pac, e = trial(rng)
    with pytest.raises(ValueError, match=r"pac must have 1 dimension\(s\); received shape \(6000, 1\)"):
        biotac_descriptor(pac[:, None], e)
    with pytest.raises(ValueError, match=r"electrodes must have 2 dimension\(s\); received shape \(150,\)"):
        biotac_descriptor(pac, e[:, 0])
    with pytest.raises(ValueError, match=r"at least one electrode; received shape \(150, 0\)"):
        biotac_descriptor(pac, e[:, :0])
    with pytest.raises(ValueError, match=r"electrodes needs at least 4 samples.*\(3, 19\)"):
        biotac_descriptor(pac, e[:3])
    bad = pac.copy()
    bad[10] = np.nan
    with pytest.raises(ValueError, match="pac must contain only finite"):
        biotac_descriptor(bad, e)
    with pytest.raises(TypeError, match="electrodes must be an array of real numbers"):
        biotac_descriptor(pac, e.astype(complex))
    with pytest.raises(ValueError, match="pac_rate"):
        biotac_descriptor(pac, e, pac_rate=0.0)
    with pytest.raises(TypeError, match="electrode_rate"):
        biotac_descriptor(pac, e, electrode_rate=None)
    with pytest.raises(TypeError, match="per_second"):
        biotac_descriptor(pac, e, per_second="yes")
    with pytest.raises(ValueError, match="overlap in only 1"):
        biotac_descriptor(pac[:4], e, pac_rate=0.3)
    with pytest.raises(ValueError, match=r"same number of trials.*\(2, 6000\).*\(3, 150, 19\)"):
        biotac_descriptors(np.stack([pac, pac]), np.stack([e, e, e]))
