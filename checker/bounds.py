"""The interval a snapshot of a reading surely lies in.

A task that ends because a condition held (``t.till(holds(front < 2))``,
``mk_task(c, when(...))``) ends on the tick the condition was read true, and a
snapshot taken at its end (``.snapshot(front)``, or an event's
``holds(...).snapshot(front)``) reads the same tick's inputs: so the snapshot
satisfies the condition. What a condition says of one reading is read off its
comparisons of that reading with constants, joined by ``&`` and ``|``; every other
part says nothing (a conjunct left out only widens the interval). A capability's
declared range (:func:`~frob_spec.capabilities.input_range`, which the evaluator
holds every reading to) bounds it too.

The interval is carried by the snapshot's stand-in
(:class:`~frob_spec.explore.Unknown`), through the arithmetic the task does with
it, into the windows of primitives whose size it sets (``move(x - 0.2)``).
"""

from __future__ import annotations

import math
import operator
from typing import Any

from frob_spec.behavior import Behavior
from frob_spec.capabilities import input_range
from frob_spec.interval import Interval, number_interval

__all__ = ["guard_interval", "reading_interval"]

_WHOLE = Interval(-math.inf, math.inf)

# comparison -> the closed interval of x where ``x op c`` holds
_CMP = {operator.lt: lambda c: Interval(-math.inf, c),
        operator.le: lambda c: Interval(-math.inf, c),
        operator.gt: lambda c: Interval(c, math.inf),
        operator.ge: lambda c: Interval(c, math.inf),
        operator.eq: lambda c: Interval(c, c)}
_FLIP = {operator.lt: operator.gt, operator.le: operator.ge, operator.gt: operator.lt,
         operator.ge: operator.le, operator.eq: operator.eq}


def _is_reading(b: Any, name: str) -> bool:
    return isinstance(b, Behavior) and b.op == "sensor" and b.data == name


def _constant(b: Any) -> float | None:
    if not isinstance(b, Behavior) or b.op != "const":
        return None
    i = number_interval(b.data)
    return None if i is None or not math.isfinite(i.lo) else i.lo


def guard_interval(guard: Any, name: str, depth: int = 0) -> Interval | None:
    """The interval every reading of sensor ``name`` lies in on a tick where boolean
    behavior ``guard`` is true, or ``None`` where the guard says nothing of it."""
    if depth > 32 or not isinstance(guard, Behavior) or guard.op != "lift":
        return None
    if not isinstance(guard.data, tuple) or len(guard.data) != 2:
        return None
    fn, label = guard.data
    if label in ("&", "|") and len(guard.args) == 2:
        a, b = (guard_interval(x, name, depth + 1) for x in guard.args)
        if label == "&":  # both hold: each bounds it
            if a is None or b is None:
                return a or b
            return a.meet(b) or a  # an empty meet: the guard never holds (nothing to narrow)
        return None if a is None or b is None else a.hull(b)
    if fn in _CMP and len(guard.args) == 2:
        x, y = guard.args
        if _is_reading(x, name) and (c := _constant(y)) is not None:
            return _CMP[fn](c)
        if _is_reading(y, name) and (c := _constant(x)) is not None:
            return _CMP[_FLIP[fn]](c)
    return None


def reading_interval(b: Any, guard: Any) -> Interval | None:
    """The interval a snapshot of behavior ``b`` lies in, taken on a tick where ``guard``
    held (``None``: no guard): ``b``'s declared range met with what the guard says of it.
    ``None`` when nothing is known (``b`` is not a reading of one sensor input)."""
    if not isinstance(b, Behavior) or b.op != "sensor":
        return None
    name = str(b.data)
    declared = input_range(name)
    out = _WHOLE if declared is None else Interval(*declared)
    said = guard_interval(guard, name) if guard is not None else None
    if said is not None:
        out = out.meet(said) or out
    return out if out.known else None
