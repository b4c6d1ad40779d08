"""Byte-level robustness of the text readers (issue 14): encodings, line endings,
padding and gzip (afmid.io.sniffing.read_decoded), header constants written as columns for every
kind (afmid.io.column_constants), and thousands marks decided column by column
(afmid.io.sniffing.thousands_columns).

Each mechanism is tested on several independent files (a thermal spectrum, a force
curve, a creep trace) and on a file it must leave as it was.
"""

import gzip

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io import limits, sniffing
from afmid.io.table import sniff

# ----------------------------------------------------------------- three inputs
F = np.linspace(1e3, 1e5, 60)
PSD = 1e-12 / (1 + (F / 3e4) ** 2)
Z = np.r_[np.linspace(0.0, 500.0, 40), np.linspace(500.0, 0.0, 40)]        # nm
DEFL = np.maximum(0.0, Z - 300.0) * 0.02                                  # nm
T = np.linspace(0.0, 2.0, 50)
Y = 0.5 + 0.1 * (1 - np.exp(-T / 0.3))                                     # µm


def thermal_text(nl="\n", name="Frequency (Hz)", unit="V²/Hz", scale=1.0):
    rows = [f"{name}\tPSD ({unit})"] + [f"{f:.9g}\t{p / scale:.9g}" for f, p in zip(F, PSD)]
    return nl.join(rows) + nl


def force_text(nl="\n", z_name="Z (µm)"):
    rows = ["# spring constant: 0.1 N/m", f"{z_name}\tDeflection (nm)"]
    rows += [f"{z / 1000:.9g}\t{d:.9g}" for z, d in zip(Z, DEFL)]
    return nl.join(rows) + nl


def creep_text(nl="\n", u_name="u (V)"):
    rows = [f"t (s)\t{u_name}\ty (µm)"] + [f"{t:.9g}\t1.0\t{y:.9g}" for t, y in zip(T, Y)]
    return nl.join(rows) + nl


def check_thermal(path, scale=1.0):
    spectrum = afmid.read_thermal(path)
    np.testing.assert_allclose(spectrum.freq, F, rtol=1e-8)
    np.testing.assert_allclose(spectrum.psd, PSD, rtol=1e-8)
    return spectrum.meta


def check_force(path):
    curve = afmid.read_force_curve(path)
    np.testing.assert_allclose(curve.approach.z, Z[:40] * 1e-9, rtol=1e-8, atol=1e-18)
    np.testing.assert_allclose(curve.retract.deflection, DEFL[40:] * 1e-9, rtol=1e-8,
                               atol=1e-18)
    assert curve.meta["spring_constant"] == pytest.approx(0.1)
    return curve.meta


def check_creep(path):
    trace = afmid.read_creep(path)
    np.testing.assert_allclose(trace.t, T, rtol=1e-8, atol=1e-15)
    np.testing.assert_allclose(trace.y, Y * 1e-6, rtol=1e-8)
    return trace.meta


INPUTS = {"thermal": (thermal_text, check_thermal), "force": (force_text, check_force),
          "creep": (creep_text, check_creep)}


def _said(meta, words):
    return any(words in w for w in meta["warnings"])


# ----------------------------------------------------------------- encodings
ENCODED = {
    # name: (bytes of the text, encoding recorded, words of the warning or None)
    "utf-8": (lambda t: t.encode("utf-8"), "utf-8", None),
    "utf-8 BOM": (lambda t: t.encode("utf-8-sig"), "utf-8-sig", None),
    # Excel's "Unicode Text": UTF-16 LE with its mark, tab-separated, CRLF
    "utf-16 LE BOM": (lambda t: b"\xff\xfe" + t.replace("\n", "\r\n").encode("utf-16-le"),
                      "utf-16-le", "byte-order mark"),
    "utf-16 BE BOM": (lambda t: b"\xfe\xff" + t.encode("utf-16-be"), "utf-16-be",
                      "byte-order mark"),
    "utf-16 LE no BOM": (lambda t: t.encode("utf-16-le"), "utf-16-le", "NUL bytes"),
    "utf-16 BE no BOM": (lambda t: t.encode("utf-16-be"), "utf-16-be", "NUL bytes"),
    "cp1252": (lambda t: t.encode("cp1252"), "cp1252", "cp1252"),
    "utf-32 LE BOM": (lambda t: t.encode("utf-32"), "utf-32-le", "byte-order mark"),
}


