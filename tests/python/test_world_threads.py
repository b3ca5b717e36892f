"""One World used from several threads: step() releases the GIL, so the World serialises its calls
itself. Two threads stepping one World until it is done fire every event exactly once between them,
and the result is the one-thread result exactly; reading now_s, done and result() or calling run()
while another thread steps is safe."""
import threading
import time

import pytest

import tillsim

PAPER = "scenarios/paper/default.yaml"
# A small field of its own (20 m x 30 m, the paper's machine, one method): 354 events, so that
# hundreds of trials stay quick; the paper's field (1855 events, all four methods) is in the mix.
SMALL = {"schema_version": 1, "field": {"width_m": 20, "length_m": 30, "headland_m": 7}, "plan": {"peripheral": "mixed"}}


def one_thread(scenario):
    """The total, the summary and the number of events of the world stepped on one thread."""
    w = tillsim.World(scenario)
    events = 0
    while w.step():
        events += 1
    return w.result().total_s, w.result().summary, events


def two_threads(scenario, yield_every=0):
    """The world stepped by two threads at once until done: the world, and each thread's count of
    steps that fired an event. Left alone, one thread often takes most steps; yielding the GIL every
    `yield_every` steps shares them about evenly (both ways are tried)."""
    w = tillsim.World(scenario)
    fired = [0, 0]
    failures = []
    start = threading.Barrier(2)

    def stepper(i):
        try:
            start.wait()
            while w.step():
                fired[i] += 1
                if yield_every and fired[i] % yield_every == 0:
                    time.sleep(0)
        except BaseException as e:  # noqa: B902 - reported by the test, not lost in the thread
            failures.append(e)

    threads = [threading.Thread(target=stepper, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures, failures
    return w, fired


@pytest.fixture(scope="module")
def references():
    return {"paper": one_thread(tillsim.load_scenario(PAPER)), "small": one_thread(tillsim.scenario_from_dict(SMALL))}


def test_the_paper_reference_is_the_papers_total(references):
    # docs/python.md: the paper's default field totals 15493.05 s (semi-continuous, the best).
    assert f"{references['paper'][0]:.2f}" == "15493.05"


@pytest.mark.parametrize("batch", range(10))
def test_two_threads_stepping_one_world_lose_no_step(references, batch):
    # 50 trials a batch, 500 in all; every fifth trial is the paper's field, every other one
    # shares the steps evenly.
    scenarios = {"paper": tillsim.load_scenario(PAPER), "small": tillsim.scenario_from_dict(SMALL)}
    for trial in range(50):
        name = "paper" if trial % 5 == 0 else "small"
        total_s, summary, events = references[name]
        w, fired = two_threads(scenarios[name], yield_every=16 if trial % 2 else 0)
        assert w.done
        # Each True of step() is one event fired: together the threads fired each event once.
        assert sum(fired) == events, (batch, trial, fired)
        # The total to the last bit, not approximately: the same events in the same order.
        assert w.result().total_s == total_s, (batch, trial)
        assert w.result().summary == summary
        # Once done, every further step is refused by returning False, from any thread.
        assert w.step() is False


def test_reading_and_running_while_another_thread_steps(references):
    total_s, summary, events = references["paper"]
    w = tillsim.World(tillsim.load_scenario(PAPER))
    failures = []
    fired = []
    clocks = []
    stop = threading.Event()

    def stepper():
        n = 0
        try:
            while w.step():
                n += 1
        except BaseException as e:  # noqa: B902
            failures.append(e)
        fired.append(n)

    def reader():
        try:
            while not stop.is_set():
                clocks.append(w.now_s)
                done = w.done
                try:
                    r = w.result()
                except ValueError as e:
                    # Before the end result() refuses; it was not done when it was asked.
                    assert "not over" in str(e)
                else:
                    assert r.total_s == total_s
                    assert done or w.done
        except BaseException as e:  # noqa: B902
            failures.append(e)

    def runner():
        try:
            w.run()
        except BaseException as e:  # noqa: B902
            failures.append(e)

    readers = [threading.Thread(target=reader) for _ in range(2)]
    for t in readers:
        t.start()
    steppers = [threading.Thread(target=stepper) for _ in range(2)]
    for t in steppers:
        t.start()
    run = threading.Thread(target=runner)
    run.start()
    for t in steppers + [run]:
        t.join()
    stop.set()
    for t in readers:
        t.join()
    assert not failures, failures
    assert w.done
    # run() fires the events the steppers left; the steppers' count is at most all of them.
    assert sum(fired) <= events
    assert w.result().total_s == total_s
    assert w.result().summary == summary
    assert all(t >= 0 for t in clocks)
