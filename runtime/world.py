"""Worlds: the declarative description of a room, its bodies and the robot in it.

A world file is TOML or JSON, validated by ``runtime/schemas/world-v1.schema.json``
(the shape of the data: keys, types) and then by semantic checks the schema cannot
express: finite numbers, positive sizes, unique names, static bodies that do not
overlap, the robot and the movable objects inside the room and clear of every
static body. Every failure is a :class:`WorldError` naming the file and the entry
(``obstacles[3]``, ``robot.radius``) and what to do about it.

Units: metres, degrees counter-clockwise from +x (as :mod:`frob_spec.kinematic`),
seconds, kilograms. The values are frozen dataclasses; :meth:`World.to_json` gives
back data that loads to an equal world (the trace header records it).

A minimal world::

    version = 1
    [room]
    min = [0.0, 0.0]
    max = [4.0, 3.0]
    [robot]
    x = 1.0
    y = 1.0
"""

from __future__ import annotations

import bisect
import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from typing import Any

import jsonschema

from frob_spec import limits
from frob_spec.errors import FrobError
from frob_spec.trace import load_json, load_toml

__all__ = [
    "WorldError",
    "Point",
    "Room",
    "Wall",
    "Box",
    "Circle",
    "Obstacle",
    "MovableObject",
    "Door",
    "Target",
    "Ball",
    "RobotParams",
    "World",
    "load_world",
    "world_from_data",
    "SCHEMA_PATH",
    "DEFAULT_SONAR_ANGLES",
]

SCHEMA_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "schemas",
                           "world-v1.schema.json")

Point = tuple[float, float]

DEFAULT_SONAR_ANGLES: tuple[float, ...] = tuple(float(a) for a in range(0, 360, 45))


class WorldError(FrobError, ValueError):
    """A world file is malformed; names the file and the offending entry.

    Parameters
    ----------
    path:
        The world file (or ``"<data>"`` for a dict).
    entry:
        The offending entry, as a path into the data (``obstacles[3]``, ``robot.x``);
        empty for the file as a whole.
    message:
        What is wrong with it.
    hint:
        What to do instead.
    """

    def __init__(self, path: str, entry: str, message: str, hint: str | None = None) -> None:
        self.path = path
        self.entry = entry
        where = f"{path}: {entry}: " if entry else f"{path}: "
        super().__init__(where + message, None, hint)


# --------------------------------------------------------------------------- values


