"""The conformance cross-check: runs against the lowered automaton and the proofs (issue 5, 2).

Physics runs of correct specs raise no alarm; each of the three causes is provoked on
purpose — a world that breaks an assumption, a controller slowed past its contract, a
lowering broken by a fixture that drops a guard, a verdict wrongly marked PROVEN — and
shows up with the right cause and the first offending tick.
"""

from __future__ import annotations

import dataclasses
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import checker.lower as lowering
from checker.check import CheckOptions, check_spec
from checker.cli import main
from checker.crosscheck import crosscheck, forget, stays
from checker.result import Result
from checker.witness import replay
from frob_spec import (
    HeadingControl,
    Odometry,
    Robot,
    StuckDetection,
    WheelControl,
    after,
    at_most,
    deadline,
    mk_task,
    spec,
)
from frob_spec.loader import load_path
from frob_spec.properties import Spec
from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, to_json_value
from runtime import load_world, parse_scenario, run

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
WORLDS = ROOT / "worlds"
OPEN = WORLDS / "open_floor.toml"

if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))


def example(file: str, name: str) -> tuple[Any, Spec]:
    m = load_path(EXAMPLES / file)
    return m, next(s for s in m.specs if s.name == name)


def checked(s: Spec, module: str, tmp: Path) -> list[Result]:
    return check_spec(s, module, CheckOptions(out=tmp))


def physics(s: Spec, world: Path, scenario: dict[str, Any] | None = None,
            duration: float = 30.0) -> Trace:
    scen = None if scenario is None else parse_scenario({"version": 1, **scenario})
    r = run(s, load_world(world), scen, duration=duration, seed=0, conflict_policy="first")
    assert r.trace is not None
    return r.trace


@pytest.mark.parametrize(("file", "name", "world"), [
    ("goto_point.py", "goto_pioneer", "goto_point.toml"),
    ("goto_point.py", "goto_declared", "goto_point.toml"),
    ("colbert_patrol.py", "patrol", "colbert_patrol.toml"),
    ("lyons.py", "concurrent", "lyons.toml"),
    ("prs_goals.py", "docking", "prs_goals.toml"),
    ("charon_modes.py", "round_the_room", "charon_modes.toml"),
    ("rap_approach_track.py", "approach_track", "rap_approach_track.toml"),
    ("wrong_never.py", "announce_after", "open_floor.toml"),
    ("wrong_conflict.py", "arbitrated", "open_floor.toml"),
])
def test_physics_runs_of_correct_specs_raise_no_alarm(file: str, name: str, world: str,
                                                       tmp_path: Path) -> None:
    m, s = example(file, name)
    results = checked(s, m.name, tmp_path)
    assert any(r.verdict == "PROVEN" for r in results)
    x = crosscheck(s, physics(s, WORLDS / world, duration=40.0), results)
    assert x.ok, [a.message for a in x.alarms]
    assert any("phase stay" in c for c in x.checked)


# -- a broken lowering: the fixture drops the timer guard of `till(after(T))` ------------------

