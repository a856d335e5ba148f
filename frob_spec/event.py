"""Events: discrete occurrences at ticks, each carrying a value.

An :class:`Event` is an inert expression; at each tick it either occurs with a
value or does not (shown as ``_`` in stream diagrams). Events combine with
methods named after FRP's operators:

=================  ====================  =====================================
FRP                Python                meaning
=================  ====================  =====================================
``e -=> x``        ``e.tag(x)``          occurs with e, value x
``e ==> f``        ``e.map(f)``          occurs with e, value f(v)
``e1 .|. e2``      ``e1 | e2``           either; the left one wins a tie
``mergeE f``       ``merge_with(f, ..)`` either; f(v1, v2) on a tie
``snapshotE``      ``e.snapshot(b)``     value (v, b's value at that tick)
``snapshotE_``     ``e.snapshot_(b)``    value b's value at that tick
``whenE b``        ``when(b)``           rising edge of a boolean behavior
``neverE``         ``never()``           no occurrence
=================  ====================  =====================================

>>> from frob_spec import sensor_event, sample
>>> lbp, key = sensor_event("lbp"), sensor_event("key")
>>> sample(lbp.tag("L") | key, lbp=[1, None, 1], key=[None, "a", "b"])
['L', 'a', 'L']
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import Any

from frob_spec.behavior import BehaviorLike, as_behavior
from frob_spec.clock import Clock
from frob_spec.errors import (
    ClockError,
    SpecError,
    SpecTypeError,
    SymbolicBranchError,
    Untracked,
    refuse_untracked,
)
from frob_spec.node import Node
from frob_spec.source import SourceLoc, caller_loc

__all__ = [
    "Event",
    "sensor_event",
    "never",
    "when",
    "holds",
    "after",
    "every",
    "merge",
    "merge_with",
    "lift_e",
    "message",
    "occurs",
]


def occurs(value: Any) -> bool:
    """Whether an event input with this value is an occurrence: every value but ``None``
    is (``0`` and ``False`` are values like any other), as in the scripted streams.

    >>> [occurs(v) for v in (None, 0, False, "q")]
    [False, True, True, True]
    """
    return value is not None


class Event(Node):
    """A stream of occurrences. ``clock`` is set for clocked events (see :mod:`clock`)."""

    __slots__ = ("clock",)

    clock: Clock | None

    def __init__(self, op: str, args: tuple[Any, ...], data: Any, loc: SourceLoc,
                 clock: Clock | None = None) -> None:
        super().__init__(op, args, data, loc)
        self.clock = clock

    def tag(self, value: Any) -> Event:
        """FRP's ``-=>``: occurs whenever this event does, with the constant ``value``.

        >>> from frob_spec import sensor_event, sample
        >>> sample(sensor_event("e").tag("x"), e=[None, 1, None, 2])
        [_, 'x', _, 'x']
        """
        return Event("map", (self,), (_const(value), f"-=> {value!r}"), caller_loc(), self.clock)

    def map(self, f: Callable[[Any], Any]) -> Event:
        """FRP's ``==>``: occurs whenever this event does, with ``f(value)``.

        >>> from frob_spec import sensor_event, sample
        >>> sample(sensor_event("e").map(lambda v: v * 10), e=[None, 1, 2])
        [_, 10, 20]
        """
        loc = caller_loc()
        if not callable(f):
            raise SpecTypeError(f"Event.map needs a function, got {f!r}", loc,
                                "for a constant value use e.tag(value)")
        return Event("map", (self,), (f, getattr(f, "__name__", "f")), loc, self.clock)

    def __or__(self, other: Event) -> Event:
        """FRP's ``.|.``: occurs when either does; the left value wins a tie."""
        return merge(self, other)

    def snapshot(self, b: BehaviorLike) -> Event:
        """FRP's ``snapshotE``: value ``(event value, b's value at that tick)``.

        >>> from frob_spec import sensor, sensor_event, sample
        >>> sample(sensor_event("e").snapshot(sensor("x")), e=[None, "a"], x=[1, 2])
        [_, ('a', 2)]
        """
        loc = caller_loc()
        return Event("snapshot", (self, as_behavior(b, loc)), True, loc, self.clock)

    def snapshot_(self, b: BehaviorLike) -> Event:
        """FRP's ``snapshotE_``: value ``b``'s value at the tick of the occurrence.

        >>> from frob_spec import sensor, sensor_event, sample
        >>> sample(sensor_event("e").snapshot_(sensor("x")), e=[None, "a", "b"], x=[1, 2, 3])
        [_, 2, 3]
        """
        loc = caller_loc()
        return Event("snapshot", (self, as_behavior(b, loc)), False, loc, self.clock)

    def filter(self, pred: Callable[[Any], bool]) -> Event:
        """Only the occurrences whose value satisfies ``pred``.

        >>> from frob_spec import sensor_event, sample
        >>> sample(sensor_event("e").filter(lambda v: v > 1), e=[1, 2, None, 3])
        [_, 2, _, 3]
        """
        loc = caller_loc()
        if not callable(pred):
            raise SpecTypeError(f"Event.filter needs a predicate, got {pred!r}", loc)
        return Event("filter", (self,), pred, loc, self.clock)

    def once(self) -> Event:
        """Only the first occurrence (after the start of whatever uses it).

        >>> from frob_spec import sensor_event, sample
        >>> sample(sensor_event("e").once(), e=[None, 1, 2])
        [_, 1, _]
        """
        return Event("once", (self,), None, caller_loc(), self.clock)

    # Pointwise arithmetic is defined for synchronous (same-clock) events only.
    def __add__(self, o: Event) -> Event:
        return lift_e(operator.add, self, o)

    def __sub__(self, o: Event) -> Event:
        return lift_e(operator.sub, self, o)

    def __mul__(self, o: Event) -> Event:
        return lift_e(operator.mul, self, o)

    def __bool__(self) -> bool:
        raise SymbolicBranchError(
            "an event has no single truth value: it occurs at some ticks and not others",
            caller_loc(),
            "end a task on it with task.till(event), or wait for it with wait(event)",
        )

    def __repr__(self) -> str:
        return f"Event({self.op})"


