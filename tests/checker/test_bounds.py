"""Bounded readings (checker.bounds): a snapshot taken on the tick a condition held lies in
the interval the condition and the reading's declared range give; the checker uses it to
size primitives (``move(x - 0.2)``) and to decide branches, and never to claim more."""

from __future__ import annotations

import math
import operator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.bounds import guard_interval, reading_interval
from checker.check import CheckOptions, check_spec
from checker.contracts import (
    PLANT_ACCEL,
    PLANT_TURN_ACCEL,
    move_contract,
    move_contract_over,
    turn_contract,
    turn_to_contract,
)
from frob_spec import (
    Evaluator,
    FrobError,
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    WheelControl,
    after,
    both,
    const,
    deadline,
    holds,
    lift,
    lift_t,
    mk_task,
    never,
    sensor,
    spec,
    task,
    time_limit,
    wait,
)
from frob_spec.interval import Interval
from frob_spec.primitives import move
from frob_spec.scripted import run
from frob_spec.task import TIMED_OUT

FRONT = RangeDetection.front
ROBOT = Robot("r", [Odometry, HeadingControl, WheelControl, RangeDetection])

# -- what a guard says of a reading ---------------------------------------------------------


def test_a_comparison_with_a_constant_bounds_the_reading_either_way_round() -> None:
    x = sensor("x")
    assert guard_interval(x < 2, "x") == Interval(-math.inf, 2.0)
    assert guard_interval(x >= 3, "x") == Interval(3.0, math.inf)
    assert guard_interval(lift(operator.lt, const(3), x), "x") == Interval(3.0, math.inf)
    assert guard_interval(lift(operator.ge, const(3), x), "x") == Interval(-math.inf, 3.0)
    assert guard_interval((x > 1) & (x <= 4), "x") == Interval(1.0, 4.0)
    assert guard_interval((x < 1) | (x > 4), "x") == Interval(-math.inf, math.inf)
    assert guard_interval((x == 1) | (x == 3), "x") == Interval(1.0, 3.0)


def test_what_a_guard_cannot_say_of_a_reading_bounds_nothing() -> None:
    x, y = sensor("x"), sensor("y")
    assert guard_interval(y < 2, "x") is None  # another reading
    assert guard_interval(~(x < 2), "x") is None  # a negation is not read
    assert guard_interval((x < 2) | (y < 2), "x") is None  # one side says nothing of x
    assert guard_interval((x < 2) & (y < 2), "x") == Interval(-math.inf, 2.0)
    assert guard_interval(x + 1 < 2, "x") is None  # only the reading itself
    assert guard_interval(x != 2, "x") is None


def test_the_declared_range_bounds_a_reading_without_a_guard() -> None:
    assert reading_interval(FRONT, None) == Interval(0.0, math.inf)
    assert reading_interval(FRONT, FRONT < 2) == Interval(0.0, 2.0)
    assert reading_interval(sensor("x"), None) is None  # a bare input: any value
    assert reading_interval(FRONT + 1, FRONT < 2) is None  # not a reading


# -- the semantics it stands on: the evaluator ----------------------------------------------

comparisons = st.sampled_from(["<", "<=", ">", ">=", "=="])
constants = st.integers(-2, 4).map(float)


_OPS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
        "==": operator.eq}


def _cmp(b: Any, op: str, c: float, first: bool = False) -> Any:
    if first:  # the constant on the left: c op b, as a lifted function writes it
        return lift(_OPS[op], const(c), b)
    return _OPS[op](b, c)


@st.composite
def guards(draw: Any, b: Any) -> Any:
    g = _cmp(b, draw(comparisons), draw(constants), draw(st.booleans()))
    if draw(st.booleans()):
        h = _cmp(b, draw(comparisons), draw(constants), draw(st.booleans()))
        g = (g & h) if draw(st.booleans()) else (g | h)
    return g


