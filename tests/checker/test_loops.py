"""Unbounded forever(): one iteration stands for all; sound, and exact inside an iteration."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from frob_spec import (
    CAMERA,
    Controller,
    HeadingControl,
    TaskException,
    WheelControl,
    after,
    both,
    deadline,
    fail,
    forever,
    lift_t,
    message,
    receive,
    send,
    sensor_event,
    spec,
    task,
    wait,
)

S = HeadingControl.set_speed(0.3)
W = WheelControl.set_wheel_speeds((0.2, 0.2))


def results(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


def blink() -> Any:
    return forever(lift_t(S).till(after(1)).then(lambda _: wait(after(1))))


def test_a_loop_beside_a_disjoint_writer_is_proven(tmp_path: Path) -> None:
    r = results(both(blink(), lift_t(Controller({CAMERA: True})).till(after(3))), tmp_path)
    assert r["no effector conflict"].verdict == "PROVEN"


def test_a_conflict_inside_an_iteration_is_found(tmp_path: Path) -> None:
    t = forever(both(lift_t(S).till(after(1)), lift_t(W).till(after(1))))
    assert results(t, tmp_path)["no effector conflict"].verdict == "VIOLATED"


def test_a_loop_beside_a_rival_is_never_proven(tmp_path: Path) -> None:
    # the rival drives in a gap of the loop: free of conflicts, but the summary cannot tell
    t = both(blink(), wait(after(5)).then(lambda _: lift_t(W).till(after(0.5))))
    assert results(t, tmp_path)["no effector conflict"].verdict == "UNKNOWN"
    # and where they do meet, the conflict is confirmed
    t2 = both(blink(), wait(after(4.5)).then(lambda _: lift_t(W).till(after(0.6))))
    assert results(t2, tmp_path)["no effector conflict"].verdict == "VIOLATED"


def test_a_loop_never_ends_unless_it_raises(tmp_path: Path) -> None:
    assert results(blink(), tmp_path, properties=[deadline(10, "d")])["d"].verdict == "VIOLATED"

    class Stop(TaskException):
        """Ends the loop."""

    go = sensor_event("go")
    t = forever(wait(go).then(lambda _: fail(Stop())))
    r = results(t, tmp_path, properties=[deadline(10, "d")])
    assert r["d"].verdict == "VIOLATED"  # go may never come


def test_loops_over_messages_are_refused(tmp_path: Path) -> None:
    r = results(forever(receive("tick")), tmp_path)["no deadlock"]
    assert r.verdict == "UNKNOWN" and "one iteration cannot stand for all" in r.reason


def _sender(topic: str) -> Any:
    """A loop that sends on ``topic`` for ever, each round after a press of ``go``."""
    return forever(wait(sensor_event("go")).then(lambda _: send(topic, 1)))


@task
def _sending_generator(topic: str) -> Any:
    while True:
        yield wait(sensor_event("go"))
        yield send(topic, 1)


@task
def _sending_recursion(topic: str) -> Any:
    yield wait(sensor_event("go"))
    yield send(topic, 1)
    return _sending_recursion(topic)


LOOPS = [_sender, _sending_generator, _sending_recursion]


@pytest.mark.parametrize("loop", LOOPS, ids=["forever", "while", "recursion"])
def test_a_loop_that_sends_where_nothing_listens_is_checked(loop: Any, tmp_path: Path) -> None:
    # its sends change nothing a run can observe: one round stands for all
    r = results(loop("log"), tmp_path)
    assert r["no deadlock"].verdict == "PROVEN"
    assert r["no timelock"].verdict == "PROVEN"
    # a receive on another topic does not hear it; the receive's wait for ever is found
    r = results(both(loop("log"), receive("cmd")), tmp_path)
    assert r["no deadlock"].verdict == "VIOLATED"
    # a clash beside it is still found
    clash = both(loop("log"), both(lift_t(S).till(after(1)), lift_t(W).till(after(1))))
    assert results(clash, tmp_path)["no effector conflict"].verdict == "VIOLATED"


@pytest.mark.parametrize("listener", [
    lambda: receive("log"), lambda: receive(), lambda: wait(message("log")),
    lambda: wait(message()), lambda: forever(wait(after(1))).till(message("log"))],
    ids=["receive", "receive any", "message event", "any message event", "till a message"])
@pytest.mark.parametrize("loop", LOOPS, ids=["forever", "while", "recursion"])
def test_a_loop_that_sends_where_something_listens_stays_refused(
        loop: Any, listener: Any, tmp_path: Path) -> None:
    # the listener may be found only after the loop was lowered: the lowering goes again
    for t in (both(loop("log"), listener()), both(listener(), loop("log"))):
        r = results(t, tmp_path)["no deadlock"]
        assert r.verdict == "UNKNOWN" and "cannot stand for all" in r.reason, r.reason


# -- a task that calls itself again: ``return t()`` ---------------------------------------------

def test_self_recursion_is_a_loop_checked_round_by_round(tmp_path: Path) -> None:
    from frob_spec import task

    go = sensor_event("go")

    @task
    def rounds() -> Any:
        x = yield lift_t(S).till(after(1).tag("again") | go.tag("stop"))
        if x == "again":
            return rounds()  # the same call: one more round
        yield lift_t(W).till(after(0.5))  # after the last round

    r = results(rounds(), tmp_path, properties=[deadline(3, "d")])
    assert r["no effector conflict"].verdict == "PROVEN"
    assert r["no timelock"].verdict == "PROVEN"
    assert r["d"].verdict == "VIOLATED"  # go may never come
    # beside a rival that drives while rounds may run, the conflict is found
    r2 = results(both(rounds(), lift_t(W).till(after(0.3))), tmp_path)
    assert r2["no effector conflict"].verdict == "VIOLATED"


def test_indirect_tail_recursion_is_a_loop_too(tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def ping() -> Any:
        yield lift_t(S).till(after(1))
        return pong()

    @task
    def pong() -> Any:
        yield wait(after(1))
        return ping()

    r = results(ping(), tmp_path)
    assert r["no effector conflict"].verdict == "PROVEN"
    assert r["no deadlock"].verdict == "PROVEN"


def test_recursion_without_time_is_a_timelock(tmp_path: Path) -> None:
    from frob_spec import set_state, task

    @task
    def spin() -> Any:
        yield set_state(lambda s: s)
        return spin()

    r = results(spin(), tmp_path)["no timelock"]
    assert r.verdict == "VIOLATED" and "instantaneous loop" in r.reason


# -- while loops in task generators ---------------------------------------------------------

def test_a_while_loop_that_comes_back_to_the_same_state_is_a_loop(tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def blink_forever() -> Any:
        while True:
            yield lift_t(S).till(after(1))
            yield wait(after(1))

    r = results(both(blink_forever(), lift_t(Controller({CAMERA: True})).till(after(3))),
                tmp_path)
    assert r["no effector conflict"].verdict == "PROVEN"
    t2 = both(blink_forever(), lift_t(W).till(after(0.3)))
    assert results(t2, tmp_path)["no effector conflict"].verdict == "VIOLATED"


def test_a_for_loop_over_repeated_values_is_not_taken_for_an_endless_loop(
        tmp_path: Path) -> None:
    from frob_spec import task

    a, b = lift_t(S).till(after(1)), lift_t(W).till(after(1))

    @task
    def steps() -> Any:
        # the same local twice, but the loop's iterator moves on (not `yield from`: results
        # are sent back into the generator, which a list iterator cannot take)
        for x in [a, a, b]:  # noqa: UP028
            yield x

    t = both(steps(), wait(after(2.5)).then(lambda _: lift_t(W).till(after(1))))
    assert results(t, tmp_path)["no effector conflict"].verdict == "VIOLATED"  # b meets it


def test_a_counting_recursion_on_data_is_widened_and_summarised(tmp_path: Path) -> None:
    from frob_spec import RangeDetection, holds, mk_task, task, time_limit

    @task
    def steps(n: int = 0) -> Any:
        # how often it goes round depends on a reading the checker does not track
        front = RangeDetection.front
        seen = yield mk_task(None, holds(front > 0).snapshot_(front))
        if seen < 1:  # the replay's robot sees open floor (10 m): it goes on
            return n
        yield lift_t(S).till(after(0.5))
        return steps(n + 1)

    got = results(both(steps(), lift_t(W).till(after(3))), tmp_path / "a")
    assert got["no effector conflict"].verdict == "VIOLATED"  # the writers meet in round one
    bounded = results(time_limit(4, steps()), tmp_path / "b", properties=[deadline(4)])
    assert bounded["no effector conflict"].verdict == "PROVEN"
    assert bounded["deadline 4s"].verdict == "PROVEN"


def test_a_recursion_of_fixed_depth_is_unrolled_exactly(tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def laps(n: int) -> Any:
        if n == 0:
            return "done"
        yield lift_t(S).till(after(1))
        return laps(n - 1)

    # 6 laps of 1 s: exact, so the deadline flips between 6 s and just under
    assert results(laps(6), tmp_path / "a", properties=[deadline(6)])["deadline 6s"].verdict \
        == "PROVEN"
    assert results(laps(6), tmp_path / "b",
                   properties=[deadline(5.98)])["deadline 5.98s"].verdict == "VIOLATED"


def test_a_while_loop_whose_counter_never_returns_is_widened_to_a_cycle(tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def patrol(n: int) -> Any:
        # from n = -1 the counter never reaches 0 nor comes back: a cycle once n is any number
        while n != 0:
            n -= 1
            yield lift_t(S).till(after(1))
        return "done"

    got = results(patrol(-1), tmp_path / "a")
    assert {k: r.verdict for k, r in got.items()} == {
        "no effector conflict": "PROVEN", "no deadlock": "PROVEN", "no timelock": "PROVEN"}
    # a loop that ends is still replayed exactly, round for round
    assert results(patrol(3), tmp_path / "b", properties=[deadline(2.98)])["deadline 2.98s"] \
        .verdict == "VIOLATED"


@pytest.mark.parametrize(("at", "verdict"), [
    (-3, "VIOLATED"),  # the second round, counting down from -1: found and confirmed
    (5, "UNKNOWN"),  # never, counting down from -1: the widened loop cannot tell
])
def test_a_widened_loop_finds_a_later_round_and_proves_nothing_it_cannot_tell(
        at: int, verdict: str, tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def patrol(n: int) -> Any:
        while n != 0:
            n -= 1
            if n == at:  # wheels and heading at once
                yield both(lift_t(S).till(after(1)), lift_t(W).till(after(1)))
            yield lift_t(S).till(after(1))
        return "done"

    assert results(patrol(-1), tmp_path)["no effector conflict"].verdict == verdict


def test_a_loop_too_branchy_to_unroll_under_a_time_limit_is_summarised(tmp_path: Path) -> None:
    from frob_spec import race, task, time_limit

    @task
    def hop() -> Any:
        # two ways a round, 10 to 20 rounds under the limit: far more than 512 unrolled
        yield race(wait(sensor_event("a")), wait(after(0.05)))
        yield lift_t(S).till(after(0.05))
        return hop()

    got = results(time_limit(1.0, hop()), tmp_path / "a", properties=[deadline(1.0)])
    assert {k: r.verdict for k, r in got.items()} == {
        "no effector conflict": "PROVEN", "no deadlock": "PROVEN", "no timelock": "PROVEN",
        "deadline 1s": "PROVEN"}
    rival = wait(after(0.5)).then(lambda _: lift_t(W).till(after(0.2)))
    assert results(both(time_limit(1.0, hop()), rival), tmp_path / "b")[
        "no effector conflict"].verdict == "VIOLATED"


# -- a generator back at equal locals may still yield another task ---------------------------

CLASH = both(lift_t(S).till(after(0.2)), lift_t(W).till(after(0.2)))


def _popping() -> Any:
    from frob_spec import task

    @task
    def body() -> Any:
        xs = [1, 0]
        while True:
            # the pop happens before the pause: round 1 yields the wait and leaves [1], round
            # 2 yields the clash and leaves [1] too
            yield wait(after(0.1)) if xs.pop() == 0 else CLASH
            xs.append(5)

    return body()


def test_equal_locals_at_a_yield_of_another_task_are_not_a_loop(tmp_path: Path) -> None:
    # was PROVEN: the state key (code position and locals) was taken at the pause, after the
    # yielded task was made, so round 2 looked like round 1 and its clash was never lowered
    from frob_spec import requirements
    from frob_spec.scripted import run

    steps = run(_popping(), ticks=60, dt=0.01)
    assert any(s.conflicts for s in steps)  # the reference semantics: a clash at round 2
    r = results(_popping(), tmp_path)["no effector conflict"]
    assert r.verdict == "VIOLATED"
    # and the explorer finds the clash's writers too (it stopped there before)
    assert {e.name for e in requirements(_popping()).effectors} >= {"wheels", "speed"}


def test_a_loop_yielding_a_fresh_lambda_each_round_is_still_a_loop(tmp_path: Path) -> None:
    from frob_spec import task

    @task
    def body() -> Any:
        while True:  # a new lambda and controller each round, equal to the last
            yield lift_t(HeadingControl.set_speed(0.3)).till(after(0.1)).map(lambda _: 1)

    assert results(body(), tmp_path)["no effector conflict"].verdict == "PROVEN"


class _A(TaskException):
    """One exception the handler below raises again."""


class _B(TaskException):
    """The other: the one that leads to the clash."""


def _handling() -> Any:
    from frob_spec import task

    @task
    def body() -> Any:
        xs = [1, 0]
        while True:
            try:
                try:
                    yield fail(_A("a") if xs.pop() == 0 else _B("b"))
                except TaskException:
                    # paused in the handler: which exception is being handled is on the
                    # stack, not in the locals (round 2 looks like round 1 here)
                    yield wait(after(0.1))
                    raise
            except _A:
                xs.append(5)
            except _B:
                yield CLASH
                return

    return body()


def test_a_pause_inside_an_exception_handler_is_not_a_loop_state(tmp_path: Path) -> None:
    # was PROVEN: the second pause in the handler matched the first, so the _B raised
    # again (and the clash it leads to) was never lowered
    from frob_spec.scripted import run

    steps = run(_handling(), ticks=80, dt=0.01)
    assert any(s.conflicts for s in steps)
    assert results(_handling(), tmp_path)["no effector conflict"].verdict == "VIOLATED"


def test_which_generators_keep_state_out_of_their_locals() -> None:
    from frob_spec.generator_state import locals_are_the_state

    def after_handler() -> Any:
        while True:
            try:
                yield 1
            except ValueError:  # the handler does not yield
                x = 0  # noqa: F841
            yield 2

    def in_handler() -> Any:
        while True:
            try:
                yield 1
            except ValueError:
                yield 3

    def in_finally() -> Any:
        try:
            yield 1
        finally:
            yield 2  # on the way out of an exception too: it is on the stack

    def in_for() -> Any:
        for i in range(3):  # noqa: UP028 (the iterator is on the stack)
            yield i

    assert locals_are_the_state(after_handler.__code__)
    assert not locals_are_the_state(in_handler.__code__)
    assert not locals_are_the_state(in_finally.__code__)
    assert not locals_are_the_state(in_for.__code__)


def test_a_mutable_object_in_the_locals_is_no_loop_state(tmp_path: Path) -> None:
    # was PROVEN: a mutable dataclass instance was compared by identity, so round 2 (its
    # count 1 -> 2) looked like round 1 and the clash at count 2 was never lowered
    from dataclasses import dataclass

    from frob_spec import task
    from frob_spec.scripted import run

    @dataclass
    class Count:
        n: int = 0

    @dataclass(frozen=True)
    class Fixed:
        n: int = 0

    @task
    def counting() -> Any:
        c = Count()
        while True:
            yield wait(after(0.1))
            c.n += 1
            if c.n == 2:
                yield CLASH

    @task
    def fixed() -> Any:
        c = Fixed(3)
        while True:  # a frozen one is its fields: this loop still closes
            yield wait(after(0.1))
            if c.n == 2:
                yield CLASH

    assert any(s.conflicts for s in run(counting(), ticks=60, dt=0.01))
    assert results(counting(), tmp_path)["no effector conflict"].verdict != "PROVEN"
    assert results(fixed(), tmp_path)["no effector conflict"].verdict == "PROVEN"
