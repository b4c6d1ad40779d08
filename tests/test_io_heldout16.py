"""Side blocks of 'label,value' cells beside the data (issue 14, round 16's refusal):
header items, not columns, on layouts other than round 16's file; and the columns that
end early which are data and must stay data (afmid.io.described.side_block)."""

import warnings

import numpy as np
import pytest

from afmid.io import read_force_curve, read_thermal
from afmid.io.described import side_block


def _read(reader, path):
    """The result and every warning it carries (Python's and the result's own)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = reader(path)
    return result, [str(w.message) for w in caught] + list(result.meta.get("warnings", []))


def _libreoffice_thermal(path, n=60):
    """LibreOffice Calc CSV: quoted text, the block at the far right after three empty
    columns, two pairs on a row."""
    f = np.linspace(1e3, 6e4, n)
    rows = ['"f (Hz)","PSD (m^2/Hz)",,,,"Cal","","",""']
    block = [('"k (N/m)"', "0.042", '"T (K)"', "296.5")]
    for i, fi in enumerate(f):
        tail = ",".join(block[i]) if i < len(block) else ",,,"
        rows.append(f"{float(fi)!r},{1e-24 * (1 + i)!r},,,,{tail}")
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return f


def test_libreoffice_block_at_the_far_right_is_header(tmp_path):
    path = tmp_path / "lo_thermal.csv"
    f = _libreoffice_thermal(path)
    spectrum, said = _read(read_thermal, path)
    np.testing.assert_allclose(spectrum.freq, f, rtol=1e-12)
    assert spectrum.meta["spring_constant"] == pytest.approx(0.042, rel=1e-9)
    assert spectrum.meta["temperature"] == pytest.approx(296.5, rel=1e-9)
    assert set(spectrum.meta["columns"]) == {"freq", "psd"}
    assert any("side block" in w and "k (N/m)" in w for w in said)


def test_force_curve_with_spring_constant_cells_beside_it(tmp_path):
    """No empty column between the data and the block; units taken with the items."""
    z = np.linspace(0, 1e-6, 50)
    rows = ["Height (nm),Deflection (nm)"]
    rows.append(f"{float(z[0]) * 1e9!r},0.0,Spring constant (N/m),0.1")
    rows.append(f"{float(z[1]) * 1e9!r},0.0,InvOLS (nm/V),55.5")
    rows += [f"{zi * 1e9!r},{max(0.0, zi - 5e-7) * 1e9!r}" for zi in z[2:].tolist()]
    path = tmp_path / "force_side.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    curve, said = _read(read_force_curve, path)
    assert curve.meta["spring_constant"] == pytest.approx(0.1, rel=1e-9)
    assert curve.meta["invols"] == pytest.approx(55.5e-9, rel=1e-9)
    assert sum("read from a side block" in w for w in said) == 2


def test_short_numeric_column_is_data_not_a_block():
    """A column of real data that ends early holds numbers in both cells: no block."""
    rows = ["f,p,,g,h"] + [f"{i},{i * 2},,{i},{i + 1}" for i in range(3)] \
        + [f"{i},{i * 2}" for i in range(3, 40)]
    text = "\n".join(rows) + "\n"
    assert side_block(text, text.splitlines()) is None


def test_shorter_retract_column_is_data_not_a_block():
    """A retract column shorter than the approach: numbers, so no label, no block."""
    rows = ["z (nm),approach (nm),retract (nm)"]
    rows += [f"{i},{i * 0.5},{i * 0.4}" for i in range(8)]
    rows += [f"{i},{i * 0.5}" for i in range(8, 40)]
    text = "\n".join(rows) + "\n"
    assert side_block(text, text.splitlines()) is None


def test_block_as_long_as_the_data_is_not_a_block():
    """Label cells on every row are a text column of the table, not a side block."""
    rows = ["f,p,,note,v"] + [f"{i},{i},,a{i},{i}" for i in range(6)]
    text = "\n".join(rows) + "\n"
    assert side_block(text, text.splitlines()) is None
