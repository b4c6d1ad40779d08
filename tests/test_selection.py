"""The Selection record every automatic choice leaves in its result."""

import json

import pytest

import afmid
import lmfit

from afmid.fitting import FitResult
from afmid.selection import Candidate, Selection, selection_lines


def _selection():
    return Selection("model order", "2 modes", "BIC", "lowest BIC, by 12",
                     (Candidate("1 mode", -100.0), Candidate("2 modes", -112.0),
                      Candidate("3 modes", None, admissible=False, note="did not converge")))


def test_margin_is_the_best_admissible_alternative():
    assert _selection().margin == pytest.approx(12.0)
    alone = Selection("band", "auto", "rule", candidates=(Candidate("auto", 1.0),))
    assert alone.margin is None


def test_report_lines_mark_the_chosen_and_the_excluded():
    lines = selection_lines([_selection()])
    assert lines[0] == "[[Selection]]"
    assert lines[1] == "    model order: 2 modes (by BIC)"
    assert "      * 2 modes: -112" in lines and "      x 3 modes: not evaluated  (did not converge)" in lines
    assert selection_lines([]) == []


def test_a_result_keeps_its_selection_through_json(tmp_path):
    params = lmfit.Parameters()
    params.add("a", value=1.0)
    result = FitResult(params, residual=[0.1, -0.1], selection=[_selection()])
    assert "[[Selection]]" in result.report()
    path = tmp_path / "r.json"
    afmid.save(result, path)
    back = afmid.load(path)
    assert back.selection == result.selection


def test_a_malformed_selection_record_names_the_file(tmp_path):
    params = lmfit.Parameters()
    params.add("a", value=1.0)
    data = FitResult(params, residual=[0.1]).to_dict()
    for bad in ([{"what": "order"}], ["text"], [{"what": 1, "chosen": 2, "criterion": 3,
                                                  "candidates": [{"score": "x"}]}]):
        path = tmp_path / "bad.json"
        path.write_text(json.dumps({**data, "selection": bad}))
        with pytest.raises(afmid.DataError, match="bad.json"):
            afmid.load(path)
