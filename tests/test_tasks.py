"""Task constructs: the task monad of sec. 3.2 and the constructs of the languages of sec. 2.

Timing rules under test (see frob_spec.task): a task started at tick k drives the
effectors from k and looks at its terminating event from k + 1; a successor
starts in the tick its predecessor ended.
"""

from __future__ import annotations

from typing import Any

import pytest

from frob_spec import (
    HEADING,
    SPEED,
    TIMED_OUT,
    WHEELS,
    Battery,
    ConflictError,
    Controller,
    Evaluator,
    HeadingControl,
    InstantaneousLoopError,
    SpecError,
    TaskException,
    WheelControl,
    after,
    beep,
    both,
    camera,
    catch,
    db,
    db_set,
    db_update,
    fail,
    forever,
    get_state,
    grasp,
    holds,
    interrupt,
    is_running,
    lift,
    lift_t,
    local_time,
    maintain,
    message,
    mk_task,
    named,
    pair,
    par_obs,
    parallel,
    periodic,
    pure,
    race,
    receive,
    repeat,
    resume,
    run,
    say,
    scope,
    send,
    sensor,
    sensor_event,
    set_state,
    snapshot_now,
    spawn,
    state,
    status,
    subsumes,
    task,
    terminate,
    time_limit,
    time_limit_,
    ungrasp,
    wait,
    with_priority,
)

e, f, g = sensor_event("e"), sensor_event("f"), sensor_event("g")
NONE4 = [None] * 4


def speed(v: Any) -> Any:
    return lift_t(HeadingControl.set_speed(v))


def heading(v: Any) -> Any:
    return lift_t(HeadingControl.set_heading(v))


def wheels(v: Any) -> Any:
    return lift_t(WheelControl.set_wheel_speeds(v))


def outs(steps: list[Any], name: str) -> list[Any]:
    return [s.outputs.get(name) for s in steps]


def end(steps: list[Any]) -> tuple[int, str, Any]:
    s = steps[-1]
    return s.tick, s.status, s.result


def paths(step: Any) -> list[str]:
    return [a.path for a in step.active]


# ---------------------------------------------------------------------------------------------
# primitive tasks

def test_mk_task_drives_from_start_and_ends_with_event_value() -> None:
    steps = run(mk_task(HeadingControl.set_speed(0.5), e), e=[1, None, 2, None])
    assert outs(steps, "speed") == [0.5, 0.5, None]  # the occurrence at tick 0 does not count
    assert end(steps) == (2, "done", 2)


def test_lift_t_never_ends_and_wait_drives_nothing() -> None:
    steps = run(speed(1.0), ticks=5)
    assert [s.status for s in steps] == ["running"] * 5
    steps = run(wait(e), e=[None, None, "v"])
    assert [s.outputs for s in steps] == [{}, {}, {}] and end(steps) == (2, "done", "v")


def test_map_and_bmap() -> None:
    assert end(run(wait(e).map(lambda v: v + 1), e=[None, 1])) == (1, "done", 2)
    double = lambda c: Controller({eff: b * 2 for eff, b in c.writes.items()})
    steps = run(mk_task(HeadingControl.set_speed(sensor("x")), e).bmap(double), x=[1, 2],
                e=[None, None, 1])
    assert outs(steps, "speed") == [2, 4, None]


def test_snapshot_and_snapshot_now() -> None:
    x = sensor("x")
    assert end(run(wait(e).snapshot(x), e=[None, None, "a"], x=[1, 2, 3])) == (2, "done",
                                                                              ("a", 3))

    @task
    def read() -> Any:
        v = yield snapshot_now(x)
        return v

    assert end(run(read(), x=[7])) == (0, "done", 7)


# ---------------------------------------------------------------------------------------------
# termination from outside

def test_till_adds_an_event_and_outer_wins_at_the_same_tick() -> None:
    assert end(run(speed(1).till(e), e=[1, None, "stop"])) == (2, "done", "stop")
    assert end(run(wait(e).till(f), e=[None, "in"], f=[None, "out"])) == (1, "done", "out")
    assert end(run(wait(e).till(f), e=[None, "in"], f=NONE4)) == (1, "done", "in")


