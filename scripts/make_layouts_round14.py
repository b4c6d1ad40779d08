"""Write tests/data/layouts_round14/: the fourteenth held-out round of issue 14's measure.

    python scripts/make_layouts_round14.py [OUTDIR]    (default tests/data/layouts_round14)

Structures earlier rounds lack, in exports of the AFM vendors already in the corpus,
scanner controllers' creep records, lab Python's sweeps and spreadsheets: several curves
in one file (blocks one after the other, or sweeps side by side), per-column metadata
rows, footers with checksums, locale variants (pl-PL, cs-CZ, ru-RU with Cyrillic names
and units, ja-JP, zh-CN with Chinese names and ASCII units, tr-TR), units only in a
legend line, thermal tunes saved with the fit beside the data, FRFs in linear magnitude
with unwrapped phase in degrees beyond +-180, descending sweeps and creep records with a
trigger/marker column; seven of each kind.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at a65b3a0).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 14``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
Where a file holds several curves one after the other with the same columns, the truth
is the first (docs/io.md: repeated blocks, the first read with a warning); where it holds
several curves side by side under one axis, nothing says which is meant, so the truth is
a refusal asking for ``columns=``.
"""

from __future__ import annotations

import sys
import zlib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (Creep, Made, _db, _retol, creep, creep_truth, e,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, table, thermal, thermal_truth)

# beside the script's own tree, so that running it from /tmp/round14 never writes
# into /work/main
OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round14"
ROUND14: dict[str, tuple] = {}
R14 = {"heldout_round": 14}


