"""Events of sec. 3.1: tag, map, merge, snapshot, when, holds, timers, filter, once."""

from __future__ import annotations

from typing import Any

import pytest

from frob_spec import (
    NO_EVENT,
    after,
    every,
    holds,
    local_time,
    merge,
    merge_with,
    never,
    sample,
    sensor,
    sensor_event,
    when,
)

_ = NO_EVENT
e, f = sensor_event("e"), sensor_event("f")
E = [None, 1, None, 2, 3]
F = [5, 6, None, None, 7]


def test_sensor_event_none_is_no_occurrence() -> None:
    assert sample(e, e=E) == [_, 1, _, 2, 3]
    assert sample(e, ticks=3, e=[1]) == [1, _, _]  # a list that runs out stops occurring


def test_tag_and_map() -> None:
    assert sample(e.tag("x"), e=E) == [_, "x", _, "x", "x"]
    assert sample(e.map(lambda v: v * 10), e=E) == [_, 10, _, 20, 30]


def test_merge_left_priority() -> None:
    assert sample(e | f, e=E, f=F) == [5, 1, _, 2, 3]
    assert sample(f | e, e=E, f=F) == [5, 6, _, 2, 7]
    assert sample(merge(e.tag("a"), f.tag("b"), e.tag("c")), e=E, f=F) == ["b", "a", _, "a",
                                                                           "a"]
    assert sample(merge(), ticks=2) == [_, _]


def test_merge_with() -> None:
    got = sample(merge_with(lambda a, b: (a, b), e, f), e=E, f=F)
    assert got == [5, (1, 6), _, 2, (3, 7)]


def test_snapshot() -> None:
    x = sensor("x")
    X = [10, 20, 30, 40, 50]
    assert sample(e.snapshot(x), e=E, x=X) == [_, (1, 20), _, (2, 40), (3, 50)]
    assert sample(e.snapshot_(x), e=E, x=X) == [_, 20, _, 40, 50]
    # a snapshot of a stateful behavior sees its value at the occurrence tick
    assert sample(e.snapshot_(local_time()), e=E) == [_, 1.0, _, 3.0, 4.0]


@pytest.mark.parametrize(("b", "want"), [
    ([False, True, True, False, True], [_, (), _, _, ()]),
    ([True, True, False, True, True], [_, _, _, (), _]),  # no occurrence at tick 0
    ([False, False, False], [_, _, _]),
])
def test_when_rising_edge(b: list[bool], want: list[Any]) -> None:
    assert sample(when(sensor("b")), b=b) == want


def test_when_of_a_comparison() -> None:
    assert sample(when(sensor("x") > 2), x=[0, 3, 4, 1, 5]) == [_, (), _, _, ()]


def test_holds_is_a_level() -> None:
    assert sample(holds(sensor("b")), b=[True, False, True, True]) == [(), _, (), ()]


def test_never() -> None:
    assert sample(never(), ticks=3) == [_, _, _]


@pytest.mark.parametrize(("seconds", "dt", "at"), [(2, 1.0, 2), (0.05, 0.01, 5), (0.5, 1.0, 1),
                                                   (1.5, 1.0, 2)])
def test_after(seconds: float, dt: float, at: int) -> None:
    got = sample(after(seconds), ticks=at + 3, dt=dt)
    assert [k for k, v in enumerate(got) if v is not _] == [at]
    assert got[at] == ()


def test_every() -> None:
    assert sample(every(2), ticks=7) == [_, _, 1, _, 2, _, 3]
    assert sample(every(0.03), ticks=7, dt=0.01) == [_, _, _, 1, _, _, 2]


def test_filter() -> None:
    assert sample(e.filter(lambda v: v % 2 == 1), e=E) == [_, 1, _, _, 3]


def test_once() -> None:
    assert sample(e.once(), e=E) == [_, 1, _, _, _]
    assert sample((e | f).once(), e=E, f=F) == [5, _, _, _, _]


def test_event_combinators_compose() -> None:
    x = sensor("x")
    ev = (e.filter(lambda v: v > 1) | f.tag(0)).snapshot(x).map(lambda p: p[0] + p[1])
    assert sample(ev, e=E, f=F, x=[100] * 5) == [100, 100, _, 102, 103]
