"""Held-out round 10 (tests/data/layouts_round10/, made by scripts/make_layouts_round10.py):
instrument exports (Agilent 5500 PicoView, NT-MDT Nova Px, HORIBA/AIST-NT SmartSPM, Park
XEI force volume and thermal tune, Keysight E5080B, Tektronix 5 Series Bode, Siglent
SNA5000, Yokogawa DL850, NI SignalExpress, Tektronix MDO3000, Moku:Go and WaveForms
spectra, Audacity, HIOKI Memory HiCorder) and lab tools and scripts (h5py dumps,
Mathematica, Google Sheets in two locales, MATLAB complex cells, tidy CSVs), written
from manuals before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today (first contact on 481cf74: 16 of 23 right, 6 refused,
# 1 read wrong; the same on the tree this round was added to).
CURRENTLY_FAILING: dict[str, str] = {
}

ROUND10, TRUTH, _tests = round_tests(10, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)