def round14(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-14 file ``name``."""
    return layout(name, family, note, registry=ROUND14)


def _done(head, rows, truth, **kw):
    """A Made from header lines, data lines and a truth record of this round."""
    return Made("\n".join(head + rows) + "\n", {**truth, **R14}, **kw)


def _dc(cells, sep=";"):
    """Cells joined with ``sep`` and the decimal point as a comma (a comma locale)."""
    return sep.join(cells).replace(".", ",")


def _crc(lines):
    """The CRC-32 of the data lines as a footer prints it (8 hex digits)."""
    return f"{zlib.crc32(chr(10).join(lines).encode()):08X}"


def _smooth_asd(th):
    """A smooth curve through the measured PSD, as an ASD: what a fit column holds
    (a running mean over 9 bins stands in for the SHO fit)."""
    return np.sqrt(np.convolve(th.psd_m, np.ones(9) / 9, mode="same"))


def _unwrapped_deg(h):
    """The phase in degrees, unwrapped: a delay carries it far below -180."""
    return np.degrees(np.unwrap(np.angle(h)))


# ===================================================================== force curves
@round14("nanoscope_analysis3_force_volume_curves_blocks.txt",
         "Bruker NanoScope Analysis 3 (force volume 'Export > Force Curve' of several "
         "curves, one block each)",
         "'Curve 1 of 3 (X 0, Y 0)' title, names row per block "
         "'Calc_Ramp_Ex_nm\\tDefl_Ex_nm\\tCalc_Ramp_Rt_nm\\tDefl_Rt_nm', blank line between")
def r14_nanoscope_fv_blocks(rng):
    """NanoScope Analysis 3 exporting the selected curves of a force volume to one ASCII
    file (reconstructed from the NanoScope Analysis manual's 'Export > Force Curve
    ASCII' with several curves selected: each curve gets a title line with its index
    and pixel, then the usual names row with units in the name).  The three curves
    share the columns; the truth is the first, as for any repeated block."""
    curves = [force_curve(rng, 80, 80) for _ in range(3)]
    c = curves[0]
    head = ["Force Volume Export  NanoScope Analysis 3.00R1",
            f"Spring Constant: {g(c.k, 6)} N/m", f"Deflection Sens.: {g(c.invols * 1e9, 6)} nm/V",
            ""]
    rows = []
    for i, cc in enumerate(curves):
        rows += [f"Curve {i + 1} of 3 (X {i}, Y 0)",
                 "Calc_Ramp_Ex_nm\tDefl_Ex_nm\tCalc_Ramp_Rt_nm\tDefl_Rt_nm"]
        rows += table([cc.z_a * 1e9, cc.d_a * 1e9, cc.z_r * 1e9, cc.d_r * 1e9],
                      fmt=lambda x: g(x, 7))
        rows.append("")
    truth = force_truth(c, "m", digits=7)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows[:-1], truth, newline="\r\n")


@round14("afm_workshop_tt2_force_footer_checksum.csv",
         "AFM Workshop TT-2 (force curve 'Save CSV' with an end-of-data footer)",
         "'Key,value' lines, 'Z Extend (nm),Force Extend (nN),Z Retract (nm),Force "
         "Retract (nN)', then 'End of data' and 'Checksum,0x...' lines")
def r14_afmw_footer(rng):
    """AFM Workshop TT-2 force curve CSV with the footer its newer software writes
    (reconstructed: the TT-AFM CSV's 'key,value' header and extend/retract side by side,
    closed by an end marker and a CRC of the data lines so that a truncated file can
    be told apart)."""
    c = force_curve(rng, 100, 100)
    head = ["AFM Workshop TT-2 Force Curve", "Software,TT-AFM 3.2.1",
            f"Spring Constant (N/m),{g(c.k, 6)}", f"Sensitivity (nm/V),{g(c.invols * 1e9, 6)}",
            "", "Z Extend (nm),Force Extend (nN),Z Retract (nm),Force Retract (nN)"]
    rows = table([c.z_a * 1e9, c.d_a * c.k * 1e9, c.z_r * 1e9, c.d_r * c.k * 1e9],
                 fmt=lambda x: g(x, 8), sep=",")
    foot = ["End of data", f"Checksum,0x{_crc(rows)}", f"Points,{len(rows)}"]
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows + foot, truth, newline="\r\n")


@round14("excel_pl_pl_force_turning_cp1250.csv",
         "Microsoft Excel (pl-PL, cp1250, one force curve approach then retract)",
         "'Przesuniecie Z (µm);Sila (nN)' in cp1250 Polish ('Przesunięcie Z (µm);"
         "Siła (nN)'), ';' and decimal commas, z rising then falling in one column")
def r14_excel_pl(rng):
    """A force curve pasted into Excel on a pl-PL Windows and saved as 'CSV (rozdzielany
    średnikami)' (reconstructed: Excel's CSV follows the list separator ';' and decimal
    ',' of the locale and the ANSI code page 1250; Polish headings typed by the user).
    Approach and retract follow one another in the same two columns: the turning point
    of z splits them.  No constants."""
    c = force_curve(rng, 90, 90)
    rows = ["Przesunięcie Z (µm);Siła (nN)"]
    z = np.concatenate([c.z_a, c.z_r]) * 1e6
    f = np.concatenate([c.d_a, c.d_r]) * c.k * 1e9
    rows += [_dc([g(a, 8), g(b, 8)]) for a, b in zip(z, f)]
    truth = force_truth(c, "N", digits=8, k=False, invols=False, split="turning")
    return _done([], rows, truth, encoding="cp1250", newline="\r\n")


@round14("ntmdt_nova_px_ascii_ru_cyrillic_units.txt",
         "NT-MDT Nova Px (ru-RU interface, curve 'Export > ASCII' with Cyrillic names "
         "and units)",
         "'Z-сканер, нм\\tОтклонение, нм' twice in cp1251, 'Прямой "
         "ход\\t\\tОбратный ход' group row, decimal comma")
def r14_ntmdt_ru(rng):
    """Nova Px in its Russian interface (reconstructed: Nova names a channel 'Name, unit'
    and the localized build translates both name and unit, 'нм' for nm; the ASCII export
    is in the ANSI code page 1251 with the system's decimal comma; forward and back
    passes side by side under a group row).  The z channel rises with the approach."""
    c = force_curve(rng, 100, 100)
    rows = ["Прямой ход\t\tОбратный ход\t",
            "Z-сканер, нм\tОтклонение, нм\tZ-сканер, нм\tОтклонение, нм"]
    rows += [_dc([g(a * 1e9, 8), g(b * 1e9, 8), g(x * 1e9, 8), g(y * 1e9, 8)], "\t")
             for a, b, x, y in zip(c.z_a, c.d_a, c.z_r, c.d_r)]
    truth = force_truth(c, "m", digits=8, k=False, invols=False)
    return _done([], rows, truth, encoding="cp1251", newline="\r\n")


@round14("nanonis_z_spectroscopy_multi_sweep.dat",
         "SPECS Nanonis (Z spectroscopy .dat of several sweeps, per-sweep columns)",
         "'[DATA]', 'Z (m)\\tDeflection [00001] (V)\\tDeflection [00002] (V)\\tDeflection "
         "[AVG] (V)' and the [bwd] of each: three curves under one Z")
def r14_nanonis_multi(rng):
    """Nanonis Z spectroscopy saved with 'Sweeps' > 1 (reconstructed from the Nanonis
    V5 manual: with several sweeps each channel is saved once per sweep with its number
    in brackets, '[00001]', and, when 'Save all' is off but averaging on, the '[AVG]'
    column; backward passes add '[bwd]'; the label pattern 'Name [00001] [bwd] (unit)'
    and the '[AVG]' columns checked against the public reader angelo-peronio/
    nanonis-xarray, src/nanonis_xarray/data.py).  Three deflection curves share one Z
    column:
    nothing says which one the user means, so a reader must ask (columns=)."""
    c = force_curve(rng, 100, 100)
    c2 = force_curve(rng, 100, 100)
    avg_a, avg_r = (c.d_a + c2.d_a) / 2, (c.d_r + c2.d_r) / 2
    inv = c.invols
    head = ["Experiment\tZ spectroscopy", "Date\t24.12.2026 10:21:37",
            "User\t", "Z offset (m)\t0E+0", "Number of sweeps\t2", "", "[DATA]"]
    rows = ["Z (m)\tDeflection [00001] (V)\tDeflection [00002] (V)\tDeflection [AVG] (V)\t"
            "Deflection [00001] [bwd] (V)\tDeflection [00002] [bwd] (V)\t"
            "Deflection [AVG] [bwd] (V)"]
    rows += table([c.z_a, c.d_a / inv, c2.d_a / inv, avg_a / inv, c.d_r[::-1] / inv,
                   c2.d_r[::-1] / inv, avg_r[::-1] / inv], fmt=lambda x: e(x, 6))
    return _done(head, rows, error_truth(
        "force", "columns=",
        why="three deflection curves (sweeps 1, 2 and their average) under one Z"))


@round14("pandas_to_csv_zh_cn_force_turning.csv",
         "pandas (zh-CN column names with ASCII units, utf-8-sig)",
         "'压电位移 (nm),力 (nN)' with a BOM, unnamed integer index first, approach then "
         "retract in one column")
def r14_pandas_zh(rng):
    """A lab script in a Chinese group writing ``df.to_csv('curve.csv',
    encoding='utf-8-sig')`` with Chinese column names and ASCII units in parentheses
    (pandas documentation: the index is written first under an empty name; utf-8-sig
    adds the BOM Excel needs).  '压电位移' is the piezo displacement, '力' the force; one
    curve, approach then retract, split by the turning point of z."""
    c = force_curve(rng, 90, 90)
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    f = np.concatenate([c.d_a, c.d_r]) * c.k * 1e9
    rows = [",压电位移 (nm),力 (nN)"]
    rows += [f"{i},{a!r},{b!r}" for i, (a, b) in enumerate(zip(z.tolist(), f.tolist()))]
    truth = force_truth(c, "N", digits=12, k=False, invols=False, split="turning")
    return _done([], rows, truth, encoding="utf-8-sig")


@round14("asylum_mfp3d_force_columns_units_legend.txt",
         "Asylum Research MFP-3D (force 'Export ASCII' with a columns/units legend)",
         "'Columns: ZSnsr_Ext, Defl_Ext, ZSnsr_Ret, Defl_Ret' and 'Units: m, m, m, m' "
         "legend lines, then bare tab data with no names row")
def r14_asylum_legend(rng):
    """An MFP-3D force 'Export ASCII' written by the AR macro's text exporter
    (reconstructed: the legend lines name the waves and their units in order, the
    table below has no names row; wave-note constants as 'Key: value').  ZSnsr falls
    as the tip approaches: it is a height."""
    c = force_curve(rng, 100, 100)
    h0 = 2.0e-6
    head = ["Asylum Research MFP-3D force curve",
            "Columns: ZSnsr_Ext, Defl_Ext, ZSnsr_Ret, Defl_Ret",
            "Units: m, m, m, m", f"SpringConstant: {g(c.k, 9)}", f"InvOLS: {g(c.invols, 9)}",
            ""]
    rows = table([h0 - c.z_a, c.d_a, h0 - c.z_r, c.d_r], fmt=lambda x: g(x, 9))
    truth = force_truth(c, "m", digits=8, z_offset=-h0)
    return _done(head, rows, truth)


# ===================================================================== FRFs
@round14("pyvisa_sr865_descending_unwrapped_phase.csv",
         "lab Python (pyvisa SR865 sweep, descending, linear magnitude, unwrapped phase)",
         "'# ' metadata lines, 'frequency_Hz,magnitude_V_per_V,phase_unwrapped_deg', the "
         "sweep from high to low, phase down to about -700 deg")
def r14_pyvisa_desc(rng):
    """A pyvisa script stepping an SR865's reference from high to low frequency and
    saving R/Vdrive and an unwrapped phase (reconstructed: the csv module writing a
    names row whose unit is a '_Hz'/'_deg' suffix, '# key = value' lines before it;
    numpy.unwrap keeps the phase continuous, so it runs far beyond -180)."""
    f = frf(rng, 140, 200.0, 150e3)
    order = slice(None, None, -1)
    head = ["# instrument = SRS SR865A (GPIB0::4::INSTR)", "# drive = 0.5 V rms",
            "# time_constant = 10 ms", "# direction = down"]
    rows = ["frequency_Hz,magnitude_V_per_V,phase_unwrapped_deg"]
    mag, ph = np.abs(f.h), _unwrapped_deg(f.h)
    rows += [f"{a!r},{b!r},{c!r}" for a, b, c in
             zip(f.freq[order].tolist(), mag[order].tolist(), ph[order].tolist())]
    # docs/io.md: a descending sweep is read reversed (ascending, with a warning), as
    # the corpus' iso_headers_descending.csv's truth has it
    return _done(head, rows, frf_truth(f, digits=12))


@round14("bluesky_descriptor_rows_frf.csv",
         "Bluesky (data_keys written as per-column metadata rows above the table)",
         "'seq_num,time,lockin_freq,lockin_x,lockin_y' then 'units,,Hz,V,V', "
         "'dtype,number,...', 'source,...' rows, then the events")
def r14_bluesky_rows(rng):
    """A Bluesky run saved by a lab callback that writes the event descriptor's
    data_keys as rows under the names (reconstructed from the Bluesky event-model
    documentation and the bluesky/event-model README: "the shape / data type / units of
    the data -> Event Descriptor Document in the data_keys entry"; each data key has
    'dtype', 'shape', 'source' and an optional 'units'); then one row per event with
    seq_num and the epoch time.  The response is x + iy of a lock-in, over the drive:
    real and imaginary parts."""
    f = frf(rng, 120, 500.0, 120e3)
    rows = ["seq_num,time,lockin_freq,lockin_x,lockin_y", "units,,Hz,V,V",
            "dtype,number,number,number,number",
            "source,,PV:LI:FREQ,PV:LI:X,PV:LI:Y"]
    t0 = 1798106497.25
    rows += [f"{i + 1},{t0 + 0.2 * i!r},{a!r},{b!r},{c!r}" for i, (a, b, c) in
             enumerate(zip(f.freq.tolist(), f.h.real.tolist(), f.h.imag.tolist()))]
    return _done([], rows, frf_truth(f, digits=12))


@round14("labber_two_step_values_blocks.txt",
         "Labber (Log Browser text export of a log with two step values, one block each)",
         "'# Step: Drive amplitude = 0.1 V' per block, 'VNA - Frequency [Hz]\\tVNA - "
         "S21 [dB]\\tVNA - S21 phase [deg]' repeated, blank line between blocks")
def r14_labber_blocks(rng):
    """Labber's Log Browser exporting a log stepped over a second channel (the drive
    amplitude) as text (reconstructed from the Labber manual: the outer step value as a
    comment above each trace, each trace with its own names row).  The blocks have the
    same columns and the frequency starts again in each: the first is the truth."""
    fs = [frf(rng, 100, 1e3, 100e3) for _ in range(2)]
    head = ["# Labber Log Browser export", "# Log: zstage_tf_2026-12-24.hdf5"]
    rows = []
    for amp, f in zip(("0.1", "0.2"), fs):
        rows += [f"# Step: Drive amplitude = {amp} V",
                 "VNA - Frequency [Hz]\tVNA - S21 [dB]\tVNA - S21 phase [deg]"]
        rows += table([f.freq, *_db(f.h)], fmt=lambda x: e(x, 9))
        rows.append("")
    return _done(head, rows[:-1], frf_truth(fs[0], digits=8))


@round14("jpk_nanowizard_cantilever_tune_legend.txt",
         "Bruker JPK NanoWizard (Cantilever tune 'Save as text', legend lines)",
         "'# columns: frequency amplitude phase' and '# units: Hz V deg' lines, bare "
         "space-separated data")
def r14_jpk_tune(rng):
    """The NanoWizard cantilever tune saved as text from the SPM software (reconstructed:
    JPK text exports put the column names and units on '# columns:' / '# units:' legend
    lines rather than a names row, as its force exports' '# fancyNames:'/'# units:' do).
    Amplitude (V per V of drive) and phase in degrees."""
    f = frf(rng, 130, 5e3, 300e3)
    head = ["# JPK SPM Software 8.1.12 cantilever tune", "# drive-amplitude: 0.1",
            "# columns: frequency amplitude phase", "# units: Hz V deg"]
    rows = table([f.freq, np.abs(f.h), np.degrees(np.angle(f.h))],
                 fmt=lambda x: e(x, 9), sep=" ")
    return _done(head, rows, frf_truth(f, digits=8))


@round14("excel_cs_cz_bode_cp1250.csv",
         "Microsoft Excel (cs-CZ, cp1250 Bode table)",
         "'Frekvence (Hz);Zesílení (dB);Fáze (°)' in cp1250, ';' and decimal commas, "
         "space as thousands separator in the frequency")
def r14_excel_cs(rng):
    """A Bode table typed into Excel on a cs-CZ Windows and saved as CSV (reconstructed:
    the Czech locale's list separator ';', decimal ',' and, with the number format
    'with thousands separator', a no-break space grouping; the degree sign in cp1250
    is 0xB0)."""
    f = frf(rng, 110, 100.0, 80e3)

    def grouped(x):
        whole, frac = f"{x:.3f}".split(".")
        return f"{int(whole):,}".replace(",", "\u00a0") + "," + frac

    rows = ["Frekvence (Hz);Zesílení (dB);Fáze (°)"]
    rows += [";".join([grouped(a), g(b, 8).replace(".", ","),
                       g(c, 8).replace(".", ",")])
             for a, b, c in zip(f.freq, *_db(f.h))]
    truth = frf_truth(f, digits=7)
    truth["arrays"]["freq"] = (f.freq, 6e-4)
    return _done([], rows, truth, encoding="cp1250", newline="\r\n")


@round14("origin_ja_jp_label_rows_frf.csv",
         "OriginLab Origin 2023 (ja-JP, 'Export ASCII' with Japanese label rows)",
         "short names 'A,B,C', then the Long Name, Units and Comments rows: '周波数,"
         "振幅,位相' over 'Hz,,deg' over '掃引 1,Z ステージ,'; Shift-JIS")
def r14_origin_ja(rng):
    """Origin in Japanese exporting a worksheet as ASCII with the label rows included
    (reconstructed from Origin's 'Export ASCII' dialog: 'Include Column Labels' writes
    the short names, then Long Name, Units and Comments rows, whose row titles the
    Japanese UI shows as ロングネーム/単位/コメント; the file in the ANSI code page,
    Shift-JIS).  The amplitude is a ratio without a unit (empty units cell)."""
    f = frf(rng, 120, 200.0, 100e3)
    rows = ["A,B,C", "周波数,振幅,位相", "Hz,,deg", "掃引 1,Z ステージ,"]
    rows += table([f.freq, np.abs(f.h), np.degrees(np.angle(f.h))],
                  fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, frf_truth(f, digits=8), encoding="shift_jis", newline="\r\n")


@round14("python_csv_units_row_md5_footer_frf.csv",
         "lab Python (csv.writer with a units row and an md5 footer)",
         "'frequency,real,imag' then 'Hz,V/V,V/V', data, then '# end of data' and "
         "'# md5: ...' lines")
def r14_py_md5(rng):
    """A lab's Python acquisition writing the names row, a units row and, when the file
    is closed, a footer with the md5 of the data so that copies can be checked
    (reconstructed: csv.writer rows, hashlib's hexdigest in a '#' comment)."""
    import hashlib
    f = frf(rng, 120, 100.0, 100e3)
    rows = table([f.freq, f.h.real, f.h.imag], fmt=lambda x: e(x, 10), sep=",")
    foot = ["# end of data",
            "# md5: " + hashlib.md5("\n".join(rows).encode()).hexdigest()]
    return _done(["frequency,real,imag", "Hz,V/V,V/V"], rows + foot,
                 frf_truth(f, digits=9))


# ===================================================================== creep
def _commanded(c: Creep, per_volt=0.8e-6):
    """The same record with the command as a target position (m)."""
    return Creep(c.t, c.u * per_volt, c.y)


@round14("pipython_datarecorder_trigger_column.csv",
         "Physik Instrumente PIPython (datarecorder saved to CSV with a trigger column)",
         "'time [s],target [um],position [um],trigger' with 0/1 trigger marks at the "
         "step")
def r14_pipython_trigger(rng):
    """A PIPython script reading the data recorder after a step (its datarectools
    ``Datarecorder.read()`` returns header and columns) and saving them with the
    trigger line recorded beside (reconstructed: PI's record options include the
    trigger-in state; the script names the columns with units in brackets).  The
    trigger column is a marker, not a signal."""
    c = _commanded(creep(rng, 200, 1.0))
    trig = (np.abs(c.t - c.t[np.argmax(c.u > 0)]) < 1e-12).astype(int)
    rows = ["time [s],target [um],position [um],trigger"]
    rows += [f"{g(t, 9)},{g(u * 1e6, 9)},{g(y * 1e6, 9)},{m}"
             for t, u, y, m in zip(c.t, c.u, c.y, trig)]
    return _done([], rows, creep_truth(c, u_unit="m", digits=8))


@round14("excel_tr_tr_attocube_anc350_log_cp1254.csv",
         "Microsoft Excel (tr-TR re-save of an attocube ANC350 log, cp1254)",
         "'Zaman (s);Gerilim (V);Konum (µm)' in cp1254, ';' and decimal commas")
def r14_excel_tr(rng):
    """An attocube ANC350 log (Daisy's text export) opened and saved again by Excel on
    a tr-TR Windows (reconstructed: Turkish list separator ';' and decimal ',', ANSI
    code page 1254, headings translated by the user; 'µ' is 0xB5 in cp1254)."""
    c = creep(rng, 200, 2.0)
    rows = ["Zaman (s);Gerilim (V);Konum (µm)"]
    rows += [_dc([g(t, 8), g(u, 8), g(y * 1e6, 8)]) for t, u, y in zip(c.t, c.u, c.y)]
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="cp1254",
                 newline="\r\n")


@round14("madlib_nanodrive_log_crc_footer.txt",
         "Mad City Labs Nano-Drive (Python Madlib log with a CRC footer)",
         "'# ' header, 'Time(ms)\\tCommand(um)\\tSensor(um)', then 'END' and "
         "'CRC32: ...' lines")
def r14_mcl_crc(rng):
    """A Nano-Drive step response logged by a Python wrapper of MCL's Madlib
    (MCL_SingleWriteN / MCL_SingleReadN over time) with a CRC footer (reconstructed;
    times in ms, positions in um as Madlib returns them)."""
    c = _commanded(creep(rng, 200, 1.0), 0.5e-6)
    rows = table([c.t * 1e3, c.u * 1e6, c.y * 1e6], fmt=lambda x: g(x, 9))
    head = ["# Mad City Labs Nano-Drive 85, Z axis", "# serial 3312, calibration 200 um",
            "Time(ms)\tCommand(um)\tSensor(um)"]
    foot = ["END", f"CRC32: {_crc(rows)}"]
    return _done(head, rows + foot, creep_truth(c, u_unit="m", digits=8))


@round14("piezosystem_jena_ddrive_legend_units.txt",
         "piezosystem jena d-Drive (scope 'Save', units in a channel legend)",
         "'Channel 1: Voltage [V]', 'Channel 2: Position [µm]' legend lines, then "
         "'t\\tCH1\\tCH2' with t in s")
def r14_jena(rng):
    """The d-Drive software's scope saved to text (reconstructed: the channels are named
    in a legend with their units and the table names them only CH1/CH2, so the units
    must be carried from the legend to the columns)."""
    c = creep(rng, 200, 2.0)
    head = ["piezosystem jena d-Drive scope", "Channel 1: Voltage [V]",
            "Channel 2: Position [µm]", "Sample rate: 100 Hz", ""]
    rows = ["t\tCH1\tCH2"] + table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 8))
    return _done(head, rows, creep_truth(c, u_unit="V", digits=7), encoding="cp1252",
                 newline="\r\n")


