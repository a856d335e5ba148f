"""Seconds to ticks: the one place a time written in seconds becomes a whole tick.

Time is sampled: tick ``k`` is at ``k * dt``. A time in seconds rarely lands on a
tick exactly in floating point (``0.3 / 0.01 == 29.999999999999996``), so every rule
here first snaps a quotient that is within rounding error of a whole tick onto it
(:data:`TOLERANCE` ticks, or a few units in the last place for very long times),
and only then rounds the way its meaning needs. Every part (the evaluator's timers,
the lowering's windows, the encoding of assumptions, the checker's deadlines, the
cross-check, the fuzz randomiser, scenarios and replays) calls these functions, so
one time in seconds is the same tick everywhere.

=============================  =======================================================
:func:`ticks_for`              how many ticks a duration lasts: rounded up, at least
                               one (``after(s)`` fires this many ticks after it starts)
:func:`first_tick_at_or_after` the first tick not before a time (``not_before``, the
                               first tick of an ``occurs_within`` window, the ticks a
                               ``min_separation`` asks for, a contract's longest stay)
:func:`last_tick_at_or_before` the last tick not after a time (a deadline's last tick,
                               the last tick of an ``occurs_within`` window, a
                               contract's shortest stay)
:func:`nearest_tick`           the tick nearest a time, halves up (scenario entries, a
                               run's duration, ``delay``)
=============================  =======================================================

>>> ticks_for(0.3, 0.01), first_tick_at_or_after(0.3, 0.01), last_tick_at_or_before(0.3, 0.01)
(30, 30, 30)
>>> first_tick_at_or_after(0.305, 0.01), last_tick_at_or_before(0.305, 0.01)
(31, 30)
>>> ticks_for(0, 0.01), nearest_tick(0.005, 0.01), nearest_tick(0.025, 0.01)
(1, 1, 3)
"""

from __future__ import annotations

import math
import sys

__all__ = ["TOLERANCE", "ticks_for", "first_tick_at_or_after", "last_tick_at_or_before",
           "nearest_tick", "tick_at"]

TOLERANCE = 1e-9
"""Ticks: a quotient ``seconds / dt`` this close to a whole number is that number."""


def _snapped(seconds: float, dt: float) -> float:
    """``seconds / dt``, put on the whole tick it is within rounding error of."""
    x = seconds / dt
    k = round(x)
    if abs(x - k) <= max(TOLERANCE, 8 * sys.float_info.epsilon * abs(x)):
        return float(k)
    return x


def first_tick_at_or_after(seconds: float, dt: float) -> int:
    """The first tick whose time is not before ``seconds`` (0 for a time <= 0)."""
    return max(0, math.ceil(_snapped(seconds, dt)))


def last_tick_at_or_before(seconds: float, dt: float) -> int:
    """The last tick whose time is not after ``seconds`` (a time >= 0)."""
    return math.floor(_snapped(seconds, dt))


def ticks_for(seconds: float, dt: float) -> int:
    """Whole ticks for a duration: the first tick at which ``seconds`` have passed, at
    least one (an event never ends a task on the tick it starts)."""
    return max(1, first_tick_at_or_after(seconds, dt))


def nearest_tick(seconds: float, dt: float) -> int:
    """The tick nearest to time ``seconds``; a time half-way between two ticks goes to
    the later one."""
    return math.floor(_snapped(seconds, dt / 2) / 2 + 0.5)


def tick_at(seconds: float, dt: float) -> int | None:
    """The tick whose time ``seconds`` is, within rounding error; ``None`` for a time
    between ticks (a trace whose times do not match its ``dt``)."""
    x = _snapped(seconds, dt)
    return int(x) if x.is_integer() else None
