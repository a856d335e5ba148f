"""Named regressions: specs that once got a PROVEN the reference evaluator refutes.

Each is the smallest form of one class of wrong verdict. Every test checks the spec, then
shows in the evaluator that the property really is broken, and that the checker now says
VIOLATED with a counterexample (or at least never PROVEN).
"""

from __future__ import annotations

import fractions
from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from frob_spec import (
    SPEED,
    WHEELS,
    Controller,
    Evaluator,
    InstantaneousLoopError,
    Keyboard,
    after,
    at_most,
    both,
    db,
    db_set,
    deadline,
    forever,
    get_state,
    holds,
    is_running,
    lift,
    lift_t,
    message,
    min_separation,
    named,
    occurs_within,
    receive,
    repeat,
    send,
    sensor,
    sensor_event,
    snapshot_now,
    spawn,
    spec,
    status,
    task,
    terminate,
    wait,
    when,
)
from frob_spec.properties import Spec
from frob_spec.trace import read_trace

W = Controller({WHEELS: (0.2, 0.2)}, name="w")
W2 = Controller({WHEELS: (0.1, 0.1)}, name="w2")


def verdicts(s: Spec, tmp_path: Path) -> dict[str, Any]:
    return {r.property: r for r in check_spec(s, "regression", CheckOptions(out=tmp_path))}


def run(s: Spec, ticks: int, inputs: Any = None) -> list[Any]:
    ev = Evaluator(s.task, dt=0.01)
    steps = []
    for k in range(ticks):
        steps.append(ev.step(inputs(k) if inputs else {}))
        if ev.done:
            break
    return steps


def assert_replays(r: Any) -> None:
    """A VIOLATED verdict's counterexample is a trace that shows the violation (a timelock's
    holds the ticks before the one that never ends)."""
    assert r.verdict == "VIOLATED", r.reason
    assert r.counterexample and Path(r.counterexample).exists()
    trace = read_trace(Path(r.counterexample))
    assert trace.header["counterexample"]["kind"] == r.kind
    assert trace.ticks or r.kind == "timelock"


# -- 1. terminate(name) of a named task -------------------------------------------------------

@task
def _worker():  # type: ignore[no-untyped-def]
    yield lift_t(W).till(after(0.5))
    yield send("done")


@task
def _boss():  # type: ignore[no-untyped-def]
    yield terminate("worker")
    yield receive("done")


def test_a_terminated_named_worker_never_sends_so_its_boss_deadlocks(tmp_path: Path) -> None:
    s = spec(both(named("worker", _worker()), _boss()), name="terminated_sender")
    steps = run(s, 200)
    assert steps[-1].status == "running"
    assert any(a.task == "receive" or "receive" in a.path for a in steps[-1].active)
    assert_replays(verdicts(s, tmp_path)["no deadlock"])


@task
def _delayed_writer():  # type: ignore[no-untyped-def]
    yield wait(after(0.5))
    yield lift_t(W).till(after(0.5))


@task
def _goes_on():  # type: ignore[no-untyped-def]
    yield named("worker", _delayed_writer())
    yield lift_t(W).till(after(0.3))  # starts as soon as the named task is terminated


@task
def _rival():  # type: ignore[no-untyped-def]
    yield wait(after(0.1))
    yield lift_t(W2).till(after(0.3))


@task
def _killer():  # type: ignore[no-untyped-def]
    yield wait(after(0.05))
    yield terminate("worker")


def test_the_sequence_after_a_terminated_named_task_goes_on_at_once(tmp_path: Path) -> None:
    s = spec(both(_goes_on(), both(_rival(), _killer())), name="terminated_goes_on")
    assert any(st.conflicts for st in run(s, 100))
    assert_replays(verdicts(s, tmp_path)["no effector conflict"])


# -- 2. a receive whose message already waits --------------------------------------------------

@task
def _takes_waiting():  # type: ignore[no-untyped-def]
    yield send("m")
    yield wait(after(0.05))
    yield receive("m")  # the message arrived long ago: taken on the start tick
    yield lift_t(W).till(after(0.05))


@task
def _writes_at_five():  # type: ignore[no-untyped-def]
    yield wait(after(0.05))
    yield lift_t(W2).till(after(0.01))


def test_a_receive_of_a_waiting_message_ends_on_its_start_tick(tmp_path: Path) -> None:
    s = spec(both(_takes_waiting(), _writes_at_five()), name="receive_waiting")
    assert [st.tick for st in run(s, 50) if st.conflicts] == [5]
    r = verdicts(s, tmp_path)
    assert_replays(r["no effector conflict"])
    assert r["no timelock"].verdict == "PROVEN"  # ending at once is not a timelock


# -- 3. wait(message(topic)) is tied to the sends ----------------------------------------------

@task
def _waits_x():  # type: ignore[no-untyped-def]
    yield wait(message("x"))
    yield send("y")


@task
def _waits_y():  # type: ignore[no-untyped-def]
    yield wait(message("y"))
    yield send("x")


def test_two_tasks_waiting_for_each_others_message_event_deadlock(tmp_path: Path) -> None:
    s = spec(both(_waits_x(), _waits_y()), name="message_events")
    assert run(s, 100)[-1].status == "running"
    assert_replays(verdicts(s, tmp_path)["no deadlock"])


def test_a_message_event_sent_by_a_partner_ends_the_wait(tmp_path: Path) -> None:
    s = spec(both(wait(message("x")), send("x")), name="message_event_sent",
             properties=[deadline(0.02, "d")])
    assert run(s, 10)[-1].status == "done"
    r = verdicts(s, tmp_path)
    assert r["no deadlock"].verdict == "PROVEN"
    assert r["d"].verdict == "PROVEN"


# -- 4. an assumption on an event says nothing of a filtered form of it ---------------------------

