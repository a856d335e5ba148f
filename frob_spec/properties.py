"""Properties and assumptions written in a spec, and the :class:`Spec` that binds them.

Properties say what must hold: a :func:`deadline` (the task ends within T
seconds), :func:`always` / :func:`never` predicates over the task's observable
state (sensors, :func:`commanded` effector values, the database, task
:func:`~frob_spec.task.status`). Assumptions say what the environment does:
an uncontrolled event happens :func:`at_most` k times, :func:`not_before` t,
with a :func:`min_separation`, or :func:`occurs_within` [a, b]. Proofs are
relative to assumptions. Each records the spec line it was written on.

When a schedule of occurrences breaks an assumption is decided in one place,
:meth:`Assumption.broken_at` (the checker's counterexamples, the cross-check of a
run and the fuzz randomiser all ask it), on ticks as :mod:`frob_spec.ticks` rounds
the assumption's seconds.
"""

from __future__ import annotations

import itertools
import sys
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from frob_spec.behavior import Behavior, as_behavior
from frob_spec.capabilities import Effector, Robot
from frob_spec.errors import SpecError, SpecTypeError
from frob_spec.evaluator import Monitor
from frob_spec.event import Event
from frob_spec.source import SourceLoc, caller_loc
from frob_spec.task import Task, as_task
from frob_spec.ticks import first_tick_at_or_after, last_tick_at_or_before

__all__ = [
    "Property",
    "Deadline",
    "Always",
    "Never",
    "Assumption",
    "AtMost",
    "NotBefore",
    "MinSeparation",
    "OccursWithin",
    "deadline",
    "always",
    "never_",
    "at_most",
    "not_before",
    "min_separation",
    "occurs_within",
    "first_broken",
    "commanded",
    "commanding",
    "Spec",
    "spec",
    "spec_field_problem",
]


def _seconds(x: Any, what: str, loc: SourceLoc, allow_zero: bool = False) -> float:
    ok = isinstance(x, (int, float)) and not isinstance(x, bool) and x == x \
        and x != float("inf") and (x >= 0 if allow_zero else x > 0)
    if not ok:
        raise SpecError(f"{what} must be a {'non-negative' if allow_zero else 'positive'} finite "
                        f"number of seconds, got {x!r}", loc)
    return float(x)


@dataclass(frozen=True)
class Property:
    """Base of the properties; ``kind`` is how the checker files it."""

    name: str
    loc: SourceLoc

    kind = "property"

    def describe(self) -> str:
        return self.name

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "kind": self.kind, "description": self.describe(),
                "source": self.loc.to_json()}


@dataclass(frozen=True)
class Deadline(Property):
    seconds: float = 0.0
    kind = "deadline"

    def describe(self) -> str:
        return f"finishes within {self.seconds:g} s"


@dataclass(frozen=True)
class Always(Property):
    predicate: Behavior = field(default=None)  # type: ignore[assignment]
    kind = "always"

    def describe(self) -> str:
        return f"always {self.name}"


@dataclass(frozen=True)
class Never(Property):
    predicate: Behavior = field(default=None)  # type: ignore[assignment]
    kind = "never"

    def describe(self) -> str:
        return f"never {self.name}"


def deadline(seconds: float, name: str | None = None) -> Deadline:
    """The task ends (with any result) within ``seconds`` of its start."""
    loc = caller_loc()
    s = _seconds(seconds, "a deadline", loc)
    return Deadline(name or f"deadline {s:g}s", loc, s)


def always(predicate: Any, name: str) -> Always:
    """``predicate`` (a boolean behavior) holds at every tick of the run."""
    loc = caller_loc()
    if not isinstance(name, str) or not name:
        raise SpecError("always() needs a name saying what the predicate means", loc)
    return Always(name, loc, as_behavior(predicate, loc))


def never_(predicate: Any, name: str) -> Never:
    """``predicate`` (a boolean behavior) holds at no tick of the run.

    Named with a trailing underscore so it does not shadow the event ``never()``.
    """
    loc = caller_loc()
    if not isinstance(name, str) or not name:
        raise SpecError("never_() needs a name saying what the predicate means", loc)
    return Never(name, loc, as_behavior(predicate, loc))