def test_till_b_sees_its_own_output_one_tick_late() -> None:
    t = speed(sensor("x")).till_b(
        lambda out: holds(lift(lambda d: d.get("speed", 0) > 2, out)).tag("fast"))
    steps = run(t, x=[0, 1, 3, 4, 5, 6])
    # speed 3 is commanded at tick 2 and seen at tick 3
    assert outs(steps, "speed") == [0, 1, 3, None] and end(steps) == (3, "done", "fast")


@pytest.mark.parametrize(("at", "want"), [(3, (3, "done", "v")), (4, (4, "done", "v")),
                                          (5, (5, "done", TIMED_OUT)),
                                          (6, (5, "done", TIMED_OUT))])
def test_time_limit(at: int, want: tuple[int, str, Any]) -> None:
    ev = [None] * at + ["v"]
    assert end(run(time_limit(0.05, wait(e)), ticks=10, e=ev)) == want


def test_time_limit_is_strict_and_time_limit_unit() -> None:
    # a task that would end at the very tick of the limit has timed out
    assert end(run(time_limit(0.05, wait(e)), ticks=9, e=[None] * 5 + [1]))[2] is TIMED_OUT
    assert end(run(time_limit_(0.05, wait(e)), ticks=9, e=[None, 1]))[2] is None
    assert end(run(time_limit_(0.05, wait(e)), ticks=9))[1:] == ("done", None)
    assert end(run(wait(e).time_limit(0.02), ticks=9)) == (2, "done", TIMED_OUT)


# ---------------------------------------------------------------------------------------------
# parallel

def test_race_first_to_end_left_wins_ties_loser_aborted() -> None:
    left, right = wait(e).map(lambda v: ("L", v)), wait(e).map(lambda v: ("R", v))
    assert end(run(race(left, right), e=[None, 1])) == (1, "done", ("L", 1))
    assert end(run(right | left, e=[None, 1])) == (1, "done", ("R", 1))
    assert end(run(race(wait(e), wait(f), wait(g)), e=NONE4, f=NONE4, g=[None, None, 3])) == (
        2, "done", 3)

    @task
    def loser() -> Any:
        yield wait(f)
        yield db_set("loser ran on", True)
        return 0

    ev = Evaluator(race(wait(e), loser()))
    ev.step({})
    ev.step({"e": 1, "f": 1})
    assert ev.status == "done" and ev.result == 1 and "loser ran on" not in ev.ctx.db


def test_both_waits_for_both() -> None:
    steps = run(both(wait(e), wait(f)), e=[None, 1], f=[None, None, None, 2])
    assert end(steps) == (3, "done", (1, 2))
    assert end(run(wait(e) & pure("p"), e=[None, "x"])) == (1, "done", ("x", "p"))


def test_parallel_waits_for_all_and_gives_their_results_in_order() -> None:
    steps = run(parallel(wait(f), wait(e), pure("p")), e=[None, 1], f=[None, None, None, 2])
    assert end(steps) == (3, "done", (2, 1, "p"))
    assert end(run(parallel(pure(1), pure(2), pure(3)), ticks=2)) == (0, "done", (1, 2, 3))
    assert end(run(parallel(wait(e)), e=[None, 5])) == (1, "done", (5,))


def test_parallel_ends_all_when_one_raises() -> None:
    t = parallel(speed(1.0), wait(e).then(lambda v: fail(Oops(v))), heading((0, 1)))
    steps = run(t, ticks=4, e=[None, None, 3])
    # the raise on tick 2 ends the other two on it: nothing drives on that tick
    assert outs(steps, "speed") == [1.0, 1.0, None]
    assert outs(steps, "heading") == [(0, 1), (0, 1), None]
    assert end(steps)[:2] == (2, "failed")
    assert isinstance(end(steps)[2], Oops)


def test_periodic_starts_its_task_on_every_period_and_cuts_an_overrun() -> None:
    steps = run(periodic(0.05, speed(1.0).till(after(0.02))), ticks=12)
    assert outs(steps, "speed") == [1.0, 1.0, None, None, None] * 2 + [1.0, 1.0]
    # a task longer than the period is cut at it and started afresh: never two at once
    steps = run(periodic(0.03, speed(local_time()).till(after(0.05))), ticks=7)
    assert outs(steps, "speed") == pytest.approx([0.0, 0.01, 0.02] * 2 + [0.0])
    assert all(len(s.active) == 1 for s in steps)


