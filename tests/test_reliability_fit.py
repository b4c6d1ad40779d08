"""Data classes and fitters refuse bad input with a clear error (issue 15, "Reliability").

Every property is checked on several variants (fields, scales, seeds), and the
properties about stderr output and time run in a child process with limits.
"""

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import afmid
from afmid import (CreepTrace, DataError, FitError, ForceCurve, FrequencyResponse, Segment,
                   ThermalSpectrum)
from afmid.creep import fit_creep
from afmid.force.fit import fit_contact
from afmid.frf import fit_frf
from afmid.thermal import LEVER_FACTORS, calibrate_thermal

ROOT = Path(__file__).resolve().parents[1]
JPK = ROOT / "datasets/real/fmt-jpk-fd_spot3-0192.jpk-force"
PDMS = ROOT / "datasets/sim/B_pdms_sample_curve.csv"
REAL_THERMAL = [ROOT / "datasets/real/thermal.nid",
                Path("/work/shared/data/real/thermal_noise/"
                     "PFQNM-H2O-thermal-noise-data_vDeflection_2022.01.12-11.37.51.tnd")]
Z = np.linspace(0.0, 100e-9, 50)
SRC = {"source": "made-up.txt"}


# =========================================================================== data classes

BAD_SCALARS = ["0.1", [0.1], (0.1,), True, np.bool_(True), 1 + 2j, np.complex128(1),
               float("nan"), float("inf"), -float("inf"), -0.1, 0.0, {"k": 0.1}]


def _constructors_with_constant(field):
    return [
        lambda v: Segment(Z, deflection=Z, meta=SRC, **{field: v}),
        lambda v: ForceCurve(Segment(Z, deflection=Z), meta=SRC, **{field: v}),
        lambda v: ForceCurve(Segment(Z, deflection=Z), meta=SRC).with_calibration(
            **{field: v}),
    ]


@pytest.mark.parametrize("field, label", [("spring_constant", "spring constant"),
                                          ("invols", "InvOLS")])
@pytest.mark.parametrize("bad", BAD_SCALARS, ids=repr)
def test_constants_must_be_positive_real_numbers(field, label, bad):
    for make in _constructors_with_constant(field):
        with pytest.raises(DataError) as info:
            make(bad)
        assert label in str(info.value) and "made-up.txt" in str(info.value)


@pytest.mark.parametrize("good", [0.1, 2, np.float32(0.1), np.int64(3), np.array(0.1)])
def test_constants_accept_real_numbers_of_any_numeric_type(good):
    seg = Segment(Z, deflection=Z, spring_constant=good, invols=good)
    assert isinstance(seg.spring_constant, float) and seg.spring_constant == pytest.approx(
        float(good))


def _real_fields():
    n = 6
    ones, freq = np.ones(n), np.arange(1.0, n + 1)
    return {
        "approach z": lambda a: Segment(a, deflection=ones, meta=SRC),
        "approach deflection": lambda a: Segment(np.arange(n) * 1e-9, deflection=a, meta=SRC),
        "approach deflection_volts": lambda a: Segment(np.arange(n) * 1e-9,
                                                       deflection_volts=a, meta=SRC),
        "approach force": lambda a: Segment(np.arange(n) * 1e-9, force=a, meta=SRC),
        "approach time": lambda a: Segment(np.arange(n) * 1e-9, deflection=ones, time=a,
                                           meta=SRC),
        "frequency": lambda a: FrequencyResponse(a, ones, meta=SRC),
        "coherence": lambda a: FrequencyResponse(freq, ones, a, meta=SRC),
        "time": lambda a: CreepTrace(a, ones, ones, meta=SRC),
        "command u": lambda a: CreepTrace(freq, a, ones, meta=SRC),
        "displacement y": lambda a: CreepTrace(freq, ones, a, meta=SRC),
        "PSD": lambda a: ThermalSpectrum(freq, a, meta=SRC),
    }


@pytest.mark.parametrize("field", sorted(_real_fields()))
@pytest.mark.parametrize("kind", ["complex", "complex-object", "text", "bool", "none", "2-D",
                                  "nan", "scalar-text"])
