"""The results CSV of :func:`afmid.force.fit_many`: appended as rows finish, read back.

:class:`ResultsSink` appends each task's rows in one write (a parent killed mid-write
leaves at most a partial last record) and rewrites the file atomically when a new
column appears; :func:`read_previous` reads a file back for ``resume``, dropping a
partial last record and keeping names and texts as written; :func:`results_table`
orders the rows into the DataFrame fit_many returns.
"""

from __future__ import annotations

import csv
import io
import math
import os
import time
from pathlib import Path

from ..errors import DataError

__all__ = ["ResultsSink", "read_previous", "results_table", "TEXT_COLUMNS"]

_FSYNC_INTERVAL = 1.0     # s between fsyncs of the results file (every chunk is written whole)
_PARTIAL_LIMIT = 1 << 20  # bytes: a partial last record longer than this is not one
# the columns read back as text, whatever they look like (names such as 0001 or NA)
TEXT_COLUMNS = ("file", "warnings", "error", "error_kind", "tilt_correction")
_BOOLS = {"True": True, "False": False}    # a column of these cells is read back as bools


class ResultsSink:
    """Rows appended to a results CSV as tasks finish; every row also kept in memory.

    Each task's rows go in one write (a parent killed mid-write leaves at most a
    partial last record, which resume drops); a new column rewrites the file
    atomically.

    Parameters
    ----------
    path : str or Path or None
        The CSV (None: rows in memory only).
    header : list of str
        Its columns so far (an existing file's, on resume).
    rows : list of dict
        Every row already in the file; :meth:`write` appends to this list.
    rewrite : bool, optional
        Write the file anew from ``rows`` first (resume dropped rows from it).

    Raises
    ------
    DataError
        When the file cannot be opened or written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "rows.csv"
    >>> sink = ResultsSink(path, [], [])
    >>> sink.write([{"file": "a", "curve": 0, "E_star": 1e6}])
    >>> sink.close()
    >>> read_previous(path)[1]
    [{'file': 'a', 'curve': 0, 'E_star': 1000000.0}]
    """

    def __init__(self, path, header, rows, *, rewrite=False):
        self.path = Path(path) if path is not None else None
        self.header = list(header)
        self.rows = rows            # every row in the file (previous ones included)
        self.fd = None
        self.last_sync = time.monotonic()
        if self.path is None:
            return
        if rewrite:
            self._rewrite()
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
        except OSError as exc:
            raise self._error(exc) from None

    def write(self, rows):
        """Append ``rows`` (a task's rows: written whole, in one piece).

        A row with a column the file does not have yet rewrites it with that column.

        Parameters
        ----------
        rows : list of dict

        Returns
        -------
        None

        Raises
        ------
        DataError
            When the file cannot be written.

        Examples
        --------
        >>> sink = ResultsSink(None, [], [])
        >>> sink.write([{"file": "a", "curve": 0}])
        >>> len(sink.rows)
        1
        """
        self.rows += rows
        if self.path is None:
            return
        new = list(dict.fromkeys(k for row in rows for k in row if k not in self.header))
        if new or not self.header:
            self.header += new
            self._rewrite()
            return
        try:
            view = memoryview(_csv_text(self.header, rows).encode("utf-8"))
            while view:                     # os.write may take only part of it
                view = view[os.write(self.fd, view):]
            if time.monotonic() - self.last_sync > _FSYNC_INTERVAL:
                os.fsync(self.fd)
                self.last_sync = time.monotonic()
        except OSError as exc:
            raise self._error(exc) from None

    def rewrite(self, rows):
        """Write the file anew with ``rows``: every row, changed or with new columns.

        Parameters
        ----------
        rows : list of dict
            Every row of the file (they replace :attr:`rows`).

        Returns
        -------
        None

        Raises
        ------
        DataError
            When the file cannot be written.

        Examples
        --------
        >>> sink = ResultsSink(None, [], [{"file": "a", "curve": 0}])
        >>> sink.rewrite([{"file": "a", "curve": 0, "tilt_outlier": False}])
        >>> sink.rows[0]["tilt_outlier"]
        False
        """
        self.rows = list(rows)
        if self.path is None:
            return
        self.header += list(dict.fromkeys(k for row in self.rows for k in row
                                          if k not in self.header))
        self._rewrite()

    def _rewrite(self):
        from ..export import atomic_write_text

        self._close_fd()
        text = _csv_text(self.header, self.rows, with_header=True) if self.header else ""
        atomic_write_text(self.path, text)
        try:
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise self._error(exc) from None

    def _error(self, exc):
        return DataError(f"cannot write the results: {exc.strerror or exc}", source=self.path)

    def _close_fd(self):
        if self.fd is not None:
            fd, self.fd = self.fd, None
            try:
                os.fsync(fd)
            finally:
                os.close(fd)

    def close(self):
        """Sync and close the file (the rows stay in :attr:`rows`).

        Returns
        -------
        None

        Examples
        --------
        >>> ResultsSink(None, [], []).close()
        """
        self._close_fd()


