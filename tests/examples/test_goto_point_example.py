"""gotoPoint (sec. 3.2): the same spec on different robots; a robot lacking Odometry."""

from __future__ import annotations

import importlib
import math
import sys
from pathlib import Path

import pytest

from frob_spec import CapabilityError, Evaluator, HeadingControl, Robot, WheelControl, run
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
GP = importlib.import_module("goto_point")

DT = 0.01
POSES = [(0.0, 0.0, 0.0), (3.0, -1.0, 90.0), (-2.0, 2.5, 270.0), (1.0, 4.0, 45.0),
         (1.2, 1.9, 180.0)]


def drive(spec_name: str, pose: tuple[float, float, float]) -> tuple[KinematicRobot, list]:
    spec = getattr(GP, spec_name)
    robot = KinematicRobot(*pose, dt=DT)
    ev = Evaluator(spec.task, dt=DT, robot=spec.robot)
    steps = run(spec.task, ticks=4000, dt=DT, plant=robot, plant_inputs=robot.inputs(),
                evaluator=ev)
    return robot, steps


@pytest.mark.parametrize("pose", POSES)
@pytest.mark.parametrize("spec_name", ["goto_pioneer", "goto_b21", "goto_khepera",
                                       "goto_declared"])
def test_reaches_the_point(spec_name: str, pose: tuple[float, float, float]) -> None:
    robot, steps = drive(spec_name, pose)
    assert steps[-1].status == "done"
    assert math.hypot(robot.x - GP.TARGET[0], robot.y - GP.TARGET[1]) < GP.TOLERANCE + 0.01
    assert steps[-1].time <= 30.0  # the specs' deadline
    assert all(s.conflicts == () for s in steps)


def test_the_same_task_runs_on_both_heading_robots() -> None:
    assert GP.goto_pioneer.robot is not GP.goto_b21.robot
    a, b = drive("goto_pioneer", POSES[1])[1], drive("goto_b21", POSES[1])[1]
    assert [s.outputs for s in a] == [s.outputs for s in b]
    assert set(a[5].outputs) == {"heading", "speed"}


def test_the_wheel_robot_gets_the_wheel_controller() -> None:
    _, steps = drive("goto_khepera", POSES[1])
    assert set(steps[5].outputs) == {"wheels"}
    assert GP.goto_point_on(GP.PIONEER, GP.TARGET).name.startswith("goto_point(")
    assert GP.goto_point_on(GP.KHEPERA, GP.TARGET).name.startswith("goto_point_wheels(")
    with pytest.raises(CapabilityError):
        GP.goto_point_on(Robot("statue", ["Odometry"]), GP.TARGET)


@pytest.mark.parametrize(("task", "caps"), [
    (GP.goto_point(GP.TARGET), [HeadingControl]),
    (GP.goto_point_wheels(GP.TARGET), ["RobotProperties", WheelControl]),
])
def test_a_robot_without_odometry_is_refused(task: object, caps: list) -> None:
    with pytest.raises(CapabilityError, match="Odometry"):
        ev = Evaluator(task, dt=DT, robot=Robot("blind", caps))
        ev.step({"position": (0.0, 0.0), "heading": 0.0, "diameter": 0.4})


def test_specs_are_listed() -> None:
    mod = load_path(EXAMPLES / "goto_point.py")
    assert [s.name for s in mod.specs] == ["goto_pioneer", "goto_b21", "goto_khepera",
                                           "goto_declared"]


@pytest.mark.parametrize("pose", POSES)
def test_the_declared_bound_holds_from_each_start(pose: tuple[float, float, float]) -> None:
    # the kinematic robot keeps the contract the author declared (the physics robot's
    # runs are cross-checked against it in tests/checker/test_crosscheck.py)
    spec = GP.goto_declared
    robot = KinematicRobot(*pose, dt=DT)
    ev = Evaluator(spec.task, dt=DT, robot=spec.robot)
    steps = run(spec.task, ticks=4000, dt=DT, plant=robot, plant_inputs=robot.inputs(),
                evaluator=ev)
    assert steps[-1].status == "done"
    assert ev.contract_breaks == []
