"""Random nested dicts of the schema's keys and values of every type (fuzz_values.py, NumPy's
included): scenario_from_dict gives a scenario or raises InputError (or TypeError for a value no
key can take, ValueError for a str UTF-8 cannot hold), never anything else, and never crashes.
Seeded, so a failure is the same on every run."""
import random
import warnings

import pytest

import tillsim
from fuzz_values import values

VALUES = values()


def key_paths(tree, prefix=""):
    for k, v in tree.items():
        path = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            yield from key_paths(v, path + ".")
        else:
            yield path


PATHS = sorted(set(key_paths(tillsim.load_scenario("scenarios/paper/default.yaml").to_dict())))


def random_dict(rng):
    d = {"schema_version": rng.choice([1, 1, 1, 2, "1", 1.0])}
    for _ in range(rng.randint(0, 12)):
        path = rng.choice(PATHS + ["fleet", "nonsense.key", "field"]).split(".")
        if rng.random() < 0.1:
            path[-1] += "x"  # a misspelt key
        node = d
        for part in path[:-1]:
            nxt = node.setdefault(part, {})
            if not isinstance(nxt, dict):
                break
            node = nxt
        else:
            v = rng.choice(VALUES)
            if path[-1] == "fleet" and rng.random() < 0.5:
                v = [{"count": rng.choice([1, 2, 0, "2", 2.0]), "tractor": {"min_turn_radius_m": rng.choice(VALUES)}}]
            node[path[-1]] = v
    return d


@pytest.mark.parametrize("seed", range(8))
def test_random_dicts(seed):
    rng = random.Random(seed)
    for _ in range(150):
        d = random_dict(rng)
        with warnings.catch_warnings():
            # No value is changed silently (NumPy's ComplexWarning, a DeprecationWarning): tillsim's
            # own warning of keys a run does not read is the only one.
            warnings.simplefilter("error")
            warnings.simplefilter("ignore", UserWarning)
            try:
                tillsim.scenario_from_dict(d)
            except tillsim.InputError as e:
                assert e.problems and all(p["file"] == "<dict>" for p in e.problems)
            except (TypeError, ValueError):
                pass
