"""Declared contracts (``mk_task(..., contract=declared(lo, hi, why))``): the checker
trusts the window, the evaluator and the cross-check hold every run to it, and a
counterexample is confirmed only by a run that keeps it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from checker.crosscheck import crosscheck
from frob_spec import (
    CAMERA,
    Controller,
    Evaluator,
    HeadingControl,
    SpecTypeError,
    WheelControl,
    after,
    both,
    deadline,
    declared,
    lift_t,
    mk_task,
    sensor,
    sensor_event,
    spec,
    wait,
    when,
)
from frob_spec.properties import Spec
from frob_spec.recording import trace_header
from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, to_json_value

DT = 0.01
S = HeadingControl.set_speed(0.3)
CAM = Controller({CAMERA: True})  # shares nothing with the wheels
W = WheelControl.set_wheel_speeds((0.2, 0.2))
W2 = WheelControl.set_wheel_speeds((0.1, 0.1))
WITHIN = declared(1.0, 2.0, "the arm settles in 1-2 s (measured)")


def verdicts(t: Any, tmp_path: Path, **kw: Any) -> dict[str, str]:
    return {r.property: r.verdict for r in results(t, tmp_path, **kw)}


def results(t: Any, tmp_path: Path, **kw: Any) -> list[Any]:
    return check_spec(spec(t, name="t", **kw), "t", CheckOptions(out=tmp_path, dt=DT))


def settle(contract: Any = WITHIN) -> Any:
    """A controller of the author's own that ends on an event the checker knows nothing of."""
    return mk_task(S, sensor_event("settled"), name="settle", contract=contract)


def test_an_upper_bound_rules_out_waiting_for_ever(tmp_path: Path) -> None:
    free = verdicts(settle(None), tmp_path / "a", properties=[deadline(2.5, "d")])
    assert free["d"] == "VIOLATED"  # the event may never come
    bound = verdicts(settle(), tmp_path / "b", properties=[deadline(2.5, "d")])
    assert bound == {"no effector conflict": "PROVEN", "no deadlock": "PROVEN",
                     "no timelock": "PROVEN", "d": "PROVEN"}
    # and the window's upper end is reached: a deadline inside it is broken, and confirmed
    assert verdicts(settle(), tmp_path / "c", properties=[deadline(1.9, "d")])["d"] == "VIOLATED"


def test_an_upper_bound_decides_a_conflict_with_a_later_rival(tmp_path: Path) -> None:
    def rival(at: float) -> Any:
        return wait(after(at)).then(lambda _: lift_t(W).till(after(0.4)))

    def driving(contract: Any) -> Any:
        return mk_task(W2, sensor_event("settled"), name="drive", contract=contract)

    assert verdicts(both(driving(None), rival(2.5)), tmp_path / "a")["no effector conflict"] \
        == "VIOLATED"
    assert verdicts(both(driving(WITHIN), rival(2.5)), tmp_path / "b")["no effector conflict"] \
        == "PROVEN"
    assert verdicts(both(driving(WITHIN), rival(1.5)), tmp_path / "c")["no effector conflict"] \
        == "VIOLATED"


def test_a_lower_bound_keeps_a_successor_out_of_an_early_rival(tmp_path: Path) -> None:
    def run(contract: Any) -> Any:
        first = mk_task(CAM, sensor_event("settled"), name="settle", contract=contract)
        return both(first.then(lambda _: lift_t(W).till(after(0.3))),
                    wait(after(0.3)).then(lambda _: lift_t(W2).till(after(0.3))))

    assert verdicts(run(None), tmp_path / "a")["no effector conflict"] == "VIOLATED"
    got = {r.property: r for r in results(run(WITHIN), tmp_path / "b")}
    assert got["no effector conflict"].verdict == "PROVEN", got["no effector conflict"].reason


def test_a_contract_the_task_cannot_keep_is_unknown_with_its_reason(tmp_path: Path) -> None:
    t = mk_task(S, after(0.1), name="quick", contract=WITHIN)
    got = results(t, tmp_path)
    assert {r.verdict for r in got} == {"UNKNOWN"}
    assert all("cannot end by itself within its declared contract" in r.reason for r in got)


