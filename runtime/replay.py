"""Counterexample replay: a checker's counterexample staged, run and judged in physics.

The checker confirms a counterexample on a kinematic robot (the reference semantics
fed the solver's events and readings); this module asks whether the same violation
happens on the physics robot. Four steps, each a function so they can be timed and
tested apart:

1. :func:`load_counterexample` reads the ``*.cex.jsonl`` trace and checks everything in
   it that the replay relies on (it is data from disk: never trusted);
2. :func:`stage` turns it into a world and a scenario: the witness's environment events
   become scripted events at their ticks; a reading the world can produce (a sonar
   range, something in the camera's view) is produced by placing an obstacle, target,
   object, ball or door at that range and bearing from the robot's pose at that tick in
   the counterexample; any other reading is *injected* as a one-tick sensor override.
   Without a world, an open floor is synthesised around the counterexample's path, its
   walls beyond sonar range so the robot sees open floor, as the kinematic robot does;
3. :func:`run_staged` runs the spec in that world with the conflict policy ``"first"``
   (a conflict is recorded and the run goes on), long enough to cover the violation
   plus the slack;
4. :func:`judge` says REPRODUCED when the physics trace shows the same violation near
   the same tick (within the slack), else NOT REPRODUCED with the first tick at which
   the physics run left the counterexample's path (the active tasks or the status
   differ) and why.

:func:`write_outputs` writes the pictures, the HTML player and ``report.json``;
:func:`replay_counterexample` does it all. Times in ticks are the counterexample's ``dt``.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
import time as wallclock
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from frob_spec.capabilities import event_input_names
from frob_spec.errors import FrobError, SpecError
from frob_spec.loader import load_path
from frob_spec.primitives import angle_diff
from frob_spec.properties import Spec
from frob_spec.recording import spec_hash, trace_header
from frob_spec.trace import Trace, TraceWriter, read_trace
from runtime.executor import RunResult, run
from runtime.scenario import Scenario, ScenarioError, parse_scenario
from runtime.world import RobotParams, World, WorldError, world_from_data

__all__ = [
    "KINDS",
    "ReplayError",
    "Counterexample",
    "Placement",
    "Staged",
    "PhysicsRun",
    "Divergence",
    "Verdict",
    "ReplayReport",
    "load_counterexample",
    "load_spec",
    "default_slack",
    "stage",
    "run_staged",
    "judge",
    "write_inputs",
    "write_outputs",
    "replay_counterexample",
]

KINDS = ("conflict", "deadlock", "timelock", "deadline", "always", "never")
"""The kinds of property a counterexample can refute."""

MAX_SECONDS = 3600.0
"""A counterexample longer than this (ticks x dt) is refused: no witness needs an hour."""

MAX_COORD = 1e4
"""Metres: positions and readings beyond this are refused as corrupt, not staged."""

_EVENTS = event_input_names()
_OBSTACLE_RADIUS = 0.1  # m: the pillar that makes a sonar read a range
_OBJECT_RADIUS = 0.05
_DOOR_DISTANCE = 1.0  # m ahead of the robot a door is placed, if the camera sees it there
_DOOR_HALF_WIDTH = 0.4


class ReplayError(FrobError, ValueError):
    """A counterexample cannot be replayed as given; the message names the file and what
    is wrong with it."""


def _fail(path: str, message: str, hint: str | None = None) -> ReplayError:
    return ReplayError(f"{path}: {message}", None, hint)


# ---------------------------------------------------------------------------
# Loading


Pose = tuple[float, float, float]


@dataclass(frozen=True)
class Counterexample:
    """A checked counterexample trace.

    Attributes
    ----------
    path:
        The file.
    trace:
        Its header, ticks and end record.
    property_name, kind, tick, what:
        What it refutes, the kind of property, the tick it shows at (``None`` for a
        timelock on the first tick) and the violation for a person.
    events:
        Environment events the witness needs: name -> ticks.
    readings:
        Sensor readings the witness needs: tick -> {sensor: value}.
    """

    path: str
    trace: Trace
    property_name: str
    kind: str
    tick: int | None
    what: str
    events: Mapping[str, tuple[int, ...]]
    readings: Mapping[int, Mapping[str, Any]]

    @property
    def dt(self) -> float:
        return float(self.trace.header["dt"])

    @property
    def spec_ref(self) -> Mapping[str, Any]:
        """The header's ``spec``: module, task, file and line."""
        return self.trace.header["spec"]  # type: ignore[no-any-return]

    @property
    def seconds(self) -> float:
        """The time of the violation (0 for a timelock on the first tick)."""
        return (self.tick or 0) * self.dt

    def pose(self, tick: int) -> Pose | None:
        """The kinematic robot's pose ``(x, y, heading)`` at ``tick`` of the trace."""
        if not 0 <= tick < len(self.trace.ticks):
            return None
        return _input_pose(self.trace.ticks[tick])


