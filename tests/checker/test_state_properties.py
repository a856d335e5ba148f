"""``always`` / ``never_`` properties: proven from which phases are active, refuted by a
replayed counterexample, UNKNOWN when the candidate depends on what the checker cannot see."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.certificate import recheck
from checker.check import CheckOptions, check_spec
from frob_spec import (
    BUZZER,
    HEADING,
    SPEED,
    WHEELS,
    Controller,
    Evaluator,
    after,
    always,
    both,
    commanded,
    commanding,
    lift,
    lift_t,
    never_,
    sensor,
    spec,
    wait,
)
from frob_spec.trace import read_trace

DT = 0.01


def heading() -> Controller:
    return Controller({HEADING: (90.0, 45.0)}, name="heading")


def speed() -> Controller:
    return Controller({SPEED: 0.3}, name="speed")


def overlapping(hold: int, lead: int) -> object:
    """A heading controller for ``hold`` ticks beside a speed controller from tick ``lead``."""
    return both(lift_t(heading()).till(after(hold * DT)),
                wait(after(lead * DT)).then(lambda _: lift_t(speed()).till(after(0.3))))


def verdicts(s: object, tmp_path: Path) -> dict[str, object]:
    return {r.property: r for r in check_spec(s, "test", CheckOptions(out=tmp_path))}  # type: ignore[arg-type]


NOT_BOTH = "heading and speed not both"


@pytest.mark.parametrize(("hold", "lead", "violated"), [(21, 20, True), (20, 20, False),
                                                         (19, 20, False)])
def test_never_flips_exactly_at_the_boundary(tmp_path: Path, hold: int, lead: int,
                                             violated: bool) -> None:
    s = spec(overlapping(hold, lead), name="b",
             properties=[never_(commanding(HEADING) & commanding(SPEED), NOT_BOTH)])
    r = verdicts(s, tmp_path)[NOT_BOTH]
    assert r.kind == "never"
    if violated:
        assert r.verdict == "VIOLATED"
        ticks = read_trace(r.counterexample).ticks
        assert ticks[-1]["tick"] == lead
        assert set(ticks[-1]["outputs"]) == {"heading", "speed"}
    else:
        assert r.verdict == "PROVEN"
        ok, said = recheck(Path(r.certificate).read_text(), 10)
        assert ok, said


@settings(max_examples=15, deadline=None)
@given(hold=st.integers(1, 40), lead=st.integers(1, 40))
def test_never_agrees_with_the_reference_semantics(tmp_path_factory: pytest.TempPathFactory,
                                                   hold: int, lead: int) -> None:
    s = spec(overlapping(hold, lead), name="h",
             properties=[never_(commanding(HEADING) & commanding(SPEED), NOT_BOTH)])
    ev = Evaluator(s.task, dt=DT, monitors=s.monitors())
    seen = False
    for _ in range(200):
        seen |= NOT_BOTH in ev.step({}).violations
        if ev.done:
            break
    r = verdicts(s, tmp_path_factory.mktemp("h"))[NOT_BOTH]
    assert r.verdict == ("VIOLATED" if seen else "PROVEN")


def test_an_effector_nobody_writes_is_never_commanded(tmp_path: Path) -> None:
    s = spec(lift_t(speed()).till(after(0.5)), name="n",
             properties=[never_(commanding(WHEELS), "no wheels"),
                         always(commanded(BUZZER, "quiet") == "quiet", "quiet")])
    got = verdicts(s, tmp_path)
    assert got["no wheels"].verdict == "PROVEN"
    assert got["quiet"].verdict == "PROVEN"


def test_a_sensor_reading_is_any_number(tmp_path: Path) -> None:
    s = spec(lift_t(speed()).till(after(0.5)), name="s",
             properties=[always(sensor("x") < 5, "x small"),
                         always((sensor("x") < 5) | (sensor("x") >= 5), "tautology"),
                         always(abs(sensor("x") - 1) >= 0, "abs")])
    got = verdicts(s, tmp_path)
    assert got["tautology"].verdict == "PROVEN"
    assert got["abs"].verdict == "PROVEN"
    bad = got["x small"]
    assert bad.verdict == "VIOLATED"  # the replay is fed the reading the solver chose
    assert read_trace(bad.counterexample).ticks[-1]["inputs"]["x"] >= 5


def test_a_candidate_the_replay_cannot_show_is_unknown(tmp_path: Path) -> None:
    # the heading writer is active on every tick but the predicate also needs a sensor
    # value inside a function the checker cannot see into, which the replay cannot supply
    s = spec(lift_t(heading()).till(after(0.2)), name="u",
             properties=[never_(lift(lambda p: p == (1.0, 2.0), sensor("position")),
                                "never at (1, 2)")])
    r = verdicts(s, tmp_path)["never at (1, 2)"]
    assert r.verdict == "UNKNOWN"
    assert "does not track" in r.reason