def test_periodic_needs_a_positive_period() -> None:
    for bad in (0, -1.0, float("nan")):
        with pytest.raises(SpecError, match="a period is a positive finite number"):
            periodic(bad, pure(1))


def test_parallel_needs_a_task() -> None:
    with pytest.raises(SpecError, match="at least one task"):
        parallel()


def test_par_obs_sees_the_other_one_tick_late() -> None:
    t = par_obs(lambda _: speed(sensor("x")).till(after(0.03)),
                lambda obs: heading(lift(lambda d: (d.get("speed", -1), 0), obs)).till(
                    after(0.03)))
    steps = run(t, x=[1, 2, 3, 4])
    assert outs(steps, "speed") == [1, 2, 3, None]
    assert outs(steps, "heading") == [(-1, 0), (1, 0), (2, 0), None]
    assert end(steps) == (3, "done", ((), ()))


# ---------------------------------------------------------------------------------------------
# do-notation

def test_generator_binds_and_returns() -> None:
    @task
    def g2() -> Any:
        x = yield wait(e)
        y = yield wait(e)
        return (x, y)

    steps = run(g2(), e=[0, 1, 2, 3])
    # the second wait starts at tick 1 and sees tick 2's occurrence, not tick 1's again
    assert end(steps) == (2, "done", (1, 2))
    assert paths(steps[0])[0].startswith("g2:")


def test_then_and_python_control_flow_on_results() -> None:
    t = wait(e).then(lambda v: pure("big") if v > 5 else wait(f).map(lambda w: ("small", w)))
    assert end(run(t, e=[None, 9])) == (1, "done", "big")
    assert end(run(t, e=[None, 1], f=[None, None, "w"])) == (2, "done", ("small", "w"))


def test_tail_call_keeps_depth_constant() -> None:
    @task
    def loop(n: int) -> Any:
        if n == 0:
            return "end"
        yield wait(e)
        return loop(n - 1)

    ev = Evaluator(loop(3000))
    first = ev.step({})
    for k in range(1, 3000):
        s = ev.step({"e": ()})
        # the same one leaf at the same depth each time; only the tick it started moves on
        assert [(a.path, a.task) for a in s.active] == [(a.path, a.task) for a in first.active]
        assert s.active[0].since == k
    assert ev.step({"e": ()}).result == "end"


def test_deep_non_tail_recursion_is_refused_with_a_hint() -> None:
    @task
    def nest(n: int) -> Any:
        if n == 0:
            return 0
        x = yield nest(n - 1)
        return x + 1

    assert end(run(nest(20), ticks=1)) == (0, "done", 20)
    with pytest.raises(SpecError, match="return loop"):
        run(nest(500), ticks=1)


def test_recursion_through_yield() -> None:
    @task
    def count(n: int) -> Any:
        if n == 0:
            return 0
        yield wait(e)
        x = yield count(n - 1)
        return x + 1

    assert end(run(count(4), e=[1] * 9)) == (4, "done", 4)


def test_repeat_and_forever() -> None:
    assert end(run(repeat(3, wait(e)), e=[0, 1, 2, 3, 4])) == (3, "done", [1, 2, 3])
    assert end(run(repeat(0, wait(e)), ticks=2)) == (0, "done", [])

    @task
    def counter() -> Any:
        yield set_state(lambda s: s + 1)
        yield wait(e)

    ev = Evaluator(forever(counter()), state=0)
    for k in range(6):
        ev.step({"e": ()} if k else {})
    assert ev.status == "running" and ev.ctx.state == 6


def test_state() -> None:
    @task
    def st() -> Any:
        yield set_state(lambda s: (s or 0) + 1)
        s = yield get_state()
        yield wait(e)
        return s

    steps = run(both(st(), speed(state())).till(f), e=[None, 1], f=[None] * 3 + [1])
    assert steps[1].result is None and outs(steps, "speed")[:3] == [1, 1, 1]
    assert end(run(st(), e=[None, 1]))[2] == 1


