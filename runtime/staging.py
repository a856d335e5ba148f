"""Staging a counterexample: the world and scenario that replay it in physics.

The witness's environment events become scripted events at their ticks. A reading the
world can produce (a sonar range, something in the camera's view) is produced by
placing an obstacle, target, object, ball or door at that range and bearing from the
robot's pose at that tick in the counterexample; any other reading, or one whose item
does not fit the world, is *injected* as a one-tick sensor override. Without a world,
an open floor is synthesised around the counterexample's path, its walls beyond sonar
range so the robot sees open floor, as the kinematic robot does. Each reading's
:class:`Placement` says how it was staged, so a replay that does not reproduce can be
read against what was injected rather than produced.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from frob_spec.capabilities import event_input_names
from frob_spec.primitives import angle_diff
from runtime.counterexample import Counterexample, Pose, ReplayError, default_slack
from runtime.scenario import Scenario, ScenarioError, parse_scenario
from runtime.world import RobotParams, World, WorldError, world_from_data

__all__ = [
    "Placement",
    "Staged",
    "stage",
]

_EVENTS = event_input_names()
_OBSTACLE_RADIUS = 0.1  # m: the pillar that makes a sonar read a range
_OBJECT_RADIUS = 0.05
_DOOR_DISTANCE = 1.0  # m ahead of the robot a door is placed, if the camera sees it there
_DOOR_HALF_WIDTH = 0.4


def _fail(path: str, message: str, hint: str | None = None) -> ReplayError:
    return ReplayError(f"{path}: {message}", None, hint)


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


@dataclass(frozen=True)
class Placement:
    """How one reading of the counterexample is staged.

    ``how`` is ``"obstacle"``, ``"target"``, ``"object"``, ``"ball"``, ``"door"`` (placed
    in the world), ``"open floor"`` (the world already reads so) or ``"injected"`` (a
    one-tick sensor override: the physics does not produce it).
    """

    tick: int
    sensor: str
    value: Any
    how: str
    detail: str

    def to_json(self) -> dict[str, Any]:
        return {"tick": self.tick, "sensor": self.sensor, "value": self.value, "how": self.how,
                "detail": self.detail}


@dataclass(frozen=True)
class Staged:
    """The world and scenario a counterexample is replayed in.

    Attributes
    ----------
    world, world_data:
        The world, and its data (to write as a world file when synthesised).
    synthesised:
        Whether the world is an open floor made around the counterexample's path.
    scenario, scenario_data:
        The scripted events and injected readings, and the scenario file's data.
    placements:
        How each reading was staged.
    duration:
        Simulated seconds the physics run lasts at most.
    slack:
        Seconds the violation may be away from the counterexample's time.
    """

    world: World
    world_data: dict[str, Any]
    synthesised: bool
    scenario: Scenario
    scenario_data: dict[str, Any]
    placements: tuple[Placement, ...]
    duration: float
    slack: float

    @property
    def injected(self) -> tuple[Placement, ...]:
        return tuple(p for p in self.placements if p.how == "injected")


def _ahead(pose: Pose, distance: float, bearing: float) -> tuple[float, float]:
    """The point ``distance`` m from ``pose`` at ``bearing`` degrees off its heading."""
    a = math.radians(pose[2] + bearing)
    return (pose[0] + distance * math.cos(a), pose[1] + distance * math.sin(a))


class _Stager:
    """Builds the world data one placement at a time, validating each (an item that
    does not fit, e.g. over the robot's start, is injected instead)."""

    def __init__(self, cex: Counterexample, base: World | None, source: str) -> None:
        self.cex = cex
        self.synthesised = base is None
        if base is None:
            start = cex.pose(0) or (0.0, 0.0, 0.0)
            self.data: dict[str, Any] = {
                "version": 1, "name": f"replay of {Path(cex.path).name}",
                "description": "an open floor around the counterexample's path",
                "room": {"min": [start[0] - 1.0, start[1] - 1.0],
                         "max": [start[0] + 1.0, start[1] + 1.0]},
                "robot": {"x": start[0], "y": start[1], "heading": start[2] % 360.0}}
            self.robot = RobotParams()
        else:
            self.data = base.to_json()
            self.robot = base.robot
        self.source = source if base is None else base.source
        self.points: list[tuple[float, float]] = []  # what the room must hold
        self.overrides: list[dict[str, Any]] = []
        self.placements: list[Placement] = []
        self.n = 0

    # -- the world --------------------------------------------------------------------------
    def room(self) -> None:
        """Size a synthesised room: the path and the placed things, and beyond that the
        sonars' reach, so no wall is in range from anywhere on the path."""
        if not self.synthesised:
            return
        pts = [(p[0], p[1]) for k in range(len(self.cex.trace.ticks))
               if (p := self.cex.pose(k)) is not None] + self.points
        margin = self.robot.sonar_range + 2 * self.robot.radius + 0.5
        xs, ys = [p[0] for p in pts] or [0.0], [p[1] for p in pts] or [0.0]
        self.data["room"] = {"min": [round(min(xs) - margin, 3), round(min(ys) - margin, 3)],
                             "max": [round(max(xs) + margin, 3), round(max(ys) + margin, 3)]}

    def fits(self, section: str, items: list[dict[str, Any]],
             points: list[tuple[float, float]]) -> bool:
        """Add ``items`` to ``section`` (a list, or the one ``ball``) if the world stays
        valid, the room (when synthesised) grown to hold ``points``; else change nothing."""
        before = json.dumps(self.data, sort_keys=True)
        saved = list(self.points)
        if section == "ball":
            self.data["ball"] = items[0]
        else:
            self.data.setdefault(section, []).extend(items)
        self.points.extend(points)
        self.room()
        try:
            world_from_data(self.data, self.source)
        except WorldError:
            self.data = json.loads(before)
            self.points = saved
            return False
        return True

    def name(self, what: str) -> str:
        self.n += 1
        return f"cex_{what}{self.n}"

    # -- readings ---------------------------------------------------------------------------
    def reading(self, k: int, sensor: str, value: Any) -> None:
        pose = self.cex.pose(k)
        how, detail = ("injected", "no pose of the robot at this tick to place it from") \
            if pose is None else self.place(k, pose, sensor, value)
        if how == "injected":
            self.overrides.append({"sensor": sensor, "value": value, "from": k * self.cex.dt,
                                   "until": (k + 1) * self.cex.dt})
        self.placements.append(Placement(k, sensor, value, how, detail))

    def place(self, k: int, pose: Pose, sensor: str, value: Any) -> tuple[str, str]:
        r = self.robot
        if sensor == "front" and _is_num(value):
            ahead = [a for a in r.sonar_angles if abs(angle_diff(a, 0.0)) <= 15.0]
            if not ahead:
                return "injected", "the robot has no sonar within 15 degrees of ahead"
            return self.ranges(pose, [(min(ahead, key=lambda a: abs(angle_diff(a, 0.0))),
                                       float(value))])
        if sensor == "sonars" and isinstance(value, list) and len(value) == len(r.sonar_angles) \
                and all(_is_num(v) for v in value):
            return self.ranges(pose, [(a, float(v)) for a, v in zip(r.sonar_angles, value,
                                                                    strict=True)])
        if sensor in ("targets", "objects") and isinstance(value, list):
            return self.seen(pose, sensor, value)
        if sensor == "ball":
            return self.ball(pose, value)
        if sensor == "door":
            return self.door(pose, value)
        return "injected", "the physics world has no way to produce it"

    def ranges(self, pose: Pose, rays: list[tuple[float, float]]) -> tuple[str, str]:
        near = [(a, d) for a, d in rays if d < self.robot.sonar_range]
        if any(d < 0 for _, d in near):
            return "injected", "a negative range is not physical"
        if not near:
            return "open floor", f"nothing within the sonars' {self.robot.sonar_range:g} m"
        # a ray through a pillar's centre meets its rim at the reading's range
        centres = [_ahead(pose, self.robot.radius + d + _OBSTACLE_RADIUS, a) for a, d in near]
        pillars = [{"shape": "circle", "name": self.name("pillar"), "x": round(x, 6),
                    "y": round(y, 6), "radius": _OBSTACLE_RADIUS} for x, y in centres]
        if not self.fits("obstacles", pillars, centres):
            return "injected", "a pillar there would overlap the robot's start or a wall"
        where = ", ".join(f"{d:g} m at {a:g} deg" for a, d in near)
        return "obstacle", f"pillar(s) of radius {_OBSTACLE_RADIUS:g} m: {where}"

    def visible(self, d: float, b: float) -> bool:
        return 0.0 < d <= self.robot.camera_range and abs(b) <= self.robot.camera_fov / 2.0

    def seen(self, pose: Pose, sensor: str, value: list[Any]) -> tuple[str, str]:
        pairs = [v for v in value if isinstance(v, list) and len(v) == 2
                 and all(_is_num(x) for x in v)]
        if len(pairs) != len(value) or not all(self.visible(d, b) for d, b in pairs):
            return "injected", "not a list of (distance, bearing) the camera can see"
        if not pairs:
            return "open floor", "nothing in view"
        kind = "target" if sensor == "targets" else "object"
        items = []
        for d, b in pairs:
            x, y = _ahead(pose, float(d), float(b))
            item: dict[str, Any] = {"name": self.name(kind), "x": round(x, 6), "y": round(y, 6)}
            if kind == "object":
                item["radius"] = _OBJECT_RADIUS
            items.append(item)
        if not self.fits(sensor, items, [(it["x"], it["y"]) for it in items]):
            return "injected", f"a {kind} there would overlap the robot or an obstacle"
        return kind, ", ".join(f"{kind} at {d:g} m, {b:g} deg" for d, b in pairs)

    def ball(self, pose: Pose, value: Any) -> tuple[str, str]:
        if value is None:
            return ("open floor", "no ball in view") if "ball" not in self.data \
                else ("injected", "the world's ball may be in view")
        if not (isinstance(value, list) and len(value) == 2 and all(_is_num(v) for v in value)
                and self.visible(*value)) or "ball" in self.data:
            return "injected", "not a (distance, bearing) the camera can see, or the world " \
                "has its own ball"
        x, y = _ahead(pose, float(value[0]), float(value[1]))
        if not self.fits("ball", [{"x": round(x, 6), "y": round(y, 6)}], [(x, y)]):
            return "injected", "a ball there does not fit the world"
        return "ball", f"the ball at {value[0]:g} m, {value[1]:g} deg"

    def door(self, pose: Pose, value: Any) -> tuple[str, str]:
        if value is None:
            return ("open floor", "no door in view") if not self.data.get("doors") \
                else ("injected", "the world's doors may be in view")
        if not _is_num(value):
            return "injected", "a door reading is the door's lateral offset in metres"
        half = math.radians(self.robot.camera_fov / 2.0)
        ahead = max(_DOOR_DISTANCE, 1.2 * abs(value) / math.tan(half)) if half < math.pi / 2 \
            else _DOOR_DISTANCE
        if math.hypot(ahead, value) > self.robot.camera_range:
            return "injected", "a door that far to the side is beyond the camera's range"
        cx, cy = _ahead(pose, ahead, 0.0)
        h = math.radians(pose[2])
        cx, cy = cx - value * math.sin(h), cy + value * math.cos(h)
        dx, dy = -_DOOR_HALF_WIDTH * math.sin(h), _DOOR_HALF_WIDTH * math.cos(h)
        door = {"name": self.name("door"), "a": [round(cx - dx, 6), round(cy - dy, 6)],
                "b": [round(cx + dx, 6), round(cy + dy, 6)], "open": True}
        if not self.fits("doors", [door], [(cx - dx, cy - dy), (cx + dx, cy + dy)]):
            return "injected", "a door there does not fit the world"
        return "door", f"an open door {ahead:g} m ahead, {value:g} m to the left"


def _duration(cex: Counterexample, slack: float) -> float:
    """Seconds to run: past the violation by the slack; for a deadlock, also the wait."""
    dt = cex.dt
    if cex.kind == "timelock":
        return ((cex.tick or 0) + 1) * dt
    wait = cex.deadlock_wait()
    extra = 0 if wait is None else wait[2]
    return (cex.seconds + slack + (extra + 2) * dt)


def stage(cex: Counterexample, world: World | None = None, *, slack: float | None = None,
          scenario_path: str = "<replay>", world_path: str = "<replay>",
          events: Iterable[str] = ()) -> Staged:
    """The world and scenario that replay ``cex`` in physics.

    Parameters
    ----------
    cex:
        The counterexample.
    world:
        The world to replay in; ``None`` synthesises an open floor around the path.
    slack:
        Seconds of slack (default
        :func:`~runtime.counterexample.default_slack` of the violation's time).
    scenario_path, world_path:
        The names the scenario and a synthesised world are known by (the files they will
        be written to; the physics trace's header names them).
    events:
        The spec's own sensor events (:func:`~runtime.scenario.scriptable_events`): the
        scenario scripts them at their ticks as it does the robot's.

    Raises
    ------
    ReplayError
        An event of the counterexample that no scenario can script.
    """
    slack = default_slack(cex.seconds) if slack is None else slack
    if not (math.isfinite(slack) and slack >= 0):
        raise ReplayError(f"the slack must be a finite number of seconds >= 0, got {slack!r}")
    s = _Stager(cex, world, world_path)
    for k, values in sorted(cex.readings.items()):
        for sensor, value in sorted(values.items()):
            s.reading(k, sensor, value)
    s.room()
    try:
        built = world_from_data(s.data, s.source)
    except WorldError as e:
        raise _fail(cex.path, f"the world synthesised around its path is invalid: {e.message}",
                    "pass a world with --world") from None
    known = _EVENTS | frozenset(events)
    scripted = []
    for name, ticks in sorted(cex.events.items()):
        if name not in known:
            raise _fail(cex.path, f"its event {name!r} is no sensor event a scenario can "
                        "script: the robot has no such event and the spec's task reads none "
                        "of that name", f"the sensor events: {', '.join(sorted(known))}")
        for k in ticks:
            inputs = cex.trace.ticks[k]["inputs"] if k < len(cex.trace.ticks) else {}
            scripted.append({"time": k * cex.dt, "event": name,
                             "value": inputs.get(name, True)})
    scripted.sort(key=lambda e: (e["time"], e["event"]))
    data: dict[str, Any] = {
        "version": 1,
        "description": f"replay of {Path(cex.path).name}: {cex.property_name} ({cex.kind})",
        "events": scripted, "overrides": s.overrides}
    try:
        scenario = parse_scenario(data, path=scenario_path, dt=cex.dt, events=known)
    except ScenarioError as e:
        raise _fail(cex.path, f"its events and readings make no scenario: {e.message}") from None
    return Staged(built, s.data, s.synthesised, scenario, data, tuple(s.placements),
                  _duration(cex, slack), slack)
