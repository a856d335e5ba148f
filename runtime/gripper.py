"""The gripper: picks up the nearest movable object within reach, carries it, lets it go.

A held object leaves the physics (its body is taken out of the space) and rides
at the front of the robot, touching its rim; so it neither drags the robot nor
jams it against a wall. On release it is put back on the floor where it rides,
or, if that spot is inside a wall or obstacle, under the robot's centre, from
where the contact solver pushes it clear.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from runtime.body import RobotBody
from runtime.sensors import OCCLUSION_FILTER
from runtime.shapes import disc_penetration

__all__ = ["MovableBody", "Gripper", "GRASP_HALF_ANGLE"]

GRASP_HALF_ANGLE = 60.0  # deg: an object must be at most this far off ahead to be grasped


@dataclass
class MovableBody:
    """A movable object in the space: its body, shape, floor-friction joints, and whether
    it is in the space at all (held and removed objects are not)."""

    name: str
    radius: float
    body: pymunk.Body
    shape: pymunk.Circle
    joints: tuple[pymunk.Constraint, ...]
    present: bool = True


class Gripper:
    """Grasp / release for ``robot`` among ``objects`` (by name)."""

    def __init__(self, space: pymunk.Space, robot: RobotBody, objects: dict[str, MovableBody],
                 reach: float) -> None:
        self.space = space
        self.robot = robot
        self.objects = objects
        self.reach = reach
        self.held: MovableBody | None = None

    @property
    def holding(self) -> bool:
        return self.held is not None

    def _carry_point(self, obj: MovableBody) -> tuple[float, float]:
        b = self.robot.body
        d = self.robot.radius + obj.radius
        return (b.position.x + d * math.cos(b.angle), b.position.y + d * math.sin(b.angle))

    def grasp(self) -> bool:
        """Pick up the nearest present object within reach and ahead; whether one was taken."""
        if self.held is not None:
            return False
        b = self.robot.body
        x, y, heading = b.position.x, b.position.y, math.degrees(b.angle)
        best: tuple[float, str] | None = None
        for name in sorted(self.objects):  # sorted: ties go the same way in every run
            obj = self.objects[name]
            if not obj.present:
                continue
            ox, oy = obj.body.position
            gap = math.hypot(ox - x, oy - y) - self.robot.radius - obj.radius
            bearing = (math.degrees(math.atan2(oy - y, ox - x)) - heading + 180.0) % 360.0 - 180.0
            if (gap <= self.reach and abs(bearing) <= GRASP_HALF_ANGLE
                    and (best is None or gap < best[0])):
                best = (gap, name)
        if best is None:
            return False
        obj = self.objects[best[1]]
        self.space.remove(obj.body, obj.shape, *obj.joints)
        obj.present = False
        self.held = obj
        self.follow()
        return True

    def follow(self) -> None:
        """Move the held object to the front of the robot (after each physics step)."""
        if self.held is not None:
            self.held.body.position = self._carry_point(self.held)

    def release(self) -> str | None:
        """Put the held object down; its name, or ``None`` if nothing was held."""
        obj = self.held
        if obj is None:
            return None
        px, py = self._carry_point(obj)
        if disc_penetration(self.space, px, py, obj.radius, OCCLUSION_FILTER) > 0.0:
            px, py = self.robot.body.position
        obj.body.position = (px, py)
        obj.body.velocity = (0.0, 0.0)
        self.space.add(obj.body, obj.shape, *obj.joints)
        obj.present = True
        self.held = None
        return obj.name

    def drop_lost(self) -> None:
        """The held object is gone (removed by the scenario): the gripper is empty."""
        self.held = None
