"""The header finder: which lines of a text export name its columns, and how.

Two stages, both linear in the file:

1. **Whole-file layouts** whose header is not a row above the data
   (:func:`prepare`): LabVIEW ``.lvm`` (``***End_of_Header***`` blocks), Igor Text
   ``.itx`` (``WAVES``/``BEGIN``/``END`` and ``X SetScale`` lines after the data),
   Touchstone ``.sNp`` (``# Hz S MA R 50`` option line), afmformats' ``.tab`` (a JSON
   metadata block), NT-MDT Nova curve exports (:mod:`afmid.io.ntmdt`), and a sweeper
   export written one row per field (transposed).
   Each is recognised by its content (a signature line or the shape of its rows,
   never the file name alone; Nova's export has no header but its name) and rewritten
   into afmid's plain layout (``# key: value`` items, one ``# columns: name (unit)``
   line, data rows), line for line where the layout allows, so one table parser reads
   them all and errors name the file's lines.  What was picked is recorded.

2. **Header rows** above a data block (:func:`choose_header`): every plausible
   structure is a candidate (an explicit ``# columns:`` line; the text rows above
   the data as names, units and comments in any order, as Origin writes Long Name /
   Units / Comments; the last comment line split like the data, as numpy's
   ``savetxt`` writes ``# freq_kHz mag_dB phase_rad``; a names row after the data);
   each is scored by :func:`name_score` and the best one is used.

The score of a candidate is (its field count equals the data's, the number of its
fields that name a known quantity or unit, a fixed preference for the structure
nearest the data).  A candidate whose count differs from the data's is never used.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

from ..units import try_parse_unit

# ----------------------------------------------------------------- vocabulary
# Words that name a quantity in the exports afmid reads (any case); used only to score
# header candidates, not to map columns to roles (that is afmid.io.columns' job).
QUANTITY_WORDS = frozenset("""
z height ramp piezo sensor zsensor zsnsr extension distance separation position
deflection defl dfl vdeflection force load time t freq frequency f omega magnitude mag
amplitude amp gain r abs phase theta ph angle real re x imag im y psd asd power
spectral density noise command voltage input output drive displacement coherence
segment index current signal channel response excitation s11 s21 s12 s22 tip
measured indentation cantilever
""".split())

_TOKEN_SPLIT = re.compile(r"[\s_.()\[\]/:,;|-]+")


def fix_micro(unit: str) -> str:
    """'?m' -> 'um': a micro sign lost in a code-page conversion becomes '?'."""
    unit = unit.strip()
    if unit.startswith("?") and len(unit) > 1 and try_parse_unit("u" + unit[1:]) is not None:
        return "u" + unit[1:]
    return unit


def is_unit(text: str) -> bool:
    """True when ``text`` (brackets allowed) is a unit afmid knows."""
    t = text.strip()
    if t[:1] in "([" and t[-1:] in ")]":
        t = t[1:-1].strip()         # '(V/sqrt(Hz))' -> 'V/sqrt(Hz)'
    return bool(t) and try_parse_unit(fix_micro(t)) is not None


def name_score(name: str) -> int:
    """1 when a header field names a known quantity or carries a known unit, else 0."""
    # the first 16 tokens: a real name has a few, and a hostile one costs no more
    for token in _TOKEN_SPLIT.split(name[:256].strip().strip("'\""), maxsplit=16)[:16]:
        if token and (token.lower() in QUANTITY_WORDS or is_unit(token)):
            return 1
    return 0


def split_trailing_unit(name: str) -> tuple[str, str | None]:
    """'freq_kHz' -> ('freq', 'kHz'); 'Time_s' -> ('Time', 's'); else (name, None).

    Only a unit after the last '_' is taken (MATLAB ``writetable``, numpy headers);
    units elsewhere in a name are the column grammar's (afmid.io.columns).
    """
    head, sep, tail = name.rpartition("_")
    if sep and head.strip() and is_unit(tail) and name_score(head):
        return head.strip(), fix_micro(tail)
    return name, None


# ----------------------------------------------------------------- header rows
@dataclass
class HeaderChoice:
    """The header structure picked for one data block."""

    structure: str                      # e.g. 'header rows (names, units)'
    names: list[str]
    units: list[str] | None = None
    comments: list[str] | None = None
    used_lines: list[int] = field(default_factory=list)   # 1-based line numbers
    score: tuple = ()
    candidates: list[tuple[str, tuple]] = field(default_factory=list)

    def describe(self) -> str:
        return f"{self.structure} (score {self.score[1]}/{len(self.names)} fields named)"


def _units_row(fields) -> bool:
    """A units row: every non-blank cell a unit, at least one non-blank."""
    cells = [f for f in fields if f.strip()]
    return bool(cells) and all(is_unit(f) for f in cells)


def rows_candidate(rows: list[tuple[int, list[str]]], ncols: int,
                   is_text) -> HeaderChoice | None:
    """Names / units / comments from the text rows just above the data.

    ``rows`` are (line, fields), nearest the data last.  The nearest row of ``ncols``
    all-text fields is the names, unless it or one of the two rows above it is a
    units row (every non-blank cell a unit, '?m' for um): then, of the rows around the
    units row, the one naming most quantities is the names (the upper on a tie, as
    Origin writes Long Name, Units, Comments) and a row below the units is comments.
    Rows not used stay metadata.
    """
    stack = []
    for line, fields in reversed(rows):
        if len(fields) < ncols and _units_row(fields):
            fields = list(fields) + [""] * (ncols - len(fields))   # trailing blank units
        if len(fields) != ncols or len(stack) == 3 or not is_text(fields):
            break
        stack.append((line, fields))
    if not stack:
        return None
    stack.reverse()                                  # top to bottom
    u = next((k for k in range(len(stack) - 1, -1, -1) if _units_row(stack[k][1])), None)
    if u is None or len(stack) == 1:
        return HeaderChoice("header row", list(stack[-1][1]), used_lines=[stack[-1][0]])
    around = [k for k in (u - 1, u + 1) if 0 <= k < len(stack)]
    names = max(around, key=lambda k: (sum(map(name_score, stack[k][1])), -k))
    comments = u + 1 if names == u - 1 and u + 1 < len(stack) else None
    used = sorted({names, u} | ({comments} if comments is not None else set()))
    parts = "names, units" + (", comments" if comments is not None else "")
    return HeaderChoice(f"header rows ({parts})", list(stack[names][1]),
                        [fix_micro(c) for c in stack[u][1]],
                        list(stack[comments][1]) if comments is not None else None,
                        [stack[k][0] for k in used])


def choose_header(ncols: int, listed: HeaderChoice | None,
                  rows: HeaderChoice | None, comment: HeaderChoice | None,
                  after: HeaderChoice | None,
                  axes: HeaderChoice | None = None) -> HeaderChoice | None:
    """The best-scoring candidate of the ones given (None where a structure is absent).

    Score: (field count equals the data's, number of fields naming a quantity or a
    unit, preference).  Preference, for ties: an explicit ``# columns:`` line, the
    header rows, the comment line, key-value items naming the axes (WSxM's
    ``X axis text`` / ``X axis unit``), a names row after the data.
    """
    scored = []
    for pref, cand in enumerate((listed, rows, comment, axes, after)):
        if cand is None or len(cand.names) != ncols:
            continue
        named = sum(map(name_score, cand.names))
        if cand is listed:
            named = max(named, 1)       # the file said so explicitly
        cand.score = (True, named, -pref)
        scored.append(cand)
    if not scored:
        return None
    # free text (a comment line, a row after the data) is names only when it names at
    # least half the columns by a quantity or a unit
    scored = [c for c in scored if c is listed or c is rows or c is axes
              or 2 * c.score[1] >= ncols]
    if not scored:
        return None
    best = max(scored, key=lambda c: c.score)
    best.candidates = [(c.structure, c.score) for c in scored]
    return best


_AXIS_KEY = re.compile(r"^([xy])(?:axis)?(text|unit|units|label|name|title)$")


def axes_candidate(items, ncols: int) -> HeaderChoice | None:
    """Names and units of a two-column block from key-value items naming its axes:
    WSxM's ``X axis text: Z [nm]`` / ``X axis unit: nm`` and the like (``Y axis ...``
    for the second column).  ``items`` are (normalised key, value, line)."""
    if ncols != 2:
        return None
    found: dict[tuple[str, str], tuple[str, int]] = {}
    for key, value, line in items:
        match = _AXIS_KEY.match(key)
        if match and value.strip():
            kind = "unit" if match.group(2).startswith("unit") else "name"
            found.setdefault((match.group(1), kind), (value.strip(), line))
    if not any(k[1] == "name" for k in found):
        return None
    names, units, lines = [], [], []
    for axis in "xy":
        name, line = found.get((axis, "name"), (axis.upper(), 0))
        unit, uline = found.get((axis, "unit"), ("", 0))
        names.append(name)
        units.append(unit)
        lines += [n for n in (line, uline) if n]
    return HeaderChoice("key-value items naming the axes", names,
                        units if any(units) else None, used_lines=lines)


# ----------------------------------------------------------------- whole-file layouts
@dataclass
class Prepared:
    """A file rewritten into afmid's plain layout, and what was recognised."""

    text: str
    structure: str | None = None
    warnings: list[str] = field(default_factory=list)