def test_a_counterexample_is_confirmed_only_within_the_contract(tmp_path: Path) -> None:
    # the candidate needs the task to end in [1, 2] s; the replay never sees x rise, so the
    # task overruns its window and the run that would show a conflict is outside it
    t = both(mk_task(CAM, when(sensor("x") > 1), name="settle", contract=WITHIN)
             .then(lambda _: lift_t(W).till(after(0.5))),
             wait(after(2.2)).then(lambda _: lift_t(W2).till(after(0.5))))
    r = {x.property: x for x in results(t, tmp_path)}["no effector conflict"]
    assert r.verdict == "UNKNOWN"
    assert "broke a declared contract" in r.reason


def test_the_evaluator_records_each_break_once() -> None:
    t = mk_task(S, when(sensor("x") > 2), name="settle", contract=declared(0.2, 0.3, "fast"))

    def breaks(xs: list[float]) -> list[tuple[str, int]]:
        ev = Evaluator(t, dt=0.1)
        for x in xs:
            ev.step({"x": x})
        return [(b.how, b.ticks) for b in ev.contract_breaks]

    assert breaks([0, 1, 1, 3]) == []  # ends 0.3 s after its start: at the window's end
    assert breaks([0, 1, 3]) == []  # 0.2 s: its start
    assert breaks([0, 3]) == [("short", 1)]
    assert breaks([0, 1, 1, 1, 1, 1, 3]) == [("long", 3)]


def test_a_contract_is_a_declared_window() -> None:
    with pytest.raises(SpecTypeError, match="declared"):
        mk_task(S, after(1), contract=(1.0, 2.0))  # type: ignore[arg-type]


# -- the cross-check of a recorded run -------------------------------------------------------

def _trace(s: Spec, feeds: dict[int, dict[str, Any]], ticks: int) -> tuple[Trace, Evaluator]:
    ev = Evaluator(s.task, dt=DT)
    steps = [ev.step(feeds.get(k, {})) for k in range(ticks)]
    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **trace_header(s, DT)})
    recs = [to_json_value(x.to_record()) for x in steps]
    return Trace(header=head, ticks=recs, end=None), ev  # type: ignore[arg-type]


@pytest.mark.parametrize(("at", "cause"), [(150, None), (60, "contract"), (None, "contract")])
def test_the_cross_check_holds_a_run_to_the_contract(at: int | None, cause: str | None,
                                                     tmp_path: Path) -> None:
    s = spec(settle().then(lambda _: lift_t(W).till(after(0.2))), name="t")
    got = check_spec(s, "t", CheckOptions(out=tmp_path, dt=DT))
    trace, ev = _trace(s, {} if at is None else {at: {"settled": True}}, 320)
    x = crosscheck(s, trace, got, slack=0)
    assert [a.cause for a in x.alarms] == ([] if cause is None else [cause])
    assert bool(ev.contract_breaks) == (cause is not None)
    if cause is not None:
        assert "declared 1-2 s" in x.alarms[0].message


def test_a_task_cut_off_before_its_window_ends_keeps_its_contract(tmp_path: Path) -> None:
    # (soak seed 40022) the key cannot come before 0.2 s, so the task cannot end by itself
    # within its 0.09 s; it is cut off at 0.05 s, which keeps the contract: a real run
    from frob_spec import not_before

    t = mk_task(CAM, sensor_event("k"), name="listen", contract=declared(0, 0.09, "quick"))
    t = t.till(after(0.05)).then(lambda _: lift_t(W).till(after(0.2)))
    kw: dict[str, Any] = {"assumptions": [not_before("k", 0.2)]}
    assert verdicts(t, tmp_path / "a", properties=[deadline(0.3, "d")], **kw)["d"] == "PROVEN"
    assert verdicts(t, tmp_path / "b", properties=[deadline(0.2, "d")], **kw)["d"] == "VIOLATED"
    s = spec(t, name="t", **kw)
    trace, ev = _trace(s, {}, 40)
    assert not ev.contract_breaks
    assert crosscheck(s, trace, check_spec(s, "t", CheckOptions(out=tmp_path / "c", dt=DT)),
                      slack=0).ok