def _input_pose(rec: Mapping[str, Any]) -> Pose | None:
    inputs = rec.get("inputs", {})
    p, h = inputs.get("position"), inputs.get("heading")
    if not (isinstance(p, list) and len(p) == 2 and all(_is_num(v) for v in p) and _is_num(h)):
        return None
    return (float(p[0]), float(p[1]), float(h))


def _world_pose(rec: Mapping[str, Any]) -> Pose | None:
    pose = (rec.get("world") or {}).get("pose")
    return None if pose is None else (float(pose[0]), float(pose[1]), float(pose[2]))


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _bounded(v: Any, limit: float) -> bool:
    """Whether every number in ``v`` is finite and at most ``limit`` in size."""
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return True
    if isinstance(v, int | float):
        return math.isfinite(v) and abs(v) <= limit
    if isinstance(v, list | tuple):
        return all(_bounded(x, limit) for x in v)
    if isinstance(v, dict):
        return all(_bounded(x, limit) for x in v.values())
    return True


def load_counterexample(path: str | os.PathLike[str]) -> Counterexample:
    """Read a counterexample trace and check what the replay relies on.

    Raises
    ------
    TraceError
        The file is not a (complete, version-1, schema-valid) trace; named with its line.
    ReplayError
        It is a trace but no counterexample (no ``counterexample`` header field), or the
        field does not fit the trace: an unknown kind, a tick the trace does not hold,
        readings at ticks it does not hold, huge or non-finite values, an absurd length.
    """
    name = os.fspath(path)
    trace = read_trace(name)
    cex = trace.header.get("counterexample")
    if cex is None:
        raise _fail(name, "this trace is not a counterexample; use `frob-check crosscheck` "
                    "for run traces", "counterexamples are the *.cex.jsonl files "
                    "`frob-check check` writes for a VIOLATED property")
    n = len(trace.ticks)
    dt = float(trace.header["dt"])
    if not (math.isfinite(dt) and 0 < dt <= 1.0) or n * dt > MAX_SECONDS:
        raise _fail(name, f"dt = {dt!r} s over {n} ticks is no counterexample this tool wrote "
                    f"(dt must be in (0, 1] s and the trace at most {MAX_SECONDS:g} s long)")
    kind = cex["kind"]
    if kind not in KINDS:
        raise _fail(name, f"counterexample.kind {kind!r} is not one of {', '.join(KINDS)}")
    tick = cex["tick"]
    if tick is None and kind != "timelock":
        raise _fail(name, f"counterexample.tick is null, but only a timelock has no tick "
                    f"(this one is a {kind})")
    if tick is not None and tick >= n:
        raise _fail(name, f"counterexample.tick {tick} is not a tick of the trace "
                    f"(it holds ticks 0..{n - 1})", "the header and the ticks do not belong "
                    "together: re-run `frob-check check` to get a fresh counterexample")
    limit = int(MAX_SECONDS / dt)
    events: dict[str, tuple[int, ...]] = {}
    for ev, ticks in sorted(cex["events"].items()):
        bad = [t for t in ticks if t > limit]
        if bad:
            raise _fail(name, f"counterexample.events[{ev!r}] has tick {bad[0]}, beyond any "
                        f"run this tool replays ({MAX_SECONDS:g} s)")
        events[ev] = tuple(sorted(set(ticks)))
    readings: dict[int, dict[str, Any]] = {}
    for key, values in sorted(cex["readings"].items()):
        if not key.isdigit() or int(key) >= n:
            raise _fail(name, f"counterexample.readings has key {key!r}, which is not a tick "
                        f"of the trace (0..{n - 1})")
        for sensor, v in values.items():
            if not _bounded(v, MAX_COORD):
                raise _fail(name, f"counterexample.readings[{key!r}][{sensor!r}] = {v!r} is "
                            f"not a finite value of at most {MAX_COORD:g}")
        readings[int(key)] = dict(sorted(values.items()))
    for rec in trace.ticks:
        pose = _input_pose(rec)
        if pose is not None and not _bounded(list(pose), MAX_COORD):
            raise _fail(name, f"tick {rec['tick']}: the robot's pose {list(pose)} is beyond "
                        f"{MAX_COORD:g} m (or not finite): not a path to stage")
    return Counterexample(name, trace, str(cex["property"]), kind, tick, str(cex["what"]),
                          events, readings)