def test_an_occurs_within_assumption_does_not_end_a_wait_on_a_filtered_event(
        tmp_path: Path) -> None:
    s = spec(wait(Keyboard.key.filter(lambda k: k == "q")), name="filtered",
             assumptions=[occurs_within(Keyboard.key, 1, 5)], properties=[deadline(6, "quit")])
    # pressing another key satisfies the assumption and leaves the wait for ever
    steps = run(s, 700, lambda k: {"key": "x"} if k == 100 else {})
    assert steps[-1].status == "running"
    assert verdicts(s, tmp_path)["quit"].verdict != "PROVEN"


# -- 5. forever(t) with a body instantaneous on some readings -------------------------------------

@task
def _sometimes_instant():  # type: ignore[no-untyped-def]
    x = yield snapshot_now(sensor("sonar0"))
    if x > 1:
        yield lift_t(W).till(after(0.1))
    return 1


def test_forever_of_a_body_instantaneous_on_some_readings_is_no_proven_timelock_freedom(
        tmp_path: Path) -> None:
    s = spec(forever(_sometimes_instant()), name="instant_forever")
    with pytest.raises(InstantaneousLoopError):
        Evaluator(s.task, dt=0.01).step({"sonar0": 0.0})
    assert_replays(verdicts(s, tmp_path)["no timelock"])


# -- verdicts within reach, and vacuity ---------------------------------------------------------

@task
def _late_loop():  # type: ignore[no-untyped-def]
    yield wait(after(1))
    yield forever(_sometimes_instant())


def test_a_timelock_reached_after_a_second_is_confirmed_by_a_longer_replay(
        tmp_path: Path) -> None:
    r = verdicts(spec(_late_loop(), name="late_timelock"), tmp_path)["no timelock"]
    assert_replays(r)
    assert read_trace(Path(r.counterexample)).header["counterexample"]["tick"] == 100


def test_assumptions_no_environment_satisfies_prove_nothing(tmp_path: Path) -> None:
    e = sensor_event("e")
    s = spec(lift_t(W).till(e), name="vacuous",
             assumptions=[occurs_within(e, 1, 1.1), occurs_within(e, 1.2, 1.3),
                          min_separation(e, 5)], properties=[deadline(2, "d")])
    r = verdicts(s, tmp_path)
    assert all(x.verdict == "UNKNOWN" and "vacuous" in x.reason for x in r.values()), \
        {k: (x.verdict, x.reason) for k, x in r.items()}


def test_the_same_windows_further_apart_are_not_vacuous(tmp_path: Path) -> None:
    e = sensor_event("e")
    s = spec(lift_t(W).till(e), name="fine",
             assumptions=[occurs_within(e, 1, 1.1), occurs_within(e, 7, 8),
                          min_separation(e, 5)], properties=[deadline(2, "d")])
    assert verdicts(s, tmp_path)["d"].verdict == "PROVEN"


def test_a_refuted_candidate_is_blocked_and_the_next_one_tried(tmp_path: Path) -> None:
    """The candidate loop: a first model the evaluator refutes does not end the search."""
    from checker.check import _Checker
    from checker.lowering import automaton

    s = spec(both(lift_t(W).till(sensor_event("e")), lift_t(W2).till(after(0.1))), name="two")
    c = _Checker(s, "two", CheckOptions(out=tmp_path))
    encs, _ = automaton(s, 0.01)
    calls: list[int] = []

    def attempt(model: Any) -> Any:
        calls.append(1)
        res = c.result("p", "conflict", "VIOLATED" if len(calls) == 3 else "UNKNOWN", "x",
                       0.0, s.loc)
        return res, encs[0], []

    r = c.search("p", "conflict", encs[0].formula(), encs, attempt, 0.0, s.loc)
    assert r.verdict == "VIOLATED" and len(calls) == 3


def test_a_deadlock_candidate_far_in_time_is_not_replayed_there(tmp_path: Path) -> None:
    """The runaway of a solver-chosen tick: confirmation stays within its tick bound."""
    import resource

    speed = Controller({SPEED: 0.3}, name="speed")
    body = both(lift_t(speed).till(after(0.04)), wait(sensor_event("e2"))).till(
        sensor_event("e1"))
    s = spec(repeat(3, body), name="hang", assumptions=[at_most(sensor_event("e1"), 0)],
             properties=[deadline(0.13, "d")])
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    r = check_spec(s, "hang", CheckOptions(out=tmp_path, timeout=3))
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert {x.property: x.verdict for x in r}["d"] == "VIOLATED"
    assert grown_mb < 500


# -- stand-ins never choose -----------------------------------------------------------------------

@task
def _rounds_by_reading():  # type: ignore[no-untyped-def]
    x = yield snapshot_now(sensor("sonar0"))
    yield repeat(int(x), lift_t(W).till(after(1)))  # int() of a stand-in once read as 1


def test_int_of_an_untracked_reading_is_refused_not_read_as_one(tmp_path: Path) -> None:
    s = spec(_rounds_by_reading(), name="int_reading", properties=[deadline(1.5, "d")])
    assert run(s, 400, lambda k: {"sonar0": 3.0})[-1].tick >= 299  # three rounds
    r = verdicts(s, tmp_path)["d"]
    assert r.verdict == "UNKNOWN" and "does not track" in r.reason


@task
def _maybe_goal():  # type: ignore[no-untyped-def]
    goal = (yield get_state())["goal"]
    if goal is None:
        yield lift_t(W).till(after(3))
    return goal


def test_is_none_on_an_untracked_value_forks_both_ways(tmp_path: Path) -> None:
    s = spec(_maybe_goal(), name="is_none", properties=[deadline(1, "d")])
    ev = Evaluator(s.task, dt=0.01, state={"goal": None})
    steps = [ev.step({}) for _ in range(150)]
    assert steps[-1].status == "running"
    assert verdicts(s, tmp_path)["d"].verdict != "PROVEN"