def commanded(effector: Effector, default: Any = None) -> Behavior:
    """The value commanded to ``effector`` at this tick (``default`` when none)."""
    loc = caller_loc()
    if not isinstance(effector, Effector):
        raise SpecTypeError(f"commanded() needs an effector, got {effector!r}", loc)
    return Behavior("commanded", (), (effector.name, default), loc)


def commanding(effector: Effector) -> Behavior:
    """Whether some active task writes ``effector`` at this tick (after arbitration).

    Unlike ``commanded(e) != None`` this does not depend on the value written, so
    the checker can decide it from which tasks are active.
    """
    loc = caller_loc()
    if not isinstance(effector, Effector):
        raise SpecTypeError(f"commanding() needs an effector, got {effector!r}", loc)
    return Behavior("commanding", (), effector.name, loc)


# -- assumptions -----------------------------------------------------------------------

@dataclass(frozen=True)
class Assumption:
    """Something the environment is assumed to do with one event (its input name)."""

    event: str
    loc: SourceLoc
    kind = "assumption"

    def describe(self) -> str:
        return self.kind

    def broken_at(self, ticks: Iterable[int], dt: float,
                  horizon: int | None = None) -> int | None:
        """The first tick at which occurrences of the event at ``ticks`` break this
        assumption, or ``None`` if they keep it.

        ``horizon`` is the last tick seen (occurrences after it are not looked at): a
        finite trace that ends before a window closes has not broken it yet. ``None``
        means the schedule is complete: the event never occurs again.

        >>> a = occurs_within("stuck", 1.0, 2.0)
        >>> a.broken_at([], 0.1), a.broken_at([], 0.1, horizon=15), a.broken_at([12], 0.1)
        (20, None, None)
        """
        seen = sorted({t for t in ticks if horizon is None or t <= horizon})
        return self._first_break(seen, dt, horizon)

    def _first_break(self, ticks: list[int], dt: float, horizon: int | None) -> int | None:
        raise NotImplementedError(type(self).__name__)

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "event": self.event, "description": self.describe(),
                "source": self.loc.to_json()}


@dataclass(frozen=True)
class AtMost(Assumption):
    times: int = 0
    kind = "at_most"

    def describe(self) -> str:
        return f"{self.event} occurs at most {self.times} time(s)"

    def _first_break(self, ticks: list[int], dt: float, horizon: int | None) -> int | None:
        return ticks[self.times] if len(ticks) > self.times else None


@dataclass(frozen=True)
class NotBefore(Assumption):
    seconds: float = 0.0
    kind = "not_before"

    def describe(self) -> str:
        return f"{self.event} does not occur before {self.seconds:g} s"

    def _first_break(self, ticks: list[int], dt: float, horizon: int | None) -> int | None:
        first = first_tick_at_or_after(self.seconds, dt)
        return next((t for t in ticks if t < first), None)


@dataclass(frozen=True)
class MinSeparation(Assumption):
    seconds: float = 0.0
    kind = "min_separation"

    def describe(self) -> str:
        return f"occurrences of {self.event} are at least {self.seconds:g} s apart"

    def _first_break(self, ticks: list[int], dt: float, horizon: int | None) -> int | None:
        gap = first_tick_at_or_after(self.seconds, dt)
        return next((b for a, b in itertools.pairwise(ticks) if b - a < gap), None)


@dataclass(frozen=True)
class OccursWithin(Assumption):
    lo: float = 0.0
    hi: float = 0.0
    kind = "occurs_within"

    def describe(self) -> str:
        return f"{self.event} occurs at least once within [{self.lo:g}, {self.hi:g}] s"

    def _first_break(self, ticks: list[int], dt: float, horizon: int | None) -> int | None:
        # broken once the window's last tick has passed with no occurrence in it; a
        # trace that ends before that tick has not broken it (yet)
        first, last = first_tick_at_or_after(self.lo, dt), last_tick_at_or_before(self.hi, dt)
        if any(first <= t <= last for t in ticks):
            return None
        return last if horizon is None or horizon >= last else None