def load_spec(cex: Counterexample) -> tuple[Spec, bool]:
    """The spec the counterexample refutes, loaded from its file, and whether the spec
    has changed since (its hash differs from the header's ``spec_hash``).

    Raises
    ------
    ReplayError
        The spec file is missing or declares no spec of that name.
    SpecError
        The spec file fails to load.
    """
    ref = cex.spec_ref
    file, task = str(ref["file"]), str(ref["task"])
    if not os.path.isfile(file):
        raise _fail(cex.path, f"its spec file {file} is missing",
                    "replay it where the spec is, or check the spec again")
    module = load_path(Path(file))
    for s in module.specs:
        if s.name == task:
            changed = spec_hash(s.loc.file, s.name, s.params) != cex.trace.header["spec_hash"]
            return s, changed
    names = ", ".join(s.name for s in module.specs) or "none"
    raise _fail(cex.path, f"its spec {task!r} is not in {file} any more",
                f"the specs there: {names}; check the spec again")


def default_slack(seconds: float) -> float:
    """How far from the counterexample's time the physics may show the violation:
    half a second, or a tenth of the time, whichever is more.

    >>> default_slack(1.0), default_slack(20.0)
    (0.5, 2.0)
    """
    return max(0.5, 0.1 * seconds)


# ---------------------------------------------------------------------------
# Staging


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
        return dt
    wait = _wait(cex)
    extra = 0 if wait is None else wait[2]
    return (cex.seconds + slack + (extra + 2) * dt)


def _wait(cex: Counterexample) -> tuple[tuple[str, str, int], int, int] | None:
    """For a deadlock: the waiting task ``(task, file, line)``, the tick it was reached
    and how many ticks it was waiting at the counterexample's tick."""
    if cex.kind != "deadlock" or cex.tick is None:
        return None
    ticks = cex.trace.ticks
    at = ticks[cex.tick]["active"]
    if not at:
        return None
    named = [a for a in at if f"{a['task']} (line {a['line']})" in cex.what]
    a = (named or at)[-1]  # the innermost, where the checker names none
    key = (str(a["task"]), str(a["file"]), int(a["line"]))
    k = cex.tick
    while k > 0 and key in _keys(ticks[k - 1]):
        k -= 1
    return key, k, cex.tick - k + 1


def _keys(rec: Mapping[str, Any]) -> set[tuple[str, str, int]]:
    return {(str(a["task"]), str(a["file"]), int(a["line"])) for a in rec["active"]}


