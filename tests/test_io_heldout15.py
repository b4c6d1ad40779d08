"""The rules added after the fifteenth held-out round (issue 14), each on layouts other
than the held-out file it was made for: a row of direction words anywhere among the
header rows (Origin's Comments row under its Long Name and Units rows), and cp1252
kept for a Western header whose accented letters also decode as a Shift-JIS kanji
run; with cases each must not take."""

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io.sniffing import decode

from test_io_heldout5 import curve_arrays, write_file


def _curve_text(header: list[str], sep: str) -> str:
    """A force curve's rows (approach z, deflection, retract z, deflection) under
    ``header``: the retract runs back, so a swapped segment shows in its z."""
    z, d = curve_arrays(40)
    rows = [sep.join(f"{v:.6g}" for v in (a, b, 1000.0 - a, e))
            for a, b, e in zip(z, d, d[::-1])]
    return "\n".join(header + rows) + "\n"


# ----------------------------------------------------------------- direction rows
@pytest.mark.parametrize("name, header, sep", [
    # a lab's Origin workbook: Comments 'ext'/'ret' under Long Name and Units
    ("origin_ext_ret.txt", ["Z\tDeflection\tZ\tDeflection", "nm\tnm\tnm\tnm",
                            "ext\text\tret\tret"], "\t"),
    # a LibreOffice sheet: a 'Forward'/'Backward' row under the units row
    ("libreoffice.csv", ["Height;Defl;Height;Defl", "nm;nm;nm;nm",
                         "Forward;Forward;Backward;Backward"], ";"),
    # the direction row between the names and the units
    ("between.csv", ["Z,Deflection,Z,Deflection", "Extend,Extend,Retract,Retract",
                     "nm,nm,nm,nm"], ","),
    # no units row: the directions right under the names
    ("no_units.csv", ["Z (nm),Deflection (nm),Z (nm),Deflection (nm)",
                      "Approach,Approach,Retract,Retract"], ","),
])
def test_direction_row_among_header_rows(tmp_path, name, header, sep):
    path = write_file(tmp_path, name, _curve_text(header, sep))
    curve = afmid.read_force_curve(path, spring_constant=0.1)
    z, d = curve_arrays(40)
    assert np.allclose(curve.approach.z, z * 1e-9, rtol=1e-6, atol=1e-15)
    assert np.allclose(curve.approach.deflection, d * 1e-9, rtol=1e-5, atol=1e-15)
    assert np.allclose(np.sort(curve.retract.z), np.sort(1000.0 - z) * 1e-9, rtol=1e-6)
    assert np.allclose(np.sort(curve.retract.deflection), np.sort(d) * 1e-9,
                       rtol=1e-5, atol=1e-15)


@pytest.mark.parametrize("third", [
    "sample A,sample A,run 2,run 2",             # a Comments row of free text
    "Approach,Approach,Retract,fit",             # one cell that is no direction word
    "Approach,Approach,Approach,Approach",       # one direction only
])
def test_row_that_is_no_direction_row_is_not_taken(tmp_path, third):
    """Must not take: the two Z columns stay ambiguous and the file is refused naming
    them, not read with segments made up from such a row."""
    header = ["Z,Deflection,Z,Deflection", "nm,nm,nm,nm", third]
    path = write_file(tmp_path, "comments.csv", _curve_text(header, ","))
    with pytest.raises(DataError, match="Z"):
        afmid.read_force_curve(path, spring_constant=0.1)


# ----------------------------------------------------------------- cp932 or cp1252
@pytest.mark.parametrize("header", [
    "Temps (s);Déplacement élément (µm)",          # French: 'élément' is two kanji
    "Temps;Déplacement élément",                   # no unit either way: a tie
    "Zeit (s);Verschiebung über Prüfkörper (µm)",  # German
])
def test_western_header_stays_cp1252(tmp_path, header):
    raw = (header + "\r\n0;1,5\r\n0,1;2,5\r\n").encode("cp1252")
    decoded = decode(raw, "a.csv")
    assert decoded.encoding == "cp1252"
    assert decoded.text.splitlines()[0] == header


@pytest.mark.parametrize("header", [
    "時間 (s),変位 (μm)",              # kanji only, words the grammar knows
    "経過時間 (s),ピエゾ変位 (μm)",     # with katakana
    "試料 (s),温度 (K)",               # kanji only, words the grammar does not know
])
def test_shift_jis_header_stays_cp932(header):
    raw = (header + "\r\n0,1.5\r\n0.1,2.5\r\n").encode("cp932")
    decoded = decode(raw, "a.csv")
    assert decoded.encoding == "cp932"
    assert decoded.text.splitlines()[0] == header


@pytest.mark.parametrize("header, sep, encoding", [
    ("Temps (s);Voltage (V);Déplacement élément (µm)", ";", "cp1252"),
    ("時間 (s),電圧 (V),変位 (μm)", ",", "cp932"),
])
def test_creep_reads_its_units_in_its_code_page(tmp_path, header, sep, encoding):
    t = np.linspace(0.0, 2.0, 30)
    x = 3.0 * (1 - np.exp(-t))
    rows = [sep.join((f"{a:.6g}", "1.0", f"{b:.6g}")) for a, b in zip(t, x)]
    text = header + "\r\n" + "\r\n".join(rows) + "\r\n"
    trace = afmid.read_creep(write_file(tmp_path, "creep.csv", text, encoding=encoding))
    assert np.allclose(trace.t, t, atol=1e-9)
    assert np.allclose(trace.y, x * 1e-6, rtol=1e-5, atol=1e-12)
    assert any(encoding in w for w in trace.meta["warnings"])