def _event_name(e: Any, loc: SourceLoc) -> str:
    if isinstance(e, str) and e:
        return e
    if isinstance(e, Event) and e.op == "sensor":
        return str(e.data)
    raise SpecTypeError(
        f"an assumption is about an environment event, got {type(e).__name__}", loc,
        "pass a sensor event such as StuckDetection.stuck, or its input name")


def at_most(event: Any, times: int) -> AtMost:
    """The environment event occurs at most ``times`` times in a run."""
    loc = caller_loc()
    if not isinstance(times, int) or isinstance(times, bool) or times < 0:
        raise SpecError(f"at_most needs a whole number >= 0, got {times!r}", loc)
    return AtMost(_event_name(event, loc), loc, times)


def not_before(event: Any, seconds: float) -> NotBefore:
    """The environment event does not occur before ``seconds``."""
    loc = caller_loc()
    return NotBefore(_event_name(event, loc), loc, _seconds(seconds, "not_before", loc, True))


def min_separation(event: Any, seconds: float) -> MinSeparation:
    """Two occurrences of the event are at least ``seconds`` apart."""
    loc = caller_loc()
    return MinSeparation(_event_name(event, loc), loc, _seconds(seconds, "min_separation", loc))


def occurs_within(event: Any, lo: float, hi: float) -> OccursWithin:
    """The event occurs at least once in ``[lo, hi]`` seconds."""
    loc = caller_loc()
    a = _seconds(lo, "occurs_within's start", loc, True)
    b = _seconds(hi, "occurs_within's end", loc, True)
    if a > b:
        raise SpecError(f"occurs_within's interval is empty: [{a:g}, {b:g}]", loc,
                        "give the earlier time first")
    return OccursWithin(_event_name(event, loc), loc, a, b)


def first_broken(assumptions: Iterable[Assumption], events: Mapping[str, Sequence[int]],
                 dt: float, horizon: int | None = None) -> tuple[Assumption, int] | None:
    """The first of ``assumptions`` (in their order) that the occurrences ``events`` (event
    name -> ticks) break, with the tick it breaks at (:meth:`Assumption.broken_at`)."""
    for a in assumptions:
        tick = a.broken_at(events.get(a.event, ()), dt, horizon)
        if tick is not None:
            return a, tick
    return None


def check_assumptions(assumptions: Iterable[Assumption]) -> None:
    """Refuse assumptions that contradict each other (then nothing could happen)."""
    by_event: dict[str, list[Assumption]] = {}
    for a in assumptions:
        by_event.setdefault(a.event, []).append(a)
    for ev, group in by_event.items():
        limit = min((a.times for a in group if isinstance(a, AtMost)), default=None)
        earliest = max((a.seconds for a in group if isinstance(a, NotBefore)), default=0.0)
        for w in (a for a in group if isinstance(a, OccursWithin)):
            if limit == 0:
                raise SpecError(f"assumptions contradict each other: {ev} occurs at most 0 "
                                f"times, yet at least once within [{w.lo:g}, {w.hi:g}] s", w.loc,
                                "drop one of them")
            if earliest > w.hi:
                raise SpecError(f"assumptions contradict each other: {ev} does not occur "
                                f"before {earliest:g} s, yet occurs within [{w.lo:g}, {w.hi:g}] s",
                                w.loc, "drop one of them")
        # the fewest occurrences that hit every window = the most pairwise disjoint
        # windows, found greedily by earliest end
        windows = sorted((a for a in group if isinstance(a, OccursWithin)), key=lambda a: a.hi)
        if limit is not None:
            disjoint = 0
            last_hi = -1.0
            for w in windows:
                if w.lo > last_hi:
                    disjoint += 1
                    last_hi = w.hi
            if disjoint > limit:
                raise SpecError(f"assumptions contradict each other: {ev} must occur in "
                                f"{disjoint} separate windows but at most {limit} time(s)",
                                windows[-1].loc, "drop one of them")