def stage(cex: Counterexample, world: World | None = None, *, slack: float | None = None,
          scenario_path: str = "<replay>", world_path: str = "<replay>") -> Staged:
    """The world and scenario that replay ``cex`` in physics.

    Parameters
    ----------
    cex:
        The counterexample.
    world:
        The world to replay in; ``None`` synthesises an open floor around the path.
    slack:
        Seconds of slack (default :func:`default_slack` of the violation's time).
    scenario_path, world_path:
        The names the scenario and a synthesised world are known by (the files they will
        be written to; the physics trace's header names them).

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
    events = []
    for name, ticks in sorted(cex.events.items()):
        if name not in _EVENTS:
            raise _fail(cex.path, f"its event {name!r} is no sensor event a scenario can "
                        "script", f"the sensor events: {', '.join(sorted(_EVENTS))}")
        for k in ticks:
            inputs = cex.trace.ticks[k]["inputs"] if k < len(cex.trace.ticks) else {}
            events.append({"time": k * cex.dt, "event": name, "value": inputs.get(name, True)})
    events.sort(key=lambda e: (e["time"], e["event"]))
    data: dict[str, Any] = {
        "version": 1,
        "description": f"replay of {Path(cex.path).name}: {cex.property_name} ({cex.kind})",
        "events": events, "overrides": s.overrides}
    try:
        scenario = parse_scenario(data, path=scenario_path, dt=cex.dt)
    except ScenarioError as e:
        raise _fail(cex.path, f"its events and readings make no scenario: {e.message}") from None
    return Staged(built, s.data, s.synthesised, scenario, data, tuple(s.placements),
                  _duration(cex, slack), slack)


# ---------------------------------------------------------------------------
# Running


@dataclass
class PhysicsRun:
    """The physics run of a staged counterexample.

    Attributes
    ----------
    result:
        The run's outcome, or ``None`` if the spec raised (``error``).
    error:
        The spec's error (an instantaneous loop, a missing capability), or ``None``.
    error_tick:
        The tick the error came at (the ticks recorded before it).
    trace:
        The physics trace as written (without ticks after an error).
    violations:
        Each ``always`` / ``never`` monitor's ticks of violation.
    """

    result: RunResult | None
    error: FrobError | None
    error_tick: int
    trace: Trace
    trace_path: str
    violations: dict[str, list[int]] = field(default_factory=dict)


def run_staged(spec: Spec, cex: Counterexample, staged: Staged, trace_path: str | os.PathLike[str],
               *, seed: int = 0) -> PhysicsRun:
    """Run ``spec`` in the staged world and scenario, recording the trace to ``trace_path``."""
    path = os.fspath(trace_path)
    violations: dict[str, list[int]] = {}
    seen = [0]

    def watch(step: Any, snapshot: Mapping[str, Any]) -> None:
        seen[0] = step.tick + 1
        for name in step.violations:
            violations.setdefault(name, []).append(step.tick)

    try:
        result = run(spec, staged.world, staged.scenario, dt=cex.dt, duration=staged.duration,
                     seed=seed, trace=path, conflict_policy="first", live=watch)
    except SpecError as e:
        # the spec itself stopped the run (the timelock's instantaneous loop): its trace
        # holds no ticks then, but says why
        header = {**trace_header(spec, cex.dt), "seed": seed}
        with TraceWriter(path, header) as w:
            w.close("stopped", None, f"the spec raised at tick {seen[0]}: {e.message}")
        return PhysicsRun(None, e, seen[0], read_trace(path), path, violations)
    return PhysicsRun(result, None, 0, read_trace(path), path, violations)


# ---------------------------------------------------------------------------
# Judging


@dataclass(frozen=True)
class Divergence:
    """The first tick where the physics run left the counterexample's path."""

    tick: int
    time: float
    cex_pose: Pose | None
    physics_pose: Pose | None
    cex_active: tuple[str, ...]
    physics_active: tuple[str, ...]
    cex_status: str | None
    physics_status: str | None
    reason: str

    def to_json(self) -> dict[str, Any]:
        return {"tick": self.tick, "time": self.time,
                "cex_pose": None if self.cex_pose is None else list(self.cex_pose),
                "physics_pose": None if self.physics_pose is None else list(self.physics_pose),
                "cex_active": list(self.cex_active), "physics_active": list(self.physics_active),
                "cex_status": self.cex_status, "physics_status": self.physics_status,
                "reason": self.reason}