@task
def _move_by_reading():  # type: ignore[no-untyped-def]
    from frob_spec.primitives import move

    x = yield snapshot_now(sensor("sonar0"))
    yield move(x)


def test_a_primitive_of_untracked_size_still_drives_its_effectors(tmp_path: Path) -> None:
    s = spec(both(_move_by_reading(), lift_t(W).till(after(0.5))), name="move_by_reading")
    assert verdicts(s, tmp_path)["no effector conflict"].verdict != "PROVEN"


# -- found by the differential harness ----------------------------------------------------------

@task
def _receives_t1(n: int):  # type: ignore[no-untyped-def]
    yield receive("t1")


def test_a_race_that_on_some_way_never_ends_keeps_that_way(tmp_path: Path) -> None:
    """Both receives wait for ever (nobody sends): a run the automaton must have."""
    s = spec(receive("t2") | _receives_t1(0), name="race_never_ends")
    assert run(s, 60)[-1].status == "running"
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values())
    assert_replays(r["no deadlock"])


@task
def _spawns_a_command():  # type: ignore[no-untyped-def]
    from frob_spec import SPEED, command, spawn

    yield spawn("s2", command(SPEED, 0.2))
    yield lift_t(Controller({WHEELS: (0.2, 0.2)})).till(after(0.03))


@task
def _terminates_s2():  # type: ignore[no-untyped-def]
    yield terminate("s2")


def test_a_spawned_command_before_a_terminate_on_the_same_tick_is_issued(tmp_path: Path) -> None:
    s = spec(both(_spawns_a_command(), _terminates_s2()), name="spawn_terminate_tie")
    assert run(s, 5)[0].conflicts
    assert_replays(verdicts(s, tmp_path)["no effector conflict"])


def test_a_terminate_before_the_spawn_on_its_tick_does_nothing(tmp_path: Path) -> None:
    from frob_spec import spawn

    @task
    def spawner():  # type: ignore[no-untyped-def]
        yield spawn("s2", lift_t(W).till(after(0.05)))
        yield lift_t(W2).till(after(0.5))

    s = spec(both(terminate("s2"), spawner()), name="terminate_first")
    assert any(st.conflicts for st in run(s, 20))
    assert_replays(verdicts(s, tmp_path)["no effector conflict"])


def test_a_spawn_inside_a_spawned_task_belongs_to_the_same_scope(tmp_path: Path) -> None:
    from frob_spec import pure, spawn

    s = spec(spawn("s1", spawn("s1", pure(0))), name="nested_spawn")
    assert run(s, 5)[-1].status == "done"
    assert {x.verdict for x in verdicts(s, tmp_path).values()} == {"PROVEN"}


def test_an_impossible_way_of_a_restoring_task_leaves_the_other_runs(tmp_path: Path) -> None:
    from frob_spec import maintain, pure, race, true_b

    s = spec(maintain(true_b(), race(pure(0), pure(1)), wait(after(0.03))), name="maintain",
             properties=[deadline(0.5, "d")])
    assert run(s, 10)[-1].status == "done"
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values())


def test_a_drive_till_a_message_nobody_sends_runs_on(tmp_path: Path) -> None:
    """The termination's way that ends needs a send there is none of; the way where it never
    comes (and the drive runs on) must stay (soak seed 49)."""
    s = spec(lift_t(W).till(message("t2")), name="till_message", properties=[deadline(0.86, "d")])
    assert run(s, 120)[-1].status == "running"
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values())
    assert_replays(r["d"])


# -- soak findings: a freeze, a handler's spawn, a continued body, a bare sensor --------------

def _conforms(s: Spec, steps: list[Any], results: dict[str, Any]) -> list[str]:
    """The alarms of the cross-check of the evaluator's ``steps`` against ``results``."""
    from checker.crosscheck import crosscheck
    from frob_spec.recording import trace_header
    from frob_spec.trace import FORMAT_NAME, TRACE_VERSION, Trace, to_json_value

    head = to_json_value({"type": "header", "format": FORMAT_NAME, "version": TRACE_VERSION,
                          **trace_header(s, 0.01)})
    trace = Trace(header=head, ticks=[to_json_value(st.to_record()) for st in steps],
                  end={"type": "end"})  # type: ignore[arg-type]
    return [a.message for a in crosscheck(s, trace, list(results.values())).alarms]


def test_a_body_frozen_by_a_maintain_may_stay_past_its_window(tmp_path: Path) -> None:
    """A condition that always fails freezes the body for ever: its 0.05 s wait is active
    the whole run (soak seed 1420: the cross-check called that a lowering bug)."""
    from frob_spec import false_b, maintain, pure

    s = spec(maintain(false_b(), pure(0), wait(after(0.05))), name="frozen",
             properties=[deadline(0.05, "d")])
    steps = run(s, 100)
    assert steps[-1].status == "running"
    r = verdicts(s, tmp_path)
    assert_replays(r["d"])
    assert _conforms(s, steps, r) == []


def test_a_sensor_no_robot_has_gets_a_reading_in_the_counterexample(tmp_path: Path) -> None:
    """A monitor reads a bare sensor: the confirming replay gives it a reading and records
    it (soak seed 1420: 'no value for sensor input' left a broken deadline UNKNOWN)."""
    from frob_spec import never_

    s = spec(lift_t(W).till(after(0.5)), name="bare",
             properties=[deadline(0.1, "d"), never_(sensor("x") == 7, "p")])
    r = verdicts(s, tmp_path)
    assert_replays(r["d"])
    head = read_trace(Path(r["d"].counterexample)).header["counterexample"]
    assert head["readings"]["0"] == {"x": 0}
    # fed back, the recorded inputs show the same run
    ticks = read_trace(Path(r["d"].counterexample)).ticks
    steps = run(s, len(ticks), lambda k: ticks[k]["inputs"])
    assert steps[-1].status == "running" and steps[-1].tick >= 10


