"""Random worlds, scenarios and seeds within a spec's assumptions, for falsification.

A falsification campaign (``frob-check fuzz``) runs a spec many times, each time in a
slightly different world, with environment events at different times and a different
noise seed, looking for a run that breaks what the checker proved. For a finding to
mean something, every run must be one the proof is about:

* the world stays a valid world near the original one: the robot's start pose and
  the obstacles, objects and targets move by a few centimetres, never into each other
  or the robot (the world parser's checks, and objects kept apart, decide);
* every environment event the task reads occurs at random ticks that respect every
  assumption the spec states about it (:func:`random_schedule`); an event with no
  assumption occurs freely, a few times at most;
* the random choices of run ``i`` depend only on the campaign seed and ``i``
  (:func:`rng_for`), never on the process, the order runs are made in or hash
  randomisation, so a campaign gives the same runs on one worker or many.

The assumptions are read as the checker reads them: whether a schedule keeps one
is :meth:`~frob_spec.properties.Assumption.broken_at`, on ticks as
:mod:`frob_spec.ticks` rounds seconds. Events are scheduled from tick 1 on, since a
task does not see an event at the tick it starts.
"""

from __future__ import annotations

import ast
import math
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from frob_spec.errors import FrobError
from frob_spec.explore import requirements
from frob_spec.properties import (
    Assumption,
    AtMost,
    MinSeparation,
    NotBefore,
    OccursWithin,
    Spec,
    first_broken,
)
from frob_spec.ticks import first_tick_at_or_after, last_tick_at_or_before
from runtime.scenario import scriptable_events
from runtime.world import World, WorldError, world_from_data

__all__ = [
    "Jitter",
    "DEFAULT_JITTER",
    "AssumptionsUnsatisfiable",
    "rng_for",
    "random_seed",
    "random_world",
    "environment_events",
    "spec_words",
    "schedule_breaks",
    "random_schedule",
    "event_value",
    "random_scenario",
    "FREE_EVENTS",
    "KEYS",
    "TOPICS",
]

FREE_EVENTS = 3
"""At most this many occurrences of an event the spec assumes nothing about (per run)."""

KEYS: tuple[str, ...] = tuple("abcdefghijklmnopqrstuvwxyz0123456789#")
"""The keys a random key press is drawn from."""

TOPICS: tuple[str, ...] = ("hello", "deliver", "stop", "status")
"""The topics a random message is drawn from."""


class AssumptionsUnsatisfiable(FrobError, ValueError):
    """No schedule of an event meets all of the spec's assumptions about it (for example
    two ``occurs_within`` windows closer than a ``min_separation`` allows, with
    ``at_most`` 1)."""


@dataclass(frozen=True)
class Jitter:
    """How far a random world may stray from the original.

    Attributes
    ----------
    robot_xy:
        The robot's start position moves by up to this much along each axis (m).
    robot_heading:
        Its start heading turns by up to this much either way (degrees).
    body_xy:
        Obstacles, movable objects and targets move by up to this much along each axis (m).
    sonar_noise:
        The sonars' noise (standard deviation, m) is drawn from ``[0, sonar_noise]``
        on top of the world's own, so the noise seed matters.
    attempts:
        Draws tried before falling back to the original world (a draw that puts two
        bodies into each other is refused by the world parser and drawn again).
    """

    robot_xy: float = 0.05
    robot_heading: float = 5.0
    body_xy: float = 0.03
    sonar_noise: float = 0.005
    attempts: int = 50


DEFAULT_JITTER = Jitter()


def rng_for(campaign_seed: int, index: int, stream: str) -> random.Random:
    """The random numbers of run ``index`` of a campaign, for one purpose (``"world"``,
    ``"scenario"``, ``"seed"``). Seeded from a string, which Python hashes with SHA-512,
    so the numbers are the same in every process.

    >>> rng_for(1, 2, "world").random() == rng_for(1, 2, "world").random()
    True
    >>> rng_for(1, 2, "world").random() == rng_for(1, 3, "world").random()
    False
    """
    return random.Random(f"frob-fuzz/{campaign_seed}/{index}/{stream}")


def random_seed(rng: random.Random) -> int:
    """A seed for the plant's noise."""
    return rng.randrange(2**31)


# --------------------------------------------------------------------------- worlds


def random_world(world: World, rng: random.Random, jitter: Jitter = DEFAULT_JITTER,
                 source: str | None = None) -> World:
    """``world`` with its robot and bodies moved a little (see :class:`Jitter`).

    Every draw is validated by :func:`runtime.world.world_from_data`, which refuses
    overlapping static bodies and a robot or object inside a wall, an obstacle or
    (for objects) the robot; movable objects are also kept apart from each other.
    After ``jitter.attempts`` refused draws the original world is returned, so the
    result is always a valid world. ``source`` names the result (its file, once
    written).
    """
    name = world.source if source is None else source
    for _ in range(jitter.attempts):
        data = _jittered(world.to_json(), rng, jitter)
        try:
            w = world_from_data(data, name)
        except WorldError:
            continue
        if not _objects_overlap(w):
            return w
    return replace(world, source=name)


