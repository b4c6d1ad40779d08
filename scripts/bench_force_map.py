"""A 64 x 64 JPK force map end to end, afmid next to nanite: load + preprocess + Hertz fit.

    python scripts/bench_force_map.py [--side 64] [--points 1000]      # afmid only
    /work/benchvenv/bin/python scripts/bench_force_map.py              # with nanite

The map is one .jpk-force-map file of side x side simulated Hertz curves (a modulus
gradient along x, random contact point, 0.5 nm deflection noise, ``--points`` per
segment), written in the layout of the real 4 x 4 JPK map of ../shared/data/real
(its headers, calibration and integer encodings, positions and grid rewritten), so
that afmformats, hence nanite, reads it as it reads the instrument's own files.

Rows, each timed once from the file on disk to a fitted modulus per pixel:

* afmid, 1 worker: ``afmid.fit_many([map], 'hertz', executor=ThreadPoolExecutor(1))``;
* afmid, 2 processes: ``afmid.fit_many([map], 'hertz')`` on a 2-process pool (the
  default executor); workers read their own share of the map, the parent never
  holds the curves, and its peak memory is printed;
* nanite, 1 and 2 processes: ``nanite.load_group(map)`` then, per curve,
  apply_preprocessing + fit_model('hertz_para') on its default range; with 2
  processes each loads the map (nanite loads a map whole) and fits half the curves.

Both fit a paraboloid of the same radius with Poisson ratio 0.5 and their contact point
free; the E error against the simulated truth is printed for both.  nanite is a
benchmark peer (GPL), used only through its public API and never by afmid.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse                              # noqa: E402
import re                                    # noqa: E402
import resource                              # noqa: E402
import tempfile                              # noqa: E402
import time                                  # noqa: E402
import warnings                              # noqa: E402
import zipfile                               # noqa: E402
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor   # noqa: E402
from pathlib import Path                     # noqa: E402

import numpy as np                           # noqa: E402

import afmid                                 # noqa: E402
from afmid.io import jpk                     # noqa: E402
from afmid.models.contact import ContactLaw  # noqa: E402
from afmid.models.quasistatic import simulate_force_curve   # noqa: E402
from benchtools import print_table           # noqa: E402

try:
    import nanite
except ImportError:
    nanite = None

TEMPLATE = (Path(__file__).resolve().parents[2] / "shared" / "data" / "real" / "force_curves"
            / "map-data-2022.10.29-12.27.34.564.jpk-force-map")
TIP_RADIUS, POISSON, NOISE = 5e-6, 0.5, 0.5e-9
E_RANGE = (1e3, 3e3)                # Young's modulus across x (Pa)
SPAN = (-3e-6, 1e-6)                # Z around the contact point (m), as the template's 4 um
RATE = 20e3                         # samples/s, the template's


# --------------------------------------------------------------------------- writing the map

def truth_modulus(ix, side):
    return E_RANGE[0] + (E_RANGE[1] - E_RANGE[0]) * ix / max(side - 1, 1)


def _encoding(info, slot):
    """(a, b): the channel's value in ``slot`` is a * count + b (encoder and calibration
    chain are affine, so two counts fix it)."""
    m, o = float(info["encoder.scaling.multiplier"]), float(info["encoder.scaling.offset"])
    values = jpk._convert(np.array([0.0, 1.0]) * m + o, info, slot)[0]
    return values[1] - values[0], values[0]


def _encode(values, encoding):
    a, b = encoding
    return np.round((values - b) / a).astype(">i4").tobytes()


def _set(text, key, value):
    """``text`` (properties) with ``key=value``, the line replaced in place."""
    new, count = re.subn(rf"(?m)^{re.escape(key)}=.*$", f"{key}={value}", text)
    if not count:
        raise KeyError(key)
    return new


def write_map(path, side, points, rng):
    """The side x side map at ``path``; the Young's modulus of every curve, in file order."""
    with zipfile.ZipFile(TEMPLATE) as template:
        top = template.read("header.properties").decode("latin-1")
        shared = template.read("shared-data/header.properties")
        curve_header = template.read("index/0/header.properties").decode("latin-1")
        segment_headers = [template.read(f"index/0/segments/{s}/segment-header.properties")
                           .decode("latin-1") for s in (0, 1)]
        extras = {n: template.read(n) for n in ("data-image.force", "thumbnail.png")}
    infos = jpk.split_lcd_infos(jpk.parse_properties(shared))
    slots = {"height": "calibrated", "vDeflection": "distance", "measuredHeight": "nominal"}
    lcd = {name: infos[str(i)] for i, name in enumerate(slots)}   # the template's order
    encodings = {name: _encoding(lcd[name], slot) for name, slot in slots.items()}
    k = float(lcd["vDeflection"]["conversion-set.conversion.force.scaling.multiplier"])
    for key, value in (("force-scan-map.indexes.max", side * side - 1),
                       ("force-scan-map.position-pattern.grid.ilength", side),
                       ("force-scan-map.position-pattern.grid.jlength", side)):
        top = _set(top, key, value)
    grid = jpk._ending(jpk.parse_properties(top.encode("latin-1")),
                       (".grid.xcenter", ".grid.ycenter", ".grid.ulength", ".grid.vlength"))
    cx, cy, sx, sy = (float(v) for v in grid)
    moduli = []
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as out:
        out.writestr("header.properties", top)
        out.writestr("shared-data/header.properties", shared)
        for name, data in extras.items():
            out.writestr(name, data)
        out.writestr("index/", b"")         # afmformats finds the layout by its folders
        for index in range(side * side):
            iy, col = divmod(index, side)
            ix = col if iy % 2 == 0 else side - 1 - col          # back and forth
            x = cx - sx / 2 + (ix + 0.5) * sx / side
            y = cy - sy / 2 + (iy + 0.5) * sy / side
            header = curve_header
            for key, value in (("force-scan-series.header.position.x", x),
                               ("force-scan-series.header.position.y", y),
                               ("force-scan-series.header.position-index", index)):
                header = _set(header, key, value)
            out.writestr(f"index/{index}/", b"")
            out.writestr(f"index/{index}/header.properties", header)
            E = truth_modulus(ix, side)
            moduli.append(E)
            for s, segment in enumerate(_simulated_segments(E, k, points, rng)):
                folder = f"index/{index}/segments/{s}/"
                out.writestr(folder, b"")
                out.writestr(folder + "channels/", b"")
                text = segment_headers[s]
                for key in ("force-segment-header.num-points",
                            *(f"channel.{c}.data.num-points" for c in slots)):
                    text = _set(text, key, points)
                text = _set(text, "force-segment-header.duration", points / RATE)
                out.writestr(folder + "segment-header.properties", text)
                for name in slots:
                    values = segment["vDeflection" if name == "vDeflection" else "height"]
                    if name != "vDeflection":   # heights about the channel's zero count
                        values = values + encodings[name][1]
                    out.writestr(f"{folder}channels/{name}.dat",
                                 _encode(values, encodings[name]))
    return np.array(moduli)


