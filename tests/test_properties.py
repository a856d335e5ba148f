"""Properties and assumptions: declared, validated, recorded with their lines."""

from __future__ import annotations

import sys

import pytest

from frob_spec import (
    SPEED,
    FrobError,
    HeadingControl,
    SpecError,
    StuckDetection,
    always,
    at_most,
    commanded,
    deadline,
    lift_t,
    min_separation,
    never_,
    not_before,
    occurs_within,
    sensor_event,
    spec,
)
from frob_spec.evaluator import Evaluator

STUCK = StuckDetection.stuck
T = lift_t(HeadingControl.set_speed(0.3))


def test_each_declaration_records_its_line() -> None:
    here = sys._getframe().f_lineno
    d = deadline(5)
    a = at_most(STUCK, 2)
    s = spec(T, name="t", properties=[d], assumptions=[a])
    assert (d.loc.line, a.loc.line, s.loc.line) == (here + 1, here + 2, here + 3)
    assert s.loc.file == __file__
    assert d.describe() == "finishes within 5 s"
    assert a.describe() == "stuck occurs at most 2 time(s)"


@pytest.mark.parametrize("assumptions", [
    [at_most(STUCK, 0), occurs_within(STUCK, 0, 5)],
    [not_before(STUCK, 10), occurs_within(STUCK, 0, 5)],
    [at_most(STUCK, 1), occurs_within(STUCK, 0, 1), occurs_within(STUCK, 2, 3)],
])
def test_contradictory_assumptions_are_refused(assumptions: list) -> None:  # type: ignore[type-arg]
    with pytest.raises(SpecError, match="contradict"):
        spec(T, name="t", assumptions=assumptions)


def test_overlapping_windows_need_only_one_occurrence() -> None:
    s = spec(T, name="t", assumptions=[at_most(STUCK, 1), occurs_within(STUCK, 0, 3),
                                       occurs_within(STUCK, 2, 5), min_separation(STUCK, 1)])
    assert len(s.assumptions) == 4


@pytest.mark.parametrize("bad", [
    lambda: deadline(-1), lambda: deadline(float("nan")), lambda: at_most(STUCK, -1),
    lambda: occurs_within(STUCK, 5, 1), lambda: min_separation(STUCK, 0),
    lambda: at_most(T, 1), lambda: always(True, ""),
])
def test_bad_declarations_are_refused(bad) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(FrobError):
        bad()


def test_duplicate_property_names_are_refused() -> None:
    with pytest.raises(SpecError, match="share the name"):
        spec(T, name="t", properties=[deadline(1, "d"), deadline(2, "d")])


def test_always_and_never_become_monitors_the_evaluator_samples() -> None:
    stop = sensor_event("stop")
    s = spec(lift_t(HeadingControl.set_speed(0.3)).till(stop), name="t",
             properties=[never_(commanded(SPEED, 0.0) > 0.2, "too fast"),
                         always(commanded(SPEED, 0.0) >= 0, "forward only")])
    ev = Evaluator(s.task, monitors=s.monitors())
    assert ev.step({}).violations == ("too fast",)
