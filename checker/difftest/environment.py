"""Environments for the differential harness: event streams and sensor readings, as data.

An :class:`Env` says at which ticks each environment event occurs (with its value) and
how each sensor reads over the run. :func:`draw_env` draws one that respects the spec's
assumptions (occurrences are often placed on the ticks the spec's timers end, or on the
tick of another event, so ties between them are exercised); :func:`break_env` breaks one
assumption on purpose. Whether an environment respects the assumptions is decided by
the cross-check's own rule (:func:`inside`), never re-derived here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from checker.difftest.grammar import (
    BOUND,
    DT,
    EVENTS,
    SENSORS,
    TOPICS,
    VALUES,
    Chooser,
    SpecTerm,
    event_names,
    timer_ticks,
)
from frob_spec.properties import Spec

__all__ = ["Env", "draw_env", "break_env", "inside", "classify", "input_name"]

_INPUT = {"key": "key"}


def input_name(event: str) -> str:
    """The input an environment event of the grammar arrives on."""
    return _INPUT.get(event, event)


@dataclass(frozen=True)
class Env:
    """One environment: ``events`` (name -> ((tick, value), ...)), ``sensors`` (name ->
    ((from tick, reading), ...)); ``broken``: the assumption broken on purpose and the
    first tick a run shows it (``None``: within the assumptions)."""

    events: Mapping[str, tuple[tuple[int, Any], ...]]
    sensors: Mapping[str, tuple[tuple[int, Any], ...]]
    broken: tuple[str, int] | None = None
    _by_tick: dict[int, dict[str, Any]] = field(default_factory=dict, compare=False,
                                                repr=False)

    def inputs(self, k: int) -> dict[str, Any]:
        """The inputs of tick ``k``: every sensor's reading and the events that occur."""
        if not self._by_tick:
            for name, occ in self.events.items():
                for t, v in occ:
                    self._by_tick.setdefault(t, {})[input_name(name)] = v
        out: dict[str, Any] = {}
        for name, changes in self.sensors.items():
            value = changes[0][1]
            for t, v in changes:
                if t <= k:
                    value = v
            out[name] = value
        out.update(self._by_tick.get(k, {}))
        return out

    def ticks(self) -> dict[str, list[int]]:
        return {name: [t for t, _ in occ] for name, occ in self.events.items()}

    def to_json(self) -> dict[str, Any]:
        return {"events": {k: [list(x) for x in v] for k, v in self.events.items()},
                "sensors": {k: [list(x) for x in v] for k, v in self.sensors.items()},
                "broken": None if self.broken is None else list(self.broken)}

    @staticmethod
    def from_json(data: Mapping[str, Any]) -> Env:
        b = data.get("broken")
        return Env({k: tuple((int(t), v) for t, v in occ) for k, occ in data["events"].items()},
                   {k: tuple((int(t), v) for t, v in ch) for k, ch in data["sensors"].items()},
                   None if b is None else (str(b[0]), int(b[1])))


def inside(spec: Spec, ticks: Mapping[str, list[int]], last: int = BOUND - 1) -> list[str]:
    """The assumptions of ``spec`` a run of ``last + 1`` ticks with these event ticks breaks
    (the cross-check's rule)."""
    from checker.crosscheck import _assumption_alarms

    events = {k: sorted(v) for k, v in ticks.items()}
    return [a.message for a in _assumption_alarms(spec, events, DT, last)]


def classify(spec: Spec, env: Env) -> Env:
    """``env`` marked with the first assumption of ``spec`` it breaks in a run of
    :data:`BOUND` ticks, and the tick that shows it (unmarked: within them)."""
    from checker.crosscheck import _assumption_alarms

    events = {k: sorted(v) for k, v in env.ticks().items()}
    alarms = _assumption_alarms(spec, events, DT, BOUND - 1)
    if not alarms:
        return Env(env.events, env.sensors)
    first = min(alarms, key=lambda a: a.tick)
    return Env(env.events, env.sensors, (first.message, first.tick))


def _hot(ch: Chooser, term: SpecTerm, taken: list[int]) -> int:
    """A tick worth an occurrence: where a timer ends (or one tick off), where another
    event occurs, or anywhere."""
    timers = timer_ticks(term)
    options = [t + d for t in timers for d in (0, 0, 1, -1) if 0 <= t + d < BOUND]
    kind = ch.int(0, 9)
    if kind < 3 and options:
        return options[ch.int(0, len(options) - 1)]
    if kind < 5 and taken:
        return taken[ch.int(0, len(taken) - 1)]
    return ch.int(0, BOUND - 1)


