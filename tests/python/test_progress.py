"""Progress to a Python callable: events per Ipopt iteration, a raising callable or Ctrl-C stops
the solve cleanly with a status, and the GIL is released during the solve."""

import os
import signal
import sys
import threading
import time

import pytest

import invoc


def test_iteration_events(examples):
    events = []
    r = invoc.solve(examples / "planar-reach.yaml", progress=events.append)
    iterations = [e["iteration"] for e in events if e["kind"] == "iteration"]
    # One event per Ipopt iteration, 0 (the starting point) to the last.
    assert iterations == list(range(r.iterations + 1))
    assert any(e["kind"] == "stage" and e["stage"] == "solve" for e in events)


def test_raising_callback_stops_the_solve(examples):
    class Stop(Exception):
        pass

    seen = []

    def progress(event):
        if event["kind"] == "iteration":
            seen.append(event["iteration"])
            if event["iteration"] == 2:
                raise Stop("enough")

    r = invoc.solve(examples / "reach-minjerk.yaml", progress=progress)
    assert r.status == "user_stop"
    assert isinstance(r.stopped_by, Stop) and str(r.stopped_by) == "enough"
    assert seen == [0, 1, 2]          # no call after the exception
    assert r.motion.q.shape[0] == len(r.motion)  # the last iterate's motion is there
    # The module is usable afterwards: the next solve converges.
    assert invoc.solve(examples / "planar-reach.yaml").solved


def test_false_stops_the_solve(examples):
    r = invoc.solve(examples / "reach-minjerk.yaml",
                    progress=lambda e: not (e["kind"] == "iteration" and e["iteration"] == 1))
    assert r.status == "user_stop"
    assert isinstance(r.stopped_by, RuntimeError)


def test_ctrl_c_stops_the_solve(examples):
    def progress(event):
        if event["kind"] == "iteration" and event["iteration"] == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C in a terminal or a notebook

    r = invoc.solve(examples / "reach-minjerk.yaml", progress=progress)
    assert r.status == "user_stop"
    assert isinstance(r.stopped_by, KeyboardInterrupt)
    assert r.iterations <= 2


def test_identify_stops_too(examples):
    def progress(event):
        if event["kind"] == "iteration" and event["iteration"] == 1:
            raise ValueError("stop")

    r = invoc.identify(examples / "identify-planar.yaml", progress=progress)
    assert r.status == "user_stop" and not r.converged
    assert isinstance(r.stopped_by, ValueError)


def test_sweep_stop_raises(examples):
    def progress(event):
        if event["kind"] == "run":
            raise KeyError("first run done")

    with pytest.raises(KeyError):
        invoc.sweep(examples / "identify-planar.yaml", inits=3, init="vertices", progress=progress)


def test_gil_is_released_during_a_solve(examples):
    """A solve in a thread does not block another Python thread.

    With a switch interval far above the solve's length, a thread that held the GIL through the
    solve would never hand it over, and the counting thread could not count between the solve's
    first and last Ipopt iterations. The counter sleeps between counts (releasing the GIL) so
    that the solve's callbacks can take it."""
    counter = [0]
    done = threading.Event()
    at_iteration = []

    def progress(event):
        if event["kind"] == "iteration":
            at_iteration.append(counter[0])

    def count():
        while not done.is_set():
            counter[0] += 1
            time.sleep(0.0002)

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        counting = threading.Thread(target=count)
        counting.start()
        solving = threading.Thread(
            target=lambda: invoc.solve(examples / "reach-minjerk.yaml", progress=progress))
        solving.start()
        solving.join()
        done.set()
        counting.join()
    finally:
        sys.setswitchinterval(old)
    assert len(at_iteration) > 5
    assert at_iteration[-1] > at_iteration[0]