@round14("wps_spreadsheets_zh_cn_creep_gbk.csv",
         "WPS Office Spreadsheets (zh-CN CSV in GBK)",
         "'时间 (s),电压 (V),位移 (nm)' in GBK, ',' separated")
def r14_wps_zh(rng):
    """A creep record saved as CSV by WPS Spreadsheets on a zh-CN Windows
    (reconstructed: WPS, like Excel, writes the ANSI code page, GBK, and Chinese
    headings with ASCII units; '时间' time, '电压' voltage, '位移' displacement)."""
    c = creep(rng, 200, 2.0)
    rows = ["时间 (s),电压 (V),位移 (nm)"] + table([c.t, c.u, c.y * 1e9],
                                                   fmt=lambda x: g(x, 8), sep=",")
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="gbk",
                 newline="\r\n")


@round14("pi_gcs_datarecorder_two_recordings.txt",
         "Physik Instrumente GCS data recorder (two recordings appended, one header each)",
         "'# TYPE = 1' ... '# END_HEADER' twice, each with '# NAME0 = Target Position of "
         "axis Z [um]'; the time restarts in the second")
def r14_pi_two(rng):
    """Two data-recorder readouts appended to one file by PIMikroMove's 'append'
    option (reconstructed from the GCS manual's data-recorder file header; here the
    names carry the axis unit, '[um]').  Same columns, the time starts again: the first
    recording is the truth."""
    cs = [_commanded(creep(rng, 150, 1.0), 1e-6) for _ in range(2)]
    rows = []
    for c in cs:
        dt = c.t[1] - c.t[0]
        rows += ["# TYPE = 1", "# SEPARATOR = 32", "# DIM = 3", f"# SAMPLE_TIME = {dt:.6f}",
                 f"# NDATA = {len(c.t)}", "# NAME0 = Time [s]",
                 "# NAME1 = Target Position of axis Z [um]",
                 "# NAME2 = Current Position of axis Z [um]", "# END_HEADER"]
        rows += table([c.t, c.u * 1e6, c.y * 1e6], fmt=lambda x: f"{x:.6f}", sep=" ")
    truth = creep_truth(cs[0], u_unit="m")
    _retol(truth, {"t": 6e-7, "u": 6e-13, "y": 6e-13})
    return _done([], rows, truth)