def _sensors(ch: Chooser) -> dict[str, tuple[tuple[int, Any], ...]]:
    out = {}
    for name, values in SENSORS.items():
        changes = [(0, values[ch.int(0, len(values) - 1)])]
        for _ in range(ch.int(0, 4)):
            changes.append((ch.int(1, BOUND - 1), values[ch.int(0, len(values) - 1)]))
        out[name] = tuple(sorted(changes, key=lambda c: c[0]))
    return out


def _value(ch: Chooser, event: str) -> Any:
    values = VALUES[EVENTS[event]]
    return values[ch.int(0, len(values) - 1)]


def draw_env(ch: Chooser, term: SpecTerm, spec: Spec, tries: int = 4) -> Env | None:
    """An environment within the assumptions (``None``: none found in ``tries``)."""
    names = event_names(term)
    for attempt in range(tries):
        taken: list[int] = []
        events: dict[str, tuple[tuple[int, Any], ...]] = {}
        for e in names:
            ticks = _within(ch, term, e, taken, extra=attempt < tries - 1)
            if ticks is None:
                return None  # no schedule meets the assumptions on e (they may be vacuous)
            taken += ticks
            events[e] = tuple((t, _value(ch, e)) for t in ticks)
        if term.messages and term.robot:  # messages from outside, on the robot's Messages
            events["messages"] = tuple(
                (ch.int(0, BOUND - 1), ((TOPICS[ch.int(0, len(TOPICS) - 1)], ch.int(0, 3)),))
                for _ in range(ch.int(0, 3)))
        env = Env(events, _sensors(ch))
        if not inside(spec, env.ticks()):
            return env
    return None


def _within(ch: Chooser, term: SpecTerm, event: str, taken: list[int],
            extra: bool) -> list[int] | None:
    """Occurrence ticks of ``event`` meeting its assumptions: one in every window (placed
    early enough for the separation), then extra ones where they fit."""
    mine = [a for a in term.assumptions if a[1] == event]
    first = max((a[2] for a in mine if a[0] == "not_before"), default=0)
    sep = max((a[2] for a in mine if a[0] == "min_separation"), default=0)
    cap = min((a[2] for a in mine if a[0] == "at_most"), default=None)
    windows = sorted(((a[2], a[3]) for a in mine if a[0] == "occurs_within"),
                     key=lambda w: w[1])
    ticks: list[int] = []
    for lo, hi in windows:
        if any(lo <= t <= hi for t in ticks):
            continue
        start = max(lo, first, ticks[-1] + sep if ticks else 0)
        if start > hi:
            return None
        ticks.append(ch.int(start, min(hi, start + 8)))
    if cap is not None and len(ticks) > cap:
        return None
    if extra:
        for _ in range(ch.int(0, 4)):
            t = _hot(ch, term, taken + ticks)
            if t < first or any(abs(t - u) < max(sep, 1) for u in ticks):
                continue
            if cap is not None and len(ticks) >= cap:
                break
            ticks.append(t)
    return sorted(ticks)


def break_env(ch: Chooser, term: SpecTerm, spec: Spec, base: Env) -> Env | None:
    """``base`` with one assumption broken on purpose, visibly within the run's ticks
    (``None``: the spec has no assumption that can be broken so)."""
    names = set(event_names(term))
    cands = [a for a in term.assumptions if a[1] in names]
    if not cands:
        return None
    start = ch.int(0, len(cands) - 1)
    for i in range(len(cands)):
        a = cands[(start + i) % len(cands)]
        occ = dict(base.events.get(a[1], ()))
        at: int | None = None
        if a[0] == "at_most":
            while len(occ) <= a[2]:
                t = ch.int(0, 60)
                occ.setdefault(t, _value(ch, a[1]))
            at = sorted(occ)[a[2]]
        elif a[0] == "not_before" and a[2] >= 1:
            at = ch.int(0, a[2] - 1)
            occ[at] = _value(ch, a[1])
        elif a[0] == "min_separation" and a[2] >= 2:
            t = ch.int(0, 80)
            occ[t] = _value(ch, a[1])
            at = t + ch.int(1, a[2] - 1)
            occ[at] = _value(ch, a[1])
        elif a[0] == "occurs_within" and a[3] < BOUND - 1:
            occ = {t: v for t, v in occ.items() if not a[2] <= t <= a[3]}
            at = a[3]
        if at is None:
            continue
        events = dict(base.events)
        events[a[1]] = tuple(sorted(occ.items()))
        env = Env(events, base.sensors, (f"{a[0]}({a[1]})", at))
        if inside(spec, env.ticks()):
            return env
    return None