class _const:
    """A picklable constant function, so tagged events stay inspectable."""

    __slots__ = ("value",)

    def __init__(self, value: Any) -> None:
        self.value = value

    def __call__(self, _: Any) -> Any:
        return self.value

    def __repr__(self) -> str:
        return f"const({self.value!r})"


def _as_event(e: Any, loc: SourceLoc) -> Event:
    if not isinstance(e, Event):
        raise SpecTypeError(f"expected an event, got {type(e).__name__}", loc,
                            "turn a boolean behavior into an event with when(b)")
    return e


def sensor_event(name: str, clock: Clock | None = None) -> Event:
    """The environment event ``name`` (a bump, a key press, a camera failure ...).

    Prefer the capability classes (``StuckDetection.stuck`` ...); a bare name is
    for scripted tests.
    """
    loc = caller_loc()
    if not isinstance(name, str) or not name:
        raise SpecError(f"an event needs a non-empty name, got {name!r}", loc)
    return Event("sensor", (), name, loc, clock)


def never() -> Event:
    """The event that never occurs (FRP's ``neverE``).

    >>> from frob_spec import never, sample
    >>> sample(never(), ticks=3)
    [_, _, _]
    """
    return Event("never", (), None, caller_loc())


def when(b: BehaviorLike) -> Event:
    """FRP's ``whenE``: occurs at each tick where ``b`` becomes true (rising edge).

    At its start tick there is no previous value, so it does not occur then,
    even if ``b`` already holds; to end a task on a condition that may already
    hold, use :func:`holds`.

    >>> from frob_spec import sensor, when, sample
    >>> b = sensor("b")
    >>> sample(when(b), b=[True, False, True, True, False, True])
    [_, _, (), _, _, ()]
    """
    loc = caller_loc()
    return Event("when", (as_behavior(b, loc),), None, loc)


def holds(b: BehaviorLike) -> Event:
    """Occurs at every tick where ``b`` is true (level, not edge).

    ``mk_task(c, holds(near))`` ends at the first tick after its start where
    ``near`` holds, even if it held all along.

    >>> from frob_spec import holds, sensor, sample
    >>> sample(holds(sensor("b")), b=[True, False, True])
    [(), _, ()]
    """
    loc = caller_loc()
    return Event("holds", (as_behavior(b, loc),), None, loc)


def _ticks(seconds: Any, what: str, loc: SourceLoc) -> float:
    refuse_untracked(seconds, f"the seconds of {what}", loc)
    if not isinstance(seconds, (int, float)) or isinstance(seconds, bool) or not seconds > 0:
        raise SpecError(f"{what} needs a positive number of seconds, got {seconds!r}", loc)
    if seconds == float("inf"):
        raise SpecError(f"{what} needs a finite number of seconds", loc, "use never() instead")
    return float(seconds)


