"""Stand-ins for data read from the environment: ``isinstance(x, Task)`` is False of a
reading (a sensor event's value, a snapshot of a behavior computed from readings by known
functions), which the FSA idiom of fig. 6 (``if isinstance(r, Task): return r``) needs;
of anything a user's function made, it is refused (the value may be a task)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from frob_spec import (
    Evaluator,
    HeadingControl,
    Task,
    WheelControl,
    after,
    both,
    holds,
    lift,
    lift_t,
    mk_task,
    sensor,
    sensor_event,
    spec,
    task,
    wait,
)

S = HeadingControl.set_speed(0.3)
W = WheelControl.set_wheel_speeds((0.2, 0.2))
CLASH = both(lift_t(S).till(after(0.2)), lift_t(W).till(after(0.2)))  # a conflict


def conflict(t: Any, tmp_path: Path) -> Any:
    got = check_spec(spec(t, name="t"), "t", CheckOptions(out=tmp_path))
    return next(r for r in got if r.property == "no effector conflict")


def branching_on(first: Any) -> Any:
    @task
    def body() -> Any:
        x = yield first
        if isinstance(x, Task):  # the FSA idiom: a transition to the task it names
            yield CLASH
        yield lift_t(S).till(after(0.1))

    return body()


def test_a_snapshot_of_readings_is_no_task(tmp_path: Path) -> None:
    x = sensor("x")
    reading = lift(len, sensor("targets")) + abs(x)
    t = branching_on(mk_task(None, holds(x > 1).snapshot_(reading)))
    assert conflict(t, tmp_path).verdict == "PROVEN"


def test_an_event_from_the_environment_carries_no_task(tmp_path: Path) -> None:
    assert conflict(branching_on(wait(sensor_event("e"))), tmp_path).verdict == "PROVEN"


def test_what_a_users_function_makes_of_a_reading_may_be_a_task(tmp_path: Path) -> None:
    # the behavior's value is a task whenever x > 1: the run takes the branch
    made = lift(lambda v: CLASH if v > 1 else 0, sensor("x"))
    t = branching_on(mk_task(None, holds(sensor("x") > 1).snapshot_(made)))
    ev = Evaluator(t, dt=0.01)
    assert any(ev.step({"x": 2}).conflicts for _ in range(40))
    r = conflict(t, tmp_path / "b")
    assert r.verdict != "PROVEN"
    assert "computes with a task result" in r.reason
    # the same through an event's map
    mapped = branching_on(wait(sensor_event("e").map(lambda v: CLASH)))
    assert conflict(mapped, tmp_path / "c").verdict != "PROVEN"


def test_the_distance_to_a_reading_is_a_stand_in_too(tmp_path: Path) -> None:
    from frob_spec import Odometry, deadline, snapshot_now
    from frob_spec.primitives import distance, move

    @task
    def back_home() -> Any:
        p = yield snapshot_now(Odometry.position)
        yield move(distance(p, (0.0, 0.0)))  # a size the checker does not track

    got = {r.property: r for r in check_spec(spec(back_home(), name="t",
                                                  properties=[deadline(5, "d")]), "t",
                                             CheckOptions(out=tmp_path))}
    assert got["no effector conflict"].verdict == "PROVEN"
    assert got["d"].verdict != "PROVEN"  # how far it goes is not known
    assert distance((3.0, 4.0), (0.0, 0.0)) == 5.0



def test_a_refusal_the_users_code_catches_still_refuses(tmp_path: Path) -> None:
    # int() of a stand-in refuses (it cannot pick a number); a user's `except Exception`
    # around it caught the refusal and the replay went on down the handler only: PROVEN,
    # while every run takes the other way and drives two writers at once
    from frob_spec import snapshot_now

    @task
    def careful() -> Any:
        x = yield snapshot_now(sensor("x"))
        try:
            int(x)
            yield CLASH  # what every run does
        except Exception:
            yield lift_t(S).till(after(0.2))

    ev = Evaluator(careful(), dt=0.01)
    assert any(ev.step({"x": 1}).conflicts for _ in range(30))
    r = conflict(careful(), tmp_path)
    assert r.verdict != "PROVEN"
    assert "computes with a task result" in r.reason

    @task
    def made() -> Any:
        x = yield snapshot_now(sensor("x"))
        return 1 if _safe_int(x) else 0  # a helper that swallows the refusal

    def _safe_int(v: Any) -> bool:
        try:
            return int(v) >= 0
        except Exception:
            return False

    t = made().then(lambda v: CLASH if v == 1 else lift_t(S).till(after(0.2)))
    assert conflict(t, tmp_path / "b").verdict != "PROVEN"


def _reads(how: Any) -> Any:
    @task
    def reader() -> Any:
        v = yield wait(sensor_event("seen"))
        how(v)
        yield wait(after(0.1))

    return reader()


@pytest.mark.parametrize(("how", "said"), [
    (lambda v: tuple(v), "unpacks or iterates it, and how many items it has is not known"),
    (lambda v: f"{v}", "formats it as text"),
    (lambda v: len(v), "asks its length"),
    (lambda v: {v}, "as a dict key or a set member"),
    (lambda v: int(v), "reads it as one whole number"),
    (lambda v: str(v), "reads it as text"),
], ids=["unpack", "f-string", "len", "set", "int", "str"])
def test_a_refusal_says_what_the_code_did_with_the_stand_in(how: Any, said: str,
                                                              tmp_path: Path) -> None:
    r = conflict(_reads(how), tmp_path)
    assert r.verdict == "UNKNOWN" and "does not track: line" in r.reason, r.reason
    assert said in r.reason, r.reason


def test_a_stand_in_divides_as_a_number_would() -> None:
    from frob_spec.explore import Unknown
    from frob_spec.interval import Interval

    class Never:
        def decide(self) -> bool:
            raise AssertionError("forked")

    class Zero:  # a decider that asks for the fork (as a set_state's application does)
        forks_on_zero = True

        def decide(self) -> bool:
            return True

    with pytest.raises(ZeroDivisionError):
        _ = Unknown(Never()) / 0
    with pytest.raises(ZeroDivisionError):
        _ = Unknown(Never()) % 0
    with pytest.raises(ZeroDivisionError):  # the way where the divisor is 0
        _ = 1.0 / Unknown(Zero())
    with pytest.raises(ZeroDivisionError):
        _ = 7 // Unknown(Zero(), bounds=Interval(-1.0, 1.0))
    # an interval without 0 decides it: no fork; nor where the decider does not ask
    assert isinstance(1.0 / Unknown(Zero(), bounds=Interval(0.5, 2.0)), Unknown)
    assert isinstance(Unknown(Never()) / 2, Unknown)
    assert isinstance(1.0 / Unknown(Never()), Unknown)