@pytest.fixture
def broken_lowering(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """The lowering forgets every ``after(T)`` way out of a phase: a phase that the timer
    ends becomes one that never ends, so the automaton no longer has the real runs."""
    real = lowering._sources

    def without_timers(e: Any, ctx: Any) -> list[Any]:
        return [s for s in real(e, ctx) if not s.why.startswith("after(")]

    monkeypatch.setattr(lowering, "_sources", without_timers)
    forget()  # automata lowered before are kept for campaigns: lower afresh
    yield
    forget()


def test_a_lowering_that_drops_a_guard_raises_a_soundness_alarm(tmp_path: Path) -> None:
    m, s = example("wrong_conflict.py", "arbitrated")
    trace = physics(s, OPEN)  # the real run: the wheels for 2 s, then done
    assert crosscheck(s, trace, checked(s, m.name, tmp_path / "good")).ok
    mp = pytest.MonkeyPatch()
    real = lowering._sources
    mp.setattr(lowering, "_sources",
               lambda e, ctx: [x for x in real(e, ctx) if not x.why.startswith("after(")])
    forget()
    try:
        results = checked(s, m.name, tmp_path / "broken")
        x = crosscheck(s, trace, results)
    finally:
        mp.undo()
        forget()
    bugs = [a for a in x.alarms if a.cause == "soundness"]
    assert bugs, x.to_json()
    assert bugs[0].tick == 200  # the timer ended the phase, which the automaton cannot
    assert "leaves the lowered automaton" in bugs[0].message
    assert "BUG" in bugs[0].message


def test_the_broken_lowering_fixture_is_caught_on_a_sequence_example(
        broken_lowering: None, tmp_path: Path) -> None:
    # lyons' sequential batch waits with after(): with the timers gone the phase after the
    # wait never starts in the automaton, but it does in the run
    m, s = example("lyons.py", "sequential")
    x = crosscheck(s, physics(s, WORLDS / "lyons.toml"), checked(s, m.name, tmp_path))
    assert any(a.cause == "soundness" for a in x.alarms), x.to_json()


# -- a verdict wrongly PROVEN: the property is evaluated on every tick ----------------------

def test_a_wrong_proof_is_caught_on_the_tick_the_run_breaks_it(tmp_path: Path) -> None:
    m, s = example("wrong_conflict.py", "goto_with_nudge")
    results = checked(s, m.name, tmp_path)
    assert {r.property: r.verdict for r in results}["no effector conflict"] == "VIOLATED"
    # pretend a buggy checker had proven it (with a certificate that re-checks)
    cert = next(r.certificate for r in results if r.verdict == "PROVEN")
    lie = [dataclasses.replace(r, verdict="PROVEN", certificate=cert)
           if r.property == "no effector conflict" else r for r in results]
    x = crosscheck(s, physics(s, OPEN), lie)
    wrong = [a for a in x.alarms if a.property == "no effector conflict"]
    assert wrong and wrong[0].cause == "soundness" and wrong[0].tick == 0
    assert "was PROVEN but this run breaks it" in wrong[0].message


def test_a_certificate_that_does_not_recheck_is_an_alarm(tmp_path: Path) -> None:
    m, s = example("wrong_conflict.py", "arbitrated")
    results = checked(s, m.name, tmp_path)
    proven = next(r for r in results if r.verdict == "PROVEN")
    assert proven.certificate is not None
    Path(proven.certificate).write_text("(declare-const x Int)\n(assert (> x 0))\n(check-sat)\n")
    x = crosscheck(s, physics(s, OPEN), results)
    assert [a.property for a in x.alarms if a.cause == "soundness"] == [proven.property]


# -- the world breaks an assumption; a controller breaks its contract ------------------------

ROBOT = Robot("pioneer", [Odometry, HeadingControl, WheelControl, StuckDetection])
careful = spec(mk_task(WheelControl.set_wheel_speeds((0.2, 0.2)),
                       after(3.0) | StuckDetection.stuck),
               name="careful", robot=ROBOT, properties=[deadline(5.0, name="ends within 5 s")],
               assumptions=[at_most(StuckDetection.stuck, 0)],
               description="drives 3 s unless stuck, which the world promises never happens")


def test_an_event_the_assumptions_exclude_is_an_assumption_alarm(tmp_path: Path) -> None:
    results = checked(careful, "tests", tmp_path)
    assert {r.property: r.verdict for r in results}["ends within 5 s"] == "PROVEN"
    trace = physics(careful, OPEN, {"events": [{"time": 1.0, "event": "stuck"}]})
    x = crosscheck(careful, trace, results)
    assert x.alarms and x.alarms[0].cause == "assumption"
    assert x.alarms[0].tick == 100
    assert "at most 0 time(s)" in x.alarms[0].message
    assert not [a for a in x.alarms if a.cause == "soundness"]
    # the same run without the event is covered
    assert crosscheck(careful, physics(careful, OPEN), results).ok


def test_a_controller_slower_than_its_contract_is_a_contract_alarm(tmp_path: Path) -> None:
    # the first move(1) of the patrol is held up for 5 s: its contract allows at most 2.9 s
    m, s = example("wrong_deadline.py", "patrol_40s")
    results = checked(s, m.name, tmp_path)
    stall = {"actions": [{"time": 3.0, "action": "stick", "on": True},
                         {"time": 8.0, "action": "stick", "on": False}]}
    x = crosscheck(s, physics(s, OPEN, stall, duration=45.0), results)
    contract = [a for a in x.alarms if a.cause == "contract"]
    assert contract, x.to_json()
    first = contract[0]
    assert "broke its contract" in first.message and first.details["contract"]
    assert first.details["by_seconds"] > 0
    # what the proof says about this run is marked not covered, not a bug
    assert not [a for a in x.alarms if a.cause == "soundness"]


@pytest.mark.parametrize("value", [0, False, 2])
def test_an_occurrence_valued_0_or_false_is_an_occurrence_for_the_assumptions(
        value: Any, tmp_path: Path) -> None:
    # the evaluator ends the wait on any value but None (a bump straight ahead has bearing 0),
    # so the cross-check must count it against not_before (found by the differential harness)
    from frob_spec import not_before, sensor_event, wait

    e = sensor_event("e")
    s = spec(wait(e), name="early", assumptions=[not_before(e, 0.05)],
             properties=[deadline(0.05, "d")])
    results = checked(s, "tests", tmp_path)
    steps = replay(s, {}, 10, 0.01, lambda step: False, {3: {"e": value}}).steps
    assert steps[-1].status == "done" and steps[-1].tick == 3
    x = crosscheck(s, _trace_of(s, steps, 0.01), results)
    assert [a.cause for a in x.alarms][:1] == ["assumption"], x.to_json()
    assert not [a for a in x.alarms if a.cause == "soundness"]


def test_what_follows_a_broken_assumption_is_not_a_soundness_alarm(tmp_path: Path) -> None:
    # e1 at tick 5 breaks not_before and ends the till (and the drive in it) early; the
    # run leaves the automaton there, which the assumption alarm covers: no soundness alarm
    # may be placed before it (found by the differential harness)
    from frob_spec import both, lift_t, no_command, not_before, receive, send, sensor_event
    from frob_spec import task as task_fn

    @task_fn
    def seq():  # type: ignore[no-untyped-def]
        yield send("t2", 1)
        yield lift_t(no_command()).till(after(0.1))

    e1 = sensor_event("e1")
    s = spec(both(receive("t2"), seq()).till(e1.map(lambda v: v * 2)), name="early_e1",
             assumptions=[not_before(e1, 0.08)], properties=[deadline(0.05, "d")])
    results = checked(s, "tests", tmp_path)
    steps = replay(s, {}, 20, 0.01, lambda step: False, {5: {"e1": 2}}).steps
    assert steps[-1].status == "done" and steps[-1].tick == 5
    x = crosscheck(s, _trace_of(s, steps, 0.01), results)
    assert [(a.cause, a.tick) for a in x.alarms] == [("assumption", 5)], x.to_json()


# -- the over-approximation, on generated event schedules ------------------------------------

def _trace_of(s: Spec, steps: list[Any], dt: float) -> Trace:
    from frob_spec.recording import trace_header

    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **trace_header(s, dt)})
    ticks = [to_json_value(st.to_record()) for st in steps]
    return Trace(header=head, ticks=ticks, end={"type": "end"})  # type: ignore[arg-type]


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(stuck=st.lists(st.integers(min_value=1, max_value=2500), max_size=1, unique=True))
def test_reference_runs_under_any_allowed_events_are_runs_of_the_automaton(
        stuck: list[int]) -> None:
    # the approach of colbert_patrol assumes stuck at most once: any such schedule, run in
    # the reference semantics on the kinematic robot, must conform and break no proof
    _m, s = _approach()
    rep = replay(s, {"stuck": sorted(stuck)}, 3000, 0.01, lambda step: False)
    x = crosscheck(s, _trace_of(s, rep.steps, 0.01), _approach_results())
    assert x.ok, [a.message for a in x.alarms]


