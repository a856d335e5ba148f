"""The time guard of stages that run the user's Python (``frob_spec.limits.time_limit``)
and the one rule for a tick's length (issue 11)."""

from __future__ import annotations

import contextlib
import gc
import signal
import sys
import threading
import time
import weakref
from typing import Any

import pytest

from frob_spec.limits import MAX_DT, MIN_DT, StageTimeout, dt_problem, time_limit


@pytest.fixture(autouse=True)
def _no_collector() -> Any:
    """No garbage collection while these timers run: an alarm that lands inside a
    collector's callback (hypothesis times every collection) is held off until 50 ms
    later, which would move the exact instants these tests measure."""
    was = gc.isenabled()
    gc.disable()
    yield
    if was:
        gc.enable()


def spin_forever() -> None:
    n = 0
    while True:  # the line a timeout names
        n += 1


def test_a_python_loop_ends_as_a_timeout_naming_the_stage_and_the_line() -> None:
    t0 = time.perf_counter()
    with pytest.raises(StageTimeout) as info, time_limit(0.2, stage="lowering"):
        spin_forever()
    assert 0.2 <= time.perf_counter() - t0 < 2.0
    e = info.value
    assert e.message == "lowering ran out of time (0.2 s)" and e.stage == "lowering"
    assert e.where is not None and e.where[0] == __file__
    assert e.where[1] in range(spin_forever.__code__.co_firstlineno,
                               spin_forever.__code__.co_firstlineno + 4)


def test_code_that_swallows_exceptions_is_still_stopped() -> None:
    def stubborn() -> None:
        while True:
            with contextlib.suppress(Exception):  # the point: it swallows all it can
                time.sleep(0.01)

    with pytest.raises(StageTimeout), time_limit(0.1, stage="importing"):
        stubborn()


def test_a_block_that_ends_in_time_is_untouched_and_leaves_no_timer() -> None:
    before = signal.getsignal(signal.SIGALRM)
    with time_limit(5.0, stage="quick"):
        x = sum(range(1000))
    assert x == 499500
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    assert signal.getsignal(signal.SIGALRM) is before


def test_the_nearest_deadline_fires_and_the_outermost_expired_limit_owns_it() -> None:
    with pytest.raises(StageTimeout) as inner, time_limit(5.0, stage="outer"), \
            time_limit(0.1, stage="inner"):
        spin_forever()
    assert inner.value.stage == "inner"
    with pytest.raises(StageTimeout) as outer, time_limit(0.1, stage="outer"), \
            time_limit(5.0, stage="inner"):
        spin_forever()
    assert outer.value.stage == "outer"
    # the outer limit still holds after an inner one ended in time
    with pytest.raises(StageTimeout) as later, time_limit(0.3, stage="outer"):
        with time_limit(5.0, stage="inner"):
            pass
        spin_forever()
    assert later.value.stage == "outer"


def test_a_timer_someone_else_set_still_fires() -> None:
    fired: list[int] = []

    def theirs(signum: int, frame: Any) -> None:
        fired.append(signum)

    old = signal.signal(signal.SIGALRM, theirs)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        with time_limit(5.0, stage="ours"):
            time.sleep(0.05)
        assert signal.getsignal(signal.SIGALRM) is theirs
        assert 0 < signal.getitimer(signal.ITIMER_REAL)[0] <= 0.3
        time.sleep(0.5)
        assert fired == [signal.SIGALRM]
        fired.clear()
        # and theirs fires even while ours runs, if it comes first
        signal.setitimer(signal.ITIMER_REAL, 0.1)
        with time_limit(5.0, stage="ours"):
            time.sleep(0.3)
        assert fired == [signal.SIGALRM]
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


def test_outside_the_main_thread_the_block_runs_unbounded() -> None:
    done: list[bool] = []

    def work() -> None:
        with time_limit(0.01, stage="elsewhere"):
            time.sleep(0.1)
        done.append(True)

    t = threading.Thread(target=work)
    t.start()
    t.join()
    assert done == [True]


