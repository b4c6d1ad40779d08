"""Speed of the forward models against the obvious alternative, side by side.

    python scripts/bench_models.py

Targets (physics issue): a 2,000-point quasi-static force curve and a 2,000-point
frequency response each well under 10 ms; a 512-pixel scan line under 1 s.
Peers: per-point root finding (scipy brentq) for the quasi-static curve;
python-control's own evaluation of the transfer function; python-control's
forced_response of the linear closed loop (no contact loss) for the scan.
"""

from __future__ import annotations


import control
import numpy as np
from scipy.optimize import brentq

from afmid.models import contact, quasistatic, scan, zdynamics
from benchtools import best_of



def per_point_dmt_curve(law, k_c, z):
    """Equilibrium k_c d = F(delta), delta = z - d, solved point by point (approach only)."""
    out = np.empty_like(z)
    for i, zi in enumerate(z):
        out[i] = brentq(lambda d: k_c * d - law.force(zi - d)[()], -1e-6, 1e-6)
    return out


def main():
    rows = []
    z = np.linspace(-20e-9, 20e-9, 2000)
    dmt = contact.ContactLaw("dmt", 1e9, 20e-9, w=0.05, hamaker=1e-19)
    md = contact.ContactLaw("maugis", 1e9, 20e-9, w=0.05, lam=1.0, hamaker=1e-19)
    rows.append(("quasi-static curve, 2,000 pts, DMT", "brentq per point (approach)",
                 best_of(lambda: quasistatic.simulate_force_curve(dmt, 0.5, z)),
                 best_of(lambda: per_point_dmt_curve(dmt, 5.0, z[::20]), 2) * 20, 10e-3))
    rows.append(("quasi-static curve, 2,000 pts, Maugis", "-",
                 best_of(lambda: quasistatic.simulate_force_curve(md, 0.5, z)), np.nan, 10e-3))

    params = zdynamics.ZDynamicsParams()
    freq = np.logspace(np.log10(50), np.log10(20e3), 2000)
    tf = zdynamics.z_transfer_function(4.0, params)
    s = 2j * np.pi * freq
    rows.append(("frequency response, 2,000 pts", "control TF evaluation",
                 best_of(lambda: zdynamics.frequency_response(freq, 4.0, params)),
                 best_of(lambda: tf(s)), 10e-3))
    rows.append(("Z model as TransferFunction", "-",
                 best_of(lambda: zdynamics.z_transfer_function(4.0, params)), np.nan, 10e-3))

    plant = tf * params.deflection_sensitivity_m_per_v
    dc = float(control.dcgain(plant))
    kp, ki = 0.005 / dc, 2 * np.pi * 40 / dc
    x, profile = scan.step_profile(512, 40e-9, 5e-6, 100e-9)
    k_c = params.cantilever_stiffness_n_per_m
    run = lambda: scan.simulate_scan(profile, None, 72e-6, plant, kp, ki, 5e-9, k_c,  # noqa
                                     4 * k_c, adhesion_force=2e-9, x=x)
    result = run()
    loop = scan.frequency_scaled_state_space(control.feedback(control.tf([kp, ki], [1, 0])
                                                              * plant, 1))
    rows.append((f"scan line, 512 px ({len(result.time)} steps)", "control.forced_response",
                 best_of(run, 3),
                 best_of(lambda: control.forced_response(loop, result.time,
                                                         result.height), 3), 1.0))
    width = max(len(r[0]) for r in rows)
    print(f"{'model':<{width}}  {'peer':<28} {'afmid ms':>9} {'peer ms':>9} {'ratio':>6}"
          f" {'target ms':>9}")
    for label, peer, ours, theirs, target in rows:
        print(f"{label:<{width}}  {peer:<28} {ours * 1e3:9.3f} {theirs * 1e3:9.3f} "
              f"{ours / theirs:6.3g} {target * 1e3:9.0f}")


if __name__ == "__main__":
    main()