def test_a_contract_nothing_can_keep_proves_nothing_and_its_run_is_no_bug(tmp_path: Path
                                                                          ) -> None:
    # (soak seed 40405) nobody sends t2, so the wait cannot end within its 0.08 s: the
    # automaton has no run (every proof vacuous, UNKNOWN), and a real run breaks the
    # contract, a contract alarm from the wait's start, not a soundness alarm
    from frob_spec import message, no_command

    s = spec(mk_task(no_command(), message("t2"), name="hear",
                     contract=declared(0, 0.08, "someone answers")), name="t")
    got = check_spec(s, "t", CheckOptions(out=tmp_path, dt=DT))
    assert {r.verdict for r in got} == {"UNKNOWN"}
    assert all("vacuous" in r.reason for r in got)
    trace, ev = _trace(s, {}, 30)
    assert [b.how for b in ev.contract_breaks] == ["long"]
    assert [a.cause for a in crosscheck(s, trace, got, slack=0).alarms] == ["contract"]
    # (soak seed 50046) so is what comes before it: no run of the automaton either
    later = spec(wait(after(0.05)).then(lambda _: s.task), name="t")
    got = check_spec(later, "t", CheckOptions(out=tmp_path / "later", dt=DT))
    trace, ev = _trace(later, {}, 40)
    assert [b.started for b in ev.contract_breaks] == [5]
    assert [a.cause for a in crosscheck(later, trace, got, slack=0).alarms] == ["contract"]


def test_a_run_that_keeps_a_contract_by_breaking_an_assumption_is_no_bug(tmp_path: Path
                                                                         ) -> None:
    # (soak seed 50385) only a bump ends the wait, and the assumptions keep it back until
    # after the contract's end: no run at all; one whose bump came early broke the
    # assumption, which accounts for its being no run of the automaton from tick 0
    from frob_spec import not_before

    s = spec(mk_task(CAM, sensor_event("bumped"), name="feel",
                     contract=declared(0.2, 0.3, "a bump comes")), name="t",
             assumptions=[not_before("bumped", 0.45)])
    got = check_spec(s, "t", CheckOptions(out=tmp_path, dt=DT))
    assert all("vacuous" in r.reason for r in got)
    trace, ev = _trace(s, {24: {"bumped": True}}, 40)
    assert ev.contract_breaks == []
    assert [a.cause for a in crosscheck(s, trace, got, slack=0).alarms] == ["assumption"]


def test_a_task_a_run_never_gets_to_is_bound_by_no_contract(tmp_path: Path) -> None:
    # (soak seed 62296) the wait may never end; the task after it cannot keep its contract
    # (nobody sends t2): the runs that wait for ever are runs, not excluded with the others,
    # but no run gets to the task and keeps its contract, so every proof is vacuous
    from frob_spec import message, no_command

    hear = mk_task(no_command(), message("t2"), name="hear", contract=declared(0, 0.08, "x"))
    s = spec(wait(sensor_event("e1")).then(lambda _: hear), name="t")
    got = check_spec(s, "t", CheckOptions(out=tmp_path, dt=DT))
    assert all("vacuous" in r.reason for r in got)
    trace, ev = _trace(s, {}, 60)
    assert ev.contract_breaks == []
    assert crosscheck(s, trace, got, slack=0).ok
    trace, ev = _trace(s, {10: {"e1": True}}, 60)  # one that gets there breaks it
    assert [b.how for b in ev.contract_breaks] == ["long"]
    assert [a.cause for a in crosscheck(s, trace, got, slack=0).alarms] == ["contract"]


def test_a_loop_whose_every_round_breaks_its_contract_proves_nothing(tmp_path: Path) -> None:
    # (soak seed 70848) a loop's round stands for every round, at any tick, none too: a
    # contract no round can keep left the round for ever out of reach, and the conflict on
    # the first tick (the spawned command against the wheels) was PROVEN absent
    from frob_spec import SPEED, command, forever, message, spawn, task

    @task
    def body() -> Any:
        yield spawn("s2", command(SPEED, 0.2))
        yield forever(mk_task(W, message("t1"), name="drive", contract=declared(0, 0.01, "x")))

    got = check_spec(spec(body(), name="t"), "t", CheckOptions(out=tmp_path, dt=DT))
    assert {r.verdict for r in got} == {"UNKNOWN"}
    assert all("vacuous" in r.reason for r in got)