@dataclass(frozen=True)
class Room:
    """The free floor ``[min, max]``, enclosed by walls of ``wall_thickness`` outside it."""

    min: Point
    max: Point
    wall_thickness: float = 0.1

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether a disc of radius ``margin`` at ``(x, y)`` lies inside the floor."""
        return (self.min[0] + margin <= x <= self.max[0] - margin
                and self.min[1] + margin <= y <= self.max[1] - margin)


@dataclass(frozen=True)
class Wall:
    """A straight wall from ``a`` to ``b`` (centre line), ``thickness`` wide."""

    name: str
    a: Point
    b: Point
    thickness: float = 0.05


@dataclass(frozen=True)
class Box:
    """A rectangular obstacle centred at ``(x, y)``, turned ``angle`` degrees."""

    name: str
    x: float
    y: float
    width: float
    height: float
    angle: float = 0.0


@dataclass(frozen=True)
class Circle:
    """A round obstacle (a pillar)."""

    name: str
    x: float
    y: float
    radius: float


Obstacle = Box | Circle


@dataclass(frozen=True)
class MovableObject:
    """A round object the robot can push and pick up; ``kind`` is free text (``"mail"``)."""

    name: str
    x: float
    y: float
    radius: float = 0.05
    mass: float = 0.2
    kind: str = "object"


@dataclass(frozen=True)
class Door:
    """A doorway from ``a`` to ``b``; a closed door is a wall of ``thickness``."""

    name: str
    a: Point
    b: Point
    open: bool = True
    thickness: float = 0.05

    @property
    def centre(self) -> Point:
        return ((self.a[0] + self.b[0]) / 2.0, (self.a[1] + self.b[1]) / 2.0)


@dataclass(frozen=True)
class Target:
    """A point the camera recognises (a landmark); not a body."""

    name: str
    x: float
    y: float


@dataclass(frozen=True)
class Ball:
    """The ball: at ``(x, y)``, or moving along ``path`` ((t, x, y) waypoints, linear between).

    It is scripted, not a body: the robot sees it but does not push it.

    >>> Ball(0.0, 0.0, path=((0.0, 0.0, 0.0), (2.0, 2.0, 0.0))).position_at(0.5)
    (0.5, 0.0)
    """

    x: float
    y: float
    radius: float = 0.11
    path: tuple[tuple[float, float, float], ...] = ()

    def position_at(self, t: float) -> Point:
        """Where the ball is at time ``t``: held before the first and after the last waypoint."""
        p = self.path
        if not p:
            return (self.x, self.y)
        if t <= p[0][0]:
            return (p[0][1], p[0][2])
        if t >= p[-1][0]:
            return (p[-1][1], p[-1][2])
        i = bisect.bisect_right([w[0] for w in p], t)
        (t0, x0, y0), (t1, x1, y1) = p[i - 1], p[i]
        f = (t - t0) / (t1 - t0)
        return (x0 + f * (x1 - x0), y0 + f * (y1 - y0))


@dataclass(frozen=True)
class RobotParams:
    """The robot's start pose and build. Defaults: the kinematic robot's 0.4 m diameter
    and 1 m/s top speed, eight sonars every 45 degrees, a 60-degree camera."""

    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0
    radius: float = 0.2
    mass: float = 5.0
    max_wheel_speed: float = 1.0  # m/s
    max_wheel_accel: float = 4.0  # m/s^2
    sonar_angles: tuple[float, ...] = DEFAULT_SONAR_ANGLES  # deg, robot frame
    sonar_range: float = 5.0
    sonar_noise: float = 0.0  # m, standard deviation
    odometry_drift: float = 0.0  # deg of heading error per metre travelled, standard deviation
    camera_fov: float = 60.0  # deg, full angle
    camera_range: float = 5.0
    gripper_reach: float = 0.1  # m beyond the rim
    battery: float = 1.0

    @property
    def diameter(self) -> float:
        return 2.0 * self.radius


@dataclass(frozen=True)
class World:
    """A validated world. ``points`` maps names (``home``, ``goal``, rooms) to coordinates."""

    room: Room
    robot: RobotParams = field(default_factory=RobotParams)
    walls: tuple[Wall, ...] = ()
    obstacles: tuple[Obstacle, ...] = ()
    objects: tuple[MovableObject, ...] = ()
    doors: tuple[Door, ...] = ()
    points: Mapping[str, Point] = field(default_factory=dict)
    targets: tuple[Target, ...] = ()
    ball: Ball | None = None
    name: str = ""
    description: str = ""
    source: str = field(default="<data>", compare=False)

    def point(self, name: str) -> Point:
        """The named point ``name``; a :class:`WorldError` listing the known ones if absent."""
        try:
            return self.points[name]
        except KeyError:
            known = ", ".join(self.points) or "none"
            raise WorldError(self.source, f"points.{name}", "no such named point",
                             f"add it under [points]; known: {known}") from None

    def to_json(self) -> dict[str, Any]:
        """The world as schema-valid data (every default spelled out)."""
        r = self.robot
        out: dict[str, Any] = {
            "version": 1,
            "name": self.name,
            "description": self.description,
            "room": {"min": list(self.room.min), "max": list(self.room.max),
                     "wall_thickness": self.room.wall_thickness},
            "robot": {"x": r.x, "y": r.y, "heading": r.heading, "radius": r.radius,
                      "mass": r.mass, "max_wheel_speed": r.max_wheel_speed,
                      "max_wheel_accel": r.max_wheel_accel,
                      "sonar_angles": list(r.sonar_angles), "sonar_range": r.sonar_range,
                      "sonar_noise": r.sonar_noise, "odometry_drift": r.odometry_drift,
                      "camera_fov": r.camera_fov, "camera_range": r.camera_range,
                      "gripper_reach": r.gripper_reach, "battery": r.battery},
            "walls": [{"name": w.name, "a": list(w.a), "b": list(w.b),
                       "thickness": w.thickness} for w in self.walls],
            "obstacles": [_obstacle_json(o) for o in self.obstacles],
            "objects": [{"name": o.name, "x": o.x, "y": o.y, "radius": o.radius,
                         "mass": o.mass, "kind": o.kind} for o in self.objects],
            "doors": [{"name": d.name, "a": list(d.a), "b": list(d.b), "open": d.open,
                       "thickness": d.thickness} for d in self.doors],
            "points": {k: list(v) for k, v in self.points.items()},
            "targets": [{"name": t.name, "x": t.x, "y": t.y} for t in self.targets],
        }
        if self.ball is not None:
            b = self.ball
            out["ball"] = {"x": b.x, "y": b.y, "radius": b.radius,
                           "path": [list(w) for w in b.path]}
        return out


def _obstacle_json(o: Obstacle) -> dict[str, Any]:
    if isinstance(o, Circle):
        return {"shape": "circle", "name": o.name, "x": o.x, "y": o.y, "radius": o.radius}
    return {"shape": "box", "name": o.name, "x": o.x, "y": o.y, "width": o.width,
            "height": o.height, "angle": o.angle}


# --------------------------------------------------------------------------- loading


@cache
def _validator() -> jsonschema.protocols.Validator:
    with open(SCHEMA_PATH, encoding="utf-8") as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)  # type: ignore[no-any-return]


def _entry(path: Sequence[Any]) -> str:
    """``["obstacles", 3, "x"]`` -> ``obstacles[3].x``."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def load_world(path: str | os.PathLike[str]) -> World:
    """Read and validate a world file (``.toml`` or ``.json``).

    Raises
    ------
    WorldError
        When the file cannot be read or parsed, or the world is invalid; names the
        file and the entry.
    """
    p = os.fspath(path)
    try:
        with open(p, "rb") as f:
            raw = f.read()
    except OSError as exc:
        raise WorldError(p, "", f"cannot read the world file: {exc.strerror}") from None
    try:
        if p.endswith(".json"):
            data = load_json(raw, non_finite=True)  # refused below, by entry
        else:
            data = load_toml(raw.decode("utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:  # tomllib/json errors are ValueErrors
        kind = "JSON" if p.endswith(".json") else "TOML"
        raise WorldError(p, "", f"not valid {kind}: {exc}",
                         "world files are TOML (.toml) or JSON (.json)") from None
    return world_from_data(data, p)


def world_from_data(data: Any, source: str = "<data>") -> World:
    """Validate parsed world data (as :func:`load_world` reads it) and build the :class:`World`."""
    if not isinstance(data, dict):
        raise WorldError(source, "", "a world is a table of keys (room, robot, obstacles, ...)")
    _check_counts(data, source)
    _check_finite(data, [], source)
    errors = sorted(_validator().iter_errors(data), key=lambda e: list(map(str, e.path)))
    if errors:
        err = _most_relevant(errors)
        raise WorldError(source, _entry(list(err.absolute_path)) or "(top level)",
                         _schema_message(err), f"see {SCHEMA_PATH}")
    world = _build(data, source)
    _check(world, source)
    return world


def _most_relevant(errors: list[jsonschema.ValidationError]) -> jsonschema.ValidationError:
    # an obstacle that matches no branch of oneOf: report against the branch its shape names
    for e in errors:
        if e.validator == "oneOf" and isinstance(e.instance, dict):
            branch = {"box": 0, "circle": 1}.get(str(e.instance.get("shape")))
            sub = [c for c in e.context or () if c.relative_schema_path
                   and c.relative_schema_path[0] == branch]
            if sub:
                return jsonschema.exceptions.best_match(sub) or e
    err = jsonschema.exceptions.best_match(errors)
    assert err is not None
    return err


def _schema_message(err: jsonschema.ValidationError) -> str:
    if err.validator == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed)) if isinstance(err.instance, dict) else []
        return f"unknown key(s) {', '.join(map(repr, extra))}; allowed: {', '.join(allowed)}"
    if err.validator == "oneOf":
        return (f"{err.message}: an obstacle is either a box (shape, x, y, width, height, "
                f"angle) or a circle (shape, x, y, radius), with an optional name")
    return str(err.message)


