"""The physics plant: a pymunk world with the differential-drive robot, tick by tick.

One tick, as the executor runs it: ``inputs()`` (the sensor readings now) ->
the evaluator's step -> ``apply(step.outputs)`` (the commands, held until the
next ``apply``) -> ``advance()`` (physics for ``dt``). Events (``stuck``,
``bumped``, ``lost_object``, ``lost_target``, ``camera_problem``) are in
``inputs()`` only on the tick they occur.

Commands, as :class:`frob_spec.kinematic.KinematicRobot` reads them: ``wheels``
(left, right) m/s; ``heading`` (target deg, rate deg/s) overrides the turn and
``speed`` (m/s) the forward speed; a motion effector absent from the outputs
means stop. ``gripper`` ``"grasp"`` / ``"release"``; ``camera`` on/off (on at
the start); ``buzzer`` and ``speaker`` are recorded in :attr:`PhysicsPlant.outputs_log`
(with gripper and camera), each when its value changes.

Deterministic: the space is built in the world file's order and every random
draw comes from generators seeded from ``seed``, so the same world, seed and
commands give bit-identical snapshots.
"""

from __future__ import annotations

import math
import os
import random
from collections.abc import Mapping
from typing import Any

import pymunk

from frob_spec.errors import FrobError
from frob_spec.primitives import angle_diff
from runtime.body import OBJECT_CATEGORY, STATIC_CATEGORY, RobotBody
from runtime.controllers import heading_loop, mix, speed_loop
from runtime.gripper import Gripper, MovableBody
from runtime.sensors import (
    OCCLUSION_FILTER,
    Bumpers,
    Camera,
    Odometry,
    RayCaster,
    SonarRing,
    StuckDetector,
)
from runtime.shapes import enclosure, obstacle_shape, segment_shape
from runtime.world import World, load_world

__all__ = ["PhysicsPlant", "PlantActionError", "MAX_SUBSTEP_TRAVEL", "COLLISION_SLOP"]

MAX_SUBSTEP_TRAVEL = 0.005  # m: substeps are chosen so the robot moves at most this per step
COLLISION_SLOP = 0.0005  # m: overlap pymunk tolerates before pushing apart (default 0.1 is 10 cm)
_FLOOR_FRICTION = 0.5  # movable objects' friction coefficient with the floor
_G = 9.81
_BATTERY_IDLE = 1e-5  # charge per second
_BATTERY_DRIVE = 1e-4  # charge per second per m/s of wheel speed


class PlantActionError(FrobError, ValueError):
    """A scripted world change names something the world does not have."""


