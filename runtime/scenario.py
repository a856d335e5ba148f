"""Scenario files: what the physics does not produce, scripted over time.

A scenario is a TOML or JSON file (schema: ``runtime/schemas/scenario-v1.schema.json``)
with three lists of timed entries:

``events``
    sensor events injected at one tick: a camera problem, a target lost from view,
    messages from a person, key and mouse presses (the SIGNAL example), ``stuck``,
    ``bumped``, and any ``sensor_event(name)`` the spec's task reads (the physics
    never produces those; :func:`scriptable_events` lists what a spec may script).
    ``value`` is the occurrence's value (default ``true``); for ``messages`` it is a
    list of messages, each a topic or a ``[topic, payload]`` pair.
``overrides``
    a sensor behaviour replaced by a fixed value over ``[from, until)`` seconds
    (``until`` left out: to the end of the run), e.g. ``front = 0.3`` from 2 s to 3 s.
``actions``
    world changes the plant performs (:meth:`runtime.plant.PhysicsPlant.act`):
    ``open_door`` / ``close_door`` (``name`` of a door), ``remove`` (``name`` of an
    object or target), ``place`` (``name``, ``x``, ``y``), ``camera_fail`` and
    ``stick`` (``on``).

For example::

    version = 1
    description = "the camera fails after 5 s; the user double-clicks at 2 s"

    [[events]]
    time = 2.0
    event = "lbp"

    [[events]]
    time = 2.05
    event = "lbp"

    [[overrides]]
    sensor = "front"
    value = 0.3
    from = 2.0
    until = 3.0

    [[actions]]
    time = 5.0
    action = "camera_fail"
    on = true

Times are in seconds and are rounded to the nearest tick (halves up) of the run's
``dt``, the same way every time: ``round_to_tick(t, dt)``. Lists in values become
tuples, the frob_spec convention for sensor values (``position``, ``sonars``,
``objects``). An event at tick 0 starts with the task, and a task's events count
from the tick after its start, so it is not seen: script events from the second
tick on.
"""

from __future__ import annotations

import functools
import importlib.resources
import json
import math
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

from frob_spec import limits
from frob_spec.capabilities import ALL_CAPABILITIES, event_input_names
from frob_spec.errors import FrobError
from frob_spec.source import SourceLoc
from frob_spec.ticks import nearest_tick
from frob_spec.trace import load_json, load_toml

__all__ = [
    "ScenarioError",
    "ScenarioEvent",
    "SensorOverride",
    "WorldAction",
    "Scenario",
    "ACTIONS",
    "load_scenario",
    "parse_scenario",
    "load_schema",
    "round_to_tick",
    "scriptable_events",
]

SCENARIO_VERSION = 1
_SCHEMA_FILE = "scenario-v1.schema.json"

ACTIONS: Mapping[str, Mapping[str, type]] = {
    "open_door": {"name": str},
    "close_door": {"name": str},
    "remove": {"name": str},
    "place": {"name": str, "x": float, "y": float},
    "camera_fail": {"on": bool},
    "stick": {"on": bool},
}
"""The world actions and the arguments each takes (passed to ``plant.act`` as keywords)."""

# which kind of world name each action's ``name`` must be
# (targets count as objects: a landmark can be removed or moved too)
_NAME_KIND = {"open_door": "door", "close_door": "door", "remove": "object", "place": "object"}

_EVENTS = event_input_names()
_BEHAVIOURS = frozenset(
    name for cap in ALL_CAPABILITIES if cap.kind == "sensor" for name in cap.inputs
) - _EVENTS
_TOP_KEYS = frozenset({"version", "description", "events", "overrides", "actions"})
_ENTRY_KEYS = {
    "events": frozenset({"time", "event", "value"}),
    "overrides": frozenset({"sensor", "value", "from", "until"}),
}


class ScenarioError(FrobError, ValueError):
    """A scenario file is malformed; the message names the file and the entry."""


