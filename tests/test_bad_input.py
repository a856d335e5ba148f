"""Clear errors: each names this file and the line of the offending construct, and says
what to write instead."""

from __future__ import annotations

import math
import sys
from typing import Any

import pytest

from frob_spec import (
    CapabilityError,
    Clock,
    ClockError,
    EffectorDeclarationError,
    Evaluator,
    FrobError,
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    SpecError,
    SpecTypeError,
    SymbolicBranchError,
    WheelControl,
    after,
    controller,
    delay,
    every,
    holds,
    lift,
    lift_e,
    lift_t,
    mk_task,
    pure,
    repeat,
    run,
    sensor,
    sensor_event,
    task,
    time_limit,
    wait,
)


def here() -> int:
    """The line this is called on."""
    return sys._getframe(1).f_lineno


def check(err: FrobError, line: int, *words: str) -> None:
    assert err.loc is not None
    assert (err.loc.file, err.loc.line) == (__file__, line)
    text = f"{err.message} {err.hint or ''}"
    for w in words:
        assert w in text, (w, text)
    assert f"{__file__}:{line}" in str(err)  # rendered for people: file:line first


# -- clocks --------------------------------------------------------------------------------------

def test_two_clocks() -> None:
    a, b = Clock("a", 2).sample(sensor("x")), Clock("b", 2).sample(sensor("y"))
    with pytest.raises(ClockError) as info:
        line = here() + 1
        a + b
    check(info.value, line, "'a'", "'b'", "clock.sample")


def test_unclocked_pointwise() -> None:
    a = Clock("a", 2).sample(sensor("x"))
    with pytest.raises(ClockError) as info:
        line = here() + 1
        lift_e(lambda p, q: p + q, a, sensor_event("e"))
    check(info.value, line, "no clock", "e1 | e2")


# -- lifting, controllers, branching -------------------------------------------------------------

@pytest.mark.parametrize("bad", [3, "f", None])
def test_lift_non_callable(bad: Any) -> None:
    with pytest.raises(SpecTypeError) as info:
        line = here() + 1
        lift(bad, sensor("x"))
    check(info.value, line, "needs a function", "const(value)")


def test_event_map_non_callable() -> None:
    with pytest.raises(SpecTypeError) as info:
        line = here() + 1
        sensor_event("e").map(5)  # type: ignore[arg-type]
    check(info.value, line, "e.tag(value)")


@controller(reads=[Odometry], writes=[HeadingControl])
def sneaky() -> Any:
    return WheelControl.set_wheel_speeds((1.0, 1.0))


@controller(writes=[HeadingControl])
def peeking() -> Any:
    return HeadingControl.set_heading((Odometry.heading, 10.0))


def test_controller_writes_undeclared_effector() -> None:
    with pytest.raises(EffectorDeclarationError) as info:
        line = here() + 1
        sneaky()
    check(info.value, line, "writes wheels", "add WheelControl to writes=[...]")


def test_controller_reads_undeclared_sensor() -> None:
    with pytest.raises(EffectorDeclarationError) as info:
        line = here() + 1
        peeking()
    check(info.value, line, "reads heading", "add Odometry to reads=[...]")


def test_python_if_on_a_behavior() -> None:
    x = sensor("x")
    with pytest.raises(SymbolicBranchError) as info:
        line = here() + 1
        if x > 1:
            raise AssertionError("bool() of a behavior should have refused")
    check(info.value, line, "if_b(", "snapshot_now(b)")


def test_python_and_on_a_behavior() -> None:
    with pytest.raises(SymbolicBranchError) as info:
        line = here() + 1
        _ = sensor("x") > 1 and sensor("y") > 1
    check(info.value, line, "'and'")


def test_python_if_on_an_event_and_a_task() -> None:
    with pytest.raises(SymbolicBranchError) as info:
        line = here() + 1
        bool(sensor_event("e"))
    check(info.value, line, "till(event)", "wait(event)")
    with pytest.raises(SymbolicBranchError) as info:
        line = here() + 1
        bool(wait(sensor_event("e")))
    check(info.value, line, "x = yield t")


def test_python_if_inside_a_task_generator() -> None:
    @task
    def branching() -> Any:
        if sensor("x") > 1:
            yield pure(1)

    line = branching.fn.__code__.co_firstlineno + 2  # type: ignore[attr-defined]
    with pytest.raises(SymbolicBranchError) as info:
        run(branching(), ticks=1, x=[0])
    check(info.value, line, "snapshot_now(b)")


# -- yielding a non-task -------------------------------------------------------------------------

