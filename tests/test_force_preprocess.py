"""Force-curve preprocessing and calibration (afmid.force): baseline, contact point, sign,
InvOLS and contact stiffness, on simulated curves with known truth and on real files.

Simulated curves come from afmid.models (ContactLaw + simulate_force_curve) with our own
offset, tilt, white noise and contact point, all seeded.  Real files: tests/data/README.md.
"""

import json
from functools import lru_cache

import numpy as np
import pytest

import afmid
from afmid import DataError, ForceCurve, Segment
from afmid.force import (Baseline, check_deflection_sign, contact_stiffness,
                         estimate_contact_point, fit_baseline, fit_invols, locate_contact,
                         prepare)
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve

from conftest import ROOT, TEST_DATA

SIM = ROOT / "datasets" / "sim"
NOISE = 0.2e-9               # m, deflection noise of a typical optical lever
FLIPSIGN = TEST_DATA / "fmt-jpk-fd_flipsign_2015.05.22-15.31.49.352.jpk-force"
CALIBRATION = TEST_DATA / "fmt-jpk-cl_calibration_force-save-2015.02.04-11.25.21.294.jpk-force"

LAWS = {
    # k_s/k_c ~ 3 at 10 nN with k_c = 0.1 N/m: a soft gel under a 1 um sphere
    "soft_hertz": ContactLaw("hertz", 6.7e5, 1e-6),
    # k_s/k_c ~ 150 at 10 nN: a glassy polymer under a 20 nm tip
    "stiff_hertz": ContactLaw("hertz", 1.67e9, 20e-9),
    "dmt": ContactLaw("dmt", 1e9, 20e-9, w=0.05, hamaker=5e-20),
    # JKR-like: Maugis-Dugdale with large lambda and a van der Waals tail, and plain JKR
    "maugis_jkr": ContactLaw("maugis", 3.3e6, 100e-9, w=0.05, lam=3.0, hamaker=5e-20),
    "jkr": ContactLaw("jkr", 1e8, 20e-9, w=0.05),
    # an effectively rigid reference: k_c/k_s < 2e-5, far below the InvOLS stderr
    "rigid": ContactLaw("dmt", 1e13, 20e-9, w=0.02, hamaker=5e-20),
}


# --------------------------------------------------------------------------- simulation

@lru_cache(maxsize=None)
def _noise_free(law_name, k_c, contact_z, max_force, z_before, points):
    """Approach and retract sweeps, noise-free, from z_before out of contact to max_force."""
    law = LAWS[law_name]
    z_end = contact_z + law.indentation_at(max_force) + max_force / k_c
    z = np.linspace(contact_z - z_before, z_end, points)
    return simulate_force_curve(law, k_c, z, contact_z=contact_z)


def simulated(law_name, *, k_c=0.1, contact_z=50e-9, max_force=20e-9, z_before=300e-9,
              points=3000, offset=4e-9, tilt=0.01, noise=NOISE, seed=0, invols=None,
              stored="m", header_invols=None):
    """(ForceCurve, QuasiStaticCurve): the model's sweeps plus a virtual-deflection line
    offset + tilt (z - z_first) and white noise.  ``stored`` 'm' or 'V' (with ``invols``,
    the true sensitivity); a curve stored in m says ``header_invols`` in its header."""
    sim = _noise_free(law_name, k_c, contact_z, max_force, z_before, points)
    rng = np.random.default_rng(seed)
    z_first = sim.approach.z[0]
    segments = []
    for name, sweep in (("approach", sim.approach), ("retract", sim.retract)):
        d = (sweep.deflection + offset + tilt * (sweep.z - z_first)
             + noise * rng.standard_normal(len(sweep.z)))
        if stored == "V":
            segments.append(Segment(sweep.z, deflection_volts=d / invols, name=name))
        elif invols is not None:        # m, written with the header's (stale) sensitivity
            segments.append(Segment(sweep.z, deflection=d / invols * header_invols, name=name))
        else:
            segments.append(Segment(sweep.z, deflection=d, name=name))
    file_invols = invols if stored == "V" else header_invols
    curve = ForceCurve(*segments, spring_constant=k_c, invols=file_invols,
                       meta={"source": f"simulated {law_name} #{seed}"})
    return curve, sim


