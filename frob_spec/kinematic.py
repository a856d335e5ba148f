"""A kinematic unicycle robot that closes the loop for scripted runs.

Not physics (that is :mod:`runtime`): an exact, deterministic integration of
the commanded motion, so examples and tests can run specs that turn and drive
without a simulator. It reads the evaluator's effector commands and produces
the next tick's sensor inputs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from frob_spec.evaluator import Step
from frob_spec.primitives import angle_diff

__all__ = ["KinematicRobot"]


class KinematicRobot:
    """A unicycle at ``(x, y)`` facing ``heading`` degrees.

    Commands: ``wheels`` (left, right) m/s; ``heading`` (target deg, rate deg/s);
    ``speed`` m/s. Inputs produced: ``position``, ``heading``, ``diameter``,
    ``objects`` and ``front`` (the nearest of ``objects`` within 15 degrees of
    straight ahead, or 10 m), and the ``gripper`` state as ``holding``.
    """

    def __init__(self, x: float = 0.0, y: float = 0.0, heading: float = 0.0, dt: float = 0.01,
                 diameter: float = 0.4, max_speed: float = 1.0,
                 objects: Sequence[tuple[float, float]] = ()) -> None:
        self.x, self.y, self.heading = float(x), float(y), float(heading) % 360.0
        self.dt = dt
        self.diameter = diameter
        self.max_speed = max_speed
        self.objects = list(objects)
        self.v = 0.0
        self.holding = False
        self.log: list[tuple[str, Any]] = []

    def inputs(self) -> dict[str, Any]:
        seen = []
        for ox, oy in self.objects:
            d = math.hypot(ox - self.x, oy - self.y)
            b = angle_diff(math.degrees(math.atan2(oy - self.y, ox - self.x)), self.heading)
            seen.append((d, b))
        ahead = [d for d, b in seen if abs(b) <= 15.0]
        return {"position": (self.x, self.y), "heading": self.heading,
                "diameter": self.diameter, "objects": tuple(seen),
                "front": min(ahead, default=10.0), "holding": self.holding}

    def __call__(self, step: Step) -> dict[str, Any]:
        out, dt = step.outputs, self.dt
        v, w = 0.0, 0.0
        if "wheels" in out and out["wheels"] is not None:
            left, right = out["wheels"]
            v = (left + right) / 2.0
            w = math.degrees((right - left) / self.diameter)
        if "heading" in out and out["heading"] is not None:
            target, rate = out["heading"]
            err = angle_diff(target, self.heading)
            w = max(-rate, min(rate, err / dt))
        if "speed" in out and out["speed"] is not None:
            v = float(out["speed"])
        v = max(-self.max_speed, min(self.max_speed, v))
        self.heading = (self.heading + w * dt) % 360.0
        h = math.radians(self.heading)
        self.x += v * math.cos(h) * dt
        self.y += v * math.sin(h) * dt
        self.v = v
        for key in ("gripper", "speaker", "buzzer", "camera"):
            if key in out and out[key] is not None:
                self.log.append((key, out[key]))
                if key == "gripper":
                    self.holding = out[key] == "grasp"
        return self.inputs()
