"""Clocked events: same clock combines pointwise; other clocks or none are refused."""

from __future__ import annotations

import pytest

from frob_spec import NO_EVENT, Clock, ClockError, SpecError, lift_e, sample, sensor, sensor_event

_ = NO_EVENT
x, y = sensor("x"), sensor("y")
X, Y = [1, 2, 3, 4, 5, 6], [10, 20, 30, 40, 50, 60]


def test_clock_sample_occurs_at_its_ticks() -> None:
    assert sample(Clock("c", period=2).sample(x), x=X) == [1, _, 3, _, 5, _]
    assert sample(Clock("c", period=3, phase=1).sample(x), x=X) == [_, 2, _, _, 5, _]


def test_same_clock_combines_pointwise() -> None:
    cam = Clock("camera", period=2)
    a, b = cam.sample(x), cam.sample(y)
    assert sample(lift_e(lambda p, q: p + q, a, b), x=X, y=Y) == [11, _, 33, _, 55, _]
    assert sample(a + b, x=X, y=Y) == [11, _, 33, _, 55, _]
    assert sample(b - a, x=X, y=Y) == [9, _, 27, _, 45, _]
    assert sample(a * b, x=X, y=Y) == [10, _, 90, _, 250, _]
    # derived events keep their clock
    assert sample(a.map(lambda v: v * 2) + b.filter(lambda v: v > 20), x=X, y=Y) == [
        _, _, 36, _, 60, _]


def test_different_clocks_are_refused_at_construction() -> None:
    a, b = Clock("a", 2).sample(x), Clock("b", 2).sample(y)  # equal periods, still different
    with pytest.raises(ClockError, match="clock 'a' and clock 'b'"):
        lift_e(lambda p, q: p + q, a, b)
    with pytest.raises(ClockError):
        a + b


def test_unclocked_events_are_refused() -> None:
    a = Clock("a", 2).sample(x)
    with pytest.raises(ClockError, match="no clock"):
        a + sensor_event("e")
    with pytest.raises(ClockError):
        lift_e(lambda p: p, sensor_event("e"))


def test_merge_of_two_clocks_is_allowed_and_unclocked() -> None:
    a, b = Clock("a", 2).sample(x), Clock("b", 3).sample(y)
    m = a | b
    assert m.clock is None
    assert sample(m, x=X, y=Y) == [1, _, 3, 40, 5, _]
    assert (a | a.map(str)).clock is a.clock


@pytest.mark.parametrize(("period", "phase"), [(0, 0), (2, 2), (1.5, 0), (2, -1)])
def test_bad_clock(period: object, phase: object) -> None:
    with pytest.raises(SpecError):
        Clock("c", period=period, phase=phase)  # type: ignore[arg-type]