def test_real_arrays_refuse_complex_text_bool_and_wrong_shape(field, kind):
    base = np.arange(1.0, 7.0) * (0.1 if field == "coherence" else 1.0)
    bad = {"complex": base + 1e-3j, "complex-object": np.array(list(base[:-1]) + [1j],
                                                               dtype=object),
           "text": [str(v) for v in base], "bool": base > 3, "none": [*base[:-1], None],
           "2-D": np.stack([base, base]), "nan": np.r_[base[:-1], np.nan],
           "scalar-text": "1 2 3 4 5 6"}[kind]
    with pytest.raises(DataError) as info:
        _real_fields()[field](bad)
    assert field in str(info.value) and "made-up.txt" in str(info.value)


def test_response_may_be_complex_but_not_text():
    freq = np.arange(1.0, 7.0)
    frf = FrequencyResponse(freq, np.exp(1j * freq))
    np.testing.assert_allclose(frf.response.imag, np.sin(freq))
    with pytest.raises(DataError, match="response"):
        FrequencyResponse(freq, ["1+1j"] * 6)


# =========================================================================== force

@pytest.mark.parametrize("factor", [7.0, 10.0, 100.0])
@pytest.mark.parametrize("model", ["hertz", "dmt", "hertz_cone"])
def test_invols_far_too_large_gives_a_named_error(factor, model):
    for path in (JPK, PDMS):
        header = afmid.read_force_curve(path).invols
        curve = afmid.read_force_curve(path, invols=header * factor)
        with pytest.raises((FitError, DataError)) as info:
            fit_contact(curve, model, tip_radius=20e-9, half_angle=0.35)
        assert path.name in str(info.value)


def test_contact_point_beyond_the_data_says_check_the_invols():
    header = afmid.read_force_curve(PDMS).invols
    for factor in (10.0, 100.0):
        curve = afmid.read_force_curve(PDMS, invols=header * factor)
        with pytest.raises(FitError, match="InvOLS") as info:
            fit_contact(curve, "hertz_cone", tip_radius=20e-9, half_angle=0.35)
        assert "zero-size" not in str(info.value)


@pytest.mark.parametrize("deflection", ["zeros", "constant", "spike", "ramp"])
def test_degenerate_force_curves_give_named_errors(deflection):
    z = np.linspace(0.0, 500e-9, 400)
    d = {"zeros": np.zeros(400), "constant": np.full(400, 3e-9),
         "spike": np.where(np.arange(400) == 200, 50e-9, 0.0), "ramp": z * 1e-3}[deflection]
    curve = ForceCurve(Segment(z, deflection=d), Segment(z[::-1], deflection=d[::-1]),
                       spring_constant=0.1, meta={"source": f"{deflection}.txt"})
    for model in ("hertz", "jkr", "hertz_cone"):
        with pytest.raises((FitError, DataError)) as info:
            fit_contact(curve, model, tip_radius=20e-9, half_angle=0.35)
        assert f"{deflection}.txt" in str(info.value)


def _run_cli(args, tmp_path):
    return subprocess.run([sys.executable, "-m", "afmid", *args, "-o", str(tmp_path / "out")],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)


def test_cli_force_with_a_tenfold_invols_fails_in_one_named_line(tmp_path):
    done = _run_cli(["force", str(PDMS), "--invols", "6.1e-7", "--model", "hertz_cone",
                     "--half-angle", "20", "--tip-radius", "20e-9"], tmp_path)
    assert done.returncode != 0
    assert "Traceback" not in done.stderr and "zero-size" not in done.stderr
    assert PDMS.name in done.stderr and "internal error" not in done.stderr


# =========================================================================== creep

def _creep_trace(y_kind, seed=0, n=3000, dt=0.01):
    t = np.arange(n) * dt
    u = np.where(t >= 2.0, 5.0, 0.0)
    rng = np.random.default_rng(seed)
    creep = np.where(t >= 2.0, 1e-6 * (1 + 0.02 * np.log10(np.maximum(t - 2.0, 1e-3))), 0.0)
    y = {"good": creep + 1e-10 * rng.standard_normal(n), "zeros": np.zeros(n),
         "constant": np.full(n, 3e-6), "noise": 1e-10 * rng.standard_normal(n),
         "tiny-noise": 1e-25 * rng.standard_normal(n)}[y_kind]
    return CreepTrace(t, u, y, meta={"source": f"creep-{y_kind}.tsv"})


@pytest.mark.parametrize("y_kind", ["zeros", "constant", "noise", "tiny-noise"])
@pytest.mark.parametrize("law", ["lti", "log"])
def test_flat_or_noise_sensor_is_a_named_data_error(y_kind, law):
    with pytest.raises(DataError, match="does not follow the step") as info:
        fit_creep(_creep_trace(y_kind), law=law)
    assert f"creep-{y_kind}.tsv" in str(info.value)