def noise_equivalent_indentation(law, k_c, sigmas=3.0):
    """Indentation at which the contact force rises `sigmas` deflection-noise levels."""
    return _loading_depth_from_zero(law, sigmas * NOISE * k_c)


def _loading_depth_from_zero(law, force):
    branch = law.branch(2000, max_indentation=law.indentation_scale)
    inside = branch["in_contact"]
    return float(np.interp(force, branch["force"][inside], branch["delta"][inside]))


# --------------------------------------------------------------------------- baseline

def test_baseline_offset_and_tilt_recovered_within_noise():
    rng = np.random.default_rng(11)
    for law_name in ("soft_hertz", "dmt", "maugis_jkr"):
        offset, tilt = rng.uniform(-20e-9, 20e-9), rng.uniform(-0.02, 0.02)
        curve, sim = simulated(law_name, offset=offset, tilt=tilt, seed=3)
        a = curve.approach
        base = fit_baseline(a.z, a.deflection)
        assert isinstance(base, Baseline) and base.z_start == a.z[0]
        # the tilt of n points over L: sigma sqrt(12/n)/L; the robust fit costs ~5 %
        expected = NOISE * np.sqrt(12 / base.n_points) / (base.z_end - base.z_start)
        # these tails are too weak to bias the line: it is fitted alone
        assert base.tail == 0.0
        assert base.tilt_stderr == pytest.approx(expected, rel=0.25)
        assert abs(base.tilt - tilt) < 4 * base.tilt_stderr, law_name
        assert abs(base.offset - offset) < 4 * base.offset_stderr, law_name
        assert base.noise == pytest.approx(NOISE, rel=0.1)
        # the fit stops before the contact (and before any snap-in)
        pull_in = sim.pull_in.z if sim.pull_in else sim.contact_z
        assert base.z_end < min(pull_in, sim.contact_z)


def test_baseline_stderr_is_honest_over_noise_draws():
    tilts, offsets = [], []
    for seed in range(40):
        curve, _ = simulated("dmt", seed=seed, offset=-7e-9, tilt=0.013)
        base = fit_baseline(curve.approach.z, curve.approach.deflection)
        tilts.append((base.tilt - 0.013) / base.tilt_stderr)
        offsets.append((base.offset + 7e-9) / base.offset_stderr)
    for z_scores in (np.array(tilts), np.array(offsets)):
        assert 0.7 < z_scores.std() < 1.3
        assert abs(z_scores.mean()) < 0.5


def test_baseline_robust_to_spikes_and_a_given_contact_index():
    curve, sim = simulated("soft_hertz", seed=5, tilt=-0.015)
    z, d = curve.approach.z, np.array(curve.approach.deflection)
    clean = fit_baseline(z, d)
    spiky = d.copy()
    rng = np.random.default_rng(2)
    hits = rng.choice(np.flatnonzero(z < sim.contact_z - 50e-9), 30, replace=False)
    spiky[hits] += rng.choice([-1, 1], 30) * 40 * NOISE          # 1 % outliers of 40 sigma
    robust = fit_baseline(z, spiky)
    assert abs(robust.tilt - clean.tilt) < 2 * clean.tilt_stderr
    assert robust.noise == pytest.approx(clean.noise, rel=0.1)
    given = fit_baseline(z, d, contact_index=int(np.searchsorted(z, sim.contact_z)),
                         fraction=0.5)
    assert abs(given.tilt + 0.015) < 4 * given.tilt_stderr
    assert given.z_end < z[0] + 0.5 * (sim.contact_z - z[0]) + 1e-12


# --------------------------------------------------------------------------- contact point

