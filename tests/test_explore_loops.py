"""The explorer stops a replay where the generator comes back to where it was with equal
locals (frob_spec.generator_state): what follows was explored from there, each way its
branches go; a loop whose locals keep changing, or hold what cannot be compared, is still
explored step by step."""

from __future__ import annotations

from typing import Any

from frob_spec import (
    Buzzer,
    Keyboard,
    Speaker,
    after,
    beep,
    requirements,
    say,
    sensor_event,
    task,
    wait,
)


def test_a_loop_that_comes_back_to_its_state_is_explored_completely() -> None:
    @task
    def clicks() -> Any:
        while True:
            pressed = yield wait(sensor_event("e"))
            if pressed:
                yield beep()
            else:
                yield wait(Keyboard.lbp)

    req = requirements(clicks())
    assert req.complete, req.notes  # before: cut at 400 steps, or past 64 paths
    assert req.sensors == {"e", "lbp"}
    assert {e.capability for e in req.effectors} == {Buzzer.__name__}


def test_every_branch_after_the_loop_comes_back_is_still_found() -> None:
    @task
    def rounds() -> Any:
        n = 0
        while True:
            x = yield wait(sensor_event("e"))
            if x:  # a branch taken only in some rounds: each way is explored
                n = 1 - n  # the state alternates between 0 and 1
            if n == 1:
                yield say("odd")

    req = requirements(rounds())
    assert req.complete, req.notes
    assert {e.capability for e in req.effectors} == {Speaker.__name__}


def test_a_loop_whose_locals_keep_changing_is_explored_step_by_step() -> None:
    @task
    def counting() -> Any:
        n = 0
        while True:
            n += 1
            yield wait(after(0.1))
            if n == 300:  # only a replay that goes on to step 300 finds it
                yield beep()

    req = requirements(counting())
    assert {e.capability for e in req.effectors} == {Buzzer.__name__}