@dataclass(frozen=True)
class Verdict:
    """REPRODUCED or not, why, the physics tick that shows it, or where the run diverged."""

    reproduced: bool
    reason: str
    tick: int | None = None
    divergence: Divergence | None = None

    @property
    def word(self) -> str:
        return "REPRODUCED" if self.reproduced else "NOT REPRODUCED"


def _conflict_effectors(rec: Mapping[str, Any]) -> set[str]:
    return {str(c["effector"]) for c in rec["conflicts"]}


def _near(ticks: Sequence[int], target: int, within: int) -> int | None:
    """The tick of ``ticks`` nearest ``target`` within ``within`` (the earlier on a tie)."""
    close = [t for t in ticks if abs(t - target) <= within]
    return min(close, key=lambda t: (abs(t - target), t)) if close else None


def judge(cex: Counterexample, phys: PhysicsRun, slack: float) -> Verdict:
    """Whether the physics run shows the counterexample's violation within ``slack`` s."""
    dt = cex.dt
    within = math.floor(slack / dt + 1e-9)
    ticks = phys.trace.ticks
    if cex.kind == "timelock":
        from frob_spec.errors import InstantaneousLoopError

        if isinstance(phys.error, InstantaneousLoopError) and phys.error_tick == 0:
            return Verdict(True, f"the first tick raised the instantaneous loop: "
                                 f"{phys.error.message}", 0)
        return _not(cex, phys, "the physics run's first tick did not raise the "
                               "instantaneous-loop error" + _stopped(phys))
    assert cex.tick is not None
    k = cex.tick
    if cex.kind == "conflict":
        want = _conflict_effectors(cex.trace.ticks[k])
        hits = [r["tick"] for r in ticks if r["conflicts"] and want <= _conflict_effectors(r)]
        at = _near(hits, k, within)
        if at is not None:
            return Verdict(True, f"{' and '.join(sorted(want))} written by two tasks at "
                                 f"t = {at * dt:g} s (tick {at}; the counterexample: tick {k})",
                           at)
        other = [r["tick"] for r in ticks if r["conflicts"]]
        more = f"; the physics run conflicts at tick {other[0]}" if other else \
            "; the physics run has no conflict"
        return _not(cex, phys, f"no conflict on {' and '.join(sorted(want))} within "
                               f"{slack:g} s of t = {k * dt:g} s{more}")
    if cex.kind in ("always", "never"):
        hits = phys.violations.get(cex.property_name, [])
        at = _near(hits, k, within)
        if at is not None:
            return Verdict(True, f"{cex.kind} {cex.property_name!r} broken at t = {at * dt:g} s "
                                 f"(tick {at}; the counterexample: tick {k})", at)
        more = f"; the physics run breaks it first at tick {hits[0]}" if hits else ""
        return _not(cex, phys, f"{cex.property_name!r} is not broken within {slack:g} s of "
                               f"t = {k * dt:g} s{more}")
    if cex.kind == "deadline":
        if k < len(ticks) and ticks[k]["status"] == "running":
            return Verdict(True, f"still running at the deadline t = {k * dt:g} s (tick {k})", k)
        return _not(cex, phys, f"the task was not running at the deadline t = {k * dt:g} s"
                               + _stopped(phys))
    wait = _wait(cex)
    assert wait is not None, "a deadlock counterexample whose tick has no active task"
    key, reached, length = wait
    run_start: int | None = None
    for r in ticks:
        if key in _keys(r):
            run_start = r["tick"] if run_start is None else run_start
            if r["tick"] - run_start + 1 >= length and abs(run_start - reached) <= within:
                return Verdict(True, f"{key[0]} ({Path(key[1]).name}:{key[2]}) reached at "
                                     f"t = {run_start * dt:g} s (the counterexample: "
                                     f"{reached * dt:g} s) and still waiting {length} ticks "
                                     f"later, at tick {r['tick']}", r["tick"])
        else:
            run_start = None
    return _not(cex, phys, f"{key[0]} ({Path(key[1]).name}:{key[2]}) was not reached within "
                           f"{slack:g} s of t = {reached * dt:g} s and kept waiting "
                           f"{length} ticks")


