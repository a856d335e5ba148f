"""The primitive motion tasks every example uses: turn, move, go to a point.

Written once against capabilities (:class:`Odometry`, :class:`HeadingControl`),
so they run on any robot that has them (the paper's point about ``gotoPoint``).
Each is a :func:`~frob_spec.do.task` function, so tools recognise a call of it
(the checker attaches a dwell-time contract to it). Units: metres, degrees,
seconds. Each ends on a level condition
(:func:`~frob_spec.event.holds`), so asking for where the robot already is
ends on the next tick.
"""

from __future__ import annotations

import math
from typing import Any

from frob_spec.behavior import Behavior, lift
from frob_spec.capabilities import HeadingControl, Odometry
from frob_spec.do import task
from frob_spec.errors import Untracked
from frob_spec.event import holds
from frob_spec.task import Task, mk_task, snapshot_now

__all__ = ["angle_diff", "distance", "bearing_to", "turn_to", "turn", "move", "goto_point",
           "TURN_RATE", "SPEED", "HEADING_TOL", "POSITION_TOL"]

TURN_RATE = 90.0  # deg/s
SPEED = 0.5  # m/s
HEADING_TOL = 1.0  # deg
POSITION_TOL = 0.02  # m


def angle_diff(a: float, b: float) -> float:
    """``a - b`` wrapped into [-180, 180) degrees.

    >>> angle_diff(10, 350)
    20.0
    """
    return float((a - b + 180.0) % 360.0 - 180.0)


def distance(p: Any, q: Any) -> float:
    """Euclidean distance between two points.

    Of a point the checker does not track (a stand-in while it replays a task), the
    distance is computed with arithmetic, which a stand-in answers (with a stand-in), where
    ``math.hypot`` would ask it for a number it cannot give.
    """
    dx, dy = p[0] - q[0], p[1] - q[1]
    if isinstance(dx, Untracked) or isinstance(dy, Untracked):
        return (dx * dx + dy * dy) ** 0.5  # type: ignore[no-any-return]
    return math.hypot(dx, dy)


def bearing_to(p: Any, q: Any) -> float:
    """Heading in degrees from ``p`` towards ``q``."""
    return math.degrees(math.atan2(q[1] - p[1], q[0] - p[0])) % 360.0


def _heading_error(target: float) -> Behavior:
    return abs(lift(angle_diff, Odometry.heading, target))


@task
def turn_to(heading: float, rate: float = TURN_RATE, tol: float = HEADING_TOL) -> Task:
    """Turn in place to the absolute ``heading`` at ``rate`` deg/s (Colbert's ``turnto``)."""
    c = HeadingControl.set_heading((heading, rate)) + HeadingControl.set_speed(0.0)
    return mk_task(c, holds(_heading_error(heading) < tol), name=f"turn_to({heading:g})")


@task
def turn(delta: float, rate: float = TURN_RATE, tol: float = HEADING_TOL) -> Any:
    """Turn by ``delta`` degrees from the heading at the start."""
    h0 = yield snapshot_now(Odometry.heading)
    return turn_to((h0 + delta) % 360.0, rate, tol)


def _travelled(p0: Any) -> Behavior:
    return lift(lambda p: distance(p, p0), Odometry.position)


@task
def move(dist: float, speed: float = SPEED, tol: float = POSITION_TOL) -> Any:
    """Drive straight ``dist`` metres (negative: backwards) holding the start heading,
    slowing down near the end (Colbert's ``move``)."""
    p0 = yield snapshot_now(Odometry.position)
    h0 = yield snapshot_now(Odometry.heading)
    goal = abs(float(dist))
    sign = 1.0 if dist >= 0 else -1.0
    done = _travelled(p0)
    v = lift(lambda d: sign * max(0.05, min(speed, 2.0 * (goal - d))), done)
    c = HeadingControl.set_heading((h0, TURN_RATE)) + HeadingControl.set_speed(v)
    return mk_task(c, holds(done >= goal - tol), name=f"move({dist:g})")


@task
def goto_point(point: tuple[float, float], speed: float = SPEED, tol: float = 0.05) -> Task:
    """Drive to ``point``: steer towards it, slow down near it (FROB's ``gotoPoint``)."""
    p = (float(point[0]), float(point[1]))
    to_go = lift(lambda q: distance(q, p), Odometry.position)
    aim = lift(lambda q: (bearing_to(q, p), TURN_RATE), Odometry.position)
    err = lift(lambda q, h: abs(angle_diff(bearing_to(q, p), h)), Odometry.position,
               Odometry.heading)
    v = lift(lambda d, e: 0.0 if e > 45 else max(0.05, min(speed, 1.5 * d)), to_go, err)
    c = HeadingControl.set_heading(aim) + HeadingControl.set_speed(v)
    return mk_task(c, holds(to_go < tol), name=f"goto_point({p[0]:g}, {p[1]:g})")