@round14("excel_ru_ru_creep_cyrillic_units.csv",
         "Microsoft Excel (ru-RU, cp1251, Cyrillic names and units)",
         "'Время, с;Напряжение, В;Смещение, мкм' in cp1251, ';' and decimal commas")
def r14_excel_ru(rng):
    """A creep record saved by Excel on a ru-RU Windows with Russian headings and units
    (reconstructed: ';' and ',' of the locale, cp1251; 'с' seconds, 'В' volts, 'мкм'
    micrometres, the 'name, unit' style of Russian tables)."""
    c = creep(rng, 200, 2.0)
    rows = ["Время, с;Напряжение, В;Смещение, мкм"]
    rows += [_dc([g(t, 8), g(u, 8), g(y * 1e6, 8)]) for t, u, y in zip(c.t, c.u, c.y)]
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="cp1251",
                 newline="\r\n")


# ===================================================================== thermal
@round14("nanosurf_c3000_thermal_tune_fit_beside.txt",
         "Nanosurf C3000 (thermal tuning chart 'Export > Text' with the fit beside)",
         "'Key : value unit' lines, 'Frequency\\tAmplitude\\tFit' over "
         "'Hz\\tm/sqrt(Hz)\\tm/sqrt(Hz)'")
def r14_c3000_thermal(rng):
    """The C3000 thermal tuning chart exported as text (reconstructed as the C3000
    chart export above: 'Name : value unit' properties, names row and units row; the
    thermal chart holds the measured ASD and the fitted SHO curve)."""
    th = thermal(rng)
    asd = np.sqrt(th.psd_m)
    fit = _smooth_asd(th)
    head = ["Nanosurf C3000 Chart Export", "Chart : Thermal Tuning",
            f"Spring constant : {g(th.k, 7)} N/m",
            f"Deflection sensitivity : {g(th.invols * 1e9, 7)} nm/V",
            f"Temperature : {g(th.temperature, 7)} K", "",
            "Frequency\tAmplitude\tFit", "Hz\tm/sqrt(Hz)\tm/sqrt(Hz)"]
    rows = table([th.freq, asd, fit], fmt=lambda x: e(x, 8))
    truth = thermal_truth(th, unit="m^2/Hz", digits=7)
    truth["constants_rtol"] = 2e-6
    return _done(head, rows, truth, encoding="cp1252", newline="\r\n")