# the lists of a world file, and how many entries each may hold (frob_spec.limits)
_COUNTS: dict[str, tuple[int, str]] = {
    "walls": (limits.MAX_ITEMS, "MAX_ITEMS"), "obstacles": (limits.MAX_ITEMS, "MAX_ITEMS"),
    "objects": (limits.MAX_OBJECTS, "MAX_OBJECTS"), "doors": (limits.MAX_ITEMS, "MAX_ITEMS"),
    "points": (limits.MAX_ITEMS, "MAX_ITEMS"), "targets": (limits.MAX_ITEMS, "MAX_ITEMS"),
}


def _check_counts(data: Mapping[str, Any], source: str) -> None:
    """Refuse lists too long to run (before the schema, which would walk each entry)."""
    robot, ball = data.get("robot"), data.get("ball")
    lists: list[tuple[str, Any, int, str]] = [
        (key, data.get(key), n, name) for key, (n, name) in _COUNTS.items()]
    if isinstance(robot, dict):
        lists.append(("robot.sonar_angles", robot.get("sonar_angles"), limits.MAX_SONARS,
                      "MAX_SONARS"))
    if isinstance(ball, dict):
        lists.append(("ball.path", ball.get("path"), limits.MAX_ITEMS, "MAX_ITEMS"))
    for entry, items, n, name in lists:
        if isinstance(items, list | dict) and len(items) > n:
            raise WorldError(source, entry, f"{len(items)} entries; a world holds at most {n}",
                             f"the limit is frob_spec.limits.{name}")