def _csv_text(header, rows, *, with_header=False) -> str:
    from ..export import neutral_cell     # file names and errors must not run as formulas

    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, header, restval="", lineterminator="\r\n")
    if with_header:
        writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if v is None or (isinstance(v, float) and math.isnan(v))
                         else neutral_cell(v) for k, v in row.items()})
    return buffer.getvalue()


def read_previous(path):
    """(header, rows, whether rows were dropped) of an existing results file.

    A partial last record (a parent killed mid-write) is dropped, to be fitted again;
    names and texts are read back as written (``0001``, ``NA``, ``1e3`` stay text),
    every other column as numbers (or bools) where all its cells are one, None for an
    empty cell.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    (list of str, list of dict, bool)

    Raises
    ------
    DataError
        Naming the file (and line) when it cannot be read or is not a results file
        fit_many wrote.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "rows.csv"
    >>> sink = ResultsSink(path, [], [])
    >>> sink.write([{"file": "0001", "curve": 3}])
    >>> sink.close()
    >>> with open(path, "a") as fh:          # a record cut mid-write
    ...     _ = fh.write("0002,")
    >>> read_previous(path)
    (['file', 'curve'], [{'file': '0001', 'curve': 3}], True)
    """
    try:
        with open(path, encoding="utf-8", newline="") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"cannot read the results to resume: {exc}", source=path) from None
    complete = _complete_records(text)
    if len(text) - len(complete) > _PARTIAL_LIMIT:
        raise DataError("a quoted field is never closed from here on: not a results file "
                        "fit_many wrote (or edited since); pass another results_path",
                        source=path, line=complete.count("\n") + 1)
    reader = csv.reader(io.StringIO(complete, newline=""))
    try:
        records = list(reader)
    except csv.Error as exc:
        raise DataError(f"not a results file fit_many wrote: {exc}", source=path,
                        line=reader.line_num) from None
    if not records:
        return [], [], len(complete) != len(text)
    header, body = records[0], records[1:]
    for number, record in enumerate(body, start=2):
        if len(record) != len(header):
            raise DataError(f"a record has {len(record)} fields, the header {len(header)}: "
                            "not a results file fit_many wrote (or edited since); pass "
                            "another results_path", source=path, line=number)
    return header, _typed_rows(header, body), len(complete) != len(text)


def _complete_records(text) -> str:
    """``text`` up to the end of its last complete record: one ended by a newline outside
    quotes (a record cut mid-write may end inside a quoted field that holds a newline)."""
    end, quotes = len(text), text.count('"')     # quotes: those in text[:end]
    while end:
        if quotes % 2 == 0 and text.endswith("\n", 0, end):
            return text[:end]
        start = text.rfind("\n", 0, end - 1) + 1
        quotes -= text.count('"', start, end)    # one pass over the text in all
        end = start
    return ""


def _typed_rows(header, body) -> list:
    """Rows of dicts: the text columns as written, every other column as bools, else
    ints, else floats where every non-empty cell is one (None for an empty cell), else
    as text."""
    from ..export import restore_cell

    columns = []
    for i, name in enumerate(header):
        values = [restore_cell(record[i]) for record in body]
        if name in TEXT_COLUMNS:
            columns.append(values)
            continue
        present = set(values) - {""}
        for convert in (_BOOLS.__getitem__, int, float):
            try:
                converted = {value: convert(value) for value in present}
            except (ValueError, KeyError):
                continue
            columns.append([converted.get(value) for value in values])
            break
        else:
            columns.append([value if value != "" else None for value in values])
    return [dict(zip(header, values)) for values in zip(*columns)]


def results_table(rows, order):
    """The DataFrame of every row, ordered by input then curve index.

    Parameters
    ----------
    rows : list of dict
    order : dict
        {file: input position}.

    Returns
    -------
    pandas.DataFrame
        ``curve`` as a nullable integer; the text columns as strings.

    Examples
    --------
    >>> rows = [{"file": "b", "curve": 1}, {"file": "a", "curve": 0}]
    >>> list(results_table(rows, {"a": 0, "b": 1})["file"])
    ['a', 'b']
    """
    import pandas as pd

    # rows in input order before the frame is built, so that its columns (first
    # appearance) do not depend on which worker finished first
    rows = sorted(rows, key=lambda row: (order.get(row["file"], len(order)),
                                         -1 if row.get("curve") is None else row["curve"]))
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    table["curve"] = table["curve"].astype("Int64")
    table["_order"] = table["file"].map(order).fillna(len(order))
    table = table.sort_values(["_order", "curve"], kind="stable", na_position="first")
    table = table.drop(columns="_order").reset_index(drop=True)
    for key in TEXT_COLUMNS[1:]:
        if key in table:
            table[key] = table[key].fillna("").astype(str)
    return table