def test_a_spawn_in_a_handler_way_that_never_runs_leaves_the_other_runs(tmp_path: Path) -> None:
    """A resume handler spawns a task; the handler's ways are optional copies, and so is
    what they spawn (soak seed 1119: every property was 'vacuous' and the worst case 0 s)."""
    from frob_spec import camera, interrupt, lift, no_command, pure, resume, spawn, when

    @task
    def boss():  # type: ignore[no-untyped-def]
        yield lift_t(no_command()).till(after(0.01))
        yield interrupt("n1")
        yield lift_t(no_command()).till(after(0.1))
        yield resume("n1")
        yield lift_t(no_command()).till(after(0.18))

    watch = camera(True).till_b(lambda out: when(lift(lambda d: "wheels" in d, out)))
    s = spec(both(named("n1", pure(0), on_resume=spawn("s1", watch)), boss()), name="handler",
             properties=[deadline(0.2, "late")])
    steps = run(s, 100)
    assert steps[-1].status == "done" and steps[-1].tick == 29
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values())
    assert_replays(r["late"])
    assert _conforms(s, steps, r) == []


def test_a_resume_without_restart_goes_on_where_the_body_was(tmp_path: Path) -> None:
    """``restart=False``: the body is frozen, not started over. Its message arrives while
    it is suspended and is missed, so its wait lasts for ever; the send before the freeze is
    not sent again (soak seed 837: the encoding had the body's send again after the resume,
    ending the wait)."""
    from frob_spec import interrupt, no_command, resume

    @task
    def boss():  # type: ignore[no-untyped-def]
        yield interrupt("n1")
        yield lift_t(no_command()).till(after(0.05))
        yield resume("n1")

    body = both(wait(message("t1")), send("t1", 1))
    s = spec(both(named("n1", body, restart=False), boss()), name="going_on",
             properties=[deadline(0.6, "d")])
    steps = run(s, 160)
    assert steps[-1].status == "running"
    r = verdicts(s, tmp_path)
    assert r["no deadlock"].verdict != "PROVEN"
    assert_replays(r["d"])
    assert _conforms(s, steps, r) == []


def test_a_wait_in_a_copy_that_does_not_run_needs_no_event(tmp_path: Path) -> None:
    """A witness's event ticks come only from phases that ran: a wait in a restoring copy
    that does not run has an end the solver may put below zero (soak seed 727: the
    counterexample header then failed its schema, and the checker crashed)."""
    from frob_spec import always, maintain, pure, true_b

    s = spec(maintain(true_b(), wait(sensor_event("e1")).till(sensor_event("e1")), pure(0)),
             name="restore", properties=[deadline(1.06, "d"), always(sensor("x") != 1, "p")])
    r = verdicts(s, tmp_path)
    assert r["d"].verdict != "VIOLATED", r["d"].reason  # the body ends at once
    assert_replays(r["p"])
    for x in r.values():
        for ticks in (x.details.get("events") or {}).values():
            assert min(ticks) >= 0


def test_a_task_spawned_on_the_tick_its_scope_ends_still_runs_that_tick(
        tmp_path: Path) -> None:
    """The spawn steps its task at once: its command on the tick the body ends is issued,
    beside the body's own (soak seed 207: conflict freedom was PROVEN)."""
    from frob_spec import camera, spawn

    @task
    def snap():  # type: ignore[no-untyped-def]
        yield camera(True)

    s = spec(spawn("s1", snap()).then(lambda _: camera(True)), name="same_tick")
    assert run(s, 5)[0].conflicts
    assert_replays(verdicts(s, tmp_path)["no effector conflict"])


def test_a_spawned_task_that_raises_on_its_spawn_tick_ends_the_scope(tmp_path: Path) -> None:
    """The raise and the spawn share a tick: the body's spawn is executed on the tick the
    raise ends it (soak seed 208: every property was 'vacuous')."""
    from frob_spec import TaskException, fail, spawn

    class Oops(TaskException):
        pass

    @task
    def body():  # type: ignore[no-untyped-def]
        yield wait(after(0.05))
        yield spawn("s1", fail(Oops("failed")))
        yield lift_t(W).till(after(0.1))

    s = spec(body(), name="raises_at_once", properties=[deadline(0.1, "d")])
    steps = run(s, 30)
    assert steps[-1].status == "failed" and steps[-1].tick == 5
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values())
    assert r["d"].verdict == "PROVEN", r["d"].reason


def test_a_task_function_called_twice_that_spawns_a_raising_task_has_runs(
        tmp_path: Path) -> None:
    """One lowered task used twice holds one Spawn object twice; the scope names the spawn
    that raises by identity, so it took both for it and no run was left (soak seed 8072:
    every property 'vacuous'). The evaluator ends on the first raise."""
    from frob_spec import TaskException, fail, spawn

    class Oops(TaskException):
        """What the spawned task raises."""

    @task
    def inner():  # type: ignore[no-untyped-def]
        yield spawn("s1", fail(Oops("failed")))
        yield lift_t(W).till(after(0.2))

    @task
    def outer():  # type: ignore[no-untyped-def]
        yield wait(after(0.05))
        yield inner()

    s = spec(outer().then(lambda _: outer()), name="twice", properties=[deadline(0.1, "d")])
    steps = run(s, 60)
    assert steps[-1].status == "failed" and steps[-1].tick == 5
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values()), r
    assert r["d"].verdict == "PROVEN", r["d"].reason