@round14("asylum_thermal_itx_fit_wave.itx",
         "Asylum Research AR (thermal 'Save as Igor Text' with the fit wave)",
         "'WAVES/D ThermalFrequency, ThermalPSD, ThermalFit', units on SetScale lines, "
         "a note with SpringConstant, InvOLS and Temperature")
def r14_asylum_itx_fit(rng):
    """Asylum's thermal panel saved as Igor Text (Igor manual: 'IGOR', 'WAVES',
    'BEGIN'/'END', 'X SetScale d 0,0,\"unit\", wave' and 'X Note'; the AR thermal
    waves are an ASD in m/√Hz and a fit wave beside).  Reconstructed."""
    th = thermal(rng)
    asd = np.sqrt(th.psd_m)
    fit = _smooth_asd(th)
    rows = ["IGOR", "WAVES/D\tThermalFrequency\tThermalPSD\tThermalFit", "BEGIN"]
    rows += table([th.freq, asd, fit], fmt=lambda x: e(x, 9))
    rows += ["END", 'X SetScale d 0,0,"Hz", ThermalFrequency',
             'X SetScale d 0,0,"m/\u221aHz", ThermalPSD',
             'X SetScale d 0,0,"m/\u221aHz", ThermalFit',
             f'X Note ThermalPSD, "SpringConstant: {g(th.k, 9)}\\rInvOLS: {g(th.invols, 9)}'
             f'\\rTemperature: {g(th.temperature, 9)}"']
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=8))


