"""The Bruker NanoScope reader (afmid.io.nanoscope): real single curves and a real Force
Volume map, and files written here from simulated curves of known modulus."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import afmid
from afmid.errors import DataError, FitError
from afmid.force import preprocess
from afmid.io import vendor
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve

from conftest import DATASETS, SHARED_REAL, TEST_DATA

SAPPHIRE = TEST_DATA / "BrukerReader_ForceCurve_Sapphire_TAP525.001"
GEL_CURVE = DATASETS / "20200904_Egel4-Z1.0_00025.spm"
GEL_MAP = SHARED_REAL / "force_curves" / "20200903_Egel2.0_00023.spm"

VOLTS_PER_COUNT = 0.000375
DEFL_SENS, Z_SENS, RAMP_VOLTS = 27.39, 13.203, 151.4807     # nm/V, nm/V, V
K = 0.1332
SERIAL = ThreadPoolExecutor(1)      # fit_many in this process


def trigger_ratio(curve):
    """The turning point's rise above the far baseline over the header's relative
    trigger threshold: 1 when the deflection is on the scale the instrument used."""
    d = curve.approach.deflection / curve.invols
    rise = d[-1] - np.median(d[: len(d) // 10])
    return rise / curve.meta["header"]["trigger threshold (V)"]


# --------------------------------------------------------------------------- real files

def test_sapphire_reference_curve_16_bit_with_height_sensor():
    curve = afmid.read_force_curve(SAPPHIRE)
    assert len(curve.approach.z) == len(curve.retract.z) == 512
    assert curve.invols == pytest.approx(72.76923e-9)
    assert curve.spring_constant == pytest.approx(90.0)
    assert any("different spring constants" in w and "0.0677954" in w
               for w in curve.meta["warnings"])
    assert curve.meta["columns"]["z"]["column"] == "Height Sensor"
    z = curve.approach.z                          # the sensor's 592 nm of a 600 nm ramp
    assert np.all(np.diff(z) > 0) and z[-1] - z[0] == pytest.approx(592e-9, rel=0.01)
    assert trigger_ratio(curve) == pytest.approx(1.0, abs=0.1)
    assert curve.approach.time[-1] < curve.retract.time[0]


def test_gel_curve_nanoscope_9_four_byte_words():
    curve = afmid.read_force_curve(GEL_CURVE)
    assert len(curve.approach.z) == 1024
    assert curve.meta["header"]["software version"] == "0x0920B046"
    assert curve.meta["columns"]["z"]["column"] == "Z (piezo ramp)"
    assert curve.approach.z[-1] - curve.approach.z[0] == pytest.approx(2997e-9, rel=1e-3)
    assert curve.spring_constant == pytest.approx(0.1332)
    assert trigger_ratio(curve) == pytest.approx(1.0, abs=0.1)    # 16-bit counts in 4 bytes
    noise = preprocess.difference_noise(curve.approach.deflection[:300])
    assert 0.01e-9 < noise < 0.3e-9                  # optical-lever noise, not volts or pm
    assert curve.meta["header"]["setpoint"] == pytest.approx(1.2 * 27.39e-9 * 0.1332)
    fit = afmid.fit_contact(curve, "hertz_cone", tip_radius=20e-9, half_angle=0.314159,
                            poisson=0.5)
    assert 1e3 < fit.params["youngs_modulus"].value < 2e4     # a soft gel (about 4 kPa)


@pytest.mark.skipif(not GEL_MAP.exists(), reason="../shared/data/real Force Volume map absent")
def test_force_volume_map_counts_times_256_and_grid():
    curves = afmid.read_force_curves(GEL_MAP)
    assert len(curves) == 256
    cells = {(c.meta["grid_index_x"], c.meta["grid_index_y"]) for c in curves}
    assert cells == {(i, j) for i in range(16) for j in range(16)}
    assert max(abs(c.meta["position_x"]) for c in curves) == pytest.approx(0.9375e-6)
    ratios = [trigger_ratio(c) for c in curves]
    assert 0.9 < min(ratios) and max(ratios) < 1.1   # at 1/256 of the 4-byte count
    noise = np.median([preprocess.difference_noise(c.approach.deflection[-300:])
                       for c in curves[:16]])
    assert 0.01e-9 < noise < 0.3e-9
    table = afmid.fit_many(curves[:12], "hertz_cone", tip_radius=20e-9, half_angle=0.314159,
                           poisson=0.5, executor=SERIAL)
    assert table["error"].fillna("").eq("").all()
    # a long adhesive pull (the gel stretched down to -85 nm before it lets go) leaves DMT
    # a degenerate direction: the error says where its contact point ran
    with pytest.raises(FitError, match=r"contact point runs to -1\.5\de-05 m, far outside"):
        afmid.fit_contact(curves[89], "dmt", tip_radius=20e-9, poisson=0.5)


def test_every_part_of_a_map_is_read_alike(tmp_path):
    path = write_nanoscope(tmp_path / "map.spm", simulated_curves([3e3, 8e3, 20e3, 5e3]),
                           grid=(2, 2), width=4)
    count, part = vendor.force_curves_part(path, [2, 3])     # what fit_many's workers read
    whole = afmid.read_force_curves(path)
    assert count == 4 and len(part) == 2
    for a, b in zip(part, whole[2:]):
        assert np.array_equal(a.approach.deflection, b.approach.deflection)


# --------------------------------------------------------------------------- simulated files

def simulated_curves(moduli, n=600, seed=1):
    """(E, approach deflection, retract deflection) per curve, in time order, on the ramp's
    positions."""
    ramp = RAMP_VOLTS * Z_SENS * 1e-9
    z = ramp - ramp / n * np.arange(n)                # stored order: from the turning point
    rng = np.random.default_rng(seed)
    out = []
    for E in moduli:
        law = ContactLaw("hertz", E / 0.75, 5e-6)
        qs = simulate_force_curve(law, K, z, contact_z=0.6 * ramp)
        noise = 0.05e-9 * rng.standard_normal((2, n))
        out.append((E, qs.approach.deflection + noise[0], qs.retract.deflection + noise[1]))
    return out


def write_nanoscope(path, curves, *, grid=None, width=4, scale=None, mode=None,
                    length_error=0):
    """A NanoScope 9 file holding ``curves`` on the piezo ramp (extend stored reversed,
    retract in time order), counts x ``scale`` (256 for 4-byte Force Volume, as the real
    map holds them) in ``width``-byte words."""
    n = len(curves[0][1])
    scale = scale if scale is not None else (256 if width == 4 and grid else 1)
    counts = []
    for _, approach, retract in curves:
        volts = np.concatenate([approach[::-1], retract]) / (DEFL_SENS * 1e-9)
        adc = np.clip(np.round(volts / VOLTS_PER_COUNT), -32768, 32767)   # the ADC clips
        counts.append(adc * scale)
    data = np.asarray(counts).astype("<i4" if width == 4 else "<i2").tobytes()
    mode = mode or ("Force Volume" if grid else "Force")
    image = "" if grid is None else (
        "\\*Ciao image list\r\n\\Data offset: 0\r\n\\Data length: 0\r\n"
        f"\\Samps/line: {grid[0]}\r\n\\Number of lines: {grid[1]}\r\n"
        "\\Scan Size: 2 2 ~m\r\n")
    header = (
        "\\*Force file list\r\n\\Version: 0x0920B046\r\n\\Data length: 8192\r\n"
        f"\\*Scanner list\r\n\\@Sens. Zsens: V {Z_SENS} nm/V\r\n"
        f"\\*Ciao scan list\r\n\\Operating mode: {mode}\r\n"
        f"\\@Sens. DeflSens: V {DEFL_SENS}\r\n"
        "\\*Ciao force list\r\n\\Forward vel.: 300\r\n\\Reverse vel.: 300\r\n"
        "\\Trigger mode: Relative\r\n"
        "\\@4:Trig Threshold Deflection: V [Sens. DeflSens] (0.0003750000 V/LSB) 1.2 V\r\n"
        "\\*Ciao force image list\r\n\\Data offset: 8192\r\n"
        f"\\Data length: {len(data) + length_error}\r\n\\Bytes/pixel: 2\r\n"
        f"\\Samps/line: {n} {n}\r\n\\Spring Constant: {K}\r\n"
        '\\@4:Image Data: S [DeflectionError] "Deflection Error"\r\n'
        f"\\@4:Z scale: V [Sens. DeflSens] ({VOLTS_PER_COUNT:.10f} V/LSB) 2.500000 V\r\n"
        f"\\@4:Ramp Size: V [Sens. Zsens] (0.006713765 V/LSB) {RAMP_VOLTS} V\r\n"
        f"{image}\\*File list end\r\n").encode("latin-1")
    path.write_bytes(header.ljust(8192, b"\0") + data)
    return path


@pytest.mark.parametrize("width, grid", [(2, None), (4, None), (2, (3, 2)), (4, (3, 2))])
def test_simulated_curves_read_back_to_their_modulus(tmp_path, width, grid):
    moduli = [2e3, 5e3, 10e3, 20e3, 3e3, 12e3][: 6 if grid else 1]
    path = write_nanoscope(tmp_path / "sim.spm", simulated_curves(moduli), grid=grid,
                           width=width)
    table = afmid.fit_many([str(path)], "hertz", tip_radius=5e-6, poisson=0.5,
                           executor=None if width == 4 and grid else SERIAL)   # processes
    assert len(table) == len(moduli)
    assert table["error"].fillna("").eq("").all()
    assert np.allclose(table["youngs_modulus"], moduli, rtol=0.03)
    if grid:
        assert sorted(zip(table["grid_index_x"], table["grid_index_y"])) == \
            sorted((i, j) for i in range(3) for j in range(2))
    curve = afmid.read_force_curves(path)[0]
    quantum = VOLTS_PER_COUNT * DEFL_SENS * 1e-9                  # m per ADC count
    simulated = simulated_curves(moduli)[0]
    assert np.abs(curve.approach.deflection - simulated[1]).max() <= 0.51 * quantum
    assert np.abs(curve.retract.deflection - simulated[2]).max() <= 0.51 * quantum


def test_bad_nanoscope_files_say_why(tmp_path):
    curves = simulated_curves([5e3])
    bad_length = write_nanoscope(tmp_path / "a.spm", curves, length_error=6)
    with pytest.raises(DataError, match="do not hold 1 curve") as info:
        afmid.read_force_curve(bad_length)
    assert "a.spm" in str(info.value)
    good = write_nanoscope(tmp_path / "b.spm", curves)
    (tmp_path / "c.spm").write_bytes(good.read_bytes()[:-100])
    with pytest.raises(DataError, match="truncated"):
        afmid.read_force_curve(tmp_path / "c.spm")
    peak = write_nanoscope(tmp_path / "d.spm", curves, mode="PeakForce Capture")
    with pytest.raises(DataError, match="operating mode 'PeakForce Capture'"):
        afmid.read_force_curve(peak)
    saturated = write_nanoscope(tmp_path / "f.spm", simulated_curves([60e3]))
    assert any("saturated" in w for w in afmid.read_force_curve(saturated).meta["warnings"])
    image = tmp_path / "e.spm"
    image.write_bytes(b"\\*File list\r\n\\Version: 0x0920B046\r\n\\*File list end\r\n")
    with pytest.raises(DataError, match="image file"):
        afmid.read_force_curve(image)
    with pytest.raises(DataError, match="not creep"):
        afmid.read_creep(good)
    unscaled = tmp_path / "g.spm"
    unscaled.write_bytes(good.read_bytes().replace(b"\\@4:Z scale:", b"\\@4:Q scale:"))
    with pytest.raises(DataError, match="states no volts per count"):
        afmid.read_force_curve(unscaled)
    no_grid = tmp_path / "h.spm"
    no_grid.write_bytes(write_nanoscope(tmp_path / "map.spm", curves * 4, grid=(2, 2))
                        .read_bytes().replace(b"\\Number of lines:", b"\\Lines of it:"))
    with pytest.raises(DataError, match="without the size of its height image"):
        afmid.read_force_curves(no_grid)
