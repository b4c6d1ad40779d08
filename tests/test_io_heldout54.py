"""Round 54's force files of several curves: whole curves side by side under one names
row (sheets pasted side by side, `paste` of curve files), blocks that each hold a curve
with only one direction marked (Nanonis' 'Deflection' beside 'Deflection [bwd]'), and a
segment label column starting again (curves appended under one names row), each
returned by read_force_curves."""

import numpy as np
import pytest

import afmid
from afmid.errors import DataError
from afmid.io.curve_repeats import segments_named
from afmid.io.tablemodel import Column

from io_helpers import curve_arrays, warnings_text, write_file


def _cells(cols, sep=",", fmt="{:.4f}"):
    return [sep.join("" if v is None else fmt.format(v) for v in row) for row in zip(*cols)]


def _curve(shift, n=40):
    """z and deflection (nm) of one curve, approach then retract in time order."""
    z, d = curve_arrays(n)
    return z, d + shift, z[::-1], d[::-1] + shift


# ------------------------------------------------------------ curves side by side


def _side_by_side(names, sep, shifts, n=40, spacer=False):
    cols = []
    for s in shifts:
        cols += list(_curve(s, n))
    parts = [names] * len(shifts)
    rows = []
    for row in zip(*cols):
        cells = [f"{v:.4f}" for v in row]
        groups = [sep.join(cells[i:i + 4]) for i in range(0, len(cells), 4)]
        rows.append((sep * 2 if spacer else sep).join(groups))
    return [(sep * 2 if spacer else sep).join(parts)] + rows


@pytest.mark.parametrize("names, sep, spacer", [
    # pandas: pd.concat([c1, c2, c3], axis=1).to_csv(index=False) keeps the names
    ("Z Extend (nm),Defl Extend (nm),Z Retract (nm),Defl Retract (nm)", ",", False),
    # NanoScope Analysis ASCII exports joined by `paste a.txt b.txt c.txt` (tab)
    ("Calc_Ramp_Ex_nm\tDefl_nm_Ex\tCalc_Ramp_Rt_nm\tDefl_nm_Rt", "\t", False),
    # LibreOffice sheets pasted side by side with an empty column between (';')
    ("Z approach (nm);Defl approach (nm);Z retract (nm);Defl retract (nm)", ";", True),
])
def test_curves_side_by_side_under_one_names_row(tmp_path, names, sep, spacer):
    lines = _side_by_side(names, sep, (0.0, 5.0, 9.0), spacer=spacer)
    path = write_file(tmp_path, "side.txt", "\n".join(lines) + "\n")
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    z, d = curve_arrays(40)
    assert len(curves) == 3
    for shift, curve in zip((0.0, 5.0, 9.0), curves):
        np.testing.assert_allclose(curve.approach.z, z * 1e-9, atol=1e-13)
        np.testing.assert_allclose(curve.approach.deflection, (d + shift) * 1e-9, atol=1e-13)
        np.testing.assert_allclose(curve.retract.deflection, (d[::-1] + shift) * 1e-9,
                                   atol=1e-13)
    assert "this is curve 3 of 3" in warnings_text(curves[2])
    first = afmid.read_force_curve(path, spring_constant=0.1)
    np.testing.assert_allclose(first.approach.deflection, d * 1e-9, atol=1e-13)
    assert "3 curves side by side under one names row" in warnings_text(first)
    second = afmid.read_force_curve(path, spring_constant=0.1, index=1)
    np.testing.assert_allclose(second.approach.deflection, (d + 5) * 1e-9, atol=1e-13)


def test_a_shorter_curve_side_by_side_ends_in_empty_cells(tmp_path):
    """`paste` of a shorter file leaves its columns' last cells empty: that curve is its
    own filled rows."""
    a, b = _curve(0.0, 40), _curve(3.0, 30)
    names = "Z Extend (nm),Defl Extend (nm),Z Retract (nm),Defl Retract (nm)"
    rows = [",".join(f"{c[i]:.4f}" for c in a) + "," + (
        ",".join(f"{c[i]:.4f}" for c in b) if i < 30 else ",,,") for i in range(40)]
    path = write_file(tmp_path, "paste.csv", "\n".join([f"{names},{names}"] + rows) + "\n")
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    assert [len(c.approach.z) for c in curves] == [40, 30]
    np.testing.assert_allclose(curves[1].retract.deflection, b[3] * 1e-9, atol=1e-13)


