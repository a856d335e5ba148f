"""The task state as the checker tracks it (``checker.task_state``): a ``get_state`` reads
any value some ``set_state`` of the run may write, found by applying the writers until the
values settle, numbers that keep changing widened; what cannot be tracked so falls back to
a stand-in for any value. And the stand-ins a task is handed inside containers: each one
that may be None forks where the task tests ``is None``, and one that reaches another
replay inside an object may not branch there as if it were that replay's."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker import task_state
from checker.check import CheckOptions, check_spec
from checker.lower import Unknown, _Decider
from checker.task_state import (
    FrozenDict,
    FrozenList,
    Untrackable,
    WriterFails,
    closure,
    frozen,
    shape,
)
from frob_spec import (
    Evaluator,
    FrobError,
    HeadingControl,
    Odometry,
    Robot,
    Vision,
    WheelControl,
    after,
    both,
    deadline,
    get_state,
    interrupt,
    lift_t,
    named,
    race,
    resume,
    scope,
    set_state,
    snapshot_now,
    spawn,
    spec,
    task,
    wait,
)
from frob_spec.explore import _Abandon
from frob_spec.scripted import run

S = HeadingControl.set_speed(0.3)
W = WheelControl.set_wheel_speeds((0.2, 0.2))
CLASH = both(lift_t(S).till(after(0.2)), lift_t(W).till(after(0.2)))  # a conflict
ROBOT = Robot("r", [Odometry, Vision, HeadingControl, WheelControl])


class _Refuses:
    def decide(self) -> bool:
        raise AssertionError("branched on")


def number(none_free: bool = True) -> Unknown:
    return Unknown(_Refuses(), True, none_free)


def verdicts(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    got = check_spec(spec(t, name="t", robot=ROBOT, **kw), "t", CheckOptions(out=tmp_path))
    return {r.property: r for r in got}


def conflicts_in_run(t: Any, ticks: int = 200, **inputs: Any) -> bool:
    ev = Evaluator(t, dt=0.01)
    base = {"position": (0.0, 0.0), "heading": 0.0, **inputs}
    return any(ev.step(base).conflicts for _ in range(ticks) if not ev.done)


# -- the values ---------------------------------------------------------------------------------

def test_a_counter_in_the_state_is_widened_to_any_number() -> None:
    got = closure([], [(lambda s: (s or 0) + 1, True, None)], number)
    assert len(got) == 1 and isinstance(got[0], Unknown) and got[0].none_free


def test_a_dict_whose_counter_changes_keeps_its_other_keys() -> None:
    ws = [(lambda _: {"n": 3, "mode": "idle"}, True, None),
          (lambda s: {**s, "n": s["n"] - 1}, False, None),
          (lambda s: {**s, "mode": "busy"}, False, None)]
    got = closure([], ws, number)
    assert sorted(v["mode"] for v in got) == ["busy", "idle"]
    assert all(isinstance(v["n"], Unknown) for v in got)


def test_a_value_another_covers_is_dropped() -> None:
    # the goal as an untracked value stands for the goal None too: one value, fewer forks
    anything = Unknown(_Refuses())
    ws = [(lambda _: {"goal": None}, True, None), (lambda s: {**s, "goal": anything}, False, None)]
    got = closure([], ws, number)
    assert [shape(v) for v in got] == [shape({"goal": anything})]


def test_a_writer_that_fails_on_a_value_the_state_may_hold_is_reported() -> None:
    # the run stops there with the error: no proof may leave that out
    with pytest.raises(WriterFails, match="raises TypeError"):
        closure([], [(lambda s: s + 1, True, None), (lambda _: 2, True, None)], number)
    got = closure([], [(lambda s: s + 1, False, None), (lambda _: 2, True, None)], number)
    assert [shape(v) for v in got] in ([shape(2), shape(3)], [shape(number())])


@pytest.mark.parametrize("writer", [
    lambda s: {"k": object()},  # not plain data
    lambda s: s.update(k=1) or s,  # changes the state it was given
], ids=["object", "in-place"])
def test_what_cannot_be_tracked_is_refused(writer: Any) -> None:
    with pytest.raises(Untrackable):
        closure([{"k": 0}], [(writer, False, None)], number)


def test_a_writer_that_branches_on_the_state_is_applied_each_way() -> None:
    got = closure([{"k": number()}], [(lambda s: {"k": 1 if s["k"] > 2 else 0}, False, None)],
                  number)
    assert {shape(v) for v in got} == {shape({"k": number()})}  # 0 and 1 are covered


def test_a_writer_may_not_branch_on_a_value_of_a_replay() -> None:
    theirs = Unknown(_Decider([]), True, True)  # a snapshot the writer's task took
    with pytest.raises(Untrackable):
        closure([None], [(lambda s: 1 if theirs > 2 else 0, True, None)], number)


def test_what_a_task_reads_cannot_be_changed_in_place() -> None:
    got = frozen({"a": [1, 2], "b": (3,)}, lambda u: u)
    assert isinstance(got, FrozenDict) and isinstance(got["a"], FrozenList)
    assert {**got} == {"a": [1, 2], "b": (3,)}
    for change in (lambda: got.__setitem__("a", 1), lambda: got["a"].append(3),
                   lambda: got.update(c=1), lambda: got.pop("a")):
        with pytest.raises(_Abandon):
            change()


plain = st.recursive(st.none() | st.integers(-3, 3) | st.sampled_from(["a", "b"]),
                     lambda xs: st.tuples(xs, xs) | st.dictionaries(st.sampled_from("xyz"), xs,
                                                                     max_size=2),
                     max_leaves=6)


@settings(max_examples=150, deadline=None, derandomize=True)
@given(st.lists(plain, min_size=1, max_size=20))
def test_every_value_written_is_covered(values: list[Any]) -> None:
    # whatever the widening keeps, each value some writer makes is stood for by one of them
    ws = [(lambda _, v=v: v, True, None) for v in values]
    structures = {task_state._skeleton(v, True) for v in values}
    if len(structures) > task_state.MAX_VALUES:  # more than it keeps: left untracked
        with pytest.raises(Untrackable):
            closure([], ws, number)
        return
    got = closure([], ws, number)
    assert len(got) <= task_state.MAX_VALUES
    for v in values:
        assert any(task_state._covers(x, v) for x in got)


# -- the lowering -------------------------------------------------------------------------------

@task
def mode_then_read(slow_writer: bool) -> Any:
    yield set_state(lambda _: {"mode": "fast", "laps": 0})
    if slow_writer:
        yield wait(after(0.1))
        yield set_state(lambda s: {**s, "mode": "slow"})
    yield wait(after(0.2))
    if (yield get_state())["mode"] == "slow":
        yield CLASH
    yield set_state(lambda s: {**s, "laps": s["laps"] + 1})


def test_a_mode_kept_in_the_state_decides_the_branch(tmp_path: Path) -> None:
    r = verdicts(mode_then_read(False), tmp_path)["no effector conflict"]
    assert r.verdict == "PROVEN"
    assert not conflicts_in_run(mode_then_read(False))


def test_a_value_another_task_writes_is_one_the_read_may_see(tmp_path: Path) -> None:
    @task
    def writer() -> Any:
        yield wait(after(0.1))
        # nothing in this branch set the state before: it may be None for all the checker
        # knows (the other branch's write comes first in every run, but in another branch)
        yield set_state(lambda s: {**(s or {}), "mode": "slow"})

    @task
    def reader() -> Any:
        yield set_state(lambda _: {"mode": "fast"})
        yield wait(after(0.3))
        if (yield get_state())["mode"] == "slow":
            yield CLASH

    t = both(reader(), writer())
    assert conflicts_in_run(t)
    assert verdicts(t, tmp_path)["no effector conflict"].verdict == "VIOLATED"

    @task
    def fragile_writer() -> Any:
        yield wait(after(0.1))
        yield set_state(lambda s: {**s, "mode": "slow"})

    r = verdicts(both(reader(), fragile_writer()), tmp_path / "b")["no effector conflict"]
    assert r.verdict == "UNKNOWN"
    assert "raises TypeError" in r.reason and "None" in r.reason


def test_changing_the_state_in_place_is_no_proof(tmp_path: Path) -> None:
    @task
    def body() -> Any:
        yield set_state(lambda _: {"mode": "fast"})
        s = yield get_state()
        s["mode"] = "slow"  # the run's state changes with it
        yield wait(after(0.1))
        if (yield get_state())["mode"] == "slow":
            yield CLASH

    assert conflicts_in_run(body())
    assert verdicts(body(), tmp_path)["no effector conflict"].verdict != "PROVEN"


def test_changing_the_state_in_place_where_the_change_is_swallowed_is_no_proof(
        tmp_path: Path) -> None:
    # a task's map that changes the state: the lowering takes a refused map for an untracked
    # result, but the run's state changed all the same
    @task
    def body() -> Any:
        yield set_state(lambda _: {"mode": "fast"})
        yield get_state().map(lambda s: s.__setitem__("mode", "slow"))
        yield wait(after(0.1))
        if (yield get_state())["mode"] == "slow":
            yield CLASH

    assert conflicts_in_run(body())
    assert verdicts(body(), tmp_path)["no effector conflict"].verdict != "PROVEN"


def test_a_counter_in_the_state_lowers_as_a_cycle(tmp_path: Path) -> None:
    @task
    def body() -> Any:
        yield set_state(lambda _: 0)
        while (yield get_state()) < 3:
            yield lift_t(S).till(after(0.1))
            yield set_state(lambda n: n + 1)

    got = verdicts(body(), tmp_path)
    assert got["no effector conflict"].verdict == "PROVEN"
    assert got["no timelock"].verdict == "PROVEN"


# -- followed along the run's one thread ----------------------------------------------------------

@task
def _laps(n: int) -> Any:
    """Colbert's counter in the state: ``n`` laps of 1 s, counted down through the state."""
    yield set_state(lambda _: {"n": n})
    while (yield get_state())["n"] != 0:
        yield set_state(lambda s: {**s, "n": s["n"] - 1})
        yield lift_t(S).till(after(1))


