"""Closed real intervals: what the checker knows of an untracked number.

A stand-in for a reading (:class:`~frob_spec.explore.Unknown`) may carry the
interval its value surely lies in: a capability's declared range
(:func:`~frob_spec.capabilities.input_range`), narrowed by the guard that held
when the reading was taken. Arithmetic on it gives the interval of the result.

Every bound is computed with the same float operation the run makes, on an
endpoint, then widened outward by one unit in the last place: rounding to
nearest is monotone, so the run's result lies within. An operation whose
interval cannot be told (a division by an interval that holds 0, ``0 * inf``)
gives ``None``: nothing is known.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = ["Interval", "number_interval"]


@dataclass(frozen=True)
class Interval:
    """The closed interval ``[lo, hi]`` (either end may be infinite; ``lo <= hi``)."""

    lo: float
    hi: float

    def __post_init__(self) -> None:
        if not self.lo <= self.hi:  # also refuses NaN
            raise ValueError(f"not an interval: [{self.lo}, {self.hi}]")

    @property
    def bounded(self) -> bool:
        """Whether both ends are finite."""
        return math.isfinite(self.lo) and math.isfinite(self.hi)

    @property
    def known(self) -> bool:
        """Whether it says anything (not the whole real line)."""
        return self.lo > -math.inf or self.hi < math.inf

    def contains(self, x: float) -> bool:
        return self.lo <= x <= self.hi

    def meet(self, o: Interval) -> Interval | None:
        """The intersection, ``None`` if empty."""
        lo, hi = max(self.lo, o.lo), min(self.hi, o.hi)
        return Interval(lo, hi) if lo <= hi else None

    def hull(self, o: Interval) -> Interval:
        return Interval(min(self.lo, o.lo), max(self.hi, o.hi))

    # -- arithmetic: each the interval of every result of the float operation --------------

    def __add__(self, o: Interval) -> Interval | None:
        return _made(self.lo + o.lo, self.hi + o.hi)

    def __sub__(self, o: Interval) -> Interval | None:
        return _made(self.lo - o.hi, self.hi - o.lo)

    def __mul__(self, o: Interval) -> Interval | None:
        ps = [a * b for a in (self.lo, self.hi) for b in (o.lo, o.hi)]
        if any(math.isnan(p) for p in ps):  # 0 * inf: a product of any size
            return None
        return _made(min(ps), max(ps))

    def __truediv__(self, o: Interval) -> Interval | None:
        if o.lo <= 0.0 <= o.hi:  # the divisor may be 0 (or come arbitrarily near it)
            return None
        qs = [a / b for a in (self.lo, self.hi) for b in (o.lo, o.hi)]
        if any(math.isnan(q) for q in qs):  # inf / inf
            return None
        return _made(min(qs), max(qs))

    def __neg__(self) -> Interval:
        return Interval(-self.hi, -self.lo)

    def __abs__(self) -> Interval:
        if self.lo >= 0.0:
            return self
        if self.hi <= 0.0:
            return -self
        return Interval(0.0, max(-self.lo, self.hi))

    # -- comparisons: True / False where every value in both agrees, else None -------------

    def lt(self, o: Interval) -> bool | None:
        if self.hi < o.lo:
            return True
        if self.lo >= o.hi:
            return False
        return None

    def le(self, o: Interval) -> bool | None:
        if self.hi <= o.lo:
            return True
        if self.lo > o.hi:
            return False
        return None

    def eq(self, o: Interval) -> bool | None:
        if self.hi < o.lo or o.hi < self.lo:
            return False
        if self.lo == self.hi == o.lo == o.hi:
            return True
        return None


def _made(lo: float, hi: float) -> Interval | None:
    """``[lo, hi]`` widened by an ulp each way (the run may round the other way of an
    endpoint's own rounding); ``None`` if either is NaN."""
    if math.isnan(lo) or math.isnan(hi):
        return None
    return Interval(math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf))


def number_interval(x: Any) -> Interval | None:
    """The one-point interval of a plain real number (a bool is not one), else ``None``."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return None
    if isinstance(x, int) and abs(x) > 2 ** 53:  # not every such int is a float
        return None
    v = float(x)
    if math.isnan(v):
        return None
    return Interval(v, v)
