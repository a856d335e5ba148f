"""The Colbert patrol and approach activities (examples/colbert_patrol.py) on scripted runs."""

from __future__ import annotations

import math
from pathlib import Path

from examples.colbert_patrol import (
    DETECT_RANGE,
    PATROL_LIMIT,
    STANDOFF,
    STUCK,
    approach,
    patrol,
)
from frob_spec import TIMED_OUT, Step, run
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path
from frob_spec.primitives import POSITION_TOL, angle_diff

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PATROL_LEAVES = ("turn_to(180)", "move(1)", "turn_to(0)")


def leaf_sequence(steps: list[Step]) -> list[str]:
    """The active primitive tasks, one entry per change (a run of ticks collapsed)."""
    out: list[str] = []
    prev: tuple[str, ...] = ()
    for s in steps:
        now = tuple(a.task for a in s.active)
        if now and now != prev:
            out.extend(now)
        prev = now
    return out


def test_patrol_twice_goes_back_and_forth_and_ends_at_the_start() -> None:
    robot = KinematicRobot()
    steps = run(patrol(2), ticks=5000, plant=robot, plant_inputs=robot.inputs())
    assert steps[-1].status == "done"
    assert leaf_sequence(steps) == ["turn_to(180)", "move(1)", "turn_to(0)", "move(1)"] * 2
    assert math.hypot(robot.x, robot.y) < 0.1
    assert abs(angle_diff(robot.heading, 0.0)) <= 1.0
    # the far point of each leg is 1 m behind the start
    xs = [s.inputs["position"][0] for s in steps]
    assert min(xs) < -1.0 + 2 * POSITION_TOL


def test_patrol_zero_times_ends_at_once() -> None:
    robot = KinematicRobot()
    steps = run(patrol(0), ticks=10, plant=robot, plant_inputs=robot.inputs())
    assert len(steps) == 1 and steps[0].status == "done"
    assert steps[0].outputs == {}


def test_approach_moves_to_within_20cm_of_an_object_seen_on_the_patrol_line() -> None:
    # 2.5 m behind the start: once the robot has turned round it is 2.5 m ahead and comes
    # within 2 m half-way through the first 1 m leg
    obj = (-2.5, 0.0)
    robot = KinematicRobot(objects=[obj])
    steps = run(approach(), ticks=10000, plant=robot, plant_inputs=robot.inputs())
    last = steps[-1]
    assert last.status == "done"
    x = last.result
    # the snapshot distance is the first reading below 2 m (one tick of travel is 5 mm)
    assert DETECT_RANGE - 0.01 < x < DETECT_RANGE
    assert leaf_sequence(steps) == ["turn_to(180)", "move(1)", f"move({x - STANDOFF:g})"]
    gap = math.hypot(obj[0] - robot.x, obj[1] - robot.y)
    # move() stops up to POSITION_TOL short of its goal
    assert STANDOFF - 0.01 < gap < STANDOFF + POSITION_TOL + 0.01
    assert last.time < PATROL_LIMIT


def test_approach_times_out_after_30_s_without_an_object() -> None:
    robot = KinematicRobot()
    steps = run(approach(), ticks=4000, plant=robot, plant_inputs=robot.inputs())
    last = steps[-1]
    assert last.status == "done" and last.result is TIMED_OUT
    assert math.isclose(last.time, PATROL_LIMIT, abs_tol=0.011)
    # it patrolled until then (several legs), and did no final move
    seq = leaf_sequence(steps)
    assert seq[:4] == ["turn_to(180)", "move(1)", "turn_to(0)", "move(1)"]
    assert all(n in PATROL_LEAVES for n in seq)


def test_stuck_ends_the_approach_with_the_stuck_result() -> None:
    obj = (-2.5, 0.0)
    robot = KinematicRobot(objects=[obj])
    stuck_at = 250  # ticks: during the first leg, before the object is within 2 m
    steps = run(approach(), ticks=10000, plant=robot, plant_inputs=robot.inputs(),
                stuck=[None] * stuck_at + [()])
    last = steps[-1]
    assert last.status == "done" and last.result == STUCK
    assert last.tick == stuck_at
    assert last.outputs == {}
    assert [a.task for a in steps[-2].active] == ["move(1)"]
    assert math.hypot(obj[0] - robot.x, obj[1] - robot.y) > DETECT_RANGE


def test_stuck_during_the_final_move_also_ends_the_approach() -> None:
    obj = (-2.5, 0.0)
    robot = KinematicRobot(objects=[obj])
    free_robot = KinematicRobot(objects=[obj])
    free = run(approach(), ticks=10000, plant=free_robot, plant_inputs=free_robot.inputs())
    final_move_start = next(s.tick for s in free if s.active
                            and s.active[0].task not in PATROL_LEAVES) + 20
    steps = run(approach(), ticks=10000, plant=robot, plant_inputs=robot.inputs(),
                stuck=[None] * final_move_start + [()])
    assert steps[-1].result == STUCK and steps[-1].tick == final_move_start
    assert math.hypot(obj[0] - robot.x, obj[1] - robot.y) > STANDOFF + 0.5


def test_the_module_declares_its_specs() -> None:
    mod = load_path(EXAMPLES / "colbert_patrol.py")
    names = [s.name for s in mod.specs]
    assert names == ["patrol", "patrol_forever", "approach"]
    approach_spec = mod.specs[2]
    assert approach_spec.robot is not None and approach_spec.robot.has("StuckDetection")
    assert [a.describe() for a in approach_spec.assumptions] == \
        ["stuck occurs at most 1 time(s)"]
    assert "fig. 1" in mod.doc