@pytest.mark.parametrize(("seconds", "verdict"), [(3.5, "PROVEN"), (2.5, "VIOLATED")])
def test_a_counter_in_the_state_bounds_the_loop_where_one_thread_runs(
        seconds: float, verdict: str, tmp_path: Path) -> None:
    # three laps of 1 s: read along the run's one thread, the counter is each lap's value
    r = verdicts(_laps(3), tmp_path, properties=[deadline(seconds)])
    assert r[f"deadline {seconds:g}s"].verdict == verdict


@task
def _counting_down() -> Any:
    yield set_state(lambda _: 3)
    yield _step_down()


@task
def _step_down() -> Any:
    # a tail call of itself in another state is no loop back to where it began
    if (yield get_state()) > 0:
        yield set_state(lambda n: n - 1)
        yield lift_t(S).till(after(1))
        return _step_down()
    return "done"


def test_a_tail_call_in_another_state_is_followed_call_by_call(tmp_path: Path) -> None:
    r = verdicts(_counting_down(), tmp_path, properties=[deadline(3.5), deadline(2.5, "short")])
    assert r["deadline 3.5s"].verdict == "PROVEN"
    assert r["short"].verdict == "VIOLATED"


@task
def _reads_five() -> Any:
    yield set_state(lambda _: 0)
    yield wait(after(0.3))
    if (yield get_state()) == 5:
        yield CLASH


