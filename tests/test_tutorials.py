"""The tutorials in docs/tutorials/ run as written (issue 7).

Each tutorial is run in a fresh temporary directory that holds a symlink
``datasets`` -> the repository's datasets, so its paths (``datasets/sim/...``,
``tutorial-output/...``) work exactly as they do from the repository root.
Its blocks run in document order: every ```python block is executed in one
namespace shared by the page (the blocks concatenated), and every ``$ afmid ...``
line of a ```console block goes through ``afmid.cli.main`` and must exit 0.
Figures use matplotlib's Agg backend.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent
TUTORIALS = ROOT / "docs" / "tutorials"
NAMES = ["force_curves.md", "calibrate_pair.md", "creep_filter.md"]

FENCE = re.compile(r"^```(\w*)[ \t]*\n(.*?)^```[ \t]*$", re.MULTILINE | re.DOTALL)


def blocks(path):
    """[(language, code, line number of the opening fence)] in document order."""
    text = path.read_text(encoding="utf-8")
    return [(m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1)
            for m in FENCE.finditer(text)]


def commands(code):
    """The ``$ afmid ...`` lines of a console block, as argument lists for main()."""
    out = []
    for line in code.splitlines():
        line = line.strip()
        if line.startswith("$ "):
            words = shlex.split(line[2:])
            assert words and words[0] == "afmid", f"console line is not an afmid call: {line}"
            out.append(words[1:])
    return out


def run_tutorial(path):
    from afmid.cli import main
    import matplotlib.pyplot as plt

    namespace = {"__name__": "__main__"}
    ran = {"python": 0, "console": 0}
    try:
        for language, code, line in blocks(path):
            if language == "python":
                compiled = compile(code, f"{path.name}, block at line {line}", "exec")
                exec(compiled, namespace)
                ran["python"] += 1
            elif language == "console":
                for argv in commands(code):
                    status = main(argv)
                    assert status == 0, (f"{path.name} line {line}: `afmid {shlex.join(argv)}` "
                                         f"exited {status}")
                    ran["console"] += 1
    finally:
        plt.close("all")
    return ran


@pytest.mark.parametrize("name", NAMES)
def test_tutorial_runs_as_written(name, tmp_path, monkeypatch):
    path = TUTORIALS / name
    (tmp_path / "datasets").symlink_to(ROOT / "datasets", target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    ran = run_tutorial(path)
    assert ran["python"] >= 3 and ran["console"] >= 1, ran
    assert (tmp_path / "tutorial-output").is_dir(), "the tutorial wrote no tutorial-output/"
    # nothing was written beside the datasets link but the tutorial's output folder
    assert sorted(p.name for p in tmp_path.iterdir()) == ["datasets", "tutorial-output"]


def test_index_lists_every_tutorial():
    index = (TUTORIALS / "README.md").read_text(encoding="utf-8")
    on_disk = sorted(p.name for p in TUTORIALS.glob("*.md") if p.name != "README.md")
    assert on_disk == sorted(NAMES)
    for name in NAMES:
        assert f"({name})" in index, f"docs/tutorials/README.md does not link {name}"


def test_console_lines_parse():
    """Every $ line of every tutorial is an afmid call the parser accepts."""
    from afmid.cli import build_parser

    parser = build_parser()
    for name in NAMES:
        for language, code, line in blocks(TUTORIALS / name):
            if language == "console":
                for argv in commands(code):
                    parser.parse_args(argv)
