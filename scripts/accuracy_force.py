"""Accuracy of afmid's force-curve analysis against simulated truth, over noise draws.

    python scripts/accuracy_force.py [--draws 40]          # afmid only
    /work/benchvenv/bin/python scripts/accuracy_force.py   # + nanite on the Hertz case

Every curve is a quasi-static approach and retract of the lever over a known contact
law (afmid.models.quasistatic), with what the issue asks the fits to survive: white
deflection noise, a baseline offset (3 nm) and tilt (0.01), a contact point unknown to
the fit (uniform within +-10 nm), and for DMT and Maugis-Dugdale a van der Waals tail
that makes the tip snap in.  Each draw has its own noise and contact point.  Printed per
case, over the draws: the median and the 95th percentile of |relative error| of E*
(and of w, the pull-off force, k_s, InvOLS where the case has them), the median contact
point error (pull-off: against the continuum jump of the simulation, and against the
noise-free force at the sample the fit reports, which is what finite sampling can
see), and the coverage: the share of draws with the truth within 2 stderr
(honest stderr: about 0.95).  nanite (benchmark peer, GPL, public API only) fits the
Hertz curves on afmid's window (bench_force.py's helpers); it corrects no baseline tilt.
"""

from __future__ import annotations

import argparse
import warnings

import numpy as np

import afmid
from afmid.data import ForceCurve, Segment
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve

from benchtools import print_table

OFFSET, TILT = 3e-9, 0.01
POISSON = 0.5

# name: (law, k_c N/m, noise m, z span around the contact m, points)
CASES = {
    "hertz (sphere 30 nm)": (ContactLaw("hertz", 20e6, 30e-9), 0.1, 0.1e-9,
                             (-100e-9, 100e-9), 2000),
    "hertz_cone (35 deg)": (ContactLaw("hertz_cone", 5e6, None, half_angle=np.radians(35)),
                            0.05, 0.1e-9, (-300e-9, 300e-9), 2000),
    "hertz_pyramid (35 deg)": (ContactLaw("hertz_pyramid", 5e6, None,
                                          half_angle=np.radians(35)),
                               0.05, 0.1e-9, (-300e-9, 300e-9), 2000),
    "dmt + vdW snap-in": (ContactLaw("dmt", 20e6, 30e-9, w=0.02, hamaker=1e-19), 0.2, 0.05e-9,
                          (-60e-9, 60e-9), 2000),
    "jkr": (ContactLaw("jkr", 20e6, 30e-9, w=0.02), 0.2, 0.05e-9, (-60e-9, 60e-9), 2000),
    "maugis lam 0.8 + vdW": (ContactLaw("maugis", 20e6, 30e-9, w=0.02, lam=0.8, hamaker=1e-19),
                             1.0, 0.1e-9, (-60e-9, 60e-9), 2000),
}


def noisy_curve(law, k, noise, span, points, rng, *, invols=None, header_invols=None):
    """(ForceCurve, quasi-static truth, contact Z): the law's sweeps plus offset, tilt and
    noise; with ``invols`` the deflection is stored as a file with the stale
    ``header_invols`` would store it."""
    contact_z = float(rng.uniform(-10e-9, 10e-9))
    z = np.linspace(span[0] + contact_z, span[1] + contact_z, points)
    sim = simulate_force_curve(law, k, z, contact_z=contact_z)
    segments = []
    for name, sweep in (("approach", sim.approach), ("retract", sim.retract)):
        d = (sweep.deflection + OFFSET + TILT * (sweep.z - z[0])
             + noise * rng.standard_normal(len(sweep.z)))
        if invols is not None:
            d = d / invols * header_invols
        segments.append(Segment(sweep.z, deflection=d, name=name))
    return ForceCurve(*segments, spring_constant=k, invols=header_invols), sim, contact_z


def tip_radius_of(law):
    return law.R if law.model not in ("hertz_cone", "hertz_pyramid") else None


def fit_case(law, k, noise, span, points, draws, seed, nanite_fit=None):
    """Per-draw errors, z-scores and (optionally) nanite's relative E error."""
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(draws):
        curve, sim, contact_z = noisy_curve(law, k, noise, span, points, rng)
        fit = afmid.fit_contact(curve, law.model, tip_radius=tip_radius_of(law),
                                half_angle=law.half_angle)
        v, s = fit.values, fit.stderr
        row = {"E": (v["E_star"] - law.E_star) / law.E_star,
               "zE": (v["E_star"] - law.E_star) / s["E_star"],
               "z0": v["contact_point"] - contact_z,
               "zz0": (v["contact_point"] - contact_z) / s["contact_point"]}
        if law.w:
            row["w"] = (v["work_of_adhesion"] - law.w) / law.w
            row["zw"] = (v["work_of_adhesion"] - law.w) / s["work_of_adhesion"]
            row["pull_off"] = fit.pull_off.force / sim.pull_off.force_before - 1
            row["pull_off sampled"] = fit.pull_off.force / sampled_pull_off(sim, fit) - 1
        if nanite_fit is not None:
            row["nanite E"] = nanite_fit(curve, fit, law) / (law.E_star * (1 - POISSON ** 2)) - 1
        rows.append(row)
    return {key: np.array([r[key] for r in rows]) for key in rows[0]}