@task
def _writes_five() -> Any:
    yield wait(after(0.1))
    yield set_state(lambda _: 5)


@pytest.mark.parametrize("beside", [
    lambda r: both(r, _writes_five()),
    lambda r: both(_writes_five(), r),
    lambda r: race(r, _writes_five().then(lambda _: wait(after(5)))),
    lambda r: spawn("w", _writes_five()).then(lambda _: r),
], ids=["both", "both, left", "race", "spawn"])
def test_a_write_beside_the_thread_is_one_the_read_may_see(beside: Any, tmp_path: Path) -> None:
    t = scope(beside(_reads_five()))
    assert conflicts_in_run(t)
    assert verdicts(t, tmp_path)["no effector conflict"].verdict != "PROVEN"


@task
def _reads_five_later() -> Any:
    yield wait(after(0.3))
    if (yield get_state()) == 5:
        yield CLASH


def test_a_named_task_an_interrupt_addresses_is_not_followed(tmp_path: Path) -> None:
    # the handler writes while the body is suspended; resumed, the body reads what it wrote
    body = named("n", _reads_five_later(), on_interrupt=set_state(lambda _: 5))
    supervisor = wait(after(0.1)).then(lambda _: interrupt("n")).then(
        lambda _: wait(after(0.05))).then(lambda _: resume("n")).then(lambda _: wait(after(5)))
    t = set_state(lambda _: 0).then(lambda _: race(body, supervisor))
    assert conflicts_in_run(t)
    assert verdicts(t, tmp_path)["no effector conflict"].verdict != "PROVEN"
    # nothing addresses it: followed through, the read is the 0 written before
    quiet = set_state(lambda _: 0).then(lambda _: body)
    assert not conflicts_in_run(quiet)
    assert verdicts(quiet, tmp_path / "q")["no effector conflict"].verdict == "PROVEN"


def test_a_write_cut_off_by_a_till_leaves_the_state_not_known(tmp_path: Path) -> None:
    @task
    def writes_late() -> Any:
        yield wait(after(0.5))
        yield set_state(lambda _: 5)
        yield wait(after(5))

    @task
    def body() -> Any:
        yield set_state(lambda _: 0)
        yield writes_late().till(after(1))  # cut after the write
        if (yield get_state()) == 5:
            yield CLASH

    assert conflicts_in_run(body())
    assert verdicts(body(), tmp_path)["no effector conflict"].verdict == "VIOLATED"


def test_a_counter_that_never_comes_back_is_read_as_any_value(tmp_path: Path) -> None:
    # followed exactly it never repeats: lowered as before, the loop is a cycle
    @task
    def body() -> Any:
        yield set_state(lambda _: 0)
        while True:
            yield set_state(lambda n: n + 1)
            yield lift_t(S).till(after(0.1))

    got = verdicts(body(), tmp_path)
    assert got["no effector conflict"].verdict == "PROVEN"
    assert got["no timelock"].verdict == "PROVEN"