@round14("python_ja_jp_psd_columns.csv",
         "lab Python (ja-JP column names, utf-8, bracket units)",
         "'周波数 [Hz],パワースペクトル密度 [V^2/Hz]' then data")
def r14_py_ja(rng):
    """A Japanese group's script saving a thermal PSD (scipy.signal.welch of the
    photodiode signal) with ``np.savetxt(..., delimiter=',', header=..., comments='',
    encoding='utf-8')`` and Japanese names: '周波数' frequency, 'パワースペクトル密度'
    power spectral density; units in brackets."""
    th = thermal(rng)
    rows = ["周波数 [Hz],パワースペクトル密度 [V^2/Hz]"]
    rows += table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: e(x, 18), sep=",")
    return _done([], rows, thermal_truth(th, unit="V^2/Hz", digits=12, k=False,
                                         invols=False, temperature=False))


@round14("excel_pl_pl_thermal_pm2_khz_cp1250.csv",
         "Microsoft Excel (pl-PL thermal PSD in pm^2/Hz over kHz, cp1250)",
         "'Częstotliwość (kHz);Gęstość widmowa (pm^2/Hz)', ';' and decimal commas")
def r14_excel_pl_thermal(rng):
    """A thermal PSD saved by Excel on a pl-PL Windows (reconstructed: ';' and ',',
    cp1250, which has no '²', so the user typed 'pm^2/Hz'; a lab that plots over kHz)."""
    th = thermal(rng)
    rows = ["Częstotliwość (kHz);Gęstość widmowa (pm^2/Hz)"]
    rows += [_dc([g(f / 1e3, 9), g(p * 1e24, 8)]) for f, p in zip(th.freq, th.psd_m)]
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=7, k=False,
                                         invols=False, temperature=False),
                 encoding="cp1250", newline="\r\n")