@settings(max_examples=150)
@given(st.data(), st.sampled_from(["x", "front"]), st.sampled_from(["till", "event", "mk"]))
def test_a_snapshot_on_the_tick_its_condition_held_lies_in_the_interval(
        data: Any, name: str, form: str) -> None:
    b = FRONT if name == "front" else sensor("x")
    guard = data.draw(guards(b))
    lo = 0.0 if name == "front" else -3.0
    readings = data.draw(st.lists(st.sampled_from([lo, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 7.5]),
                                  min_size=1, max_size=12))
    if form == "till":
        t = wait(never()).till(holds(guard)).snapshot(b).map(lambda r: r[1])
    elif form == "event":
        t = wait(holds(guard).snapshot_(b))
    else:
        t = mk_task(None, holds(guard)).snapshot(b).map(lambda r: r[1])
    steps = run(t, ticks=len(readings), dt=0.01, **{name: readings})
    if steps[-1].status != "done":
        return  # the condition never held: nothing taken
    bounds = reading_interval(b, guard)  # None: nothing is claimed (x < 1 | x > 2 of x)
    assert bounds is None or bounds.contains(steps[-1].result), (guard, readings)


@pytest.mark.parametrize("bad", [-0.01, math.nan, "far", None, True])
def test_the_evaluator_refuses_a_reading_outside_its_declared_range(bad: Any) -> None:
    t = wait(holds(FRONT < 2))
    with pytest.raises(FrobError, match="front") as got:
        Evaluator(t, dt=0.01).step({"front": bad})
    assert "[0, inf]" in got.value.message or "None" in got.value.message


# -- what the checker makes of it -----------------------------------------------------------


def _approach(guard: Any, offset: float, limit: float = 30.0) -> Any:
    @task
    def body() -> Any:
        x = yield time_limit(limit, wait(never()).till(holds(guard)).snapshot(FRONT)
                             .map(lambda r: r[1]))
        if x is TIMED_OUT:
            return None
        yield move(x + offset)
        return x

    return body()


def _verdict(t: Any, prop: str, tmp_path: Path) -> str:
    got = check_spec(spec(t, name="t", robot=ROBOT, properties=[deadline(40.0, name="d")]),
                     "t", CheckOptions(out=tmp_path))
    return next(r for r in got if r.property == prop).verdict


def test_a_move_sized_by_a_guarded_snapshot_gets_a_window(tmp_path: Path) -> None:
    # x < 2 and x >= 0: the move is at most 1.8 m, a few seconds after at most 30 s
    assert _verdict(_approach(FRONT < 2, -0.2), "d", tmp_path) == "PROVEN"


@pytest.mark.parametrize("guard,offset", [(FRONT > 2, -0.2), (FRONT < 2, 30.0)],
                         ids=["unbounded-above", "a-long-move"])
def test_a_move_the_bounds_do_not_keep_short_is_not_proven(guard: Any, offset: float,
                                                             tmp_path: Path) -> None:
    assert _verdict(_approach(guard, offset), "d", tmp_path) != "PROVEN"


S = HeadingControl.set_speed(0.3)
W = WheelControl.set_wheel_speeds((0.2, 0.2))
CLASH = both(lift_t(S).till(after(0.2)), lift_t(W).till(after(0.2)))


def _branch(guard: Any, above: float) -> Any:
    @task
    def body() -> Any:
        x = yield wait(holds(guard).snapshot_(FRONT))
        if x > above:
            yield CLASH
        return x

    return body()


def test_a_branch_the_bounds_rule_out_is_not_taken(tmp_path: Path) -> None:
    t = _branch(FRONT < 2, 5.0)
    assert _verdict(t, "no effector conflict", tmp_path) == "PROVEN"
    # and the reference semantics agrees: with every reading below 2 there is no clash
    steps = run(t, ticks=5, dt=0.01, front=[3.0, 1.9, 1.0, 1.0, 1.0])
    assert steps[-1].status == "done" and not any(s.conflicts for s in steps)


def test_a_branch_the_bounds_allow_is_still_checked(tmp_path: Path) -> None:
    t = _branch(FRONT < 6, 5.0)
    assert _verdict(t, "no effector conflict", tmp_path) != "PROVEN"
    steps = run(t, ticks=30, dt=0.01, front=[5.5] * 30)
    assert any(s.conflicts for s in steps)  # a run with a reading of 5.5 clashes


