"""Task exceptions in the checker: raised, propagated, caught, aborting parallel work."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from frob_spec import (
    TaskException,
    WheelControl,
    after,
    both,
    catch,
    deadline,
    fail,
    lift_t,
    not_before,
    occurs_within,
    sensor_event,
    spec,
    task,
    wait,
)

A, B = sensor_event("a"), sensor_event("b")
W = WheelControl.set_wheel_speeds((0.2, 0.2))


class Dropped(TaskException):
    """The object slipped out of the gripper."""


@task
def risky() -> Any:
    x = yield wait(A.tag("ok") | B.tag("bad"))
    if x == "bad":
        raise Dropped()
    yield wait(after(1))


@task
def guarded() -> Any:
    try:
        yield risky()
    except Dropped:
        yield lift_t(W).till(after(0.5))  # the handler drives the wheels
    return "ok"


def results(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


def test_only_the_handler_path_conflicts(tmp_path: Path) -> None:
    # b after a: the handler never runs, so its wheels never meet the other branch's
    late_b = [occurs_within(A, 0.1, 0.2), not_before(B, 0.5)]
    r = results(both(guarded(), lift_t(W).till(after(0.3))), tmp_path, assumptions=late_b)
    assert r["no effector conflict"].verdict == "PROVEN"
    # b may come first: the exception is caught and the handler's wheels clash
    either = [occurs_within(A, 0.1, 0.2), occurs_within(B, 0.1, 0.2)]
    r = results(both(guarded(), lift_t(W).till(after(0.3))), tmp_path, assumptions=either)
    assert r["no effector conflict"].verdict == "VIOLATED"


@pytest.mark.parametrize(("limit", "verdict"), [(1.2, "PROVEN"), (1.1, "VIOLATED")])
def test_the_worst_case_covers_the_handler(tmp_path: Path, limit: float, verdict: str) -> None:
    # a (0.1 s) then 1 s of waiting, or b (0.1..0.2 s) then the 0.5 s handler: at most 1.1 s
    r = results(guarded(), tmp_path, assumptions=[occurs_within(A, 0.1, 0.1),
                                                  occurs_within(B, 0.1, 0.2)],
                properties=[deadline(limit - 0.1, "d")])["d"]
    assert r.verdict == verdict
    assert r.details["worst_case_seconds"] == pytest.approx(1.1)


def test_an_exception_aborts_the_parallel_branch(tmp_path: Path) -> None:
    r = results(both(fail(Dropped()), lift_t(W)), tmp_path, properties=[deadline(0.5, "d")])
    assert r["d"].verdict == "PROVEN"
    assert r["d"].details["worst_case_seconds"] == 0.0


def test_catch_runs_the_handler_in_place(tmp_path: Path) -> None:
    t = catch(fail(Dropped()), Dropped, lambda e: wait(after(1)))
    r = results(t, tmp_path, properties=[deadline(1, "d")])
    assert r["d"].verdict == "PROVEN"
    assert r["d"].details["worst_case_seconds"] == pytest.approx(1.0)



def test_the_class_of_a_caught_exception_is_read_while_a_results_is_refused(
        tmp_path: Path) -> None:
    # type(e) of ``except ... as e`` is of an exception object, never of a stand-in; type()
    # of a task's result has no answer the checker may give
    @task
    def named_after_what_failed() -> Any:
        v = yield wait(A)
        try:
            yield risky()
        except Dropped as e:
            yield lift_t(W).till(after(0.1))
            return (v, type(e).__name__)
        return (v, "ok")

    @task
    def class_of_a_result() -> Any:
        v = yield wait(A)
        if type(v) is int:
            yield lift_t(W).till(after(0.1))

    got = results(named_after_what_failed(), tmp_path / "a")
    assert got["no effector conflict"].verdict == "PROVEN"
    got = results(class_of_a_result(), tmp_path / "b")
    assert got["no effector conflict"].verdict == "UNKNOWN"
    assert "not track" in got["no effector conflict"].reason
