"""A plant with the PhysicsPlant interface around frob_spec's kinematic robot (no physics).

The executor's tests use it where what they check does not depend on physics: the
loop, the recording, the endings, the scenario plumbing.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import SimpleNamespace
from typing import Any

from frob_spec.kinematic import KinematicRobot
from runtime.world import World

__all__ = ["KinematicPlant"]


class KinematicPlant:
    """The kinematic unicycle at the world's robot pose; ``acts`` logs ``act`` calls."""

    def __init__(self, world: World, *, dt: float = 0.01, seed: int = 0) -> None:
        r = world.robot
        self.world, self.dt, self.time, self.seed = world, dt, 0.0, seed
        self.robot = KinematicRobot(r.x, r.y, r.heading, dt=dt, diameter=r.diameter,
                                    max_speed=r.max_wheel_speed)
        self.acts: list[tuple[float, str, dict[str, Any]]] = []
        self.outputs: dict[str, Any] = {}
        self.outputs_log: list[tuple[float, str, Any]] = []

    def inputs(self) -> dict[str, Any]:
        return {**self.robot.inputs(), "sonars": (5.0,) * 8}

    def apply(self, outputs: Mapping[str, Any]) -> None:
        self.outputs = dict(outputs)

    def advance(self) -> None:
        self.robot(SimpleNamespace(outputs=self.outputs))  # type: ignore[arg-type]
        self.time += self.dt

    def act(self, action: str, **args: Any) -> None:
        self.acts.append((self.time, action, args))

    def snapshot(self) -> dict[str, Any]:
        r = self.robot
        return {"pose": [r.x, r.y, r.heading], "v": r.v, "w": 0.0, "sonar_hits": [],
                "held": None, "ball": None, "objects": {}, "penetration": 0.0}

    def fault(self) -> str | None:
        r = self.robot
        if not all(math.isfinite(v) for v in (r.x, r.y, r.heading)):
            return "NaN in the robot state"
        if not self.world.room.contains(r.x, r.y):
            return "robot left the world"
        return None
