"""misfit_by_band's most significant run of same-sign residuals: the vectorised search
chooses the run, and states the score, that a loop over every run does (ties included:
the first of equal runs)."""

import numpy as np
import pytest

from afmid.thermal.fit import misfit_by_band


def loop_over_runs(u, n):
    """(first, last index, score) of the first run with the largest n (sum u)^2 / L."""
    cuts = np.flatnonzero(np.diff(np.sign(u)) != 0) + 1
    best, best_score = None, -1.0
    for run in np.split(np.arange(len(u)), cuts):
        score = float(n * u[run].sum() ** 2 / len(run))
        if score > best_score:
            best, best_score = run, score
    return int(best[0]), int(best[-1]), best_score


@pytest.mark.parametrize("seed", range(40))
def test_the_run_is_the_one_a_loop_over_the_runs_finds(seed):
    rng = np.random.default_rng(seed)
    m = int(rng.integers(5, 3000))
    n = float(rng.choice([1, 16, 256]))
    u = rng.gamma(n, size=m) / n - 1.0
    if seed % 3 == 0:               # a shoulder: long runs
        u += 0.3 * np.sin(np.arange(m) / rng.uniform(3.0, 300.0))
    if seed % 4 == 0:               # coarse values: many runs of equal score
        u = np.round(u, 1)
    f = 1e3 + 10.0 * np.arange(m)
    first, last, score = loop_over_runs(u, n)
    misfit = misfit_by_band(f, u, n)
    assert misfit["run_hz"] == [f[first], f[last]]
    assert misfit["run_bins"] == last - first + 1
    assert misfit["run_chi_square"] == score
    assert misfit["run_mean_ratio"] == float(1.0 + u[first:last + 1].mean())


def test_equal_runs_give_the_first():
    u = np.array([0.5, -0.5, 0.5, -0.5, 0.5, -0.5])
    misfit = misfit_by_band(np.arange(6.0), u, 4.0)
    assert misfit["run_hz"] == [0.0, 0.0] and misfit["run_chi_square"] == 1.0