def _simulated_segments(E, k, points, rng):
    """(extend, retract) {'height', 'vDeflection'} (m): JPK heights fall as the piezo
    extends."""
    z0 = float(rng.uniform(-0.3e-6, 0.3e-6))
    z = np.linspace(SPAN[0] + z0, SPAN[1] + z0, points)
    law = ContactLaw("hertz", E / (1 - POISSON ** 2), TIP_RADIUS)
    sim = simulate_force_curve(law, k, z, contact_z=z0)
    for seg in (sim.approach, sim.retract):
        d = seg.deflection + NOISE * rng.standard_normal(len(seg.z))
        yield {"height": -seg.z, "vDeflection": d}


# --------------------------------------------------------------------------- the runs

def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def run_afmid(path, executor):
    start = time.perf_counter()
    table = afmid.fit_many([path], "hertz", tip_radius=TIP_RADIUS, poisson=POISSON,
                           executor=executor)
    return time.perf_counter() - start, table


def nanite_share(path, part, parts):
    """[(curve index, E or nan)]: nanite loads the map, fits every parts-th curve."""
    warnings.simplefilter("ignore")
    group = nanite.load_group(path)
    out = []
    for index in range(part, len(group), parts):
        idnt = group[index]
        try:
            idnt.apply_preprocessing(["compute_tip_position", "correct_force_offset",
                                      "correct_tip_offset", "correct_split_approach_retract"])
            params = idnt.get_initial_fit_parameters(model_key="hertz_para")
            params["R"].value, params["nu"].value = TIP_RADIUS, POISSON
            idnt.fit_model(model_key="hertz_para", params_initial=params, segment=0,
                           weight_cp=0)
            out.append((index, float(idnt.fit_properties["params_fitted"]["E"].value)))
        except Exception:       # noqa: BLE001 - a failed fit is counted, not fatal
            out.append((index, np.nan))
    return out


