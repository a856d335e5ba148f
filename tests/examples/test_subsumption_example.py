"""The subsumption example (sec. 4.3) on scripted inputs and on the kinematic robot."""

from __future__ import annotations

import importlib
import math
import sys
from pathlib import Path
from typing import Any

import pytest

from frob_spec import WHEELS, run, sample
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path
from frob_spec.primitives import angle_diff, distance

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
S = importlib.import_module("subsumption")

DT = 0.01
OBSTACLE = (1.5, 1.55, 0.15)  # on the way from home to the first goal, and back to the second


class SonarRobot(KinematicRobot):
    """The kinematic robot with a sonar ring seeing circular obstacles.

    Each sonar reports the distance to the nearest obstacle surface inside its
    45-degree beam (``SONAR_MAX`` when there is none).
    """

    def __init__(self, *args: Any, obstacles: tuple[tuple[float, float, float], ...] = (),
                 **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.obstacles = obstacles

    def inputs(self) -> dict[str, Any]:
        out = super().inputs()
        ranges = []
        for angle in S.SONAR_ANGLES:
            r = S.SONAR_MAX
            for ox, oy, radius in self.obstacles:
                d = math.hypot(ox - self.x, oy - self.y)
                bearing = math.degrees(math.atan2(oy - self.y, ox - self.x))
                half = 22.5 + (math.degrees(math.asin(radius / d)) if d > radius else 180.0)
                if abs(angle_diff(bearing, self.heading + angle)) <= half:
                    r = min(r, max(0.0, d - radius))
            ranges.append(r)
        out["sonars"] = tuple(ranges)
        return out


@pytest.fixture(scope="module")
def obstacle_run() -> tuple[SonarRobot, list[Any]]:
    robot = SonarRobot(dt=DT, obstacles=(OBSTACLE,))
    steps = run(S.collect(), ticks=12_000, dt=DT, plant=robot, plant_inputs=robot.inputs())
    return robot, steps


def _first_visit(steps: list[Any], p: tuple[float, float], after: int = -1) -> int:
    return next(s.tick for s in steps
                if s.tick > after and distance(s.inputs["position"], p) < S.VISITED)


def test_the_spec_is_listed_with_its_robot() -> None:
    mod = load_path(EXAMPLES / "subsumption.py")
    assert [s.name for s in mod.specs] == ["subsumption"]
    robot = mod.specs[0].robot
    assert robot is not None and robot.has("RangeDetection") and robot.has("WheelControl")
    assert "4.3" in mod.doc


def test_visits_both_goals_in_order_then_goes_home(obstacle_run: Any) -> None:
    robot, steps = obstacle_run
    last = steps[-1]
    assert last.status == "done" and last.result == "home"
    t1 = _first_visit(steps, S.GOALS[0])
    t2 = _first_visit(steps, S.GOALS[1], after=t1)
    assert 0 < t1 < t2 < last.tick
    # the second goal lies on the way to the first, but pickup passes it by the first time:
    # the robot went on to the first goal instead of stopping there
    assert _first_visit(steps, S.GOALS[1]) < t1
    assert distance((robot.x, robot.y), S.HOME) < S.VISITED
    assert last.time <= 120.0  # the spec's deadline


def test_no_conflicts_and_no_collision(obstacle_run: Any) -> None:
    robot, steps = obstacle_run
    assert all(s.conflicts == () for s in steps)
    clearance = min(math.hypot(s.inputs["position"][0] - OBSTACLE[0],
                               s.inputs["position"][1] - OBSTACLE[1]) - OBSTACLE[2]
                    for s in steps)
    assert clearance > robot.diameter / 2


def test_avoiding_takes_over_near_the_obstacle(obstacle_run: Any) -> None:
    _, steps = obstacle_run
    near = [s for s in steps if S.avoid_priority(s.inputs["sonars"]) > 5.0]
    assert len(near) > 10  # the obstacle really was in the way
    for s in near:
        assert s.outputs["wheels"] == pytest.approx(S.avoid_command(s.inputs["sonars"], 0.4))


def test_arbitration_on_scripted_inputs() -> None:
    c, _ = S.system()
    clear = (S.SONAR_MAX,) * 8
    short = (0.1,) + (S.SONAR_MAX,) * 7  # something right ahead
    sonars = [clear, clear, short, short, clear]
    out = sample(c.writes[WHEELS], ticks=5, dt=DT, position=lambda t: (-3.0, 0.0), heading=0.0,
                 diameter=0.4, sonars=sonars)
    # the goals are out of sight from (-3, 0): wandering, except while something is close
    for k, (cmd, son) in enumerate(zip(out, sonars, strict=True)):
        want = S.avoid_command(son, 0.4) if son is short else S.wander_command(k * DT, 0.4)
        assert cmd == pytest.approx(want)
    assert out[2] != out[1]


def test_pickup_priority_and_done_flag() -> None:
    stim, done = S.pickup(S.GOALS)
    positions = [(-2.0, -2.0), (0.5, 0.5), (-2.0, -2.0), (2.0, 2.0), (1.5, 1.5), (1.0, 1.0),
                 (0.0, 0.0)]
    kw: dict[str, Any] = dict(position=positions, heading=0.0, diameter=0.4)
    # unseen: 0; seen: 5, and it stays 5 though the goal drops out of sight again;
    # visited: the next goal (1.4 m away, so seen) at once; all visited: 0 and done
    assert sample(stim.priority, **kw) == [0.0, 5.0, 5.0, 5.0, 5.0, 0.0, 0.0]
    assert sample(done, **kw) == [False, False, False, False, False, True, True]