def _stopped(phys: PhysicsRun) -> str:
    if phys.error is not None:
        return f" (the spec raised at tick {phys.error_tick}: {phys.error.message})"
    end = phys.trace.end or {}
    return f" (the run ended: {end.get('reason', '')})"


def _label(key: tuple[str, str, int]) -> str:
    return f"{key[0]} ({Path(key[1]).name}:{key[2]})"


def _not(cex: Counterexample, phys: PhysicsRun, why: str) -> Verdict:
    div = divergence(cex, phys)
    return Verdict(False, why if div is None else f"{why}; {div.reason}", None, div)


def divergence(cex: Counterexample, phys: PhysicsRun) -> Divergence | None:
    """The first tick where the active tasks (name, file, line) or the status differ
    between the counterexample and the physics run, or where the physics run ended
    before the counterexample did; ``None`` if it followed the counterexample to its end."""
    dt = cex.dt
    ct, pt = cex.trace.ticks, phys.trace.ticks
    for k in range(min(len(ct), len(pt))):
        a, b = ct[k], pt[k]
        ka, kb = _keys(a), _keys(b)
        if ka == kb and a["status"] == b["status"]:
            continue
        reasons = []
        for key in sorted(ka - kb):
            reasons.append(_left_early(key, k, ct, pt, dt))
        for key in sorted(kb - ka):
            reasons.append(_stayed(key, k, ct, pt, dt))
        if a["status"] != b["status"]:
            reasons.append(f"the task is {b['status']} in the physics run, {a['status']} in "
                           "the counterexample")
        cp, pp = _input_pose(a), _world_pose(b)
        where = ""
        if cp is not None and pp is not None:
            where = (f" (the physics robot at ({pp[0]:.2f}, {pp[1]:.2f}) heading {pp[2]:.0f} "
                     f"deg, the counterexample's at ({cp[0]:.2f}, {cp[1]:.2f}) heading "
                     f"{cp[2]:.0f} deg, {math.dist(cp[:2], pp[:2]):.3f} m apart)")
        return Divergence(k, k * dt, cp, pp, tuple(map(_label, sorted(ka))),
                          tuple(map(_label, sorted(kb))), a["status"], b["status"],
                          f"the runs part at t = {k * dt:g} s (tick {k}): "
                          + "; ".join(reasons) + where)
    if len(pt) < len(ct):
        k = len(pt)
        last = pt[-1] if pt else None
        end = phys.trace.end or {}
        why = (f"the spec raised at tick {phys.error_tick}: {phys.error.message}"
               if phys.error is not None else str(end.get("reason", "")))
        return Divergence(k, k * dt, _input_pose(ct[k]), None if last is None else
                          _world_pose(last), tuple(map(_label, sorted(_keys(ct[k])))), (),
                          ct[k]["status"], None if last is None else last["status"],
                          f"the physics run ended ({why}) before t = {k * dt:g} s (tick {k}), "
                          "where the counterexample goes on")
    return None