def prepare(text: str, source) -> Prepared:
    """Recognise a whole-file layout by its content and rewrite it (see module doc).

    Only the first lines are looked at to recognise a layout, so a plain CSV costs
    a few microseconds here.
    """
    head = text[:4096].lstrip("\ufeff")
    first = head.lstrip().split("\n", 1)[0].strip()
    try:
        if first.upper() == "IGOR":
            return _itx(text)
        if first.startswith("LabVIEW Measurement"):
            return _lvm(text)
        if first.startswith("# afmformats") and "# BEGIN METADATA" in head:
            return _afmformats_tab(text)
        option = _touchstone_option(head)
        if option is not None:
            return _touchstone(text, option)
        from . import ntmdt

        nova = ntmdt.prepare(text, source) if first[:1] in "-+.0123456789" else None
        if nova is not None:
            return nova
        transposed = _transposed(text)
        if transposed is not None:
            return transposed
    except _NotThisLayout:
        pass
    return Prepared(text)


class _NotThisLayout(Exception):
    """A signature matched but the rest of the file is not that layout."""


def _lines(text: str) -> list[str]:
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    return text.split("\n")


def _columns_line(names, units) -> str:
    """One '# columns:' line, each unit in the name's brackets: one line, so that a
    rewritten file keeps its line numbers."""
    units = units or [""] * len(names)
    return "# columns: " + "\t".join(f"{n} ({u})" if u else n for n, u in zip(names, units))