_cache: dict[str, Any] = {}


def _approach() -> tuple[Any, Spec]:
    if "spec" not in _cache:
        _cache["spec"] = example("colbert_patrol.py", "approach")
    return _cache["spec"]  # type: ignore[no-any-return]


def _approach_results() -> list[Result]:
    if "results" not in _cache:
        import tempfile

        m, s = _approach()
        _cache["results"] = checked(s, m.name, Path(tempfile.mkdtemp()))
    return _cache["results"]  # type: ignore[no-any-return]


def test_stays_split_a_trace_into_runs_of_each_task() -> None:
    def rec(k: int, *names: str) -> dict[str, Any]:
        return {"tick": k, "active": [{"task": n, "file": "f.py", "line": ord(n), "path": n,
                                       "branch": "main"} for n in names]}
    got = stays([rec(0, "a"), rec(1, "a", "b"), rec(2, "b"), rec(3, "a", "b")])
    assert [(s.task, s.first, s.last, s.open) for s in got] == [
        ("a", 0, 1, False), ("b", 1, 3, True), ("a", 3, 3, True)]
    # a task that ends and starts again on one tick: the same entry, a new `since`
    again = [{"tick": k, "active": [{"task": "w", "file": "f.py", "line": 1, "path": "w",
                                     "branch": "main", "since": 10 * (k // 10)}]}
             for k in range(25)]
    assert [(s.first, s.last, s.since) for s in stays(again)] == [
        (0, 9, 0), (10, 19, 10), (20, 24, 20)]


def test_each_round_of_a_loop_is_checked_against_its_window(tmp_path: Path) -> None:
    # RAP's track loop waits 0.1 s per round, with instant steps between: the trace's
    # `since` splits the rounds, each is checked (none exceeds its window) and none pinned
    m, s = example("rap_approach_track.py", "approach_track")
    trace = physics(s, WORLDS / "rap_approach_track.toml", duration=10.0)
    rounds = [st for st in stays(trace.ticks) if st.task == "wait"]
    assert len(rounds) > 10 and all(st.ticks <= 11 for st in rounds)
    results = checked(s, m.name, tmp_path)
    x = crosscheck(s, trace, results)
    assert x.ok and not x.notes, x.to_json()
    # a trace written before tasks said when they started: the rounds run together into
    # one stay, which is recognised as a loop's body back to back and not held to one window
    old = [{**t, "active": [{k: v for k, v in a.items() if k != "since"} for a in t["active"]]}
           for t in trace.ticks]
    assert len([st for st in stays(old) if st.task == "wait"]) < len(rounds)
    y = crosscheck(s, Trace(header=trace.header, ticks=old, end=trace.end), results)
    assert y.ok and any("back to back" in n for n in y.notes), y.to_json()


# -- the command ---------------------------------------------------------------------------

def test_the_command_exits_0_for_a_covered_run_and_1_for_an_alarm(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _m, s = example("wrong_conflict.py", "arbitrated")
    good = tmp_path / "good.jsonl"
    run(s, load_world(OPEN), None, duration=5, trace=good)
    args = ["--no-cache", "--out", str(tmp_path / "c"), "--json", str(tmp_path / "x.json")]
    assert main(["crosscheck", str(good), *args]) == 0
    assert "no alarm" in capsys.readouterr().out
    bad = tmp_path / "stuck.jsonl"
    scen = parse_scenario({"version": 1, "events": [{"time": 1.0, "event": "stuck"}]})
    here = load_path(Path(__file__))
    assert any(x.name == "careful" for x in here.specs)
    run(careful, load_world(OPEN), scen, duration=5, trace=bad)
    assert main(["crosscheck", str(bad), *args]) == 1
    out = capsys.readouterr().out
    assert "assumption" in out and "1 alarm" in out


@pytest.mark.parametrize("damage", ["truncated", "version", "nan", "huge", "schema",
                                    "not json", "other spec"])
def test_bad_traces_exit_3_with_the_file_named(damage: str, tmp_path: Path,
                                                capfd: pytest.CaptureFixture[str]) -> None:
    _m, s = example("wrong_conflict.py", "arbitrated")
    path = tmp_path / "t.jsonl"
    run(s, load_world(OPEN), None, duration=1, trace=path)
    lines = path.read_text().splitlines()
    if damage == "truncated":
        text = "\n".join(lines[:-1])[:-7]
    elif damage == "version":
        text = "\n".join([lines[0].replace('"version":1', '"version":7'), *lines[1:]])
    elif damage == "nan":
        text = "\n".join([lines[0], lines[1].replace('"time":0.0', '"time":NaN'), *lines[2:]])
    elif damage == "huge":
        text = "\n".join([lines[0], lines[1].replace('"time":0.0', '"time":1e999'), *lines[2:]])
    elif damage == "schema":
        text = "\n".join([lines[0], lines[1].replace('"status":"running"', '"status":"dozing"'),
                          *lines[2:]])
    elif damage == "not json":
        text = "this is not a trace\n"
    else:
        text = "\n".join([lines[0].replace('"task":"arbitrated"', '"task":"nobody"'), *lines[1:]])
    path.write_text(text + "\n")
    code = main(["crosscheck", str(path), "--no-cache", "--out", str(tmp_path / "c")])
    err = capfd.readouterr().err
    assert code == 3
    assert "Traceback" not in err
    assert "error:" in err and ("t.jsonl" in err or "nobody" in err)


def test_run_cross_checks_unless_told_not_to(tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    target = f"{Path(__file__)}:careful"
    scen = tmp_path / "stuck.toml"
    scen.write_text('version = 1\n[[events]]\ntime = 1.0\nevent = "stuck"\n')
    base = ["run", target, "--world", str(OPEN), "--out", str(tmp_path / "c")]
    assert main([*base, "--duration", "5"]) == 0
    assert "crosscheck of the run: no alarm" in capsys.readouterr().out
    # the task ends done, but the world broke the assumption the proofs rest on
    assert main([*base, "--scenario", str(scen)]) == 1
    out = capsys.readouterr().out
    assert "ended      done" in out and "assumption" in out
    assert main([*base, "--scenario", str(scen), "--no-crosscheck"]) == 0
    assert "crosscheck" not in capsys.readouterr().out


def test_a_resume_that_ends_a_suspension_is_a_run_of_the_automaton(tmp_path: Path) -> None:
    # found by a fuzz campaign: patrol2 interrupted at 14.7 s and resumed at 59.68 s; the
    # lowering once had the suspension never end, so the resumed run left the automaton
    m, s = example("colbert_patrol2.py", "patrol2_supervised")
    keys = {"events": [{"time": 14.7, "event": "key", "value": "i"},
                       {"time": 59.68, "event": "key", "value": "r"}]}
    trace = physics(s, WORLDS / "colbert_patrol2.toml", keys, duration=62.0)
    suspended = [st for st in stays(trace.ticks) if st.task == "patrol2" and not st.open]
    assert suspended and suspended[0].last + 1 == 5968  # the resume's tick ends it
    x = crosscheck(s, trace, checked(s, m.name, tmp_path))
    assert x.ok, [a.message for a in x.alarms]


# -- the end of the run -------------------------------------------------------------------------

def test_a_run_that_ends_where_no_alternative_can_is_a_soundness_alarm() -> None:
    """A receive that takes a waiting message on its start tick ends the run then; with
    the encoding put a tick late (a mutant), no stay shows it (the receive has none), but
    the tick the task ended on does."""
    from checker.difftest.environment import Env
    from checker.difftest.mutants import MUTANTS
    from checker.difftest.oracle import _trace, run_env
    from frob_spec import after, both, receive, send, spec, wait

    s = spec(both(send("t"), wait(after(0.03)).then(lambda _: receive("t"))), name="ends")
    steps = run_env(s, Env({}, {})).steps
    assert [st.status for st in steps][-1] == "done" and steps[-1].tick == 3
    forget()
    assert crosscheck(s, _trace(s, steps), [], timeout=10, slack=0).ok
    with MUTANTS["(2) a waiting message taken a tick late"]():
        forget()
        x = crosscheck(s, _trace(s, steps), [], timeout=10, slack=0)
    forget()
    [alarm] = x.alarms
    assert alarm.cause == "soundness" and alarm.tick == 3
    assert "the run ends" in alarm.message