def test_good_creep_trace_still_fits():
    model = fit_creep(_creep_trace("good"), law="log")
    assert model.params["gamma"].value == pytest.approx(0.02, rel=0.05)


def test_command_without_a_step_is_a_data_error():
    t = np.arange(3000) * 0.01
    for u in (np.zeros(3000), np.full(3000, 2.0), np.linspace(0, 1, 3000)):
        trace = CreepTrace(t, u, np.ones(3000) * 1e-6, meta={"source": "nostep.tsv"})
        with pytest.raises(DataError, match="no step") as info:
            fit_creep(trace)
        assert "nostep.tsv" in str(info.value)


@pytest.mark.parametrize("option", [{"skip": "0.02"}, {"skip": -1.0}, {"skip": np.nan},
                                    {"drift": [1.0]}, {"drift": np.inf}, {"drift": "sideways"},
                                    {"order": 0}, {"law": "power"}])
def test_creep_options_are_checked(option):
    with pytest.raises(DataError):
        fit_creep(_creep_trace("good"), **option)


def test_degenerate_creep_prints_nothing_to_stderr_and_raises_data_error():
    """LAPACK writes its complaints to fd 2 directly: check the child's real stderr."""
    code = textwrap.dedent(f"""
        import resource, sys
        resource.setrlimit(resource.RLIMIT_AS, (1_500_000_000, 1_500_000_000))
        sys.path.insert(0, {str(ROOT / 'tests')!r})
        import numpy as np
        import afmid
        from afmid.creep import fit_creep
        from test_reliability_fit import _creep_trace
        for kind in ("zeros", "constant", "noise"):
            for law in ("lti", "log"):
                try:
                    fit_creep(_creep_trace(kind), law=law)
                except afmid.DataError:
                    print("DataError")
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["DataError"] * 6
    assert done.stderr == ""


# =========================================================================== FRF

def _two_mode_frf(scale=1.0, seed=3, n=400):
    freq = np.geomspace(100.0, 20e3, n)
    s = 2j * np.pi * freq
    h = np.ones(n, complex) * 0.5
    for f0, zeta in ((1500.0, 0.02), (7000.0, 0.05)):
        w = 2 * np.pi * f0
        h *= w ** 2 / (s ** 2 + 2 * zeta * w * s + w ** 2)
    rng = np.random.default_rng(seed)
    h = h * (1 + 0.003 * (rng.standard_normal(n) + 1j * rng.standard_normal(n)))
    return FrequencyResponse(freq, h * scale, meta={"source": f"frf-x{scale:g}.csv"})


@pytest.fixture(scope="module")
def reference_modes():
    return fit_frf(_two_mode_frf(), delay=0.0).modes


@pytest.mark.parametrize("scale", [1e-18, 1e30, 1e200, 1e-200, -3.0])
def test_frf_fit_does_not_depend_on_the_response_unit(scale, reference_modes):
    model = fit_frf(_two_mode_frf(scale), delay=0.0)
    assert model.converged
    np.testing.assert_allclose(model.modes["freq_hz"], reference_modes["freq_hz"], rtol=1e-6)
    np.testing.assert_allclose(model.modes["q_factor"], reference_modes["q_factor"], rtol=1e-5)
    reference_gain = fit_frf(_two_mode_frf(), delay=0.0).dc_gain
    assert model.dc_gain / scale == pytest.approx(reference_gain, rel=1e-6)
    np.testing.assert_allclose(np.abs(model.response(model.freq[:5])),
                               np.abs(_two_mode_frf(scale).response[:5]), rtol=0.02)


@pytest.mark.parametrize("option, match", [
    ({"delay": -1e-3}, "delay"), ({"delay": -1e-9}, "delay"), ({"delay": np.nan}, "delay"),
    ({"delay": np.inf}, "delay"), ({"delay": "soon"}, "delay"), ({"delay": True}, "delay"),
    ({"n_modes": 0}, "n_modes"), ({"n_modes": -2}, "n_modes"), ({"n_modes": 1.5}, "n_modes"),
    ({"n_modes": "two"}, "n_modes"), ({"max_modes": 0}, "max_modes"),
    ({"band": (1e6, 2e6)}, "outside"), ({"band": (500.0, 500.0)}, "lo < hi"),
    ({"band": (np.nan, 1e3)}, "band"), ({"band": 1e3}, "band"), ({"band": (-5.0, 1e3)}, "band"),
    ({"criterion": "best"}, "criterion"), ({"noise_std": -1.0}, "noise_std"),
    ({"noise_std": 1j}, "noise_std"), ({"n_averages": 0}, "n_averages"),
])
def test_frf_options_are_checked(option, match):
    with pytest.raises(DataError, match=match) as info:
        fit_frf(_two_mode_frf(), **option)
    assert "frf-x1.csv" in str(info.value)


def test_zero_response_is_a_data_error():
    frf = FrequencyResponse(np.arange(1.0, 50.0), np.zeros(49), meta={"source": "z.csv"})
    with pytest.raises(DataError, match="zero everywhere"):
        fit_frf(frf)


# =========================================================================== thermal

def _noise_spectrum(shape, seed, n_averages=32, stated=True):
    freq = np.linspace(10.0, 400e3, 30000)
    level = {"white": np.ones_like(freq), "1/f": 1e3 / freq,
             "1/f^2": (1e3 / freq) ** 2 + 1e-3,
             "1/f+white": 1e2 / freq + 1.0}[shape]
    psd = 1e-6 * level * np.random.default_rng(seed).gamma(n_averages, 1 / n_averages,
                                                           len(freq))
    meta = {"source": f"noise-{shape}-{seed}.tnd"}
    if stated:
        meta["n_averages"] = n_averages
    return ThermalSpectrum(freq, psd, unit="V^2/Hz", meta=meta)


@pytest.mark.parametrize("shape", ["white", "1/f", "1/f^2", "1/f+white"])
@pytest.mark.parametrize("seed", [0, 4, 7])
@pytest.mark.parametrize("stated", [True, False])
def test_pure_noise_spectrum_is_no_resonance(shape, seed, stated):
    spectrum = _noise_spectrum(shape, seed, stated=stated)
    for band in (None, (20e3, 80e3)):
        with pytest.raises(FitError, match="no resonance") as info:
            calibrate_thermal(spectrum, temperature=298.0, invols=50e-9, band=band)
        assert spectrum.source in str(info.value)


def test_noise_that_passed_before_the_widening_is_now_rejected():
    # seed 4 of white noise: the Fisher stderr of k was ~49 %, reported as converged
    with pytest.raises(FitError, match="no resonance"):
        calibrate_thermal(_noise_spectrum("white", 4), temperature=298.0, invols=50e-9)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_real_resonance_is_still_accepted(seed):
    freq = np.linspace(100.0, 100e3, 8000)
    k, f0, Q, T, n = 0.1, 30e3, 40.0, 298.0, 16
    from afmid.models.noise import sho_psd
    truth = sho_psd(freq, f0, Q, k / LEVER_FACTORS["rectangular"], T, 2e-27)
    psd = truth * np.random.default_rng(seed).gamma(n, 1 / n, len(freq))
    result = calibrate_thermal((freq, psd), unit="m^2/Hz", temperature=T, n_averages=n)
    assert result.spring_constant == pytest.approx(k, rel=0.1)
    assert result.spring_constant_stderr < 0.5 * result.spring_constant


@pytest.mark.parametrize("path", REAL_THERMAL, ids=lambda p: p.name)
def test_real_thermal_files_still_calibrate(path):
    if not path.exists():
        pytest.skip(f"{path} not present")
    result = calibrate_thermal(path)
    assert result.spring_constant > 0
    assert result.spring_constant_stderr < 0.5 * result.spring_constant


@pytest.mark.parametrize("option", [{"temperature": "298"}, {"temperature": [298.0]},
                                    {"temperature": np.nan}, {"temperature": True},
                                    {"invols": "5e-8"}, {"factor": 1j},
                                    {"n_averages": "16"}])
def test_thermal_scalar_options_are_checked(option):
    args = {"temperature": 298.0, "invols": 50e-9, **option}
    with pytest.raises(DataError) as info:
        calibrate_thermal(_noise_spectrum("white", 0), **args)
    assert "noise-white-0.tnd" in str(info.value)


def test_thermal_arrays_refuse_complex():
    freq = np.linspace(10.0, 1e4, 100)
    with pytest.raises(DataError, match="real"):
        calibrate_thermal((freq, np.ones(100) * (1 + 1j)), unit="m^2/Hz", temperature=298.0)
