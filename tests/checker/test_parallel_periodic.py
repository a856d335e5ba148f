"""``parallel`` (N tasks at once) and ``periodic`` (a task started every period) through the
checker: verdicts that hang on the exact tick each starts and ends, on both sides of it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from checker.check import CheckOptions, check_spec
from frob_spec import (
    HeadingControl,
    after,
    deadline,
    lift_t,
    parallel,
    periodic,
    sensor_event,
    spec,
    wait,
)

FAST = HeadingControl.set_speed(0.5)
SLOW = HeadingControl.set_speed(0.2)


def results(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


def test_parallel_lasts_as_long_as_its_longest_task(tmp_path: Path) -> None:
    t = parallel(lift_t(FAST).till(after(0.3)), wait(after(0.5)),
                 wait(sensor_event("e")).till(after(0.4)))
    r = results(t, tmp_path, properties=[deadline(0.5, "ends"), deadline(0.49, "too soon")])
    assert r["ends"].verdict == "PROVEN"
    assert r["too soon"].verdict == "VIOLATED"
    assert r["no effector conflict"].verdict == "PROVEN"


def test_two_of_three_parallel_tasks_on_one_effector_conflict(tmp_path: Path) -> None:
    t = parallel(lift_t(FAST).till(after(0.3)), wait(after(0.1)), lift_t(SLOW).till(after(0.2)))
    r = results(t, tmp_path)["no effector conflict"]
    assert r.verdict == "VIOLATED"
    assert "tick 0" in r.reason


def _beside_a_pulse(start: float) -> Any:
    # FAST for 0.05 s at 0, 0.2, 0.4 ...; SLOW for 0.05 s from ``start``
    pulses = periodic(0.2, lift_t(FAST).till(after(0.05))).till(after(1.0))
    return parallel(pulses, wait(after(start)).then(lambda _: lift_t(SLOW).till(after(0.05))))


def test_periodic_starts_on_the_period_and_not_after_its_task(tmp_path: Path) -> None:
    # the pulse of 0.4 s drives ticks 40-44: a rival from tick 44 meets it, one from 45 not
    met = results(_beside_a_pulse(0.44), tmp_path)["no effector conflict"]
    assert met.verdict == "VIOLATED" and "tick 44" in met.reason
    assert results(_beside_a_pulse(0.45), tmp_path)["no effector conflict"].verdict == "PROVEN"
    # a period that waited for its task would start the second pulse at 0.25 s, not 0.2
    assert results(_beside_a_pulse(0.2), tmp_path)["no effector conflict"].verdict == "VIOLATED"
    assert results(_beside_a_pulse(0.1), tmp_path)["no effector conflict"].verdict == "PROVEN"


def test_a_periodic_task_longer_than_its_period_is_cut_at_the_period(tmp_path: Path) -> None:
    long = periodic(0.1, lift_t(FAST).till(after(0.15))).till(after(0.35))
    r = results(long, tmp_path, properties=[deadline(0.35, "d")])
    # the next start does not overlap the one before: that one was cut
    assert r["no effector conflict"].verdict == "PROVEN"
    assert r["d"].verdict == "PROVEN"
    # and it drives all the time: a rival anywhere meets it
    t = parallel(long, wait(after(0.12)).then(lambda _: lift_t(SLOW).till(after(0.01))))
    assert results(t, tmp_path)["no effector conflict"].verdict == "VIOLATED"