def test_a_time_limit_around_a_spawn_does_not_bound_the_spawned_task(tmp_path: Path) -> None:
    """The spawned task belongs to its scope: it runs on past the time limit around the
    spawn and sends on tick 5. It was lowered within the limit, its send cut off, so the run
    that receives it was in no way of the automaton (soak seeds 7920 and 10622)."""
    from frob_spec import receive, send, spawn

    @task
    def sender():  # type: ignore[no-untyped-def]
        yield wait(after(0.05))
        yield send("t1", 2)

    s = spec(both(spawn("s1", sender()).time_limit(0.01), receive()), name="limited_spawn")
    steps = run(s, 30)
    assert steps[-1].status == "done" and steps[-1].result == (None, 2), steps[-1]
    r = verdicts(s, tmp_path)
    assert r["no deadlock"].verdict == "PROVEN", r["no deadlock"].reason


def test_a_spawned_task_that_terminates_itself_stops_there(tmp_path: Path) -> None:
    """The terminate is inside the spawned task itself, walked after its spawn: a spawned
    task is tied to every terminate of the run once all are walked (soak seed 501: the run
    left the automaton at the terminate)."""
    from frob_spec import HeadingControl, spawn

    @task
    def timer():  # type: ignore[no-untyped-def]
        yield wait(after(0.05))
        yield terminate("s1")

    from frob_spec import no_command

    turning = lift_t(HeadingControl.set_speed(0.3)).till(after(0.1))
    s = spec(both(spawn("s1", both(timer(), turning)), lift_t(no_command()).till(after(0.15))),
             name="self_stop")
    steps = run(s, 30)
    turns = [st.tick for st in steps if any("set_speed" in a.path for a in st.active)]
    assert turns == list(range(5))  # the turn stops at the terminate, tick 5
    r = verdicts(s, tmp_path)
    assert _conforms(s, steps, r) == []


def test_a_named_task_that_blocks_before_its_own_terminate_deadlocks(tmp_path: Path) -> None:
    """A receive nobody sends to, then a terminate of the task itself: the run blocks for
    ever (soak seed 537: deadlock freedom and a deadline were PROVEN, through a receive that
    'ended' on its start tick with no message and a named task that had to be terminated)."""

    @task
    def body():  # type: ignore[no-untyped-def]
        yield receive("t1")
        yield terminate("n2")

    s = spec(named("n2", body()), name="blocked", properties=[deadline(0.06, "d")])
    assert run(s, 100)[-1].status == "running"
    r = verdicts(s, tmp_path)
    assert_replays(r["no deadlock"])
    assert_replays(r["d"])



def test_a_filtered_message_wait_may_let_every_message_by(tmp_path: Path) -> None:
    """The one message sent is odd and the wait takes only even ones: it waits for ever
    though a message came (soak seed 13580: deadlock freedom was PROVEN, since a wait for a
    message was taken to wait for ever only if none is sent)."""
    s = spec(both(wait(message("t2").filter(lambda v: v % 2 == 0)), send("t2", 1)),
             name="filtered")
    assert run(s, 100)[-1].status == "running"
    assert_replays(verdicts(s, tmp_path)["no deadlock"])


# -- a terminate of a name read from data -------------------------------------------------------

@task
def _terminates_by_data():  # type: ignore[no-untyped-def]
    yield db_set("k", "courier")
    yield spawn("courier", wait(after(0.05)).then(lambda _: send("t")))
    name = yield snapshot_now(db("k"))  # the checker does not track db: a stand-in
    yield terminate(name)  # ends the courier before it sends
    yield receive("t")


def test_a_terminate_of_a_name_read_from_data_may_end_any_task(tmp_path: Path) -> None:
    """The name was taken as the stand-in's text, which names no task: the courier was never
    stopped in the automaton, so it always sent and deadlock freedom was PROVEN (found by
    the cross-check's end-of-run pin on RAP's drop-off, which terminates the monitor it
    remembered in db)."""
    s = spec(_terminates_by_data(), name="terminate_by_data")
    steps = run(s, 200)
    assert steps[-1].status == "running"
    assert any("receive" in a.path for a in steps[-1].active)
    assert_replays(verdicts(s, tmp_path)["no deadlock"])


def test_a_spawn_under_a_name_read_from_data_is_refused(tmp_path: Path) -> None:
    @task
    def spawns_by_data():  # type: ignore[no-untyped-def]
        name = yield snapshot_now(db("k"))
        yield spawn(name, wait(after(0.05)))

    r = verdicts(spec(spawns_by_data(), name="spawn_by_data"), tmp_path)["no deadlock"]
    assert r.verdict == "UNKNOWN"
    assert "name of a spawned task depends on a value" in r.reason


@task
def _sends_by_data():  # type: ignore[no-untyped-def]
    yield db_set("k", "go")
    topic = yield snapshot_now(db("k"))
    yield send(topic)


@task
def _drives_when_told():  # type: ignore[no-untyped-def]
    yield receive("go")
    yield lift_t(W).till(after(0.1))


def test_a_send_on_a_topic_read_from_data_is_refused(tmp_path: Path) -> None:
    """The topic was the stand-in's text, which no receive waits for: the receiver stayed
    stuck in the automaton and never drove, so conflict freedom was PROVEN while it drives
    beside another writer. Whatever topic the data names, the match is not decided
    silently: the properties are UNKNOWN, with the line."""
    s = spec(both(both(_sends_by_data(), _drives_when_told()), lift_t(W2).till(after(0.1))),
             name="send_by_data")
    assert any(st.conflicts for st in run(s, 30))
    r = verdicts(s, tmp_path)["no effector conflict"]
    assert r.verdict == "UNKNOWN"
    assert "the topic of a send depends on a value" in r.reason


# -- a wait on a condition the environment does not drive ----------------------------------------