def _jittered(data: dict[str, Any], rng: random.Random, j: Jitter) -> dict[str, Any]:
    def d(scale: float) -> float:
        return rng.uniform(-scale, scale)

    # rounded (to 0.1 mm, 0.01 degree) so the world files a campaign writes read well
    r = data["robot"]
    r["x"] = round(r["x"] + d(j.robot_xy), 4)
    r["y"] = round(r["y"] + d(j.robot_xy), 4)
    r["heading"] = round((r["heading"] + d(j.robot_heading)) % 360.0, 2)
    r["sonar_noise"] = round(r["sonar_noise"] + rng.uniform(0.0, j.sonar_noise), 5)
    for group in ("obstacles", "objects", "targets"):
        for body in data[group]:
            body["x"] = round(body["x"] + d(j.body_xy), 4)
            body["y"] = round(body["y"] + d(j.body_xy), 4)
    return data


def _objects_overlap(w: World) -> bool:
    objs = w.objects
    return any(math.hypot(a.x - b.x, a.y - b.y) < a.radius + b.radius
               for i, a in enumerate(objs) for b in objs[i + 1:])


# --------------------------------------------------------------------------- schedules


def environment_events(spec: Spec) -> list[str]:
    """The environment events a run of ``spec`` may see: the sensor events its task reads
    (the robot's, and its own ``sensor_event(name)``) and those its assumptions are about,
    sorted. A scenario for ``spec`` may script each of them."""
    read = requirements(spec.task).sensors & scriptable_events(spec.task)
    return sorted(read | {a.event for a in spec.assumptions})


@dataclass(frozen=True)
class _Bounds:
    """What the assumptions about one event allow, in ticks."""

    limit: int | None  # at most this many occurrences
    earliest: int  # no occurrence before this tick
    separation: int  # consecutive occurrences at least this many ticks apart
    windows: tuple[tuple[int, int], ...]  # an occurrence in each [lo, hi] (ticks)


def _bounds(event: str, assumptions: Iterable[Assumption], dt: float) -> _Bounds:
    mine = [a for a in assumptions if a.event == event]
    limit = min((a.times for a in mine if isinstance(a, AtMost)), default=None)
    earliest = max([1] + [first_tick_at_or_after(a.seconds, dt)
                          for a in mine if isinstance(a, NotBefore)])
    separation = max([1] + [first_tick_at_or_after(a.seconds, dt)
                            for a in mine if isinstance(a, MinSeparation)])
    windows = tuple(sorted(((first_tick_at_or_after(a.lo, dt), last_tick_at_or_before(a.hi, dt))
                            for a in mine if isinstance(a, OccursWithin)),
                           key=lambda w: (w[1], w[0])))
    return _Bounds(limit, earliest, separation, windows)


def schedule_breaks(event: str, ticks: Sequence[int], assumptions: Iterable[Assumption],
                    dt: float) -> str | None:
    """The first assumption about ``event`` that occurrences at ``ticks`` break (its
    description), or ``None`` when they meet them all.

    >>> from frob_spec.properties import at_most
    >>> schedule_breaks("stuck", [5, 9], [at_most("stuck", 1)], 0.01)
    'stuck occurs at most 1 time(s)'
    """
    broken = first_broken([a for a in assumptions if a.event == event], {event: ticks}, dt)
    return None if broken is None else broken[0].describe()


def _free_ticks(lo: int, hi: int, taken: Sequence[int], sep: int) -> list[tuple[int, int]]:
    """The ticks of ``[lo, hi]`` at least ``sep`` from every tick in ``taken``, as
    disjoint intervals."""
    spans = [(lo, hi)] if lo <= hi else []
    for t in sorted(taken):
        cut_lo, cut_hi = t - sep + 1, t + sep - 1
        out = []
        for a, b in spans:
            if b < cut_lo or a > cut_hi:
                out.append((a, b))
                continue
            if a < cut_lo:
                out.append((a, cut_lo - 1))
            if b > cut_hi:
                out.append((cut_hi + 1, b))
        spans = out
    return spans


def _pick(rng: random.Random, spans: list[tuple[int, int]]) -> int | None:
    """A tick drawn uniformly from the intervals ``spans`` (``None`` if they are empty)."""
    total = sum(b - a + 1 for a, b in spans)
    if total <= 0:
        return None
    i = rng.randrange(total)
    for a, b in spans:
        if i <= b - a:
            return a + i
        i -= b - a + 1
    raise AssertionError("unreachable")  # pragma: no cover