def _span(key: tuple[str, str, int], k: int, ticks: Sequence[Mapping[str, Any]],
          forward: bool) -> int | None:
    """The tick after ``k`` at which ``key`` stops being active (forward) or starts (not
    forward: the first tick from ``k`` on where it is active), or ``None``."""
    for r in ticks[k:]:
        if (key in _keys(r)) != forward:
            return int(r["tick"])
    return None


def _left_early(key: tuple[str, str, int], k: int, ct: Sequence[Mapping[str, Any]],
                pt: Sequence[Mapping[str, Any]], dt: float) -> str:
    """``key`` is active in the counterexample at ``k`` but not in the physics run."""
    if k > 0 and key in _keys(pt[k - 1]):
        end = _span(key, k, ct, True)
        then = "it runs to the end there" if end is None else f"there at t = {end * dt:g} s"
        return (f"{_label(key)} ended {((end or len(ct)) - k) * dt:.2f} s earlier in the "
                f"physics run (at t = {k * dt:g} s; in the counterexample {then})")
    later = _span(key, k, pt, False)
    if later is not None:
        return (f"{_label(key)} started {(later - k) * dt:.2f} s later in the physics run "
                f"(at t = {later * dt:g} s; in the counterexample at t = {k * dt:g} s)")
    return f"{_label(key)} is active in the counterexample, never from here in the physics run"


def _stayed(key: tuple[str, str, int], k: int, ct: Sequence[Mapping[str, Any]],
            pt: Sequence[Mapping[str, Any]], dt: float) -> str:
    """``key`` is active in the physics run at ``k`` but not in the counterexample."""
    if k > 0 and key in _keys(ct[k - 1]):
        end = _span(key, k, pt, True)
        if end is None:
            return (f"{_label(key)} lasted longer in the physics run: to its end, past "
                    f"t = {k * dt:g} s where it ended in the counterexample")
        return (f"{_label(key)} lasted {(end - k) * dt:.2f} s longer in the physics run "
                f"(to t = {end * dt:g} s; in the counterexample to t = {k * dt:g} s)")
    start = _span(key, k, ct, False)
    if start is not None:
        return (f"{_label(key)} started {(start - k) * dt:.2f} s earlier in the physics run "
                f"(at t = {k * dt:g} s; in the counterexample at t = {start * dt:g} s)")
    return f"{_label(key)} started in the physics run, never in the counterexample"


# ---------------------------------------------------------------------------
# Writing


@dataclass
class ReplayReport:
    """Everything a replay found, and where it wrote it.

    ``seconds`` holds the wall time of each step (``stage``, ``run``, ``judge``,
    ``write``); it is not written to ``report.json``, which depends only on the inputs.
    """

    cex: Counterexample
    staged: Staged
    physics: PhysicsRun
    verdict: Verdict
    spec_changed: bool
    files: dict[str, str]
    seconds: dict[str, float] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        c, v = self.cex, self.verdict
        end = self.physics.trace.end or {}
        return {
            "verdict": v.word, "reason": v.reason,
            "counterexample": {"file": c.path, "property": c.property_name, "kind": c.kind,
                               "tick": c.tick, "time": None if c.tick is None else c.seconds,
                               "what": c.what, "spec": dict(c.spec_ref)},
            "physics": {"tick": v.tick, "time": None if v.tick is None else v.tick * c.dt,
                        "ticks": len(self.physics.trace.ticks), "ended": end.get("reason"),
                        "error": None if self.physics.error is None
                        else self.physics.error.message},
            "divergence": None if v.divergence is None else v.divergence.to_json(),
            "slack": self.staged.slack, "duration": self.staged.duration,
            "world": {"synthesised": self.staged.synthesised,
                      "file": self.files.get("world", self.staged.world.source)},
            "staged": [p.to_json() for p in self.staged.placements],
            "injected": [p.sensor for p in self.staged.injected],
            "events": {k: list(t) for k, t in sorted(c.events.items())},
            "spec_changed": self.spec_changed,
            "files": dict(sorted(self.files.items())),
        }


