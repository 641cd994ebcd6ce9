"""Laboratory measurements beside our results: the record, the matching of times, and the
case-file key."""

import pandas as pd
import pytest

from harness.case.case import load_case
from harness.errors import HarnessError
from harness.experiments import EXPERIMENTS, comparison_rows


def test_chun2020_holds_the_three_laboratory_series():
    chun = EXPERIMENTS["chun2020"]
    assert set(chun.series) == {"bank_length_norm", "bank_area_norm", "suspended_area_norm"}
    for times, values in chun.series.values():
        assert len(times) == len(values) == 9
        assert all(0 < v < 1 for v in values) and list(times) == sorted(times)
    assert "Chun" in chun.source and "GEOS" in chun.source


def test_rows_take_the_nearest_written_time_within_half_an_interval():
    table = pd.DataFrame(
        {
            "label": ["a"] * 4,
            "time": [0.0, 10.0, 20.0, 30.0],
            "bank_length_norm": [0.0, 0.5, 0.6, 0.7],
            "bank_area_norm": [0.0, 0.1, 0.2, 0.3],
            "suspended_area_norm": [0.0, 0.05, 0.06, 0.07],
        }
    )
    rows = comparison_rows("chun2020", table, ["a", "b"])
    by = {(r["metric"], r["time"]): r for r in rows}
    assert by[("bank_length_norm", 10.0)]["ours"] == {"a": 0.5, "b": None}
    assert by[("bank_length_norm", 12.5)]["ours"]["a"] == 0.5  # 2.5 s from 10: within 5 s
    assert by[("bank_area_norm", 30.0)]["measured"] == 0.424
    assert comparison_rows("unknown", table, ["a"]) == []


def test_a_case_names_only_an_experiment_we_hold(tmp_path):
    path = tmp_path / "lab.toml"
    path.write_text('experiment = "nowhere2021"\n')
    with pytest.raises(HarnessError, match="known: chun2020"):
        load_case(path)
    assert load_case("chun2020-slot").experiment == "chun2020"