def test_send_receive_next_tick_and_mailbox() -> None:
    @task
    def sender() -> Any:
        yield send("a", 1)
        yield send("a", 2)
        yield send("b", 3)

    @task
    def receiver() -> Any:
        x = yield receive("a")
        yield wait(e)
        y = yield receive("a")  # waited in the mailbox meanwhile
        z = yield receive()
        return (x, y, z)

    steps = run(both(sender(), receiver()), e=[None, None, None, 1], ticks=6)
    assert end(steps) == (3, "done", (None, (1, 2, 3)))
    assert steps[0].events.get("sent") == [["a", 1], ["a", 2], ["b", 3]]
    assert steps[1].events.get("messages") == [["a", 1], ["a", 2], ["b", 3]]
    # message() is a transient event: occurs at the delivery tick only
    assert end(run(both(send("m", "hi"), wait(message("m"))), ticks=3)) == (1, "done",
                                                                          (None, "hi"))


# ---------------------------------------------------------------------------------------------
# named tasks (Colbert), spawn/terminate/scope (RAP), exceptions (TDL), db, maintain (PRS)

@task
def controller_task() -> Any:
    yield wait(e)
    yield interrupt("n")
    yield wait(f)
    yield resume("n")
    return "ctl"


@pytest.mark.parametrize(("restart", "done_at"), [(True, 6 + 5), (False, 5 + (6 - 2))])
def test_named_interrupt_resume(restart: bool, done_at: int) -> None:
    body = time_limit(0.05, speed(1.0))
    t = both(named("n", body, on_interrupt=say("paused"), on_resume=beep(), restart=restart),
             controller_task())
    watch = race(t, heading(pair(status("n"), 0)))
    steps = run(watch, ticks=20, e=[None, None, 1], f=[None] * 6 + [1])
    # interrupted at tick 2 (handler says "paused"), suspended until the resume at tick 6
    assert outs(steps, "speaker")[2] == "paused" and outs(steps, "speed")[2:6] == [None] * 4
    assert [outs(steps, "heading")[k][0] for k in (1, 3, 7)] == ["running", "suspended",
                                                               "running"]
    assert outs(steps, "buzzer")[6] == (440.0, 0.2) and outs(steps, "speed")[6] == 1.0
    # restart: the time limit starts again at 6; continue: its clock was frozen 2..6
    assert end(steps) == (done_at, "done", (TIMED_OUT, "ctl"))


def test_interrupt_of_a_task_not_running_does_nothing() -> None:
    @task
    def t() -> Any:
        yield interrupt("nobody")
        yield resume("nobody")
        x = yield named("n", pure(5))
        return x

    assert end(run(t(), ticks=2)) == (0, "done", 5)


def test_spawn_terminate_status_is_running() -> None:
    @task
    def sp() -> Any:
        yield spawn("bg", speed(1.0))
        yield wait(e)
        yield terminate("bg")
        x = yield snapshot_now(status("bg"))
        yield wait(f)
        return x

    watch = heading(pair(status("bg"), is_running("bg")))
    steps = run(race(sp(), watch), ticks=6, e=[None, None, 1], f=[None, None, None, 1])
    assert outs(steps, "speed")[:3] == [1.0, 1.0, None]
    assert outs(steps, "heading")[:3] == [("running", True)] * 2 + [("terminated", False)]
    assert end(steps) == (3, "done", "terminated")


def test_scope_ends_its_spawned_tasks() -> None:
    @task
    def sc() -> Any:
        yield scope(spawn("bg", speed(1.0)).then(lambda _: wait(e)))
        s = yield snapshot_now(status("bg"))
        yield wait(f)
        return s

    steps = run(sc(), ticks=6, e=[None, 1], f=[None, None, None, 1])
    assert outs(steps, "speed") == [1.0, None, None, None]
    assert end(steps) == (3, "done", "terminated")


class Oops(TaskException):
    """A task failure the tests raise and catch."""


class Other(TaskException):
    """A second kind, to check that handlers match by type."""


