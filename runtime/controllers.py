"""The robot's low-level loops: what the ``heading`` and ``speed`` effectors mean in physics.

``HeadingControl.set_heading((target, rate))`` is a heading loop run by the plant
every tick; ``HeadingControl.set_speed(v)`` a forward speed. Both end as wheel
speeds (:func:`mix`), which the body then limits in speed and acceleration.

The heading loop is a P-loop on the heading error ``e`` (deg), its command
clamped three ways::

    w = sign(e) * min(rate, k |e|, sqrt(2 * brake * |e|))

* ``k`` is designed with python-control: the discrete-time pole of the sampled
  loop (an integrator, ``heading += w dt``) is placed at ``z = 0`` (deadbeat), so
  ``k = 1 / dt``, the gain of :mod:`frob_spec.kinematic` and of the checker's
  ``turn_to`` contract;
* ``rate`` is the commanded turn-rate limit;
* ``brake`` is half the robot's angular acceleration (deg/s^2): the square root
  is the fastest approach that can still stop at the target, and the factor two
  leaves the motors the headroom to follow it (and the ``k |e|`` part below it).

The linear part is the first-order closed loop ``k / (s + k)``
(:meth:`HeadingLoop.closed_loop`); the saturations are :attr:`HeadingLoop.limits`.
The checker's contracts (``checker.contracts``) bound these loops with the
plant's acceleration limits (``turn_accel``, ``accel``), as :func:`contract_limits`
gives them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from runtime.world import RobotParams

if TYPE_CHECKING:
    import control


def _control() -> Any:
    """python-control, imported where a loop is designed: importing it (with scipy.signal
    and matplotlib) takes seconds that a command designing none should not pay."""
    import control as ct

    return ct

__all__ = ["HeadingLoop", "SpeedLoop", "design_heading_gain", "heading_loop", "speed_loop",
           "mix", "contract_limits"]


def design_heading_gain(dt: float) -> float:
    """The deadbeat P gain (1/s) of the sampled heading loop, by pole placement.

    >>> round(design_heading_gain(0.01), 6)
    100.0
    """
    ct = _control()
    plant = ct.c2d(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]]), dt)  # heading' = w
    gain = ct.place(plant.A, plant.B, [0.0])
    return float(np.asarray(gain)[0, 0])


@dataclass(frozen=True)
class HeadingLoop:
    """The heading loop: gain ``k`` (1/s), braking deceleration ``brake`` (deg/s^2)."""

    k: float
    brake: float
    dt: float

    def turn_rate(self, error: float, rate: float) -> float:
        """The commanded turn rate (deg/s) for heading ``error`` (deg) under limit ``rate``."""
        e = abs(error)
        w = min(rate, self.k * e, math.sqrt(2.0 * self.brake * e))
        return w if error >= 0 else -w

    def closed_loop(self) -> control.TransferFunction:
        """The unsaturated loop, heading over target: ``k / (s + k)``."""
        ct = _control()
        return ct.feedback(ct.tf([self.k], [1.0, 0.0]), 1)

    def sampled_loop(self) -> control.TransferFunction:
        """The loop as the plant runs it, sampled at ``dt`` (forward Euler of the integrator)."""
        ct = _control()
        return ct.feedback(ct.tf([self.k * self.dt], [1.0, -1.0], self.dt), 1)

    @property
    def limits(self) -> dict[str, float]:
        """The saturations: the braking deceleration (the rate limit comes with each command)."""
        return {"brake_deg_s2": self.brake}


@dataclass(frozen=True)
class SpeedLoop:
    """The forward speed channel: the command is the wheels' mean speed, slewed at ``accel``.

    The drive joint tracks it (see :mod:`runtime.body`), so its linear model is
    unity gain; what limits it is the slew rate and the top speed.
    """

    accel: float
    max_speed: float

    def closed_loop(self) -> control.StateSpace:
        """Unity gain: the speed reached is the speed commanded (within the limits)."""
        return _control().ss([], [], [], [[1.0]])

    @property
    def limits(self) -> dict[str, float]:
        return {"accel_m_s2": self.accel, "max_speed_m_s": self.max_speed}


def heading_loop(params: RobotParams, dt: float) -> HeadingLoop:
    """The heading loop for a robot: deadbeat gain, braking at half its angular acceleration."""
    return HeadingLoop(design_heading_gain(dt), contract_limits(params)[1] / 2.0, dt)


def speed_loop(params: RobotParams) -> SpeedLoop:
    """The speed channel of a robot."""
    return SpeedLoop(params.max_wheel_accel, params.max_wheel_speed)


def contract_limits(params: RobotParams) -> tuple[float, float]:
    """The plant's (linear m/s^2, angular deg/s^2) acceleration limits, for the contracts.

    Both wheels speeding up together give the linear limit; opposite wheels the
    angular one (track width = diameter).
    """
    return params.max_wheel_accel, math.degrees(params.max_wheel_accel / params.radius)


def mix(v: float, w: float, half_track: float, max_wheel: float) -> tuple[float, float]:
    """(left, right) wheel speeds for forward ``v`` m/s and turn ``w`` rad/s.

    When a wheel would exceed ``max_wheel`` the forward speed gives way, so the
    turn is kept (a heading loop that cannot turn would never converge).

    >>> mix(0.5, 1.0, 0.2, 1.0)
    (0.3, 0.7)
    >>> mix(1.0, 1.0, 0.25, 1.0)
    (0.5, 1.0)
    """
    turn = max(-max_wheel, min(max_wheel, w * half_track))
    room = max_wheel - abs(turn)
    v = max(-room, min(room, v))
    return (v - turn, v + turn)
