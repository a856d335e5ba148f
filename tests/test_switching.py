"""Switching combinators: till, switch, step, step_accum, hold (immediate switches)."""

from __future__ import annotations

from frob_spec import (
    const,
    hold,
    integral,
    local_time,
    sample,
    sensor,
    sensor_event,
    step,
    step_accum,
    switch,
    till,
)

e = sensor_event("e")
E = [None, 1, None, 2, None]


def test_till_switches_once_at_the_event_tick() -> None:
    b = till(const(0), e.map(lambda v: const(v * 10)))
    assert sample(b, e=E) == [0, 10, 10, 10, 10]
    assert sample(const(0).till(e.tag(const(7))), e=E) == [0, 7, 7, 7, 7]


def test_switch_switches_at_every_occurrence() -> None:
    b = switch(const(0), e.map(lambda v: const(v * 10)))
    assert sample(b, e=E) == [0, 10, 10, 20, 20]
    assert sample(const(0).switch(e.tag(const(1))), e=[None, 1, 1]) == [0, 1, 1]


def test_switch_starts_the_new_behavior_fresh() -> None:
    # local_time and integral count from the switch, not from the start of the run
    b = switch(local_time() + 100, e.tag(local_time()))
    assert sample(b, e=E) == [100.0, 0.0, 1.0, 0.0, 1.0]
    i = switch(integral(1.0), e.tag(integral(1.0)))
    assert sample(i, e=[None, None, None, 1, None, None]) == [0.0, 1.0, 2.0, 0.0, 1.0, 2.0]


def test_till_new_behavior_fresh_and_old_one_dropped() -> None:
    b = till(local_time(), e.tag(integral(2.0)))
    assert sample(b, e=[None, None, 1, 1, None]) == [0.0, 1.0, 0.0, 2.0, 4.0]


def test_switch_plain_values_are_constants() -> None:
    assert sample(switch(const("a"), e.tag("b")), e=E) == ["a", "b", "b", "b", "b"]


def test_step_and_hold() -> None:
    assert sample(step("a0", e), e=[None, "a1", None, "a2"]) == ["a0", "a1", "a1", "a2"]
    assert sample(hold(0, e), e=E) == [0, 1, 1, 2, 2]


def test_step_accum() -> None:
    lbp = sensor_event("lbp")
    assert sample(step_accum(1, lbp.tag(lambda n: n * 2)), lbp=[(), None, (), ()]) == [2, 2, 4,
                                                                                      8]
    assert sample(step_accum(0, e.map(lambda v: lambda n: n + v)), e=E) == [0, 1, 1, 3, 3]


def test_switch_event_may_depend_on_a_behavior() -> None:
    x = sensor("x")
    b = switch(const(-1), e.snapshot_(x).map(lambda v: const(v)))
    assert sample(b, e=E, x=[5, 6, 7, 8, 9]) == [-1, 6, 6, 8, 8]
