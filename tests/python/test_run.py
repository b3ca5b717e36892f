"""Python runs equal the command line's on the shipped scenarios: method, totals, breakdown,
summary.json and events.csv row for row."""
import csv
import json
import math

import numpy
import pytest

import tillsim
from conftest import ROOT, cli

SCENARIOS = sorted(str(p.relative_to(ROOT)) for d in ("paper", "examples") for p in (ROOT / "scenarios" / d).glob("*.yaml"))

# events.csv's format of each column (sim/report/report.cpp writes them so).
FORMATS = {"start_s": ".6f", "end_s": ".6f", "duration_s": ".6f", "weight": ".6g", "length_m": ".6f", "interval_m": ".6f",
           "x0_m": ".4f", "y0_m": ".4f", "x1_m": ".4f", "y1_m": ".4f", "heading_rad": ".6f", "worked_area_m2": ".6f",
           "clearance_m": ".4f"}


def as_csv(column, value):
    """A value of the structured array written as events.csv writes it."""
    if column == "clearance_m" and math.isnan(value):
        return ""
    if column in FORMATS:
        text = format(float(value), FORMATS[column])
        return "0" if column == "weight" and text == "0" else text
    return str(value)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Each shipped scenario run by the command line (--out) and from Python."""
    out = {}
    for path in SCENARIOS:
        d = tmp_path_factory.mktemp("run")
        p = cli("run", path, "--out", d, check=False)
        if p.returncode != 0:
            out[path] = (p, None, None)
            continue
        out[path] = (p, d, tillsim.run(tillsim.load_scenario(path)))
    return out


@pytest.mark.parametrize("path", SCENARIOS)
def test_summary_equals_the_cli(runs, path):
    p, d, r = runs[path]
    if d is None:  # a scenario the command line refuses is refused from Python too
        with pytest.raises((tillsim.InputError, ValueError, RuntimeError)):
            tillsim.run(tillsim.load_scenario(path))
        return
    summary = json.loads((d / "summary.json").read_text())
    assert r.summary == summary
    assert r.method == summary["method"]
    # summary.json prints 12 significant digits; the result holds the full double.
    assert r.total_s == pytest.approx(summary["total_s"], rel=1e-11)
    for kind, t in r.breakdown_s.items():
        assert t == pytest.approx(summary["breakdown_s"][kind], rel=1e-11, abs=1e-9), kind
    assert f"method {r.method}: total {r.total_s:.2f} s" in p.stdout


@pytest.mark.parametrize("path", SCENARIOS)
def test_events_equal_the_cli_row_for_row(runs, path):
    _, d, r = runs[path]
    if d is None:
        pytest.skip("the command line refuses this scenario")
    with open(d / "events.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    events = r.events
    assert list(events.dtype.names) == list(rows[0].keys())
    assert len(events) == len(rows)
    for i, (got, want) in enumerate(zip(events, rows)):
        for column in events.dtype.names:
            assert as_csv(column, got[column]) == want[column], f"row {i} column {column}"


def test_every_method_of_best_is_there():
    r = tillsim.run(tillsim.load_scenario("scenarios/paper/default.yaml"))
    assert set(r.methods) == {"mixed", "back", "semi_continuous", "continuous"}
    assert r.methods[r.method].total_s == r.total_s
    # best chooses the smallest total of the plans that work the whole field (the default's do).
    assert r.total_s == min(m.total_s for m in r.methods.values())


def test_events_frame_is_the_events():
    pandas = pytest.importorskip("pandas")
    r = tillsim.run(tillsim.load_scenario("scenarios/paper/mixed.yaml"))
    frame = r.events_frame()
    assert isinstance(frame, pandas.DataFrame)
    assert len(frame) == len(r.events)
    assert numpy.allclose(frame["duration_s"].sum(), r.events["duration_s"].sum())
    # Every operation's duration sums to the total of a one-machine run (hand check: the clock
    # advances by each duration in turn).
    assert frame["duration_s"].sum() == pytest.approx(r.total_s, rel=1e-12)


def test_set_overrides_as_the_cli():
    r = tillsim.run(tillsim.load_scenario("scenarios/paper/default.yaml", set={"field.width_m": 35, "plan.peripheral": "mixed"}))
    p = cli("run", "scenarios/paper/default.yaml", "--set", "field.width_m=35", "--set", "plan.peripheral=mixed", "--summary-json", "-")
    assert r.summary["total_s"] == json.loads(p.stdout)["total_s"]
    assert r.method == "mixed"


def test_a_scenario_from_a_dict_equals_its_file():
    # The paper's default field written out as a dict: the same scenario, hash and total.
    d = {"schema_version": 1, "name": "from a dict", "field": {"length_m": 200, "width_m": 50.0, "headland_m": 7},
         "tractor": {"name": "Ford NAA", "min_turn_radius_m": 2.65},
         "implement": {"kind": "moldboard_plow", "width_m": 0.7, "speed_m_s": 1},
         "plan": {"inner_pattern": "gathering", "section_m": 7, "pass_rounding": "ceil", "peripheral": "best", "turn_policy": "paper"},
         "time_model": {"kind": "paper"}, "accounting": "discrete"}
    s = tillsim.scenario_from_dict(d)
    r = tillsim.run(s)
    p = cli("run", "scenarios/paper/default.yaml", "--set", "name=from a dict", "--summary-json", "-")
    want = json.loads(p.stdout)
    assert s.hash == want["provenance"]["scenario_hash"]
    assert r.summary == {**want, "provenance": {**want["provenance"], "scenario_path": "<dict>"}}
    assert s.to_dict()["field"]["width_m"] == 50


def test_the_gil_is_released_while_simulating():
    # Two runs on two Python threads finish; with the GIL held they would still finish, so the
    # check is that a Python thread makes progress while a run is in C++.
    import threading
    import time
    s = tillsim.load_scenario("scenarios/examples/stochastic.yaml")
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    started = time.perf_counter()
    tillsim.run(s)
    ended = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if started < x < ended]
    assert ended - started < 0.05 or len(during) >= 5


def test_an_integer_key_takes_a_python_int_in_set_and_in_a_sweep():
    # fleet.count is an integer key: 2 is taken as --set fleet.count=2 is, and 2.0 refused.
    r = tillsim.run(tillsim.load_scenario("scenarios/paper/mixed.yaml", set={"fleet.count": 2}))
    p = cli("run", "scenarios/paper/mixed.yaml", "--set", "fleet.count=2", "--summary-json", "-")
    assert r.summary["total_s"] == json.loads(p.stdout)["total_s"]
    with pytest.raises(ValueError, match="got the real number 2.0"):
        tillsim.load_scenario("scenarios/paper/mixed.yaml", set={"fleet.count": 2.0})
    rows = tillsim.sweep({"schema_version": 1, "scenario": "scenarios/paper/mixed.yaml", "axes": {"fleet.count": [1, 2]},
                          "outputs": ["totals"]})
    assert rows["fleet.count"].tolist() == [1, 2]