# -- the contract over an interval of sizes -------------------------------------------------


@given(st.floats(0.0, 20.0), st.floats(0.0, 20.0), st.floats(0.0, 1.0),
       st.floats(0.05, 1.5), st.floats(0.005, 0.2))
def test_the_window_over_an_interval_of_sizes_holds_every_size_in_it(
        a: float, b: float, at: float, speed: float, tol: float) -> None:
    lo, hi = sorted((a, b))
    over = move_contract_over(Interval(lo, hi), speed, tol, accel=PLANT_ACCEL)
    one = move_contract(lo + (hi - lo) * at, speed, tol, accel=PLANT_ACCEL)
    assert over.hi is not None and one.hi is not None
    assert over.lo <= one.lo and one.hi <= over.hi


@given(st.floats(0.0, 179.0), st.floats(0.0, 179.0), st.floats(0.0, 1.0),
       st.floats(5.0, 120.0), st.floats(0.5, 10.0))
def test_the_window_of_a_turn_over_an_interval_of_angles_holds_every_angle_in_it(
        a: float, b: float, at: float, rate: float, tol: float) -> None:
    # what a turn(delta) sized by a bounded reading stands on (contracts.contract_of)
    lo, hi = sorted((a, b))
    over = turn_to_contract(rate, tol, max_error=hi, min_error=lo, turn_accel=PLANT_TURN_ACCEL)
    one = turn_contract(lo + (hi - lo) * at, rate, tol, turn_accel=PLANT_TURN_ACCEL)
    assert over.hi is not None and one.hi is not None
    assert over.lo <= one.lo + 1e-12 and one.hi <= over.hi + 1e-12


# -- state predicates over a ranged reading --------------------------------------------------


def _state_verdict(p: Any, tmp_path: Path) -> str:
    from frob_spec import lift_t as drive

    t = drive(S).till(after(0.5))
    got = check_spec(spec(t, name="t", robot=ROBOT, properties=[p]), "t",
                     CheckOptions(out=tmp_path))
    return next(r for r in got if r.property == p.name).verdict


def test_a_reading_outside_its_declared_range_is_no_run(tmp_path: Path) -> None:
    from frob_spec import always, never_

    assert _state_verdict(never_(FRONT < 0, "never negative"), tmp_path) == "PROVEN"
    assert _state_verdict(always(FRONT >= 0, "never negative"), tmp_path) == "PROVEN"
    # a reading inside the range that breaks it is still found and shown
    assert _state_verdict(never_(FRONT < 1, "never near"), tmp_path) == "VIOLATED"


# -- a wait timed by a reading ----------------------------------------------------------------


def _timed(offset: float) -> Any:
    @task
    def body() -> Any:
        x = yield time_limit(1.0, wait(holds(FRONT < 2).snapshot_(FRONT)))
        if x is TIMED_OUT:
            return None
        yield wait(after(x + offset))  # x in [0, 2]: a wait of [offset, 2 + offset] s
        return x

    return body()


def test_a_wait_timed_by_a_bounded_reading_gets_its_interval_as_window(tmp_path: Path) -> None:
    def verdict(t: Any, seconds: float) -> str:
        got = check_spec(spec(t, name="t", robot=ROBOT, properties=[deadline(seconds, "d")]),
                         "t", CheckOptions(out=tmp_path))
        return next(r for r in got if r.property == "d").verdict

    assert verdict(_timed(0.5), 3.6) == "PROVEN"  # at most 1 s, then at most 2.5 s
    assert verdict(_timed(0.5), 3.0) != "PROVEN"  # a reading near 2 m late waits longer
    # a wait whose length may be 0 or less is refused by the run: never PROVEN here
    assert verdict(_timed(-1.0), 3.6) != "PROVEN"
    with pytest.raises(FrobError, match="positive number of seconds"):
        run(_timed(-1.0), ticks=5, dt=0.01, front=[0.5] * 5)
