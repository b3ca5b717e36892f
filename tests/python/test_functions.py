"""closed_form, turn and headland equal the command line's closed-form, turn and headland."""
import json
import math

import pytest

import tillsim
from conftest import cli


def test_closed_form_equals_the_cli():
    got = tillsim.closed_form(width_m=35, length_m=100)
    want = json.loads(cli("closed-form", "--width-m", 35, "--length-m", 100, "--json").stdout)
    for variant in ("exact", "repaired"):
        for key, value in want[variant].items():
            if key == "best":
                assert got[variant][key] == value
            else:
                assert got[variant][key] == pytest.approx(value, rel=1e-12)
    assert got["published"]["mixed_s"] == pytest.approx(want["published"]["mixed_s"], rel=1e-12)
    with pytest.raises(ValueError, match="width_m"):
        tillsim.closed_form(width_m=10)


# A U turn needs an interval of at least 2r (hand: 2 × 2.65 = 5.3 m), the others take the plow's 0.7 m.
@pytest.mark.parametrize("kind,interval_m", [("omega", 0.7), ("u", 7.0), ("figure8", 0.7), ("v", 0.7)])
def test_turn_equals_the_cli(kind, interval_m):
    got = tillsim.turn(kind, radius_m=2.65, interval_m=interval_m)
    want = json.loads(cli("turn", "--type", kind, "--radius-m", 2.65, "--interval-m", interval_m, "--json").stdout)
    for key in ("length_m", "forward_m", "reverse_m", "depth_m", "bulge_m"):
        assert got[key] == pytest.approx(want[key], rel=1e-9, abs=1e-12), key
    assert got["cusps"] == want["cusps"]
    x, y, s = got["x_m"], got["y_m"], got["s_m"]
    assert len(x) == len(y) == len(s) == math.ceil(got["length_m"] / 0.05) + 1
    # The samples are the path: consecutive points no farther apart than the arc length between them.
    assert all(math.hypot(x[i + 1] - x[i], y[i + 1] - y[i]) <= s[i + 1] - s[i] + 1e-9 for i in range(len(x) - 1))
    with pytest.raises(ValueError, match="type: must be one of"):
        tillsim.turn("loop")


def test_headland_equals_the_cli():
    s = tillsim.load_scenario("scenarios/paper/mixed.yaml")
    got = tillsim.headland(s)
    text = cli("headland", "scenarios/paper/mixed.yaml").stdout
    for m in got["methods"]:
        assert m["min_headland_m"] is not None
        # The command line prints the answer to the centimetre (hand: the search steps 1 cm).
        assert f"{m['min_headland_m']:.2f}" in text
