"""fit_contact and the shared FitResult: accuracy on simulated curves with known truth,
honest uncertainties, the JSON round trip, reports, errors, and a real cell curve."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from afmid.data import ForceCurve, Segment
from afmid.errors import DataError, FitError
from afmid.fitting import (FitResult, ParameterSpec, autocorrelation_inflation,
                           least_squares_fit, stderr_from_covariance)
from afmid.force import fit as force_fit
from afmid.force import laws as laws_module
from afmid.fitting.systems import Scaling
from afmid.force.laws import UnitBranchLaw, make_law
from afmid.force.maugis import LamProfile
from afmid.force.problem import Problem
from afmid.fitting import DeferredParameters
from afmid.force.fit import ContactFit, fit_contact
from afmid.force.vectorised import fit_contact_many
from afmid.io import read_force_curve
from afmid.models.contact import ContactLaw, hertz_force
from afmid.models.quasistatic import simulate_force_curve, to_force_curve

from conftest import DATASETS, ROOT, SHARED_REAL

SIM = ROOT / "datasets" / "sim"

R = 30e-9           # tip radius (m)
E_STAR = 20e6       # Pa
W = 0.02            # J/m^2
CONTACT_Z = 5e-9    # m
OFFSET, TILT = 3e-9, 0.01   # baseline added to every simulated deflection (m, m/m)


def simulated(model, *, k=0.2, noise=0.05e-9, seed=0, span=(-60e-9, 60e-9), n=2000,
              E_star=E_STAR, R=R, **law):
    """(quasi-static truth, ForceCurve with noise, baseline offset and tilt)."""
    contact = ContactLaw(model, E_star, R, **law)
    z = np.linspace(*span, n)
    sim = simulate_force_curve(contact, k, z, contact_z=CONTACT_Z)
    clean = to_force_curve(sim, noise=noise, rng=seed)
    segments = [Segment(s.z, deflection=s.deflection + OFFSET + TILT * (s.z - span[0]),
                        name=s.name) for s in clean.segments]
    return sim, ForceCurve(*segments, spring_constant=k, meta=dict(clean.meta))


def relative(value, truth):
    return abs(value / truth - 1.0)


# --------------------------------------------------------------------------- accuracy

def test_hertz_recovers_modulus_and_contact_point():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    result = fit_contact(curve, "hertz", tip_radius=R)
    p = result.params
    assert relative(p["E_star"].value, E_STAR) < 0.05
    assert abs(p["contact_point"].value - CONTACT_Z) < 0.3e-9
    assert result.segment == "approach" and result.converged
    assert 0.7 < result.reduced_chi_square < 1.3      # residual at the baseline noise
    assert result.pull_off is None and result.pull_in is None


@pytest.mark.parametrize("model, law", [("dmt", {"w": W, "hamaker": 1e-19}),
                                        ("jkr", {"w": W})])
def test_adhesive_models_recover_modulus_adhesion_and_pull_off(model, law):
    sim, curve = simulated(model, **law)
    result = fit_contact(curve, model, tip_radius=R)
    p = result.params
    assert result.segment == "retract"            # their default branch
    assert relative(p["E_star"].value, E_STAR) < 0.05
    assert relative(p["work_of_adhesion"].value, W) < 0.03
    assert abs(p["contact_point"].value - CONTACT_Z) < 0.3e-9
    assert relative(result.pull_off.force, sim.pull_off.force_before) < 0.03
    assert abs(result.pull_off.z - sim.pull_off.z) < 0.5e-9
    assert relative(result.adhesion_force, sim.retract.force.min()) < 0.03
    assert relative(result.model_pull_off_force, curve_law(model, **law).pull_off_force) < 0.03
    assert result.pull_in is not None               # both jump to contact on approach
    assert result.fit_range[0] >= result.pull_off.z - 1e-12


def curve_law(model, **law):
    return ContactLaw(model, E_STAR, R, **law)


def test_dmt_on_the_approach_starts_after_the_jump_to_contact():
    sim, curve = simulated("dmt", w=W, hamaker=1e-19)
    result = fit_contact(curve, "dmt", tip_radius=R, segment="approach")
    assert result.segment == "approach"
    assert result.fit_range[0] > sim.pull_in.z - 1e-12
    assert relative(result.params["E_star"].value, E_STAR) < 0.05
    assert relative(result.params["work_of_adhesion"].value, W) < 0.05


def test_maugis_recovers_modulus_and_brackets_lambda():
    sim, curve = simulated("maugis", k=1.0, noise=0.1e-9, w=W, lam=0.8, hamaker=1e-19)
    result = fit_contact(curve, "maugis", tip_radius=R)
    p = result.params
    assert relative(p["E_star"].value, E_STAR) < 0.08
    assert relative(p["work_of_adhesion"].value, W) < 0.1
    low, high = result.lam_interval["95%"]
    assert low <= 0.8 <= high
    assert abs(p["lam"].value - 0.8) < 2 * p["lam"].stderr
    assert abs(p["work_of_adhesion"].value - W) < 2 * p["work_of_adhesion"].stderr
    assert relative(result.pull_off.force, sim.pull_off.force_before) < 0.03


def test_poorly_constrained_lambda_is_said_so_with_an_interval_covering_the_truth():
    # weak adhesion and a noisy deflection: the branch shape barely tells DMT from JKR
    _, curve = simulated("maugis", noise=0.2e-9, w=0.01, lam=0.8, hamaker=1e-19)
    result = fit_contact(curve, "maugis", tip_radius=R)
    p = result.params
    assert any(w.startswith("lam ") and "work_of_adhesion follows" in w for w in result.warnings)
    low, high = result.lam_interval["95%"]
    assert low <= 0.8 <= high
    assert high / low > 4 and p["lam"].stderr > 0.5 * (high - low) / 4
    assert abs(p["work_of_adhesion"].value - 0.01) < 2 * p["work_of_adhesion"].stderr
    assert relative(p["E_star"].value, E_STAR) < 0.08
    assert "lam 95%" in result.report()


@pytest.mark.parametrize("model", ["hertz_cone", "hertz_pyramid"])
def test_sharp_tips(model):
    angle = np.radians(20)
    contact = ContactLaw(model, 5e6, None, half_angle=angle)
    sim = simulate_force_curve(contact, 0.05, np.linspace(-300e-9, 300e-9, 2000),
                               contact_z=20e-9)
    result = fit_contact(to_force_curve(sim, noise=0.1e-9, rng=3), model, tip_radius=None,
                         half_angle=angle)
    assert relative(result.params["E_star"].value, 5e6) < 0.05
    assert abs(result.params["contact_point"].value - 20e-9) < 0.5e-9


def test_contact_stiffness_and_youngs_modulus():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    result = fit_contact(curve, "hertz", tip_radius=R, poisson=0.5)
    p = result.params
    assert p["youngs_modulus"].value == pytest.approx(0.75 * p["E_star"].value)
    assert p["youngs_modulus"].stderr == pytest.approx(0.75 * p["E_star"].stderr)
    truth = ContactLaw("hertz", E_STAR, R).stiffness(5e-9)
    assert relative(float(result.stiffness_at(5e-9)), float(truth)) < 0.05
    assert list(p)[:2] == ["E_star", "youngs_modulus"]


# --------------------------------------------------------------------------- honesty

def test_hertz_stderr_covers_the_truth_about_95_percent_of_the_time():
    contact = ContactLaw("hertz", E_STAR, R)
    z = np.linspace(-100e-9, 100e-9, 2000)
    sim = simulate_force_curve(contact, 0.1, z, contact_z=CONTACT_Z)
    rng = np.random.default_rng(2024)
    inside = []
    for _ in range(60):
        clean = to_force_curve(sim, noise=0.1e-9, rng=rng)
        curve = ForceCurve(*[Segment(s.z, deflection=s.deflection + OFFSET + TILT * s.z,
                                     name=s.name) for s in clean.segments],
                           spring_constant=0.1)
        p = fit_contact(curve, "hertz", tip_radius=R).params
        inside.append([abs(p["E_star"].value - E_STAR) < 2 * p["E_star"].stderr,
                       abs(p["contact_point"].value - CONTACT_Z)
                       < 2 * p["contact_point"].stderr])
    coverage = np.mean(inside, axis=0)
    assert np.all((coverage >= 0.85) & (coverage <= 0.99)), coverage


def test_dmt_stderr_covers_the_truth_despite_a_van_der_waals_tail():
    # the attraction before contact (1/s^2, still 1 noise sigma 8 nm before the snap-in)
    # used to enter the approach baseline and tilt it: E* came out +0.2 % (1.8 of its
    # sigmas) high and was covered 60 % of the time; the baseline now fits the tail
    contact = ContactLaw("dmt", E_STAR, R, w=W, hamaker=1e-19)
    span = (-60e-9, 60e-9)
    sim = simulate_force_curve(contact, 0.2, np.linspace(*span, 2000), contact_z=CONTACT_Z)
    rng = np.random.default_rng(7)
    z_scores = []
    for _ in range(40):
        clean = to_force_curve(sim, noise=0.05e-9, rng=rng)
        curve = ForceCurve(*[Segment(s.z, deflection=s.deflection + OFFSET
                                     + TILT * (s.z - span[0]), name=s.name)
                             for s in clean.segments], spring_constant=0.2)
        p = fit_contact(curve, "dmt", tip_radius=R).params
        z_scores.append([(p["E_star"].value - E_STAR) / p["E_star"].stderr,
                         (p["work_of_adhesion"].value - W) / p["work_of_adhesion"].stderr])
    z_scores = np.array(z_scores)
    coverage = np.mean(np.abs(z_scores) < 2, axis=0)
    assert np.all(coverage >= 0.85), coverage
    assert np.all(np.abs(z_scores.mean(axis=0)) < 0.7), z_scores.mean(axis=0)


def maugis_draws(lam, seeds):
    """[(z of E*, z of w, whether the 95 % lambda interval holds lam)] of Maugis fits of
    noisy simulated curves (k 1 N/m, noise 0.1 nm) at ``lam``, one per seed."""
    out = []
    for seed in seeds:
        _, curve = simulated("maugis", k=1.0, noise=0.1e-9, seed=seed, w=W, lam=lam,
                             hamaker=1e-19)
        result = fit_contact(curve, "maugis", tip_radius=R)
        values, stderr = result.values, result.stderr
        low, high = result.lam_interval["95%"]
        out.append([(values["E_star"] - E_STAR) / stderr["E_star"],
                    (values["work_of_adhesion"] - W) / stderr["work_of_adhesion"],
                    low <= lam <= high])
    return np.array(out, float)


def test_maugis_stderr_and_lambda_interval_cover_the_truth():
    # lambda is barely constrained by one curve, so E* and w carry its spread along the
    # profile; the truth must still fall within 2 stderr and the 95 % interval
    draws = maugis_draws(0.8, range(100, 116))
    coverage = [np.mean(np.abs(draws[:, 0]) < 2), np.mean(np.abs(draws[:, 1]) < 2),
                np.mean(draws[:, 2])]
    assert np.all(np.array(coverage) >= 0.85), coverage


def test_maugis_stderr_honest_on_jkr_like_curves_whose_lambda_lands_at_either_end():
    # at lambda = 10 one noisy curve cannot tell JKR-like from lambda ~ 1: the best fit
    # lands at one end of its profile interval (near 1, or at 100), and E* and w with it;
    # their stderr must reach the other end (the spread measured from the best fit, not
    # half the range: before, w's coverage was 0.75 here and its rms z 1.8)
    z = maugis_draws(10.0, range(900, 920))[:, :2]
    assert np.all(np.mean(np.abs(z) < 2, axis=0) >= 0.9), z
    assert np.all(np.sqrt(np.mean(z ** 2, axis=0)) < 1.25), z


def test_range_sensitivity_flags_a_model_that_does_not_fit():
    # a cone curve fitted as a sphere: the modulus depends on how deep one fits
    angle = np.radians(35)
    sim = simulate_force_curve(ContactLaw("hertz_cone", 5e6, None, half_angle=angle), 0.05,
                               np.linspace(-300e-9, 300e-9, 2000), contact_z=20e-9)
    result = fit_contact(to_force_curve(sim, noise=0.1e-9, rng=4), "hertz", tip_radius=R)
    assert abs(result.range_sensitivity["E_star"]) > 0.05
    assert any("shallower half" in w for w in result.warnings)


def test_missing_uncertainty_is_a_warning_not_a_number():
    x = np.linspace(0.0, 1.0, 50)
    y = 2.0 * x

    def residual(v):        # a and b only ever appear as their sum: not separable
        return (v[0] + v[1]) * x - y

    specs = [ParameterSpec("a", 1.0, "m"), ParameterSpec("b", 0.5, "m")]
    outcome = least_squares_fit(residual, None, specs)
    params = outcome.params
    assert params["a"].stderr is None and params["b"].stderr is None
    assert any("could not be estimated" in w for w in outcome.warnings)
    result = FitResult(params, units=outcome.units, residual=outcome.residual,
                       warnings=outcome.warnings)
    assert "not estimated" in result.report()
    warnings = []
    assert stderr_from_covariance(np.diag([4.0, -1.0]), ["a", "b"], warnings=warnings) == {
        "a": 2.0, "b": None}
    assert len(warnings) == 1


def test_autocorrelation_inflation_leaves_white_noise_alone():
    rng = np.random.default_rng(0)
    assert autocorrelation_inflation(rng.standard_normal(2000))[0] == 1.0
    smooth = np.convolve(rng.standard_normal(2000), np.ones(20), "same")
    assert autocorrelation_inflation(smooth)[0] > 3.0


# --------------------------------------------------------------------------- results

def test_result_round_trips_through_json(tmp_path):
    sim, curve = simulated("jkr", w=W)
    result = fit_contact(curve, "jkr", tip_radius=R, poisson=0.3)
    text = json.dumps(result.to_dict(), allow_nan=False)
    back = FitResult.from_dict(json.loads(text))
    assert isinstance(back, ContactFit)
    for name, p in result.params.items():
        assert back.params[name].value == pytest.approx(p.value, rel=1e-12)
        assert back.params[name].stderr == pytest.approx(p.stderr, rel=1e-12)
        assert back.units[name] == result.units[name]
    assert back.params["E_star"].correl == pytest.approx(result.params["E_star"].correl)
    assert back.pull_off == result.pull_off and back.pull_in == result.pull_in
    assert back.segment == "retract" and back.fit_range == result.fit_range
    assert back.report() == result.report()
    np.testing.assert_allclose(back.residual, result.residual)
    path = result.save(tmp_path / "fit.json")
    assert FitResult.load(path).to_dict() == back.to_dict()
    assert back.stiffness_at(1e-9) == pytest.approx(result.stiffness_at(1e-9))
    compact = result.to_dict(data=False)
    assert compact["curve_data"] == {} and compact["residual"] is None
    assert FitResult.from_dict(compact).params["E_star"].value == result.params["E_star"].value


def test_values_and_stderr_match_the_lazily_built_parameters():
    _, curve = simulated("dmt", w=W, hamaker=1e-19)
    result = fit_contact(curve, "dmt", tip_radius=R, poisson=0.5)
    values, stderr = result.values, result.stderr          # no lmfit needed for these
    assert isinstance(result._params, DeferredParameters)
    params = result.params
    assert list(values) == list(params) == ["E_star", "youngs_modulus", "work_of_adhesion",
                                            "contact_point"]
    for name, p in params.items():
        assert values[name] == p.value and stderr[name] == p.stderr
    assert params["E_star"].correl and result.params is params        # built once
    assert result.values == values and result.contact_point == values["contact_point"]


# --------------------------------------------------------------------------- Maugis internals

def test_maugis_jacobian_matches_the_residual_also_for_points_held_at_the_fold():
    # the lambda column comes from dP/dlam tabulated with the branch, the rows of points
    # held at the fold from the fold alone: both must be the residual's derivatives
    law = UnitBranchLaw("maugis", R)
    truth, k = np.array([E_STAR, W, 0.8]), 1.0
    u_fold = law.equilibrium(truth, np.array([0.0]), k)[2]
    u = np.linspace(u_fold + 1e-10, u_fold + 30e-9, 400)
    deflection = law.evaluate(truth, law.equilibrium(truth, u, k)[0])[0] / k
    problem = Problem(law, u + CONTACT_Z, deflection, k, 0.1e-9)
    trial = np.array([E_STAR, W, 1.2, CONTACT_Z + 0.3e-9])    # jumps before the data end
    assert 0 < np.count_nonzero(problem.evaluate(trial)[3]) < len(u)
    analytic = problem.jacobian(trial)
    numeric = np.empty_like(analytic)
    for j in range(len(trial)):
        step = np.zeros(len(trial))
        step[j] = 1e-6 * abs(trial[j])
        numeric[:, j] = (problem.residual(trial + step)
                         - problem.residual(trial - step)) / (2 * step[j])
    scale = np.abs(numeric).max(axis=0)
    assert np.all(np.abs(analytic - numeric).max(axis=0) < 2e-4 * scale)


class _KnownProfile(LamProfile):
    """A lambda profile whose chi-square is a known function of log lambda (no curve):
    996 + excess(x) for 1000 points, so that the noise variance is 1."""

    def __init__(self, excess):
        super().__init__(SimpleNamespace(n_points=1000), None, 1.0, "known", "known")
        self.excess, self.fits = excess, 0

    def evaluate(self, lam, seed):
        self.fits += 1
        x, h = float(np.log(lam)), 1e-6
        slope = (self.excess(x + h) - self.excess(x - h)) / (2 * h)
        values = np.array([1.0, 1.0, lam, 0.0])
        self.points[x] = (996.0 + self.excess(x), values, slope)
        return values

    def scan(self):
        for lam in np.geomspace(*force_fit.LAM_RANGE, force_fit.LAM_PROFILE_POINTS):
            self.evaluate(lam, None)


def test_profile_crossings_converge_in_few_fits_on_either_side():
    centre = np.log(0.5)

    def excess(x):      # a well steeper than a parabola: sqrt(excess) is not a line
        t = (x - centre) / 0.3
        return t * t + 0.5 * t ** 4

    profile = _KnownProfile(excess)
    profile.scan()
    profile.evaluate(0.5, None)
    for level in (1.0, 4.0):
        for side in (-1, 1):
            before = profile.fits
            x, closed = profile.crossing(level, side, 1.0)
            assert closed and abs(excess(x) - level) < 0.1 * level
            assert profile.fits - before <= 3


def test_profile_valleys_and_intervals_span_a_narrow_valley_and_a_wide_one():
    # a narrow valley at lambda 0.44 (where the fold meets the data, on a real curve)
    # whose grid points all lie higher than one neighbour, and a wide one towards JKR
    # 0.3 above it: both are freed, and the 68 % interval spans both
    narrow = np.log(0.44)

    def excess(x):
        return min(((x - narrow) / 0.18) ** 2, 0.3 + 2.0 * np.exp(-(x + 0.3)))

    profile = _KnownProfile(excess)
    profile.scan()
    seeds = [float(np.log(seed[2])) for seed in profile.valley_seeds()]
    assert len(seeds) == 2 and seeds[0] == pytest.approx(np.log(100.0))
    assert narrow < seeds[1] < narrow + 0.5
    profile.evaluate(0.44, None)            # what the free fit finds in the narrow valley
    assert profile.crossing(1.0, +1, 1.0)[1] is False          # open towards JKR
    low, closed = profile.crossing(1.0, -1, 1.0)
    assert closed and low == pytest.approx(narrow - 0.18, abs=0.02)


def test_maugis_result_keeps_its_profile_through_json():
    _, curve = simulated("maugis", k=1.0, noise=0.1e-9, w=W, lam=0.8, hamaker=1e-19)
    result = fit_contact(curve, "maugis", tip_radius=R)
    back = ContactFit.from_json(result.to_json())
    assert back.lam_interval["95%"] == pytest.approx(result.lam_interval["95%"])
    np.testing.assert_allclose(back.lam_profile["delta_chi_square"],
                               result.lam_profile["delta_chi_square"])


def test_report_names_every_parameter_with_its_unit_and_the_data_used():
    from afmid.numbers import display_unit
    _, curve = simulated("dmt", w=W, hamaker=1e-19)
    result = fit_contact(curve, "dmt", tip_radius=R, poisson=0.5)
    report = result.report()
    lines = report.splitlines()
    for name, unit in result.units.items():
        line = next(line for line in lines if line.strip().startswith(name))
        shown = display_unit(unit, result.values[name])[1]    # issue 18: prefixed, with ±
        assert f" {shown}" in line and "±" in line
    assert "retract" in report and "fit range" in report and "pull-off" in report
    assert "[[Correlations]]" in report and "[[Warnings]]" in report


def test_plot_marks_data_fit_contact_point_and_pull_off():
    _, curve = simulated("jkr", w=W)
    result = fit_contact(curve, "jkr", tip_radius=R)
    top, bottom = result.plot()
    labels = [line.get_label() for line in top.get_lines()]
    assert {"retract data", "jkr fit", "contact point", "pull-off"} <= set(labels)
    assert len(bottom.get_lines()) >= 1
    back = FitResult.from_dict(result.to_dict())
    assert back.plot() is not None            # a loaded result plots without the data


# --------------------------------------------------------------------------- bad input

def test_adhesive_model_without_pull_off_is_a_fit_error_naming_the_curve():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    with pytest.raises(FitError, match="pull-off") as info:
        fit_contact(curve, "jkr", tip_radius=R)
    assert info.value.source == curve.source and "simulated" in str(info.value)


def test_too_few_points_in_contact():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    with pytest.raises(FitError, match="points in contact") as info:
        fit_contact(curve, "hertz", tip_radius=R, fit_range=(-100e-9, 5.5e-9))
    assert info.value.source == curve.source


def test_a_sample_too_stiff_for_the_lever_is_a_fit_error_not_a_huge_modulus():
    # 100 GPa under a 0.01 N/m lever: the indentation (10 pm) hides in 100 pm of noise
    _, curve = simulated("hertz", k=0.01, noise=0.1e-9, span=(-100e-9, 100e-9), E_star=1e11)
    with pytest.raises(FitError, match="does not determine E_star|not determined"):
        fit_contact(curve, "hertz", tip_radius=R)


def test_hertz_on_a_rigid_reference_with_a_stale_sensitivity_is_a_fit_error():
    # a stale InvOLS turns a hard reference's straight branch into slope 0.90 or 1.08:
    # a linear 'indentation' that a Hertz fit would read as a confident, wrong modulus
    for name, slope in (("A_glass_reference_curve.txt", "0.90"),
                        ("B_pdms_reference_curve.csv", "1.08")):
        curve = read_force_curve(SIM / name)
        with pytest.raises(FitError, match=f"straight line in z .*slope {slope}"):
            fit_contact(curve, "hertz", tip_radius=20e-9)
        stacked, = fit_contact_many([curve], "hertz", tip_radius=20e-9)
        assert isinstance(stacked, FitError) and "straight line in z" in str(stacked)


def test_a_retract_that_cannot_be_prepared_leaves_the_approach_fit_standing():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    retract = curve.retract
    free = retract.z < CONTACT_Z - 20e-9          # a retract that starts off the sample
    broken = ForceCurve(curve.approach, Segment(retract.z[free],
                                                deflection=retract.deflection[free],
                                                name="retract"),
                        spring_constant=curve.spring_constant, meta=dict(curve.meta))
    whole, = fit_contact_many([curve], "hertz", tip_radius=R)
    for result in (fit_contact(broken, "hertz", tip_radius=R),
                   *fit_contact_many([broken], "hertz", tip_radius=R)):
        assert result.adhesion_force is None and result.pull_off is None
        assert any("retract is left out" in w for w in result.warnings)
        assert result.params["E_star"].value == pytest.approx(
            whole.params["E_star"].value, rel=1e-9)


def test_a_retract_hidden_by_a_stale_sensitivity_says_so():
    curve = read_force_curve(SIM / "B_pdms_reference_curve.csv")
    with pytest.raises(DataError, match=r"retract: 1 .*slope 1\.08\d > 1.*fit_invols"):
        fit_contact(curve, "dmt", tip_radius=20e-9)


def test_non_finite_model_is_a_fit_error(monkeypatch):
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    monkeypatch.setattr(laws_module, "hertz_force", lambda delta, E, R: np.full_like(delta, np.nan))
    with pytest.raises(FitError) as info:
        fit_contact(curve, "hertz", tip_radius=R)
    assert info.value.source == curve.source


def test_a_fit_that_does_not_converge_is_an_error_not_a_result():
    x = np.linspace(0.0, 1.0, 50)
    with pytest.raises(FitError, match="did not converge"):
        least_squares_fit(lambda v: np.exp(v[0] * x) - np.exp(3.0 * x), None,
                          [ParameterSpec("rate", 0.1, "1/s", scale=1.0)], max_nfev=2,
                          source="test data")


@pytest.mark.parametrize("kwargs, match", [
    ({"model": "sneddon", "tip_radius": R}, "unknown contact model"),
    ({"model": "hertz", "tip_radius": -1.0}, "tip_radius"),
    ({"model": "hertz_cone", "tip_radius": None, "half_angle": 35.0}, "degrees"),
    ({"model": "hertz", "tip_radius": R, "poisson": 0.7}, "poisson"),
])
def test_bad_arguments_are_data_errors(kwargs, match):
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    with pytest.raises(DataError, match=match):
        fit_contact(curve, **kwargs)


def test_missing_spring_constant_is_a_data_error():
    _, curve = simulated("hertz", k=0.1, noise=0.1e-9, span=(-100e-9, 100e-9))
    bare = ForceCurve(*curve.segments, meta={"source": "no-k.csv"})
    with pytest.raises(DataError, match="spring constant"):
        fit_contact(bare, "hertz", tip_radius=R)


# --------------------------------------------------------------------------- real data

def test_real_cell_curve_hertz_fit():
    # JPK CellHesion curve on a soft cell-like sample; the file does not say which tip
    # was used, so only sanity is checked (a colloidal probe of a few micrometres)
    from afmid.io import read_force_curve

    curve = read_force_curve(DATASETS / "fmt-jpk-fd_spot3-0192.jpk-force")
    result = fit_contact(curve, "hertz", tip_radius=5e-6, poisson=0.5)
    p = result.params
    assert result.converged and 1e2 < p["E_star"].value < 1e6
    assert np.isfinite(p["E_star"].stderr) and 0 < p["E_star"].stderr < p["E_star"].value
    z = curve.approach.z
    assert z.min() < p["contact_point"].value < z.max()
    assert np.isfinite(p["contact_point"].stderr)
    assert result.adhesion_force < 0
    json.dumps(result.to_dict(), allow_nan=False)


@pytest.mark.parametrize("model", ["jkr", "dmt"])
def test_adhesive_fit_of_a_rigid_reference_says_E_star_is_not_determined(model):
    """The glass reference curve: the contact branch is a straight line within the noise,
    so JKR/DMT say E_star is not determined (a lower bound, issue 16: w still comes
    from the pull-off) with a clear reason instead of a non-converged solver."""
    from afmid import read_force_curves
    curves = read_force_curves(DATASETS.parent / "sim" / "A_glass_reference_curve.txt")
    curve = curves[0] if isinstance(curves, (list, tuple)) else curves
    result = fit_contact(curve, model, tip_radius=10e-9)
    assert result.modulus_bound == "lower" and result.stderr["E_star"] is None
    message = [s for s in result.selection if s.what == "E_star"][0].reason
    assert "within the deflection noise" in message and "too stiff for this lever" in message
    assert "did not converge" not in message
    assert any("lower bound" in w for w in result.warnings)


def test_a_wild_trial_step_is_rejected_not_an_overflow():
    # a log-parameter step past the float range (seen on a real Asylum curve whose
    # sample is far stiffer than the lever) must end as a FitError, not OverflowError
    scaling = Scaling([ParameterSpec("E_star", 1e6, min=0.0, log=True)])
    assert scaling.si(np.array([1e4]))[0] == np.inf
    path = SHARED_REAL / "force_curves" / "IgorIBWReader_ForceCurve.ibw"
    if path.exists():
        with pytest.raises(FitError, match="not determined"):
            fit_contact(read_force_curve(path), "hertz", tip_radius=20e-9)


def test_no_maugis_fit_lets_measured_contact_points_cross_its_fold():
    # every retract point fitted was measured in contact, so an admissible Maugis law has
    # its fold beyond all of them; with a weak fold penalty a law crossing the last few
    # made a narrow, lowest valley of the lambda profile (here w came out 3.9 stderr off)
    truth = dict(w=0.02, lam=10.0)
    _, curve = simulated("maugis", k=0.5, noise=0.1e-9, seed=238, E_star=20e6,
                         hamaker=1e-19, **truth)
    result = fit_contact(curve, "maugis", tip_radius=R)
    seen = force_fit.observe(curve, "retract", None, "maugis")
    index = force_fit.fit_window(seen["prepared"], "maugis", None, seen["pull_off"],
                                 seen["pull_in"], None)
    law = make_law("maugis", R, None)
    problem = force_fit.build_problem(seen, law, index, "maugis", None)[0]
    values = np.array([result.values[name] for name in
                       ("E_star", "work_of_adhesion", "lam", "contact_point")])
    assert not np.any(problem.evaluate(values)[3])          # no point held at the fold
    w, sd = result.values["work_of_adhesion"], result.stderr["work_of_adhesion"]
    assert abs(w - truth["w"]) < 2.5 * sd


@pytest.mark.parametrize("model", ["hertz", "dmt", "jkr"])
def test_eval_gives_the_fitted_model_at_new_points(model):
    # eval(z) is the fit's own model (lever and contact in equilibrium) at any z, and
    # eval(delta, of="indentation") the law alone: both checked against what the fit
    # stored and the law of afmid.models.contact
    law = {} if model == "hertz" else {"w": W, **({"hamaker": 1e-19} if model == "dmt" else {})}
    _, curve = simulated(model, **law)
    fit = fit_contact(curve, model, tip_radius=R)
    z = fit.curve_data["fit_z"]
    expected = fit.curve_data["model_force"]
    assert np.allclose(fit.eval(z), expected, rtol=0, atol=1e-9 * np.max(np.abs(expected)))
    assert fit.eval(z[5]).shape == () and fit.eval(z.reshape(-1, 1)).shape == (len(z), 1)
    if model == "hertz":
        delta = np.linspace(0.0, 5e-9, 7)
        assert np.allclose(fit.eval(delta, of="indentation"),
                           hertz_force(delta, fit.values["E_star"], R), rtol=1e-12)
    with pytest.raises(DataError, match="of must be"):
        fit.eval(z, of="force")


def test_smooth_columns_of_the_varied_parameters_are_the_jacobian_columns():
    """Problem.smooth_columns(values, varied) gives only the asked columns (z0 last), the
    same numbers as the Jacobian's, which the damped Gauss-Newton steps fuse."""
    from afmid.force.problem import example_problem

    problem, _ = example_problem()
    values = np.array([1.2e6, 2e-9])
    J = problem.jacobian(values)
    for varied in ([0, 1], [0], [1]):
        columns = problem.smooth_columns(values, varied)
        assert len(columns) == len(varied)
        for column, j in zip(columns, varied):
            np.testing.assert_allclose(column, J[:, j], rtol=1e-12, atol=0.0)