def _within(source: str, entry: str, value: float, lo: float, hi: float, unit: str,
            name: str) -> None:
    """Refuse ``value`` outside ``[lo, hi]``; ``name`` is the limits' constants, ``LO / HI``
    (or one name for both), and the message names the one broken."""
    if not lo <= value <= hi:
        low, _, high = name.partition(" / ")
        raise WorldError(source, entry, f"{value:g} {unit} is outside the limits "
                                        f"[{lo:g}, {hi:g}] {unit}",
                         f"the limit is frob_spec.limits.{(high or low) if value > hi else low}")


def _coords(source: str, entry: str, *values: float) -> None:
    for v in values:
        _within(source, entry, v, -limits.MAX_COORD, limits.MAX_COORD, "m", "MAX_COORD")


def _size(source: str, entry: str, value: float) -> None:
    _within(source, entry, value, limits.MIN_SIZE, limits.MAX_COORD, "m", "MIN_SIZE / MAX_COORD")


def _mass(source: str, entry: str, value: float) -> None:
    _within(source, entry, value, limits.MIN_MASS, limits.MAX_MASS, "kg", "MIN_MASS / MAX_MASS")


def _angle(source: str, entry: str, value: float) -> None:
    _within(source, entry, value, -limits.MAX_DEGREES, limits.MAX_DEGREES, "deg", "MAX_DEGREES")