def round_to_tick(t: float, dt: float) -> int:
    """The tick nearest to time ``t`` at tick length ``dt`` (halves round up).

    >>> round_to_tick(0.3, 0.01), round_to_tick(0.005, 0.01), round_to_tick(2, 0.5)
    (30, 1, 4)
    """
    return nearest_tick(t, dt)


def load_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a version-1 scenario file, freshly parsed."""
    resource = importlib.resources.files(__package__ or "runtime") / "schemas" / _SCHEMA_FILE
    schema: dict[str, Any] = json.loads(resource.read_text(encoding="utf-8"))
    return schema


@functools.cache
def _validator() -> Any:
    import jsonschema

    schema = load_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


# ---------------------------------------------------------------------------
# Entries


@dataclass(frozen=True, slots=True)
class ScenarioEvent:
    """One occurrence of a sensor event: ``events[index]`` of the file."""

    index: int
    event: str
    time: float
    value: Any = True


@dataclass(frozen=True, slots=True)
class SensorOverride:
    """A sensor behaviour held at ``value`` over ``[start, stop)`` seconds
    (``stop`` None: to the end): ``overrides[index]`` of the file."""

    index: int
    sensor: str
    value: Any
    start: float
    stop: float | None


@dataclass(frozen=True, slots=True)
class WorldAction:
    """A scripted world change at ``time``: ``actions[index]`` of the file.
    ``args`` are the keywords for ``plant.act``, sorted by name."""

    index: int
    action: str
    time: float
    args: tuple[tuple[str, Any], ...] = ()

    @property
    def kwargs(self) -> dict[str, Any]:
        """The arguments as keywords for ``plant.act(action, **kwargs)``."""
        return dict(self.args)

    def describe(self) -> str:
        """``close_door(name='lab')``, for messages and traces."""
        return f"{self.action}({', '.join(f'{k}={v!r}' for k, v in self.args)})"


class _NamedWorld(Protocol):
    """What a scenario checks its names against: the world's doors, movable objects and
    targets (:class:`runtime.world.World` is one)."""

    @property
    def doors(self) -> Sequence[Any]: ...

    @property
    def objects(self) -> Sequence[Any]: ...

    @property
    def targets(self) -> Sequence[Any]: ...


# ---------------------------------------------------------------------------
# The scenario


@dataclass(frozen=True)
class Scenario:
    """A loaded scenario, scheduled at tick length ``dt``.

    Attributes
    ----------
    path:
        The file it came from (``"<scenario>"`` for one built in code).
    events, overrides, actions:
        The entries, in file order.
    dt:
        The tick length the times are rounded to; :meth:`with_dt` reschedules.
    description:
        What the scenario is for, from the file.

    Examples
    --------
    >>> s = parse_scenario({"version": 1,
    ...     "events": [{"time": 0.02, "event": "lbp"}],
    ...     "overrides": [{"sensor": "front", "value": 0.3, "from": 0.01, "until": 0.03}]},
    ...     dt=0.01)
    >>> [s.inputs_at(k, k * 0.01) for k in range(4)]
    [{}, {'front': 0.3}, {'lbp': True, 'front': 0.3}, {}]
    """

    path: str = "<scenario>"
    events: tuple[ScenarioEvent, ...] = ()
    overrides: tuple[SensorOverride, ...] = ()
    actions: tuple[WorldAction, ...] = ()
    dt: float = 0.01
    description: str = ""
    _events_at: dict[int, dict[str, Any]] = field(default_factory=dict, init=False, repr=False,
                                                  compare=False)
    _actions_at: dict[int, tuple[WorldAction, ...]] = field(default_factory=dict, init=False,
                                                            repr=False, compare=False)
    _spans: tuple[tuple[int, int | None, str, Any], ...] = field(default=(), init=False,
                                                                 repr=False, compare=False)

    def __post_init__(self) -> None:
        if not (isinstance(self.dt, int | float) and math.isfinite(self.dt) and self.dt > 0):
            raise _fail(self.path, "", f"dt must be a positive number of seconds, got {self.dt!r}")
        self._schedule()

    def _schedule(self) -> None:
        """Index the entries by tick once; duplicates that cannot both hold are errors."""
        events: dict[int, dict[str, Any]] = {}
        first: dict[tuple[int, str], ScenarioEvent] = {}
        for e in self.events:
            k = round_to_tick(e.time, self.dt)
            at = events.setdefault(k, {})
            if e.event == "messages":
                at["messages"] = (*at.get("messages", ()), *e.value)
                continue
            other = first.get((k, e.event))
            if other is not None:
                raise self._error(
                    f"events[{e.index}]", f"a second {e.event!r} at tick {k} "
                    f"(t = {e.time:g} s; events[{other.index}] is at t = {other.time:g} s): "
                    "an event occurs at most once a tick",
                    f"move one of them at least dt = {self.dt:g} s away")
            first[(k, e.event)] = e
            at[e.event] = e.value
        actions: dict[int, list[WorldAction]] = {}
        for a in self.actions:
            actions.setdefault(round_to_tick(a.time, self.dt), []).append(a)
        spans: list[tuple[int, int | None, str, Any]] = []
        for o in self.overrides:
            lo = round_to_tick(o.start, self.dt)
            hi = None if o.stop is None else round_to_tick(o.stop, self.dt)
            for p in self.overrides[: self.overrides.index(o)]:
                plo = round_to_tick(p.start, self.dt)
                phi = None if p.stop is None else round_to_tick(p.stop, self.dt)
                if p.sensor == o.sensor and (hi is None or plo < hi) and (phi is None or lo < phi):
                    raise self._error(
                        f"overrides[{o.index}]", f"overrides {o.sensor!r} over ticks that "
                        f"overrides[{p.index}] already overrides", "make the intervals disjoint")
            spans.append((lo, hi, o.sensor, o.value))
        object.__setattr__(self, "_events_at", events)
        object.__setattr__(self, "_actions_at", {k: tuple(v) for k, v in actions.items()})
        object.__setattr__(self, "_spans", tuple(spans))

    def _error(self, entry: str, message: str, hint: str | None = None) -> ScenarioError:
        return _fail(self.path, entry, message, hint)

    def with_dt(self, dt: float) -> Scenario:
        """The same entries scheduled at tick length ``dt``."""
        return self if dt == self.dt else replace(self, dt=dt)

    def inputs_at(self, tick: int, time: float) -> dict[str, Any]:
        """The scripted inputs of ``tick``: the events occurring then and the overrides in
        force, to be laid over the plant's readings. ``time`` is the tick's time
        (``tick * dt``); the schedule is by tick, so rounding never depends on it."""
        out = dict(self._events_at.get(tick, ()))
        for lo, hi, sensor, value in self._spans:
            if lo <= tick and (hi is None or tick < hi):
                out[sensor] = value
        return out

    def actions_at(self, tick: int, time: float) -> tuple[WorldAction, ...]:
        """The world actions to perform at ``tick``, in file order."""
        return self._actions_at.get(tick, ())

    @property
    def last_tick(self) -> int:
        """The last tick at which anything starts or stops (0 for an empty scenario)."""
        ticks = [*self._events_at, *self._actions_at]
        for lo, hi, _, _ in self._spans:
            ticks.extend([lo] if hi is None else [lo, hi])
        return max(ticks, default=0)

    def check_readings(self, readings: Mapping[str, Any]) -> None:
        """Refuse an override whose value is not of the kind of the plant's reading it
        replaces (a word where the plant gives a number): the spec would fail on it, and be
        blamed, at the first line that reads the sensor. ``readings`` are the plant's of one
        tick; a sensor it reads as ``None`` (nothing seen) is not judged.

        Raises
        ------
        ScenarioError
            Naming the entry, the value and the kind the sensor reads.
        """
        for o in self.overrides:
            want, got = _kind(readings.get(o.sensor)), _kind(o.value)
            if want is not None and got != want:
                raise self._error(f"overrides[{o.index}]", f"{o.sensor} reads {want}, but the "
                                  f"override holds it at {o.value!r} ({got})",
                                  f"give {o.sensor} a value of the kind the plant reads")

    def check_world(self, world: _NamedWorld) -> None:
        """Refuse actions naming a door or object the world does not have.

        Raises
        ------
        ScenarioError
            Naming the entry, the unknown name and the names the world has.
        """
        known = {"door": sorted(d.name for d in world.doors),
                 "object": sorted([*(o.name for o in world.objects),
                                   *(t.name for t in world.targets)])}
        for a in self.actions:
            kind = _NAME_KIND.get(a.action)
            if kind is None:
                continue
            name = a.kwargs["name"]
            if name not in known[kind]:
                have = ", ".join(known[kind]) or "none"
                raise self._error(f"actions[{a.index}]", f"{a.action} names {kind} {name!r}, "
                                  "which the world does not have", f"its {kind}s: {have}")


# ---------------------------------------------------------------------------
# Loading


def scriptable_events(task: Any) -> frozenset[str]:
    """The sensor events a scenario may script for a run of ``task``: the robot's own
    (``bumped``, ``lbp`` ...) and every ``sensor_event(name)`` the task reads."""
    from frob_spec.explore import requirements

    return _EVENTS | frozenset(requirements(task).events - _BEHAVIOURS)


def load_scenario(path: str | os.PathLike[str], *, dt: float = 0.01,
                  world: _NamedWorld | None = None,
                  events: Iterable[str] = ()) -> Scenario:
    """Read a scenario file (``.toml`` or ``.json``) and check it.

    Parameters
    ----------
    path:
        The file.
    dt:
        The tick length to schedule the entries at (:meth:`Scenario.with_dt` changes it).
    world:
        If given, the doors and objects that actions name must be in it.
    events:
        The spec's own sensor events an entry of ``events`` may name besides the
        robot's (:func:`scriptable_events` of the task the scenario is for).

    Raises
    ------
    ScenarioError
        The file cannot be read or parsed, breaks the schema (unknown keys, missing
        fields, wrong types), names an unknown event, sensor, action or world name, or
        holds a negative or non-finite time or value; the message names the file and
        the entry, and says what to do.
    """
    name = os.fspath(path)
    p = Path(name)
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise _fail(name, "", f"cannot read scenario file: {e.strerror or e}") from e
    if p.suffix == ".toml":
        try:
            data: Any = load_toml(raw.decode("utf-8"))
        except (UnicodeDecodeError, ValueError) as e:  # a TOMLDecodeError is a ValueError
            raise _fail(name, "", f"not valid TOML: {e}") from None
    elif p.suffix == ".json":
        try:
            data = load_json(raw, non_finite=True)  # refused below, by entry
        except (UnicodeDecodeError, ValueError) as e:
            raise _fail(name, "", f"not valid JSON: {e}") from None
    else:
        raise _fail(name, "", f"a scenario file ends in .toml or .json, not {p.suffix!r}")
    scenario = parse_scenario(data, path=name, dt=dt, events=events)
    if world is not None:
        scenario.check_world(world)
    return scenario


def parse_scenario(data: Any, *, path: str = "<scenario>", dt: float = 0.01,
                   events: Iterable[str] = ()) -> Scenario:
    """Check parsed scenario data (the file's TOML or JSON) and build the :class:`Scenario`;
    ``events`` as for :func:`load_scenario`.

    Raises
    ------
    ScenarioError
        As :func:`load_scenario`.
    """
    _check_schema(data, path)
    known = _EVENTS | frozenset(events)
    scripted = tuple(_event(i, e, path, known) for i, e in enumerate(data.get("events", [])))
    overrides = tuple(_override(i, o, path) for i, o in enumerate(data.get("overrides", [])))
    actions = tuple(_action(i, a, path) for i, a in enumerate(data.get("actions", [])))
    return Scenario(path, scripted, overrides, actions, dt, data.get("description", ""))


def _fail(path: str, entry: str, message: str, hint: str | None = None) -> ScenarioError:
    """``file:line: entry: message`` when the entry's line is known, else ``file: entry: ...``
    (the form world files use)."""
    text = f"{entry}: {message}" if entry else message
    line = _entry_line(path, entry)
    if line:
        return ScenarioError(text, SourceLoc(path, line), hint)
    return ScenarioError(f"{path}: {text}", None, hint)


def _check_schema(data: Any, path: str) -> None:
    import jsonschema.exceptions

    if not isinstance(data, dict):
        raise _fail(path, "", f"a scenario is an object (a table), not a {type(data).__name__}")
    if data.get("version") != SCENARIO_VERSION:
        raise _fail(path, "", f"scenario version {data.get('version')!r} is not supported",
                    f"write version = {SCENARIO_VERSION} at the top of the file")
    extra = sorted(data.keys() - _TOP_KEYS)
    if extra:
        raise _fail(path, "", f"unknown key {extra[0]!r} at the top level",
                    f"a scenario has the keys {', '.join(sorted(_TOP_KEYS))}")
    for section in ("events", "overrides", "actions"):
        items = data.get(section)
        most, name = ((limits.MAX_OVERRIDES, "MAX_OVERRIDES") if section == "overrides"
                      else (limits.MAX_ITEMS, "MAX_ITEMS"))
        if isinstance(items, list) and len(items) > most:
            raise _fail(path, section, f"{len(items)} entries; a scenario holds at most {most}",
                        f"the limit is frob_spec.limits.{name}")
    for section, keys in _ENTRY_KEYS.items():
        for i, entry in enumerate(data.get(section, []) if isinstance(data.get(section), list)
                                  else []):
            if isinstance(entry, dict) and entry.keys() - keys:
                extra = sorted(entry.keys() - keys)
                raise _fail(path, f"{section}[{i}]", f"unknown key {extra[0]!r}",
                            f"an entry of {section} has the keys {', '.join(sorted(keys))}")
    for i, entry in enumerate(data.get("actions", []) if isinstance(data.get("actions"), list)
                              else []):
        if isinstance(entry, dict) and entry.get("action") in ACTIONS:
            allowed = {"time", "action", *ACTIONS[entry["action"]]}
            extra = sorted(entry.keys() - allowed)
            if extra:
                raise _fail(path, f"actions[{i}]", f"unknown key {extra[0]!r} for "
                            f"{entry['action']}", f"it takes {', '.join(sorted(allowed))}")
    validator = _validator()
    if not validator.is_valid(data):
        error = jsonschema.exceptions.best_match(validator.iter_errors(data))
        parts = list(error.absolute_path)
        head = f"{parts[0]}[{parts[1]}]" if len(parts) >= 2 and isinstance(parts[1], int) \
            else ".".join(str(p) for p in parts[:1])
        rest = ".".join(str(p) for p in parts[2 if "[" in head else 1:])
        raise _fail(path, head, f"{rest}: {error.message}" if rest else error.message,
                    "see runtime/schemas/scenario-v1.schema.json for what an entry holds")


def _time(x: Any, path: str, entry: str, what: str) -> float:
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x) or x < 0:
        raise _fail(path, entry, f"{what} must be a finite number of seconds >= 0, not {x!r}")
    if x > limits.MAX_SCENARIO_SECONDS:
        raise _fail(path, entry, f"{what} = {x:g} s is beyond any run (at most "
                    f"{limits.MAX_SCENARIO_SECONDS:g} s)",
                    "the limit is frob_spec.limits.MAX_SCENARIO_SECONDS; leave until out to "
                    "hold an override to the end")
    return float(x)


def _kind(x: Any) -> str | None:
    """The kind of a sensor value, as an override must match it (``None``: no value)."""
    if x is None:
        return None
    if isinstance(x, bool):
        return "a boolean"
    if isinstance(x, int | float):
        return "a number"
    if isinstance(x, str):
        return "a string"
    if isinstance(x, tuple | list):
        return "a list"
    return f"a {type(x).__name__}"


def _value(x: Any, path: str, entry: str) -> Any:
    """The value as frob_spec reads sensors: lists become tuples; no NaN or infinity."""
    if isinstance(x, float) and not math.isfinite(x):
        raise _fail(path, entry, f"the value {x!r} is not a finite number")
    if isinstance(x, list):
        return tuple(_value(v, path, entry) for v in x)
    if isinstance(x, dict):
        return {k: _value(v, path, entry) for k, v in sorted(x.items())}
    return x


def _event(i: int, e: dict[str, Any], path: str, known: frozenset[str]) -> ScenarioEvent:
    entry = f"events[{i}]"
    name = e["event"]
    if name not in known:
        own = sorted(known - _EVENTS)
        hint = ("it is a sensor behaviour: hold it with an entry of overrides"
                if name in _BEHAVIOURS else
                f"the sensor events are {', '.join(sorted(_EVENTS))}, and those the spec's "
                f"task reads as sensor_event(name): {', '.join(own) if own else 'none'}")
        raise _fail(path, entry, f"unknown sensor event {name!r}", hint)
    t = _time(e["time"], path, entry, "time")
    value = _value(e.get("value", True), path, entry)
    if name == "messages":
        value = _messages(value, path, entry)
    return ScenarioEvent(i, name, t, value)


def _messages(value: Any, path: str, entry: str) -> tuple[Any, ...]:
    """Messages as the evaluator takes them: a topic alone, or a (topic, payload) pair."""
    items = value if isinstance(value, tuple) else (value,)
    out: list[Any] = []
    for m in items:
        pair = isinstance(m, tuple) and len(m) == 2 and isinstance(m[0], str)
        if isinstance(m, str) or pair:
            out.append(m)
        else:
            raise _fail(path, entry, f"a message is a topic or a [topic, payload] pair, not {m!r}",
                        'write value = ["hello"] or value = [["deliver", "room 3"]]')
    return tuple(out)


def _override(i: int, o: dict[str, Any], path: str) -> SensorOverride:
    entry = f"overrides[{i}]"
    name = o["sensor"]
    if name not in _BEHAVIOURS:
        hint = ("it is an event: inject it with an entry of events" if name in _EVENTS
                else f"the sensor behaviours are {', '.join(sorted(_BEHAVIOURS))}")
        raise _fail(path, entry, f"unknown sensor behaviour {name!r}", hint)
    start = _time(o["from"], path, entry, "from")
    stop = None if "until" not in o else _time(o["until"], path, entry, "until")
    if stop is not None and stop <= start:
        raise _fail(path, entry, f"the interval [{start:g}, {stop:g}) s is empty",
                    "give until later than from, or leave it out to hold to the end")
    return SensorOverride(i, name, _value(o["value"], path, entry), start, stop)


def _action(i: int, a: dict[str, Any], path: str) -> WorldAction:
    entry = f"actions[{i}]"
    kind = a["action"]
    t = _time(a["time"], path, entry, "time")
    args: list[tuple[str, Any]] = []
    for key, want in sorted(ACTIONS[kind].items()):
        if key not in a:
            raise _fail(path, entry, f"{kind} needs {key!r}",
                        f"it takes {', '.join(sorted(ACTIONS[kind]))}")
        v = a[key]
        if want is float:
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise _fail(path, entry, f"{key} must be a finite number, not {v!r}")
            v = float(v)
        elif not isinstance(v, want):
            raise _fail(path, entry, f"{key} must be a {want.__name__}, not {v!r}")
        args.append((key, v))
    return WorldAction(i, kind, t, tuple(args))


_SECTION = re.compile(r"^(\w+)\[(\d+)\]")


def _entry_line(path: str, entry: str) -> int:
    """The line of ``section[i]`` in a TOML file written with ``[[section]]`` headers, else 0."""
    m = _SECTION.match(entry)
    if m is None or not path.endswith(".toml"):
        return 0
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return 0
    header = re.compile(rf"^\s*\[\[\s*{re.escape(m.group(1))}\s*\]\]")
    seen = -1
    for lineno, line in enumerate(text.splitlines(), 1):
        if header.match(line):
            seen += 1
            if seen == int(m.group(2)):
                return lineno
    return 0