def test_nanonis_style_twins_side_by_side(tmp_path):
    """Two Nanonis curves pasted side by side: 'Deflection' beside 'Deflection [bwd]'
    names both segments in each run of three columns."""
    z, d = curve_arrays(40)
    names = "Z rel (m)\tDeflection (nm)\tDeflection [bwd] (nm)"
    rows = ["\t".join(f"{v:.6e}" for v in (a * 1e-9, b, b + 0.01, a * 1e-9, b + 2, b + 2.01))
            for a, b in zip(z, d)]
    path = write_file(tmp_path, "two.dat", "\n".join([f"{names}\t{names}"] + rows) + "\n")
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    assert len(curves) == 2
    np.testing.assert_allclose(curves[1].approach.deflection, (d + 2) * 1e-9, atol=1e-13)


@pytest.mark.parametrize("names", [
    "z (nm),defl (nm),z (nm),defl (nm)",                         # no direction at all
    "Z approach (nm),Defl approach (nm),Z approach (nm),Defl approach (nm)",  # one only
])
def test_repeated_names_without_both_segments_are_no_curves(tmp_path, names):
    """A run of names that does not name both segments is no whole curve: the columns
    stay as they are, two of one role refused as before."""
    z, d = curve_arrays(30)
    rows = _cells([z, d, z, d + 1])
    path = write_file(tmp_path, "rep.csv", "\n".join([names] + rows) + "\n")
    with pytest.raises(DataError, match="no rule prefers one"):
        afmid.read_force_curves(path)


def test_xy_pairs_stay_one_curve(tmp_path):
    """'Z, Approach, Z, Retract' is one curve of (x, y) pairs, never two curves."""
    z, d = curve_arrays(30)
    rows = _cells([z, d, z[::-1], d[::-1]])
    path = write_file(tmp_path, "pairs.csv",
                      "\n".join(["Z (nm),Approach (nN),Z (nm),Retract (nN)"] + rows) + "\n")
    curves = afmid.read_force_curves(path)
    assert len(curves) == 1 and len(curves[0].retract.z) == 30


# ------------------------------------------------ blocks of one marked direction


def test_segments_named_by_an_unmarked_twin():
    cols = [Column(0, "Z rel", "m"), Column(1, "Deflection", "V"),
            Column(2, "Deflection [bwd]", "V")]
    assert segments_named(cols) == {"approach", "retract"}
    cols = [Column(0, "z", "nm"), Column(1, "defl", "nm"), Column(2, "defl retrace", "nm")]
    assert segments_named(cols) == {"approach", "retract"}
    # a marked channel with no unmarked twin names one direction only
    cols = [Column(0, "Z", "m"), Column(1, "Deflection", "V"), Column(2, "Current [bwd]", "A")]
    assert segments_named(cols) == {"retract"}


def _twin_blocks(head, names, shifts, sep="\t", z_offsets=None):
    z, d = curve_arrays(40)
    out = []
    for i, s in enumerate(shifts):
        zz = z + (z_offsets[i] if z_offsets else 0.0)
        out += head(i) + [names] + [sep.join(f"{v:.6g}" for v in (a, b + s, c + s))
                                    for a, b, c in zip(zz, d, d + 0.02)] + [""]
    return "\n".join(out)


@pytest.mark.parametrize("head, names, sep", [
    # Nanonis .dat files joined by cmd's `type` (key<TAB>value<TAB> header, [DATA])
    (lambda i: [f"Experiment\tZ spectroscopy\t", f"Z-Controller>Setpoint\t{i + 1}00E-3\t",
                "", "[DATA]"], "Z rel (nm)\tDeflection (nm)\tDeflection [bwd] (nm)", "\t"),
    # a lab script's loop: a title line and the names per curve, 'retrace' marked only
    (lambda i: [f"# curve {i + 1}"], "z_nm,defl_nm,defl_nm_retrace", ","),
])
def test_blocks_each_a_curve_with_one_direction_marked(tmp_path, head, names, sep):
    path = write_file(tmp_path, "blocks.txt", _twin_blocks(head, names, (0, 4, 8), sep))
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    z, d = curve_arrays(40)
    assert len(curves) == 3
    np.testing.assert_allclose(curves[2].approach.deflection, (d + 8) * 1e-9, atol=1e-12)
    first = afmid.read_force_curve(path, spring_constant=0.1)
    np.testing.assert_allclose(first.approach.deflection, d * 1e-9, atol=1e-12)
    assert "one curve each" in warnings_text(first)


