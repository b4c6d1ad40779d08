"""The faster preprocessing (afmid.force.preprocess) against the implementation before it.

The speed-ups of the preprocessing (the plain robust line's 2 x 2 Huber steps in closed
form instead of LAPACK calls on an (n, 2) design; the rough contact-finding line on an
even subsample of sweeps longer than 4096 baseline points; the contact foot's
quarter powers by square roots; exact medians by np.partition instead of np.median)
must not change what a fit estimates beyond a small fraction of its stderr.

SNAPSHOT holds (E_star, its stderr, contact point, its stderr) as fit_contact gave them
with the implementation before that change (afmid at commit cdc8705, the working tree
of the issue-4 preprocessing work before any edit), computed on exactly the curves
built below (seeded simulations; real files, the shared ones skipped when absent).
They are a snapshot, not a truth: regenerate them only from that implementation.
Asked for: E*, contact point and both stderr within 0.1 stderr (measured when this was
written: at most 1.3e-3 stderr, on one 12,000-point real map curve; 0 to 1e-12
elsewhere).
"""

import sys
import warnings

import numpy as np
import pytest

import afmid
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve, to_force_curve

from conftest import ROOT, SHARED_REAL

sys.path.insert(0, str(ROOT / "scripts"))
from make_datasets import simulated_curve  # noqa: E402

SHARE = 0.1             # of a stderr
R_SIM, NU = 5e-6, 0.5


def sim_hertz(points, seed):
    """bench_force.simulated_curves' curve: Hertz, k 0.05 N/m, 0.5 nm noise, random Z0 and E."""
    rng = np.random.default_rng(seed)
    E = float(10 ** rng.uniform(3.0, np.log10(20e3)))
    z0 = float(rng.uniform(-0.3e-6, 0.3e-6))
    z = np.linspace(-2.0e-6 + z0, 1.0e-6 + z0, points)
    qs = simulate_force_curve(ContactLaw("hertz", E / (1 - NU ** 2), R_SIM), 0.05, z,
                              contact_z=z0)
    return to_force_curve(qs, noise=0.5e-9, rng=seed)


def sim_tilted(model, seed):
    """make_datasets.simulated_curve: offset, tilt, 0.2 nm noise; DMT with a snap-in."""
    E, R = 1e9, 20e-9
    law = (ContactLaw("dmt", E, R, w=0.05, hamaker=5e-20) if model == "dmt" else
           ContactLaw("hertz", E, R))
    curve, _ = simulated_curve(law, 0.5, 20e-9, np.random.default_rng(seed), invols=50e-9)
    return curve


def cases():
    """[(name, curve, model, tip radius)]; real files that are not there are left out."""
    out = [(f"sim hertz 2000 pts seed {s}", sim_hertz(1000, s), "hertz", R_SIM)
           for s in (11, 12, 13, 14)]
    out += [(f"sim hertz 10000 pts seed {s}", sim_hertz(5000, s), "hertz", R_SIM)
            for s in (21, 22)]
    out += [("sim tilted hertz", sim_tilted("hertz", 31), "hertz", 20e-9),
            ("sim tilted dmt", sim_tilted("dmt", 32), "dmt", 20e-9)]
    real = [("spot3", ROOT / "datasets/real/fmt-jpk-fd_spot3-0192.jpk-force", None),
            ("qi", ROOT / "tests/data/fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data", 6),
            ("map4x4", SHARED_REAL / "force_curves"
             / "map-data-2022.10.29-12.27.34.564.jpk-force-map", None),
            ("map2x2", SHARED_REAL / "force_curves/fmt-jpk-fd_map2x2_extracted.jpk-force-map",
             None)]
    for name, path, limit in real:
        if not path.exists():
            continue
        for i, curve in enumerate(afmid.read_force_curves(path)[:limit]):
            out.append((f"{name} #{i}", curve, "hertz", 5e-6))
    return out