@pytest.mark.parametrize("condition", ["status", "db", "constant"])
def test_a_wait_on_a_condition_no_environment_drives_is_not_proven_deadlock_free(
        condition: str, tmp_path: Path) -> None:
    """A condition was taken as an environment event that may hold on any tick, so a wait
    on the status of a task that never runs, on a db value nothing writes, or on no reading
    at all was PROVEN deadlock-free while the evaluator waits there for ever. Only a
    condition over readings is left to the environment."""
    b = {"status": is_running("ghost"), "db": db("k", 0) > 1,
         "constant": lift(lambda: False)}[condition]
    s = spec(wait(holds(b)), name=f"waits_on_{condition}")
    steps = run(s, 300)
    assert steps[-1].status == "running"
    r = verdicts(s, tmp_path)["no deadlock"]
    assert r.verdict != "PROVEN", r.reason
    assert "may never hold" in r.reason


def test_a_wait_on_a_condition_over_readings_is_still_left_to_the_environment(
        tmp_path: Path) -> None:
    s = spec(wait(holds(sensor("front") < 0.5)), name="waits_on_a_reading")
    assert verdicts(s, tmp_path)["no deadlock"].verdict == "PROVEN"


def test_the_harness_finding_a_wait_for_a_status_that_never_comes(tmp_path: Path) -> None:
    """Soak seed 278, shrunk: a wait for a task that never runs to be terminated."""
    s = spec(wait(when(status("n2") == "terminated")), name="gen")
    assert run(s, 300)[-1].status == "running"
    assert verdicts(s, tmp_path)["no deadlock"].verdict != "PROVEN"


# -- a stand-in read as one value by its class, text or identity ---------------------------------

READS = {
    "isinstance": "isinstance(v, int)",
    "type": "type(v) is int",
    "str": 'str(v) == "3"',
    "f-string": 'f"{v}" == "3"',
    "repr": 'repr(v) == "3"',
    "is a constant": "v is not True",
    "through the standard library": "str(fractions.Fraction(v)) == '3'",
}


@pytest.mark.parametrize("how", sorted(READS))
def test_a_result_read_by_its_class_text_or_identity_is_refused(how: str,
                                                                 tmp_path: Path) -> None:
    """The stand-in for the value read back answered ``isinstance``, ``type``, ``str`` and
    the like as no real value would (False, ``"<result>"``), so the branch that drives beside
    another writer was never lowered and conflict freedom was PROVEN; the evaluator, reading
    3, conflicts on tick 0. Such a read is refused now (UNKNOWN, with the line)."""
    scope: dict[str, Any] = {"task": task, "db_set": db_set, "snapshot_now": snapshot_now,
                             "db": db, "lift_t": lift_t, "W": W, "after": after,
                             "fractions": fractions}
    exec(compile("@task\n"
                 "def picky():\n"
                 "    yield db_set('k', 3)\n"
                 "    v = yield snapshot_now(db('k'))\n"
                 f"    if {READS[how]}:\n"
                 "        yield lift_t(W).till(after(0.1))\n", str(tmp_path / "picky.py"), "exec"),
         scope)
    s = spec(both(scope["picky"](), lift_t(W2).till(after(0.1))), name=f"reads_{how}")
    assert run(s, 20)[0].conflicts
    r = verdicts(s, tmp_path)["no effector conflict"]
    assert r.verdict != "PROVEN", r.reason
    assert "does not track" in r.reason


def test_a_result_compared_by_value_still_forks(tmp_path: Path) -> None:
    @task
    def by_value():  # type: ignore[no-untyped-def]
        yield db_set("k", 3)
        v = yield snapshot_now(db("k"))
        if v in (3, 4):
            yield lift_t(W).till(after(0.1))

    s = spec(both(by_value(), lift_t(W2).till(after(0.1))), name="by_value")
    assert_replays(verdicts(s, tmp_path)["no effector conflict"])


def test_a_task_spawned_by_a_spawned_task_that_raises_ends_the_scope(tmp_path: Path) -> None:
    """A task spawned by a spawned task runs in the same scope, and its raise ends that scope
    (the evaluator fails on tick 5). The scope counted only its own body's spawns as ways
    to raise, so the inner raise had no way: no run at all (every property 'vacuous')."""
    from frob_spec import TaskException, fail, spawn

    class Oops(TaskException):
        """What the inner spawned task raises."""

    @task
    def inner():  # type: ignore[no-untyped-def]
        yield wait(after(0.05))
        yield fail(Oops("failed"))

    @task
    def spawner():  # type: ignore[no-untyped-def]
        yield spawn("b", inner())
        yield wait(after(0.5))

    @task
    def top():  # type: ignore[no-untyped-def]
        yield spawn("a", spawner())
        yield lift_t(W).till(after(1.0))

    s = spec(top(), name="nested_spawn", properties=[deadline(0.3, "d"), deadline(0.04, "d2")])
    steps = run(s, 200)
    assert steps[-1].status == "failed" and steps[-1].tick == 5
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values()), r
    assert r["d"].verdict == "PROVEN", r["d"].reason
    assert r["d2"].verdict == "VIOLATED", r["d2"].reason


def _named_w(name: str, seconds: float) -> Any:
    return named(name, lift_t(W).till(after(seconds)))