def test_fail_and_catch() -> None:
    failing = wait(e).then(lambda v: fail(Oops(v)))
    assert end(run(failing, e=[None, 7]))[1] == "failed"
    assert isinstance(end(run(failing, e=[None, 7]))[2], Oops)
    t = catch(failing, Oops, lambda ex: pure(("handled", ex.args)))
    assert end(run(t, e=[None, 7])) == (1, "done", ("handled", (7,)))
    # a handler for another exception type lets it through
    assert end(run(catch(failing, Other, lambda ex: pure(0)), e=[None, 7]))[1] == "failed"


def test_try_except_around_yield() -> None:
    @task
    def tr() -> Any:
        try:
            yield wait(e).then(lambda v: fail(Oops(v)))
        except Oops as ex:
            more = yield wait(f)
            return ("caught", ex.args, more)
        return "not reached"

    assert end(run(tr(), e=[None, 7], f=[None, None, 8])) == (2, "done", ("caught", (7,), 8))


def test_exception_raised_in_generator_body() -> None:
    @task
    def raiser() -> Any:
        yield wait(e)
        raise Oops("lost")

    assert end(run(catch(raiser(), Oops, lambda ex: pure(ex.args)), e=[None, 1])) == (
        1, "done", ("lost",))


def test_db() -> None:
    @task
    def dbt() -> Any:
        yield db_set("k", 1)
        yield db_update("k", lambda v: v + 10)
        yield db_update("j", lambda v: v + 1, default=5)
        return (yield snapshot_now(pair(db("k"), db("j", 0))))

    assert end(run(dbt(), ticks=1)) == (0, "done", (11, 6))
    steps = run(speed(db("v", 0.5)), ticks=2)
    assert outs(steps, "speed") == [0.5, 0.5]


def test_maintain_battery() -> None:
    body = mk_task(HeadingControl.set_speed(local_time() * 100), after(0.05)).map(lambda _: "ok")
    recharge = mk_task(HeadingControl.set_heading((0.0, 0.0)), holds(Battery.level >= 0.9))
    steps = run(maintain(Battery.level >= 0.2, recharge, body), ticks=20,
                battery=[1, 1, 0.1, 0.1, 0.5, 0.95])
    # level < 0.2 at tick 2: the body freezes, the recharge task runs until 0.9 ...
    assert outs(steps, "heading")[2:5] == [(0.0, 0.0)] * 3
    assert outs(steps, "speed")[2:5] == [None] * 3
    # ... then the body continues where it was (its local time did not advance)
    assert [round(v) for v in outs(steps, "speed")[:2] + outs(steps, "speed")[5:7]] == [0, 1, 2,
                                                                                       3]
    assert end(steps)[1:] == ("done", "ok")


def test_commands_in_outputs() -> None:
    @task
    def cm() -> Any:
        yield camera(True)
        yield grasp()
        yield wait(e)
        yield ungrasp()
        yield say("hi")
        yield beep(880, 0.1)
        return 0

    steps = run(cm(), e=[None, 1])
    assert steps[0].outputs == {"camera": True, "gripper": "grasp"}
    assert steps[1].outputs == {"gripper": "release", "speaker": "hi", "buzzer": (880.0, 0.1)}


# ---------------------------------------------------------------------------------------------
# effector conflicts

@pytest.mark.parametrize(("a", "b", "labels"), [
    (wheels((1, 1)), wheels((2, 2)), ["wheels"]),
    (heading((0, 10)), speed(1.0), []),
    (wheels((1, 1)), heading((0, 10)), ["heading+wheels"]),
    (speed(1.0), wheels((1, 1)), ["speed+wheels"]),
    (wheels((1, 1)), both(heading((0, 10)), speed(1.0)), ["heading+wheels", "speed+wheels"]),
])
def test_conflicts(a: Any, b: Any, labels: list[str]) -> None:
    s = run(both(a, b), ticks=1)[0]
    assert [c.effector for c in s.conflicts] == labels
    assert all(len(c.writers) == 2 for c in s.conflicts)


def test_sequential_writers_do_not_conflict() -> None:
    steps = run(wheels((1, 1)).till(e).then(lambda _: heading((0, 1))), e=[None, 1, None])
    assert all(not s.conflicts for s in steps) and steps[1].outputs == {"heading": (0, 1)}