@pytest.mark.parametrize("kind", INPUTS)
@pytest.mark.parametrize("encoding", ENCODED)
def test_encodings_read_to_the_truth_and_are_said(write, kind, encoding):
    make, check = INPUTS[kind]
    encode, recorded, words = ENCODED[encoding]
    meta = check(write(f"{kind}.txt", encode(make())))
    assert f"({recorded}," in meta["format"]
    if words is None:       # plain UTF-8 (with or without its mark): nothing to say
        assert not any("decoded as" in w or "not UTF-8" in w for w in meta["warnings"])
    else:
        assert _said(meta, words), meta["warnings"]


@pytest.mark.parametrize("kind", INPUTS)
def test_shift_jis_names_are_decoded_as_cp932_with_a_warning(write, kind):
    make, check = INPUTS[kind]
    japanese = {"thermal": dict(name="周波数 (Hz)", unit="V^2/Hz"),
                "force": dict(z_name="高さ Z (um)"), "creep": dict(u_name="電圧 u (V)")}[kind]
    text = make(**japanese).replace("µ", "u")
    meta = check(write(f"{kind}.txt", text.encode("cp932")))
    assert "(cp932," in meta["format"]
    assert _said(meta, "cp932")
    assert any("周波数" in c["column"] or "高さ" in c["column"] or "電圧" in c["column"]
               for c in meta["columns"].values())


@pytest.mark.parametrize("header", ["Fréquence (Hz)", "Température °C; Fréquence (Hz)",
                                    "Frequenz (Hz) à µ"])
def test_western_text_with_accents_is_not_taken_for_shift_jis(write, header):
    # a lone accented letter and the ASCII letter after it also decode as one kanji
    text = thermal_text(name=header.split("; ")[-1])
    path = write("t.txt", (f"# {header}\n" + text).encode("cp1252"))
    meta = check_thermal(path)
    assert "(cp1252," in meta["format"]


def test_micro_and_degree_in_cp1252_are_read(write):
    text = "# temperature: 23 °C\n" + thermal_text(unit="µV²/Hz", scale=1e-12)
    meta = check_thermal(write("t.txt", text.encode("cp1252")))
    assert meta["temperature"] == pytest.approx(296.15)


def test_bytes_cp1252_leaves_undefined_fall_back_to_latin1():
    decoded = sniffing.decode("a\x81b\n1\n".encode("latin-1"), "a.csv")
    assert decoded.encoding == "latin-1" and decoded.text == "a\x81b\n1\n"


# ----------------------------------------------------------------- line ends, padding
@pytest.mark.parametrize("kind", INPUTS)
@pytest.mark.parametrize("nl, said", [("\n", None), ("\r\n", "CRLF"), ("\r", "CR line")])
def test_line_endings(write, kind, nl, said):
    make, check = INPUTS[kind]
    meta = check(write(f"{kind}.txt", make(nl).encode()))
    if said is None:
        assert "line ends" not in meta["format"]
    else:
        assert said in meta["format"]


@pytest.mark.parametrize("kind", INPUTS)
def test_mixed_line_endings(write, kind):
    make, check = INPUTS[kind]
    lines = make().split("\n")
    text = "\r\n".join(lines[:10]) + "\r\n" + "\n".join(lines[10:30]) + "\r" + \
        "\r".join(lines[30:])
    assert "mixed line ends" in check(write(f"{kind}.txt", text.encode()))["format"]


@pytest.mark.parametrize("kind", INPUTS)
@pytest.mark.parametrize("pad", [b"\x00" * 300, b"\x1a", b"\r\n\x1a", b"\x00"])
@pytest.mark.parametrize("codec", ["utf-8", "utf-16-le", "utf-16-be"])
def test_trailing_padding_is_dropped_with_a_warning(write, kind, pad, codec):
    make, check = INPUTS[kind]
    if codec != "utf-8":
        pad = pad.replace(b"\r\n", "\r\n".encode(codec))
    meta = check(write(f"{kind}.txt", make().encode(codec) + pad))
    assert _said(meta, "trailing padding"), meta["warnings"]