def test_two_tasks_of_one_name_at_once_are_no_proof(tmp_path: Path) -> None:
    """The evaluator stops a run that starts a named (or spawned) task under a name another
    one holds: every property was PROVEN of a spec whose every run stops with that error
    (soak seed 98). Each such case is now a case of every property: UNKNOWN, saying why."""
    from frob_spec import spawn

    side_by_side = spec(both(_named_w("n1", 0.05), named("n1", wait(after(0.05)))),
                        name="side_by_side", properties=[deadline(0.3, "d")])
    with pytest.raises(Exception, match="already running"):
        run(side_by_side, 10)
    r = verdicts(side_by_side, tmp_path / "a")
    assert {x.verdict for x in r.values()} == {"UNKNOWN"}, r
    assert all("distinct names" in x.reason for x in r.values()), r

    # one inside another of its name, taking no time: it starts while the outer one runs
    from frob_spec import pure
    nested = spec(named("n1", named("n1", pure(1))), name="nested_named")
    with pytest.raises(Exception, match="already running"):
        run(nested, 10)
    assert {x.verdict for x in verdicts(nested, tmp_path / "b").values()} == {"UNKNOWN"}

    @task
    def respawn():  # type: ignore[no-untyped-def]
        yield spawn("s1", wait(sensor_event("e1")))
        yield wait(after(0.03))
        yield spawn("s1", lift_t(W).till(after(0.01)))

    maybe = spec(respawn(), name="respawn", properties=[deadline(0.3, "d")])
    with pytest.raises(Exception, match="already running"):
        run(maybe, 10)  # no e1: the first s1 still waits on tick 3
    assert verdicts(maybe, tmp_path / "c")["d"].verdict == "UNKNOWN"


def test_tasks_of_one_name_one_after_the_other_are_still_proven(tmp_path: Path) -> None:
    """No clash where the first has given the name up: one named task after another of its
    name (on the very tick it ends), and a spawn again once the first spawned task ended."""
    from frob_spec import spawn

    @task
    def again():  # type: ignore[no-untyped-def]
        yield _named_w("n1", 0.05)
        yield _named_w("n1", 0.05)
        yield spawn("s1", wait(after(0.01)))
        yield wait(after(0.03))
        yield spawn("s1", wait(after(0.01)))

    s = spec(again(), name="again", properties=[deadline(0.2, "d")])
    steps = run(s, 60)
    assert steps[-1].status == "done"
    r = verdicts(s, tmp_path)
    assert {x.verdict for x in r.values()} == {"PROVEN"}, r


def test_a_deadlock_is_confirmed_only_by_the_wait_it_names(tmp_path: Path) -> None:
    """A candidate deadlock names a wait; its replay confirmed it when any wait of that name
    was still waiting 50 ticks on, here the one for an event that may still come (line of
    ``e2``), while the named one had ended: VIOLATED with a trace that shows no deadlock
    (soak seed 7920 before its fix). The replay must show that very wait stuck."""
    from frob_spec import db, db_set, message, not_before, send, snapshot_now

    @task
    def sender():  # type: ignore[no-untyped-def]
        yield db_set("k", 1)
        v = yield snapshot_now(db("k"))  # db is not tracked: both ways are lowered
        if v == 1:
            yield send("t1", 0)

    @task
    def receiver():  # type: ignore[no-untyped-def]
        yield wait(message("t1"))
        yield lift_t(W).till(after(0.05))

    e2 = sensor_event("e2")  # it may come, but not before 100 s: its wait goes on
    s = spec(both(both(receiver(), sender()), wait(e2)), name="two_waits",
             assumptions=[not_before(e2, 100)])
    steps = run(s, 80)
    assert [a.path for a in steps[-1].active] == ["both/wait"]  # the e2 wait, nothing else
    r = verdicts(s, tmp_path)["no deadlock"]
    assert r.verdict != "VIOLATED", r.reason


def test_a_spawned_task_cut_on_its_spawn_tick_still_holds_its_name(tmp_path: Path) -> None:
    """``repeat(2, spawn("s1", ...))``: the body ends on tick 0, so the first s1 is cut on
    the tick it starts, yet it is entered in the table and the second spawn stops the run
    (soak seed 655: every property PROVEN, the first s1 taken to hold no name)."""
    from frob_spec import repeat, spawn

    s = spec(repeat(2, spawn("s1", lift_t(W).till(after(0.05)))), name="respawned",
             properties=[deadline(0.5, "d")])
    with pytest.raises(Exception, match="already running"):
        run(s, 10)
    assert {x.verdict for x in verdicts(s, tmp_path).values()} == {"UNKNOWN"}


def test_a_task_frozen_by_an_interrupt_keeps_its_name(tmp_path: Path) -> None:
    """An interrupt freezes n2's body (it goes on after a resume), and the n1 inside keeps
    its name while frozen: another n1 started after the interrupt stops the run. The
    encoding cuts the body at the interrupt, so n1 must not be taken to give its name up
    there (the copies of the body an interrupt makes catch it too)."""
    from frob_spec import interrupt

    @task
    def other():  # type: ignore[no-untyped-def]
        yield wait(after(0.02))
        yield interrupt("n2")
        yield wait(after(0.02))
        yield named("n1", wait(after(0.01)))

    s = spec(both(named("n2", named("n1", wait(after(0.2))), restart=False), other()),
             name="frozen_name", properties=[deadline(1.0, "d")])
    with pytest.raises(Exception, match="already running"):
        run(s, 20)
    assert {x.verdict for x in verdicts(s, tmp_path).values()} == {"UNKNOWN"}


def test_the_task_state_is_none_until_a_set_state(tmp_path: Path) -> None:
    """``get_state()`` gives None until something writes the state; the checker's stand-in
    was a number, so ``max(state, 2)`` was PROVEN of a spec every run of which stops with a
    TypeError (soak seed 7982). Code that handles None, or runs after a set_state, keeps
    its proofs."""
    from frob_spec import get_state, set_state

    @task
    def unset():  # type: ignore[no-untyped-def]
        v = yield get_state()
        if max(v, 2) > 2:
            yield lift_t(W).till(after(0.05))

    s = spec(unset(), name="unset", properties=[deadline(0.5, "d")])
    with pytest.raises(Exception, match="TypeError"):
        run(s, 10)
    assert {x.verdict for x in verdicts(s, tmp_path / "a").values()} == {"UNKNOWN"}

    @task
    def handled():  # type: ignore[no-untyped-def]
        v = yield get_state()
        yield lift_t(W).till(after(0.05 if v is None else 0.1))

    @task
    def written():  # type: ignore[no-untyped-def]
        yield set_state(lambda _: 3)
        v = yield get_state()
        if v > 2:
            yield lift_t(W).till(after(0.05))

    for t, name in ((handled(), "handled"), (written(), "written"),
                    (set_state(lambda _: 1).then(lambda _: written()), "then")):
        s = spec(t, name=name, properties=[deadline(0.5, "d")])
        assert run(s, 60)[-1].status == "done"
        r = verdicts(s, tmp_path / name)
        assert {x.verdict for x in r.values()} == {"PROVEN"}, (name, r)


