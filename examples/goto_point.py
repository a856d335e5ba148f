"""``gotoPoint``, written once against capabilities (sec. 3.2).

The paper's point: ``gotoPoint`` needs ``Odometry`` (position, heading) and
``HeadingControl`` (a desired heading and a speed), not a particular robot, so
every robot that declares those runs the same code. Here :func:`goto_point`
is that definition (the same as :func:`frob_spec.primitives.goto_point`, its
controller declared with :func:`~frob_spec.controller`, so a read or write
beyond ``Odometry`` / ``HeadingControl`` would be refused), and two specs run it
unchanged on two different robot declarations.

A robot with only wheel-speed control (``WheelControl``) cannot run it; for
such a robot :func:`goto_point_wheels` is a separate controller function, and
:func:`goto_point_on` picks the definition by the capabilities the robot
declares. A robot without ``Odometry`` is refused (``CapabilityError``) by the
evaluator before it runs.
"""

from __future__ import annotations

from typing import Any

from _drive import steer_to

from frob_spec import (
    Bumpers,
    CapabilityError,
    Controller,
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    RobotProperties,
    Task,
    Vision,
    WheelControl,
    controller,
    deadline,
    declared,
    holds,
    lift,
    mk_task,
    spec,
)
from frob_spec.primitives import TURN_RATE, angle_diff, bearing_to, distance

__all__ = [
    "TARGET",
    "TOLERANCE",
    "PIONEER",
    "B21",
    "KHEPERA",
    "head_for",
    "drive_for",
    "goto_point",
    "goto_point_wheels",
    "goto_point_within",
    "goto_point_on",
    "goto_pioneer",
    "goto_b21",
    "goto_khepera",
    "GOTO_BOUND",
    "goto_declared",
]

TARGET = (1.0, 2.0)
TOLERANCE = 0.05  # m
SPEED = 0.5  # m/s

PIONEER = Robot("pioneer", [Odometry, HeadingControl])
B21 = Robot("b21", [Odometry, HeadingControl, RangeDetection, Vision, Bumpers])
KHEPERA = Robot("khepera", [Odometry, RobotProperties, WheelControl])


def _speed(q: Any, h: float, p: tuple[float, float]) -> float:
    """Drive only when roughly facing the point; slow down near it."""
    if abs(angle_diff(bearing_to(q, p), h)) > 45.0:
        return 0.0
    return max(0.05, min(SPEED, 1.5 * distance(q, p)))


@controller(reads=[Odometry], writes=[HeadingControl])
def head_for(p: tuple[float, float]) -> Controller:
    """Steer towards ``p`` and drive (the heading robot's gotoPoint controller)."""
    aim = lift(lambda q: (bearing_to(q, p), TURN_RATE), Odometry.position)
    speed = lift(lambda q, h: _speed(q, h, p), Odometry.position, Odometry.heading)
    return HeadingControl.set_heading(aim) + HeadingControl.set_speed(speed)


@controller(reads=[Odometry, RobotProperties], writes=[WheelControl])
def drive_for(p: tuple[float, float]) -> Controller:
    """Wheel speeds towards ``p`` (the wheel-only robot's controller)."""
    return WheelControl.set_wheel_speeds(
        lift(steer_to, Odometry.position, Odometry.heading, p, RobotProperties.diameter))


def _arrived(p: tuple[float, float], tol: float) -> Any:
    return holds(lift(lambda q: distance(q, p) < tol, Odometry.position))


def goto_point(p: tuple[float, float], tol: float = TOLERANCE) -> Task:
    """FROB's ``gotoPoint``: for any robot with Odometry and HeadingControl."""
    p = (float(p[0]), float(p[1]))
    return mk_task(head_for(p), _arrived(p, tol), name=f"goto_point({p[0]:g}, {p[1]:g})")


def goto_point_wheels(p: tuple[float, float], tol: float = TOLERANCE) -> Task:
    """The same task for a robot that only has wheel-speed control."""
    p = (float(p[0]), float(p[1]))
    return mk_task(drive_for(p), _arrived(p, tol), name=f"goto_point_wheels({p[0]:g}, {p[1]:g})")


def goto_point_within(p: tuple[float, float], seconds: float, why: str,
                      tol: float = TOLERANCE) -> Task:
    """:func:`goto_point` with the author's bound on its time: ``contract=declared(...)``
    (the checker trusts it, and every run, in physics too, is held to it)."""
    p = (float(p[0]), float(p[1]))
    return mk_task(head_for(p), _arrived(p, tol), name=f"goto_point({p[0]:g}, {p[1]:g})",
                   contract=declared(0.0, seconds, why))


def goto_point_on(robot: Robot, p: tuple[float, float], tol: float = TOLERANCE) -> Task:
    """gotoPoint for ``robot``: the definition its capabilities allow."""
    if robot.has("HeadingControl"):
        return goto_point(p, tol)
    if robot.has("WheelControl"):
        return goto_point_wheels(p, tol)
    raise CapabilityError(f"robot {robot.name!r} has neither HeadingControl nor WheelControl",
                          None, "declare one of them to drive the robot")


# the same task on two robots, and the wheel version on a third
goto_pioneer = spec(goto_point(TARGET), name="goto_pioneer", robot=PIONEER,
                    properties=[deadline(30.0)])
goto_b21 = spec(goto_point(TARGET), name="goto_b21", robot=B21, properties=[deadline(30.0)])
goto_khepera = spec(goto_point_on(KHEPERA, TARGET), name="goto_khepera", robot=KHEPERA,
                    properties=[deadline(30.0)])

# The checker does not track where the robot starts, so it cannot bound goto_point's time
# (the deadlines above are UNKNOWN). Its author can: in this room (worlds/goto_point.toml,
# 4 m square) the physics robot reached the target within 8.5 s from every start of a 3 x 3
# grid with four headings each; 20 s is declared, and every run is held to it.
GOTO_BOUND = ("arrives within 20 s from anywhere in the 4 m room (at most 8.5 s measured "
              "in physics from a 3 x 3 grid of starts, four headings each)")
goto_declared = spec(goto_point_within(TARGET, 20.0, GOTO_BOUND), name="goto_declared",
                     robot=PIONEER, properties=[deadline(30.0)],
                     description="gotoPoint with a declared bound on its time")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('goto_pioneer', 'no effector conflict'): 'PROVEN',
    ('goto_pioneer', 'no deadlock'): 'PROVEN',
    ('goto_pioneer', 'no timelock'): 'PROVEN',
    ('goto_pioneer', 'deadline 30s'): 'UNKNOWN',
    ('goto_b21', 'no effector conflict'): 'PROVEN',
    ('goto_b21', 'no deadlock'): 'PROVEN',
    ('goto_b21', 'no timelock'): 'PROVEN',
    ('goto_b21', 'deadline 30s'): 'UNKNOWN',
    ('goto_khepera', 'no effector conflict'): 'PROVEN',
    ('goto_khepera', 'no deadlock'): 'PROVEN',
    ('goto_khepera', 'no timelock'): 'PROVEN',
    ('goto_khepera', 'deadline 30s'): 'UNKNOWN',
    ('goto_declared', 'no effector conflict'): 'PROVEN',
    ('goto_declared', 'no deadlock'): 'PROVEN',
    ('goto_declared', 'no timelock'): 'PROVEN',
    ('goto_declared', 'deadline 30s'): 'PROVEN',
}
