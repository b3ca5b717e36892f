"""`jobs` follows the command line's -j rule everywhere it is taken (run, World, sweep): an int
from 1 to 1024 threads, checked before any work; anything else is refused naming `jobs`."""
import pytest

import tillsim
from conftest import cli

numpy = pytest.importorskip("numpy")

PAPER = "scenarios/paper/mixed.yaml"
STOCHASTIC = "scenarios/examples/stochastic.yaml"
# Two points of the paper's field, enough to start the pool.
SWEEP = {"schema_version": 1, "scenario": PAPER, "axes": {"field.headland_m": [6, 7]}}


def calls(jobs):
    """Each function that takes jobs, called with it."""
    s = tillsim.load_scenario(PAPER)
    stochastic = tillsim.load_scenario(STOCHASTIC)
    return {
        "run": lambda: tillsim.run(s, jobs=jobs),
        "run stochastic": lambda: tillsim.run(stochastic, jobs=jobs),
        "World": lambda: tillsim.World(s, jobs=jobs),
        "World stochastic": lambda: tillsim.World(stochastic, jobs=jobs),
        "sweep": lambda: tillsim.sweep(SWEEP, jobs=jobs),
    }


# The command line's bound (tillsim sweep -j, tillsim run -j): 1 to 1024.
@pytest.mark.parametrize("jobs", [0, -1, 1025, 10**6, 2**64, -(2**70)])
def test_jobs_out_of_range_is_a_value_error(jobs):
    for name, call in calls(jobs).items():
        with pytest.raises(ValueError, match=r"^jobs: must be from 1 to 1024 threads") as e:
            call()
        assert not isinstance(e.value, tillsim.InputError), name


@pytest.mark.parametrize("jobs", [None, True, 2.0, "2", [2], numpy.array([2])])
def test_jobs_of_another_type_is_a_type_error(jobs):
    for name, call in calls(jobs).items():
        with pytest.raises(TypeError, match=r"^jobs: must be an int"):
            call()


def test_the_command_line_has_the_same_bound(tmp_path):
    for j in ("0", "1025"):
        p = cli("sweep", "scenarios/sweeps/ratio-methods.yaml", "--out", tmp_path / "ratio.csv", "-j", j, check=False)
        assert p.returncode == 2 and "1 to 1024" in p.stderr
        p = cli("run", PAPER, "-j", j, check=False)
        assert p.returncode == 2 and "1 to 1024" in p.stderr


def test_the_bounds_and_numpy_ints_are_taken():
    want = tillsim.run(tillsim.load_scenario(PAPER)).total_s
    for jobs in (1, 1024, numpy.int64(2)):
        assert tillsim.run(tillsim.load_scenario(PAPER), jobs=jobs).total_s == want
    # A sweep of two points on 1024 threads: the same rows as on one, to the byte (NaN included).
    many, one = tillsim.sweep(SWEEP, jobs=1024), tillsim.sweep(SWEEP, jobs=1)
    assert many.dtype == one.dtype and many.tobytes() == one.tobytes()
