"""Clocks: a name for the ticks at which synchronous events occur.

Two events sampled on the same :class:`Clock` occur at exactly the same ticks,
so they can be combined pointwise (:func:`~frob_spec.event.lift_e`); combining
events of different clocks is refused when the spec is built, the way FROB's
types refuse it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from frob_spec.errors import SpecError
from frob_spec.source import caller_loc

if TYPE_CHECKING:
    from frob_spec.event import Event

__all__ = ["Clock"]


class Clock:
    """A clock that ticks every ``period`` ticks of the run, starting at ``phase``.

    >>> from frob_spec import Clock, sample, sensor
    >>> cam = Clock("camera", period=3)
    >>> sample(cam.sample(sensor("x")), x=[1, 2, 3, 4])
    [1, _, _, 4]
    """

    __slots__ = ("name", "period", "phase")

    def __init__(self, name: str, period: int = 1, phase: int = 0) -> None:
        loc = caller_loc()
        if not isinstance(period, int) or isinstance(period, bool) or period < 1:
            raise SpecError(f"a clock's period is a whole number of ticks >= 1, got {period!r}",
                            loc)
        if not isinstance(phase, int) or not 0 <= phase < period:
            raise SpecError(f"a clock's phase is a tick in [0, period), got {phase!r}", loc)
        self.name = name
        self.period = period
        self.phase = phase

    def sample(self, b: Any) -> Event:
        """The clocked event that occurs at every tick of this clock with ``b``'s value."""
        from frob_spec.behavior import as_behavior
        from frob_spec.event import Event

        loc = caller_loc()
        return Event("clock_sample", (as_behavior(b, loc),), self, loc, self)

    def __repr__(self) -> str:
        return f"Clock({self.name!r}, period={self.period})"
