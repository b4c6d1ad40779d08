"""Redraw the seed paper's model figures from afmid.models into docs/figures/.

    python scripts/reproduce_paper.py            # all figures
    python scripts/reproduce_paper.py fig10 fig18

Fig. 7  force-separation curve with pull-in / pull-out for two k_c
Fig. 10 in-contact frequency responses for several k_s/k_c
Fig. 11 pole-zero map of the two bending modes as k_s/k_c varies
Fig. 18 scan of calibration steps under PI control (low and high gains)
Fig. 21 creep with and without the 3rd-order LTI compensation
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from afmid.models import contact, creep, quasistatic, scan, zdynamics  # noqa: E402

FIGURES = Path(__file__).resolve().parent.parent / "docs" / "figures"
RATIOS = (0.3, 1.0, 4.0, 20.0, 300.0)


def fig07():
    """Quasi-static force vs separation for a soft and a stiff lever (Maugis-Dugdale with a
    van der Waals tail): the jumps in and out of contact depend on k_c."""
    E_star, R, w = 1e9, 50e-9, 0.05
    law = contact.ContactLaw("maugis", E_star, R, w=w, lam=1.0, hamaker=1e-19)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    z = np.linspace(-60e-9, 4e-9, 4000)
    scale = np.pi * w * R
    for k_c, style in ((0.3, "-"), (3.0, "--")):
        curve = quasistatic.simulate_force_curve(law, k_c, z)
        for name, sweep, color in (("approach", curve.approach, "C0"),
                                   ("retract", curve.retract, "C3")):
            ax.plot(-sweep.indentation * 1e9, sweep.force / scale, style, color=color,
                    label=f"{name}, k_c = {k_c:g} N/m")
    branch = law.branch()
    ax.plot(-branch["delta"] * 1e9, branch["force"] / scale, ":", color="0.4",
            label="interaction law (rigid grip)")
    ax.set_xlim(-3, 6)
    ax.set_ylim(-2.5, 3)
    ax.set_xlabel("tip-sample separation -δ (nm)")
    ax.set_ylabel("force / (π w R)")
    ax.set_title("Fig. 7: pull-in and pull-out depend on the cantilever stiffness")
    ax.legend(fontsize=8)
    return fig


def fig10():
    params = zdynamics.ZDynamicsParams()
    freq = np.logspace(np.log10(50), np.log10(20e3), 2000)
    fig, (ax_m, ax_p) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6))
    for ratio in RATIOS:
        h = zdynamics.frequency_response(freq, ratio, params)
        ax_m.loglog(freq, np.abs(h), label=f"k_s/k_c = {ratio:g}")
        ax_p.semilogx(freq, np.degrees(np.unwrap(np.angle(h))))
    ax_m.set_ylabel("|PSD / V_z| (V/V)")
    ax_p.set_ylabel("phase (deg)")
    ax_p.set_xlabel("frequency (Hz)")
    ax_m.legend(fontsize=8)
    ax_m.set_title("Fig. 10: in-contact response for several k_s/k_c")
    return fig


def fig11():
    params = zdynamics.ZDynamicsParams()
    ratios = np.logspace(-0.5, 2.5, 40)
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for ax, index in zip(axes, (1, 0)):
        mode = params.bending_modes[index]
        pole = mode.pole_rad_s / (2 * np.pi)
        zeros = np.array([zdynamics.bending_mode_zeros(r, params)[index].zeros_rad_s[0]
                          for r in ratios]) / (2 * np.pi)
        sc = ax.scatter(zeros.real, np.abs(zeros.imag), c=np.log10(ratios), cmap="viridis",
                        marker="o", s=18, label="zero")
        ax.plot(pole.real, abs(pole.imag), "kx", ms=10, mew=2, label="pole")
        cancel = zdynamics.cancellation_ratio(params, index)
        ax.set_title(f"{mode.frequency_hz:g} Hz mode (cancels at k_s/k_c = {cancel:.2f})",
                     fontsize=9)
        ax.set_xlabel("real part (Hz)")
        ax.set_ylabel("imaginary part (Hz)")
        ax.legend(fontsize=8)
    fig.colorbar(sc, ax=axes, label="log10 k_s/k_c")
    fig.suptitle("Fig. 11: bending-mode zeros cross their poles as k_s/k_c changes")
    return fig


def fig18():
    """PI scans of 100 nm steps on a soft contact (k_s/k_c = 1, away from the bending
    mode's cancellation ratio): low gains at two speeds, and 20x gains."""
    params = zdynamics.ZDynamicsParams()
    ratio = 1.0
    # the loop acts on the deflection (m): PSD signal (V) times the InvOLS (m/V)
    plant = zdynamics.z_transfer_function(ratio, params) * params.deflection_sensitivity_m_per_v
    k_c = params.cantilever_stiffness_n_per_m
    x, profile = scan.step_profile(512, 40e-9, 5e-6, 100e-9)
    dc = float(np.real(zdynamics.dc_gain(ratio, params))) * params.deflection_sensitivity_m_per_v
    cases = ((1.0, 72e-6), (1.0, 400e-6), (20.0, 72e-6))
    fig, axes = plt.subplots(len(cases), 1, sharex=True, figsize=(6.4, 7.5))
    for ax, (gain, speed) in zip(axes, cases):
        kp, ki = 0.005 * gain / dc, 2 * np.pi * 40 * gain / dc
        result = scan.simulate_scan(profile, None, speed, plant, kp, ki, 5e-9, k_c,
                                    ratio * k_c, adhesion_force=2e-9, x=x,
                                    vz_limits=(-100.0, 100.0))
        ax.plot(x * 1e6, profile * 1e9, "k--", label="sample")
        ax.plot(x * 1e6, result.image * 1e9, label="recorded image")
        ax.set_ylabel("height (nm)")
        lost = f", contact lost {result.contact_loss_samples / result.sample_rate * 1e3:.1f} ms"
        ax.set_title(f"gains x{gain:g}, {speed * 1e6:g} µm/s" + (lost if result.lost_contact
                                                                  else ""), fontsize=9)
        ax.legend(fontsize=8, loc="upper right")
        if gain > 1:
            zoom = ax.inset_axes([0.3, 0.25, 0.35, 0.45])
            plateau = (x > 10.2e-6) & (x < 12.3e-6)
            zoom.plot(x[plateau] * 1e6, (result.image[plateau] - 100e-9) * 1e9)
            zoom.set_title("ringing on the plateau (nm)", fontsize=7)
            zoom.tick_params(labelsize=6)
    axes[-1].set_xlabel("x (µm)")
    fig.suptitle("Fig. 18: PI scan of calibration steps")
    return fig


def fig21():
    """The scanner creeps by the logarithmic law (here an 8-term LTI law that follows it to
    0.13 %); the paper's 3rd-order LTI compensator is fitted over 0.1-400 s."""
    scanner = creep.log_creep_approximation(1.0, 0.03, 1.0, 0.01, 4000.0, n_terms=8)
    fitted = creep.log_creep_approximation(1.0, 0.03, 1.0, 0.1, 400.0, n_terms=3)
    fs, t_step = 20.0, 1.0
    t = np.arange(0, 400 + t_step, 1 / fs)
    u = np.where(t >= t_step, 1.0, 0.0)
    plant = creep.discretise_creep_model(scanner.gain, scanner.amounts, scanner.rates, fs)
    compensator = creep.discretise_creep_compensator(fitted.gain, fitted.amounts,
                                                     fitted.rates, fs)
    plain = plant.filter(u)
    compensated = plant.filter(compensator.filter(u))
    after = t >= t_step + 0.5
    residual = np.ptp(compensated[after]) / np.ptp(plain[after])
    fig, ax = plt.subplots(figsize=(6.4, 4))
    ax.plot(t / 60, plain, label="uncompensated")
    ax.plot(t / 60, compensated, label=f"3rd-order compensation: {residual:.1%} of the creep left")
    ax.set_xlabel("time (min)")
    ax.set_ylabel("displacement / nominal")
    ax.set_title("Fig. 21: creep over 6.67 min with and without compensation")
    ax.legend()
    return fig


FIGURES_BY_NAME = {"fig07": fig07, "fig10": fig10, "fig11": fig11, "fig18": fig18,
                   "fig21": fig21}


def main(names):
    FIGURES.mkdir(parents=True, exist_ok=True)
    for name in names or FIGURES_BY_NAME:
        fig = FIGURES_BY_NAME[name]()
        path = FIGURES / f"{name}.png"
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
        print("wrote", path)


if __name__ == "__main__":
    main(sys.argv[1:])
