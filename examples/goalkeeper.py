"""The robot-soccer goalkeeper of sec. 4.4: situation controllers, and a voting variant.

``goalkeeper = stayNear .+. kickIt .+. blockIt``: each part is a situation
controller (a boolean behavior paired with a controller, :func:`~frob_spec.situation`),
and ``+`` is FROB's ``.+.``, ``(r1 || r2, ifB r1 c1 c2)``: the first part whose
situation holds commands. The result is one controller, one writer of WHEELS.

* ``stayNear``: farther than ``MAX_GOAL`` from the goal centre: travel back to it.
* ``kickIt``: the ball is nearer than ``MAX_K`` and in front of the keeper, i.e.
  the world angle of ``ballPosition - position`` is within 90 degrees of the
  field direction (+x, the paper's ``abs (vector2angle ...) < pi/2``): travel
  to the ball.
* ``blockIt``: always: ``pushRobot (normV v1 - normV v2)`` with ``v1 = ball -
  position`` and ``v2 = ball - goalCenter``; the push vanishes exactly on the
  line from the goal to the ball, so the keeper settles between them.

The ball position is not a sensor of its own: it is computed from
``Vision.ball`` (distance and bearing from the robot) and odometry; while the
ball is not seen the keeper treats it as lying at the goal centre (stay home).

The voting variant (the first mechanism of sec. 4.4, whose code is missing
from the paper's text): the three parts are voters over a fixed set of wheel
commands; each votes its weight for the candidate nearest to its own command
while its situation holds, and :func:`~frob_spec.vote` picks the candidate with
the most votes, so two lower-weight parts that agree outvote a heavier one.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from _drive import push_wheels, travel_to

from frob_spec import (
    WHEELS,
    Behavior,
    Controller,
    Odometry,
    Robot,
    RobotProperties,
    Situation,
    Vision,
    WheelControl,
    lift,
    lift_t,
    situation,
    spec,
    true_b,
    vote,
)
from frob_spec.primitives import distance

__all__ = [
    "GOAL_CENTER",
    "MAX_GOAL",
    "MAX_K",
    "CANDIDATES",
    "WEIGHTS",
    "ball_world",
    "ball_position",
    "in_front",
    "block_vector",
    "stay_near",
    "kick_it",
    "block_it",
    "goalkeeper",
    "ballot",
    "voters",
    "voting_keeper",
    "ROBOT",
    "keeper",
    "voting",
]

GOAL_CENTER = (0.0, 0.0)  # the goal line is the y axis; the field is x > 0
MAX_GOAL = 1.0  # m: farther than this from the goal centre, go back
MAX_K = 0.5  # m: a ball this close and in front is kicked
BLOCK_GAIN = 5.0  # m/s of push speed per unit of block vector (the vector is small near the line)

# The voting keeper's candidate wheel commands: stop, forwards, backwards, turn left,
# turn right, and forward arcs to either side.
CANDIDATES: tuple[tuple[float, float], ...] = (
    (0.0, 0.0), (0.3, 0.3), (-0.3, -0.3), (-0.2, 0.2), (0.2, -0.2), (0.15, 0.3), (0.3, 0.15),
)
WEIGHTS = {"stay_near": 3.0, "kick_it": 2.0, "block_it": 1.5}


def ball_world(position: Any, heading: float, ball: Any) -> tuple[float, float]:
    """The ball's world position from a (distance, bearing) sighting; the goal centre
    while it is not seen."""
    if ball is None:
        return GOAL_CENTER
    d, b = ball
    a = math.radians(heading + b)
    return (position[0] + d * math.cos(a), position[1] + d * math.sin(a))


def in_front(position: Any, ball: Any) -> bool:
    """The ball is on the field side of the keeper (world angle within 90 degrees of +x)."""
    return abs(math.atan2(ball[1] - position[1], ball[0] - position[0])) < math.pi / 2


def _unit(x: float, y: float) -> tuple[float, float]:
    n = math.hypot(x, y)
    return (0.0, 0.0) if n < 1e-9 else (x / n, y / n)


def block_vector(position: Any, ball: Any, goal: Any = GOAL_CENTER) -> tuple[float, float]:
    """``normV (ball - position) - normV (ball - goal)``."""
    u1 = _unit(ball[0] - position[0], ball[1] - position[1])
    u2 = _unit(ball[0] - goal[0], ball[1] - goal[1])
    return (u1[0] - u2[0], u1[1] - u2[1])


ball_position: Behavior = lift(ball_world, Odometry.position, Odometry.heading, Vision.ball)


def stay_near() -> Situation:
    far = lift(lambda p: distance(p, GOAL_CENTER) > MAX_GOAL, Odometry.position)
    return situation(far, _named(travel_to(GOAL_CENTER), "stay_near"))


def kick_it() -> Situation:
    close = lift(lambda p, b: distance(p, b) < MAX_K and in_front(p, b), Odometry.position,
                 ball_position)
    return situation(close, _named(travel_to(ball_position), "kick_it"))


def _blocker() -> Controller:
    vec = lift(block_vector, Odometry.position, ball_position)
    return WheelControl.set_wheel_speeds(lift(push_wheels, vec, Odometry.heading,
                                              RobotProperties.diameter, BLOCK_GAIN))


def block_it() -> Situation:
    return situation(true_b(), _named(_blocker(), "block_it"))


def _named(c: Controller, name: str) -> Controller:
    c.name = name
    return c


def goalkeeper() -> Situation:
    """``stayNear .+. kickIt .+. blockIt`` (``+`` associates to the left, as ``.+.`` would
    need to for the paper's reading: the first that holds wins)."""
    return stay_near() + kick_it() + block_it()


# -- the voting variant ------------------------------------------------------------------------

def ballot(wanted: Any, active: bool, weight: float,
           candidates: Sequence[tuple[float, float]] = CANDIDATES) -> tuple[float, ...]:
    """``weight`` for the candidate nearest to ``wanted`` if ``active``, else no votes."""
    if not active or wanted is None:
        return (0.0,) * len(candidates)
    best = min(range(len(candidates)),
               key=lambda i: math.dist(candidates[i], wanted))
    return tuple(weight if i == best else 0.0 for i in range(len(candidates)))


def voters() -> list[Behavior]:
    """The three parts of the keeper as voters: each a behavior of weights."""
    out = []
    for part, name in ((stay_near(), "stay_near"), (kick_it(), "kick_it"),
                       (block_it(), "block_it")):
        wanted = part.controller.writes[WHEELS]
        w = WEIGHTS[name]
        out.append(lift(lambda c, a, w=w: ballot(c, a, w), wanted, part.condition))
    return out


def voting_keeper(ballots: Sequence[Behavior] | None = None) -> Controller:
    """The keeper by voting: the candidate wheel command with the most votes."""
    return vote(WHEELS, CANDIDATES, ballots if ballots is not None else voters(),
                name="voting_keeper")


ROBOT = Robot("keeper", [Odometry, RobotProperties, Vision, WheelControl])

keeper = spec(lift_t(goalkeeper().controller), name="goalkeeper", robot=ROBOT,
              description="stayNear .+. kickIt .+. blockIt")
voting = spec(lift_t(voting_keeper()), name="voting_goalkeeper", robot=ROBOT,
              description="the same three parts, voting over fixed wheel commands")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('goalkeeper', 'no effector conflict'): 'PROVEN',
    ('goalkeeper', 'no deadlock'): 'PROVEN',
    ('goalkeeper', 'no timelock'): 'PROVEN',
    ('voting_goalkeeper', 'no effector conflict'): 'PROVEN',
    ('voting_goalkeeper', 'no deadlock'): 'PROVEN',
    ('voting_goalkeeper', 'no timelock'): 'PROVEN',
}
