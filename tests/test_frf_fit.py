"""fit_frf on simulated Z dynamics with known truth, and on the real Nanonis sweep."""

import json
from pathlib import Path

import numpy as np
import pytest

import afmid
from afmid import DataError, FrequencyResponse
from afmid.frf import fit_frf
from afmid.frf.rational import Structure, response
from afmid.models import zdynamics
from afmid.models.noise import add_frf_noise

FREQ = np.geomspace(50.0, 20e3, 2000)
DELAY = 20e-6
PARAMS = zdynamics.ZDynamicsParams()
REAL_SWEEP = Path(__file__).resolve().parents[2] / "shared/data/real/frequency_response/frq-sweep001.dat"


def simulated(ratio, seed, level=0.01, freq=FREQ):
    rng = np.random.default_rng(seed)
    h = zdynamics.frequency_response(freq, ratio, PARAMS) * np.exp(-2j * np.pi * freq * DELAY)
    noisy = add_frf_noise(h, level, rng)
    return FrequencyResponse(freq, noisy), level * np.abs(h)


def nearest(table, freq):
    if len(table) == 0:
        return None
    k = int(np.argmin(np.abs(np.log(table["freq_hz"].to_numpy() / freq))))
    return table.iloc[k]


def true_in_band_modes(ratio):
    poles = zdynamics.z_transfer_function(ratio, PARAMS).poles()
    freqs = np.unique(np.round(np.abs(poles) / (2 * np.pi), 6))
    return freqs[(freqs >= FREQ[0]) & (freqs <= FREQ[-1])]


@pytest.fixture(scope="module")
def fits():
    """One automatic-order fit per stiffness ratio: zeros below, near cancellation, above."""
    out = {}
    for ratio, seed in ((0.5, 1), (8.0, 2), (2813.0, 3), (zdynamics.cancellation_ratio(PARAMS), 4)):
        frf, sigma = simulated(ratio, seed)
        out[ratio] = fit_frf(frf, noise_std=sigma)
    return out


def test_fits_converge_with_noise_level_chi_square(fits):
    for model in fits.values():
        assert model.converged
        # chi-square per real residual near 1 when the noise level is right
        assert 0.85 < model.reduced_chi_square < 1.15


@pytest.mark.parametrize("ratio", [0.5, 8.0, 2813.0])
def test_every_observable_mode_found_at_automatic_order(fits, ratio):
    model = fits[ratio]
    for f_true in true_in_band_modes(ratio):
        if abs(f_true - 2000.0) < 5.0 and ratio > 1:
            continue          # the 2 kHz zero sits < 0.1 half-bandwidth from its pole
        row = nearest(model.modes, f_true)
        assert row is not None and abs(row["freq_hz"] / f_true - 1) < 0.01, (ratio, f_true)
        assert abs(row["freq_hz"] - f_true) < 5 * row["freq_hz_stderr"]


@pytest.mark.parametrize("ratio, side", [(0.5, "below"), (8.0, "above"), (2813.0, "above")])
def test_bending_zero_on_the_right_side_within_a_fraction_of_a_percent(fits, ratio, side):
    model = fits[ratio]
    truth = zdynamics.bending_mode_zeros(ratio, PARAMS)[0]
    row = nearest(model.zeros, truth.zero_frequency_hz)
    assert row["side"] == side
    assert abs(row["freq_hz"] / truth.zero_frequency_hz - 1) < 2e-4
    assert abs(row["freq_hz"] - truth.zero_frequency_hz) < 5 * row["freq_hz_stderr"]
    pole = nearest(model.modes, 380.0)
    assert (row["freq_hz"] > pole["freq_hz"]) == (side == "above")


def test_cancelled_bending_modes_are_not_invented(fits):
    model = fits[zdynamics.cancellation_ratio(PARAMS)]
    for f in (380.0, 2000.0):
        row = nearest(model.modes, f)
        assert row is None or abs(np.log(row["freq_hz"] / f)) > 0.05
    # the modes that remain observable are still there
    for f in (4500.0, 7500.0):
        assert abs(nearest(model.modes, f)["freq_hz"] / f - 1) < 0.01


def test_delay_found_within_a_microsecond(fits):
    for model in fits.values():
        assert abs(model.delay - DELAY) < 1e-6
        assert model.params["delay"].stderr < 1e-6