class PhysicsPlant:
    """A world in pymunk with the robot in it.

    Parameters
    ----------
    world:
        The validated world (:func:`runtime.world.load_world`).
    dt:
        The tick, seconds.
    seed:
        Seeds the sonar noise and the odometry drift.
    """

    def __init__(self, world: World, *, dt: float = 0.01, seed: int = 0) -> None:
        if not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"dt must be a positive number of seconds, got {dt!r}")
        self.world = world
        self.dt = dt
        self.seed = seed
        self.time = 0.0
        self.tick = 0
        p = world.robot
        self.params = p
        space = pymunk.Space()
        space.collision_slop = COLLISION_SLOP
        self.space = space
        self.substeps = max(1, math.ceil(p.max_wheel_speed * dt / MAX_SUBSTEP_TRAVEL))
        self._sub_dt = dt / self.substeps
        static = space.static_body
        static_filter = pymunk.ShapeFilter(categories=STATIC_CATEGORY)
        statics: list[pymunk.Shape] = [*enclosure(world.room, static)]
        statics += [segment_shape(w, static) for w in world.walls]
        statics += [obstacle_shape(o, static) for o in world.obstacles]
        self._obstacle_names = frozenset(o.name for o in world.obstacles)
        self._doors: dict[str, pymunk.Segment] = {}
        self._door_open: dict[str, bool] = {}
        for d in world.doors:
            self._doors[d.name] = segment_shape(d, static)
            self._door_open[d.name] = d.open
            if not d.open:
                statics.append(self._doors[d.name])
        for shape in (*statics, *self._doors.values()):
            shape.filter = static_filter
            shape.friction = 0.0
            shape.elasticity = 0.0
        space.add(*statics)
        self.objects: dict[str, MovableBody] = {}
        for o in world.objects:
            body = pymunk.Body(o.mass, pymunk.moment_for_circle(o.mass, 0.0, o.radius))
            body.position = (o.x, o.y)
            shape = pymunk.Circle(body, o.radius)
            shape.filter = pymunk.ShapeFilter(categories=OBJECT_CATEGORY)
            shape.friction = 0.0
            # top-down floor friction: velocity-only joints to the static body
            pivot = pymunk.PivotJoint(static, body, (0.0, 0.0), (0.0, 0.0))
            pivot.max_bias = 0.0
            pivot.max_force = _FLOOR_FRICTION * o.mass * _G
            gear = pymunk.GearJoint(static, body, 0.0, 1.0)
            gear.max_bias = 0.0
            gear.max_force = _FLOOR_FRICTION * o.mass * _G * o.radius
            space.add(body, shape, pivot, gear)
            self.objects[o.name] = MovableBody(o.name, o.radius, body, shape, (pivot, gear))
        self.targets: dict[str, tuple[float, float] | None] = {t.name: (t.x, t.y)
                                                               for t in world.targets}
        self.robot = RobotBody(space, p, dt)
        self.bumpers = Bumpers(space, self.robot)
        self.sonars = SonarRing(space, self.robot, p, random.Random(f"{seed}:sonar"))
        self.odometry = Odometry(p, random.Random(f"{seed}:odometry"))
        self.stuck = StuckDetector(dt, p.radius)
        self.camera = Camera(space, p)
        self.gripper = Gripper(space, self.robot, self.objects, p.gripper_reach)
        self.heading_loop = heading_loop(p, dt)
        self.speed_loop = speed_loop(p)
        self.battery = p.battery
        self.outputs_log: list[tuple[float, str, Any]] = []
        self._last_logged: dict[str, Any] = {}
        self._wheels: tuple[float, float] | None = None
        self._heading: tuple[float, float] | None = None
        self._speed: float | None = None
        self._events: dict[str, Any] = {}
        self._saw_target = False
        self._fault: str | None = None
        self._probe = RayCaster(space, OCCLUSION_FILTER)
        self.penetration = 0.0
        self.max_penetration = 0.0
        self._inputs: dict[str, Any] | None = None
        self.sonars.read()

    @classmethod
    def from_file(cls, path: str | os.PathLike[str], *, dt: float = 0.01,
                  seed: int = 0) -> PhysicsPlant:
        """A plant for the world file at ``path`` (a :class:`~runtime.world.WorldError` if bad)."""
        return cls(load_world(path), dt=dt, seed=seed)

    # ------------------------------------------------------------------ sensing

    def inputs(self) -> dict[str, Any]:
        """Sensor readings now, keyed by the frob_spec sensor names (see the module docstring)."""
        if self._inputs is not None:
            return self._inputs
        od = self.odometry
        b = self.robot.body
        x, y = b.position
        heading = math.degrees(b.angle)
        cam = self.camera
        objects = cam.see(x, y, heading, (o.body.position for o in self.objects.values()
                                          if o.present))
        targets = cam.see(x, y, heading, (t for t in self.targets.values() if t is not None))
        ball = None
        if self.world.ball is not None:
            ball = cam.see_one(x, y, heading, self.world.ball.position_at(self.time))
        door = cam.door_offset(x, y, heading, [d.centre for d in self.world.doors
                                               if self._door_open[d.name]])
        out: dict[str, Any] = {
            "position": (od.x, od.y), "heading": od.heading, "diameter": self.params.diameter,
            "sonars": self.sonars.ranges, "front": self.sonars.front,
            "objects": objects, "targets": targets, "ball": ball, "door": door,
            "holding": self.gripper.holding, "battery": self.battery,
        }
        if cam.working:
            if targets:
                self._saw_target = True
            elif self._saw_target:
                self._saw_target = False
                self._events["lost_target"] = True
        out.update(self._events)
        self._inputs = out
        return out

    # ------------------------------------------------------------------ acting

    def apply(self, outputs: Mapping[str, Any]) -> None:
        """Take the effector commands of one evaluator step; held until the next call."""
        w = outputs.get("wheels")
        self._wheels = None if w is None else (float(w[0]), float(w[1]))
        h = outputs.get("heading")
        self._heading = None if h is None else (float(h[0]), float(h[1]))
        s = outputs.get("speed")
        self._speed = None if s is None else float(s)
        g = outputs.get("gripper")
        if g == "grasp":
            self.gripper.grasp()
        elif g == "release":
            self.gripper.release()
        c = outputs.get("camera")
        if c is not None:
            self.camera.on = bool(c)
        for key in ("gripper", "camera", "buzzer", "speaker"):
            v = outputs.get(key)
            if v != self._last_logged.get(key):
                if v is not None:
                    self.outputs_log.append((self.time, key, v))
                self._last_logged[key] = v

    def _wheel_command(self) -> tuple[float, float]:
        r = self.robot.half_track
        if self._heading is None and self._speed is None:
            return self._wheels if self._wheels is not None else (0.0, 0.0)
        v = w = 0.0
        if self._wheels is not None:
            left, right = self._wheels
            v, w = (left + right) / 2.0, (right - left) / (2.0 * r)
        if self._heading is not None:
            target, rate = self._heading
            err = angle_diff(target, self.odometry.heading)
            w = math.radians(self.heading_loop.turn_rate(err, rate))
        if self._speed is not None:
            v = self._speed
        return mix(v, w, r, self.params.max_wheel_speed)

    def advance(self) -> None:
        """Step the physics by ``dt`` (in substeps) and update the sensors."""
        self._events = {}
        self._inputs = None
        robot = self.robot
        b = robot.body
        x0, y0, a0 = b.position.x, b.position.y, b.angle
        left, right = self._wheel_command()
        robot.command(left, right)
        commanded = (abs(robot.wheel_v) + abs(robot.wheel_w) * robot.radius) * self.dt
        step, sub_dt = self.space.step, self._sub_dt
        for _ in range(self.substeps):
            robot.drive()
            step(sub_dt)
        self.gripper.follow()
        self.tick += 1
        self.time = self.tick * self.dt
        x, y, a = b.position.x, b.position.y, b.angle
        if not all(map(math.isfinite, (x, y, a, b.velocity.x, b.velocity.y))):
            self._fault = "NaN in the robot state"
            return
        self.odometry.update(x, y, a)
        actual = math.hypot(x - x0, y - y0) + abs(a - a0) * robot.radius
        if self.stuck.update(commanded, actual):
            self._events["stuck"] = True
        bearing = self.bumpers.take()
        if bearing is not None:
            self._events["bumped"] = bearing
        self.battery = max(0.0, self.battery - self.dt * (
            _BATTERY_IDLE + _BATTERY_DRIVE * (abs(robot.left) + abs(robot.right))))
        self.penetration = self._probe.depth(x, y, robot.radius)
        self.max_penetration = max(self.max_penetration, self.penetration)
        if not self.world.room.contains(x, y, 0.0):
            self._fault = "robot left the world"
        self.sonars.read()

    def act(self, action: str, **args: Any) -> None:
        """Scripted world changes: ``open_door`` / ``close_door`` (name), ``remove`` (name),
        ``place`` (name, x, y), ``camera_fail`` (on), ``stick`` (on)."""
        self._inputs = None
        if action in ("open_door", "close_door"):
            name = args["name"]
            if name not in self._doors:
                raise PlantActionError(f"{action}: no door {name!r} in the world")
            want_open = action == "open_door"
            if self._door_open[name] != want_open:
                shape = self._doors[name]
                if want_open:
                    self.space.remove(shape)
                else:
                    self.space.add(shape)
                self._door_open[name] = want_open
        elif action == "remove":
            name = args["name"]
            if name in self.objects:
                obj = self.objects[name]
                if self.gripper.held is obj:
                    self.gripper.drop_lost()
                    self._events["lost_object"] = True
                elif obj.present:
                    self.space.remove(obj.body, obj.shape, *obj.joints)
                obj.present = False
            elif name in self.targets:
                self.targets[name] = None
            else:
                raise PlantActionError(f"remove: no object or target {name!r} in the world")
        elif action == "place":
            name, px, py = args["name"], float(args["x"]), float(args["y"])
            if name in self.objects:
                obj = self.objects[name]
                if self.gripper.held is obj:
                    self.gripper.drop_lost()
                    self._events["lost_object"] = True
                obj.body.position = (px, py)
                obj.body.velocity = (0.0, 0.0)
                if not obj.present:
                    self.space.add(obj.body, obj.shape, *obj.joints)
                    obj.present = True
                self.space.reindex_shapes_for_body(obj.body)
            elif name in self.targets:
                self.targets[name] = (px, py)
            else:
                raise PlantActionError(f"place: no object or target {name!r} in the world")
        elif action == "camera_fail":
            on = bool(args["on"])
            if on and not self.camera.failed:
                self._events["camera_problem"] = True
            self.camera.failed = on
        elif action == "stick":
            self.robot.stalled = bool(args["on"])
        else:
            raise PlantActionError(f"unknown world action {action!r}",
                                   hint="open_door, close_door, remove, place, camera_fail, "
                                        "stick")
        self.sonars.read()  # the world changed: the next inputs see it

    # ------------------------------------------------------------------ observing

    def snapshot(self) -> dict[str, Any]:
        """JSON-able physical state for the trace (true pose, not odometry)."""
        b = self.robot.body
        a = b.angle
        v = b.velocity.x * math.cos(a) + b.velocity.y * math.sin(a)
        ball = None
        if self.world.ball is not None:
            ball = list(self.world.ball.position_at(self.time))
        held = self.gripper.held
        return {
            "pose": [b.position.x, b.position.y, math.degrees(a) % 360.0],
            "v": v, "w": math.degrees(b.angular_velocity),
            "sonar_hits": [list(h) for h in self.sonars.hits],
            "held": None if held is None else held.name,
            "ball": ball,
            "objects": {n: [o.body.position.x, o.body.position.y]
                        for n, o in self.objects.items() if o.present or o is held},
            "penetration": self.penetration,
        }

    def fault(self) -> str | None:
        """What went physically wrong (``'NaN in the robot state'``, ``'robot left the
        world'``), or ``None``."""
        return self._fault
