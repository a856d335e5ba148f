"""Charon's hierarchical modes, default exit, history entry, shared variable and flows
(examples/charon_modes.py), on scripted runs with the kinematic robot."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from examples.charon_modes import (
    CREEP,
    GAIN,
    NEAR,
    PERIOD,
    TOP_SPEED,
    GaveUp,
    announcer,
    explore,
    flow,
    submodes_ran,
)
from frob_spec import Evaluator, run, sample
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_the_flow_slows_with_the_front_range_between_creep_and_top_speed() -> None:
    fronts = [3.0, NEAR + 0.2, NEAR, 0.1]
    assert sample(flow(), front=fronts) == pytest.approx(
        [TOP_SPEED, GAIN * 0.2, CREEP, CREEP])


def test_explore_goes_from_wall_to_wall_and_ends_after_its_walls() -> None:
    # walls as points ahead of each leg: east of the start, then north of the first corner
    robot = KinematicRobot(objects=[(2.0, 0.0), (1.5, 2.0)])
    ev = Evaluator(explore(1), dt=0.01)
    steps = run(ev.task, ticks=6000, plant=robot, plant_inputs=robot.inputs(), evaluator=ev)
    assert steps[-1].status == "done" and steps[-1].result == 1
    assert submodes_ran(steps) == ["approach", "corner", "follow"]
    assert ev.ctx.db["mode"] == "done"  # the last entry written to the shared variable


def test_a_bump_exits_to_recover_and_history_enters_the_same_submode_again() -> None:
    robot = KinematicRobot(objects=[(2.0, 0.0), (1.5, 2.0)])
    bumps: list[Any] = [None] * 6000
    bumps[300] = 0.0  # during the approach
    steps = run(explore(1), ticks=6000, plant=robot, plant_inputs=robot.inputs(), bumped=bumps)
    assert steps[-1].result == 1
    assert submodes_ran(steps) == ["approach", "recover", "approach", "corner", "follow"]


def test_a_second_bump_gives_up() -> None:
    robot = KinematicRobot(objects=[(2.0, 0.0), (1.5, 2.0)])
    bumps: list[Any] = [None] * 6000
    bumps[300] = bumps[700] = 0.0
    steps = run(explore(1), ticks=6000, plant=robot, plant_inputs=robot.inputs(), bumped=bumps)
    assert steps[-1].status == "failed" and isinstance(steps[-1].result, GaveUp)


def test_the_announcer_reads_the_shared_variable_every_period() -> None:
    period = round(PERIOD / 0.01)
    said = {}
    for mode in ("follow", "corner"):
        ev = Evaluator(announcer(), dt=0.01, db={"mode": mode})
        steps = run(ev.task, ticks=3 * period, evaluator=ev)
        said[mode] = [s.tick for s in steps if "speaker" in s.outputs]
    assert said == {"follow": [0, period, 2 * period], "corner": []}


def test_the_spec_loads() -> None:
    assert {s.name for s in load_path(EXAMPLES / "charon_modes.py").specs} == {"round_the_room"}
