"""Errors carry their place: a file's at FILE:LINE:COL with its key, a dict's at its key; every
problem at once; a dict's values are held to their key's type."""
import pytest

import tillsim
from conftest import cli

BAD = """schema_version: 1
field:
  width_m: -3
  length_m: 200
  headland_m: 7
tractor: {min_turn_radius_m: abc}
plan: {peripherl: mixed}
"""


def test_a_file_error_carries_file_line_column_key(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text(BAD)
    with pytest.raises(tillsim.InputError) as e:
        tillsim.load_scenario(f)
    err = e.value
    # The lines of the file (hand count): width_m at 3:3, min_turn_radius_m at 6:11, peripherl at 7:8.
    assert (err.file, err.line, err.column, err.key) == (str(f), 3, 3, "field.width_m")
    assert "must be a finite number > 0 (got -3)" in err.message
    places = [(p["line"], p["column"], p["key"]) for p in err.problems]
    assert places == [(3, 3, "field.width_m"), (6, 11, "tractor.min_turn_radius_m"), (7, 8, "plan.peripherl")]
    # The same lines as the command line's, which exits 3.
    p = cli("run", f, check=False)
    assert p.returncode == 3
    assert str(err).splitlines() == p.stderr.strip().splitlines()


def test_a_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(tillsim.InputError) as e:
        tillsim.load_scenario(tmp_path / "none.yaml")
    assert e.value.file.endswith("none.yaml")


def field(**values):
    d = {"schema_version": 1, "field": {"width_m": 50, "length_m": 200, "headland_m": 7}}
    for key, v in values.items():
        section, name = key.split("__")
        d.setdefault(section, {})[name] = v
    return d


@pytest.mark.parametrize("key,value,got", [
    ("field__width_m", "35", "the string '35'"),            # a number key takes no str
    ("field__width_m", True, "the boolean true"),           # nor a bool (a Python int, but not a number here)
    ("time_model__stochastic", {"replications": 10.0}, "the real number 10.0"),  # an integer key takes no float
    ("plan__peripheral", 3, "the integer 3"),               # a name takes a str only
    ("implement__width_m", [0.7], "a sequence"),            # a number is no list
])
def test_a_dict_value_of_the_wrong_type_is_refused(key, value, got):
    with pytest.raises(tillsim.InputError) as e:
        tillsim.scenario_from_dict(field(**{key: value}))
    err = e.value
    assert err.file == "<dict>" and err.line is None and err.column is None
    assert got in err.message
    assert err.key.startswith(key.replace("__", "."))


def test_the_right_types_are_taken():
    # An int for a number key, a list for a list key, numpy's scalars as Python's.
    numpy = pytest.importorskip("numpy")
    s = tillsim.scenario_from_dict(field(field__width_m=numpy.int64(50), field__length_m=numpy.float64(200.0)))
    assert s.to_dict()["field"]["width_m"] == 50


def test_every_dict_problem_at_once():
    d = field(field__width_m="wide", plan__peripherl="mixed", tractor__min_turn_radius_m=-1)
    with pytest.raises(tillsim.InputError) as e:
        tillsim.scenario_from_dict(d)
    keys = [p["key"] for p in e.value.problems]
    assert keys == ["field.width_m", "plan.peripherl", "tractor.min_turn_radius_m"]
    assert "did you mean 'peripheral'" in e.value.problems[1]["message"]


def test_a_value_no_key_can_take_is_a_type_error():
    with pytest.raises(TypeError, match=r"field.width_m: a value must be"):
        tillsim.scenario_from_dict(field(field__width_m=object()))


def test_nesting_is_bounded():
    d = {}
    for _ in range(100):
        d = {"a": d}
    with pytest.raises(TypeError, match="nested deeper"):
        tillsim.scenario_from_dict(d)


def test_a_bad_set_is_a_value_error():
    with pytest.raises(ValueError, match="field.width_m: must be a finite number > 0 .got the string '35'."):
        tillsim.load_scenario("scenarios/paper/default.yaml", set={"field.width_m": "35"})
    with pytest.raises(ValueError, match="unknown key"):
        tillsim.load_scenario("scenarios/paper/default.yaml", set={"field.widht_m": 35})


@pytest.mark.parametrize("text,code", [("\x01", "U+0001"), ("\x1b[31m", "U+001B"), ("a\x00b", "U+0000"), ("\x85", "U+0085")])
def test_a_control_character_in_a_dict_name_is_refused(text, code):
    # The same rule as a file's: the name (and every text value) holds no control character.
    with pytest.raises(tillsim.InputError) as e:
        tillsim.scenario_from_dict(dict(field(), name=text))
    assert e.value.key == "name"
    assert f"must not hold control characters (got {code}" in e.value.message
    with pytest.raises(tillsim.InputError) as e:
        tillsim.scenario_from_dict(field(tractor__name=text))
    assert e.value.key == "tractor.name"
