"""A 64 x 64 force map end to end: write, then load + preprocess + fit every pixel.

    python scripts/bench_force_map.py [--side 64] [--points 1000]

Measures afmid.fit_many on one process and on two, and the parent's peak memory
for a quarter map and for the whole map (it must stay flat: workers get paths,
never arrays).  No peer column: nanite cannot read this layout (one CSV per
pixel); scripts/bench_force.py compares per-curve speed with nanite on JPK maps.
"""

from __future__ import annotations

import argparse
import resource
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import numpy as np

import afmid
from afmid.models import contact, quasistatic


def write_map(folder: Path, side: int, points: int, rng) -> list[Path]:
    """One CSV per pixel: Hertz on a modulus gradient, 0.3 nm noise, random contact."""
    paths = []
    for iy in range(side):
        for ix in range(side):
            e_star = 2e6 * (1 + ix / side)
            law = contact.ContactLaw("hertz", e_star, 20e-9)
            z = np.linspace(-200e-9, 150e-9, points)
            curve = quasistatic.simulate_force_curve(law, 0.1, z,
                                                     contact_z=rng.uniform(-20e-9, 20e-9))
            a, r = curve.approach, curve.retract
            d_a = a.deflection + 0.3e-9 * rng.standard_normal(points)
            d_r = r.deflection + 0.3e-9 * rng.standard_normal(points)
            rows = np.column_stack([a.z, d_a, r.z, d_r]) * 1e9
            path = folder / f"px_{iy:02d}_{ix:02d}.csv"
            header = (f"# spring constant: 0.1 N/m\n# X: {ix} um\n# Y: {iy} um\n"
                      "Extend Z (nm),Extend Deflection (nm),Retract Z (nm),"
                      "Retract Deflection (nm)\n")
            np.savetxt(path, rows, delimiter=",", fmt="%.6g", header=header.rstrip("\n"),
                       comments="")
            paths.append(path)
    return paths


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def run(paths, executor):
    start = time.perf_counter()
    table = afmid.fit_many(paths, "hertz", tip_radius=20e-9, executor=executor)
    return time.perf_counter() - start, table


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--side", type=int, default=64)
    parser.add_argument("--points", type=int, default=1000)
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        paths = write_map(Path(tmp), args.side, args.points, rng)
        print(f"wrote {len(paths)} curves x {args.points} points in "
              f"{time.perf_counter() - t:.1f} s")
        quarter = paths[: len(paths) // 4]
        rows = []
        with ProcessPoolExecutor(2) as pool:
            seconds, _ = run(quarter, pool)
            rows.append(("quarter map, 2 processes", len(quarter), seconds, peak_mb()))
            seconds, table = run(paths, pool)
            rows.append(("whole map, 2 processes", len(paths), seconds, peak_mb()))
        with ThreadPoolExecutor(1) as serial:
            seconds, _ = run(quarter, serial)
            rows.append(("quarter map, 1 worker", len(quarter), seconds, peak_mb()))
    print(f"{'case':<28} {'curves':>7} {'s':>8} {'curves/s':>9} {'parent peak MB':>15}")
    for label, n, seconds, mb in rows:
        print(f"{label:<28} {n:7d} {seconds:8.2f} {n / seconds:9.1f} {mb:15.0f}")
    ok = table["error"].fillna("") == ""
    truth = 2e6 * (1 + table["position_x"] / 1e-6 / args.side)
    error = (table["E_star"][ok] / truth[ok] - 1).abs()
    print(f"fitted {ok.sum()}/{len(table)}; E* error median {error.median():.2%}, "
          f"max {error.max():.2%}")


if __name__ == "__main__":
    main()
