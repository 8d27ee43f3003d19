"""The boundary: the GIL released while computing, Ctrl-C stopping the work, a panic
arriving as RuntimeError."""

import os
import signal
import threading
import time

import pytest

import scorelife
from scorelife import _core


def test_a_rust_panic_is_runtime_error():
    with pytest.raises(RuntimeError, match="internal error \\(a Rust panic\\)"):
        _core._panic()
    try:
        _core._panic()
    except Exception as e:  # an `except Exception` sees it
        assert isinstance(e, RuntimeError)
    # and the package goes on working
    assert scorelife.curve(scorelife.Params(order=3, samples=10, horizon=10))["nodes"].shape == (9, 2)


def test_the_gil_is_released_while_computing():
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    thread = threading.Thread(target=tick)
    thread.start()
    try:
        started = time.perf_counter()
        scorelife.basin(scorelife.Params(horizon=60), cells=(6, 6), steps=100)
        elapsed = time.perf_counter() - started
    finally:
        stop.set()
        thread.join()
    during = [t for t in ticks if started < t < started + elapsed]
    assert elapsed > 0.2, "the work was too short to tell"
    # the other thread ran all along, not only between calls
    assert len(during) > elapsed / 0.005 / 4


@pytest.fixture
def interruptible():
    """Python's own SIGINT handler (KeyboardInterrupt), also where the process was started
    with SIGINT ignored (a background job)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def test_ctrl_c_stops_the_work(interruptible):
    assert threading.current_thread() is threading.main_thread()
    params = scorelife.Params()
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            # minutes of work: 2 x 40 x 40 episodes of up to 500 steps
            scorelife.basin(params, cells=(40, 40))
    finally:
        timer.cancel()
    assert time.perf_counter() - started < 10
    # a controller interrupted mid-decision asks for reset()
    # an expansion of 2^22 + 1 nodes: seconds of rollouts, stopped between their chunks
    controller = scorelife.Controller(scorelife.Params(preset="exact-paper", order=22, replan=10))
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            controller.act([0.0, 0.0, 0.0, 0.0])
    finally:
        timer.cancel()
    assert time.perf_counter() - started < 10
    with pytest.raises(RuntimeError, match="reset"):
        controller.act([0.0, 0.0, 0.0, 0.0])
