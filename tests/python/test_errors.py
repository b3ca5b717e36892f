"""Errors carry their place: a file's at FILE:LINE:COL with its key, a dict's at its key; every
problem at once; a dict's values are held to their key's type."""
import os
import pathlib

import pytest

import tillsim
from conftest import ROOT, cli
from fuzz_values import FloatRaises, IndexRaises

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


def test_a_numpy_array_is_a_list_and_a_numpy_scalar_its_number():
    numpy = pytest.importorskip("numpy")
    # An array is a list of its elements: a number key refuses it naming the key, as a list.
    with pytest.raises(tillsim.InputError) as e:
        tillsim.scenario_from_dict(field(field__width_m=numpy.array([1.0, 2.0])))
    assert e.value.key == "field.width_m" and "(got a sequence)" in e.value.message
    # ... and a list key takes it (the paper's field as its boundary, a 2-D array of points).
    corners = numpy.array([[0.0, 0.0], [50.0, 0.0], [50.0, 200.0], [0.0, 200.0]])
    d = {"schema_version": 1, "field": {"boundary_m": corners, "headland_m": 7}}
    s = tillsim.scenario_from_dict(d)
    d["field"]["boundary_m"] = corners.tolist()
    assert s.hash == tillsim.scenario_from_dict(d).hash
    # 0-d arrays and NumPy scalars are their number (a bool_ a boolean, not the integer 1).
    for value in (numpy.array(50.0), numpy.array(50), numpy.float32(50), numpy.int8(50), numpy.uint64(50)):
        assert tillsim.scenario_from_dict(field(field__width_m=value)).to_dict()["field"]["width_m"] == 50
    with pytest.raises(tillsim.InputError, match=r"got the boolean true"):
        tillsim.scenario_from_dict(field(field__width_m=numpy.bool_(True)))


@pytest.mark.parametrize("value,named", [
    (1j, "complex"),
    (b"50", "bytes"),
    ("numpy.complex128(50)", "numpy.complex128"),             # no longer its real part, silently
    ("numpy.datetime64(5, 'ns')", "numpy.datetime64"),        # no longer the integer 5
    ("numpy.array([1j])", "numpy.ndarray of complex128"),
    ("numpy.array([b'x'])", "numpy.ndarray of bytes8"),
])
def test_a_value_no_key_can_take_names_its_type(value, named):
    numpy = pytest.importorskip("numpy")
    if isinstance(value, str):
        value = eval(value, {"numpy": numpy})
    with pytest.raises(TypeError) as e:
        tillsim.scenario_from_dict(field(field__width_m=value))
    assert str(e.value).startswith("field.width_m: a value must be") and f"(got {named})" in str(e.value)


def test_a_failing_conversion_names_the_key():
    # A number whose own __float__ or __index__ raises: the place named, the cause kept.
    for value, why in ((FloatRaises(), "no float"), (IndexRaises(), "no index")):
        with pytest.raises(TypeError, match=r"^field.width_m: .* could not be read as a number: " + why):
            tillsim.scenario_from_dict(field(field__width_m=value))


def test_an_int_too_long_to_print_names_the_key():
    # Python prints no int of more than 4300 digits, and no key takes one (hand: 10**5000 needs
    # ceil(5000 log2 10) = 16610 bits).
    with pytest.raises(ValueError, match=r"^field.width_m: an int of 16610 bits, too long to print"):
        tillsim.scenario_from_dict(field(field__width_m=10**5000))


def test_a_str_utf8_cannot_hold_names_the_key():
    # A lone surrogate is no text: refused where it is, in a value, a dict key, a set key, a name.
    d = field()
    d["name"] = "plot \udcff"
    with pytest.raises(ValueError, match=r"^name: the str holds a lone surrogate \(U\+DCFF at 5\)"):
        tillsim.scenario_from_dict(d)
    d = field()
    d["field"]["width\ud800"] = 3
    with pytest.raises(ValueError, match=r"^field: the key holds a lone surrogate \(U\+D800 at 5\)"):
        tillsim.scenario_from_dict(d)
    with pytest.raises(ValueError, match=r"^set: the key holds a lone surrogate"):
        tillsim.load_scenario("scenarios/paper/default.yaml", set={"field.width_m\udcff": 35})
    with pytest.raises(ValueError, match=r"^field.width_m: the str holds a lone surrogate"):
        tillsim.load_scenario("scenarios/paper/default.yaml", set={"field.width_m": "\udcff"})
    with pytest.raises(ValueError, match=r"^name: the str holds a lone surrogate"):
        tillsim.scenario_from_dict(field(), name="\udcff")
    with pytest.raises(TypeError, match=r"^name: must be a str \(got int\)"):
        tillsim.scenario_from_dict(field(), name=3)


def test_a_path_is_what_open_takes(tmp_path):
    # bytes and os.PathLike name the file as a str does (os.fsdecode); the messages show the str.
    want = tillsim.load_scenario("scenarios/paper/mixed.yaml")
    for path in (b"scenarios/paper/mixed.yaml", pathlib.Path("scenarios/paper/mixed.yaml")):
        s = tillsim.load_scenario(path)
        assert s.source == "scenarios/paper/mixed.yaml" and s.hash == want.hash
    with pytest.raises(tillsim.InputError) as e:
        tillsim.load_scenario(bytes(tmp_path / "none.yaml"))
    assert e.value.file == str(tmp_path / "none.yaml")
    assert str(e.value).startswith(str(tmp_path / "none.yaml") + ": cannot open")
    rows = tillsim.sweep(b"scenarios/sweeps/ratio-methods.yaml")
    assert len(rows) == len(tillsim.sweep("scenarios/sweeps/ratio-methods.yaml"))


def test_a_path_that_is_no_file_name_is_an_input_error(tmp_path):
    # A name that is not UTF-8 (os.listdir gives b'\xff' as '\udcff') cannot be held by
    # summary.json, as a scenario's own file keys cannot: refused naming the file, before it is read.
    (tmp_path / os.fsdecode(b"\xff.yaml")).write_text((ROOT / "scenarios/paper/mixed.yaml").read_text())
    for path in (str(tmp_path / "\udcff.yaml"), bytes(tmp_path) + b"/\xff.yaml"):
        with pytest.raises(tillsim.InputError) as e:
            tillsim.load_scenario(path)
        assert e.value.file == str(tmp_path / "\udcff.yaml")
        assert e.value.message == "the file's name is not UTF-8 (byte 0xFF): tillsim reads files whose names are UTF-8"
        assert "\\xff.yaml: the file's name is not UTF-8" in str(e.value)
    # A NUL would end the name early and open another file, as open() refuses it.
    with pytest.raises(tillsim.InputError, match=r"the file's name holds a NUL byte") as e:
        tillsim.load_scenario("scenarios/paper/mixed.yaml\x00junk")
    assert e.value.file == "scenarios/paper/mixed.yaml\x00junk"
    with pytest.raises(tillsim.InputError, match=r"the file's name holds a NUL byte"):
        tillsim.sweep("scenarios/sweeps/ratio-methods.yaml\x00")
    for bad in (3, None, ["scenarios/paper/mixed.yaml"]):
        with pytest.raises(TypeError, match=r"^path: must be a str, bytes or os.PathLike \(got "):
            tillsim.load_scenario(bad)
        with pytest.raises(TypeError, match=r"^sweep: must be a dict, or a str, bytes or os.PathLike \(got "):
            tillsim.sweep(bad)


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
