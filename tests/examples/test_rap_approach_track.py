"""RAP's approach-and-track task net (examples/rap_approach_track.py): each outcome."""

from __future__ import annotations

import math
from typing import Any

import pytest

from examples.rap_approach_track import (
    BACK_UP,
    SEARCH_TURN,
    TARGET,
    TRACK_PERIOD,
    Outcome,
    approach_target,
    approach_track,
)
from frob_spec import Evaluator, Step, run
from frob_spec.kinematic import KinematicRobot
from frob_spec.primitives import angle_diff

EVENT_TICK = 200
SIGHTING = ((1.5, 10.0),)  # one (distance, bearing) pair; a stream list holds it


def go(**events: Any) -> tuple[list[Step], KinematicRobot, Evaluator]:
    robot = KinematicRobot()
    ev = Evaluator(approach_track(TARGET), dt=0.01)
    steps = run(ev.task, ticks=3000, plant=robot, plant_inputs=robot.inputs(), evaluator=ev,
                targets=[SIGHTING], **events)
    return steps, robot, ev


def at(tick: int, value: Any = ()) -> list[Any]:
    return [None] * tick + [value]


def camera_commands(steps: list[Step]) -> list[tuple[int, bool]]:
    return [(s.tick, s.outputs["camera"]) for s in steps if "camera" in s.outputs]


def approach_leaves(s: Step) -> list[str]:
    return [a.task for a in s.active]


def check_camera_brackets_the_approach(steps: list[Step], end_tick: int) -> None:
    """On at the start, off at the tick the approach ended, and nothing else."""
    assert camera_commands(steps) == [(0, True), (end_tick, False)]
    for s in steps[:end_tick]:
        assert approach_leaves(s)[0].startswith("goto_point")


def test_success_at_the_target() -> None:
    steps, robot, ev = go()
    last = steps[-1]
    assert last.status == "done" and last.result == "arrived"
    assert math.hypot(robot.x - TARGET[0], robot.y - TARGET[1]) < 0.05
    check_camera_brackets_the_approach(steps, last.tick)
    assert last.outputs["speaker"] == "At the target."
    # the tracker ran alongside, recording the camera's sighting
    assert ev.ctx.db["target_sighting"] == (TARGET, SIGHTING)


def test_lost_target_turns_to_search() -> None:
    steps, robot, _ = go(lost_target=at(EVENT_TICK))
    assert steps[-1].result == "searched"
    check_camera_brackets_the_approach(steps, EVENT_TICK)
    h0 = steps[EVENT_TICK].inputs["heading"]
    assert abs(angle_diff(robot.heading, h0 + SEARCH_TURN)) <= 1.0
    assert approach_leaves(steps[EVENT_TICK])[0].startswith("turn_to(")
    assert all("speaker" not in s.outputs for s in steps)


def test_stuck_backs_up() -> None:
    steps, robot, _ = go(stuck=at(EVENT_TICK))
    assert steps[-1].result == "backed up"
    check_camera_brackets_the_approach(steps, EVENT_TICK)
    x0, y0 = steps[EVENT_TICK].inputs["position"]
    h = math.radians(steps[EVENT_TICK].inputs["heading"])
    # reversed along its heading by BACK_UP (move stops up to 2 cm short)
    along = (robot.x - x0) * math.cos(h) + (robot.y - y0) * math.sin(h)
    assert -BACK_UP - 0.01 < along < -BACK_UP + 0.03
    assert approach_leaves(steps[EVENT_TICK]) == [f"move({-BACK_UP:g})"]


def test_camera_problem_fails_and_says_so() -> None:
    steps, _, _ = go(camera_problem=at(EVENT_TICK))
    last = steps[-1]
    assert last.result == "gave up" and last.tick == EVENT_TICK
    check_camera_brackets_the_approach(steps, EVENT_TICK)
    assert last.outputs["speaker"].startswith("Camera problem")


@pytest.mark.parametrize("events,expected", [
    ({"stuck": at(EVENT_TICK), "camera_problem": at(EVENT_TICK)}, Outcome.STUCK),
    ({"camera_problem": at(EVENT_TICK), "lost_target": at(EVENT_TICK)}, Outcome.FAIL),
    ({"lost_target": at(EVENT_TICK), "stuck": at(EVENT_TICK + 1)}, Outcome.LOST_TARGET),
])
def test_simultaneous_signals_the_outermost_till_wins(events: dict[str, Any],
                                                      expected: Outcome) -> None:
    robot = KinematicRobot()
    steps = run(approach_target(TARGET), ticks=3000, plant=robot, plant_inputs=robot.inputs(),
                targets=[SIGHTING], **events)
    assert steps[-1].result == expected and steps[-1].tick == EVENT_TICK


def test_a_signal_at_the_start_tick_does_not_end_the_approach() -> None:
    steps, _, _ = go(stuck=at(0))
    assert steps[-1].result == "arrived"


def test_the_tracker_samples_every_tenth_of_a_second() -> None:
    robot = KinematicRobot()
    ev = Evaluator(approach_target(TARGET), dt=0.01)
    seen: list[Any] = []
    inputs = robot.inputs()
    for k in range(50):
        s = ev.step({**inputs, "targets": ((float(k), 0.0),)})
        seen.append(ev.ctx.db["target_sighting"][1][0][0])
        inputs = robot(s)
    period = round(TRACK_PERIOD / 0.01)
    assert seen[0] == 0.0 and seen[period - 1] == 0.0 and seen[period] == float(period)
    assert sorted(set(seen)) == [float(k) for k in range(0, 50, period)]