@round14("ntmdt_nova_px_thermal_ru_cyrillic.txt",
         "NT-MDT Nova Px (ru-RU interface, thermal noise 'Export > ASCII')",
         "'Частота, кГц\\tСПМ, нм^2/Гц' with 'Жёсткость: 0,1 Н/м' header lines, cp1251, "
         "decimal comma")
def r14_ntmdt_thermal_ru(rng):
    """Nova Px's thermal noise (cantilever calibration) in its Russian interface
    exported as ASCII (reconstructed: 'Name, unit' channels translated, 'кГц' kHz,
    'нм^2/Гц' nm^2/Hz, as cp1251 has no '²'; the calibration values as 'Name: value
    unit' lines with Cyrillic
    units, 'Н/м' N/m, 'нм/В' nm/V, 'К' K)."""
    th = thermal(rng)
    head = [f"Жёсткость: {g(th.k, 7)} Н/м".replace(".", ","),
            f"Чувствительность: {g(th.invols * 1e9, 7)} нм/В".replace(".", ","),
            f"Температура: {g(th.temperature, 7)} К".replace(".", ","), ""]
    rows = ["Частота, кГц\tСПМ, нм^2/Гц"]
    rows += [_dc([g(f / 1e3, 9), g(p * 1e18, 8)], "\t") for f, p in zip(th.freq, th.psd_m)]
    truth = thermal_truth(th, unit="m^2/Hz", digits=7)
    truth["constants_rtol"] = 2e-6
    return _done(head, rows, truth, encoding="cp1251", newline="\r\n")