@task
def yields_behavior() -> Any:
    yield sensor("x")


@task
def yields_controller() -> Any:
    yield HeadingControl.set_speed(1.0)


@task
def yields_number() -> Any:
    yield pure(1)
    yield 3


@pytest.mark.parametrize(("make", "offset", "words"), [
    (yields_behavior, 2, ("yielded Behavior", "snapshot_now(b)", "wait(e)")),
    (yields_controller, 2, ("yielded Controller", "lift_t(c).till(event)")),
    (yields_number, 3, ("yielded int 3", "pure(v)")),
])
def test_yield_non_task(make: Any, offset: int, words: tuple[str, ...]) -> None:
    with pytest.raises(SpecTypeError) as info:
        run(make(), ticks=2)
    check(info.value, make.fn.__code__.co_firstlineno + offset, *words)


def test_returned_non_task_from_task_function() -> None:
    @task
    def not_gen() -> Any:
        return 42

    with pytest.raises(SpecTypeError) as info:
        line = here() + 1
        run(not_gen(), ticks=1)
    check(info.value, line, "pure(v)")


def test_mk_task_needs_an_event() -> None:
    with pytest.raises(SpecTypeError) as info:
        line = here() + 1
        mk_task(HeadingControl.set_speed(1.0), sensor("x") > 1)  # type: ignore[arg-type]
    check(info.value, line, "when(b)")


# -- capabilities --------------------------------------------------------------------------------

ROBOT = Robot("bare", [Odometry, HeadingControl])


def test_capability_the_robot_lacks() -> None:
    line = here() + 1
    t = mk_task(HeadingControl.set_speed(1.0), holds(RangeDetection.front < 0.5))
    with pytest.raises(CapabilityError) as info:
        Evaluator(t, robot=ROBOT).step({})
    check(info.value, line, "RangeDetection", "robot 'bare'", "declares RangeDetection")


def test_capability_used_directly_as_a_command() -> None:
    line = here() + 1
    t = lift_t(HeadingControl.set_speed(RangeDetection.front))
    with pytest.raises(CapabilityError) as info:
        Evaluator(t, robot=ROBOT).step({})
    check(info.value, line, "RangeDetection")


def test_capability_present_is_fine() -> None:
    t = lift_t(HeadingControl.set_heading((Odometry.heading, 10.0)))
    assert Evaluator(t, robot=ROBOT).step({"heading": 5.0}).outputs == {"heading": (5.0, 10.0)}


# -- bad numbers ---------------------------------------------------------------------------------

@pytest.mark.parametrize("bad", [-1, 0, math.nan, True, "1"])
@pytest.mark.parametrize(("make", "rest", "words"), [
    (after, (), ("positive number of seconds",)),
    (every, (), ("positive number of seconds",)),
    (time_limit, (pure(1),), ("positive finite number of seconds",)),
])
def test_bad_durations(make: Any, rest: tuple[Any, ...], words: tuple[str, ...], bad: Any) -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        make(bad, *rest)
    check(info.value, line, *words)


@pytest.mark.parametrize("make", [after, every])
def test_infinite_duration(make: Any) -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        make(math.inf)
    check(info.value, line, "finite", "never()")


@pytest.mark.parametrize("bad", [-0.5, math.nan, math.inf])
def test_bad_delay(bad: float) -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        delay(sensor("x"), bad)
    check(info.value, line, "non-negative number of seconds")


@pytest.mark.parametrize("bad", [-0.01, 0, math.nan, math.inf])
def test_bad_dt(bad: float) -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        Evaluator(pure(1), dt=bad)
    check(info.value, line, "positive number of seconds")


@pytest.mark.parametrize("bad", [-1, 1.5])
def test_bad_repeat_count(bad: Any) -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        repeat(bad, pure(1))
    check(info.value, line, "whole number >= 0")


def test_bad_clock_period() -> None:
    with pytest.raises(SpecError) as info:
        line = here() + 1
        Clock("c", period=0)
    check(info.value, line, "whole number of ticks >= 1")


def test_commanding_an_effector_the_robot_lacks_is_refused() -> None:
    from frob_spec import CapabilityError, Evaluator, HeadingControl, Odometry, Robot, lift_t

    t = lift_t(HeadingControl.set_speed(0.2))
    line = sys._getframe().f_lineno - 1
    with pytest.raises(CapabilityError, match="HeadingControl") as e:
        Evaluator(t, robot=Robot("k", [Odometry])).step({})
    assert e.value.loc is not None and e.value.loc.line == line
