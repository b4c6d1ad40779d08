"""The header finder (afmid.io.headers) and vendor header constants (afmid.io.metadata).

One small file per header structure, written here the way that software writes it,
read without overrides to known arrays and units; `afmid inspect` names the structure.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

import afmid
from afmid.io.inspect import inspect_file
from afmid.io.table import parse_table, sniff

REAL = Path(__file__).resolve().parents[2] / "shared/data/real/force_curves"
F = np.linspace(1e3, 5e3, 8)                 # Hz
MAG_DB = np.linspace(-3.0, -20.0, 8)
PH_RAD = np.linspace(-0.1, -1.5, 8)
T = np.arange(8) * 1e-3                      # s
U = np.linspace(0.0, 1.0, 8)                 # V
Y = np.linspace(0.0, 2e-6, 8)                # m


@pytest.fixture
def write(tmp_path):
    def _write(name, text):
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path
    return _write


def structure(path) -> str:
    report = inspect_file(path)
    assert report["ok"], report
    assert report["header_structure"] in report["format"]
    return report["header_structure"] or ""


def check_creep(trace):
    np.testing.assert_allclose(trace.t, T, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(trace.u, U, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(trace.y, Y, rtol=1e-6, atol=1e-15)


def check_frf_db_rad(frf):
    np.testing.assert_allclose(frf.freq, F, rtol=1e-9)
    np.testing.assert_allclose(np.abs(frf.response), 10 ** (MAG_DB / 20), rtol=1e-6)
    np.testing.assert_allclose(np.angle(frf.response), PH_RAD, atol=1e-6)


# ----------------------------------------------------------------- header rows
def test_numpy_savetxt_comment_line_names_the_columns(write):
    # numpy.savetxt(fname, a, header='freq_kHz mag_dB phase_rad') writes '# ' + header
    rows = "".join(f"{a / 1e3:.18e} {b:.18e} {c:.18e}\n" for a, b, c in zip(F, MAG_DB, PH_RAD))
    path = write("sweep.txt", "# freq_kHz mag_dB phase_rad\n" + rows)
    check_frf_db_rad(afmid.read_frf(path))
    assert "comment line" in structure(path)


def test_comment_free_text_is_not_taken_for_names(write):
    rows = "".join(f"{a}\t{b}\t{c}\n" for a, b, c in zip(T, U, Y * 1e6))
    path = write("c.txt", "# measured by the lab on Monday\n" + rows)
    with pytest.raises(afmid.DataError, match="no header naming them"):
        afmid.io.read_any(path)


def test_origin_long_name_units_comments_rows(write):
    # Origin's ASCII export: Long Name, Units, Comments rows; '?m' where the code page
    # lost the micro sign
    rows = "".join(f"{a},{b},{c * 1e6}\n" for a, b, c in zip(T, U, Y))
    path = write("origin.csv", "Time,Command,Displacement\ns,V,?m\nrun 1,piezo,sensor\n" + rows)
    check_creep(afmid.read_creep(path))
    assert "header rows (names, units, comments)" in structure(path)
    columns = sniff(path).blocks[0].columns
    assert [c.comment for c in columns] == ["run 1", "piezo", "sensor"]
    assert [c.unit for c in columns] == ["s", "V", "um"]


def test_units_row_with_a_blank_cell(write):
    rows = "".join(f"{a};{b};{c}\n" for a, b, c in zip(F, MAG_DB, PH_RAD))
    path = write("u.csv", "frequency;magnitude;phase\nHz;dB;\n" + rows)
    table = sniff(path)
    assert [c.unit for c in table.blocks[0].columns] == ["Hz", "dB", None]
    assert "header rows (names, units)" in table.header_structure


def test_metadata_row_above_the_names_stays_metadata(write):
    rows = "".join(f"{a},{b},{c}\n" for a, b, c in zip(T, U, Y * 1e6))
    path = write("m.csv", "Operator,Alice,lab 2\ntime (s),command (V),displacement (um)\n"
                 + rows)
    trace = afmid.read_creep(path)
    check_creep(trace)
    assert trace.meta["header"]["Operator"].startswith("Alice")


def test_names_row_after_the_data(write):
    rows = "".join(f"{a}\t{b}\t{c * 1e6}\n" for a, b, c in zip(T, U, Y))
    path = write("after.txt", rows + "time (s)\tcommand (V)\tdisplacement (um)\n")
    check_creep(afmid.read_creep(path))
    assert "names row after the data" in structure(path)


def test_wsxm_axis_items_name_a_two_column_curve(write):
    # WSxM ASCII curve: '[General Info]' items 'X axis text' / 'X axis unit', then
    # '[Header end]' and two whitespace-separated columns
    z = np.r_[np.arange(10), np.arange(9, -1, -1)] * 10.0
    rows = "".join(f"{a:g} {a / 100:g}\n" for a in z)
    path = write("c.cur", "WSxM file copyright UAM\n[General Info]\n    X axis text: Z [nm]\n"
                 "    X axis unit: nm\n    Y axis text: Normal force [nN]\n"
                 "    Y axis unit: nN\n[Header end]\n" + rows)
    curve = afmid.read_force_curve(path)
    np.testing.assert_allclose(curve.approach.z, z[:10] * 1e-9)
    assert curve.meta["columns"]["force"]["unit"] == "nN"
    assert "key-value items naming the axes" in structure(path)


# ----------------------------------------------------------------- whole-file layouts
LVM = """LabVIEW Measurement\t
Writer_Version\t2
Reader_Version\t2
Separator\tTab
Decimal_Separator\t.
Multi_Headings\tNo
X_Columns\tOne
Time_Pref\tRelative
Operator\tlab
***End_of_Header***\t
\t
Channels\t2\t
Samples\t8\t8\t
Y_Unit_Label\tVolts\tMeters\t
X_Dimension\tTime\tTime\t
X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t
Delta_X\t0.001000\t0.001000\t
***End_of_Header***\t
X_Value\tCommand\tDisplacement\tComment
"""


def test_labview_lvm(write):
    rows = "".join(f"{float(a)!r}\t{float(b)!r}\t{float(c)!r}\t\n" for a, b, c in zip(T, U, Y))
    path = write("creep.lvm", LVM + rows)
    trace = afmid.read_creep(path)
    check_creep(trace)
    assert trace.meta["columns"]["y"]["unit"] == "m"
    assert trace.meta["header"]["Operator"] == "lab"
    assert "LabVIEW .lvm" in structure(path)


def test_igor_text_setscale_after_the_data_gives_units_and_x_axis(write):
    # Igor Pro manual II-9: WAVES / BEGIN / END, then X SetScale lines
    rows = "".join(f"\t{b}\t{c}\n" for b, c in zip(U, Y))
    path = write("c.itx", "IGOR\nWAVES/D\tcommand\tdisplacement\nBEGIN\n" + rows + "END\n"
                 'X SetScale/P x 0,0.001,"s", command; SetScale d 0,0,"V", command\n'
                 'X SetScale/P x 0,0.001,"s", displacement; SetScale d 0,0,"m", '
                 "displacement\n")
    check_creep(afmid.read_creep(path))
    assert "x axis from SetScale/P" in structure(path)


def test_igor_text_with_its_own_time_wave(write):
    rows = "".join(f"{a}\t{b}\t{c}\n" for a, b, c in zip(T, U, Y * 1e6))
    path = write("c.itx", "IGOR\nWAVES 'time' 'cmd' 'disp'\nBEGIN\n" + rows + "END\n"
                 'X SetScale d 0,0,"s", time\nX SetScale d 0,0,"V", cmd\n'
                 'X SetScale d 0,0,"um", disp\n')
    trace = afmid.read_creep(path, columns={"u": "cmd", "y": "disp"})
    check_creep(trace)


def test_touchstone_s1p_real_imag(write):
    re_, im = np.linspace(1, 0.1, 8), np.linspace(-0.1, -1, 8)
    path = write("a.s1p", "! VNA export\n# Hz S RI R 50\n" + "".join(
        f"{a} {b} {c}\n" for a, b, c in zip(F, re_, im)))
    frf = afmid.read_frf(path)
    np.testing.assert_allclose(frf.response, re_ + 1j * im, rtol=1e-12)
    assert "Touchstone 1-port" in structure(path)


def test_touchstone_s2p_reads_s21_and_says_so(write):
    rows = "".join(f"{a / 1e3} -1 10 {b} {np.degrees(c)} -40 0 -2 5\n"
                   for a, b, c in zip(F, MAG_DB, PH_RAD))
    path = write("a.s2p", "! 2-port\n# kHz S DB R 50\n" + rows)
    frf = afmid.read_frf(path)
    check_frf_db_rad(frf)
    assert any("S21 read" in w for w in frf.meta["warnings"])
    assert "S21 read" in structure(path)


def test_transposed_sweeper_export_one_row_per_field(write):
    path = write("sweep.csv", "".join(
        f"{name}," + ",".join(repr(float(v)) for v in values) + "\n"
        for name, values in (("Frequency (Hz)", F), ("Magnitude (dB)", MAG_DB),
                             ("Phase (rad)", PH_RAD))))
    check_frf_db_rad(afmid.read_frf(path))
    assert "transposed" in structure(path)


def test_label_column_csv_is_not_taken_for_transposed(write):
    # many rows led by a label: a long table, not a transposed export
    rows = "".join(f"r{i},{i},{i * 0.1},{i},{i},{i}\n" for i in range(40))
    text = parse_table("name,a,b,c,d,e\n" + rows.replace("r", "1"), "x")
    assert text.header_structure != "transposed"


def test_afmformats_tab_keeps_spring_constant_and_sensitivity(tmp_path):
    afmformats = pytest.importorskip("afmformats")
    path = REAL / "fmt-ntmdt-txt-fd_2015_01_17_gel4-0,1_mQ_adh_6B_Curve_DFL_Height_51.txt"
    if not path.exists():
        pytest.skip("shared real data not present")
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        data = afmformats.load_data(path, meta_override={"spring constant": 0.05,
                                                         "sensitivity": 61e-9})[0]
        tab = tmp_path / "curve.tab"
        data.export_data(tab)      # afmformats' own writer (what nanite writes)
    curve = afmid.read_force_curve(tab)
    assert curve.spring_constant == pytest.approx(0.05)
    assert curve.meta["invols"] == pytest.approx(61e-9)
    assert len(curve) == len(data["force"])
    segment = np.asarray(data["segment"])
    np.testing.assert_allclose(curve.approach.force, np.asarray(data["force"])[segment == 0],
                               rtol=1e-7)
    assert "afmformats .tab" in structure(tab)


def test_ntmdt_nova_export_reads_approach_and_retract(tmp_path):
    path = REAL / "fmt-ntmdt-txt-fd_2015_01_17_gel4-0,1_mQ_adh_6B_Curve_DFL_Height_51.txt"
    if not path.exists():
        pytest.skip("shared real data not present")
    curve = afmid.read_force_curve(path, units={"deflection": "V"})
    assert (len(curve.approach), len(curve.retract)) == (822, 822)   # afmformats: 1644
    assert any("side by side" in w for w in curve.meta["warnings"])
    raw = np.loadtxt(path, converters=lambda s: float(s.replace(",", ".")))
    np.testing.assert_allclose(curve.retract.deflection_volts, raw[178:, 2], rtol=1e-12)
    np.testing.assert_allclose(curve.approach.deflection_volts, raw[178:, 1][::-1], rtol=1e-12)


def test_headerless_three_columns_without_the_nova_name_still_ask(write):
    rows = "".join(f"{a}\t{b}\t{c}\n" for a, b, c in zip(T, U, Y))
    with pytest.raises(afmid.DataError, match="no header naming them"):
        afmid.io.read_any(write("data.txt", rows))


# ----------------------------------------------------------------- vendor constants
FORCE_ROWS = "".join(f"{z}\t{z / 100}\n" for z in list(range(10)) + list(range(9, -1, -1)))


@pytest.mark.parametrize("header, k, invols", [
    # NanoScope Analysis text export with its header
    ("\\*Force file list\n\\*Ciao force list\n\\@Sens. DeflSens: V 25.3 nm/V\n"
     "\\*Ciao force image list\n\\Spring Constant: 0.12\n\\*File list end\n", 0.12, 25.3e-9),
    # JPK text export: SI without units
    ("# springConstant: 0.0453\n# sensitivity: 1.96E-8\n", 0.0453, 1.96e-8),
    # Asylum text export
    ("SpringConstant: 0.08\nInvOLS: 6.5e-08\n", 0.08, 6.5e-8),
    # quoted key-value cells, units in their own field
    ('"Spring Constant";"100";"mN/m"\n"Deflection Sensitivity";"40";"nm/V"\n', 0.1, 40e-9),
    # key with the unit in brackets, tab-separated
    ("k (N/m)\t0.2\nInvOLS (nm/V)\t55\n", 0.2, 55e-9),
])
def test_vendor_header_constants_with_units(write, header, k, invols):
    path = write("c.txt", header + "z (nm)\tdeflection (V)\n" + FORCE_ROWS)
    curve = afmid.read_force_curve(path)
    assert curve.spring_constant == pytest.approx(k, rel=1e-12)
    assert curve.meta["invols"] == pytest.approx(invols, rel=1e-12)


def test_nanoscope_text_export_goes_to_the_text_reader(write):
    path = write("c.txt", "\\*Force file list\n\\@Sens. DeflSens: V 25.3 nm/V\n"
                 "\\Spring Constant: 0.12\n\\*File list end\nz (nm)\tdeflection (V)\n"
                 + FORCE_ROWS)
    assert inspect_file(path)["recipe"] == "text"


def test_constant_not_understood_is_a_warning(write):
    path = write("c.txt", "spring constant: unknown\nSpringConstantThermal: 0.3\n"
                 "z (nm)\tdeflection (V)\n" + FORCE_ROWS)
    curve = afmid.read_force_curve(path)
    assert curve.spring_constant is None
    warnings = " ".join(curve.meta["warnings"])
    assert "spring constant = 'unknown'" in warnings and "SpringConstantThermal" in warnings


# ----------------------------------------------------------------- speed
def test_header_finder_costs_well_under_10_ms_per_file(write):
    rows = "".join(f"{a},{b},{c * 1e6}\n" for a, b, c in zip(T, U, Y))
    texts = ["Time,Command,Displacement\ns,V,?m\nrun 1,piezo,sensor\n" + rows,
             LVM + rows.replace(",", "\t"), "# t_s u_V y_um\n" + rows.replace(",", " "),
             "".join(f"{n}," + ",".join(map(str, v)) + "\n" for n, v in
                     (("Frequency (Hz)", F), ("Magnitude (dB)", MAG_DB)))]
    for text in texts:
        parse_table(text, "warm-up")
        best = min(_timed(parse_table, text) for _ in range(5))
        assert best < 5e-3, best


def _timed(fn, text):
    start = time.perf_counter()
    fn(text, "x")
    return time.perf_counter() - start


@pytest.mark.parametrize("name, text, bad_line", [
    ("creep.lvm", LVM + "0.0\t0.0\t0.0\n0.001\tx\t0.0\n0.002\t1\t2\n", LVM.count("\n") + 2),
    ("c.itx", "IGOR\nWAVES a b\nBEGIN\n1 2\n3 x\n4 5\nEND\n", 5),
    ("a.s1p", "! c\n# Hz S RI R 50\n1 2 3\n2 x 3\n3 2 3\n", 4),
])
def test_rewritten_layouts_keep_the_files_line_numbers(write, name, text, bad_line):
    with pytest.raises(afmid.DataError, match=f"line {bad_line}\\b"):
        afmid.io.read_any(write(name, text))


def test_long_blocks_past_the_split_head_read_exactly(write):
    # runs read by pandas from the text, lines beyond the first 64 kB sliced lazily:
    # each block must start on its own first row, and text after the data stays metadata
    z = np.arange(4000) * 1e-3
    block = "".join(f"{v!r},{v / 7!r}\n" for v in z.tolist())
    path = write("c.csv", "# segment: extend\nz (nm),deflection (nm)\n" + block
                 + "# segment: retract\n" + block[::-1][::-1] + "operator: Bob\n")
    table = sniff(path)
    assert [b.segment for b in table.blocks] == ["approach", "retract"]
    for b in table.blocks:
        np.testing.assert_array_equal(b.data[:, 0], z)
        np.testing.assert_array_equal(b.data[:, 1], z / 7)
    assert table.blocks[1].first_line == 4004
    assert any(m.key == "operator" and m.value == "Bob" for m in table.meta)


def test_touchstone2_keywords_and_12_21_order(write):
    # Touchstone 2.0: '[Two-Port Data Order] 12_21' puts S21 third (S11 S12 S21 S22)
    rows = "".join(f"{a} 0.5 1 0.01 2 {10 ** (b / 20)} {np.degrees(c)} 0.3 4\n"
                   for a, b, c in zip(F, MAG_DB, PH_RAD))
    path = write("b.s2p", "! v2\n[Version] 2.0\n# Hz S MA R 50\n[Number of Ports] 2\n"
                 "[Two-Port Data Order] 12_21\n[Number of Frequencies] 8\n[Network Data]\n"
                 + rows + "[End]\n")
    check_frf_db_rad(afmid.read_frf(path))
