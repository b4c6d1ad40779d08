"""Held-out round 9 (tests/data/layouts_round9/, made by scripts/make_layouts_round9.py):
what labs' analysis software and scripts write (pandas, R, Julia, MATLAB, numpy,
Gwyddion, WSxM, Igor, QtiPlot, PyMeasure, xarray, DAQ scripts, spreadsheets in several
locales), written from manuals before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  On the readers of 7b3268a (the commit adding the round;
# first contact on 57c7fff is in that session's report) 6 files were refused:
# de-CH apostrophe and sv-SE no-break-space thousands, pandas MultiIndex header rows,
# R make.names units, R write.table's short header over a label column, WSxM's two
# lines; the mechanisms added for them are in docs/io.md's account of round 9.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND9, TRUTH, _tests = round_tests(9, CURRENTLY_FAILING)
globals().update(_tests)