def test_a_terminate_that_makes_a_both_raise_comes_before_the_raise(tmp_path: Path) -> None:
    """One side of both() terminates the named task the other waits on, which then raises:
    all on tick 10. The raise ended the race of both() on that tick with the terminate's
    side cut before its step there, so the terminate that causes the raise could not
    happen: no run at all (soak seed 19523, every property vacuous)."""
    from frob_spec import TaskException, fail, no_command, terminate

    class Lost(TaskException):
        """What the named task's sequence raises once it is ended."""

    @task
    def waiter():  # type: ignore[no-untyped-def]
        yield named("n1", lift_t(W).till(after(0.2)), restart=False)
        yield fail(Lost("failed"))

    @task
    def killer():  # type: ignore[no-untyped-def]
        yield lift_t(no_command()).till(after(0.1))
        yield terminate("n1")

    s = spec(both(waiter(), killer()), name="killed_then_raised",
             properties=[deadline(0.18, "d"), deadline(0.05, "d2")])
    steps = run(s, 40)
    assert steps[-1].status == "failed" and steps[-1].tick == 10
    r = verdicts(s, tmp_path)
    assert all("vacuous" not in x.reason for x in r.values()), r
    assert r["d"].verdict == "PROVEN" and r["d2"].verdict == "VIOLATED", r


def test_a_named_task_that_interrupts_itself_as_it_starts_stops_its_body() -> None:
    """The body of n2 interrupts n2 on its first tick, before the task has its body back:
    the evaluator left the body running beside the on_interrupt handler, never checked
    (its phase active for ever past its till), a run no lowering holds (soak seed 15419).
    Now that interrupt abandons the body (restart) as any other does."""
    from frob_spec import interrupt, no_command, receive, resume

    @task
    def self_interrupt():  # type: ignore[no-untyped-def]
        yield interrupt("n2")
        yield resume("n2")

    s = spec(named("n2", both(lift_t(no_command()).till(after(0.05)), self_interrupt()),
                   on_interrupt=receive()), name="self_interrupt")
    steps = run(s, 20)
    assert [a.task for a in steps[-1].active] == ["receive(None)"], steps[-1].active


def test_a_restoring_task_that_spawns_is_run_again_while_its_spawn_runs(tmp_path: Path) -> None:
    """``maintain(false_b(), spawn("s1", ...), body)``: the restore runs each tick the
    condition fails, and spawns s1 again while the first still runs, which stops the run;
    the encoding had one copy of the restore, one s1, and no clash (soak seed 21662, every
    property PROVEN). A restore that sends, receives or spawns is not lowered."""
    from frob_spec import false_b, maintain, no_command, spawn

    s = spec(maintain(false_b(), spawn("s1", lift_t(no_command()).till(after(0.05))),
                      wait(after(0.5))), name="respawning_restore",
             properties=[deadline(1.0, "d")])
    with pytest.raises(Exception, match="already running"):
        run(s, 10)
    r = verdicts(s, tmp_path / "a")
    assert {x.verdict for x in r.values()} == {"UNKNOWN"}, r
    # a restore that only drives keeps its proofs
    ok = spec(maintain(false_b(), lift_t(W).till(after(0.05)), wait(after(0.5))),
              name="driving_restore")
    assert {x.verdict for x in verdicts(ok, tmp_path / "b").values()} == {"PROVEN"}


def test_a_loop_whose_named_body_spawns_is_not_summarised_by_one_round(tmp_path: Path) -> None:
    """``forever(named("n", spawn("s1", ...) then wait))``: the second round spawns s1 while
    the first still runs. The test for what one round cannot stand for (sends, receives,
    spawns) did not look inside named tasks, so the loop was summarised and PROVEN."""
    from frob_spec import forever, no_command, spawn

    body = spawn("s1", lift_t(no_command()).till(after(0.5))).then(lambda _: wait(after(0.1)))
    s = spec(forever(named("n", body)), name="respawning_loop")
    with pytest.raises(Exception, match="already running"):
        run(s, 30)
    r = verdicts(s, tmp_path)
    assert {x.verdict for x in r.values()} == {"UNKNOWN"}, r


def test_a_raise_inside_time_limit_unit_is_not_lost(tmp_path: Path) -> None:
    # (soak seed 61616) time_limit_ ended with () whenever its task ended first, a raise
    # too: the automaton went on past it, and a handler of it "could never run" (PROVEN)
    from frob_spec import HeadingControl, TaskException, WheelControl, both, task
    from frob_spec import time_limit_ as limit_

    class Lost(TaskException):
        """What the timed task raises after 0.05 s."""

    @task
    def lose() -> Any:
        yield wait(after(0.05))
        raise Lost("gone")

    @task
    def body() -> Any:
        try:
            yield limit_(1.0, lose())
        except Lost:
            yield both(lift_t(HeadingControl.set_speed(0.3)).till(after(0.2)),
                       lift_t(WheelControl.set_wheel_speeds((0.2, 0.2))).till(after(0.2)))

    got = {r.property: r for r in check_spec(spec(body(), name="t"), "t",
                                             CheckOptions(out=tmp_path))}
    assert got["no effector conflict"].verdict == "VIOLATED"
