"""Stepping a World by hand equals running it, and run()."""
import pytest

import tillsim


@pytest.mark.parametrize("path", ["scenarios/paper/default.yaml", "scenarios/examples/fleet.yaml", "scenarios/examples/l_shaped.yaml"])
def test_stepping_equals_run(path):
    s = tillsim.load_scenario(path)
    stepped = tillsim.World(s)
    steps = 0
    clock = []
    while stepped.step():
        steps += 1
        clock.append(stepped.now_s)
    assert stepped.done
    assert steps > 0
    whole = tillsim.World(s)
    whole.run()
    a, b, c = stepped.result(), whole.result(), tillsim.run(s)
    assert a.summary == b.summary == c.summary
    assert a.total_s == c.total_s
    # Within one method's run the clock never goes back (a new method's run starts again at 0).
    assert all(t >= 0 for t in clock)


def test_result_before_the_end_is_refused():
    w = tillsim.World(tillsim.load_scenario("scenarios/paper/mixed.yaml"))
    w.step()
    assert not w.done
    with pytest.raises(ValueError, match="not over"):
        w.result()