# LabVIEW .lvm ------------------------------------------------------------------
# Layout from NI's "LabVIEW Measurement File (.lvm) specification" (ni.com,
# "Understanding the LVM file format"): a file header and one header per segment, each
# ending with a line '***End_of_Header***'; the segment header lists, per channel,
# Samples, Y_Unit_Label, X_Dimension, X0, Delta_X; then a headings line
# 'X_Value<TAB>name...<TAB>Comment' and the rows.
_LVM_UNITS = {"volts": "V", "volt": "V", "amps": "A", "amperes": "A", "meters": "m",
              "metres": "m", "newtons": "N", "seconds": "s", "time": "s", "hertz": "Hz",
              "frequency": "Hz", "deg": "deg", "degrees": "deg", "radians": "rad"}


def _lvm_unit(text: str) -> str:
    t = text.strip()
    unit = _LVM_UNITS.get(t.lower(), t)
    return unit if is_unit(unit) else ""


def _lvm(text: str) -> Prepared:
    """Every header line becomes one comment line (the line numbers stay the file's);
    the headings line becomes the '# columns:' line."""
    lines = _lines(text)
    ends = [i for i, ln in enumerate(lines[:2000]) if ln.strip().startswith("***End_of_Header")]
    if len(ends) < 2:
        raise _NotThisLayout
    out, channel = [], {}
    for i, ln in enumerate(lines[:ends[1] + 1]):
        fields = [f.strip() for f in ln.split("\t")]
        if not fields[0] or fields[0].startswith("***"):
            out.append("")
            continue
        if i > ends[0]:
            channel[fields[0]] = fields[1:]
        out.append(f"# {fields[0]}: {' '.join(f for f in fields[1:] if f)}".rstrip(": "))
    k = ends[1] + 1
    while k < len(lines) and not lines[k].strip():
        out.append("")
        k += 1
    if k == len(lines):
        raise _NotThisLayout
    headings = [f.strip() for f in lines[k].split("\t")]
    if headings and headings[-1].lower() == "comment":
        headings = headings[:-1]
    y_units = [_lvm_unit(u) for u in channel.get("Y_Unit_Label", [])]
    x_dim = (channel.get("X_Dimension") or ["Time"])[0]
    names, units, c = [], [], 0
    for h in headings:
        if h.lower().startswith("x_value"):
            names.append(x_dim or "X_Value")
            units.append(_lvm_unit(x_dim) if x_dim else "")
        else:
            names.append(h)
            units.append(y_units[c] if c < len(y_units) else "")
            c += 1
    out.append(_columns_line(names, units))
    return Prepared("\n".join(out + lines[k + 1:]), "LabVIEW .lvm (segment header)")


