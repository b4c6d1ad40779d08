"""Thermal tune: time per calibration and accuracy against simulated truth.

For each (f0, Q) a spectrum is simulated as the optical lever sees mode 1 (SHO of
k/0.8174 plus a white floor, chi-square(2n)/2n bins, resolution f0/(10 Q) capped at
50 Hz, n averages for a 10 s record), calibrated with afmid.calibrate_thermal, and
the bias, spread and 2-sigma coverage of k are tabulated over noise draws; then the
same for deflection time series (2 s at 500 kHz through Welch).

    OPENBLAS_NUM_THREADS=1 python scripts/bench_thermal.py [--draws 50]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from afmid.models import noise
from afmid.thermal import calibrate_thermal

T = 298.15
FACTOR = noise.RECTANGULAR_MODE1_FACTOR


def spectrum(f0, Q, k, rng, record=10.0):
    df = min(f0 / (10 * Q), 50.0)
    n = max(1, int(round(record * df)))
    freq = np.arange(1, int(2.2 * f0 / df)) * df
    white = 0.02 * noise.sho_psd(f0, f0, Q, k / FACTOR, T) / Q ** 2
    model = noise.sho_psd(freq, f0, Q, k / FACTOR, T, white)
    return freq, noise.chi_square_spectrum(model, n, rng), n


def row(label, ks, ses, k, seconds):
    rel = np.asarray(ks) / k - 1
    z = (np.asarray(ks) - k) / np.asarray(ses)
    return (f"| {label} | {100 * rel.mean():+.2f} ± {100 * rel.std() / np.sqrt(len(rel)):.2f} "
            f"| {100 * rel.std():.2f} | {100 * np.median(ses) / k:.2f} "
            f"| {100 * np.mean(np.abs(z) < 2):.0f} | {1e3 * seconds:.1f} |")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=50)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(7)
    print("| case | bias of k (%) | spread (%) | median stderr (%) | within 2 stderr (%) "
          "| ms per fit |")
    print("|---|---|---|---|---|---|")
    for f0 in (10e3, 30e3, 70e3):
        for Q in (10.0, 30.0, 100.0):
            k = 0.05 + 0.5 * f0 / 70e3
            ks, ses, spent = [], [], 0.0
            for _ in range(args.draws):
                freq, psd, n = spectrum(f0, Q, k, rng)
                start = time.perf_counter()
                r = calibrate_thermal((freq, psd), unit="m^2/Hz", temperature=T,
                                      n_averages=n)
                spent += time.perf_counter() - start
                ks.append(r.spring_constant)
                ses.append(r.spring_constant_stderr)
            label = f"spectrum f0 {f0 / 1e3:g} kHz, Q {Q:g}, n {n}, {len(r.freq)} bins"
            print(row(label, ks, ses, k, spent / args.draws))
    fs = 500e3
    for f0, Q in ((30e3, 30.0), (13e3, 100.0)):
        k = 0.1
        ks, ses, spent = [], [], 0.0
        for _ in range(max(args.draws // 3, 8)):
            trace = noise.simulate_thermal_trace(2.0, fs, f0, Q, k / FACTOR, T, rng=rng,
                                                 white=1e-27)
            start = time.perf_counter()
            r = calibrate_thermal(trace, sample_rate=fs, unit="m", temperature=T)
            spent += time.perf_counter() - start
            ks.append(r.spring_constant)
            ses.append(r.spring_constant_stderr)
        label = (f"time series f0 {f0 / 1e3:g} kHz, Q {Q:g}, 2 s at 500 kHz "
                 f"({r.estimation['n_segments']} Hann segments)")
        print(row(label, ks, ses, k, spent / len(ks)))


if __name__ == "__main__":
    main()
