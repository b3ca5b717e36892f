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


def test_an_unknown_method_is_refused_before_the_search():
    # As `tillsim headland --method 7` refuses it (exit 2); it searched 49 widths and said "cannot plan".
    s = tillsim.scenario_from_dict({"schema_version": 1, "field": {"width_m": 8, "length_m": 10, "headland_m": 3}})
    for method in ("7", "best", ""):
        with pytest.raises(ValueError, match=r"^method: unknown method '.*' \(one of mixed, back, semi_continuous, continuous\)"):
            tillsim.headland(s, method=method)
    assert cli("headland", "scenarios/paper/mixed.yaml", "--method", "7", check=False).returncode == 2
    with pytest.raises(TypeError, match=r"^method: must be a str \(got bytes\)"):
        tillsim.headland(s, method=b"mixed")


def test_a_turn_too_long_to_sample_is_refused():
    # An omega turn of radius r is longer than 2 pi r (hand: a full circle at least); at r = 1e30 m
    # that is far more than 10^7 samples of 0.05 m. It came back with one sample.
    for radius_m in (1e30, 2**64, 1e300):
        with pytest.raises(ValueError, match=r"^step_m: the turn is .* m long, more than 10⁷ samples of 0.05 m"):
            tillsim.turn("omega", radius_m=radius_m)


@pytest.mark.parametrize("arg", ["width_m", "length_m", "headland_m", "section_m"])
def test_a_number_argument_takes_a_number_only(arg):
    numpy = pytest.importorskip("numpy")
    default = {"width_m": 50, "length_m": 200, "headland_m": 7, "section_m": 7}[arg]
    want = tillsim.closed_form()
    # NumPy's numbers are numbers; a bool, a str, a list or a complex number is not one.
    for v in (numpy.float64(default), numpy.int32(default), numpy.array(float(default))):
        assert tillsim.closed_form(**{arg: v}) == want
    for v, named in ((True, "bool"), ("50", "str"), ([default], "list"), (numpy.complex128(default), "numpy.complex128")):
        with pytest.raises(TypeError, match=rf"^{arg}: (must be a number|a value must be).*\(got {named}\)"):
            tillsim.closed_form(**{arg: v})
    for arg_of_turn in ("radius_m", "interval_m", "step_m"):
        with pytest.raises(TypeError, match=rf"^{arg_of_turn}: must be a number.*\(got bool\)"):
            tillsim.turn("omega", **{arg_of_turn: True})
    with pytest.raises(TypeError, match=r"^type: must be a str \(got bytes\)"):
        tillsim.turn(b"omega")