SNAPSHOT = {
    'sim hertz 2000 pts seed 11': (1958.53760232, 3.78274009433, -5.59039562396e-10, 1.10588405099e-09),
    'sim hertz 2000 pts seed 12': (2827.71889751, 4.06495654261, 2.6825320337e-07, 7.92972701778e-10),
    'sim hertz 2000 pts seed 13': (17781.3221626, 11.6956968022, 2.13195862328e-07, 2.25823950787e-10),
    'sim hertz 2000 pts seed 14': (16082.201369, 10.809266683, -8.3395334472e-08, 2.39780167084e-10),
    'sim hertz 10000 pts seed 21': (13844.7103973, 4.32008585817, 6.35894674837e-08, 1.15642287642e-10),
    'sim hertz 10000 pts seed 22': (3996.14204995, 2.07194435204, -1.80214093406e-07, 2.69899632816e-10),
    'sim tilted hertz': (984786628.632, 25827312.7939, 3.72807435798e-08, 2.8963789994e-11),
    'sim tilted dmt': (960262855.939, 38326200.0875, 3.72099179228e-08, 9.17362219151e-11),
    'spot3 #0': (27250.8152188, 863.869575725, -1.80412655801e-05, 1.92393896612e-09),
    'qi #0': (2073.16646137, 327.705112082, -3.45340556289e-06, 5.26683097219e-09),
    'qi #1': (5663.36284492, 1525.03560912, -3.42156940256e-06, 4.18662745833e-09),
    'qi #2': (2624.95800474, 523.149191348, -3.44858634163e-06, 4.78623201566e-09),
    'qi #3': (1733.48467299, 474.837217244, -3.45513243414e-06, 8.26314138286e-09),
    'map4x4 #0': (843.870689731, 28.9805723605, -1.02983448035e-05, 8.53197857622e-09),
    'map4x4 #1': (444.415279762, 14.2109419663, -1.144816703e-05, 1.08496844186e-08),
    'map4x4 #2': (583.852738517, 29.482882805, -1.0473307866e-05, 1.46230472931e-08),
    'map4x4 #3': (1174.24896811, 90.7539615305, -7.98305963947e-06, 1.51851323454e-08),
    'map4x4 #4': (601.96957861, 16.3442787886, -7.92186404814e-06, 8.26073541591e-09),
    'map4x4 #5': (400.002425401, 9.43009900769, -1.04410223861e-05, 7.23754892792e-09),
    'map4x4 #6': (315.286956585, 13.2554266315, -1.16149763023e-05, 1.71568685761e-08),
    'map4x4 #7': (1086.59574171, 151.791185103, -1.14238582888e-05, 2.68082575395e-08),
    'map4x4 #8': (237.705803727, 9.83789440466, -1.1198503682e-05, 2.05632760031e-08),
    'map4x4 #9': (889.34773914, 37.3825820125, -1.09650585125e-05, 9.36460667388e-09),
    'map4x4 #10': (415.221539035, 16.9222525044, -1.05029417921e-05, 1.45754813789e-08),
    'map4x4 #11': (798.466150938, 47.1953144912, -7.51684658565e-06, 1.37917340643e-08),
    'map4x4 #12': (742.19723885, 50.6458115338, -7.04815133242e-06, 1.74791753229e-08),
    'map4x4 #13': (776.51165932, 14.4926005889, -9.09564043162e-06, 4.49544469422e-09),
    'map4x4 #14': (725.419213395, 56.1556110337, -1.01851417648e-05, 1.93182145597e-08),
    'map4x4 #15': (609.68176187, 15.4076251554, -9.91592692527e-06, 7.75513002591e-09),
    'map2x2 #0': (2981.43490418, 317.100113908, -4.10382208594e-05, 1.74277995785e-08),
    'map2x2 #1': (7795.3333249, 1569.97847291, -4.76743157973e-05, 1.71330394481e-08),
    'map2x2 #2': (8626.4290382, 2042.70999062, -9.64640841524e-05, 1.86492987555e-08),
    'map2x2 #3': (9223.62398747, 2737.40419087, -9.02440119553e-05, 2.22174186603e-08),
}

CASES = {name: (curve, model, R) for name, curve, model, R in cases()}


@pytest.mark.parametrize("name", sorted(SNAPSHOT))
def test_fit_agrees_with_the_previous_preprocessing(name, monkeypatch):
    if name not in CASES:
        pytest.skip("real file not available")
    # the snapshot predates the free-region baseline rule (issue 16), which shortens the
    # baseline range of the real map curves by design; what is compared here is the
    # speed-ups, so the rule is held at the default range (its first candidate only)
    monkeypatch.setattr("afmid.force.preprocess.REGION_SHARES", (1.0,))
    curve, model, R = CASES[name]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = afmid.fit_contact(curve, model, tip_radius=R, poisson=NU)
    E, sE, z0, sz0 = SNAPSHOT[name]
    assert abs(fit.values["E_star"] - E) <= SHARE * sE
    assert abs(fit.values["contact_point"] - z0) <= SHARE * sz0
    assert abs(fit.stderr["E_star"] - sE) <= SHARE * sE
    assert abs(fit.stderr["contact_point"] - sz0) <= SHARE * sz0