# Igor Text .itx ----------------------------------------------------------------
# Layout from Igor Pro's manual ("Igor Text File Format", II-9): 'IGOR' first, then
# 'WAVES[/flags] name1 name2', 'BEGIN', rows, 'END', and command lines 'X cmd; cmd'
# after the data such as 'X SetScale/P x 0,0.001,"s", name' (x start, step, unit)
# and 'X SetScale d 0,0,"V", name' (data unit).
_SETSCALE = re.compile(r"SetScale(?:/[PI])?\s+([xyztd])\s+([^,;]*),([^,;]*),\s*\"([^\"]*)\"\s*,"
                       r"\s*'?([^';,\s]+)")
_MAX_COMMAND = 512
_WAVES = re.compile(r"WAVES(?:/\S*)?\s+(.*)$", re.IGNORECASE)


def _itx(text: str) -> Prepared:
    lines = _lines(text)
    x_scale: dict[str, tuple[float, float, str]] = {}
    d_unit: dict[str, str] = {}
    for ln in lines:
        if ln.startswith("X "):
            # one command at a time, each cut short: a search per command is bounded,
            # so a hostile long line costs linear time
            for axis, start, step, unit, wave in (
                    m.groups() for m in map(_SETSCALE.search, (c[:_MAX_COMMAND] for c in
                                                               ln[2:].split(";"))) if m):
                if axis == "d":
                    d_unit[wave] = unit
                elif axis == "x":
                    try:
                        x_scale[wave] = (float(start), float(step), unit)
                    except ValueError:
                        pass
    out, warnings, names, inside, row = [""], [], [], False, 0    # '' for 'IGOR'
    x_column = None
    for ln in lines[1:]:
        s = ln.strip()
        waves = _WAVES.match(s)
        if waves:
            names = [n.strip("'\"") for n in waves.group(1).split()]
            x_column = _itx_x_axis(names, x_scale, d_unit)
            units = [d_unit.get(n, "") for n in names]
            cols = names
            if x_column is not None:
                cols = [x_column[0]] + names
                units = [x_column[3]] + units
            out.append(_columns_line(cols, [u if is_unit(u) else "" for u in units]))
            continue
        if s == "BEGIN":
            inside, row = True, 0
            out.append("")
            continue
        if s == "END":
            inside = False
            out.append("")
            continue
        if inside:
            if x_column is not None:
                out.append(f"{x_column[1] + row * x_column[2]!r}\t{s}")
                row += 1
            else:
                out.append(s)
            continue
        if s.startswith("X "):
            out.append("# " + s)      # kept as a header item, never data
        else:
            out.append(ln)
    if not names:
        raise _NotThisLayout
    structure = "Igor Text .itx (WAVES names, SetScale units after the data"
    structure += ", x axis from SetScale/P)" if x_column is not None else ")"
    return Prepared("\n".join(out), structure, warnings)


def _itx_x_axis(names, x_scale, d_unit):
    """(name, start, step, unit) of the x axis a SetScale/P line gives the waves, when
    no wave is already that axis (a time or frequency wave) and the unit is a time or
    a frequency; else None."""
    scales = [x_scale[n] for n in names if n in x_scale]
    if not scales or len(set(scales)) != 1:
        return None
    start, step, unit = scales[0]
    parsed = try_parse_unit(unit) if unit else None
    if parsed is None or parsed.quantity not in ("time", "frequency"):
        return None
    if any(try_parse_unit(d_unit.get(n, "") or "-") is not None
           and try_parse_unit(d_unit[n]).quantity == parsed.quantity for n in names
           if d_unit.get(n)):
        return None
    return ("time" if parsed.quantity == "time" else "frequency", start, step, unit)


