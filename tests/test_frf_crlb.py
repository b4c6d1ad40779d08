"""The Cramer-Rao machinery of afmid.frf.crlb (the bench's yardstick) checked on its own."""

import contextlib

import numpy as np
import pytest

import afmid
from afmid.frf import fit_frf
from afmid.frf.crlb import cramer_rao_bound, crlb_std, fisher_information
from afmid.frf.rational import Structure, response
from afmid.models.noise import add_frf_noise

try:        # the vector fits' least squares are small: BLAS threads only oversubscribe
    from threadpoolctl import threadpool_limits
except ImportError:                                    # pragma: no cover
    def threadpool_limits(limits=None):
        return contextlib.nullcontext()


def single_mode():
    structure, theta = Structure.join(1.5, 10e-6, pole_pairs=[(1000.0, 0.02)])
    freq = np.logspace(np.log10(100.0), np.log10(10e3), 400)
    return structure, theta, freq


def finite_difference_crlb(structure, theta, freq, sigma):
    """sqrt(diag(inv(J^T J))) with J by central differences of the real stacked residual."""
    def residual(t):
        h = response(structure, t, freq)
        return np.concatenate([h.real, h.imag]) * np.sqrt(2.0) / np.concatenate([sigma, sigma])
    columns = []
    for k in range(len(theta)):
        step = 1e-6 * (abs(theta[k]) if theta[k] != 0 else 1.0)
        up, down = theta.copy(), theta.copy()
        up[k] += step
        down[k] -= step
        columns.append((residual(up) - residual(down)) / (2 * step))
    jac = np.column_stack(columns)
    scale = 1.0 / np.linalg.norm(jac, axis=0)
    cov = np.linalg.inv((jac * scale).T @ (jac * scale)) * np.outer(scale, scale)
    return np.sqrt(np.diag(cov))


def test_crlb_matches_finite_difference_jacobian():
    structure, theta, freq = single_mode()
    sigma = 0.01 * np.abs(response(structure, theta, freq))
    analytic = np.sqrt(np.diag(cramer_rao_bound(structure, theta, freq, sigma)))
    numeric = finite_difference_crlb(structure, theta, freq, sigma)
    names = structure.names()
    for name in ("mode1_freq", "mode1_zeta"):
        i = names.index(name)
        assert analytic[i] == pytest.approx(numeric[i], rel=0.01), name
    np.testing.assert_allclose(analytic, numeric, rtol=0.01)


def test_fisher_scales_with_noise_and_fixed_parameters():
    structure, theta, freq = single_mode()
    f1 = fisher_information(structure, theta, freq, 0.01)
    f2 = fisher_information(structure, theta, freq, 0.02)
    np.testing.assert_allclose(f1, 4.0 * f2, rtol=1e-12)
    # holding the delay drops its row and column and can only tighten the others
    free = crlb_std(structure, theta, freq, 0.01)
    held = crlb_std(structure, theta, freq, 0.01, fixed=("delay",))
    assert "delay" not in held
    assert held["mode1_freq"] <= free["mode1_freq"] * (1 + 1e-12)
    with pytest.raises(ValueError):
        crlb_std(structure, theta, freq, 0.01, fixed=("nope",))


def test_monte_carlo_of_fit_frf_reaches_the_bound():
    structure, theta = Structure.join(0.5, 5e-6, pole_pairs=[(800.0, 0.01), (3000.0, 0.03)])
    freq = np.logspace(np.log10(100.0), np.log10(10e3), 500)
    h = response(structure, theta, freq)
    sigma = 0.01 * np.abs(h)
    bound = crlb_std(structure, theta, freq, sigma)
    rng = np.random.default_rng(12345)
    estimates = {name: [] for name in bound if name.startswith("mode")}
    for _ in range(20):
        frf = afmid.FrequencyResponse(freq, add_frf_noise(h, 0.01, rng))
        with threadpool_limits(1):
            modes = fit_frf(frf, noise_std=sigma, max_modes=4).modes
        found = modes["freq_hz"].to_numpy()
        for i, (f_true, zeta_true) in enumerate(((800.0, 0.01), (3000.0, 0.03)), start=1):
            k = int(np.argmin(np.abs(np.log(found / f_true))))
            estimates[f"mode{i}_freq"].append(found[k] - f_true)
            estimates[f"mode{i}_zeta"].append(modes["zeta"].to_numpy()[k] - zeta_true)
    for name, errors in estimates.items():
        rmse = np.sqrt(np.mean(np.square(errors)))
        assert rmse / bound[name] < 1.6, (name, rmse, bound[name])