def test_no_limit_is_no_limit() -> None:
    with time_limit(None, stage="x"), time_limit(float("inf"), stage="y"):
        time.sleep(0.01)
    with pytest.raises(ValueError), time_limit(0, stage="z"):
        pass


@pytest.mark.parametrize(("dt", "ok"), [(MIN_DT, True), (MAX_DT, True), (0.01, True),
                                        (MIN_DT / 2, False), (1e-9, False), (MAX_DT * 1.01, False),
                                        (float("nan"), False), (True, False), ("0.01", False)])
def test_one_rule_for_the_tick(dt: Any, ok: bool) -> None:
    assert (dt_problem(dt) is None) == ok


def test_an_alarm_inside_a_ctypes_call_is_the_stage_timeout() -> None:
    """ctypes turns an exception raised while it converts an argument into its own
    ArgumentError, with no chain (as in the solver's bindings): still a timeout."""
    import ctypes
    import time as _time

    from frob_spec.limits import StageTimeout, time_limit

    class Slow:
        def from_param(self, v: object) -> int:
            _time.sleep(5)
            return 1

    f = ctypes.pythonapi.Py_IncRef
    old = f.argtypes
    try:
        f.argtypes = [Slow()]
        with pytest.raises(StageTimeout), time_limit(0.2, stage="lowering"):
            f(1)
    finally:
        f.argtypes = old


def test_the_alarm_waits_until_the_solver_bindings_return() -> None:
    """Raised inside a solver's Python bindings (a constructor, a ``__del__`` run by the
    collector) the alarm would leave a half-made object or be lost: it is held off there,
    and lands once the code is back outside them."""
    # the bindings record their own end: the alarm may land on the very next line out of
    # them (it fires again every 50 ms, and 0.4 s lies on that grid), so a record made out
    # there could be beaten by it
    scope: dict[str, Any] = {"time": time}
    exec(compile("def in_bindings(seconds, ended):\n"
                 "    t0 = time.monotonic()\n"
                 "    while time.monotonic() - t0 < seconds:\n"
                 "        pass\n"
                 "    ended.append(time.monotonic())\n", "/site-packages/z3/z3.py", "exec"),
         scope)
    ended: list[float] = []
    t0 = time.monotonic()
    with pytest.raises(StageTimeout), time_limit(0.1, stage="lowering"):
        scope["in_bindings"](0.4, ended)  # past the deadline, and not interrupted
        spin_forever()
    assert ended and ended[0] - t0 >= 0.4
    assert time.monotonic() - t0 < 2.0


@pytest.mark.parametrize("where", ["collector callback", "finaliser", "weakref callback"])
def test_the_alarm_is_held_off_where_an_exception_would_be_lost(where: str) -> None:
    """A collector's callback (a test runner may time every collection), a ``__del__`` and
    a weakref callback are where an exception goes to ``sys.unraisablehook`` and nowhere
    else: the alarm waits until the code is out of them (or, landed there, is kept from the
    hook and fires again), and is then the stage's timeout, with nothing reported."""
    lost: list[object] = []

    def busy(seconds: float) -> None:
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            pass

    def callback(phase: str, info: dict[str, int]) -> None:
        if phase == "start":
            busy(0.3)

    class Doomed:
        def __del__(self) -> None:
            busy(0.3)

    old_hook = sys.unraisablehook
    sys.unraisablehook = lost.append
    try:
        with pytest.raises(StageTimeout), time_limit(0.1, stage="lowering"):
            if where == "finaliser":
                Doomed()  # dropped at once: its __del__ runs past the deadline
            elif where == "weakref callback":
                target = Doomed.__new__(Doomed)
                Doomed.__del__ = lambda self: None  # type: ignore[method-assign]
                ref = weakref.ref(target, lambda _: busy(0.3))
                del target  # the callback runs past the deadline
                assert ref() is None
            else:
                gc.callbacks.append(callback)
                try:
                    gc.collect()
                finally:
                    gc.callbacks.remove(callback)
            spin_forever()
    finally:
        sys.unraisablehook = old_hook
    assert lost == []