# -- specs ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Spec:
    """A task as the tools see it: with its properties, assumptions and robot."""

    name: str
    task: Task
    loc: SourceLoc
    module: str
    robot: Robot | None = None
    properties: tuple[Property, ...] = ()
    assumptions: tuple[Assumption, ...] = ()
    params: Mapping[str, Any] = field(default_factory=dict)
    description: str = ""

    def monitors(self) -> list[Monitor]:
        """The ``always`` / ``never`` properties as evaluator monitors."""
        out = []
        for p in self.properties:
            if isinstance(p, Always):
                out.append(Monitor(p.name, p.predicate, p.loc))
            elif isinstance(p, Never):
                out.append(Monitor(p.name, ~p.predicate, p.loc))
        return out


# what each field of a Spec must be, and how a person reads that
_FIELDS: tuple[tuple[str, Any, str], ...] = (
    ("name", lambda v: isinstance(v, str) and bool(v), "a non-empty str"),
    ("task", lambda v: isinstance(v, Task), "a task"),
    ("loc", lambda v: isinstance(v, SourceLoc), "a SourceLoc"),
    ("module", lambda v: isinstance(v, str), "a str"),
    ("robot", lambda v: v is None or isinstance(v, Robot), "a Robot or None"),
    ("properties", lambda v: isinstance(v, tuple) and all(isinstance(p, Property) for p in v),
     "a tuple of properties (deadline(...), always(...), never_(...))"),
    ("assumptions",
     lambda v: isinstance(v, tuple) and all(isinstance(a, Assumption) for a in v),
     "a tuple of assumptions (at_most(...), not_before(...), ...)"),
    ("params", lambda v: isinstance(v, Mapping) and all(isinstance(k, str) for k in v),
     "a mapping with str keys"),
    ("description", lambda v: isinstance(v, str), "a str"),
)


def spec_field_problem(s: Spec) -> str | None:
    """What is wrong with the types of ``s``'s fields (``None``: nothing). A ``Spec`` made
    by :func:`spec` is right; one built directly may hold anything, and the tools read
    its fields without asking again.

    >>> spec_field_problem(Spec("x", "not a task", SourceLoc("f.py", 1), "m"))  # doctest: +ELLIPSIS
    "task is 'not a task' (a str), but must be a task"
    """
    for name, ok, want in _FIELDS:
        v = getattr(s, name)
        if not ok(v):
            shown = repr(v)
            shown = shown if len(shown) <= 60 else shown[:57] + "..."
            return f"{name} is {shown} (a {type(v).__name__}), but must be {want}"
    return None


def spec(task: Any, *, name: str | None = None, robot: Robot | None = None,
         properties: Iterable[Property] = (), assumptions: Iterable[Assumption] = (),
         params: Mapping[str, Any] | None = None, description: str = "") -> Spec:
    """Declare a task for ``frob-check``: module-level ``Spec`` objects are what it lists,
    checks and runs."""
    loc = caller_loc()
    t = as_task(task, loc)
    props = tuple(properties)
    for p in props:
        if not isinstance(p, Property):
            raise SpecTypeError(f"properties take deadline(...), always(...), never_(...); got "
                                f"{type(p).__name__}", loc)
    names = [p.name for p in props]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SpecError(f"two properties share the name {sorted(dup)[0]!r}", loc,
                        "give each property its own name")
    assm = tuple(assumptions)
    for a in assm:
        if not isinstance(a, Assumption):
            raise SpecTypeError(f"assumptions take at_most(...), not_before(...), "
                                f"min_separation(...), occurs_within(...); got "
                                f"{type(a).__name__}", loc)
    check_assumptions(assm)
    if robot is not None and not isinstance(robot, Robot):
        raise SpecTypeError(f"robot= takes a Robot, got {type(robot).__name__}", loc)
    if params is not None and not isinstance(params, Mapping):
        raise SpecTypeError(f"params= takes a dict, got {type(params).__name__}", loc)
    frame = sys._getframe(1)
    module = str(frame.f_globals.get("__name__", "<spec>"))
    made = Spec(t.name if name is None or name == "" else name, t, loc, module, robot, props,
                assm, dict(params or {}), description)
    problem = spec_field_problem(made)
    if problem is not None:
        raise SpecTypeError(f"spec(...): {problem}", loc,
                            "write spec(task, name=\"...\", description=\"...\", "
                            "params={...})")
    return made