def _check_limits(world: World, source: str) -> None:
    """Every number within the bounds the physics can run with (:mod:`frob_spec.limits`):
    after the sign checks, so a negative size is still told as one."""
    room, r = world.room, world.robot
    _coords(source, "room.min", *room.min)
    _coords(source, "room.max", *room.max)
    _size(source, "room.wall_thickness", room.wall_thickness)
    _coords(source, "robot.x", r.x)
    _coords(source, "robot.y", r.y)
    _angle(source, "robot.heading", r.heading)
    _size(source, "robot.radius", r.radius)
    _mass(source, "robot.mass", r.mass)
    _within(source, "robot.max_wheel_speed", r.max_wheel_speed, 0.0, limits.MAX_WHEEL_SPEED,
            "m/s", "MAX_WHEEL_SPEED")
    _within(source, "robot.max_wheel_accel", r.max_wheel_accel, 0.0, limits.MAX_WHEEL_ACCEL,
            "m/s^2", "MAX_WHEEL_ACCEL")
    for i, a in enumerate(r.sonar_angles):
        _angle(source, f"robot.sonar_angles[{i}]", a)
    for key in ("sonar_range", "sonar_noise", "camera_range", "gripper_reach"):
        _within(source, f"robot.{key}", getattr(r, key), 0.0, limits.MAX_COORD, "m",
                "MAX_COORD")
    _within(source, "robot.odometry_drift", r.odometry_drift, 0.0, limits.MAX_DEGREES,
            "deg/m", "MAX_DEGREES")
    lines: list[tuple[str, Wall | Door]] = [
        *((f"walls[{i}]", w) for i, w in enumerate(world.walls)),
        *((f"doors[{i}]", d) for i, d in enumerate(world.doors))]
    for entry, line in lines:
        _coords(source, entry, *line.a, *line.b)
        _size(source, f"{entry}.thickness", line.thickness)
    for i, o in enumerate(world.obstacles):
        _coords(source, f"obstacles[{i}]", o.x, o.y)
        if isinstance(o, Circle):
            _size(source, f"obstacles[{i}].radius", o.radius)
        else:
            _size(source, f"obstacles[{i}].width", o.width)
            _size(source, f"obstacles[{i}].height", o.height)
            _angle(source, f"obstacles[{i}].angle", o.angle)
    for i, m in enumerate(world.objects):
        _coords(source, f"objects[{i}]", m.x, m.y)
        _size(source, f"objects[{i}].radius", m.radius)
        _mass(source, f"objects[{i}].mass", m.mass)
    for name, (x, y) in world.points.items():
        _coords(source, f"points.{name}", x, y)
    for i, target in enumerate(world.targets):
        _coords(source, f"targets[{i}]", target.x, target.y)
    if world.ball is not None:
        b = world.ball
        _coords(source, "ball", b.x, b.y)
        _size(source, "ball.radius", b.radius)
        for i, (t, x, y) in enumerate(b.path):
            _coords(source, f"ball.path[{i}]", x, y)
            _within(source, f"ball.path[{i}]", t, 0.0, limits.MAX_SCENARIO_SECONDS, "s",
                    "MAX_SCENARIO_SECONDS")


def _check_finite(v: Any, path: list[Any], source: str) -> None:
    if isinstance(v, float) and not math.isfinite(v):
        raise WorldError(source, _entry(path), f"{v!r} is not a finite number",
                         "give a finite number")
    if isinstance(v, dict):
        for k, x in v.items():
            _check_finite(x, [*path, k], source)
    elif isinstance(v, list):
        for i, x in enumerate(v):
            _check_finite(x, [*path, i], source)


def _pt(v: Sequence[float]) -> Point:
    return (float(v[0]), float(v[1]))


def _f(d: Mapping[str, Any], key: str, default: float) -> float:
    return float(d.get(key, default))


def _build(data: Mapping[str, Any], source: str) -> World:
    room_d = data["room"]
    room = Room(_pt(room_d["min"]), _pt(room_d["max"]), _f(room_d, "wall_thickness", 0.1))
    rd = data.get("robot", {})
    given: dict[str, Any] = {k: float(v) for k, v in rd.items() if k != "sonar_angles"}
    if "sonar_angles" in rd:
        given["sonar_angles"] = tuple(float(a) for a in rd["sonar_angles"])
    robot = RobotParams(**given)
    walls = tuple(Wall(w.get("name", f"wall{i}"), _pt(w["a"]), _pt(w["b"]),
                       _f(w, "thickness", 0.05)) for i, w in enumerate(data.get("walls", [])))
    obstacles: list[Obstacle] = []
    for i, o in enumerate(data.get("obstacles", [])):
        name = o.get("name", f"obstacle{i}")
        if o["shape"] == "circle":
            obstacles.append(Circle(name, float(o["x"]), float(o["y"]), float(o["radius"])))
        else:
            obstacles.append(Box(name, float(o["x"]), float(o["y"]), float(o["width"]),
                                 float(o["height"]), _f(o, "angle", 0.0)))
    objects = tuple(MovableObject(o["name"], float(o["x"]), float(o["y"]),
                                  _f(o, "radius", 0.05), _f(o, "mass", 0.2),
                                  str(o.get("kind", "object")))
                    for o in data.get("objects", []))
    doors = tuple(Door(d["name"], _pt(d["a"]), _pt(d["b"]), bool(d.get("open", True)),
                       _f(d, "thickness", 0.05)) for d in data.get("doors", []))
    points = {str(k): _pt(v) for k, v in data.get("points", {}).items()}
    targets = tuple(Target(t["name"], float(t["x"]), float(t["y"]))
                    for t in data.get("targets", []))
    ball = None
    if "ball" in data:
        b = data["ball"]
        path = tuple((float(w[0]), float(w[1]), float(w[2])) for w in b.get("path", []))
        ball = Ball(float(b["x"]), float(b["y"]), _f(b, "radius", 0.11), path)
    return World(room, robot, walls, tuple(obstacles), objects, doors, points, targets, ball,
                 str(data.get("name", "")), str(data.get("description", "")), source)


