"""The goalkeeper of sec. 4.4: situation controllers and voting."""

from __future__ import annotations

import importlib
import math
import sys
from pathlib import Path
from typing import Any

import pytest

from frob_spec import WHEELS, Step, lift_t, run, sample, sensor
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
G = importlib.import_module("goalkeeper")

DT = 0.01


def sighting(robot: tuple[float, float], heading: float,
             ball: tuple[float, float]) -> tuple[float, float]:
    """What Vision.ball reports: (distance, bearing from the heading)."""
    d = math.hypot(ball[0] - robot[0], ball[1] - robot[1])
    b = math.degrees(math.atan2(ball[1] - robot[1], ball[0] - robot[0])) - heading
    return (d, (b + 180.0) % 360.0 - 180.0)


def _cmd(c: Any, position: tuple[float, float], heading: float,
         ball: tuple[float, float]) -> Any:
    seen = sighting(position, heading, ball)
    return sample(c.writes[WHEELS], ticks=1, dt=DT, position=lambda t: position,
                  heading=heading, diameter=0.4, ball=lambda t: seen)[0]


@pytest.mark.parametrize(("position", "heading", "ball", "winner"), [
    ((1.5, 0.0), 0.0, (2.5, 0.3), "stay_near"),      # far from the goal: go back
    ((1.5, 0.0), 0.0, (1.7, 0.0), "stay_near"),      # even with the ball at its feet
    ((0.5, 0.0), 0.0, (0.8, 0.1), "kick_it"),        # close and in front
    ((0.5, 0.0), 180.0, (0.8, -0.2), "kick_it"),     # in front of the goal, not of the heading
    ((0.5, 0.0), 0.0, (0.3, 0.1), "block_it"),       # close but behind the keeper
    ((0.5, 0.2), 90.0, (3.0, -0.5), "block_it"),     # far away
])
def test_the_first_situation_that_holds_commands(position: Any, heading: float, ball: Any,
                                                 winner: str) -> None:
    parts = {"stay_near": G.stay_near(), "kick_it": G.kick_it(), "block_it": G.block_it()}
    cmds = {name: _cmd(p.controller, position, heading, ball) for name, p in parts.items()}
    got = _cmd(G.goalkeeper().controller, position, heading, ball)
    assert got == pytest.approx(cmds[winner])
    losers = [cmds[n] for n in cmds if n != winner]
    assert all(c != pytest.approx(got) for c in losers)  # the cases tell the parts apart


class BallRobot(KinematicRobot):
    """The kinematic robot seeing a ball that moves on a scripted path."""

    def __init__(self, *args: Any, ball: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.ball = ball
        self.t = 0.0

    def inputs(self) -> dict[str, Any]:
        out = super().inputs()
        out["ball"] = sighting((self.x, self.y), self.heading, self.ball(self.t))
        return out

    def __call__(self, step: Step) -> dict[str, Any]:
        self.t = step.time + self.dt
        return super().__call__(step)


def ball_path(t: float) -> tuple[float, float]:
    """Back and forth on an arc 3 m in front of the goal, 40 degrees either side."""
    a = math.radians(40.0 * math.sin(2 * math.pi * t / 20.0))
    return (3.0 * math.cos(a), 3.0 * math.sin(a))


@pytest.fixture(scope="module")
def keeper_run() -> list[Step]:
    robot = BallRobot(x=0.7, y=0.0, heading=90.0, dt=DT, ball=ball_path)
    return run(lift_t(G.goalkeeper().controller), ticks=2500, dt=DT, plant=robot,
               plant_inputs=robot.inputs())


def test_the_keeper_stays_between_ball_and_goal(keeper_run: list[Step]) -> None:
    assert len(keeper_run) == 2500
    for s in keeper_run:
        p, b = s.inputs["position"], ball_path(s.time)
        n = math.hypot(*b)
        ux, uy = b[0] / n, b[1] / n
        off_line = abs(p[0] * uy - p[1] * ux)
        along = p[0] * ux + p[1] * uy
        assert off_line < 0.12, (s.time, p, b)
        assert 0.0 < along < n
        assert math.hypot(*p) < G.MAX_GOAL + 0.1  # stayNear keeps it near the goal
    assert all(s.conflicts == () for s in keeper_run)


def test_the_keeper_follows_the_ball_sideways(keeper_run: list[Step]) -> None:
    ys = [s.inputs["position"][1] for s in keeper_run]
    assert max(ys) > 0.4 and min(ys) < -0.4


def test_vote_picks_the_majority() -> None:
    a, b, c = sensor("a"), sensor("b"), sensor("c")
    ctl = G.voting_keeper([a, b, c])
    n = len(G.CANDIDATES)

    def one(i: int, w: float = 1.0) -> tuple[float, ...]:
        return tuple(w if j == i else 0.0 for j in range(n))

    out = sample(ctl.writes[WHEELS], a=[one(1), one(3), one(1, 3.0)],
                 b=[one(2), one(3), one(2, 2.0)], c=[one(2), one(4), one(2, 1.5)])
    # two of three for candidate 2; all agree on 3; weights 2 + 1.5 outvote 3
    assert out == [G.CANDIDATES[2], G.CANDIDATES[3], G.CANDIDATES[2]]


def test_voting_keeper_follows_the_only_active_voter() -> None:
    position, heading, ball = (0.5, 0.2), 90.0, (3.0, -0.5)  # only blockIt holds
    blocker = _cmd(G.block_it().controller, position, heading, ball)
    nearest = min(G.CANDIDATES, key=lambda cand: math.dist(cand, blocker))
    assert _cmd(G.voting_keeper(), position, heading, ball) == nearest


def test_voting_lets_two_agreeing_parts_outvote_stay_near() -> None:
    # just too far from the goal, facing it, the ball close behind on the field side:
    # stayNear (weight 3) wants forwards (home), kickIt (2) and blockIt (1.5) both want
    # to turn right; by situations stayNear wins, by votes the other two do
    position, heading, ball = (1.1, 0.0), 180.0, (1.3, 0.2)
    stay = _cmd(G.stay_near().controller, position, heading, ball)
    assert _cmd(G.goalkeeper().controller, position, heading, ball) == pytest.approx(stay)
    picks = [G.ballot(_cmd(p.controller, position, heading, ball), True, 1.0).index(1.0)
             for p in (G.stay_near(), G.kick_it(), G.block_it())]
    assert picks == [1, 4, 4]
    assert _cmd(G.voting_keeper(), position, heading, ball) == G.CANDIDATES[4]


def test_specs_are_listed() -> None:
    mod = load_path(EXAMPLES / "goalkeeper.py")
    assert [s.name for s in mod.specs] == ["goalkeeper", "voting_goalkeeper"]
    assert all(s.robot is not None and s.robot.has("Vision") for s in mod.specs)
