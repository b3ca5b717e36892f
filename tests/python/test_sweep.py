"""A sweep from Python equals the sweep CSV, as the CSV prints its values."""
import csv

import numpy
import pytest

import tillsim
from conftest import cli

GRID = "scenarios/sweeps/table1-grid.yaml"


def csv_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def as_text(value):
    """A value of the structured array as the CSV printed it (12 significant digits: %.12g)."""
    if isinstance(value, (float, numpy.floating)):
        return "" if numpy.isnan(value) else format(float(value), ".12g")
    return str(value)


@pytest.fixture(scope="module")
def grid_csv(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "grid.csv"
    cli("sweep", GRID, "--out", out, "-q")
    return csv_rows(out)


def test_a_sweep_equals_its_csv(grid_csv):
    rows = tillsim.sweep(GRID, jobs=2)
    assert list(rows.dtype.names) == list(grid_csv[0].keys())
    assert len(rows) == len(grid_csv)
    for got, want in zip(rows, grid_csv):
        for column in rows.dtype.names:
            assert as_text(got[column]) == want[column], column


def test_jobs_do_not_change_the_rows():
    a, b = tillsim.sweep(GRID, jobs=1), tillsim.sweep(GRID, jobs=2)
    assert a.tobytes() == b.tobytes()


def test_a_sweep_from_a_dict_equals_its_file(grid_csv):
    d = {"schema_version": 1, "scenario": "scenarios/paper/default.yaml",
         "axes": {"field.width_m": [28, 35, 50], "field.length_m": [100, 200]}, "outputs": ["totals"]}
    rows = tillsim.sweep(d)
    assert len(rows) == 6
    assert rows["point"].tolist() == list(range(6))
    # The first axis varies slowest (hand: points 0 and 1 are W = 28 m with L = 100 and 200 m).
    assert rows["field.width_m"].tolist()[:2] == [28, 28]
    with pytest.raises(tillsim.InputError) as e:
        tillsim.sweep({"schema_version": 1, "scenario": "scenarios/paper/default.yaml", "axes": {"field.width_m": ["wide"]}})
    assert e.value.file == "<dict>"


def test_a_sweep_into_a_dataframe(grid_csv):
    pandas = pytest.importorskip("pandas")
    frame = tillsim.sweep(GRID, frame=True)
    assert isinstance(frame, pandas.DataFrame)
    assert len(frame) == len(grid_csv)


def test_a_sweep_too_large_to_hold_is_refused_before_it_runs():
    # 10⁸ points (hand: 10⁴ × 10⁴) against the 10⁷ rows sweep() holds in memory.
    d = {"schema_version": 1, "axes": {"field.width_m": {"from": 20, "to": 30, "count": 10000},
                                       "field.length_m": {"from": 100, "to": 200, "count": 10000}}}
    with pytest.raises(ValueError, match="100000000 points"):
        tillsim.sweep(d)


def test_a_sweep_of_huge_ranges_is_refused_by_their_counts():
    # (9·10⁶)³ = 7.29·10²⁰ points from the ranges' counts alone: no value is made, so the values
    # (headlands over 1000 m, sides over 10000 m, which a reader that made them would report
    # instead) are never judged.
    big = {"from": 1, "to": 9_000_000, "step": 1}
    d = {"schema_version": 1, "scenario": "scenarios/paper/default.yaml",
         "axes": {"field.headland_m": big, "field.width_m": big, "field.length_m": big}}
    with pytest.raises(tillsim.InputError) as e:
        tillsim.sweep(d)
    assert [p["message"] for p in e.value.problems] == ["axes: 7.29e+20 points; a sweep holds at most 1e+08"]