@pytest.mark.parametrize("law_name", ["soft_hertz", "stiff_hertz"])
def test_contact_point_of_smooth_curves_within_noise_equivalent_indentation(law_name):
    law = LAWS[law_name]
    rng = np.random.default_rng(7)
    tolerance = 3 * NOISE + 2 * noise_equivalent_indentation(law, 0.1)
    for seed in range(3):
        contact_z = rng.uniform(20e-9, 80e-9)
        curve, _ = simulated(law_name, contact_z=contact_z, seed=seed,
                             offset=rng.uniform(-10e-9, 10e-9))
        prepared = prepare(curve)
        assert prepared.contact.kind == "smooth"
        assert abs(prepared.contact_z - contact_z) < tolerance, (seed, prepared.contact_z)
        z = prepared.z
        assert z[prepared.contact_index - 1] < prepared.contact_z <= z[prepared.contact_index]
        # the indentation is positive in contact (to within the deflection noise)
        inside = prepared.indentation[prepared.in_contact]
        assert np.median(inside) > 0 and np.mean(inside < -3 * NOISE) < 0.01


@pytest.mark.parametrize("law_name", ["dmt", "maugis_jkr", "jkr"])
def test_contact_point_of_adhesive_curves_is_where_the_tip_lands(law_name):
    """Z0 is bracketed by the tip positions before and after the snap-in; the estimate is
    the landing point, late by the jump-in indentation (0 for DMT-like contacts)."""
    rng = np.random.default_rng(8)
    for seed in range(3):
        contact_z = rng.uniform(20e-9, 80e-9)
        curve, sim = simulated(law_name, contact_z=contact_z, seed=seed)
        prepared = prepare(curve)
        estimate = prepared.contact
        assert estimate.kind in ("snap-in", "dip")
        step = float(np.median(np.diff(prepared.z)))
        slack = 3 * NOISE + step
        low, high = estimate.z_bracket
        assert low - slack < contact_z < high + slack
        jump_in = sim.pull_in.indentation_after
        assert abs(prepared.contact_z - (contact_z + jump_in)) < slack, (seed, jump_in)
        # the contact is the first point after the jump (where the tip touches), and Z0 the
        # tip position there, not the z of the dip
        i, d = prepared.contact_index, prepared.deflection
        assert d[i - 1] - d[i] > estimate.threshold and d[i] < -estimate.threshold
        assert prepared.contact_z == pytest.approx(prepared.z[i] - d[i])


def test_estimate_contact_point_on_plain_arrays_and_given_contact_z():
    curve, sim = simulated("soft_hertz", seed=4, offset=0.0, tilt=0.0)
    z, d = curve.approach.z, curve.approach.deflection
    index = estimate_contact_point(z, d, noise=NOISE)
    assert index == locate_contact(z, d, noise=NOISE).index
    assert abs(z[index] - sim.contact_z) < 5e-9
    given = prepare(curve, contact_z=sim.contact_z)
    assert given.contact_z == sim.contact_z
    assert abs(given.contact_index - index) <= 15


# --------------------------------------------------------------------------- sign

def _negated(curve):
    segments = [Segment(s.z, deflection=-np.asarray(s.deflection), name=s.name)
                for s in curve.segments]
    return ForceCurve(*segments, spring_constant=curve.spring_constant, invols=curve.invols,
                      meta={"source": f"{curve.source} (sign flipped)"})


def test_inverted_sign_is_detected_and_flip_sign_accepts_it():
    curve, _ = simulated("dmt", seed=1)
    flipped = _negated(curve)
    assert check_deflection_sign(curve.approach.z, curve.approach.deflection) == 1
    assert check_deflection_sign(flipped.approach.z, flipped.approach.deflection) == -1
    with pytest.raises(DataError, match="sign looks inverted") as err:
        prepare(flipped)
    assert "simulated dmt #1 (sign flipped)" in str(err.value)
    righted = prepare(flipped, flip_sign=True)
    original = prepare(curve)
    assert righted.contact_z == pytest.approx(original.contact_z, abs=1e-15)
    np.testing.assert_allclose(righted.indentation, original.indentation, atol=1e-15)
    with pytest.raises(DataError, match="already rises"):
        prepare(curve, flip_sign=True)


