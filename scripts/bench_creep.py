"""Creep benchmark: speed and memory on a 400,000-point trace, residual creep vs order
(1-5) for the LTI and logarithmic laws, and vs noise level.  Prints tables.

    OPENBLAS_NUM_THREADS=1 python scripts/bench_creep.py
"""

import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import afmid  # noqa: E402
from afmid import CreepTrace  # noqa: E402
from afmid.creep import compensated_step, foh_cascade, residual_creep  # noqa: E402
from afmid.models import creep  # noqa: E402

GAIN, AMOUNTS, RATES = 1e-8, [0.1, 0.08, 0.07], [5.0, 0.2, 0.01]


def simulate(law, rate, noise, rng, duration=400.0, t_step=20.0, amplitude=1.0):
    t = np.arange(0, duration + t_step, 1 / rate)
    u = np.where(t >= t_step, amplitude, 0.0)
    if law == "lti":
        y = creep.creep_step_response(t, GAIN, AMOUNTS, RATES, step_time=t_step,
                                      amplitude=amplitude)
    else:
        since = np.maximum(t - t_step, 0.1)
        y = np.where(t >= t_step, amplitude * GAIN * (1 + 0.03 * np.log10(since / 0.1)), 0)
    return CreepTrace(t, u, y + noise * GAIN * rng.standard_normal(len(t)))


def true_residual(model, law, dt=1e-2):
    if law == "lti":
        plant = creep.creep_transfer_function(GAIN, AMOUNTS, RATES)
        return residual_creep(*compensated_step(plant, model.compensator(), 400.0, dt))
    tau = np.arange(0, 400 + dt / 2, dt)
    y = np.where(tau > 0, 1 + 0.03 * np.log10(np.maximum(tau, 0.1) / 0.1), 0.0)
    _, zeros, poles = model._checked_roots()
    return residual_creep(tau[1:], foh_cascade(y, dt, poles, zeros)[1:])


def timing():
    rng = np.random.default_rng(0)
    print("== speed: one trace, 400 s at 1 kHz, order 3, LTI law")
    print(f"{'points':>9} {'fit (s)':>8} {'peak memory (MB)':>17} {'MB per 1e5 points':>18}")
    for rate in (250.0, 1000.0):
        trace = simulate("lti", rate, 0.002, rng)
        afmid.fit_creep(trace)                     # warm-up (imports)
        tracemalloc.start()
        start = time.perf_counter()
        afmid.fit_creep(trace)
        elapsed = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
        print(f"{len(trace):>9d} {elapsed:>8.3f} {peak:>17.1f} {peak / len(trace) * 1e5:>18.2f}")


def orders():
    print("\n== residual creep (% of final value, after 0.2 s) vs order, filter on the "
          "true plant; 400 s at 10 Hz, noise 0.2 %")
    print(f"{'order':>5} {'LTI law':>9} {'log law':>9} {'log, law=log':>13}")
    rng = np.random.default_rng(1)
    lti = [simulate("lti", 10.0, 0.002, rng, amplitude=a) for a in (1.0, 3.0)]
    log = [simulate("log", 10.0, 0.002, rng, amplitude=a) for a in (1.0, 3.0)]
    for order in range(1, 6):
        r_lti = true_residual(afmid.fit_creep(lti, order=order), "lti")
        r_log = true_residual(afmid.fit_creep(log, order=order), "log")
        r_loglaw = true_residual(afmid.fit_creep(log, order=order, law="log"), "log")
        print(f"{order:>5d} {100 * r_lti:>9.3f} {100 * r_log:>9.3f} {100 * r_loglaw:>13.3f}")


def noise_levels():
    print("\n== residual creep (%) vs noise level (order 3, one trace, 400 s at 10 Hz, "
          "median of 5 draws)")
    print(f"{'noise %':>8} {'LTI law':>9} {'log law':>9}")
    rng = np.random.default_rng(2)
    for noise in (0.0005, 0.002, 0.005, 0.01, 0.02):
        cols = []
        for law in ("lti", "log"):
            cols.append(np.median([true_residual(afmid.fit_creep(
                simulate(law, 10.0, noise, rng), drift="none"), law) for _ in range(5)]))
        print(f"{100 * noise:>8.2f} {100 * cols[0]:>9.3f} {100 * cols[1]:>9.3f}")


def real():
    folder = Path(__file__).resolve().parent.parent.parent / "shared/data/real/piezo_creep"
    path = folder / "fmt-jpk-sr_cell1-0008.jpk-force"
    if not path.exists():
        return
    from afmid.creep import uniform_hold
    trace = uniform_hold(afmid.read_creep(path))
    print(f"\n== real JPK closed-loop hold {path.name} (30 s): residual creep vs order")
    print(f"{'order':>5} {'law':>4} {'creep %':>8} {'uncomp %':>9} {'residual %':>11}  "
          "time constants (s)")
    for law in ("lti", "log"):
        for order in (1, 2, 3, 5):
            m = afmid.fit_creep(trace, order=order, law=law)
            v = m.validation[0]
            print(f"{order:>5d} {law:>4} {100 * m.creep_fraction:>8.3f} "
                  f"{100 * v['uncompensated_creep']:>9.3f} {100 * v['residual_creep']:>11.3f}  "
                  + ", ".join(f"{x:.3g}" for x in m.time_constants))


if __name__ == "__main__":
    timing()
    orders()
    noise_levels()
    real()
