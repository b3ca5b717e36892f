"""Every argument of every public function, and every key of a scenario or sweep dict, given values
of every Python type (fuzz_values.py): each call succeeds or raises one of the documented errors,
tillsim.InputError, ValueError or TypeError; never a crash, never another exception, never a
warning of a value silently changed (NumPy's ComplexWarning, a DeprecationWarning). Seeded, so a
failure is the same on every run; the message names the call."""
import random
import warnings

import pytest

import tillsim
from fuzz_values import values

MIXED = "scenarios/paper/mixed.yaml"
# A small field (quick to run and to search) and its stochastic twin with three replications.
SMALL = {"schema_version": 1, "field": {"width_m": 20, "length_m": 30, "headland_m": 7}, "plan": {"peripheral": "mixed"}}
STOCHASTIC = {**SMALL, "time_model": {"kind": "paper", "stochastic": {"replications": 3, "seed": 1}}}
# For headland: an 8 m x 10 m field, whose search simulates 49 widths a method (0.1 s).
TINY = {"schema_version": 1, "field": {"width_m": 8, "length_m": 10, "headland_m": 3}, "plan": {"peripheral": "mixed"}}
SWEEP = {"schema_version": 1, "scenario": MIXED, "axes": {"field.headland_m": [6, 7]}}
KEYS = ["field.width_m", "field.length_m", "field.headland_m", "field.boundary_m", "plan.peripheral", "plan.driving_angle_deg",
        "tractor.min_turn_radius_m", "implement.width_m", "time_model.stochastic.replications", "name", "fleet", "nonsense"]
DOCUMENTED = (tillsim.InputError, ValueError, TypeError)


def scenarios():
    return {"mixed": tillsim.load_scenario(MIXED), "small": tillsim.scenario_from_dict(SMALL),
            "stochastic": tillsim.scenario_from_dict(STOCHASTIC), "tiny": tillsim.scenario_from_dict(TINY)}