@round14("excel_tr_tr_thermal_v2_hz_cp1254.csv",
         "Microsoft Excel (tr-TR thermal PSD, cp1254, descending frequency)",
         "'Frekans (Hz);Güç spektral yoğunluğu (V²/Hz)', ';' and decimal commas, rows "
         "from high to low frequency")
def r14_excel_tr_thermal(rng):
    """A PSD sorted from high to low frequency in Excel on a tr-TR Windows and saved as
    CSV (reconstructed: ';' and ',' of the locale, cp1254 'ğ', 'ş', 'ı'; '²' 0xB2).
    The truth is the spectrum in ascending frequency: docs/io.md reads a descending
    record reversed, with a warning."""
    th = thermal(rng)
    back = slice(None, None, -1)
    th_d = type(th)(th.freq[back], th.psd_m[back], th.k, th.invols, th.temperature)
    rows = ["Frekans (Hz);Güç spektral yoğunluğu (V²/Hz)"]
    rows += [_dc([g(f, 9), g(p / th.invols ** 2, 8)]) for f, p in zip(th_d.freq, th_d.psd_m)]
    return _done([], rows, thermal_truth(th, unit="V^2/Hz", digits=7, k=False,
                                         invols=False, temperature=False),
                 encoding="cp1254", newline="\r\n")


@round14("nanoscope_analysis3_thermal_two_spectra_blocks.txt",
         "Bruker NanoScope Analysis 3 (thermal tune export of two captures, one block each)",
         "calibration lines on top, 'Capture 1' / 'Capture 2' titles, each with "
         "'Frequency (Hz)\\tPSD (V^2/Hz)'; the frequency restarts in the second")
def r14_nanoscope_thermal_blocks(rng):
    """NanoScope Analysis 3 exporting the thermal captures of a calibration (two, the
    second after re-centring the laser) to one text file (reconstructed: a title line
    per capture with its own names row).  Same columns, frequency starting again: the
    first capture is the truth."""
    ths = [thermal(rng, 150) for _ in range(2)]
    th = ths[0]
    head = ["NanoScope Analysis 3.00R1 Thermal Tune", f"Spring Constant: {g(th.k, 7)} N/m",
            f"Deflection Sens.: {g(th.invols * 1e9, 7)} nm/V",
            f"Temperature: {g(th.temperature - 273.15, 7)} °C", ""]
    rows = []
    for i, t in enumerate(ths):
        rows += [f"Capture {i + 1}", "Frequency (Hz)\tPSD (V^2/Hz)"]
        rows += table([t.freq, t.psd_m / th.invols ** 2], fmt=lambda x: e(x, 8))
        rows.append("")
    truth = thermal_truth(th, unit="V^2/Hz", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows[:-1], truth, newline="\r\n")


# ===================================================================== writing
make_round14 = round_maker(14, ROUND14, OUT)


if __name__ == "__main__":
    run_round(make_round14, OUT)
