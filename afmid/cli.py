"""The ``afmid`` command line: argument parsing, progress and exit codes; no science.

Conventions every subcommand follows: ``afmid SUBCOMMAND FILE... -o OUTDIR``
prints a short summary, writes ``results.json`` into OUTDIR atomically, never
overwrites results without ``--overwrite``, and exits 0 on success, 2 on usage
errors and 1 on data or fit errors with one line on stderr (``--debug`` shows
the traceback).
"""

from __future__ import annotations

import argparse
import json
import sys

from .errors import AfmidError

EXIT_OK, EXIT_DATA, EXIT_USAGE = 0, 1, 2


def progress(items, label: str):
    """Yield items, drawing a progress bar on stderr when it is a terminal."""
    items = list(items)
    show = sys.stderr.isatty() and len(items) > 1
    for i, item in enumerate(items, start=1):
        if show:
            done = int(30 * i / len(items))
            sys.stderr.write(f"\r{label} [{'#' * done}{'.' * (30 - done)}] {i}/{len(items)}")
            sys.stderr.flush()
        yield item
    if show:
        sys.stderr.write("\n")


def _cmd_inspect(args) -> int:
    from .export import jsonable, prepare_outdir, write_json
    from .io.inspect import format_report, inspect_file

    if args.output:
        outdir = prepare_outdir(args.output, ["results.json"], overwrite=args.overwrite)
    options = {"columns": _pairs(args.columns, numbers=True), "units": _pairs(args.units)}
    reports = [inspect_file(path, args.kind, **options)
               for path in progress(args.files, "inspect")]
    if args.json:
        print(json.dumps(jsonable(reports), indent=2))
    else:
        print("\n\n".join(format_report(r) for r in reports))
    if args.output:
        write_json(outdir / "results.json", reports)
    failed = [r for r in reports if not r["ok"]]
    for r in failed:
        print(f"afmid: {r['error']}", file=sys.stderr)
    return EXIT_DATA if failed else EXIT_OK


def _pairs(text, *, numbers=False):
    """'t=0,u=Command' -> {'t': 0, 'u': 'Command'} (None when not given)."""
    if not text:
        return None
    out = {}
    for item in text.split(","):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise SystemExit(f"afmid: expected ROLE=VALUE pairs separated by commas, got {item!r}")
        value = value.strip()
        out[key.strip()] = int(value) if numbers and value.isdigit() else value
    return out


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="afmid", description=(
        "Identified physical models from measured AFM data."))
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    parser.add_argument("--version", action="version",
                        version=f"afmid {__import__('afmid').__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="SUBCOMMAND")

    inspect = sub.add_parser("inspect", help="show what afmid reads from files",
                             description="Print, per file, the detected kind, the columns "
                             "mapped to quantities and units, points, segments, metadata "
                             "and warnings: check an import before fitting.")
    inspect.add_argument("files", nargs="+", metavar="FILE")
    inspect.add_argument("--kind", choices=["force", "frf", "creep", "thermal"],
                         help="read as this kind instead of detecting it")
    inspect.add_argument("--columns", metavar="ROLE=COL,...",
                         help="map roles to columns by name or 0-based index, e.g. t=0,u=1,y=4")
    inspect.add_argument("--units", metavar="ROLE=UNIT,...",
                         help="units for columns whose header gives none, e.g. t=s,y=um")
    inspect.add_argument("--json", action="store_true", help="machine-readable output")
    _add_output(inspect, required=False)
    inspect.set_defaults(run=_cmd_inspect)
    return parser


def _add_output(parser, *, required: bool) -> None:
    parser.add_argument("-o", "--output", metavar="OUTDIR", required=required,
                        help="folder for results.json and figures")
    parser.add_argument("--overwrite", action="store_true",
                        help="replace results already in OUTDIR")


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except AfmidError as exc:
        if args.debug:
            raise
        print(f"afmid: {exc}", file=sys.stderr)
        return EXIT_DATA
    except KeyboardInterrupt:
        print("afmid: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
