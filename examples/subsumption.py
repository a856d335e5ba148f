"""Subsumption: wander, avoid obstacles, visit pickup points, then go home (sec. 4.3).

The paper's ``system`` is ``homing pickupDone `subsumes` pickupB `subsumes`
wandering `subsumes` avoiding``; ``subsumes`` is a Haskell function in
backquotes, so it associates to the left, and so does this version. Each
behavior is a :class:`~frob_spec.Stimulus` (a wheel controller with a priority
behavior) built with :func:`~frob_spec.with_priority`; the combination is one
controller, so the whole ``system`` is one writer of WHEELS, lifted to a task
that ends when all goals are visited and the robot is home.

* ``homing``: travel home, priority 2 once ``all_done`` holds, else 0.
* ``pickup [p1, p2]``: the paper's recursive ``pickup (p:ps)`` as a behavior of
  (wheel command, priority, done) triples: travel to ``p`` with priority 5 once
  ``p`` has been seen (it is within ``SIGHT`` metres; the latch keeps it at 5
  until ``p`` is visited), then switch (``till``) to ``pickup ps``;
  ``pickup []`` is no command, priority 0, done.
* ``wandering``: a deterministic pseudo-random walk (a new turn rate every
  ``WANDER_PERIOD`` seconds from a seeded generator of the period's number),
  priority 1.
* ``avoiding``: the ranges of the sonar ring (``RangeDetection.sonars``, one per
  angle of ``SONAR_ANGLES``) push the robot away from what is near, turned
  sideways so it goes around an obstacle ahead; its priority grows as the
  nearest range shrinks, up to 10, so it suppresses the others near obstacles.

Units are metres (the paper's points 200, 200 and 100, 100 read as centimetres
are 2 m and 1 m).
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from typing import Any

from _drive import CRUISE, steer_to, travel_to, wheel_speeds

from frob_spec import (
    Behavior,
    Controller,
    Odometry,
    RangeDetection,
    Robot,
    RobotProperties,
    Stimulus,
    WheelControl,
    const,
    deadline,
    false_b,
    holds,
    if_b,
    lift,
    lift_t,
    spec,
    subsumes,
    till,
    time,
    with_priority,
)
from frob_spec.primitives import distance

__all__ = [
    "HOME",
    "GOALS",
    "SIGHT",
    "VISITED",
    "SONAR_ANGLES",
    "SONAR_MAX",
    "AVOID_RANGE",
    "WANDER_PERIOD",
    "homing",
    "pickup",
    "wandering",
    "avoiding",
    "avoid_push",
    "avoid_command",
    "avoid_priority",
    "wander_command",
    "system",
    "collect",
    "subsumption",
]

HOME = (0.0, 0.0)
GOALS = ((2.0, 2.0), (1.0, 1.0))
SIGHT = 2.5  # m: a goal this close counts as seen
VISITED = 0.1  # m: a goal this close counts as visited
SONAR_ANGLES = tuple(float(a) for a in range(0, 360, 45))  # deg, robot frame, ccw from ahead
SONAR_MAX = 3.0  # m: the range a sonar reports when it sees nothing
AVOID_RANGE = 0.6  # m: obstacles nearer than this push the robot
WANDER_PERIOD = 1.5  # s
WANDER_SPEED = 0.3  # m/s
WANDER_SEED = 7
SLIP = 70.0  # deg: avoiding moves this far round from straight away, to pass obstacles


def _closeness(r: float) -> float:
    return max(0.0, (AVOID_RANGE - r) / AVOID_RANGE)


def avoid_push(sonars: Sequence[float]) -> tuple[float, float]:
    """The sonar readings combined into one push, in the robot frame (x ahead, y left)."""
    fx = fy = 0.0
    for angle, r in zip(SONAR_ANGLES, sonars, strict=False):
        m = _closeness(r)
        a = math.radians(angle)
        fx -= m * math.cos(a)
        fy -= m * math.sin(a)
    return (fx, fy)


def avoid_command(sonars: Sequence[float], diameter: float) -> tuple[float, float]:
    """Avoiding's wheel speeds: move along the push turned ``SLIP`` degrees clockwise,
    so the robot slides around an obstacle (keeping it on its right) instead of
    backing off and driving into it again."""
    fx, fy = avoid_push(sonars)
    if math.hypot(fx, fy) < 1e-9:
        return (0.0, 0.0)
    a = math.atan2(fy, fx) - math.radians(SLIP)
    return wheel_speeds(CRUISE * math.cos(a), 120.0 * math.sin(a), diameter)


def avoid_priority(sonars: Sequence[float]) -> float:
    """0 with nothing within ``AVOID_RANGE``, rising to 10 at contact."""
    return 10.0 * max((_closeness(r) for r in sonars), default=0.0)


def wander_command(t: float, diameter: float) -> tuple[float, float]:
    """The random walk: a turn rate drawn afresh each period, from a seeded generator."""
    period = int(t // WANDER_PERIOD)
    w = random.Random(WANDER_SEED * 1_000_003 + period).uniform(-60.0, 60.0)
    return wheel_speeds(WANDER_SPEED, w, diameter)


def homing(all_done: Behavior, home: tuple[float, float] = HOME) -> Stimulus:
    """``travelTo home `withPriorityB` ifB allDone 2 0``."""
    return with_priority(travel_to(home), if_b(all_done, 2.0, 0.0))


def _latch(b: Behavior) -> Behavior:
    """False until ``b`` first holds, then true for good."""
    return till(false_b(), holds(b).tag(True))


def _pickup(points: Sequence[tuple[float, float]]) -> Behavior:
    """The behavior of (wheel command, priority, done) of ``pickup points``."""
    if not points:
        return const((None, 0.0, True))
    p, rest = points[0], points[1:]
    to_go = lift(lambda q: distance(q, p), Odometry.position)
    seen = _latch(to_go < SIGHT)
    here = lift(lambda q, h, d, s: (steer_to(q, h, p, d), 5.0 if s else 0.0, False),
                Odometry.position, Odometry.heading, RobotProperties.diameter, seen)
    # the paper's recursion: once p is visited, behave like pickup ps
    return here.till(holds(to_go < VISITED).tag(_pickup(rest)))


def pickup(points: Sequence[tuple[float, float]]) -> tuple[Stimulus, Behavior]:
    """``pickup ps``: the pickup stimulus and the "all visited" flag (fstZ / sndZ)."""
    p = _pickup(tuple(points))
    c = WheelControl.set_wheel_speeds(p[0])
    c.name = "pickup"
    return with_priority(c, p[1]), p[2]


def wandering() -> Stimulus:
    """``randomWalk `withPriorityB` 1``."""
    c = WheelControl.set_wheel_speeds(lift(wander_command, time(), RobotProperties.diameter))
    c.name = "wandering"
    return with_priority(c, 1.0)


def avoiding() -> Stimulus:
    """The sonar push, with the priority the sonar readings give."""
    c = WheelControl.set_wheel_speeds(
        lift(avoid_command, RangeDetection.sonars, RobotProperties.diameter))
    c.name = "avoiding"
    return with_priority(c, lift(avoid_priority, RangeDetection.sonars))


def system(goals: Sequence[tuple[float, float]] = GOALS) -> tuple[Controller, Behavior]:
    """The arbitrated controller (priorities stripped off: ``valueB``) and ``all_done``."""
    pickup_b, pickup_done = pickup(goals)
    s = subsumes(subsumes(subsumes(homing(pickup_done), pickup_b), wandering()), avoiding())
    return s.value, pickup_done


def collect(goals: Sequence[tuple[float, float]] = GOALS, home: tuple[float, float] = HOME
            ) -> Any:
    """The task: run ``system`` until every goal is visited and the robot is home."""
    c, done = system(goals)
    at_home = lift(lambda q: distance(q, home) < VISITED, Odometry.position)
    return lift_t(c).till(holds(done & at_home).tag("home"))


subsumption = spec(
    collect(),
    name="subsumption",
    robot=Robot("pioneer", [Odometry, RobotProperties, RangeDetection, WheelControl]),
    properties=[deadline(120.0, name="home within 2 minutes")],
    description="wander, avoid, visit both pickup points, go home",
)

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('subsumption', 'no effector conflict'): 'PROVEN',
    ('subsumption', 'no deadlock'): 'PROVEN',
    ('subsumption', 'no timelock'): 'PROVEN',
    ('subsumption', 'home within 2 minutes'): 'UNKNOWN',
}