def _write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (a temporary file, then ``os.replace``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _dumps(data: Any) -> str:
    return json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n"


def write_inputs(staged: Staged, out: Path) -> dict[str, str]:
    """Write the scenario (and a synthesised world) so ``frob-check run`` can re-run it."""
    files = {"scenario": str(out / "scenario.json")}
    _write_text(out / "scenario.json", _dumps(staged.scenario_data))
    if staged.synthesised:
        files["world"] = str(out / "world.json")
        _write_text(out / "world.json", _dumps(staged.world_data))
    return files


def write_outputs(report: ReplayReport, out: Path) -> None:
    """The trajectory and timeline PNGs with the violation (or divergence) marked, the
    HTML player and ``report.json``, into ``out``; their paths go into ``report.files``."""
    from runtime.player import write_player
    from runtime.plots import plot_timeline, plot_trajectory

    marks = _marks(report)
    trace = report.physics.trace
    files = report.files
    files["trajectory"] = str(out / "trajectory.png")
    files["timeline"] = str(out / "timeline.png")
    files["player"] = str(out / "player.html")
    files["report"] = str(out / "report.json")
    plot_trajectory(trace, report.staged.world, files["trajectory"], marks)
    plot_timeline(trace, files["timeline"], marks)
    write_player(Path(files["player"]), trace, report.staged.world, marks=marks,
                 title=f"{report.verdict.word}: {report.cex.property_name} "
                       f"({report.cex.spec_ref['task']})",
                 verdict=report.verdict.reason, cex=report.cex.trace)
    _write_text(Path(files["report"]), _dumps(report.to_json()))


def _marks(report: ReplayReport) -> list[tuple[float, str]]:
    v, c = report.verdict, report.cex
    marks = []
    if v.tick is not None:
        marks.append((v.tick * c.dt, f"{c.kind} (physics)"))
    if c.tick is not None and c.tick != v.tick:
        marks.append((c.seconds, f"{c.kind} (counterexample)"))
    if v.divergence is not None:
        marks.append((v.divergence.time, "diverged"))
    return marks


def replay_counterexample(path: str | os.PathLike[str], *, world: World | None = None,
           out: str | os.PathLike[str] | None = None, seed: int = 0,
           slack: float | None = None, spec: Spec | None = None) -> ReplayReport:
    """Replay the counterexample at ``path`` in physics and write what it shows.

    Parameters
    ----------
    path:
        The ``*.cex.jsonl`` file.
    world:
        The world to replay in (``None``: an open floor around the path).
    out:
        The folder to write into (default ``out/replay/<the file's stem>``).
    seed:
        The physics run's seed.
    slack:
        Seconds the violation may be away from the counterexample's time.
    spec:
        The spec, if already loaded (else from the header's file).

    Raises
    ------
    TraceError, ReplayError, SpecError, WorldError
        Bad input: named with the file and what is wrong.
    """
    t0 = wallclock.perf_counter()
    cex = load_counterexample(path)
    changed = False
    if spec is None:
        spec, changed = load_spec(cex)
    folder = Path(out) if out is not None else \
        Path("out") / "replay" / Path(cex.path).name.removesuffix(".jsonl").removesuffix(".cex")
    staged = stage(cex, world, slack=slack, scenario_path=str(folder / "scenario.json"),
                   world_path=str(folder / "world.json"))
    t1 = wallclock.perf_counter()
    files = write_inputs(staged, folder)
    files["trace"] = str(folder / "trace.jsonl")
    phys = run_staged(spec, cex, staged, files["trace"], seed=seed)
    t2 = wallclock.perf_counter()
    verdict = judge(cex, phys, staged.slack)
    t3 = wallclock.perf_counter()
    report = ReplayReport(cex, staged, phys, verdict, changed, files)
    write_outputs(report, folder)
    t4 = wallclock.perf_counter()
    report.seconds = {"stage": t1 - t0, "run": t2 - t1, "judge": t3 - t2, "write": t4 - t3}
    return report

