"""HDF5's text form, DDL, as ``h5dump`` prints a file.

Layout from The HDF Group's "DDL in BNF for HDF5" and the ``h5dump`` manual: a line
``HDF5 "NAME" {``, then nested ``GROUP "name" {``, ``DATASET "name" {`` and
``ATTRIBUTE "name" {`` blocks, each closed by ``}``; in a dataset or attribute a
``DATATYPE``, a ``DATASPACE`` (``SIMPLE { ( 200 ) / ( 200 ) }`` for 200 values,
``SCALAR`` for one) and ``DATA {`` with the values as comma lists after their first
index (``(0): 0, 0.01, ...``, ``(21): ...``).  Written so for h5py's, MATLAB's,
PyTables' and any HDF5 library's files alike.

The rule (as :mod:`afmid.io.cdltext`'s for netCDF): the one-dimensional datasets of
one length (the length most of them share, the longer on a tie) are the columns, in
the file's order, each named by its dataset and its unit from its ``units`` (or
``unit``) attribute; the scalar attributes of groups and the scalar datasets are header
items.  Datasets of other lengths or of two dimensions, and compound ones, are listed
in a warning, never read as columns.
"""

from __future__ import annotations

import re

from .rewrite import NotThisLayout, Prepared, is_number

__all__ = ["is_h5dump", "rewrite_h5dump"]

_HEAD = re.compile(r'HDF5\s+"[^"]*"\s*\{\s*$')
_OPEN = re.compile(r'^\s*(GROUP|DATASET|ATTRIBUTE)\s+"([^"]*)"\s*\{\s*$')
_SPACE = re.compile(r"^\s*DATASPACE\s+(SCALAR|NULL|SIMPLE\s*\{\s*\(([^)]*)\))")
_VALUES = re.compile(r"^\s*\([\d,\s]+\):\s*(.*)$")
_UNIT_KEYS = ("units", "unit", "Units", "Unit", "UNITS")


def is_h5dump(first: str) -> bool:
    """The first line of an ``h5dump`` text, ``HDF5 "NAME" {``.

    Parameters
    ----------
    first : str
        The file's first line that is no blank.

    Returns
    -------
    bool

    Examples
    --------
    >>> is_h5dump('HDF5 "step.h5" {'), is_h5dump("HDF5 files hold arrays")
    (True, False)
    """
    return bool(_HEAD.match(first.strip()))


class _Node:
    """A group, dataset or attribute of the dump: its kind, name, shape, values and
    attributes."""

    def __init__(self, kind: str, name: str):
        self.kind, self.name = kind, name
        self.shape: tuple[int, ...] | None = None
        self.values: list[str] = []
        self.attributes: dict[str, list[str]] = {}


def rewrite_h5dump(text: str, source=None) -> Prepared:
    r"""Rewrite an ``h5dump`` text into afmid's plain layout.

    Parameters
    ----------
    text : str
        The decoded file.
    source : str or pathlib.Path, optional
        The file, for messages.

    Returns
    -------
    Prepared

    Raises
    ------
    NotThisLayout
        When no one-dimensional dataset has numeric data (a dump made with ``-H``).

    Examples
    --------
    >>> text = '\n'.join(['HDF5 "a.h5" {', 'GROUP "/" {', ' DATASET "f" {',
    ...     '  DATASPACE  SIMPLE { ( 2 ) / ( 2 ) }', '  DATA {', '  (0): 1, 2', '  }',
    ...     '  ATTRIBUTE "units" {', '   DATASPACE  SCALAR', '   DATA {', '   (0): "Hz"',
    ...     '   }', '  }', ' }', ' DATASET "p" {', '  DATASPACE  SIMPLE { ( 2 ) / ( 2 ) }',
    ...     '  DATA {', '  (0): 3, 4', '  }', ' }', '}', '}'])
    >>> rewrite_h5dump(text).text.splitlines()
    ['# columns: f (Hz)\tp', '1\t3', '2\t4']
    """
    datasets, items = _parse(text)
    one_d = [d for d in datasets if d.shape is not None and len(d.shape) == 1
             and len(d.values) == d.shape[0] and all(map(is_number, d.values))]
    if not one_d:
        raise NotThisLayout("h5dump text without one-dimensional numeric data")
    lengths = [d.shape[0] for d in one_d]
    n = max(set(lengths), key=lambda m: (lengths.count(m), m))
    columns = [d for d in one_d if d.shape[0] == n]
    out = [f"# {key}: {value}" for key, value in items]
    out.append("# columns: " + "\t".join(_named(d) for d in columns))
    out += ["\t".join(row) for row in zip(*(d.values for d in columns))]
    left = [d.name for d in datasets if d not in columns and d.shape != ()]
    warnings = [f"HDF5 datasets not read (of another length than {n}, not "
                f"one-dimensional or not numbers): {', '.join(left)}"] if left else []
    return Prepared("\n".join(out) + "\n",
                    f"HDF5 text (h5dump: {len(columns)} datasets of {n} values as "
                    f"columns, {len(items)} scalar item(s))", warnings)


def _named(dataset: _Node) -> str:
    unit = next((dataset.attributes[k][0] for k in _UNIT_KEYS
                 if len(dataset.attributes.get(k, ())) == 1), "")
    return f"{dataset.name} ({unit})" if unit.strip() else dataset.name


def _parse(text: str) -> tuple[list[_Node], list[tuple[str, str]]]:
    """The datasets in the file's order and the scalar items (group attributes and
    scalar datasets) as (name, text)."""
    stack: list[_Node | None] = []       # None: a block that is no object (DATATYPE {)
    datasets: list[_Node] = []
    items: list[tuple[str, str]] = []
    in_data = False
    for line in text.splitlines()[1:]:
        node = next((x for x in reversed(stack) if x is not None), None)
        if in_data:
            if line.strip() == "}":
                in_data = False
            elif node is not None:
                match = _VALUES.match(line)
                body = match.group(1) if match else line
                node.values += [c.strip().strip('"') for c in body.split(",") if c.strip()]
            continue
        opened = _OPEN.match(line)
        if opened:
            stack.append(_Node(*opened.groups()))
            continue
        space = _SPACE.match(line)
        if space and node is not None:
            node.shape = () if space.group(2) is None else tuple(
                int(s) for s in space.group(2).split(",") if s.strip().isdigit())
            continue
        s = line.strip()
        if s == "DATA {":
            in_data = True
        elif s.endswith("{"):
            stack.append(None)
        elif s == "}" and stack:
            _close(stack.pop(), stack, datasets, items)
    return datasets, items


def _close(node, stack, datasets, items) -> None:
    """File a closed block: a dataset among the datasets (a scalar one as an item), an
    attribute on its owner (a group's scalar attribute as an item)."""
    if node is None:
        return
    owner = next((x for x in reversed(stack) if x is not None), None)
    if node.kind == "DATASET":
        datasets.append(node)
        if node.shape == () and len(node.values) == 1:
            items.append((node.name, node.values[0]))
    elif node.kind == "ATTRIBUTE" and owner is not None:
        owner.attributes[node.name] = node.values
        if owner.kind == "GROUP" and node.shape == () and len(node.values) == 1:
            items.append((node.name, node.values[0]))