# Touchstone .sNp ----------------------------------------------------------------
# Layout from the Touchstone File Format Specification v1.1 (IBIS Open Forum): '!'
# comments; one option line '# <freq unit> <parameter> <format> R <ohms>' (defaults
# GHz S MA R 50); rows 'f a1 b1' (1-port) or 'f S11 S21 S12 S22' as pairs (2-port).
_TS_FREQ = {"hz": "Hz", "khz": "kHz", "mhz": "MHz", "ghz": "GHz"}
_TS_FORMAT = {"ma": ("magnitude", "", "phase", "deg"), "db": ("magnitude", "dB", "phase", "deg"),
              "ri": ("real", "", "imag", "")}
_TS_PARAMETERS = {"s", "y", "z", "h", "g"}


def _touchstone_option(head: str) -> tuple[str, str, str] | None:
    """(freq unit, parameter, format) of a Touchstone option line, else None."""
    for ln in _lines(head)[:200]:
        s = ln.strip()
        if not s or s.startswith(("!", "[")):   # comments; Touchstone 2.0 keywords
            continue
        if not s.startswith("#"):
            return None
        tokens = s[1:].split()
        words = {t.lower() for t in tokens}
        if not tokens or not words <= (set(_TS_FREQ) | _TS_PARAMETERS | set(_TS_FORMAT)
                                        | {"r"} | {t.lower() for t in tokens
                                                   if _is_number(t)}):
            return None
        freq = next((_TS_FREQ[w] for w in map(str.lower, tokens) if w in _TS_FREQ), "GHz")
        param = next((w.upper() for w in map(str.lower, tokens) if w in _TS_PARAMETERS), "S")
        fmt = next((w for w in map(str.lower, tokens) if w in _TS_FORMAT), "ma")
        return freq, param, fmt
    return None


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _touchstone(text: str, option) -> Prepared:
    freq_unit, param, fmt = option
    lines = _lines(text)
    width = next((len(ln.split("!")[0].split()) for ln in lines
                  if ln.strip() and ln.strip()[0] not in "!#["), 0)
    ports = {3: 1, 9: 2}.get(width)
    if ports is None:
        raise _NotThisLayout        # 3+ ports wrap rows: not read here
    a, a_unit, b, b_unit = _TS_FORMAT[fmt]
    # a 2-port's pairs in file order: 11, 21, 12, 22 (Touchstone 1.x and 2.0's default
    # '[Two-Port Data Order] 21_12'), or 11, 12, 21, 22 under '12_21'; S21 (the
    # transfer) is the response
    order_12_21 = any(ln.strip().lower().startswith("[two-port data order]")
                      and "12_21" in ln for ln in lines[:200])
    pairs = [f"{param}11"] if ports == 1 else (
        [f"{param}11", f"{param}12", f"{param}21", f"{param}22"] if order_12_21 else
        [f"{param}11", f"{param}21", f"{param}12", f"{param}22"])
    picked = f"{param}21" if ports == 2 else f"{param}11"
    keep = (0, 1 + 2 * pairs.index(picked), 2 + 2 * pairs.index(picked))
    warnings = []
    if ports == 2:
        warnings.append(f"Touchstone 2-port: {picked} read as the response; "
                        f"{', '.join(p for p in pairs if p != picked)} not read")
    body = []
    for ln in lines:
        s = ln.split("!")[0].strip()
        if ln.strip().startswith(("!", "[")):
            body.append("! " + ln.strip())     # 2.0 keywords kept as comments
        elif s.startswith("#"):
            body.append(_columns_line(["frequency", a, b], [freq_unit, a_unit, b_unit]))
        elif s and ports == 2:
            fields = s.split()
            body.append("\t".join(fields[k] for k in keep) if len(fields) == 9 else s)
        else:
            body.append(s)
    return Prepared("\n".join(body), f"Touchstone {ports}-port option line "
                    f"({freq_unit}, {param}, {fmt.upper()}; {picked} read)", warnings)


