"""When a schedule of events breaks an assumption: one rule, checked against a brute-force
definition, and the checker, the cross-check and the fuzz randomiser all answer by it."""

from __future__ import annotations

import dataclasses
import itertools
from fractions import Fraction
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st

from checker.check import _breaks
from checker.crosscheck import _assumption_alarms
from frob_spec import spec, wait
from frob_spec.event import sensor_event
from frob_spec.properties import (
    Assumption,
    AtMost,
    MinSeparation,
    NotBefore,
    OccursWithin,
    at_most,
    first_broken,
    min_separation,
    not_before,
    occurs_within,
)
from runtime.randomize import schedule_breaks

DTS = ["0.01", "0.02", "0.05", "0.1", "0.25", "0.5"]
seconds = st.integers(0, 400).map(lambda n: Fraction(n, 100))  # 0 .. 4 s in 10 ms steps


@st.composite
def assumptions(draw: Any) -> Assumption:
    kind = draw(st.sampled_from(["at_most", "not_before", "min_separation", "occurs_within"]))
    if kind == "at_most":
        return at_most("e", draw(st.integers(0, 4)))
    if kind == "not_before":
        return not_before("e", float(draw(seconds)))
    if kind == "min_separation":
        return min_separation("e", float(draw(seconds.filter(lambda s: s > 0))))
    lo, hi = sorted((draw(seconds), draw(seconds)))
    return occurs_within("e", float(lo), float(hi))


def _prefix_breaks(a: Assumption, ticks: list[int], k: int, dt: Fraction) -> bool:
    """Whether ticks 0..k, with the event on ``ticks`` (those <= k), already break ``a``:
    the definitions in exact time, tick k at k * dt."""
    seen = [t for t in ticks if t <= k]
    if isinstance(a, AtMost):
        return len(seen) > a.times
    if isinstance(a, NotBefore):
        return any(t * dt < Fraction(str(a.seconds)) for t in seen)
    if isinstance(a, MinSeparation):
        return any((b - t) * dt < Fraction(str(a.seconds)) for t, b in itertools.pairwise(seen))
    assert isinstance(a, OccursWithin)
    lo, hi = Fraction(str(a.lo)), Fraction(str(a.hi))
    closed = (k + 1) * dt > hi  # every tick of the window is among 0..k
    return closed and not any(lo <= t * dt <= hi for t in seen)


def _brute(a: Assumption, ticks: list[int], dt: Fraction, horizon: int | None) -> int | None:
    end = horizon if horizon is not None else max([0, *ticks]) + int(5 / dt) + 2
    return next((k for k in range(end + 1) if _prefix_breaks(a, ticks, k, dt)), None)


schedules = st.lists(st.integers(0, 450), max_size=6, unique=True).map(sorted)


@settings(max_examples=600, derandomize=True, deadline=None)
@given(assumptions(), schedules, st.sampled_from(DTS), st.none() | st.integers(0, 500))
def test_broken_at_is_the_first_tick_of_the_brute_force_definition(
        a: Assumption, ticks: list[int], dt: str, horizon: int | None) -> None:
    assert a.broken_at(ticks, float(dt), horizon) == _brute(a, ticks, Fraction(dt), horizon)


def test_a_trace_that_ends_before_the_window_closes_has_not_broken_it() -> None:
    a = occurs_within("e", 1.0, 2.0)
    assert a.broken_at([], 0.01, horizon=199) is None
    assert a.broken_at([], 0.01, horizon=200) == 200
    assert a.broken_at([], 0.01) == 200  # a complete schedule: it never occurs
    assert a.broken_at([250], 0.01) == 200  # too late is not in the window
    assert a.broken_at([100], 0.01) is None


@settings(max_examples=200, derandomize=True, deadline=None)
@given(st.lists(assumptions(), min_size=1, max_size=3), schedules, st.sampled_from(DTS))
def test_checker_crosscheck_and_randomiser_answer_by_the_one_rule(
        assumed: list[Assumption], ticks: list[int], dt: str) -> None:
    d = float(dt)
    want = first_broken(assumed, {"e": ticks}, d)
    said = None if want is None else want[0].describe()
    assert _breaks({"e": ticks}, assumed, d) == said
    assert schedule_breaks("e", ticks, assumed, d) == said
    # the cross-check sees a finite trace: up to its last tick, one alarm per broken one
    last = 460
    # (replace: contradicting assumptions are refused by spec() itself, not by this rule)
    s = dataclasses.replace(spec(wait(sensor_event("e")), name="w"), assumptions=tuple(assumed))
    alarms = {(x.details["assumption"]["description"], x.tick)
              for x in _assumption_alarms(s, {"e": ticks}, d, last)}
    assert alarms == {(a.describe(), t) for a in assumed
                      if (t := a.broken_at(ticks, d, last)) is not None}