def test_fixed_delay_is_held():
    frf, sigma = simulated(8.0, 5)
    model = fit_frf(frf, noise_std=sigma, delay=DELAY)
    assert model.delay == DELAY and not model.params["delay"].vary


def test_given_number_of_modes():
    frf, sigma = simulated(2813.0, 6)
    model = fit_frf(frf, noise_std=sigma, n_modes=4)
    assert model.structure.pole_pairs == 4
    assert model.search_log["orders"][-1]["pole_pairs"] == 4
    for f in (380.0, 2000.0, 4500.0, 7500.0):
        assert abs(nearest(model.modes, f)["freq_hz"] / f - 1) < 0.01


def test_single_lightly_damped_mode_q_1000():
    f0, zeta = 30e3, 5e-4
    freq = np.linspace(29.85e3, 30.15e3, 400)
    structure, theta = Structure.join(2e-9, 3e-6, [(f0, zeta)])
    h = response(structure, theta, freq)
    rng = np.random.default_rng(7)
    frf = FrequencyResponse(freq, add_frf_noise(h, 0.01, rng))
    model = fit_frf(frf, noise_std=0.01 * np.abs(h))
    mode = nearest(model.modes, f0)
    assert abs(mode["freq_hz"] - f0) < 4 * mode["freq_hz_stderr"]
    assert abs(mode["zeta"] - zeta) < 4 * mode["zeta_stderr"]
    assert mode["zeta_stderr"] < 0.05 * zeta
    assert model.modes["in_band"].sum() == 1


def test_stderr_is_honest_over_noise_draws():
    """The truth lies within 2 stderr in about 95 % of draws (a 2-mode model, 40 draws)."""
    freq = np.geomspace(200.0, 5e3, 600)
    structure, theta = Structure.join(0.5, 10e-6, [(800.0, 0.01), (2500.0, 0.05)],
                                      zero_pairs=[(1500.0, 0.03)])
    h = response(structure, theta, freq)
    rng = np.random.default_rng(8)
    inside, total = 0, 0
    for _ in range(40):
        frf = FrequencyResponse(freq, add_frf_noise(h, 0.01, rng))
        model = fit_frf(frf, noise_std=0.01 * np.abs(h))
        for name, true in zip(structure.names(), theta):
            p = model.params[name]
            inside += abs(p.value - true) < 2 * p.stderr
            total += 1
    assert 0.88 < inside / total <= 1.0


def test_transfer_function_export_matches_model(fits):
    model = fits[2813.0]
    tf = model.to_tf()
    f = np.array([100.0, 380.0, 3000.0, 15e3])
    delay_free = model.response(f) * np.exp(2j * np.pi * f * model.delay)
    np.testing.assert_allclose(tf(2j * np.pi * f), delay_free, rtol=1e-6)
    ss = model.to_ss()
    np.testing.assert_allclose(ss(2j * np.pi * f).ravel(), delay_free, rtol=1e-5)
    with_pade = model.to_tf(pade=6)
    np.testing.assert_allclose(with_pade(2j * np.pi * f[:2]), model.response(f[:2]), rtol=1e-3)
    np.testing.assert_allclose(model.dc_gain, float(np.real(tf(0))), rtol=1e-12)


def test_save_and_load_round_trip(tmp_path, fits):
    model = fits[8.0]
    path = tmp_path / "model.json"
    afmid.save(model, path)
    back = afmid.load(path)
    assert type(back).__name__ == "ModalModel"
    np.testing.assert_allclose(back.response(FREQ), model.response(FREQ))
    assert back.modes.equals(model.modes)
    with pytest.raises(DataError, match="overwrite"):
        afmid.save(model, path)


def test_report_and_plots(fits):
    model = fits[0.5]
    text = model.report()
    assert "[[Modes]]" in text and "[[Order selection]]" in text
    import matplotlib
    matplotlib.use("Agg")
    assert len(model.plot()) == 3      # no coherence measured: no coherence panel (issue 18)
    model.plot_pz()