def test_real_flipsign_file_read_right_way_up_and_its_negation_detected():
    """The file is named for a loader bug that flipped its sign; read correctly it is upright,
    and the negated curve (what that loader produced) must be caught."""
    curve = afmid.read_force_curve(FLIPSIGN)
    a = curve.approach
    assert check_deflection_sign(a.z, a.deflection) == 1
    prepared = prepare(curve)
    assert prepared.in_contact.sum() > 100
    assert prepared.force[-1] > 2e-9             # pushes ~3 nN at the turn-around
    flipped = _negated(curve)
    assert check_deflection_sign(flipped.approach.z, flipped.approach.deflection) == -1
    with pytest.raises(DataError, match="sign looks inverted") as err:
        prepare(flipped)
    assert FLIPSIGN.name in str(err.value)
    assert prepare(flipped, flip_sign=True).contact_z == pytest.approx(prepared.contact_z)


# --------------------------------------------------------------------------- prepare

def test_prepare_retract_shares_the_approach_baseline_and_contact():
    curve, sim = simulated("dmt", seed=2)
    approach, retract = prepare(curve), prepare(curve, "retract")
    assert retract.baseline == approach.baseline
    assert retract.contact_z == approach.contact_z
    np.testing.assert_allclose(retract.force, retract.deflection * 0.1)
    np.testing.assert_allclose(retract.indentation,
                               (retract.z - retract.contact_z) - retract.deflection)
    # the retract's contact run starts at the turn-around and holds the high forces
    assert retract.in_contact[0] and retract.in_contact.sum() >= 10
    assert retract.force[retract.in_contact].max() == pytest.approx(20e-9, rel=0.05)
    # the baseline-corrected free lever reads zero force on both sweeps
    free = approach.z < approach.baseline.z_end
    assert abs(np.median(approach.force[free])) < 0.2 * NOISE * 0.1


def test_retract_only_curve_takes_its_baseline_and_contact_from_the_retract():
    curve, sim = simulated("soft_hertz", seed=9)
    alone = ForceCurve(None, curve.retract, spring_constant=0.1,
                       meta={"source": "retract only"})
    prepared = prepare(alone, "retract")
    full = prepare(curve, "retract")
    assert abs(prepared.contact_z - full.contact_z) < 3e-9
    assert abs(prepared.baseline.tilt - full.baseline.tilt) < 4 * full.baseline.tilt_stderr
    # the estimate's index is in the retract's own order: the last point in contact
    assert abs(prepared.contact.index - prepared.contact_index) <= 3
    with pytest.raises(DataError, match="no approach segment"):
        prepare(alone)