# -- stand-ins in containers --------------------------------------------------------------------

def test_a_reading_that_may_be_none_forks_inside_a_snapshot_pair(tmp_path: Path) -> None:
    # Vision's ball is None while none is seen: the wait is a way the run goes
    @task
    def body() -> Any:
        _, ball = yield wait(after(0.1)).snapshot(Vision.ball)
        if ball is None:
            yield wait(after(100))

    r = verdicts(body(), tmp_path, properties=[deadline(5)])["deadline 5s"]
    assert r.verdict == "VIOLATED"


def test_a_stand_in_in_a_dict_result_is_no_proof(tmp_path: Path) -> None:
    @task
    def inner() -> Any:
        return {"h": (yield snapshot_now(Odometry.heading))}

    @task
    def outer() -> Any:
        d = yield inner()
        if d["h"] > 90:
            yield wait(after(100))

    steps = run(outer(), ticks=600, heading=120.0, position=(0.0, 0.0))
    assert steps[-1].status == "running"  # past the deadline
    r = verdicts(outer(), tmp_path, properties=[deadline(5)])["deadline 5s"]
    assert r.verdict != "PROVEN"


def test_a_capability_reading_is_never_none(tmp_path: Path) -> None:
    @task
    def body() -> Any:
        p = yield snapshot_now(Odometry.position)
        if p is None or p[0] is None:
            yield CLASH

    assert verdicts(body(), tmp_path)["no effector conflict"].verdict == "PROVEN"
    # which the evaluator holds every reading to
    for bad in (None, (None, 0.0)):
        with pytest.raises(FrobError, match="never None"):
            run(body(), ticks=3, position=bad, heading=0.0)


def test_an_error_on_a_stand_in_may_be_an_error_of_the_run() -> None:
    # ``<<`` has no answer of a stand-in, while the number it stands for may shift or not:
    # whether the run stops there is not known, so no proof may leave it out
    with pytest.raises(WriterFails, match="does not track"):
        closure([number()], [(lambda s: s << 1, False, None)], number)
    theirs = number()
    with pytest.raises(WriterFails, match="does not track"):
        closure([None], [(lambda s: theirs << 1, True, None)], number)
    # of plain values the run raises the same, and stops there
    with pytest.raises(WriterFails):
        closure([None], [(lambda s: s << 1, True, None)], number)


def test_a_division_by_a_widened_counter_may_stop_the_run(tmp_path: Path) -> None:
    # review of this change: the counter is widened to any number after 12 values, and the
    # division by it went through as a stand-in's: PROVEN while every run stops at n = 14
    # with a ZeroDivisionError. Beside a parallel branch (the state not followed) too.
    @task
    def body() -> Any:
        yield set_state(lambda _: 0)
        for _ in range(14):
            yield set_state(lambda n: n + 1)
            yield lift_t(S).till(after(0.01))
        yield set_state(lambda n: 10 // (n - 14))
        yield lift_t(S).till(after(0.1))

    for t in (body(), both(body(), wait(after(1)))):
        with pytest.raises(FrobError, match="ZeroDivisionError"):
            run(t, ticks=100)
        r = verdicts(t, tmp_path)["no effector conflict"]
        assert r.verdict == "UNKNOWN" and "ZeroDivisionError" in r.reason, r.reason


def test_a_stand_in_in_an_object_is_refused_where_it_is_branched_on(tmp_path: Path) -> None:
    # the object is not copied (a stand-in in it still belongs to the replay that made it):
    # branching on it in another replay has no answer there, never that replay's default
    from dataclasses import dataclass

    @dataclass
    class Reading:
        h: Any

    @task
    def inner() -> Any:
        return Reading((yield snapshot_now(Odometry.heading)))

    @task
    def outer() -> Any:
        r = yield inner()
        if r.h > 90:
            yield wait(after(100))

    r = verdicts(outer(), tmp_path, properties=[deadline(5)])["deadline 5s"]
    assert r.verdict == "UNKNOWN" and "does not track" in r.reason


def test_a_writer_that_fails_on_the_value_the_state_has_there_is_reported(
        tmp_path: Path) -> None:
    # followed exactly, the write divides by the 0 the state holds: a run stops there
    @task
    def body() -> Any:
        yield set_state(lambda _: 0)
        yield lift_t(S).till(after(0.1))
        yield set_state(lambda n: 10 // n)

    with pytest.raises(FrobError):
        run(body(), ticks=50)
    r = verdicts(body(), tmp_path)["no effector conflict"]
    assert r.verdict == "UNKNOWN" and "raises ZeroDivisionError" in r.reason, r.reason