def test_bad_input():
    freq = np.geomspace(100.0, 1e3, 50)
    h = 1.0 / (1 + 1j * freq / 300.0)
    with pytest.raises(DataError, match="band"):
        fit_frf(FrequencyResponse(freq, h), band=(5e3, 6e3))
    with pytest.raises(DataError, match="coherence is zero"):
        fit_frf(FrequencyResponse(freq, h, np.zeros_like(freq)))
    with pytest.raises(DataError, match="too few"):
        fit_frf(FrequencyResponse(freq[:8], h[:8]), n_modes=4)
    with pytest.raises(DataError, match="delay"):
        fit_frf(FrequencyResponse(freq, h), delay="soon")


def test_sim_dataset_glass_frf_matches_truth():
    truth = json.loads(Path("datasets/sim/truth.json").read_text())["A_glass_frf_14nN_2nm.csv"]
    model = fit_frf(afmid.read_frf("datasets/sim/A_glass_frf_14nN_2nm.csv"))
    assert "10 averages" in model.noise_basis
    assert abs(model.delay - truth["delay_s"]) < 1e-6
    assert abs(model.dc_gain / truth["dc_gain"] - 1) < 1e-3
    zero = nearest(model.zeros, truth["bending_modes"][0]["zero_frequency_hz"])
    assert zero["side"] == "above"
    assert abs(zero["freq_hz"] / truth["bending_modes"][0]["zero_frequency_hz"] - 1) < 2e-4


@pytest.mark.skipif(not REAL_SWEEP.exists(), reason="shared real data not present")
def test_real_nanonis_sweep_against_instrument_fit():
    frf = afmid.read_frf(REAL_SWEEP)
    header = frf.meta["header"]
    model = fit_frf(frf)
    mode = nearest(model.modes, float(header["f_res (Hz)"]))
    # the instrument's own fit: f_res 30281.52 Hz, Q 1161
    assert abs(mode["freq_hz"] - float(header["f_res (Hz)"])) < 1.0
    assert abs(mode["q_factor"] / float(header["Q"]) - 1) < 0.1


def test_analytic_gradient_matches_finite_differences():
    from afmid.frf.rational import log_response_gradient
    structure, theta = Structure.join(0.3, 1e-5, [(380.0, 0.003), (4500.0, 0.1)], [3000.0],
                                      [(400.0, -0.004)], [-9000.0])
    freq = np.geomspace(50.0, 2e4, 300)
    h, gradient = log_response_gradient(structure, theta, freq)
    for k in range(len(theta)):
        step = 1e-6 * max(abs(theta[k]), 1e-9)
        shifted = theta.copy()
        shifted[k] += step
        numeric = (np.log(response(structure, shifted, freq)) - np.log(h)) / step
        np.testing.assert_allclose(gradient[:, k], numeric, rtol=1e-3,
                                   atol=1e-6 * np.abs(gradient[:, k]).max())


def test_factors_scale_by_the_reciprocal_to_the_bit():
    """rational's factors write s / w as s * (1 / w) for speed; its comment claims the
    same values to the bit (numpy scales a complex by 1 / w when it divides it by a
    real w), which the results' identity across versions relies on."""
    from afmid.frf import rational
    rng = np.random.default_rng(5)
    s = 1j * rational.TWO_PI * np.sort(10 ** rng.uniform(0, 6, 3000))
    pairs = np.column_stack([10 ** rng.uniform(0, 6, 7), 10 ** rng.uniform(-4, 0, 7)])
    divided = s[None, :] / (rational.TWO_PI * pairs[:, :1])
    q = 1.0 + 2.0 * pairs[:, 1:2] * divided + divided * divided
    structure, theta = Structure.join(1.0, 0.0, pairs)
    h = rational.response(structure, theta, s.imag / rational.TWO_PI)
    assert np.array_equal(h, np.ones(len(s), complex) / np.prod(q, axis=0))
    # and the background's powers 0 and 1 without a complex power
    structure, theta = Structure.join(1.0, 0.0, [(3e3, 0.01)], background=[0.3 - 0.1j, 2e-6j])
    freq = s.imag / rational.TWO_PI
    expected = np.zeros(len(s), complex)
    for power, term in enumerate(structure.background_terms(theta)):
        expected += term * (1j * rational.TWO_PI * freq) ** power
    assert np.array_equal(rational.background_response(structure, theta, freq), expected)