# --------------------------------------------------------------------------- semantic checks


def _positive(source: str, entry: str, value: float, what: str, allow_zero: bool = False) -> None:
    if value < 0 or (value == 0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise WorldError(source, entry, f"{what} must be {bound}, got {value:g}")


def _check(world: World, source: str) -> None:
    room, r = world.room, world.robot
    for axis, i in (("x", 0), ("y", 1)):
        if not room.max[i] > room.min[i]:
            raise WorldError(source, "room", f"room.max {axis} must exceed room.min {axis}, "
                                             f"got {room.min[i]:g} .. {room.max[i]:g}")
    _positive(source, "room.wall_thickness", room.wall_thickness, "the wall thickness")
    for key in ("radius", "mass", "max_wheel_speed", "max_wheel_accel", "sonar_range",
                "camera_fov", "camera_range"):
        _positive(source, f"robot.{key}", getattr(r, key), key.replace("_", " "))
    for key in ("sonar_noise", "odometry_drift", "gripper_reach", "battery"):
        _positive(source, f"robot.{key}", getattr(r, key), key.replace("_", " "), True)
    if r.camera_fov > 360.0:
        raise WorldError(source, "robot.camera_fov", f"a field of view is at most 360 deg, "
                                                     f"got {r.camera_fov:g}")
    if r.battery > 1.0:
        raise WorldError(source, "robot.battery",
                         f"the charge is a fraction 0..1, got {r.battery:g}")
    for i, w in enumerate(world.walls):
        _positive(source, f"walls[{i}].thickness", w.thickness, "a wall's thickness")
        if w.a == w.b:
            raise WorldError(source, f"walls[{i}]", "a wall needs two distinct end points")
    for i, d in enumerate(world.doors):
        _positive(source, f"doors[{i}].thickness", d.thickness, "a door's thickness")
        if d.a == d.b:
            raise WorldError(source, f"doors[{i}]", "a door needs two distinct end points")
    for i, o in enumerate(world.obstacles):
        if isinstance(o, Circle):
            _positive(source, f"obstacles[{i}].radius", o.radius, "an obstacle's radius")
        else:
            _positive(source, f"obstacles[{i}].width", o.width, "a box's width")
            _positive(source, f"obstacles[{i}].height", o.height, "a box's height")
    for i, m in enumerate(world.objects):
        _positive(source, f"objects[{i}].radius", m.radius, "an object's radius")
        _positive(source, f"objects[{i}].mass", m.mass, "an object's mass")
    if world.ball is not None:
        _positive(source, "ball.radius", world.ball.radius, "the ball's radius")
        last = -math.inf
        for i, (t, _, _) in enumerate(world.ball.path):
            if t < 0 or t <= last:
                raise WorldError(source, f"ball.path[{i}]",
                                 f"waypoint times must be >= 0 and strictly increasing, "
                                 f"got t={t:g} after {last:g}")
            last = t
    _check_limits(world, source)
    _check_names(world, source)
    _check_overlaps(world, source)


def _check_names(world: World, source: str) -> None:
    seen: dict[str, str] = {}
    groups: list[tuple[str, Sequence[Any]]] = [
        ("walls", world.walls), ("obstacles", world.obstacles), ("objects", world.objects),
        ("doors", world.doors), ("targets", world.targets)]
    for group, items in groups:
        for i, item in enumerate(items):
            entry = f"{group}[{i}]"
            if item.name in seen or item.name in ("robot", "ball") or item.name.startswith("room."):
                first = seen.get(item.name, "a reserved name")
                raise WorldError(source, entry, f"duplicate name {item.name!r} "
                                                f"(also {first})", "give every body its own name")
            seen[item.name] = entry


_SHRINK = 1e-7  # m: bodies that only touch do not overlap


def _shrunk(o: Obstacle) -> Obstacle:
    if isinstance(o, Circle):
        return replace(o, radius=o.radius - _SHRINK)
    return replace(o, width=o.width - 2 * _SHRINK, height=o.height - 2 * _SHRINK)


def _check_overlaps(world: World, source: str) -> None:
    # imported here: runtime.shapes imports this module's value types
    import pymunk

    from runtime.shapes import disc_penetration, enclosure, obstacle_shape, overlaps, segment_shape

    space = pymunk.Space()
    body = space.static_body
    entries: dict[pymunk.Shape, str] = {}
    for i, w in enumerate(world.walls):
        seg = segment_shape(w, body)
        space.add(seg)
        entries[seg] = f"walls[{i}]"
    for i, d in enumerate(world.doors):
        if not d.open:
            seg = segment_shape(d, body)
            space.add(seg)
            entries[seg] = f"doors[{i}]"
    for seg in enclosure(world.room, body):
        space.add(seg)
        entries[seg] = "the room's walls"
    # walls meet walls and doors at their ends: only obstacles are checked against them
    for i, o in enumerate(world.obstacles):
        entry = f"obstacles[{i}]"
        hits = overlaps(space, obstacle_shape(_shrunk(o), body))
        if hits:
            what = entries[hits[0]]
            if what == "the room's walls":
                raise WorldError(source, entry, f"{o.name!r} lies (partly) outside the room",
                                 "move it inside room.min .. room.max")
            raise WorldError(source, entry, f"{o.name!r} overlaps {what}",
                             "static bodies must not overlap; move or shrink one of them")
        s = obstacle_shape(o, body)
        space.add(s)
        entries[s] = entry
    r = world.robot
    if not world.room.contains(r.x, r.y, r.radius):
        raise WorldError(source, "robot", f"the robot (radius {r.radius:g} m) at "
                                          f"({r.x:g}, {r.y:g}) is not inside the room",
                         "place it inside room.min .. room.max, clear of the walls")
    depth = disc_penetration(space, r.x, r.y, r.radius - _SHRINK)
    if depth > 0:
        inside = space.point_query_nearest((r.x, r.y), r.radius, pymunk.ShapeFilter())
        assert inside is not None
        raise WorldError(source, "robot", f"the robot at ({r.x:g}, {r.y:g}) is inside "
                                          f"{entries[inside.shape]} by {depth:.3g} m",
                         "place it clear of every wall and obstacle")
    for i, m in enumerate(world.objects):
        entry = f"objects[{i}]"
        if not world.room.contains(m.x, m.y, m.radius):
            raise WorldError(source, entry, f"{m.name!r} is not inside the room",
                             "move it inside room.min .. room.max")
        depth = disc_penetration(space, m.x, m.y, m.radius - _SHRINK)
        if depth > 0:
            inside = space.point_query_nearest((m.x, m.y), m.radius, pymunk.ShapeFilter())
            assert inside is not None
            raise WorldError(source, entry, f"{m.name!r} is inside {entries[inside.shape]} "
                                            f"by {depth:.3g} m",
                             "place it clear of every wall and obstacle")
        if math.hypot(m.x - r.x, m.y - r.y) < m.radius + r.radius:
            raise WorldError(source, entry, f"{m.name!r} overlaps the robot's start",
                             "place it clear of the robot")