def test_a_nul_inside_8bit_text_is_still_binary(write):
    text = thermal_text().encode()
    path = write("t.txt", text[:200] + b"\x00\x01\x02" + text[200:])
    with pytest.raises(DataError, match="binary"):
        afmid.read_thermal(path)


def test_binary_with_nuls_at_both_parities_is_no_utf16(write):
    rng = np.random.default_rng(3)
    raw = bytes(rng.integers(0, 256, 5000, dtype=np.uint8)) + b"\x00" * 100
    path = write("b.dat", raw)
    with pytest.raises(DataError):
        afmid.read_thermal(path)


def test_a_utf16_mark_over_damaged_content_names_the_byte():
    raw = b"\xff\xfe" + "z\td\n1\t2\n".encode("utf-16-le") + b"\x00\xdc"   # lone surrogate
    with pytest.raises(DataError, match="byte-order mark says utf-16-le"):
        sniffing.decode(raw, "a.txt")


# ----------------------------------------------------------------- gzip
@pytest.mark.parametrize("kind", INPUTS)
@pytest.mark.parametrize("name", ["data.csv.gz", "data.txt"])
def test_gzip_is_read_transparently(write, kind, name):
    make, check = INPUTS[kind]
    meta = check(write(name, gzip.compress(make().encode("utf-16"))))
    assert _said(meta, "gzip-compressed") and _said(meta, "utf-16-le")


def test_gzip_through_sniff_and_read_sweep(write):
    t = np.arange(400) / 1000.0
    u, y = np.sin(2 * np.pi * 50 * t), 0.3 * np.sin(2 * np.pi * 50 * t - 0.2)
    text = "t (s),u (V),y (um)\n" + "".join(f"{a:.9g},{b:.9g},{c:.9g}\n"
                                             for a, b, c in zip(t, u, y))
    path = write("s.csv.gz", gzip.compress(text.encode()))
    table = sniff(path)
    assert table.blocks[0].n_rows == len(t) and "gzip-compressed" in table.warnings[0]
    record = afmid.read_sweep(path)
    np.testing.assert_allclose(record.y, y * 1e-6, rtol=1e-8, atol=1e-15)


def test_gzip_above_the_cap_is_a_data_error(write, monkeypatch):
    monkeypatch.setattr(limits, "MEMBER_CAP", 10_000)
    path = write("big.csv.gz", gzip.compress(thermal_text().encode() * 10))
    with pytest.raises(DataError, match="more than afmid's cap"):
        afmid.read_thermal(path)
    small = write("small.csv.gz", gzip.compress(thermal_text().encode()))
    check_thermal(small)                 # under the cap: read