def test_prepared_segment_plots_and_exports(tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    curve, _ = simulated("maugis_jkr", seed=3)
    prepared = prepare(curve)
    ax = prepared.plot()
    assert ax.get_xlabel().startswith("z")
    ax.figure.savefig(tmp_path / "prepared.png")
    frame = prepared.to_frame()
    assert {"z_m", "deflection_m", "indentation_m", "force_N"} <= set(frame.columns)
    summary = json.loads(json.dumps(prepared.to_dict()))
    assert summary["contact"]["kind"] == "snap-in"
    assert summary["n_in_contact"] == prepared.in_contact.sum()


def test_prepare_on_many_real_curves():
    for path, count in ((ROOT / "datasets" / "real" / "fmt-jpk-fd_spot3-0192.jpk-force", 1),
                        (FLIPSIGN, 1)):
        for curve in afmid.read_force_curves(path)[:count]:
            for segment in ("approach", "retract"):
                prepared = prepare(curve, segment)
                assert prepared.in_contact.sum() >= 10
                assert np.isfinite(prepared.contact_z)
                assert prepared.force[prepared.in_contact].max() > 1e-9


# --------------------------------------------------------------------------- bad input

def test_error_cases_raise_data_error_naming_the_curve():
    curve, _ = simulated("soft_hertz", seed=6)
    a = curve.approach
    source = "flat curve"
    flat = ForceCurve(Segment(a.z, deflection=NOISE * np.random.default_rng(0).standard_normal(
        len(a.z))), spring_constant=0.1, meta={"source": source})
    with pytest.raises(DataError, match="no contact found") as err:
        prepare(flat)
    assert source in str(err.value)
    # contact only in the last 6 points
    z = np.linspace(0, 300e-9, 600)
    d = np.where(z > z[-7], (z - z[-7]) * 0.9, 0.0) + 1e-11 * np.sin(z * 1e8)
    short = ForceCurve(Segment(z, deflection=d), spring_constant=0.1,
                       meta={"source": "short contact"})
    with pytest.raises(DataError, match="too few points in contact") as err:
        prepare(short)
    assert "short contact" in str(err.value)
    # z reverses within the approach
    wobble = np.array(a.z)
    wobble[1000:1100] = wobble[1000:1100][::-1] - 30e-9
    bad_z = ForceCurve(Segment(wobble, deflection=a.deflection), spring_constant=0.1,
                       meta={"source": "wobbly z"})
    with pytest.raises(DataError, match="not monotonic within the approach") as err:
        prepare(bad_z)
    assert "wobbly z" in str(err.value)
    # spring constant missing
    no_k = ForceCurve(Segment(a.z, deflection=a.deflection), meta={"source": "no k"})
    prepared = prepare(no_k)
    assert prepared.force is None
    with pytest.raises(DataError, match="spring constant is missing") as err:
        prepared.require_force()
    assert "no k" in str(err.value)
    with pytest.raises(DataError, match="spring constant is missing"):
        contact_stiffness(no_k, 10e-9)
    # volts without InvOLS cannot become metres
    volts = ForceCurve(Segment(a.z, deflection_volts=np.asarray(a.deflection) / 50e-9),
                       meta={"source": "volts only"})
    with pytest.raises(DataError, match="InvOLS") as err:
        prepare(volts)
    assert "volts only" in str(err.value)
    # a set-point the branch never reaches
    with pytest.raises(DataError, match="force window") as err:
        contact_stiffness(curve, 80e-9, segment="approach")
    assert curve.source in str(err.value)


# --------------------------------------------------------------------------- InvOLS

@pytest.mark.parametrize("name", ["A_glass_reference_curve.txt", "B_pdms_reference_curve.csv"])
def test_fit_invols_on_sim_reference_curves_despite_stale_header(name):
    truth = json.loads((SIM / "truth.json").read_text())[name]
    curve = afmid.read_force_curve(SIM / name)
    assert curve.invols == pytest.approx(truth["header_invols_m_per_v"])
    assert abs(truth["header_invols_m_per_v"] / truth["invols_m_per_v"] - 1) > 0.05   # stale
    result = fit_invols(curve)
    assert abs(result.value / truth["invols_m_per_v"] - 1) < 0.003
    assert abs(result.value - truth["invols_m_per_v"]) < 4 * result.stderr
    assert result.relative_change == pytest.approx(
        result.value / truth["header_invols_m_per_v"] - 1)
    assert result.warnings == ()
    json.dumps(result.to_dict())
    assert "nm/V" in result.report()
    # the recalibrated curve's contact slope is 1 in m/m
    fixed = curve.with_calibration(invols=result.value)
    again = fit_invols(fixed)
    assert again.value == pytest.approx(result.value, rel=1e-9)


def test_fit_invols_stderr_is_honest_over_noise_draws():
    invols, stale = 52e-9, 47e-9
    z_scores = []
    for seed in range(100):
        stored = "V" if seed % 2 else "m"
        curve, _ = simulated("rigid", k_c=0.08, contact_z=37e-9, z_before=150e-9, points=2000,
                             seed=seed, invols=invols, stored=stored, header_invols=stale)
        result = fit_invols(curve)
        assert abs(result.value / invols - 1) < 0.003
        z_scores.append((result.value - invols) / result.stderr)
    coverage = np.mean(np.abs(z_scores) < 2)
    assert 0.85 <= coverage <= 0.99, coverage


def test_fit_invols_fit_range_and_errors():
    curve, _ = simulated("rigid", k_c=0.08, contact_z=37e-9, z_before=150e-9, points=2000,
                         invols=52e-9, stored="V")
    narrow = fit_invols(curve, fit_range=(0.4, 0.6))
    wide = fit_invols(curve)
    assert narrow.n_points < wide.n_points and narrow.stderr > wide.stderr
    assert narrow.fit_range[0] == pytest.approx(0.4 / 0.2 * wide.fit_range[0], rel=0.05)
    retract = fit_invols(curve, segment="retract")
    assert retract.value == pytest.approx(52e-9, rel=0.003)
    with pytest.raises(DataError, match="fit_range"):
        fit_invols(curve, fit_range=(0.9, 0.2))
    metres_no_invols = ForceCurve(*[Segment(s.z, deflection=s.deflection_volts * 52e-9,
                                            name=s.name) for s in curve.segments],
                                  meta={"source": "m without InvOLS"})
    with pytest.raises(DataError, match="photodiode signal") as err:
        fit_invols(metres_no_invols)
    assert "m without InvOLS" in str(err.value)


def test_real_jpk_calibration_curve_gives_positive_invols_and_flags_its_branch():
    """The file is a JPK sensitivity-calibration curve (volts, no k, no sensitivity).  Its
    contact branch rises over ~10 samples (~250 nm of z) and curves, as on a compliant
    surface, so the slope gives ~1.4 um/V rather than the tens of nm/V of a hard contact:
    the result must be positive and finite, and the warnings must say why not to use it."""
    curve = afmid.read_force_curve(CALIBRATION)
    assert curve.approach.signal_unit == "V" and curve.invols is None
    result = fit_invols(curve)
    assert 1e-8 < result.value < 1e-5
    assert 0 < result.stderr < 0.5 * result.value
    assert any("curved" in w for w in result.warnings)
    assert any("points in the fit range" in w for w in result.warnings)
    assert result.header_invols is None and result.relative_change is None


# --------------------------------------------------------------------------- contact stiffness

def _stiffness_errors(law_name, setpoint, seeds, **kwargs):
    law = LAWS[law_name]
    truth = float(law.stiffness(setpoint))
    errors, z_scores, results = [], [], []
    for seed in seeds:
        curve, _ = simulated(law_name, seed=seed, contact_z=40e-9 + seed * 1e-9, **kwargs)
        both = contact_stiffness(curve, setpoint)
        for result in both.segments.values():
            errors.append(result.value / truth - 1)
            z_scores.append((result.value - truth) / result.stderr)
            results.append(result)
    return truth, np.array(errors), np.array(z_scores), results


def test_contact_stiffness_soft_hertz_within_5_percent():
    truth, errors, z_scores, results = _stiffness_errors("soft_hertz", 10e-9, range(30))
    assert truth / 0.1 == pytest.approx(3.0, rel=0.02)
    assert np.max(np.abs(errors)) < 0.05
    assert 0.8 <= np.mean(np.abs(z_scores) < 2) <= 1.0
    first = results[0]
    assert first.ratio == pytest.approx(first.value / 0.1)
    assert first.slope == pytest.approx(first.ratio / (1 + first.ratio))
    assert first.window[0] >= 5e-9 * 0.99 and first.window[1] <= 15e-9 * 1.01
    assert {r.segment for r in results} == {"approach", "retract"}
    json.dumps(first.to_dict())


def test_contact_stiffness_stiff_hertz_within_10_percent():
    truth, errors, z_scores, results = _stiffness_errors("stiff_hertz", 10e-9, range(12),
                                                         points=5000)
    assert truth / 0.1 == pytest.approx(150, rel=0.02)
    assert np.max(np.abs(errors)) < 0.10
    assert 0.8 <= np.mean(np.abs(z_scores) < 2) <= 1.0
    # the report says that the curve's own InvOLS carries k_s here
    assert results[0].invols_source == "curve"
    assert results[0].invols_sensitivity == pytest.approx(1 + results[0].ratio)
    assert any("InvOLS" in w for w in results[0].warnings)


def test_contact_stiffness_of_a_stiff_contact_needs_an_accurate_invols():
    """A 0.3 % stale InvOLS moves k_s/k_c ~ 150 by ~45 %; a hard-reference fit restores it."""
    law_name, invols, stale = "stiff_hertz", 52e-9, 52e-9 * 1.003
    truth = float(LAWS[law_name].stiffness(10e-9))
    sample, _ = simulated(law_name, points=5000, seed=21, invols=invols, stored="m",
                          header_invols=stale)
    off = contact_stiffness(sample, 10e-9, segment="approach")
    assert off.value / truth - 1 > 0.25
    reference, _ = simulated("rigid", points=5000, seed=22, invols=invols, stored="m",
                             header_invols=stale)
    calibration = fit_invols(reference)
    fixed = contact_stiffness(sample, 10e-9, segment="approach", invols_reference=calibration)
    assert fixed.invols_source == "reference"
    assert abs(fixed.value / truth - 1) < 0.10
    assert abs(fixed.value - truth) < 3 * fixed.stderr
    plain_number = contact_stiffness(sample, 10e-9, segment="approach",
                                     invols_reference=calibration.value)
    assert plain_number.stderr < fixed.stderr          # the reference's stderr is included


def test_contact_stiffness_of_a_hard_reference_is_flagged_never_reported_plainly():
    """s ~ 1 - 2e-5 with a stderr of 3e-4: a FitError (s >= 1) or a lower-bound warning."""
    for seed in range(4):
        curve, _ = simulated("rigid", seed=seed)
        try:
            result = contact_stiffness(curve, 10e-9, segment="approach")
        except afmid.FitError as err:
            assert "outside (0, 1)" in str(err) and curve.source in str(err)
        else:
            assert any("indistinguishable" in w for w in result.warnings)


def _with_retract(curve, change):
    """``curve`` with its retract deflection changed by ``change(z, d)``."""
    r = curve.retract
    retract = Segment(r.z, deflection=change(r.z, r.deflection.copy()), name="retract")
    return ForceCurve(curve.approach, retract, spring_constant=curve.spring_constant,
                      meta=curve.meta)


def _offset_warnings(curve):
    """The offsets (m) that the retract's warnings report."""
    return [float(w.split("sits ")[1].split(" m")[0]) for w in prepare(curve, "retract").warnings
            if "off the approach baseline" in w]


def test_retract_offset_warned_for_drift_not_for_a_tether():
    curve, _ = simulated("soft_hertz", seed=5)
    assert not _offset_warnings(curve)
    z_far = curve.approach.z[0]

    def drift(z, d):
        return d - 10 * NOISE                    # the whole free retract 10 sigmas low

    assert _offset_warnings(_with_retract(curve, drift)) == [pytest.approx(-10 * NOISE,
                                                                           abs=NOISE)]

    def tether(z, d):                            # pulled 30 nm down far into the baseline's
        d[(z > z_far + 120e-9) & (z < 40e-9)] -= 30e-9     # range, then free again
        return d

    assert not _offset_warnings(_with_retract(curve, tether))
    both = _offset_warnings(_with_retract(curve, lambda z, d: drift(z, tether(z, d))))
    assert both == [pytest.approx(-10 * NOISE, abs=NOISE)]


def test_baseline_selection_lists_the_region_shares_set_now(monkeypatch):
    """The baseline region's criterion names the shares the rule used, as set through
    afmid.force.preprocess (which forwards them to afmid.force.baseline) at call time."""
    from afmid.force.example import example_tilted_curve
    from afmid.force.prepared import prepare

    default = prepare(example_tilted_curve()).baseline.selection
    assert "ranges 100%, 80%, 64%, 50%, 40%, 32%, 25% of" in default.criterion
    monkeypatch.setattr("afmid.force.preprocess.REGION_SHARES", (1.0, 0.5))
    selection = prepare(example_tilted_curve()).baseline.selection
    assert "ranges 100%, 50% of the free approach" in selection.criterion
    assert [c.name.split(" ")[0] for c in selection.candidates][:1] == ["100%"]