def test_twin_blocks_whose_z_goes_on_are_not_curves(tmp_path):
    """Pages of one long export (z going on from block to block) are no repeats of a
    curve: not one curve per block."""
    text = _twin_blocks(lambda i: [f"# page {i + 1}"], "z_nm,defl_nm,defl_nm_retrace",
                        (0, 0, 0), ",", z_offsets=[0.0, 1010.0, 2020.0])
    path = write_file(tmp_path, "pages.txt", text)
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    assert len(curves) == 1 and "curve_index" not in curves[0].meta


# ------------------------------------------------- a label column starting again


def _labelled(head, rows_of, shifts, labels=("approach", "retract"), pause=None):
    z, d = curve_arrays(30)
    lines = [head]
    for s in shifts:
        lines += [rows_of(s, labels[0], a, b + s) for a, b in zip(z, d)]
        if pause:
            lines += [rows_of(s, pause, z[-1], d[-1] + s)] * 3
        lines += [rows_of(s, labels[1], a, b + s) for a, b in zip(z[::-1], d[::-1])]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("head, rows_of, labels, pause", [
    # R data.table fwrite(append = i > 1): names once, a set-point column
    ("setpoint_nN,segment,z_nm,defl_nm",
     lambda s, lab, a, b: f"{s},{lab},{a:.6f},{b:.6f}", ("approach", "retract"), None),
    # PowerShell Export-Csv -Append: quoted names and cells
    ('"Segment","Z (nm)","Deflection (nm)"',
     lambda s, lab, a, b: f'"{lab}","{a:.4f}","{b:.4f}"', ("Extend", "Retract"), None),
    # a MATLAB writetable loop with a dwell between the segments (tab)
    ("curve\tphase\tz_nm\tdefl_nm",
     lambda s, lab, a, b: f"{s}\t{lab}\t{a:.4f}\t{b:.4f}", ("extend", "retract"), "dwell"),
])
def test_label_column_starting_again_gives_every_curve(tmp_path, head, rows_of, labels,
                                                       pause):
    path = write_file(tmp_path, "joined.csv",
                      _labelled(head, rows_of, (1, 2, 3), labels, pause))
    curves = afmid.read_force_curves(path, spring_constant=0.1)
    z, d = curve_arrays(30)
    assert len(curves) == 3
    for s, curve in zip((1, 2, 3), curves):
        assert len(curve.approach.z) == 30 and len(curve.retract.z) == 30
        np.testing.assert_allclose(curve.approach.deflection, (d + s) * 1e-9, atol=1e-12)
    assert [c.meta["curve_index"] for c in curves] == [0, 1, 2]
    assert "this is curve 2 of 3" in warnings_text(curves[1])
    first = afmid.read_force_curve(path, spring_constant=0.1)
    np.testing.assert_allclose(first.approach.deflection, (d + 1) * 1e-9, atol=1e-12)
    assert "read_force_curves() returns every curve" in warnings_text(first)
    third = afmid.read_force_curve(path, spring_constant=0.1, index=2)
    np.testing.assert_allclose(third.retract.deflection, (d[::-1] + 3) * 1e-9, atol=1e-12)


def test_approach_pause_retract_stays_one_curve(tmp_path):
    text = _labelled("segment,z (nm),deflection (nm)",
                     lambda s, lab, a, b: f"{lab},{a:.4f},{b:.4f}", (0,), pause="pause")
    curves = afmid.read_force_curves(write_file(tmp_path, "one.csv", text),
                                     spring_constant=0.1)
    assert len(curves) == 1 and len(curves[0].approach.z) == 30


def test_segment_blocks_stay_one_curve(tmp_path):
    """Labels of one approach then one retract: one curve, whatever the rows."""
    text = _labelled("segment,z (nm),deflection (nm)",
                     lambda s, lab, a, b: f"{lab},{a:.4f},{b:.4f}", (0,))
    curves = afmid.read_force_curves(write_file(tmp_path, "one.csv", text),
                                     spring_constant=0.1)
    assert len(curves) == 1 and "curve_index" not in curves[0].meta