def random_schedule(event: str, assumptions: Sequence[Assumption], rng: random.Random, *,
                    dt: float, horizon: int, free: int = FREE_EVENTS,
                    attempts: int = 20) -> list[int]:
    """Random ticks at which ``event`` occurs, meeting every assumption about it.

    Parameters
    ----------
    event:
        The event's input name (``"stuck"``).
    assumptions:
        The spec's assumptions (those about other events are ignored).
    rng:
        The random numbers to draw from.
    dt:
        The tick length (s).
    horizon:
        The run's last tick: occurrences beyond what the windows of ``occurs_within``
        need are drawn from ``[1, horizon]``.
    free:
        At most this many occurrences when no ``at_most`` bounds them.
    attempts:
        Random draws tried (a draw can place a window's occurrence so that a later window
        has no room left) before the earliest schedule is used.

    Returns
    -------
    list[int]
        The ticks, ascending; :func:`schedule_breaks` is ``None`` for them.

    Raises
    ------
    AssumptionsUnsatisfiable
        When no schedule meets the assumptions.
    """
    b = _bounds(event, assumptions, dt)
    for _ in range(attempts):
        ticks = _draw(b, rng, horizon, free)
        if ticks is not None and schedule_breaks(event, ticks, assumptions, dt) is None:
            return ticks
    ticks = _earliest(b)
    if ticks is None or schedule_breaks(event, ticks, assumptions, dt) is not None:
        said = "; ".join(a.describe() for a in assumptions if a.event == event)
        loc = next((a.loc for a in assumptions if a.event == event), None)
        raise AssumptionsUnsatisfiable(f"no schedule of {event!r} meets its assumptions "
                                       f"({said})", loc, "relax one of them")
    return ticks


def _draw(b: _Bounds, rng: random.Random, horizon: int, free: int) -> list[int] | None:
    taken: list[int] = []
    for lo, hi in b.windows:
        if any(lo <= t <= hi for t in taken):
            continue
        t = _pick(rng, _free_ticks(max(lo, b.earliest), hi, taken, b.separation))
        if t is None:
            return None
        taken.append(t)
    cap = free if b.limit is None else b.limit
    if len(taken) > cap:
        return None
    extra = rng.randint(0, cap - len(taken))
    for _ in range(extra):
        t = _pick(rng, _free_ticks(b.earliest, horizon, taken, b.separation))
        if t is None:
            break
        taken.append(t)
    return sorted(taken)


def _earliest(b: _Bounds) -> list[int] | None:
    """The schedule that meets each window (by earliest end) as early as it can."""
    taken: list[int] = []
    for lo, hi in b.windows:
        if any(lo <= t <= hi for t in taken):
            continue
        t = max(lo, b.earliest, taken[-1] + b.separation if taken else 0)
        if t > hi:
            return None
        taken.append(t)
    if b.limit is not None and len(taken) > b.limit:
        return None
    return taken


# --------------------------------------------------------------------------- scenarios


def spec_words(spec: Spec) -> tuple[str, ...]:
    """The short string literals of the spec's file (its docstrings left out), sorted: the
    keys and topics a spec waits for are written there (``INTERRUPT_KEY = "i"``), and a
    random draw that never hits them would never take the branches they guard."""
    try:
        tree = ast.parse(Path(spec.loc.file).read_text(encoding="utf-8"))
    except (OSError, SyntaxError, UnicodeDecodeError, ValueError):
        return ()
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
            and n.body and isinstance(n.body[0], ast.Expr)}
    return tuple(sorted({n.value for n in ast.walk(tree)
                         if isinstance(n, ast.Constant) and isinstance(n.value, str)
                         and 0 < len(n.value) <= MAX_WORD and id(n) not in docs}))


MAX_WORD = 32
"""The longest string literal :func:`spec_words` takes for a key or a topic."""


def event_value(event: str, rng: random.Random, words: Sequence[str] = ()) -> Any:
    """A random value for one occurrence of ``event``, as a scenario file writes it: a key
    for ``key`` and a list of one topic for ``messages`` (half the time one of ``words``,
    the spec's own literals, when there are any: for a key, its one-character ones), a
    bearing in degrees for ``bumped``, ``true`` for the others."""
    if event == "key":
        keys = [w for w in words if len(w) == 1] or list(words)  # keys are mostly one character
        return rng.choice(keys if keys and rng.random() < 0.5 else KEYS)
    if event == "messages":
        return [rng.choice(words if words and rng.random() < 0.5 else TOPICS)]
    if event == "bumped":
        return round(rng.uniform(-180.0, 180.0), 1)
    return True


def random_scenario(spec: Spec, rng: random.Random, *, dt: float, duration: float,
                    free: int = FREE_EVENTS) -> dict[str, Any]:
    """Scenario data (:func:`runtime.scenario.parse_scenario` takes it) in which every
    environment event of ``spec`` occurs at random ticks meeting its assumptions.

    Events are listed by time, then by name; times are ``tick * dt`` rounded to the
    microsecond, which rounds back to the same tick.

    Raises
    ------
    AssumptionsUnsatisfiable
        When the assumptions about some event cannot all hold.
    """
    horizon = max(1, last_tick_at_or_before(duration, dt))
    entries: list[tuple[int, str, Any]] = []
    words = spec_words(spec)
    for event in environment_events(spec):
        for tick in random_schedule(event, spec.assumptions, rng, dt=dt, horizon=horizon,
                                    free=free):
            entries.append((tick, event, event_value(event, rng, words)))
    entries.sort(key=lambda e: (e[0], e[1]))
    return {
        "version": 1,
        "description": f"random events for {spec.name} within its assumptions",
        "events": [{"time": round(k * dt, 6), "event": ev, "value": v} for k, ev, v in entries],
    }
