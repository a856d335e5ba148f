"""The differential-drive robot as a pymunk body.

The robot is a dynamic disc. It is never moved by setting its velocity (that
lets it tunnel through walls: the solver never sees the contact); instead a
kinematic *control body* carries the commanded velocity and two constraints pull
the robot after it, pymunk's "top-down friction" pattern:

* a :class:`pymunk.PivotJoint` with ``max_bias = 0`` matches the linear
  velocity (no positional correction) with at most ``max_force``;
* a :class:`pymunk.GearJoint` with ``max_bias = 0`` matches the angular
  velocity with at most ``max_torque``.

Contacts with walls are solved together with these joints, so a wall wins over
the drive and the robot slides along it instead of entering it.

Wheel commands (left, right) m/s are clamped to the top wheel speed and their
change to ``max_wheel_accel * dt`` per tick, as motor drivers do; the track width
is the robot's diameter (as :class:`frob_spec.kinematic.KinematicRobot`).
"""

from __future__ import annotations

import math

import pymunk

from runtime.world import RobotParams

__all__ = ["RobotBody", "ROBOT_CATEGORY", "OBJECT_CATEGORY", "STATIC_CATEGORY",
           "DRIVE_FORCE_FACTOR"]

# collision categories (bit masks) so sensors can leave out the robot itself
ROBOT_CATEGORY = 0b001
OBJECT_CATEGORY = 0b010
STATIC_CATEGORY = 0b100

# The drive's force limit as a multiple of mass * max_wheel_accel: big enough to
# follow every accel-limited command within a tick, small enough that pushing a
# wall does not squeeze the disc into it.
DRIVE_FORCE_FACTOR = 20.0


class RobotBody:
    """The robot's body, its control body and the two drive joints, added to ``space``.

    Parameters
    ----------
    space:
        The world's space.
    params:
        Build and start pose.
    dt:
        The tick length: the wheel acceleration limit is applied per tick.
    """

    def __init__(self, space: pymunk.Space, params: RobotParams, dt: float) -> None:
        self.params = params
        self.dt = dt
        self.radius = params.radius
        self.half_track = params.radius
        self.body = pymunk.Body(params.mass, pymunk.moment_for_circle(params.mass, 0.0,
                                                                       params.radius))
        self.body.position = (params.x, params.y)
        self.body.angle = math.radians(params.heading)
        self.shape = pymunk.Circle(self.body, params.radius)
        self.shape.friction = 0.0  # slide along walls rather than roll up them
        self.shape.elasticity = 0.0
        self.shape.filter = pymunk.ShapeFilter(categories=ROBOT_CATEGORY)
        self.control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        self.control.position = self.body.position
        self.control.angle = self.body.angle
        force = DRIVE_FORCE_FACTOR * params.mass * params.max_wheel_accel
        self.pivot = pymunk.PivotJoint(self.control, self.body, (0.0, 0.0), (0.0, 0.0))
        self.pivot.max_bias = 0.0
        self.pivot.max_force = force
        self.gear = pymunk.GearJoint(self.control, self.body, 0.0, 1.0)
        self.gear.max_bias = 0.0
        self.gear.max_force = force * params.radius
        space.add(self.body, self.shape, self.control, self.pivot, self.gear)
        self.left = 0.0  # wheel speeds after the limits, m/s
        self.right = 0.0
        self.stalled = False  # a scripted motor stall: the wheels are commanded but do not turn
        self._dv = params.max_wheel_accel * dt
        self._vmax = params.max_wheel_speed

    def command(self, left: float, right: float) -> None:
        """Set the wheel speeds for the next tick, within the speed and acceleration limits."""
        vmax, dv = self._vmax, self._dv
        left = max(-vmax, min(vmax, left))
        right = max(-vmax, min(vmax, right))
        self.left = max(self.left - dv, min(self.left + dv, left))
        self.right = max(self.right - dv, min(self.right + dv, right))

    def drive(self) -> None:
        """Point the control body's velocity along the robot's current heading (each substep)."""
        if self.stalled:
            self.control.velocity = (0.0, 0.0)
            self.control.angular_velocity = 0.0
            return
        v = (self.left + self.right) / 2.0
        a = self.body.angle
        self.control.velocity = (v * math.cos(a), v * math.sin(a))
        self.control.angular_velocity = (self.right - self.left) / (2.0 * self.half_track)

    @property
    def wheel_v(self) -> float:
        """The commanded forward speed after the limits, m/s."""
        return (self.left + self.right) / 2.0

    @property
    def wheel_w(self) -> float:
        """The commanded turn rate after the limits, rad/s."""
        return (self.right - self.left) / (2.0 * self.half_track)
