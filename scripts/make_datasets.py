"""Write datasets/sim/: simulated lab files with known truth (truth.json).

Every file is made here from afmid.models, in a realistic export layout the
readers must handle; nothing in datasets/sim/ is made by hand.  Seeded, so a
rerun reproduces the same bytes.

    python scripts/make_datasets.py [OUTDIR]

The two cantilever/sample pairs follow the seed paper's section V-C: cantilever
A (0.08 N/m, 13 kHz) on glass and cantilever B (0.14 N/m, 14 kHz) on PDMS
(E = 2.5 MPa).  The paper prints glass as "60 MPa"; bulk glass is ~60 GPa,
which we use (a stiff contact, k_s/k_c in the thousands).
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict
from pathlib import Path

import control
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import export_layouts as layouts  # noqa: E402

from afmid.data import CreepTrace, ForceCurve, FrequencyResponse, Segment, ThermalSpectrum  # noqa: E402,E501
from afmid.models import contact, creep, noise, quasistatic, scan, zdynamics  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "datasets" / "sim"
TEMPERATURE = 298.15
FRF_DELAY = 20e-6
FRF_NOISE = 0.01
FRF_AVERAGES = 10

PAIRS = {
    "A_glass": dict(spring_constant=0.08, f0=13e3, Q=30.0, invols=52e-9, stale_invols=47e-9,
                    tip_radius=20e-9,
                    params=zdynamics.ZDynamicsParams.cantilever_a(),
                    sample=dict(model="maugis", youngs_modulus=60e9, poisson=0.25, w=0.10,
                                lam=0.3),
                    setpoints=(5e-9, 14e-9, 17e-9), amplitudes=(2e-9, 10e-9)),
    # a blunt 100 nm tip on the soft sample puts k_s/k_c on both sides of the bending
    # mode's cancellation ratio (~4) across the set-points, so the FRFs show the flip
    "B_pdms": dict(spring_constant=0.14, f0=14e3, Q=35.0, invols=61e-9, stale_invols=66e-9,
                   tip_radius=100e-9,
                   params=zdynamics.ZDynamicsParams.cantilever_b(),
                   sample=dict(model="maugis", youngs_modulus=2.5e6, poisson=0.5, w=0.05,
                               lam=3.0),
                   setpoints=(2e-9, 10e-9, 36e-9), amplitudes=(5e-9, 17e-9)),
}
REFERENCE = dict(model="dmt", youngs_modulus=400e9, poisson=0.25, w=0.02)  # sapphire


def sample_law(sample, tip_radius, hamaker=5e-20):
    E_star = contact.reduced_modulus(sample["youngs_modulus"], sample["poisson"])
    return contact.ContactLaw(sample["model"], E_star, tip_radius, w=sample["w"],
                              lam=sample.get("lam"), hamaker=hamaker)


# ----------------------------------------------------------------- force curves
def simulated_curve(law, k_c, max_force, rng, *, invols, contact_z=37.3e-9,
                    offset=4e-9, tilt=0.01, noise_m=0.2e-9, points=2000):
    """Approach to ``max_force`` and back, with baseline offset and tilt (virtual deflection)."""
    depth = law.branch(max_indentation=None)
    z_end = contact_z + max_force / k_c + float(np.interp(max_force, depth["force"],
                                                          depth["delta"]))
    # start far enough out that the retract leaves contact: pull-off needs |F_c|/k_c of travel
    z = np.linspace(contact_z - 150e-9 - 2 * abs(law.pull_off_force) / k_c, z_end, points)
    curve = quasistatic.simulate_force_curve(law, k_c, z, contact_z=contact_z)
    segments = []
    for name, sweep in (("approach", curve.approach), ("retract", curve.retract)):
        d = (sweep.deflection + offset + tilt * (sweep.z - z[0])
             + noise_m * rng.standard_normal(len(sweep.z)))
        segments.append(Segment(sweep.z, deflection_volts=d / invols, name=name))
    truth = {"contact_z_m": contact_z, "baseline_offset_m": offset, "baseline_tilt": tilt,
             "deflection_noise_m": noise_m, "max_force_n": max_force,
             "pull_off_force_n": float(curve.retract.force.min()),
             "pull_in": asdict_jump(curve.pull_in), "pull_off": asdict_jump(curve.pull_off)}
    return ForceCurve(*segments, spring_constant=k_c, invols=invols), truth


def asdict_jump(jump):
    return None if jump is None else {k: float(v) for k, v in asdict(jump).items()}


def effective_stiffness(law, setpoint, amplitude_z, k_c):
    """First-harmonic (describing-function) contact stiffness for a Z oscillation of
    ``amplitude_z``: the contact takes the share k_c/(k_s + k_c) of it."""
    delta0 = float(np.interp(setpoint, *_loading_curve(law)))
    theta = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    k_s = float(law.stiffness(setpoint))
    for _ in range(20):
        amp = amplitude_z * k_c / (k_s + k_c)
        force = law.force(delta0 + amp * np.sin(theta), side="retract")
        k_s = float(2 * np.mean(force * np.sin(theta)) / amp)
    return k_s


def _loading_curve(law):
    branch = law.branch()
    keep = branch["in_contact"] & (np.gradient(branch["force"]) > 0)
    return branch["force"][keep], branch["delta"][keep]


# ----------------------------------------------------------------- writers per kind
def write_force_curves(name, pair, rng, truth):
    k_c, invols = pair["spring_constant"], pair["invols"]
    reference = sample_law(REFERENCE, pair["tip_radius"])
    sample = sample_law(pair["sample"], pair["tip_radius"])
    max_force = 1.2 * max(pair["setpoints"])
    for kind, law in (("reference", reference), ("sample", sample)):
        curve, info = simulated_curve(law, k_c, max_force, rng, invols=invols)
        # the reference file's header states a stale sensitivity: the volts are the truth's
        written = curve.with_calibration(invols=pair["stale_invols"]) if kind == "reference" \
            else curve
        path = OUT / f"{name}_{kind}_curve{'.txt' if name.startswith('A') else '.csv'}"
        if name.startswith("A"):
            layouts.force_curve_jpk_tsv(path, written)
        else:
            layouts.force_curve_csv(path, written, decimal=",", sep=";")
        truth[path.name] = {"kind": "force", "spring_constant_n_per_m": k_c,
                            "invols_m_per_v": invols, "header_invols_m_per_v":
                            written.invols, "contact_law": law_truth(law), **info}


def law_truth(law):
    return {"model": law.model, "E_star_pa": law.E_star, "tip_radius_m": law.R,
            "work_of_adhesion_j_per_m2": law.w, "lam": law.lam, "hamaker_j": law.hamaker,
            "pull_off_force_n": float(law.pull_off_force)}


def write_frfs(name, pair, rng, truth):
    params, k_c = pair["params"], pair["spring_constant"]
    law = sample_law(pair["sample"], pair["tip_radius"])
    freq = np.logspace(np.log10(50), np.log10(20e3), 1000)
    for i, setpoint in enumerate(pair["setpoints"]):
        for amplitude in pair["amplitudes"]:
            k_s = effective_stiffness(law, setpoint, amplitude, k_c)
            ratio = k_s / k_c
            h = zdynamics.frequency_response(freq, ratio, params) * np.exp(
                -2j * np.pi * freq * FRF_DELAY)
            # the coherence 10 averages leave for complex noise E|n|^2 = (level |H|)^2:
            # E|H1 - H|^2 = (1 - gamma^2) / (n gamma^2) |H|^2 (Bendat & Piersol)
            coherence = np.full_like(freq, 1.0 / (1.0 + FRF_AVERAGES * FRF_NOISE ** 2))
            measured = noise.add_frf_noise(h, FRF_NOISE, rng)
            frf = FrequencyResponse(freq, measured, coherence)
            tag = f"{name}_frf_{setpoint * 1e9:.0f}nN_{amplitude * 1e9:.0f}nm.csv"
            meta = {"set-point": f"{setpoint * 1e9:g} nN", "drive amplitude":
                    f"{amplitude * 1e9:g} nm", "averages": FRF_AVERAGES}
            if name.startswith("A"):
                layouts.frf_csv(OUT / tag, frf, style="dbdeg", meta=meta)
            else:
                layouts.frf_csv(OUT / tag, frf, style="reim", decimal=",", meta=meta)
            zeros = zdynamics.bending_mode_zeros(ratio, params)
            truth[tag] = {"kind": "frf", "setpoint_n": setpoint, "amplitude_m": amplitude,
                          "contact_stiffness_n_per_m": k_s, "stiffness_ratio": ratio,
                          "delay_s": FRF_DELAY, "relative_noise": FRF_NOISE,
                          "dc_gain": float(np.real(zdynamics.dc_gain(ratio, params))),
                          "bending_modes": [asdict(z) | {"zeros_rad_s": None} for z in zeros],
                          "poles_rad_s": [[p.real, p.imag] for p in
                                          zdynamics.z_transfer_function(ratio, params).poles()]}


def write_thermal(name, pair, rng, truth):
    freq = np.arange(1, 8192) * 12.20703125
    white = 2e-27
    model = noise.thermal_psd(freq, [pair["f0"]], [pair["Q"]], pair["spring_constant"],
                              TEMPERATURE, white=white) / pair["invols"] ** 2
    averages = 32
    psd = noise.chi_square_spectrum(model, averages, rng)
    path = OUT / f"{name}_thermal.tnd"
    layouts.thermal_txt(path, ThermalSpectrum(freq, psd), {
        "thermal noise data": "", "sensitivity": f"{pair['invols'] * 1e9:.6g} nm/V",
        "settings.temperature": f"{TEMPERATURE - 273.15:.2f} ℃", "averages": averages})
    truth[path.name] = {"kind": "thermal", "spring_constant_n_per_m": pair["spring_constant"],
                        "f0_hz": pair["f0"], "Q": pair["Q"], "temperature_k": TEMPERATURE,
                        "invols_m_per_v": pair["invols"], "white_m2_per_hz": white,
                        "n_averages": averages, "factor": noise.RECTANGULAR_MODE1_FACTOR}


CREEP = dict(gain=50e-9, amounts=(0.08, 0.06, 0.06), rates=(1 / 0.5, 1 / 8.0, 1 / 120.0))
LOG_CREEP = dict(gain=50e-9, gamma=0.03, t0=0.1)


def write_creep(rng, truth):
    fs, duration, t_step = 10.0, 360.0, 5.0
    t = np.arange(0, duration, 1 / fs)
    drift = 0.02e-9   # m/s thermal drift
    for amplitude in (2.0, 5.0, 10.0):
        u = np.where(t >= t_step, amplitude, 0.0)
        lti = creep.creep_step_response(t, CREEP["gain"], CREEP["amounts"], CREEP["rates"],
                                        step_time=t_step, amplitude=amplitude)
        since = np.maximum(t - t_step, LOG_CREEP["t0"])
        log = np.where(t >= t_step, amplitude * LOG_CREEP["gain"]
                       * (1 + LOG_CREEP["gamma"] * np.log10(since / LOG_CREEP["t0"])), 0.0)
        for law, y in (("lti", lti), ("log", log)):
            measured = y + drift * t + 0.05e-9 * rng.standard_normal(len(t))
            path = OUT / f"creep_{law}_{amplitude:g}V.tsv"
            layouts.creep_tsv(path, CreepTrace(t, u, measured),
                              {"Scanner": "tube, Z open loop", "Sample rate (Hz)": fs})
            truth[path.name] = {"kind": "creep", "law": law, "amplitude_v": amplitude,
                                "step_time_s": t_step, "drift_m_per_s": drift,
                                "noise_m": 0.05e-9,
                                **({k: list(v) if isinstance(v, tuple) else v
                                    for k, v in CREEP.items()} if law == "lti" else LOG_CREEP)}


def write_sweep_record(rng, truth):
    pair = PAIRS["A_glass"]
    params = pair["params"]
    law = sample_law(pair["sample"], pair["tip_radius"])
    ratio = float(law.stiffness(14e-9)) / pair["spring_constant"]
    fs, duration = 100e3, 0.2
    t = np.arange(0, duration, 1 / fs)
    f_lo, f_hi = 50.0, 20e3
    phase = 2 * np.pi * f_lo * duration / np.log(f_hi / f_lo) * (
        (f_hi / f_lo) ** (t / duration) - 1)
    u = 0.2 * np.sin(phase)
    plant = scan.frequency_scaled_state_space(zdynamics.z_transfer_function(ratio, params))
    y = np.asarray(control.forced_response(plant, t, u).outputs)
    y = y + 1e-4 * rng.standard_normal(len(t))
    path = OUT / "A_glass_sweep_record.txt"
    layouts.sweep_record_csv(path, t, u, y, fs)
    truth[path.name] = {"kind": "sweep_record", "stiffness_ratio": ratio, "setpoint_n": 14e-9,
                        "sample_rate_hz": fs, "chirp_hz": [f_lo, f_hi], "amplitude_v": 0.2,
                        "output_noise_v": 1e-4, "delay_s": 0.0}


def main(out=None):
    global OUT
    OUT = Path(out) if out else OUT
    OUT.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(20261214)
    truth = {}
    for name, pair in PAIRS.items():
        write_thermal(name, pair, rng, truth)
        write_force_curves(name, pair, rng, truth)
        write_frfs(name, pair, rng, truth)
    write_creep(rng, truth)
    write_sweep_record(rng, truth)
    (OUT / "truth.json").write_text(json.dumps(truth, indent=1, default=float) + "\n")
    size = sum(p.stat().st_size for p in OUT.iterdir())
    print(f"wrote {len(truth)} files + truth.json to {OUT} ({size / 1e6:.2f} MB)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