def after(seconds: float) -> Event:
    """Occurs once, ``seconds`` after its start (at the first tick where at least
    that much time has passed), with value ``()``.

    >>> from frob_spec import after, sample
    >>> sample(after(2), ticks=4)
    [_, _, (), _]
    """
    loc = caller_loc()
    bounds = getattr(seconds, "bounds", None) if isinstance(seconds, Untracked) else None
    if bounds is not None and bounds.lo > 0 and bounds.bounded:
        # the checker's stand-in for a duration read from data, within a positive interval
        # (checker.bounds): it times the wait by the interval
        return Event("after", (), seconds, loc)
    return Event("after", (), _ticks(seconds, "after", loc), loc)


def every(seconds: float) -> Event:
    """Occurs every ``seconds`` after its start, with the occurrence count 1, 2, ...

    >>> from frob_spec import every, sample
    >>> sample(every(2), ticks=5)
    [_, _, 1, _, 2]
    """
    loc = caller_loc()
    return Event("every", (), _ticks(seconds, "every", loc), loc)


def merge(*events: Event) -> Event:
    """Occurs when any of ``events`` does; the leftmost occurring one gives the value.

    Merging events of different clocks is allowed: the result is unclocked.

    >>> from frob_spec import merge, sensor_event, sample
    >>> a, b, c = sensor_event("a"), sensor_event("b"), sensor_event("c")
    >>> sample(merge(a, b, c), a=[None, None, 1], b=[None, 2, 2], c=[3, 3, 3])
    [3, 2, 1]
    """
    loc = caller_loc()
    if not events:
        return never()
    es = tuple(_as_event(e, loc) for e in events)
    clocks = {e.clock for e in es}
    clock = es[0].clock if len(clocks) == 1 else None
    return Event("merge", es, None, loc, clock)


def merge_with(f: Callable[[Any, Any], Any], e1: Event, e2: Event) -> Event:
    """FRP's ``mergeE``: like ``e1 | e2`` but ``f(v1, v2)`` when both occur.

    >>> from frob_spec import merge_with, sensor_event, sample
    >>> a, b = sensor_event("a"), sensor_event("b")
    >>> sample(merge_with(lambda x, y: x + y, a, b), a=[1, None, 3], b=[None, 20, 30])
    [1, 20, 33]
    """
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(f"merge_with needs a function, got {f!r}", loc)
    e1, e2 = _as_event(e1, loc), _as_event(e2, loc)
    clock = e1.clock if e1.clock is e2.clock else None
    return Event("merge_with", (e1, e2), f, loc, clock)


def lift_e(f: Callable[..., Any], *events: Event) -> Event:
    """Apply ``f`` pointwise to synchronous events (one clock, so they occur together).

    Raises :class:`~frob_spec.errors.ClockError` at construction if the events
    are unclocked or belong to different clocks.

    >>> from frob_spec import Clock, lift_e, sample, sensor
    >>> cam = Clock("camera", period=2)
    >>> e = lift_e(lambda a, b: a + b, cam.sample(sensor("x")), cam.sample(sensor("y")))
    >>> sample(e, x=[1, 2, 3], y=[10, 20, 30])
    [11, _, 33]
    """
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(f"lift_e needs a function, got {f!r}", loc)
    es = tuple(_as_event(e, loc) for e in events)
    clocks = [e.clock for e in es]
    if any(c is None for c in clocks):
        raise ClockError(
            "pointwise combination of events needs synchronous events, but an event here "
            "has no clock", loc,
            "sample both on one Clock (clock.sample(b)), or merge them with e1 | e2 instead",
        )
    first = clocks[0]
    for c in clocks[1:]:
        if c is not first:
            raise ClockError(
                f"events of clock {first.name!r} and clock {c.name!r} are combined pointwise; "  # type: ignore[union-attr]
                "events of different clocks need not occur together",
                loc,
                "resample one onto the other's clock with clock.sample(step(initial, e))",
            )
    return Event("lift_e", es, f, loc, first)


def message(topic: str | None = None) -> Event:
    """Occurs when a message (on ``topic``, or any) arrives; its value is the payload.

    Messages come from the robot's ``Messages`` input or from ``send`` in
    another task; a message sent at one tick arrives at the next.

    >>> from frob_spec import message, sample
    >>> sample(message("door"), messages=[[], [("door", "open")], [("bell", 1)]])
    [_, 'open', _]
    """
    return Event("message", (), topic, caller_loc())

