"""Differential-drive helpers shared by the wheel-driven examples (not a spec file).

The pure functions compute wheel speeds from plain values, so tests can
compute the very command a controller should give; the controller builders
lift them over the robot's sensors. Units: metres, degrees, seconds.
"""

from __future__ import annotations

import math
from typing import Any

from frob_spec import (
    Behavior,
    Controller,
    Odometry,
    RobotProperties,
    WheelControl,
    lift,
)
from frob_spec.primitives import angle_diff, bearing_to, distance

__all__ = [
    "CRUISE",
    "TURN_GAIN",
    "MAX_TURN",
    "ARRIVED",
    "wheel_speeds",
    "steer_to",
    "push_wheels",
    "travel_to",
    "push_robot",
]

CRUISE = 0.4  # m/s
TURN_GAIN = 4.0  # deg/s of turn per degree of heading error
MAX_TURN = 180.0  # deg/s
ARRIVED = 0.03  # m: closer than this, travel_to stops


def wheel_speeds(v: float, w: float, diameter: float) -> tuple[float, float]:
    """(left, right) wheel speeds for forward speed ``v`` m/s and turn rate ``w`` deg/s."""
    half = math.radians(w) * diameter / 2.0
    return (v - half, v + half)


def _clamp(x: float, lo: float, hi: float) -> float:
    return max(lo, min(hi, x))


def steer_to(position: Any, heading: float, target: Any, diameter: float,
             speed: float = CRUISE) -> tuple[float, float]:
    """Wheel speeds that drive towards ``target``: turn towards it, slow down near it,
    and drive only while roughly facing it."""
    if target is None:
        return (0.0, 0.0)
    d = distance(position, target)
    if d < ARRIVED:
        return (0.0, 0.0)
    err = angle_diff(bearing_to(position, target), heading)
    w = _clamp(TURN_GAIN * err, -MAX_TURN, MAX_TURN)
    v = min(speed, 1.5 * d) * max(0.0, math.cos(math.radians(err)))
    return wheel_speeds(v, w, diameter)


def push_wheels(vec: Any, heading: float, diameter: float,
                gain: float = 1.0) -> tuple[float, float]:
    """Wheel speeds that move the robot along the world vector ``vec`` (FROB's
    ``pushRobot``): forwards or backwards, whichever needs less turning, at a speed
    proportional to the vector's length."""
    mag = math.hypot(vec[0], vec[1])
    if mag < 1e-9:
        return (0.0, 0.0)
    a = angle_diff(math.degrees(math.atan2(vec[1], vec[0])), heading)
    # steer the nearer end of the robot (front or back) onto the push direction
    err = a if abs(a) <= 90.0 else angle_diff(a, 180.0)
    w = _clamp(TURN_GAIN * err * min(1.0, gain * mag), -MAX_TURN, MAX_TURN)
    v = _clamp(gain * mag, 0.0, CRUISE) * math.cos(math.radians(a))
    return wheel_speeds(v, w, diameter)


# Not @controller-decorated: the target or vector may itself read other sensors
# (Vision.ball in the goalkeeper), which a fixed declaration here could not name.
def travel_to(target: Any) -> Controller:
    """FROB's ``travelTo``: drive to ``target`` (a point, or a behavior of points)."""
    c = WheelControl.set_wheel_speeds(
        lift(steer_to, Odometry.position, Odometry.heading, target, RobotProperties.diameter))
    c.name = "travel_to"
    return c


def push_robot(vec: Behavior) -> Controller:
    """FROB's ``pushRobot``: move along the behavior of world vectors ``vec``."""
    c = WheelControl.set_wheel_speeds(
        lift(push_wheels, vec, Odometry.heading, RobotProperties.diameter))
    c.name = "push_robot"
    return c
