"""Spawned tasks in the checker: parallel with their scope until terminated or it ends."""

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
    lift_t,
    not_before,
    receive,
    scope,
    sensor_event,
    spawn,
    spec,
    task,
    terminate,
    wait,
)
from frob_spec.trace import read_trace

W = WheelControl.set_wheel_speeds((0.2, 0.2))


def results(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


@task
def monitor_then_drive(terminate_first: bool) -> Any:
    yield spawn("monitor", lift_t(W))
    yield wait(after(1))
    if terminate_first:
        yield terminate("monitor")  # at the tick the drive starts: no overlap
    yield lift_t(W).till(after(1))
    yield terminate("monitor")


@pytest.mark.parametrize(("first", "verdict"), [(True, "PROVEN"), (False, "VIOLATED")])
def test_a_terminated_monitor_no_longer_drives(tmp_path: Path, first: bool, verdict: str) -> None:
    r = results(monitor_then_drive(first), tmp_path)["no effector conflict"]
    assert r.verdict == verdict
    if verdict == "VIOLATED":
        assert next(k["tick"] for k in read_trace(r.counterexample).ticks if k["conflicts"]) == 100


def test_spawned_tasks_end_with_their_scope(tmp_path: Path) -> None:
    t = scope(spawn("m", lift_t(W)).then(lambda _: wait(after(1)))).then(
        lambda _: lift_t(W).till(after(1)))
    r = results(t, tmp_path, properties=[deadline(2, "d")])
    assert r["no effector conflict"].verdict == "PROVEN"
    assert r["d"].verdict == "PROVEN"


def test_a_blocked_spawned_wait_is_no_deadlock_when_terminated(tmp_path: Path) -> None:
    @task
    def t() -> Any:
        yield spawn("listener", receive("never_sent"))
        yield wait(after(1))
        yield terminate("listener")

    assert results(t(), tmp_path)["no deadlock"].verdict == "PROVEN"


class Slipped(TaskException):
    """The monitored object slipped."""


@task
def watcher() -> Any:
    yield wait(sensor_event("slip"))
    raise Slipped()


@task
def carry(hold: float) -> Any:
    yield spawn("watch", watcher())
    yield wait(after(hold))
    yield terminate("watch")


@pytest.mark.parametrize(("earliest", "raised"), [(0.5, True), (1.0, False)])
def test_a_spawned_task_raises_at_its_scope(tmp_path: Path, earliest: float, raised: bool) -> None:
    # the handler drives the wheels for 1 s; a parallel writer starts at 2 s
    # the spawned task belongs to the scope around carry, so its exception is raised there
    t = both(catch(scope(carry(1.0)), Slipped, lambda e: lift_t(W).till(after(1.5))),
             wait(after(2.0)).then(lambda _: lift_t(W).till(after(0.1))))
    slip = sensor_event("slip")
    r = results(t, tmp_path, assumptions=[not_before(slip, earliest)])
    # the slip comes before the terminate at 1 s only if it may come before 1 s
    assert r["no effector conflict"].verdict == ("VIOLATED" if raised else "PROVEN")


def test_without_a_scope_the_exception_ends_the_whole_run(tmp_path: Path) -> None:
    t = both(catch(carry(1.0), Slipped, lambda e: lift_t(W).till(after(1.5))),
             wait(after(2.0)).then(lambda _: lift_t(W).till(after(0.1))))
    r = results(t, tmp_path, assumptions=[not_before(sensor_event("slip"), 0.5)],
                properties=[deadline(2.1, "d")])
    assert r["no effector conflict"].verdict == "PROVEN"  # the handler never runs
    assert r["d"].verdict == "PROVEN"


def test_a_task_spawned_by_a_spawned_task_that_raises_at_once_is_a_run(tmp_path: Path) -> None:
    # (soak seed 104515) s3, spawned by s2 at 0.05 s, raises on its spawn tick: the raise
    # cut s2 off before its own step that spawns s3, so no alternative had a run (vacuous)
    from frob_spec import WheelControl, deadline, fail, race, spawn, task

    @task
    def body() -> Any:
        yield wait(after(0.05))
        yield spawn("s2", race(lift_t(WheelControl.set_wheel_speeds((0.2, 0.2))).till(after(0.3)),
                               spawn("s3", fail(Slipped("failed")))))
        yield wait(after(1))

    got = results(body(), tmp_path, properties=[deadline(0.2, "d")])
    assert not any("vacuous" in r.reason for r in got.values())
    assert got["d"].verdict == "PROVEN"  # it fails at 0.05 s