# afmformats .tab -----------------------------------------------------------------
# Layout from afmformats (MIT), afm_data.AFMData._export_tab and formats/fmt_tab.py:
# '# afmformats <version>', '# BEGIN METADATA', the metadata as '# '-prefixed JSON,
# '# END METADATA', then '# ' + tab-joined column names and tab-separated rows, all
# in SI (afm_data.column_units: force N, heights and tip position m, time s).
_AFMFORMATS_UNITS = {"force": "N", "height (measured)": "m", "height (piezo)": "m",
                     "time": "s", "tip position": "m", "index": "", "segment": ""}
_AFMFORMATS_META_UNITS = {"spring constant": "N/m", "sensitivity": "m/V",
                          "position x": "m", "position y": "m", "rate approach": "Hz",
                          "rate retract": "Hz", "speed approach": "m/s",
                          "speed retract": "m/s", "duration": "s"}


def _afmformats_tab(text: str) -> Prepared:
    """The JSON block becomes one '# key: value unit' line per item, padded with empty
    comment lines to its length (the line numbers stay the file's)."""
    lines = _lines(text)
    try:
        begin = next(i for i, ln in enumerate(lines) if ln.startswith("# BEGIN METADATA"))
        end = next(i for i, ln in enumerate(lines) if ln.startswith("# END METADATA"))
        meta = json.loads("\n".join(ln[1:].strip() for ln in lines[begin + 1:end]))
    except (StopIteration, ValueError):
        raise _NotThisLayout from None
    items = [f"# {key}: {value} {_AFMFORMATS_META_UNITS.get(key, '')}".rstrip()
             for key, value in (meta.items() if isinstance(meta, dict) else ())]
    if len(items) > end - begin + 1:
        raise _NotThisLayout
    out = lines[:begin] + items + ["#"] * (end - begin + 1 - len(items))
    k, header = end + 1, None
    while k < len(lines) and (not lines[k].strip() or lines[k].startswith("#")):
        if lines[k].strip("# \t"):
            header = k
        k += 1
    if header is None:
        raise _NotThisLayout
    names = [n.strip() for n in lines[header].lstrip("#").strip().split("\t")]
    out += lines[end + 1:header] + [_columns_line(
        names, [_AFMFORMATS_UNITS.get(n, "") for n in names])] + lines[header + 1:]
    return Prepared("\n".join(out), "afmformats .tab (JSON metadata, '#' column line, "
                    "SI units)")


# transposed sweeper exports ------------------------------------------------------
_MIN_SWEEP_POINTS = 5


def _transposed(text: str) -> Prepared | None:
    """A file written one row per field ('name, v1, v2, ...'), detected by shape: at
    least two rows led by a name with the same number of numbers after it, more
    numbers than rows, and no row led by a number.  Rewritten with one column each."""
    pos = -1
    for _ in range(200):            # a transposed export has a handful of rows: a long
        pos = text.find("\n", pos + 1)   # file is ruled out without splitting it
        if pos < 0:
            break
    else:
        return None
    lines = _lines(text)
    rows, other = [], []
    for ln in lines:
        s = ln.strip()
        if not s:
            continue
        if s[0] in "#%!" or s.startswith("//"):
            other.append(ln)
            continue
        sep = "\t" if "\t" in s else ";" if ";" in s else "," if "," in s else None
        fields = [f.strip() for f in (s.split(sep) if sep else s.split())]
        while fields and not fields[-1]:
            fields.pop()
        if not fields:
            other.append(ln)
            continue
        if _is_number(fields[0]):
            return None
        numbers = sum(_is_number(f) for f in fields[1:])
        if numbers == len(fields) - 1 and numbers >= _MIN_SWEEP_POINTS:
            rows.append(fields)
        else:
            other.append(ln)
    if len(rows) < 2 or len({len(r) for r in rows}) != 1 or len(rows[0]) - 1 <= len(rows):
        return None
    names = [r[0] for r in rows]
    body = ["\t".join(values) for values in zip(*(r[1:] for r in rows))]
    return Prepared("\n".join(other + [_columns_line(names, None)] + body),
                    f"transposed (one row per field: {len(rows)} rows of "
                    f"{len(rows[0]) - 1} values)")