def sampled_pull_off(sim, fit):
    """The noise-free force at the sample where the fit says the tip jumps: with a stiff
    lever the force before the jump rises like the square root of the distance to the
    fold, so even noise-free samples miss the continuum jump force (6 % on the Maugis
    case at 0.06 nm steps)."""
    z, force = sim.retract.z, sim.spring_constant * sim.retract.deflection
    j = fit.pull_off.index
    if not np.isclose(z[j], fit.pull_off.z, rtol=0, atol=1e-15):
        raise RuntimeError("the retract's samples were reordered: no sampled truth")
    return force[j]


def error_cell(values):
    """'median (95th percentile)' of |relative error| in %."""
    a = np.abs(values) * 100
    return f"{np.median(a):.2f} ({np.percentile(a, 95):.2f})"


def coverage_cell(z):
    return f"{np.mean(np.abs(z) < 2):.2f}"


def contact_stiffness_case(law, k, setpoint, draws, seed):
    """Relative errors and z-scores of k_s at ``setpoint`` (N), approach and retract."""
    truth = float(law.stiffness(setpoint))
    rng = np.random.default_rng(seed)
    depth = law.indentation_at(2 * setpoint)
    span = (-300e-9, depth + 2 * setpoint / k)
    errors, z_scores = [], []
    for _ in range(draws):
        curve, _, _ = noisy_curve(law, k, 0.2e-9, span, 5000, rng)
        for result in afmid.contact_stiffness(curve, setpoint).segments.values():
            errors.append(result.value / truth - 1)
            z_scores.append((result.value - truth) / result.stderr)
    return truth / k, np.array(errors), np.array(z_scores)


def invols_case(draws, seed, invols=52e-9, stale=47e-9):
    """Relative errors and z-scores of fit_invols on a rigid reference whose file holds
    a 10 % stale sensitivity."""
    law = ContactLaw("dmt", 1e13, 20e-9, w=0.02, hamaker=5e-20)
    rng = np.random.default_rng(seed)
    errors, z_scores = [], []
    for _ in range(draws):
        curve, _, _ = noisy_curve(law, 0.08, 0.2e-9, (-150e-9, 250e-9), 2000, rng,
                                  invols=invols, header_invols=stale)
        result = afmid.fit_invols(curve)
        errors.append(result.value / invols - 1)
        z_scores.append((result.value - invols) / result.stderr)
    return np.array(errors), np.array(z_scores)


def nanite_fitter():
    """nanite's Hertz fit of a curve on afmid's window, or None without nanite."""
    try:
        import bench_force as bf
    except ImportError:
        return None
    if bf.nanite is None:
        return None

    def fit(curve, afmid_fit, law):
        idnt = bf.nanite_prepare(bf.nanite_from_curve(curve))
        range_x = bf.nanite_range(idnt, afmid_fit)[0]
        return bf.nanite_fit(idnt, law.R, range_x)
    return fit


def contact_fit_rows(draws, peer):
    """One table row per case of CASES (blank cells where a case has no such number)."""
    rows = []
    for seed, (name, (law, k, noise, span, points)) in enumerate(CASES.items()):
        n = draws if law.model != "maugis" else max(draws // 2, 10)
        r = fit_case(law, k, noise, span, points, n, 100 + seed,
                     peer if law.model == "hertz" else None)

        def cell(key, fmt=error_cell):
            return fmt(r[key]) if key in r else ""
        rows.append([name, n, cell("E"), cell("zE", coverage_cell),
                     f"{np.median(np.abs(r['z0'])) * 1e9:.2f}", cell("zz0", coverage_cell),
                     cell("w"), cell("zw", coverage_cell), cell("pull_off"),
                     cell("pull_off sampled"), cell("nanite E")])
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=40)
    args = parser.parse_args()
    warnings.simplefilter("ignore")          # warnings are part of the results, not this table
    peer = nanite_fitter()
    rows = contact_fit_rows(args.draws, peer)
    print("Contact fits on simulated curves (offset 3 nm, tilt 0.01, contact point unknown "
          "within +-10 nm); |error| in %: median (95th percentile); coverage: truth within "
          "2 stderr")
    print_table(["case", "draws", "E* error %", "E* cover", "Z0 error nm", "Z0 cover",
                 "w error %", "w cover", "pull-off error %",
                 "vs noise-free samples %", "nanite E error % (no tilt correction)"], rows)
    if peer is None:
        print("  (nanite not installed: its column is empty)")

    print("\nContact stiffness at a 10 nN set-point (k_c 0.1 N/m, noise 0.2 nm, 5,000 points, "
          "approach and retract)")
    rows = []
    for name, law in (("soft: gel, 1 um sphere", ContactLaw("hertz", 6.7e5, 1e-6)),
                      ("stiff: polymer, 20 nm tip", ContactLaw("hertz", 1.67e9, 20e-9))):
        ratio, errors, z = contact_stiffness_case(law, 0.1, 10e-9, args.draws // 2, 7)
        rows.append([name, f"{ratio:.0f}", len(errors), error_cell(errors), coverage_cell(z)])
    print_table(["case", "k_s/k_c", "values", "k_s error %", "k_s cover"], rows)

    errors, z = invols_case(args.draws, 11)
    print("\nInvOLS from a rigid reference stored with a 10 % stale header sensitivity "
          f"({args.draws} draws): |error| {error_cell(errors)} %, coverage {coverage_cell(z)}")


if __name__ == "__main__":
    main()