def call(what, f, *args, **kwargs):
    """f(*args, **kwargs): its value, or None for a documented error; anything else fails the test,
    naming the call."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", UserWarning)  # tillsim's own: keys a run does not read
        try:
            return f(*args, **kwargs)
        except DOCUMENTED:
            return None
        except BaseException as e:  # noqa: B902 - anything else is the finding
            pytest.fail(f"{what}{args!r:.300} {kwargs!r:.300} raised {type(e).__name__}: {e!s:.300}")


def some(rng, pool, good, p_good=0.3):
    """A good value with probability p_good, else any value."""
    return rng.choice(good) if rng.random() < p_good else rng.choice(pool)


def set_of(rng, pool):
    return {rng.choice(KEYS): rng.choice(pool) for _ in range(rng.randint(1, 2))}


def nested(rng, pool, base):
    """`base` (a dict) with one key path given a value of any type."""
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in base.items()}
    path = rng.choice(KEYS + ["scenario", "axes", "axes.field.width_m", "schema_version", "set", "outputs"]).split(".")
    node = d
    for part in path[:-1]:
        node = node.setdefault(part, {}) if isinstance(node.get(part, {}), dict) else {}
    node[path[-1]] = rng.choice(pool)
    return d


def fuzz_once(rng, s):
    """One call of one function with arguments of any type."""
    pool = values()
    jobs = some(rng, pool, [1, 2, 1024])
    which = rng.randrange(10)
    if which == 0:
        call("load_scenario", tillsim.load_scenario, some(rng, pool, [MIXED]),
             set=some(rng, pool + [set_of(rng, pool)], [None]))
    elif which == 1:
        d = some(rng, pool, [SMALL, nested(rng, pool, SMALL)], 0.7)
        call("scenario_from_dict", tillsim.scenario_from_dict, d, set=some(rng, pool + [set_of(rng, pool)], [None]),
             name=some(rng, pool, ["<dict>", "x"]))
    elif which == 2:
        sc = some(rng, pool, [s["mixed"], s["stochastic"]], 0.8)
        r = call("run", tillsim.run, sc, jobs=jobs)
        if r is not None:
            assert r.total_s > 0 and r.summary["total_s"] > 0
    elif which == 3:
        w = call("World", tillsim.World, some(rng, pool, [s["small"], s["stochastic"]], 0.8), jobs=jobs)
        if w is not None:
            for _ in range(rng.randint(0, 5)):
                w.step()
            if rng.random() < 0.5:
                w.run()
                assert w.done and w.result().total_s > 0
            else:
                call("World.result", w.result)
            assert w.now_s >= 0
    elif which == 4:
        sw = some(rng, pool, [SWEEP, nested(rng, pool, SWEEP), "scenarios/sweeps/ratio-methods.yaml"], 0.7)
        call("sweep", tillsim.sweep, sw, jobs=jobs, frame=some(rng, pool, [False, True]))
    elif which == 5:
        args = {k: some(rng, pool, [v]) for k, v in (("width_m", 50.0), ("length_m", 200.0), ("headland_m", 7.0),
                                                     ("section_m", 7.0)) if rng.random() < 0.7}
        call("closed_form", tillsim.closed_form, **args)
    elif which == 6:
        args = {k: some(rng, pool, [v]) for k, v in (("radius_m", 2.65), ("interval_m", 0.7), ("step_m", 0.05))
                if rng.random() < 0.7}
        call("turn", tillsim.turn, some(rng, pool, ["omega", "u", "figure8", "v", "corner_round"], 0.5), **args)
    elif which == 7:
        call("headland", tillsim.headland, some(rng, pool, [s["tiny"]], 0.5),
             method=some(rng, pool, ["mixed", "back"], 0.3) if rng.random() < 0.9 else None)
    elif which == 8:
        # Positional arguments of any number, to every function.
        f = rng.choice([tillsim.load_scenario, tillsim.scenario_from_dict, tillsim.run, tillsim.World, tillsim.sweep,
                        tillsim.closed_form, tillsim.turn, tillsim.headland])
        call(f.__name__, f, *[rng.choice(pool) for _ in range(rng.randint(0, 5))])
    else:
        # Keyword arguments of any name.
        f = rng.choice([tillsim.load_scenario, tillsim.run, tillsim.sweep, tillsim.turn])
        call(f.__name__, f, MIXED if f is tillsim.load_scenario else s["mixed"],
             **{rng.choice(["jobs", "set", "frame", "bogus", "radius_m"]): rng.choice(pool)})


@pytest.mark.parametrize("seed", range(8))
def test_every_argument_takes_any_value(seed):
    rng = random.Random(seed)
    s = scenarios()
    for _ in range(150):
        fuzz_once(rng, s)


def test_every_value_in_every_argument_once():
    # Not left to chance: each value once in each argument of each function.
    s = scenarios()
    for v in values():
        call("load_scenario", tillsim.load_scenario, v)
        call("load_scenario set", tillsim.load_scenario, MIXED, set=v)
        call("load_scenario set value", tillsim.load_scenario, MIXED, set={"field.width_m": v})
        call("scenario_from_dict", tillsim.scenario_from_dict, v)
        call("scenario_from_dict value", tillsim.scenario_from_dict, {**SMALL, "field": {**SMALL["field"], "width_m": v}})
        call("scenario_from_dict key", tillsim.scenario_from_dict, {**SMALL, "field": {**SMALL["field"], v: 1}}
             if isinstance(v, (str, int, float, tuple, type(None))) else SMALL)
        call("scenario_from_dict set", tillsim.scenario_from_dict, SMALL, set=v)
        call("scenario_from_dict name", tillsim.scenario_from_dict, SMALL, name=v)
        call("run", tillsim.run, v)
        call("run jobs", tillsim.run, s["stochastic"], jobs=v)
        call("World", tillsim.World, v)
        call("World jobs", tillsim.World, s["stochastic"], jobs=v)
        call("sweep", tillsim.sweep, v)
        call("sweep axis", tillsim.sweep, {**SWEEP, "axes": {"field.headland_m": v}})
        call("sweep jobs", tillsim.sweep, SWEEP, jobs=v)
        call("sweep frame", tillsim.sweep, SWEEP, frame=v)
        for arg in ("width_m", "length_m", "headland_m", "section_m"):
            call("closed_form", tillsim.closed_form, **{arg: v})
        call("turn type", tillsim.turn, v)
        for arg in ("radius_m", "interval_m", "step_m"):
            call("turn", tillsim.turn, "omega", **{arg: v})
        call("headland", tillsim.headland, v)
        call("headland method", tillsim.headland, s["tiny"], method=v)
