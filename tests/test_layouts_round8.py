"""Held-out round 8 (tests/data/layouts_round8/, made by scripts/make_layouts_round8.py):
thermal tunes and PSD exports, creep records from oscilloscopes, loggers and LabVIEW,
force curves of other AFM families and frequency responses of other analysers,
written from manuals before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  At 16:58 UTC 2026-12-24 (after the first-contact
# measure on afmid c274eaa) 8 files were listed here (6 at 17:02, once the NanoScope 5
# InvOLS and the SciPy script's temperature were read); the mechanisms added for them
# are in docs/io.md's account of round 8.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND8, TRUTH, _tests = round_tests(8, CURRENTLY_FAILING)
globals().update(_tests)