def run_nanite(path, processes):
    start = time.perf_counter()
    with ProcessPoolExecutor(processes) as pool:
        shares = list(pool.map(nanite_share, [path] * processes, range(processes),
                               [processes] * processes))
    seconds = time.perf_counter() - start
    fitted = sorted(item for share in shares for item in share)
    return seconds, np.array([E for _, E in fitted])


def accuracy(E, truth):
    ok = np.isfinite(E)
    error = np.abs(E[ok] / truth[ok] - 1)
    return f"{ok.sum()}/{len(E)} fitted, E error median {np.median(error):.2%}, " \
           f"max {np.max(error):.2%}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--side", type=int, default=64)
    parser.add_argument("--points", type=int, default=1000, help="per segment")
    args = parser.parse_args()
    if not TEMPLATE.exists():
        raise SystemExit(f"needs the real JPK map as a template: {TEMPLATE}")
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as tmp:
        path = str(Path(tmp) / f"sim-{args.side}x{args.side}.jpk-force-map")
        start = time.perf_counter()
        truth = write_map(path, args.side, args.points, rng)
        n = len(truth)
        print(f"wrote {n} curves x 2 x {args.points} points "
              f"({os.path.getsize(path) / 1e6:.0f} MB) in {time.perf_counter() - start:.1f} s")
        rows, notes = [], []
        # the 2-process run first, from a parent that has read nothing (forked workers
        # would inherit what an in-process run left in a worker cache)
        before = peak_mb()
        with ProcessPoolExecutor(2) as pool:
            seconds, table = run_afmid(path, pool)
        afmid_2 = seconds
        rows.append(["afmid fit_many, 2 processes", n, f"{seconds:.1f}", f"{n / seconds:.0f}"])
        notes.append(f"afmid parent peak memory {peak_mb():.0f} MB over the 2-process run "
                     f"({before:.0f} MB before it)")
        with ThreadPoolExecutor(1) as serial:
            seconds, table = run_afmid(path, serial)
        afmid_1 = seconds
        rows.insert(0, ["afmid fit_many, 1 worker", n, f"{seconds:.1f}", f"{n / seconds:.0f}"])
        notes.insert(0, "afmid: " + accuracy(afmid_E(table), truth))
        if nanite is not None:
            for processes, mine in ((1, afmid_1), (2, afmid_2)):
                seconds, E = run_nanite(path, processes)
                rows.append([f"nanite, {processes} process{'es' if processes > 1 else ''}",
                             n, f"{seconds:.1f}", f"{n / seconds:.0f}"])
                rows[-1].append(f"{seconds / mine:.2f}x")
            notes.append("nanite: " + accuracy(E, truth))
    for row in rows:
        row += [""] * (5 - len(row))
    print_table(["case", "curves", "s", "curves/s", "afmid speed / nanite (same cores)"],
                rows)
    for note in notes:
        print("  " + note)
    print(f"  Hertz paraboloid R = {TIP_RADIUS:g} m, Poisson {POISSON}, E {E_RANGE[0]:g}-"
          f"{E_RANGE[1]:g} Pa across x, deflection noise {NOISE:g} m; one run each "
          "(machine shared: compare ratios within a run)")


def afmid_E(table):
    E = table["youngs_modulus"].to_numpy(dtype=float)
    order = np.argsort(table["curve"].to_numpy(dtype=int))
    return E[order]


if __name__ == "__main__":
    main()