def test_a_truncated_gzip_is_a_data_error_naming_the_file(write):
    raw = gzip.compress(thermal_text().encode())
    path = write("cut.csv.gz", raw[: len(raw) // 2])
    with pytest.raises(DataError, match="cut.csv.gz: a damaged gzip file"):
        afmid.read_thermal(path)


def test_a_gz_name_over_plain_text_reads_as_text(write):
    check_thermal(write("plain.csv.gz", thermal_text().encode()))


# ----------------------------------------------------------------- constants as columns
def _force_columns(k_cells, invols_cells, header="z_nm,deflection_V,k_N_per_m,invols_nm_per_V"):
    rows = [header] + [f"{z:.9g},{d / 45.0:.9g},{k},{s}"
                       for z, d, k, s in zip(Z, DEFL, k_cells, invols_cells)]
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("header", [
    "z_nm,deflection_V,k_N_per_m,invols_nm_per_V",
    "Z (nm),Deflection (V),Spring constant (N/m),InvOLS (nm/V)",
    "height [nm],vDeflection [V],k [N/m],Deflection Sensitivity [nm/V]",
])
def test_force_reader_takes_constant_columns(write, header):
    n = len(Z)
    curve = afmid.read_force_curve(write("c.csv", _force_columns(["0.12"] * n, ["45"] * n,
                                                                  header)))
    assert curve.meta["spring_constant"] == pytest.approx(0.12)
    assert curve.meta["invols"] == pytest.approx(45e-9)
    np.testing.assert_allclose(curve.approach.deflection, DEFL[:40] * 1e-9, rtol=1e-7,
                               atol=1e-18)
    assert _said(curve.meta, "spring constant read from column")
    assert _said(curve.meta, "InvOLS read from column")


def test_a_varying_constant_column_is_named_not_taken(write):
    n = len(Z)
    k = [f"{0.12 + 0.001 * i:.4f}" for i in range(n)]
    curve = afmid.read_force_curve(write("c.csv", _force_columns(k, ["45"] * n)))
    assert "spring_constant" not in curve.meta
    assert _said(curve.meta, "column 'k_N_per_m' is named like the spring constant but "
                             "its value varies")
    assert curve.meta["invols"] == pytest.approx(45e-9)


def test_constant_columns_of_labelled_segment_blocks(write):
    rows = [f"{z:.9g},{d / 45.0:.9g},0.12,45" for z, d in zip(Z, DEFL)]
    head = "z (nm),deflection (V),k (N/m),invols (nm/V)"
    text = "\n".join(["# Approach", head, *rows[:40], "# Retract", head, *rows[40:]]) + "\n"
    curve = afmid.read_force_curve(write("c.csv", text))
    assert curve.meta["spring_constant"] == pytest.approx(0.12)
    assert sum("spring constant read from column" in w for w in curve.meta["warnings"]) == 1


def test_a_header_constant_alone_is_read_as_before(write):
    meta = check_force(write("c.txt", force_text().encode()))
    assert not _said(meta, "read from column")


@pytest.mark.parametrize("reader, text, key, value", [
    (afmid.read_thermal, "f_Hz,psd_V2_per_Hz,T_K,invols_nm_per_V\n" + "".join(
        f"{f:.9g},{p:.9g},296.15,45\n" for f, p in zip(F, PSD)), "temperature", 296.15),
    (afmid.read_creep, "t_s,u_V,y_um,invols_nm_per_V\n" + "".join(
        f"{t:.9g},1,{y:.9g},45\n" for t, y in zip(T, Y)), "invols", 45e-9),
])
def test_creep_and_thermal_readers_take_them_by_the_same_rule(write, reader, text, key,
                                                              value):
    record = reader(write("r.csv", text))
    assert record.meta[key] == pytest.approx(value)
    assert _said(record.meta, "read from column")
    varied = text.replace(",45\n", ",46\n", 1)
    again = reader(write("v.csv", varied))
    assert "invols" not in again.meta
    assert _said(again.meta, "its value varies")


# ----------------------------------------------------------------- thousands marks
FI = np.arange(1, 41) * 500.0            # integers 500 .. 20000
FH = FI + 0.5
P = 1e-3 * (1 + np.arange(40) % 7) / 8.0


def _de(x, decimals):
    text = f"{x:,.{decimals}f}"
    return text.replace(",", "_").replace(".", ",").replace("_", ".")


def _comma(x):
    return repr(float(x)).replace(".", ",")


MARKS = {
    # name: (header, cells of one row, truth of the frequency, grouped column said?)
    "de-DE grouped, comma PSD": ("Frequenz (Hz);PSD (V²/Hz)",
                                 lambda f, p: f"{_de(f + 0.5, 1)};{_comma(p)}", FH, False),
    "de-DE grouped, point PSD": ("Frequenz (Hz);PSD (V²/Hz)",
                                 lambda f, p: f"{_de(f + 0.5, 1)};{float(p)!r}", FH, False),
    "en integers grouped, comma PSD": ("Frequency (Hz)\tPSD (V²/Hz)",
                                       lambda f, p: f"{f:,.0f}\t{_comma(p)}", FI, True),
    "de integers grouped, comma PSD": ("Frequenz (Hz);PSD (V²/Hz)",
                                       lambda f, p: f"{_de(f, 0)};{_comma(p)}", FI, True),
    "en integers grouped, point PSD": ("Frequency (Hz)\tPSD (V²/Hz)",
                                       lambda f, p: f"{f:,.0f}\t{float(p)!r}", FI, True),
    "comma column beside point column": ("Frequency (Hz);PSD (V²/Hz)",
                                         lambda f, p: f"{_comma(f + 0.5)};{float(p)!r}", FH, False),
    "en grouped with decimals": ("Frequency (Hz)\tPSD (V²/Hz)",
                                 lambda f, p: f"{f + 0.5:,.1f}\t{float(p)!r}", FH, False),
}


@pytest.mark.parametrize("name", MARKS)
def test_marks_decided_per_column(write, name):
    header, row, freq, said = MARKS[name]
    text = header + "\n" + "".join(row(f, p) + "\n" for f, p in zip(FI, P))
    spectrum = afmid.read_thermal(write("m.csv", text))
    np.testing.assert_allclose(spectrum.freq, freq, rtol=1e-12)
    np.testing.assert_allclose(spectrum.psd, P, rtol=1e-12)
    assert _said(spectrum.meta, "read as a thousands separator") == said


@pytest.mark.parametrize("grouped, sep", [(lambda a: f"{a:,.0f}", "\t"),
                                          (lambda a: _de(a, 0), ";")])
def test_grouped_integer_z_of_a_force_curve(write, grouped, sep):
    # de-DE '1.000;0,5' was read as z = 1 nm before, without a word
    z = np.r_[np.arange(0, 2001, 100), np.arange(2000, -1, -100)].astype(float)
    d = np.maximum(0, z - 1500) * 0.01
    text = f"# spring constant: 0.1 N/m\nZ (nm){sep}Deflection (nm)\n" + "".join(
        f"{grouped(a)}{sep}{_comma(b)}\n" for a, b in zip(z, d))
    curve = afmid.read_force_curve(write("z.txt", text))
    np.testing.assert_allclose(curve.approach.z, z[:21] * 1e-9, rtol=1e-12)
    np.testing.assert_allclose(curve.retract.deflection, d[21:] * 1e-9, rtol=1e-12,
                               atol=1e-20)


def test_a_grouping_that_reads_both_ways_is_still_refused(write):
    # '1,234' beside '500': integers grouped, or numbers of three decimals beside 500
    cells = ["500", "1,234", "2,345", "3,456", "4,567"]
    text = "f (Hz)\tP (V²/Hz)\n" + "".join(f"{c}\t0,5\n" for c in cells)
    with pytest.raises(DataError, match="does not say which"):
        afmid.read_thermal(write("a.txt", text))


@pytest.mark.parametrize("cells", [
    ["0.125", "0.250", "0.500", "1.000", "1.250", "1.500"],   # no integer beside them
    ["1.000", "2.000", "3.000", "4.000", "5.000", "6.000"],   # fixed three decimals
    ["0", "0.5", "1.000", "1.5", "2.000", "2.5"],             # not every one a group
    ["500", "600", "1500", "1.000", "2.000", "3.000"],        # 1500 has no mark
])
def test_decimal_columns_are_left_as_decimals(write, cells):
    text = "t (s)\tu (V)\ty (um)\n" + "".join(f"{i}\t1\t{c}\n" for i, c in enumerate(cells))
    trace = afmid.read_creep(write("c.txt", text))
    np.testing.assert_allclose(trace.y, [float(c) * 1e-6 for c in cells])
    assert not _said(trace.meta, "thousands")


def test_a_sweep_record_takes_them_too(write):
    t = np.arange(400) / 1000.0
    u, y = np.sin(2 * np.pi * 50 * t), 0.3 * np.sin(2 * np.pi * 50 * t - 0.2)
    text = "t (s),u (V),y (V),invols_nm_per_V,note_id\n" + "".join(
        f"{a:.9g},{b:.9g},{c:.9g},45,{i}\n" for i, (a, b, c) in enumerate(zip(t, u, y)))
    record = afmid.read_sweep(write("s.csv", text))
    assert record.meta["invols"] == pytest.approx(45e-9)
    assert _said(record.meta, "InvOLS read from column")
    assert _said(record.meta, "columns not used: note_id")


def test_16_bit_binary_words_are_no_utf16(write):
    # small little-endian int16 samples: a NUL in every odd byte, as UTF-16 text has
    words = np.arange(1, 3000, dtype="<i2") % 250 + 1
    with pytest.raises(DataError, match="binary content"):
        afmid.read_thermal(write("w.bin", words.tobytes()))
