"""The primitives on the physics plant stay inside the checker's dwell-time contracts.

Each run records the true heading / position; its settling time is measured
with ``control.step_info`` on the recorded response and the task's duration is
taken from the evaluator; both must lie in the contract derived with the
plant's acceleration limits, and the recorded speeds must respect the limits.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.contracts import goto_point_contract, move_contract, turn_to_contract
from frob_spec.evaluator import Evaluator
from frob_spec.primitives import (
    HEADING_TOL,
    POSITION_TOL,
    SPEED,
    TURN_RATE,
    goto_point,
    move,
    turn_to,
)
from frob_spec.task import Task
from runtime.controllers import contract_limits, design_heading_gain, heading_loop, mix
from runtime.plant import PhysicsPlant
from runtime.world import World, world_from_data

DT = 0.01


def _world(heading: float = 0.0) -> World:
    return world_from_data({"version": 1, "room": {"min": [0, 0], "max": [10, 10]},
                            "robot": {"x": 5.0, "y": 5.0, "heading": heading}})


def _run(task: Task, world: World, limit: float = 30.0) -> tuple[float, PhysicsPlant,
                                                                  list[dict[str, object]]]:
    plant = PhysicsPlant(world, dt=DT)
    ev = Evaluator(task, dt=DT)
    snaps = [plant.snapshot()]
    for k in range(int(limit / DT)):
        step = ev.step(plant.inputs())
        if step.status != "running":
            assert step.status == "done"
            return k * DT, plant, snaps
        plant.apply(step.outputs)
        plant.advance()
        snaps.append(plant.snapshot())
    raise AssertionError(f"{task} did not end within {limit} s")


def _settling(t: np.ndarray, y: np.ndarray, start: float, goal: float, band: float) -> float:
    """step_info's settling time of a recorded response from ``start`` to ``goal``."""
    unit = (y - start) / (goal - start)
    info = control.step_info(unit, T=t, SettlingTimeThreshold=band / abs(goal - start))
    return float(info["SettlingTime"])


def test_heading_gain_is_deadbeat() -> None:
    k = design_heading_gain(DT)
    loop = heading_loop(_world().robot, DT)
    assert k == pytest.approx(1.0 / DT)
    poles = control.poles(loop.sampled_loop())
    assert np.allclose(np.abs(poles), 0.0, atol=1e-9)
    assert control.poles(loop.closed_loop())[0] == pytest.approx(-k)


def test_mix_keeps_the_turn_when_saturated() -> None:
    left, right = mix(1.0, 3.0, 0.2, 1.0)
    assert max(abs(left), abs(right)) <= 1.0 + 1e-12
    assert (right - left) / 0.4 == pytest.approx(3.0)


@settings(max_examples=20, deadline=None)
@given(st.floats(-179.0, 179.0).filter(lambda h: abs(h) > 2.0),
       st.sampled_from([45.0, TURN_RATE, 150.0]))
def test_turn_to_within_contract(target: float, rate: float) -> None:
    world = _world(0.0)
    duration, _, snaps = _run(turn_to(target % 360.0, rate), world)
    _, turn_accel = contract_limits(world.robot)
    c = turn_to_contract(rate, HEADING_TOL, DT, max_error=abs(target), min_error=abs(target),
                         turn_accel=turn_accel)
    assert c.contains(duration), (duration, c)
    t = np.arange(len(snaps)) * DT
    heading = np.unwrap(np.radians([s["pose"][2] for s in snaps]))  # type: ignore[index]
    settle = _settling(t, np.degrees(heading), 0.0, target, HEADING_TOL)
    assert settle <= c.hi  # type: ignore[operator]
    w = np.array([s["w"] for s in snaps], dtype=float)
    assert np.max(np.abs(w)) <= rate * 1.01  # the commanded rate limit holds


@settings(max_examples=20, deadline=None)
@given(st.floats(0.1, 3.0), st.sampled_from([0.2, SPEED, 0.8]), st.booleans())
def test_move_within_contract(dist: float, speed: float, backwards: bool) -> None:
    d = -dist if backwards else dist
    world = _world(0.0)
    duration, _, snaps = _run(move(d, speed), world)
    accel, _ = contract_limits(world.robot)
    c = move_contract(d, speed, POSITION_TOL, DT, world.robot.max_wheel_speed, accel=accel)
    assert c.contains(duration), (duration, c)
    t = np.arange(len(snaps)) * DT
    x = np.array([s["pose"][0] for s in snaps], dtype=float)  # type: ignore[index]
    settle = _settling(t, x, 5.0, 5.0 + d, POSITION_TOL)
    assert settle <= c.hi  # type: ignore[operator]
    v = np.array([s["v"] for s in snaps], dtype=float)
    assert np.max(np.abs(v)) <= speed * 1.01


@settings(max_examples=15, deadline=None)
@given(st.floats(0.3, 3.0), st.floats(-180.0, 180.0))
def test_goto_point_within_contract(dist: float, bearing: float) -> None:
    world = _world(0.0)
    goal = (5.0 + dist * math.cos(math.radians(bearing)),
            5.0 + dist * math.sin(math.radians(bearing)))
    duration, plant, snaps = _run(goto_point(goal), world)
    accel, turn_accel = contract_limits(world.robot)
    c = goto_point_contract(dist, SPEED, 0.05, DT, world.robot.max_wheel_speed,
                            max_error=abs(bearing), accel=accel, turn_accel=turn_accel)
    assert c.contains(duration), (duration, c)
    x, y = plant.snapshot()["pose"][:2]  # type: ignore[index]
    assert math.hypot(x - goal[0], y - goal[1]) < 0.05 + SPEED * DT
    v = np.array([s["v"] for s in snaps], dtype=float)
    assert np.max(np.abs(v)) <= SPEED * 1.01


def test_kinematic_contract_is_too_tight_for_the_physics_robot() -> None:
    """Why the acceleration phase is in the contracts: without it a half turn overruns."""
    world = _world(0.0)
    duration, _, _ = _run(turn_to(180.0), world)
    assert not turn_to_contract(TURN_RATE, HEADING_TOL, DT).contains(duration)


def test_the_checker_derives_its_contracts_with_the_default_robots_limits() -> None:
    from checker.contracts import PLANT_ACCEL, PLANT_TURN_ACCEL
    from runtime.world import RobotParams

    accel, turn_accel = contract_limits(RobotParams())
    assert math.isclose(accel, PLANT_ACCEL)
    assert math.isclose(turn_accel, PLANT_TURN_ACCEL)