def test_arbitrated_writers_are_one_writer() -> None:
    fwd = with_priority(WheelControl.set_wheel_speeds((1, 1)), 1)
    back = with_priority(WheelControl.set_wheel_speeds((-1, -1)), sensor("p"))
    steps = run(lift_t(subsumes(back, fwd).controller), ticks=3, p=[0, 2, 0])
    assert outs(steps, "wheels") == [(1, 1), (-1, -1), (1, 1)]
    assert all(not s.conflicts for s in steps)


@pytest.mark.parametrize(("policy", "chosen"), [("first", (1, 1)), ("last", (2, 2))])
def test_conflict_policy(policy: Any, chosen: Any) -> None:
    s = Evaluator(both(wheels((1, 1)), wheels((2, 2))), conflict_policy=policy).step({})
    assert s.outputs == {"wheels": chosen} and s.conflicts[0].chosen == chosen


def test_conflict_policy_across_effectors() -> None:
    t = both(wheels((1, 1)), heading((0, 10)))
    assert Evaluator(t).step({}).outputs == {"wheels": (1, 1)}
    assert Evaluator(t, conflict_policy="last").step({}).outputs == {"heading": (0, 10)}


def test_conflict_policy_error() -> None:
    with pytest.raises(ConflictError, match="wheels written by"):
        Evaluator(both(wheels((1, 1)), wheels((2, 2))), conflict_policy="error").step({})


# ---------------------------------------------------------------------------------------------
# the active configuration, instantaneous loops, laziness

def test_active_configuration() -> None:
    @task
    def job() -> Any:
        yield wait(e)
        yield lift_t(HeadingControl.set_speed(1)).till(f) & heading((0, 1)).till(f)

    steps = run(job(), e=[None, 1], f=[None, None, 1])
    line = job.fn.__code__.co_firstlineno  # type: ignore[attr-defined]
    assert paths(steps[0]) == [f"job:{line + 2}/wait"]
    assert [(a.path, a.task, a.line, a.branch) for a in steps[1].active] == [
        (f"job:{line + 3}/both/set_speed", "set_speed", line + 3, "0"),
        (f"job:{line + 3}/both/set_heading", "set_heading",
         heading.__code__.co_firstlineno + 1, "1")]  # the line that built the task
    assert steps[1].active[0].file == __file__
    assert steps[2].active == ()


@pytest.mark.parametrize("make", [
    lambda: forever(pure(1)),
    lambda: forever(set_state(lambda s: s)),
    lambda: repeat(10_000, pure(0)),
])
def test_instantaneous_loop_is_an_error_not_a_hang(make: Any) -> None:
    with pytest.raises(InstantaneousLoopError, match="instantaneous loop"):
        run(make(), ticks=2)


def test_generator_looping_on_pure_is_an_error() -> None:
    @task
    def spin() -> Any:
        while True:
            yield pure(1)

    with pytest.raises(InstantaneousLoopError) as info:
        run(spin(), ticks=2)
    assert info.value.loc is not None and info.value.loc.file == __file__


def test_unstarted_tasks_cost_nothing() -> None:
    started: list[int] = []

    @task
    def tracked(i: int) -> Any:
        started.append(i)
        yield wait(e)

    @task
    def seq() -> Any:
        for i in range(1000):
            yield tracked(i)
        return "all"

    steps = run(race(seq(), wait(g)), e=[None, 1, 1], g=NONE4)
    assert started == [0, 1, 2]
    assert all(len(s.active) == 2 for s in steps)
    # a race of many: every branch is started, but only what is reached inside each
    steps = run(race(*[seq() for _ in range(100)]), ticks=1)
    assert len(steps[0].active) == 100


def test_determinism() -> None:
    def go() -> list[Any]:
        t = race(both(wait(e), speed(local_time())), heading((0, 1)).till(f))
        return [s.to_record() for s in run(t, e=[None, None, 1], f=[None] * 5 + [1], ticks=8)]

    assert go() == go()


def test_heading_and_speed_effectors() -> None:
    s = run(both(heading((90, 10)), speed(0.3)), ticks=1)[0]
    assert s.outputs == {HEADING.name: (90, 10), SPEED.name: 0.3} and WHEELS.name not in s.outputs
